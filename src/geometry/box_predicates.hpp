// Exact segment/box overlap on a CGAL kernel, shared by the domain geometry and the
// refinement shapes. Included only by the per-kernel translation units.
#pragma once

#include "core/box.hpp"

namespace mixquad {

// Separating axes of a segment and a box: the two coordinate axes and the segment's normal.
// All tests are comparisons and orientations, so exact with an exact kernel. An open box is
// also separated by a line through its edge or corner (ties separate); a closed one is not.
template <class K>
bool segment_meets_box(const typename K::Point_2& a, const typename K::Point_2& b, const Box& box, bool closed) {
  using Point_2 = typename K::Point_2;
  const Point_2 lo(box.xmin, box.ymin), hi(box.xmax, box.ymax);
  auto beyond_low = [closed](CGAL::Comparison_result c) { return closed ? c == CGAL::SMALLER : c != CGAL::LARGER; };
  auto beyond_high = [closed](CGAL::Comparison_result c) { return closed ? c == CGAL::LARGER : c != CGAL::SMALLER; };
  if (beyond_low(CGAL::compare_x(a, lo)) && beyond_low(CGAL::compare_x(b, lo))) return false;
  if (beyond_high(CGAL::compare_x(a, hi)) && beyond_high(CGAL::compare_x(b, hi))) return false;
  if (beyond_low(CGAL::compare_y(a, lo)) && beyond_low(CGAL::compare_y(b, lo))) return false;
  if (beyond_high(CGAL::compare_y(a, hi)) && beyond_high(CGAL::compare_y(b, hi))) return false;
  const Point_2 corners[4] = {lo, Point_2(box.xmax, box.ymin), hi, Point_2(box.xmin, box.ymax)};
  bool left = false, right = false;
  for (const Point_2& c : corners) {
    const CGAL::Orientation o = CGAL::orientation(a, b, c);
    left = left || o == CGAL::LEFT_TURN || (closed && o == CGAL::COLLINEAR);
    right = right || o == CGAL::RIGHT_TURN || (closed && o == CGAL::COLLINEAR);
  }
  return left && right;
}

}  // namespace mixquad
