#include "geometry/geometry.hpp"

namespace mixquad {

std::unique_ptr<Geometry> make_geometry(const InputPolylines& input, Kernel kernel,
                                        const FeatureAngles& features) {
  switch (kernel) {
    case Kernel::Fast: return make_geometry_fast(input, features);
    case Kernel::Epeck: return make_geometry_epeck(input, features);
    case Kernel::Epick: break;
  }
  return make_geometry_epick(input, features);
}

}  // namespace mixquad
