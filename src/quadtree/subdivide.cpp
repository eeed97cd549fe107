#include "quadtree/subdivide.hpp"

#include <algorithm>
#include <optional>

namespace mixquad {

namespace {
Location classify_empty(const Lattice& lattice, const Quadrant& q, const Geometry& geometry) {
  return geometry.contains(lattice.center(q)) ? Location::Inside : Location::Outside;
}

// Appends the segments touching the closed box, found with the segment tree (`near` is scratch).
void append_touching_segments(const Geometry& geometry, const Box& box, std::vector<std::uint32_t>& near,
                              std::vector<std::uint32_t>& out) {
  near.clear();
  geometry.segments_near_box(box, near);
  geometry.filter_segments_meeting_closed_box(box, near.data(), near.data() + near.size(), out);
}
}  // namespace

void classify_children(const Quadtree& tree, std::size_t leaf, const Geometry& geometry, ChildBuffer& out) {
  const Quadrant& parent = tree.leaves[leaf];
  out.count = 0;
  out.segs.clear();
  const std::uint32_t* first = tree.seg_id.data() + tree.seg_offset[leaf];
  const std::uint32_t* last = tree.seg_id.data() + tree.seg_offset[leaf + 1];
  for (int k = 0; k < 4; ++k) {
    Quadrant c = parent.child(k);
    const auto begin = static_cast<std::uint32_t>(out.segs.size());
    if (parent.location == Location::Crossing) {
      geometry.filter_segments_in_open_box(tree.lattice.box(c), first, last, out.segs);
      c.location = out.segs.size() > begin ? Location::Crossing : classify_empty(tree.lattice, c, geometry);
      // A segment may touch the child along the parent's side without crossing the parent,
      // so the parent's list does not have it: the child asks the segment tree.
      if (c.location == Location::Inside) append_touching_segments(geometry, tree.lattice.box(c), out.near, out.segs);
    } else if (first != last) {
      // An inside parent's list is every segment touching it, so also those touching c.
      geometry.filter_segments_meeting_closed_box(tree.lattice.box(c), first, last, out.segs);
    }
    if (c.location == Location::Outside) continue;
    out.child[out.count++] = ClassifiedChild{c, begin, static_cast<std::uint32_t>(out.segs.size())};
  }
}

namespace {

// Classifies a quadrant from scratch (no parent to take candidates from) and appends it to
// the tree unless it is outside.
void push_classified(Quadtree& tree, Quadrant q, const Geometry& geometry, std::vector<std::uint32_t>& segs) {
  segs.clear();
  geometry.segments_in_open_box(tree.lattice.box(q), segs);
  q.location = !segs.empty() ? Location::Crossing : classify_empty(tree.lattice, q, geometry);
  if (q.location == Location::Inside) {
    std::vector<std::uint32_t> near;
    append_touching_segments(geometry, tree.lattice.box(q), near, segs);
  }
  if (q.location != Location::Outside) tree.push(q, segs.data(), segs.data() + segs.size());
}

// Whether the leaves (sorted keys) cover every part of q the domain has: a part holding no
// leaf must be outside the domain.
bool covers_domain(const Quadtree& tree, const Quadrant& q, const Geometry& geometry) {
  const std::uint64_t first = morton_key(q.x, q.y);
  const std::uint64_t last = first + std::uint64_t{q.side()} * q.side();
  const auto lo = std::lower_bound(tree.keys.begin(), tree.keys.end(), first);
  if (lo == tree.keys.end() || *lo >= last) {
    // Outside as refinement decides it: nothing crosses the open square, its centre is out.
    std::vector<std::uint32_t> crossing;
    geometry.segments_in_open_box(tree.lattice.box(q), crossing);
    return crossing.empty() && !geometry.contains(tree.lattice.center(q));
  }
  const Quadrant& leaf = tree.leaves[static_cast<std::size_t>(lo - tree.keys.begin())];
  if (*lo == first && leaf.level == q.level) return true;
  if (q.level >= kMaxLeafLevel) return false;
  for (int k = 0; k < 4; ++k)
    if (!covers_domain(tree, q.child(k), geometry)) return false;
  return true;
}

// Root squares in Morton order of their corners, so a leaf array built from them is sorted.
std::vector<Quadrant> roots_in_morton_order(const Lattice& lattice) {
  std::vector<std::pair<std::uint64_t, Quadrant>> roots;
  const std::uint32_t side = std::uint32_t{1} << kMaxDepth;
  for (int j = 0; j < lattice.roots_y; ++j)
    for (int i = 0; i < lattice.roots_x; ++i) {
      Quadrant q{static_cast<std::uint32_t>(i) * side, static_cast<std::uint32_t>(j) * side, 0, Location::Inside};
      roots.emplace_back(morton_key(q.x, q.y), q);
    }
  std::sort(roots.begin(), roots.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Quadrant> out;
  for (const auto& r : roots) out.push_back(r.second);
  return out;
}

}  // namespace

Quadtree make_root_grid(const Geometry& geometry) {
  const Boundary& b = geometry.boundary();
  Quadtree tree;
  tree.lattice = Lattice::covering(b.xmin, b.ymin, b.xmax, b.ymax);
  std::vector<std::uint32_t> segs;
  for (const Quadrant& q : roots_in_morton_order(tree.lattice)) push_classified(tree, q, geometry, segs);
  return tree;
}

std::optional<Quadtree> tree_from_leaves(const Lattice& lattice, const std::vector<Quadrant>& leaves,
                                         const Geometry& geometry) {
  const Boundary& b = geometry.boundary();
  const double xmax = lattice.origin_x + lattice.roots_x * lattice.root_size;
  const double ymax = lattice.origin_y + lattice.roots_y * lattice.root_size;
  if (b.xmin < lattice.origin_x || b.ymin < lattice.origin_y || b.xmax > xmax || b.ymax > ymax) return std::nullopt;
  Quadtree all;
  all.lattice = lattice;
  for (const Quadrant& q : leaves) all.push(q, nullptr, nullptr);
  for (const Quadrant& root : roots_in_morton_order(lattice))
    if (!covers_domain(all, root, geometry)) return std::nullopt;
  Quadtree tree;
  tree.lattice = lattice;
  tree.reserve(leaves.size());
  std::vector<std::uint32_t> segs;
  for (const Quadrant& q : leaves) push_classified(tree, q, geometry, segs);
  return tree;
}

}  // namespace mixquad
