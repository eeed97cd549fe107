// libFuzzer target for the whole pipeline on small inputs: the bytes are a .poly file; a
// valid domain of at most 200 vertices is meshed at a level taken from the first byte
// (-s 1..4, sometimes -a 1..2), and the mesh must pass the library checker. InputError is the
// only acceptable failure.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mixquad/mixquad.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::string path = "/tmp/mixquad_fuzz_pipeline_" + std::to_string(::getpid()) + ".poly";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data + 1, 1, size - 1, f);
  std::fclose(f);
  try {
    mixquad::Options options;
    options.surface_level = 1 + data[0] % 4;
    options.all_level = (data[0] >> 2) % 3;
    options.max_elements = 200000;
    mixquad::InputPolylines input = mixquad::read_input(path);
    if (input.points.size() <= 200) {
      const mixquad::Domain domain = mixquad::Domain::from_polylines(std::move(input), options);
      const mixquad::MeshResult result = mixquad::generate_mesh(domain, options);
      const mixquad::MeshCheckReport check = mixquad::check_fitted_mesh(result.mesh, domain);
      if (!check.valid()) {
        std::fprintf(stderr, "invalid mesh: %s\n", check.problems().c_str());
        std::abort();
      }
    }
  } catch (const mixquad::InputError&) {
  } catch (const mixquad::ResourceLimitError&) {
  }
  std::remove(path.c_str());
  return 0;
}
