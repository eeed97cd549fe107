#include "io/rings.hpp"

#include "mixquad/io.hpp"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace mixquad::detail {
namespace {

std::string point_number(std::size_t k) { return "point " + std::to_string(k + 1); }

}  // namespace

std::uint32_t add_ring(const std::vector<Point2>& positions, const RingPlace& place, InputPolylines& input) {
  auto fail = [&](const std::string& what) { throw InputError(input.file, place.line, place.name + ": " + what); };
  const std::size_t n = positions.size();
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(positions[k].x) || !std::isfinite(positions[k].y))
      fail(point_number(k) + " has a coordinate that is not a finite number");
  if (n < 4)
    fail("the ring has " + std::to_string(n) +
         " points: a closed ring needs at least 4 (3 distinct, and the first repeated at the end)");
  const Point2& first = positions.front();
  const Point2& last = positions.back();
  if (first.x != last.x || first.y != last.y)
    fail("the ring is not closed (its last point differs from its first)");
  for (std::size_t k = 0; k + 1 < n; ++k)
    if (positions[k].x == positions[k + 1].x && positions[k].y == positions[k + 1].y)
      fail(point_number(k) + " and " + point_number(k + 1) + " coincide (a zero-length edge)");
  if (input.points.size() + n > std::numeric_limits<std::uint32_t>::max())
    fail("too many points (more than 2^32 in the file)");
  // With consecutive points distinct, 4 positions hold 3 distinct points; a ring that comes
  // back to an earlier point later fails assemble_loops' coincident-vertex check.
  const auto start = static_cast<std::uint32_t>(input.points.size());
  const std::size_t count = n - 1;
  input.rings.push_back(NamedRing{start, place.name});
  for (std::size_t k = 0; k < count; ++k) {
    input.points.push_back(positions[k]);
    input.point_line.push_back(place.line);
    const auto a = static_cast<std::uint32_t>(start + k);
    const auto b = static_cast<std::uint32_t>(start + (k + 1) % count);
    input.segments.push_back(InputSegment{a, b, place.line});
  }
  return start;
}

namespace {

std::tuple<double, double> smallest_point(const std::vector<Point2>& positions) {
  std::tuple<double, double> least{positions[0].x, positions[0].y};
  for (const Point2& p : positions) least = std::min(least, std::tuple<double, double>{p.x, p.y});
  return least;
}

}  // namespace

bool RingSet::same_ring(std::uint32_t first, std::size_t count, const std::vector<Point2>& positions) const {
  auto equal = [](const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; };
  const Point2* ring = input_.points.data() + first;
  std::size_t start = 0;
  while (start < count && !equal(ring[start], positions[0])) ++start;
  if (start == count) return false;
  bool forward = true, backward = true;
  for (std::size_t k = 0; k < count && (forward || backward); ++k) {
    forward = forward && equal(positions[k], ring[(start + k) % count]);
    backward = backward && equal(positions[k], ring[(start + count - k) % count]);
  }
  return forward || backward;
}

std::uint32_t RingSet::add(const std::vector<Point2>& positions, const RingPlace& place) {
  // Checked and appended first; a repeat is then taken back (its points are the earlier ring's).
  const std::size_t points = input_.points.size(), segments = input_.segments.size();
  const std::uint32_t first = add_ring(positions, place, input_);
  const std::vector<Point2> ring(input_.points.begin() + first, input_.points.end());
  const auto [x, y] = smallest_point(ring);
  std::vector<std::uint32_t>& same_key = by_key_[{ring.size(), x, y}];
  for (const std::uint32_t earlier : same_key) {
    if (!same_ring(earlier, ring.size(), ring)) continue;
    input_.points.resize(points);
    input_.point_line.resize(points);
    input_.segments.resize(segments);
    input_.rings.pop_back();
    return earlier;
  }
  same_key.push_back(first);
  return first;
}

std::string one_line(std::string text, std::size_t limit) {
  for (char& c : text)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  return text.size() > limit ? text.substr(0, limit) + "..." : text;
}

}  // namespace mixquad::detail

namespace mixquad {

InputPolylines polylines_from_loops(const std::vector<std::vector<Point2>>& loops,
                                    const std::vector<Point2>& holes, const std::string& source) {
  InputPolylines input;
  input.file = source;
  for (std::size_t k = 0; k < loops.size(); ++k) {
    std::vector<Point2> ring = loops[k];
    const bool closed = !ring.empty() && ring.front().x == ring.back().x && ring.front().y == ring.back().y;
    if (!ring.empty() && !closed) ring.push_back(ring.front());
    detail::add_ring(ring, detail::RingPlace{"loop " + std::to_string(k + 1), 0}, input);
  }
  input.holes = holes;
  input.hole_line.assign(holes.size(), 0);
  return input;
}

}  // namespace mixquad
