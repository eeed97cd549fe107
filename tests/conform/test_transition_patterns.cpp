// Every entry of both transition tables: counter-clockwise elements, area sum, exactly the
// split midpoints on the quadrant's boundary, interior edges shared by two elements oppositely.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <utility>

#include "conform/transition_patterns.hpp"

namespace mixquad {
namespace {

// Local node positions in half sides (a quadrant of side 2).
constexpr int kX[9] = {0, 2, 2, 0, 1, 2, 1, 0, 1};
constexpr int kY[9] = {0, 0, 2, 2, 0, 1, 2, 1, 1};

int twice_area(const PatternElement& e) {
  int a = 0;
  for (int k = 0; k < e.size; ++k) {
    const int i = e.node[k], j = e.node[(k + 1) % e.size];
    a += kX[i] * kY[j] - kX[j] * kY[i];
  }
  return a;
}

// The directed boundary edges a conforming closure must show for this mask.
std::set<std::pair<int, int>> expected_boundary(unsigned mask) {
  std::set<std::pair<int, int>> edges;
  for (int e = 0; e < 4; ++e) {
    const int a = e, b = (e + 1) % 4, m = 4 + e;
    if (mask & (1u << e)) {
      edges.insert({a, m});
      edges.insert({m, b});
    } else {
      edges.insert({a, b});
    }
  }
  return edges;
}

class TransitionTable : public ::testing::TestWithParam<TransitionStyle> {};

TEST_P(TransitionTable, EveryMaskIsAConformingTiling) {
  for (unsigned mask = 0; mask < 16; ++mask) {
    SCOPED_TRACE("mask " + std::to_string(mask));
    const TransitionPattern& p = transition_pattern(GetParam(), mask);
    ASSERT_GT(p.count, 0);
    int area = 0;
    std::map<std::pair<int, int>, int> directed;
    for (int e = 0; e < p.count; ++e) {
      const PatternElement& el = p.element[e];
      ASSERT_TRUE(el.size == 3 || el.size == 4);
      const int a = twice_area(el);
      EXPECT_GT(a, 0) << "element " << e << " is not counter-clockwise";
      area += a;
      for (int k = 0; k < el.size; ++k) ++directed[{el.node[k], el.node[(k + 1) % el.size]}];
      // Quads must be strictly convex.
      if (el.size == 4)
        for (int k = 0; k < 4; ++k) {
          const int o = el.node[k], i = el.node[(k + 1) % 4], j = el.node[(k + 2) % 4];
          EXPECT_GT((kX[i] - kX[o]) * (kY[j] - kY[o]) - (kY[i] - kY[o]) * (kX[j] - kX[o]), 0);
        }
    }
    EXPECT_EQ(area, 8) << "elements must tile the quadrant exactly (twice area 8)";
    std::set<std::pair<int, int>> boundary;
    for (const auto& [edge, count] : directed) {
      EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " used twice the same way";
      if (!directed.count({edge.second, edge.first})) boundary.insert(edge);
    }
    EXPECT_EQ(boundary, expected_boundary(mask));
  }
}

TEST(TransitionTables, QuadRichHasMoreQuadsThanReference) {
  int quads[2] = {0, 0};
  const TransitionStyle styles[2] = {TransitionStyle::Reference, TransitionStyle::QuadRich};
  for (int s = 0; s < 2; ++s)
    for (unsigned mask = 0; mask < 16; ++mask) {
      const TransitionPattern& p = transition_pattern(styles[s], mask);
      for (int e = 0; e < p.count; ++e) quads[s] += p.element[e].size == 4;
    }
  EXPECT_GT(quads[1], quads[0]);
}

TEST(TransitionTables, ReferenceMatchesMixedQuadTreeElementCounts) {
  // MixedQuadTree: 1 split edge -> 3 triangles, 2 adjacent -> 4 triangles, 2 opposite -> 2
  // quads, 3 -> 3 triangles + 1 quad, 4 -> 4 triangles + 1 quad.
  auto count = [](unsigned mask, int size) {
    const TransitionPattern& p = transition_pattern(TransitionStyle::Reference, mask);
    int n = 0;
    for (int e = 0; e < p.count; ++e) n += p.element[e].size == size;
    return n;
  };
  EXPECT_EQ(count(0b0001, 3), 3);
  EXPECT_EQ(count(0b0011, 3), 4);
  EXPECT_EQ(count(0b0101, 4), 2);
  EXPECT_EQ(count(0b0111, 3), 3);
  EXPECT_EQ(count(0b0111, 4), 1);
  EXPECT_EQ(count(0b1111, 3), 4);
  EXPECT_EQ(count(0b1111, 4), 1);
}

INSTANTIATE_TEST_SUITE_P(Styles, TransitionTable,
                         ::testing::Values(TransitionStyle::Reference, TransitionStyle::QuadRich),
                         [](const ::testing::TestParamInfo<TransitionStyle>& info) {
                           return std::string(info.param == TransitionStyle::Reference ? "reference" : "quad_rich");
                         });

}  // namespace
}  // namespace mixquad
