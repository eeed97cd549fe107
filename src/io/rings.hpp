// Closed rings given as positions with the first repeated at the end (GeoJSON, WKT), turned
// into the points and segments of InputPolylines. Such inputs have no hole points: loop nesting
// decides, which is what GeoJSON and WKT mean for valid polygons (an interior ring bounds a
// hole, a polygon inside a hole is an island). Rings may share borders (neighbouring
// polygons): a point at an earlier point's coordinates is that point, a segment between two
// points already joined is that segment, so shared borders become interfaces.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "mixquad/input.hpp"

namespace mixquad::detail {

// Where a ring is in its file: its name for messages ("feature 3, ring 1") and the line it
// starts on (0 when the format gives none).
struct RingPlace {
  std::string name;
  int line = 0;
};

// Appends the ring's vertices (without the repeated last one) and segments, and names them;
// returns the index of its first vertex. Throws InputError "FILE[:LINE]: NAME: ..." for a ring
// that is not closed, has fewer than 3 distinct points, repeats a point consecutively, or has
// a coordinate that is not finite.
std::uint32_t add_ring(const std::vector<Point2>& positions, const RingPlace& place, InputPolylines& input);

// A ring as added: its first two points and its orientation (a region label names the face
// inside it by that edge).
struct AddedRing {
  std::uint32_t first = 0, second = 0;
  bool counterclockwise = true;
};

// The rings of one input, their points and segments merged where rings share them. A ring
// that comes back to one of its own points is refused (it touches itself).
class RingSet {
 public:
  explicit RingSet(InputPolylines& input) : input_(input) {}
  // Checks the ring as add_ring does and adds what is new of it.
  AddedRing add(const std::vector<Point2>& positions, const RingPlace& place);

 private:
  InputPolylines& input_;
  std::map<std::tuple<double, double>, std::uint32_t> point_at_;
  std::map<std::tuple<std::uint32_t, std::uint32_t>, std::uint32_t> segment_between_;  // (lower, higher) point
};

// A parser's message (or a token) fit for a one-line error: non-printable characters become
// '?', and beyond `limit` characters it is cut with "...".
std::string one_line(std::string text, std::size_t limit);

}  // namespace mixquad::detail
