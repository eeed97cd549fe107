// The fitted mesh against its domain (check_fitted_mesh).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "core/measures.hpp"
#include "geometry/geometry.hpp"
#include "mesh/mesh_edges.hpp"
#include "mixquad/mesh_check.hpp"
#include "mesh/domain_check.hpp"
#include "mixquad/quality.hpp"

namespace mixquad {

namespace {

constexpr double kMaxAreaTolerance = 1e-3;

// Loops formed by the boundary edges (union-find over their nodes), and the nodes that do not
// have exactly two boundary edges.
void boundary_loops(const Mesh& m, const std::vector<std::array<std::uint32_t, 2>>& edges, MeshCheckReport& r) {
  std::vector<std::uint32_t> degree(m.num_nodes(), 0), parent(m.num_nodes());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& [a, c] : edges) {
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

// Whether a boundary segment passes within `tolerance` of p (a query of the segments near a
// box that small, cheaper than a nearest-segment search).
bool near_polyline(const Geometry& g, const Point2& p, double tolerance, std::vector<std::uint32_t>& near) {
  near.clear();
  g.segments_near_box(Box{p.x - tolerance, p.y - tolerance, p.x + tolerance, p.y + tolerance}, near);
  const Boundary& b = g.boundary();
  for (const std::uint32_t s : near)
    if (distance_to_segment(p, b.points[s], b.points[b.next[s]]) <= tolerance) return true;
  return false;
}

}  // namespace

MeshCheckReport check_fitted_mesh(const Mesh& mesh, const Geometry& g) {
  const Boundary& b = g.boundary();
  std::vector<std::array<std::uint32_t, 2>> edges;
  MeshCheckReport r = check_mesh(mesh, length_tolerance(b), edges);
  r.input_loops = b.num_loops();
  boundary_loops(mesh, edges, r);

  // Boundary nodes within a few rounding errors of the polyline (they are constructed on it).
  const double diag = std::hypot(b.xmax - b.xmin, b.ymax - b.ymin);
  const double tolerance = std::max(1e-10 * diag, 16 * std::numeric_limits<double>::epsilon() * b.largest_coordinate());
  std::vector<char> on_boundary(mesh.num_nodes(), 0);
  for (const auto& [a, c] : edges) on_boundary[a] = on_boundary[c] = 1;
  std::vector<std::uint32_t> near;
  for (std::uint32_t n = 0; n < mesh.num_nodes(); ++n)
    if (on_boundary[n] && !near_polyline(g, Point2{mesh.xy[2 * n], mesh.xy[2 * n + 1]}, tolerance, near))
      ++r.nodes_off_boundary;

  // Every feature vertex must be a node, exactly: the few features are sorted and each node
  // looked up among them (no sort of the whole mesh's nodes).
  std::vector<std::pair<double, double>> features;
  for (std::size_t v = 0; v < b.points.size(); ++v)
    if (b.is_feature[v]) features.emplace_back(b.points[v].x, b.points[v].y);
  std::sort(features.begin(), features.end());
  features.erase(std::unique(features.begin(), features.end()), features.end());
  std::vector<char> found(features.size(), 0);
  for (std::size_t n = 0; n < mesh.num_nodes(); ++n) {
    const auto at = std::lower_bound(features.begin(), features.end(), std::make_pair(mesh.xy[2 * n], mesh.xy[2 * n + 1]));
    if (at != features.end() && *at == std::make_pair(mesh.xy[2 * n], mesh.xy[2 * n + 1])) found[at - features.begin()] = 1;
  }
  r.missing_features = static_cast<std::size_t>(std::count(found.begin(), found.end(), 0));

  double area = 0;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    area += cell_signed_area(mesh, c);
    Point2 centroid{0, 0};
    const std::size_t k = mesh.cell_size(c);
    for (std::size_t i = 0; i < k; ++i) {
      centroid.x += mesh.xy[2 * mesh.cell_begin(c)[i]] / double(k);
      centroid.y += mesh.xy[2 * mesh.cell_begin(c)[i] + 1] / double(k);
    }
    // Only cells at the boundary can lie outside: with the boundary closed, on the polyline
    // and one loop per input loop, and the area right, a cell away from it that lay outside
    // would bring boundary edges of its own, and one covering a hole would close that hole's
    // loop into interior edges.
    bool at_boundary = false;
    for (std::size_t i = 0; i < k && !at_boundary; ++i) at_boundary = on_boundary[mesh.cell_begin(c)[i]];
    if (at_boundary && (g.on_boundary(centroid) || !g.contains(centroid))) ++r.cells_outside;
  }
  r.area_error = std::abs(area - b.area) / b.area;
  double perimeter = 0;
  for (std::uint32_t s = 0; s < b.num_segments(); ++s)
    perimeter += std::hypot(b.points[b.next[s]].x - b.points[s].x, b.points[b.next[s]].y - b.points[s].y);
  // Never above a thousandth (meshcheck.py's coverage tolerance): a shape so few ulps wide that
  // rounding its boundary nodes moves more area is refused rather than meshed that loosely.
  r.area_tolerance = std::clamp(perimeter * tolerance / b.area, r.area_tolerance, kMaxAreaTolerance);
  return r;
}

}  // namespace mixquad
