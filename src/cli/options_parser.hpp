// Command-line parsing: mesher_roi's flags plus long options. Only this module reads argv.
#pragma once

#include <string>
#include <vector>

#include "mixquad/options.hpp"

namespace mixquad::cli {

struct Request {
  Options options;
  std::string input;        // -p / -d
  std::string output_base;  // -u (no extension)
  bool write_vtk = false;
  bool write_svg = false;
  bool quality = false;
  bool check = false;       // run the library checker on the result
  bool report = false;      // print the quality summary
  bool quiet = false;
  bool show_help = false;
  bool show_version = false;
  std::string help_text;
};

// A usage error: the message is one line; main prints it with a hint and exits 2.
struct UsageError {
  std::string message;
};

Request parse_command_line(int argc, const char* const* argv);

}  // namespace mixquad::cli
