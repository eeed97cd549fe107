// GetFEM mesh file writer, in MixedQuadTree's layout (-g, NAME.gmf).
#include <cstdint>

#include "output_file.hpp"
#include "mixquad/writers.hpp"

namespace mixquad {
namespace {

// GT_QK(2,1) numbers a quad's nodes as a tensor product, (0,0) (1,0) (0,1) (1,1): the
// counter-clockwise order with its last two nodes swapped.
void write_convex(const Mesh& mesh, std::size_t c, detail::OutputFile& out) {
  const std::uint32_t* n = mesh.cell_begin(c);
  out << "CONVEX " << c << "    ";
  if (mesh.cell_type(c) == CellType::Triangle) {
    out << "'GT_PK(2,1)'       " << n[0] << ' ' << n[1] << ' ' << n[2] << '\n';
  } else {
    out << "'GT_QK(2,1)'       " << n[0] << ' ' << n[1] << ' ' << n[3] << ' ' << n[2] << '\n';
  }
}

}  // namespace

void write_getfem(const Mesh& mesh, const std::string& path) {
  detail::require_no_polygons(mesh, MeshFormat::GetFem, path);
  detail::OutputFile out(path);
  out << "% GETFEM MESH FILE\n% GETFEM VERSION 5.1\n\n\n\n"
      << "BEGIN POINTS LIST\n\nPOINT COUNT " << mesh.num_nodes() << "\n\n";
  for (std::size_t i = 0; i < mesh.num_nodes(); ++i) {
    out << "  POINT  " << i << ' ' << mesh.xy[2 * i] << ' ' << mesh.xy[2 * i + 1] << '\n';
  }
  out << "\nEND POINTS LIST\n\n\n\nBEGIN MESH STRUCTURE DESCRIPTION\n\n";
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) write_convex(mesh, c, out);
  out << "\nEND MESH STRUCTURE DESCRIPTION\n";
  out.commit();
}

}  // namespace mixquad
