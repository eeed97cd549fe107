// libFuzzer target for one reader, chosen at compile time by MIXQUAD_FUZZ_EXTENSION
// ("poly", "mdl", "off", "geojson", "wkt", "reg", "oct" or "txt" for element lists). The input bytes become a
// file with that extension; the reader must either return or throw InputError. Anything else
// (another exception, a crash, a hang, a leak, a sanitizer report) is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "mixquad/io.hpp"
#include "mixquad/refinement_files.hpp"

namespace {

std::string temp_path() {
  return "/tmp/mixquad_fuzz_" + std::to_string(::getpid()) + "." MIXQUAD_FUZZ_EXTENSION;
}

void read(const std::string& path) {
  const std::string ext = MIXQUAD_FUZZ_EXTENSION;
  if (ext == "reg") {
    mixquad::read_block_file(path);
  } else if (ext == "oct") {
    mixquad::read_quadtree_file(path);
  } else if (ext == "txt") {
    mixquad::read_element_list(path, 1000);
  } else {
    mixquad::InputPolylines input = mixquad::read_input(path);
    mixquad::assemble_loops(input);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = temp_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    read(path);
  } catch (const mixquad::InputError&) {
  }
  std::remove(path.c_str());
  return 0;
}
