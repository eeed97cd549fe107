// Where the benchmarks find their inputs: data/ first, then the shared corpus beside the
// checkout (MIXQUAD_SOURCE_DIR is the source tree, set by benchmarks/CMakeLists.txt).
#pragma once

#include <filesystem>
#include <string>

inline std::string input_path(const std::string& name) {
  const std::filesystem::path bundled = std::filesystem::path(MIXQUAD_SOURCE_DIR) / "data" / name;
  if (std::filesystem::exists(bundled)) return bundled.string();
  return (std::filesystem::path(MIXQUAD_SOURCE_DIR) / ".." / "shared" / "data" / "corpus" / name).string();
}
