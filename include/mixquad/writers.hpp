// Mesh writers. Every writer writes to a temporary file beside the target and renames it,
// so a failed run never leaves a half-written or truncated output. docs/formats.md describes
// each layout with an example.
#pragma once

#include <string>
#include <vector>

#include "mixquad/input.hpp"
#include "mixquad/mesh.hpp"

namespace mixquad {

// The per-cell quality arrays (-q), computed once and shared by every writer that can hold
// cell data (legacy VTK, VTU, Gmsh 2.2 and 4.1). Index c is mesh cell c.
struct CellQualityData {
  std::vector<int> level;               // quadtree level of the cell's leaf
  std::vector<int> type;                // 3 triangle, 4 quad, 5 polygon (CellType)
  std::vector<double> min_angle;        // degrees
  std::vector<double> scaled_jacobian;  // see cell_scaled_jacobian
};

CellQualityData compute_cell_quality(const Mesh& mesh);

enum class MeshFormat {
  Vtk,     // legacy VTK ASCII (-v)
  Vtu,     // VTK XML unstructured grid, ASCII
  Gmsh22,  // Gmsh MSH 2.2 ASCII (-x)
  Gmsh41,  // Gmsh MSH 4.1 ASCII
  Off,     // Geomview OFF (-o)
  M3d,     // MixedQuadTree's M3D (-m)
  Mvm,     // MixedQuadTree's mixed volume mesh (-i)
  GetFem,  // GetFEM mesh file (-g)
  Medit,   // Medit / Gamma Mesh Format ASCII
};

// Every format, in the enum's order.
inline constexpr MeshFormat kMeshFormats[] = {MeshFormat::Vtk,    MeshFormat::Vtu, MeshFormat::Gmsh22,
                                              MeshFormat::Gmsh41, MeshFormat::Off, MeshFormat::M3d,
                                              MeshFormat::Mvm,    MeshFormat::GetFem, MeshFormat::Medit};

// The file name extension with its dot: ".vtk", ".vtu", ".msh" (both Gmsh versions), ".off",
// ".m3d", ".mvm", ".gmf" (GetFem, as the reference names it) and ".mesh" (Medit).
std::string format_extension(MeshFormat format);
// A short human name for messages, e.g. "Gmsh MSH 4.1".
std::string format_name(MeshFormat format);
// Whether the format can hold a cell of more than 4 nodes; the writers of the others throw
// std::runtime_error on such a mesh, before creating any file.
bool format_supports_polygons(MeshFormat format);
// Whether the format carries the CellQualityData arrays.
bool format_supports_quality(MeshFormat format);

// How a file holds its data: text, or binary (--binary; legacy VTK and VTU only).
enum class Encoding { Ascii, Binary };
bool format_supports_binary(MeshFormat format);

// Writes `mesh` at `path` in `format`. `quality` (may be null) is written by the formats that
// support it and ignored by the others. Throws std::runtime_error "cannot write PATH: reason",
// and std::invalid_argument for Encoding::Binary in a format without a binary layout.
void write_mesh(const Mesh& mesh, MeshFormat format, const std::string& path,
                const CellQualityData* quality = nullptr, Encoding encoding = Encoding::Ascii);

// Legacy VTK ASCII unstructured grid (VTK_TRIANGLE 5, VTK_QUAD 9, VTK_POLYGON 7), 17 significant
// digits. Where the mesh has regions (Mesh::has_regions), CELL_DATA array region (int: the
// label). With quality: CELL_DATA arrays level (int), type (int: 3 tri, 4 quad, 5 polygon),
// min_angle (double, degrees) and scaled_jacobian (double).
void write_vtk(const Mesh& mesh, const std::string& path, bool with_quality);
void write_vtk(const Mesh& mesh, const std::string& path, const CellQualityData* quality);
// VTK XML UnstructuredGrid, ASCII; the quality arrays as CellData.
void write_vtu(const Mesh& mesh, const std::string& path, const CellQualityData* quality);
// The same two with binary data: legacy BINARY (big-endian; CELLS and CELL_TYPES as int, the
// quality arrays as int and double SCALARS) and VTU with raw appended data (little-endian,
// header_type UInt64: each array is its byte count, then its bytes).
void write_vtk_binary(const Mesh& mesh, const std::string& path, const CellQualityData* quality);
void write_vtu_binary(const Mesh& mesh, const std::string& path, const CellQualityData* quality);
// Gmsh MSH 2.2 ASCII (triangles type 2, quads type 3; tags: physical = the region's label,
// shifted to start at 1 where a label is below 1, elementary = region + 1, and $PhysicalNames
// "region <label>", where the mesh has regions; physical 1, elementary 1 otherwise); the
// quality arrays as one $ElementData each.
void write_gmsh22(const Mesh& mesh, const std::string& path, const CellQualityData* quality);
// Gmsh MSH 4.1 ASCII: one surface entity per region where the mesh has regions (tag region + 1,
// in the physical group of its label as in 2.2; else one, tag 1), every node in surface 1's block; element tag c + 1 for cell c; the
// quality arrays as one $ElementData each.
void write_gmsh41(const Mesh& mesh, const std::string& path, const CellQualityData* quality);
// OFF: 0-based faces of any size; triangles carry the reference's green face colour.
void write_off(const Mesh& mesh, const std::string& path);
// MixedQuadTree's M3D layout ("t"/"q" elements, 0-based).
void write_m3d(const Mesh& mesh, const std::string& path);
// MixedQuadTree's MVM layout ("MIXED", "T"/"Q" elements, 0-based).
void write_mvm(const Mesh& mesh, const std::string& path);
// GetFEM mesh file (GT_PK(2,1) triangles, GT_QK(2,1) quads in GetFEM's node order).
void write_getfem(const Mesh& mesh, const std::string& path);
// Medit ASCII, MeshVersionFormatted 2 (doubles), 1-based; each element's reference is its
// region label where the mesh has regions, else its quadtree level. Triangles are listed
// before quads.
void write_medit(const Mesh& mesh, const std::string& path);

// SVG picture: elements filled by type (quads, triangles, polygons), or by region label and
// type where the mesh has regions; thin element edges, the input loops drawn on top. `input`
// may be null.
void write_svg(const Mesh& mesh, const InputPolylines* input, const std::string& path);

namespace detail {
// Shared by the writers: throw std::runtime_error "cannot write PATH: ..." when the mesh has
// a polygon and the format cannot hold one, or when `quality` does not match the mesh.
void require_no_polygons(const Mesh& mesh, MeshFormat format, const std::string& path);
void require_matching_quality(const Mesh& mesh, const CellQualityData* quality,
                              const std::string& path);
}  // namespace detail

}  // namespace mixquad
