#include "boundary/core_cells.hpp"

#include <algorithm>
#include <cmath>

#include "core/measures.hpp"
#include "core/parallel.hpp"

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
                  const NodeInfos& nodes, double margin, double snap) {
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

namespace {

// What the leaves around a node are: bits of a node's kind.
enum NeighbourKind : std::uint8_t { kNextToInside = 1, kNextToOutside = 2, kNextToCrossing = 4 };

// The kinds of the four leaves around every node. Only the nodes of the cells of crossing
// leaves, of leaves the boundary touches and of open leaves are looked at: a node lies in the
// closed square of every leaf around it, and a conforming leaf's cells use every node on its
// square, so every other node has inside leaves all around. Nodes and leaves are both in
// Morton order, so the leaf found for one node is a near hint for the next (the lookups run in
// parallel, each thread's range starting from a binary search).
std::vector<std::uint8_t> neighbour_kinds(const ConformingMesh& cm, const Quadtree& tree) {
  const Mesh& m = cm.mesh;
  auto holds_segments = [&](std::int64_t leaf) { return tree.seg_offset[leaf + 1] > tree.seg_offset[leaf]; };
  // The nodes to look at are marked first (any nonzero kind), then given their kinds.
  std::vector<std::uint8_t> kinds(m.num_nodes(), 0);
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const std::uint32_t leaf = m.cell_leaf[c];
    if (tree.leaves[leaf].location != Location::Crossing && !holds_segments(leaf) && !cm.leaf_open[leaf]) continue;
    const std::uint32_t* n = m.cell_begin(c);
    for (std::size_t k = 0; k < m.cell_size(c); ++k) kinds[n[k]] = kNextToInside;
  }
  std::vector<std::uint32_t> near;
  for (std::uint32_t n = 0; n < kinds.size(); ++n)
    if (kinds[n]) near.push_back(n);
  const auto count = static_cast<std::int64_t>(near.size());
#pragma omp parallel if (count >= kMinParallelItems)
  {
    std::int64_t hint = -1;
#pragma omp for schedule(static)
    for (std::int64_t i = 0; i < count; ++i) {
      const std::uint32_t n = near[i];
      std::uint32_t x, y;
      node_lattice_point(cm.node_key[n], x, y);
      std::uint8_t kind = 0;
      for (int k = 0; k < 4; ++k) {
        const std::int64_t px = std::int64_t{x} - (k & 1), py = std::int64_t{y} - (k >> 1);
        const std::int64_t leaf = hint < 0 ? tree.find_leaf(px, py) : tree.find_leaf_near(static_cast<std::size_t>(hint), px, py);
        if (leaf < 0) {
          kind |= kNextToOutside;  // a removed quadrant, or beyond the root grid
          continue;
        }
        hint = leaf;
        kind |= tree.leaves[leaf].location == Location::Crossing ? kNextToCrossing : kNextToInside;
        // A leaf the boundary only touches counts as crossing: an interface along lattice
        // lines has inside leaves on both sides, and its nodes are on it.
        if (holds_segments(leaf)) kind |= kNextToCrossing;
      }
      kinds[n] = kind;
    }
  }
  return kinds;
}

}  // namespace

NodeInfos classify_nodes(const ConformingMesh& cm, const Quadtree& tree, const Geometry& g) {
  const std::vector<std::uint8_t> kinds = neighbour_kinds(cm, tree);
  NodeInfos info(cm.mesh.num_nodes());
  for (std::uint32_t n = 0; n < info.size(); ++n) {
    if (!(kinds[n] & (kNextToCrossing | kNextToOutside))) continue;
    const bool next_to_inside = kinds[n] & kNextToInside, next_to_outside = kinds[n] & kNextToOutside;
    const Point2 p = node_point(cm.mesh, n);
    NodeInfo& i = info.own(n);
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

std::vector<char> core_cells(const Mesh& m, const Quadtree& tree, const Geometry& g, const NodeInfos& nodes,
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
