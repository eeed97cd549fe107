// VTK writers: legacy ASCII (.vtk) and XML UnstructuredGrid in ASCII (.vtu).
#include <cstdint>
#include <iomanip>
#include <ostream>
#include <vector>

#include "atomic_file.hpp"
#include "mixquad/writers.hpp"

namespace mixquad {
namespace {

// VTK_TRIANGLE 5, VTK_QUAD 9, VTK_POLYGON 7.
int vtk_cell_type(CellType type) {
  return type == CellType::Triangle ? 5 : type == CellType::Quad ? 9 : 7;
}

void write_points(const Mesh& mesh, std::ostream& out) {
  for (std::size_t i = 0; i < mesh.num_nodes(); ++i) {
    out << mesh.xy[2 * i] << ' ' << mesh.xy[2 * i + 1] << " 0\n";
  }
}

void write_cell_nodes(const Mesh& mesh, std::size_t c, std::ostream& out) {
  for (std::size_t k = 0; k < mesh.cell_size(c); ++k)
    out << (k ? " " : "") << mesh.cell_begin(c)[k];
  out << '\n';
}

void write_legacy_cells(const Mesh& mesh, std::ostream& out) {
  const std::size_t cells = mesh.num_cells();
  out << "CELLS " << cells << ' ' << cells + mesh.cell_node.size() << '\n';
  for (std::size_t c = 0; c < cells; ++c) {
    out << mesh.cell_size(c) << ' ';
    write_cell_nodes(mesh, c, out);
  }
  out << "CELL_TYPES " << cells << '\n';
  for (std::size_t c = 0; c < cells; ++c) out << vtk_cell_type(mesh.cell_type(c)) << '\n';
}

template <class Value>
void write_scalars(std::ostream& out, const char* name, const char* type,
                   const std::vector<Value>& values) {
  out << "SCALARS " << name << ' ' << type << " 1\nLOOKUP_TABLE default\n";
  for (const Value& v : values) out << v << '\n';
}

void write_legacy_quality(const CellQualityData& q, std::ostream& out) {
  out << "CELL_DATA " << q.level.size() << '\n';
  write_scalars(out, "level", "int", q.level);
  write_scalars(out, "type", "int", q.type);
  write_scalars(out, "min_angle", "double", q.min_angle);
  write_scalars(out, "scaled_jacobian", "double", q.scaled_jacobian);
}

// One <DataArray>, one value per line.
template <class Value>
void write_data_array(std::ostream& out, const char* type, const char* name,
                      const std::vector<Value>& values) {
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (const Value& v : values) out << v << '\n';
  out << "        </DataArray>\n";
}

void write_vtu_cells(const Mesh& mesh, std::ostream& out) {
  out << "      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) write_cell_nodes(mesh, c, out);
  out << "        </DataArray>\n";
  // VTU offsets are where each cell ends: the mesh's offsets without the leading 0.
  const std::vector<std::uint32_t> ends(mesh.cell_offset.begin() + 1, mesh.cell_offset.end());
  write_data_array(out, "Int64", "offsets", ends);
  std::vector<int> types;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c)
    types.push_back(vtk_cell_type(mesh.cell_type(c)));
  write_data_array(out, "UInt8", "types", types);
  out << "      </Cells>\n";
}

void write_vtu_quality(const CellQualityData& q, std::ostream& out) {
  out << "      <CellData>\n";
  write_data_array(out, "Int32", "level", q.level);
  write_data_array(out, "Int32", "type", q.type);
  write_data_array(out, "Float64", "min_angle", q.min_angle);
  write_data_array(out, "Float64", "scaled_jacobian", q.scaled_jacobian);
  out << "      </CellData>\n";
}

}  // namespace

void write_vtk(const Mesh& mesh, const std::string& path, bool with_quality) {
  if (!with_quality) return write_vtk(mesh, path, nullptr);
  const CellQualityData quality = compute_cell_quality(mesh);
  write_vtk(mesh, path, &quality);
}

void write_vtk(const Mesh& mesh, const std::string& path, const CellQualityData* quality) {
  detail::require_matching_quality(mesh, quality, path);
  detail::AtomicFile file(path);
  std::ostream& out = file.stream();
  // 17 significant digits: every double reads back bit for bit.
  out << std::setprecision(17);
  out << "# vtk DataFile Version 3.0\nmixquad mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << mesh.num_nodes() << " double\n";
  write_points(mesh, out);
  write_legacy_cells(mesh, out);
  if (quality) write_legacy_quality(*quality, out);
  file.commit();
}

void write_vtu(const Mesh& mesh, const std::string& path, const CellQualityData* quality) {
  detail::require_matching_quality(mesh, quality, path);
  detail::AtomicFile file(path);
  std::ostream& out = file.stream();
  out << std::setprecision(17);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << mesh.num_nodes() << "\" NumberOfCells=\""
      << mesh.num_cells() << "\">\n"
      << "      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  write_points(mesh, out);
  out << "        </DataArray>\n      </Points>\n";
  write_vtu_cells(mesh, out);
  if (quality) write_vtu_quality(*quality, out);
  out << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  file.commit();
}

}  // namespace mixquad
