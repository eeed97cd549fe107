#include "boundary/core_cells.hpp"

#include <algorithm>
#include <cmath>

#include "core/measures.hpp"

namespace mixquad {

namespace {

constexpr double kFar = std::numeric_limits<double>::infinity();

// Whether node n, lying on the boundary, stands nearer than `snap` to an end of its segment
// without being it: a core cell with that node would leave the band a corner, the node a hair
// from it and a sliver between (a lattice line 6e-6 from a corner at y = 85.9).
bool crowds_a_vertex(const Geometry& g, const Mesh& m, std::uint32_t n, const NodeInfo& info, double snap) {
  const Boundary& b = g.boundary();
  const Point2 p = node_point(m, n);
  for (const std::uint32_t v : {info.nearest.segment, b.next[info.nearest.segment]}) {
    const double d = distance(p, b.points[v]);
    if (d > 0 && d < snap) return true;
  }
  return false;
}

bool is_core_cell(const Mesh& m, std::size_t c, const Quadtree& tree, const Geometry& g,
                  const std::vector<NodeInfo>& nodes, double margin, double snap) {
  const std::uint32_t leaf = m.cell_leaf[c];
  const double keep = margin * leaf_side(tree, leaf);
  const std::uint32_t* n = m.cell_begin(c);
  const int size = static_cast<int>(m.cell_size(c));
  bool any_inside = false, all_far = true;
  for (int k = 0; k < size; ++k) {
    const NodeInfo& i = nodes[n[k]];
    if (i.status == NodeStatus::Outside) return false;
    if (i.status == NodeStatus::OnBoundary && crowds_a_vertex(g, m, n[k], i, snap * leaf_side(tree, leaf)))
      return false;
    if (i.status == NodeStatus::Inside) {
      if (i.distance < keep) return false;
      any_inside = true;
    }
    all_far = all_far && std::isinf(i.distance);
  }
  // Far nodes are surrounded by uncrossed leaves: nothing of the boundary can reach the cell.
  if (all_far) return true;
  Point2 poly[4];
  Box box{kFar, kFar, -kFar, -kFar};
  Point2 centroid{0, 0};
  for (int k = 0; k < size; ++k) {
    poly[k] = node_point(m, n[k]);
    box = Box{std::min(box.xmin, poly[k].x), std::min(box.ymin, poly[k].y), std::max(box.xmax, poly[k].x),
              std::max(box.ymax, poly[k].y)};
    centroid.x += poly[k].x / size;
    centroid.y += poly[k].y / size;
  }
  std::vector<std::uint32_t> near;
  g.segments_near_box(box, near);
  if (g.meets_convex_polygon(poly, size, near.data(), near.data() + near.size())) return false;
  // Untouched, so wholly inside or wholly outside; with every node on the boundary, the leaf
  // tells (an inside leaf's cells are inside), else ask.
  return any_inside || tree.leaves[leaf].location == Location::Inside || g.contains(centroid);
}

}  // namespace

double leaf_side(const Quadtree& tree, std::uint32_t leaf) {
  return std::ldexp(tree.lattice.root_size, -tree.leaves[leaf].level);
}

double local_cell_size(const Quadtree& tree, const Point2& p) {
  std::int64_t lx, ly;
  tree.lattice_cell_of(p, lx, ly);
  double h = kFar;
  for (int k = 0; k < 4; ++k) {
    const std::int64_t leaf = tree.find_leaf(lx - (k & 1), ly - (k >> 1));
    if (leaf >= 0) h = std::min(h, leaf_side(tree, static_cast<std::uint32_t>(leaf)));
  }
  return std::isfinite(h) ? h : std::ldexp(tree.lattice.root_size, -tree.max_level());
}

std::vector<NodeInfo> classify_nodes(const ConformingMesh& cm, const Quadtree& tree, const Geometry& g) {
  std::vector<NodeInfo> info(cm.mesh.num_nodes());
  for (std::size_t n = 0; n < info.size(); ++n) {
    std::uint32_t x, y;
    node_lattice_point(cm.node_key[n], x, y);
    bool next_to_inside = false, next_to_outside = false, next_to_crossing = false;
    for (int k = 0; k < 4; ++k) {
      const std::int64_t leaf = tree.find_leaf(std::int64_t{x} - (k & 1), std::int64_t{y} - (k >> 1));
      if (leaf < 0) next_to_outside = true;  // a removed quadrant, or beyond the root grid
      else if (tree.leaves[leaf].location == Location::Crossing) next_to_crossing = true;
      else next_to_inside = true;
      // A leaf the boundary only touches counts as crossing: an interface along lattice lines
      // has inside leaves on both sides, and its nodes are on it.
      if (leaf >= 0 && tree.seg_offset[leaf + 1] > tree.seg_offset[leaf]) next_to_crossing = true;
    }
    if (!next_to_crossing && !next_to_outside) continue;
    const Point2 p = node_point(cm.mesh, static_cast<std::uint32_t>(n));
    NodeInfo& i = info[n];
    // Off the boundary, a corner of an inside leaf is inside and one of a removed quadrant
    // outside: only nodes amid crossing leaves need the ray test.
    if (g.on_boundary(p)) {
      i.status = NodeStatus::OnBoundary;
      i.nearest = g.closest_point(p);
      i.distance = 0;
    } else if (next_to_inside != next_to_outside ? next_to_inside : g.contains(p)) {
      i.nearest = g.closest_point(p);
      i.distance = i.nearest.distance;
    } else {
      i.status = NodeStatus::Outside;
    }
  }
  return info;
}

std::vector<char> core_cells(const Mesh& m, const Quadtree& tree, const Geometry& g, const std::vector<NodeInfo>& nodes,
                             double margin, double snap) {
  std::vector<char> core(m.num_cells());
  for (std::size_t c = 0; c < m.num_cells(); ++c) core[c] = is_core_cell(m, c, tree, g, nodes, margin, snap);
  return core;
}

std::uint32_t core_cell_at(const Mesh& m, const Quadtree& tree, const std::vector<char>& core, const Point2& p) {
  const std::int64_t leaf = tree.leaf_at(p);
  if (leaf < 0) return kNoPoint;
  auto first = std::lower_bound(m.cell_leaf.begin(), m.cell_leaf.end(), static_cast<std::uint32_t>(leaf));
  for (auto it = first; it != m.cell_leaf.end() && *it == leaf; ++it) {
    const std::size_t c = it - m.cell_leaf.begin();
    const std::uint32_t* n = m.cell_begin(c);
    const std::size_t k = m.cell_size(c);
    bool inside = true;
    for (std::size_t i = 0; i < k && inside; ++i) {
      // Exactly: which cell a probe point falls in decides whether a band region is core.
      inside = exact_orientation(node_point(m, n[i]), node_point(m, n[(i + 1) % k]), p) >= 0;
    }
    if (inside) return core[c] ? static_cast<std::uint32_t>(c) : kNoPoint;
  }
  return kNoPoint;
}

}  // namespace mixquad
