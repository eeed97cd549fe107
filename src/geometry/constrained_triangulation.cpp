#include "geometry/constrained_triangulation.hpp"

namespace mixquad {

TriangulationResult constrained_triangulation(const std::vector<TriangulationPoint>& points,
                                              const std::vector<std::array<std::uint32_t, 2>>& constraints,
                                              const RefinementRequest* refinement, Kernel kernel,
                                              TriangulationTally* tally) {
  switch (kernel) {
    case Kernel::Fast: return constrained_triangulation_fast(points, constraints, refinement, tally);
    case Kernel::Epick: return constrained_triangulation_epick(points, constraints, refinement, tally);
    case Kernel::Epeck: break;
  }
  return constrained_triangulation_epeck(points, constraints, refinement, tally);
}

}  // namespace mixquad
