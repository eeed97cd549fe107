// CgalGeometry<K>: the Geometry interface on a CGAL kernel. Included only by the per-kernel
// translation units (geometry_fast.cpp, geometry_epick.cpp, geometry_epeck.cpp).
//
// CGAL 5.5 has AABB traits for 3D only, so the boundary segments are lifted to the plane z = 0
// and stored as Segment_3 primitives; segment_tree.hpp hides that adaptation. Every decision
// (segment/box overlap, segment/segment intersection, ray crossing) is then re-made with the
// kernel's exact 2D predicates on the original coordinates: the 3D queries only cull.
#pragma once

#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <type_traits>
#include <utility>

#include "core/odd_counts.hpp"
#include "geometry/box_predicates.hpp"
#include "geometry/chain_faces.hpp"
#include "geometry/geometry.hpp"
#include "geometry/segment_tree.hpp"

namespace mixquad {

// Per input vertex, the loop (of the given loops' points) it is a vertex of, -1 for none.
inline std::vector<int> loop_of_input_vertex(const std::vector<std::uint32_t>& input_vertex,
                                             const std::vector<std::uint32_t>& loop, std::size_t num_vertices) {
  std::vector<int> out(num_vertices, -1);
  for (std::size_t i = 0; i < input_vertex.size(); ++i) out[input_vertex[i]] = static_cast<int>(loop[i]);
  return out;
}

template <class K>
class CgalGeometry final : public Geometry {
 public:
  using Point_2 = typename K::Point_2;
  using Segment_2 = typename K::Segment_2;

  CgalGeometry(const InputPolylines& input, Kernel kind, const FeatureAngles& features);

  Kernel kernel() const override { return kind_; }
  void segments_in_open_box(const Box& box, std::vector<std::uint32_t>& out) const override;
  void segments_near_box(const Box& box, std::vector<std::uint32_t>& out) const override;
  void filter_segments_meeting_closed_box(const Box& box, const std::uint32_t* first, const std::uint32_t* last,
                                          std::vector<std::uint32_t>& out) const override;
  void filter_segments_in_open_box(const Box& box, const std::uint32_t* first,
                                   const std::uint32_t* last,
                                   std::vector<std::uint32_t>& out) const override;
  std::int32_t region_at(const Point2& p) const override;
  bool on_boundary(const Point2& p) const override { return on_boundary(Point_2(p.x, p.y)); }
  ClosestPoint closest_point(const Point2& p) const override;
  bool meets_convex_polygon(const Point2* polygon, int n, const std::uint32_t* first,
                            const std::uint32_t* last) const override;

 private:
  struct LoopNesting {
    std::vector<int> parent;  // innermost enclosing loop, -1 for none
    std::vector<int> depth;   // number of enclosing loops
  };

  // Validation and set-up steps, in the order the constructor runs them.
  void load_input_loops(const InputPolylines& input);
  void check_intersections(const InputPolylines& input) const;
  LoopNesting nest_loops() const;
  std::vector<char> included_faces(const InputPolylines& input, const LoopNesting& nesting) const;
  void build_boundary(const InputPolylines& input, const LoopNesting& nesting,
                      const std::vector<char>& included, const FeatureAngles& features);
  // The same for an input with junctions: faces from the chains' plane graph.
  void build_chain_boundary(const InputPolylines& input, const FeatureAngles& features);
  std::vector<int> named_faces(const InputPolylines& input, const ChainFaces<K>& faces) const;
  // Features and extent of the oriented boundary b (next and loops set).
  static void mark_features(Boundary& b, const FeatureAngles& features);
  // Appends working loop or chain k to b (pts: its points on the kernel), reversed or not.
  void append_loop(const InputPolylines& input, std::uint32_t k, bool reverse, Boundary& b, std::vector<Point_2>& pts) const;
  // The oriented boundary (pts: its points on the kernel) becomes the working segment set.
  void adopt_boundary(Boundary b, std::vector<Point_2> pts);
  void label_regions(const InputPolylines& input);
  // The innermost loop around p (of the working loops), -1 for none.
  int innermost_loop(const Point_2& p, const std::vector<int>& depth) const;

  bool segment_meets_box(std::uint32_t s, const Box& box, bool closed) const;
  void filter_segments(const Box& box, const std::uint32_t* first, const std::uint32_t* last, bool closed,
                       std::vector<std::uint32_t>& out) const;
  // visit(s) for each working segment a ray from p crosses (half-open rule).
  template <class Visit>
  void for_each_crossing(const Point_2& p, Visit visit) const;
  // Per loop, whether p lies inside it (crossing parity).
  std::vector<std::uint32_t> loops_around(const Point_2& p) const;
  bool on_boundary(const Point_2& p) const;
  int segment_file_number(const InputPolylines& input, std::uint32_t s) const;
  int segment_line(const InputPolylines& input, std::uint32_t s) const;
  // Whether working segment s came from a --constraint file.
  bool is_constraint_edge(std::uint32_t s) const;
  // Whether working loop k is a chain with two ends.
  bool is_open_chain(std::uint32_t k) const { return next_[loop_offset_[k + 1] - 1] == kChainEnd; }
  // Hole point h, refused on the boundary.
  Point_2 hole_point(const InputPolylines& input, std::size_t h) const;
  // Per face of the chains' graph, its group: the faces a constraint parts are one, and -1 for
  // those joined to the outside; `groups` is their number.
  std::vector<int> group_faces(const ChainFaces<K>& faces, int& groups) const;
  // "segments 3 and 7", or for named rings "the edges from <vertex> and <vertex>".
  std::string segment_pair_name(const InputPolylines& input, std::uint32_t s, std::uint32_t t) const;

  Kernel kind_;
  // Working segment set: while validating, the input loops as walked; afterwards, the oriented
  // boundary (segment s from pts_[s] to pts_[next_[s]]).
  std::vector<Point_2> pts_;
  std::vector<std::uint32_t> next_;
  std::vector<std::uint32_t> loop_of_;
  std::vector<std::uint32_t> loop_offset_;
  std::vector<std::uint32_t> input_vertex_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> constraint_edges_;  // input vertices, sorted pairs
  SegmentTree<K> tree_;
  // Per boundary loop: the region just inside it (kNoRegion for a hole or a chain).
  std::vector<std::int32_t> loop_inside_region_;
};

// ---------------------------------------------------------------------------------------------

template <class K>
CgalGeometry<K>::CgalGeometry(const InputPolylines& input, Kernel kind,
                              const FeatureAngles& features)
    : kind_(kind) {
  load_input_loops(input);
  tree_.build(pts_, next_, kChainEnd);
  check_intersections(input);
  if (std::find(next_.begin(), next_.end(), kChainEnd) != next_.end() || !constraint_edges_.empty()) {
    build_chain_boundary(input, features);
  } else {
    const LoopNesting nesting = nest_loops();
    const std::vector<char> included = included_faces(input, nesting);
    build_boundary(input, nesting, included, features);
  }
  tree_.build(pts_, next_, kChainEnd);
  label_regions(input);
}

template <class K>
void CgalGeometry<K>::load_input_loops(const InputPolylines& input) {
  for (const InputSegment& seg : input.segments)
    if (seg.constraint) constraint_edges_.emplace_back(std::min(seg.a, seg.b), std::max(seg.a, seg.b));
  std::sort(constraint_edges_.begin(), constraint_edges_.end());
  loop_offset_.assign(1, 0);
  for (std::size_t k = 0; k < input.loops.size(); ++k) {
    const auto& verts = input.loops[k].vertices;
    const auto base = static_cast<std::uint32_t>(pts_.size());
    for (std::size_t i = 0; i < verts.size(); ++i) {
      const Point2& p = input.points[verts[i]];
      pts_.emplace_back(p.x, p.y);
      input_vertex_.push_back(verts[i]);
      const bool last = i + 1 == verts.size();
      next_.push_back(last ? (input.loops[k].closed ? base : kChainEnd) : base + static_cast<std::uint32_t>(i) + 1);
      loop_of_.push_back(static_cast<std::uint32_t>(k));
    }
    loop_offset_.push_back(static_cast<std::uint32_t>(pts_.size()));
  }
}

template <class K>
int CgalGeometry<K>::segment_file_number(const InputPolylines& input, std::uint32_t s) const {
  // The input segment joining the two vertices, as the file numbers segments.
  const std::uint32_t a = input_vertex_[s];
  const std::uint32_t b = input_vertex_[next_[s]];
  for (std::size_t i = 0; i < input.segments.size(); ++i) {
    const InputSegment& seg = input.segments[i];
    if ((seg.a == a && seg.b == b) || (seg.a == b && seg.b == a))
      return static_cast<int>(i) + input.index_base;
  }
  return 0;
}

template <class K>
std::string CgalGeometry<K>::segment_pair_name(const InputPolylines& input, std::uint32_t s,
                                               std::uint32_t t) const {
  if (!input.rings.empty()) return "the edges from " + input.vertex_pair_name(input_vertex_[s], input_vertex_[t]);
  return "segments " + std::to_string(segment_file_number(input, s)) + " and " +
         std::to_string(segment_file_number(input, t));
}

template <class K>
bool CgalGeometry<K>::is_constraint_edge(std::uint32_t s) const {
  const std::uint32_t a = input_vertex_[s], b = input_vertex_[next_[s]];
  return std::binary_search(constraint_edges_.begin(), constraint_edges_.end(), std::pair{std::min(a, b), std::max(a, b)});
}

template <class K>
int CgalGeometry<K>::segment_line(const InputPolylines& input, std::uint32_t s) const {
  const int n = segment_file_number(input, s) - input.index_base;
  return n >= 0 && n < static_cast<int>(input.segments.size()) ? input.segments[n].line : 0;
}

template <class K>
void CgalGeometry<K>::check_intersections(const InputPolylines& input) const {
  std::vector<std::uint32_t> candidates;
  for (std::uint32_t s = 0; s < pts_.size(); ++s) {
    if (next_[s] == kChainEnd) continue;
    const Point_2& a = pts_[s];
    const Point_2& b = pts_[next_[s]];
    candidates.clear();
    tree_.overlapping(CGAL::Bbox_2(a.bbox() + b.bbox()), candidates);
    for (std::uint32_t t : candidates) {
      if (t <= s) continue;
      const Point_2& c = pts_[t];
      const Point_2& d = pts_[next_[t]];
      bool bad;
      // Neighbours, and chains at a junction, share one end (no two segments join the same
      // vertices); they are wrong only if they fold back onto each other.
      const std::uint32_t s_ends[2] = {input_vertex_[s], input_vertex_[next_[s]]};
      const std::uint32_t t_ends[2] = {input_vertex_[t], input_vertex_[next_[t]]};
      int shared_s = -1, shared_t = -1;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
          if (s_ends[i] == t_ends[j]) shared_s = i, shared_t = j;
      if (shared_s >= 0) {
        const Point_2& shared = shared_s == 0 ? a : b;
        const Point_2& p = shared_s == 0 ? b : a;
        const Point_2& q = shared_t == 0 ? d : c;
        bad = CGAL::orientation(p, shared, q) == CGAL::COLLINEAR &&
              !CGAL::collinear_are_ordered_along_line(p, shared, q);
      } else {
        bad = CGAL::do_intersect(Segment_2(a, b), Segment_2(c, d));
      }
      if (!bad) continue;
      std::ostringstream msg;
      const std::uint32_t ls = loop_of_[s], lt = loop_of_[t];
      if (is_open_chain(ls) || is_open_chain(lt)) {
        // Chains have no loop to name, and a constraint's edges are in a file of their own.
        msg << "the edges from " << input.vertex_pair_name(input_vertex_[s], input_vertex_[t]) << " cross or touch";
        const std::uint32_t in_constraint = is_constraint_edge(s) ? s : is_constraint_edge(t) ? t : kChainEnd;
        if (in_constraint != kChainEnd) {
          const std::uint32_t v = input.is_constraint_point(input_vertex_[in_constraint]) ? input_vertex_[in_constraint]
                                                                                         : input_vertex_[next_[in_constraint]];
          throw InputError(input.constraint_file(v), segment_line(input, in_constraint), msg.str());
        }
      } else if (ls == lt) {
        msg << "the loop through " << input.vertex_name(input_vertex_[loop_offset_[ls]]) << " ("
            << loop_offset_[ls + 1] - loop_offset_[ls] << " vertices) intersects itself: "
            << segment_pair_name(input, s, t) << " meet";
      } else {
        msg << "the loops through "
            << input.vertex_pair_name(input_vertex_[loop_offset_[ls]], input_vertex_[loop_offset_[lt]])
            << " cross or touch: " << segment_pair_name(input, s, t) << " meet";
      }
      throw InputError(input.file, std::max(segment_line(input, s), segment_line(input, t)), msg.str());
    }
  }
}

template <class K>
template <class Visit>
void CgalGeometry<K>::for_each_crossing(const Point_2& p, Visit visit) const {
  // The ray leaves towards the nearest side of the boundary's box: it crosses fewer segments
  // (a horizontal ray through a comb of 200 teeth meets 400, a vertical one two).
  const CGAL::Bbox_3 box = tree_.bbox();
  const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y());
  const double reach[4] = {box.xmax() - x, x - box.xmin(), box.ymax() - y, y - box.ymin()};
  const int axis = static_cast<int>(std::min_element(reach, reach + 4) - reach);  // +x, -x, +y, -y
  constexpr int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};
  std::vector<std::uint32_t> candidates;
  tree_.crossing_ray(p, kDx[axis], kDy[axis], candidates);
  // Whether q lies strictly on the left of the ray's line (looking along the ray). Turning the
  // plane so the ray points towards +x maps "left" to "above"; orientations do not change.
  auto above = [&](const Point_2& q) {
    switch (axis) {
      case 0: return CGAL::compare_y(q, p) == CGAL::LARGER;
      case 1: return CGAL::compare_y(q, p) == CGAL::SMALLER;
      case 2: return CGAL::compare_x(q, p) == CGAL::SMALLER;
      default: return CGAL::compare_x(q, p) == CGAL::LARGER;
    }
  };
  for (std::uint32_t s : candidates) {
    const Point_2& a = pts_[s];
    const Point_2& b = pts_[next_[s]];
    // Half-open rule: a segment counts when it has one end strictly left of the ray's line and
    // the other on or right of it, and it passes ahead of p.
    const bool a_above = above(a);
    const bool b_above = above(b);
    if (a_above == b_above) continue;
    const CGAL::Orientation o = CGAL::orientation(a, b, p);
    if ((b_above && o == CGAL::LEFT_TURN) || (a_above && o == CGAL::RIGHT_TURN)) visit(s);
  }
}

template <class K>
std::vector<std::uint32_t> CgalGeometry<K>::loops_around(const Point_2& p) const {
  std::vector<std::uint32_t> crossed;  // a loop per crossing
  for_each_crossing(p, [&](std::uint32_t s) { crossed.push_back(loop_of_[s]); });
  return odd_counts(std::move(crossed));
}

template <class K>
typename CgalGeometry<K>::LoopNesting CgalGeometry<K>::nest_loops() const {
  const std::size_t n = loop_offset_.size() - 1;
  LoopNesting nesting{std::vector<int>(n, -1), std::vector<int>(n, 0)};
  std::vector<std::vector<std::uint32_t>> around(n);
  for (std::size_t k = 0; k < n; ++k) {
    // Loops neither cross nor touch, so one vertex tells whether the loop is inside another.
    for (const std::uint32_t loop : loops_around(pts_[loop_offset_[k]]))
      if (loop != k) around[k].push_back(loop);
    nesting.depth[k] = static_cast<int>(around[k].size());
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::uint32_t l : around[k])
      if (nesting.parent[k] < 0 || nesting.depth[l] > nesting.depth[nesting.parent[k]])
        nesting.parent[k] = static_cast<int>(l);
  return nesting;
}

template <class K>
bool CgalGeometry<K>::on_boundary(const Point_2& p) const {
  std::vector<std::uint32_t> candidates;
  tree_.overlapping(p.bbox(), candidates);
  for (std::uint32_t s : candidates)
    if (Segment_2(pts_[s], pts_[next_[s]]).has_on(p)) return true;
  return false;
}

template <class K>
std::vector<char> CgalGeometry<K>::included_faces(const InputPolylines& input,
                                                  const LoopNesting& nesting) const {
  const std::size_t n = nesting.depth.size();
  std::vector<char> included(n);
  if (input.holes.empty()) {
    // Without hole points, nested loops alternate between domain and hole, except that a face
    // holding a region seed or named by a loop label is a region.
    for (std::size_t k = 0; k < n; ++k) included[k] = nesting.depth[k] % 2 == 0;
    for (const RegionSeed& seed : input.region_seeds) {
      const Point_2 p(seed.point.x, seed.point.y);
      if (on_boundary(p)) continue;  // refused by label_regions
      const int innermost = innermost_loop(p, nesting.depth);
      if (innermost >= 0) included[innermost] = 1;
    }
    const std::vector<int> loop_of_vertex = loop_of_input_vertex(input_vertex_, loop_of_, input.points.size());
    for (const LoopLabel& named : input.loop_labels)
      if (loop_of_vertex[named.vertex] >= 0) included[loop_of_vertex[named.vertex]] = 1;
    return included;
  }
  // Triangle's rule: a hole point removes the face it lies in, whatever the nesting.
  std::fill(included.begin(), included.end(), 1);
  for (std::size_t h = 0; h < input.holes.size(); ++h) {
    const int innermost = innermost_loop(hole_point(input, h), nesting.depth);
    if (innermost >= 0) included[innermost] = 0;
  }
  return included;
}

template <class K>
void CgalGeometry<K>::build_boundary(const InputPolylines& input, const LoopNesting& nesting,
                                     const std::vector<char>& included,
                                     const FeatureAngles& features) {
  const std::size_t n = included.size();
  Boundary b;
  std::vector<Point_2> pts;
  // Each included face is a region, in loop order.
  std::vector<std::int32_t> region_of_face(n, kNoRegion);
  for (std::size_t k = 0; k < n; ++k) {
    if (!included[k]) continue;
    region_of_face[k] = static_cast<std::int32_t>(b.regions.size());
    b.regions.push_back(Region{0, 0.0, 0.0});
  }
  if (b.regions.empty()) throw InputError(input.file, 0, "the domain is empty (every face is a hole)");
  std::vector<int> new_index(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t inside = region_of_face[k];
    const std::int32_t outside = nesting.parent[k] >= 0 ? region_of_face[nesting.parent[k]] : kNoRegion;
    const std::uint32_t first = loop_offset_[k], last = loop_offset_[k + 1];
    const std::string where = "the loop through " + input.vertex_name(input_vertex_[first]);
    if (inside == kNoRegion && outside == kNoRegion) {
      warnings_.push_back(input.file + ":" + std::to_string(input.loops[k].line) + ": warning: " + where +
                          " has no domain on either side; it is ignored");
      continue;
    }
    // The domain must lie on the left: counter-clockwise around included faces (an interface
    // has its inner region on the left).
    const CGAL::Orientation o = CGAL::orientation_2(pts_.begin() + first, pts_.begin() + last, K());
    const bool ccw = inside != kNoRegion;
    const bool reverse = (o == CGAL::COUNTERCLOCKWISE) != ccw;
    if (reverse && ccw && nesting.depth[k] == 0)
      warnings_.push_back(input.file + ":" + std::to_string(input.loops[k].line) + ": warning: " + where +
                          " is an outer boundary but runs clockwise; it was re-oriented");
    new_index[k] = static_cast<int>(b.num_loops());
    append_loop(input, k, reverse, b, pts);
    b.left_region.push_back(ccw ? inside : outside);
    b.right_region.push_back(ccw ? outside : kNoRegion);
    loop_inside_region_.push_back(inside);
  }

  // Features, extent and area of the oriented boundary.
  mark_features(b, features);

  // One Polygon_with_holes_2 per region: the loop around it (counter-clockwise) and the loops
  // directly inside it (clockwise, so of negative area). Its area is theirs, on the kernel's
  // arithmetic (exact on Epeck, rounded once); CGAL sums triangles about each loop's first
  // vertex, so there is no cancellation far from the origin.
  auto polygon = [&](std::uint32_t l, bool counterclockwise) {
    CGAL::Polygon_2<K> loop(pts.begin() + b.loop_offset[l], pts.begin() + b.loop_offset[l + 1]);
    if ((loop.orientation() == CGAL::COUNTERCLOCKWISE) != counterclockwise) loop.reverse_orientation();
    return loop;
  };
  typename K::FT total = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (region_of_face[k] == kNoRegion) continue;
    CGAL::Polygon_with_holes_2<K> region(polygon(new_index[k], true));
    for (std::size_t c = 0; c < n; ++c)
      if (nesting.parent[c] == static_cast<int>(k)) region.add_hole(polygon(new_index[c], false));
    typename K::FT area = region.outer_boundary().area();
    for (auto hole = region.holes_begin(); hole != region.holes_end(); ++hole) area += hole->area();
    b.regions[region_of_face[k]].area = CGAL::to_double(area);
    total += area;
  }
  b.area = CGAL::to_double(total);

  adopt_boundary(std::move(b), std::move(pts));
}

template <class K>
void CgalGeometry<K>::append_loop(const InputPolylines& input, std::uint32_t k, bool reverse, Boundary& b,
                                  std::vector<Point_2>& pts) const {
  const std::uint32_t first = loop_offset_[k], last = loop_offset_[k + 1];
  const bool open = is_open_chain(k);
  const auto id = static_cast<std::uint32_t>(b.num_loops());
  const auto base = static_cast<std::uint32_t>(b.points.size());
  for (std::uint32_t i = 0; i < last - first; ++i) {
    const std::uint32_t src = reverse ? last - 1 - i : first + i;
    pts.push_back(pts_[src]);
    b.input_vertex.push_back(input_vertex_[src]);
    b.points.push_back(input.points[input_vertex_[src]]);
    b.loop.push_back(id);
    b.next.push_back(i + 1 < last - first ? base + i + 1 : open ? kChainEnd : base);
  }
  b.loop_offset.push_back(static_cast<std::uint32_t>(b.points.size()));
}

// Per loop label, the face inside its ring: beside the ring's edge from `vertex` to `next`, on
// the side `inside_left` says (kUnbounded where no chain holds that edge).
template <class K>
std::vector<int> CgalGeometry<K>::named_faces(const InputPolylines& input, const ChainFaces<K>& faces) const {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> chain_of_edge;  // directed, input vertices
  for (std::uint32_t s = 0; s < pts_.size(); ++s)
    if (next_[s] != kChainEnd) chain_of_edge[{input_vertex_[s], input_vertex_[next_[s]]}] = loop_of_[s];
  std::vector<int> named;
  for (const LoopLabel& label : input.loop_labels) {
    int face = ChainFaces<K>::kUnbounded;
    for (const bool forward : {true, false}) {
      const auto at = chain_of_edge.find(forward ? std::pair{label.vertex, label.next} : std::pair{label.next, label.vertex});
      if (at == chain_of_edge.end()) continue;
      // The chain runs along the edge (forward) or against it: its left is the edge's left or right.
      const bool left = forward == label.inside_left;
      face = left ? faces.left_face(at->second) : faces.right_face(at->second);
    }
    named.push_back(face);
  }
  return named;
}

template <class K>
typename CgalGeometry<K>::Point_2 CgalGeometry<K>::hole_point(const InputPolylines& input, std::size_t h) const {
  const Point_2 p(input.holes[h].x, input.holes[h].y);
  if (on_boundary(p))
    throw InputError(input.file, input.hole_line[h],
                     "hole point " + std::to_string(h + input.index_base) + " lies on the boundary");
  return p;
}

// Constraints part no face: the faces on their two sides are one group, and a group holding
// the outside is not domain.
template <class K>
std::vector<int> CgalGeometry<K>::group_faces(const ChainFaces<K>& faces, int& groups) const {
  const int nf = faces.num_faces();
  DisjointSets joined(static_cast<std::size_t>(nf) + 1);  // face f is f + 1, the outside 0
  for (std::uint32_t k = 0; k + 1 < loop_offset_.size(); ++k)
    if (is_constraint_edge(loop_offset_[k])) joined.unite(faces.left_face(k) + 1, faces.right_face(k) + 1);
  std::vector<int> group_of_root(static_cast<std::size_t>(nf) + 1, -1), group(nf, -1);
  groups = 0;
  for (int f = 0; f < nf; ++f) {
    const std::uint32_t root = joined.find(f + 1);
    if (root == joined.find(0)) continue;
    if (group_of_root[root] < 0) group_of_root[root] = groups++;
    group[f] = group_of_root[root];
  }
  return group;
}

template <class K>
void CgalGeometry<K>::adopt_boundary(Boundary b, std::vector<Point_2> pts) {
  pts_ = std::move(pts);
  next_ = b.next;
  loop_of_ = b.loop;
  loop_offset_ = b.loop_offset;
  input_vertex_ = b.input_vertex;
  boundary_ = std::move(b);
}

template <class K>
void CgalGeometry<K>::mark_features(Boundary& b, const FeatureAngles& features) {
  b.is_feature.assign(b.points.size(), 0);
  b.first_copy.resize(b.points.size());
  b.xmin = b.xmax = b.points[0].x;
  b.ymin = b.ymax = b.points[0].y;
  for (std::uint32_t i = 0; i < b.points.size(); ++i) {
    const Point2& v = b.points[i];
    b.xmin = std::min(b.xmin, v.x);
    b.xmax = std::max(b.xmax, v.x);
    b.ymin = std::min(b.ymin, v.y);
    b.ymax = std::max(b.ymax, v.y);
    b.first_copy[i] = i;
    // A chain's ends are junctions: always kept.
    if (b.is_chain_end(i)) {
      b.is_feature[i] = 1;
      continue;
    }
    const Point2 &p = b.points[b.previous(i)], &q = b.points[b.next[i]];
    const double ux = v.x - p.x, uy = v.y - p.y, wx = q.x - v.x, wy = q.y - v.y;
    const double turn = std::atan2(ux * wy - uy * wx, ux * wx + uy * wy) * 180.0 / M_PI;
    const double angle = 180.0 - turn;  // interior angle on the left (either side of an interface)
    b.is_feature[i] = angle < features.min_deg || angle > features.max_deg;
  }
  // The copies of a junction point to the first (chain ends are few: sorted by input vertex).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ends;
  for (std::uint32_t i = 0; i < b.points.size(); ++i)
    if (b.is_chain_end(i)) ends.emplace_back(b.input_vertex[i], i);
  std::sort(ends.begin(), ends.end());
  for (std::size_t k = 1; k < ends.size(); ++k)
    if (ends[k].first == ends[k - 1].first) b.first_copy[ends[k].second] = b.first_copy[ends[k - 1].second];
}

// The faces of the chains' graph (ChainFaces) are the regions, chosen as for loops: without
// hole points, faces alternate between domain and hole with the depth of their component, and
// a seeded face is domain; with hole points, every face but those holding one. A junction
// where the domain touches itself is refused. Each chain is oriented with the domain on its
// left and gets the regions beside it.
template <class K>
void CgalGeometry<K>::build_chain_boundary(const InputPolylines& input, const FeatureAngles& features) {
  const ChainSet<K> chains{pts_, next_, loop_offset_, input_vertex_};
  auto crossings = [this](const Point_2& p, auto visit) { this->for_each_crossing(p, visit); };
  const ChainFaces<K> faces(chains, crossings);
  const int nf = faces.num_faces();
  int groups = 0;
  const std::vector<int> group = group_faces(faces, groups);
  auto group_at = [&](int face) { return face < 0 ? -1 : group[face]; };
  std::vector<char> included(groups, input.holes.empty() ? 0 : 1);
  const std::vector<int> named = named_faces(input, faces);
  if (!input.loop_labels.empty()) {
    // Polygons (GeoJSON, WKT): the faces inside their outer rings are the domain; a gap between
    // neighbours, or a hole's face, is not.
    for (const int f : named)
      if (group_at(f) >= 0) included[group_at(f)] = 1;
  } else if (input.holes.empty()) {
    // A group is as deep as its outermost face (a constraint's ring inside a face is no hole).
    std::vector<int> depth(groups, std::numeric_limits<int>::max());
    for (int f = 0; f < nf; ++f)
      if (group[f] >= 0) depth[group[f]] = std::min(depth[group[f]], faces.depth(f));
    for (int g = 0; g < groups; ++g) included[g] = depth[g] % 2 == 0;
    for (const RegionSeed& seed : input.region_seeds) {
      const Point_2 p(seed.point.x, seed.point.y);
      if (on_boundary(p)) continue;  // refused by label_regions
      const int g = group_at(faces.face_at(p, crossings));
      if (g >= 0) included[g] = 1;
    }
  }
  for (std::size_t h = 0; h < input.holes.size(); ++h) {
    const int g = group_at(faces.face_at(hole_point(input, h), crossings));
    if (g >= 0) included[g] = 0;
  }
  std::vector<char> included_face(nf, 0);
  for (int f = 0; f < nf; ++f) included_face[f] = group[f] >= 0 && included[group[f]];
  const PinchedJunction pinch = faces.first_pinch(included_face);
  if (pinch.vertex != kChainEnd)
    throw InputError(input.constraint_file(pinch.vertex), pinch.vertex < input.point_line.size() ? input.point_line[pinch.vertex] : 0,
                     input.vertex_name(pinch.vertex) + " is a junction of " + std::to_string(pinch.degree) +
                         " segments where the domain touches itself (a face on two sides of it, or regions "
                         "meeting at a point only)");
  Boundary b;
  std::vector<std::int32_t> region_of_group(groups, kNoRegion);
  for (int g = 0; g < groups; ++g) {
    if (!included[g]) continue;
    region_of_group[g] = static_cast<std::int32_t>(b.regions.size());
    b.regions.push_back(Region{0, 0.0, 0.0});
  }
  if (b.regions.empty()) throw InputError(input.file, 0, "the domain is empty (every face is a hole)");
  auto region = [&](int face) { return group_at(face) < 0 ? kNoRegion : region_of_group[group_at(face)]; };
  // A constraint lies inside the domain, with one region on both sides.
  for (std::uint32_t k = 0; k < chains.num_chains(); ++k) {
    if (!is_constraint_edge(loop_offset_[k]) || region(faces.left_face(k)) != kNoRegion) continue;
    const std::uint32_t s = loop_offset_[k];
    const std::uint32_t v = input.is_constraint_point(input_vertex_[s]) ? input_vertex_[s] : input_vertex_[next_[s]];
    throw InputError(input.constraint_file(v), segment_line(input, s),
                     "the constraint through " + input.vertex_name(v) + " lies outside the domain (or leaves it)");
  }
  std::vector<Point_2> pts;
  std::vector<typename K::FT> region_area(b.regions.size(), 0);
  const Point_2 ref = pts_[0];
  for (std::uint32_t k = 0; k < chains.num_chains(); ++k) {
    std::int32_t left = region(faces.left_face(k)), right = region(faces.right_face(k));
    if (left == kNoRegion && right == kNoRegion) {
      warnings_.push_back(input.file + ":" + std::to_string(input.loops[k].line) + ": warning: the chain from " +
                          input.vertex_name(input_vertex_[loop_offset_[k]]) +
                          " has no domain on either side; it is ignored");
      continue;
    }
    const bool reverse = left == kNoRegion;
    if (reverse) std::swap(left, right);
    const auto base = static_cast<std::uint32_t>(b.points.size());
    append_loop(input, k, reverse, b, pts);
    b.left_region.push_back(left);
    b.right_region.push_back(right);
    loop_inside_region_.push_back(kNoRegion);
    // A region's area is the sum over its sides, each run with the region on its left.
    typename K::FT area = 0;
    for (std::uint32_t i = base; i < b.points.size(); ++i)
      if (b.next[i] != kChainEnd) area += CGAL::area(ref, pts[i], pts[b.next[i]]);
    region_area[left] += area;
    if (right != kNoRegion) region_area[right] -= area;
  }
  mark_features(b, features);
  std::vector<int> named_by(b.regions.size(), -1);  // per region: the first label naming it
  for (std::size_t i = 0; i < named.size(); ++i) {
    const std::int32_t r = region(named[i]);
    if (r == kNoRegion) continue;
    if (named_by[r] >= 0 && b.regions[r].label != input.loop_labels[i].label)
      throw InputError(input.file, 0,
                       input.loop_labels[i].name + " and " + input.loop_labels[named_by[r]].name +
                           " are one region (the same face) with different \"region\" labels");
    if (named_by[r] < 0) named_by[r] = static_cast<int>(i);
    b.regions[r].label = input.loop_labels[i].label;
  }
  typename K::FT total = 0;
  for (std::size_t r = 0; r < b.regions.size(); ++r) {
    b.regions[r].area = CGAL::to_double(region_area[r]);
    total += region_area[r];
  }
  b.area = CGAL::to_double(total);
  adopt_boundary(std::move(b), std::move(pts));
}

// Each seed labels the region it lies in. Seeds in no region are ignored (as Triangle does);
// two seeds that disagree about one region are an error rather than a silent choice.
template <class K>
void CgalGeometry<K>::label_regions(const InputPolylines& input) {
  std::vector<int> seed_of(boundary_.regions.size(), -1);
  for (std::size_t i = 0; i < input.region_seeds.size(); ++i) {
    const RegionSeed& seed = input.region_seeds[i];
    const std::string name = "region point " + std::to_string(i + input.index_base);
    if (on_boundary(Point_2(seed.point.x, seed.point.y)))
      throw InputError(input.file, seed.line, name + " lies on the boundary");
    const std::int32_t r = region_at(seed.point);
    if (r == kNoRegion) {
      warnings_.push_back(input.file + ":" + std::to_string(seed.line) + ": warning: " + name +
                          " lies outside the domain; it is ignored");
      continue;
    }
    Region& region = boundary_.regions[r];
    if (seed_of[r] >= 0 && (region.label != seed.label || region.max_area != seed.max_area))
      throw InputError(input.file, seed.line,
                       name + " and region point " + std::to_string(seed_of[r] + input.index_base) +
                           " lie in the same region but give it different attributes");
    seed_of[r] = static_cast<int>(i);
    region.label = seed.label;
    region.max_area = seed.max_area;
  }
  // Loop labels name the region inside their loop; two that disagree are an error too.
  std::vector<int> named_by(boundary_.regions.size(), -1);
  const std::vector<int> loop_of_vertex =
      loop_of_input_vertex(boundary_.input_vertex, boundary_.loop, input.points.size());
  for (std::size_t i = 0; i < input.loop_labels.size(); ++i) {
    const LoopLabel& named = input.loop_labels[i];
    const int loop = loop_of_vertex[named.vertex];
    const std::int32_t r = loop >= 0 ? loop_inside_region_[loop] : kNoRegion;
    if (r == kNoRegion) continue;  // a ring a hole point removed, or one no domain borders
    if (named_by[r] >= 0 && boundary_.regions[r].label != named.label)
      throw InputError(input.file, 0,
                       named.name + " and " + input.loop_labels[named_by[r]].name +
                           " are one region (the same outer ring) with different \"region\" labels");
    named_by[r] = static_cast<int>(i);
    boundary_.regions[r].label = named.label;
  }
}

template <class K>
bool CgalGeometry<K>::segment_meets_box(std::uint32_t s, const Box& box, bool closed) const {
  return mixquad::segment_meets_box<K>(pts_[s], pts_[next_[s]], box, closed);
}

template <class K>
void CgalGeometry<K>::filter_segments(const Box& box, const std::uint32_t* first, const std::uint32_t* last,
                                      bool closed, std::vector<std::uint32_t>& out) const {
  for (; first != last; ++first)
    if (segment_meets_box(*first, box, closed)) out.push_back(*first);
}

template <class K>
void CgalGeometry<K>::filter_segments_meeting_closed_box(const Box& box, const std::uint32_t* first,
                                                         const std::uint32_t* last,
                                                         std::vector<std::uint32_t>& out) const {
  filter_segments(box, first, last, true, out);
}

template <class K>
void CgalGeometry<K>::segments_near_box(const Box& box, std::vector<std::uint32_t>& out) const {
  const std::size_t first = out.size();
  tree_.overlapping(CGAL::Bbox_2(box.xmin, box.ymin, box.xmax, box.ymax), out);
  std::sort(out.begin() + first, out.end());
}

template <class K>
void CgalGeometry<K>::segments_in_open_box(const Box& box, std::vector<std::uint32_t>& out) const {
  std::vector<std::uint32_t> candidates;
  segments_near_box(box, candidates);
  filter_segments_in_open_box(box, candidates.data(), candidates.data() + candidates.size(), out);
}

template <class K>
void CgalGeometry<K>::filter_segments_in_open_box(const Box& box, const std::uint32_t* first,
                                                  const std::uint32_t* last,
                                                  std::vector<std::uint32_t>& out) const {
  filter_segments(box, first, last, false, out);
}

template <class K>
ClosestPoint CgalGeometry<K>::closest_point(const Point2& p) const {
  const Point_2 q(p.x, p.y);
  const auto [nearest, segment] = tree_.closest_point(q);
  ClosestPoint c;
  c.point = nearest;
  c.segment = segment;
  if constexpr (!std::is_same_v<typename K::FT, double>) {
    // Exact constructions: the foot of the perpendicular on the segment found in doubles,
    // computed exactly and rounded once (exact() first, so the rounding is of the exact value,
    // not of an interval around it).
    const Point_2& a = pts_[segment];
    const Point_2& b = pts_[next_[segment]];
    const typename K::Vector_2 ab = b - a;
    const typename K::FT length2 = ab.squared_length();
    const typename K::FT t = length2 > 0 ? ((q - a) * ab) / length2 : typename K::FT(0);
    const Point_2 foot = t <= 0 ? a : t >= 1 ? b : a + t * ab;
    CGAL::exact(foot);
    c.point = Point2{CGAL::to_double(foot.x()), CGAL::to_double(foot.y())};
  }
  c.distance = std::hypot(c.point.x - p.x, c.point.y - p.y);
  return c;
}

template <class K>
bool CgalGeometry<K>::meets_convex_polygon(const Point2* polygon, int n, const std::uint32_t* first,
                                           const std::uint32_t* last) const {
  // Separating axes again: the polygon's edges and the segment's normal.
  std::vector<Point_2> poly;
  poly.reserve(n);
  for (int i = 0; i < n; ++i) poly.emplace_back(polygon[i].x, polygon[i].y);
  for (; first != last; ++first) {
    const Point_2& a = pts_[*first];
    const Point_2& b = pts_[next_[*first]];
    for (int i = 0; i < n; ++i)
      if (CGAL::orientation(poly[i], poly[(i + 1) % n], a) == CGAL::COLLINEAR &&
          CGAL::collinear_are_strictly_ordered_along_line(poly[i], a, poly[(i + 1) % n]))
        return true;
    bool separated = false;
    for (int i = 0; i < n && !separated; ++i) {
      const Point_2& u = poly[i];
      const Point_2& v = poly[(i + 1) % n];
      separated = CGAL::orientation(u, v, a) != CGAL::LEFT_TURN && CGAL::orientation(u, v, b) != CGAL::LEFT_TURN;
    }
    if (separated) continue;
    bool left = false, right = false;
    for (const Point_2& c : poly) {
      const CGAL::Orientation o = CGAL::orientation(a, b, c);
      left = left || o == CGAL::LEFT_TURN;
      right = right || o == CGAL::RIGHT_TURN;
    }
    if (left && right) return true;
  }
  return false;
}

template <class K>
int CgalGeometry<K>::innermost_loop(const Point_2& p, const std::vector<int>& depth) const {
  int innermost = -1;
  for (const std::uint32_t loop : loops_around(p))
    if (innermost < 0 || depth[loop] > depth[innermost]) innermost = static_cast<int>(loop);
  return innermost;
}

// A ray from p crosses the boundary of p's region an odd number of times, and of every other
// region an even number: each crossed segment counts for the regions on both its sides.
template <class K>
std::int32_t CgalGeometry<K>::region_at(const Point2& p) const {
  std::vector<std::int32_t> sides;
  for_each_crossing(Point_2(p.x, p.y), [&](std::uint32_t s) {
    const std::uint32_t l = loop_of_[s];
    sides.push_back(boundary_.left_region[l]);
    if (boundary_.right_region[l] != kNoRegion) sides.push_back(boundary_.right_region[l]);
  });
  const std::vector<std::int32_t> around = odd_counts(std::move(sides));
  return around.empty() ? kNoRegion : around.front();
}

}  // namespace mixquad
