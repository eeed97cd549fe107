// Helpers shared by the tests: domains drawn in code, paths to the data folders.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "mixquad/input.hpp"
#include "mixquad/io.hpp"

namespace mixquad::test {

// An input made of closed loops (vertices in order) and optional hole points.
inline InputPolylines make_input(const std::vector<std::vector<Point2>>& loops,
                                 const std::vector<Point2>& holes = {}) {
  InputPolylines in;
  in.file = "test.poly";
  in.index_base = 1;
  int line = 1;
  for (const auto& loop : loops) {
    const auto base = static_cast<std::uint32_t>(in.points.size());
    for (std::size_t i = 0; i < loop.size(); ++i) {
      in.points.push_back(loop[i]);
      in.point_line.push_back(line++);
    }
    for (std::size_t i = 0; i < loop.size(); ++i)
      in.segments.push_back(InputSegment{base + static_cast<std::uint32_t>(i),
                                         base + static_cast<std::uint32_t>((i + 1) % loop.size()), line++});
  }
  for (const Point2& h : holes) {
    in.holes.push_back(h);
    in.hole_line.push_back(line++);
  }
  assemble_loops(in);
  return in;
}

inline std::vector<Point2> square(double x0, double y0, double size, bool clockwise = false) {
  std::vector<Point2> s{{x0, y0}, {x0 + size, y0}, {x0 + size, y0 + size}, {x0, y0 + size}};
  if (clockwise) std::swap(s[1], s[3]);
  return s;
}

inline std::string source_dir() {
#ifdef MIXQUAD_SOURCE_DIR
  return MIXQUAD_SOURCE_DIR;
#else
  return ".";
#endif
}

// The shared corpus folder (../shared next to the checkout), or "" when absent.
inline std::string shared_dir() {
  if (const char* env = std::getenv("MIXQUAD_SHARED_DIR")) return env;
  const std::filesystem::path p = std::filesystem::path(source_dir()) / ".." / "shared";
  return std::filesystem::is_directory(p / "data") ? p.string() : std::string();
}

inline std::vector<std::string> files_in(const std::string& dir, const std::string& ext) {
  std::vector<std::string> out;
  if (dir.empty() || !std::filesystem::is_directory(dir)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ext) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

// A fixture with a fresh temporary folder per test, removed afterwards.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("mixquad_" + std::string(info->test_suite_name()) + "_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

}  // namespace mixquad::test
