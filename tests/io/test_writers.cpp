// Every mesh writer (read back with a few lines of parsing each), the format table, and the
// temporary-then-rename file they write through.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "../test_support.hpp"
#include "io/atomic_file.hpp"
#include "mixquad/mesh.hpp"
#include "mixquad/quality.hpp"
#include "mixquad/writers.hpp"

namespace fs = std::filesystem;
using mixquad::MeshFormat;
using Words = std::vector<std::string>;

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

// A quad and a right triangle sharing the edge 1-2. Nodes 1, 2 and 4 sit at x = 0.1 and
// x = 1.1, which have no short exact decimal form.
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

// A convex pentagon and a triangle sharing its edge 1-2.
mixquad::Mesh with_polygon() {
  mixquad::Mesh mesh;
  for (const auto& [x, y] :
       {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.5, 0.5}, {1.0, 1.0}, {0.0, 1.0}, {2.0, 0.0}})
    mesh.add_node(x, y);
  const std::uint32_t pentagon[] = {0, 1, 2, 3, 4};
  const std::uint32_t tri[] = {1, 5, 2};
  mesh.add_cell(std::begin(pentagon), std::end(pentagon), 1, 0);
  mesh.add_cell(std::begin(tri), std::end(tri), 1, 1);
  return mesh;
}

// One line per node of two_cells(), as the writers print it (17 significant digits):
// `lead`, the node tag (index + `base`) unless `base` < 0, x, y, then `tail`.
std::string node_lines(const std::string& lead, int base, const std::string& tail) {
  const char* const x[] = {"0", "0.10000000000000001", "0.10000000000000001", "0",
                           "1.1000000000000001"};
  const char* const y[] = {"0", "0", "1", "1", "0"};
  std::string lines;
  for (int i = 0; i < 5; ++i) {
    lines += lead + (base >= 0 ? std::to_string(i + base) + " " : "") + x[i] + " " + y[i] + tail;
    lines += '\n';
  }
  return lines;
}

Words words(const std::string& text) {
  std::istringstream in(text);
  return {std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
}

// The words of `text` between the first `from` and the next `to`.
Words between(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t a = text.find(from);
  const std::size_t b = a == std::string::npos ? a : text.find(to, a + from.size());
  if (b == std::string::npos) {
    ADD_FAILURE() << "no '" << from << "' ... '" << to << "' in:\n" << text;
    return {};
  }
  return words(text.substr(a + from.size(), b - a - from.size()));
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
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

TEST_F(Writers, CellQualityIsComputedPerCell) {
  const mixquad::Mesh mesh = two_cells();
  const mixquad::CellQualityData q = mixquad::compute_cell_quality(mesh);
  EXPECT_EQ(q.level, (std::vector<int>{3, 2}));
  EXPECT_EQ(q.type, (std::vector<int>{4, 3}));
  ASSERT_EQ(q.min_angle.size(), 2u);
  EXPECT_NEAR(q.min_angle[0], 90.0, 1e-12);
  EXPECT_NEAR(q.min_angle[1], 45.0, 1e-12);
  EXPECT_EQ(q.scaled_jacobian, (std::vector<double>{mixquad::cell_scaled_jacobian(mesh, 0),
                                                    mixquad::cell_scaled_jacobian(mesh, 1)}));
}

TEST_F(Writers, VtkHoldsAPolygon) {
  mixquad::write_vtk(with_polygon(), path("poly.vtk"), false);
  const std::string text = slurp(path("poly.vtk"));
  EXPECT_NE(text.find("\nCELLS 2 10\n5 0 1 2 3 4\n3 1 5 2\nCELL_TYPES 2\n7\n5\n"),
            std::string::npos)
      << text;
}

TEST_F(Writers, Vtu) {
  const mixquad::Mesh mesh = two_cells();
  mixquad::write_vtu(mesh, path("plain.vtu"), nullptr);
  EXPECT_EQ(slurp(path("plain.vtu")),
            "<?xml version=\"1.0\"?>\n"
            "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
            "  <UnstructuredGrid>\n"
            "    <Piece NumberOfPoints=\"5\" NumberOfCells=\"2\">\n"
            "      <Points>\n"
            "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n" +
                node_lines("", -1, " 0") +
                "        </DataArray>\n"
                "      </Points>\n"
                "      <Cells>\n"
                "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n"
                "0 1 2 3\n1 4 2\n"
                "        </DataArray>\n"
                "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n"
                "4\n7\n"
                "        </DataArray>\n"
                "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n"
                "9\n5\n"
                "        </DataArray>\n"
                "      </Cells>\n"
                "    </Piece>\n"
                "  </UnstructuredGrid>\n"
                "</VTKFile>\n");

  const mixquad::CellQualityData q = mixquad::compute_cell_quality(mesh);
  mixquad::write_vtu(mesh, path("mesh.vtu"), &q);
  const std::string text = slurp(path("mesh.vtu"));
  EXPECT_EQ(between(text, "type=\"Int32\" Name=\"level\" format=\"ascii\">", "</DataArray>"),
            words("3 2"));
  EXPECT_EQ(between(text, "type=\"Int32\" Name=\"type\" format=\"ascii\">", "</DataArray>"),
            words("4 3"));
  const Words angles = between(text, "Name=\"min_angle\" format=\"ascii\">", "</DataArray>");
  ASSERT_EQ(angles.size(), 2u);
  EXPECT_NEAR(std::stod(angles[0]), 90.0, 1e-12);
  EXPECT_NEAR(std::stod(angles[1]), 45.0, 1e-12);
  EXPECT_EQ(between(text, "Name=\"scaled_jacobian\" format=\"ascii\">", "</DataArray>").size(), 2u);
  EXPECT_EQ(count(text, "<CellData>"), 1u);

  mixquad::write_vtu(with_polygon(), path("poly.vtu"), nullptr);
  EXPECT_EQ(between(slurp(path("poly.vtu")), "Name=\"types\" format=\"ascii\">", "</DataArray>"),
            words("7 5"));
}

TEST_F(Writers, Gmsh22) {
  const mixquad::Mesh mesh = two_cells();
  mixquad::write_gmsh22(mesh, path("plain.msh"), nullptr);
  // Element lines: tag, type (3 quad, 2 triangle), 2 tags (physical 1, elementary 1), nodes.
  EXPECT_EQ(slurp(path("plain.msh")), "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n" +
                                          node_lines("", 1, " 0") +
                                          "$EndNodes\n$Elements\n2\n"
                                          "1 3 2 1 1 1 2 3 4\n"
                                          "2 2 2 1 1 2 5 3\n"
                                          "$EndElements\n");

  const mixquad::CellQualityData q = mixquad::compute_cell_quality(mesh);
  mixquad::write_gmsh22(mesh, path("mesh.msh"), &q);
  const std::string text = slurp(path("mesh.msh"));
  EXPECT_EQ(count(text, "$ElementData\n"), 4u);
  // 1 string tag (the name), 1 real tag (time 0), 3 integer tags (step 0, 1 component, 2 rows),
  // then element tag and value.
  EXPECT_NE(text.find("$EndElements\n$ElementData\n1\n\"level\"\n1\n0\n3\n0\n1\n2\n1 3\n2 2\n"
                      "$EndElementData\n$ElementData\n1\n\"type\"\n1\n0\n3\n0\n1\n2\n1 4\n2 3\n"
                      "$EndElementData\n$ElementData\n1\n\"min_angle\"\n"),
            std::string::npos)
      << text;
  const Words angles = between(text, "\"min_angle\"", "$EndElementData");
  ASSERT_EQ(angles.size(), 10u);  // 6 header numbers, then "1 90" and "2 45"
  EXPECT_NEAR(std::stod(angles[7]), 90.0, 1e-12);
  EXPECT_NEAR(std::stod(angles[9]), 45.0, 1e-12);
  EXPECT_NE(text.find("\"scaled_jacobian\""), std::string::npos);
}

TEST_F(Writers, Gmsh41) {
  const mixquad::Mesh mesh = two_cells();
  mixquad::write_gmsh41(mesh, path("plain.msh"), nullptr);
  // $Entities: 0 points, 0 curves, 1 surface, 0 volumes; surface 1, its bounding box, 1
  // physical tag (1), 0 bounding curves. $Nodes: 1 block, 5 nodes, tags 1..5; the block on
  // entity (dim 2, tag 1), not parametric, 5 nodes: the tags, then the coordinates.
  // $Elements: 2 blocks, 2 elements, tags 1..2; the triangle block (type 2) first, its element
  // keeping tag 2 (cell 1), then the quad block (type 3).
  EXPECT_EQ(slurp(path("plain.msh")),
            "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
            "$Entities\n0 0 1 0\n1 0 0 0 1.1000000000000001 1 0 1 1 0\n"
            "$EndEntities\n"
            "$Nodes\n1 5 1 5\n2 1 0 5\n1\n2\n3\n4\n5\n" +
                node_lines("", -1, " 0") +
                "$EndNodes\n"
                "$Elements\n2 2 1 2\n"
                "2 1 2 1\n2 2 5 3\n"
                "2 1 3 1\n1 1 2 3 4\n"
                "$EndElements\n");

  const mixquad::CellQualityData q = mixquad::compute_cell_quality(mesh);
  mixquad::write_gmsh41(mesh, path("mesh.msh"), &q);
  const std::string text = slurp(path("mesh.msh"));
  EXPECT_EQ(count(text, "$ElementData\n"), 4u);
  // Rows in the order of $Elements: the triangle (tag 2, level 2) first.
  EXPECT_NE(text.find("$EndElements\n$ElementData\n1\n\"level\"\n1\n0\n3\n0\n1\n2\n2 2\n1 3\n"
                      "$EndElementData\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"type\"\n1\n0\n3\n0\n1\n2\n2 3\n1 4\n"), std::string::npos);
  EXPECT_NE(text.find("\"min_angle\""), std::string::npos);
  EXPECT_NE(text.find("\"scaled_jacobian\""), std::string::npos);
}

TEST_F(Writers, Gmsh41OfAnEmptyMesh) {
  mixquad::write_gmsh41(mixquad::Mesh(), path("empty.msh"), nullptr);
  const std::string text = slurp(path("empty.msh"));
  EXPECT_NE(text.find("$Nodes\n0 0 0 0\n$EndNodes\n$Elements\n0 0 0 0\n$EndElements\n"),
            std::string::npos)
      << text;
}

TEST_F(Writers, Off) {
  mixquad::write_off(two_cells(), path("mesh.off"));
  // 0-based faces; the triangle carries the colour 0 1 0.
  EXPECT_EQ(slurp(path("mesh.off")),
            "OFF 5 2 0\n\n" + node_lines("", -1, " 0") + "\n4 0 1 2 3\n3 1 4 2 0 1 0\n");

  mixquad::write_off(with_polygon(), path("poly.off"));
  EXPECT_NE(slurp(path("poly.off")).find("\n\n5 0 1 2 3 4\n3 1 5 2 0 1 0\n"), std::string::npos);
}

TEST_F(Writers, M3d) {
  mixquad::write_m3d(two_cells(), path("mesh.m3d"));
  // 0-based; the three material constants the reference writes on every element.
  EXPECT_EQ(slurp(path("mesh.m3d")), "[Nodes, ARRAY1<STRING>]\n5\n\n" + node_lines("1 ", -1, " 0") +
                                         "\n[Elements, ARRAY1<STRING>]\n2\n\n"
                                         "q 0 1 2 3 1000.0 0.45 1.0\n"
                                         "t 1 4 2 1000.0 0.45 1.0\n");
}

TEST_F(Writers, Mvm) {
  mixquad::write_mvm(two_cells(), path("mesh.mvm"));
  EXPECT_EQ(slurp(path("mesh.mvm")),
            "MIXED\n5 2\n\n" + node_lines("", -1, " 0") + "Q 0 1 2 3\nT 1 4 2\n");
}

TEST_F(Writers, GetFem) {
  mixquad::write_getfem(two_cells(), path("mesh.gmf"));
  // The quad in GetFEM's tensor-product order: its last two nodes swapped.
  EXPECT_EQ(slurp(path("mesh.gmf")),
            "% GETFEM MESH FILE\n% GETFEM VERSION 5.1\n\n\n\n"
            "BEGIN POINTS LIST\n\nPOINT COUNT 5\n\n" +
                node_lines("  POINT  ", 0, "") +
                "\nEND POINTS LIST\n\n\n\n"
                "BEGIN MESH STRUCTURE DESCRIPTION\n\n"
                "CONVEX 0    'GT_QK(2,1)'       0 1 3 2\n"
                "CONVEX 1    'GT_PK(2,1)'       1 4 2\n"
                "\nEND MESH STRUCTURE DESCRIPTION\n");
}

TEST_F(Writers, Medit) {
  mixquad::write_medit(two_cells(), path("mesh.mesh"));
  // Triangles before quads, 1-based, the level as each element's reference.
  EXPECT_EQ(slurp(path("mesh.mesh")), "MeshVersionFormatted 2\nDimension\n2\nVertices\n5\n" +
                                          node_lines("", -1, " 0") +
                                          "Triangles\n1\n2 5 3 2\n"
                                          "Quadrilaterals\n1\n1 2 3 4 3\n"
                                          "End\n");

  mixquad::Mesh tris;  // no quads: no empty Quadrilaterals section
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}}) tris.add_node(x, y);
  const std::uint32_t tri[] = {0, 1, 2};
  tris.add_cell(std::begin(tri), std::end(tri), 4, 0);
  mixquad::write_medit(tris, path("tris.mesh"));
  EXPECT_EQ(slurp(path("tris.mesh")),
            "MeshVersionFormatted 2\nDimension\n2\nVertices\n3\n0 0 0\n1 0 0\n0 1 0\n"
            "Triangles\n1\n1 2 3 4\nEnd\n");
}

TEST_F(Writers, FormatTable) {
  const Words extensions = words(".vtk .vtu .msh .msh .off .m3d .mvm .gmf .mesh");
  Words found;
  for (MeshFormat f : mixquad::kMeshFormats) found.push_back(mixquad::format_extension(f));
  EXPECT_EQ(found, extensions);
  EXPECT_EQ(mixquad::format_name(MeshFormat::Gmsh41), "Gmsh MSH 4.1");
  EXPECT_TRUE(mixquad::format_supports_quality(MeshFormat::Gmsh22));
  EXPECT_FALSE(mixquad::format_supports_quality(MeshFormat::Medit));
  EXPECT_TRUE(mixquad::format_supports_polygons(MeshFormat::Off));
  EXPECT_FALSE(mixquad::format_supports_polygons(MeshFormat::GetFem));
}

// write_mesh reaches every writer; the quality arrays land exactly where they are supported.
TEST_F(Writers, WriteMeshDispatchesEveryFormat) {
  const mixquad::Mesh mesh = two_cells();
  const mixquad::CellQualityData q = mixquad::compute_cell_quality(mesh);
  for (MeshFormat f : mixquad::kMeshFormats) {
    const std::string target =
        path("mesh_" + std::to_string(static_cast<int>(f)) + mixquad::format_extension(f));
    mixquad::write_mesh(mesh, f, target, &q);
    const std::string text = slurp(target);
    EXPECT_FALSE(text.empty()) << target;
    EXPECT_EQ(text.find("scaled_jacobian") != std::string::npos,
              mixquad::format_supports_quality(f))
        << target;
  }
  EXPECT_TRUE(temporaries().empty());
}

// A format that cannot hold a polygon refuses the mesh before touching the target.
TEST_F(Writers, PolygonRefusedWhereUnsupported) {
  const mixquad::Mesh mesh = with_polygon();
  for (MeshFormat f : mixquad::kMeshFormats) {
    const std::string target =
        path("poly_" + std::to_string(static_cast<int>(f)) + mixquad::format_extension(f));
    if (mixquad::format_supports_polygons(f)) {
      EXPECT_NO_THROW(mixquad::write_mesh(mesh, f, target)) << target;
      continue;
    }
    std::ofstream(target) << "old\n";
    try {
      mixquad::write_mesh(mesh, f, target);
      ADD_FAILURE() << target << ": wrote a polygon";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("cannot write " + target + ": the " + mixquad::format_name(f), 0), 0u)
          << what;
      EXPECT_NE(what.find("cell 0 has 5 nodes"), std::string::npos) << what;
    }
    EXPECT_EQ(slurp(target), "old\n") << target;
  }
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Writers, UnwritablePathThrowsAndLeavesNoFile) {
  const mixquad::Mesh mesh = two_cells();
  for (MeshFormat f : mixquad::kMeshFormats) {
    const std::string target = path("no/such/dir/mesh" + mixquad::format_extension(f));
    try {
      mixquad::write_mesh(mesh, f, target);
      ADD_FAILURE() << target << ": wrote into a missing directory";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("cannot write " + target + ": ", 0), 0u) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(dir_ / "no"));
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Writers, MismatchedQualityIsRefused) {
  mixquad::CellQualityData q = mixquad::compute_cell_quality(two_cells());
  q.min_angle.pop_back();
  for (MeshFormat f : {MeshFormat::Vtk, MeshFormat::Vtu, MeshFormat::Gmsh22, MeshFormat::Gmsh41}) {
    EXPECT_THROW(mixquad::write_mesh(two_cells(), f, path("bad.out"), &q), std::invalid_argument);
  }
  EXPECT_FALSE(fs::exists(path("bad.out")));
}

// meshio (the independent checker's reader) reads back every format it knows, with the -q
// arrays where the format carries them. Skipped without /usr/bin/python3 and meshio.
TEST_F(Writers, MeshioReadsTheFiles) {
  if (std::system("/usr/bin/python3 -c 'import meshio' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "no /usr/bin/python3 with meshio";
  const mixquad::Mesh mesh = two_cells();
  const mixquad::CellQualityData q = mixquad::compute_cell_quality(mesh);
  mixquad::write_vtk(mesh, path("mesh.vtk"), &q);
  mixquad::write_vtu(mesh, path("mesh.vtu"), &q);
  mixquad::write_gmsh41(mesh, path("mesh41.msh"), &q);
  // meshio cannot read $ElementData of a 2.2 file holding two element types (its issue #1257),
  // so the 2.2 file goes without.
  mixquad::write_gmsh22(mesh, path("mesh22.msh"), nullptr);
  mixquad::write_medit(mesh, path("mesh.mesh"));
  const std::string script = mixquad::test::source_dir() + "/tests/io/meshio_roundtrip.py";
  const std::string run = "/usr/bin/python3 " + script + " --nodes 5 ";
  EXPECT_EQ(std::system((run + "--cells 2 --cell-data level,type,min_angle,scaled_jacobian " +
                         path("mesh.vtk") + " " + path("mesh.vtu") + " " + path("mesh41.msh"))
                            .c_str()),
            0);
  EXPECT_EQ(std::system((run + "--cells 2 " + path("mesh22.msh")).c_str()), 0);
  EXPECT_EQ(std::system((run + "--cells 2 --cell-data medit:ref " + path("mesh.mesh")).c_str()), 0);
  // and the script does fail on a wrong count
  EXPECT_NE(std::system((run + "--cells 3 " + path("mesh.mesh") + " 2>/dev/null").c_str()), 0);
}

namespace {

// The value whose big-endian bytes start `bytes` (legacy VTK's binary order).
template <class T>
T big_endian_at(const std::string& bytes, std::size_t at) {
  unsigned char reversed[sizeof(T)];
  for (std::size_t k = 0; k < sizeof(T); ++k) reversed[k] = static_cast<unsigned char>(bytes.at(at + sizeof(T) - 1 - k));
  T value;
  std::memcpy(&value, reversed, sizeof(T));
  return value;
}

TEST_F(Writers, BinaryLegacyVtkIsBigEndianWithTheAsciiLayout) {
  const mixquad::Mesh mesh = two_cells();
  const mixquad::CellQualityData q = mixquad::compute_cell_quality(mesh);
  mixquad::write_mesh(mesh, mixquad::MeshFormat::Vtk, path("b.vtk"), &q, mixquad::Encoding::Binary);
  const std::string text = slurp(path("b.vtk"));
  const std::string head = "# vtk DataFile Version 3.0\nmixquad mesh\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 5 double\n";
  ASSERT_EQ(text.rfind(head, 0), 0u);
  for (std::size_t i = 0; i < mesh.num_nodes(); ++i) {
    EXPECT_EQ(big_endian_at<double>(text, head.size() + 24 * i), mesh.xy[2 * i]);
    EXPECT_EQ(big_endian_at<double>(text, head.size() + 24 * i + 8), mesh.xy[2 * i + 1]);
    EXPECT_EQ(big_endian_at<double>(text, head.size() + 24 * i + 16), 0.0);
  }
  const std::string cells = "\nCELLS 2 9\n";
  const std::size_t at = head.size() + 5 * 24;
  ASSERT_EQ(text.substr(at, cells.size()), cells);
  const std::int32_t expected[] = {4, 0, 1, 2, 3, 3, 1, 4, 2};
  for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(big_endian_at<std::int32_t>(text, at + cells.size() + 4 * k), expected[k]);
  const std::size_t types = text.find("CELL_TYPES 2\n");
  ASSERT_NE(types, std::string::npos);
  EXPECT_EQ(big_endian_at<std::int32_t>(text, types + 13), 9);
  EXPECT_EQ(big_endian_at<std::int32_t>(text, types + 17), 5);
  const std::size_t angle = text.find("SCALARS min_angle double 1\nLOOKUP_TABLE default\n");
  ASSERT_NE(angle, std::string::npos);
  EXPECT_EQ(big_endian_at<double>(text, angle + 48), q.min_angle[0]);
  EXPECT_EQ(big_endian_at<double>(text, angle + 56), q.min_angle[1]);
}

TEST_F(Writers, BinaryVtuDeclaresEveryAppendedBlockAtItsOffset) {
  const mixquad::Mesh mesh = two_cells();
  mixquad::write_mesh(mesh, mixquad::MeshFormat::Vtu, path("b.vtu"), nullptr, mixquad::Encoding::Binary);
  const std::string text = slurp(path("b.vtu"));
  const std::size_t data = text.find("<AppendedData encoding=\"raw\">\n   _");
  ASSERT_NE(data, std::string::npos);
  const std::size_t base = data + std::string("<AppendedData encoding=\"raw\">\n   _").size();
  // Walk the blocks: each declared offset is where a UInt64 size and that many bytes begin.
  std::size_t next = 0;
  const std::pair<const char*, std::uint64_t> blocks[] = {
      {"NumberOfComponents=\"3\" format=\"appended\" offset=\"", 5 * 3 * 8},
      {"Name=\"connectivity\" format=\"appended\" offset=\"", 7 * 8},
      {"Name=\"offsets\" format=\"appended\" offset=\"", 2 * 8},
      {"Name=\"types\" format=\"appended\" offset=\"", 2}};
  for (const auto& [declaration, size] : blocks) {
    const std::size_t at = text.find(declaration);
    ASSERT_NE(at, std::string::npos) << declaration;
    EXPECT_EQ(std::stoull(text.substr(at + std::strlen(declaration))), next);
    std::uint64_t stored = 0;
    std::memcpy(&stored, text.data() + base + next, sizeof stored);
    EXPECT_EQ(stored, size);
    next += sizeof stored + size;
  }
  EXPECT_EQ(text.substr(base + next), "\n  </AppendedData>\n</VTKFile>\n");
  EXPECT_EQ(static_cast<unsigned char>(text[base + next - 2]), 9u);  // the quad's VTK type
  EXPECT_EQ(static_cast<unsigned char>(text[base + next - 1]), 5u);  // the triangle's
  EXPECT_THROW(mixquad::write_mesh(mesh, mixquad::MeshFormat::Off, path("b.off"), nullptr, mixquad::Encoding::Binary),
               std::invalid_argument);
}

}  // namespace
