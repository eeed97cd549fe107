#include <string>

#include "mixquad/input.hpp"

namespace mixquad {
namespace {

std::string located(const std::string& file, int line, const std::string& message) {
  if (line == 0) return file + ": " + message;
  return file + ":" + std::to_string(line) + ": " + message;
}

}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& message)
    : std::runtime_error(located(file, line, message)),
      file_(file),
      line_(line),
      message_(message) {}

std::string InputPolylines::vertex_name(std::uint32_t i) const {
  // Readers store "file number - index_base" modulo 2^32, so a 0 in a 1-based file becomes
  // 2^32-1 (always out of range); adding the base back modulo 2^32 names it "vertex 0".
  return "vertex " +
         std::to_string(static_cast<std::uint32_t>(i + static_cast<std::uint32_t>(index_base)));
}

}  // namespace mixquad
