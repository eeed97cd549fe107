// The fitted mesh against its domain (check_fitted_mesh).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "geometry/geometry.hpp"
#include "mixquad/mesh_check.hpp"
#include "mixquad/mixquad.hpp"

namespace mixquad {

namespace {

struct BoundaryEdges {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // directed as in their cell
};

BoundaryEdges boundary_edges(const Mesh& m) {
  std::vector<std::pair<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>>> all;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const std::uint32_t* n = m.cell_begin(c);
    const std::size_t k = m.cell_size(c);
    for (std::size_t i = 0; i < k; ++i) {
      const std::uint32_t a = n[i], b = n[(i + 1) % k];
      all.push_back({(std::uint64_t{std::min(a, b)} << 32) | std::max(a, b), {a, b}});
    }
  }
  std::sort(all.begin(), all.end());
  BoundaryEdges out;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i + 1;
    while (j < all.size() && all[j].first == all[i].first) ++j;
    if (j == i + 1) out.edges.push_back(all[i].second);
    i = j;
  }
  return out;
}

// Loops formed by the boundary edges (union-find over their nodes), and the nodes that do not
// have exactly two boundary edges.
void boundary_loops(const Mesh& m, const BoundaryEdges& b, MeshCheckReport& r) {
  std::vector<std::uint32_t> degree(m.num_nodes(), 0), parent(m.num_nodes());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& [a, c] : b.edges) {
    ++degree[a];
    ++degree[c];
    parent[find(a)] = find(c);
  }
  for (std::uint32_t n = 0; n < m.num_nodes(); ++n) {
    if (degree[n] == 0) continue;
    if (degree[n] != 2) ++r.open_boundary_nodes;
    if (find(n) == n) ++r.boundary_loops;
  }
}

}  // namespace

MeshCheckReport check_fitted_mesh(const Mesh& mesh, const Domain& domain) {
  const Geometry& g = domain.geometry();
  const Boundary& b = g.boundary();
  MeshCheckReport r = check_mesh(mesh, length_tolerance(b));
  r.input_loops = b.num_loops();
  const BoundaryEdges edges = boundary_edges(mesh);
  boundary_loops(mesh, edges, r);

  // Boundary nodes within a few rounding errors of the polyline (they are constructed on it).
  const double diag = std::hypot(b.xmax - b.xmin, b.ymax - b.ymin);
  const double largest = std::max({std::abs(b.xmin), std::abs(b.xmax), std::abs(b.ymin), std::abs(b.ymax)});
  const double tolerance = std::max(1e-10 * diag, 16 * std::numeric_limits<double>::epsilon() * largest);
  std::vector<char> on_boundary(mesh.num_nodes(), 0);
  for (const auto& [a, c] : edges.edges) on_boundary[a] = on_boundary[c] = 1;
  for (std::uint32_t n = 0; n < mesh.num_nodes(); ++n)
    if (on_boundary[n] && g.closest_point(Point2{mesh.xy[2 * n], mesh.xy[2 * n + 1]}).distance > tolerance)
      ++r.nodes_off_boundary;

  std::vector<std::pair<double, double>> nodes(mesh.num_nodes());
  for (std::size_t n = 0; n < nodes.size(); ++n) nodes[n] = {mesh.xy[2 * n], mesh.xy[2 * n + 1]};
  std::sort(nodes.begin(), nodes.end());
  for (std::size_t v = 0; v < b.points.size(); ++v)
    if (b.is_feature[v] && !std::binary_search(nodes.begin(), nodes.end(), std::make_pair(b.points[v].x, b.points[v].y)))
      ++r.missing_features;

  double area = 0;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    area += cell_signed_area(mesh, c);
    Point2 centroid{0, 0};
    const std::size_t k = mesh.cell_size(c);
    for (std::size_t i = 0; i < k; ++i) {
      centroid.x += mesh.xy[2 * mesh.cell_begin(c)[i]] / double(k);
      centroid.y += mesh.xy[2 * mesh.cell_begin(c)[i] + 1] / double(k);
    }
    if (g.on_boundary(centroid) || !g.contains(centroid)) ++r.cells_outside;
  }
  r.area_error = std::abs(area - b.area) / b.area;
  double perimeter = 0;
  for (std::uint32_t s = 0; s < b.num_segments(); ++s)
    perimeter += std::hypot(b.points[b.next[s]].x - b.points[s].x, b.points[b.next[s]].y - b.points[s].y);
  r.area_tolerance = std::max(r.area_tolerance, perimeter * tolerance / b.area);
  return r;
}

}  // namespace mixquad
