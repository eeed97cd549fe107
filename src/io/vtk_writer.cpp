// VTK writers: legacy (.vtk) and XML UnstructuredGrid (.vtu), each in ASCII or binary
// (--binary): legacy BINARY data is big-endian, as that format requires; VTU binary is raw
// appended data, little-endian, with UInt64 block headers. Binary and ASCII files hold the
// same arrays, so a reader sees the same mesh and cell data.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "output_file.hpp"
#include "mixquad/writers.hpp"

namespace mixquad {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "the binary writers write host-order bytes as VTU's little-endian data");

// VTK_TRIANGLE 5, VTK_QUAD 9, VTK_POLYGON 7.
int vtk_cell_type(CellType type) {
  return type == CellType::Triangle ? 5 : type == CellType::Quad ? 9 : 7;
}

void write_points(const Mesh& mesh, detail::OutputFile& out) {
  for (std::size_t i = 0; i < mesh.num_nodes(); ++i) {
    out << mesh.xy[2 * i] << ' ' << mesh.xy[2 * i + 1] << " 0\n";
  }
}

void write_cell_nodes(const Mesh& mesh, std::size_t c, detail::OutputFile& out) {
  for (std::size_t k = 0; k < mesh.cell_size(c); ++k)
    out << (k ? " " : "") << mesh.cell_begin(c)[k];
  out << '\n';
}

void write_legacy_cells(const Mesh& mesh, detail::OutputFile& out) {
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
void write_scalars(detail::OutputFile& out, const char* name, const char* type,
                   const std::vector<Value>& values) {
  out << "SCALARS " << name << ' ' << type << " 1\nLOOKUP_TABLE default\n";
  for (const Value& v : values) out << v << '\n';
}

// The cell data: the region labels where the mesh has regions, the quality arrays with -q.
bool has_cell_data(const Mesh& mesh, const CellQualityData* quality) { return quality || mesh.has_regions(); }

void write_legacy_cell_data(const Mesh& mesh, const CellQualityData* quality, detail::OutputFile& out) {
  if (!has_cell_data(mesh, quality)) return;
  out << "CELL_DATA " << mesh.num_cells() << '\n';
  if (mesh.has_regions()) write_scalars(out, "region", "int", mesh.cell_labels());
  if (!quality) return;
  const CellQualityData& q = *quality;
  write_scalars(out, "level", "int", q.level);
  write_scalars(out, "type", "int", q.type);
  write_scalars(out, "min_angle", "double", q.min_angle);
  write_scalars(out, "scaled_jacobian", "double", q.scaled_jacobian);
}

// One <DataArray>, one value per line.
template <class Value>
void write_data_array(detail::OutputFile& out, const char* type, const char* name,
                      const std::vector<Value>& values) {
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (const Value& v : values) out << v << '\n';
  out << "        </DataArray>\n";
}

void write_vtu_cells(const Mesh& mesh, detail::OutputFile& out) {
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

void write_vtu_cell_data(const Mesh& mesh, const CellQualityData* quality, detail::OutputFile& out) {
  if (!has_cell_data(mesh, quality)) return;
  out << "      <CellData>\n";
  if (mesh.has_regions()) write_data_array(out, "Int32", "region", mesh.cell_labels());
  if (quality) {
    write_data_array(out, "Int32", "level", quality->level);
    write_data_array(out, "Int32", "type", quality->type);
    write_data_array(out, "Float64", "min_angle", quality->min_angle);
    write_data_array(out, "Float64", "scaled_jacobian", quality->scaled_jacobian);
  }
  out << "      </CellData>\n";
}

// One array of a VTK file: its name, VTK type name, component count and bytes (host order).
struct VtkArray {
  std::string name;
  const char* vtu_type;     // "Float64", "Int64", ...
  const char* legacy_type;  // "double", "int", ... (legacy files)
  int components = 1;
  std::size_t value_size = 0;
  std::vector<unsigned char> bytes;
};

template <class T>
VtkArray make_array(std::string name, const char* vtu_type, const char* legacy_type, int components,
                    const std::vector<T>& values) {
  VtkArray a{std::move(name), vtu_type, legacy_type, components, sizeof(T), {}};
  a.bytes.resize(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(a.bytes.data(), values.data(), a.bytes.size());
  return a;
}

VtkArray points_array(const Mesh& mesh) {
  std::vector<double> xyz(3 * mesh.num_nodes(), 0.0);
  for (std::size_t i = 0; i < mesh.num_nodes(); ++i) {
    xyz[3 * i] = mesh.xy[2 * i];
    xyz[3 * i + 1] = mesh.xy[2 * i + 1];
  }
  return make_array("Points", "Float64", "double", 3, xyz);
}

std::vector<std::uint8_t> cell_types(const Mesh& mesh) {
  std::vector<std::uint8_t> types(mesh.num_cells());
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) types[c] = static_cast<std::uint8_t>(vtk_cell_type(mesh.cell_type(c)));
  return types;
}

std::vector<VtkArray> cell_data_arrays(const Mesh& mesh, const CellQualityData* quality) {
  std::vector<VtkArray> arrays;
  if (mesh.has_regions()) arrays.push_back(make_array("region", "Int32", "int", 1, mesh.cell_labels()));
  if (!quality) return arrays;
  const CellQualityData& q = *quality;
  const std::vector<std::int32_t> level(q.level.begin(), q.level.end());
  const std::vector<std::int32_t> type(q.type.begin(), q.type.end());
  arrays.push_back(make_array("level", "Int32", "int", 1, level));
  arrays.push_back(make_array("type", "Int32", "int", 1, type));
  arrays.push_back(make_array("min_angle", "Float64", "double", 1, q.min_angle));
  arrays.push_back(make_array("scaled_jacobian", "Float64", "double", 1, q.scaled_jacobian));
  return arrays;
}

// Legacy binary data is big-endian: each value's bytes reversed (this host is little-endian).
void write_big_endian(const VtkArray& a, detail::OutputFile& out) {
  std::vector<unsigned char> swapped(a.bytes.size());
  for (std::size_t start = 0; start < a.bytes.size(); start += a.value_size)
    for (std::size_t k = 0; k < a.value_size; ++k) swapped[start + k] = a.bytes[start + a.value_size - 1 - k];
  out.bytes(swapped.data(), swapped.size());
  out << '\n';
}

}  // namespace

void write_vtk(const Mesh& mesh, const std::string& path, bool with_quality) {
  if (!with_quality) return write_vtk(mesh, path, nullptr);
  const CellQualityData quality = compute_cell_quality(mesh);
  write_vtk(mesh, path, &quality);
}

void write_vtk(const Mesh& mesh, const std::string& path, const CellQualityData* quality) {
  detail::require_matching_quality(mesh, quality, path);
  detail::OutputFile out(path);
  out << "# vtk DataFile Version 3.0\nmixquad mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << mesh.num_nodes() << " double\n";
  write_points(mesh, out);
  write_legacy_cells(mesh, out);
  write_legacy_cell_data(mesh, quality, out);
  out.commit();
}

void write_vtu(const Mesh& mesh, const std::string& path, const CellQualityData* quality) {
  detail::require_matching_quality(mesh, quality, path);
  detail::OutputFile out(path);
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
  write_vtu_cell_data(mesh, quality, out);
  out << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  out.commit();
}

void write_vtk_binary(const Mesh& mesh, const std::string& path, const CellQualityData* quality) {
  detail::require_matching_quality(mesh, quality, path);
  detail::OutputFile out(path);
  out << "# vtk DataFile Version 3.0\nmixquad mesh\nBINARY\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << mesh.num_nodes() << " double\n";
  write_big_endian(points_array(mesh), out);
  // CELLS: per cell its node count, then its nodes, as 32-bit integers.
  std::vector<std::int32_t> cells;
  cells.reserve(mesh.num_cells() + mesh.cell_node.size());
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    cells.push_back(static_cast<std::int32_t>(mesh.cell_size(c)));
    cells.insert(cells.end(), mesh.cell_begin(c), mesh.cell_begin(c) + mesh.cell_size(c));
  }
  out << "CELLS " << mesh.num_cells() << ' ' << cells.size() << '\n';
  write_big_endian(make_array("cells", "Int32", "int", 1, cells), out);
  const std::vector<std::uint8_t> types = cell_types(mesh);
  out << "CELL_TYPES " << mesh.num_cells() << '\n';
  write_big_endian(make_array("types", "Int32", "int", 1, std::vector<std::int32_t>(types.begin(), types.end())), out);
  if (has_cell_data(mesh, quality)) {
    out << "CELL_DATA " << mesh.num_cells() << '\n';
    for (const VtkArray& a : cell_data_arrays(mesh, quality)) {
      out << "SCALARS " << a.name << ' ' << a.legacy_type << " 1\nLOOKUP_TABLE default\n";
      write_big_endian(a, out);
    }
  }
  out.commit();
}

void write_vtu_binary(const Mesh& mesh, const std::string& path, const CellQualityData* quality) {
  detail::require_matching_quality(mesh, quality, path);
  const std::vector<std::int64_t> connectivity(mesh.cell_node.begin(), mesh.cell_node.end());
  const std::vector<std::int64_t> offsets(mesh.cell_offset.begin() + 1, mesh.cell_offset.end());
  std::vector<VtkArray> arrays;
  arrays.push_back(points_array(mesh));
  arrays.push_back(make_array("connectivity", "Int64", "", 1, connectivity));
  arrays.push_back(make_array("offsets", "Int64", "", 1, offsets));
  arrays.push_back(make_array("types", "UInt8", "", 1, cell_types(mesh)));
  for (VtkArray& a : cell_data_arrays(mesh, quality)) arrays.push_back(std::move(a));

  detail::OutputFile out(path);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << mesh.num_nodes() << "\" NumberOfCells=\"" << mesh.num_cells() << "\">\n";
  // Each array is a UInt64 byte count followed by its bytes, at `offset` past the '_'.
  std::uint64_t offset = 0;
  auto declare = [&](const VtkArray& a) {
    out << "        <DataArray type=\"" << a.vtu_type << "\" Name=\"" << a.name << "\"";
    if (a.components > 1) out << " NumberOfComponents=\"" << a.components << "\"";
    out << " format=\"appended\" offset=\"" << offset << "\"/>\n";
    offset += sizeof(std::uint64_t) + a.bytes.size();
  };
  out << "      <Points>\n";
  declare(arrays[0]);
  out << "      </Points>\n      <Cells>\n";
  for (std::size_t k = 1; k < 4; ++k) declare(arrays[k]);
  out << "      </Cells>\n";
  if (has_cell_data(mesh, quality)) {
    out << "      <CellData>\n";
    for (std::size_t k = 4; k < arrays.size(); ++k) declare(arrays[k]);
    out << "      </CellData>\n";
  }
  out << "    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
  for (const VtkArray& a : arrays) {
    const std::uint64_t size = a.bytes.size();
    out.bytes(&size, sizeof size);
    out.bytes(a.bytes.data(), a.bytes.size());
  }
  out << "\n  </AppendedData>\n</VTKFile>\n";
  out.commit();
}

}  // namespace mixquad
