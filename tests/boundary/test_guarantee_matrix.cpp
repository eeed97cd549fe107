// The boundary-fitting guarantee matrix: every bundled (with the multi-region inputs of
// data/regions, whose regions the checker verifies one by one) and shared corpus input at -s 1..8,
// alone and with -a 1..4, gives a mesh the library checker accepts: oriented, conforming,
// closed boundary with one loop per input loop, boundary nodes on the polyline, every sharp
// feature a node, nothing outside, the domain's area; and the quality floors
// (check_quality_floors: kMixedTargetFloors, angles >= 20 degrees and quads' scaled Jacobian >=
// 0.5, except in input angles under 40 degrees, where half the input angle is the floor) with at
// least 30 % quads in every mesh; and with --all-quad, quads only, within kMixedFloors (15
// degrees, 0.3). It prints the quad share per input and how many meshes meet the mode's
// target: kMixedTargetFloors, kAllQuadFloors (corners in [40, 140] degrees, except in input
// angles under 40).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "../test_support.hpp"
#include "mixquad/mixquad.hpp"

namespace mixquad {
namespace {

struct Config {
  int all, surface;
};

std::vector<Config> configs() {
  std::vector<Config> out;
  // One level below the -s 2..9 and -a 2..5 of before levels matched mesher_roi's: the same
  // cell sizes.
  for (int s = 1; s <= 8; ++s) out.push_back({0, s});
  for (int a = 1; a <= 4; ++a) out.push_back({a, 2 * a});
  return out;
}

std::vector<std::string> inputs() {
  std::vector<std::string> files = test::files_in(test::source_dir() + "/data", ".poly");
  for (const std::string& f : test::files_in(test::source_dir() + "/data/regions", ".poly")) files.push_back(f);
  const std::string shared = test::shared_dir();
  for (const std::string& f : test::files_in(shared.empty() ? "" : shared + "/data/corpus", ".poly")) files.push_back(f);
  return files;
}

// Meshes `file` at every level of the matrix, in the mode `all_quad` says, and checks each mesh
// and the mode's floors; returns the smallest quad share of a mesh and prints the total's.
double check_every_level(const std::string& file, bool all_quad) {
  Options options;
  options.all_quad = all_quad;
  const Domain domain = Domain::from_file(file, options);
  std::size_t cells = 0, quads = 0, meshes = 0, within_target = 0;
  double worst_share = 1.0;
  for (const Config& c : configs()) {
    // The 100k-vertex outline is as fine as its vertices at any level; two levels suffice.
    if (file.find("100k") != std::string::npos && c.surface != 1 && c.surface != 8) continue;
    SCOPED_TRACE(file + " -a " + std::to_string(c.all) + " -s " + std::to_string(c.surface) +
                 (all_quad ? " --all-quad" : ""));
    options.all_level = c.all;
    options.surface_level = c.surface;
    const MeshResult r = generate_mesh(domain, options);
    const MeshCheckReport check = check_fitted_mesh(r.mesh, domain);
    EXPECT_TRUE(check.valid()) << check.problems();
    const QualityReport q = quality_report(r.mesh);
    EXPECT_GT(q.min_jacobian, 0.0);
    // The mixed mode is held to its target; the all-quad mode to the mixed floors, its own
    // target (kAllQuadFloors) counted.
    const QualityFloorReport floors = check_quality_floors(r.mesh, domain, all_quad ? kMixedFloors : kMixedTargetFloors);
    EXPECT_TRUE(floors.met()) << floors.problems();
    within_target += check_quality_floors(r.mesh, domain, all_quad ? kAllQuadFloors : kMixedTargetFloors).met();
    ++meshes;
    cells += r.mesh.num_cells();
    quads += q.quads;
    worst_share = std::min(worst_share, double(q.quads) / double(r.mesh.num_cells()));
  }
  std::printf("%s%s: %zu cells, %.1f %% quads, worst mesh %.1f %%", file.c_str(), all_quad ? " (all-quad)" : "", cells,
              100.0 * quads / cells, 100.0 * worst_share);
  std::printf(", %zu of %zu meshes within %s", within_target, meshes, all_quad ? "kAllQuadFloors" : "kMixedTargetFloors");
  std::printf("\n");
  return worst_share;
}

class GuaranteeMatrix : public ::testing::TestWithParam<std::string> {};

TEST_P(GuaranteeMatrix, EveryLevelGivesAValidFittedMesh) {
  // Quad-dominant: no mesh of the matrix below 30 % quads (the reference's -s meshes have
  // 26-56 %).
  EXPECT_GE(check_every_level(GetParam(), false), 0.3);
}

TEST_P(GuaranteeMatrix, EveryLevelGivesAValidAllQuadMesh) {
  EXPECT_EQ(check_every_level(GetParam(), true), 1.0);
}

INSTANTIATE_TEST_SUITE_P(Inputs, GuaranteeMatrix, ::testing::ValuesIn(inputs()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = std::filesystem::path(info.param).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           const bool shared = info.param.find("/data/corpus/") != std::string::npos;
                           const bool regions = info.param.find("/data/regions/") != std::string::npos;
                           return (shared ? "shared_" : regions ? "regions_" : "bundled_") + name;
                         });

}  // namespace
}  // namespace mixquad
