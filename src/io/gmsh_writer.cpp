// Gmsh MSH ASCII writers, versions 2.2 and 4.1. Node tags are node index + 1 and element tags
// cell index + 1 in both, so $ElementData rows name the same cells in either version.
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "output_file.hpp"
#include "mixquad/writers.hpp"

namespace mixquad {
namespace {

// Where the mesh has regions (a label other than 0), each region is a surface (elementary
// entity region + 1) in the physical group of its label. Group tags must be positive: they are
// the labels where every label is, and otherwise the labels shifted to start at 1;
// $PhysicalNames names each group "region <label>". A mesh without labels is one surface in
// group 1, with no names.
int surface_tag(std::uint32_t surface) { return static_cast<int>(surface) + 1; }

struct PhysicalGroups {
  bool named = false;                 // the mesh has regions: surfaces per region, names
  int shift = 0;                      // group tag = label + shift
  std::vector<std::int32_t> labels;   // distinct, sorted
  int tag(std::int32_t label) const { return label + shift; }
  std::uint32_t num_surfaces(const Mesh& mesh) const { return named ? static_cast<std::uint32_t>(mesh.num_regions()) : 1; }
  std::uint32_t surface(const Mesh& mesh, std::size_t c) const { return named ? mesh.cell_region[c] : 0; }
};

PhysicalGroups physical_groups(const Mesh& mesh) {
  PhysicalGroups groups;
  groups.named = mesh.has_regions();
  groups.labels = mesh.distinct_labels();
  groups.shift = groups.labels.front() >= 1 ? 0 : 1 - groups.labels.front();
  return groups;
}

void write_physical_names(const PhysicalGroups& groups, detail::OutputFile& out) {
  if (!groups.named) return;
  out << "$PhysicalNames\n" << groups.labels.size() << '\n';
  for (const std::int32_t label : groups.labels) out << "2 " << groups.tag(label) << " \"region " << label << "\"\n";
  out << "$EndPhysicalNames\n";
}

// Gmsh element types: 2 is the 3-node triangle, 3 the 4-node quadrangle.
int gmsh_element_type(CellType type) { return type == CellType::Triangle ? 2 : 3; }

void write_header(detail::OutputFile& out, const char* version) {
  out << "$MeshFormat\n" << version << " 0 8\n$EndMeshFormat\n";
}

void write_coordinates(const Mesh& mesh, std::size_t i, detail::OutputFile& out) {
  out << mesh.xy[2 * i] << ' ' << mesh.xy[2 * i + 1] << " 0\n";
}

void write_element_nodes(const Mesh& mesh, std::size_t c, detail::OutputFile& out) {
  for (std::size_t k = 0; k < mesh.cell_size(c); ++k) out << ' ' << mesh.cell_begin(c)[k] + 1;
  out << '\n';
}

// One $ElementData section: a scalar view named `name` at time 0, time step 0, one row per cell
// of `order` (cell indices). Gmsh matches rows to elements by tag, but meshio by position, so
// `order` is the order of the $Elements section.
template <class Value>
void write_element_data(detail::OutputFile& out, const char* name, const std::vector<Value>& values,
                        const std::vector<std::size_t>& order) {
  out << "$ElementData\n1\n\"" << name << "\"\n1\n0\n3\n0\n1\n" << order.size() << '\n';
  for (std::size_t c : order) out << c + 1 << ' ' << values[c] << '\n';
  out << "$EndElementData\n";
}

void write_quality(const CellQualityData& q, const std::vector<std::size_t>& order,
                   detail::OutputFile& out) {
  write_element_data(out, "level", q.level, order);
  write_element_data(out, "type", q.type, order);
  write_element_data(out, "min_angle", q.min_angle, order);
  write_element_data(out, "scaled_jacobian", q.scaled_jacobian, order);
}

void write_entities(const Mesh& mesh, const PhysicalGroups& groups, detail::OutputFile& out) {
  double lo[2] = {0.0, 0.0}, hi[2] = {0.0, 0.0};
  if (mesh.num_nodes() > 0) {
    for (int d = 0; d < 2; ++d) lo[d] = hi[d] = mesh.xy[d];
    for (std::size_t i = 0; i < mesh.xy.size(); ++i) {
      lo[i % 2] = std::min(lo[i % 2], mesh.xy[i]);
      hi[i % 2] = std::max(hi[i % 2], mesh.xy[i]);
    }
  }
  // No points, curves or volumes; one surface per region, each with the mesh's bounding box,
  // its physical tag and no bounding curves.
  out << "$Entities\n0 0 " << groups.num_surfaces(mesh) << " 0\n";
  for (std::uint32_t r = 0; r < groups.num_surfaces(mesh); ++r)
    out << surface_tag(r) << ' ' << lo[0] << ' ' << lo[1] << " 0 " << hi[0] << ' ' << hi[1] << " 0 1 "
        << groups.tag(mesh.region_label[r]) << " 0\n";
  out << "$EndEntities\n";
}

// One block on the surface: all node tags, then all coordinates.
void write_nodes41(const Mesh& mesh, detail::OutputFile& out) {
  const std::size_t n = mesh.num_nodes();
  out << "$Nodes\n";
  if (n == 0) {
    out << "0 0 0 0\n$EndNodes\n";
    return;
  }
  // Every node in the first surface's block: elements refer to nodes by tag, whatever block
  // holds them.
  out << "1 " << n << " 1 " << n << '\n' << "2 " << surface_tag(0) << " 0 " << n << '\n';
  for (std::size_t i = 0; i < n; ++i) out << i + 1 << '\n';
  for (std::size_t i = 0; i < n; ++i) write_coordinates(mesh, i, out);
  out << "$EndNodes\n";
}

// One block per region and element type present (a block holds one type of one surface),
// triangles first in each region; returns the cells in the order written.
std::vector<std::size_t> write_elements41(const Mesh& mesh, const PhysicalGroups& groups, detail::OutputFile& out) {
  std::vector<std::vector<std::size_t>> blocks(2 * groups.num_surfaces(mesh));
  for (std::size_t c = 0; c < mesh.num_cells(); ++c)
    blocks[2 * groups.surface(mesh, c) + (mesh.cell_type(c) == CellType::Triangle ? 0 : 1)].push_back(c);
  const auto written = static_cast<std::size_t>(
      std::count_if(blocks.begin(), blocks.end(), [](const std::vector<std::size_t>& b) { return !b.empty(); }));
  const std::size_t m = mesh.num_cells();
  out << "$Elements\n" << written << ' ' << m << ' ' << (m ? 1 : 0) << ' ' << m << '\n';
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const std::vector<std::size_t>& cells = blocks[k];
    if (cells.empty()) continue;
    out << "2 " << surface_tag(static_cast<std::uint32_t>(k / 2)) << ' ' << gmsh_element_type(mesh.cell_type(cells[0]))
        << ' ' << cells.size() << '\n';
    for (std::size_t c : cells) {
      out << c + 1;
      write_element_nodes(mesh, c, out);
    }
    order.insert(order.end(), cells.begin(), cells.end());
  }
  out << "$EndElements\n";
  return order;
}

}  // namespace

void write_gmsh22(const Mesh& mesh, const std::string& path, const CellQualityData* quality) {
  detail::require_no_polygons(mesh, MeshFormat::Gmsh22, path);
  detail::require_matching_quality(mesh, quality, path);
  detail::OutputFile out(path);
  write_header(out, "2.2");
  const PhysicalGroups groups = physical_groups(mesh);
  write_physical_names(groups, out);
  out << "$Nodes\n" << mesh.num_nodes() << '\n';
  for (std::size_t i = 0; i < mesh.num_nodes(); ++i) {
    out << i + 1 << ' ';
    write_coordinates(mesh, i, out);
  }
  out << "$EndNodes\n$Elements\n" << mesh.num_cells() << '\n';
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    // tag, type, 2 tags (physical, elementary), nodes
    out << c + 1 << ' ' << gmsh_element_type(mesh.cell_type(c)) << " 2 " << groups.tag(mesh.cell_label(c)) << ' '
        << surface_tag(groups.surface(mesh, c));
    write_element_nodes(mesh, c, out);
  }
  out << "$EndElements\n";
  if (quality) {
    std::vector<std::size_t> order(mesh.num_cells());
    std::iota(order.begin(), order.end(), std::size_t{0});
    write_quality(*quality, order, out);
  }
  out.commit();
}

void write_gmsh41(const Mesh& mesh, const std::string& path, const CellQualityData* quality) {
  detail::require_no_polygons(mesh, MeshFormat::Gmsh41, path);
  detail::require_matching_quality(mesh, quality, path);
  detail::OutputFile out(path);
  write_header(out, "4.1");
  const PhysicalGroups groups = physical_groups(mesh);
  write_physical_names(groups, out);
  write_entities(mesh, groups, out);
  write_nodes41(mesh, out);
  const std::vector<std::size_t> order = write_elements41(mesh, groups, out);
  if (quality) write_quality(*quality, order, out);
  out.commit();
}

}  // namespace mixquad
