#include "boundary/band_graph.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/measures.hpp"
#include "mixquad/mesh_check.hpp"

namespace mixquad {

namespace {

constexpr std::uint32_t kNone = kNoPoint;

// What every step of the graph's construction reads.
struct BandContext {
  const Mesh& m;
  const Quadtree& tree;
  const Geometry& g;
  const Chords& chords;
  const Walls& walls;
};

// A point the band puts on a boundary chord: a core node lying on it, or the projection of a
// core node.
struct ChainPoint {
  std::uint32_t chord;  // the chord's first vertex
  double t;             // position along the chord, 0..1
  Point2 p;
  double snap;          // a projection this close to another chain point is dropped
  std::uint32_t id;     // the graph point of a core node; kNone for a projection
  bool operator<(const ChainPoint& o) const { return std::tie(chord, t) < std::tie(o.chord, o.t); }
};

// The input vertex core node n stands on (a junction's first copy), or kNone.
std::uint32_t vertex_at_node(const Boundary& b, const Mesh& m, const NodeInfo& info, std::uint32_t n) {
  if (info.status != NodeStatus::OnBoundary) return kNone;
  const Point2 p = node_point(m, n);
  const std::uint32_t s = info.nearest.segment;
  for (std::uint32_t v : {s, b.next[s]})
    if (b.points[v].x == p.x && b.points[v].y == p.y) return b.first_copy[v];
  return kNone;
}

// The graph point of core node n: the input vertex it stands on, or a point of its own (core
// nodes on the boundary learn their chord, and so how they slide, once it is known).
std::uint32_t add_core_node(const BandContext& ctx, const NodeInfos& nodes, BandGraph& graph, std::uint32_t n) {
  const std::uint32_t v = vertex_at_node(ctx.g.boundary(), ctx.m, nodes[n], n);
  if (v != kNone) {
    graph.mesh_node[v] = n;
    return v;
  }
  graph.points.push_back(TriangulationPoint{node_point(ctx.m, n)});
  graph.mesh_node.push_back(n);
  graph.motion.push_back(NodeMotion{NodeMotion::Kind::Free, 0, 0});
  return static_cast<std::uint32_t>(graph.points.size() - 1);
}

// Per node: the smallest cell side among its core cells.
std::vector<double> core_node_sizes(const Mesh& m, const Quadtree& tree, const std::vector<char>& core) {
  std::vector<double> size(m.num_nodes(), std::numeric_limits<double>::infinity());
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    if (!core[c]) continue;
    const double h = leaf_side(tree, m.cell_leaf[c]);
    for (std::size_t k = 0; k < m.cell_size(c); ++k) size[m.cell_begin(c)[k]] = std::min(size[m.cell_begin(c)[k]], h);
  }
  return size;
}

const ClosestPoint& nearest_of(const BandContext& ctx, NodeInfo& info, std::uint32_t n) {
  if (!std::isfinite(info.distance)) {
    info.nearest = ctx.g.closest_point(node_point(ctx.m, n));
    info.distance = info.nearest.distance;
  }
  return info.nearest;
}

// The point of c's chord nearest to c's point.
ChainPoint on_chord(const BandContext& ctx, const ClosestPoint& c, double snap, std::uint32_t id) {
  const Boundary& b = ctx.g.boundary();
  const std::uint32_t chord = ctx.chords.chord[c.segment];
  const Point2& p = b.points[chord];
  const Point2& q = b.points[ctx.chords.chord_end[chord]];
  const double t = std::clamp(parameter_along(p, q, c.point), 0.0, 1.0);
  return ChainPoint{chord, t, point_along(p, q, t), snap, id};
}

// A kept vertex hovering over another wall, nearer than an eighth of its cell (a hole's
// corner 1e-9 above the outer edge), gets its foot on that wall as a band point: the gap
// between them is then an edge of its own, which the triangulation opens with a trapezoid,
// where a triangle from the vertex to two far points of the wall would be flat.
void add_vertex_feet(const BandContext& ctx, BandGraph& graph, std::vector<ChainPoint>& chain_points) {
  const Boundary& b = ctx.g.boundary();
  const Chords& chords = ctx.chords;
  const double duplicates = duplicate_node_tolerance(length_tolerance(b), b.largest_coordinate());
  for (std::uint32_t v = 0; v < b.points.size(); ++v) {
    if (!chords.kept[v] || b.first_copy[v] != v) continue;  // a junction once
    const Point2& p = b.points[v];
    const double reach = local_cell_size(ctx.tree, p) / 8;
    const std::vector<std::uint32_t> candidates = ctx.walls.segments_near(p, reach);
    for (const std::uint32_t s : candidates) {
      if (s == v || b.next[s] == v) continue;
      const std::uint32_t c = chords.chord[s];
      if (c == chords.chord[v] || chords.chord_end[c] == v) continue;
      const Point2 &a = b.points[c], &e = b.points[chords.chord_end[c]];
      const double t = parameter_along(a, e, p);
      if (!(t > 0 && t < 1)) continue;
      const Point2 foot = point_along(a, e, t);
      // Across a gap only: not beside a vertex of that wall (the next bend of the same curve),
      // and a node apart from the vertex by the checker's duplicate test.
      if (distance(p, foot) >= reach || distance(foot, a) <= reach || distance(foot, e) <= reach ||
          !ctx.walls.clear_of_other_walls(foot, c, v) ||
          std::max(std::abs(foot.x - p.x), std::abs(foot.y - p.y)) <= duplicates)
        continue;
      graph.points.push_back(TriangulationPoint{foot, c, chords.chord_end[c], t});
      graph.mesh_node.push_back(kNone);
      graph.motion.push_back(NodeMotion{NodeMotion::Kind::Fixed, 0, 0});
      chain_points.push_back(ChainPoint{c, t, foot, 0.0, static_cast<std::uint32_t>(graph.points.size() - 1)});
      ++graph.projected;
    }
  }
}

struct ChainEntry {
  std::uint32_t id;  // graph point, kNone for a projection not yet added
  double t;          // along the segment
  Point2 p;
};

// The points of one chord's chain: its ends, the core nodes on it, and the projections that
// are not too close to any of those or to each other.
std::vector<ChainEntry> chain_of(const BandContext& ctx, std::uint32_t c, const ChainPoint* first, const ChainPoint* last) {
  const Boundary& b = ctx.g.boundary();
  std::vector<ChainEntry> chain{{b.first_copy[c], 0.0, b.points[c]}};
  const Point2& end = b.points[ctx.chords.chord_end[c]];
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
    if (!crowded && ctx.walls.clear_of_other_walls(cp->p, c)) chain.push_back({kNone, cp->t, cp->p});
  }
  chain.push_back({b.first_copy[ctx.chords.chord_end[c]], 1.0, end});
  return chain;
}

// A new point on chord c at parameter t, chained after `last`.
std::uint32_t add_chain_point(const BandContext& ctx, BandGraph& graph, std::uint32_t c, std::uint32_t last, double t) {
  const std::uint32_t end = ctx.chords.chord_end[c];
  graph.points.push_back(TriangulationPoint{point_on_chord(ctx.g.boundary(), ctx.chords, c, t), c, end, t});
  graph.mesh_node.push_back(kNone);
  graph.motion.push_back(NodeMotion{NodeMotion::Kind::Sliding, c, end});
  const auto id = static_cast<std::uint32_t>(graph.points.size() - 1);
  graph.constraints.push_back({last, id});
  graph.boundary_pieces.push_back({{last, id}, ctx.g.boundary().loop[c]});
  ++graph.projected;
  return id;
}

// The spacing of chain points on chord c at p, with the walls beside it measured at `probe`, a
// point of the chord at or near p: the cell at p, or less beside a thin part. Across a channel
// thinner than half the cells (no core cell fits in it), pieces as long as it is wide, down to
// a quarter cell: the triangles spanning it then have angles near 45 to 60 degrees, or, where
// it is thinner still, pair into rectangles, where cell-long pieces on both walls made slivers.
// There the cell is the smaller of those at p and across the channel, so that both walls get
// the same spacing at points opposite each other. `thin`: shorter than the cell at p.
struct ChainSpacing {
  double length;
  bool thin;
};
ChainSpacing chain_spacing(const BandContext& ctx, std::uint32_t c, const Point2& p, const Point2& probe) {
  const double cell_at_p = local_cell_size(ctx.tree, p);
  const Walls::Channel channel = ctx.walls.channel_at(probe, c, cell_at_p);
  double cell = cell_at_p;
  if (channel.width < 0.5 * cell)
    cell = std::min(cell, local_cell_size(ctx.tree, Point2{p.x + channel.across.x - probe.x, p.y + channel.across.y - probe.y}));
  const double length = channel.width < 0.5 * cell ? std::max(0.25 * cell, channel.width) : cell;
  return {length, length < cell_at_p};
}

// Appends to `out` the parameters of the points that split chord c from t0 to t1 into pieces
// of about the spacing there. Where the spacing varies along the stretch by more than twice
// (cells of several levels along a long chord: a thin channel's ends are refined, its middle
// is not), each half is split on its own, so that pieces follow the cells they lie in. The
// spacing is sampled at the ends, the quarters and the middle, with the walls beside the ends
// measured a little inside (at a corner the walls beside it measure no width); the halving
// depends on those samples alone, so the two walls of a channel, sampled at points opposite
// each other, get points opposite each other too (their triangles pair into rectangles).
void split_stretch(const BandContext& ctx, std::uint32_t c, double t0, double t1, std::vector<double>& out) {
  constexpr double kNearEnd = 1.0 / 1024;
  const Boundary& b = ctx.g.boundary();
  auto at = [&](double f) { return point_on_chord(b, ctx.chords, c, t0 + (t1 - t0) * f); };
  const double length = distance(at(0), at(1));
  const ChainSpacing middle = chain_spacing(ctx, c, at(0.5), at(0.5));
  if (length <= middle.length) return;
  double finest = middle.length, coarsest = middle.length;
  // Beside no thin part the stretch (between the points of two core nodes, about a cell long)
  // is split evenly at its middle's cell.
  if (middle.thin)
    for (const double f : {0.0, 0.25, 0.75, 1.0}) {
      const double s = chain_spacing(ctx, c, at(f), at(std::clamp(f, kNearEnd, 1 - kNearEnd))).length;
      finest = std::min(finest, s);
      coarsest = std::max(coarsest, s);
    }
  if (coarsest > 2 * finest && length > 2 * finest) {
    const double half = 0.5 * (t0 + t1);
    split_stretch(ctx, c, t0, half, out);
    out.push_back(half);
    split_stretch(ctx, c, half, t1, out);
    return;
  }
  // In a thin part, a stretch a whole number of spacings long (cells are powers of two apart)
  // gets that number of pieces on both walls, whichever way its length rounds. Elsewhere the
  // plain count: rounding a cell-long stretch to one piece or two moved the rotor's smallest
  // angle by a degree or two either way, and the corpus's none for the better.
  constexpr double kRoundingSlack = 1e-9;
  const int pieces = static_cast<int>(std::ceil(length / finest * (middle.thin ? 1 - kRoundingSlack : 1.0)));
  for (int j = 1; j < pieces; ++j) out.push_back(t0 + (t1 - t0) * j / pieces);
}

std::vector<double> piece_parameters(const BandContext& ctx, std::uint32_t c, double t0, double t1) {
  std::vector<double> out;
  split_stretch(ctx, c, t0, t1, out);
  return out;
}

// Each chord becomes a chain through its chain points, with extra points wherever a piece is
// longer than the cells beside it (so band triangles across thin parts stay well shaped) -
// except along core edges lying on the boundary (`core_pairs`, sorted), which are already edges.
void add_boundary_chains(const BandContext& ctx, const std::vector<std::array<std::uint32_t, 2>>& core_pairs,
                         BandGraph& graph, std::vector<ChainPoint> points) {
  auto joined_by_core_edge = [&](std::uint32_t a, std::uint32_t b) {
    return std::binary_search(core_pairs.begin(), core_pairs.end(), std::array<std::uint32_t, 2>{std::min(a, b), std::max(a, b)});
  };
  std::sort(points.begin(), points.end());
  std::size_t k = 0;
  const Boundary& b = ctx.g.boundary();
  for (std::uint32_t c = 0; c < b.points.size(); ++c) {
    if (!ctx.chords.kept[c] || !b.starts_segment(c)) continue;
    while (k < points.size() && points[k].chord < c) ++k;
    std::size_t end = k;
    while (end < points.size() && points[end].chord == c) ++end;
    const std::vector<ChainEntry> chain = chain_of(ctx, c, points.data() + k, points.data() + end);
    k = end;
    std::uint32_t last = b.first_copy[c];
    for (std::size_t i = 1; i < chain.size(); ++i) {
      const ChainEntry &p = chain[i - 1], &q = chain[i];
      if (!(p.id != kNone && q.id != kNone && joined_by_core_edge(p.id, q.id)))
        for (const double t : piece_parameters(ctx, c, p.t, q.t))
          if (ctx.walls.clear_of_other_walls(point_on_chord(b, ctx.chords, c, t), c)) last = add_chain_point(ctx, graph, c, last, t);
      const std::uint32_t id = q.id != kNone ? q.id : add_chain_point(ctx, graph, c, last, q.t);
      if (q.id != kNone) {
        graph.constraints.push_back({last, id});
        if (!joined_by_core_edge(last, id)) graph.boundary_pieces.push_back({{last, id}, ctx.g.boundary().loop[c]});
      }
      last = id;
    }
  }
}

}  // namespace

Chords band_chords(const Mesh& m, const Geometry& g, const NodeInfos& nodes, const CoreEdges& core_edges) {
  const Boundary& b = g.boundary();
  std::vector<char> kept(b.is_feature.begin(), b.is_feature.end());
  // A core node on an input vertex is that vertex, and the band keeps the vertex.
  for (const auto& e : core_edges)
    for (const std::uint32_t n : e) {
      const std::uint32_t v = vertex_at_node(b, m, nodes[n], n);
      if (v != kNone) kept[v] = 1;
    }
  return make_chords(b, std::move(kept));
}

BandGraph build_band_graph(const Mesh& m, const Quadtree& tree, const Geometry& g, const Chords& chords,
                           const Walls& walls, NodeInfos& nodes, const std::vector<char>& core,
                           const CoreEdges& core_edges, double snap_fraction) {
  const BandContext ctx{m, tree, g, chords, walls};
  const Boundary& b = g.boundary();
  BandGraph graph;
  for (const Point2& p : b.points) graph.points.push_back(TriangulationPoint{p});
  graph.mesh_node.assign(b.points.size(), kNone);
  graph.motion.resize(b.points.size());
  for (std::uint32_t v = 0; v < b.points.size(); ++v) graph.motion[v] = NodeMotion{NodeMotion::Kind::Fixed, 0, 0, v};
  std::vector<std::uint32_t> point_of_node(m.num_nodes(), kNone);
  std::vector<std::uint32_t> core_boundary_nodes;
  for (const auto& e : core_edges)
    for (std::uint32_t n : e)
      if (point_of_node[n] == kNone) {
        point_of_node[n] = add_core_node(ctx, nodes, graph, n);
        core_boundary_nodes.push_back(n);
      }
  // A junction is one graph point, its first copy.
  for (std::uint32_t v = 0; v < b.points.size(); ++v) graph.points[v].used = chords.kept[v] && b.first_copy[v] == v;

  const std::vector<double> node_size = core_node_sizes(m, tree, core);
  std::vector<ChainPoint> chain_points;
  for (std::uint32_t n : core_boundary_nodes) {
    const std::uint32_t id = point_of_node[n];
    if (nodes[n].status == NodeStatus::Inside) {
      chain_points.push_back(on_chord(ctx, nearest_of(ctx, nodes.own(n), n), snap_fraction * node_size[n], kNone));
    } else if (id >= b.points.size()) {
      chain_points.push_back(on_chord(ctx, nodes[n].nearest, 0.0, id));
      const std::uint32_t c = chords.chord[nodes[n].nearest.segment];
      graph.motion[id] = NodeMotion{NodeMotion::Kind::Sliding, c, chords.chord_end[c]};
    }
  }
  add_vertex_feet(ctx, graph, chain_points);
  std::vector<std::array<std::uint32_t, 2>> core_pairs;  // core boundary edges as sorted point pairs
  for (const auto& e : core_edges) {
    const std::uint32_t p = point_of_node[e[0]], q = point_of_node[e[1]];
    graph.constraints.push_back({p, q});
    graph.core_edges.push_back({p, q});
    core_pairs.push_back({std::min(p, q), std::max(p, q)});
  }
  std::sort(core_pairs.begin(), core_pairs.end());
  add_boundary_chains(ctx, core_pairs, graph, std::move(chain_points));
  for (std::uint32_t c = 0; c < b.points.size(); ++c) {
    if (!chords.kept[c] || !b.starts_segment(c)) continue;
    const std::uint32_t e = chords.chord_end[c];
    if (b.first_copy[c] != c || b.first_copy[e] != e) graph.junction_chords.push_back({{b.first_copy[c], b.first_copy[e]}, c});
  }
  std::sort(graph.junction_chords.begin(), graph.junction_chords.end());
  return graph;
}

std::uint32_t chord_of(const BandGraph& graph, const Chords& chords, const std::array<std::uint32_t, 2>& ends) {
  for (const std::uint32_t id : ends)
    if (id < graph.motion.size() && graph.motion[id].kind == NodeMotion::Kind::Sliding) return graph.motion[id].a;
  for (const auto& key : {ends, std::array<std::uint32_t, 2>{ends[1], ends[0]}}) {
    const auto at = std::lower_bound(graph.junction_chords.begin(), graph.junction_chords.end(), std::make_pair(key, 0u));
    if (at != graph.junction_chords.end() && at->first == key) return at->second;
  }
  const std::size_t nb = chords.kept.size();
  if (ends[0] < nb && ends[1] < nb) {
    if (chords.kept[ends[0]] && chords.chord_end[ends[0]] == ends[1]) return ends[0];
    if (chords.kept[ends[1]] && chords.chord_end[ends[1]] == ends[0]) return ends[1];
  }
  return kNone;
}

}  // namespace mixquad
