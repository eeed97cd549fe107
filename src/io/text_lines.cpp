#include "text_lines.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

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

// from_chars reports overflow and underflow alike. They differ in the decimal exponent of
// the first significant digit: 0 or more for an overflow. `number` is a valid decimal
// floating-point number without a '+' sign (from_chars has accepted its pattern).
bool overflows(std::string_view number) {
  const std::size_t e = std::min(number.find_first_of("eE"), number.size());
  long long magnitude = -1;  // exponent of the first significant digit of the mantissa
  bool significant = false;
  bool fraction = false;
  for (const char c : number.substr(0, e)) {
    if (c == '.') fraction = true;
    if (c < '0' || c > '9') continue;
    significant = significant || c != '0';
    if (significant && !fraction) ++magnitude;
    if (!significant && fraction) --magnitude;
  }
  std::string_view exponent = number.substr(std::min(e + 1, number.size()));
  if (!exponent.empty() && exponent.front() == '+') exponent.remove_prefix(1);
  long long value = 0;
  if (std::from_chars(exponent.data(), exponent.data() + exponent.size(), value).ec ==
      std::errc::result_out_of_range) {
    return exponent.front() != '-';  // an exponent beyond 2^63 decides alone
  }
  return magnitude + value >= 0;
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
    if (overflows(body)) {
      throw ParseError(std::string(what) + ": " + noun + " " + quoted(token) +
                       " overflows a double");
    }
    value = 0.0;  // an underflow: closer to 0 than any double can tell apart from it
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
      throw ParseError("negative number of " + std::string(what) + " (" + std::string(token) + ")");
    }
    throw ParseError("number of " + std::string(what) + ": expected a non-negative integer, got " +
                     quoted(token));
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
    throw ParseError(std::string(what) + ": expected a non-negative integer, got " + quoted(token));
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

// Closes a file descriptor on every path out, so that errno survives until it is reported.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

FileBytes::FileBytes(const std::string& path) {
  const auto fail = [&](const char* what, int error) {
    throw InputError(path, 0, std::string(what) + ": " + std::strerror(error));
  };
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  struct stat status {};
  if (file.fd < 0 || ::fstat(file.fd, &status) != 0) fail("cannot open file", errno);
  if (S_ISDIR(status.st_mode)) fail("cannot read file", EISDIR);
  if (S_ISREG(status.st_mode) && status.st_size > 0) {
    size_ = static_cast<std::size_t>(status.st_size);
    void* map = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, file.fd, 0);
    if (map != MAP_FAILED) map_ = map;
  }
  if (map_) return;
  // Pipes, special files, or a failed mmap: read.
  char buffer[1 << 16];
  ssize_t got = 0;
  while ((got = ::read(file.fd, buffer, sizeof buffer)) != 0) {
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) fail("cannot read file", errno);
    copy_.append(buffer, static_cast<std::size_t>(got));
  }
  size_ = copy_.size();
}

FileBytes::~FileBytes() {
  if (map_) ::munmap(map_, size_);
}

std::string_view FileBytes::view() const {
  return map_ ? std::string_view(static_cast<const char*>(map_), size_) : std::string_view(copy_);
}

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

}  // namespace

TextLines::TextLines(std::string path)
    : path_(std::move(path)), bytes_(path_), content_(bytes_.view()) {
  if (content_.empty()) fail(0, "empty file");
  if (const void* nul = std::memchr(content_.data(), '\0', content_.size())) {
    const auto offset = static_cast<const char*>(nul) - content_.data();
    fail(0, "binary data (NUL byte at offset " + std::to_string(offset) + ")");
  }
  cursor_.next = content_.data();
  if (content_.substr(0, 3) == "\xEF\xBB\xBF") cursor_.next += 3;  // UTF-8 byte order mark
  remaining_ = count_data_lines();
  if (remaining_ == 0) {
    const bool comments = content_.find('#') != std::string_view::npos;
    fail(0, comments ? "no data (only comments)" : "no data (only blank lines)");
  }
}

std::size_t TextLines::count_data_lines() const {
  std::size_t count = 0;
  Cursor cursor = cursor_;
  while (!advance(cursor).empty()) ++count;
  return count;
}

// Lines end at LF, CRLF or CR; '#' starts a comment; blank lines are skipped. Returns an
// empty view at the end of the file.
std::string_view TextLines::advance(Cursor& cursor) const {
  const char* const end = content_.data() + content_.size();
  const char* p = cursor.next;
  while (p < end) {
    const char* line_end = p;
    while (line_end < end && *line_end != '\n' && *line_end != '\r') ++line_end;
    const char* next = line_end;
    if (next < end && *next == '\r') ++next;
    if (next < end && *next == '\n') ++next;
    ++cursor.line;
    const void* hash = std::memchr(p, '#', static_cast<std::size_t>(line_end - p));
    const char* data_end = hash ? static_cast<const char*>(hash) : line_end;
    while (p < data_end && is_blank(*p)) ++p;
    while (data_end > p && is_blank(data_end[-1])) --data_end;
    if (p < data_end) {
      cursor.next = next;
      return {p, static_cast<std::size_t>(data_end - p)};
    }
    p = next;
  }
  cursor.next = end;
  return {};
}

DataLine TextLines::peek() const {
  Cursor cursor = cursor_;
  const std::string_view text = advance(cursor);
  return tokenize(text, cursor.line);
}

DataLine TextLines::take() {
  --remaining_;
  const std::string_view text = advance(cursor_);
  return tokenize(text, cursor_.line);
}

// Splits a data line (no leading or trailing blank) at runs of blanks.
DataLine TextLines::tokenize(std::string_view text, int number) {
  DataLine line;
  line.number = number;
  line.text = text;
  const char* p = text.data();
  const char* const end = p + text.size();
  while (p < end) {
    while (is_blank(*p)) ++p;  // the text ends with a non-blank, so this stops in range
    const char* start = p;
    while (p < end && !is_blank(*p)) ++p;
    const std::string_view token(start, static_cast<std::size_t>(p - start));
    if (line.size < DataLine::kInline) {
      line.inline_[line.size] = token;
    } else {
      if (line.size == DataLine::kInline) line.heap_.assign(line.inline_, line.inline_ + line.size);
      line.heap_.push_back(token);
    }
    ++line.size;
  }
  return line;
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

void add_closed_loop(const TextLines& text, const DataLine& line, std::size_t first, std::size_t n,
                     InputPolylines& input) {
  const std::uint32_t v0 = text.index(line, first, "vertex index");
  std::uint32_t a = v0;
  for (std::size_t k = 1; k <= n; ++k) {
    const std::uint32_t b = k < n ? text.index(line, first + k, "vertex index") : v0;
    input.segments.push_back({a, b, line.number});
    a = b;
  }
}

}  // namespace mixquad::detail
