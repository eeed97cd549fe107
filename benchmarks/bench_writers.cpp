// Writer throughput: megabytes per second for every mesh format, ASCII and binary, on one
// mesh of about a million elements (the pie at -a 10), written to /dev/shm where it exists so
// that the formatting is measured, not the disk.
//   mixquad_bench_writers [--benchmark_filter=...]      (MIXQUAD_BENCH=writers benchmarks/run_benchmarks.sh)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "bench_inputs.hpp"
#include "mixquad/mixquad.hpp"

namespace {

const mixquad::Mesh& benchmark_mesh() {
  static const mixquad::Mesh mesh = [] {
    mixquad::Options options;
    options.all_level = 10;
    const mixquad::Domain domain = mixquad::Domain::from_file(input_path("classic_pie_mixedquadtree.poly"), options);
    return mixquad::generate_mesh(domain, options).mesh;
  }();
  return mesh;
}

std::string target(const std::string& extension) {
  const std::filesystem::path folder =
      std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
  return (folder / ("mixquad_bench_" + std::to_string(::getpid()) + extension)).string();
}

void write_format(benchmark::State& state, mixquad::MeshFormat format, mixquad::Encoding encoding, bool quality) {
  if (!std::filesystem::exists(input_path("classic_pie_mixedquadtree.poly"))) {
    state.SkipWithError("missing input classic_pie_mixedquadtree.poly");
    return;
  }
  const mixquad::Mesh& mesh = benchmark_mesh();
  const mixquad::CellQualityData data = mixquad::compute_cell_quality(mesh);
  const std::string path = target(mixquad::format_extension(format));
  std::uintmax_t bytes = 0;
  for (auto _ : state) {
    mixquad::write_mesh(mesh, format, path, quality ? &data : nullptr, encoding);
    bytes = std::filesystem::file_size(path);
  }
  std::remove(path.c_str());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
  state.counters["elements"] = static_cast<double>(mesh.num_cells());
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}

void register_cases() {
  using mixquad::Encoding;
  using mixquad::MeshFormat;
  for (const MeshFormat f : mixquad::kMeshFormats) {
    const bool quality = mixquad::format_supports_quality(f);
    const std::string name = "ascii/" + mixquad::format_name(f) + (quality ? " -q" : "");
    benchmark::RegisterBenchmark(name.c_str(), [f, quality](benchmark::State& s) { write_format(s, f, Encoding::Ascii, quality); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    if (!mixquad::format_supports_binary(f)) continue;
    benchmark::RegisterBenchmark(("binary/" + mixquad::format_name(f) + " -q").c_str(),
                                 [f](benchmark::State& s) { write_format(s, f, Encoding::Binary, true); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
}

// Registered before main runs (static initialisation), so BENCHMARK_MAIN sees the cases.
const bool registered = (register_cases(), true);

}  // namespace

BENCHMARK_MAIN();
