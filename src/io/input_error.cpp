#include <algorithm>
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

namespace {

const ConstraintSource& source_of(const std::vector<ConstraintSource>& sources, std::uint32_t i) {
  const auto after = std::upper_bound(sources.begin(), sources.end(), i,
                                      [](std::uint32_t v, const ConstraintSource& c) { return v < c.first; });
  return *(after - 1);
}

}  // namespace

const std::string& InputPolylines::constraint_file(std::uint32_t v) const {
  return is_constraint_point(v) ? source_of(constraint_sources, v).file : file;
}

std::string InputPolylines::vertex_name(std::uint32_t i) const {
  if (is_constraint_point(i)) {
    const ConstraintSource& source = source_of(constraint_sources, i);
    const std::uint32_t number = constraint_point_number[i - constraint_sources.front().first];
    return "vertex " + std::to_string(std::uint64_t{number} + static_cast<std::uint64_t>(source.index_base)) + " of " +
           source.file;
  }
  if (!rings.empty()) {
    const auto after = std::upper_bound(rings.begin(), rings.end(), i,
                                        [](std::uint32_t v, const NamedRing& r) { return v < r.first; });
    if (after != rings.begin()) {
      const NamedRing& ring = *(after - 1);
      return ring.name + ", point " + std::to_string(std::uint64_t{i} - ring.first + ring.number);
    }
  }
  // Readers store "file number - index_base" modulo 2^32, so a 0 in a 1-based file becomes
  // 2^32-1 (always out of range); adding the base back modulo 2^32 names it "vertex 0".
  return "vertex " +
         std::to_string(static_cast<std::uint32_t>(i + static_cast<std::uint32_t>(index_base)));
}

std::string InputPolylines::vertex_pair_name(std::uint32_t a, std::uint32_t b) const {
  if (!rings.empty() || is_constraint_point(a) || is_constraint_point(b)) return vertex_name(a) + " and " + vertex_name(b);
  const auto base = static_cast<std::uint32_t>(index_base);
  return "vertices " + std::to_string(static_cast<std::uint32_t>(a + base)) + " and " +
         std::to_string(static_cast<std::uint32_t>(b + base));
}

}  // namespace mixquad
