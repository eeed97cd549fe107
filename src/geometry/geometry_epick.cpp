// The Geometry implementation on Exact_predicates_inexact_constructions_kernel.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "geometry/cgal_geometry.hpp"

namespace mixquad {

using EpickKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
template class CgalGeometry<EpickKernel>;

std::unique_ptr<Geometry> make_geometry_epick(const InputPolylines& input, const FeatureAngles& features) {
  return std::make_unique<CgalGeometry<EpickKernel>>(input, Kernel::Epick, features);
}

}  // namespace mixquad
