// An AABB tree over the boundary segments. CGAL 5.5 ships AABB traits for 3D only, so the
// segments are lifted to the plane z = 0; this header is the one place that knows. Queries
// return candidate segment indices (a superset of the exact answer); callers decide with 2D
// predicates.
//
// The tree lives on doubles even for an exact-construction kernel: every segment end is an
// input point (a double), so its lifted copy and its bounding box are exact, and culling by
// bounding boxes gives the same candidates as on exact numbers, without a lazy-exact number
// per node and per query. Only the nearest-point search computes (in double precision).
#pragma once

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cstdint>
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

  // Segment s runs from pts[s] to pts[next[s]]; a point whose next is `no_segment` (the end
  // of an open chain) starts none.
  void build(const std::vector<Point_2>& pts, const std::vector<std::uint32_t>& next, std::uint32_t no_segment) {
    segments_.clear();
    segment_id_.clear();
    segments_.reserve(pts.size());
    for (std::size_t s = 0; s < pts.size(); ++s) {
      if (next[s] == no_segment) continue;
      segments_.emplace_back(lift(pts[s]), lift(pts[next[s]]));
      segment_id_.push_back(static_cast<std::uint32_t>(s));
    }
    build_tree();
  }
  // Segment s runs from ends[s].first to ends[s].second.
  void build(const std::vector<std::pair<Point_2, Point_2>>& ends) {
    segments_.clear();
    segment_id_.clear();
    segments_.reserve(ends.size());
    for (const auto& [a, b] : ends) {
      segment_id_.push_back(static_cast<std::uint32_t>(segments_.size()));
      segments_.emplace_back(lift(a), lift(b));
    }
    build_tree();
  }

  // Segments whose closed bounding boxes meet the closed box b.
  void overlapping(const CGAL::Bbox_2& b, std::vector<std::uint32_t>& out) const {
    collect(CGAL::Bbox_3(b.xmin(), b.ymin(), 0, b.xmax(), b.ymax(), 0), out);
  }

  // The segment nearest to p and the nearest point on it, both found in double precision.
  std::pair<Point2, std::uint32_t> closest_point(const Point_2& p) const {
    const auto [point, id] = tree_->closest_point_and_primitive(lift(p));
    return {Point2{point.x(), point.y()}, segment_id_[static_cast<std::size_t>(id - segments_.begin())]};
  }

  // The box of all segments.
  CGAL::Bbox_3 bbox() const { return tree_->bbox(); }

  // Segments whose bounding boxes meet the closed ray from p along the axis direction (dx, dy):
  // within the tree's box, that ray is a flat box from p to the far side.
  void crossing_ray(const Point_2& p, int dx, int dy, std::vector<std::uint32_t>& out) const {
    const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y());
    const CGAL::Bbox_3 all = bbox();
    const double x_far = dx > 0 ? std::max(x, all.xmax()) : dx < 0 ? std::min(x, all.xmin()) : x;
    const double y_far = dy > 0 ? std::max(y, all.ymax()) : dy < 0 ? std::min(y, all.ymin()) : y;
    collect(CGAL::Bbox_3(std::min(x, x_far), std::min(y, y_far), 0, std::max(x, x_far), std::max(y, y_far), 0), out);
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
    boxes_.clear();
    boxes_.reserve(segments_.size());
    for (const Segment_3& s : segments_) boxes_.push_back(s.bbox());
    tree_ = std::make_unique<Tree>(segments_.begin(), segments_.end());
    tree_->build();
  }

  // Box overlap tests only: on the segments' double coordinates they are exact comparisons,
  // whatever the kernel (CGAL's listing traversal would test each segment against the query
  // with the kernel's filtered constructions).
  // The segments' boxes are made once (a segment's box from its kernel's points converts each
  // coordinate to an interval: that was most of a query's time).
  struct BoxLister {
    const CGAL::Bbox_3& query;
    const std::vector<Segment_3>& segments;
    const std::vector<CGAL::Bbox_3>& boxes;
    const std::vector<std::uint32_t>& segment_id;
    std::vector<std::uint32_t>& out;
    constexpr bool go_further() const { return true; }
    void intersection(const CGAL::Bbox_3&, const Primitive& p) {
      const auto k = static_cast<std::size_t>(p.id() - segments.begin());
      if (CGAL::do_overlap(query, boxes[k])) out.push_back(segment_id[k]);
    }
    template <class Node>
    bool do_intersect(const CGAL::Bbox_3&, const Node& node) const {
      return CGAL::do_overlap(query, node.bbox());
    }
  };
  void collect(const CGAL::Bbox_3& query, std::vector<std::uint32_t>& out) const {
    BoxLister lister{query, segments_, boxes_, segment_id_, out};
    tree_->traversal(query, lister);
  }

  std::vector<Segment_3> segments_;
  std::vector<CGAL::Bbox_3> boxes_;        // per tree segment: its box
  std::vector<std::uint32_t> segment_id_;  // per tree segment: its index in the caller's numbering
  std::unique_ptr<Tree> tree_;
};

}  // namespace mixquad
