// Reader dispatch and the topological checks that turn segments into closed loops.
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "mixquad/io.hpp"

namespace mixquad {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

std::string extension(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return path.substr(dot);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The number the file uses for vertex i, modulo 2^32 like InputPolylines::vertex_name.
std::string vertex_number(const InputPolylines& input, std::uint32_t i) {
  return std::to_string(static_cast<std::uint32_t>(i + static_cast<std::uint32_t>(input.index_base)));
}

std::string segment_name(const InputPolylines& input, std::size_t s) {
  return "segment " + std::to_string(s + static_cast<std::size_t>(input.index_base));
}

int point_line(const InputPolylines& input, std::uint32_t v) {
  return v < input.point_line.size() ? input.point_line[v] : 0;
}

[[noreturn]] void fail(const InputPolylines& input, int line, const std::string& message) {
  throw InputError(input.file, line, message);
}

void check_reference(const InputPolylines& input, std::size_t s, std::uint32_t v) {
  if (v < input.points.size()) return;
  const std::size_t n = input.points.size();
  const std::string range =
      n == 0 ? "there are no vertices"
             : "vertices are " + vertex_number(input, 0) + ".." +
                   vertex_number(input, static_cast<std::uint32_t>(n - 1));
  fail(input, input.segments[s].line, segment_name(input, s) + " references " +
                                          input.vertex_name(v) + ", which does not exist (" +
                                          range + ")");
}

// Index range and zero length, reported for the first offending segment in file order.
void check_segments(const InputPolylines& input) {
  for (std::size_t s = 0; s < input.segments.size(); ++s) {
    const InputSegment& seg = input.segments[s];
    check_reference(input, s, seg.a);
    check_reference(input, s, seg.b);
    if (seg.a == seg.b) {
      fail(input, seg.line, segment_name(input, s) + " joins " + input.vertex_name(seg.a) +
                                " to itself (zero length)");
    }
    const Point2& p = input.points[seg.a];
    const Point2& q = input.points[seg.b];
    if (p.x == q.x && p.y == q.y) {
      fail(input, seg.line, segment_name(input, s) + " has zero length (vertices " +
                                vertex_number(input, seg.a) + " and " +
                                vertex_number(input, seg.b) + " coincide)");
    }
  }
}

// Same two vertices in either direction; reports the duplicate that comes first in the file.
void check_duplicate_segments(const InputPolylines& input) {
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> keys;
  keys.reserve(input.segments.size());
  for (std::size_t s = 0; s < input.segments.size(); ++s) {
    const InputSegment& seg = input.segments[s];
    keys.emplace_back(std::min(seg.a, seg.b), std::max(seg.a, seg.b), static_cast<std::uint32_t>(s));
  }
  std::sort(keys.begin(), keys.end());
  std::uint32_t duplicate = kNone;
  std::uint32_t original = kNone;
  for (std::size_t i = 1; i < keys.size(); ++i) {
    const auto [lo, hi, s] = keys[i];
    const auto [prev_lo, prev_hi, prev_s] = keys[i - 1];
    if (lo == prev_lo && hi == prev_hi && s < duplicate) {
      duplicate = s;
      original = prev_s;
    }
  }
  if (duplicate == kNone) return;
  const InputSegment& seg = input.segments[duplicate];
  fail(input, seg.line, "duplicate segment " + vertex_number(input, seg.a) + "-" +
                            vertex_number(input, seg.b) + " (" + segment_name(input, original) +
                            " joins the same vertices)");
}

std::vector<std::uint32_t> vertex_degrees(const InputPolylines& input) {
  std::vector<std::uint32_t> degree(input.points.size(), 0);
  for (const InputSegment& seg : input.segments) {
    ++degree[seg.a];
    ++degree[seg.b];
  }
  return degree;
}

// Two used vertices at one place make loops touch even when every index is distinct.
void check_coincident_vertices(const InputPolylines& input,
                               const std::vector<std::uint32_t>& degree) {
  std::vector<std::uint32_t> used;
  for (std::uint32_t v = 0; v < degree.size(); ++v) {
    if (degree[v] > 0) used.push_back(v);
  }
  const auto& pts = input.points;
  std::sort(used.begin(), used.end(), [&](std::uint32_t i, std::uint32_t j) {
    return std::tie(pts[i].x, pts[i].y, i) < std::tie(pts[j].x, pts[j].y, j);
  });
  std::uint32_t first = kNone;  // the lowest-index vertex of the pair found so far
  std::uint32_t second = kNone;
  std::size_t group = 0;  // start of the current run of equal coordinates
  for (std::size_t i = 1; i < used.size(); ++i) {
    const Point2& p = pts[used[i]];
    const Point2& q = pts[used[i - 1]];
    if (p.x != q.x || p.y != q.y) {
      group = i;
    } else if (used[i] < second) {
      first = used[group];
      second = used[i];
    }
  }
  if (second == kNone) return;
  fail(input, point_line(input, second),
       "vertices " + vertex_number(input, first) + " and " + vertex_number(input, second) +
           " have the same coordinates: loops touch or a loop touches itself");
}

void check_degrees(const InputPolylines& input, const std::vector<std::uint32_t>& degree) {
  std::uint32_t first_end = kNone;
  std::uint32_t first_junction = kNone;
  std::size_t ends = 0;
  std::size_t junctions = 0;
  for (std::uint32_t v = 0; v < degree.size(); ++v) {
    if (degree[v] == 1 && ends++ == 0) first_end = v;
    if (degree[v] > 2 && junctions++ == 0) first_junction = v;
  }
  const std::string rule = ": segments must form closed loops (";
  if (ends > 0) {
    fail(input, point_line(input, first_end),
         input.vertex_name(first_end) + " is an open polyline end" + rule +
             std::to_string(ends) + " such vertices)");
  }
  if (junctions > 0) {
    fail(input, point_line(input, first_junction),
         input.vertex_name(first_junction) + " is a junction of " +
             std::to_string(degree[first_junction]) + " segments" + rule +
             std::to_string(junctions) + " such vertices)");
  }
}

// Every used vertex has exactly two segments here, so each component is one cycle.
// Scanning segments in file order makes each loop start at its lowest-index segment.
void walk_loops(InputPolylines& input) {
  const std::size_t n = input.points.size();
  const auto& segs = input.segments;
  std::vector<std::uint32_t> incident(2 * n, kNone);
  for (std::uint32_t s = 0; s < segs.size(); ++s) {
    for (const std::uint32_t v : {segs[s].a, segs[s].b}) {
      incident[2 * v + (incident[2 * v] == kNone ? 0 : 1)] = s;
    }
  }
  std::vector<bool> visited(segs.size(), false);
  for (std::uint32_t s = 0; s < segs.size(); ++s) {
    if (visited[s]) continue;
    InputLoop loop;
    loop.line = segs[s].line;
    const std::uint32_t start = segs[s].a;
    loop.vertices.push_back(start);
    visited[s] = true;
    std::uint32_t current = s;
    std::uint32_t v = segs[s].b;
    while (v != start) {
      loop.vertices.push_back(v);
      current = incident[2 * v] == current ? incident[2 * v + 1] : incident[2 * v];
      visited[current] = true;
      v = segs[current].a == v ? segs[current].b : segs[current].a;
    }
    input.loops.push_back(std::move(loop));
  }
}

}  // namespace

InputPolylines read_input(const std::string& path) {
  const std::string ext = extension(path);
  const std::string format = lower(ext);
  if (format == ".poly") return read_poly(path);
  if (format == ".mdl") return read_mdl(path);
  if (format == ".off") return read_off(path);
  const std::string expected = "expected .poly, .mdl or .off";
  if (ext.empty()) throw InputError(path, 0, "unknown input format (no file extension; " + expected + ")");
  throw InputError(path, 0, "unknown input format '" + ext + "' (" + expected + ")");
}

void assemble_loops(InputPolylines& input) {
  input.loops.clear();
  if (input.segments.empty()) fail(input, 0, "no segments: nothing to mesh");
  check_segments(input);
  check_duplicate_segments(input);
  const std::vector<std::uint32_t> degree = vertex_degrees(input);
  check_coincident_vertices(input, degree);
  check_degrees(input, degree);
  walk_loops(input);
}

}  // namespace mixquad
