// MixedQuadTree .mdl reader: "[Name, TYPE]" sections; only [Vertices, ...], [Edges, ...] and
// [Polyline, ...] matter, every other section (Name, Normals, ...) is skipped.
#include <cstdint>
#include <string>
#include <string_view>

#include "mixquad/io.hpp"
#include "text_lines.hpp"

namespace mixquad {
namespace {

using detail::DataLine;
using detail::TextLines;

bool is_section(const DataLine& line) { return line.text.front() == '['; }

// "[Vertices, ARRAY1<POINT3D>]" -> "Vertices".
std::string_view section_name(const TextLines& text, const DataLine& line) {
  if (line.text.back() != ']') {
    text.fail(line.number, "malformed section header '" + std::string(line.text) + "'");
  }
  std::string_view name = line.text.substr(1, line.text.find_first_of(",]") - 1);
  while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.remove_suffix(1);
  while (!name.empty() && (name.front() == ' ' || name.front() == '\t')) name.remove_prefix(1);
  return name;
}

// Reads the count line of a counted section and checks that the items are all there.
std::uint64_t take_count(TextLines& text, const DataLine& header, const char* what) {
  if (text.at_end() || is_section(text.peek())) {
    text.fail(header.number, "section " + std::string(header.text) + " has no count line");
  }
  const DataLine line = text.take();
  text.expect_fields(line, 1, "count line", std::string("<#") + what + ">");
  const std::uint64_t count = text.count(line, 0, what);
  text.expect_lines(line, count, what);
  return count;
}

// The next item of a counted section; a section header there means the count is too large.
DataLine take_item(TextLines& text, const DataLine& header, std::uint64_t i, std::uint64_t count,
                   const char* what) {
  const DataLine line = text.take();
  if (is_section(line)) {
    text.fail(header.number, "section " + std::string(header.text) + " declares " +
                                 std::to_string(count) + " " + what + " but has only " +
                                 std::to_string(i));
  }
  return line;
}

void read_vertices(TextLines& text, const DataLine& header, InputPolylines& input) {
  const std::uint64_t count = take_count(text, header, "vertices");
  double first_z = 0.0;
  for (std::uint64_t i = 0; i < count; ++i) {
    detail::add_planar_vertex(text, take_item(text, header, i, count, "vertices"), first_z, input);
  }
}

// Lines "a b -1": two 0-based vertex indices and a trailing value that is ignored.
void read_edges(TextLines& text, const DataLine& header, InputPolylines& input) {
  const std::uint64_t count = take_count(text, header, "edges");
  for (std::uint64_t i = 0; i < count; ++i) {
    const DataLine line = take_item(text, header, i, count, "edges");
    if (line.size != 2 && line.size != 3) text.fail_fields(line, "edge line", "<a> <b> -1");
    input.segments.push_back(
        {text.index(line, 0, "vertex index"), text.index(line, 1, "vertex index"), line.number});
  }
}

// "n v0 ... v(n-1) -1": one closed loop of n vertices.
void read_polyline_line(const TextLines& text, const DataLine& line, InputPolylines& input) {
  const std::uint64_t n = text.count(line, 0, "polyline vertices");
  // Written as a difference: n + 2 could overflow for a hostile n.
  if (n > line.size || (line.size - n != 1 && line.size - n != 2)) {
    text.fail_fields(line, "polyline line", "<n> <v0> ... <v(n-1)> -1");
  }
  if (n < 3) {
    text.fail(line.number,
              "polyline has " + std::to_string(n) + " vertices: a closed loop needs at least 3");
  }
  detail::add_closed_loop(text, line, 1, static_cast<std::size_t>(n), input);
}

// The reference files give no count line here (unlike [Edges]); a lone number is taken as
// one, otherwise every line up to the next section is a polyline.
void read_polylines(TextLines& text, const DataLine& header, InputPolylines& input) {
  if (!text.at_end() && !is_section(text.peek()) && text.peek().size == 1) {
    const std::uint64_t count = take_count(text, header, "polylines");
    for (std::uint64_t i = 0; i < count; ++i) {
      read_polyline_line(text, take_item(text, header, i, count, "polylines"), input);
    }
    return;
  }
  while (!text.at_end() && !is_section(text.peek())) read_polyline_line(text, text.take(), input);
}

void skip_section(TextLines& text) {
  while (!text.at_end() && !is_section(text.peek())) text.take();
}

}  // namespace

InputPolylines read_mdl(const std::string& path) {
  TextLines text(path);
  InputPolylines input;
  input.file = path;
  input.index_base = 0;
  int vertices_header = 0;  // line of the [Vertices] header, 0 before it
  while (!text.at_end()) {
    const DataLine header = text.take();
    if (!is_section(header)) {
      text.fail(header.number, "data outside a section: '" + std::string(header.text) + "'");
    }
    const std::string_view name = section_name(text, header);
    if (name == "Vertices") {
      if (vertices_header != 0) {
        text.fail(header.number, "second [Vertices] section (the first is on line " +
                                     std::to_string(vertices_header) + ")");
      }
      vertices_header = header.number;
      read_vertices(text, header, input);
    } else if (name == "Edges") {
      read_edges(text, header, input);
    } else if (name == "Polyline") {
      read_polylines(text, header, input);
    } else {
      skip_section(text);
    }
  }
  if (input.points.empty()) text.fail(0, "no [Vertices] section (or it is empty)");
  return input;
}

}  // namespace mixquad
