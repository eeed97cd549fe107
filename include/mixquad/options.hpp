// Everything a meshing run can be asked to do, with defaults. Only the CLI reads argv.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include "mixquad/input.hpp"

namespace mixquad {

struct QuadtreeSnapshot;
struct Mesh;

// Peak memory per element, measured (peak RSS over elements): -a meshes 147-164 bytes
// (classic_pie -a 11 and -a 13, 3.7 and 59 million elements), -s meshes about 300 (Chile -s 13,
// 1.7 million: 315; the 100k-vertex noisy circle -s 9, 0.44 million: 435, its input's share).
constexpr std::size_t kPeakBytesPerElement = 300;
// Node and corner indices are 32-bit: a mesh has at most a billion elements or so.
constexpr std::size_t kMaxElementsLimit = std::size_t{1} << 30;
constexpr std::size_t kMinDefaultMaxElements = 1'000'000;
// The default bound on the mesh size (--max-elements): as many elements as 80 % of this
// machine's memory (or its control group's limit) holds at kPeakBytesPerElement, within
// [kMinDefaultMaxElements, kMaxElementsLimit]. About 68 million on 24 GiB.
std::size_t default_max_elements();

// A run that would make a mesh larger than Options::max_elements stops with this error as
// soon as the quadtree outgrows the bound, before the mesh's memory is spent.
class ResourceLimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Which CGAL kernel decides the geometric predicates.
enum class Kernel {
  Fast,   // CGAL::Simple_cartesian<double>: fast, not robust
  Epick,  // Exact_predicates_inexact_constructions_kernel (default)
  Epeck,  // Exact_predicates_exact_constructions_kernel
};

// How a quadrant with split edges is closed into conforming elements.
enum class TransitionStyle {
  Reference,  // MixedQuadTree's six patterns (mostly triangles)
  QuadRich,   // patterns using the quadrant's centre node: mostly quads (default)
};

struct FeatureAngles {
  // A vertex is a sharp feature when its angle lies outside [min_deg, max_deg].
  double min_deg = 175.0;
  double max_deg = 185.0;
};

// -b: quadrants meeting the closed box [xmin,xmax] x [ymin,ymax] get at least `level`.
struct BlockRefinement {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  int level = 0;
};

// -r (closed loops: quadrants inside or crossing the region they bound) and -w (any segments,
// open polylines allowed: quadrants the segments meet) get at least `level`.
struct ShapeRefinement {
  InputPolylines shape;
  int level = 0;
};

// A size field: near (x, y) quadrants are at most `size` wide, growing with the distance d
// from it as size + grading * d.
struct SizePoint {
  double x = 0, y = 0, size = 0;
};

// How the boundary band is built (Options::band).
struct BoundaryFitOptions {
  // Core nodes stay at least this fraction of their element's cell size from the boundary.
  double core_margin = 0.5;
  // A projected point closer than this fraction of the cell size to an input vertex or to
  // another projected point on the same segment is dropped (the other point serves).
  double snap_fraction = 0.3;
  // The band's triangles are refined (bounded Delaunay refinement) up to this smallest angle,
  // then towards the goal angle with half the budget again, and to this one once more. The
  // goal's 25 degrees give the smoothing and recombination better triangles (the rotor at -s 6:
  // min angle 29.0 -> 35.5 degrees, 4 % more elements); alone, its budget ran out on a spiral
  // at -s 1, leaving triangles of 8 degrees.
  double refine_angle_deg = 20.0;
  double refine_angle_goal_deg = 25.0;
  // Triangulate the band with exact constructions (Epeck) whatever the kernel. Off, it follows
  // the kernel, and a mesh whose band fails the check is made again with exact constructions.
  bool exact_constructions = false;
};

struct Options {
  int all_level = 0;      // -a: every quadrant inside or crossing the domain to this level
  int surface_level = 0;  // -s: every quadrant crossing the boundary to this level
  Kernel kernel = Kernel::Epick;
  TransitionStyle transitions = TransitionStyle::QuadRich;
  FeatureAngles features;
  // Fit the mesh to the input boundary; off leaves the quadtree's staircase (for inspection).
  bool fit_boundary = true;
  // Boundary handling refines crossing quadrants beyond the requested level: until no quadrant
  // holds two sharp features (at most feature_extra_levels deeper) and, at most
  // piece_extra_levels deeper, until none holds two pieces of the boundary.
  int feature_extra_levels = 16;
  int piece_extra_levels = 6;
  BoundaryFitOptions band;
  // --all-quad: no triangle. The mixed mesh's cells are split into quads (split_into_quads:
  // n quads from a cell of n nodes, half as wide) and every node is smoothed.
  bool all_quad = false;
  // Constrained smoothing of the boundary band (boundary nodes slide, features stay).
  bool smooth = true;
  int smoothing_iterations = 10;

  // More refinement modes; a quadrant takes the highest level any of them asks.
  std::vector<BlockRefinement> blocks;    // -b FILE.reg
  std::vector<ShapeRefinement> regions;   // -r FILE LEVEL
  std::vector<ShapeRefinement> drawings;  // -w FILE LEVEL

  // --constraint FILE: open polylines the mesh must follow (Domain reads them with the
  // domain; add_constraints).
  std::vector<InputPolylines> constraints;
  std::vector<SizePoint> size_points;     // --size-at X Y H
  double grading = 0.5;                   // --grading G
  double max_size = 0.0;                  // --max-size H: no quadrant wider (0: no bound)

  // --verify-predicates: answer every geometric query of the pipeline with the kernel and
  // again with exact arithmetic, and count the disagreements (MeshStats::predicate_checks).
  bool verify_predicates = false;

  // Check the finished mesh with the library's checker (check_fitted_mesh; check_mesh when
  // fit_boundary is off) and throw InvalidMeshError instead of returning one that fails.
  // Off (--no-check) only to inspect a failing mesh.
  bool check = true;
  // Called as each stage begins, with its name ("refine", "fit boundary", ...), from the thread
  // that meshes: the CLI's progress line. Empty: nothing is called.
  std::function<void(const char* stage)> progress;
  // Test hook: called on the finished mesh just before the check, so that tests can break a
  // mesh on purpose and see it refused. Empty in every real run.
  std::function<void(Mesh&)> before_check;

  // Stop (ResourceLimitError) when the quadtree has more leaves than this: every leaf gives at
  // least one element.
  std::size_t max_elements = default_max_elements();

  // Re-meshing (-c FILE.oct): start from this quadtree instead of the root grid, and refine
  // the leaves of the listed elements of its mesh (-l LIST) exactly one level.
  std::shared_ptr<const QuadtreeSnapshot> start_from;
  std::vector<std::uint32_t> refine_elements;
};

// Highest level -a / -s accept (the lattice is deeper, leaving room for boundary refinement).
constexpr int kMaxRequestedLevel = 20;

}  // namespace mixquad
