// mesh_edges and shared_edges against a brute-force count of every edge's uses, on random
// cell soups: cells of three to five nodes over a few nodes, so that edges are used once,
// twice either way, twice the same way and three or more times, in buckets of every size.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "mesh/mesh_edges.hpp"

namespace mixquad {
namespace {

struct Uses {
  int forward = 0, backward = 0;  // walked lower -> higher node, and higher -> lower
  std::uint32_t cell = 0;         // the last cell using it
};

std::map<std::pair<std::uint32_t, std::uint32_t>, Uses> count_uses(const Mesh& m, const std::vector<char>* keep) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, Uses> uses;
  for (std::uint32_t c = 0; c < m.num_cells(); ++c) {
    if (keep && !(*keep)[c]) continue;
    const std::uint32_t* n = m.cell_begin(c);
    const std::size_t k = m.cell_size(c);
    for (std::size_t i = 0; i < k; ++i) {
      const std::uint32_t a = n[i], b = n[(i + 1) % k];
      Uses& u = uses[{std::min(a, b), std::max(a, b)}];
      (a < b ? u.forward : u.backward) += 1;
      u.cell = c;
    }
  }
  return uses;
}

Mesh random_soup(std::mt19937& rng, std::uint32_t nodes, std::size_t cells) {
  Mesh m;
  for (std::uint32_t v = 0; v < nodes; ++v) m.add_node(v, 0);
  std::uniform_int_distribution<std::uint32_t> node(0, nodes - 1);
  std::uniform_int_distribution<int> size(3, 5);
  for (std::size_t c = 0; c < cells; ++c) {
    std::vector<std::uint32_t> ids(static_cast<std::size_t>(size(rng)));
    for (auto& id : ids) id = node(rng);
    m.add_cell(ids.begin(), ids.end(), 0, kNoLeaf);
  }
  return m;
}

TEST(MeshEdges, AgreeWithABruteForceCountOnRandomSoups) {
  std::mt19937 rng(7);
  for (int round = 0; round < 200; ++round) {
    const Mesh m = random_soup(rng, 4 + round % 40, 1 + round % 60);
    std::vector<char> keep(m.num_cells());
    for (auto& k : keep) k = static_cast<char>(rng() % 3 != 0);
    const std::vector<char>* masks[] = {nullptr, &keep};
    for (const std::vector<char>* mask : masks) {
      std::size_t bad = 0;
      std::vector<std::array<std::uint32_t, 2>> boundary;
      std::vector<std::array<std::uint32_t, 2>> shared;  // the two cells' nodes, lower first
      for (const auto& [edge, u] : count_uses(m, mask)) {
        const int total = u.forward + u.backward;
        bad += total > 2 || u.forward == 2 || u.backward == 2;
        if (total == 1) boundary.push_back(u.forward ? std::array<std::uint32_t, 2>{edge.first, edge.second}
                                                     : std::array<std::uint32_t, 2>{edge.second, edge.first});
        if (total == 2) shared.push_back({edge.first, edge.second});
      }
      const MeshEdges edges = mesh_edges(m, mask);
      EXPECT_EQ(edges.bad, bad) << "round " << round;
      std::vector<std::array<std::uint32_t, 2>> found = edges.boundary;
      std::sort(found.begin(), found.end());
      std::sort(boundary.begin(), boundary.end());
      EXPECT_EQ(found, boundary) << "round " << round;
      std::vector<std::array<std::uint32_t, 2>> pairs;
      for (const SharedEdge& e : shared_edges(m, mask)) pairs.push_back(e.nodes);
      std::sort(pairs.begin(), pairs.end());
      std::sort(shared.begin(), shared.end());
      EXPECT_EQ(pairs, shared) << "round " << round;
    }
  }
}

}  // namespace
}  // namespace mixquad
