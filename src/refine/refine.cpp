#include "refine/refine.hpp"

#include "quadtree/subdivide.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "core/disjoint_sets.hpp"

#include <string>

namespace mixquad {

namespace {

// The connected stretches of the segments [first, last) (sorted), chains joined at their
// junctions: the chains meeting at one are one piece.
int count_pieces(const std::uint32_t* first, const std::uint32_t* last, const Boundary& boundary) {
  const auto n = static_cast<std::size_t>(last - first);
  DisjointSets pieces(n);
  auto local = [&](std::uint32_t s) {
    const std::uint32_t* at = std::lower_bound(first, last, s);
    return at != last && *at == s ? static_cast<std::size_t>(at - first) : n;
  };
  std::vector<std::pair<std::uint32_t, std::uint32_t>> junction_ends;  // (junction, local segment)
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t s = first[i], prev = boundary.previous(s), end = boundary.next[s];
    if (prev == kChainEnd) junction_ends.emplace_back(boundary.first_copy[s], i);
    else if (const std::size_t j = local(prev); j < n) pieces.unite(i, j);
    if (boundary.next[end] == kChainEnd) junction_ends.emplace_back(boundary.first_copy[end], i);
  }
  std::sort(junction_ends.begin(), junction_ends.end());
  for (std::size_t k = 1; k < junction_ends.size(); ++k)
    if (junction_ends[k].first == junction_ends[k - 1].first) pieces.unite(junction_ends[k].second, junction_ends[k - 1].second);
  int count = 0;
  for (std::size_t i = 0; i < n; ++i) count += pieces.find(i) == i;
  return count;
}

}  // namespace

BoundaryComplexity boundary_complexity(const Quadtree& tree, std::size_t leaf, const Boundary& boundary) {
  const std::uint32_t* first = tree.seg_id.data() + tree.seg_offset[leaf];
  const std::uint32_t* last = tree.seg_id.data() + tree.seg_offset[leaf + 1];
  const Box box = tree.lattice.box(tree.leaves[leaf]);
  BoundaryComplexity c;
  // Features strictly inside the leaf, a junction once however many chains end there.
  std::uint32_t counted = kChainEnd;
  auto count_feature = [&](std::uint32_t v) {
    const Point2& p = boundary.points[v];
    if (c.features >= 2 || !boundary.is_feature[v] || boundary.first_copy[v] == counted) return;
    if (!(p.x > box.xmin && p.x < box.xmax && p.y > box.ymin && p.y < box.ymax)) return;
    counted = boundary.first_copy[v];
    ++c.features;
  };
  bool at_junction = false;
  for (const std::uint32_t* s = first; s != last; ++s) {
    // A piece starts at every segment whose predecessor does not meet the leaf (the lists
    // are sorted).
    const std::uint32_t prev = boundary.previous(*s), end = boundary.next[*s];
    if (c.pieces < 2 && !std::binary_search(first, last, prev)) ++c.pieces;
    count_feature(*s);
    if (boundary.next[end] == kChainEnd) count_feature(end);  // a chain's last point starts no segment
    at_junction = at_junction || prev == kChainEnd || boundary.next[end] == kChainEnd;
    if (c.pieces > 1 && c.features > 1 && !at_junction) break;
  }
  if (at_junction) c.pieces = std::min(2, count_pieces(first, last, boundary));
  return c;
}

namespace {

// The level -a, -s and boundary handling want for leaf i.
int surface_rules_level(const Quadtree& tree, std::size_t i, const Geometry& geometry, const RefinementRules& rules) {
  const Quadrant& q = tree.leaves[i];
  const int requested = std::max(rules.all_level, rules.surface_level);
  // -s counts a leaf the boundary only touches (it keeps the touching segments).
  if (q.location != Location::Crossing)
    return tree.seg_offset[i + 1] > tree.seg_offset[i] ? requested : rules.all_level;
  if (q.level < requested) return requested;
  if (q.level >= rules.feature_level_cap && q.level >= rules.piece_level_cap) return requested;
  const BoundaryComplexity c = boundary_complexity(tree, i, geometry.boundary());
  const bool split = (c.features > 1 && q.level < rules.feature_level_cap) || (c.pieces > 1 && q.level < rules.piece_level_cap);
  return split ? q.level + 1 : requested;
}

int wanted_level(const Quadtree& tree, std::size_t i, const Geometry& geometry, const RefinementRules& rules) {
  int level = surface_rules_level(tree, i, geometry, rules);
  const LeafSegments segments{tree.seg_id.data() + tree.seg_offset[i], tree.seg_id.data() + tree.seg_offset[i + 1]};
  for (const LevelRequest* r : rules.requests) level = std::max(level, r->level_for(tree.lattice, tree.leaves[i], segments));
  return std::min(level, rules.level_cap);
}

// One pass: every leaf below its wanted level is replaced by its kept children. Children take
// their parent's place, so the leaf array stays in Morton order.
std::size_t refine_pass(Quadtree& tree, const Geometry& geometry, const RefinementRules& rules) {
  // Which leaves split, first: a pass that splits none copies nothing, and one that does knows
  // how many leaves it makes at most.
  std::vector<char> splits_leaf(tree.size(), 0);
  std::size_t splits = 0;
  for (std::size_t i = 0; i < tree.size(); ++i) {
    splits_leaf[i] = wanted_level(tree, i, geometry, rules) > tree.leaves[i].level;
    splits += splits_leaf[i];
  }
  if (splits == 0) return 0;
  Quadtree out;
  out.lattice = tree.lattice;
  out.reserve(std::min(tree.size() + 3 * splits, rules.max_leaves));
  ChildBuffer children;
  for (std::size_t i = 0; i < tree.size(); ++i) {
    const Quadrant& q = tree.leaves[i];
    const std::uint32_t* segs = tree.seg_id.data();
    if (!splits_leaf[i]) {
      out.push(q, segs + tree.seg_offset[i], segs + tree.seg_offset[i + 1]);
      continue;
    }
    // Checked before the children are made: a level far too deep (-a 20 over a country) stops
    // here, with memory for the bound only.
    if (out.size() + (tree.size() - i) + 3 > rules.max_leaves) throw_mesh_too_large(rules.max_leaves);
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

void throw_mesh_too_large(std::size_t max_elements) {
  throw ResourceLimitError("the mesh would have more than " + std::to_string(max_elements) +
                           " elements (--max-elements): ask for a lower level or raise the bound");
}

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
