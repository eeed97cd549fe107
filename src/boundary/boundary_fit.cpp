#include "boundary/boundary_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>

#include "boundary/recombine.hpp"
#include "core/measures.hpp"
#include "geometry/constrained_triangulation.hpp"
#include "mesh/mesh_edges.hpp"

namespace mixquad {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr double kFar = std::numeric_limits<double>::infinity();

enum class NodeStatus : std::uint8_t { Inside, Outside, OnBoundary };

struct NodeInfo {
  NodeStatus status = NodeStatus::Inside;
  double distance = kFar;  // to the boundary; kFar where the node is known to be far
  ClosestPoint nearest;    // valid when distance is finite
};

double leaf_side(const Quadtree& tree, std::uint32_t leaf) {
  return std::ldexp(tree.lattice.root_size, -tree.leaves[leaf].level);
}

Point2 node_point(const Mesh& m, std::uint32_t n) { return Point2{m.xy[2 * n], m.xy[2 * n + 1]}; }

double distance(const Point2& a, const Point2& b) { return std::hypot(b.x - a.x, b.y - a.y); }

constexpr double kHalf = 0.5;

// Constructed boundary points keep this many ulps of the largest coordinate, and twice the
// mesh checker's length tolerance, away from every other wall
// (BandBuilder::clear_of_other_walls).
constexpr double kWallClearanceUlps = 8;

// The side of the smallest leaf around p (p lies on the closure of at least one leaf).
double local_cell_size(const Quadtree& tree, const Point2& p) {
  std::int64_t lx, ly;
  tree.lattice_cell_of(p, lx, ly);
  double h = kFar;
  for (int k = 0; k < 4; ++k) {
    const std::int64_t leaf = tree.find_leaf(lx - (k & 1), ly - (k >> 1));
    if (leaf >= 0) h = std::min(h, leaf_side(tree, static_cast<std::uint32_t>(leaf)));
  }
  return std::isfinite(h) ? h : std::ldexp(tree.lattice.root_size, -tree.max_level());
}

// A node whose four surrounding lattice cells lie in leaves the boundary does not cross is
// inside the domain, at least half a cell from the boundary (balanced neighbours are at least
// half as large). Every other node is located exactly.
std::vector<NodeInfo> classify_nodes(const ConformingMesh& cm, const Quadtree& tree, const Geometry& g) {
  std::vector<NodeInfo> info(cm.mesh.num_nodes());
  for (std::size_t n = 0; n < info.size(); ++n) {
    std::uint32_t x, y;
    node_lattice_point(cm.node_key[n], x, y);
    bool next_to_inside = false, next_to_outside = false, next_to_crossing = false;
    for (int k = 0; k < 4; ++k) {
      const std::int64_t leaf = tree.find_leaf(std::int64_t{x} - (k & 1), std::int64_t{y} - (k >> 1));
      if (leaf < 0) next_to_outside = true;  // a removed quadrant, or beyond the root grid
      else if (tree.leaves[leaf].location == Location::Crossing) next_to_crossing = true;
      else next_to_inside = true;
    }
    if (!next_to_crossing && !next_to_outside) continue;
    const Point2 p = node_point(cm.mesh, static_cast<std::uint32_t>(n));
    NodeInfo& i = info[n];
    // Off the boundary, a corner of an inside leaf is inside and one of a removed quadrant
    // outside: only nodes amid crossing leaves need the ray test.
    if (g.on_boundary(p)) {
      i.status = NodeStatus::OnBoundary;
      i.nearest = g.closest_point(p);
      i.distance = 0;
    } else if (next_to_inside != next_to_outside ? next_to_inside : g.contains(p)) {
      i.nearest = g.closest_point(p);
      i.distance = i.nearest.distance;
    } else {
      i.status = NodeStatus::Outside;
    }
  }
  return info;
}

// Whether node n, lying on the boundary, stands nearer than `snap` to an end of its segment
// without being it: a core cell with that node would leave the band a corner, the node a hair
// from it and a sliver between (a lattice line 6e-6 from a corner at y = 85.9).
bool crowds_a_vertex(const Geometry& g, const Mesh& m, std::uint32_t n, const NodeInfo& info, double snap) {
  const Boundary& b = g.boundary();
  const Point2 p = node_point(m, n);
  for (const std::uint32_t v : {info.nearest.segment, b.next[info.nearest.segment]}) {
    const double d = distance(p, b.points[v]);
    if (d > 0 && d < snap) return true;
  }
  return false;
}

bool is_core_cell(const Mesh& m, std::size_t c, const Quadtree& tree, const Geometry& g,
                  const std::vector<NodeInfo>& nodes, double margin, double snap) {
  const std::uint32_t leaf = m.cell_leaf[c];
  const double keep = margin * leaf_side(tree, leaf);
  const std::uint32_t* n = m.cell_begin(c);
  const int size = static_cast<int>(m.cell_size(c));
  bool any_inside = false, all_far = true;
  for (int k = 0; k < size; ++k) {
    const NodeInfo& i = nodes[n[k]];
    if (i.status == NodeStatus::Outside) return false;
    if (i.status == NodeStatus::OnBoundary && crowds_a_vertex(g, m, n[k], i, snap * leaf_side(tree, leaf)))
      return false;
    if (i.status == NodeStatus::Inside) {
      if (i.distance < keep) return false;
      any_inside = true;
    }
    all_far = all_far && std::isinf(i.distance);
  }
  // Far nodes are surrounded by uncrossed leaves: nothing of the boundary can reach the cell.
  if (all_far) return true;
  Point2 poly[4];
  Box box{kFar, kFar, -kFar, -kFar};
  Point2 centroid{0, 0};
  for (int k = 0; k < size; ++k) {
    poly[k] = node_point(m, n[k]);
    box = Box{std::min(box.xmin, poly[k].x), std::min(box.ymin, poly[k].y), std::max(box.xmax, poly[k].x),
              std::max(box.ymax, poly[k].y)};
    centroid.x += poly[k].x / size;
    centroid.y += poly[k].y / size;
  }
  std::vector<std::uint32_t> near;
  g.segments_near_box(box, near);
  if (g.meets_convex_polygon(poly, size, near.data(), near.data() + near.size())) return false;
  // Untouched, so wholly inside or wholly outside; with every node on the boundary, the leaf
  // tells (an inside leaf's cells are inside), else ask.
  return any_inside || tree.leaves[leaf].location == Location::Inside || g.contains(centroid);
}

// The band's planar straight-line graph. Points 0..nb-1 are the boundary vertices.
struct BandGraph {
  std::vector<TriangulationPoint> points;
  std::vector<std::uint32_t> mesh_node;  // per point: the conforming mesh node it is, or kNone
  std::vector<NodeMotion> motion;        // per point
  std::vector<std::array<std::uint32_t, 2>> constraints;
  std::vector<std::array<std::uint32_t, 2>> core_edges;  // the constraints that must not be split
  // The constraints along the input boundary, directed as its loops run (the domain on their
  // left): they tell on which side of the boundary a triangle lies without constructing
  // anything (band_regions).
  std::vector<std::array<std::uint32_t, 2>> boundary_pieces;
  std::size_t projected = 0;
};

// A point the band puts on a boundary chord (see BandBuilder): a core node lying on it, or the
// projection of a core node.
struct ChainPoint {
  std::uint32_t chord;  // the chord's first vertex
  double t;             // position along the chord, 0..1
  Point2 p;
  double snap;          // a projection this close to another chain point is dropped
  std::uint32_t id;     // the graph point of a core node; kNone for a projection
  bool operator<(const ChainPoint& o) const { return std::tie(chord, t) < std::tie(o.chord, o.t); }
};

// Builds the band's graph. The band follows the input boundary through its chords: the input
// loops less the vertices that are not features, not used by the core, and lie within a
// rounding-level tolerance of the chord over them (Douglas-Peucker). Those vertices carry no
// shape - only wiggles of a few ulps, as in near-collinear chains - and keeping them would
// leave slivers of that width in the band.
class BandBuilder {
 public:
  BandBuilder(const Mesh& m, const Quadtree& tree, const Geometry& g, std::vector<NodeInfo>& nodes,
              const std::vector<char>& core, const BoundaryFitOptions& options)
      : m_(m), tree_(tree), g_(g), nodes_(nodes), core_(core), options_(options), b_(g.boundary()) {}

  // Whether p, a point to construct on chord c, keeps clear of every other boundary segment
  // (the neighbouring chords included, so of the chord's own end vertices too). Closer than
  // a few ulps, its rounded position could fall onto or across that wall, or onto a vertex:
  // where walls come that close only input vertices and chords are used.
  bool clear_of_other_walls(const Point2& p, std::uint32_t c) const {
    const double r = wall_clearance_;
    near_.clear();
    g_.segments_near_box(Box{p.x - r, p.y - r, p.x + r, p.y + r}, near_);
    for (const std::uint32_t s : near_)
      if (chord_[s] != c && distance_to_segment(p, b_.points[s], b_.points[b_.next[s]]) <= r) return false;
    return true;
  }

  // The width of the channel or spike p (on chord c) lies in, up to `reach`: the distance to
  // the nearest other wall running alongside (within 30 degrees of parallel) whose nearest
  // point to p lies strictly inside it. Not the neighbouring chord at an open corner (its
  // nearest point is the corner), nor a wall meeting this one across (a reflex corner).
  double channel_width(const Point2& p, std::uint32_t c, double reach) const {
    near_.clear();
    g_.segments_near_box(Box{p.x - reach, p.y - reach, p.x + reach, p.y + reach}, near_);
    const Point2 &ca = b_.points[c], &cb = b_.points[chord_end_[c]];
    const double cx = cb.x - ca.x, cy = cb.y - ca.y, clen = std::hypot(cx, cy);
    double best = reach;
    for (const std::uint32_t s : near_) {
      if (chord_[s] == c) continue;
      const Point2 &a = b_.points[s], &e = b_.points[b_.next[s]];
      const double dx = e.x - a.x, dy = e.y - a.y, len2 = dx * dx + dy * dy;
      if (std::abs(cx * dy - cy * dx) > kHalf * clen * std::sqrt(len2)) continue;  // sin 30 deg
      const double t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2;
      if (t > 0 && t < 1) best = std::min(best, distance(p, Point2{a.x + t * dx, a.y + t * dy}));
    }
    return best;
  }

  // A kept vertex hovering over another wall, nearer than an eighth of its cell (a hole's
  // corner 1e-9 above the outer edge), gets its foot on that wall as a band point: the gap
  // between them is then an edge of its own, which the triangulation opens with a trapezoid,
  // where a triangle from the vertex to two far points of the wall would be flat.
  void add_vertex_feet(BandGraph& graph, std::vector<ChainPoint>& chain_points) {
    for (std::uint32_t v = 0; v < b_.points.size(); ++v) {
      if (!kept_[v]) continue;
      const Point2& p = b_.points[v];
      const double reach = local_cell_size(tree_, p) / 8;
      near_.clear();
      g_.segments_near_box(Box{p.x - reach, p.y - reach, p.x + reach, p.y + reach}, near_);
      const std::vector<std::uint32_t> candidates = near_;
      for (const std::uint32_t s : candidates) {
        if (s == v || b_.next[s] == v) continue;
        const std::uint32_t c = chord_[s];
        if (c == chord_[v] || chord_end_[c] == v) continue;
        const Point2 &a = b_.points[c], &e = b_.points[chord_end_[c]];
        const double dx = e.x - a.x, dy = e.y - a.y;
        const double t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy);
        if (!(t > 0 && t < 1)) continue;
        const Point2 foot = point_along(a, e, t);
        // Across a gap only: not beside a vertex of that wall (the next bend of the same curve).
        if (distance(p, foot) >= reach || distance(foot, a) <= reach || distance(foot, e) <= reach ||
            !clear_of_other_walls(foot, c))
          continue;
        graph.points.push_back(TriangulationPoint{foot, c, chord_end_[c], t});
        graph.mesh_node.push_back(kNone);
        graph.motion.push_back(NodeMotion{NodeMotion::Kind::Fixed, 0, 0});
        chain_points.push_back(ChainPoint{c, t, foot, 0.0, static_cast<std::uint32_t>(graph.points.size() - 1)});
        ++graph.projected;
      }
    }
  }

  // The chord a constraint of the band lies on, from its two ends (graph points): a sliding
  // end knows it, two kept vertices are its ends; kNone for a constraint off the boundary.
  std::uint32_t chord_of(const BandGraph& graph, const std::array<std::uint32_t, 2>& ends) const {
    for (const std::uint32_t id : ends)
      if (id < graph.motion.size() && graph.motion[id].kind == NodeMotion::Kind::Sliding) return graph.motion[id].a;
    const std::size_t nb = b_.points.size();
    if (ends[0] < nb && ends[1] < nb) {
      if (kept_[ends[0]] && chord_end_[ends[0]] == ends[1]) return ends[0];
      if (kept_[ends[1]] && chord_end_[ends[1]] == ends[0]) return ends[1];
    }
    return kNone;
  }

  BandGraph build() {
    BandGraph graph;
    for (const Point2& p : b_.points) graph.points.push_back(TriangulationPoint{p});
    graph.mesh_node.assign(b_.points.size(), kNone);
    graph.motion.assign(b_.points.size(), NodeMotion{NodeMotion::Kind::Fixed, 0, 0});
    kept_.assign(b_.is_feature.begin(), b_.is_feature.end());
    // Edges of exactly one core cell, directed as in that cell (the core on their left).
    const std::vector<std::array<std::uint32_t, 2>> core_edges = mesh_edges(m_, &core_).boundary;
    std::vector<std::uint32_t> point_of_node(m_.num_nodes(), kNone);
    std::vector<std::uint32_t> core_boundary_nodes;
    for (const auto& e : core_edges)
      for (std::uint32_t n : e)
        if (point_of_node[n] == kNone) {
          point_of_node[n] = add_core_node(graph, n);
          core_boundary_nodes.push_back(n);
        }
    simplify_loops();
    for (std::uint32_t v = 0; v < b_.points.size(); ++v) graph.points[v].used = kept_[v] != 0;

    const std::vector<double> node_size = core_node_sizes();
    std::vector<ChainPoint> chain_points;
    for (std::uint32_t n : core_boundary_nodes) {
      const std::uint32_t id = point_of_node[n];
      if (nodes_[n].status == NodeStatus::Inside) {
        chain_points.push_back(on_chord(nodes_nearest(n), node_size[n], kNone));
      } else if (id >= b_.points.size()) {
        chain_points.push_back(on_chord(nodes_[n].nearest, 0.0, id));
        const std::uint32_t c = chord_[nodes_[n].nearest.segment];
        graph.motion[id] = NodeMotion{NodeMotion::Kind::Sliding, c, chord_end_[c]};
      }
    }
    add_vertex_feet(graph, chain_points);
    for (const auto& e : core_edges) {
      graph.constraints.push_back({point_of_node[e[0]], point_of_node[e[1]]});
      graph.core_edges.push_back({point_of_node[e[0]], point_of_node[e[1]]});
      core_pairs_.push_back({std::min(point_of_node[e[0]], point_of_node[e[1]]),
                             std::max(point_of_node[e[0]], point_of_node[e[1]])});
    }
    std::sort(core_pairs_.begin(), core_pairs_.end());
    add_boundary_chains(graph, std::move(chain_points));
    return graph;
  }

 private:
  // Marks the vertices each loop keeps, then maps every segment to its chord.
  void simplify_loops() {
    const double diag = std::hypot(b_.xmax - b_.xmin, b_.ymax - b_.ymin);
    const double largest = std::max({std::abs(b_.xmin), std::abs(b_.xmax), std::abs(b_.ymin), std::abs(b_.ymax)});
    // A quarter of the checker's length tolerance at most: boundary nodes on a chord stay
    // within it of the polyline even after rounding.
    tolerance_ = std::min(std::max(1e-12 * diag, 4 * std::numeric_limits<double>::epsilon() * largest),
                          0.25 * length_tolerance(b_));
    wall_clearance_ = std::max(kWallClearanceUlps * std::numeric_limits<double>::epsilon() * largest,
                               2 * length_tolerance(b_));
    chord_.assign(b_.points.size(), 0);
    chord_end_.assign(b_.points.size(), 0);
    for (std::size_t l = 0; l < b_.num_loops(); ++l) {
      const std::uint32_t first = b_.loop_offset[l], last = b_.loop_offset[l + 1];
      std::vector<std::uint32_t> anchors;
      for (std::uint32_t v = first; v < last; ++v)
        if (kept_[v]) anchors.push_back(v);
      if (anchors.size() < 2) anchors = {first, farthest_from(first, first, last)};
      for (std::uint32_t v : anchors) kept_[v] = 1;
      for (std::size_t i = 0; i < anchors.size(); ++i) keep_far_vertices(anchors[i], anchors[(i + 1) % anchors.size()], first, last);
      std::uint32_t anchor = last - 1;
      while (!kept_[anchor]) --anchor;
      for (std::uint32_t v = first; v < last; ++v) {
        if (kept_[v]) {
          chord_end_[anchor] = v;
          anchor = v;
        }
        chord_[v] = anchor;
      }
      chord_end_[anchor] = first;
      while (!kept_[chord_end_[anchor]]) chord_end_[anchor] = b_.next[chord_end_[anchor]];
    }
  }

  std::uint32_t farthest_from(std::uint32_t v, std::uint32_t first, std::uint32_t last) const {
    std::uint32_t best = v;
    for (std::uint32_t w = first; w < last; ++w)
      if (distance(b_.points[w], b_.points[v]) > distance(b_.points[best], b_.points[v])) best = w;
    return best;
  }

  // Douglas-Peucker between kept vertices a and b (walking the loop from a to b).
  void keep_far_vertices(std::uint32_t a, std::uint32_t b, std::uint32_t first, std::uint32_t last) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> work{{a, b}};
    while (!work.empty()) {
      const auto [u, w] = work.back();
      work.pop_back();
      const Point2 &p = b_.points[u], &q = b_.points[w];
      const double len = distance(p, q);
      double worst = 0;
      std::uint32_t far = kNone;
      for (std::uint32_t v = u + 1 == last ? first : u + 1; v != w; v = v + 1 == last ? first : v + 1) {
        const Point2& x = b_.points[v];
        const double d = len > 0 ? std::abs((q.x - p.x) * (x.y - p.y) - (q.y - p.y) * (x.x - p.x)) / len : distance(x, p);
        if (d > worst) {
          worst = d;
          far = v;
        }
      }
      if (far == kNone || worst <= tolerance_) continue;
      kept_[far] = 1;
      work.push_back({u, far});
      work.push_back({far, w});
    }
  }

  // Per node: the smallest cell side among its core cells.
  std::vector<double> core_node_sizes() const {
    std::vector<double> size(m_.num_nodes(), kFar);
    for (std::size_t c = 0; c < m_.num_cells(); ++c) {
      if (!core_[c]) continue;
      const double h = leaf_side(tree_, m_.cell_leaf[c]);
      for (std::size_t k = 0; k < m_.cell_size(c); ++k) size[m_.cell_begin(c)[k]] = std::min(size[m_.cell_begin(c)[k]], h);
    }
    return size;
  }

  std::uint32_t add_core_node(BandGraph& graph, std::uint32_t n) {
    const Point2 p = node_point(m_, n);
    if (nodes_[n].status == NodeStatus::OnBoundary) {
      // A core node on an input vertex is that vertex (and the band keeps the vertex).
      const std::uint32_t s = nodes_[n].nearest.segment;
      for (std::uint32_t v : {s, b_.next[s]})
        if (b_.points[v].x == p.x && b_.points[v].y == p.y) {
          graph.mesh_node[v] = n;
          kept_[v] = 1;
          return v;
        }
    }
    // Core nodes on the boundary learn their chord (and so how they slide) once it is known.
    graph.points.push_back(TriangulationPoint{p});
    graph.mesh_node.push_back(n);
    graph.motion.push_back(NodeMotion{NodeMotion::Kind::Free, 0, 0});
    return static_cast<std::uint32_t>(graph.points.size() - 1);
  }

  const ClosestPoint& nodes_nearest(std::uint32_t n) {
    NodeInfo& i = nodes_[n];
    if (!std::isfinite(i.distance)) {
      i.nearest = g_.closest_point(node_point(m_, n));
      i.distance = i.nearest.distance;
    }
    return i.nearest;
  }

  // The point of c's chord nearest to c's point.
  ChainPoint on_chord(const ClosestPoint& c, double h, std::uint32_t id) const {
    const std::uint32_t chord = chord_[c.segment];
    const Point2& a = b_.points[chord];
    const Point2& b = b_.points[chord_end_[chord]];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double t = std::clamp(((c.point.x - a.x) * dx + (c.point.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    return ChainPoint{chord, t, point_along(a, b, t), options_.snap_fraction * h, id};
  }

  bool joined_by_core_edge(std::uint32_t a, std::uint32_t b) const {
    return std::binary_search(core_pairs_.begin(), core_pairs_.end(), std::array<std::uint32_t, 2>{std::min(a, b), std::max(a, b)});
  }

  struct ChainEntry {
    std::uint32_t id;  // graph point, kNone for a projection not yet added
    double t;          // along the segment
    Point2 p;
  };

  // The points of one chord's chain: its ends, the core nodes on it, and the projections that
  // are not too close to any of those or to each other.
  std::vector<ChainEntry> chain_of(std::uint32_t c, const ChainPoint* first, const ChainPoint* last) const {
    std::vector<ChainEntry> chain{{c, 0.0, b_.points[c]}};
    const Point2& end = b_.points[chord_end_[c]];
    // The points lie on a line in t order: the nearest kept point before a projection is the
    // chain's last, the nearest core point after it the next core point (or the chord's end).
    std::vector<Point2> next_fixed(static_cast<std::size_t>(last - first));
    Point2 fixed = end;
    for (std::ptrdiff_t i = last - first - 1; i >= 0; --i) {
      next_fixed[i] = fixed;
      if (first[i].id != kNone) fixed = first[i].p;
    }
    for (const ChainPoint* cp = first; cp != last; ++cp) {
      if (cp->id != kNone) {
        chain.push_back({cp->id, cp->t, cp->p});
        continue;
      }
      const bool crowded = distance(cp->p, chain.back().p) < cp->snap || distance(cp->p, next_fixed[cp - first]) < cp->snap;
      if (!crowded && clear_of_other_walls(cp->p, c)) chain.push_back({kNone, cp->t, cp->p});
    }
    chain.push_back({chord_end_[c], 1.0, end});
    return chain;
  }

  // Each chord becomes a chain through its chain points, with extra points wherever a piece is
  // longer than the cells beside it (so band triangles across thin parts stay well shaped) -
  // except along core edges lying on the boundary, which are already edges.
  void add_boundary_chains(BandGraph& graph, std::vector<ChainPoint> points) {
    std::sort(points.begin(), points.end());
    std::size_t k = 0;
    for (std::uint32_t c = 0; c < b_.points.size(); ++c) {
      if (!kept_[c]) continue;
      while (k < points.size() && points[k].chord < c) ++k;
      std::size_t end = k;
      while (end < points.size() && points[end].chord == c) ++end;
      const std::vector<ChainEntry> chain = chain_of(c, points.data() + k, points.data() + end);
      k = end;
      std::uint32_t last = c;
      for (std::size_t i = 1; i < chain.size(); ++i) {
        const ChainEntry &p = chain[i - 1], &q = chain[i];
        if (!(p.id != kNone && q.id != kNone && joined_by_core_edge(p.id, q.id))) {
          const Point2 mid{0.5 * (p.p.x + q.p.x), 0.5 * (p.p.y + q.p.y)};
          const double cell = local_cell_size(tree_, mid);
          // Across a channel thinner than half the cells (no core cell fits in it), pieces as
          // long as it is wide, down to a quarter cell: the triangles spanning it then have
          // angles near 45 to 60 degrees and pair into quads, where cell-long pieces on both
          // walls made slivers.
          const double width = channel_width(mid, c, cell);
          const double spacing = width < 0.5 * cell ? std::max(0.25 * cell, width) : cell;
          const int pieces = static_cast<int>(std::ceil(distance(p.p, q.p) / spacing));
          for (int j = 1; j < pieces; ++j) {
            const double t = p.t + (q.t - p.t) * j / pieces;
            if (clear_of_other_walls(point_on_chord(c, t), c)) last = add_chain_point(graph, c, last, t);
          }
        }
        const std::uint32_t id = q.id != kNone ? q.id : add_chain_point(graph, c, last, q.t);
        if (q.id != kNone) {
          graph.constraints.push_back({last, id});
          if (!joined_by_core_edge(last, id)) graph.boundary_pieces.push_back({last, id});
        }
        last = id;
      }
    }
  }

  Point2 point_on_chord(std::uint32_t c, double t) const { return point_along(b_.points[c], b_.points[chord_end_[c]], t); }

  // A new point on chord c at parameter t, chained after `last`.
  std::uint32_t add_chain_point(BandGraph& graph, std::uint32_t c, std::uint32_t last, double t) {
    graph.points.push_back(TriangulationPoint{point_on_chord(c, t), c, chord_end_[c], t});
    graph.mesh_node.push_back(kNone);
    graph.motion.push_back(NodeMotion{NodeMotion::Kind::Sliding, c, chord_end_[c]});
    const auto id = static_cast<std::uint32_t>(graph.points.size() - 1);
    graph.constraints.push_back({last, id});
    graph.boundary_pieces.push_back({last, id});
    ++graph.projected;
    return id;
  }

  const Mesh& m_;
  const Quadtree& tree_;
  const Geometry& g_;
  std::vector<NodeInfo>& nodes_;
  const std::vector<char>& core_;
  const BoundaryFitOptions& options_;
  const Boundary& b_;
  std::vector<std::array<std::uint32_t, 2>> core_pairs_;  // core boundary edges as sorted point pairs
  std::vector<char> kept_;               // per boundary vertex: a corner of the band's chords
  std::vector<std::uint32_t> chord_;     // per boundary vertex: the chord (first vertex) it lies on
  std::vector<std::uint32_t> chord_end_; // per kept vertex: its chord's other end
  double tolerance_ = 0;
  double wall_clearance_ = 0;             // see clear_of_other_walls
  mutable std::vector<std::uint32_t> near_;  // scratch
};

// The core cell containing p, or kNone.
std::uint32_t core_cell_at(const Mesh& m, const Quadtree& tree, const std::vector<char>& core, const Point2& p) {
  const std::int64_t leaf = tree.leaf_at(p);
  if (leaf < 0) return kNone;
  auto first = std::lower_bound(m.cell_leaf.begin(), m.cell_leaf.end(), static_cast<std::uint32_t>(leaf));
  for (auto it = first; it != m.cell_leaf.end() && *it == leaf; ++it) {
    const std::size_t c = it - m.cell_leaf.begin();
    const std::uint32_t* n = m.cell_begin(c);
    const std::size_t k = m.cell_size(c);
    bool inside = true;
    for (std::size_t i = 0; i < k && inside; ++i) {
      // Exactly: which cell a probe point falls in decides whether a band region is core.
      inside = exact_orientation(node_point(m, n[i]), node_point(m, n[(i + 1) % k]), p) >= 0;
    }
    if (inside) return core[c] ? static_cast<std::uint32_t>(c) : kNone;
  }
  return kNone;
}

// Which triangulation regions are band. A region with a triangle on a boundary piece lies on
// the piece's left (inside the domain) or right, which the piece's direction tells exactly;
// the others (no piece survived the triangulation whole) are probed at the centroid of their
// largest triangle. Either way a region in a core cell is not band.
std::vector<char> band_regions(const TriangulationResult& tri, const BandGraph& band, const Mesh& m,
                               const Quadtree& tree, const std::vector<char>& core, const Geometry& g) {
  std::vector<std::array<std::uint32_t, 2>> pieces = band.boundary_pieces;
  std::sort(pieces.begin(), pieces.end());
  auto is_piece = [&](std::uint32_t a, std::uint32_t b) {
    return std::binary_search(pieces.begin(), pieces.end(), std::array<std::uint32_t, 2>{a, b});
  };
  enum Side : char { Unknown, Inside, Outside };
  std::vector<char> side(tri.num_regions, Unknown);
  std::vector<double> best_area(tri.num_regions, -1.0);
  std::vector<std::uint32_t> best(tri.num_regions, 0);
  for (std::uint32_t t = 0; t < tri.triangles.size(); ++t) {
    const auto& v = tri.triangles[t];
    const std::uint32_t r = tri.region[t];
    for (int k = 0; k < 3 && side[r] == Unknown; ++k) {
      if (is_piece(v[k], v[(k + 1) % 3])) side[r] = Inside;
      else if (is_piece(v[(k + 1) % 3], v[k])) side[r] = Outside;
    }
    const Point2 &a = tri.points[v[0]], &b = tri.points[v[1]], &c = tri.points[v[2]];
    const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (area > best_area[r]) {
      best_area[r] = area;
      best[r] = t;
    }
  }
  std::vector<char> is_band(tri.num_regions, 0);
  for (std::uint32_t r = 0; r < tri.num_regions; ++r) {
    const auto& t = tri.triangles[best[r]];
    const Point2 centroid{(tri.points[t[0]].x + tri.points[t[1]].x + tri.points[t[2]].x) / 3,
                          (tri.points[t[0]].y + tri.points[t[1]].y + tri.points[t[2]].y) / 3};
    const bool inside = side[r] != Unknown ? side[r] == Inside : g.contains(centroid);
    is_band[r] = inside && core_cell_at(m, tree, core, centroid) == kNone;
  }
  return is_band;
}

// How a point the triangulation added may move: refinement's interior points freely; a
// midpoint of a boundary piece along that piece's chord; a point where constraints overlap
// not at all.
NodeMotion added_point_motion(const BandGraph& band, const TriangulationResult::Added& added) {
  if (added.pinned) return NodeMotion{NodeMotion::Kind::Fixed, 0, 0};
  if (added.interior) return NodeMotion{NodeMotion::Kind::Free, 0, 0};
  const auto [a, b] = added.on;
  if (a == kNone) return NodeMotion{NodeMotion::Kind::Fixed, 0, 0};
  // Ends that are not input vertices know their chord.
  for (std::uint32_t end : {a, b})
    if (band.motion[end].kind == NodeMotion::Kind::Sliding) return band.motion[end];
  return NodeMotion{NodeMotion::Kind::Sliding, a, b};
}

// The output node of triangulation point p: a core node keeps its node; a new point gets one,
// with the motion its origin allows.
template <class MapNode>
std::uint32_t band_point_node(const BandGraph& band, const TriangulationResult& tri, std::uint32_t p, Mesh& out,
                              std::vector<NodeMotion>& motion, MapNode& map_node) {
  if (p < band.mesh_node.size() && band.mesh_node[p] != kNone) return map_node(band.mesh_node[p], band.motion[p]);
  const std::uint32_t id = out.add_node(tri.points[p].x, tri.points[p].y);
  motion.push_back(p < band.motion.size() ? band.motion[p] : added_point_motion(band, tri.added[p - band.motion.size()]));
  return id;
}
// A band cell's level is that of the finest leaf around its first corner.
std::uint8_t band_cell_level(const Quadtree& tree, const TriangulationResult& tri, std::size_t t) {
  const double h = local_cell_size(tree, tri.points[tri.triangles[t][0]]);
  return static_cast<std::uint8_t>(std::lround(std::log2(tree.lattice.root_size / h)));
}

}  // namespace

FittedMesh fit_boundary(const ConformingMesh& conforming, const Quadtree& tree, const Geometry& geometry,
                        const BoundaryFitOptions& options) {
  const Mesh& m = conforming.mesh;
  std::vector<NodeInfo> nodes = classify_nodes(conforming, tree, geometry);
  std::vector<char> core(m.num_cells());
  for (std::size_t c = 0; c < m.num_cells(); ++c) core[c] = is_core_cell(m, c, tree, geometry, nodes, options.core_margin, options.snap_fraction);

  BandBuilder builder(m, tree, geometry, nodes, core, options);
  const BandGraph band = builder.build();
  RefinementRequest refinement;
  refinement.refine_region = [&](const Point2& p) { return geometry.contains(p) && core_cell_at(m, tree, core, p) == kNone; };
  refinement.frozen = band.core_edges;
  refinement.may_place_on_constraint = [&](const Point2& p, const std::array<std::uint32_t, 2>& ends) {
    const std::uint32_t chord = builder.chord_of(band, ends);
    return chord == kNone || builder.clear_of_other_walls(p, chord);
  };
  refinement.local_size = [&](const Point2& p) { return local_cell_size(tree, p); };
  refinement.min_angle_deg = options.refine_angle_deg;
  refinement.min_edge_length = std::ldexp(tree.lattice.root_size, -tree.max_level()) / 8;
  // Refinement adds under a tenth of the band's points where it converges (glyph A 1.4 %, the
  // 100k circle 8.7 %); half is reached where it cannot win (needles far narrower than their
  // cells, found by fuzzing), and bounds the work there.
  refinement.max_points = band.points.size() / 2 + 100;
  TriangulationTally tally;
  TriangulationTally* counting = geometry.counts_decisions() ? &tally : nullptr;
  const TriangulationResult tri =
      constrained_triangulation(band.points, band.constraints, &refinement, geometry.kernel(), counting);
  if (counting) {
    geometry.record_decisions("band orientation", tally.orientation.calls, tally.orientation.disagreements);
    geometry.record_decisions("band in-circle", tally.in_circle.calls, tally.in_circle.disagreements);
  }
  const std::vector<char> is_band = band_regions(tri, band, m, tree, core, geometry);
  // The fitted mesh: core cells with their nodes renumbered, then the band's triangles.
  FittedMesh fitted;
  Mesh& out = fitted.mesh;
  std::vector<std::uint32_t> new_id(m.num_nodes(), kNone);
  auto map_node = [&](std::uint32_t n, NodeMotion motion) {
    if (new_id[n] == kNone) {
      new_id[n] = out.add_node(m.xy[2 * n], m.xy[2 * n + 1]);
      fitted.motion.push_back(motion);
    }
    return new_id[n];
  };
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    if (!core[c]) continue;
    std::uint32_t ids[4];
    for (std::size_t k = 0; k < m.cell_size(c); ++k) ids[k] = map_node(m.cell_begin(c)[k], NodeMotion{NodeMotion::Kind::Free, 0, 0});
    out.add_cell(ids, ids + m.cell_size(c), m.cell_level[c], m.cell_leaf[c]);
    ++fitted.core_cells;
  }
  std::vector<std::uint32_t> point_id(tri.points.size(), kNone);
  for (std::size_t t = 0; t < tri.triangles.size(); ++t) {
    if (!is_band[tri.region[t]]) continue;
    std::uint32_t ids[3];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t p = tri.triangles[t][k];
      if (point_id[p] == kNone) point_id[p] = band_point_node(band, tri, p, out, fitted.motion, map_node);
      ids[k] = point_id[p];
    }
    out.add_cell(ids, ids + 3, band_cell_level(tree, tri, t), kNoLeaf);
  }
  // A core node on the boundary may slide: the core cells registered it as free.
  for (std::size_t p = 0; p < band.mesh_node.size(); ++p)
    if (band.mesh_node[p] != kNone && new_id[band.mesh_node[p]] != kNone) fitted.motion[new_id[band.mesh_node[p]]] = band.motion[p];
  fitted.boundary_points_added = band.projected;
  return fitted;
}

std::size_t recombine_band(Mesh& mesh, double min_quad_jacobian) {
  Mesh out;
  out.xy = mesh.xy;
  std::vector<std::array<std::uint32_t, 3>> band;
  std::vector<std::uint8_t> band_level;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    const std::uint32_t* n = mesh.cell_begin(c);
    if (mesh.cell_leaf[c] == kNoLeaf && mesh.cell_size(c) == 3) {
      band.push_back({n[0], n[1], n[2]});
      band_level.push_back(mesh.cell_level[c]);
    } else {
      out.add_cell(n, n + mesh.cell_size(c), mesh.cell_level[c], mesh.cell_leaf[c]);
    }
  }
  PolygonList cells;
  recombine_triangles(mesh.xy, band, min_quad_jacobian, cells);
  const std::uint8_t level = band_level.empty() ? 0 : *std::max_element(band_level.begin(), band_level.end());
  for (std::size_t c = 0; c < cells.size(); ++c)
    out.add_cell(cells.node.begin() + cells.offset[c], cells.node.begin() + cells.offset[c + 1], level, kNoLeaf);
  mesh = std::move(out);
  return cells.node.size() - 3 * cells.size();
}

}  // namespace mixquad
