// The band's building blocks: exact triangulation with points on segments, recombination,
// constrained smoothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "boundary/recombine.hpp"
#include "core/measures.hpp"
#include "mesh/keep_cells.hpp"
#include "geometry/constrained_triangulation.hpp"
#include "mixquad/mesh_check.hpp"
#include "mixquad/quality.hpp"
#include "smooth/smooth.hpp"

namespace mixquad {
namespace {

TEST(ConstrainedTriangulation, PointsOnASegmentMakeNoSliver) {
  // A long thin triangle whose long side carries points constructed on it: in doubles most of
  // them are off the side by a rounding error; built exactly, none may form a sliver.
  std::vector<TriangulationPoint> pts{{{0.1, 0.1}}, {{10.3, 0.7}}, {{5.0, 3.0}}};
  std::vector<std::array<std::uint32_t, 2>> constraints;
  std::uint32_t last = 0;
  for (int i = 1; i < 50; ++i) {
    const double t = i / 50.0;
    pts.push_back(TriangulationPoint{{0.1 + t * 10.2, 0.1 + t * 0.6}, 0, 1, t});
    constraints.push_back({last, static_cast<std::uint32_t>(pts.size() - 1)});
    last = static_cast<std::uint32_t>(pts.size() - 1);
  }
  constraints.push_back({last, 1});
  constraints.push_back({1, 2});
  constraints.push_back({2, 0});
  const TriangulationResult r = constrained_triangulation(pts, constraints);
  EXPECT_EQ(r.points.size(), pts.size());
  EXPECT_EQ(r.triangles.size(), 50u);  // a fan from the apex: n - 2 triangles
  for (const auto& t : r.triangles) {
    const Point2 &a = r.points[t[0]], &b = r.points[t[1]], &c = r.points[t[2]];
    EXPECT_GT((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x), 1e-6);
  }
  EXPECT_EQ(r.num_regions, 1u);
}

TEST(ConstrainedTriangulation, ConstraintsSeparateRegions) {
  // A square split by a constrained diagonal: two regions.
  std::vector<TriangulationPoint> pts{{{0, 0}}, {{1, 0}}, {{1, 1}}, {{0, 1}}};
  const TriangulationResult r = constrained_triangulation(pts, {{0, 2}});
  EXPECT_EQ(r.triangles.size(), 2u);
  EXPECT_EQ(r.num_regions, 2u);
}

TEST(Recombine, TwoRightTrianglesBecomeASquare) {
  const std::vector<double> xy{0, 0, 1, 0, 1, 1, 0, 1};
  PolygonList out;
  recombine_triangles(xy, {{0, 1, 2}, {0, 2, 3}}, {}, RecombineRules{0.4, false}, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out.offset[1], 4u);
  EXPECT_NEAR(worst_corner_sine(xy.data(), out.node.data(), 4), 1.0, 1e-12);
}

TEST(Recombine, NeverPairsTrianglesOfDifferentParts) {
  // The square's two halves lie in two regions: its diagonal is an interface.
  const std::vector<double> xy{0, 0, 1, 0, 1, 1, 0, 1};
  PolygonList out;
  recombine_triangles(xy, {{0, 1, 2}, {0, 2, 3}}, {4, 7}, RecombineRules{0.4, false}, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out.part, (std::vector<std::uint32_t>{4, 7}));
}

TEST(Recombine, RefusesANonConvexQuad) {
  // The union of these two triangles has a reflex corner at node 2.
  const std::vector<double> xy{0, 0, 2, 0, 1, 0.2, 1, 2};
  PolygonList out;
  recombine_triangles(xy, {{0, 1, 2}, {0, 2, 3}}, {}, RecombineRules{0.1, false}, out);
  EXPECT_EQ(out.size(), 2u);
}

TEST(Recombine, AugmentingPathsPairTheTrianglesTheGreedyPairingLeaves) {
  // A strip of four triangles: a unit square (b-d its diagonal) with a triangle on its left and
  // right sides. The greedy pairing takes the square first and leaves both ends; the augmenting
  // path end, square's halves, end pairs all four (quads with a 148-degree corner, SJ 0.53).
  //   node:                  a     b     c     d       e          f
  const std::vector<double> xy{0, 0, 1, 0, 1, 1, 0, 1, -0.8, 0.5, 1.8, 0.5};
  const std::vector<std::array<std::uint32_t, 3>> strip{{4, 0, 3}, {0, 1, 3}, {1, 2, 3}, {1, 5, 2}};
  PolygonList greedy;
  recombine_triangles(xy, strip, {}, RecombineRules{0.4, false}, greedy);
  EXPECT_EQ(greedy.size(), 3u) << "the square and two triangles";
  PolygonList augmented;
  recombine_triangles(xy, strip, {}, RecombineRules{0.4, true}, augmented);
  ASSERT_EQ(augmented.size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_EQ(augmented.offset[c + 1] - augmented.offset[c], 4u);
    EXPECT_GE(worst_corner_sine(xy.data(), augmented.node.data() + augmented.offset[c], 4), 0.4);
  }
}

// A pentagon cut into a quad (nodes 3, 4, 0, 1; scaled Jacobian 0.91) and a triangle (1, 2, 3)
// whose worst corner is 26 degrees; the cut along 0-2 makes the triangle 0, 1, 2 (42 degrees at
// worst) and a quad of scaled Jacobian 0.80. Apart, a parallelogram of 40 and 140 degrees, the
// band's worst quad, which lets the cut lower the pentagon's quad to 0.75.
Mesh badly_cut_pentagon(std::uint32_t triangle_region = 0) {
  Mesh m;
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.1, 1.0}, {0.5, 1.35}, {-0.1, 1.0}}) m.add_node(x, y);
  const double c = std::cos(40 * M_PI / 180), s = std::sin(40 * M_PI / 180);
  for (const auto& [x, y] : {std::pair{10.0, 0.0}, {11.0, 0.0}, {11 + c, s}, {10 + c, s}}) m.add_node(x, y);
  const std::uint32_t quad[4] = {3, 4, 0, 1}, triangle[3] = {1, 2, 3}, apart[4] = {5, 6, 7, 8};
  m.add_cell(quad, quad + 4, 0, kNoLeaf);
  m.add_cell(triangle, triangle + 3, 0, kNoLeaf, triangle_region);
  m.add_cell(apart, apart + 4, 0, kNoLeaf);
  m.region_label = {0, 1};
  return m;
}

// The worst corner sine of the pentagon's two cells.
double worst_corner(const Mesh& m) {
  double worst = 1;
  for (std::size_t c = 0; c < 2; ++c) worst = std::min(worst, worst_corner_sine(m.xy.data(), m.cell_begin(c), m.cell_size(c)));
  return worst;
}

TEST(RecutQuadTrianglePairs, CutsThePentagonWhereItsWorstCornerIsBest) {
  Mesh m = badly_cut_pentagon();
  EXPECT_LT(worst_corner(m), 0.44);
  EXPECT_EQ(recut_quad_triangle_pairs(m, 0.75), 1u);
  EXPECT_GT(worst_corner(m), 0.66);
  ASSERT_EQ(m.num_cells(), 3u);
  EXPECT_EQ(m.cell_size(0), 4u);
  EXPECT_EQ(m.cell_size(1), 3u);
  EXPECT_GE(worst_corner_sine(m.xy.data(), m.cell_begin(0), 4), 0.75);
  EXPECT_TRUE(check_mesh(m).valid()) << check_mesh(m).problems();
  // The same outlines: the pentagon's five edges, the parallelogram's four.
  EXPECT_EQ(check_mesh(m).boundary_edges, 9u);
}

TEST(RecutQuadTrianglePairs, KeepsTheBandsWorstQuad) {
  // Without the parallelogram the pentagon's quad (0.91) is the band's worst: the cut would
  // lower it to 0.80, and is not made.
  Mesh m = badly_cut_pentagon();
  keep_cells(m, [](std::size_t c) { return c < 2; }, [](std::uint32_t n) { return n; }, [&m](std::size_t c) { return m.cell_region[c]; });
  ASSERT_EQ(m.num_cells(), 2u);
  EXPECT_EQ(recut_quad_triangle_pairs(m, 0.75), 0u);
}

TEST(RecutQuadTrianglePairs, KeepsAKeptEdgeAndAnInterface) {
  // The shared edge 1-3 must stay, or the two cells lie in two regions.
  Mesh kept = badly_cut_pentagon();
  EXPECT_EQ(recut_quad_triangle_pairs(kept, 0.75, [](std::uint32_t a, std::uint32_t b) { return std::min(a, b) == 1 && std::max(a, b) == 3; }), 0u);
  Mesh interface = badly_cut_pentagon(1);
  EXPECT_EQ(recut_quad_triangle_pairs(interface, 0.75), 0u);
}

// A band kite with corners of 90 (bottom), 65, 140 (top) and 65 degrees, and apart from it a
// band triangle whose smallest corner is `triangle_smallest_deg` (an isosceles triangle).
Mesh kite_beside_triangle(double triangle_smallest_deg) {
  Mesh m;
  const double top = 1 + 1 / std::tan(70 * M_PI / 180);
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, {1.0, 1.0}, {0.0, top}, {-1.0, 1.0}}) m.add_node(x, y);
  const double half = triangle_smallest_deg * M_PI / 360;  // the apex corner is the smallest
  for (const auto& [x, y] : {std::pair{10.0, 0.0}, {10 + 2 * std::sin(half), 0.0}, {10 + std::sin(half), std::cos(half)}})
    m.add_node(x, y);
  const std::uint32_t kite[4] = {0, 1, 2, 3}, triangle[3] = {4, 5, 6};
  m.add_cell(kite, kite + 4, 0, kNoLeaf);
  m.add_cell(triangle, triangle + 3, 0, kNoLeaf);
  m.region_label = {0};
  return m;
}

TEST(SplitPoorQuads, CutsAQuadOutsideFortyFiveToOneThirtyFiveIntoGoodTriangles) {
  // Along the diagonal through the 140-degree corner: triangles of 45, 65 and 70 degrees.
  Mesh m = kite_beside_triangle(41);
  EXPECT_NEAR(quality_report(m).max_angle, 140, 1e-9);
  EXPECT_EQ(split_poor_quads(m), 1u);
  ASSERT_EQ(m.num_cells(), 3u);
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(m.cell_size(c), 3u);
    EXPECT_GE(cell_min_angle_deg(m, c), 41 - 1e-9);
  }
  EXPECT_NEAR(quality_report(m).max_angle, 70, 1e-9);  // the kite's top corner, halved
  EXPECT_TRUE(check_mesh(m).valid()) << check_mesh(m).problems();
  EXPECT_EQ(check_mesh(m).boundary_edges, 7u);  // the kite's four edges, the triangle's three
}

TEST(SplitPoorQuads, KeepsTheBandsSmallestAngleAndGoodQuads) {
  // The kite's triangles would have a 45-degree corner, below the band's smallest (50).
  Mesh sharp = kite_beside_triangle(50);
  EXPECT_EQ(split_poor_quads(sharp), 0u);
  EXPECT_EQ(sharp.cell_size(0), 4u);
  // A square is left a quad.
  Mesh square;
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}) square.add_node(x, y);
  const std::uint32_t q[4] = {0, 1, 2, 3};
  square.add_cell(q, q + 4, 0, kNoLeaf);
  square.region_label = {0};
  EXPECT_EQ(split_poor_quads(square), 0u);
}

// A 6x6 grid of quads over [0,6]^2, interior nodes jittered; the bottom row's inner nodes
// (jittered along x) slide along the bottom side, corners are fixed.
struct JitteredGrid {
  Mesh mesh;
  Boundary boundary;
  std::vector<NodeMotion> motion;
};

JitteredGrid jittered_grid() {
  JitteredGrid g;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.35, 0.35);
  for (int j = 0; j <= 6; ++j)
    for (int i = 0; i <= 6; ++i) {
      const bool inner = i > 0 && i < 6 && j > 0 && j < 6;
      g.mesh.add_node(i + (inner || (j == 0 && i > 0 && i < 6) ? jitter(rng) : 0), j + (inner ? jitter(rng) : 0));
    }
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) {
      const std::uint32_t a = j * 7 + i, n[4] = {a, a + 1, a + 8, a + 7};
      g.mesh.add_cell(n, n + 4, 0, kNoLeaf);
    }
  g.boundary.points = {{0, 0}, {6, 0}};
  g.boundary.next = {1, 0};
  g.motion.resize(g.mesh.num_nodes());
  for (std::uint32_t n = 0; n < g.mesh.num_nodes(); ++n) {
    const int i = n % 7, j = n / 7;
    if (i > 0 && i < 6 && j > 0 && j < 6) g.motion[n].kind = NodeMotion::Kind::Free;
    if (j == 0 && i > 0 && i < 6) g.motion[n] = NodeMotion{NodeMotion::Kind::Sliding, 0, 1};
  }
  return g;
}

double worst_cell(const Mesh& mesh) {
  double worst = 1;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) worst = std::min(worst, cell_quality(mesh, c));
  return worst;
}

TEST(Smooth, NeverLowersTheWorstCellAndKeepsBoundaryNodesOnTheirPiece) {
  JitteredGrid g = jittered_grid();
  const double before = worst_cell(g.mesh);
  const SmoothStats s = smooth(g.mesh, g.boundary, g.motion, std::vector<char>(g.mesh.num_nodes(), 1), 20, 0.55);
  const double after = worst_cell(g.mesh);
  EXPECT_GT(s.moves, 0u);
  EXPECT_GE(after, before);
  EXPECT_GT(after, 0.8);
  for (int i = 0; i <= 6; ++i) EXPECT_EQ(g.mesh.xy[2 * i + 1], 0.0) << "bottom node " << i << " left its side";
  EXPECT_TRUE(check_mesh(g.mesh).valid());
}

// Sliding nodes go only where may_slide_to allows (boundary fitting forbids the walls' margin).
// Two unit quads side by side; their shared bottom node starts at x = 0.3 on the bottom side
// (0,0)-(2,0) and would slide to about x = 1.
TEST(Smooth, SlidingNodesGoOnlyWhereTheGuardAllows) {
  auto slide = [](const SlideCheck& guard) {
    Mesh mesh;
    for (const auto& [x, y] : {std::pair{0.0, 0.0}, {0.3, 0.0}, {2.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}, {2.0, 1.0}})
      mesh.add_node(x, y);
    const std::uint32_t left[] = {0, 1, 4, 3}, right[] = {1, 2, 5, 4};
    mesh.add_cell(left, left + 4, 0, kNoLeaf);
    mesh.add_cell(right, right + 4, 0, kNoLeaf);
    Boundary b;
    b.points = {{0, 0}, {2, 0}};
    b.next = {1, 0};
    std::vector<NodeMotion> motion(mesh.num_nodes());
    motion[1] = NodeMotion{NodeMotion::Kind::Sliding, 0, 1};
    smooth(mesh, b, motion, std::vector<char>(mesh.num_nodes(), 1), 20, 0.55, guard);
    EXPECT_EQ(mesh.xy[3], 0.0);
    return mesh.xy[2];
  };
  EXPECT_GT(slide({}), 0.8);
  EXPECT_EQ(slide([](const Point2&, const NodeMotion&) { return false; }), 0.3);
  const double kept_left = slide([](const Point2& p, const NodeMotion&) { return p.x < 0.6; });
  EXPECT_GT(kept_left, 0.3);
  EXPECT_LT(kept_left, 0.6);
}

}  // namespace
}  // namespace mixquad
