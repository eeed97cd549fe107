// OFF writer, in MixedQuadTree's layout (-o).

#include "output_file.hpp"
#include "mixquad/writers.hpp"

namespace mixquad {

// The counts share the keyword's line, as the reference writes them (OFF readers that read
// tokens accept it). Triangles carry the RGB face colour 0 1 0 (green) the reference gives
// them, quads and polygons none: a viewer then tells the element types apart.
void write_off(const Mesh& mesh, const std::string& path) {
  detail::OutputFile out(path);
  out << "OFF " << mesh.num_nodes() << ' ' << mesh.num_cells() << " 0\n\n";
  for (std::size_t i = 0; i < mesh.num_nodes(); ++i) {
    out << mesh.xy[2 * i] << ' ' << mesh.xy[2 * i + 1] << " 0\n";
  }
  out << '\n';
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    out << mesh.cell_size(c);
    for (std::size_t k = 0; k < mesh.cell_size(c); ++k) out << ' ' << mesh.cell_begin(c)[k];
    out << (mesh.cell_type(c) == CellType::Triangle ? " 0 1 0\n" : "\n");
  }
  out.commit();
}

}  // namespace mixquad
