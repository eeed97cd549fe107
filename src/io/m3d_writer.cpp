// M3D writer, in MixedQuadTree's 2D layout (-m).

#include "output_file.hpp"
#include "mixquad/writers.hpp"

namespace mixquad {

// Every node line starts with 1 and every element line ends with the three material constants
// the reference writes (1000.0 0.45 1.0); element letters are lowercase, t and q, so that a
// 2D triangle is not taken for M3D's tetrahedron T.
void write_m3d(const Mesh& mesh, const std::string& path) {
  detail::require_no_polygons(mesh, MeshFormat::M3d, path);
  detail::OutputFile out(path);
  out << "[Nodes, ARRAY1<STRING>]\n" << mesh.num_nodes() << "\n\n";
  for (std::size_t i = 0; i < mesh.num_nodes(); ++i) {
    out << "1 " << mesh.xy[2 * i] << ' ' << mesh.xy[2 * i + 1] << " 0\n";
  }
  out << "\n[Elements, ARRAY1<STRING>]\n" << mesh.num_cells() << "\n\n";
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    out << (mesh.cell_type(c) == CellType::Triangle ? 't' : 'q');
    for (std::size_t k = 0; k < mesh.cell_size(c); ++k) out << ' ' << mesh.cell_begin(c)[k];
    out << " 1000.0 0.45 1.0\n";
  }
  out.commit();
}

}  // namespace mixquad
