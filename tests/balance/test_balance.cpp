// Balance against a brute-force reference, idempotence, and conformity of the closure.
#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "balance/balance.hpp"
#include "conform/conform.hpp"
#include "mixquad/mesh_check.hpp"
#include "quadtree/subdivide.hpp"
#include "refine/refine.hpp"

namespace mixquad {
namespace {

// Brute force: any two leaves whose closed squares share a segment of positive length differ
// by at most one level.
bool balanced_by_brute_force(const Quadtree& t) {
  for (const Quadrant& a : t.leaves)
    for (const Quadrant& b : t.leaves) {
      const std::int64_t ax0 = a.x, ax1 = a.x + a.side(), ay0 = a.y, ay1 = a.y + a.side();
      const std::int64_t bx0 = b.x, bx1 = b.x + b.side(), by0 = b.y, by1 = b.y + b.side();
      const bool vertical = (ax1 == bx0 || bx1 == ax0) && std::min(ay1, by1) > std::max(ay0, by0);
      const bool horizontal = (ay1 == by0 || by1 == ay0) && std::min(ax1, bx1) > std::max(ax0, bx0);
      if ((vertical || horizontal) && std::abs(int{a.level} - int{b.level}) > 1) return false;
    }
  return true;
}

// A small triangle deep inside a square forces a steep refinement gradient.
InputPolylines graded_domain(double tip) {
  return test::make_input({test::square(0, 0, 1), {{tip, tip}, {tip, tip + 0.01}, {tip + 0.01, tip}}});
}

class BalanceCase : public ::testing::TestWithParam<std::tuple<double, int>> {};

TEST_P(BalanceCase, MatchesBruteForceAndIsIdempotent) {
  const auto [tip, level] = GetParam();
  const InputPolylines in = graded_domain(tip);
  auto g = make_geometry(in, Kernel::Epick, FeatureAngles{});
  Quadtree t = make_root_grid(*g);
  refine(t, *g, RefinementRules{0, level});
  const bool was_balanced = is_balanced(t);
  EXPECT_EQ(was_balanced, balanced_by_brute_force(t));
  // Every case needs balancing: the leaves refined around the triangle lie next to leaves two
  // or more levels coarser (otherwise the case would not exercise balance at all).
  EXPECT_FALSE(was_balanced) << "tip " << tip << " level " << level << " is balanced before balance()";
  EXPECT_GT(balance(t, *g), 0u);
  EXPECT_TRUE(is_balanced(t));
  EXPECT_TRUE(balanced_by_brute_force(t));
  const std::size_t leaves = t.size();
  EXPECT_EQ(balance(t, *g), 0u);
  EXPECT_EQ(t.size(), leaves);
  for (TransitionStyle style : {TransitionStyle::Reference, TransitionStyle::QuadRich}) {
    const MeshCheckReport r = check_mesh(conform(t, style).mesh);
    EXPECT_TRUE(r.valid()) << r.problems();
    EXPECT_EQ(r.nonconvex, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Gradients, BalanceCase,
                         ::testing::Combine(::testing::Values(0.3, 0.4372, 0.61), ::testing::Values(5, 6, 7)));

}  // namespace
}  // namespace mixquad
