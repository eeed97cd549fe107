// How a mesh node may move: boundary fitting says it, smoothing obeys it.
#pragma once

#include <cstdint>

namespace mixquad {

struct NodeMotion {
  enum class Kind : std::uint8_t { Fixed, Free, Sliding };
  Kind kind = Kind::Fixed;
  // For Sliding: the node stays on the straight piece between boundary points a and b.
  std::uint32_t a = 0, b = 0;
};

}  // namespace mixquad
