// The meshing pipeline: each stage is a function of the previous stage's data.
//
//   Domain -> root grid -> refine -> balance -> conform -> fit boundary -> Mesh
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "allquad/quad_split.hpp"
#include "balance/balance.hpp"
#include "core/measures.hpp"
#include "boundary/boundary_fit.hpp"
#include "boundary/recombine.hpp"
#include "conform/conform.hpp"
#include "geometry/geometry.hpp"
#include "geometry/verifying_geometry.hpp"
#include "mesh/domain_check.hpp"
#include "mixquad/mixquad.hpp"
#include "quadtree/subdivide.hpp"
#include "refine/level_requests.hpp"
#include "refine/refine.hpp"
#include "smooth/smooth.hpp"

namespace mixquad {

double MeshStats::total_seconds() const {
  double t = 0;
  for (const StageTime& s : stages) t += s.seconds;
  return t;
}

const char* version() { return "0.1.0"; }

std::size_t peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // Linux reports kilobytes
}

namespace {

class StageClock {
 public:
  StageClock(std::vector<StageTime>& out, const std::function<void(const char*)>& progress)
      : out_(out), progress_(progress), start_(std::chrono::steady_clock::now()) {}
  void begin(const char* stage) const {
    if (progress_) progress_(stage);
  }
  void lap(const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    out_.push_back(StageTime{stage, std::chrono::duration<double>(now - start_).count(), peak_rss_bytes()});
    start_ = now;
  }

 private:
  std::vector<StageTime>& out_;
  const std::function<void(const char*)>& progress_;
  std::chrono::steady_clock::time_point start_;
};

// How band triangles pair into quads: in the mixed mode, every quad within its floor (corners
// within [30, 150] degrees) and as many as augmenting paths find; in the all-quad mode, whose
// split keeps each quad's corners, the best pairs only, greedily (augmenting paths there took
// 16 of the 603 matrix meshes out of the mode's target), down to 0.4, which smoothing raises.
RecombineRules recombine_rules(bool all_quad) { return all_quad ? RecombineRules{0.4, false} : RecombineRules{0.5, true}; }
// Before the first smoothing, the thin rectangles (every corner within [80, 100] degrees, the
// long sides twice the short ones: across a channel thinner than its pieces) only: their
// triangles on their own have small angles (a degree or less in a 1e6:1 channel), which
// smoothing would raise by sliding the nodes on one wall out of line with those on the other,
// leaving pairs no longer fit to join. (Joining every rectangle pair this early took other
// pairings from recombination: Greece at -s 6 lost a point of quads.)
constexpr RecombineRules kThinRectangles{0.98480775301220802, false, true};

// Smoothing searches around the nodes whose worst cell is below these (scaled Jacobians): in the
// mixed mode, a little above the quality floors before the band's triangles pair (a wider search
// there moves them into fewer good pairs), and corners outside about [50, 130] degrees after;
// the same in the all-quad mode.
constexpr double kMixedSearchBelow = 0.55;
constexpr double kMixedFinalSearchBelow = 0.75;
// Quad-triangle pairs with a corner sine under this are cut again where a better cut exists.
constexpr double kRecutBelow = 0.75;
constexpr double kAllQuadSearchBelow = 0.75;

// Debug builds check each stage's promise as it hands over; release builds leave it to the
// final check.
template <class Holds>
void check_invariant([[maybe_unused]] Holds&& holds, [[maybe_unused]] const char* stage,
                     [[maybe_unused]] const char* promise) {
#ifndef NDEBUG
  if (!holds()) throw std::logic_error(std::string("after ") + stage + ": not " + promise);
#endif
}

void check_level(const char* flag, int level) {
  if (level < 0 || level > kMaxRequestedLevel)
    throw std::invalid_argument(std::string(flag) + " level " + std::to_string(level) + " is outside 0.." +
                                std::to_string(kMaxRequestedLevel));
}

void count_cells(const Mesh& mesh, MeshStats& stats) {
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    switch (mesh.cell_type(c)) {
      case CellType::Triangle: ++stats.triangles; break;
      case CellType::Quad: ++stats.quads; break;
      case CellType::Polygon: ++stats.polygons; break;
    }
  }
}

// The domain again on exact arithmetic; a domain Epeck rejects leaves nothing to compare.
std::unique_ptr<VerifyingGeometry> make_verifier(const Domain& domain, const Options& options) {
  std::unique_ptr<Geometry> exact;
  try {
    exact = make_geometry(domain.input(), Kernel::Epeck, options.features);
  } catch (const InputError&) {
  }
  return std::make_unique<VerifyingGeometry>(domain.geometry(), std::move(exact));
}

Quadtree tree_from_snapshot(const QuadtreeSnapshot& s, const Geometry& geometry) {
  const Lattice lattice{s.origin_x, s.origin_y, s.root_size, s.roots_x, s.roots_y};
  std::vector<Quadrant> leaves;
  leaves.reserve(s.leaves.size());
  for (const QuadtreeLeaf& l : s.leaves) leaves.push_back(Quadrant{l.x, l.y, l.level, Location::Inside});
  std::optional<Quadtree> tree = tree_from_leaves(lattice, leaves, geometry);
  if (!tree) throw InputError(s.file, 0, "the quadtree does not cover this domain (made for another input?)");
  return std::move(*tree);
}

// The options' refinement requests, with -l's leaves: those of the listed elements of the
// mesh the start quadtree made.
std::vector<std::unique_ptr<LevelRequest>> all_level_requests(const Options& options) {
  std::vector<std::unique_ptr<LevelRequest>> requests = level_requests_from(options);
  if (options.refine_elements.empty()) return requests;
  if (!options.start_from) throw std::invalid_argument("-l needs the quadtree its elements came from (-c FILE.oct)");
  const QuadtreeSnapshot& s = *options.start_from;
  std::vector<Quadrant> leaves;
  for (const std::uint32_t e : options.refine_elements) {
    if (e >= s.element_leaf.size())
      throw std::invalid_argument("-l: element " + std::to_string(e) + " is not in the mesh of " + s.file);
    const QuadtreeLeaf& l = s.leaves[s.element_leaf[e]];
    leaves.push_back(Quadrant{l.x, l.y, l.level, Location::Inside});
  }
  requests.push_back(make_leaf_split_request(std::move(leaves)));
  return requests;
}

// The leaf an element lies in: the one that made it, or for a band element the leaf holding
// its centroid.
std::uint32_t element_leaf(const Quadtree& tree, const Mesh& mesh, std::size_t c) {
  if (mesh.cell_leaf[c] != kNoLeaf) return mesh.cell_leaf[c];
  const std::int64_t leaf = tree.leaf_at(cell_centroid(mesh, c));
  if (leaf < 0) throw std::logic_error("a mesh element lies in no quadtree leaf");
  return static_cast<std::uint32_t>(leaf);
}

QuadtreeSnapshot snapshot_of(const Quadtree& tree, const Mesh& mesh) {
  QuadtreeSnapshot s;
  s.origin_x = tree.lattice.origin_x;
  s.origin_y = tree.lattice.origin_y;
  s.root_size = tree.lattice.root_size;
  s.roots_x = tree.lattice.roots_x;
  s.roots_y = tree.lattice.roots_y;
  s.leaves.reserve(tree.size());
  for (const Quadrant& q : tree.leaves) s.leaves.push_back(QuadtreeLeaf{q.x, q.y, q.level});
  s.element_leaf.reserve(mesh.num_cells());
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) s.element_leaf.push_back(element_leaf(tree, mesh, c));
  return s;
}

// Recombination keeps the band's edges along constraints: with one region on both sides,
// nothing else tells them from the edges it may remove.
KeptEdge constraint_edges(const Mesh& mesh, const Geometry& geometry) {
  if (!geometry.boundary().has_constraints()) return {};
  const double tolerance = length_tolerance(geometry.boundary());
  return [&mesh, &geometry, tolerance, near = std::vector<std::uint32_t>()](std::uint32_t a, std::uint32_t b) mutable {
    const Point2 p{mesh.xy[2 * a], mesh.xy[2 * a + 1]}, q{mesh.xy[2 * b], mesh.xy[2 * b + 1]};
    return constraint_along(geometry, p, q, tolerance, near) != kChainEnd;
  };
}

}  // namespace

MeshResult generate_mesh(const Domain& domain, const Options& options) {
  check_level("-a", options.all_level);
  check_level("-s", options.surface_level);
  const std::unique_ptr<VerifyingGeometry> verifier = options.verify_predicates ? make_verifier(domain, options) : nullptr;
  const Geometry& geometry = verifier ? *verifier : domain.geometry();
  MeshResult result;
  StageClock clock(result.stats.stages, options.progress);
  auto enter = [&](const char* stage) {
    if (verifier) verifier->enter_stage(stage);
    clock.begin(stage);
  };
  enter("root grid");

  Quadtree tree = options.start_from ? tree_from_snapshot(*options.start_from, geometry) : make_root_grid(geometry);
  clock.lap("root grid");
  std::vector<std::unique_ptr<LevelRequest>> requests = all_level_requests(options);
  if (std::unique_ptr<LevelRequest> sizes = make_region_size_request(geometry)) requests.push_back(std::move(sizes));
  RefinementRules rules{options.all_level, options.surface_level, 0, 0, {}, options.max_elements};
  for (const auto& r : requests) rules.requests.push_back(r.get());
  rules.level_cap = std::min(kMaxLeafLevel, tree.lattice.finest_resolvable_level());
  const int requested = std::max(options.all_level, options.surface_level);
  if (requested > rules.level_cap)
    result.stats.warnings.push_back("level " + std::to_string(requested) + " would make cells too few ulps wide for " +
                                    "this input's coordinates (its size is tiny against its offset); meshed at level " +
                                    std::to_string(rules.level_cap) + " at most");
  if (options.fit_boundary) {
    rules.feature_level_cap = std::min(kMaxLeafLevel, requested + options.feature_extra_levels);
    rules.piece_level_cap = std::min(kMaxLeafLevel, requested + options.piece_extra_levels);
  }
  enter("refine");
  refine(tree, geometry, rules);
  clock.lap("refine");
  enter("balance");
  balance(tree, geometry);
  // Every leaf gives at least one element, and four once split into quads.
  if (tree.size() * (options.all_quad ? 4 : 1) > options.max_elements) throw_mesh_too_large(options.max_elements);
  clock.lap("balance");
  check_invariant([&] { return std::is_sorted(tree.keys.begin(), tree.keys.end()) && is_balanced(tree); }, "balance",
                  "leaves sorted and 2:1 balanced");
  clock.begin("conform");
  const int join_steps = options.all_quad ? kAllQuadJoinSteps : kMixedJoinSteps;
  std::optional<ConformingMesh> conforming = conform(tree, options.transitions, join_steps);
  clock.lap("conform");
  check_invariant([&] { return check_mesh(conforming->mesh).valid(); }, "conform", "a valid conforming mesh");
  // Fits the boundary and smooths the band, on the band options given (then the test hook).
  // The conforming mesh goes once it is fitted (else it is the run's peak memory beside the
  // fitted one) and is made again for a second fit.
  auto fitted_mesh = [&](const BoundaryFitOptions& band) {
    if (!conforming) conforming = conform(tree, options.transitions, join_steps);
    enter("fit boundary");
    FittedMesh fitted = fit_boundary(std::move(*conforming), tree, geometry, band);
    conforming.reset();
    clock.lap("fit boundary");
    // Pair the band's triangles that make thin rectangles, smooth the rest, pair them into
    // quads, smooth again, cut bad quad-triangle pairs again.
    clock.begin("smooth");
    const int iterations = options.smooth ? options.smoothing_iterations : 0;
    recombine_band(fitted.mesh, kThinRectangles, constraint_edges(fitted.mesh, geometry));
    smooth(fitted.mesh, geometry.boundary(), fitted.motion, nodes_near_band(fitted.mesh, 1), iterations,
           kMixedSearchBelow, fitted.may_slide_to);
    recombine_band(fitted.mesh, recombine_rules(options.all_quad), constraint_edges(fitted.mesh, geometry));
    smooth(fitted.mesh, geometry.boundary(), fitted.motion, nodes_near_band(fitted.mesh, 1), iterations,
           kMixedFinalSearchBelow, fitted.may_slide_to);
    // After the smoothing, so that no pair it leaves comes out worse (before it, the smoothing
    // gained more on some meshes and lost on others).
    if (!options.all_quad) {
      recut_quad_triangle_pairs(fitted.mesh, kRecutBelow, constraint_edges(fitted.mesh, geometry));
      split_poor_quads(fitted.mesh);
    }
    clock.lap("smooth");
    if (options.all_quad) {
      clock.begin("split into quads");
      QuadSplit split = split_into_quads(fitted.mesh, fitted.motion, &geometry.boundary(),
                                         constraint_edges(fitted.mesh, geometry), fitted.motion_between);
      fitted.mesh = std::move(split.mesh);
      fitted.motion = std::move(split.motion);
      smooth(fitted.mesh, geometry.boundary(), fitted.motion, std::vector<char>(fitted.mesh.num_nodes(), 1), iterations,
             kAllQuadSearchBelow, fitted.may_slide_to);
      clock.lap("split into quads");
    }
    if (options.before_check) options.before_check(fitted.mesh);
    return std::move(fitted.mesh);
  };
  auto checked = [&](const Mesh& mesh) {
    clock.begin("check");
    result.stats.check = options.fit_boundary ? check_fitted_mesh(mesh, domain.geometry()) : check_mesh(mesh);
    clock.lap("check");
    return result.stats.check.valid();
  };
  if (options.fit_boundary) {
    result.mesh = fitted_mesh(options.band);
  } else {
    result.mesh = options.all_quad ? split_into_quads(conforming->mesh, {}).mesh : std::move(conforming->mesh);
    if (options.before_check) options.before_check(result.mesh);
  }
  if (options.check && !checked(result.mesh)) {
    // A band triangulated on doubles can fail where exact constructions do not (points a
    // rounding off their walls): it is made again with them before the mesh is refused.
    if (!options.fit_boundary || options.band.exact_constructions || options.kernel == Kernel::Epeck)
      throw InvalidMeshError(result.stats.check);
    BoundaryFitOptions exact = options.band;
    exact.exact_constructions = true;
    result.mesh = fitted_mesh(exact);
    if (!checked(result.mesh)) throw InvalidMeshError(result.stats.check);
    result.stats.warnings.push_back("the boundary band failed the check on doubles and was made again with exact "
                                    "constructions");
  }

  result.quadtree = snapshot_of(tree, result.mesh);
  if (verifier)
    for (const PredicateTally& t : verifier->tallies())
      result.stats.predicate_checks.push_back({t.stage, t.query, t.calls, t.disagreements});
  result.stats.leaves = tree.size();
  result.stats.max_level = tree.max_level();
  count_cells(result.mesh, result.stats);
  return result;
}

}  // namespace mixquad
