// The Geometry implementation and the drawing shape on Simple_cartesian<double>: fast, not robust.
#include <CGAL/Simple_cartesian.h>

#include "geometry/cgal_drawing.hpp"
#include "geometry/cgal_geometry.hpp"

namespace mixquad {

using FastKernel = CGAL::Simple_cartesian<double>;
template class CgalGeometry<FastKernel>;

std::unique_ptr<Geometry> make_geometry_fast(const InputPolylines& input, const FeatureAngles& features) {
  return std::make_unique<CgalGeometry<FastKernel>>(input, Kernel::Fast, features);
}

std::unique_ptr<RefinementShape> make_drawing_shape_fast(const std::vector<std::array<Point2, 2>>& segments) {
  return std::make_unique<DrawingShape<FastKernel>>(segments);
}

}  // namespace mixquad
