// Junctions (chains of segments meeting at T- and X-junctions between regions) and
// constraints (open polylines inside a region, --constraint): the faces found, the junctions
// refused, and meshes that keep every region's area and follow every constraint.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "../test_support.hpp"
#include "region_meshes.hpp"
#include "geometry/geometry.hpp"
#include "mixquad/io.hpp"
#include "mixquad/mixquad.hpp"
#include "mixquad/quality.hpp"

namespace mixquad {
namespace {

using test::area_by_label;
using test::mesh_of;

// An input of points and segments (0-based index pairs), as a .poly file lists them.
InputPolylines pslg(const std::vector<Point2>& points, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& segments) {
  InputPolylines in;
  in.file = "pslg.poly";
  in.points = points;
  for (const auto& [a, b] : segments) in.segments.push_back(InputSegment{a, b, 0});
  return in;
}

// A polyline through the points as a --constraint input.
InputPolylines polyline(const std::vector<Point2>& points) {
  InputPolylines in;
  in.file = "constraint.poly";
  in.points = points;
  for (std::uint32_t k = 0; k + 1 < points.size(); ++k) in.segments.push_back(InputSegment{k, k + 1, static_cast<int>(k) + 1});
  return in;
}

// The 10 x 10 square, split by the vertical line x = 4 into two faces meeting at T-junctions.
InputPolylines split_square() {
  return pslg({{0, 0}, {4, 0}, {10, 0}, {10, 10}, {4, 10}, {0, 10}},
              {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 0}, {1, 4}});
}

// The length of the mesh's edges lying along the polyline (both nodes and the midpoint within
// `tolerance` of it), each edge once.
double length_along(const Mesh& m, const std::vector<Point2>& line, double tolerance) {
  auto near = [&](double x, double y) {
    for (std::size_t k = 0; k + 1 < line.size(); ++k) {
      const Point2 &a = line[k], &b = line[k + 1];
      const double dx = b.x - a.x, dy = b.y - a.y;
      const double t = std::clamp(((x - a.x) * dx + (y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
      if (std::hypot(x - a.x - t * dx, y - a.y - t * dy) <= tolerance) return true;
    }
    return false;
  };
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    for (std::size_t k = 0; k < m.cell_size(c); ++k) {
      const std::uint32_t a = m.cell_begin(c)[k], b = m.cell_begin(c)[(k + 1) % m.cell_size(c)];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  double length = 0;
  for (const auto& [a, b] : edges) {
    const double ax = m.xy[2 * a], ay = m.xy[2 * a + 1], bx = m.xy[2 * b], by = m.xy[2 * b + 1];
    if (near(ax, ay) && near(bx, by) && near(0.5 * (ax + bx), 0.5 * (ay + by))) length += std::hypot(bx - ax, by - ay);
  }
  return length;
}

double polyline_length(const std::vector<Point2>& line) {
  double length = 0;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) length += std::hypot(line[k + 1].x - line[k].x, line[k + 1].y - line[k].y);
  return length;
}

std::string refusal(InputPolylines in, const std::vector<InputPolylines>& constraints = {}) {
  try {
    Options options;
    options.constraints = constraints;
    Domain::from_polylines(std::move(in), options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Junctions, TheGridOfNineSquaresHasNineRegionsOfTheirAreaAtEveryLevel) {
  const Domain domain = Domain::from_file(test::source_dir() + "/data/regions/grid_3x3.poly", Options{});
  EXPECT_TRUE(domain.has_junctions());
  EXPECT_EQ(domain.regions().size(), 9u);
  EXPECT_EQ(domain.num_interfaces(), 12u);  // the chains between neighbouring squares
  EXPECT_EQ(domain.num_constraints(), 0u);
  for (int s = 1; s <= 6; ++s) {
    SCOPED_TRACE("-s " + std::to_string(s));
    const MeshResult r = mesh_of(domain, s);
    const std::map<std::int32_t, double> area = area_by_label(r.mesh);
    ASSERT_EQ(area.size(), 9u);
    for (const auto& [label, a] : area) EXPECT_NEAR(a, 1.0, 1e-12) << "label " << label;
    // Every junction (the 16 lattice points but the 4 corners are junctions) is a node.
    std::size_t junctions = 0;
    for (std::size_t n = 0; n < r.mesh.num_nodes(); ++n) {
      const double x = r.mesh.xy[2 * n], y = r.mesh.xy[2 * n + 1];
      const bool corner = (x == 0 || x == 3) && (y == 0 || y == 3);
      junctions += !corner && x == std::round(x) && y == std::round(y);
    }
    EXPECT_EQ(junctions, 12u);
  }
}

TEST(Junctions, FacesAreChosenAsForLoops) {
  // The split square with a small square inside its left face: nested in one component, that
  // face is a hole (even-odd), a region when seeded.
  InputPolylines in = split_square();
  const std::vector<Point2> inner = test::square(1, 4, 2);
  for (std::uint32_t k = 0; k < 4; ++k) {
    in.points.push_back(inner[k]);
    in.segments.push_back(InputSegment{6 + k, 6 + (k + 1) % 4, 0});
  }
  const Domain holed = Domain::from_polylines(in, Options{});
  EXPECT_EQ(holed.regions().size(), 2u);
  EXPECT_DOUBLE_EQ(holed.area(), 96);
  in.region_seeds = {RegionSeed{{2, 5}, 7, 0.0, 0}, RegionSeed{{8, 5}, 3, 0.0, 0}};
  const Domain seeded = Domain::from_polylines(in, Options{});
  ASSERT_EQ(seeded.regions().size(), 3u);
  EXPECT_DOUBLE_EQ(seeded.area(), 100);
  const MeshResult r = mesh_of(seeded, 4);
  const std::map<std::int32_t, double> area = area_by_label(r.mesh);
  EXPECT_NEAR(area.at(7), 4, 1e-12);
  EXPECT_NEAR(area.at(3), 60, 1e-12);
  EXPECT_NEAR(area.at(0), 36, 1e-12);
  // A hole point removes the face it lies in, whatever the nesting.
  in.region_seeds.clear();
  in.holes = {{8, 5}};
  in.hole_line = {0};
  EXPECT_DOUBLE_EQ(Domain::from_polylines(in, Options{}).area(), 40);
}

TEST(Junctions, AJunctionWhereTheDomainTouchesItselfIsRefused) {
  // The hole re-uses a vertex of the outline: the domain is pinched there.
  const std::string shared = test::shared_dir();
  if (!shared.empty()) {
    const std::string why = refusal(read_input(shared + "/data/bad/bad_hole_sharing_outer_vertex.poly"));
    EXPECT_NE(why.find("vertex 1 is a junction of 4 segments where the domain touches itself"), std::string::npos) << why;
  }
  // A 2 x 2 grid with hole points in two opposite cells: the others meet at a point only.
  InputPolylines grid = pslg({{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}, {0, 2}, {1, 2}, {2, 2}},
                             {{0, 1}, {1, 2}, {3, 4}, {4, 5}, {6, 7}, {7, 8}, {0, 3}, {3, 6}, {1, 4}, {4, 7}, {2, 5}, {5, 8}});
  EXPECT_EQ(refusal(grid), "accepted");
  grid.holes = {{0.5, 0.5}, {1.5, 1.5}};
  grid.hole_line = {0, 0};
  const std::string why = refusal(grid);
  EXPECT_NE(why.find("vertex 5 is a junction of 4 segments where the domain touches itself"), std::string::npos) << why;
}

TEST(Junctions, ALineJoiningAHoleToTheOutlineIsAConstraint) {
  // One face on both sides of the bridge: it parts nothing, the mesh follows it. Joined to the
  // outline, the inner square is a face of the same drawing (domain by the depth rule): a hole
  // point makes it a hole.
  InputPolylines in = pslg({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {4, 4}, {6, 4}, {6, 6}, {4, 6}},
                           {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}});
  EXPECT_EQ(Domain::from_polylines(in, Options{}).regions().size(), 2u);
  in.holes = {{5, 5}};
  in.hole_line = {0};
  const Domain domain = Domain::from_polylines(in, Options{});
  EXPECT_EQ(domain.regions().size(), 1u);
  EXPECT_EQ(domain.num_constraints(), 1u);
  EXPECT_DOUBLE_EQ(domain.area(), 96);
  for (int s = 2; s <= 6; ++s) {
    const MeshResult r = mesh_of(domain, s);
    EXPECT_EQ(r.stats.check.unfollowed_constraints, 0u);
    EXPECT_NEAR(length_along(r.mesh, {{0, 0}, {4, 4}}, 1e-12), std::sqrt(32.0), 1e-9) << "-s " << s;
  }
}

TEST(Constraints, ACrackFromTheBoundaryAndAFloatingLineAreFollowedAtEveryLevel) {
  const std::vector<Point2> crack = {{5, 0}, {5.5, 3}, {6, 6.5}};  // from the middle of the bottom side
  const std::vector<Point2> fault = {{1.3, 7.1}, {3.2, 8.45}, {7.9, 8.05}};
  Options options;
  options.constraints = {polyline(crack), polyline(fault)};
  const Domain domain = Domain::from_polylines(test::make_input({test::square(0, 0, 10)}), options);
  EXPECT_EQ(domain.num_constraints(), 2u);
  EXPECT_EQ(domain.regions().size(), 1u);
  for (const auto& [all, surface] : {std::pair{0, 2}, {0, 4}, {0, 7}, {2, 5}, {4, 8}}) {
    SCOPED_TRACE("-a " + std::to_string(all) + " -s " + std::to_string(surface));
    const MeshResult r = mesh_of(domain, surface, all);
    EXPECT_EQ(r.stats.check.unfollowed_constraints, 0u);
    EXPECT_NEAR(area_by_label(r.mesh).at(0), 100, 1e-10);
    for (const auto* line : {&crack, &fault})
      EXPECT_NEAR(length_along(r.mesh, *line, 1e-11), polyline_length(*line), 1e-9);
    // The crack's tip and the fault's ends are nodes.
    std::size_t ends = 0;
    for (std::size_t n = 0; n < r.mesh.num_nodes(); ++n)
      for (const Point2& p : {crack.back(), fault.front(), fault.back()}) ends += r.mesh.xy[2 * n] == p.x && r.mesh.xy[2 * n + 1] == p.y;
    EXPECT_EQ(ends, 3u);
  }
}

TEST(Constraints, AConstraintPartsNoRegion) {
  // A closed ring inside the square, and a line across it from side to side: still one region
  // of the square's area, with a seed's label and size bound over all of it.
  InputPolylines ring = polyline({{4, 6}, {5, 6}, {5, 7}, {4, 7}, {4, 6}});
  ring.points.pop_back();
  ring.segments.back().b = 0;
  Options options;
  options.constraints = {ring, polyline({{0, 2}, {10, 3}})};
  InputPolylines square = test::make_input({test::square(0, 0, 10)});
  square.region_seeds = {RegionSeed{{1, 1}, 4, 0.5, 0}};
  const Domain domain = Domain::from_polylines(square, options);
  ASSERT_EQ(domain.regions().size(), 1u);
  EXPECT_EQ(domain.regions()[0].label, 4);
  EXPECT_DOUBLE_EQ(domain.area(), 100);
  EXPECT_EQ(domain.num_constraints(), 2u);
  const MeshResult r = mesh_of(domain, 3);
  EXPECT_EQ(r.stats.check.unfollowed_constraints, 0u);
  double largest = 0;
  for (std::size_t c = 0; c < r.mesh.num_cells(); ++c) largest = std::max(largest, cell_signed_area(r.mesh, c));
  EXPECT_LE(largest, 0.5);  // the bound holds on both sides of the line
  EXPECT_NEAR(length_along(r.mesh, {{4, 6}, {5, 6}, {5, 7}, {4, 7}, {4, 6}}, 1e-12), 4, 1e-9);
}

TEST(Constraints, AConstraintOutsideTheDomainIsRefused) {
  // Out through the square's corner (10, 0) and back in at (10, 10).
  const std::string why =
      refusal(test::make_input({test::square(0, 0, 10)}), {polyline({{5, 5}, {10, 0}, {12, 5}, {10, 10}})});
  EXPECT_EQ(why.rfind("constraint.poly:", 0), 0u) << why;
  EXPECT_NE(why.find("lies outside the domain"), std::string::npos) << why;
  // Vertices merged with the domain's keep their file's numbers in messages.
  const std::string crossing = refusal(test::make_input({test::square(0, 0, 10)}), {polyline({{0, 0}, {3, 3}, {3, 12}})});
  EXPECT_NE(crossing.find("vertex 2 of constraint.poly"), std::string::npos) << crossing;
}

TEST(Constraints, APolygonKeepsItsFaceWhenAConstraintSplitsItsFirstEdge) {
  const std::string path = ::testing::TempDir() + "/square.geojson";
  std::ofstream(path) << R"({"type": "Polygon", "coordinates": [[[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]]]})";
  Options options;
  options.constraints = {polyline({{5, 0}, {5, 5}})};
  const Domain domain = Domain::from_file(path, options);
  EXPECT_DOUBLE_EQ(domain.area(), 100);
  EXPECT_EQ(domain.num_constraints(), 1u);
}

TEST(Constraints, TheCheckerRefusesAMeshThatIgnoresAConstraint) {
  Options options;
  options.constraints = {polyline({{2.5, 2.5}, {7.5, 6.5}})};
  const Domain with = Domain::from_polylines(test::make_input({test::square(0, 0, 10)}), options);
  const Domain without = Domain::from_polylines(test::make_input({test::square(0, 0, 10)}), Options{});
  const MeshResult r = mesh_of(without, 4);
  const MeshCheckReport report = check_fitted_mesh(r.mesh, with);
  EXPECT_FALSE(report.valid());
  EXPECT_EQ(report.unfollowed_constraints, 1u);
  EXPECT_NE(report.problems().find("unfollowed_constraints"), std::string::npos);
}

TEST(Constraints, BadConstraintsAreRefusedNamingTheirFile) {
  const InputPolylines square = test::make_input({test::square(0, 0, 10)});
  std::string why = refusal(square, {polyline({{5, 5}, {12, 5}})});
  EXPECT_EQ(why.rfind("constraint.poly:1: ", 0), 0u) << why;
  EXPECT_NE(why.find("cross or touch"), std::string::npos) << why;
  why = refusal(square, {polyline({{5, 5}, {5, 5}})});
  EXPECT_EQ(why, "constraint.poly:1: segment has zero length");
  InputPolylines missing = polyline({{5, 5}, {6, 6}});
  missing.segments[0].b = 7;
  EXPECT_EQ(refusal(square, {missing}), "constraint.poly:1: segment uses a vertex that does not exist");
  // Two constraints crossing each other.
  why = refusal(square, {polyline({{2, 2}, {8, 8}}), polyline({{2, 8}, {8, 2}})});
  EXPECT_NE(why.find("vertex 1 of constraint.poly and vertex 1 of constraint.poly cross or touch"), std::string::npos)
      << why;
}

// Inputs the stress campaign's junction and constraint families found meshes refused by the
// checker for (tests/stress/regressions/junctions/): a bridge's edges recombined away, a
// constraint's chord across collinear vertices measured segment by segment, an edge's
// midpoint an ulp off its constraint at 1e9.
TEST(Junctions, StressRegressionsGiveValidMeshes) {
  const std::string dir = test::source_dir() + "/tests/stress/regressions/junctions/";
  struct Case {
    const char* file;
    int all, surface;
    const char* constraints;
  };
  for (const Case& c : {Case{"bridge_recombined_s1_0.poly", 0, 4, nullptr}, Case{"chord_over_collinear_s1_19.poly", 2, 7, nullptr},
                        Case{"constraint_at_1e9_s1_20.poly", 5, 5, "constraint_at_1e9_s1_20_constraints.poly"}}) {
    SCOPED_TRACE(c.file);
    Options options;
    if (c.constraints) options.constraints = {read_input(dir + c.constraints)};
    const Domain domain = Domain::from_file(dir + c.file, options);
    const MeshResult r = mesh_of(domain, c.surface, c.all);  // throws if the checker refuses the mesh
    EXPECT_TRUE(r.stats.check.valid());
    EXPECT_EQ(r.stats.check.unfollowed_constraints, 0u);
  }
}

}  // namespace
}  // namespace mixquad
