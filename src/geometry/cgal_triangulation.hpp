// The band's constrained Delaunay triangulation on any CGAL kernel (private to the
// constrained_triangulation_<kernel>.cpp files, each of which instantiates it for one kernel):
// Ruppert refinement bounded by the quadtree's sizes, and the gap opening it leaves to others.
#pragma once

#include "geometry/constrained_triangulation.hpp"

#include "core/measures.hpp"
#include "geometry/geometry.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <type_traits>

namespace mixquad::band_triangulation {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
// Vertices the triangulation creates itself (where constraints overlap) keep kNone until they
// are numbered; `on` is the segment (two input points) a vertex lies on, if any.
struct VertexIndex {
  std::uint32_t value = kNone;
  std::array<std::uint32_t, 2> on{kNone, kNone};
  bool interior = false;  // a circumcentre added by refinement
  bool pinned = false;    // placed by the GapOpener
  // The position rounded to doubles, once: reading a constructed point's exact coordinates
  // again in every refinement pass would cost more than the refinement.
  bool has_xy = false;
  Point2 xy;
};
// A face's region (label_regions); faces the triangulation makes later start unlabelled.
struct RegionLabel {
  std::uint32_t id = kNone;
};

// Traits around kernel K that count the triangulation's two decisions, orientation and
// in-circle, and (with compare_with_doubles) how many of them plain doubles decide otherwise
// on the same coordinates (--verify-predicates under --kernel fast).
template <class K>
struct CountingTraits : K {
  using Doubles = CGAL::Simple_cartesian<double>;
  template <class Decide, class DoublesDecide>
  struct Counted {
    Decide decide;
    TriangulationTally::Count* count;  // null: not counting
    bool compare_with_doubles;
    template <class... P>
    auto operator()(const P&... p) const {
      const auto answer = decide(p...);
      if (count) {
        ++count->calls;
        if (compare_with_doubles &&
            answer != DoublesDecide()(Doubles::Point_2(CGAL::to_double(p.x()), CGAL::to_double(p.y()))...))
          ++count->disagreements;
      }
      return answer;
    }
  };
  using Orientation_2 = Counted<typename K::Orientation_2, Doubles::Orientation_2>;
  using Side_of_oriented_circle_2 = Counted<typename K::Side_of_oriented_circle_2, Doubles::Side_of_oriented_circle_2>;

  explicit CountingTraits(TriangulationTally* tally = nullptr, bool compare_with_doubles = false)
      : tally_(tally), compare_with_doubles_(compare_with_doubles) {}
  Orientation_2 orientation_2_object() const {
    return Orientation_2{K::orientation_2_object(), tally_ ? &tally_->orientation : nullptr, compare_with_doubles_};
  }
  Side_of_oriented_circle_2 side_of_oriented_circle_2_object() const {
    return Side_of_oriented_circle_2{K::side_of_oriented_circle_2_object(), tally_ ? &tally_->in_circle : nullptr,
                                     compare_with_doubles_};
  }

 private:
  TriangulationTally* tally_;
  bool compare_with_doubles_;
};

}  // namespace mixquad::band_triangulation

// Point location walks on doubles first where the kernel allows it (Epick, Epeck); so it does
// around them (without this, the walks differ and so do the vertices' order and the mesh's
// numbering).
template <class K>
struct CGAL::Triangulation_structural_filtering_traits<mixquad::band_triangulation::CountingTraits<K>>
    : CGAL::Triangulation_structural_filtering_traits<K> {};

namespace mixquad::band_triangulation {

template <class Gt>
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexIndex, Gt>;
template <class Gt>
using Fb = CGAL::Constrained_triangulation_face_base_2<Gt, CGAL::Triangulation_face_base_with_info_2<RegionLabel, Gt>>;
// The triangulation on traits Gt.
template <class Gt>
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Gt, CGAL::Triangulation_data_structure_2<Vb<Gt>, Fb<Gt>>,
                                                       CGAL::Exact_predicates_tag>;

// Whether points are constructed exactly (Epeck): a point put on a segment then lies on it,
// and is rounded only in the result. Kernels on doubles put it within half an ulp of it, and
// insert it into the constrained edge it belongs to, so that it splits that edge all the same.
template <class T>
constexpr bool kExactConstructions = !std::is_same_v<typename T::Geom_traits::FT, double>;

struct Vec {
  double x, y;
};
inline Vec unit(const Point2& from, const Point2& to) {
  const double dx = to.x - from.x, dy = to.y - from.y, n = std::hypot(dx, dy);
  return Vec{dx / n, dy / n};
}
inline double dot(const Vec& a, const Vec& b) { return a.x * b.x + a.y * b.y; }
inline double angle_between_deg(const Vec& a, const Vec& b) {
  return corner_angle_deg(Point2{0, 0}, Point2{a.x, a.y}, Point2{b.x, b.y});
}

// The triangulation's operations on one Cdt<Gt> type T.
template <class T>
struct Band {
  using Cdt = T;
  using Face_handle = typename T::Face_handle;
  using Vertex_handle = typename T::Vertex_handle;
  using Edge = typename T::Edge;
  using Locate_type = typename T::Locate_type;
  using Point = typename T::Point;
  using FT = typename T::Geom_traits::FT;
  using Segment = typename T::Geom_traits::Segment_2;

  // Flood fill over edges that are not constrained.
  static std::uint32_t label_regions(Cdt& cdt) {
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().id = kNone;
    std::uint32_t regions = 0;
    std::vector<Face_handle> stack;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (f->info().id != kNone) continue;
      f->info().id = regions;
      stack.push_back(f);
      while (!stack.empty()) {
        const Face_handle g = stack.back();
        stack.pop_back();
        for (int i = 0; i < 3; ++i) {
          const Face_handle n = g->neighbor(i);
          if (g->is_constrained(i) || cdt.is_infinite(n) || n->info().id != kNone) continue;
          n->info().id = regions;
          stack.push_back(n);
        }
      }
      ++regions;
    }
    return regions;
  }

  static Point2 rounded(const Point& p) { return Point2{CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

  // The double nearest to v, from its exact value (CGAL::to_double of a lazy number may be an ulp
  // or two off, which puts a point constructed on a boundary segment that far off it).
  static double nearest_double(const FT& v) {
    if constexpr (!kExactConstructions<T>) return v;
    const std::pair<double, double> bounds = CGAL::to_interval(CGAL::exact(v));
    if (bounds.first == bounds.second) return bounds.first;
    return v - FT(bounds.first) <= FT(bounds.second) - v ? bounds.first : bounds.second;
  }

  static Point snapped(const Point& p) {
    const Point2 r = rounded(p);
    return Point(r.x, r.y);
  }

  // A vertex's rounded position (vertices never move, so the first rounding stays right).
  static Point2 position(Vertex_handle v) {
    VertexIndex& info = v->info();
    if (!info.has_xy) {
      info.xy = rounded(v->point());
      info.has_xy = true;
    }
    return info.xy;
  }

  static double edge_length(const Edge& e) {
    const Point2 a = position(e.first->vertex(Cdt::cw(e.second)));
    const Point2 b = position(e.first->vertex(Cdt::ccw(e.second)));
    return std::hypot(b.x - a.x, b.y - a.y);
  }

  // Area and centroid on the rounded positions: they only choose and place a region's probe.
  static double triangle_area(Face_handle f) {
    const Point2 a = position(f->vertex(0)), b = position(f->vertex(1)), c = position(f->vertex(2));
    return 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
  }
  static Point2 centroid(Face_handle f) {
    const Point2 a = position(f->vertex(0)), b = position(f->vertex(1)), c = position(f->vertex(2));
    return Point2{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3};
  }

  // Labels the regions and asks the request which to refine (once per region, at the centroid
  // of its largest triangle).
  static std::vector<char> selected_regions(Cdt& cdt, const RefinementRequest& request) {
    const std::uint32_t regions = label_regions(cdt);
    std::vector<double> best_area(regions, -1.0);
    std::vector<Face_handle> best(regions);
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      const double area = std::abs(triangle_area(f));
      if (area > best_area[f->info().id]) {
        best_area[f->info().id] = area;
        best[f->info().id] = f;
      }
    }
    std::vector<char> selected(regions);
    for (std::uint32_t r = 0; r < regions; ++r)
      selected[r] = request.refine_region(centroid(best[r]));
    return selected;
  }

  // Whether c would stand closer than `clearance` to a vertex of the face it falls in or of that
  // face's neighbours: a point that close makes an edge nothing can refine (two Steiner points
  // an ulp apart, on either side of a constraint, were seen).
  static bool crowds_a_vertex(const Cdt& cdt, const Point& c, Face_handle at, double clearance) {
    const Point2 p = rounded(c);
    std::vector<Face_handle> around{at};
    for (int i = 0; i < 3; ++i)
      if (!cdt.is_infinite(at->neighbor(i))) around.push_back(at->neighbor(i));
    for (const Face_handle g : around)
      for (int i = 0; i < 3; ++i) {
        if (cdt.is_infinite(g->vertex(i))) continue;
        const Point2 q = position(g->vertex(i));
        if (std::hypot(q.x - p.x, q.y - p.y) < clearance) return true;
      }
    return false;
  }

  // Whether a constraint edge of face g or its neighbours passes within `clearance` of c.
  static bool near_constraint(const Cdt& cdt, Face_handle g, const Point& c, double clearance) {
    std::vector<Face_handle> around{g};
    for (int i = 0; i < 3; ++i)
      if (!cdt.is_infinite(g->neighbor(i))) around.push_back(g->neighbor(i));
    for (const Face_handle h : around)
      for (int i = 0; i < 3; ++i) {
        if (!h->is_constrained(i)) continue;
        const Segment s(h->vertex(Cdt::cw(i))->point(), h->vertex(Cdt::ccw(i))->point());
        if (CGAL::to_double(CGAL::squared_distance(s, c)) < clearance * clearance) return true;
      }
    return false;
  }

  // The input segment (two input points) a point put on the constraint edge a-b lies on.
  static std::array<std::uint32_t, 2> constraint_of(Vertex_handle a, Vertex_handle b) {
    return a->info().on[0] != kNone   ? a->info().on
           : b->info().on[0] != kNone ? b->info().on
                                      : std::array<std::uint32_t, 2>{a->info().value, b->info().value};
  }

  // Inserts p, a point constructed on a constrained edge of face `at` (where locate put it, as
  // type and li). Exactly constructed, p lies on that edge and splits it. On doubles it misses
  // the edge by an ulp or so and would make a flat triangle beside it, so it goes into the
  // constrained edge of `at` it is that near to, between the edge's ends.
  static Vertex_handle insert_on_constraint(Cdt& cdt, const Point& p, Locate_type type, Face_handle at, int li) {
    if constexpr (kExactConstructions<T>) {
      return cdt.insert(p, at);
    } else {
      if (type == Cdt::FACE)
        for (int i = 0; i < 3; ++i)
          if (at->is_constrained(i) && nearly_on(position(at->vertex(Cdt::cw(i))), position(at->vertex(Cdt::ccw(i))), rounded(p))) {
            type = Cdt::EDGE;
            li = i;
            break;
          }
      return cdt.insert(p, type, at, li);
    }
  }

  // A point meant for the segment `on` (two explicit points): exactly constructed, p is on it
  // already; on doubles, the segment's point nearest to p, rounded once (point_along), lies
  // within half an ulp of it, where p (the midpoint of two rounded points, say) may be an ulp
  // or more off, outside the domain by more than the checkers allow.
  static Point onto_segment(const std::vector<TriangulationPoint>& points, const std::array<std::uint32_t, 2>& on,
                            const Point& p) {
    if constexpr (kExactConstructions<T>) {
      return p;
    } else {
      if (on[0] >= points.size() || on[1] >= points.size()) return p;
      const Point2 a = points[on[0]].xy, b = points[on[1]].xy, q = rounded(p);
      const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
      if (!(len2 > 0)) return p;
      const double t = ((q.x - a.x) * dx + (q.y - a.y) * dy) / len2;
      const Point2 r = point_along(a, b, std::clamp(t, 0.0, 1.0));
      return Point(r.x, r.y);
    }
  }

  // Whether p lies strictly between a and b along the segment, and off it by a few ulps at most.
  static bool nearly_on(const Point2& a, const Point2& b, const Point2& p) {
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2;
    if (!(t > 0 && t < 1)) return false;
    const double off = std::abs((p.x - a.x) * dy - (p.y - a.y) * dx) / std::sqrt(len2);
    const double scale = std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y), std::sqrt(len2)});
    return off <= 8 * scale * std::numeric_limits<double>::epsilon();
  }

  // Opens the gaps refinement leaves alone. Where two boundary points stand closer than
  // refinement may go (two loops 1e-9 apart, the mouth of a hair-thin spike), the Delaunay
  // triangle on that gap has its apex a cell away: a sliver no point insertion near the gap can
  // fix without grading down to the gap's scale. Instead each side of the gap gets two points
  // at a distance d ~ the local size from its ends: on a wall that leaves the gap's end
  // sideways (a vertex almost on an edge), else inside, diagonally away from the gap (a mouth).
  // The gap and the two points form a trapezoid widening from the gap to d, which recombination
  // makes one quad (angles 45 and 135 degrees at a mouth). Across channels (both walls parallel,
  // the triangles pair into long rectangles) nothing is added.
  // See GapOpener::is_hairline.
  static constexpr double kHairlineFraction = 1e-6;

  class GapOpener {
   public:
    GapOpener(Cdt& cdt, const RefinementRequest& request, const std::vector<TriangulationPoint>& points)
        : cdt_(cdt), request_(request), points_(points) {}

    void run() {
      if (!request_.local_size) return;
      const std::vector<char> selected = selected_regions(cdt_, request_);
      std::vector<Placement> placements;
      for (auto e = cdt_.finite_edges_begin(); e != cdt_.finite_edges_end(); ++e) {
        // The edge iterator gives an edge from the face of its two at the lower address: its
        // ends and sides are put in the order of their points, so that what is added does not
        // depend on where the heap put the faces (which the thread count changes).
        Vertex_handle a = e->first->vertex(Cdt::cw(e->second)), b = e->first->vertex(Cdt::ccw(e->second));
        Face_handle sides[2] = {e->first, e->first->neighbor(e->second)};
        if (cdt_.geom_traits().compare_xy_2_object()(b->point(), a->point()) == CGAL::SMALLER) {
          std::swap(a, b);
          std::swap(sides[0], sides[1]);
        }
        if (cdt_.is_constrained(*e) && !is_hairline(*e)) continue;
        if (edge_length(*e) >= request_.min_edge_length || walls(a).empty() || walls(b).empty()) continue;
        for (const Face_handle f : sides) {
          if (cdt_.is_infinite(f) || !selected[f->info().id]) continue;
          const Vertex_handle apex = f->vertex(3 - f->index(a) - f->index(b));
          open_side(a, b, apex, f, placements);
        }
      }
      for (const Placement& p : placements) insert(p);
    }

   private:
    // A point to add: on the constraint from `from` to `wall_end`, or (no wall) inside.
    struct Placement {
      Point point;
      Vertex_handle from, wall_end;
    };

    // A constraint edge a millionth of the local size or shorter (the closed end of a slit a few
    // ulps wide): the triangle on it is degenerate unless its apex comes as close, so it is
    // opened like a gap.
    bool is_hairline(const Edge& e) const {
      const Point2 a = position(e.first->vertex(Cdt::cw(e.second))), b = position(e.first->vertex(Cdt::ccw(e.second)));
      return edge_length(e) < kHairlineFraction * request_.local_size(Point2{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)});
    }

    // Constraint edges at v as (direction, far end).
    std::vector<std::pair<Vec, Vertex_handle>> walls(Vertex_handle v) const {
      std::vector<std::pair<Vec, Vertex_handle>> out;
      auto edges = cdt_.incident_edges(v), end = edges;
      do {
        if (cdt_.is_infinite(*edges) || !cdt_.is_constrained(*edges)) continue;
        const Face_handle g = edges->first;
        Vertex_handle w = g->vertex(Cdt::cw(edges->second));
        if (w == v) w = g->vertex(Cdt::ccw(edges->second));
        out.emplace_back(unit(position(v), position(w)), w);
      } while (++edges != end);
      return out;
    }

    void open_side(Vertex_handle a, Vertex_handle b, Vertex_handle apex, Face_handle f,
                   std::vector<Placement>& out) const {
      const Point2 pa = position(a), pb = position(b), pc = position(apex);
      const Vec u = unit(pa, pb);
      const Point2 mid{0.5 * (pa.x + pb.x), 0.5 * (pa.y + pb.y)};
      Vec n{-u.y, u.x};
      if (dot(n, Vec{pc.x - mid.x, pc.y - mid.y}) < 0) n = Vec{-n.x, -n.y};
      if (angle_between_deg(unit(pc, pa), unit(pc, pb)) >= request_.min_angle_deg || spans_channel(a, b, apex)) return;
      const double to_apex = std::hypot(pc.x - mid.x, pc.y - mid.y);
      const double d = std::min(0.5 * request_.local_size(mid), 0.4 * to_apex);
      Placement pa_place, pb_place;
      if (!place(a, Vec{-u.x, -u.y}, n, d, f, pa_place) || !place(b, u, n, d, f, pb_place)) return;
      out.push_back(pa_place);
      out.push_back(pb_place);
    }

    // The gap's two triangles on this side lean on walls from a and b that run side by side.
    bool spans_channel(Vertex_handle a, Vertex_handle b, Vertex_handle apex) const {
      for (const auto& [wa, ea] : walls(a))
        for (const auto& [wb, eb] : walls(b)) {
          if (ea != apex && eb != apex) continue;
          if (angle_between_deg(wa, wb) < request_.min_angle_deg) return true;
        }
      return false;
    }

    // The point for gap end v: `away` points from the gap along it, n to this side.
    bool place(Vertex_handle v, const Vec& away, const Vec& n, double d, Face_handle f, Placement& out) const {
      const Vec diagonal = unit(Point2{0, 0}, Point2{away.x + n.x, away.y + n.y});
      for (const auto& [w, end] : walls(v)) {
        // A wall continuing the gap's line would make the trapezoid flat.
        if (dot(w, n) < -1e-9 || angle_between_deg(w, away) < 30 || angle_between_deg(w, diagonal) > 60) continue;
        const Point2 pv = position(v), pe = position(end);
        const double t = std::min(d, 0.5 * std::hypot(pe.x - pv.x, pe.y - pv.y)) / std::hypot(pe.x - pv.x, pe.y - pv.y);
        out = Placement{v->point() + (end->point() - v->point()) * FT(t), v, end};
        return true;
      }
      const Point2 pv = position(v);
      const Point c(pv.x + d * (away.x + n.x), pv.y + d * (away.y + n.y));
      Locate_type type;
      int li;
      const Face_handle at = cdt_.locate(c, type, li, f);
      if (type != Cdt::FACE || cdt_.is_infinite(at) || at->info().id != f->info().id || near_constraint(cdt_, at, c, 0.25 * d)) return false;
      out = Placement{c, Vertex_handle(), Vertex_handle()};
      return true;
    }

    void insert(const Placement& p) {
      // On the wall from `from` to `wall_end`: the input segment they lie on.
      const std::array<std::uint32_t, 2> on =
          p.from == Vertex_handle() ? std::array<std::uint32_t, 2>{kNone, kNone} : constraint_of(p.from, p.wall_end);
      const Point point = on[0] == kNone ? p.point : onto_segment(points_, on, p.point);
      if (on[0] != kNone && request_.may_place_on_constraint && !request_.may_place_on_constraint(rounded(point), on))
        return;
      Locate_type type;
      int li;
      const Face_handle at = cdt_.locate(point, type, li);
      if (type == Cdt::FACE && crowds_a_vertex(cdt_, point, at, request_.min_edge_length)) return;
      const Vertex_handle v = on[0] == kNone ? cdt_.insert(point, at) : insert_on_constraint(cdt_, point, type, at, li);
      if (v->info().value != kNone || v->info().on[0] != kNone || v->info().pinned) return;  // already there
      v->info().pinned = true;
      v->info().on = on;
    }

    Cdt& cdt_;
    const RefinementRequest& request_;
    const std::vector<TriangulationPoint>& points_;
  };

  // Height of the apex of an isosceles triangle with a 30-degree apex angle over a unit base.
  static constexpr double kOffCentreHeight = 1.8660254037844386;
  // A Steiner point inside the diametral circle of an edge too short to split goes in only this
  // far (times the edge's length) from it.
  static constexpr double kMinHeightOverEdge = 0.25;
  // Refinement stops after this many passes over the triangulation.
  static constexpr int kMaxPasses = 48;

  // Bounded Ruppert refinement of the regions the request selects.
  class Refiner {
   public:
    Refiner(Cdt& cdt, const RefinementRequest& request, const std::vector<Vertex_handle>& handle,
            const std::vector<TriangulationPoint>& points)
        : cdt_(cdt), request_(request), points_(points) {
      for (const auto& e : request.frozen)
        if (handle[e[0]] != Vertex_handle() && handle[e[1]] != Vertex_handle())
          frozen_.push_back(ordered(handle[e[0]], handle[e[1]]));
      std::sort(frozen_.begin(), frozen_.end());
    }

    // Refines to the request's angle, then, unless that took the whole budget (a needle no
    // point can fix), towards its goal angle with half the budget again, and to the request's
    // angle once more with the other half: the goal's last points may leave small angles
    // around them that the budget cut off before they were refined.
    void run() {
      const std::size_t used = refine_to(request_.min_angle_deg, request_.max_points);
      if (used >= request_.max_points || request_.goal_angle_deg <= request_.min_angle_deg) return;
      refine_to(request_.goal_angle_deg, request_.max_points / 2);
      refine_to(request_.min_angle_deg, request_.max_points / 2);
    }

   private:
    // Refines the triangles with an angle below min_angle_deg, adding at most `budget` points;
    // returns how many it added.
    std::size_t refine_to(double min_angle_deg, std::size_t budget) {
      min_angle_deg_ = min_angle_deg;
      failed_.clear();
      std::size_t added = 0;
      // Triangles that failed are passed over until a pass adds nothing; then one pass tries
      // every bad triangle again, and only a full pass that adds nothing ends refinement.
      bool full_pass = false;
      for (int pass = 0; pass < kMaxPasses && added < budget; ++pass) {
        too_short_.clear();
        const std::vector<std::array<Vertex_handle, 3>> bad = bad_triangles();
        std::size_t added_this_pass = 0;
        for (const auto& t : too_short_) {
          if (added >= budget) break;
          Face_handle f;
          if (cdt_.is_face(t[0], t[1], t[2], f) && split_long_leg(f)) ++added, ++added_this_pass;
        }
        for (const auto& t : bad) {
          if (added >= budget) break;
          const Triple key = sorted_triple(t);
          if (!full_pass && failed_.count(key)) continue;
          Face_handle f;
          if (!cdt_.is_face(t[0], t[1], t[2], f)) continue;  // already changed in this pass
          if (refine(f) || split_long_leg(f)) ++added, ++added_this_pass;
          else failed_.insert(key);
        }
        if (added_this_pass == 0 && full_pass) break;
        full_pass = added_this_pass == 0;
      }
      return added;
    }

    using Pair = std::pair<const void*, const void*>;
    using Triple = std::array<const void*, 3>;
    static Triple sorted_triple(const std::array<Vertex_handle, 3>& t) {
      Triple key{&*t[0], &*t[1], &*t[2]};
      std::sort(key.begin(), key.end());
      return key;
    }
    static Pair ordered(Vertex_handle a, Vertex_handle b) {
      const void* x = &*a;
      const void* y = &*b;
      return x < y ? Pair{x, y} : Pair{y, x};
    }

    // Faces of the selected regions with an angle below the bound, except where that angle is
    // between two constraints (an input corner no refinement can open) or an edge is too short
    // (those go to too_short_, for split_long_leg alone).
    std::vector<std::array<Vertex_handle, 3>> bad_triangles() {
      const std::vector<char> selected = selected_regions(cdt_, request_);
      std::vector<std::array<Vertex_handle, 3>> bad;
      for (auto f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end(); ++f) {
        if (!selected[f->info().id]) continue;
        Point2 p[3];
        for (int i = 0; i < 3; ++i) p[i] = position(f->vertex(i));
        // The smallest corner is opposite the shortest edge: one angle to measure, not three
        // (this loop runs over the whole band every pass).
        int worst = 0;
        double shortest2 = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 3; ++i) {
          const Point2 &a = p[(i + 1) % 3], &b = p[(i + 2) % 3];
          const double length2 = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
          if (length2 < shortest2) shortest2 = length2, worst = i;
        }
        const double worst_angle = corner_angle_deg(p[worst], p[(worst + 1) % 3], p[(worst + 2) % 3]);
        if (worst_angle >= min_angle_deg_) continue;
        const double shortest = std::sqrt(shortest2);
        // The edges at the worst corner are f's edges opposite the two other vertices.
        if (f->is_constrained((worst + 1) % 3) && f->is_constrained((worst + 2) % 3)) continue;
        // The halves of a rectangle are left as they are above the request's angle: refining them
        // towards the goal only spoils the quad recombination makes of them (a band's long
        // rectangles: a comb at -s 8 lost 13 % of its quads), where the pairs of less regular
        // quads gain from it (the rotor's min angle, 29 -> 35 degrees). Across a thin channel
        // at any angle: a point refinement puts on one wall only leaves it out of line with
        // those on the other, and the slivers beside it no point can mend within the budget.
        const RectanglePair pair = rectangle_pair(f);
        if (pair == RectanglePair::kBetweenWalls || (pair == RectanglePair::kFree && worst_angle >= request_.min_angle_deg))
          continue;
        if (shortest >= request_.min_edge_length || whole_input_segment(f, worst))
          bad.push_back({f->vertex(0), f->vertex(1), f->vertex(2)});
        else too_short_.push_back({f->vertex(0), f->vertex(1), f->vertex(2)});
      }
      return bad;
    }

    // Whether f's edge i is a whole segment between two explicit points (no projection split it):
    // the input's own scale, which a triangle on it is refined at however far below the size
    // kept to under coarse cells it lies (a spiral's short segments at -s 2), since the input
    // has finitely many such segments.
    // Not below 128 ulps of its ends' coordinates, though (an eighth of the narrowest cells the
    // quadtree makes, 1024 ulps): the off-centre must stand clear of the walls by more than
    // rounding (a slit's end four ulps wide).
    bool whole_input_segment(Face_handle f, int i) const {
      constexpr double kShortestUlps = 128;
      if (!f->is_constrained(i)) return false;
      double largest = 0;
      for (const Vertex_handle v : {f->vertex(Cdt::cw(i)), f->vertex(Cdt::ccw(i))}) {
        const std::uint32_t k = v->info().value;
        if (k >= points_.size() || points_[k].a < points_.size()) return false;
        largest = std::max({largest, std::abs(points_[k].xy.x), std::abs(points_[k].xy.y)});
      }
      return edge_length(Edge(f, i)) >= kShortestUlps * std::numeric_limits<double>::epsilon() * largest;
    }

    // How f pairs with a neighbour of its region across an edge that need not stay: into a
    // nearly rectangular quad (every corner within [80, 100] degrees), and whether that
    // rectangle's long sides both lie on constraints (a rectangle across a thin channel).
    enum class RectanglePair { kNone, kFree, kBetweenWalls };
    RectanglePair rectangle_pair(Face_handle f) const {
      constexpr double kRectangleSine = 0.98480775301220802;  // sin 80 degrees
      for (int i = 0; i < 3; ++i) {
        const Face_handle g = f->neighbor(i);
        if (f->is_constrained(i) || cdt_.is_infinite(g) || g->info().id != f->info().id) continue;
        const Vertex_handle quad[4] = {f->vertex(i), f->vertex((i + 1) % 3), cdt_.mirror_vertex(f, i), f->vertex((i + 2) % 3)};
        double xy[4][2];
        for (int k = 0; k < 4; ++k) xy[k][0] = position(quad[k]).x, xy[k][1] = position(quad[k]).y;
        double worst = 1.0;
        for (int k = 0; k < 4; ++k) worst = std::min(worst, corner_sine(xy[k], xy[(k + 1) % 4], xy[(k + 3) % 4]));
        if (worst < kRectangleSine) continue;
        // Side k runs from quad[k] to quad[k + 1]; sides 0 and 3 are f's, 1 and 2 are g's.
        const bool constrained[4] = {f->is_constrained((i + 2) % 3), g->is_constrained(g->index(quad[3])),
                                     g->is_constrained(g->index(quad[1])), f->is_constrained((i + 1) % 3)};
        auto side2 = [&](int k) {
          const double dx = xy[(k + 1) % 4][0] - xy[k][0], dy = xy[(k + 1) % 4][1] - xy[k][1];
          return dx * dx + dy * dy;
        };
        const int long_side = side2(0) > side2(1) ? 0 : 1;
        return constrained[long_side] && constrained[long_side + 2] ? RectanglePair::kBetweenWalls : RectanglePair::kFree;
      }
      return RectanglePair::kNone;
    }

    // Where f is the triangle of an input corner (its two edges at a vertex constrained, the
    // third not) whose sides differ by more than twice, the corner makes f's small angle at the
    // far end of the longer side, whatever refinement does inside: that side is split (again in
    // later passes while the two still differ so). The pieces are no shorter than the corner's
    // shorter side, the input's own scale, which may be far below the size refinement keeps to
    // under coarse cells (a tightly curved boundary at a coarse level).
    // Not where the two edges run on along one wall (a flat triangle between two of its pieces
    // and the chord over them, which rounding leaves beside a straight wall): that is no corner,
    // and splitting one piece would put a point on that wall alone, out of line with those on
    // the wall across a thin channel.
    bool split_long_leg(Face_handle f) {
      constexpr double kStraightDeg = 179;
      for (int v = 0; v < 3; ++v) {
        const int first = (v + 1) % 3, second = (v + 2) % 3;  // f's edges at vertex v
        if (!f->is_constrained(first) || !f->is_constrained(second) || f->is_constrained(v)) continue;
        if (corner_angle_deg(position(f->vertex(v)), position(f->vertex(first)), position(f->vertex(second))) > kStraightDeg)
          return false;
        const double a = edge_length(Edge(f, first)), b = edge_length(Edge(f, second));
        const Edge longer(f, a > b ? first : second);
        return std::max(a, b) >= 2 * std::min(a, b) && splittable(longer) && split_at_midpoint(longer);
      }
      return false;
    }

    bool splittable(const Edge& e) const {
      const Vertex_handle a = e.first->vertex(Cdt::cw(e.second)), b = e.first->vertex(Cdt::ccw(e.second));
      return !std::binary_search(frozen_.begin(), frozen_.end(), ordered(a, b));
    }

    // Üngör's off-centre of f: on the bisector of its shortest edge, no farther from the edge
    // than the apex of a 30-degree isosceles triangle on it, nor than the circumcentre. Nearer to the
    // short edge than the circumcentre, it stays inside thin parts of the domain where the
    // circumcentre would fall outside.
    static Point off_centre(Face_handle f) {
      int shortest = 0;
      double best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < 3; ++i) {
        const double len = CGAL::to_double(CGAL::squared_distance(f->vertex(Cdt::cw(i))->point(), f->vertex(Cdt::ccw(i))->point()));
        if (len < best) best = len, shortest = i;
      }
      const Point c = CGAL::circumcenter(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
      const Point m = CGAL::midpoint(f->vertex(Cdt::cw(shortest))->point(), f->vertex(Cdt::ccw(shortest))->point());
      const double to_c = std::sqrt(CGAL::to_double(CGAL::squared_distance(m, c)));
      const double apex = kOffCentreHeight * std::sqrt(best);
      // Rounded to doubles: where exactly a Steiner point sits does not matter, and predicates
      // on plain doubles stay cheap where a chain of lazy constructions would not.
      return snapped(to_c <= apex ? c : m + (c - m) * FT(apex / to_c));
    }

    // Either inserts f's off-centre, or splits the constrained edge it would encroach. The
    // off-centre keeps clear of vertices and constraints by the shortest edge refinement keeps
    // to, or by f's shortest edge where that is shorter (a whole input segment).
    bool refine(Face_handle f) {
      const Point c = off_centre(f);
      double shortest = std::numeric_limits<double>::infinity();
      for (int i = 0; i < 3; ++i) shortest = std::min(shortest, edge_length(Edge(f, i)));
      const double clearance = std::min(request_.min_edge_length, shortest);
      // On doubles a nearly flat triangle may have no circumcentre (its denominator is zero).
      if (!std::isfinite(CGAL::to_double(c.x())) || !std::isfinite(CGAL::to_double(c.y()))) return false;
      // Constrained edges of f and of its neighbours that c encroaches (c inside their
      // diametral circle).
      std::vector<Face_handle> around{f};
      for (int i = 0; i < 3; ++i)
        if (!cdt_.is_infinite(f->neighbor(i))) around.push_back(f->neighbor(i));
      for (const Face_handle& g : around)
        for (int i = 0; i < 3; ++i) {
          if (!g->is_constrained(i)) continue;
          const Point& a = g->vertex(Cdt::cw(i))->point();
          const Point& b = g->vertex(Cdt::ccw(i))->point();
          if (CGAL::angle(a, c, b) != CGAL::OBTUSE) continue;
          if (splittable(Edge(g, i)) && split(Edge(g, i))) return true;
          // Too short (or frozen) to split, as the pieces of a tightly curved boundary under a
          // coarse cell are: c goes in all the same, where the triangle it makes on that edge is
          // obtuse, not the sliver that a far apex makes - unless c stands so near the edge that
          // this triangle would be flat.
          if (CGAL::to_double(CGAL::squared_distance(Segment(a, b), c)) <
              kMinHeightOverEdge * kMinHeightOverEdge * CGAL::to_double(CGAL::squared_distance(a, b)))
            return false;
        }
      Locate_type type;
      int li;
      const Face_handle at = cdt_.locate(c, type, li, f);
      // Only inside the face's own region: the segment from f to c must not cross a constraint,
      // which the region label tells (labels are from this pass; new faces have none).
      if (type != Cdt::FACE || cdt_.is_infinite(at) || at->info().id != f->info().id) return false;
      if (breaks_gap(c, at) || crowds_a_vertex(cdt_, c, at, clearance) || near_constraint(cdt_, at, c, 0.25 * clearance))
        return false;
      cdt_.insert(c, at)->info().interior = true;
      return true;
    }

    // Whether inserting c would replace a triangle on an edge too short to refine (a gap the
    // GapOpener bridged with a trapezoid: an edge across the gap, not along a wall, whose short
    // pieces refinement may well lean new points on): its new apex would be c, a sliver.
    bool breaks_gap(const Point& c, Face_handle at) const {
      conflicts_.clear();
      cdt_.get_conflicts(c, std::back_inserter(conflicts_), at);
      for (const Face_handle g : conflicts_)
        for (int i = 0; i < 3; ++i)
          if (!g->is_constrained(i) && edge_length(Edge(g, i)) < request_.min_edge_length) return true;
      return false;
    }

    // The shortest edge refinement may make around e: an eighth of the local cell (of the
    // finest cell without a size field). A boundary piece in coarse cells, such as the side of
    // a needle far narrower than its cells, is not split down to the finest cell's scale.
    double shortest_edge_near(const Edge& e) const {
      if (!request_.local_size) return request_.min_edge_length;
      const Point2 a = position(e.first->vertex(Cdt::cw(e.second))), b = position(e.first->vertex(Cdt::ccw(e.second)));
      return std::max(request_.min_edge_length, request_.local_size(Point2{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)}) / 8);
    }

    bool split(const Edge& e) {
      return edge_length(e) >= 2 * shortest_edge_near(e) && split_at_midpoint(e);
    }

    bool split_at_midpoint(const Edge& e) {
      const Vertex_handle a = e.first->vertex(Cdt::cw(e.second)), b = e.first->vertex(Cdt::ccw(e.second));
      // Both ends lie on one input segment (the constraint), so the midpoint does too.
      const std::array<std::uint32_t, 2> on = constraint_of(a, b);
      const Point mid = onto_segment(points_, on, CGAL::midpoint(a->point(), b->point()));
      if (request_.may_place_on_constraint && !request_.may_place_on_constraint(rounded(mid), on)) return false;
      if constexpr (kExactConstructions<T>)
        cdt_.insert(mid, e.first)->info().on = on;
      else
        cdt_.insert(mid, Cdt::EDGE, e.first, e.second)->info().on = on;  // see insert_on_constraint
      return true;
    }

    Cdt& cdt_;
    const RefinementRequest& request_;
    const std::vector<TriangulationPoint>& points_;
    std::vector<Pair> frozen_;
    // Triangles (by their vertices) whose refinement failed (a needle's band has tens of
    // thousands that no point can fix, where a pass adds a handful of points elsewhere).
    std::set<Triple> failed_;
    double min_angle_deg_ = 0;  // the angle refine_to refines to
    std::vector<std::array<Vertex_handle, 3>> too_short_;  // this pass's small-angle triangles with an edge too short to refine
    mutable std::vector<Face_handle> conflicts_;  // scratch
  };

};

// The band triangulation on traits Gt (a kernel, within CountingTraits).
template <class Gt>
TriangulationResult triangulate(const Gt& traits, const std::vector<TriangulationPoint>& points,
                                const std::vector<std::array<std::uint32_t, 2>>& constraints,
                                const RefinementRequest* refinement) {
  using B = Band<Cdt<Gt>>;
  using Point = typename B::Point;
  using FT = typename B::FT;
  Cdt<Gt> cdt(traits);
  std::vector<Point> exact;
  exact.reserve(points.size());
  for (const TriangulationPoint& p : points) {
    if constexpr (kExactConstructions<Cdt<Gt>>)
      exact.push_back(p.a == kNone ? Point(p.xy.x, p.xy.y) : exact[p.a] + (exact[p.b] - exact[p.a]) * FT(p.t));
    else
      exact.push_back(Point(p.xy.x, p.xy.y));  // on a segment: the nearest doubles to it
  }
  // Insert in Hilbert order, each point located from the previous one: without it, point
  // location walks across the triangulation for every point (quadratic along long chains).
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].used) order.push_back(i);
  using SortTraits = CGAL::Spatial_sort_traits_adapter_2<Gt, typename CGAL::Pointer_property_map<Point>::type>;
  CGAL::spatial_sort(order.begin(), order.end(), SortTraits(CGAL::make_property_map(exact)));
  std::vector<typename B::Vertex_handle> handle(points.size());
  typename B::Face_handle hint;
  for (const std::size_t i : order) {
    handle[i] = cdt.insert(exact[i], hint);
    hint = handle[i]->face();
    handle[i]->info().value = static_cast<std::uint32_t>(i);
    if (points[i].a != kNone) handle[i]->info().on = {points[i].a, points[i].b};
  }
  for (const auto& c : constraints)
    if (handle[c[0]] != handle[c[1]]) cdt.insert_constraint(handle[c[0]], handle[c[1]]);

  if (refinement) {
    typename B::GapOpener opener(cdt, *refinement, points);
    opener.run();
    typename B::Refiner refiner(cdt, *refinement, handle, points);
    refiner.run();
  }

  TriangulationResult out;
  for (const TriangulationPoint& p : points) out.points.push_back(p.xy);
  // Number the vertices the constraints created after the input points.
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (v->info().value != kNone) continue;
    v->info().value = static_cast<std::uint32_t>(out.points.size());
    // A point on a constraint lies on the boundary or a core edge: rounded to the nearest
    // doubles, it stays within half an ulp of that line.
    out.points.push_back(v->info().on[0] != kNone
                             ? Point2{B::nearest_double(v->point().x()), B::nearest_double(v->point().y())}
                             : B::position(v));
    out.added.push_back(TriangulationResult::Added{v->info().on, v->info().interior, v->info().pinned});
  }
  out.num_regions = B::label_regions(cdt);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    out.triangles.push_back({f->vertex(0)->info().value, f->vertex(1)->info().value, f->vertex(2)->info().value});
    out.region.push_back(f->info().id);
  }
  return out;
}

}  // namespace mixquad::band_triangulation
