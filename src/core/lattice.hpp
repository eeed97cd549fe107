// The quadtree lattice's constants and its Morton order: what the quadtree, its file format
// and the stages above share.
#pragma once

#include <cstdint>

namespace mixquad {

// Depth of the lattice below the root squares.
constexpr int kMaxDepth = 23;
// Deepest level a leaf can have: one above the lattice's, so that the midpoints of its sides
// and its centre (transition patterns use them) are lattice points too.
constexpr int kMaxLeafLevel = kMaxDepth - 1;
// At most this many root squares along an axis (keeps lattice coordinates below 2^31).
constexpr int kMaxRootsPerAxis = 256;

// Interleaves the bits of x (even positions) and y (odd positions).
inline std::uint64_t morton_key(std::uint32_t x, std::uint32_t y) {
  auto spread = [](std::uint32_t v) {
    std::uint64_t b = v;
    b = (b | (b << 16)) & 0x0000FFFF0000FFFFull;
    b = (b | (b << 8)) & 0x00FF00FF00FF00FFull;
    b = (b | (b << 4)) & 0x0F0F0F0F0F0F0F0Full;
    b = (b | (b << 2)) & 0x3333333333333333ull;
    b = (b | (b << 1)) & 0x5555555555555555ull;
    return b;
  };
  return spread(x) | (spread(y) << 1);
}

}  // namespace mixquad
