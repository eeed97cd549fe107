#include "conform/conform.hpp"

#include <algorithm>
#include <stdexcept>

#include "balance/balance.hpp"
#include "conform/transition_patterns.hpp"
#include "core/parallel.hpp"

namespace mixquad {

namespace {

// Lattice coordinates of local node n (see transition_patterns.hpp) of quadrant q.
void local_node(const Quadrant& q, int n, std::uint32_t& x, std::uint32_t& y) {
  static constexpr std::uint8_t kX[9] = {0, 2, 2, 0, 1, 2, 1, 0, 1};  // in half sides
  static constexpr std::uint8_t kY[9] = {0, 0, 2, 2, 0, 1, 2, 1, 1};
  const std::uint32_t h = q.side() >> 1;
  x = q.x + kX[n] * h;
  y = q.y + kY[n] * h;
}

std::uint32_t compact_bits(std::uint64_t v) {
  v &= 0x5555555555555555ull;
  v = (v | (v >> 1)) & 0x3333333333333333ull;
  v = (v | (v >> 2)) & 0x0F0F0F0F0F0F0F0Full;
  v = (v | (v >> 4)) & 0x00FF00FF00FF00FFull;
  v = (v | (v >> 8)) & 0x0000FFFF0000FFFFull;
  v = (v | (v >> 16)) & 0x00000000FFFFFFFFull;
  return static_cast<std::uint32_t>(v);
}

// Per leaf: bit e of split[i] set when edge e carries a midpoint node, i.e. a leaf across it
// (in either half) is finer (the tree must be balanced); open[i] when a removed quadrant or
// the root grid's far side is beside it (across an edge or its upper-right corner), where the
// nodes it shares may have no owner.
struct LeafSides {
  std::vector<std::uint8_t> split;
  std::vector<char> open;
};

LeafSides leaf_sides(const Quadtree& tree, const LeafLocator& locator) {
  LeafSides sides{std::vector<std::uint8_t>(tree.size(), 0), std::vector<char>(tree.size(), 0)};
  const auto n = static_cast<std::int64_t>(tree.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelItems)
  for (std::int64_t i = 0; i < n; ++i) {
    const Quadrant& q = tree.leaves[i];
    bool open = locator.find_leaf(i, std::int64_t{q.x} + q.side(), std::int64_t{q.y} + q.side()) < 0;
    for (int e = 0; e < 4; ++e) {
      EdgeProbe p[2];
      edge_probes(q, e, p);
      const std::int64_t first = locator.find_leaf(i, p[0].x, p[0].y);
      // A neighbour as large or larger covers the whole edge; a finer one splits it, and the
      // second half is looked at only to know whether its leaf was removed.
      if (first >= 0 && tree.leaves[first].level <= q.level) continue;
      const std::int64_t second = locator.find_leaf(i, p[1].x, p[1].y);
      open = open || first < 0 || second < 0;
      if ((first >= 0 && tree.leaves[first].level > q.level) || (second >= 0 && tree.leaves[second].level > q.level))
        sides.split[i] |= static_cast<std::uint8_t>(1u << e);
    }
    sides.open[i] = open;
  }
  return sides;
}

// The leaf of the same level as leaf i across its edge e, when that edge is not split (then the
// two leaves share it whole), or -1.
std::int64_t same_level_neighbour(const Quadtree& tree, const LeafLocator& locator, const LeafSides& sides, std::size_t i,
                                  int e) {
  if (sides.split[i] >> e & 1) return -1;
  EdgeProbe p[2];
  edge_probes(tree.leaves[i], e, p);
  const std::int64_t j = locator.find_leaf(i, p[0].x, p[0].y);
  return j >= 0 && tree.leaves[j].level == tree.leaves[i].level ? j : -1;
}

bool has_odd_split(const LeafSides& sides, std::size_t i) { return __builtin_popcount(sides.split[i]) % 2 == 1; }

// Splits the edge e of leaf i and the same edge of its neighbour j.
void split_shared_edge(LeafSides& sides, std::size_t i, int e, std::size_t j) {
  sides.split[i] |= static_cast<std::uint8_t>(1u << e);
  sides.split[j] |= static_cast<std::uint8_t>(1u << ((e + 2) % 4));
}

// A leaf reached in the search for an odd leaf: the step it came from (-1 at the start) and
// that step's edge crossed to it.
struct JoinStep {
  std::size_t leaf;
  std::int64_t from;
  int edge;
  int depth;
};

// Joins leaf s, of an odd number of split edges, to the nearest other such leaf through at most
// max_steps leaves of its level (breadth first), splitting the edges along the way: each leaf
// between gets two more split edges and stays even. None found: nothing changes.
void join_to_nearest_odd_leaf(const Quadtree& tree, const LeafLocator& locator, LeafSides& sides, std::size_t s,
                              int max_steps, std::vector<JoinStep>& steps, std::vector<std::uint32_t>& reached_from) {
  // reached_from[j] == s + 1: leaf j is in this search already (a search reaches hundreds).
  const auto search = static_cast<std::uint32_t>(s + 1);
  steps.assign(1, JoinStep{s, -1, -1, 0});
  reached_from[s] = search;
  for (std::size_t head = 0; head < steps.size(); ++head) {
    const JoinStep at = steps[head];
    if (at.depth == max_steps) continue;
    for (int e = 0; e < 4; ++e) {
      const std::int64_t found = same_level_neighbour(tree, locator, sides, at.leaf, e);
      if (found < 0) continue;
      const auto j = static_cast<std::size_t>(found);
      if (reached_from[j] == search) continue;
      reached_from[j] = search;
      if (!has_odd_split(sides, j)) {
        steps.push_back(JoinStep{j, static_cast<std::int64_t>(head), e, at.depth + 1});
        continue;
      }
      split_shared_edge(sides, at.leaf, e, j);
      for (const JoinStep* k = &steps[head]; k->from >= 0; k = &steps[k->from])
        split_shared_edge(sides, steps[k->from].leaf, k->edge, k->leaf);
      return;
    }
  }
}

// Joins leaves with an odd number of split edges in pairs, splitting the edges between them. A
// quadrant with an odd number of nodes on its boundary cannot be cut into quads alone (every
// quad closes an even count), so each such leaf costs a triangle; two of them side by side, each
// given one more midpoint, become quads only (a row of transition quadrants along a level
// boundary, where every leaf faces the finer row with one split edge, loses all its triangles
// but one at most). Neighbours first (greedy in Morton order), then the leaves left over through
// a few leaves of their level. On one thread: the same pairs for any thread count.
void pair_odd_leaves(const Quadtree& tree, const LeafLocator& locator, LeafSides& sides, int max_join_steps) {
  for (std::size_t i = 0; i < tree.size(); ++i) {
    if (!has_odd_split(sides, i)) continue;
    for (int e = 0; e < 4; ++e) {
      const std::int64_t j = same_level_neighbour(tree, locator, sides, i, e);
      if (j < 0 || !has_odd_split(sides, static_cast<std::size_t>(j))) continue;
      split_shared_edge(sides, i, e, static_cast<std::size_t>(j));
      break;
    }
  }
  std::vector<JoinStep> steps;
  std::vector<std::uint32_t> reached_from;
  for (std::size_t i = 0; i < tree.size(); ++i) {
    if (!has_odd_split(sides, i)) continue;
    if (reached_from.empty()) reached_from.assign(tree.size(), 0);
    join_to_nearest_odd_leaf(tree, locator, sides, i, max_join_steps, steps, reached_from);
  }
}

// The local nodes a leaf owns: those in its half-open square [x, x+s) x [y, y+s) (corner 0,
// bottom midpoint 4, left midpoint 7, centre 8), in Morton order. Every lattice point of the
// root grid lies in one leaf's half-open square, and that leaf uses the point if any leaf
// does (a balanced tree's corner there is the leaf's corner or the midpoint of an edge the
// finer leaves beyond split), so owning numbers every node once, in leaf order.
constexpr int kOwnedLocal[4] = {0, 4, 7, 8};
constexpr bool is_owned_local(int n) {
  for (const int owned : kOwnedLocal)
    if (owned == n) return true;
  return false;
}
// The other local nodes, on the top and right edges: some other leaf owns them.
constexpr int kForeignLocal[5] = {1, 2, 3, 5, 6};

// Bit n set when the pattern of this mask uses local node n.
std::uint16_t used_local_nodes(TransitionStyle style, unsigned mask) {
  const TransitionPattern& p = transition_pattern(style, mask);
  std::uint16_t used = 0;
  for (int e = 0; e < p.count; ++e)
    for (int k = 0; k < p.element[e].size; ++k) used |= static_cast<std::uint16_t>(1u << p.element[e].node[k]);
  return used;
}

// Per split mask: the local nodes used, and the rank of each owned one among the owned ones used.
struct PatternNodes {
  std::uint16_t used[16];
  std::uint8_t owned_count[16];
  std::uint8_t owned_rank[16][9];
  explicit PatternNodes(TransitionStyle style) {
    for (unsigned m = 0; m < 16; ++m) {
      used[m] = used_local_nodes(style, m);
      owned_count[m] = 0;
      for (const int n : kOwnedLocal)
        if (used[m] >> n & 1) owned_rank[m][n] = owned_count[m]++;
    }
  }
};

// The local node of quadrant q at lattice point (x, y) in its half-open square (one of the
// owned ones), or -1 when (x, y) is no owned node position of q.
int owned_local_at(const Quadrant& q, std::uint32_t x, std::uint32_t y) {
  const std::uint32_t h = q.side() >> 1, dx = x - q.x, dy = y - q.y;
  if ((dx != 0 && dx != h) || (dy != 0 && dy != h)) return -1;
  return kOwnedLocal[(dx != 0) + 2 * (dy != 0)];
}

// Node numbers in Morton order of their lattice points: each leaf's owned nodes from
// node_base[leaf] on, and the few nodes whose half-open owner is missing (on the root grid's
// top and right sides, and beside removed quadrants) at orphan_node[k] for orphan_key[k].
struct NodeNumbers {
  std::vector<std::uint32_t> node_base;
  std::vector<std::uint64_t> orphan_key;  // sorted
  std::vector<std::uint32_t> orphan_node;
  std::size_t count = 0;
};

constexpr std::uint32_t kNoNumber = 0xFFFFFFFFu;

// The number of the node at lattice point (x, y), seen from leaf i; kNoNumber when no leaf
// owns it and it is no orphan, or its owner does not use it (an unbalanced tree). It runs in
// parallel loops, which must not throw: the caller does.
std::uint32_t node_number(const Quadtree& tree, const LeafLocator& locator, const std::vector<std::uint8_t>& masks,
                          const PatternNodes& patterns, const NodeNumbers& numbers, std::size_t i, std::uint32_t x,
                          std::uint32_t y) {
  const std::int64_t j = locator.find_leaf(i, x, y);
  if (j < 0) {
    const std::uint64_t key = morton_key(x, y);
    const auto at = std::lower_bound(numbers.orphan_key.begin(), numbers.orphan_key.end(), key);
    if (at == numbers.orphan_key.end() || *at != key) return kNoNumber;
    return numbers.orphan_node[static_cast<std::size_t>(at - numbers.orphan_key.begin())];
  }
  const int local = owned_local_at(tree.leaves[j], x, y);
  if (local < 0 || !(patterns.used[masks[j]] >> local & 1)) return kNoNumber;
  return numbers.node_base[j] + patterns.owned_rank[masks[j]][local];
}

NodeNumbers number_nodes(const Quadtree& tree, const LeafLocator& locator, const LeafSides& sides,
                         const PatternNodes& patterns) {
  const std::vector<std::uint8_t>& masks = sides.split;
  const auto n = static_cast<std::int64_t>(tree.size());
  NodeNumbers numbers;
#pragma omp parallel if (n >= kMinParallelItems)
  {
    std::vector<std::uint64_t> orphans;
#pragma omp for schedule(static) nowait
    for (std::int64_t i = 0; i < n; ++i) {
      if (!sides.open[i]) continue;
      const Quadrant& q = tree.leaves[i];
      const std::uint16_t used = patterns.used[masks[i]];
      for (const int local : kForeignLocal) {
        if (!(used >> local & 1)) continue;
        std::uint32_t x, y;
        local_node(q, local, x, y);
        if (locator.find_leaf(i, x, y) < 0) orphans.push_back(morton_key(x, y));
      }
    }
#pragma omp critical
    numbers.orphan_key.insert(numbers.orphan_key.end(), orphans.begin(), orphans.end());
  }
  std::sort(numbers.orphan_key.begin(), numbers.orphan_key.end());
  numbers.orphan_key.erase(std::unique(numbers.orphan_key.begin(), numbers.orphan_key.end()), numbers.orphan_key.end());
  // Merge the leaves' owned nodes and the orphans by key: an orphan lies in no leaf's
  // half-open square, so it falls between two leaves' ranges.
  numbers.node_base.resize(tree.size());
  numbers.orphan_node.resize(numbers.orphan_key.size());
  std::size_t k = 0;
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < tree.size(); ++i) {
    for (; k < numbers.orphan_key.size() && numbers.orphan_key[k] < tree.keys[i]; ++k) numbers.orphan_node[k] = next++;
    numbers.node_base[i] = next;
    next += patterns.owned_count[masks[i]];
  }
  for (; k < numbers.orphan_key.size(); ++k) numbers.orphan_node[k] = next++;
  numbers.count = next;
  return numbers;
}

}  // namespace

void node_lattice_point(std::uint64_t key, std::uint32_t& x, std::uint32_t& y) {
  x = compact_bits(key);
  y = compact_bits(key >> 1);
}

ConformingMesh conform(const Quadtree& tree, TransitionStyle style, int max_join_steps) {
  const LeafLocator locator(tree);
  LeafSides sides = leaf_sides(tree, locator);
  if (style == TransitionStyle::QuadRich) pair_odd_leaves(tree, locator, sides, max_join_steps);
  const std::vector<std::uint8_t>& masks = sides.split;
  const PatternNodes patterns(style);
  const NodeNumbers numbers = number_nodes(tree, locator, sides, patterns);
  const auto n = static_cast<std::int64_t>(tree.size());
  // Where each leaf's cells and their node lists start.
  std::vector<std::uint32_t> cell_base(tree.size() + 1, 0), corner_base(tree.size() + 1, 0);
  for (std::size_t i = 0; i < tree.size(); ++i) {
    const TransitionPattern& p = transition_pattern(style, masks[i]);
    std::uint32_t corners = 0;
    for (int e = 0; e < p.count; ++e) corners += p.element[e].size;
    cell_base[i + 1] = cell_base[i] + p.count;
    corner_base[i + 1] = corner_base[i] + corners;
  }

  ConformingMesh out;
  Mesh& mesh = out.mesh;
  mesh.xy.resize(2 * numbers.count);
  out.node_key.resize(numbers.count);
  mesh.cell_offset.resize(cell_base.back() + 1);
  mesh.cell_node.resize(corner_base.back());
  mesh.cell_level.resize(cell_base.back());
  mesh.cell_leaf.resize(cell_base.back());
  mesh.cell_region.assign(cell_base.back(), 0);
  auto place_node = [&](std::uint32_t id, std::uint32_t x, std::uint32_t y) {
    mesh.xy[2 * id] = tree.lattice.to_x(x);
    mesh.xy[2 * id + 1] = tree.lattice.to_y(y);
    out.node_key[id] = morton_key(x, y);
  };
  for (std::size_t k = 0; k < numbers.orphan_key.size(); ++k) {
    std::uint32_t x, y;
    node_lattice_point(numbers.orphan_key[k], x, y);
    place_node(numbers.orphan_node[k], x, y);
  }
  bool unnumbered = false;
#pragma omp parallel for schedule(static) reduction(|| : unnumbered) if (n >= kMinParallelItems)
  for (std::int64_t i = 0; i < n; ++i) {
    const Quadrant& q = tree.leaves[i];
    const std::uint16_t used = patterns.used[masks[i]];
    std::uint32_t id[9];
    for (int local = 0; local < 9; ++local) {
      if (!(used >> local & 1)) continue;
      std::uint32_t x, y;
      local_node(q, local, x, y);
      if (is_owned_local(local)) {
        id[local] = numbers.node_base[i] + patterns.owned_rank[masks[i]][local];
        place_node(id[local], x, y);
      } else {
        id[local] = node_number(tree, locator, masks, patterns, numbers, static_cast<std::size_t>(i), x, y);
        unnumbered = unnumbered || id[local] == kNoNumber;
      }
    }
    const TransitionPattern& p = transition_pattern(style, masks[i]);
    std::uint32_t corner = corner_base[i];
    for (int e = 0; e < p.count; ++e) {
      const std::uint32_t c = cell_base[i] + e;
      for (int k = 0; k < p.element[e].size; ++k) mesh.cell_node[corner++] = id[p.element[e].node[k]];
      mesh.cell_offset[c + 1] = corner;
      mesh.cell_level[c] = q.level;
      mesh.cell_leaf[c] = static_cast<std::uint32_t>(i);
    }
  }
  if (unnumbered) throw std::logic_error("conform: a node has no owning leaf that uses it (the tree is not balanced)");
  out.leaf_open = std::move(sides.open);
  return out;
}

}  // namespace mixquad
