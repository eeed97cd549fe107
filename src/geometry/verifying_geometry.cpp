#include "geometry/verifying_geometry.hpp"

#include <algorithm>

namespace mixquad {
namespace {

bool same_boundary(const Boundary& a, const Boundary& b) {
  if (a.points.size() != b.points.size() || a.next != b.next || a.loop_offset != b.loop_offset ||
      a.left_region != b.left_region || a.right_region != b.right_region)
    return false;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i].x != b.points[i].x || a.points[i].y != b.points[i].y) return false;
  return true;
}

}  // namespace

VerifyingGeometry::VerifyingGeometry(const Geometry& chosen, std::unique_ptr<Geometry> exact)
    : chosen_(chosen), exact_(std::move(exact)) {
  boundary_ = chosen.boundary();
  warnings_ = chosen.warnings();
  // Validation decided orientation, nesting and features: the two boundaries must be equal,
  // segment for segment, or the later answers cannot be compared.
  const bool agree = exact_ && same_boundary(chosen.boundary(), exact_->boundary()) &&
                     chosen.boundary().is_feature == exact_->boundary().is_feature;
  count("domain", agree);
  if (!agree) exact_.reset();
}

void VerifyingGeometry::count(const char* query, bool agree) const {
  auto& [calls, disagreements] = tally_[{stage_, query}];
  ++calls;
  disagreements += agree ? 0 : 1;
}

void VerifyingGeometry::record_decisions(const char* query, std::size_t calls, std::size_t disagreements) const {
  auto& tally = tally_[{stage_, query}];
  tally.first += calls;
  tally.second += disagreements;
}

std::vector<PredicateTally> VerifyingGeometry::tallies() const {
  std::vector<PredicateTally> out;
  for (const auto& [key, value] : tally_) out.push_back({key.first, key.second, value.first, value.second});
  return out;
}

void VerifyingGeometry::segments_in_open_box(const Box& box, std::vector<std::uint32_t>& out) const {
  const std::size_t begin = out.size();
  chosen_.segments_in_open_box(box, out);
  if (!exact_) return;
  scratch_.clear();
  exact_->segments_in_open_box(box, scratch_);
  std::vector<std::uint32_t> mine(out.begin() + static_cast<std::ptrdiff_t>(begin), out.end());
  std::sort(mine.begin(), mine.end());
  std::sort(scratch_.begin(), scratch_.end());
  count("segment meets open box", mine == scratch_);
}

// Candidates by bounding boxes only: no decision to check.
void VerifyingGeometry::segments_near_box(const Box& box, std::vector<std::uint32_t>& out) const {
  chosen_.segments_near_box(box, out);
}

void VerifyingGeometry::filter_segments_in_open_box(const Box& box, const std::uint32_t* first,
                                                    const std::uint32_t* last, std::vector<std::uint32_t>& out) const {
  compare_filter("segment meets open box", &Geometry::filter_segments_in_open_box, box, first, last, out);
}

void VerifyingGeometry::filter_segments_meeting_closed_box(const Box& box, const std::uint32_t* first,
                                                           const std::uint32_t* last,
                                                           std::vector<std::uint32_t>& out) const {
  compare_filter("segment meets closed box", &Geometry::filter_segments_meeting_closed_box, box, first, last, out);
}

void VerifyingGeometry::compare_filter(const char* query, Filter filter, const Box& box, const std::uint32_t* first,
                                       const std::uint32_t* last, std::vector<std::uint32_t>& out) const {
  const std::size_t begin = out.size();
  (chosen_.*filter)(box, first, last, out);
  if (!exact_) return;
  scratch_.clear();
  (exact_.get()->*filter)(box, first, last, scratch_);
  count(query, std::equal(out.begin() + static_cast<std::ptrdiff_t>(begin), out.end(), scratch_.begin(), scratch_.end()));
}

std::int32_t VerifyingGeometry::region_at(const Point2& p) const {
  const std::int32_t answer = chosen_.region_at(p);
  if (exact_) count("point in domain", answer == exact_->region_at(p));
  return answer;
}

bool VerifyingGeometry::on_boundary(const Point2& p) const {
  const bool answer = chosen_.on_boundary(p);
  if (exact_) count("point on boundary", answer == exact_->on_boundary(p));
  return answer;
}

bool VerifyingGeometry::meets_convex_polygon(const Point2* polygon, int n, const std::uint32_t* first,
                                             const std::uint32_t* last) const {
  const bool answer = chosen_.meets_convex_polygon(polygon, n, first, last);
  if (exact_) count("boundary meets cell", answer == exact_->meets_convex_polygon(polygon, n, first, last));
  return answer;
}

}  // namespace mixquad
