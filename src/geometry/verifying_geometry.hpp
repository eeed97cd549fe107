// --verify-predicates: a Geometry that answers every query with the chosen kernel and again
// with exact arithmetic (Epeck), counts per stage and query how often they disagree, and
// returns the chosen kernel's answer, so the mesh is the one that kernel makes.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "geometry/geometry.hpp"

namespace mixquad {

struct PredicateTally {
  std::string stage, query;
  std::size_t calls = 0, disagreements = 0;
};

class VerifyingGeometry final : public Geometry {
 public:
  // `exact` is the same input on Epeck, or null when Epeck rejected an input the chosen
  // kernel accepted (counted as a validation disagreement; queries are then not compared).
  VerifyingGeometry(const Geometry& chosen, std::unique_ptr<Geometry> exact);

  // Names the pipeline stage the following queries belong to.
  void enter_stage(const char* stage) const { stage_ = stage; }
  std::vector<PredicateTally> tallies() const;

  Kernel kernel() const override { return chosen_.kernel(); }
  bool counts_decisions() const override { return true; }
  void record_decisions(const char* query, std::size_t calls, std::size_t disagreements) const override;
  void segments_in_open_box(const Box& box, std::vector<std::uint32_t>& out) const override;
  void segments_near_box(const Box& box, std::vector<std::uint32_t>& out) const override;
  void filter_segments_in_open_box(const Box& box, const std::uint32_t* first, const std::uint32_t* last,
                                   std::vector<std::uint32_t>& out) const override;
  void filter_segments_meeting_closed_box(const Box& box, const std::uint32_t* first, const std::uint32_t* last,
                                          std::vector<std::uint32_t>& out) const override;
  std::int32_t region_at(const Point2& p) const override;
  bool on_boundary(const Point2& p) const override;
  ClosestPoint closest_point(const Point2& p) const override { return chosen_.closest_point(p); }
  bool meets_convex_polygon(const Point2* polygon, int n, const std::uint32_t* first,
                            const std::uint32_t* last) const override;

 private:
  void count(const char* query, bool agree) const;
  // The filters keep the candidates' order, so the two answers compare as sequences.
  using Filter = void (Geometry::*)(const Box&, const std::uint32_t*, const std::uint32_t*,
                                    std::vector<std::uint32_t>&) const;
  void compare_filter(const char* query, Filter filter, const Box& box, const std::uint32_t* first,
                      const std::uint32_t* last, std::vector<std::uint32_t>& out) const;

  const Geometry& chosen_;
  std::unique_ptr<Geometry> exact_;  // null: nothing to compare with
  mutable std::string stage_ = "validation";
  mutable std::map<std::pair<std::string, std::string>, std::pair<std::size_t, std::size_t>> tally_;
  mutable std::vector<std::uint32_t> scratch_;
};

}  // namespace mixquad
