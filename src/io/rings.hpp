// Closed rings given as positions with the first repeated at the end (GeoJSON, WKT), turned
// into the loops of InputPolylines. Such inputs have no hole points: loop nesting decides,
// which is what GeoJSON and WKT mean for valid polygons (an interior ring bounds a hole, a
// polygon inside a hole is an island).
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

// The rings of one input, each added once: a ring that repeats an earlier one (the same points
// in the same cyclic order, either way round) is that ring again, the border two polygons
// share (a polygon filling another's hole): it becomes one loop, an interface.
class RingSet {
 public:
  explicit RingSet(InputPolylines& input) : input_(input) {}
  // add_ring, or the first vertex of the earlier ring this one repeats.
  std::uint32_t add(const std::vector<Point2>& positions, const RingPlace& place);

 private:
  bool same_ring(std::uint32_t first, std::size_t count, const std::vector<Point2>& positions) const;

  InputPolylines& input_;
  // Rings by their point count and smallest point: (count, x, y) -> first vertices.
  std::map<std::tuple<std::size_t, double, double>, std::vector<std::uint32_t>> by_key_;
};

// A parser's message (or a token) fit for a one-line error: non-printable characters become
// '?', and beyond `limit` characters it is cut with "...".
std::string one_line(std::string text, std::size_t limit);

}  // namespace mixquad::detail
