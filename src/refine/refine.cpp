#include "refine/refine.hpp"

#include "quadtree/subdivide.hpp"

namespace mixquad {

namespace {
// One pass: every leaf below its wanted level is replaced by its kept children. Children take
// their parent's place, so the leaf array stays in Morton order.
std::size_t refine_pass(Quadtree& tree, const Geometry& geometry, const RefinementRules& rules) {
  Quadtree out;
  out.lattice = tree.lattice;
  out.reserve(tree.size());
  ChildBuffer children;
  std::size_t splits = 0;
  for (std::size_t i = 0; i < tree.size(); ++i) {
    const Quadrant& q = tree.leaves[i];
    const std::uint32_t* segs = tree.seg_id.data();
    if (rules.wanted_level(q) <= q.level) {
      out.push(q, segs + tree.seg_offset[i], segs + tree.seg_offset[i + 1]);
      continue;
    }
    ++splits;
    classify_children(tree, i, geometry, children);
    for (int k = 0; k < children.count; ++k) {
      const ClassifiedChild& c = children.child[k];
      out.push(c.quadrant, children.segs.data() + c.seg_begin, children.segs.data() + c.seg_end);
    }
  }
  tree = std::move(out);
  return splits;
}
}  // namespace

RefineStats refine(Quadtree& tree, const Geometry& geometry, const RefinementRules& rules) {
  RefineStats stats;
  for (;;) {
    const std::size_t splits = refine_pass(tree, geometry, rules);
    if (splits == 0) break;
    ++stats.passes;
    stats.splits += splits;
  }
  return stats;
}

}  // namespace mixquad
