#include "io/rings.hpp"

#include "mixquad/io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>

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

AddedRing RingSet::add(const std::vector<Point2>& positions, const RingPlace& place) {
  // Checked on a scratch input first (closed, finite, no zero-length edge), then merged.
  InputPolylines scratch;
  scratch.file = input_.file;
  add_ring(positions, place, scratch);
  const std::size_t count = scratch.points.size();
  if (input_.points.size() + count > std::numeric_limits<std::uint32_t>::max())
    throw InputError(input_.file, place.line, place.name + ": too many points (more than 2^32 in the file)");
  std::vector<std::uint32_t> index(count);
  std::unordered_map<std::uint32_t, std::size_t> position_in_ring;  // its points met so far
  double twice_area = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const Point2& p = scratch.points[k];
    const Point2& q = scratch.points[(k + 1) % count];
    twice_area += (p.x - scratch.points[0].x) * (q.y - scratch.points[0].y) - (q.x - scratch.points[0].x) * (p.y - scratch.points[0].y);
    const auto [at, added] = point_at_.try_emplace({p.x, p.y}, static_cast<std::uint32_t>(input_.points.size()));
    index[k] = at->second;
    if (!added) {
      // Shared with an earlier ring, or with this one: the ring touches itself.
      const auto [seen, first_time] = position_in_ring.try_emplace(index[k], k);
      if (!first_time)
        throw InputError(input_.file, place.line,
                         place.name + ": " + point_number(seen->second) + " and " + point_number(k) +
                             " have the same coordinates: the ring touches itself");
      continue;
    }
    position_in_ring.emplace(index[k], k);
    // A run of new points is named by the ring, from this point's number on.
    if (k == 0 || index[k - 1] != index[k] - 1 || input_.rings.empty() || input_.rings.back().name != place.name)
      input_.rings.push_back(NamedRing{index[k], place.name, static_cast<std::uint32_t>(k + 1)});
    input_.points.push_back(p);
    input_.point_line.push_back(place.line);
  }
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t a = index[k], b = index[(k + 1) % count];
    if (segment_between_.try_emplace({std::min(a, b), std::max(a, b)}, static_cast<std::uint32_t>(input_.segments.size())).second)
      input_.segments.push_back(InputSegment{a, b, place.line});
  }
  return AddedRing{index[0], index[1], twice_area > 0};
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
