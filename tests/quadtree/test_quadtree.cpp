#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "quadtree/quadtree.hpp"

namespace mixquad {
namespace {

TEST(Morton, ChildrenFollowTheirParentInOrder) {
  const Quadrant root{0, 0, 0, Location::Inside};
  std::uint64_t last = 0;
  for (int k = 0; k < 4; ++k) {
    const Quadrant c = root.child(k);
    const std::uint64_t key = morton_key(c.x, c.y);
    if (k > 0) EXPECT_GT(key, last);
    last = key;
    // A child's descendants all come before the next child's corner.
    const Quadrant g = c.child(3);
    if (k < 3) EXPECT_LT(morton_key(g.x, g.y), morton_key(root.child(k + 1).x, root.child(k + 1).y));
  }
}

TEST(Morton, InterleavesBits) {
  EXPECT_EQ(morton_key(1, 0), 1u);
  EXPECT_EQ(morton_key(0, 1), 2u);
  EXPECT_EQ(morton_key(3, 3), 15u);
  EXPECT_EQ(morton_key(0xFFFFFFFFu, 0), 0x5555555555555555ull);
}

TEST(Lattice, CoversTheBoxWithPowerOfTwoRoots) {
  const Lattice l = Lattice::covering(-0.3, 2.0, 10.0, 2.5);
  int e;
  EXPECT_EQ(std::frexp(l.root_size, &e), 0.5);
  EXPECT_LE(l.origin_x, -0.3);
  EXPECT_LE(l.origin_y, 2.0);
  EXPECT_GE(l.origin_x + l.roots_x * l.root_size, 10.0);
  EXPECT_GE(l.origin_y + l.roots_y * l.root_size, 2.5);
  EXPECT_GE(l.root_size, 0.5);
  EXPECT_GT(l.roots_x, 1);
}

TEST(Lattice, LongThinBoxesKeepTheRootCountBounded) {
  // Within the bound the .oct reader accepts, with the origin snap's margin root included.
  for (const double ratio : {200.0, 255.0, 256.0, 1000.0, 1e9}) {
    SCOPED_TRACE(ratio);
    const Lattice l = Lattice::covering(0, 0, ratio, 1.0);
    EXPECT_LE(l.roots_x, kMaxRootsPerAxis);
    EXPECT_GE(l.origin_x + l.roots_x * l.root_size, ratio);
    EXPECT_GE(l.origin_y + l.roots_y * l.root_size, 1.0);
    EXPECT_LE(l.roots_y, 3);
  }
}

// mesher_roi's level L has cells of 1.01 x the shorter extent / 2^L: ours are never larger,
// and never less than half as wide.
TEST(Lattice, LevelsAreNeverCoarserThanTheReferencesLevels) {
  for (const double shorter : {1.0, 0.99, 1.0 / 1.01, 1.5, 3.0, 1e-7, 123456.0, 6.4e8}) {
    for (const double aspect : {1.0, 1.7, 40.0}) {
      SCOPED_TRACE(std::to_string(shorter) + " x " + std::to_string(aspect));
      const double xmax = 5.0 + shorter * aspect, ymax = -2.0 + shorter;
      const double reference_root = kReferenceRootFactor * std::min(xmax - 5.0, ymax + 2.0);
      const Lattice l = Lattice::covering(5.0, -2.0, xmax, ymax);
      int e;
      EXPECT_EQ(std::frexp(l.root_size, &e), 0.5);  // a power of two
      EXPECT_LE(l.root_size, reference_root);
      EXPECT_GT(l.root_size, 0.5 * reference_root);
    }
  }
}

TEST(Quadtree, FindLeafLocatesContainingLeaf) {
  Quadtree t;
  const Quadrant root{0, 0, 0, Location::Inside};
  // Leaves: children 0, 1, 3 of the root and the four grandchildren of child 2.
  for (int k = 0; k < 4; ++k) {
    if (k == 2) {
      for (int g = 0; g < 4; ++g) t.push(root.child(2).child(g), nullptr, nullptr);
    } else {
      t.push(root.child(k), nullptr, nullptr);
    }
  }
  const std::uint32_t h = root.side() / 2, q = h / 2;
  EXPECT_EQ(t.find_leaf(0, 0), 0);
  EXPECT_EQ(t.find_leaf(h, 0), 1);
  EXPECT_EQ(t.find_leaf(q, h), 3);      // grandchild 1 of child 2
  EXPECT_EQ(t.find_leaf(q, h + q), 5);  // grandchild 3 of child 2
  EXPECT_EQ(t.find_leaf(h + 5, h + 5), 6);
  EXPECT_EQ(t.find_leaf(-1, 0), -1);
  EXPECT_EQ(t.find_leaf(2 * h, 0), -1);
  EXPECT_EQ(t.max_level(), 2);
}


// A tree of leaves of mixed levels with some quadrants removed, as refinement leaves it.
Quadtree uneven_tree(std::uint32_t seed) {
  Quadtree t;
  std::uint32_t state = seed;
  auto next = [&state] { return state = state * 1664525u + 1013904223u; };
  std::vector<Quadrant> stack{Quadrant{0, 0, 0, Location::Inside}};
  while (!stack.empty()) {
    const Quadrant q = stack.back();
    stack.pop_back();
    if (q.level < 2 || (q.level < 7 && next() % 8 < 5)) {
      for (int k = 3; k >= 0; --k) stack.push_back(q.child(k));
    } else if (next() % 8 != 0) {
      t.push(q, nullptr, nullptr);
    }
  }
  return t;
}

// Calls probe(hint, px, py) 20000 times over tree t: a random hint leaf and a point on or next
// to the lattice lines of level 7 (every leaf's corners among them), or beyond the tree on any
// side.
template <class Probe>
void probe_tree(const Quadtree& t, std::uint32_t seed, Probe probe) {
  const std::int64_t side = Quadrant{}.side();
  const std::int64_t step = side >> 7;
  std::uint32_t state = seed;
  for (int trial = 0; trial < 20000; ++trial) {
    state = state * 1664525u + 1013904223u;
    const std::size_t hint = t.size() ? state % t.size() : 0;
    state = state * 1664525u + 1013904223u;
    const std::int64_t px = static_cast<std::int64_t>(state % 131) * step - step + static_cast<std::int64_t>(state >> 28) % 3 - 1;
    state = state * 1664525u + 1013904223u;
    const std::int64_t py = static_cast<std::int64_t>(state % 131) * step - step + static_cast<std::int64_t>(state >> 28) % 3 - 1;
    probe(hint, px, py);
  }
}

TEST(Quadtree, FindLeafNearAgreesWithFindLeafFromAnyHint) {
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    const Quadtree t = uneven_tree(seed);
    ASSERT_GT(t.size(), 50u);
    ASSERT_TRUE(std::is_sorted(t.keys.begin(), t.keys.end()));
    probe_tree(t, seed, [&](std::size_t hint, std::int64_t px, std::int64_t py) {
      ASSERT_EQ(t.find_leaf_near(hint, px, py), t.find_leaf(px, py)) << "seed " << seed << " hint " << hint << " at " << px << ", " << py;
    });
  }
}

// The bucket index finds the same leaf as the binary search, or the same absence (a removed
// quadrant, beyond the tree), from any hint; on a tree of one leaf too.
TEST(Quadtree, LeafLocatorAgreesWithFindLeaf) {
  std::vector<Quadtree> trees;
  for (std::uint32_t seed = 1; seed <= 5; ++seed) trees.push_back(uneven_tree(seed));
  trees.emplace_back();
  trees.back().push(Quadrant{0, 0, 0, Location::Inside}, nullptr, nullptr);
  for (std::size_t k = 0; k < trees.size(); ++k) {
    const Quadtree& t = trees[k];
    const LeafLocator locator(t);
    std::size_t found = 0;
    probe_tree(t, static_cast<std::uint32_t>(k + 11), [&](std::size_t hint, std::int64_t px, std::int64_t py) {
      const std::int64_t leaf = t.find_leaf(px, py);
      found += leaf >= 0;
      ASSERT_EQ(locator.find_leaf(hint, px, py), leaf) << "tree " << k << " hint " << hint << " at " << px << ", " << py;
    });
    EXPECT_GT(found, 10000u) << "tree " << k;  // most probes lie in a leaf
  }
}

}  // namespace
}  // namespace mixquad
