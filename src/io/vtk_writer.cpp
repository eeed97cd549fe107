// Legacy VTK ASCII writer.
#include <cstdint>
#include <iomanip>
#include <ostream>

#include "atomic_file.hpp"
#include "mixquad/quality.hpp"
#include "mixquad/writers.hpp"

namespace mixquad {
namespace {

// VTK_TRIANGLE 5, VTK_QUAD 9, VTK_POLYGON 7.
int vtk_cell_type(CellType type) {
  return type == CellType::Triangle ? 5 : type == CellType::Quad ? 9 : 7;
}

void write_points(const Mesh& mesh, std::ostream& out) {
  out << "POINTS " << mesh.num_nodes() << " double\n";
  for (std::size_t i = 0; i < mesh.num_nodes(); ++i) {
    out << mesh.xy[2 * i] << ' ' << mesh.xy[2 * i + 1] << " 0\n";
  }
}

void write_cells(const Mesh& mesh, std::ostream& out) {
  const std::size_t cells = mesh.num_cells();
  out << "CELLS " << cells << ' ' << cells + mesh.cell_node.size() << '\n';
  for (std::size_t c = 0; c < cells; ++c) {
    out << mesh.cell_size(c);
    for (std::size_t k = 0; k < mesh.cell_size(c); ++k) out << ' ' << mesh.cell_begin(c)[k];
    out << '\n';
  }
  out << "CELL_TYPES " << cells << '\n';
  for (std::size_t c = 0; c < cells; ++c) out << vtk_cell_type(mesh.cell_type(c)) << '\n';
}

template <class Value>
void write_scalars(const Mesh& mesh, std::ostream& out, const char* name, const char* type,
                   Value value) {
  out << "SCALARS " << name << ' ' << type << " 1\nLOOKUP_TABLE default\n";
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) out << value(c) << '\n';
}

void write_quality(const Mesh& mesh, std::ostream& out) {
  out << "CELL_DATA " << mesh.num_cells() << '\n';
  write_scalars(mesh, out, "level", "int", [&](std::size_t c) { return int{mesh.cell_level[c]}; });
  write_scalars(mesh, out, "type", "int",
                [&](std::size_t c) { return static_cast<int>(mesh.cell_type(c)); });
  write_scalars(mesh, out, "min_angle", "double",
                [&](std::size_t c) { return cell_min_angle_deg(mesh, c); });
  write_scalars(mesh, out, "scaled_jacobian", "double",
                [&](std::size_t c) { return cell_scaled_jacobian(mesh, c); });
}

}  // namespace

void write_vtk(const Mesh& mesh, const std::string& path, bool with_quality) {
  detail::AtomicFile file(path);
  std::ostream& out = file.stream();
  // 17 significant digits: every double reads back bit for bit.
  out << std::setprecision(17);
  out << "# vtk DataFile Version 3.0\nmixquad mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  write_points(mesh, out);
  write_cells(mesh, out);
  if (with_quality) write_quality(mesh, out);
  file.commit();
}

}  // namespace mixquad
