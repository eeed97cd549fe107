// Reader dispatch and the topological checks that turn segments into loops and chains.
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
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
  return std::to_string(
      static_cast<std::uint32_t>(i + static_cast<std::uint32_t>(input.index_base)));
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
  const std::string range = n == 0 ? "there are no vertices"
                                   : "vertices are " + vertex_number(input, 0) + ".." +
                                         vertex_number(input, static_cast<std::uint32_t>(n - 1));
  fail(input, input.segments[s].line,
       segment_name(input, s) + " references " + input.vertex_name(v) + ", which does not exist (" +
           range + ")");
}

// Index range and zero length, reported for the first offending segment in file order.
void check_segments(const InputPolylines& input) {
  for (std::size_t s = 0; s < input.segments.size(); ++s) {
    const InputSegment& seg = input.segments[s];
    check_reference(input, s, seg.a);
    check_reference(input, s, seg.b);
    if (seg.a == seg.b) {
      fail(input, seg.line,
           segment_name(input, s) + " joins " + input.vertex_name(seg.a) +
               " to itself (zero length)");
    }
    const Point2& p = input.points[seg.a];
    const Point2& q = input.points[seg.b];
    if (p.x == q.x && p.y == q.y) {
      fail(input, seg.line,
           segment_name(input, s) + " has zero length (vertices " + vertex_number(input, seg.a) +
               " and " + vertex_number(input, seg.b) + " coincide)");
    }
  }
}

// The segments at each vertex, in compressed rows: those of v are
// segment[offset[v] .. offset[v + 1]), in increasing order.
struct Incidence {
  std::vector<std::uint32_t> offset;
  std::vector<std::uint32_t> segment;
  std::uint32_t degree(std::uint32_t v) const { return offset[v + 1] - offset[v]; }
};

Incidence incidence(const InputPolylines& input) {
  const auto& segs = input.segments;
  Incidence inc;
  inc.offset.assign(input.points.size() + 1, 0);
  for (const InputSegment& seg : segs) {
    ++inc.offset[seg.a + 1];
    ++inc.offset[seg.b + 1];
  }
  for (std::size_t v = 1; v < inc.offset.size(); ++v) inc.offset[v] += inc.offset[v - 1];
  inc.segment.resize(2 * segs.size());
  std::vector<std::uint32_t> fill(inc.offset.begin(), inc.offset.end() - 1);
  for (std::uint32_t s = 0; s < segs.size(); ++s) {
    inc.segment[fill[segs[s].a]++] = s;
    inc.segment[fill[segs[s].b]++] = s;
  }
  return inc;
}

std::uint32_t other_end(const InputSegment& seg, std::uint32_t v) {
  return seg.a == v ? seg.b : seg.a;
}

// Same two vertices in either direction; reports the duplicate that comes first in the file.
// Found per vertex, among its own segments: no sort of the whole segment list.
void check_duplicate_segments(const InputPolylines& input, const Incidence& inc) {
  std::uint32_t duplicate = kNone;
  std::uint32_t original = kNone;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> row;  // (other end, segment)
  for (std::uint32_t v = 0; v + 1 < inc.offset.size(); ++v) {
    row.clear();
    for (std::uint32_t k = inc.offset[v]; k < inc.offset[v + 1]; ++k) {
      row.emplace_back(other_end(input.segments[inc.segment[k]], v), inc.segment[k]);
    }
    std::sort(row.begin(), row.end());
    for (std::size_t i = 1; i < row.size(); ++i) {
      if (row[i].first == row[i - 1].first && row[i].second < duplicate) {
        duplicate = row[i].second;
        original = row[i - 1].second;
      }
    }
  }
  if (duplicate == kNone) return;
  const InputSegment& seg = input.segments[duplicate];
  if (input.is_constraint_point(seg.a) || input.is_constraint_point(seg.b)) {
    // A constraint running along a segment of the domain (or of another constraint).
    const std::uint32_t v = input.is_constraint_point(seg.a) ? seg.a : seg.b;
    throw InputError(input.constraint_file(v), seg.line,
                     "the segment from " + input.vertex_pair_name(seg.a, seg.b) + " is there already");
  }
  fail(input, seg.line,
       "duplicate segment " + vertex_number(input, seg.a) + "-" + vertex_number(input, seg.b) +
           " (" + segment_name(input, original) + " joins the same vertices)");
}

// Two used vertices at one place make loops touch even when every index is distinct.
void check_coincident_vertices(const InputPolylines& input, const Incidence& inc) {
  struct Entry {
    double x, y;
    std::uint32_t v;
  };
  std::vector<Entry> used;
  used.reserve(input.points.size());
  for (std::uint32_t v = 0; v < input.points.size(); ++v) {
    if (inc.degree(v) > 0) used.push_back({input.points[v].x, input.points[v].y, v});
  }
  std::sort(used.begin(), used.end(), [](const Entry& p, const Entry& q) {
    return std::tie(p.x, p.y, p.v) < std::tie(q.x, q.y, q.v);
  });
  std::uint32_t first = kNone;  // the pair with the lowest second vertex, which comes first
  std::uint32_t second = kNone;
  std::size_t group = 0;  // start of the current run of equal coordinates
  for (std::size_t i = 1; i < used.size(); ++i) {
    if (used[i].x != used[i - 1].x || used[i].y != used[i - 1].y) {
      group = i;
    } else if (used[i].v < second) {
      first = used[group].v;
      second = used[i].v;
    }
  }
  if (second == kNone) return;
  fail(input, point_line(input, second),
       input.vertex_pair_name(first, second) +
           " have the same coordinates: loops touch or a loop touches itself");
}

// Every used vertex has two segments, or is a junction of more (where the chains between
// junctions meet: interfaces between regions, which the geometry layer judges). An end of an
// open polyline bounds nothing, but for a constraint's.
void check_degrees(const InputPolylines& input, const Incidence& inc) {
  std::uint32_t first_end = kNone;
  std::size_t ends = 0;
  for (std::uint32_t v = 0; v < input.points.size(); ++v)
    if (inc.degree(v) == 1 && !input.is_constraint_point(v) && ends++ == 0) first_end = v;
  if (ends > 0) {
    fail(input, point_line(input, first_end),
         input.vertex_name(first_end) + " is an open polyline end: segments must form closed loops (" +
             std::to_string(ends) + " such vertices)");
  }
}

// The chain of segments from segment s, leaving vertex `from`, up to the next junction (or
// back to `from` around a loop without one).
InputLoop walk_chain(const InputPolylines& input, const Incidence& inc, std::vector<bool>& visited,
                     std::uint32_t s, std::uint32_t from) {
  const auto& segs = input.segments;
  InputLoop chain;
  chain.line = segs[s].line;
  chain.vertices.push_back(from);
  visited[s] = true;
  std::uint32_t current = s;
  std::uint32_t v = other_end(segs[s], from);
  while (v != from && inc.degree(v) == 2) {
    chain.vertices.push_back(v);
    const std::uint32_t* pair = &inc.segment[inc.offset[v]];
    current = pair[0] == current ? pair[1] : pair[0];
    visited[current] = true;
    v = other_end(segs[current], v);
  }
  chain.closed = v == from && inc.degree(v) == 2;
  if (!chain.closed) chain.vertices.push_back(v);
  return chain;
}

// Chains between junctions and constraint ends first (from each, in vertex order), then the
// loops with no junction; scanning segments in file order makes each loop start at its
// lowest-index segment.
void walk_loops(InputPolylines& input, const Incidence& inc) {
  const auto& segs = input.segments;
  std::vector<bool> visited(segs.size(), false);
  for (std::uint32_t v = 0; v < input.points.size(); ++v) {
    if (inc.degree(v) == 0 || inc.degree(v) == 2) continue;
    for (std::uint32_t k = inc.offset[v]; k < inc.offset[v + 1]; ++k)
      if (!visited[inc.segment[k]]) input.loops.push_back(walk_chain(input, inc, visited, inc.segment[k], v));
  }
  for (std::uint32_t s = 0; s < segs.size(); ++s)
    if (!visited[s]) input.loops.push_back(walk_chain(input, inc, visited, s, segs[s].a));
}

}  // namespace

InputPolylines read_input(const std::string& path) {
  const std::string ext = extension(path);
  const std::string format = lower(ext);
  if (format == ".poly") return read_poly(path);
  if (format == ".mdl") return read_mdl(path);
  if (format == ".off") return read_off(path);
  if (format == ".geojson" || format == ".json") return read_geojson(path);
  if (format == ".wkt") return read_wkt(path);
  const std::string expected = "expected .poly, .mdl, .off, .geojson, .json or .wkt";
  if (ext.empty())
    throw InputError(path, 0, "unknown input format (no file extension; " + expected + ")");
  throw InputError(path, 0, "unknown input format '" + ext + "' (" + expected + ")");
}

void assemble_loops(InputPolylines& input) {
  input.loops.clear();
  if (input.segments.empty()) fail(input, 0, "no segments: nothing to mesh");
  check_segments(input);  // after this, every index is in range
  const Incidence inc = incidence(input);
  check_duplicate_segments(input, inc);
  check_coincident_vertices(input, inc);
  check_degrees(input, inc);
  walk_loops(input, inc);
}

}  // namespace mixquad
