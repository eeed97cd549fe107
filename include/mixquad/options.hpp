// Everything a meshing run can be asked to do, with defaults. Only the CLI reads argv.
#pragma once

namespace mixquad {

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
  // Constrained smoothing of the boundary band (boundary nodes slide, features stay).
  bool smooth = true;
  int smoothing_iterations = 10;
};

// Highest level -a / -s accept (the lattice is deeper, leaving room for boundary refinement).
constexpr int kMaxRequestedLevel = 20;

}  // namespace mixquad
