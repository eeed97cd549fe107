// An AABB tree over the boundary segments. CGAL 5.5 ships AABB traits for 3D only, so the
// segments are lifted to the plane z = 0; this header is the one place that knows. Queries
// return candidate segment indices (a superset of the exact answer); callers decide with 2D
// predicates.
//
// The tree lives on doubles even for an exact-construction kernel: every segment end is an
// input point (a double), so its lifted copy is exact and the box and ray culling decide the
// same as on exact numbers, without a lazy-exact number per node and per query.
#pragma once

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstdint>
#include <iterator>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "mixquad/input.hpp"

namespace mixquad {

template <class K>
class SegmentTree {
 public:
  using Point_2 = typename K::Point_2;

  // Segment s runs from pts[s] to pts[next[s]].
  void build(const std::vector<Point_2>& pts, const std::vector<std::uint32_t>& next) {
    segments_.clear();
    segments_.reserve(pts.size());
    for (std::size_t s = 0; s < pts.size(); ++s)
      segments_.emplace_back(lift(pts[s]), lift(pts[next[s]]));
    build_tree();
  }
  // Segment s runs from ends[s].first to ends[s].second.
  void build(const std::vector<std::pair<Point_2, Point_2>>& ends) {
    segments_.clear();
    segments_.reserve(ends.size());
    for (const auto& [a, b] : ends) segments_.emplace_back(lift(a), lift(b));
    build_tree();
  }

  // Segments whose closed bounding boxes meet the closed box b.
  void overlapping(const CGAL::Bbox_2& b, std::vector<std::uint32_t>& out) const {
    const typename CullKernel::Iso_cuboid_3 query(Point_3(b.xmin(), b.ymin(), -1), Point_3(b.xmax(), b.ymax(), 1));
    collect(query, out);
  }

  // The segment nearest to p and the nearest point on it, both found in double precision.
  std::pair<Point2, std::uint32_t> closest_point(const Point_2& p) const {
    const auto [point, id] = tree_->closest_point_and_primitive(lift(p));
    return {Point2{point.x(), point.y()}, static_cast<std::uint32_t>(id - segments_.begin())};
  }

  // The box of all segments.
  CGAL::Bbox_3 bbox() const { return tree_->bbox(); }

  // Segments that meet the closed ray from p along the axis direction (dx, dy).
  void crossing_ray(const Point_2& p, int dx, int dy, std::vector<std::uint32_t>& out) const {
    const typename CullKernel::Ray_3 query(lift(p), typename CullKernel::Vector_3(dx, dy, 0));
    collect(query, out);
  }

 private:
  // A kernel on doubles culls on itself (plain doubles stay plain for the fast kernel).
  using CullKernel = std::conditional_t<std::is_same_v<typename K::FT, double>, K, CGAL::Epick>;
  using Point_3 = typename CullKernel::Point_3;
  using Segment_3 = typename CullKernel::Segment_3;
  using Iterator = typename std::vector<Segment_3>::const_iterator;
  using Primitive = CGAL::AABB_segment_primitive<CullKernel, Iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<CullKernel, Primitive>>;

  static Point_3 lift(const Point_2& p) { return Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), 0); }
  void build_tree() {
    tree_ = std::make_unique<Tree>(segments_.begin(), segments_.end());
    tree_->build();
  }

  template <class Query>
  void collect(const Query& query, std::vector<std::uint32_t>& out) const {
    hits_.clear();
    tree_->all_intersected_primitives(query, std::back_inserter(hits_));
    for (Iterator it : hits_) out.push_back(static_cast<std::uint32_t>(it - segments_.begin()));
  }

  std::vector<Segment_3> segments_;
  std::unique_ptr<Tree> tree_;
  mutable std::vector<Iterator> hits_;  // scratch; queries are not concurrent
};

}  // namespace mixquad
