// A constrained Delaunay triangulation of a planar straight-line graph (CGAL's, with exact
// constructions), behind a CGAL-free interface. The boundary band mesher uses it.
//
// Points placed on a segment are constructed exactly on it (a + t (b - a) in exact arithmetic)
// and rounded only in the result: rounded first, they would sit a hair off their segment and
// the triangulation would fill the hair with slivers.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "mixquad/input.hpp"

namespace mixquad {

struct TriangulationPoint {
  Point2 xy;  // the point, or its rounded position when it lies on a segment
  // On a segment: the point is points[a] + t (points[b] - points[a]), a and b being earlier
  // explicit points.
  std::uint32_t a = 0xFFFFFFFFu, b = 0xFFFFFFFFu;
  double t = 0.0;
  bool used = true;  // false: left out of the triangulation (and of every triangle)
};

struct TriangulationResult {
  // The input points first, in order; then any point the triangulation had to add where two
  // constraints overlap.
  std::vector<Point2> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise
  // Triangles connected without crossing a constraint share a region id.
  std::vector<std::uint32_t> region;
  std::uint32_t num_regions = 0;
};

// Triangulates the convex hull of the points; constraint edges (point index pairs) appear as
// edges (split where points lie on them).
TriangulationResult constrained_triangulation(const std::vector<TriangulationPoint>& points,
                                              const std::vector<std::array<std::uint32_t, 2>>& constraints);

}  // namespace mixquad
