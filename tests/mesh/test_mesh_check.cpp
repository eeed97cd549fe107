// The library's mesh checker (check_mesh, check_fitted_mesh) on hand-made meshes: every
// criterion made to fire on a small broken mesh, next to its valid neighbour that must pass.
// A broken mesh must fail exactly the criterion it was made for; where geometry makes others
// fire with it (a zero-length edge between two nodes is a duplicate node too), the test names
// the whole set.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "../test_support.hpp"
#include "mixquad/mesh_check.hpp"
#include "mixquad/mixquad.hpp"

namespace mixquad {
namespace {

// Builds a mesh from corner coordinates: cell() reuses the node at a position, new_node()
// makes a second node there.
class MeshBuilder {
 public:
  std::uint32_t node(double x, double y) {
    const auto key = std::make_pair(x, y);
    const auto it = ids_.find(key);
    if (it != ids_.end()) return it->second;
    const std::uint32_t id = mesh_.add_node(x, y);
    ids_.emplace(key, id);
    return id;
  }
  std::uint32_t new_node(double x, double y) { return mesh_.add_node(x, y); }
  MeshBuilder& cell(std::initializer_list<Point2> corners) {
    std::vector<std::uint32_t> ids;
    for (const Point2& p : corners) ids.push_back(node(p.x, p.y));
    return cell_of(ids);
  }
  MeshBuilder& cell_of(const std::vector<std::uint32_t>& ids) {
    mesh_.add_cell(ids.begin(), ids.end(), 0, kNoLeaf);
    return *this;
  }
  // The cells of the grid xs x ys for which keep(i, j) holds (cell i, j spans xs[i]..xs[i+1],
  // ys[j]..ys[j+1]); only the nodes of kept cells are made.
  MeshBuilder& grid(const std::vector<double>& xs, const std::vector<double>& ys,
                    const std::function<bool(std::size_t, std::size_t)>& keep = nullptr) {
    for (std::size_t j = 0; j + 1 < ys.size(); ++j)
      for (std::size_t i = 0; i + 1 < xs.size(); ++i)
        if (!keep || keep(i, j))
          cell({{xs[i], ys[j]}, {xs[i + 1], ys[j]}, {xs[i + 1], ys[j + 1]}, {xs[i], ys[j + 1]}});
    return *this;
  }
  Mesh& mesh() { return mesh_; }

 private:
  Mesh mesh_;
  std::map<std::pair<double, double>, std::uint32_t> ids_;
};

// Moves the node at `from` (which must exist) to `to`.
void move_node(Mesh& mesh, Point2 from, Point2 to) {
  for (std::size_t n = 0; n < mesh.num_nodes(); ++n)
    if (mesh.xy[2 * n] == from.x && mesh.xy[2 * n + 1] == from.y) {
      mesh.xy[2 * n] = to.x;
      mesh.xy[2 * n + 1] = to.y;
      return;
    }
  ADD_FAILURE() << "no node at (" << from.x << ", " << from.y << ")";
}

// The validity criteria a report fails, by the names problems() uses.
std::set<std::string> fired(const MeshCheckReport& r) {
  std::set<std::string> s;
  auto add = [&](const char* name, bool failed) {
    if (failed) s.insert(name);
  };
  add("inverted", r.inverted != 0);
  add("degenerate", r.degenerate != 0);
  add("bad_edges", r.bad_edges != 0);
  add("hanging_nodes", r.hanging_nodes != 0);
  add("duplicate_nodes", r.duplicate_nodes != 0);
  add("unused_nodes", r.unused_nodes != 0);
  add("open_boundary_nodes", r.open_boundary_nodes != 0);
  add("boundary_loops", r.boundary_loops != r.input_loops);
  add("nodes_off_boundary", r.nodes_off_boundary != 0);
  add("missing_features", r.missing_features != 0);
  add("cells_outside", r.cells_outside != 0);
  add("area_error", r.area_error > r.area_tolerance);
  return s;
}

// The report fails exactly `want`; valid() and problems() agree, and problems() names each.
void expect_fired(const MeshCheckReport& r, const std::set<std::string>& want) {
  EXPECT_EQ(fired(r), want) << "problems: " << r.problems();
  EXPECT_EQ(r.valid(), want.empty()) << r.problems();
  EXPECT_EQ(r.problems().empty(), want.empty()) << r.problems();
  for (const std::string& name : want)
    EXPECT_NE(r.problems().find(name + "="), std::string::npos) << "problems() does not name " << name << ": "
                                                                 << r.problems();
}

void expect_valid(const MeshCheckReport& r) { expect_fired(r, {}); }

// ---------------------------------------------------------------------------------------
// check_mesh

TEST(MeshCheck, ValidMeshesPassWithAnEmptyProblemList) {
  MeshBuilder square;
  square.cell({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const MeshCheckReport one = check_mesh(square.mesh());
  expect_valid(one);
  EXPECT_TRUE(one.problems().empty());
  EXPECT_EQ(one.boundary_edges, 4u);
  EXPECT_EQ(one.nonconvex, 0u);

  MeshBuilder grid;
  grid.grid({0, 1, 2}, {0, 1, 2});
  const MeshCheckReport four = check_mesh(grid.mesh());
  expect_valid(four);
  EXPECT_EQ(four.boundary_edges, 8u);

  MeshBuilder mixed;  // a quad and two triangles
  mixed.cell({{0, 0}, {1, 0}, {1, 1}, {0, 1}}).cell({{1, 0}, {2, 0}, {1, 1}}).cell({{2, 0}, {2, 1}, {1, 1}});
  expect_valid(check_mesh(mixed.mesh()));
}

TEST(MeshCheck, AClockwiseCellIsInverted) {
  MeshBuilder ccw;
  ccw.cell({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  expect_valid(check_mesh(ccw.mesh()));

  MeshBuilder cw;
  cw.cell({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  const MeshCheckReport r = check_mesh(cw.mesh());
  expect_fired(r, {"inverted"});
  EXPECT_EQ(r.inverted, 1u);
  EXPECT_NE(r.problems().find("inverted=1"), std::string::npos) << r.problems();

  MeshBuilder cw_triangle;
  cw_triangle.cell({{0, 0}, {1, 1}, {1, 0}});
  expect_fired(check_mesh(cw_triangle.mesh()), {"inverted"});
}

TEST(MeshCheck, ACellThroughOneNodeTwiceIsDegenerate) {
  // The triangle written as a quad with its last node repeated.
  MeshBuilder triangle;
  triangle.cell({{0, 0}, {1, 0}, {1, 1}});
  expect_valid(check_mesh(triangle.mesh()));
  MeshBuilder repeated;
  const std::uint32_t a = repeated.node(0, 0), b = repeated.node(1, 0), c = repeated.node(1, 1);
  repeated.cell_of({a, b, c, c});
  const MeshCheckReport r = check_mesh(repeated.mesh());
  expect_fired(r, {"degenerate"});
  EXPECT_EQ(r.degenerate, 1u);
  EXPECT_EQ(r.inverted, 0u) << "a degenerate cell is not also counted as inverted";

  // A figure eight: two triangles touching at (1, 1), walked as one polygon through it twice.
  MeshBuilder two;
  two.cell({{0, 0}, {1, 0}, {1, 1}}).cell({{1, 1}, {2, 1}, {2, 2}});
  expect_valid(check_mesh(two.mesh()));
  MeshBuilder eight;
  eight.cell({{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 1}});
  const MeshCheckReport e = check_mesh(eight.mesh());
  expect_fired(e, {"degenerate"});
  EXPECT_EQ(e.degenerate, 1u);
}

// Points in sorted order (x, then y) with a later one within the tolerance in x and in y, one by
// one: what check_mesh's duplicate count must equal.
std::size_t duplicates_by_brute_force(std::vector<std::pair<double, double>> p, double tolerance) {
  std::sort(p.begin(), p.end());
  std::size_t count = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (p[j].first - p[i].first <= tolerance && std::abs(p[j].second - p[i].second) <= tolerance) {
        ++count;
        break;
      }
  return count;
}

TEST(MeshCheck, DuplicateCountsAgreeWithBruteForceWhateverTheTolerance) {
  // Jittered points with many distinct x: at the small tolerances a point has few x within it
  // (the search by runs of one x), at the large ones hundreds (the search by grid), and a
  // tenth of the points are moved next to another so that clusters exist at every tolerance.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Mesh mesh;
  std::vector<std::pair<double, double>> points;
  for (int i = 0; i < 1500; ++i) {
    double x = unit(random), y = unit(random) * 0.05;
    if (i % 10 == 9) x = points[i / 2].first + 1e-4 * unit(random), y = points[i / 2].second - 1e-4 * unit(random);
    points.emplace_back(x, y);
    mesh.add_node(x, y);
  }
  for (const double tolerance : {1e-5, 2e-4, 3e-3, 0.03, 0.05}) {
    const MeshCheckReport r = check_mesh(mesh, tolerance);
    EXPECT_EQ(r.duplicate_nodes, duplicates_by_brute_force(points, tolerance)) << "tolerance " << tolerance;
    EXPECT_GT(r.duplicate_nodes, 0u);
  }
}

TEST(MeshCheck, AZeroLengthEdgeIsDegenerateAndItsEndsAreDuplicates) {
  // A zero-length edge between two distinct nodes puts them at the same position: it cannot
  // be made without a duplicate node.
  MeshBuilder b;
  const std::uint32_t n0 = b.node(0, 0), n1 = b.node(1, 0), n2 = b.node(1, 1), n3 = b.new_node(1, 1);
  b.cell_of({n0, n1, n2, n3});
  const MeshCheckReport r = check_mesh(b.mesh());
  expect_fired(r, {"degenerate", "duplicate_nodes"});
  EXPECT_EQ(r.degenerate, 1u);
  EXPECT_EQ(r.duplicate_nodes, 1u);
}

TEST(MeshCheck, ATriangleOfCollinearNodesIsDegenerate) {
  MeshBuilder good;
  good.cell({{0, 0}, {2, 0}, {1, 1}});
  expect_valid(check_mesh(good.mesh()));

  // Nearly collinear (area 1e-13, far below 1e-12 x longest edge squared, but not exactly
  // flat): degenerate only.
  MeshBuilder sliver;
  sliver.cell({{0, 0}, {2, 0}, {1, 1e-13}});
  const MeshCheckReport s = check_mesh(sliver.mesh());
  expect_fired(s, {"degenerate"});
  EXPECT_EQ(s.degenerate, 1u);

  // Exactly collinear: the middle node also lies strictly inside the long edge, a hanging node.
  MeshBuilder flat;
  flat.cell({{0, 0}, {1, 0}, {2, 0}});
  const MeshCheckReport f = check_mesh(flat.mesh());
  expect_fired(f, {"degenerate", "hanging_nodes"});
  EXPECT_EQ(f.degenerate, 1u);
  EXPECT_EQ(f.hanging_nodes, 1u);
}

TEST(MeshCheck, ANodeWithoutFiniteCoordinatesMakesItsCellsDegenerate) {
  // NaN and infinite coordinates compare false with everything: no orientation or area test
  // can fire on them, and a sort of the positions must not see them.
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    MeshBuilder b;
    b.grid({0, 1, 2}, {0, 1});
    move_node(b.mesh(), {2, 1}, {bad, 1});
    const MeshCheckReport r = check_mesh(b.mesh());
    EXPECT_EQ(r.degenerate, 1u) << bad;
    EXPECT_EQ(r.duplicate_nodes, 0u) << bad << ": the finite nodes are no duplicates";
    EXPECT_FALSE(r.valid()) << bad;
  }
}

TEST(MeshCheck, AQuadWithAStraightCornerIsDegenerate) {
  // Three consecutive collinear nodes: a triangle with a node in its edge, not a quad.
  MeshBuilder flat;
  flat.cell({{0, 0}, {1, 0}, {2, 0}, {1, 1}});
  const MeshCheckReport r = check_mesh(flat.mesh());
  expect_fired(r, {"degenerate"});
  EXPECT_EQ(r.degenerate, 1u);
  EXPECT_EQ(r.nonconvex, 0u) << "a degenerate cell is not also counted as nonconvex";

  // The neighbours: the middle node moved out (convex: valid) or in (a reflex corner: counted
  // as nonconvex, which is reported but is not a validity criterion).
  MeshBuilder convex;
  convex.cell({{0, 0}, {1, -0.5}, {2, 0}, {1, 1}});
  const MeshCheckReport c = check_mesh(convex.mesh());
  expect_valid(c);
  EXPECT_EQ(c.nonconvex, 0u);
  MeshBuilder reflex;
  reflex.cell({{0, 0}, {1, 0.5}, {2, 0}, {1, 1}});
  const MeshCheckReport x = check_mesh(reflex.mesh());
  expect_valid(x);
  EXPECT_EQ(x.degenerate, 0u);
  EXPECT_EQ(x.nonconvex, 1u);
}

TEST(MeshCheck, AnEdgeOfThreeCellsIsBad) {
  MeshBuilder pair;
  pair.cell({{0, 0}, {1, 0}, {0.5, 1}}).cell({{1, 0}, {0, 0}, {0.5, -1}});
  expect_valid(check_mesh(pair.mesh()));

  MeshBuilder three;
  three.cell({{0, 0}, {1, 0}, {0.5, 1}}).cell({{1, 0}, {0, 0}, {0.5, -1}}).cell({{0, 0}, {1, 0}, {0.5, 2}});
  const MeshCheckReport r = check_mesh(three.mesh());
  expect_fired(r, {"bad_edges"});
  EXPECT_EQ(r.bad_edges, 1u);
}

TEST(MeshCheck, AnEdgeTwoCellsWalkTheSameWayIsBad) {
  // Both triangles lie above the edge (0,0)-(1,0) and walk it from (0,0) to (1,0).
  MeshBuilder same;
  same.cell({{0, 0}, {1, 0}, {0.5, 1}}).cell({{0, 0}, {1, 0}, {0.5, 2}});
  const MeshCheckReport r = check_mesh(same.mesh());
  expect_fired(r, {"bad_edges"});
  EXPECT_EQ(r.bad_edges, 1u);
}

TEST(MeshCheck, ATJunctionIsAHangingNode) {
  // Two unit squares side by side, both split into half-height quads: conforming.
  MeshBuilder conforming;
  conforming.grid({0, 1, 2}, {0, 0.5, 1});
  expect_valid(check_mesh(conforming.mesh()));

  // Only the right one split: (1, 0.5) lies inside the left square's right edge.
  MeshBuilder t;
  t.cell({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  t.cell({{1, 0}, {2, 0}, {2, 0.5}, {1, 0.5}});
  t.cell({{1, 0.5}, {2, 0.5}, {2, 1}, {1, 1}});
  const MeshCheckReport r = check_mesh(t.mesh());
  expect_fired(r, {"hanging_nodes"});
  EXPECT_EQ(r.hanging_nodes, 1u);
  EXPECT_NE(r.problems().find("hanging_nodes=1"), std::string::npos) << r.problems();
}

// A strip of 20 000 quads 1e-3 wide turned 30 degrees: every node on the boundary and the
// boundary edges along one line, hundreds of them in each cell of the checker's edge grid that
// the line crosses (its crowded cells get finer grids). A node at the middle of one bottom edge
// (and a quad of its own there) hangs on it, once; the strip alone has no hanging node.
TEST(MeshCheck, AHangingNodeOnAThinTurnedStripIsFoundOnce) {
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  auto at = [&](double u, double v) { return Point2{c * u - s * v, s * u + c * v}; };
  constexpr int kQuads = 20000;
  constexpr double kWidth = 1e-3;
  MeshBuilder b;
  for (int i = 0; i < kQuads; ++i) b.cell({at(i, 0), at(i + 1, 0), at(i + 1, kWidth), at(i, kWidth)});
  expect_valid(check_mesh(b.mesh()));
  // Below the strip's edge from u = 1234 to 1235, a quad whose top edge is that edge's halves.
  b.cell({at(1234, -kWidth), at(1235, -kWidth), at(1235, 0), at(1234.5, 0)});
  b.cell({at(1234, -kWidth), at(1234.5, 0), at(1234, 0)});
  const MeshCheckReport r = check_mesh(b.mesh());
  EXPECT_EQ(r.hanging_nodes, 1u) << r.problems();
}

// A 200 x 200 grid (40 000 cells: the checker's parts run on threads of their own) with one
// defect of each kind, each counted once: a lone node hanging on the bottom edge, a triangle
// walking a top edge the way its grid cell does (three cells on it), a second node at the
// bottom-right corner, a clockwise triangle and a quad through one node twice far away.
TEST(MeshCheck, EachDefectOfALargeMeshIsCountedOnce) {
  std::vector<double> lines;
  for (int k = 0; k <= 200; ++k) lines.push_back(k);
  MeshBuilder b;
  b.grid(lines, lines);
  expect_valid(check_mesh(b.mesh()));
  b.node(0.5, 0);
  b.cell({{199, 200}, {200, 200}, {199.5, 201}}).cell({{199, 200}, {200, 200}, {199.5, 202}});
  b.cell_of({b.new_node(200, 0), b.node(201, 0), b.node(201, 1)});
  b.cell({{1000, 1000}, {1000, 1001}, {1001, 1000}});
  b.cell({{2000, 2000}, {2001, 2000}, {2000, 2000}, {2000, 2001}});
  const MeshCheckReport r = check_mesh(b.mesh());
  expect_fired(r, {"hanging_nodes", "unused_nodes", "bad_edges", "duplicate_nodes", "inverted", "degenerate"});
  EXPECT_EQ(r.hanging_nodes, 1u);
  EXPECT_EQ(r.unused_nodes, 1u);
  EXPECT_EQ(r.bad_edges, 1u);
  EXPECT_EQ(r.duplicate_nodes, 1u);
  EXPECT_EQ(r.inverted, 1u);
  EXPECT_EQ(r.degenerate, 1u);
}

// Two unit squares stacked, the top one's lower-right corner a node of its own at
// (1, top_y): the same node as the lower square's corner (1, 1) when top_y is 1 and it is
// shared.
MeshBuilder stacked_squares(bool share, double top_y) {
  MeshBuilder b;
  b.cell({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const std::uint32_t corner = share ? b.node(1, top_y) : b.new_node(1, top_y);
  b.cell_of({b.node(0, 1), corner, b.node(1, 2), b.node(0, 2)});
  return b;
}

TEST(MeshCheck, TwoNodesAtOnePositionAreDuplicates) {
  MeshBuilder shared = stacked_squares(true, 1.0);
  expect_valid(check_mesh(shared.mesh()));

  MeshBuilder twice = stacked_squares(false, 1.0);
  const MeshCheckReport r = check_mesh(twice.mesh());
  expect_fired(r, {"duplicate_nodes"});
  EXPECT_EQ(r.duplicate_nodes, 1u);
}

TEST(MeshCheck, TwoNodesOneUlpApartAreDuplicates) {
  const double y = 1.0, next = std::nextafter(y, 2.0);
  ASSERT_GT(next, y);
  MeshBuilder b = stacked_squares(false, next);
  const MeshCheckReport r = check_mesh(b.mesh());
  expect_fired(r, {"duplicate_nodes"});
  EXPECT_EQ(r.duplicate_nodes, 1u);

  // Well beyond the tolerance (kDuplicateNodeUlps ulps of the largest coordinate, 2): two
  // nodes, and the crack between them is boundary.
  const double largest = 2.0;
  const double far = y + 4 * kDuplicateNodeUlps * std::numeric_limits<double>::epsilon() * largest;
  MeshBuilder apart = stacked_squares(false, far);
  const MeshCheckReport a = check_mesh(apart.mesh());
  expect_valid(a);
  EXPECT_EQ(a.duplicate_nodes, 0u);
  EXPECT_EQ(a.boundary_edges, 8u);
}

// The duplicate search goes by columns of one x: a node one ulp right of another, in the next
// column, is found, and so is one at the other's place a few columns on.
TEST(MeshCheck, ANodeOneUlpToTheSideIsADuplicateToo) {
  MeshBuilder b;
  b.cell({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const std::uint32_t corner = b.new_node(std::nextafter(1.0, 2.0), 1.0);
  b.cell_of({b.node(0, 1), corner, b.node(1, 2), b.node(0, 2)});
  const MeshCheckReport r = check_mesh(b.mesh());
  expect_fired(r, {"duplicate_nodes", "hanging_nodes"});  // it is inside the lower square's top edge too
  EXPECT_EQ(r.duplicate_nodes, 1u);
}

// Two nodes one ulp apart in x and two in y, at about 1e5, where the duplicate tolerance (an
// epsilon of the largest coordinate) is 1.5 ulps: apart, as meshcheck.py measures the
// differences (y - tolerance rounds to the other node's y, which a search for the y's above
// that bound took for a duplicate).
TEST(MeshCheck, NodesApartByMoreThanTheToleranceInYAreNoDuplicatesWhateverTheRounding) {
  const double x = 99999.476624507937, y = 99999.430412896923;
  const double ulp = std::nextafter(x, 2 * x) - x;
  const double other_x = std::nextafter(x, 2 * x), other_y = std::nextafter(std::nextafter(y, 0.0), 0.0);
  const double tolerance = kDuplicateNodeUlps * std::numeric_limits<double>::epsilon() * (x + 1);
  ASSERT_EQ(y - other_y, 2 * ulp);
  ASSERT_GT(y - other_y, tolerance);
  ASSERT_EQ(y - tolerance, other_y);  // the rounding the search must not rely on
  MeshBuilder b;
  b.cell({{x - 1, y - 1}, {x, y}, {x - 1, y}});
  b.cell({{other_x, other_y}, {x + 1, y - 1}, {x + 1, y}});
  const MeshCheckReport r = check_mesh(b.mesh());
  EXPECT_EQ(r.duplicate_nodes, 0u) << r.problems();
}

// With a length tolerance (check_fitted_mesh passes the domain's), a node that close to the
// inside of a boundary edge hangs and two nodes that close are duplicates; without one, only
// exact coincidence counts.
TEST(MeshCheck, TheLengthToleranceDecidesNearHangingAndNearDuplicateNodes) {
  MeshBuilder near_edge;
  near_edge.grid({0, 1}, {0, 1});
  near_edge.cell({{1 + 1e-10, 0.5}, {2, 0}, {2, 1}});
  expect_valid(check_mesh(near_edge.mesh()));
  expect_fired(check_mesh(near_edge.mesh(), 1e-9), {"hanging_nodes"});
  expect_valid(check_mesh(near_edge.mesh(), 1e-11));

  MeshBuilder near_node;
  near_node.cell({{0, 0}, {1, 0}, {0, 1}});
  near_node.cell({{1 + 1e-10, 0}, {2, 0}, {2, 1}});
  expect_valid(check_mesh(near_node.mesh()));
  expect_fired(check_mesh(near_node.mesh(), 1e-9), {"duplicate_nodes"});
}

TEST(MeshCheck, ANodeOfNoCellIsUnused) {
  MeshBuilder b;
  b.cell({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  expect_valid(check_mesh(b.mesh()));
  b.node(0.5, 0.5);  // inside the square, on none of its edges
  const MeshCheckReport r = check_mesh(b.mesh());
  expect_fired(r, {"unused_nodes"});
  EXPECT_EQ(r.unused_nodes, 1u);
}

// ---------------------------------------------------------------------------------------
// check_fitted_mesh

Domain square_domain() { return Domain::from_polylines(test::make_input({test::square(0, 0, 4)}), Options{}); }

// [0,4]^2 with the hole [1,3]^2.
Domain annulus_domain() {
  return Domain::from_polylines(test::make_input({test::square(0, 0, 4), test::square(1, 1, 2)}), Options{});
}

const std::vector<double> kAnnulusLines{0, 1, 3, 4};
bool is_hole_cell(std::size_t i, std::size_t j) { return i == 1 && j == 1; }

TEST(FittedMeshCheck, AMeshOfTheSquareAndOfTheAnnulusPass) {
  const Domain square = square_domain();
  MeshBuilder b;
  b.grid({0, 2, 4}, {0, 2, 4});
  const MeshCheckReport r = check_fitted_mesh(b.mesh(), square);
  expect_valid(r);
  EXPECT_EQ(r.input_loops, 1u);
  EXPECT_EQ(r.boundary_loops, 1u);
  EXPECT_LE(r.area_error, 1e-12);

  const Domain annulus = annulus_domain();
  MeshBuilder ring;
  ring.grid(kAnnulusLines, kAnnulusLines, [](std::size_t i, std::size_t j) { return !is_hole_cell(i, j); });
  const MeshCheckReport a = check_fitted_mesh(ring.mesh(), annulus);
  expect_valid(a);
  EXPECT_EQ(a.input_loops, 2u);
  EXPECT_EQ(a.boundary_loops, 2u);
}

TEST(FittedMeshCheck, AFilledHoleLosesABoundaryLoop) {
  const Domain annulus = annulus_domain();
  MeshBuilder filled;
  filled.grid(kAnnulusLines, kAnnulusLines);
  const MeshCheckReport r = check_fitted_mesh(filled.mesh(), annulus);
  // The hole's cell adds its area (4 of 12). It lies outside the domain, but away from the
  // mesh's boundary, where the checker tests only the cells at the boundary: the lost loop and
  // the area say what is wrong.
  expect_fired(r, {"boundary_loops", "area_error"});
  EXPECT_EQ(r.input_loops, 2u);
  EXPECT_EQ(r.boundary_loops, 1u);
  EXPECT_EQ(r.open_boundary_nodes, 0u);
  EXPECT_NEAR(r.area_error, 4.0 / 12.0, 1e-12);
  EXPECT_NE(r.problems().find("boundary_loops=1/2"), std::string::npos) << r.problems();
}

TEST(FittedMeshCheck, ABoundaryTouchingItselfHasAnOpenBoundaryNode) {
  // The annulus without its lower-left corner cell: the hole's corner (1, 1) gets four
  // boundary edges and joins the two loops into one; the corner (0, 0) is no node and the
  // cell's area is missing. An open boundary node does not come alone here: for the boundary
  // to touch itself it has to leave the polyline somewhere, which joins the loops.
  const Domain annulus = annulus_domain();
  MeshBuilder b;
  b.grid(kAnnulusLines, kAnnulusLines, [](std::size_t i, std::size_t j) { return !is_hole_cell(i, j) && !(i == 0 && j == 0); });
  const MeshCheckReport r = check_fitted_mesh(b.mesh(), annulus);
  expect_fired(r, {"open_boundary_nodes", "boundary_loops", "missing_features", "area_error"});
  EXPECT_EQ(r.open_boundary_nodes, 1u);
  EXPECT_EQ(r.boundary_loops, 1u);
  EXPECT_EQ(r.missing_features, 1u);
  EXPECT_EQ(r.unused_nodes, 0u);
  EXPECT_EQ(r.nodes_off_boundary, 0u);
}

TEST(FittedMeshCheck, ABoundaryNodeOffThePolylineIsReported) {
  const Domain square = square_domain();
  // The bottom edge's middle node slid along the edge: still on the polyline, valid.
  {
    MeshBuilder b;
    b.grid({0, 2, 4}, {0, 2, 4});
    move_node(b.mesh(), {2, 0}, {2.5, 0});
    expect_valid(check_fitted_mesh(b.mesh(), square));
  }
  // Moved 1e-6 into the domain: far beyond the few rounding errors allowed (1e-10 of the
  // diagonal), while the area it cuts off (1.25e-7 of the domain's) stays within tolerance.
  {
    MeshBuilder b;
    b.grid({0, 2, 4}, {0, 2, 4});
    move_node(b.mesh(), {2, 0}, {2, 1e-6});
    const MeshCheckReport r = check_fitted_mesh(b.mesh(), square);
    expect_fired(r, {"nodes_off_boundary"});
    EXPECT_EQ(r.nodes_off_boundary, 1u);
  }
  // Two nodes of the bottom edge moved 0.1 out and 0.1 in: the areas they add and cut off
  // cancel, every centroid stays inside.
  {
    MeshBuilder b;
    b.grid({0, 1, 2, 3, 4}, {0, 1, 2, 3, 4});
    move_node(b.mesh(), {1, 0}, {1, -0.1});
    move_node(b.mesh(), {3, 0}, {3, 0.1});
    const MeshCheckReport r = check_fitted_mesh(b.mesh(), square);
    expect_fired(r, {"nodes_off_boundary"});
    EXPECT_EQ(r.nodes_off_boundary, 2u);
    EXPECT_LE(r.area_error, 1e-12);
  }
}

TEST(FittedMeshCheck, ABoundaryNodeOutsideTheDomainByMoreThanTheLengthToleranceIsReported) {
  // The square [1e9, 1e9 + 4]^2: one ulp there is 1.2e-7, more than 1e-9 of the diagonal, so
  // the length tolerance is that ulp, while nodes may lie a few ulps off the polyline inside
  // (constructed on it). The bottom edge's middle node two ulps inside passes, two ulps
  // outside does not (meshcheck.py's inside criterion).
  const double o = 1e9;
  const Domain far_square = Domain::from_polylines(test::make_input({test::square(o, o, 4)}), Options{});
  const double two_ulps = 2 * (std::nextafter(o, 2 * o) - o);
  for (const double dy : {two_ulps, -two_ulps}) {
    MeshBuilder b;
    b.grid({o, o + 2, o + 4}, {o, o + 2, o + 4});
    move_node(b.mesh(), {o + 2, o}, {o + 2, o + dy});
    const MeshCheckReport r = check_fitted_mesh(b.mesh(), far_square);
    if (dy > 0) {
      expect_valid(r);
    } else {
      expect_fired(r, {"nodes_off_boundary"});
      EXPECT_EQ(r.nodes_off_boundary, 1u);
    }
  }
}

TEST(FittedMeshCheck, ASharpCornerThatIsNoNodeIsAMissingFeature) {
  const Domain square = square_domain();
  // The corner node (4, 4) moved 1e-6 along the top edge: every boundary node is on the
  // polyline and the corner cut off is 6e-8 of the area, but the corner is no node.
  {
    MeshBuilder b;
    b.grid({0, 2, 4}, {0, 2, 4});
    move_node(b.mesh(), {4, 4}, {4 - 1e-6, 4});
    const MeshCheckReport r = check_fitted_mesh(b.mesh(), square);
    expect_fired(r, {"missing_features"});
    EXPECT_EQ(r.missing_features, 1u);
    EXPECT_EQ(r.nodes_off_boundary, 0u);
  }
  // The corner (4, 0) cut by the chord (3, 0)-(4, 1): the triangle it cuts off is missing too.
  {
    MeshBuilder b;
    b.grid({0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}, [](std::size_t i, std::size_t j) { return !(i == 3 && j == 0); });
    b.cell({{3, 0}, {4, 1}, {3, 1}});
    const MeshCheckReport r = check_fitted_mesh(b.mesh(), square);
    expect_fired(r, {"missing_features", "area_error"});
    EXPECT_EQ(r.missing_features, 1u);
    EXPECT_NEAR(r.area_error, 0.5 / 16, 1e-12);
  }
}

TEST(FittedMeshCheck, AFeatureIsFoundAtAnEqualPositionWhateverTheSignOfZero) {
  // The corner (0, 0) as the node (-0, -0): equal doubles, so the same point (the features are
  // looked up by position, and -0 and 0 have different bits).
  const Domain square = square_domain();
  MeshBuilder b;
  b.grid({0, 2, 4}, {0, 2, 4});
  move_node(b.mesh(), {0, 0}, {-0.0, -0.0});
  move_node(b.mesh(), {-0.0, -0.0}, {-0.0, -0.0});  // it is there, signs and all
  expect_valid(check_fitted_mesh(b.mesh(), square));
}

TEST(FittedMeshCheck, ANodeOnAnyBoundaryEdgeOfAFineGridHangsOnIt) {
  // A 64 x 64 grid of the square: 256 boundary edges, which the checker spreads over many
  // cells of a grid of its own. A lone node at the middle of one boundary edge, here and there
  // along the boundary, hangs on that edge (and is in no cell).
  const Domain square = square_domain();
  std::vector<double> lines;
  for (int k = 0; k <= 64; ++k) lines.push_back(k / 16.0);
  const double half = lines[1] / 2;
  for (const Point2 lone : {Point2{half, 0}, Point2{lines[31] + half, 0}, Point2{4, lines[63] + half},
                            Point2{lines[40] + half, 4}, Point2{0, lines[7] + half}}) {
    MeshBuilder b;
    b.grid(lines, lines);
    expect_valid(check_fitted_mesh(b.mesh(), square));
    b.node(lone.x, lone.y);
    const MeshCheckReport r = check_fitted_mesh(b.mesh(), square);
    EXPECT_EQ(r.hanging_nodes, 1u) << lone.x << ", " << lone.y;
    EXPECT_EQ(r.unused_nodes, 1u) << lone.x << ", " << lone.y;
  }
}

// The square [0,4]^2 with its bottom edge dented in at (2, 0.05) and its top edge bulged out
// at (2, 4.05): both vertices nearly straight (182.9 and 177.1 degrees), no features; the
// dent and the bulge have the same area, so the domain's area is 16.
Domain dented_domain() {
  return Domain::from_polylines(test::make_input({{{0, 0}, {2, 0.05}, {4, 0}, {4, 4}, {2, 4.05}, {0, 4}}}), Options{});
}

TEST(FittedMeshCheck, ACellInTheDentIsOutside) {
  const Domain dented = dented_domain();
  ASSERT_EQ(dented.num_features(), 4u);
  MeshBuilder good;
  good.cell({{0, 0}, {2, 0.05}, {2, 4.05}, {0, 4}}).cell({{2, 0.05}, {4, 0}, {4, 4}, {2, 4.05}});
  expect_valid(check_fitted_mesh(good.mesh(), dented));

  // The triangle (0,0), (4,0), (2,0.05) fills the dent, outside the domain; the chord over
  // the bulge cuts off the same area, so the area is right and every boundary node is an
  // input corner.
  MeshBuilder b;
  b.cell({{0, 0}, {4, 0}, {2, 0.05}});
  b.cell({{0, 0}, {2, 0.05}, {0, 4}});
  b.cell({{2, 0.05}, {4, 4}, {0, 4}});
  b.cell({{2, 0.05}, {4, 0}, {4, 4}});
  const MeshCheckReport r = check_fitted_mesh(b.mesh(), dented);
  expect_fired(r, {"cells_outside"});
  EXPECT_EQ(r.cells_outside, 1u);
  EXPECT_LE(r.area_error, 1e-12);
}

TEST(FittedMeshCheck, AChordOverABulgeMissesArea) {
  // The square [0,4]^2 with its top edge bulged out at (2, 4.05), no feature: area 16.1.
  const Domain bulged =
      Domain::from_polylines(test::make_input({{{0, 0}, {4, 0}, {4, 4}, {2, 4.05}, {0, 4}}}), Options{});
  ASSERT_EQ(bulged.num_features(), 4u);
  MeshBuilder good;
  good.cell({{0, 0}, {2, 0}, {2, 4.05}, {0, 4}}).cell({{2, 0}, {4, 0}, {4, 4}, {2, 4.05}});
  expect_valid(check_fitted_mesh(good.mesh(), bulged));

  MeshBuilder chord;
  chord.cell({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const MeshCheckReport r = check_fitted_mesh(chord.mesh(), bulged);
  expect_fired(r, {"area_error"});
  EXPECT_NEAR(r.area_error, 0.1 / 16.1, 1e-9);
  EXPECT_NE(r.problems().find("area_error="), std::string::npos) << r.problems();
}

}  // namespace
}  // namespace mixquad
