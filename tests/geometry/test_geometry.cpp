// Domain validation, orientation, nesting and the exact queries, on every kernel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../test_support.hpp"
#include "geometry/geometry.hpp"

namespace mixquad {
namespace {

using test::make_input;
using test::square;

class GeometryOnKernel : public ::testing::TestWithParam<Kernel> {
 protected:
  std::unique_ptr<Geometry> build(const InputPolylines& in) { return make_geometry(in, GetParam(), FeatureAngles{}); }
  std::string error_of(const InputPolylines& in) {
    try {
      build(in);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_P(GeometryOnKernel, SquareWithHole) {
  auto g = build(make_input({square(0, 0, 3), square(1, 1, 1, true)}));
  EXPECT_EQ(g->boundary().num_loops(), 2u);
  EXPECT_DOUBLE_EQ(g->boundary().area, 8.0);
  EXPECT_TRUE(g->contains({0.5, 0.5}));
  EXPECT_FALSE(g->contains({1.5, 1.5}));
  EXPECT_FALSE(g->contains({3.5, 1.5}));
  EXPECT_EQ(std::count(g->boundary().is_feature.begin(), g->boundary().is_feature.end(), 1), 8);
  EXPECT_TRUE(g->warnings().empty());
}

// Two squares side by side, `gap` ulps apart at x = 1025: refused within an ulp and a half,
// meshed with a warning within boundary fitting's eight-ulp clearance (no node fits between
// the walls there), meshed silently beyond it.
TEST_P(GeometryOnKernel, WallsAFewUlpsApartAreWarnedOf) {
  const double ulp = std::nextafter(1025.0, 2e3) - 1025.0;
  auto pair = [&](double gap) { return make_input({square(1024, 1024, 1), square(1025 + gap * ulp, 1024.25, 0.5)}); };
  EXPECT_NE(error_of(pair(1)).find("within 1.5 ulps"), std::string::npos);
  const auto warned = build(pair(3));
  ASSERT_EQ(warned->warnings().size(), 1u);
  EXPECT_NE(warned->warnings()[0].find("3.0 ulps from a segment not its own"), std::string::npos) << warned->warnings()[0];
  EXPECT_TRUE(build(pair(40))->warnings().empty());
}

TEST_P(GeometryOnKernel, ClockwiseOuterLoopIsReorientedWithAWarning) {
  auto g = build(make_input({square(0, 0, 2, true)}));
  EXPECT_DOUBLE_EQ(g->boundary().area, 4.0);
  ASSERT_EQ(g->warnings().size(), 1u);
  EXPECT_NE(g->warnings()[0].find("re-oriented"), std::string::npos);
}

TEST_P(GeometryOnKernel, IslandInsideAHoleIsPartOfTheDomain) {
  auto g = build(make_input({square(0, 0, 10), square(2, 2, 6, true), square(4, 4, 2)}));
  EXPECT_TRUE(g->contains({1, 1}));
  EXPECT_FALSE(g->contains({3, 3}));
  EXPECT_TRUE(g->contains({5, 5}));
  EXPECT_DOUBLE_EQ(g->boundary().area, 100 - 36 + 4);
}

TEST_P(GeometryOnKernel, HolePointsFollowTrianglesRule) {
  // The inner square has no hole point: with hole points given it stays part of the domain,
  // so its loop has the domain on both sides: an interface between two regions.
  auto regions = build(make_input({square(0, 0, 10), square(2, 2, 2), square(6, 6, 2)}, {{7, 7}}));
  EXPECT_TRUE(regions->contains({3, 3}));
  EXPECT_FALSE(regions->contains({7, 7}));
  const Boundary& b = regions->boundary();
  ASSERT_EQ(b.regions.size(), 2u);
  EXPECT_DOUBLE_EQ(b.regions[0].area, 100 - 4 - 4);
  EXPECT_DOUBLE_EQ(b.regions[1].area, 4);
  EXPECT_DOUBLE_EQ(b.area, 96);
  EXPECT_EQ(regions->region_at({3, 3}), 1);
  EXPECT_EQ(regions->region_at({1, 1}), 0);
  EXPECT_EQ(b.num_outer_loops(), 2u);
  ASSERT_EQ(b.num_loops(), 3u);
  EXPECT_TRUE(b.is_interface(1));
  // A hole point in each inner loop carves both.
  auto g = build(make_input({square(0, 0, 10), square(2, 2, 2), square(6, 6, 2)}, {{3, 3}, {7, 7}}));
  EXPECT_FALSE(g->contains({3, 3}));
  EXPECT_DOUBLE_EQ(g->boundary().area, 92.0);
}

TEST_P(GeometryOnKernel, RejectsBadDomains) {
  // Bow-tie.
  EXPECT_NE(error_of(make_input({{{0, 0}, {10, 10}, {10, 0}, {0, 10}}})).find("intersects itself"), std::string::npos);
  // Hole touching the outer boundary.
  EXPECT_NE(error_of(make_input({square(0, 0, 10), {{5, 0}, {6, 2}, {4, 2}}})).find("cross or touch"),
            std::string::npos);
  // Overlapping holes.
  EXPECT_NE(error_of(make_input({square(0, 0, 10), square(2, 2, 3, true), square(4, 4, 3, true)})).find("cross or touch"),
            std::string::npos);
  // Everything is a hole.
  EXPECT_NE(error_of(make_input({square(0, 0, 1)}, {{0.5, 0.5}})).find("domain is empty"), std::string::npos);
  // Hole point on the boundary.
  EXPECT_NE(error_of(make_input({square(0, 0, 1)}, {{0.5, 0.0}})).find("on the boundary"), std::string::npos);
  // A spike folding back onto itself: collinear neighbours going back.
  EXPECT_NE(error_of(make_input({{{0, 0}, {4, 0}, {4, 4}, {2, 4}, {2, 6}, {2, 5}, {0, 4}}})).find("intersects itself"),
            std::string::npos);
}

TEST_P(GeometryOnKernel, ErrorsNameTheFileAndLine) {
  const std::string e = error_of(make_input({{{0, 0}, {10, 10}, {10, 0}, {0, 10}}}));
  EXPECT_EQ(e.rfind("test.poly:", 0), 0u) << e;
}

TEST_P(GeometryOnKernel, BoundaryOnABoxEdgeDoesNotCrossTheOpenBox) {
  auto g = build(make_input({square(0, 0, 2)}));
  std::vector<std::uint32_t> segs;
  g->segments_in_open_box(Box{0, 0, 1, 1}, segs);
  EXPECT_TRUE(segs.empty());
  g->segments_in_open_box(Box{-0.5, -0.5, 0.5, 0.5}, segs);
  EXPECT_EQ(segs.size(), 2u);
  segs.clear();
  // Touching the box only at its corner.
  g->segments_in_open_box(Box{2, 2, 3, 3}, segs);
  EXPECT_TRUE(segs.empty());
}

TEST_P(GeometryOnKernel, FeaturesUseTheAngleRange) {
  // A square with a vertex 1 degree off straight in the middle of its bottom edge.
  const double dy = std::tan(1.0 * M_PI / 180.0);
  auto in = make_input({{{0, 0}, {1, -dy}, {2, 0}, {2, 2}, {0, 2}}});
  auto g = make_geometry(in, GetParam(), FeatureAngles{175, 185});
  const auto& f = g->boundary().is_feature;
  EXPECT_EQ(std::count(f.begin(), f.end(), 1), 4);
  auto strict = make_geometry(in, GetParam(), FeatureAngles{179.5, 180.5});
  EXPECT_EQ(std::count(strict->boundary().is_feature.begin(), strict->boundary().is_feature.end(), 1), 5);
}

std::string kernel_name(const ::testing::TestParamInfo<Kernel>& info) {
  switch (info.param) {
    case Kernel::Fast: return "fast";
    case Kernel::Epeck: return "epeck";
    case Kernel::Epick: break;
  }
  return "epick";
}

// contains() casts its ray towards the nearest side of the boundary's box: points all over a
// comb-like domain with holes (every ray direction taken, rays along edges and through
// vertices) must agree with an independent even-odd count over every segment.
TEST_P(GeometryOnKernel, ContainsAgreesWithBruteForceInEveryRayDirection) {
  std::vector<std::vector<Point2>> loops{{{0, 0}, {10, 0}, {10, 3}, {9, 3}, {9, 1}, {8, 1}, {8, 3}, {7, 3}, {7, 1}, {6, 1},
                                          {6, 3}, {0, 3}}};
  loops.push_back(square(1, 1, 1, true));
  loops.push_back(square(3, 1.5, 1, true));
  const InputPolylines in = make_input(loops);
  auto g = build(in);
  auto brute = [&](const Point2& p) {
    bool inside = false;
    for (const InputSegment& s : in.segments) {
      const Point2 a = in.points[s.a], b = in.points[s.b];
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
    }
    return inside;
  };
  int checked = 0;
  for (int i = 1; i < 100; ++i)
    for (int j = 1; j < 30; ++j) {
      const Point2 p{i * 0.1 + 0.013, j * 0.1 + 0.007};  // off every segment and vertex
      EXPECT_EQ(g->contains(p), brute(p)) << p.x << "," << p.y;
      ++checked;
    }
  // On the lines of edges and vertices (rays running along them), but not on the boundary.
  for (const Point2& p : {Point2{0.5, 1}, Point2{2.5, 1}, Point2{5.5, 1}, Point2{9.5, 2}, Point2{5, 3 - 1e-9}, Point2{1, 0.5}})
    EXPECT_EQ(g->contains(p), brute(p)) << p.x << "," << p.y;
  EXPECT_GT(checked, 2000);
}

INSTANTIATE_TEST_SUITE_P(Kernels, GeometryOnKernel, ::testing::Values(Kernel::Epick, Kernel::Epeck, Kernel::Fast),
                         kernel_name);

}  // namespace
}  // namespace mixquad
