// OFF reader: "OFF", counts "<#vertices> <#faces> <#edges>" (on the OFF line or the next),
// vertex lines "x y z" with one z for all, face lines "k v0 ... v(k-1)", each face a closed
// polyline.
#include <cstdint>
#include <string>

#include "mixquad/io.hpp"
#include "text_lines.hpp"

namespace mixquad {
namespace {

using detail::DataLine;
using detail::TextLines;

constexpr const char* kCountsLayout = "<#vertices> <#faces> <#edges>";

// Returns the line holding the counts: the OFF line itself or the one after it.
DataLine take_counts(TextLines& text) {
  const DataLine header = text.take();
  if (header[0] != "OFF") {
    text.fail(header.number, "expected the 'OFF' header, got '" + std::string(header[0]) + "'");
  }
  if (header.size > 1) {
    text.expect_fields(header, 4, "OFF header", "OFF " + std::string(kCountsLayout));
    return header;
  }
  if (text.at_end()) text.fail(header.number, "the file ends after 'OFF': no counts line");
  const DataLine counts = text.take();
  text.expect_fields(counts, 3, "counts line", kCountsLayout);
  return counts;
}

// Up to 4 colour components may follow the indices of a face; they are ignored.
void read_face(const TextLines& text, const DataLine& line, InputPolylines& input) {
  const std::uint64_t k = text.count(line, 0, "face vertices");
  // Written as a difference: k + 1 could overflow for a hostile k.
  if (k >= line.size || line.size - 1 - k > 4) {
    text.fail_fields(line, "face line", "<k> <v0> ... <v(k-1)> [colour]");
  }
  if (k < 3) {
    text.fail(line.number,
              "face has " + std::to_string(k) + " vertices: a closed loop needs at least 3");
  }
  detail::add_closed_loop(text, line, 1, static_cast<std::size_t>(k), input);
}

}  // namespace

InputPolylines read_off(const std::string& path) {
  TextLines text(path);
  InputPolylines input;
  input.file = path;
  input.index_base = 0;
  const DataLine counts = take_counts(text);
  const std::size_t first = counts.size - 3;  // counts follow "OFF" when on its line
  const std::uint64_t vertices = text.count(counts, first, "vertices");
  const std::uint64_t faces = text.count(counts, first + 1, "faces");
  text.count(counts, first + 2, "edges");  // unused, but must be a count
  text.expect_lines(counts, vertices, "vertices");
  double first_z = 0.0;
  for (std::uint64_t i = 0; i < vertices; ++i) {
    detail::add_planar_vertex(text, text.take(), first_z, input);
  }
  text.expect_lines(counts, faces, "faces");
  for (std::uint64_t i = 0; i < faces; ++i) read_face(text, text.take(), input);
  if (!text.at_end()) {
    const DataLine line = text.peek();
    text.fail(line.number, "unexpected data after the faces: '" + std::string(line.text) + "'");
  }
  return input;
}

}  // namespace mixquad
