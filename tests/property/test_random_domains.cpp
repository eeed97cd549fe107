// Property tests: seeded random domains at random levels and modes, each mesh checked by the
// library checker; and determinism (the same input and options give the same mesh).
//
// Domains: star-shaped outer loops (random angles and radii), some with star-shaped holes
// placed on a ring, some near-degenerate (collinear runs of vertices, a hole a hair from the
// outer loop, coordinates offset by 1e6). Inputs the geometry layer rejects (a random hole
// can cross the outer loop) are counted and skipped; most are valid by construction.
// MIXQUAD_PROPERTY_CASES overrides the number of cases (default 300; run many thousands
// once before a release: MIXQUAD_PROPERTY_CASES=5000 tests/mixquad_tests --gtest_filter='Property*').
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "../test_support.hpp"
#include "mixquad/mixquad.hpp"

namespace mixquad {
namespace {

std::vector<Point2> star(std::mt19937_64& rng, Point2 c, double r_min, double r_max, int n) {
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), radius(r_min, r_max);
  std::vector<double> angles(n);
  for (double& a : angles) a = angle(rng);
  std::sort(angles.begin(), angles.end());
  std::vector<Point2> out;
  for (double a : angles) {
    const double r = radius(rng);
    out.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return out;
}

// Inserts collinear vertices along some edges (exact midpoints in binary: t = 1/2, 1/4).
void add_collinear_runs(std::mt19937_64& rng, std::vector<Point2>& loop) {
  std::vector<Point2> out;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Point2 a = loop[i], b = loop[(i + 1) % loop.size()];
    out.push_back(a);
    if (rng() % 3 == 0)
      for (double t : {0.25, 0.5, 0.75}) out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
  }
  loop = out;
}

struct Case {
  InputPolylines input;
  Options options;
  std::string what;
};

Case random_case(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int kind = static_cast<int>(rng() % 4);
  const double offset = kind == 3 ? 1e6 : 0.0;
  std::vector<std::vector<Point2>> loops{star(rng, {offset, offset}, 0.6, 1.0, 5 + static_cast<int>(rng() % 40))};
  if (kind >= 1) {
    const int holes = 1 + static_cast<int>(rng() % 4);
    for (int h = 0; h < holes; ++h) {
      const double a = 2 * M_PI * h / holes;
      std::vector<Point2> hole = star(rng, {offset + 0.3 * std::cos(a), offset + 0.3 * std::sin(a)}, 0.03, 0.12,
                                      3 + static_cast<int>(rng() % 8));
      std::reverse(hole.begin(), hole.end());
      loops.push_back(hole);
    }
  }
  if (kind == 2) add_collinear_runs(rng, loops[0]);
  Case c{test::make_input(loops), Options{}, ""};
  c.options.surface_level = 1 + static_cast<int>(rng() % 6);
  c.options.all_level = static_cast<int>(rng() % 4);
  if (rng() % 4 == 0) c.options.transitions = TransitionStyle::Reference;
  if (rng() % 5 == 0) c.options.smooth = false;
  if (rng() % 6 == 0) c.options.kernel = Kernel::Epeck;
  c.what = "seed " + std::to_string(seed) + " kind " + std::to_string(kind) + " -a " +
           std::to_string(c.options.all_level) + " -s " + std::to_string(c.options.surface_level);
  return c;
}

std::size_t cases() {
  const char* env = std::getenv("MIXQUAD_PROPERTY_CASES");
  return env ? std::strtoull(env, nullptr, 10) : 300;
}

TEST(Property, RandomDomainsGiveValidMeshes) {
  std::size_t meshed = 0, rejected = 0;
  for (std::uint64_t seed = 1; seed <= cases(); ++seed) {
    Case c = random_case(seed);
    SCOPED_TRACE(c.what);
    std::unique_ptr<Domain> domain;
    try {
      domain = std::make_unique<Domain>(Domain::from_polylines(c.input, c.options));
    } catch (const InputError&) {
      ++rejected;  // a random hole crossing the outer loop: the checker of inputs works
      continue;
    }
    const MeshResult r = generate_mesh(*domain, c.options);
    const MeshCheckReport report = check_fitted_mesh(r.mesh, *domain);
    ASSERT_TRUE(report.valid()) << report.problems();
    ++meshed;
  }
  std::printf("property: %zu meshes valid, %zu random inputs rejected as invalid\n", meshed, rejected);
  EXPECT_GT(meshed, rejected);
}

TEST(Property, SameInputAndOptionsGiveTheSameMesh) {
  // Only building the domain may reject a random input; meshing a valid domain must work, so
  // generate_mesh is outside the try. Seeds 1000..1019 hold nine cases of kind 0 (one star, no
  // hole: a simple polygon by construction, always valid; the kind is the first draw of
  // std::mt19937_64, which the standard fixes), so at least nine comparisons are made.
  std::size_t compared = 0, rejected = 0;
  for (std::uint64_t seed = 1000; seed < 1020; ++seed) {
    Case c = random_case(seed);
    SCOPED_TRACE(c.what);
    std::unique_ptr<Domain> d1;
    try {
      d1 = std::make_unique<Domain>(Domain::from_polylines(c.input, c.options));
    } catch (const InputError&) {
      ++rejected;
      continue;
    }
    const Domain d2 = Domain::from_polylines(c.input, c.options);  // accepted once: must be again
    const MeshResult a = generate_mesh(*d1, c.options), b = generate_mesh(d2, c.options);
    ASSERT_GT(a.mesh.num_cells(), 0u);
    EXPECT_EQ(a.mesh.xy, b.mesh.xy);
    EXPECT_EQ(a.mesh.cell_node, b.mesh.cell_node);
    EXPECT_EQ(a.mesh.cell_offset, b.mesh.cell_offset);
    EXPECT_EQ(a.mesh.cell_level, b.mesh.cell_level);
    EXPECT_EQ(a.mesh.cell_leaf, b.mesh.cell_leaf);
    EXPECT_EQ(a.quadtree.element_leaf, b.quadtree.element_leaf);
    ++compared;
  }
  std::printf("determinism: %zu meshes compared, %zu random inputs rejected as invalid\n", compared, rejected);
  ASSERT_GT(compared, 0u) << "every input was rejected: nothing was compared";
  EXPECT_GE(compared, 9u);
}

// Issue 11's class 4: rectangles 100 to 1e5 times longer than wide, turned off the axes, scaled
// and offset, at coarse levels (cells far wider than the rectangle). The band's wall pieces
// follow the cells along the channel and stand opposite each other on its two walls, so the
// triangles across it pair into rectangles: the target floors everywhere, nearly all quads.
TEST(Property, ThinRotatedRectanglesMeshIntoQuadsWithinTheTargetFloors) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 24; ++i) {
    const double aspect = std::pow(10.0, 2 + 3 * unit(rng)), angle = 2 * M_PI * unit(rng);
    const double scale = std::pow(10.0, -4 + 8 * unit(rng)), offset = scale * std::pow(10.0, 3 * unit(rng));
    const double c = std::cos(angle), s = std::sin(angle);
    std::vector<Point2> rect;
    for (const Point2 p : {Point2{0, 0}, Point2{1, 0}, Point2{1, 1 / aspect}, Point2{0, 1 / aspect}})
      rect.push_back({offset + scale * (c * p.x - s * p.y), -offset + scale * (s * p.x + c * p.y)});
    Options options;
    options.surface_level = 2 + i % 3;
    SCOPED_TRACE("aspect " + std::to_string(aspect) + " angle " + std::to_string(angle * 180 / M_PI) + " scale " +
                 std::to_string(scale) + " -s " + std::to_string(options.surface_level));
    const Domain domain = Domain::from_polylines(test::make_input({rect}), options);
    const MeshResult r = generate_mesh(domain, options);
    const MeshCheckReport check = check_fitted_mesh(r.mesh, domain);
    ASSERT_TRUE(check.valid()) << check.problems();
    const QualityFloorReport floors = check_quality_floors(r.mesh, domain, kMixedTargetFloors);
    EXPECT_TRUE(floors.met()) << floors.problems();
    EXPECT_GE(quality_report(r.mesh).quads, 0.8 * r.mesh.num_cells());
  }
}

TEST(Property, TooLargeAMeshStopsBeforeItIsBuilt) {
  Options options;
  options.all_level = 20;  // 4^20 leaves over the square
  options.max_elements = 100000;
  const Domain d = Domain::from_polylines(test::make_input({test::square(0, 0, 1)}), options);
  EXPECT_THROW(generate_mesh(d, options), ResourceLimitError);
  options.all_level = 4;
  EXPECT_NO_THROW(generate_mesh(d, options));
}

}  // namespace
}  // namespace mixquad
