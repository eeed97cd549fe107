// A constrained Delaunay triangulation of a planar straight-line graph (CGAL's, on the kernel
// chosen), behind a CGAL-free interface. The boundary band mesher uses it.
//
// On Epeck, points placed on a segment are constructed exactly on it (a + t (b - a) in exact
// arithmetic) and rounded only in the result. On the kernels with double coordinates they are
// rounded first, a hair off their segment, and are inserted into the constrained edge they
// belong to all the same (a plain insertion would fill the hair with a flat triangle).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "mixquad/input.hpp"
#include "mixquad/options.hpp"

namespace mixquad {

struct TriangulationPoint {
  Point2 xy;  // the point, or its rounded position when it lies on a segment
  // On a segment: the point is points[a] + t (points[b] - points[a]), a and b being earlier
  // explicit points.
  std::uint32_t a = 0xFFFFFFFFu, b = 0xFFFFFFFFu;
  double t = 0.0;
  bool used = true;  // false: left out of the triangulation (and of every triangle)
};

// Delaunay refinement of some regions (Ruppert's algorithm, bounded): a triangle with an angle
// below min_angle_deg gets its circumcentre, unless that point would encroach a constrained
// edge; then a splittable edge is split at its midpoint instead, and a frozen one is left.
struct RefinementRequest {
  // Whether the region containing this point is to be refined (asked once per region and pass).
  std::function<bool(const Point2&)> refine_region;
  // Constraint edges given as frozen (point pairs, any order) are never split.
  std::vector<std::array<std::uint32_t, 2>> frozen;
  // The local element size at a point (the quadtree's cell size there): how far the points
  // that open a gap too small to refine go from it, and (an eighth of it) the shortest piece
  // a constrained edge is split into there. Empty: gaps are left as they are, and edges are
  // split down to 2 min_edge_length.
  std::function<double(const Point2&)> local_size;
  // Whether a point may be put on the constraint between these two input points (refinement
  // splits, gap openings): constructed points keep clear of other walls. Empty: anywhere.
  std::function<bool(const Point2&, const std::array<std::uint32_t, 2>&)> may_place_on_constraint;
  double min_angle_deg = 20.0;
  // Then refined towards this angle with half the budget again (none where it is not larger).
  double goal_angle_deg = 0.0;
  double min_edge_length = 0.0;  // triangles with a shorter edge are left as they are
  std::size_t max_points = 0;    // budget of added points
};

struct TriangulationResult {
  // The input points first, in order; then the points the triangulation added (where two
  // constraints overlap, or by refinement).
  std::vector<Point2> points;
  // Per added point: the two input points of the constraint it was put on (kNone, kNone for
  // none), whether refinement put it in a region's interior, and whether it opens a gap (it
  // must stay where it is: smoothing would pull it back towards the gap's sliver).
  struct Added {
    std::array<std::uint32_t, 2> on;
    bool interior;
    bool pinned;
  };
  std::vector<Added> added;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise
  // Triangles connected without crossing a constraint share a region id.
  std::vector<std::uint32_t> region;
  std::uint32_t num_regions = 0;
};

// The triangulation's decisions (--verify-predicates): how many orientation and in-circle
// tests it made and, under --kernel fast, how many of them plain doubles decide otherwise than
// the exact predicates it uses all the same (walks on plain doubles can cycle forever).
struct TriangulationTally {
  struct Count {
    std::size_t calls = 0, disagreements = 0;
  };
  Count orientation, in_circle;
};

// Triangulates the convex hull of the points; constraint edges (point index pairs) appear as
// edges (split where points lie on them). Epeck decides with exact constructions; Epick, and
// Fast too, with exact predicates on doubles. With a tally, the decisions are counted into it.
TriangulationResult constrained_triangulation(const std::vector<TriangulationPoint>& points,
                                              const std::vector<std::array<std::uint32_t, 2>>& constraints,
                                              const RefinementRequest* refinement = nullptr,
                                              Kernel kernel = Kernel::Epeck, TriangulationTally* tally = nullptr);

// The same on one kernel each (constrained_triangulation_<kernel>.cpp); compare_with_doubles
// counts, into the tally, the decisions plain doubles would get wrong.
TriangulationResult constrained_triangulation_epick(const std::vector<TriangulationPoint>& points,
                                                    const std::vector<std::array<std::uint32_t, 2>>& constraints,
                                                    const RefinementRequest* refinement, TriangulationTally* tally,
                                                    bool compare_with_doubles);
TriangulationResult constrained_triangulation_epeck(const std::vector<TriangulationPoint>& points,
                                                    const std::vector<std::array<std::uint32_t, 2>>& constraints,
                                                    const RefinementRequest* refinement, TriangulationTally* tally,
                                                    bool compare_with_doubles);

}  // namespace mixquad
