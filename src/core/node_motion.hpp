// How a mesh node may move: boundary fitting says it, smoothing obeys it.
#pragma once

#include <cstdint>
#include <functional>

#include "mixquad/input.hpp"

namespace mixquad {

struct NodeMotion {
  enum class Kind : std::uint8_t { Fixed, Free, Sliding };
  Kind kind = Kind::Fixed;
  // For Sliding: the node stays on the straight piece between boundary points a and b.
  std::uint32_t a = 0, b = 0;
};

// Whether a sliding node may move to a point of its piece (empty: anywhere on it).
using SlideCheck = std::function<bool(const Point2& p, const NodeMotion& motion)>;

}  // namespace mixquad
