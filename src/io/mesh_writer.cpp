// The format table, the write_mesh dispatch, and what the writers share: the -q arrays and
// the checks made before any file is created.
#include <stdexcept>
#include <string>

#include "mixquad/quality.hpp"
#include "mixquad/writers.hpp"

namespace mixquad {

CellQualityData compute_cell_quality(const Mesh& mesh) {
  const std::size_t cells = mesh.num_cells();
  CellQualityData q;
  q.level.reserve(cells);
  q.type.reserve(cells);
  q.min_angle.reserve(cells);
  q.scaled_jacobian.reserve(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    q.level.push_back(mesh.cell_level[c]);
    q.type.push_back(static_cast<int>(mesh.cell_type(c)));
    q.min_angle.push_back(cell_min_angle_deg(mesh, c));
    q.scaled_jacobian.push_back(cell_scaled_jacobian(mesh, c));
  }
  return q;
}

std::string format_extension(MeshFormat format) {
  switch (format) {
    case MeshFormat::Vtk: return ".vtk";
    case MeshFormat::Vtu: return ".vtu";
    case MeshFormat::Gmsh22:
    case MeshFormat::Gmsh41: return ".msh";
    case MeshFormat::Off: return ".off";
    case MeshFormat::M3d: return ".m3d";
    case MeshFormat::Mvm: return ".mvm";
    case MeshFormat::GetFem: return ".gmf";
    case MeshFormat::Medit: return ".mesh";
  }
  throw std::invalid_argument("format_extension: unknown MeshFormat");
}

std::string format_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::Vtk: return "legacy VTK";
    case MeshFormat::Vtu: return "VTK XML (VTU)";
    case MeshFormat::Gmsh22: return "Gmsh MSH 2.2";
    case MeshFormat::Gmsh41: return "Gmsh MSH 4.1";
    case MeshFormat::Off: return "OFF";
    case MeshFormat::M3d: return "M3D";
    case MeshFormat::Mvm: return "MVM";
    case MeshFormat::GetFem: return "GetFEM";
    case MeshFormat::Medit: return "Medit";
  }
  throw std::invalid_argument("format_name: unknown MeshFormat");
}

bool format_supports_polygons(MeshFormat format) {
  return format == MeshFormat::Vtk || format == MeshFormat::Vtu || format == MeshFormat::Off;
}

bool format_supports_quality(MeshFormat format) {
  return format == MeshFormat::Vtk || format == MeshFormat::Vtu || format == MeshFormat::Gmsh22 ||
         format == MeshFormat::Gmsh41;
}

bool format_supports_binary(MeshFormat format) { return format == MeshFormat::Vtk || format == MeshFormat::Vtu; }

void write_mesh(const Mesh& mesh, MeshFormat format, const std::string& path,
                const CellQualityData* quality, Encoding encoding) {
  const bool binary = encoding == Encoding::Binary;
  if (binary && !format_supports_binary(format))
    throw std::invalid_argument("cannot write " + path + ": the " + format_name(format) + " writer has no binary layout");
  switch (format) {
    case MeshFormat::Vtk: return binary ? write_vtk_binary(mesh, path, quality) : write_vtk(mesh, path, quality);
    case MeshFormat::Vtu: return binary ? write_vtu_binary(mesh, path, quality) : write_vtu(mesh, path, quality);
    case MeshFormat::Gmsh22: return write_gmsh22(mesh, path, quality);
    case MeshFormat::Gmsh41: return write_gmsh41(mesh, path, quality);
    case MeshFormat::Off: return write_off(mesh, path);
    case MeshFormat::M3d: return write_m3d(mesh, path);
    case MeshFormat::Mvm: return write_mvm(mesh, path);
    case MeshFormat::GetFem: return write_getfem(mesh, path);
    case MeshFormat::Medit: return write_medit(mesh, path);
  }
  throw std::invalid_argument("write_mesh: unknown MeshFormat");
}

namespace detail {

void require_no_polygons(const Mesh& mesh, MeshFormat format, const std::string& path) {
  if (format_supports_polygons(format)) return;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    if (mesh.cell_type(c) != CellType::Polygon) continue;
    throw std::runtime_error("cannot write " + path + ": the " + format_name(format) +
                             " format has no polygon element, and cell " + std::to_string(c) +
                             " has " + std::to_string(mesh.cell_size(c)) + " nodes");
  }
}

// A mismatch is a caller's bug, not a bad input: hence invalid_argument.
void require_matching_quality(const Mesh& mesh, const CellQualityData* quality,
                              const std::string& path) {
  if (!quality) return;
  const std::size_t cells = mesh.num_cells();
  if (quality->level.size() == cells && quality->type.size() == cells &&
      quality->min_angle.size() == cells && quality->scaled_jacobian.size() == cells)
    return;
  throw std::invalid_argument("cannot write " + path +
                              ": the quality arrays do not have one value per cell (" +
                              std::to_string(cells) + " cells)");
}

}  // namespace detail
}  // namespace mixquad
