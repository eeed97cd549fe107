// Element measures on plain doubles, one copy each: they measure and rank, they decide
// nothing about topology (exact predicates do that). Corners are given as the node o and its
// two neighbours, `next` (counter-clockwise after o) and `prev`.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "mixquad/input.hpp"
#include "mixquad/mesh.hpp"

namespace mixquad {

// The angle between the directions o->a and o->b, in [0, 180] degrees.
inline double corner_angle_deg(const Point2& o, const Point2& a, const Point2& b) {
  const double ux = a.x - o.x, uy = a.y - o.y, vx = b.x - o.x, vy = b.y - o.y;
  return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * (180.0 / 3.14159265358979323846);
}

// The average of a cell's nodes: inside it, for the convex cells a valid mesh has.
inline Point2 cell_centroid(const Mesh& m, std::size_t c) {
  Point2 centroid{0, 0};
  const std::size_t n = m.cell_size(c);
  for (std::size_t k = 0; k < n; ++k) {
    centroid.x += m.xy[2 * m.cell_begin(c)[k]] / double(n);
    centroid.y += m.xy[2 * m.cell_begin(c)[k] + 1] / double(n);
  }
  return centroid;
}

// The signed area of the polygon nodes[0..n) (positive counter-clockwise): the shoelace about
// the first node, whose smaller products cancel less far from the origin.
inline double polygon_signed_area(const double* xy, const std::uint32_t* nodes, std::size_t n) {
  const double ox = xy[2 * nodes[0]], oy = xy[2 * nodes[0] + 1];
  double twice = 0.0;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double ax = xy[2 * nodes[k]] - ox, ay = xy[2 * nodes[k] + 1] - oy;
    const double bx = xy[2 * nodes[k + 1]] - ox, by = xy[2 * nodes[k + 1] + 1] - oy;
    twice += ax * by - ay * bx;
  }
  return 0.5 * twice;
}

inline double distance(const Point2& a, const Point2& b) { return std::hypot(b.x - a.x, b.y - a.y); }

// The distance from p to the segment a-b (to a where the segment has no length), measured from
// a: near a at a large offset p - a is exact, where the foot point a + t (b - a) would round to
// the offset's ulp and put a point on the segment up to an ulp off it.
inline double distance_to_segment(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double wx = p.x - a.x, wy = p.y - a.y;
  const double t = len2 > 0 ? std::clamp((wx * dx + wy * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(wx - t * dx, wy - t * dy);
}

// The signed sine of the corner at o of a counter-clockwise cell: positive for a convex corner,
// negative for a reflex one; 0 (degenerate) where an edge has no length.
inline double corner_sine(const double* o, const double* next, const double* prev) {
  const double ux = next[0] - o[0], uy = next[1] - o[1], vx = prev[0] - o[0], vy = prev[1] - o[1];
  const double len2 = (ux * ux + uy * uy) * (vx * vx + vy * vy);
  return len2 > 0 ? (ux * vy - uy * vx) / std::sqrt(len2) : 0.0;
}

// The smallest corner sine of the polygon nodes[0..n) (counter-clockwise), capped at 1.
inline double worst_corner_sine(const double* xy, const std::uint32_t* nodes, std::size_t n) {
  double worst = 1.0;
  for (std::size_t i = 0; i < n; ++i)
    worst = std::min(worst, corner_sine(&xy[2 * nodes[i]], &xy[2 * nodes[(i + 1) % n]], &xy[2 * nodes[(i + n - 1) % n]]));
  return worst;
}

// The scaled Jacobian: the smallest corner sine, triangles scaled by 1 / sin 60 (Verdict), so
// that squares and equilateral triangles score 1 and inverted or degenerate cells <= 0.
constexpr double kOneOverSin60 = 1.1547005383792515;
inline double scaled_jacobian(const double* xy, const std::uint32_t* nodes, std::size_t n) {
  const double sine = worst_corner_sine(xy, nodes, n);
  return n == 3 ? sine * kOneOverSin60 : sine;
}

}  // namespace mixquad
