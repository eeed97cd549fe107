// The Geometry implementation and the drawing shape on Exact_predicates_exact_constructions_kernel.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include "geometry/cgal_drawing.hpp"
#include "geometry/cgal_geometry.hpp"

namespace mixquad {

using EpeckKernel = CGAL::Exact_predicates_exact_constructions_kernel;
template class CgalGeometry<EpeckKernel>;

std::unique_ptr<Geometry> make_geometry_epeck(const InputPolylines& input, const FeatureAngles& features) {
  return std::make_unique<CgalGeometry<EpeckKernel>>(input, Kernel::Epeck, features);
}

std::unique_ptr<RefinementShape> make_drawing_shape_epeck(const std::vector<std::array<Point2, 2>>& segments) {
  return std::make_unique<DrawingShape<EpeckKernel>>(segments);
}

}  // namespace mixquad
