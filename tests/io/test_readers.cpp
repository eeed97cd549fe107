// Readers and loop assembly: small inline files written to a temporary directory, then the
// shared corpus (valid inputs) and the shared bad/ folder (inputs that must be rejected).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "reader_fixture.hpp"
#include "mixquad/io.hpp"

namespace fs = std::filesystem;
using mixquad::InputError;
using mixquad::InputPolylines;
using mixquad::test::files_in;
using mixquad::test::Readers;

namespace {

// `sub` in $MIXQUAD_SHARED_DIR/data, else in ../shared/data beside the source tree
// (MIXQUAD_SOURCE_DIR); empty when there is no shared folder, and the tests are skipped.
fs::path shared_data(const char* sub) {
  const std::string shared = mixquad::test::shared_dir();
  return shared.empty() ? fs::path() : fs::path(shared) / "data" / sub;
}

const char* const kSquare =
    "4 2 0 0\n"
    "1 0 0\n"
    "2 10 0\n"
    "3 10 10\n"
    "4 0 10\n"
    "4 0\n"
    "1 1 2\n"
    "2 2 3\n"
    "3 3 4\n"
    "4 4 1\n"
    "0\n";

// A square (segments 1..4, lines 7..10) with a header and segments supplied by the test.
std::string square_with(const std::string& segments) {
  return "4 2 0 0\n1 0 0\n2 10 0\n3 10 10\n4 0 10\n" + segments;
}

std::vector<std::uint32_t> loop(std::initializer_list<std::uint32_t> v) { return v; }

}  // namespace

// ---------------------------------------------------------------- .poly, accepted

TEST_F(Readers, PolyOneBased) {
  const InputPolylines in = load("square.poly", kSquare);
  EXPECT_EQ(in.index_base, 1);
  ASSERT_EQ(in.points.size(), 4u);
  EXPECT_EQ(in.points[2].x, 10.0);
  EXPECT_EQ(in.points[2].y, 10.0);
  EXPECT_EQ(in.point_line[0], 2);
  ASSERT_EQ(in.segments.size(), 4u);
  EXPECT_EQ(in.segments[0].a, 0u);
  EXPECT_EQ(in.segments[0].b, 1u);
  EXPECT_EQ(in.segments[3].line, 10);
  EXPECT_TRUE(in.holes.empty());
  ASSERT_EQ(in.loops.size(), 1u);
  EXPECT_EQ(in.loops[0].vertices, loop({0, 1, 2, 3}));
  EXPECT_EQ(in.loops[0].line, 7);
  EXPECT_EQ(in.vertex_name(0), "vertex 1");
}

TEST_F(Readers, PolyZeroBasedWithHole) {
  const InputPolylines in = load("hole.poly",
                                 "8 2 0 0\n"
                                 "0 0 0\n1 4 0\n2 4 4\n3 0 4\n"
                                 "4 1 1\n5 1 3\n6 3 3\n7 3 1\n"
                                 "8 0\n"
                                 "0 0 1\n1 1 2\n2 2 3\n3 3 0\n"
                                 "4 4 5\n5 5 6\n6 6 7\n7 7 4\n"
                                 "1\n"
                                 "0 2 2\n");
  EXPECT_EQ(in.index_base, 0);
  EXPECT_EQ(in.vertex_name(0), "vertex 0");
  ASSERT_EQ(in.holes.size(), 1u);
  EXPECT_EQ(in.holes[0].x, 2.0);
  EXPECT_EQ(in.hole_line[0], 20);
  ASSERT_EQ(in.loops.size(), 2u);
  EXPECT_EQ(in.loops[0].vertices, loop({0, 1, 2, 3}));
  EXPECT_EQ(in.loops[1].vertices, loop({4, 5, 6, 7}));
  EXPECT_EQ(in.loops[1].line, 15);
}

TEST_F(Readers, PolyAttributesAndMarkers) {
  const InputPolylines in = load("attr.poly",
                                 "4 2 2 1\n"
                                 "1 0 0 0.5 -1e3 7\n"
                                 "2 1 0 0.5 2 7\n"
                                 "3 1 1 0.5 2 -3\n"
                                 "4 0 1 0.5 2 0\n"
                                 "4 1\n"
                                 "1 1 2 5\n2 2 3 5\n3 3 4 0\n4 4 1 9\n"
                                 "0\n");
  ASSERT_EQ(in.points.size(), 4u);
  EXPECT_EQ(in.points[1].x, 1.0);
  EXPECT_EQ(in.loops.size(), 1u);
}

TEST_F(Readers, PolyCrlfTabsCommentsAndBlankLines) {
  const InputPolylines in = load("crlf.poly",
                                 "# header comment\r\n"
                                 "\r\n"
                                 "  4\t2 0 0   # trailing comment\r\n"
                                 "1\t0\t0\r\n"
                                 "2 1 0\r\n"
                                 "   \t\r\n"
                                 "3 1 1\r\n"
                                 "4 0 1#glued comment\r\n"
                                 "4 0\r\n"
                                 "1 1 2\r\n2 2 3\r\n3 3 4\r\n4 4 1\r\n"
                                 "0\r\n");
  ASSERT_EQ(in.points.size(), 4u);
  EXPECT_EQ(in.point_line[3], 8);
  EXPECT_EQ(in.points[3].y, 1.0);
  EXPECT_EQ(in.segments[3].line, 13);
}

TEST_F(Readers, PolyOldMacLineEnds) {
  std::string cr = kSquare;
  for (char& c : cr) c = c == '\n' ? '\r' : c;
  const InputPolylines in = load("cr.poly", cr);
  EXPECT_EQ(in.segments[3].line, 10);
  EXPECT_EQ(in.loops.size(), 1u);
}

TEST_F(Readers, PolySegmentsOutOfOrderWalkFromLowestSegment) {
  // Segment 1 goes 3 -> 4, so the loop starts at vertex 3 and follows that direction.
  const InputPolylines in = load("order.poly", square_with("4 0\n1 3 4\n2 1 2\n3 4 1\n4 2 3\n"));
  ASSERT_EQ(in.loops.size(), 1u);
  EXPECT_EQ(in.loops[0].vertices, loop({2, 3, 0, 1}));
  EXPECT_EQ(in.loops[0].line, 7);
}

TEST_F(Readers, PolyReversedSegmentsAreWalkedConsistently) {
  // Segments given in either direction: the walk follows the loop, not the segment order.
  const InputPolylines in = load("dirs.poly", square_with("4 0\n1 2 1\n2 2 3\n3 4 3\n4 4 1\n"));
  ASSERT_EQ(in.loops.size(), 1u);
  EXPECT_EQ(in.loops[0].vertices, loop({1, 0, 3, 2}));
}

TEST_F(Readers, PolyRegionalSectionIsIgnored) {
  const InputPolylines in = load("regions.poly", square_with("4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n"
                                                             "1\n1 5 5\n"
                                                             "2\n1 1 1 3 0.5\n2 2 2 4\n"));
  EXPECT_EQ(in.holes.size(), 1u);
  EXPECT_EQ(in.loops.size(), 1u);
}

TEST_F(Readers, PolyMissingHoleSectionMeansNoHoles) {
  const InputPolylines in = load("noholes.poly", square_with("4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n"));
  EXPECT_TRUE(in.holes.empty());
}

TEST_F(Readers, PolyUnusedVerticesAreIgnored) {
  const InputPolylines in = load("unused.poly",
                                 "6 2 0 0\n1 0 0\n2 1 0\n3 0 0\n4 1 1\n5 0 1\n6 9 9\n"
                                 "4 0\n1 1 2\n2 2 4\n3 4 5\n4 5 1\n");
  // Vertex 3 duplicates vertex 1's coordinates but is not used: no error.
  ASSERT_EQ(in.loops.size(), 1u);
  EXPECT_EQ(in.loops[0].vertices, loop({0, 1, 3, 4}));
}

TEST_F(Readers, PolyLeadingPlusAndExponents) {
  const InputPolylines in = load("numbers.poly",
                                 "4 2 0 0\n1 0 0\n2 +1e1 0\n3 10 1.0E+1\n4 -0 10.\n"
                                 "4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n");
  EXPECT_EQ(in.points[1].x, 10.0);
  EXPECT_EQ(in.points[2].y, 10.0);
  EXPECT_EQ(in.points[3].y, 10.0);
}

TEST_F(Readers, PolyUnderflowReadsAsZero) {
  const InputPolylines in = mixquad::read_poly(
      write("tiny.poly", "3 2 0 0\n1 1e-400 0\n2 0.5e-330 1\n3 -1e-99999999999999999999 2\n0 0\n"));
  EXPECT_EQ(in.points[0].x, 0.0);
  EXPECT_EQ(in.points[1].x, 0.0);
  EXPECT_EQ(in.points[2].x, 0.0);
}

TEST_F(Readers, ExtensionIsCaseInsensitive) {
  const InputPolylines in = load("UPPER.POLY", kSquare);
  EXPECT_EQ(in.loops.size(), 1u);
}

// ---------------------------------------------------------------- .poly, rejected

TEST_F(Readers, FileLevelErrors) {
  expect_error("empty.poly", "", 0, "empty file");
  expect_error("comments.poly", "# nothing\n\n   # still nothing\n", 0, "no data (only comments)");
  expect_error("blank.poly", "  \n\t\n", 0, "no data");
  expect_error("nul.poly", std::string("4 2 0 0\n1 0\0 0\n", 15), 0,
               "binary data (NUL byte at offset 11)");
  expect_error("unknown.xyz", kSquare, 0,
               "unknown input format '.xyz' (expected .poly, .mdl, .off, .geojson, .json or .wkt)");
  expect_error("noext", kSquare, 0, "unknown input format");
}

TEST_F(Readers, MissingFile) {
  const std::string path = (dir_ / "missing.poly").string();
  try {
    mixquad::read_input(path);
    ADD_FAILURE() << "accepted a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot open file", 0), 0u) << e.what();
  }
}

TEST_F(Readers, DirectoryIsNotAFile) {
  fs::create_directories(dir_ / "folder.poly");
  try {
    mixquad::read_input((dir_ / "folder.poly").string());
    ADD_FAILURE() << "accepted a directory";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read file"), std::string::npos) << e.what();
  }
}

TEST_F(Readers, VertexHeaderErrors) {
  expect_error(
      "garbage.poly", "Lorem ipsum dolor sit amet, consectetur adipiscing elit.\n", 1,
      "vertex header has 8 fields, expected '<#vertices> <dim=2> <#attributes> <#markers>'");
  expect_error("short.poly", "\n4 2 0\n1 0 0\n", 2, "vertex header has 3 fields");
  expect_error("dim3.poly", "4 3 0 0\n1 0 0\n", 1, "dimension must be 2, got 3");
  expect_error("negative.poly", "# c\n-4 2 0 0\n1 0 0\n", 2, "negative number of vertices (-4)");
  expect_error("words.poly", "four 2 0 0\n", 1,
               "number of vertices: expected a non-negative integer, got 'four'");
  expect_error("fraction.poly", "4.0 2 0 0\n", 1, "expected a non-negative integer, got '4.0'");
  expect_error("toolarge.poly", "99999999999999999999999 2 0 0\n", 1, "is too large");
  expect_error("markers.poly", "4 2 0 2\n", 1, "number of vertex markers must be 0 or 1, got 2");
  expect_error("node.poly", "0 2 0 0\n0 0\n0\n", 1, "separate .node file");
}

TEST_F(Readers, TruncationIsReportedAtTheHeader) {
  expect_error("truncated.poly", "10 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0 2\n6 0 3\n7 -8.09", 1,
               "declares 10 vertices but only 7 data lines follow (truncated?)");
  expect_error("segments.poly", square_with("6 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n"), 6,
               "declares 6 segments but only 5 data lines follow (truncated?)");
  expect_error("holes.poly", square_with("4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n3\n1 5 5\n"), 11,
               "declares 3 holes but only 1 data lines follow");
  expect_error("regions.poly", square_with("4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n2\n1 5 5 1\n"), 12,
               "declares 2 regional attributes but only 1 data lines follow");
}

TEST_F(Readers, HugeDeclaredCountIsReportedNotAllocated) {
  expect_error("huge.poly",
               "10000000000000 2 0 0\n1 0 0\n2 10 0\n3 10 10\n4 0 10\n4 0\n1 1 2\n2 2 3\n3 3 "
               "4\n4 4 1\n0\n",
               1, "declares 10000000000000 vertices but only 10 data lines follow (truncated?)");
  expect_error("hugeattr.poly", "4 2 18446744073709551615 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n", 2,
               "vertex line has 3 fields");
}

TEST_F(Readers, NumberErrors) {
  // Each file declares exactly the vertices it lists, so that truncation is not reported first.
  expect_error("comma.poly", "2 2 0 0\n1 0 0\n2 10,5 0\n", 3, "x: expected a number, got '10,5'");
  expect_error("nan.poly", "3 2 0 0\n1 0 0\n2 10 0\n3 10 nan\n", 4,
               "y: non-finite coordinate 'nan'");
  expect_error("inf.poly", "2 2 0 0\n1 0 0\n2 inf 0\n", 3, "x: non-finite coordinate 'inf'");
  expect_error("minusinf.poly", "1 2 0 0\n1 -Infinity 0\n", 2, "x: non-finite coordinate");
  expect_error("overflow.poly", "2 2 0 0\n1 0 0\n2 1e400 0\n", 3,
               "x: coordinate '1e400' overflows a double");
  expect_error("digits.poly", "1 2 0 0\n1 1" + std::string(400, '0') + " 0\n", 2,
               "overflows a double");
  expect_error("fraction.poly", "1 2 0 0\n1 0 0." + std::string(400, '0') + "1e800\n", 2,
               "y: coordinate '0.");
  expect_error("exponent.poly", "1 2 0 0\n1 -1e99999999999999999999 0\n", 2,
               "x: coordinate '-1e99999999999999999999' overflows a double");
  expect_error("mantissa.poly", "1 2 0 0\n1 123.5e+308 0\n", 2, "overflows a double");
  expect_error("junk.poly", "1 2 0 0\n1 0 1.5x\n", 2, "y: expected a number, got '1.5x'");
  expect_error("hex.poly", "1 2 0 0\n1 0x10 0\n", 2, "x: expected a number, got '0x10'");
  expect_error("plusminus.poly", "1 2 0 0\n1 +-1 0\n", 2, "x: expected a number, got '+-1'");
  expect_error("attr.poly", "1 2 1 0\n1 0 0 abc\n", 2, "attribute: expected a number, got 'abc'");
  expect_error("marker.poly", "1 2 0 1\n1 0 0 1.5\n", 2,
               "boundary marker: expected an integer, got '1.5'");
  expect_error("negindex.poly", square_with("4 0\n1 -1 2\n2 2 3\n3 3 4\n4 4 1\n"), 7,
               "vertex index: expected a non-negative integer, got '-1'");
  expect_error("bigindex.poly", square_with("4 0\n1 99999999999 2\n2 2 3\n3 3 4\n4 4 1\n"), 7,
               "vertex index '99999999999' is too large");
}

TEST_F(Readers, FieldCountErrors) {
  expect_error("few.poly", "2 2 0 0\n1 0 0\n2 10\n", 3,
               "vertex line has 2 fields, expected '<index> <x> <y>'");
  expect_error("extra.poly", "1 2 0 0\n1 0 0 7\n", 2,
               "vertex line has 4 fields, expected '<index> <x> <y>'");
  expect_error("attrs.poly", "1 2 2 1\n1 0 0 1\n", 2,
               "expected '<index> <x> <y> <2 attributes> <marker>'");
  expect_error("segmarker.poly", square_with("4 0\n1 1 2\n2 2 3 9\n3 3 4\n4 4 1\n"), 8,
               "segment line has 4 fields, expected '<index> <a> <b>'");
  expect_error("segfew.poly", square_with("4 1\n1 1 2\n2 2 3 0\n3 3 4 0\n4 4 1 0\n"), 7,
               "segment line has 3 fields, expected '<index> <a> <b> <marker>'");
  expect_error("seghdr.poly", square_with("4\n1 1 2\n"), 6, "segment header has 1 fields");
  expect_error("hole.poly", square_with("4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n1\n1 5\n"), 12,
               "hole line has 2 fields, expected '<index> <x> <y>'");
  expect_error("holehdr.poly", square_with("4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n1 5 5\n"), 11,
               "hole header has 3 fields");
  expect_error("region.poly", square_with("4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n1\n1 5 5 1 2 3\n"),
               13, "regional attribute line has 6 fields");
}

TEST_F(Readers, NumberingErrors) {
  expect_error("first.poly", "1 2 0 0\n2 0 0\n", 2, "first vertex index must be 0 or 1, got 2");
  expect_error("gap.poly", "4 2 0 0\n1 0 0\n2 1 0\n4 1 1\n3 0 1\n", 4,
               "vertex index 4, expected 3: indices must be consecutive");
  expect_error("seggap.poly", square_with("4 0\n1 1 2\n3 2 3\n4 3 4\n5 4 1\n"), 8,
               "segment index 3, expected 2: indices must be consecutive");
}

TEST_F(Readers, SectionErrors) {
  expect_error("nosegments.poly", "4 2 0 0\n1 0 0\n2 10 0\n3 10 10\n4 0 10\n", 0,
               "no segment header");
  expect_error("trailing.poly",
               square_with("4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n0\nleftover data\n"), 13,
               "unexpected data after the last section: 'leftover data'");
  expect_error("zero.poly", square_with("0 0\n"), 0, "no segments: nothing to mesh");
}

// ---------------------------------------------------------------- topology (assemble_loops)

TEST_F(Readers, TopologyErrors) {
  expect_error("missing.poly", square_with("4 0\n1 1 2\n2 2 3\n3 3 7\n4 7 1\n"), 9,
               "segment 3 references vertex 7, which does not exist (vertices are 1..4)");
  expect_error("zeroref.poly", square_with("4 0\n1 1 2\n2 0 3\n3 3 4\n4 4 1\n"), 8,
               "segment 2 references vertex 0, which does not exist (vertices are 1..4)");
  expect_error("self.poly", square_with("5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 3 3\n"), 11,
               "segment 5 joins vertex 3 to itself (zero length)");
  expect_error("coincide.poly",
               "5 2 0 0\n1 0 0\n2 10 0\n3 10 0\n4 10 10\n5 0 10\n"
               "5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 5\n5 5 1\n",
               9, "segment 2 has zero length (vertices 2 and 3 coincide)");
  expect_error("duplicate.poly",
               "6 2 0 0\n1 0 0\n2 10 0\n3 10 10\n4 5 10\n5 5 15\n6 0 10\n"
               "7 0\n1 1 2\n2 2 3\n3 3 4\n4 4 5\n5 5 4\n6 4 6\n7 6 1\n",
               13, "duplicate segment 5-4");
  expect_error("touch.poly",
               "8 2 0 0\n1 0 0\n2 5 0\n3 5 5\n4 0 5\n5 5 5\n6 10 5\n7 10 10\n8 5 10\n"
               "8 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n",
               6,
               "vertices 3 and 5 have the same coordinates: loops touch or a loop touches itself");
  expect_error(
      "open.poly", "# open\n" + square_with("3 0\n1 1 2\n2 2 3\n3 3 4\n"), 3,
      "vertex 1 is an open polyline end: segments must form closed loops (2 such vertices)");
}

// Junctions (vertices of three or more segments) split the segments into chains; the geometry
// layer decides whether they separate regions.
TEST_F(Readers, JunctionsSplitTheSegmentsIntoChains) {
  // A square split by a line from vertex 2 to vertex 4, and a loop with no junction.
  const auto input = load("chains.poly",
                          "8 2 0 0\n1 0 0\n2 10 0\n3 10 10\n4 0 10\n5 20 0\n6 30 0\n7 30 10\n8 20 10\n"
                          "9 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 2 4\n6 5 6\n7 6 7\n8 7 8\n9 8 5\n");
  ASSERT_EQ(input.loops.size(), 4u);
  const std::vector<std::vector<std::uint32_t>> chains = {{1, 0, 3}, {1, 2, 3}, {1, 3}};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_FALSE(input.loops[k].closed) << k;
    EXPECT_EQ(input.loops[k].vertices, chains[k]) << k;
  }
  EXPECT_TRUE(input.loops[3].closed);
  EXPECT_EQ(input.loops[3].vertices, (std::vector<std::uint32_t>{4, 5, 6, 7}));
}

TEST_F(Readers, ZeroBasedMessagesUseTheFilesNumbering) {
  expect_error("zb.poly", "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 0\n0 0 1\n1 1 2\n2 2 5\n", 8,
               "segment 2 references vertex 5, which does not exist (vertices are 0..2)");
}

// ---------------------------------------------------------------- .mdl

TEST_F(Readers, MdlEdges) {
  const InputPolylines in =
      load("edges.mdl",
           "[Name, STRING]\nsquare\n\n"
           "[Normals, ARRAY1<VECTOR3D>]\n1\n1 0 0\n\n"
           "[Vertices, ARRAY1<POINT3D>]\n4\n\n"
           " -7.0 -7.0 0.5\n +7.0 -7.0 0.5\n +7.0 +7.0 0.5\n -7.0 +7.0 0.5\n\n"
           "[Edges, ARRAY1<STRING>]\n4\n\n"
           "0 1 -1\n1 2 -1\n2 3 -1\n3 0 -1\n");
  EXPECT_EQ(in.index_base, 0);
  ASSERT_EQ(in.points.size(), 4u);
  EXPECT_EQ(in.points[1].x, 7.0);
  EXPECT_EQ(in.point_line[0], 11);
  ASSERT_EQ(in.segments.size(), 4u);
  EXPECT_EQ(in.segments[3].line, 22);
  ASSERT_EQ(in.loops.size(), 1u);
  EXPECT_EQ(in.loops[0].vertices, loop({0, 1, 2, 3}));
}

TEST_F(Readers, MdlPolylines) {
  const std::string vertices =
      "[Vertices, ARRAY1<POINT3D>]\n8\n"
      "0 0 1\n4 0 1\n4 4 1\n0 4 1\n1 1 1\n1 3 1\n3 3 1\n3 1 1\n";
  // As in MixedQuadTree's data: no count line, one loop per line.
  InputPolylines in =
      load("poly.mdl", vertices + "[Polyline, ARRAY1<STRING>]\n4 0 1 2 3 -1\n4 7 6 5 4 -1\n");
  ASSERT_EQ(in.loops.size(), 2u);
  EXPECT_EQ(in.loops[0].vertices, loop({0, 1, 2, 3}));
  EXPECT_EQ(in.loops[1].vertices, loop({7, 6, 5, 4}));
  EXPECT_EQ(in.segments[3].a, 3u);
  EXPECT_EQ(in.segments[3].b, 0u);
  // With a count line, and without the trailing -1.
  in = load("counted.mdl", vertices + "[Polyline, ARRAY1<STRING>]\n2\n4 0 1 2 3\n4 7 6 5 4 -1\n");
  EXPECT_EQ(in.loops.size(), 2u);
}

TEST_F(Readers, MdlErrors) {
  expect_error("planar.mdl", "[Vertices, ARRAY1<POINT3D>]\n3\n0 0 1\n1 0 1\n0 1 1.5\n", 5,
               "vertex 2: z differs from the first vertex's z: the input must be planar");
  expect_error("novertices.mdl", "[Name, STRING]\nsquare\n", 0, "no [Vertices] section");
  expect_error("outside.mdl", "4\n[Vertices, ARRAY1<POINT3D>]\n", 1, "data outside a section");
  expect_error("short.mdl",
               "[Vertices, ARRAY1<POINT3D>]\n3\n0 0 0\n1 0 0\n[Edges, ARRAY1<STRING>]\n1\n0 1 -1\n",
               1, "declares 3 vertices but has only 2");
  expect_error("truncated.mdl", "[Vertices, ARRAY1<POINT3D>]\n5\n0 0 0\n1 0 0\n", 2,
               "declares 5 vertices but only 2 data lines follow (truncated?)");
  expect_error("nocount.mdl", "[Vertices, ARRAY1<POINT3D>]\n[Edges, ARRAY1<STRING>]\n", 1,
               "has no count line");
  expect_error("header.mdl", "[Vertices, ARRAY1<POINT3D>\n", 1, "malformed section header");
  expect_error("edge.mdl",
               "[Vertices, ARRAY1<POINT3D>]\n1\n0 0 0\n[Edges, ARRAY1<STRING>]\n1\n0 1 2 3\n", 6,
               "edge line has 4 fields");
  expect_error(
      "pl.mdl",
      "[Vertices, ARRAY1<POINT3D>]\n2\n0 0 0\n1 0 0\n[Polyline, ARRAY1<STRING>]\n2 0 1 -1\n", 6,
      "polyline has 2 vertices: a closed loop needs at least 3");
  expect_error("plfields.mdl",
               "[Vertices, ARRAY1<POINT3D>]\n1\n0 0 0\n[Polyline, ARRAY1<STRING>]\n5 0 1 -1\n", 5,
               "polyline line has 4 fields");
  expect_error("hostile.mdl",
               "[Vertices, ARRAY1<POINT3D>]\n1\n0 0 0\n[Polyline, ARRAY1<STRING>]\n3 0 1 "
               "2\n18446744073709551615\n",
               6, "polyline line has 1 fields");
  expect_error("twice.mdl", "[Vertices, ARRAY1<POINT3D>]\n0\n[Vertices, ARRAY1<POINT3D>]\n0\n", 3,
               "second [Vertices] section (the first is on line 1)");
  expect_error("range.mdl",
               "[Vertices, ARRAY1<POINT3D>]\n3\n0 0 0\n1 0 0\n0 1 0\n[Edges, ARRAY1<STRING>]\n3\n0 "
               "1 -1\n1 3 -1\n2 0 -1\n",
               9, "segment 1 references vertex 3, which does not exist (vertices are 0..2)");
}

// ---------------------------------------------------------------- .off

TEST_F(Readers, Off) {
  const InputPolylines in = load("hole.off",
                                 "OFF\n# comment\n8 2 0\n"
                                 "0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                                 "0.4 0.3 0\n0.6 0.1 0\n0.7 0.7 0\n0.3 0.6 0\n"
                                 "4  0 1 2 3\n4  7 6 5 4 255 0 0\n");
  EXPECT_EQ(in.index_base, 0);
  ASSERT_EQ(in.points.size(), 8u);
  EXPECT_EQ(in.point_line[0], 4);
  ASSERT_EQ(in.loops.size(), 2u);
  EXPECT_EQ(in.loops[1].vertices, loop({7, 6, 5, 4}));
  EXPECT_EQ(in.loops[1].line, 13);
}

TEST_F(Readers, OffCountsOnTheHeaderLine) {
  const InputPolylines in = load("same.off", "OFF 3 1 0\n0 0 2\n1 0 2\n0 1 2\n3 0 1 2\n");
  ASSERT_EQ(in.loops.size(), 1u);
  EXPECT_EQ(in.loops[0].vertices, loop({0, 1, 2}));
}

TEST_F(Readers, OffErrors) {
  expect_error("header.off", "COFF\n3 1 0\n", 1, "expected the 'OFF' header, got 'COFF'");
  expect_error("counts.off", "OFF\n3 1\n", 2,
               "counts line has 2 fields, expected '<#vertices> <#faces> <#edges>'");
  expect_error("nocounts.off", "OFF\n", 1, "no counts line");
  expect_error("planar.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 1e-9\n3 0 1 2\n", 5,
               "vertex 2: z differs from the first vertex's z: the input must be planar");
  expect_error("faces.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", 2,
               "declares 2 faces but only 1 data lines follow (truncated?)");
  expect_error("vertices.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n", 2,
               "declares 4 vertices but only 2 data lines follow (truncated?)");
  expect_error("face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", 6,
               "face has 2 vertices: a closed loop needs at least 3");
  expect_error("facefields.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", 6,
               "face line has 4 fields");
  expect_error("trailing.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\nmore\n", 7,
               "unexpected data after the faces");
  expect_error("vertex.off", "OFF\n3 1 0\n0 0\n1 0 0\n0 1 0\n3 0 1 2\n", 3,
               "vertex line has 2 fields, expected '<x> <y> <z>'");
}

// ---------------------------------------------------------------- shared data

TEST(SharedData, BadInputs) {
  const fs::path bad = shared_data("bad");
  if (bad.empty() || !fs::is_directory(bad)) GTEST_SKIP() << "no shared data at " << bad;
  // Geometric problems (crossings, touching loops, orientation, empty domain) are left to the
  // geometry layer: loop assembly must accept these.
  const std::set<std::string> geometric = {"bad_bowtie.poly",
                                           "bad_self_intersecting_loop.poly",
                                           "bad_overlapping_holes.poly",
                                           "bad_hole_touching_outer.poly",
                                           "bad_hole_crossing_outer.poly",
                                           "bad_empty_domain.poly",
                                           "bad_clockwise_outer.poly",
                                           "bad_hole_sharing_outer_vertex.poly"};
  // The key phrase of each rejection, after the shared README's table.
  const std::map<std::string, std::string> phrase = {
      {"bad_open_polyline.poly", "vertex 1 is an open polyline end"},
      {"bad_open_polyline_mixedquadtree_drawing.poly", "(4 such vertices)"},
      {"bad_duplicate_consecutive_vertices.poly",
       "segment 2 has zero length (vertices 2 and 3 coincide)"},
      {"bad_zero_length_segment.poly", "segment 5 joins vertex 3 to itself (zero length)"},
      {"bad_missing_vertex_reference.poly",
       "segment 3 references vertex 7, which does not exist (vertices are 1..4)"},
      {"bad_nan_coordinate.poly", "y: non-finite coordinate 'nan'"},
      {"bad_inf_coordinate.poly", "x: non-finite coordinate 'inf'"},
      {"bad_overflow_coordinate.poly", "x: coordinate '1e400' overflows a double"},
      {"bad_empty.poly", "empty file"},
      {"bad_only_comments.poly", "no data (only comments)"},
      {"bad_truncated.poly", "declares 10 vertices but only 7 data lines follow (truncated?)"},
      {"bad_negative_counts.poly", "negative number of vertices (-4)"},
      {"bad_negative_segment_count.poly", "negative number of segments (-4)"},
      {"bad_huge_count.poly", "declares 10000000000000 vertices but only 10 data lines follow"},
      {"bad_garbage_text.poly", "vertex header has 8 fields"},
      {"bad_binary_garbage.poly", "binary data (NUL byte at offset 125)"},
      {"bad_decimal_comma.poly", "x: expected a number, got '10,5'"},
      {"bad_dimension_3.poly", "dimension must be 2, got 3"},
      {"bad_islands_touching.poly", "vertices 3 and 5 have the same coordinates"},
      {"bad_zero_width_spike.poly", "duplicate segment 5-4"},
      {"bad_segment_count_too_large.poly", "declares 6 segments but only 5 data lines follow"},
  };
  std::size_t rejected = 0;
  for (const std::string& file : files_in(bad.string(), ".poly")) {
    const std::string name = fs::path(file).filename().string();
    std::string outcome = "accepted";
    try {
      InputPolylines input = mixquad::read_input(file);
      mixquad::assemble_loops(input);
    } catch (const InputError& e) {
      outcome = e.what();
      EXPECT_EQ(outcome.rfind(file + ":", 0), 0u) << outcome;
      EXPECT_EQ(outcome.find('\n'), std::string::npos) << outcome;
      ++rejected;
    }
    if (geometric.count(name)) {
      EXPECT_EQ(outcome, "accepted") << name << " is left to the geometry layer";
    } else {
      EXPECT_NE(outcome, "accepted") << name;
      const auto it = phrase.find(name);
      if (it != phrase.end()) {
        EXPECT_NE(outcome.find(it->second), std::string::npos) << outcome;
      }
    }
    ::testing::Test::RecordProperty(name, outcome);
  }
  EXPECT_EQ(rejected, phrase.size());
}

TEST(SharedData, CorpusReadsWithTheDocumentedLoopCounts) {
  const fs::path corpus = shared_data("corpus");
  if (corpus.empty() || !fs::is_directory(corpus)) GTEST_SKIP() << "no shared data at " << corpus;
  const std::map<std::string, std::size_t> loops = {
      {"classic_A_mixedquadtree.poly", 2}, {"classic_box_mixedquadtree.poly", 2},
      {"geo_greece_50m.poly", 40},         {"syn_grid_holes_30x30.poly", 901},
      {"syn_many_islands_400.poly", 400},  {"glyph_cjk_guo_wqymicrohei.poly", 7},
      {"syn_noisy_circle_100k.poly", 1},   {"syn_nested_islands.poly", 5},
  };
  std::size_t checked = 0;
  const std::vector<std::string> files = files_in(corpus.string(), ".poly");
  EXPECT_EQ(files.size(), 40u);
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    InputPolylines input = mixquad::read_input(file);
    ASSERT_NO_THROW(mixquad::assemble_loops(input));
    const auto it = loops.find(fs::path(file).filename().string());
    if (it == loops.end()) continue;
    EXPECT_EQ(input.loops.size(), it->second);
    ++checked;
  }
  EXPECT_EQ(checked, loops.size());
}

TEST(SharedData, FormatVariety) {
  const fs::path corpus = shared_data("corpus");
  if (corpus.empty() || !fs::is_directory(corpus)) GTEST_SKIP() << "no shared data at " << corpus;
  const InputPolylines greece = mixquad::read_input((corpus / "geo_greece_50m.poly").string());
  EXPECT_EQ(greece.index_base, 0);  // 0-based, CRLF, markers
  EXPECT_EQ(greece.points.size(), 883u);
  const InputPolylines a = mixquad::read_input((corpus / "classic_A_mixedquadtree.poly").string());
  EXPECT_EQ(a.points.size(), 29u);  // one attribute column
  EXPECT_EQ(a.holes.size(), 1u);
}

TEST(SharedData, MixedQuadTreeMdlAndOff) {
  const fs::path sources = shared_data("sources/mixedquadtree");
  if (sources.empty() || !fs::is_directory(sources))
    GTEST_SKIP() << "no shared data at " << sources;
  std::vector<std::string> files = files_in(sources.string(), ".mdl");
  for (const std::string& off : files_in(sources.string(), ".off")) files.push_back(off);
  EXPECT_EQ(files.size(), 6u);
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    InputPolylines input = mixquad::read_input(file);
    ASSERT_NO_THROW(mixquad::assemble_loops(input));
    EXPECT_GE(input.loops.size(), 1u);
  }
}

TEST(SharedData, LargestInputReadsCompletely) {
  const fs::path file = shared_data("corpus/syn_noisy_circle_100k.poly");
  if (file.empty() || !fs::exists(file)) GTEST_SKIP() << "no shared data at " << file;
  InputPolylines input = mixquad::read_input(file.string());
  mixquad::assemble_loops(input);
  EXPECT_EQ(input.loops.at(0).vertices.size(), 100000u);
}
