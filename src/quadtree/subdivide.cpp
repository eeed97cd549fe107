#include "quadtree/subdivide.hpp"

#include <algorithm>

namespace mixquad {

namespace {
Location classify_empty(const Lattice& lattice, const Quadrant& q, const Geometry& geometry) {
  return geometry.contains(lattice.center(q)) ? Location::Inside : Location::Outside;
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
    }
    if (c.location == Location::Outside) continue;
    if (c.location == Location::Inside && first != last)
      geometry.filter_segments_meeting_closed_box(tree.lattice.box(c), first, last, out.segs);
    out.child[out.count++] = ClassifiedChild{c, begin, static_cast<std::uint32_t>(out.segs.size())};
  }
}

Quadtree make_root_grid(const Geometry& geometry) {
  const Boundary& b = geometry.boundary();
  Quadtree tree;
  tree.lattice = Lattice::covering(b.xmin, b.ymin, b.xmax, b.ymax);
  // Roots in Morton order of their corners, so the leaf array starts sorted.
  std::vector<std::pair<std::uint64_t, Quadrant>> roots;
  const std::uint32_t side = std::uint32_t{1} << kMaxDepth;
  for (int j = 0; j < tree.lattice.roots_y; ++j)
    for (int i = 0; i < tree.lattice.roots_x; ++i) {
      Quadrant q{static_cast<std::uint32_t>(i) * side, static_cast<std::uint32_t>(j) * side, 0, Location::Inside};
      roots.emplace_back(morton_key(q.x, q.y), q);
    }
  std::sort(roots.begin(), roots.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::uint32_t> segs;
  for (auto& [key, q] : roots) {
    (void)key;
    segs.clear();
    geometry.segments_in_open_box(tree.lattice.box(q), segs);
    q.location = !segs.empty() ? Location::Crossing : classify_empty(tree.lattice, q, geometry);
    if (q.location == Location::Inside) {
      std::vector<std::uint32_t> near;
      geometry.segments_near_box(tree.lattice.box(q), near);
      geometry.filter_segments_meeting_closed_box(tree.lattice.box(q), near.data(), near.data() + near.size(), segs);
    }
    if (q.location != Location::Outside) tree.push(q, segs.data(), segs.data() + segs.size());
  }
  return tree;
}

}  // namespace mixquad
