// The GeoJSON and WKT readers: every wrapping of a polygon, ring naming, the errors with their
// places, the bundled bad inputs, and the same domain meshed alike from .poly, GeoJSON and WKT.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "mixquad/mixquad.hpp"
#include "reader_fixture.hpp"

namespace fs = std::filesystem;
using mixquad::InputError;
using mixquad::InputPolylines;
using mixquad::test::Readers;

namespace {

// An inline file that must be refused at `line` with a message containing `phrase`.
struct BadCase {
  const char* content;
  int line;
  const char* phrase;
};

// A 4 x 3 rectangle with a unit square hole, as GeoJSON rings.
const char* const kRectangleRings =
    "[[[0, 0], [4, 0], [4, 3], [0, 3], [0, 0]], [[1, 1], [1, 2], [2, 2], [2, 1], [1, 1]]]";

std::string geometry(const std::string& type, const std::string& coordinates) {
  return "{\"type\": \"" + type + "\", \"coordinates\": " + coordinates + "}";
}

std::string feature(const std::string& geometry_json) {
  return "{\"type\": \"Feature\", \"properties\": {\"name\": \"x\"}, \"geometry\": " + geometry_json + "}";
}

void expect_rectangle_with_hole(const InputPolylines& input) {
  ASSERT_EQ(input.loops.size(), 2u);
  ASSERT_EQ(input.points.size(), 8u);  // the repeated last position of each ring is dropped
  EXPECT_EQ(input.points[2].x, 4.0);
  EXPECT_EQ(input.points[2].y, 3.0);
  EXPECT_EQ(input.points[5].x, 1.0);
  EXPECT_EQ(input.points[5].y, 2.0);
  EXPECT_EQ(input.segments.size(), 8u);
}

TEST_F(Readers, GeoJsonReadsEveryWrappingOfAPolygonAlike) {
  const std::string polygon = geometry("Polygon", kRectangleRings);
  const std::string multi = geometry("MultiPolygon", std::string("[") + kRectangleRings + "]");
  const std::map<std::string, std::string> wrappings = {
      {"bare.geojson", polygon},
      {"multi.geojson", multi},
      {"feature.geojson", feature(polygon)},
      {"collection.json", "{\"type\": \"FeatureCollection\", \"features\": [" + feature(multi) + "]}"},
      {"geometries.geojson", "{\"type\": \"GeometryCollection\", \"geometries\": [" + polygon + "]}"},
  };
  for (const auto& [name, content] : wrappings) {
    SCOPED_TRACE(name);
    expect_rectangle_with_hole(load(name, content));
  }
}

TEST_F(Readers, GeoJsonNamesVerticesByFeaturePolygonRingAndPoint) {
  const std::string two = "{\"type\": \"FeatureCollection\", \"features\": [" +
                          feature(geometry("Polygon", "[[[10, 0], [12, 0], [11, 1], [10, 0]]]")) + ", " +
                          feature(geometry("MultiPolygon", std::string("[") + kRectangleRings + "]")) + "]}";
  const InputPolylines input = load("named.geojson", two);
  ASSERT_EQ(input.loops.size(), 3u);
  EXPECT_EQ(input.vertex_name(0), "feature 1, ring 1, point 1");
  EXPECT_EQ(input.vertex_name(2), "feature 1, ring 1, point 3");
  EXPECT_EQ(input.vertex_name(3), "feature 2, polygon 1, ring 1, point 1");
  EXPECT_EQ(input.vertex_name(10), "feature 2, polygon 1, ring 2, point 4");
  EXPECT_EQ(input.vertex_pair_name(0, 3), "feature 1, ring 1, point 1 and feature 2, polygon 1, ring 1, point 1");
}

TEST_F(Readers, GeoJsonIgnoresAltitudeAndForeignMembers) {
  const InputPolylines input = load(
      "altitude.geojson",
      "{\"type\": \"Polygon\", \"bbox\": [0, 0, 4, 3], \"crs\": null, \"coordinates\": "
      "[[[0, 0, 5], [4, 0, 5], [4, 3, 5.5], [0, 3, 5], [0, 0, 5]], [[1, 1], [1, 2], [2, 2], [2, 1], [1, 1]]]}");
  expect_rectangle_with_hole(input);
}

TEST_F(Readers, GeoJsonErrorsNameTheFeatureAndRing) {
  const BadCase cases[] = {
      {"", 0, "empty file"},
      {"{\"type\": \"Polygon\",\n \"coordinates\": [[[0, 0], [1, 0]", 2, "invalid JSON: syntax error"},
      {"[1, 2]", 0, "expected a GeoJSON object, got array"},
      {"{\"coordinates\": []}", 0, "the object has no \"type\" string"},
      {"{\"type\": \"Polygon\"}", 0, "no \"coordinates\" member"},
      {"{\"type\": \"Polygon\", \"coordinates\": []}", 0, "the polygon has no rings"},
      {"{\"type\": \"Point\", \"coordinates\": [0, 0]}", 0, "a Point where a Polygon or MultiPolygon is needed"},
      {"{\"type\": \"Polygon\", \"coordinates\": [[[0, 0], [1, 0], [1, 1], [0, 1]]]}", 0,
       "ring 1: the ring is not closed"},
      {"{\"type\": \"Polygon\", \"coordinates\": [[[0, 0], [1, 0], [0, 0]]]}", 0, "ring 1: the ring has 3 points"},
      {"{\"type\": \"Polygon\", \"coordinates\": [[[0, 0], [1, 0], [1, 0], [0, 1], [0, 0]]]}", 0,
       "ring 1: point 2 and point 3 coincide"},
      {"{\"type\": \"Polygon\", \"coordinates\": [[[0, 0], [1e999, 0], [1, 1], [0, 0]]]}", 0,
       "invalid JSON: number overflow parsing '1e999'"},
      {"{\"type\": \"Polygon\", \"coordinates\": [[[0, 0], [1], [1, 1], [0, 0]]]}", 0,
       "ring 1: point 2 is not a position [x, y] of numbers"},
      {"{\"type\": \"FeatureCollection\", \"features\": [{\"type\": \"Feature\", \"geometry\": null}]}", 0,
       "feature 1: the feature has no geometry"},
      {"{\"type\": \"FeatureCollection\", \"features\": [{\"type\": \"Polygon\", \"coordinates\": []}]}", 0,
       "feature 1: a member of \"features\" must be a Feature"},
      {"{\"type\": \"MultiPolygon\", \"coordinates\": [[[[0, 0], [1, 0], [1, 1], [0, 0]]], "
       "[[[5, 5], [6, 5], [6, 6], [5, 6]]]]}",
       0, "polygon 2, ring 1: the ring is not closed"},
      {"{\"type\": \"GeometryCollection\", \"geometries\": [{\"type\": \"GeometryCollection\", \"geometries\": []}]}",
       0, "geometry 1: nested GeometryCollections are not supported"},
  };
  for (const BadCase& c : cases) expect_error("bad.geojson", c.content, c.line, c.phrase);
}

TEST_F(Readers, WktReadsPolygonsInAnyCaseAcrossLines) {
  expect_rectangle_with_hole(load("a.wkt", "polygon ((0 0, 4 0, 4 3,\n\t0 3, 0 0),\r\n (1 1, 1 2, 2 2, 2 1, 1 1))\n"));
  expect_rectangle_with_hole(load("b.wkt", "MULTIPOLYGON(((0 0,4 0,4 3,0 3,0 0),(1 1,1 2,2 2,2 1,1 1)))"));
  const InputPolylines two =
      load("c.wkt", "MultiPolygon (((10 0, 12 0, 11 1, 10 0)),\n ((0 0, 4 0, 4 3, 0 3, 0 0), (1 1, 1 2, 2 2, 1 1)))");
  ASSERT_EQ(two.loops.size(), 3u);
  EXPECT_EQ(two.vertex_name(4), "polygon 2, ring 1, point 2");
  EXPECT_EQ(two.vertex_name(9), "polygon 2, ring 2, point 3");
  EXPECT_EQ(two.point_line[9], 2);
}

TEST_F(Readers, WktErrorsNameTheLineAndRing) {
  const BadCase cases[] = {
      {"", 0, "empty file"},
      {" \n\n", 1, "no data: expected POLYGON or MULTIPOLYGON"},
      {"\nLINESTRING (0 0, 1 1)", 2, "a LINESTRING where a POLYGON or MULTIPOLYGON is needed"},
      {"CIRCLE (0 0, 1)", 1, "expected POLYGON or MULTIPOLYGON, got 'CIRCLE'"},
      {"POLYGON EMPTY", 1, "POLYGON EMPTY: nothing to mesh"},
      {"POLYGON ZM ((0 0 0 0, 1 0 0 0, 1 1 0 0, 0 0 0 0))", 1, "POLYGON ZM: only x y positions are supported"},
      {"POLYGON ((0 0, 1 0,\n 1, 0 0))", 2, "a position has 1 number, expected 'x y'"},
      {"POLYGON ((0 0, 1 0 2, 1 1, 0 0))", 1, "a position has 3 numbers, expected 'x y' (Z and M"},
      {"POLYGON ((0 0, 1 0, 1 1, 0 0)", 0, "invalid WKT: Expected ')'"},
      {"POLYGON ((0 0, 1 0, 1 1, 0 0)) POINT", 0, "invalid WKT: Too many tokens"},
      {"POLYGON ((0 0, x 0, 1 1, 0 0))", 0, "invalid WKT: bad lexical cast"},
      {"POLYGON ((0 0, 1 0, 1 1, 0 1))", 1, "ring 1: the ring is not closed"},
      {"MULTIPOLYGON (((0 0, 1 0, 1 1, 0 0)),\n\n ((5 5, 6 5, 5 5)))", 3, "polygon 2, ring 1: the ring has 3 points"},
      {"POLYGON ((0 0, 1 0, 1 1, 0 0), (0.2 0.1, 0.5 0.1, nan 0.2, 0.2 0.1))", 1,
       "ring 2: point 3 has a coordinate that is not a finite number"},
      {"POLYGON ((0 0, 4 0, 4 4, 0 0),\n (1 0.5, 2 0.5, 3 2, 2 0.5, 1.5 1, 1 0.5))", 2,
       "ring 2: point 2 and point 4 have the same coordinates: the ring touches itself"},
  };
  for (const BadCase& c : cases) expect_error("bad.wkt", c.content, c.line, c.phrase);
  expect_error("nul.wkt", std::string("POLYGON ((0 0, 1 0, 1 1, 0 0))\0", 31), 0, "binary data (a NUL byte)");
}

// Every GeoJSON and WKT file of data/bad is refused with its key phrase (the CLI contract for
// them is tests/cli/end_to_end.sh).
TEST(BundledData, BadGeoJsonAndWktInputsAreRefusedWithTheirReason) {
  const std::map<std::string, std::string> phrase = {
      {"bad_ring_not_closed.geojson", "ring 1: the ring is not closed"},
      {"bad_ring_too_few_points.geojson", "ring 2: the ring has 3 points"},
      {"bad_linestring_feature.geojson", "feature 3: a LineString where a Polygon or MultiPolygon is needed"},
      {"bad_truncated.json", ":3: invalid JSON"},
      {"bad_null_geometry.geojson", "feature 1: the feature has no geometry"},
      {"bad_coordinate_strings.geojson", "ring 1: point 1 is not a position"},
      {"bad_zero_length_edge.geojson", "polygon 2, ring 1: point 2 and point 3 coincide"},
      {"bad_rings_cross.geojson", "the loops through ring 1, point 1 and ring 2, point 1 cross or touch"},
      {"bad_position.wkt", ":2: a position has 1 number"},
      {"bad_linestring.wkt", ":1: a LINESTRING where"},
      {"bad_ring_not_closed.wkt", ":2: polygon 2, ring 1: the ring is not closed"},
      {"bad_z_coordinates.wkt", "POLYGON Z: only x y positions"},
      {"bad_parenthesis.wkt", "invalid WKT: Expected ')'"},
      {"bad_bowtie.wkt", "(4 vertices) intersects itself: the edges from ring 1, point 1 and ring 1, point 3 meet"},
      {"bad_infinite.wkt", ":2: ring 2: point 3 has a coordinate that is not a finite number"},
      {"bad_region_labels_disagree.geojson",
       "feature 3 and feature 2 are one region (the same outer ring) with different \"region\" labels"},
      {"bad_region_label_fraction.geojson", "the \"region\" property must be a whole number"},
  };
  std::size_t seen = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(fs::path(MIXQUAD_SOURCE_DIR) / "data" / "bad")) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".geojson" && ext != ".json" && ext != ".wkt") continue;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    ASSERT_EQ(phrase.count(name), 1u) << "add the file's reason to this table";
    ++seen;
    try {
      mixquad::Domain::from_file(entry.path().string(), mixquad::Options{});
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(phrase.at(name)), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(entry.path().string(), 0), 0u) << e.what();
    }
  }
  EXPECT_EQ(seen, phrase.size());
}

// One domain (the rectangle with its hole and an island beside it) from three formats: the
// same loops in the same order give the same mesh, node for node.
TEST_F(Readers, PolyGeoJsonAndWktOfOneDomainMeshAlike) {
  const std::string poly = write("d.poly",
                                 "11 2 0 0\n1 0 0\n2 4 0\n3 4 3\n4 0 3\n5 1 1\n6 1 2\n7 2 2\n8 2 1\n"
                                 "9 5 0\n10 7 0\n11 6 2\n"
                                 "11 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n"
                                 "9 9 10\n10 10 11\n11 11 9\n0\n");
  const std::string geojson =
      write("d.geojson", "{\"type\": \"MultiPolygon\", \"coordinates\": [" + std::string(kRectangleRings) +
                             ", [[[5, 0], [7, 0], [6, 2], [5, 0]]]]}");
  const std::string wkt =
      write("d.wkt", "MULTIPOLYGON (((0 0, 4 0, 4 3, 0 3, 0 0), (1 1, 1 2, 2 2, 2 1, 1 1)), ((5 0, 7 0, 6 2, 5 0)))");
  mixquad::Options options;
  options.surface_level = 5;
  std::vector<mixquad::Mesh> meshes;
  for (const std::string& file : {poly, geojson, wkt}) {
    const mixquad::Domain domain = mixquad::Domain::from_file(file, options);
    EXPECT_DOUBLE_EQ(domain.area(), 12.0 - 1.0 + 2.0);
    meshes.push_back(mixquad::generate_mesh(domain, options).mesh);
  }
  ASSERT_GT(meshes[0].num_cells(), 100u);
  for (std::size_t k = 1; k < meshes.size(); ++k) {
    EXPECT_EQ(meshes[k].xy, meshes[0].xy);
    EXPECT_EQ(meshes[k].cell_node, meshes[0].cell_node);
  }
}

// A polygon filling another's hole shares its ring: one loop, an interface between the two
// regions, each labelled by its feature's "region" property. The same domain as a .poly with
// region seeds (its loops in the same order) meshes node for node alike, with the same labels.
TEST(BundledData, PolygonsSharingRingsAreRegionsLikeSeededPolyFaces) {
  const std::string dir = std::string(MIXQUAD_SOURCE_DIR) + "/data/regions/";
  mixquad::Options options;
  options.surface_level = 5;
  const mixquad::Domain geojson = mixquad::Domain::from_file(dir + "shared_rings.geojson", options);
  const mixquad::Domain poly = mixquad::Domain::from_file(dir + "shared_rings.poly", options);
  EXPECT_EQ(geojson.num_loops(), 4u);
  EXPECT_EQ(geojson.num_interfaces(), 3u);
  const std::vector<mixquad::DomainRegion> regions = geojson.regions();
  ASSERT_EQ(regions.size(), 4u);  // the plate, the insert, the insert's core, the island
  const double insert = 2.3 * 2, core = 0.9 * 0.8;
  std::map<int, double> area;
  for (const mixquad::DomainRegion& r : regions) area[r.label] += r.area;
  EXPECT_NEAR(area.at(2), insert - core, 1e-12);
  EXPECT_NEAR(area.at(1) + area.at(3), 24 - insert + core, 1e-12);
  const mixquad::Mesh a = mixquad::generate_mesh(geojson, options).mesh;
  const mixquad::Mesh b = mixquad::generate_mesh(poly, options).mesh;
  EXPECT_EQ(a.xy, b.xy);
  EXPECT_EQ(a.cell_node, b.cell_node);
  EXPECT_EQ(a.cell_labels(), b.cell_labels());
}

// Neighbouring polygons share parts of their rings: the shared borders are interfaces between
// the polygons' regions, meeting the outline and each other at junctions. The countries of
// neighbours.geojson are the faces of neighbours.poly (its lake an interior ring): the same
// labels, the same areas, and a valid mesh.
TEST(BundledData, NeighbouringPolygonsShareTheirBordersAsInterfaces) {
  const std::string dir = std::string(MIXQUAD_SOURCE_DIR) + "/data/regions/";
  mixquad::Options options;
  options.surface_level = 5;
  const mixquad::Domain geojson = mixquad::Domain::from_file(dir + "neighbours.geojson", options);
  const mixquad::Domain poly = mixquad::Domain::from_file(dir + "neighbours.poly", options);
  EXPECT_TRUE(geojson.has_junctions());
  EXPECT_EQ(geojson.num_interfaces(), poly.num_interfaces());
  std::map<int, double> expected, found;
  for (const mixquad::DomainRegion& r : poly.regions()) expected[r.label] += r.area;
  for (const mixquad::DomainRegion& r : geojson.regions()) found[r.label] += r.area;
  ASSERT_EQ(found.size(), 3u);
  for (const auto& [label, area] : expected) EXPECT_NEAR(found.at(label), area, 1e-12) << "label " << label;
  const mixquad::MeshResult r = mixquad::generate_mesh(geojson, options);
  EXPECT_TRUE(r.stats.check.valid());
  EXPECT_EQ(r.mesh.distinct_labels().size(), 3u);
}

}  // namespace

// data/geo/ holds the shared corpus's country outlines as GeoJSON (scripts/poly_to_geojson.py):
// each has the .poly's loops, vertex for vertex, and meshes to the same mesh.
TEST(BundledData, CountryOutlinesMeshAlikeFromGeoJsonAndPoly) {
  const std::string shared = mixquad::test::shared_dir();
  if (shared.empty()) GTEST_SKIP() << "no shared data";
  std::size_t compared = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(fs::path(MIXQUAD_SOURCE_DIR) / "data" / "geo")) {
    const fs::path poly = fs::path(shared) / "data" / "corpus" / entry.path().filename().replace_extension(".poly");
    SCOPED_TRACE(poly.string());
    ASSERT_TRUE(fs::exists(poly));
    mixquad::Options options;
    options.surface_level = 6;
    const mixquad::Domain from_poly = mixquad::Domain::from_file(poly.string(), options);
    const mixquad::Domain from_geojson = mixquad::Domain::from_file(entry.path().string(), options);
    EXPECT_EQ(from_geojson.num_loops(), from_poly.num_loops());
    EXPECT_EQ(from_geojson.num_vertices(), from_poly.num_vertices());
    EXPECT_EQ(from_geojson.area(), from_poly.area());
    const mixquad::Mesh a = mixquad::generate_mesh(from_poly, options).mesh;
    const mixquad::Mesh b = mixquad::generate_mesh(from_geojson, options).mesh;
    EXPECT_EQ(a.num_cells(), b.num_cells());
    EXPECT_EQ(a.xy, b.xy);
    EXPECT_EQ(a.cell_node, b.cell_node);
    ++compared;
  }
  EXPECT_EQ(compared, 7u);
}
