// GeoJSON reader (RFC 7946): Polygon and MultiPolygon geometries, bare, in a Feature, in a
// FeatureCollection or in a GeometryCollection. Each ring becomes a loop; positions may carry
// an altitude, which is ignored. The JSON itself is parsed by nlohmann::json.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "io/rings.hpp"
#include "mixquad/io.hpp"
#include "text_lines.hpp"

namespace mixquad {
namespace {

using nlohmann::json;

// Where a value is, for messages: "feature 3", "feature 3, polygon 2", ... ("" at the top).
std::string joined(const std::string& place, const std::string& part) {
  return place.empty() ? part : place + ", " + part;
}

class GeoJsonReader {
 public:
  explicit GeoJsonReader(InputPolylines& input) : input_(input), rings_(input) {}

  void read_object(const json& value, const std::string& place) {
    const std::string type = type_of(value, place);
    if (type == "FeatureCollection") return read_collection(value, "features", "feature", place);
    if (type == "Feature") return read_feature(value, place);
    read_geometry(value, type, place, 0);
  }

 private:
  [[noreturn]] void fail(const std::string& place, const std::string& what) const {
    throw InputError(input_.file, 0, place.empty() ? what : place + ": " + what);
  }

  std::string type_of(const json& value, const std::string& place) const {
    if (!value.is_object()) fail(place, "expected a GeoJSON object, got " + std::string(value.type_name()));
    const auto type = value.find("type");
    if (type == value.end() || !type->is_string()) fail(place, "the object has no \"type\" string");
    return type->get<std::string>();
  }

  const json& member(const json& object, const char* name, const std::string& place) const {
    const auto it = object.find(name);
    if (it == object.end()) fail(place, std::string("no \"") + name + "\" member");
    return *it;
  }

  const json& array_member(const json& object, const char* name, const std::string& place) const {
    const json& value = member(object, name, place);
    if (!value.is_array()) fail(place, std::string("\"") + name + "\" is not an array");
    return value;
  }

  void read_collection(const json& value, const char* members, const char* item, const std::string& place,
                       std::int32_t label = 0) {
    const json& list = array_member(value, members, place);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string here = joined(place, item + (" " + std::to_string(k + 1)));
      if (std::string_view(item) == "feature") {
        if (type_of(list[k], here) != "Feature") fail(here, "a member of \"features\" must be a Feature");
        read_feature(list[k], here);
      } else {
        const std::string type = type_of(list[k], here);
        if (type == "GeometryCollection") fail(here, "nested GeometryCollections are not supported");
        read_geometry(list[k], type, here, label);
      }
    }
  }

  void read_feature(const json& feature, const std::string& place) {
    const json& geometry = member(feature, "geometry", place);
    if (geometry.is_null()) fail(place, "the feature has no geometry (null): nothing to mesh");
    const std::string type = type_of(geometry, place);
    if (type == "Feature" || type == "FeatureCollection") fail(place, "a " + type + " is not a geometry");
    read_geometry(geometry, type, place, region_label(feature, place));
  }

  // The feature's "region" property: the label of its polygons (0 without one).
  std::int32_t region_label(const json& feature, const std::string& place) const {
    const auto properties = feature.find("properties");
    if (properties == feature.end() || !properties->is_object()) return 0;
    const auto region = properties->find("region");
    if (region == properties->end() || region->is_null()) return 0;
    // Read as a double (2.0 is the label 2, as in a .poly file), then bounded.
    const double label = region->is_number() ? region->get<double>() : 0.5;
    if (!(std::abs(label) <= 1e9) || label != std::floor(label))
      fail(place, "the \"region\" property must be a whole number of at most 1e9 (it labels the region's elements)");
    return static_cast<std::int32_t>(label);
  }

  void read_geometry(const json& geometry, const std::string& type, const std::string& place, std::int32_t label) {
    if (type == "GeometryCollection") return read_collection(geometry, "geometries", "geometry", place, label);
    const json& coordinates = array_member(geometry, "coordinates", place);
    if (type == "Polygon") return read_polygon(coordinates, place, label);
    if (type == "MultiPolygon") {
      for (std::size_t k = 0; k < coordinates.size(); ++k)
        read_polygon(coordinates[k], joined(place, "polygon " + std::to_string(k + 1)), label);
      return;
    }
    fail(place, "a " + type + " where a Polygon or MultiPolygon is needed");
  }

  // A polygon is a region: the face inside its outer ring, with the feature's label.
  void read_polygon(const json& rings, const std::string& place, std::int32_t label) {
    if (!rings.is_array()) fail(place, "a polygon's coordinates must be an array of rings");
    if (rings.empty()) fail(place, "the polygon has no rings");
    for (std::size_t k = 0; k < rings.size(); ++k) {
      const std::string here = joined(place, "ring " + std::to_string(k + 1));
      const detail::AddedRing ring = rings_.add(positions(rings[k], here), detail::RingPlace{here, 0});
      if (k == 0)
        input_.loop_labels.push_back(
            LoopLabel{ring.first, label, place.empty() ? "the polygon" : place, ring.second, ring.counterclockwise});
    }
  }

  std::vector<Point2> positions(const json& ring, const std::string& place) const {
    if (!ring.is_array()) fail(place, "a ring must be an array of positions");
    std::vector<Point2> out;
    out.reserve(ring.size());
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const json& p = ring[k];
      if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
        fail(place, "point " + std::to_string(k + 1) + " is not a position [x, y] of numbers");
      out.push_back(Point2{p[0].get<double>(), p[1].get<double>()});
    }
    return out;
  }

  InputPolylines& input_;
  detail::RingSet rings_;
};

// nlohmann's message without its "[json.exception.K.N] " id and "parse error at line L,
// column C: " prefix, on one line.
std::string json_problem(const json::exception& e) {
  std::string what = e.what();
  const std::size_t id_end = what.find("] ");
  if (what.rfind("[json.exception.", 0) == 0 && id_end != std::string::npos) what = what.substr(id_end + 2);
  const std::size_t colon = what.find(": ");
  if (what.rfind("parse error", 0) == 0 && colon != std::string::npos) what = what.substr(colon + 2);
  return detail::one_line(what, 160);
}

int line_at(std::string_view text, std::size_t byte) {
  const std::size_t end = std::min(byte, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
}

}  // namespace

InputPolylines read_geojson(const std::string& path) {
  InputPolylines input;
  input.file = path;
  const detail::FileBytes bytes(path);
  const std::string_view text = bytes.view();
  if (text.empty()) throw InputError(path, 0, "empty file");
  json document;
  try {
    document = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // e.byte counts from 1 and points one past the offending character.
    throw InputError(path, line_at(text, e.byte > 0 ? e.byte - 1 : 0), "invalid JSON: " + json_problem(e));
  } catch (const json::exception& e) {  // a number out of a double's range
    throw InputError(path, 0, "invalid JSON: " + json_problem(e));
  }
  GeoJsonReader(input).read_object(document, "");
  return input;
}

}  // namespace mixquad
