// MVM ("mixed volume mesh") writer, in MixedQuadTree's layout (-i).

#include "output_file.hpp"
#include "mixquad/writers.hpp"

namespace mixquad {

void write_mvm(const Mesh& mesh, const std::string& path) {
  detail::require_no_polygons(mesh, MeshFormat::Mvm, path);
  detail::OutputFile out(path);
  out << "MIXED\n" << mesh.num_nodes() << ' ' << mesh.num_cells() << "\n\n";
  for (std::size_t i = 0; i < mesh.num_nodes(); ++i) {
    out << mesh.xy[2 * i] << ' ' << mesh.xy[2 * i + 1] << " 0\n";
  }
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    out << (mesh.cell_type(c) == CellType::Triangle ? 'T' : 'Q');
    for (std::size_t k = 0; k < mesh.cell_size(c); ++k) out << ' ' << mesh.cell_begin(c)[k];
    out << '\n';
  }
  out.commit();
}

}  // namespace mixquad
