// How a mesh node may move: boundary fitting says it, smoothing obeys it.
#pragma once

#include <cstdint>
#include <functional>

#include "mixquad/input.hpp"

namespace mixquad {

struct NodeMotion {
  enum class Kind : std::uint8_t { Fixed, Free, Sliding };
  static constexpr std::uint32_t kNoVertex = 0xFFFFFFFFu;
  Kind kind = Kind::Fixed;
  // For Sliding: the node stays on the straight piece between boundary points a and b.
  std::uint32_t a = 0, b = 0;
  // For Fixed: the boundary point (input vertex) the node is, if it is one.
  std::uint32_t vertex = kNoVertex;
};

// How a node between the two fixed input vertices i and j, on the input, may move: along their
// chord if they are its ends, else not at all.
using MotionBetween = std::function<NodeMotion(std::uint32_t i, std::uint32_t j)>;

// Whether a sliding node may move to a point of its piece (empty: anywhere on it).
using SlideCheck = std::function<bool(const Point2& p, const NodeMotion& motion)>;

}  // namespace mixquad
