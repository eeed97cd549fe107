// The refinement modes beyond -a/-s (-b blocks, -r regions, -w drawings, the size field),
// alone and combined, and re-meshing from the quadtree file (-c) with element lists (-l).
// Every mesh must pass the library checker; the levels are read from the final quadtree.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../test_support.hpp"
#include "mixquad/mixquad.hpp"
#include "quadtree/quadtree.hpp"

namespace mixquad {
namespace {

struct LeafBox {
  Box box;
  int level;
};

std::vector<LeafBox> leaf_boxes(const QuadtreeSnapshot& s) {
  const double unit = std::ldexp(s.root_size, -kMaxDepth);
  std::vector<LeafBox> out;
  for (const QuadtreeLeaf& l : s.leaves) {
    const double side = std::ldexp(s.root_size, -l.level);
    const double x = s.origin_x + l.x * unit, y = s.origin_y + l.y * unit;
    out.push_back({Box{x, y, x + side, y + side}, l.level});
  }
  return out;
}

bool boxes_meet(const Box& a, const Box& b) {
  return a.xmin <= b.xmax && b.xmin <= a.xmax && a.ymin <= b.ymax && b.ymin <= a.ymax;
}

double box_distance(const Box& a, const Box& b) {
  const double dx = std::max({0.0, b.xmin - a.xmax, a.xmin - b.xmax});
  const double dy = std::max({0.0, b.ymin - a.ymax, a.ymin - b.ymax});
  return std::hypot(dx, dy);
}

// An 8 x 8 square domain with a square hole: coarse enough that every mode must act.
InputPolylines plate() {
  return test::make_input({test::square(0, 0, 8), test::square(5, 5, 2, /*clockwise=*/true)});
}

MeshResult mesh_valid(const InputPolylines& input, const Options& options) {
  const Domain domain = Domain::from_polylines(input, options);
  MeshResult result = generate_mesh(domain, options);
  const MeshCheckReport report = check_fitted_mesh(result.mesh, domain);
  EXPECT_TRUE(report.valid()) << report.problems();
  EXPECT_EQ(result.quadtree.element_leaf.size(), result.mesh.num_cells());
  return result;
}

// An input holding the given segments (open polylines allowed), not assembled into loops.
InputPolylines drawing(const std::vector<std::array<Point2, 2>>& segments) {
  InputPolylines in;
  in.file = "drawing.poly";
  for (const auto& s : segments) {
    const auto a = static_cast<std::uint32_t>(in.points.size());
    in.points.push_back(s[0]);
    in.points.push_back(s[1]);
    in.point_line.push_back(1);
    in.point_line.push_back(1);
    in.segments.push_back(InputSegment{a, a + 1, 2});
  }
  return in;
}

// Whether the closed box meets the segment (sampled finely enough for these tests' sizes).
bool segment_meets(const std::array<Point2, 2>& s, const Box& b) {
  for (int i = 0; i <= 4096; ++i) {
    const double t = i / 4096.0;
    const double x = s[0].x + t * (s[1].x - s[0].x), y = s[0].y + t * (s[1].y - s[0].y);
    if (x >= b.xmin && x <= b.xmax && y >= b.ymin && y <= b.ymax) return true;
  }
  return false;
}


// -s refines every leaf the boundary meets, touching included: a hole whose sides lie on
// lattice lines (the quadtree's own lines at level 3) has level-5 leaves along both sides of
// each of them, not only where its sides cross a coarser leaf.
TEST(SurfaceRefinement, LeavesTheBoundaryOnlyTouchesGetTheLevel) {
  Options options;
  options.surface_level = 5;
  const Domain domain = Domain::from_polylines(test::make_input({test::square(0, 0, 4), test::square(1, 1, 2, true)}), options);
  const MeshResult r = generate_mesh(domain, options);
  const Box hole{1, 1, 3, 3};
  std::size_t touching = 0;
  for (const LeafBox& leaf : leaf_boxes(r.quadtree)) {
    const Box& b = leaf.box;
    // A leaf outside the hole with a side or corner on the hole's outline.
    const bool on_side = (b.xmax == hole.xmin || b.xmin == hole.xmax) && b.ymin <= hole.ymax && b.ymax >= hole.ymin;
    const bool on_top = (b.ymax == hole.ymin || b.ymin == hole.ymax) && b.xmin <= hole.xmax && b.xmax >= hole.xmin;
    if (!on_side && !on_top) continue;
    ++touching;
    EXPECT_GE(leaf.level, 5) << "leaf at " << b.xmin << ", " << b.ymin;
  }
  EXPECT_GE(touching, 4u * 16);  // each side of the hole is 16 level-5 leaves long
}

TEST(RefinementModes, BlockLeavesReachTheBlockLevelAndFarLeavesDoNot) {
  Options options;
  options.all_level = 1;
  options.blocks = {BlockRefinement{1, 1, 2.5, 2.5, 6}};
  const MeshResult r = mesh_valid(plate(), options);
  const Box block{1, 1, 2.5, 2.5};
  int far = 0;
  for (const LeafBox& l : leaf_boxes(r.quadtree)) {
    if (boxes_meet(l.box, block)) EXPECT_GE(l.level, 6);
    if (box_distance(l.box, block) > 2.0) {
      EXPECT_LT(l.level, 6);
      ++far;
    }
  }
  EXPECT_GT(far, 0);
}

TEST(RefinementModes, RegionSmallerThanAQuadrantStillRefinesIt) {
  Options options;
  const InputPolylines region = test::make_input({test::square(3.1, 3.1, 0.05)});
  options.regions.push_back({region, 7});
  const MeshResult r = mesh_valid(plate(), options);
  const Box inside{3.1, 3.1, 3.15, 3.15};
  int meeting = 0;
  for (const LeafBox& l : leaf_boxes(r.quadtree))
    if (boxes_meet(l.box, inside)) {
      EXPECT_GE(l.level, 7);
      ++meeting;
    }
  EXPECT_GT(meeting, 0);
}

TEST(RefinementModes, RegionCoveringTheDomainRefinesEveryLeaf) {
  Options options;
  options.regions.push_back({test::make_input({test::square(-1, -1, 10)}), 4});
  const MeshResult r = mesh_valid(plate(), options);
  for (const LeafBox& l : leaf_boxes(r.quadtree)) EXPECT_GE(l.level, 4);
}

TEST(RefinementModes, DrawingRefinesTheLeavesItsOpenPolylineMeets) {
  const std::vector<std::array<Point2, 2>> segments{{Point2{0.5, 0.5}, Point2{3.7, 1.3}},
                                                    {Point2{3.7, 1.3}, Point2{4.2, 4.4}}};
  Options options;
  options.drawings.push_back({drawing(segments), 6});
  const MeshResult r = mesh_valid(plate(), options);
  int met = 0;
  for (const LeafBox& l : leaf_boxes(r.quadtree)) {
    const bool meets = segment_meets(segments[0], l.box) || segment_meets(segments[1], l.box);
    if (meets) {
      EXPECT_GE(l.level, 6);
      ++met;
    }
  }
  EXPECT_GT(met, 4);
}

TEST(RefinementModes, DrawingWithAZeroLengthSegmentIsRejected) {
  Options options;
  options.drawings.push_back({drawing({{Point2{1, 1}, Point2{1, 1}}}), 5});
  const Domain domain = Domain::from_polylines(plate(), options);
  EXPECT_THROW(generate_mesh(domain, options), InputError);
}

TEST(RefinementModes, SizeFieldBoundsTheLeafSizeAndGrades) {
  Options options;
  options.size_points = {SizePoint{2, 2, 0.1}};
  options.grading = 0.5;
  const MeshResult r = mesh_valid(plate(), options);
  double smallest = HUGE_VAL, largest = 0;
  for (const LeafBox& l : leaf_boxes(r.quadtree)) {
    const double side = l.box.xmax - l.box.xmin;
    const double d = box_distance(l.box, Box{2, 2, 2, 2});
    EXPECT_LE(side, 0.1 + 0.5 * d + 1e-12) << "leaf at " << l.box.xmin << "," << l.box.ymin;
    smallest = std::min(smallest, side);
    largest = std::max(largest, side);
  }
  EXPECT_LE(smallest, 0.1);
  EXPECT_GE(largest, 1.0);  // graded, not uniform
}

TEST(RefinementModes, ModesCombineAndTakeTheHighestLevel) {
  Options options;
  options.surface_level = 3;
  options.blocks = {BlockRefinement{0.5, 0.5, 4, 4, 5}};
  options.regions.push_back({test::make_input({test::square(1, 1, 1)}), 7});
  options.max_size = 1.0;
  const MeshResult r = mesh_valid(plate(), options);
  for (const LeafBox& l : leaf_boxes(r.quadtree)) {
    if (boxes_meet(l.box, Box{1, 1, 2, 2})) EXPECT_GE(l.level, 7);
    else if (boxes_meet(l.box, Box{0.5, 0.5, 4, 4})) EXPECT_GE(l.level, 5);
    EXPECT_LE(l.box.xmax - l.box.xmin, 1.0);
  }
}

class QuadtreeFileTest : public test::TempDirTest {};

TEST_F(QuadtreeFileTest, RemeshingFromTheFileWithoutRefinementGivesTheSameMesh) {
  Options options;
  options.all_level = 2;
  options.surface_level = 4;
  const MeshResult first = mesh_valid(plate(), options);
  const std::string oct = path("plate.oct");
  write_quadtree_file(first.quadtree, oct);
  Options again;
  again.start_from = std::make_shared<QuadtreeSnapshot>(read_quadtree_file(oct));
  const MeshResult second = mesh_valid(plate(), again);
  EXPECT_EQ(first.mesh.xy, second.mesh.xy);
  EXPECT_EQ(first.mesh.cell_node, second.mesh.cell_node);
  EXPECT_EQ(first.mesh.cell_offset, second.mesh.cell_offset);
  EXPECT_EQ(first.quadtree.element_leaf, second.quadtree.element_leaf);
}

// Whether some leaf of `tree` shares an edge stretch with box b and is at least `level` deep.
bool has_edge_neighbour_at_least(const std::vector<LeafBox>& tree, const Box& b, int level) {
  for (const LeafBox& l : tree) {
    if (l.level < level) continue;
    const bool vertical = (l.box.xmax == b.xmin || l.box.xmin == b.xmax) && l.box.ymin < b.ymax && b.ymin < l.box.ymax;
    const bool horizontal = (l.box.ymax == b.ymin || l.box.ymin == b.ymax) && l.box.xmin < b.xmax && b.xmin < l.box.xmax;
    if (vertical || horizontal) return true;
  }
  return false;
}

TEST_F(QuadtreeFileTest, ListedElementsGetExactlyOneLevelFiner) {
  Options options;
  options.surface_level = 3;
  const MeshResult first = mesh_valid(plate(), options);
  auto start = std::make_shared<QuadtreeSnapshot>(first.quadtree);
  // Every seventh element: core and band elements alike.
  std::vector<std::uint32_t> listed;
  for (std::uint32_t e = 0; e < first.mesh.num_cells(); e += 7) listed.push_back(e);
  Options again;
  again.start_from = start;
  again.refine_elements = listed;
  const MeshResult second = mesh_valid(plate(), again);

  const std::vector<LeafBox> before = leaf_boxes(first.quadtree), after = leaf_boxes(second.quadtree);
  std::vector<char> is_listed(before.size());
  for (std::uint32_t e : listed) is_listed[first.quadtree.element_leaf[e]] = 1;
  for (std::size_t i = 0; i < before.size(); ++i) {
    const Box inner{before[i].box.xmin + 1e-9, before[i].box.ymin + 1e-9, before[i].box.xmax - 1e-9, before[i].box.ymax - 1e-9};
    int deepest = 0, shallowest = 99;
    for (const LeafBox& l : after)
      if (boxes_meet(l.box, inner)) deepest = std::max(deepest, l.level), shallowest = std::min(shallowest, l.level);
    ASSERT_LE(shallowest, deepest) << "no leaf of the new quadtree lies in quadrant " << i;
    // The start quadtree was balanced and splitting every one of its leaves once gives a
    // balanced tree, so balancing the split leaves never goes deeper than that: no quadrant,
    // listed or not, ends up more than one level finer.
    EXPECT_LE(deepest, before[i].level + 1) << "quadrant " << i << " was refined more than one level";
    if (is_listed[i]) {
      EXPECT_GE(shallowest, before[i].level + 1) << "a listed element's quadrant was not split";
      EXPECT_EQ(deepest, before[i].level + 1) << "a listed element's quadrant is not exactly one level finer";
    } else if (shallowest > before[i].level) {
      // Split without being listed: only 2:1 balance may have asked for it.
      EXPECT_TRUE(has_edge_neighbour_at_least(after, before[i].box, before[i].level + 2))
          << "an unlisted quadrant was split without a balance reason";
    } else {
      EXPECT_EQ(deepest, before[i].level) << "an unlisted quadrant was split only in part";
    }
  }
}

TEST_F(QuadtreeFileTest, AQuadtreeOfAnotherDomainIsRejected) {
  Options options;
  options.surface_level = 3;
  const MeshResult small = mesh_valid(test::make_input({test::square(0, 0, 1)}), options);
  Options again;
  auto s = std::make_shared<QuadtreeSnapshot>(small.quadtree);
  s->file = "small.oct";
  again.start_from = s;
  const Domain big = Domain::from_polylines(plate(), again);
  EXPECT_THROW(generate_mesh(big, again), InputError);
}

class RefinementFileErrors : public test::TempDirTest {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const std::string p = path(name);
    std::ofstream(p) << text;
    return p;
  }
  // The error names the file and the line: "FILE:LINE: ...".
  template <class Read>
  void expect_error_at(Read read, const std::string& file, int line) {
    try {
      read();
      ADD_FAILURE() << file << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(file + ":" + std::to_string(line) + ":"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
};

TEST_F(RefinementFileErrors, BlockFiles) {
  const std::string ok = write("ok.reg", "n_regions 2\n0 0 0\n10 10 0\n5\n0 0 0\n20 20 0\n4\n");
  const std::vector<BlockRefinement> blocks = read_block_file(ok);
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].level, 5);
  EXPECT_EQ(blocks[1].xmax, 20);
  const std::string missing = write("missing.reg", "n_regions 2\n0 0 0\n10 10 0\n5\n");
  expect_error_at([&] { read_block_file(missing); }, missing, 1);
  const std::string word = write("word.reg", "n_regions 1\n0 zero 0\n10 10 0\n5\n");
  expect_error_at([&] { read_block_file(word); }, word, 2);
  const std::string inverted = write("inverted.reg", "n_regions 1\n5 5 0\n1 1 0\n5\n");
  expect_error_at([&] { read_block_file(inverted); }, inverted, 3);
  const std::string deep = write("deep.reg", "n_regions 1\n0 0 0\n1 1 0\n99\n");
  expect_error_at([&] { read_block_file(deep); }, deep, 4);
  const std::string extra = write("extra.reg", "n_regions 1\n0 0 0\n1 1 0\n3\n7\n");
  expect_error_at([&] { read_block_file(extra); }, extra, 5);
}

TEST_F(RefinementFileErrors, QuadtreeFiles) {
  const std::string head = "mixquad-quadtree 1\nlattice 0 0 8 1 1\n";
  const std::string magic = write("magic.oct", "octree 1\n");
  expect_error_at([&] { read_quadtree_file(magic); }, magic, 1);
  const std::string version = write("version.oct", "mixquad-quadtree 7\n");
  expect_error_at([&] { read_quadtree_file(version); }, version, 1);
  const std::string misaligned = write("misaligned.oct", head + "leaves 1\n1 0 1\nelements 0\n");
  expect_error_at([&] { read_quadtree_file(misaligned); }, misaligned, 4);
  const std::string overlap = write("overlap.oct", head + "leaves 2\n0 0 0\n0 0 1\nelements 0\n");
  expect_error_at([&] { read_quadtree_file(overlap); }, overlap, 5);
  const std::string truncated = write("truncated.oct", head + "leaves 3\n0 0 1\n");
  expect_error_at([&] { read_quadtree_file(truncated); }, truncated, 3);
  const std::string leaf = write("leaf.oct", head + "leaves 1\n0 0 0\nelements 1\n1\n");
  expect_error_at([&] { read_quadtree_file(leaf); }, leaf, 6);
  const std::string good = write("good.oct", head + "leaves 1\n0 0 0\nelements 1\n0\n");
  EXPECT_EQ(read_quadtree_file(good).leaves.size(), 1u);
}

TEST_F(RefinementFileErrors, ElementLists) {
  const std::string ok = write("ok.txt", "3\n# a comment\n0\n");
  EXPECT_EQ(read_element_list(ok, 4), (std::vector<std::uint32_t>{3, 0}));
  const std::string range = write("range.txt", "1\n4\n");
  expect_error_at([&] { read_element_list(range, 4); }, range, 2);
  const std::string negative = write("negative.txt", "-1\n");
  expect_error_at([&] { read_element_list(negative, 4); }, negative, 1);
  const std::string two = write("two.txt", "1 2\n");
  expect_error_at([&] { read_element_list(two, 4); }, two, 1);
}

}  // namespace
}  // namespace mixquad
