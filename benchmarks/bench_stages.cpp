// Per-stage times of the pipeline for each geometry kernel: the exact vs. fast predicates
// comparison. Cases are named KERNEL/INPUT/LEVELS; each reports its stages as counters (seconds
// per run, so the repetitions' median is the median stage time), its real time is the whole
// run: domain build, meshing, writing.
//   stages      domain (read, validate, AABB tree), root grid (classify the root cells),
//               refine (split, classifying each child), balance, conform (closure), fit
//               boundary, smooth, write (legacy VTK)
//   check       a separate case: the checker (check_fitted_mesh) alone on the case's mesh, made
//               once (issue 11 asks it under a tenth of the meshing time)
//   classify    a separate case: classify the final quadtree's leaves from scratch, as
//               re-meshing from NAME.oct does (the point-in-domain and segment/box predicates)
//   mixquad_bench_stages [--benchmark_filter=...]      (see benchmarks/kernel_table.py)
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench_inputs.hpp"
#include "mixquad/mixquad.hpp"
#include "quadtree/subdivide.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

struct Case {
  std::string input;  // file name under data/ or the shared corpus
  int all_level, surface_level;
};

struct KernelName {
  mixquad::Kernel kernel;
  const char* name;
};

std::string levels_label(const Case& c) {
  return (c.all_level ? "a" + std::to_string(c.all_level) : std::string()) + "s" + std::to_string(c.surface_level);
}

mixquad::Options options_for(const Case& c, mixquad::Kernel kernel) {
  mixquad::Options options;
  options.all_level = c.all_level;
  options.surface_level = c.surface_level;
  options.kernel = kernel;
  return options;
}

// One run: build the domain, mesh, write; every stage's seconds are added to `totals`.
void run_once(const mixquad::InputPolylines& input, const mixquad::Options& options, const std::string& out,
              std::vector<std::pair<std::string, double>>& totals) {
  auto add = [&totals](const std::string& stage, double s) {
    for (auto& [name, t] : totals)
      if (name == stage) {
        t += s;
        return;
      }
    totals.emplace_back(stage, s);
  };
  auto start = Clock::now();
  const mixquad::Domain domain = mixquad::Domain::from_polylines(input, options);
  add("domain", seconds_since(start));
  const mixquad::MeshResult result = mixquad::generate_mesh(domain, options);
  for (const mixquad::StageTime& s : result.stats.stages) add(s.stage, s.seconds);
  start = Clock::now();
  mixquad::write_mesh(result.mesh, mixquad::MeshFormat::Vtk, out);
  add("write", seconds_since(start));
}

void bench_stages(benchmark::State& state, const Case& c, mixquad::Kernel kernel) {
  const std::string file = input_path(c.input);
  if (!std::filesystem::exists(file)) return state.SkipWithError(("missing input " + file).c_str());
  const mixquad::InputPolylines input = mixquad::read_input(file);
  const mixquad::Options options = options_for(c, kernel);
  const std::string out =
      (std::filesystem::temp_directory_path() / ("mixquad_bench_stages_" + std::to_string(::getpid()) + ".vtk")).string();
  std::vector<std::pair<std::string, double>> totals;
  for (auto _ : state) run_once(input, options, out, totals);
  std::remove(out.c_str());
  for (const auto& [stage, t] : totals) state.counters[stage] = benchmark::Counter(t, benchmark::Counter::kAvgIterations);
}

// The final quadtree of a case, made once per case and kernel (Google Benchmark calls a case
// several times: to size its iterations and once per repetition).
struct ClassifyInput {
  mixquad::Domain domain;
  mixquad::Lattice lattice;
  std::vector<mixquad::Quadrant> leaves;
};

const ClassifyInput& classify_input(const std::string& file, const Case& c, mixquad::Kernel kernel) {
  static std::map<std::pair<std::string, int>, std::unique_ptr<ClassifyInput>> cache;
  const auto key = std::make_pair(file + levels_label(c), static_cast<int>(kernel));
  std::unique_ptr<ClassifyInput>& entry = cache[key];
  if (!entry) {
    const mixquad::Options options = options_for(c, kernel);
    mixquad::Domain domain = mixquad::Domain::from_file(file, options);
    const mixquad::QuadtreeSnapshot s = mixquad::generate_mesh(domain, options).quadtree;
    std::vector<mixquad::Quadrant> leaves;
    for (const mixquad::QuadtreeLeaf& l : s.leaves)
      leaves.push_back(mixquad::Quadrant{l.x, l.y, l.level, mixquad::Location::Inside});
    entry = std::make_unique<ClassifyInput>(ClassifyInput{
        std::move(domain), mixquad::Lattice{s.origin_x, s.origin_y, s.root_size, s.roots_x, s.roots_y}, std::move(leaves)});
  }
  return *entry;
}

void bench_classify(benchmark::State& state, const Case& c, mixquad::Kernel kernel) {
  const std::string file = input_path(c.input);
  if (!std::filesystem::exists(file)) return state.SkipWithError(("missing input " + file).c_str());
  const ClassifyInput& in = classify_input(file, c, kernel);
  for (auto _ : state) {
    std::optional<mixquad::Quadtree> tree = mixquad::tree_from_leaves(in.lattice, in.leaves, in.domain.geometry());
    if (!tree) return state.SkipWithError("the final leaves do not cover the domain");
    benchmark::DoNotOptimize(tree);
  }
  state.counters["leaves"] = static_cast<double>(in.leaves.size());
}

// The mesh of a case, made once per case (Google Benchmark calls a case several times).
struct CheckInput {
  mixquad::Domain domain;
  mixquad::Mesh mesh;
};

const CheckInput& check_input(const std::string& file, const Case& c) {
  static std::map<std::string, std::unique_ptr<CheckInput>> cache;
  std::unique_ptr<CheckInput>& entry = cache[file + levels_label(c)];
  if (!entry) {
    mixquad::Options options = options_for(c, mixquad::Kernel::Epick);
    options.check = false;
    mixquad::Domain domain = mixquad::Domain::from_file(file, options);
    mixquad::Mesh mesh = mixquad::generate_mesh(domain, options).mesh;
    entry = std::make_unique<CheckInput>(CheckInput{std::move(domain), std::move(mesh)});
  }
  return *entry;
}

void bench_check(benchmark::State& state, const Case& c) {
  const std::string file = input_path(c.input);
  if (!std::filesystem::exists(file)) return state.SkipWithError(("missing input " + file).c_str());
  const CheckInput& in = check_input(file, c);
  for (auto _ : state) {
    const mixquad::MeshCheckReport report = mixquad::check_fitted_mesh(in.mesh, in.domain);
    if (!report.valid()) return state.SkipWithError(("the mesh fails the check: " + report.problems()).c_str());
  }
  state.counters["elements"] = static_cast<double>(in.mesh.num_cells());
  state.counters["elements_per_second"] =
      benchmark::Counter(static_cast<double>(in.mesh.num_cells()), benchmark::Counter::kIsIterationInvariantRate);
}

void register_cases() {
  // A glyph, a country outline and a large synthetic input, each at a coarse and a fine level.
  const Case cases[] = {
      {"glyph_A_dejavusans.poly", 0, 6},  {"glyph_A_dejavusans.poly", 0, 9},
      {"geo_switzerland_50m.poly", 0, 6}, {"geo_switzerland_50m.poly", 5, 9},
      {"syn_noisy_circle_100k.poly", 0, 6}, {"syn_noisy_circle_100k.poly", 0, 8},
  };
  const KernelName kernels[] = {
      {mixquad::Kernel::Fast, "fast"}, {mixquad::Kernel::Epick, "epick"}, {mixquad::Kernel::Epeck, "epeck"}};
  for (const Case& c : cases) {
    const std::string stem = std::filesystem::path(c.input).stem().string() + "/" + levels_label(c);
    for (const KernelName& k : kernels) {
      benchmark::RegisterBenchmark(("stages/" + std::string(k.name) + "/" + stem).c_str(),
                                   [c, k](benchmark::State& s) { bench_stages(s, c, k.kernel); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
      benchmark::RegisterBenchmark(("classify/" + std::string(k.name) + "/" + stem).c_str(),
                                   [c, k](benchmark::State& s) { bench_classify(s, c, k.kernel); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
}

// The checker on a million-element -a mesh and on a fitted -s mesh.
void register_check_cases() {
  const Case cases[] = {{"classic_pie_mixedquadtree.poly", 10, 10}, {"geo_switzerland_50m.poly", 0, 12}};
  for (const Case& c : cases)
    benchmark::RegisterBenchmark(("check/" + std::filesystem::path(c.input).stem().string() + "/" + levels_label(c)).c_str(),
                                 [c](benchmark::State& s) { bench_check(s, c); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

// Registered before main runs (static initialisation), so BENCHMARK_MAIN sees the cases.
const bool registered = (register_cases(), register_check_cases(), true);

}  // namespace

BENCHMARK_MAIN();
