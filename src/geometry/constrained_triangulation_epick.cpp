// The band triangulation on the epick kernel (exact predicates on doubles).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "geometry/cgal_triangulation.hpp"

namespace mixquad {

TriangulationResult constrained_triangulation_epick(const std::vector<TriangulationPoint>& points,
                                                    const std::vector<std::array<std::uint32_t, 2>>& constraints,
                                                    const RefinementRequest* refinement, TriangulationTally* tally,
                                                    bool compare_with_doubles) {
  using Traits = band_triangulation::CountingTraits<CGAL::Epick>;
  return band_triangulation::triangulate(Traits(tally, compare_with_doubles), points, constraints, refinement);
}

}  // namespace mixquad
