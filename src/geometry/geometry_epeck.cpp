// The Geometry implementation on Exact_predicates_exact_constructions_kernel.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include "geometry/cgal_geometry.hpp"

namespace mixquad {

using EpeckKernel = CGAL::Exact_predicates_exact_constructions_kernel;
template class CgalGeometry<EpeckKernel>;

std::unique_ptr<Geometry> make_geometry_epeck(const InputPolylines& input, const FeatureAngles& features) {
  return std::make_unique<CgalGeometry<EpeckKernel>>(input, Kernel::Epeck, features);
}

}  // namespace mixquad
