// A mesh file being written: text and bytes gathered in a large block and handed to the
// atomic file in one write each time the block fills. Numbers are formatted by std::to_chars,
// with no stream, locale or sentry per value: this is what makes the writers fast.
#pragma once

#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>

#include "atomic_file.hpp"

namespace mixquad::detail {

class OutputFile {
 public:
  explicit OutputFile(std::string target);  // throws like AtomicFile
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  OutputFile& operator<<(std::string_view text) {
    block_.append(text);
    return spill_if_full();
  }
  OutputFile& operator<<(char c) {
    block_.push_back(c);
    return spill_if_full();
  }
  // 17 significant digits, exactly what printf's %.17g (and a stream at precision 17) prints:
  // every double reads back bit for bit.
  OutputFile& operator<<(double value);
  // Integers in decimal; unsigned char too (a level), not as a character.
  template <class Int, std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, char> &&
                                            !std::is_same_v<Int, bool>, int> = 0>
  OutputFile& operator<<(Int value) {
    char text[24];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    block_.append(text, static_cast<std::size_t>(end - text));
    return spill_if_full();
  }
  // Raw bytes (binary formats).
  void bytes(const void* data, std::size_t size);

  // Writes what is left, then flushes, closes and renames (AtomicFile::commit).
  void commit();

 private:
  static constexpr std::size_t kBlock = std::size_t{1} << 20;
  OutputFile& spill_if_full() {
    if (block_.size() >= kBlock) spill();
    return *this;
  }
  void spill();

  AtomicFile file_;
  std::string block_;
};

}  // namespace mixquad::detail
