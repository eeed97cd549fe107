// Families of inputs where plain doubles decide wrongly (issue 11): each is generated from a
// seed, meshed with the fast kernel under verify_predicates (every decision made again
// exactly) and with both exact kernels. The suite prints, per family, the disagreements per
// million decisions and how often the fast kernel's mesh is invalid beside the exact kernels'
// (the README's table), and requires
//   - every mesh of epick, epeck and the default kernel valid,
//   - each family to make plain doubles disagree somewhere: a family that does not has lost
//     what it is for.
// The families (Kettner et al., "Classroom examples of robustness problems in geometric
// computations", give the recipe: points within a few ulps of a line):
//   lattice_corners  a triangular hole in the unit square (whose lattice is the dyadic
//                    grid) with an edge through a quadtree lattice corner of the levels meshed,
//                    its ends rounded to doubles: the corner is an ulp or so off the edge
//   lattice_lines    a quadrilateral hole whose vertices are lattice points moved 1-3 ulps off
//                    the lattice lines
//   offset_chains    a hole of 40 points within a few ulps of a diagonal line, in a unit
//                    square offset by 1e2..1e6 (fewer bits left below the point)
//   near_touching_holes  two triangular holes, the tip of one 2-8 ulps (of the offset, 0 to
//                    1e6) beside the middle of the other's edge
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <functional>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "mixquad/mixquad.hpp"

namespace mixquad {
namespace {

using Loops = std::vector<std::vector<Point2>>;

double ulps_off(double v, int ulps) {
  for (; ulps > 0; --ulps) v = std::nextafter(v, INFINITY);
  for (; ulps < 0; ++ulps) v = std::nextafter(v, -INFINITY);
  return v;
}

Loops lattice_corners(std::mt19937_64& rng) {
  const int level = std::uniform_int_distribution<int>(3, 7)(rng);
  const int cells = 1 << level;
  std::uniform_int_distribution<int> index(cells / 4 + 1, 3 * cells / 4 - 1);
  const Point2 corner{double(index(rng)) / cells, double(index(rng)) / cells};
  const double angle = std::uniform_real_distribution<double>(0.0, 6.283185307179586)(rng);
  std::uniform_real_distribution<double> length(0.05, 0.15);
  const double dx = std::cos(angle), dy = std::sin(angle), back = length(rng), ahead = length(rng), side = length(rng);
  // The ends are rounded to doubles, so the corner lies a rounding off the edge between them.
  const Point2 a{corner.x - back * dx, corner.y - back * dy}, b{corner.x + ahead * dx, corner.y + ahead * dy};
  const Point2 apex{corner.x - side * dy, corner.y + side * dx};  // left of a -> b
  return {test::square(0, 0, 1), {a, apex, b}};                   // the hole clockwise
}

Loops lattice_lines(std::mt19937_64& rng) {
  const int level = std::uniform_int_distribution<int>(3, 7)(rng);
  const int cells = 1 << level;
  std::uniform_int_distribution<int> ulps(-3, 3);
  const int lo = std::uniform_int_distribution<int>(1, cells / 2 - 1)(rng);
  const int hi = std::uniform_int_distribution<int>(cells / 2 + 1, cells - 1)(rng);
  auto near = [&](int i) { return ulps_off(double(i) / cells, ulps(rng)); };
  const int mid = (lo + hi) / 2;
  // A kite from lattice points, each coordinate moved a few ulps: clockwise, a hole.
  return {test::square(0, 0, 1), {{near(mid), near(lo)}, {near(lo), near(mid)}, {near(mid), near(hi)}, {near(hi), near(mid)}}};
}

Loops offset_chains(std::mt19937_64& rng) {
  const double offset = std::pow(10.0, std::uniform_int_distribution<int>(2, 6)(rng));
  std::uniform_int_distribution<int> ulps(-3, 3);
  // An apex below the diagonal, then x-monotone points along it from (0.2, 0.2) to (0.8, 0.8),
  // each a few ulps off it: clockwise, a hole.
  std::vector<Point2> hole{{offset + 0.7, offset + 0.3}};
  for (int k = 0; k < 40; ++k) {
    const double t = offset + 0.2 + 0.6 * k / 39.0;
    hole.push_back({t, ulps_off(t, ulps(rng))});
  }
  return {test::square(offset, offset, 1), hole};
}

Loops near_touching_holes(std::mt19937_64& rng) {
  const double offset = std::pow(10.0, std::uniform_int_distribution<int>(0, 6)(rng)) - 1;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // A triangle's edge from (0.3, 0.3) at some angle, and a second triangle whose tip is 2-8 ulps
  // (of the offset) beside that edge's middle, on its outer side.
  const double angle = 0.2 + 1.2 * unit(rng), dx = std::cos(angle), dy = std::sin(angle), len = 0.3;
  const Point2 a{offset + 0.35, offset + 0.35}, b{a.x + len * dx, a.y + len * dy};
  const Point2 c{a.x + 0.5 * len * dx + 0.2 * dy, a.y + 0.5 * len * dy - 0.2 * dx};  // right of a -> b
  const double step = std::nextafter(offset + 1.0, INFINITY) - (offset + 1.0);
  const double away = std::uniform_int_distribution<int>(2, 8)(rng) * step;
  const Point2 mid{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
  const Point2 tip{mid.x - away * dy, mid.y + away * dx};  // left of a -> b, a few ulps off
  const Point2 left{tip.x - 0.1 * dx - 0.2 * dy, tip.y - 0.1 * dy + 0.2 * dx};
  const Point2 right{tip.x + 0.1 * dx - 0.2 * dy, tip.y + 0.1 * dy + 0.2 * dx};
  return {test::square(offset, offset, 1), {a, c, b}, {tip, right, left}};
}

struct Family {
  const char* name;
  std::function<Loops(std::mt19937_64&)> make;
};

struct Tally {
  int cases = 0, rejected = 0, fast_invalid = 0, epick_invalid = 0, epeck_invalid = 0, default_invalid = 0;
  std::size_t decisions = 0, disagreements = 0;
};

// Whether a kernel's mesh of the input is valid (the checker run apart from the pipeline, so
// that the fast kernel's own mesh is judged, not one made again with exact constructions);
// the decisions and disagreements are added to the tally with verify_predicates on.
bool valid_mesh(const InputPolylines& input, Options options, Tally* decisions) {
  options.check = false;
  options.verify_predicates = decisions != nullptr;
  try {
    const Domain domain = Domain::from_polylines(input, options);
    const MeshResult r = generate_mesh(domain, options);
    if (decisions)
      for (const PredicateCheck& c : r.stats.predicate_checks)
        decisions->decisions += c.calls, decisions->disagreements += c.disagreements;
    return check_fitted_mesh(r.mesh, domain).valid();
  } catch (const ResourceLimitError&) {
    return false;
  }
}

TEST(PredicateFamilies, ExactKernelsAreAlwaysValidAndDoublesDisagreeInEveryFamily) {
  const Family families[] = {{"lattice_corners", lattice_corners}, {"lattice_lines", lattice_lines},
                             {"offset_chains", offset_chains}, {"near_touching_holes", near_touching_holes}};
  const std::pair<int, int> levels[] = {{0, 4}, {0, 5}, {0, 6}, {0, 7}, {2, 5}, {3, 6}};
  // MIXQUAD_FAMILY_CASES=1000 for the README's table; CTest runs 40 a family.
  const int cases = std::getenv("MIXQUAD_FAMILY_CASES") ? std::atoi(std::getenv("MIXQUAD_FAMILY_CASES")) : 40;
  std::printf("| family | cases | rejected | decisions | disagreements per million | fast invalid | epick invalid | "
              "epeck invalid | default invalid |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const Family& family : families) {
    Tally t;
    std::mt19937_64 rng(20261221);
    for (int k = 0; k < cases; ++k) {
      const InputPolylines input = test::make_input(family.make(rng));
      const auto [all, surface] = levels[k % std::size(levels)];
      SCOPED_TRACE(std::string(family.name) + " case " + std::to_string(k) + " -a " + std::to_string(all) + " -s " +
                   std::to_string(surface));
      Options options;
      options.all_level = all;
      options.surface_level = surface;
      try {
        (void)Domain::from_polylines(input, options);
      } catch (const InputError&) {
        ++t.rejected;  // vertices too close to another segment once rounded: refused, as documented
        continue;
      }
      ++t.cases;
      const bool by_default = valid_mesh(input, options, nullptr);
      t.default_invalid += !by_default;
      EXPECT_TRUE(by_default) << "default kernel";
      options.kernel = Kernel::Epick;
      const bool epick = valid_mesh(input, options, nullptr);
      t.epick_invalid += !epick;
      EXPECT_TRUE(epick) << "epick";
      options.kernel = Kernel::Epeck;
      const bool epeck = valid_mesh(input, options, nullptr);
      t.epeck_invalid += !epeck;
      EXPECT_TRUE(epeck) << "epeck";
      options.kernel = Kernel::Fast;
      t.fast_invalid += !valid_mesh(input, options, &t);
    }
    std::printf("| %s | %d | %d | %zu | %.1f | %d | %d | %d | %d |\n", family.name, t.cases, t.rejected, t.decisions,
                t.decisions ? 1e6 * double(t.disagreements) / double(t.decisions) : 0.0, t.fast_invalid, t.epick_invalid,
                t.epeck_invalid, t.default_invalid);
    EXPECT_GT(t.cases, cases / 2) << family.name << ": most cases must be valid inputs";
    EXPECT_GT(t.disagreements, 0u) << family.name << ": plain doubles never disagreed with exact arithmetic";
  }
}

}  // namespace
}  // namespace mixquad
