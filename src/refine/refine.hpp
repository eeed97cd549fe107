// Refinement: leaves are split level by level until each has the level its rules ask for.
#pragma once

#include <algorithm>

#include "geometry/geometry.hpp"
#include "quadtree/quadtree.hpp"

namespace mixquad {

// What level a leaf wants; a leaf is split while its level is below the answer.
struct RefinementRules {
  int all_level = 0;      // -a: leaves inside or crossing the boundary
  int surface_level = 0;  // -s: leaves crossing the boundary

  int wanted_level(const Quadrant& q) const {
    return q.location == Location::Crossing ? std::max(all_level, surface_level) : all_level;
  }
};

struct RefineStats {
  int passes = 0;
  std::size_t splits = 0;
};

// Splits leaves until every leaf has at least its wanted level; children outside the domain
// are removed at each level.
RefineStats refine(Quadtree& tree, const Geometry& geometry, const RefinementRules& rules);

}  // namespace mixquad
