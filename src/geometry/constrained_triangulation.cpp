#include "geometry/constrained_triangulation.hpp"

namespace mixquad {

TriangulationResult constrained_triangulation(const std::vector<TriangulationPoint>& points,
                                              const std::vector<std::array<std::uint32_t, 2>>& constraints,
                                              const RefinementRequest* refinement, Kernel kernel,
                                              TriangulationTally* tally) {
  switch (kernel) {
    // Point location walks on plain-double predicates cycled forever (a 4270:1 rectangle
    // turned off the axes): the fast kernel's band decides on Epick, and counts how many of
    // its decisions plain doubles would get wrong.
    case Kernel::Fast: return constrained_triangulation_epick(points, constraints, refinement, tally, true);
    case Kernel::Epick: return constrained_triangulation_epick(points, constraints, refinement, tally, false);
    case Kernel::Epeck: break;
  }
  return constrained_triangulation_epeck(points, constraints, refinement, tally, false);
}

}  // namespace mixquad
