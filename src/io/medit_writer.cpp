// Medit / Gamma Mesh Format ASCII writer (.mesh).

#include "output_file.hpp"
#include "mixquad/writers.hpp"

namespace mixquad {
namespace {

// One section per element type, omitted when empty: each line lists the 1-based nodes, then
// the element's reference: its region label where the mesh has regions, else its quadtree level.
void write_section(const Mesh& mesh, CellType type, const char* keyword, detail::OutputFile& out) {
  const bool labels = mesh.has_regions();
  std::size_t count = 0;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) count += mesh.cell_type(c) == type;
  if (count == 0) return;
  out << keyword << '\n' << count << '\n';
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    if (mesh.cell_type(c) != type) continue;
    for (std::size_t k = 0; k < mesh.cell_size(c); ++k) out << mesh.cell_begin(c)[k] + 1 << ' ';
    out << (labels ? mesh.cell_label(c) : int{mesh.cell_level[c]}) << '\n';
  }
}

}  // namespace

// MeshVersionFormatted 2: coordinates are doubles. Vertices carry reference 0.
void write_medit(const Mesh& mesh, const std::string& path) {
  detail::require_no_polygons(mesh, MeshFormat::Medit, path);
  detail::OutputFile out(path);
  out << "MeshVersionFormatted 2\nDimension\n2\nVertices\n" << mesh.num_nodes() << '\n';
  for (std::size_t i = 0; i < mesh.num_nodes(); ++i) {
    out << mesh.xy[2 * i] << ' ' << mesh.xy[2 * i + 1] << " 0\n";
  }
  write_section(mesh, CellType::Triangle, "Triangles", out);
  write_section(mesh, CellType::Quad, "Quadrilaterals", out);
  out << "End\n";
  out.commit();
}

}  // namespace mixquad
