// Command-line parsing: mesher_roi's flags plus long options. Only this module reads argv.
#pragma once

#include <string>
#include <vector>

#include "mixquad/options.hpp"
#include "mixquad/writers.hpp"

namespace mixquad::cli {

struct LeveledFile {
  std::string path;
  int level = 0;
};

struct Request {
  Options options;
  std::string input;        // -p / -d
  std::string output_base;  // -u (no extension)
  std::vector<MeshFormat> formats;  // mesh files to write (NAME + the format's extension)
  bool write_svg = false;
  bool quality = false;
  bool binary = false;      // --binary: VTK and VTU files with binary data
  bool report = false;      // print the quality summary
  bool stats = false;       // print seconds and peak memory per stage
  std::string report_json;  // --report-json FILE ("" for none)
  bool quiet = false;
  bool write_oct = true;    // NAME.oct, unless --no-oct
  // Refinement inputs, read by the run (their errors name the file).
  std::string block_file;   // -b
  std::vector<LeveledFile> region_files;   // -r
  std::vector<LeveledFile> drawing_files;  // -w
  std::vector<std::string> constraint_files;  // --constraint
  std::string oct_file;     // -c
  std::string list_file;    // -l
  bool show_help = false;
  bool show_version = false;
  std::string help_text;
};

// A usage error: the message is one line; main prints it with a hint and exits 2.
struct UsageError {
  std::string message;
};

Request parse_command_line(int argc, const char* const* argv);

// Whether NAME (without its dashes) is one of the long options, e.g. "surface", "no-smooth".
bool is_long_option(const std::string& name);

// The request's options with the constraint files it names (--constraint) read in, for the
// Domain; their errors are InputErrors naming the file.
Options load_domain_options(const Request& request);

// The request's meshing options with the refinement files it names (-b, -r, -w, -c, -l) read
// in; their errors are InputErrors naming the file.
Options load_meshing_options(const Request& request);

}  // namespace mixquad::cli
