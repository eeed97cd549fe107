#include "balance/balance.hpp"

#include <algorithm>
#include <utility>

#include "quadtree/subdivide.hpp"

namespace mixquad {

void edge_probes(const Quadrant& q, int edge, EdgeProbe out[2]) {
  const std::int64_t x = q.x, y = q.y, s = q.side(), h = s / 2;
  switch (edge) {
    case 0: out[0] = {x, y - 1}; out[1] = {x + h, y - 1}; break;
    case 1: out[0] = {x + s, y}; out[1] = {x + s, y + h}; break;
    case 2: out[0] = {x, y + s}; out[1] = {x + h, y + s}; break;
    default: out[0] = {x - 1, y}; out[1] = {x - 1, y + h}; break;
  }
}

namespace {

struct SplitRequest {
  std::uint32_t leaf;   // the coarse leaf to split
  EdgeProbe toward;     // split until the leaf containing this point has the target level
};

// Splits `tree` leaf i (already classified) towards the probes until the target level,
// appending the resulting leaves to `out` in Morton order.
void split_towards(const Quadtree& tree, std::size_t i, const SplitRequest* first, const SplitRequest* last,
                   int target_level, const Geometry& geometry, Quadtree& out, std::size_t& splits) {
  const Quadrant& q = tree.leaves[i];
  const std::uint32_t* segs = tree.seg_id.data();
  bool wanted = false;
  for (const SplitRequest* r = first; r != last && !wanted; ++r)
    wanted = q.contains(static_cast<std::uint32_t>(r->toward.x), static_cast<std::uint32_t>(r->toward.y));
  if (q.level >= target_level || !wanted) {
    out.push(q, segs + tree.seg_offset[i], segs + tree.seg_offset[i + 1]);
    return;
  }
  ++splits;
  // Put the children in a small tree of their own so the recursion can split them in turn.
  ChildBuffer children;
  classify_children(tree, i, geometry, children);
  Quadtree kids;
  kids.lattice = tree.lattice;
  for (int k = 0; k < children.count; ++k) {
    const ClassifiedChild& c = children.child[k];
    kids.push(c.quadrant, children.segs.data() + c.seg_begin, children.segs.data() + c.seg_end);
  }
  for (std::size_t k = 0; k < kids.size(); ++k)
    split_towards(kids, k, first, last, target_level, geometry, out, splits);
}

std::vector<SplitRequest> coarse_neighbours_of_level(const Quadtree& tree, int level) {
  std::vector<SplitRequest> requests;
  for (std::size_t i = 0; i < tree.size(); ++i) {
    const Quadrant& q = tree.leaves[i];
    if (q.level != level) continue;
    for (int e = 0; e < 4; ++e) {
      EdgeProbe p[2];
      edge_probes(q, e, p);
      // A neighbour at least two levels coarser covers the whole edge: one probe finds it.
      const std::int64_t j = tree.find_leaf_near(i, p[0].x, p[0].y);
      if (j >= 0 && tree.leaves[j].level + 1 < level)
        requests.push_back(SplitRequest{static_cast<std::uint32_t>(j), p[0]});
    }
  }
  std::sort(requests.begin(), requests.end(),
            [](const SplitRequest& a, const SplitRequest& b) { return a.leaf < b.leaf; });
  return requests;
}

}  // namespace

std::size_t balance(Quadtree& tree, const Geometry& geometry) {
  std::size_t splits = 0;
  // Leaves of a level need a look only while some leaf is two levels coarser (splits only
  // make leaves finer): a uniform -a tree is balanced at once.
  int coarsest = tree.min_level();
  for (int level = tree.max_level(); level >= 2 && level >= coarsest + 2; --level) {
    const std::vector<SplitRequest> requests = coarse_neighbours_of_level(tree, level);
    if (requests.empty()) continue;
    Quadtree out;
    out.lattice = tree.lattice;
    out.reserve(tree.size() + 3 * requests.size());
    const std::uint32_t* segs = tree.seg_id.data();
    std::size_t r = 0;
    for (std::size_t i = 0; i < tree.size(); ++i) {
      if (r < requests.size() && requests[r].leaf == i) {
        std::size_t end = r;
        while (end < requests.size() && requests[end].leaf == i) ++end;
        split_towards(tree, i, requests.data() + r, requests.data() + end, level - 1, geometry, out, splits);
        r = end;
      } else {
        out.push(tree.leaves[i], segs + tree.seg_offset[i], segs + tree.seg_offset[i + 1]);
      }
    }
    tree = std::move(out);
    coarsest = tree.min_level();
  }
  return splits;
}

bool is_balanced(const Quadtree& tree) {
  for (std::size_t i = 0; i < tree.size(); ++i) {
    const Quadrant& q = tree.leaves[i];
    for (int e = 0; e < 4; ++e) {
      EdgeProbe p[2];
      edge_probes(q, e, p);
      const std::int64_t j = tree.find_leaf_near(i, p[0].x, p[0].y);
      if (j >= 0 && tree.leaves[j].level + 1 < q.level) return false;
    }
  }
  return true;
}

}  // namespace mixquad
