// VTK and SVG writers, and the temporary-then-rename file they write through.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "io/atomic_file.hpp"
#include "mixquad/mesh.hpp"
#include "mixquad/writers.hpp"

namespace fs = std::filesystem;

namespace {

class Writers : public mixquad::test::TempDirTest {
 protected:


  // Names in the directory that look like a writer's temporary.
  std::vector<std::string> temporaries() const {
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      if (name.find(".tmp.") != std::string::npos) found.push_back(name);
    }
    return found;
  }

};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A unit square quad beside a right triangle; node 4 sits at x = 0.1 + 2, and node 1 at
// x = 0.1, which has no short exact decimal form.
mixquad::Mesh two_cells() {
  mixquad::Mesh mesh;
  mesh.add_node(0.0, 0.0);
  mesh.add_node(0.1, 0.0);
  mesh.add_node(0.1, 1.0);
  mesh.add_node(0.0, 1.0);
  mesh.add_node(1.1, 0.0);
  const std::uint32_t quad[] = {0, 1, 2, 3};
  const std::uint32_t tri[] = {1, 4, 2};
  mesh.add_cell(std::begin(quad), std::end(quad), 3, 7);
  mesh.add_cell(std::begin(tri), std::end(tri), 2, 8);
  return mesh;
}

// Reads the words of a legacy VTK file following `keyword`.
std::istringstream after(const std::string& text, const std::string& keyword) {
  const std::size_t at = text.find(keyword);
  EXPECT_NE(at, std::string::npos) << keyword;
  return std::istringstream(at == std::string::npos ? "" : text.substr(at + keyword.size()));
}

}  // namespace

TEST_F(Writers, VtkRoundTrip) {
  const mixquad::Mesh mesh = two_cells();
  mixquad::write_vtk(mesh, path("mesh.vtk"), true);
  const std::string text = slurp(path("mesh.vtk"));
  EXPECT_EQ(text.rfind("# vtk DataFile Version 3.0\n", 0), 0u);
  EXPECT_NE(text.find("\nASCII\nDATASET UNSTRUCTURED_GRID\n"), std::string::npos);

  std::istringstream points = after(text, "POINTS ");
  std::size_t n = 0;
  std::string type;
  points >> n >> type;
  ASSERT_EQ(n, 5u);
  EXPECT_EQ(type, "double");
  std::vector<double> xyz(3 * n);
  for (double& v : xyz) points >> v;
  ASSERT_TRUE(points);
  EXPECT_EQ(xyz[3], 0.1);  // exact: 17 significant digits round-trip
  EXPECT_EQ(xyz[12], 1.1);
  EXPECT_EQ(xyz[5], 0.0);  // z

  std::istringstream cells = after(text, "CELLS ");
  std::size_t count = 0, size = 0;
  cells >> count >> size;
  EXPECT_EQ(count, 2u);
  EXPECT_EQ(size, 9u);  // 2 counts + 4 + 3 node indices
  std::vector<unsigned> cell(9);
  for (unsigned& v : cell) cells >> v;
  EXPECT_EQ(cell, (std::vector<unsigned>{4, 0, 1, 2, 3, 3, 1, 4, 2}));

  std::istringstream types = after(text, "CELL_TYPES ");
  int t0 = 0, t1 = 0;
  types >> count >> t0 >> t1;
  EXPECT_EQ(t0, 9);  // VTK_QUAD
  EXPECT_EQ(t1, 5);  // VTK_TRIANGLE

  EXPECT_NE(text.find("CELL_DATA 2\n"), std::string::npos);
  std::istringstream level = after(text, "SCALARS level int 1\nLOOKUP_TABLE default\n");
  int l0 = 0, l1 = 0;
  level >> l0 >> l1;
  EXPECT_EQ(l0, 3);
  EXPECT_EQ(l1, 2);
  std::istringstream angle = after(text, "SCALARS min_angle double 1\nLOOKUP_TABLE default\n");
  double a0 = 0, a1 = 0;
  angle >> a0 >> a1;
  EXPECT_NEAR(a0, 90.0, 1e-12);
  EXPECT_NEAR(a1, 45.0, 1e-12);
  EXPECT_NE(text.find("SCALARS type int 1\n"), std::string::npos);
  EXPECT_NE(text.find("SCALARS scaled_jacobian double 1\n"), std::string::npos);
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Writers, VtkWithoutQualityHasNoCellData) {
  mixquad::write_vtk(two_cells(), path("plain.vtk"), false);
  EXPECT_EQ(slurp(path("plain.vtk")).find("CELL_DATA"), std::string::npos);
}

TEST_F(Writers, WriteFailureNamesTheTarget) {
  const std::string target = path("no/such/dir/mesh.vtk");
  try {
    mixquad::write_vtk(two_cells(), target, false);
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot write " + target + ": ", 0), 0u) << e.what();
  }
}

TEST_F(Writers, AtomicFileUncommittedLeavesTheTargetAlone) {
  const std::string target = path("out.txt");
  std::ofstream(target) << "old content\n";
  {
    mixquad::detail::AtomicFile file(target);
    file.stream() << "new content that is never committed\n";
    EXPECT_EQ(temporaries().size(), 1u);
  }
  EXPECT_EQ(slurp(target), "old content\n");
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Writers, AtomicFileCommitReplacesTheTarget) {
  const std::string target = path("out.txt");
  std::ofstream(target) << "old content\n";
  {
    mixquad::detail::AtomicFile file(target);
    file.stream() << "new\n";
    file.commit();
  }
  EXPECT_EQ(slurp(target), "new\n");
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Writers, AtomicFileFailedRenameCleansUp) {
  // A directory in the target's place: the rename fails, the temporary must go.
  const std::string target = path("taken");
  fs::create_directories(dir_ / "taken" / "child");
  {
    mixquad::detail::AtomicFile file(target);
    file.stream() << "data\n";
    EXPECT_THROW(file.commit(), std::runtime_error);
  }
  EXPECT_TRUE(temporaries().empty());
  EXPECT_TRUE(fs::is_directory(target));
}

TEST_F(Writers, SvgIsWellFormedEnough) {
  const mixquad::Mesh mesh = two_cells();
  mixquad::InputPolylines input;
  input.points = {{0.0, 0.0}, {1.1, 0.0}, {0.1, 1.0}, {0.0, 1.0}};
  input.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
  input.loops.push_back({{0, 1, 2, 3}, 0});
  mixquad::write_svg(mesh, &input, path("mesh.svg"));
  const std::string svg = slurp(path("mesh.svg"));
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_NE(svg.find("viewBox=\"0 0 "), std::string::npos);
  EXPECT_NE(svg.find("#cfe3f3"), std::string::npos);      // quads
  EXPECT_NE(svg.find("#f4c28f"), std::string::npos);      // triangles
  EXPECT_NE(svg.find("#d62728"), std::string::npos);      // input loops
  EXPECT_EQ(std::count(svg.begin(), svg.end(), 'Z'), 3);  // 2 elements + 1 loop
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Writers, SvgWithoutInputAndOfRawSegments) {
  mixquad::write_svg(two_cells(), nullptr, path("bare.svg"));
  const std::string bare = slurp(path("bare.svg"));
  EXPECT_EQ(bare.rfind("<svg", 0), 0u);
  EXPECT_EQ(bare.find("#d62728"), std::string::npos);

  mixquad::InputPolylines raw;  // never assembled; one segment points nowhere
  raw.points = {{0.0, 0.0}, {1.0, 0.0}};
  raw.segments = {{0, 1, 0}, {1, 9, 0}};
  mixquad::write_svg(mixquad::Mesh(), &raw, path("raw.svg"));
  const std::string svg = slurp(path("raw.svg"));
  EXPECT_EQ(std::count(svg.begin(), svg.end(), 'M'), 1);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}
