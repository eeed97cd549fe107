// The geometry layer's interface: the validated domain and the exact queries the quadtree
// pipeline asks of it. The implementation (CgalGeometry<K>) is a template on the CGAL kernel,
// instantiated once per kernel in its own translation unit; nothing outside src/geometry/
// names a CGAL type. A virtual interface (rather than templating the whole pipeline) keeps
// the quadtree stages compiled once and lets a checking wrapper compare two kernels.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "mixquad/input.hpp"
#include "mixquad/options.hpp"
#include "core/box.hpp"

namespace mixquad {

// No region: outside the domain.
constexpr std::int32_t kNoRegion = -1;
// Boundary::next of the last point of an open chain: no segment starts there.
constexpr std::uint32_t kChainEnd = std::numeric_limits<std::uint32_t>::max();

// One region of the domain: a face of the loops' nesting (the inside of a loop, minus the loops
// directly inside it) that is not a hole. Regions are numbered in loop order.
struct Region {
  std::int32_t label = 0;     // its seed's label (Triangle's regional attribute), 0 without one
  double max_area = 0.0;      // its seed's element area bound, 0 for none
  double area = 0.0;
};

// The validated, oriented domain boundary: closed loops, and open chains between junctions
// (vertices where three or more chains meet, the T- and X-junctions of interfaces). Every loop
// and chain has the domain on its left; an interface (the domain on both sides, between two
// regions) that is a loop runs counter-clockwise, its inner region on the left. A junction
// appears once in every chain it ends: its copies share their input vertex and `first_copy`.
struct Boundary {
  std::vector<Point2> points;               // loop vertices, loop after loop
  std::vector<std::uint32_t> loop_offset{0};  // loop k: points[loop_offset[k] .. loop_offset[k+1])
  std::vector<std::uint32_t> next;          // per point: its successor in the loop, kChainEnd at a chain's end
  std::vector<std::uint32_t> loop;          // per point: its loop or chain
  std::vector<std::uint32_t> first_copy;    // per point: the first point at its junction, itself off junctions
  std::vector<std::uint8_t> is_feature;     // per point: sharp vertex
  std::vector<std::uint32_t> input_vertex;  // per point: index in the input file
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  double area = 0;                          // domain area
  std::vector<Region> regions;              // at least one
  std::vector<std::int32_t> left_region;    // per loop: the region on its left
  std::vector<std::int32_t> right_region;   // per loop: the region on its right, kNoRegion but for interfaces
  // The smallest distance from a loop vertex to a segment not incident to it, where that is
  // below 1e-6 of the diagonal (as meshcheck.py measures it); infinity otherwise.
  double min_separation = std::numeric_limits<double>::infinity();

  std::size_t num_loops() const { return loop_offset.size() - 1; }
  bool is_closed(std::uint32_t loop) const { return next[loop_offset[loop + 1] - 1] != kChainEnd; }
  // Whether point v starts or ends an open chain (a copy of a junction, or a constraint's end).
  bool is_chain_end(std::uint32_t v) const { return next[v] == kChainEnd || previous(v) == kChainEnd; }
  bool has_junctions() const { return std::find(next.begin(), next.end(), kChainEnd) != next.end(); }
  bool is_interface(std::uint32_t loop) const { return right_region[loop] != kNoRegion; }
  // A chain with one region on both sides: an internal constraint.
  bool is_constraint(std::uint32_t loop) const { return left_region[loop] == right_region[loop]; }
  std::size_t num_constraints() const {
    std::size_t n = 0;
    for (std::uint32_t l = 0; l < num_loops(); ++l) n += is_constraint(l);
    return n;
  }
  bool has_constraints() const { return num_constraints() > 0; }
  // The loops the domain lies on one side of: those the mesh's boundary edges must follow.
  std::size_t num_outer_loops() const {
    return static_cast<std::size_t>(std::count(right_region.begin(), right_region.end(), kNoRegion));
  }
  // Segment s runs from points[s] to its loop successor; segments and points share indices,
  // and the last point of a chain starts no segment.
  bool starts_segment(std::uint32_t s) const { return next[s] != kChainEnd; }
  // The segment before s in its loop or chain, kChainEnd at a chain's start.
  std::uint32_t previous(std::uint32_t s) const {
    const std::uint32_t l = loop[s];
    if (s != loop_offset[l]) return s - 1;
    return is_closed(l) ? loop_offset[l + 1] - 1 : kChainEnd;
  }
  // The largest coordinate magnitude, and the spacing of doubles there (one ulp): how near two
  // points of this input can be and still differ.
  double largest_coordinate() const { return std::max({std::abs(xmin), std::abs(xmax), std::abs(ymin), std::abs(ymax)}); }
  double coordinate_ulp() const {
    return std::nextafter(largest_coordinate(), std::numeric_limits<double>::infinity()) - largest_coordinate();
  }
};

// The point a + t (b - a), rounded once where b - a is exact (ends within a factor of two of
// each other, as on any short piece far from the origin): within half an ulp of the segment
// then, where a plain a + t * (b - a) may fall an ulp or two off it.
inline Point2 point_along(const Point2& a, const Point2& b, double t) {
  return Point2{std::fma(t, b.x - a.x, a.x), std::fma(t, b.y - a.y, a.y)};
}

// The parameter t of the point a + t (b - a) of the line through a and b nearest to p.
inline double parameter_along(const Point2& a, const Point2& b, const Point2& p) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return ((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy);
}

// The length below which two points of a mesh of this boundary count as one: 1e-9 of the
// diagonal, or a hundredth of min_separation where the input's own features are closer, and
// never below one ulp of the largest coordinate (meshcheck.py's length tolerance). The mesh
// checker finds duplicate and hanging nodes with it, and boundary fitting keeps the points it
// constructs twice as far from other walls.
double length_tolerance(const Boundary& boundary);

// How far from every other wall boundary fitting constructs points: eight ulps of the largest
// coordinate, and twice the length tolerance. Walls closer than this keep only their input
// vertices, so elements along them may be flat (make_geometry warns).
double wall_clearance(const Boundary& boundary);

struct ClosestPoint {
  Point2 point;
  std::uint32_t segment = 0;
  double distance = 0.0;
};

class Geometry {
 public:
  virtual ~Geometry() = default;
  const Boundary& boundary() const { return boundary_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  void add_warning(std::string warning) { warnings_.push_back(std::move(warning)); }
  virtual Kernel kernel() const = 0;
  // With --verify-predicates, stages that decide on a kernel of their own (the band's
  // triangulation) count their decisions and report them here.
  virtual bool counts_decisions() const { return false; }
  virtual void record_decisions(const char* /*query*/, std::size_t /*calls*/, std::size_t /*disagreements*/) const {}

  // Boundary segments that meet the open box, found with the AABB tree.
  virtual void segments_in_open_box(const Box& box, std::vector<std::uint32_t>& out) const = 0;
  // Boundary segments whose bounding boxes meet the closed box (a superset of those that
  // meet it), sorted.
  virtual void segments_near_box(const Box& box, std::vector<std::uint32_t>& out) const = 0;
  // The candidates (sorted) that meet the open box, appended to out in the same order.
  virtual void filter_segments_in_open_box(const Box& box, const std::uint32_t* first,
                                           const std::uint32_t* last,
                                           std::vector<std::uint32_t>& out) const = 0;
  // The candidates (sorted) that meet the closed box (touching its edges counts), appended in
  // the same order.
  virtual void filter_segments_meeting_closed_box(const Box& box, const std::uint32_t* first,
                                                  const std::uint32_t* last,
                                                  std::vector<std::uint32_t>& out) const = 0;
  // The region p lies in, kNoRegion outside the domain; p must not lie on the boundary.
  virtual std::int32_t region_at(const Point2& p) const = 0;
  // Whether p lies in the domain; p must not lie on the boundary.
  bool contains(const Point2& p) const { return region_at(p) != kNoRegion; }
  // Whether p lies exactly on a boundary segment.
  virtual bool on_boundary(const Point2& p) const = 0;
  // The boundary point nearest to p (AABB tree search; the point is constructed, so it is
  // rounded with the inexact kernels).
  virtual ClosestPoint closest_point(const Point2& p) const = 0;
  // Whether any of the candidate segments meets the open interior of the convex polygon
  // (counter-clockwise vertices), or has a vertex inside one of its edges (between the
  // polygon's corners): anything but touching at the corners or running along whole edges.
  virtual bool meets_convex_polygon(const Point2* polygon, int n, const std::uint32_t* first,
                                    const std::uint32_t* last) const = 0;

  // Measures Boundary::min_separation with the segment queries (make_geometry calls it once);
  // returns the vertex that closest to a segment not its own (UINT32_MAX if none is near).
  std::uint32_t measure_min_separation();

 protected:
  Boundary boundary_;
  std::vector<std::string> warnings_;
};

// The constraint (a chain with one region on both sides) that the edge pq lies along: p, q and
// their midpoint within `tolerance` of it (the midpoint an ulp more, for its rounding), on one
// segment or across a vertex; kChainEnd for none. `near` is scratch storage.
std::uint32_t constraint_along(const Geometry& g, const Point2& p, const Point2& q, double tolerance,
                               std::vector<std::uint32_t>& near);

// The exact orientation of (a, b, c) on the input doubles: +1 left turn, -1 right turn, 0
// collinear (CGAL's filtered exact predicate), for the checkers outside the geometry layer.
int exact_orientation(const Point2& a, const Point2& b, const Point2& c);

// A shape refinement asks about (-r region, -w drawing): which quadrant boxes it meets.
class RefinementShape {
 public:
  virtual ~RefinementShape() = default;
  // Whether the closed box meets a segment of the shape or, for a region, lies inside it.
  virtual bool meets_box(const Box& box) const = 0;
};

// A region: closed loops validated like a domain (InputError otherwise).
std::unique_ptr<RefinementShape> make_region_shape(const InputPolylines& loops, Kernel kernel);
// A drawing: any segments, open polylines allowed; indices must be in range and no segment
// may have zero length (InputError naming the line).
std::unique_ptr<RefinementShape> make_drawing_shape(const InputPolylines& drawing, Kernel kernel);
// One per kernel translation unit: the drawing's segments as point pairs.
std::unique_ptr<RefinementShape> make_drawing_shape_fast(const std::vector<std::array<Point2, 2>>& segments);
std::unique_ptr<RefinementShape> make_drawing_shape_epick(const std::vector<std::array<Point2, 2>>& segments);
std::unique_ptr<RefinementShape> make_drawing_shape_epeck(const std::vector<std::array<Point2, 2>>& segments);

// Adds the constraints' segments to the domain's (before assemble_loops): open polylines the
// mesh must follow, inside a region (one region on both sides) or ending on its boundary. A
// constraint vertex at a domain vertex's coordinates is that vertex, and one lying exactly on a
// domain segment splits it (a T-junction); so does a domain vertex on a constraint segment.
// InputError (naming the constraint file) for a segment with a missing vertex or zero length.
void add_constraints(InputPolylines& domain, const std::vector<InputPolylines>& constraints);

// Validates the input (self-intersection, crossing or touching loops, hole points, region
// seeds, empty domain; InputError on failure), orients the loops, labels the regions, detects
// features and builds the queries.
std::unique_ptr<Geometry> make_geometry(const InputPolylines& input, Kernel kernel,
                                        const FeatureAngles& features);

// One per kernel translation unit.
std::unique_ptr<Geometry> make_geometry_fast(const InputPolylines&, const FeatureAngles&);
std::unique_ptr<Geometry> make_geometry_epick(const InputPolylines&, const FeatureAngles&);
std::unique_ptr<Geometry> make_geometry_epeck(const InputPolylines&, const FeatureAngles&);

}  // namespace mixquad
