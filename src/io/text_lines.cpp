#include "text_lines.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>

#include <sys/stat.h>

#include "mixquad/input.hpp"

namespace mixquad::detail {
namespace {

std::string quoted(std::string_view token) { return "'" + std::string(token) + "'"; }

// Parses the whole token as T with std::from_chars (locale-independent, no allocation).
template <class T>
std::errc parse_whole(std::string_view token, T& value) {
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if (ptr != end) return std::errc::invalid_argument;
  return ec;
}

double parse_floating(std::string_view token, const char* what, const char* noun) {
  // from_chars rejects a leading '+', which some writers emit ("+7.0" in .mdl files).
  const bool plus = !token.empty() && token.front() == '+';
  const std::string_view body = plus ? token.substr(1) : token;
  const auto not_a_number = [&] {
    return ParseError(std::string(what) + ": expected a number, got " + quoted(token));
  };
  if (body.empty() || (plus && body.front() == '-')) throw not_a_number();
  double value = 0.0;
  const std::errc ec = parse_whole(body, value);
  if (ec == std::errc::invalid_argument) throw not_a_number();
  if (ec == std::errc::result_out_of_range) {
    // from_chars reports overflow and underflow alike and leaves `value` alone; the pattern
    // is already known to be a plain decimal number, so strtod only tells the two apart.
    value = std::strtod(std::string(body).c_str(), nullptr);
    if (std::isinf(value)) {
      throw ParseError(std::string(what) + ": " + noun + " " + quoted(token) +
                       " overflows a double");
    }
  }
  if (!std::isfinite(value)) {
    throw ParseError(std::string(what) + ": non-finite " + noun + " " + quoted(token));
  }
  return value;
}

}  // namespace

double parse_coordinate(std::string_view token, const char* what) {
  return parse_floating(token, what, "coordinate");
}

double parse_real(std::string_view token, const char* what) {
  return parse_floating(token, what, "value");
}

std::uint64_t parse_count(std::string_view token, const char* what) {
  std::uint64_t value = 0;
  const std::errc ec = parse_whole(token, value);
  if (ec == std::errc::result_out_of_range) {
    throw ParseError("number of " + std::string(what) + " " + quoted(token) + " is too large");
  }
  if (ec != std::errc{}) {
    std::int64_t negative = 0;
    if (parse_whole(token, negative) == std::errc{} && negative < 0) {
      throw ParseError("negative number of " + std::string(what) + " (" + std::string(token) +
                       ")");
    }
    throw ParseError("number of " + std::string(what) +
                     ": expected a non-negative integer, got " + quoted(token));
  }
  return value;
}

std::uint32_t parse_index(std::string_view token, const char* what) {
  std::uint64_t value = 0;
  const std::errc ec = parse_whole(token, value);
  if (ec == std::errc::result_out_of_range || value > std::numeric_limits<std::uint32_t>::max()) {
    throw ParseError(std::string(what) + " " + quoted(token) + " is too large (at most " +
                     std::to_string(std::numeric_limits<std::uint32_t>::max()) + ")");
  }
  if (ec != std::errc{}) {
    throw ParseError(std::string(what) + ": expected a non-negative integer, got " +
                     quoted(token));
  }
  return static_cast<std::uint32_t>(value);
}

std::int64_t parse_integer(std::string_view token, const char* what) {
  std::int64_t value = 0;
  const std::errc ec = parse_whole(token, value);
  if (ec == std::errc::result_out_of_range) {
    throw ParseError(std::string(what) + " " + quoted(token) + " is out of range");
  }
  if (ec != std::errc{}) {
    throw ParseError(std::string(what) + ": expected an integer, got " + quoted(token));
  }
  return value;
}

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

std::string read_whole_file(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw InputError(path, 0, std::string("cannot open file: ") + std::strerror(errno));
  std::string content;
  struct stat status {};
  if (::fstat(::fileno(file.get()), &status) == 0 && status.st_size > 0) {
    content.reserve(static_cast<std::size_t>(status.st_size));
  }
  char buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) content.append(buffer, got);
  // A directory opens fine on Linux and fails on the first read (EISDIR).
  if (std::ferror(file.get())) {
    throw InputError(path, 0, std::string("cannot read file: ") + std::strerror(errno));
  }
  return content;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

}  // namespace

TextLines::TextLines(std::string path) : path_(std::move(path)), content_(read_whole_file(path_)) {
  if (content_.empty()) fail(0, "empty file");
  if (const void* nul = std::memchr(content_.data(), '\0', content_.size())) {
    const auto offset = static_cast<const char*>(nul) - content_.data();
    fail(0, "binary data (NUL byte at offset " + std::to_string(offset) + ")");
  }
  std::string_view text(content_);
  const std::string_view bom = "\xEF\xBB\xBF";
  if (text.substr(0, bom.size()) == bom) text.remove_prefix(bom.size());
  split(text);
  if (lines_.empty()) {
    const bool comments = content_.find('#') != std::string::npos;
    fail(0, comments ? "no data (only comments)" : "no data (only blank lines)");
  }
}

// Splits at LF, CRLF or CR, drops '#' comments and blank lines, and calls sink.token(t)
// for each token and sink.line(number) at the end of each data line.
template <class Sink>
void TextLines::scan(std::string_view text, Sink& sink) {
  int number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find_first_of("\r\n", pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    ++number;
    pos = end;
    if (pos < text.size() && text[pos] == '\r') ++pos;
    if (pos < text.size() && text[pos] == '\n') ++pos;
    line = line.substr(0, line.find('#'));
    bool data = false;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_blank(line[i])) ++i;
      const std::size_t start = i;
      while (i < line.size() && !is_blank(line[i])) ++i;
      if (i > start) {
        sink.token(line.substr(start, i - start));
        data = true;
      }
    }
    if (data) sink.line(number);
  }
}

// Two passes, counting then storing, so that both arrays are allocated once at their exact
// size: on a 100000-vertex file, growing them costs more than the parsing itself.
void TextLines::split(std::string_view text) {
  struct Counter {
    std::size_t tokens = 0, lines = 0;
    void token(std::string_view) { ++tokens; }
    void line(int) { ++lines; }
  } counter;
  scan(text, counter);
  tokens_.reserve(counter.tokens);
  lines_.reserve(counter.lines);
  struct Store {
    TextLines& self;
    std::size_t first = 0;
    void token(std::string_view t) { self.tokens_.push_back(t); }
    void line(int number) {
      DataLine data;
      data.tokens = self.tokens_.data() + first;  // stable: reserved above
      data.size = static_cast<std::uint32_t>(self.tokens_.size() - first);
      data.number = number;
      self.lines_.push_back(data);
      first = self.tokens_.size();
    }
  } store{*this};
  scan(text, store);
}

void TextLines::fail(int line, const std::string& message) const {
  throw InputError(path_, line, message);
}

void TextLines::fail_fields(const DataLine& line, const char* what,
                            const std::string& layout) const {
  fail(line.number, std::string(what) + " has " + std::to_string(line.size) +
                        " fields, expected '" + layout + "'");
}

double TextLines::coordinate(const DataLine& line, std::size_t k, const char* what) const {
  try {
    return parse_coordinate(line[k], what);
  } catch (const ParseError& e) {
    fail(line.number, e.what());
  }
}

double TextLines::real(const DataLine& line, std::size_t k, const char* what) const {
  try {
    return parse_real(line[k], what);
  } catch (const ParseError& e) {
    fail(line.number, e.what());
  }
}

std::uint64_t TextLines::count(const DataLine& line, std::size_t k, const char* what) const {
  try {
    return parse_count(line[k], what);
  } catch (const ParseError& e) {
    fail(line.number, e.what());
  }
}

std::uint32_t TextLines::index(const DataLine& line, std::size_t k, const char* what) const {
  try {
    return parse_index(line[k], what);
  } catch (const ParseError& e) {
    fail(line.number, e.what());
  }
}

std::int64_t TextLines::integer(const DataLine& line, std::size_t k, const char* what) const {
  try {
    return parse_integer(line[k], what);
  } catch (const ParseError& e) {
    fail(line.number, e.what());
  }
}

void TextLines::expect_lines(const DataLine& header, std::uint64_t count, const char* what) const {
  if (count <= remaining()) return;
  fail(header.number, "declares " + std::to_string(count) + " " + what + " but only " +
                          std::to_string(remaining()) + " data lines follow (truncated?)");
}

void add_planar_vertex(const TextLines& text, const DataLine& line, double& first_z,
                       InputPolylines& input) {
  text.expect_fields(line, 3, "vertex line", "<x> <y> <z>");
  const Point2 p{text.coordinate(line, 0, "x"), text.coordinate(line, 1, "y")};
  const double z = text.coordinate(line, 2, "z");
  if (input.points.empty()) {
    first_z = z;
  } else if (z != first_z) {
    const auto i = static_cast<std::uint32_t>(input.points.size());
    text.fail(line.number, input.vertex_name(i) +
                               ": z differs from the first vertex's z: the input must be planar");
  }
  input.points.push_back(p);
  input.point_line.push_back(line.number);
}

void add_closed_loop(const TextLines& text, const DataLine& line, std::size_t first,
                     std::size_t n, InputPolylines& input) {
  const std::uint32_t v0 = text.index(line, first, "vertex index");
  std::uint32_t a = v0;
  for (std::size_t k = 1; k <= n; ++k) {
    const std::uint32_t b = k < n ? text.index(line, first + k, "vertex index") : v0;
    input.segments.push_back({a, b, line.number});
    a = b;
  }
}

}  // namespace mixquad::detail
