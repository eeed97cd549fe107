#include "conform/transition_patterns.hpp"

#include <array>
#include <initializer_list>

namespace mixquad {

namespace {

using Table = std::array<TransitionPattern, 16>;

TransitionPattern make(std::initializer_list<std::initializer_list<int>> elements) {
  TransitionPattern p;
  for (const auto& e : elements) {
    PatternElement& out = p.element[p.count++];
    for (int n : e) out.node[out.size++] = static_cast<std::uint8_t>(n);
  }
  return p;
}

// A quarter turn counter-clockwise: corner k -> k+1, midpoint 4+k -> 4+(k+1), centre fixed.
int rotate_node(int n) { return n == kCentreNode ? n : n < 4 ? (n + 1) % 4 : 4 + (n - 3) % 4; }
unsigned rotate_mask(unsigned m) { return ((m << 1) | (m >> 3)) & 15u; }

TransitionPattern rotate(const TransitionPattern& p) {
  TransitionPattern r = p;
  for (int e = 0; e < r.count; ++e)
    for (int k = 0; k < r.element[e].size; ++k) r.element[e].node[k] = static_cast<std::uint8_t>(rotate_node(p.element[e].node[k]));
  return r;
}

// Fills the table from the canonical masks: every mask is a rotation of one of them.
Table build(std::initializer_list<std::pair<unsigned, TransitionPattern>> canonical) {
  Table t{};
  for (const auto& [mask, pattern] : canonical) {
    unsigned m = mask;
    TransitionPattern p = pattern;
    for (int turn = 0; turn < 4; ++turn, m = rotate_mask(m), p = rotate(p)) t[m] = p;
  }
  return t;
}

// MixedQuadTree's six patterns: fans from the midpoints, a centre diamond for four splits.
const Table& reference_table() {
  static const Table t = build({
      {0b0000, make({{0, 1, 2, 3}})},
      {0b0001, make({{0, 4, 3}, {4, 2, 3}, {4, 1, 2}})},
      {0b0011, make({{0, 4, 3}, {4, 5, 3}, {5, 2, 3}, {4, 1, 5}})},
      {0b0101, make({{0, 4, 6, 3}, {4, 1, 2, 6}})},
      {0b1011, make({{0, 4, 7}, {4, 5, 7}, {4, 1, 5}, {7, 5, 2, 3}})},
      {0b1111, make({{0, 4, 7}, {4, 1, 5}, {5, 2, 6}, {6, 3, 7}, {4, 5, 6, 7}})},
  });
  return t;
}

// Quad-rich patterns through the centre node: one split edge gives two quads and a
// right-angled triangle, two adjacent ones three quads, three split edges three quads and a
// triangle, four split edges four quads. Worst angle 45 degrees, worst quad scaled Jacobian
// sin 45 = 0.71 (the reference's fans go down to 26.6 degrees).
const Table& quad_rich_table() {
  static const Table t = build({
      {0b0000, make({{0, 1, 2, 3}})},
      {0b0001, make({{0, 4, 8, 3}, {4, 1, 2, 8}, {8, 2, 3}})},
      {0b0011, make({{0, 4, 8, 3}, {4, 1, 5, 8}, {8, 5, 2, 3}})},
      {0b0101, make({{0, 4, 6, 3}, {4, 1, 2, 6}})},
      {0b1011, make({{0, 4, 8, 7}, {4, 1, 5, 8}, {7, 8, 2, 3}, {8, 5, 2}})},
      {0b1111, make({{0, 4, 8, 7}, {4, 1, 5, 8}, {8, 5, 2, 6}, {7, 8, 6, 3}})},
  });
  return t;
}

}  // namespace

const TransitionPattern& transition_pattern(TransitionStyle style, unsigned mask) {
  const Table& t = style == TransitionStyle::Reference ? reference_table() : quad_rich_table();
  return t[mask & 15u];
}

}  // namespace mixquad
