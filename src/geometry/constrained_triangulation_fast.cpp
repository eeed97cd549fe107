// The band triangulation under --kernel fast. Its point location walks cycle forever on
// plain-double predicates (seen on a 4270:1 rectangle turned off the axes), so it decides on
// Epick's exact predicates, and counts how many of its decisions plain doubles would get wrong.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include "geometry/cgal_triangulation.hpp"

namespace mixquad {

TriangulationResult constrained_triangulation_fast(const std::vector<TriangulationPoint>& points,
                                                   const std::vector<std::array<std::uint32_t, 2>>& constraints,
                                                   const RefinementRequest* refinement, TriangulationTally* tally) {
  using Traits = band_triangulation::CountingTraits<CGAL::Epick, CGAL::Simple_cartesian<double>>;
  return band_triangulation::triangulate(Traits(tally), points, constraints, refinement);
}

}  // namespace mixquad
