// Refinement: leaves are split level by level until each has the level its rules ask for.
#pragma once

#include <algorithm>
#include <cstddef>

#include "geometry/geometry.hpp"
#include "quadtree/quadtree.hpp"

namespace mixquad {

struct RefinementRules {
  int all_level = 0;      // -a: leaves inside or crossing the boundary
  int surface_level = 0;  // -s: leaves crossing the boundary
  // Boundary handling: a crossing leaf is split further, up to this level, while the
  // boundary is not simple inside it (see boundary_is_complex). 0 turns it off.
  int boundary_level_cap = 0;
};

// Whether the boundary inside a crossing leaf is too complex to fit well: it holds more than
// one sharp feature, or more than one piece of the boundary (two loops, or two stretches of
// one loop: a narrow channel or gap).
bool boundary_is_complex(const Quadtree& tree, std::size_t leaf, const Boundary& boundary);

struct RefineStats {
  int passes = 0;
  std::size_t splits = 0;
};

// Splits leaves until every leaf has at least its wanted level; children outside the domain
// are removed at each level.
RefineStats refine(Quadtree& tree, const Geometry& geometry, const RefinementRules& rules);

}  // namespace mixquad
