// Triangle .poly reader (https://www.cs.cmu.edu/~quake/triangle.poly.html).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "mixquad/io.hpp"
#include "text_lines.hpp"

namespace mixquad {
namespace {

using detail::DataLine;
using detail::TextLines;

// Entries of a section are numbered consecutively from 0 or 1; the first entry decides.
void check_numbering(const TextLines& text, const DataLine& line, std::uint64_t i,
                     std::uint64_t& base, const char* what, const char* index_what) {
  const std::uint64_t number = text.index(line, 0, index_what);
  if (i == 0) {
    if (number > 1) {
      text.fail(line.number, std::string("first ") + what + " index must be 0 or 1, got " +
                                 std::to_string(number));
    }
    base = number;
  } else if (number != base + i) {
    text.fail(line.number, std::string(what) + " index " + std::to_string(number) + ", expected " +
                               std::to_string(base + i) + ": indices must be consecutive");
  }
}

std::uint64_t marker_count(const TextLines& text, const DataLine& header, std::size_t k,
                           const char* what) {
  const std::uint64_t markers = text.count(header, k, what);
  if (markers > 1) {
    text.fail(header.number,
              std::string("number of ") + what + " must be 0 or 1, got " + std::to_string(markers));
  }
  return markers;
}

struct VertexColumns {
  std::uint64_t attributes = 0;
  std::uint64_t markers = 0;
  std::string layout() const {
    std::string s = "<index> <x> <y>";
    if (attributes == 1) s += " <attribute>";
    if (attributes > 1) s += " <" + std::to_string(attributes) + " attributes>";
    if (markers == 1) s += " <marker>";
    return s;
  }
};

void read_vertex_line(TextLines& text, const VertexColumns& columns, std::uint64_t i,
                      std::uint64_t& base, InputPolylines& input) {
  const DataLine line = text.take();
  // Compared without forming 3 + attributes + markers, which a hostile count could overflow.
  if (line.size < 3 + columns.markers || line.size - 3 - columns.markers != columns.attributes) {
    text.fail_fields(line, "vertex line", columns.layout());
  }
  check_numbering(text, line, i, base, "vertex", "vertex index");
  input.points.push_back({text.coordinate(line, 1, "x"), text.coordinate(line, 2, "y")});
  input.point_line.push_back(line.number);
  for (std::size_t k = 3; k < 3 + columns.attributes; ++k) text.real(line, k, "attribute");
  if (columns.markers == 1) text.integer(line, line.size - 1, "boundary marker");
}

void read_vertices(TextLines& text, InputPolylines& input) {
  const DataLine header = text.take();
  text.expect_fields(header, 4, "vertex header", "<#vertices> <dim=2> <#attributes> <#markers>");
  const std::uint64_t count = text.count(header, 0, "vertices");
  const std::uint64_t dimension = text.count(header, 1, "dimensions");
  if (dimension != 2) {
    text.fail(header.number, "dimension must be 2, got " + std::to_string(dimension));
  }
  VertexColumns columns;
  columns.attributes = text.count(header, 2, "attributes");
  columns.markers = marker_count(text, header, 3, "vertex markers");
  if (count == 0) {
    text.fail(header.number, "0 vertices: vertices in a separate .node file are not supported");
  }
  text.expect_lines(header, count, "vertices");
  // Safe now: count is at most the number of data lines the file holds.
  input.points.reserve(count);
  input.point_line.reserve(count);
  std::uint64_t base = 0;
  for (std::uint64_t i = 0; i < count; ++i) read_vertex_line(text, columns, i, base, input);
  input.index_base = static_cast<int>(base);
}

void read_segments(TextLines& text, InputPolylines& input) {
  if (text.at_end()) {
    text.fail(0, "the file ends after the vertices: no segment header '<#segments> <#markers>'");
  }
  const DataLine header = text.take();
  text.expect_fields(header, 2, "segment header", "<#segments> <#markers>");
  const std::uint64_t count = text.count(header, 0, "segments");
  const std::uint64_t markers = marker_count(text, header, 1, "segment markers");
  text.expect_lines(header, count, "segments");
  input.segments.reserve(count);  // bounded by the file, checked just above
  const char* layout = markers == 1 ? "<index> <a> <b> <marker>" : "<index> <a> <b>";
  const auto base = static_cast<std::uint32_t>(input.index_base);
  std::uint64_t numbering = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    const DataLine line = text.take();
    text.expect_fields(line, 3 + markers, "segment line", layout);
    check_numbering(text, line, i, numbering, "segment", "segment index");
    InputSegment segment;
    // Modulo 2^32 on purpose: a 0 in a 1-based file becomes an index that assemble_loops
    // reports as "vertex 0, which does not exist" (see InputPolylines::vertex_name).
    segment.a = text.index(line, 1, "vertex index") - base;
    segment.b = text.index(line, 2, "vertex index") - base;
    segment.line = line.number;
    if (markers == 1) text.integer(line, 3, "boundary marker");
    input.segments.push_back(segment);
  }
}

void read_holes(TextLines& text, InputPolylines& input) {
  const DataLine header = text.take();
  text.expect_fields(header, 1, "hole header", "<#holes>");
  const std::uint64_t count = text.count(header, 0, "holes");
  text.expect_lines(header, count, "holes");
  std::uint64_t numbering = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    const DataLine line = text.take();
    text.expect_fields(line, 3, "hole line", "<index> <x> <y>");
    check_numbering(text, line, i, numbering, "hole", "hole index");
    input.holes.push_back({text.coordinate(line, 1, "x"), text.coordinate(line, 2, "y")});
    input.hole_line.push_back(line.number);
  }
}

// Regional attributes label the face their point lies in; Triangle writes them as reals, and
// a label must be a whole number (it becomes a physical tag). A maximum area of zero or less
// means no bound, as in Triangle.
void read_regions(TextLines& text, InputPolylines& input) {
  const DataLine header = text.take();
  text.expect_fields(header, 1, "regional attribute header", "<#regions>");
  const std::uint64_t count = text.count(header, 0, "regional attributes");
  text.expect_lines(header, count, "regional attributes");
  std::uint64_t numbering = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    const DataLine line = text.take();
    if (line.size != 4 && line.size != 5) {
      text.fail_fields(line, "regional attribute line",
                       "<index> <x> <y> <attribute> [<maximum area>]");
    }
    check_numbering(text, line, i, numbering, "region", "region index");
    RegionSeed seed;
    seed.point = {text.coordinate(line, 1, "x"), text.coordinate(line, 2, "y")};
    const double label = text.real(line, 3, "regional attribute");
    if (label != std::floor(label) || std::abs(label) > 1e9)
      text.fail(line.number, "regional attribute " + std::string(line[3]) +
                                 " is not a whole number of at most 1e9 (it labels the region's elements)");
    seed.label = static_cast<std::int32_t>(label);
    if (line.size == 5) seed.max_area = std::max(0.0, text.real(line, 4, "maximum area"));
    seed.line = line.number;
    input.region_seeds.push_back(seed);
  }
}

}  // namespace

InputPolylines read_poly(const std::string& path) {
  TextLines text(path);
  InputPolylines input;
  input.file = path;
  read_vertices(text, input);
  read_segments(text, input);
  if (!text.at_end()) read_holes(text, input);  // a missing hole section means no holes
  if (!text.at_end()) read_regions(text, input);
  if (!text.at_end()) {
    const DataLine line = text.peek();
    text.fail(line.number,
              "unexpected data after the last section: '" + std::string(line.text) + "'");
  }
  return input;
}

}  // namespace mixquad
