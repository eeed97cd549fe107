// Refinement: leaves are split level by level until each has the level its rules ask for.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "geometry/geometry.hpp"
#include "quadtree/quadtree.hpp"
#include "refine/level_requests.hpp"

namespace mixquad {

struct RefinementRules {
  int all_level = 0;      // -a: leaves inside or crossing the boundary
  int surface_level = 0;  // -s: leaves crossing or touching the boundary
  // Boundary handling: a crossing leaf is split further while it holds more than one sharp
  // feature (up to feature_level_cap) or more than one piece of the boundary (up to
  // piece_level_cap). 0 turns a rule off. Pieces get the lower cap: two loops may come
  // closer than any cell can resolve, features are vertices and always separate.
  int feature_level_cap = 0;
  int piece_level_cap = 0;
  // The other modes (-b, -r, -w, size field, -l); not owned.
  std::vector<const LevelRequest*> requests;
  // More leaves than this stop refinement with ResourceLimitError.
  std::size_t max_leaves = default_max_elements();
  // No leaf is split beyond this level (Lattice::finest_resolvable_level: deeper cells would
  // be too few ulps wide for their points to be distinct doubles).
  int level_cap = kMaxLeafLevel;
};

struct BoundaryComplexity {
  int features = 0;  // sharp features strictly inside the leaf
  int pieces = 0;    // stretches of the boundary crossing it (two loops, or a channel or gap)
};

// How complex the boundary is inside a crossing leaf (counts stop at 2).
BoundaryComplexity boundary_complexity(const Quadtree& tree, std::size_t leaf, const Boundary& boundary);

struct RefineStats {
  int passes = 0;
  std::size_t splits = 0;
};

// Throws ResourceLimitError: the mesh would outgrow max_elements.
[[noreturn]] void throw_mesh_too_large(std::size_t max_elements);

// Splits leaves until every leaf has at least its wanted level; children outside the domain
// are removed at each level.
RefineStats refine(Quadtree& tree, const Geometry& geometry, const RefinementRules& rules);

}  // namespace mixquad
