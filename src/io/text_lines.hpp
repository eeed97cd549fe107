// Shared tokenizer for the line-oriented input formats (.poly, .mdl, .off).
//
// The whole file is in memory and its data lines (comments and blank lines dropped) are
// counted up front, so a reader can always tell how many remain: a declared count is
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

// The bytes of a file: mapped when it is a regular file (no copy, and on some systems far
// fewer page faults than reading into fresh memory), read otherwise (pipes, special files).
// Inputs are not expected to be truncated by another process while they are read, which a
// mapping would not survive.
class FileBytes {
 public:
  explicit FileBytes(const std::string& path);  // throws InputError "cannot open file: ..."
  ~FileBytes();
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  std::string_view view() const;

 private:
  void* map_ = nullptr;
  std::size_t size_ = 0;
  std::string copy_;  // the bytes when not mapped
};

// One non-empty line after comment stripping, split at blanks (spaces, tabs).
class DataLine {
 public:
  int number = 0;         // 1-based line number in the file
  std::size_t size = 0;   // number of tokens, at least 1
  std::string_view text;  // the line without its comment and surrounding blanks

  std::string_view operator[](std::size_t k) const {
    return size <= kInline ? inline_[k] : heap_[k];
  }

 private:
  friend class TextLines;
  // Most lines have a few tokens: those need no allocation.
  static constexpr std::size_t kInline = 8;
  std::string_view inline_[kInline];
  std::vector<std::string_view> heap_;  // every token, when there are more than kInline
};

// The data lines of one file, consumed front to back by a reader. Nothing is stored per
// line: a first pass counts the data lines (for remaining()), and each line is found and
// tokenized again when it is taken. On a 100000-vertex file, storing every line or token
// costs more in memory traffic than the parsing itself.
class TextLines {
 public:
  // Throws InputError: "cannot open file", "empty file", "binary data (NUL byte at offset N)",
  // "no data (only comments)".
  explicit TextLines(std::string path);
  TextLines(const TextLines&) = delete;
  TextLines& operator=(const TextLines&) = delete;

  const std::string& path() const { return path_; }
  bool at_end() const { return remaining_ == 0; }
  std::size_t remaining() const { return remaining_; }
  DataLine peek() const;
  DataLine take();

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
  // "declares 10 vertices but only 7 data lines follow (truncated?)". Once it has passed,
  // `count` is bounded by the file's size and may be used to reserve memory.
  void expect_lines(const DataLine& header, std::uint64_t count, const char* what) const;

 private:
  // Where the search for the next data line resumes.
  struct Cursor {
    const char* next = nullptr;
    int line = 0;  // number of the last line passed
  };
  // Moves past the next data line and returns its text; an empty view at the end.
  std::string_view advance(Cursor& cursor) const;
  std::size_t count_data_lines() const;
  static DataLine tokenize(std::string_view text, int number);

  std::string path_;
  FileBytes bytes_;
  std::string_view content_;
  Cursor cursor_;
  std::size_t remaining_ = 0;
};

// Helpers for the formats with 3D points and closed polylines (.mdl, .off).

// Appends the point of an "x y z" line. Every z must equal the first vertex's z (exactly:
// a planar input written by a program repeats one value), which is kept in `first_z`.
void add_planar_vertex(const TextLines& text, const DataLine& line, double& first_z,
                       InputPolylines& input);
// Appends the segments v0-v1, ..., v(n-1)-v0 of the closed loop whose 0-based vertex
// indices are tokens first .. first+n-1 of the line.
void add_closed_loop(const TextLines& text, const DataLine& line, std::size_t first, std::size_t n,
                     InputPolylines& input);

}  // namespace mixquad::detail
