#include "geometry/geometry.hpp"

#include "core/measures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <utility>

#include "mixquad/io.hpp"

namespace mixquad {

namespace {

// Boundary fitting's clearance in units of ulp_scale: between one and two ulps of the largest
// coordinate each.
constexpr double kClearanceUlps = 8;
double ulp_scale(const Boundary& b) { return std::numeric_limits<double>::epsilon() * b.largest_coordinate(); }

// "N.N ulps": a separation against the spacing of doubles at the input's coordinates.
std::string in_ulps(double length, const Boundary& b) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f ulps", length / b.coordinate_ulp());
  return text;
}

}  // namespace

std::unique_ptr<Geometry> make_geometry(const InputPolylines& input, Kernel kernel,
                                        const FeatureAngles& features) {
  std::unique_ptr<Geometry> g;
  switch (kernel) {
    case Kernel::Fast: g = make_geometry_fast(input, features); break;
    case Kernel::Epeck: g = make_geometry_epeck(input, features); break;
    case Kernel::Epick: g = make_geometry_epick(input, features); break;
  }
  // Within an ulp and a half, doubles cannot keep a vertex off a segment (or off another
  // vertex): the mesh would have duplicate or hanging nodes (by meshcheck.py's one-ulp
  // tolerance, whose distances round too) whatever it did. A slit two ulps wide is meshed.
  const std::uint32_t v = g->measure_min_separation();
  if (v == std::numeric_limits<std::uint32_t>::max()) return g;
  const Boundary& b = g->boundary();
  const std::uint32_t k = b.input_vertex[v];
  const int line = k < input.point_line.size() ? input.point_line[k] : 0;
  if (b.min_separation <= 1.5 * b.coordinate_ulp())
    throw InputError(input.constraint_file(k), line,
                     input.vertex_name(k) +
                         " is within 1.5 ulps of a segment not its own (or of another vertex): doubles cannot keep "
                         "them apart at these coordinates");
  if (b.min_separation < wall_clearance(b))
    g->add_warning(input.constraint_file(k) + ":" + std::to_string(line) + ": warning: " + input.vertex_name(k) + " is " +
                   in_ulps(b.min_separation, b) +
                   " from a segment not its own: no node fits between them, so elements along them may be flat");
  return g;
}

std::uint32_t Geometry::measure_min_separation() {
  Boundary& b = boundary_;
  // At least the eight ulps below which make_geometry warns (and the ulp and a half below which
  // it refuses), however small the shape beside its offset.
  const double reach = std::max(1e-6 * std::hypot(b.xmax - b.xmin, b.ymax - b.ymin), kClearanceUlps * ulp_scale(b));
  std::vector<std::uint32_t> near;
  std::uint32_t nearest = std::numeric_limits<std::uint32_t>::max();
  for (std::uint32_t v = 0; v < b.points.size(); ++v) {
    const Point2& p = b.points[v];
    near.clear();
    segments_near_box(Box{p.x - reach, p.y - reach, p.x + reach, p.y + reach}, near);
    for (const std::uint32_t s : near) {
      // Not v's own segments, nor those of the other chains at its junction.
      if (b.first_copy[s] == b.first_copy[v] || b.first_copy[b.next[s]] == b.first_copy[v]) continue;
      const double d = distance_to_segment(p, b.points[s], b.points[b.next[s]]);
      if (d < reach && d < b.min_separation) {
        b.min_separation = d;
        nearest = v;
      }
    }
  }
  return nearest;
}

std::uint32_t constraint_along(const Geometry& g, const Point2& p, const Point2& q, double tolerance,
                               std::vector<std::uint32_t>& near) {
  const Boundary& b = g.boundary();
  near.clear();
  g.segments_near_box(Box{std::min(p.x, q.x) - tolerance, std::min(p.y, q.y) - tolerance, std::max(p.x, q.x) + tolerance,
                          std::max(p.y, q.y) + tolerance},
                      near);
  const Point2 mid{0.5 * (p.x + q.x), 0.5 * (p.y + q.y)};
  // The midpoint rounds by up to half an ulp in each coordinate.
  const double mid_tolerance = tolerance + b.coordinate_ulp();
  for (const std::uint32_t s : near) {
    const std::uint32_t chain = b.loop[s];
    if (!b.is_constraint(chain)) continue;
    bool on[3] = {false, false, false};
    for (const std::uint32_t t : near) {
      if (b.loop[t] != chain) continue;
      const Point2 &a = b.points[t], &c = b.points[b.next[t]];
      const Point2* points[3] = {&p, &q, &mid};
      for (int k = 0; k < 3; ++k) on[k] = on[k] || distance_to_segment(*points[k], a, c) <= (k == 2 ? mid_tolerance : tolerance);
    }
    if (on[0] && on[1] && on[2]) return chain;
  }
  return kChainEnd;
}

double length_tolerance(const Boundary& b) {
  return std::max(std::min(1e-9 * std::hypot(b.xmax - b.xmin, b.ymax - b.ymin), b.min_separation / 100),
                  b.coordinate_ulp());
}

double wall_clearance(const Boundary& b) { return std::max(kClearanceUlps * ulp_scale(b), 2 * length_tolerance(b)); }

namespace {

// A region is a domain of its own; a box meets it when a boundary segment meets the closed
// box or, touching none, the box's centre lies inside.
class RegionShape final : public RefinementShape {
 public:
  explicit RegionShape(std::unique_ptr<Geometry> region) : region_(std::move(region)) {}
  bool meets_box(const Box& box) const override {
    near_.clear();
    hits_.clear();
    region_->segments_near_box(box, near_);
    region_->filter_segments_meeting_closed_box(box, near_.data(), near_.data() + near_.size(), hits_);
    if (!hits_.empty()) return true;
    return region_->contains(Point2{0.5 * (box.xmin + box.xmax), 0.5 * (box.ymin + box.ymax)});
  }

 private:
  std::unique_ptr<Geometry> region_;
  mutable std::vector<std::uint32_t> near_, hits_;  // scratch; queries are not concurrent
};

}  // namespace

std::unique_ptr<RefinementShape> make_region_shape(const InputPolylines& loops, Kernel kernel) {
  InputPolylines region = loops;
  if (region.loops.empty()) assemble_loops(region);
  return std::make_unique<RegionShape>(make_geometry(region, kernel, FeatureAngles{}));
}

namespace {

// Whether p lies strictly inside segment ab (exactly, on the input doubles).
bool strictly_inside_segment(const Point2& p, const Point2& a, const Point2& b) {
  if ((p.x == a.x && p.y == a.y) || (p.x == b.x && p.y == b.y)) return false;
  if (p.x < std::min(a.x, b.x) || p.x > std::max(a.x, b.x) || p.y < std::min(a.y, b.y) || p.y > std::max(a.y, b.y))
    return false;
  return exact_orientation(a, b, p) == 0;
}

// Splits the segments [first, last) of `input` at every listed point lying strictly inside one
// (both parts are looked at again, so a segment may take several points). Only the points in
// a segment's x range are tried (sorted by x).
void split_segments_at(InputPolylines& input, std::size_t first, std::size_t last, std::vector<std::uint32_t> points) {
  std::sort(points.begin(), points.end(), [&](std::uint32_t u, std::uint32_t v) { return input.points[u].x < input.points[v].x; });
  auto by_x = [&](std::uint32_t v, double x) { return input.points[v].x < x; };
  std::vector<std::size_t> work;
  for (std::size_t s = first; s < last; ++s) work.push_back(s);
  while (!work.empty()) {
    const std::size_t s = work.back();
    work.pop_back();
    const InputSegment seg = input.segments[s];
    const Point2 &a = input.points[seg.a], &b = input.points[seg.b];
    for (auto at = std::lower_bound(points.begin(), points.end(), std::min(a.x, b.x), by_x);
         at != points.end() && input.points[*at].x <= std::max(a.x, b.x); ++at) {
      if (!strictly_inside_segment(input.points[*at], a, b)) continue;
      InputSegment rest = seg;
      rest.a = *at;
      input.segments[s].b = *at;
      input.segments.push_back(rest);
      work.push_back(s);
      work.push_back(input.segments.size() - 1);
      break;
    }
  }
}

// A loop label names its face by the edge from its vertex to the next: where a constraint
// split that edge, by the piece from its vertex.
void follow_split_label_edges(InputPolylines& input, const std::vector<std::uint32_t>& added) {
  for (LoopLabel& label : input.loop_labels) {
    const Point2 a = input.points[label.vertex], b = input.points[label.next];
    double nearest = std::hypot(b.x - a.x, b.y - a.y);
    for (const std::uint32_t v : added) {
      const Point2& p = input.points[v];
      if (!strictly_inside_segment(p, a, b) || std::hypot(p.x - a.x, p.y - a.y) >= nearest) continue;
      nearest = std::hypot(p.x - a.x, p.y - a.y);
      label.next = v;
    }
  }
}

}  // namespace

void add_constraints(InputPolylines& domain, const std::vector<InputPolylines>& constraints) {
  const std::size_t domain_segments = domain.segments.size();
  std::map<std::pair<double, double>, std::uint32_t> point_at;  // every point so far, by coordinates
  for (std::uint32_t v = 0; v < domain.points.size(); ++v) point_at.emplace(std::pair{domain.points[v].x, domain.points[v].y}, v);
  std::vector<std::uint32_t> added_points;
  for (const InputPolylines& c : constraints) {
    if (c.segments.empty()) throw InputError(c.file, 0, "the constraint file has no segments");
    domain.constraint_sources.push_back(
        ConstraintSource{static_cast<std::uint32_t>(domain.points.size()), c.file, c.index_base});
    std::vector<std::uint32_t> index(c.points.size());
    for (std::uint32_t v = 0; v < c.points.size(); ++v) {
      const Point2& p = c.points[v];
      const auto [at, added] = point_at.emplace(std::pair{p.x, p.y}, static_cast<std::uint32_t>(domain.points.size()));
      index[v] = at->second;
      if (!added) continue;  // the point of the domain, or of an earlier constraint, with its coordinates
      added_points.push_back(index[v]);
      domain.points.push_back(p);
      domain.point_line.push_back(v < c.point_line.size() ? c.point_line[v] : 0);
      domain.constraint_point_number.push_back(v);
    }
    for (const InputSegment& s : c.segments) {
      if (s.a >= c.points.size() || s.b >= c.points.size())
        throw InputError(c.file, s.line, "segment uses a vertex that does not exist");
      if (c.points[s.a].x == c.points[s.b].x && c.points[s.a].y == c.points[s.b].y)
        throw InputError(c.file, s.line, "segment has zero length");
      domain.segments.push_back(InputSegment{index[s.a], index[s.b], s.line, true});
    }
  }
  const std::size_t constraint_segments = domain.segments.size();
  std::vector<std::uint32_t> all_points(domain.points.size());
  std::iota(all_points.begin(), all_points.end(), 0u);
  split_segments_at(domain, 0, domain_segments, added_points);
  split_segments_at(domain, domain_segments, constraint_segments, all_points);
  follow_split_label_edges(domain, added_points);
}

std::unique_ptr<RefinementShape> make_drawing_shape(const InputPolylines& drawing, Kernel kernel) {
  if (drawing.segments.empty()) throw InputError(drawing.file, 0, "the drawing has no segments");
  std::vector<std::array<Point2, 2>> segments;
  segments.reserve(drawing.segments.size());
  for (const InputSegment& s : drawing.segments) {
    if (s.a >= drawing.points.size() || s.b >= drawing.points.size())
      throw InputError(drawing.file, s.line, "segment uses a vertex that does not exist");
    const Point2 a = drawing.points[s.a], b = drawing.points[s.b];
    if (a.x == b.x && a.y == b.y) throw InputError(drawing.file, s.line, "segment has zero length");
    segments.push_back({a, b});
  }
  switch (kernel) {
    case Kernel::Fast: return make_drawing_shape_fast(segments);
    case Kernel::Epeck: return make_drawing_shape_epeck(segments);
    case Kernel::Epick: break;
  }
  return make_drawing_shape_epick(segments);
}

}  // namespace mixquad
