// The readers' test fixture: inline files in a temporary folder, read and assembled, or
// expected to fail at a line with a phrase.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "../test_support.hpp"
#include "mixquad/io.hpp"

namespace mixquad::test {

class Readers : public mixquad::test::TempDirTest {
 protected:

  std::string write(const std::string& name, const std::string& content) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }

  // read_input + assemble_loops of an inline file.
  mixquad::InputPolylines load(const std::string& name, const std::string& content) {
    mixquad::InputPolylines input = mixquad::read_input(write(name, content));
    mixquad::assemble_loops(input);
    return input;
  }

  // The file must be rejected at `line` with a message containing `phrase`.
  void expect_error(const std::string& name, const std::string& content, int line,
                    const std::string& phrase) {
    const std::string path = write(name, content);
    try {
      mixquad::InputPolylines input = mixquad::read_input(path);
      mixquad::assemble_loops(input);
      ADD_FAILURE() << name << ": accepted, expected an error containing '" << phrase << "'";
    } catch (const mixquad::InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.line(), line) << what;
      EXPECT_NE(what.find(phrase), std::string::npos) << what;
      const std::string prefix = path + (line ? ":" + std::to_string(line) : std::string()) + ": ";
      EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
};

}  // namespace mixquad::test
