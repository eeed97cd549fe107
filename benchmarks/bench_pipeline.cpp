// Whole-pipeline throughput: elements per second and peak heap bytes per element, for -a and
// -s runs on a glyph, a country outline and a large synthetic case, and -a on the pie up to
// 3.7 million elements; with the checker's share of each run.
//   mixquad_bench [--benchmark_filter=...]      (see benchmarks/run_benchmarks.sh)
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>

#include "bench_inputs.hpp"
#include "mixquad/mixquad.hpp"

// Heap accounting: every allocation in this program goes through these, so the peak during a
// run is the memory the run needed (inputs excluded: they are read before the reset).
namespace {
std::atomic<std::size_t> g_current{0}, g_peak{0};
}  // namespace

void* operator new(std::size_t n) {
  void* p = std::malloc(n + 16);
  if (!p) throw std::bad_alloc();
  *static_cast<std::size_t*>(p) = n;
  const std::size_t now = g_current += n;
  std::size_t peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {}
  return static_cast<char*>(p) + 16;
}
void operator delete(void* p) noexcept {
  if (!p) return;
  char* base = static_cast<char*>(p) - 16;
  g_current -= *reinterpret_cast<std::size_t*>(base);
  std::free(base);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }

namespace {

void run_mesher(benchmark::State& state, const std::string& file, bool all) {
  mixquad::Options options;
  (all ? options.all_level : options.surface_level) = static_cast<int>(state.range(0));
  if (!std::filesystem::exists(file)) {
    state.SkipWithError(("missing input " + file).c_str());
    return;
  }
  const mixquad::Domain domain = mixquad::Domain::from_file(file, options);
  std::size_t cells = 0, peak = 0;
  double check_share = 0;
  for (auto _ : state) {
    const std::size_t base = g_current.load();
    g_peak = base;
    mixquad::MeshResult r = mixquad::generate_mesh(domain, options);
    cells = r.mesh.num_cells();
    peak = g_peak.load() - base;
    double check = 0;
    for (const mixquad::StageTime& t : r.stats.stages)
      if (t.stage == "check") check += t.seconds;
    check_share = check / r.stats.total_seconds();
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * cells));
  state.counters["elements"] = static_cast<double>(cells);
  // The checker's part of the run (issue 11 asks under 10 % at a million elements).
  state.counters["check_share"] = check_share;
  state.counters["bytes_per_element"] = cells ? static_cast<double>(peak) / static_cast<double>(cells) : 0.0;
}

void register_cases() {
  struct Case {
    const char* name;
    const char* file;
    bool all;
    int levels[3];
  };
  const Case cases[] = {
      {"glyph_A/all", "glyph_A_dejavusans.poly", true, {6, 8, 10}},
      {"glyph_A/surface", "glyph_A_dejavusans.poly", false, {6, 8, 10}},
      {"switzerland/all", "geo_switzerland_50m.poly", true, {6, 8, 10}},
      {"switzerland/surface", "geo_switzerland_50m.poly", false, {6, 8, 10}},
      {"noisy_circle_100k/surface", "syn_noisy_circle_100k.poly", false, {6, 8, 9}},
      {"pie/all", "classic_pie_mixedquadtree.poly", true, {8, 10, 11}},
  };
  for (const Case& c : cases) {
    const std::string file = input_path(c.file);
    const bool all = c.all;
    auto* b = benchmark::RegisterBenchmark(c.name, [file, all](benchmark::State& s) { run_mesher(s, file, all); });
    for (int level : c.levels) b->Arg(level);
    b->Unit(benchmark::kMillisecond)->UseRealTime();
  }
}

// Registered before main runs (static initialisation), so BENCHMARK_MAIN sees the cases.
const bool registered = (register_cases(), true);

}  // namespace

BENCHMARK_MAIN();
