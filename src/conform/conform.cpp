#include "conform/conform.hpp"

#include <algorithm>

#include "balance/balance.hpp"
#include "conform/transition_patterns.hpp"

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

// Calls visit(leaf, keys, size) for every pattern element, with the Morton keys of its nodes.
template <class Visit>
void for_each_element(const Quadtree& tree, const std::vector<std::uint8_t>& masks, TransitionStyle style,
                      Visit&& visit) {
  for (std::size_t i = 0; i < tree.size(); ++i) {
    const TransitionPattern& p = transition_pattern(style, masks[i]);
    for (int e = 0; e < p.count; ++e) {
      std::uint64_t keys[4];
      for (int k = 0; k < p.element[e].size; ++k) {
        std::uint32_t x, y;
        local_node(tree.leaves[i], p.element[e].node[k], x, y);
        keys[k] = morton_key(x, y);
      }
      visit(i, keys, p.element[e].size);
    }
  }
}

}  // namespace

std::vector<std::uint8_t> split_masks(const Quadtree& tree) {
  std::vector<std::uint8_t> masks(tree.size(), 0);
  for (std::size_t i = 0; i < tree.size(); ++i) {
    const Quadrant& q = tree.leaves[i];
    for (int e = 0; e < 4; ++e) {
      EdgeProbe p[2];
      edge_probes(q, e, p);
      for (const EdgeProbe& probe : p) {
        const std::int64_t j = tree.find_leaf(probe.x, probe.y);
        if (j >= 0 && tree.leaves[j].level > q.level) masks[i] |= static_cast<std::uint8_t>(1u << e);
      }
    }
  }
  return masks;
}

void node_lattice_point(std::uint64_t key, std::uint32_t& x, std::uint32_t& y) {
  x = compact_bits(key);
  y = compact_bits(key >> 1);
}

ConformingMesh conform(const Quadtree& tree, TransitionStyle style) {
  const std::vector<std::uint8_t> masks = split_masks(tree);
  // Nodes: the distinct lattice points the patterns use, in Morton order (good locality).
  std::vector<std::uint64_t> keys;
  keys.reserve(tree.size() * 5);
  for_each_element(tree, masks, style, [&](std::size_t, const std::uint64_t* k, int n) { keys.insert(keys.end(), k, k + n); });
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());

  ConformingMesh out;
  Mesh& mesh = out.mesh;
  mesh.xy.reserve(2 * keys.size());
  for (std::uint64_t key : keys)
    mesh.add_node(tree.lattice.to_x(compact_bits(key)), tree.lattice.to_y(compact_bits(key >> 1)));
  mesh.cell_node.reserve(tree.size() * 4);
  for_each_element(tree, masks, style, [&](std::size_t leaf, const std::uint64_t* k, int n) {
    std::uint32_t nodes[4];
    for (int j = 0; j < n; ++j)
      nodes[j] = static_cast<std::uint32_t>(std::lower_bound(keys.begin(), keys.end(), k[j]) - keys.begin());
    mesh.add_cell(nodes, nodes + n, tree.leaves[leaf].level, static_cast<std::uint32_t>(leaf));
  });
  out.node_key = std::move(keys);
  return out;
}

}  // namespace mixquad
