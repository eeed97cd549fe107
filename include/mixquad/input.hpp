// Raw input polylines as read from a file, before any geometric validation.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace mixquad {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

// A bad input: the message is one line, "FILE:LINE: what is wrong" (or "FILE: ..." when the
// problem is not on one line). The CLI prints what() and exits with status 2.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, int line, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 0 when the problem is not on one line
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

struct InputSegment {
  std::uint32_t a = 0;  // 0-based vertex indices
  std::uint32_t b = 0;
  int line = 0;         // line in the source file (1-based), 0 if unknown
  bool constraint = false;  // from a --constraint file (add_constraints)
};

// A closed loop (vertex indices in walking order, first vertex not repeated at the end), or an
// open chain between two junctions, vertices where three or more segments meet, or the end of
// a constraint polyline (both ends listed; they may be the same junction). The walking direction is the one found in the file
// (the first segment's direction); the geometry layer orients loops and chains.
struct InputLoop {
  std::vector<std::uint32_t> vertices;
  int line = 0;  // line of the first segment of the loop
  bool closed = true;
};

// Formats without vertex numbers (GeoJSON, WKT) name vertices by their ring: the vertices
// first .. (the next ring's first - 1) are the points `number`, `number` + 1, ... of the ring
// called `name` (a ring's points another ring has already given are not repeated).
struct NamedRing {
  std::uint32_t first = 0;
  std::string name;  // "feature 3, polygon 2, ring 1"
  std::uint32_t number = 1;
};

// A region seed (Triangle's regional attribute): the face of the domain holding `point` gets
// `label`, and its elements are at most `max_area` large (0: no bound).
struct RegionSeed {
  Point2 point;
  std::int32_t label = 0;
  double max_area = 0.0;
  int line = 0;  // source line, 0 if unknown
};

// A region named by the ring around it (GeoJSON and WKT polygons): the face directly inside
// the loop through `vertex` is domain, with `label`. Where rings share borders, the face is
// the one beside the ring's edge from `vertex` to `next`: on its left when `inside_left`.
struct LoopLabel {
  std::uint32_t vertex = 0;
  std::int32_t label = 0;
  std::string name;  // for messages: "feature 3, polygon 2"
  std::uint32_t next = 0;
  bool inside_left = true;
};

// The points a --constraint file added to the domain: from `first` on, named by that file.
struct ConstraintSource {
  std::uint32_t first = 0;
  std::string file;
  int index_base = 1;
};

struct InputPolylines {
  std::string file;               // path as given, used in every message
  int index_base = 1;             // numbering used by the file, for messages (0 or 1)
  std::vector<NamedRing> rings;   // in order of `first`; empty: vertices are named by number
  std::vector<Point2> points;
  std::vector<int> point_line;    // source line per point
  std::vector<InputSegment> segments;
  std::vector<Point2> holes;      // hole points (Triangle semantics); may be empty
  std::vector<int> hole_line;
  std::vector<RegionSeed> region_seeds;  // may be empty: every face gets label 0
  std::vector<LoopLabel> loop_labels;    // may be empty
  std::vector<ConstraintSource> constraint_sources;  // in order of `first`; empty without constraints
  std::vector<std::uint32_t> constraint_point_number;  // per point from `first` on: its 0-based index in its file
  std::vector<InputLoop> loops;   // loops and chains, filled by assemble_loops()

  // Whether point v came from a constraint file (where polylines may end anywhere).
  bool is_constraint_point(std::uint32_t v) const {
    return !constraint_sources.empty() && v >= constraint_sources.front().first;
  }
  // The file point v came from: a constraint file or `file`.
  const std::string& constraint_file(std::uint32_t v) const;

  // "vertex N" as the file numbers it, or "feature 3, ring 1, point 5" for named rings.
  std::string vertex_name(std::uint32_t i) const;
  // "vertices 3 and 5", or the two names for named rings.
  std::string vertex_pair_name(std::uint32_t a, std::uint32_t b) const;
};

}  // namespace mixquad
