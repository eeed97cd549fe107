// DrawingShape<K>: the segments of a -w drawing in an AABB tree, queried with exact
// segment/box predicates. Included only by the per-kernel translation units.
#pragma once

#include <array>
#include <utility>
#include <vector>

#include "geometry/box_predicates.hpp"
#include "geometry/geometry.hpp"
#include "geometry/segment_tree.hpp"

namespace mixquad {

template <class K>
class DrawingShape final : public RefinementShape {
 public:
  using Point_2 = typename K::Point_2;

  explicit DrawingShape(const std::vector<std::array<Point2, 2>>& segments) {
    ends_.reserve(segments.size());
    for (const auto& s : segments) ends_.emplace_back(Point_2(s[0].x, s[0].y), Point_2(s[1].x, s[1].y));
    tree_.build(ends_);
  }

  bool meets_box(const Box& box) const override {
    hits_.clear();
    tree_.overlapping(CGAL::Bbox_2(box.xmin, box.ymin, box.xmax, box.ymax), hits_);
    for (const std::uint32_t s : hits_)
      if (segment_meets_box<K>(ends_[s].first, ends_[s].second, box, /*closed=*/true)) return true;
    return false;
  }

 private:
  std::vector<std::pair<Point_2, Point_2>> ends_;
  SegmentTree<K> tree_;
  mutable std::vector<std::uint32_t> hits_;  // scratch; queries are not concurrent
};

}  // namespace mixquad
