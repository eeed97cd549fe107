// Transition patterns: how a quadrant whose edges carry midpoints becomes conforming elements.
//
// Local node numbering (a quadrant seen with y up):
//
//     3 ----- 6 ----- 2
//     |               |
//     7       8       5        corners 0..3, edge midpoints 4..7, centre 8
//     |               |
//     0 ----- 4 ----- 1
//
// Edge e (0 bottom, 1 right, 2 top, 3 left) runs from corner e to corner e+1 and has midpoint
// 4+e; bit e of the split mask says that midpoint is a node. Each table has 16 entries indexed
// by the mask; every entry is a list of counter-clockwise elements.
#pragma once

#include <cstdint>

#include "mixquad/options.hpp"

namespace mixquad {

constexpr int kCentreNode = 8;

struct PatternElement {
  std::uint8_t size = 0;  // 3 or 4
  std::uint8_t node[4] = {0, 0, 0, 0};
};

struct TransitionPattern {
  std::uint8_t count = 0;
  PatternElement element[5];
};

// The pattern for a split mask (0..15) in the chosen style.
const TransitionPattern& transition_pattern(TransitionStyle style, unsigned mask);

}  // namespace mixquad
