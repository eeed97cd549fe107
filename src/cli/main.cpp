// mixquad's command line: parse, call the library, print. Exit status: 0 success, 2 bad input
// or usage, 1 internal error.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>

#include "cli/options_parser.hpp"
#include "mixquad/mixquad.hpp"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 1;

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

void print_summary(const mixquad::cli::Request& request, const mixquad::Domain& domain,
                   const mixquad::MeshResult& result, double read_seconds, const std::vector<std::string>& written) {
  const mixquad::MeshStats& s = result.stats;
  const std::size_t cells = result.mesh.num_cells();
  std::printf("mixquad %s: %s\n", mixquad::version(), request.input.c_str());
  std::printf("  domain    %zu %s, %zu vertices, %zu sharp features, area %.6g", domain.num_loops(),
              domain.has_junctions() ? "loops and chains" : "loops", domain.num_vertices(),
              domain.num_features(), domain.area());
  const std::vector<mixquad::DomainRegion> regions = domain.regions();
  const bool labelled = std::any_of(regions.begin(), regions.end(), [](const mixquad::DomainRegion& r) { return r.label != 0; });
  if (labelled || domain.num_interfaces() > 0)
    std::printf(", %zu regions (%zu interfaces)", regions.size(), domain.num_interfaces());
  if (domain.num_constraints() > 0)
    std::printf(", %zu constraint%s", domain.num_constraints(), domain.num_constraints() == 1 ? "" : "s");
  std::printf("\n");
  std::printf("  quadtree  %zu leaves, deepest level %d\n", s.leaves, s.max_level);
  std::printf("  mesh      %zu nodes, %zu elements: %zu quads (%.1f %%), %zu triangles", result.mesh.num_nodes(), cells,
              s.quads, cells ? 100.0 * s.quads / cells : 0.0, s.triangles);
  if (s.polygons) std::printf(", %zu polygons", s.polygons);
  std::printf("\n  time      read+validate %.3f s", read_seconds);
  for (const mixquad::StageTime& t : s.stages) std::printf(", %s %.3f s", t.stage.c_str(), t.seconds);
  std::printf("\n");
  for (const std::string& f : written) std::printf("  wrote     %s\n", f.c_str());
}

// The --stats table: per stage its seconds and the process's peak memory when it ended.
void print_stage_stats(const mixquad::MeshStats& s, double read_seconds) {
  std::printf("  %-14s %10s %14s\n", "stage", "seconds", "peak RSS (MB)");
  std::printf("  %-14s %10.3f %14s\n", "read+validate", read_seconds, "");
  for (const mixquad::StageTime& t : s.stages)
    std::printf("  %-14s %10.3f %14.1f\n", t.stage.c_str(), t.seconds, t.peak_rss_bytes / 1e6);
  std::printf("  %-14s %10.3f %14.1f\n", "total", read_seconds + s.total_seconds(), mixquad::peak_rss_bytes() / 1e6);
}

// The --verify-predicates table: per stage and kind of decision, calls and disagreements.
void print_predicate_checks(const mixquad::MeshStats& s) {
  std::size_t calls = 0, disagreements = 0;
  for (const mixquad::PredicateCheck& c : s.predicate_checks) calls += c.calls, disagreements += c.disagreements;
  std::printf("predicates %zu decisions checked against exact arithmetic, %zu disagreed\n", calls, disagreements);
  std::printf("  %-14s %-26s %12s %10s\n", "stage", "decision", "calls", "disagreed");
  for (const mixquad::PredicateCheck& c : s.predicate_checks)
    std::printf("  %-14s %-26s %12zu %10zu\n", c.stage.c_str(), c.query.c_str(), c.calls, c.disagreements);
}

// The progress line: on a terminal, once a run has taken 2 s, stderr shows the stage it is in,
// rewritten in place four times a second, and is cleared when meshing ends.
class ProgressLine {
 public:
  // all_quad: the run has the stage "split into quads" too.
  ProgressLine(bool enabled, bool all_quad) : stages_(all_quad ? 8 : 7) {
    if (enabled) thread_ = std::thread([this] { show(); });
  }
  ~ProgressLine() {
    if (!thread_.joinable()) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  void stage(const char* name) { stage_.store(name); }  // names are string literals

 private:
  void show() {
    static const char* const kStages[] = {"root grid", "refine", "balance", "conform", "fit boundary", "smooth",
                                          "split into quads", "check"};
    const auto start = std::chrono::steady_clock::now();
    bool shown = false;
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return done_; })) {
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (seconds < 2.0) continue;
      const char* name = stage_.load();
      const auto at = std::find_if(std::begin(kStages), std::end(kStages), [&](const char* s) { return std::string(s) == name; });
      // The mixed mode has no split: its check is its seventh stage.
      int number = static_cast<int>(at - std::begin(kStages)) + 1;
      if (stages_ == 7 && number == 8) number = 7;
      std::fprintf(stderr, "\rmixquad: %s (stage %d of %d), %.0f s\033[K", name, number, stages_, seconds);
      shown = true;
    }
    if (shown) std::fputs("\r\033[K", stderr);
  }

  const int stages_;
  std::atomic<const char*> stage_{"root grid"};
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
};

// The test hook MIXQUAD_TEST_BREAK_MESH=1 runs this on the finished mesh before its check, so
// the tests can see that a mesh the checker rejects is never written.
void reverse_first_cell(mixquad::Mesh& mesh) {
  if (mesh.num_cells() == 0) return;
  std::reverse(mesh.cell_node.begin() + mesh.cell_offset[0], mesh.cell_node.begin() + mesh.cell_offset[1]);
}

// The mode's quality floors (check_quality_floors) and whether the mesh meets them.
void print_floors(const mixquad::QualityFloorReport& r) {
  std::printf("floors    every angle >= %g deg, quad corners' sines >= %.3f (halved inside input angles under %g deg): %s\n",
              r.floors.min_angle_deg, r.floors.min_quad_jacobian, r.floors.small_input_angle_deg,
              r.met() ? "met" : r.problems().c_str());
}

// Meshes and writes; errors propagate to main. `outcome` learns what --report-json needs.
int run(const mixquad::cli::Request& request, mixquad::RunOutcome& outcome, mixquad::MeshResult& result) {
  if (access(directory_of(request.output_base).c_str(), W_OK) != 0) {
    std::cerr << "mixquad: cannot write to '" << directory_of(request.output_base)
              << "' (output folder missing or not writable; see mixquad --help for -u)\n";
    return kExitBadInput;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const mixquad::Domain domain = mixquad::Domain::from_file(request.input, mixquad::cli::load_domain_options(request));
  const double read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const std::string& w : domain.warnings()) std::cerr << w << "\n";

  mixquad::Options options = mixquad::cli::load_meshing_options(request);
  if (std::getenv("MIXQUAD_TEST_BREAK_MESH")) options.before_check = reverse_first_cell;
  {
    ProgressLine progress(!request.quiet && isatty(STDERR_FILENO), options.all_quad);
    options.progress = [&progress](const char* stage) { progress.stage(stage); };
    result = mixquad::generate_mesh(domain, options);
    options.progress = nullptr;
  }
  for (const std::string& w : result.stats.warnings) std::cerr << "mixquad: warning: " << request.input << ": " << w << "\n";
  outcome.result = &result;
  if (options.check) outcome.check = result.stats.check;
  if (options.fit_boundary && (request.report || !request.report_json.empty()))
    outcome.floors = mixquad::check_quality_floors(result.mesh, domain, mixquad::floors_of_mode(options.all_quad));
  std::vector<std::string> written;
  const mixquad::CellQualityData quality =
      request.quality ? mixquad::compute_cell_quality(result.mesh) : mixquad::CellQualityData{};
  for (const mixquad::MeshFormat format : request.formats) {
    written.push_back(request.output_base + mixquad::format_extension(format));
    const bool binary = request.binary && mixquad::format_supports_binary(format);
    mixquad::write_mesh(result.mesh, format, written.back(), request.quality ? &quality : nullptr,
                        binary ? mixquad::Encoding::Binary : mixquad::Encoding::Ascii);
  }
  if (request.write_svg) {
    written.push_back(request.output_base + ".svg");
    mixquad::write_svg(result.mesh, &domain.input(), written.back());
  }
  if (request.write_oct) {
    written.push_back(request.output_base + ".oct");
    mixquad::write_quadtree_file(result.quadtree, written.back());
  }
  if (!request.quiet) print_summary(request, domain, result, read_seconds, written);
  if (request.stats) print_stage_stats(result.stats, read_seconds);
  if (options.verify_predicates) print_predicate_checks(result.stats);
  if (request.report) {
    std::fputs(mixquad::format_quality_report(mixquad::quality_report(result.mesh)).c_str(), stdout);
    if (result.mesh.has_regions()) std::fputs(mixquad::format_region_report(result.mesh).c_str(), stdout);
    if (outcome.floors) print_floors(*outcome.floors);
  }
  return 0;
}

// Runs the request; every failure becomes one line on stderr and its exit status.
int run_reporting_errors(const mixquad::cli::Request& request, mixquad::RunOutcome& outcome,
                         mixquad::MeshResult& result) {
  auto fail = [&](const char* status, const std::string& message, int code) {
    std::cerr << message << "\n";
    outcome.status = status;
    outcome.error = message;
    outcome.result = nullptr;
    return code;
  };
  try {
    return run(request, outcome, result);
  } catch (const mixquad::InputError& e) {
    return fail("bad input", e.what(), kExitBadInput);
  } catch (const mixquad::InvalidMeshError& e) {
    outcome.check = e.report();
    return fail("invalid mesh",
                "mixquad: internal error: the mesh of " + request.input + " failed its check (" + e.report().problems() +
                    "); nothing was written",
                kExitInternal);
  } catch (const mixquad::ResourceLimitError& e) {
    return fail("resource limit", "mixquad: " + request.input + ": " + e.what(), kExitBadInput);
  } catch (const std::invalid_argument& e) {
    return fail("bad input", std::string("mixquad: ") + e.what(), kExitBadInput);
  } catch (const std::bad_alloc&) {
    return fail("internal error", "mixquad: out of memory meshing " + request.input, kExitInternal);
  } catch (const std::exception& e) {
    return fail("internal error", std::string("mixquad: ") + e.what(), kExitInternal);
  }
}

}  // namespace

int main(int argc, char** argv) {
  mixquad::cli::Request request;
  try {
    request = mixquad::cli::parse_command_line(argc, argv);
  } catch (const mixquad::cli::UsageError& e) {
    std::cerr << "mixquad: " << e.message << " (see mixquad --help)\n";
    return kExitBadInput;
  }
  if (request.show_help) { std::cout << request.help_text; return 0; }
  if (request.show_version) { std::cout << "mixquad " << mixquad::version() << "\n"; return 0; }
  mixquad::RunOutcome outcome;
  mixquad::MeshResult result;
  const int status = run_reporting_errors(request, outcome, result);
  if (!request.report_json.empty()) {
    try {
      mixquad::write_run_report_json(request.report_json, request.input, outcome);
    } catch (const std::exception& e) {
      std::cerr << "mixquad: " << e.what() << "\n";
      return status == 0 ? kExitBadInput : status;
    }
  }
  return status;
}
