// Multi-region domains: interfaces, region labels, per-region size bounds, and the checker's
// per-region verdicts on meshes broken on purpose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "../test_support.hpp"
#include "region_meshes.hpp"
#include "geometry/geometry.hpp"
#include "mixquad/mixquad.hpp"
#include "mixquad/quality.hpp"

namespace mixquad {
namespace {

using test::area_by_label;
using test::make_input;
using test::mesh_of;
using test::square;

std::string regions_dir() { return test::source_dir() + "/data/regions"; }

std::map<std::int32_t, double> area_by_label(const Domain& d) {
  std::map<std::int32_t, double> area;
  for (const DomainRegion& r : d.regions()) area[r.label] += r.area;
  return area;
}

TEST(Regions, LonsoHasItsTwoLabelsWithTheirAreasAtEveryLevel) {
  const Domain domain = Domain::from_file(regions_dir() + "/lonso.poly", Options{});
  ASSERT_EQ(domain.regions().size(), 2u);
  EXPECT_EQ(domain.num_interfaces(), 1u);
  for (int s = 1; s <= 8; ++s) {
    SCOPED_TRACE("-s " + std::to_string(s));
    const MeshResult r = mesh_of(domain, s);
    const std::map<std::int32_t, double> area = area_by_label(r.mesh);
    ASSERT_EQ(area.size(), 2u);
    // The L is 3 x 3 less a unit square; the hexagon's shoelace area is 2.5.
    EXPECT_NEAR(area.at(2), 2.5, 1e-12);
    EXPECT_NEAR(area.at(1), 5.5, 1e-12);
  }
}

// Every bundled multi-region input, at the guarantee matrix's levels: each label's cells cover
// its regions' area, independently of the checker (which must accept the mesh too).
TEST(Regions, EveryRegionInputKeepsEachLabelsArea) {
  for (const std::string& file : test::files_in(regions_dir(), ".poly")) {
    const Domain domain = Domain::from_file(file, Options{});
    const std::map<std::int32_t, double> expected = area_by_label(domain);
    for (const auto& [all, surface] : {std::pair{0, 2}, {0, 5}, {2, 4}}) {
      SCOPED_TRACE(file + " -a " + std::to_string(all) + " -s " + std::to_string(surface));
      const MeshResult r = mesh_of(domain, surface, all);
      EXPECT_TRUE(check_fitted_mesh(r.mesh, domain).valid());
      const std::map<std::int32_t, double> area = area_by_label(r.mesh);
      ASSERT_EQ(area.size(), expected.size());
      for (const auto& [label, a] : expected) EXPECT_NEAR(area.at(label), a, 1e-9 * domain.area()) << "label " << label;
    }
  }
}

TEST(Regions, NoQuadPairsTrianglesAcrossAnInterface) {
  // Every edge two cells share between two regions lies on the interface: both its nodes on
  // the input polyline. Recombination across the interface would leave a cell of one region
  // reaching into the other, which the region areas above would also see.
  const Domain domain = Domain::from_file(regions_dir() + "/nested_rings.poly", Options{});
  const MeshResult r = mesh_of(domain, 4);
  std::set<std::uint32_t> regions(r.mesh.cell_region.begin(), r.mesh.cell_region.end());
  EXPECT_EQ(regions.size(), 4u);
  EXPECT_EQ(r.stats.check.misfit_regions, 0u);
  EXPECT_EQ(r.stats.check.cells_outside, 0u);
}

TEST(Regions, ASizeBoundHoldsInItsRegionOnly) {
  InputPolylines in = make_input({square(0, 0, 4), square(1.1, 1.3, 1.5)});
  in.region_seeds = {RegionSeed{{0.5, 0.5}, 1, 0.0, 0}, RegionSeed{{2, 2}, 2, 0.01, 0}};
  const Domain domain = Domain::from_polylines(in, Options{});
  const MeshResult r = mesh_of(domain, 2);
  double largest_inside = 0, largest_outside = 0;
  for (std::size_t c = 0; c < r.mesh.num_cells(); ++c) {
    double& largest = r.mesh.cell_label(c) == 2 ? largest_inside : largest_outside;
    largest = std::max(largest, cell_signed_area(r.mesh, c));
  }
  EXPECT_LE(largest_inside, 0.01);
  EXPECT_GT(largest_outside, 0.04);  // the bound does not spread over the whole domain
}

TEST(Regions, SeedsMustAgreeAndStayOffTheBoundary) {
  InputPolylines in = make_input({square(0, 0, 4), square(1, 1, 2)});
  in.region_seeds = {RegionSeed{{2, 2}, 1, 0.0, 7}, RegionSeed{{2.5, 2.5}, 2, 0.0, 8}};
  try {
    make_geometry(in, Kernel::Epick, FeatureAngles{});
    FAIL() << "two labels for one region were accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 8);
    EXPECT_NE(e.message().find("region point 2 and region point 1 lie in the same region"), std::string::npos);
  }
  in.region_seeds = {RegionSeed{{1, 2}, 1, 0.0, 9}};
  try {
    make_geometry(in, Kernel::Epick, FeatureAngles{});
    FAIL() << "a seed on an interface was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 9);
    EXPECT_NE(e.message().find("lies on the boundary"), std::string::npos);
  }
  // A seed outside the domain is ignored with a warning, as Triangle ignores it.
  in.region_seeds = {RegionSeed{{5, 5}, 3, 0.0, 10}};
  const auto g = make_geometry(in, Kernel::Epick, FeatureAngles{});
  ASSERT_EQ(g->warnings().size(), 1u);
  EXPECT_NE(g->warnings()[0].find("lies outside the domain"), std::string::npos);
}

TEST(Regions, ASeededFaceIsARegionWhereParityWouldMakeItAHole) {
  InputPolylines in = make_input({square(0, 0, 4), square(1, 1, 2)});
  EXPECT_DOUBLE_EQ(make_geometry(in, Kernel::Epick, FeatureAngles{})->boundary().area, 12);
  in.region_seeds = {RegionSeed{{2, 2}, 5, 0.0, 0}};
  const auto g = make_geometry(in, Kernel::Epick, FeatureAngles{});
  const Boundary& b = g->boundary();
  EXPECT_DOUBLE_EQ(b.area, 16);
  ASSERT_EQ(b.regions.size(), 2u);
  EXPECT_EQ(b.regions[g->region_at({2, 2})].label, 5);
  EXPECT_EQ(b.regions[g->region_at({0.5, 0.5})].label, 0);
}

// The checker on meshes broken on purpose: a cell moved to the region across the interface,
// and a node on the interface moved off it.
class BrokenRegions : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = std::make_unique<Domain>(Domain::from_file(regions_dir() + "/lonso.poly", Options{}));
    mesh_ = mesh_of(*domain_, 4).mesh;
    ASSERT_TRUE(check_fitted_mesh(mesh_, *domain_).valid());
  }
  std::unique_ptr<Domain> domain_;
  Mesh mesh_;
};

TEST_F(BrokenRegions, ACellInTheWrongRegionIsRefused) {
  // The first cell of region 1 with a node on the interface (a node of a region-2 cell).
  std::vector<char> in_region_2(mesh_.num_nodes(), 0);
  for (std::size_t c = 0; c < mesh_.num_cells(); ++c)
    if (mesh_.cell_region[c] == 1)
      for (std::size_t k = 0; k < mesh_.cell_size(c); ++k) in_region_2[mesh_.cell_begin(c)[k]] = 1;
  for (std::size_t c = 0; c < mesh_.num_cells(); ++c) {
    if (mesh_.cell_region[c] != 0) continue;
    bool touches = false;
    for (std::size_t k = 0; k < mesh_.cell_size(c); ++k) touches = touches || in_region_2[mesh_.cell_begin(c)[k]];
    if (!touches) continue;
    mesh_.cell_region[c] = 1;
    break;
  }
  const MeshCheckReport r = check_fitted_mesh(mesh_, *domain_);
  EXPECT_FALSE(r.valid());
  EXPECT_GT(r.cells_outside, 0u);
  EXPECT_GT(r.misfit_regions, 0u);
}

TEST_F(BrokenRegions, AnInterfaceNodeOffTheInterfaceIsRefused) {
  // The hexagon's vertex (1, 1) is a node of both regions' cells; move it a little.
  for (std::size_t n = 0; n < mesh_.num_nodes(); ++n)
    if (mesh_.xy[2 * n] == 1.0 && mesh_.xy[2 * n + 1] == 1.0) mesh_.xy[2 * n] += 1e-3;
  const MeshCheckReport r = check_fitted_mesh(mesh_, *domain_);
  EXPECT_FALSE(r.valid());
  EXPECT_GT(r.nodes_off_boundary + r.missing_features, 0u);
}

TEST(Regions, MshFilesCarryThePhysicalGroupOfEachLabel) {
  const Domain domain = Domain::from_file(regions_dir() + "/lonso.poly", Options{});
  const MeshResult r = mesh_of(domain, 3);
  const std::string path = ::testing::TempDir() + "/lonso_regions.msh";
  write_mesh(r.mesh, MeshFormat::Gmsh22, path);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("$PhysicalNames\n2\n2 1 \"region 1\"\n2 2 \"region 2\"\n$EndPhysicalNames"), std::string::npos);
  // Element c + 1 has physical tag = its label.
  const std::string first = "\n1 " + std::to_string(r.mesh.cell_size(0) == 3 ? 2 : 3) + " 2 " +
                            std::to_string(r.mesh.cell_label(0)) + " ";
  EXPECT_NE(text.find(first), std::string::npos);
}

}  // namespace
}  // namespace mixquad
