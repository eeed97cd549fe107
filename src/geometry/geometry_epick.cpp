// The Geometry implementation and the drawing shape on Exact_predicates_inexact_constructions_kernel.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "geometry/cgal_drawing.hpp"
#include "geometry/cgal_geometry.hpp"

namespace mixquad {

using EpickKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
template class CgalGeometry<EpickKernel>;

std::unique_ptr<Geometry> make_geometry_epick(const InputPolylines& input, const FeatureAngles& features) {
  return std::make_unique<CgalGeometry<EpickKernel>>(input, Kernel::Epick, features);
}

std::unique_ptr<RefinementShape> make_drawing_shape_epick(const std::vector<std::array<Point2, 2>>& segments) {
  return std::make_unique<DrawingShape<EpickKernel>>(segments);
}

int exact_orientation(const Point2& a, const Point2& b, const Point2& c) {
  using P = EpickKernel::Point_2;
  return static_cast<int>(CGAL::orientation(P(a.x, a.y), P(b.x, b.y), P(c.x, c.y)));
}

}  // namespace mixquad
