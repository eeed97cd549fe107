#include "output_file.hpp"

#include <ostream>
#include <system_error>

namespace mixquad::detail {

OutputFile::OutputFile(std::string target) : file_(std::move(target)) { block_.reserve(kBlock + 256); }

OutputFile& OutputFile::operator<<(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 17);
  block_.append(text, static_cast<std::size_t>(result.ptr - text));
  return spill_if_full();
}

void OutputFile::bytes(const void* data, std::size_t size) {
  if (block_.size() + size > kBlock) spill();
  if (size >= kBlock) {
    file_.stream().write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    return;
  }
  block_.append(static_cast<const char*>(data), size);
}

void OutputFile::spill() {
  file_.stream().write(block_.data(), static_cast<std::streamsize>(block_.size()));
  block_.clear();
}

void OutputFile::commit() {
  spill();
  file_.commit();
}

}  // namespace mixquad::detail
