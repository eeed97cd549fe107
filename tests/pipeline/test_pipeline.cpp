// End to end over the bundled data/ and the shared corpus: every mesh is oriented, conforming,
// balanced, without duplicate nodes, and covers exactly its leaves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>
#include <filesystem>

#include "../test_support.hpp"
#include "balance/balance.hpp"
#include "conform/conform.hpp"
#include "geometry/geometry.hpp"
#include "mixquad/mixquad.hpp"
#include "quadtree/subdivide.hpp"
#include "refine/refine.hpp"

namespace mixquad {
namespace {

std::vector<std::string> all_inputs() {
  std::vector<std::string> files = test::files_in(test::source_dir() + "/data", ".poly");
  const std::string shared = test::shared_dir();
  if (!shared.empty())
    for (const std::string& f : test::files_in(shared + "/data/corpus", ".poly")) files.push_back(f);
  return files;
}

double mesh_area(const Mesh& m) {
  double a = 0;
  for (std::size_t c = 0; c < m.num_cells(); ++c) a += cell_signed_area(m, c);
  return a;
}

void expect_conforming_and_balanced(const std::string& file, int all, int surface, TransitionStyle style) {
  SCOPED_TRACE(file + " -a " + std::to_string(all) + " -s " + std::to_string(surface));
  Options options;
  const Domain domain = Domain::from_file(file, options);
  const Geometry& g = domain.geometry();
  Quadtree t = make_root_grid(g);
  refine(t, g, RefinementRules{all, surface});
  balance(t, g);
  ASSERT_TRUE(is_balanced(t));
  for (const Quadrant& q : t.leaves) {
    if (q.location == Location::Crossing) EXPECT_GE(q.level, std::max(all, surface));
    else EXPECT_GE(q.level, all);
    EXPECT_NE(q.location, Location::Outside);
  }
  const Mesh mesh = conform(t, style).mesh;
  const MeshCheckReport r = check_mesh(mesh);
  EXPECT_TRUE(r.valid()) << r.problems();
  EXPECT_EQ(r.nonconvex, 0u);
  double leaf_area = 0;
  for (const Quadrant& q : t.leaves) leaf_area += std::pow(std::ldexp(t.lattice.root_size, -q.level), 2);
  EXPECT_NEAR(mesh_area(mesh), leaf_area, 1e-9 * leaf_area);
}

TEST(Pipeline, EveryInputGivesAConformingBalancedMesh) {
  const std::vector<std::string> files = all_inputs();
  ASSERT_FALSE(files.empty());
  for (const std::string& f : files) {
    // The 100k-vertex outline is exercised by the CLI test; keep this one quick.
    const int level = f.find("100k") != std::string::npos ? 4 : 6;
    expect_conforming_and_balanced(f, 0, level, TransitionStyle::QuadRich);
    expect_conforming_and_balanced(f, 2, level - 1, TransitionStyle::Reference);
  }
}

TEST(Pipeline, QuadRichTransitionsGiveMoreQuads) {
  for (const std::string& f : all_inputs()) {
    if (f.find("100k") != std::string::npos) continue;
    Options options;
    options.surface_level = 5;
    options.fit_boundary = false;  // compare the transition tables alone
    const Domain domain = Domain::from_file(f, options);
    options.transitions = TransitionStyle::Reference;
    const MeshStats ref = generate_mesh(domain, options).stats;
    options.transitions = TransitionStyle::QuadRich;
    const MeshStats rich = generate_mesh(domain, options).stats;
    const auto share = [](const MeshStats& s) { return double(s.quads) / double(s.quads + s.triangles + s.polygons); };
    EXPECT_GE(share(rich), share(ref)) << f;
  }
}

// The input's quadtree refined to -s 6 and balanced, as the pipeline makes it.
Quadtree balanced_tree_at_level_6(const std::string& file) {
  Options options;
  const Domain domain = Domain::from_file(file, options);
  const Geometry& g = domain.geometry();
  Quadtree t = make_root_grid(g);
  refine(t, g, RefinementRules{0, 6});
  balance(t, g);
  return t;
}

// A leaf with an odd number of split edges needs one triangle; the quad-rich closure pairs such
// leaves across the edges they share (splitting those too), so no two leaves of one level side
// by side both keep a triangle, and no leaf keeps more than one.
TEST(Pipeline, NoTwoNeighbouringLeavesOfOneLevelBothKeepATriangle) {
  for (const std::string& f : all_inputs()) {
    if (f.find("100k") != std::string::npos) continue;
    SCOPED_TRACE(f);
    const Quadtree t = balanced_tree_at_level_6(f);
    const Mesh mesh = conform(t, TransitionStyle::QuadRich).mesh;
    std::vector<std::uint32_t> triangles_of(t.size(), 0);
    for (std::size_t c = 0; c < mesh.num_cells(); ++c)
      if (mesh.cell_size(c) == 3) ++triangles_of[mesh.cell_leaf[c]];
    std::size_t with_triangle = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (triangles_of[i] == 0) continue;
      ++with_triangle;
      EXPECT_EQ(triangles_of[i], 1u) << "leaf " << i;
      for (int e = 0; e < 4; ++e) {
        EdgeProbe p[2];
        edge_probes(t.leaves[i], e, p);
        const std::int64_t j = t.find_leaf_near(i, p[0].x, p[0].y);
        if (j >= 0 && t.leaves[j].level == t.leaves[i].level)
          EXPECT_EQ(triangles_of[j], 0u) << "leaves " << i << " and " << j << " side by side both keep a triangle";
      }
    }
    // The leaves of an odd number of split edges before the pairing: those of three triangles
    // in the reference closure (one split edge, or three). Where there are many, at most a
    // quarter keep one (8-20 % on the corpus at -s 6; all of them before the pairing).
    const Mesh reference = conform(t, TransitionStyle::Reference).mesh;
    std::vector<std::uint32_t> reference_triangles(t.size(), 0);
    for (std::size_t c = 0; c < reference.num_cells(); ++c)
      if (reference.cell_size(c) == 3) ++reference_triangles[reference.cell_leaf[c]];
    const auto odd = static_cast<std::size_t>(std::count(reference_triangles.begin(), reference_triangles.end(), 3u));
    if (odd >= 40) EXPECT_LE(4 * with_triangle, odd) << with_triangle << " of " << odd << " odd leaves keep a triangle";
  }
}

// The mixed mode looks farther for an odd leaf's partner than the all-quad mode: on no input
// do more leaves keep a triangle, and over the corpus at -s 6 at most 60 % as many do.
TEST(Pipeline, LongerJoinPathsLeaveFewerOddLeavesWithATriangle) {
  std::size_t near_total = 0, far_total = 0;
  for (const std::string& f : all_inputs()) {
    if (f.find("100k") != std::string::npos) continue;
    SCOPED_TRACE(f);
    const Quadtree t = balanced_tree_at_level_6(f);
    auto leaves_with_a_triangle = [&](int steps) {
      const Mesh mesh = conform(t, TransitionStyle::QuadRich, steps).mesh;
      std::vector<char> has(t.size(), 0);
      for (std::size_t c = 0; c < mesh.num_cells(); ++c)
        if (mesh.cell_size(c) == 3) has[mesh.cell_leaf[c]] = 1;
      return static_cast<std::size_t>(std::count(has.begin(), has.end(), 1));
    };
    const std::size_t near = leaves_with_a_triangle(kAllQuadJoinSteps), far = leaves_with_a_triangle(kMixedJoinSteps);
    EXPECT_LE(far, near);
    near_total += near;
    far_total += far;
  }
  std::printf("leaves keeping a triangle: %zu with %d join steps, %zu with %d\n", near_total, kAllQuadJoinSteps,
              far_total, kMixedJoinSteps);
  EXPECT_LE(far_total * 5, near_total * 3);  // 336 of 688 when written
}

TEST(Pipeline, RejectsLevelsAboveTheMaximum) {
  Options options;
  const Domain domain = Domain::from_polylines(test::make_input({test::square(0, 0, 1)}), options);
  options.surface_level = kMaxRequestedLevel + 1;
  EXPECT_THROW(generate_mesh(domain, options), std::invalid_argument);
}

TEST(Pipeline, AllLevelGivesAUniformGridInsideASquare) {
  Options options;
  options.all_level = 3;
  const Domain domain = Domain::from_polylines(test::make_input({test::square(0, 0, 1)}), options);
  const MeshResult r = generate_mesh(domain, options);
  EXPECT_EQ(r.mesh.num_cells(), 64u);
  EXPECT_EQ(r.stats.quads, 64u);
  EXPECT_EQ(r.mesh.num_nodes(), 81u);
}

// Every mesh generate_mesh returns passed the checker; one made invalid on purpose (through
// the before_check hook) is refused with InvalidMeshError naming what failed.
TEST(Pipeline, AMeshThatFailsTheCheckIsNeverReturned) {
  Options options;
  options.surface_level = 4;
  const Domain domain = Domain::from_polylines(test::make_input({test::square(0, 0, 1)}), options);
  const MeshResult fine = generate_mesh(domain, options);
  EXPECT_TRUE(fine.stats.check.valid());
  EXPECT_GT(fine.stats.check.boundary_edges, 0u);  // the check ran

  options.before_check = [](Mesh& mesh) {
    std::reverse(mesh.cell_node.begin() + mesh.cell_offset[0], mesh.cell_node.begin() + mesh.cell_offset[1]);
  };
  try {
    generate_mesh(domain, options);
    FAIL() << "an inverted cell was not refused";
  } catch (const InvalidMeshError& e) {
    EXPECT_EQ(e.report().inverted, 1u);
    EXPECT_NE(std::string(e.what()).find("inverted=1"), std::string::npos) << e.what();
  }
  // With the check off (--no-check) the broken mesh comes back, so the hook did break it.
  options.check = false;
  const MeshResult broken = generate_mesh(domain, options);
  EXPECT_FALSE(check_fitted_mesh(broken.mesh, domain).valid());
}

// A band that fails the check on doubles is made again with exact constructions, from a
// conforming mesh made again (the first fit consumed it): here the first fit's mesh is broken
// on purpose, the second comes back valid, with the warning, and equal to a run that never
// failed but for the exact band.
TEST(Pipeline, AFailedBandIsMadeAgainWithExactConstructions) {
  Options options;
  options.surface_level = 5;
  const Domain domain = Domain::from_file(test::source_dir() + "/data/a.poly", options);
  int fits = 0;
  options.before_check = [&fits](Mesh& mesh) {
    if (fits++ == 0)
      std::reverse(mesh.cell_node.begin() + mesh.cell_offset[0], mesh.cell_node.begin() + mesh.cell_offset[1]);
  };
  const MeshResult retried = generate_mesh(domain, options);
  EXPECT_EQ(fits, 2);
  EXPECT_TRUE(retried.stats.check.valid());
  ASSERT_FALSE(retried.stats.warnings.empty());
  EXPECT_NE(retried.stats.warnings.back().find("exact constructions"), std::string::npos) << retried.stats.warnings.back();

  Options exact = options;
  exact.before_check = nullptr;
  exact.band.exact_constructions = true;
  const MeshResult direct = generate_mesh(domain, exact);
  EXPECT_EQ(retried.mesh.xy, direct.mesh.xy);
  EXPECT_EQ(retried.mesh.cell_node, direct.mesh.cell_node);
}

// Options::band reaches the band: without Delaunay refinement of the band (a floor of 0
// degrees, no goal) glyph A's worst angle drops, and a larger core margin changes the mesh.
TEST(Pipeline, BandOptionsReachTheBand) {
  Options options;
  options.surface_level = 6;
  const Domain domain = Domain::from_file(test::source_dir() + "/data/a.poly", options);
  auto worst_angle = [](const Mesh& mesh) {
    double worst = 180;
    for (std::size_t c = 0; c < mesh.num_cells(); ++c) worst = std::min(worst, cell_min_angle_deg(mesh, c));
    return worst;
  };
  const MeshResult standard = generate_mesh(domain, options);
  Options unrefined = options;
  unrefined.band.refine_angle_deg = 0;
  unrefined.band.refine_angle_goal_deg = 0;
  const MeshResult plain = generate_mesh(domain, unrefined);
  EXPECT_LT(worst_angle(plain.mesh), worst_angle(standard.mesh));
  Options wide = options;
  wide.band.core_margin = 1.5;
  const MeshResult wider = generate_mesh(domain, wide);
  EXPECT_NE(wider.mesh.xy, standard.mesh.xy);
  EXPECT_TRUE(plain.stats.check.valid() && wider.stats.check.valid());
}

// A shape a thousand ulps wide far from the origin is meshed no finer than its doubles can
// resolve, with a warning, and the mesh is valid.
TEST(Pipeline, LevelsBeyondDoublePrecisionAreCappedWithAWarning) {
  Options options;
  options.surface_level = 12;
  const double x0 = 1e9, size = 1e-4;  // ulp(1e9) = 1.2e-7: the square is ~800 ulps wide
  const Domain domain = Domain::from_polylines(test::make_input({test::square(x0, x0, size)}), options);
  const MeshResult r = generate_mesh(domain, options);
  EXPECT_TRUE(r.stats.check.valid()) << r.stats.check.problems();
  ASSERT_EQ(r.stats.warnings.size(), 1u);
  EXPECT_NE(r.stats.warnings[0].find("ulps"), std::string::npos) << r.stats.warnings[0];
  EXPECT_LT(r.stats.max_level, 12);
}

}  // namespace
}  // namespace mixquad

namespace mixquad {
namespace {

// Options::progress hears every stage as it begins, in the order of MeshStats::stages, and
// each stage's peak memory is the process's, so it never falls.
TEST(Pipeline, ProgressAndStageMemoryFollowTheStages) {
  Options options;
  options.surface_level = 5;
  std::vector<std::string> begun;
  options.progress = [&](const char* stage) { begun.emplace_back(stage); };
  const Domain domain = Domain::from_file(test::source_dir() + "/data/a.poly", options);
  const MeshResult result = generate_mesh(domain, options);
  ASSERT_EQ(begun.size(), result.stats.stages.size());
  std::size_t previous = 0;
  for (std::size_t k = 0; k < begun.size(); ++k) {
    EXPECT_EQ(begun[k], result.stats.stages[k].stage);
    EXPECT_GE(result.stats.stages[k].peak_rss_bytes, previous);
    previous = result.stats.stages[k].peak_rss_bytes;
  }
  EXPECT_GT(previous, 1u << 20);
  EXPECT_LE(previous, peak_rss_bytes());
}

}  // namespace
}  // namespace mixquad
