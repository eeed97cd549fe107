// Shared tokenizer for the line-oriented input formats (.poly, .mdl, .off).
//
// The whole file is read at once and split into data lines (comments and blank lines
// dropped), so a reader can always tell how many data lines remain: a declared count is
// checked against that before anything is sized from it, which makes truncated files and
// absurd counts (10^13 vertices) fail fast and without allocating.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "mixquad/input.hpp"

namespace mixquad::detail {

// A malformed token; the message has no file or line (TextLines adds them).
class ParseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Strict, locale-independent number parsing; `what` names the field in messages.
// A finite double; rejects decimal commas, nan/inf, overflow and trailing junk.
double parse_coordinate(std::string_view token, const char* what);
// As parse_coordinate, for values that are not coordinates (attributes, areas).
double parse_real(std::string_view token, const char* what);
// A declared count ("negative number of vertices (-4)"); may exceed 2^32, so that the
// caller can compare it with the data lines present and report truncation.
std::uint64_t parse_count(std::string_view token, const char* what);
// A non-negative index that fits in 32 bits.
std::uint32_t parse_index(std::string_view token, const char* what);
// Any signed integer (boundary markers).
std::int64_t parse_integer(std::string_view token, const char* what);

// One non-empty line after comment stripping (16 bytes: a large file has many).
struct DataLine {
  const std::string_view* tokens = nullptr;
  std::uint32_t size = 0;  // number of tokens, at least 1
  int number = 0;          // 1-based line number in the file
  std::string_view operator[](std::size_t k) const { return tokens[k]; }
  // The line without its comment and surrounding blanks.
  std::string_view text() const {
    const char* end = tokens[size - 1].data() + tokens[size - 1].size();
    return {tokens[0].data(), static_cast<std::size_t>(end - tokens[0].data())};
  }
};

// The data lines of one file, consumed front to back by a reader.
class TextLines {
 public:
  // Throws InputError: "cannot open file", "empty file", "binary data (NUL byte at offset N)".
  explicit TextLines(std::string path);
  TextLines(const TextLines&) = delete;
  TextLines& operator=(const TextLines&) = delete;

  const std::string& path() const { return path_; }
  bool at_end() const { return next_ == lines_.size(); }
  std::size_t remaining() const { return lines_.size() - next_; }
  const DataLine& peek() const { return lines_[next_]; }
  const DataLine& take() { return lines_[next_++]; }

  [[noreturn]] void fail(int line, const std::string& message) const;
  // "<what> has 8 fields, expected '<layout>'".
  [[noreturn]] void fail_fields(const DataLine& line, const char* what,
                                const std::string& layout) const;
  void expect_fields(const DataLine& line, std::uint64_t expected, const char* what,
                     const std::string& layout) const {
    if (line.size != expected) fail_fields(line, what, layout);
  }

  // The parse_* helpers applied to token k of a line, failing with the line's number.
  double coordinate(const DataLine& line, std::size_t k, const char* what) const;
  double real(const DataLine& line, std::size_t k, const char* what) const;
  std::uint64_t count(const DataLine& line, std::size_t k, const char* what) const;
  std::uint32_t index(const DataLine& line, std::size_t k, const char* what) const;
  std::int64_t integer(const DataLine& line, std::size_t k, const char* what) const;

  // Fails at `header` unless `count` data lines remain:
  // "declares 10 vertices but only 7 data lines follow (truncated?)".
  void expect_lines(const DataLine& header, std::uint64_t count, const char* what) const;

 private:
  template <class Sink>
  static void scan(std::string_view text, Sink& sink);
  void split(std::string_view text);

  std::string path_;
  std::string content_;
  std::vector<std::string_view> tokens_;
  std::vector<DataLine> lines_;
  std::size_t next_ = 0;
};

// Helpers for the formats with 3D points and closed polylines (.mdl, .off).

// Appends the point of an "x y z" line. Every z must equal the first vertex's z (exactly:
// a planar input written by a program repeats one value), which is kept in `first_z`.
void add_planar_vertex(const TextLines& text, const DataLine& line, double& first_z,
                       InputPolylines& input);
// Appends the segments v0-v1, ..., v(n-1)-v0 of the closed loop whose 0-based vertex
// indices are tokens first .. first+n-1 of the line.
void add_closed_loop(const TextLines& text, const DataLine& line, std::size_t first,
                     std::size_t n, InputPolylines& input);

}  // namespace mixquad::detail
