#include "boundary/chords.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/measures.hpp"

namespace mixquad {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr double kHalf = 0.5;

// No vertex whose own walls get the foot clearance.
constexpr std::uint32_t kNoVertex = std::numeric_limits<std::uint32_t>::max();

std::uint32_t farthest_from(const Boundary& b, std::uint32_t v, std::uint32_t first, std::uint32_t last) {
  std::uint32_t best = v;
  for (std::uint32_t w = first; w < last; ++w)
    if (distance(b.points[w], b.points[v]) > distance(b.points[best], b.points[v])) best = w;
  return best;
}

// A region's mesh, judged against that region alone, is held to a length tolerance of 1e-9 of
// the region's diagonal (an ulp at least), not the domain's: a quarter of that for the loop or
// chain of vertices [first, last), whose box lies within that of every region it bounds.
double region_tolerance(const Boundary& b, std::uint32_t first, std::uint32_t last) {
  Box box{b.points[first].x, b.points[first].y, b.points[first].x, b.points[first].y};
  for (std::uint32_t v = first; v < last; ++v) {
    box.xmin = std::min(box.xmin, b.points[v].x), box.xmax = std::max(box.xmax, b.points[v].x);
    box.ymin = std::min(box.ymin, b.points[v].y), box.ymax = std::max(box.ymax, b.points[v].y);
  }
  return 0.25 * std::max(1e-9 * std::hypot(box.xmax - box.xmin, box.ymax - box.ymin), b.coordinate_ulp());
}

// Douglas-Peucker between kept vertices a and e (walking the loop from a to e).
void keep_far_vertices(const Boundary& b, Chords& chords, std::uint32_t a, std::uint32_t e, std::uint32_t first,
                       std::uint32_t last, double tolerance) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> work{{a, e}};
  while (!work.empty()) {
    const auto [u, w] = work.back();
    work.pop_back();
    const Point2 &p = b.points[u], &q = b.points[w];
    const double len = distance(p, q);
    double worst = 0;
    std::uint32_t far = kNone;
    for (std::uint32_t v = u + 1 == last ? first : u + 1; v != w; v = v + 1 == last ? first : v + 1) {
      const Point2& x = b.points[v];
      const double d = len > 0 ? std::abs((q.x - p.x) * (x.y - p.y) - (q.y - p.y) * (x.x - p.x)) / len : distance(x, p);
      if (d > worst) {
        worst = d;
        far = v;
      }
    }
    if (far == kNone || worst <= tolerance) continue;
    chords.kept[far] = 1;
    work.push_back({u, far});
    work.push_back({far, w});
  }
}

}  // namespace

// Marks the vertices each loop keeps, then maps every segment to its chord.
Chords make_chords(const Boundary& b, std::vector<char> kept) {
  Chords chords;
  chords.kept = std::move(kept);
  const double diag = std::hypot(b.xmax - b.xmin, b.ymax - b.ymin);
  // A quarter of the checker's length tolerance at most: boundary nodes on a chord stay
  // within it of the polyline even after rounding.
  chords.tolerance = std::min(std::max(1e-12 * diag, 4 * std::numeric_limits<double>::epsilon() * b.largest_coordinate()),
                              0.25 * length_tolerance(b));
  chords.chord.assign(b.points.size(), 0);
  chords.chord_end.assign(b.points.size(), 0);
  std::vector<char>& keep = chords.kept;
  const bool several_regions = b.regions.size() > 1;
  for (std::uint32_t l = 0; l < b.num_loops(); ++l) {
    const std::uint32_t first = b.loop_offset[l], last = b.loop_offset[l + 1];
    // A chain's ends are features, so kept: its chords run from one to the other, with no
    // chord from its last point.
    const bool closed = b.is_closed(l);
    std::vector<std::uint32_t> anchors;
    for (std::uint32_t v = first; v < last; ++v)
      if (keep[v]) anchors.push_back(v);
    if (anchors.size() < 2) anchors = {first, farthest_from(b, first, first, last)};
    for (std::uint32_t v : anchors) keep[v] = 1;
    const double tolerance = several_regions ? std::min(chords.tolerance, region_tolerance(b, first, last)) : chords.tolerance;
    for (std::size_t i = 0; i + (closed ? 0 : 1) < anchors.size(); ++i)
      keep_far_vertices(b, chords, anchors[i], anchors[(i + 1) % anchors.size()], first, last, tolerance);
    std::uint32_t anchor = closed ? last - 1 : first;
    while (!keep[anchor]) --anchor;
    for (std::uint32_t v = first; v < last; ++v) {
      if (keep[v]) {
        chords.chord_end[anchor] = v;
        anchor = v;
      }
      chords.chord[v] = anchor;
    }
    if (!closed) {
      chords.chord_end[anchor] = kNone;
      continue;
    }
    chords.chord_end[anchor] = first;
    while (!keep[chords.chord_end[anchor]]) chords.chord_end[anchor] = b.next[chords.chord_end[anchor]];
  }
  return chords;
}

Walls::Walls(const Geometry& g, const Chords& chords)
    : g_(g),
      chords_(chords),
      clearance_(wall_clearance(g.boundary())),
      foot_clearance_(length_tolerance(g.boundary())) {}

const std::vector<std::uint32_t>& Walls::segments_near(const Point2& p, double r) const {
  near_.clear();
  g_.segments_near_box(Box{p.x - r, p.y - r, p.x + r, p.y + r}, near_);
  return near_;
}

bool Walls::clear_of_other_walls(const Point2& p, std::uint32_t c) const {
  return clear_of_other_walls(p, c, kNoVertex);
}

bool Walls::clear_of_other_walls(const Point2& p, std::uint32_t c, std::uint32_t v) const {
  const Boundary& b = g_.boundary();
  for (const std::uint32_t s : segments_near(p, clearance_)) {
    if (chords_.chord[s] == c) continue;
    const bool at_v = v != kNoVertex && (b.first_copy[s] == b.first_copy[v] || b.first_copy[b.next[s]] == b.first_copy[v]);
    if (distance_to_segment(p, b.points[s], b.points[b.next[s]]) <= (at_v ? foot_clearance_ : clearance_)) return false;
  }
  return true;
}

Walls::Channel Walls::channel_at(const Point2& p, std::uint32_t c, double reach) const {
  const Boundary& b = g_.boundary();
  const Point2 &ca = b.points[c], &cb = b.points[chords_.chord_end[c]];
  const double cx = cb.x - ca.x, cy = cb.y - ca.y, clen = std::hypot(cx, cy);
  Channel channel{reach, p};
  for (const std::uint32_t s : segments_near(p, reach)) {
    if (chords_.chord[s] == c) continue;
    const Point2 &a = b.points[s], &e = b.points[b.next[s]];
    const double dx = e.x - a.x, dy = e.y - a.y, len2 = dx * dx + dy * dy;
    if (std::abs(cx * dy - cy * dx) > kHalf * clen * std::sqrt(len2)) continue;  // sin 30 deg
    const double t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2;
    if (!(t > 0 && t < 1)) continue;
    const Point2 foot{a.x + t * dx, a.y + t * dy};
    if (distance(p, foot) < channel.width) channel = Channel{distance(p, foot), foot};
  }
  return channel;
}

}  // namespace mixquad
