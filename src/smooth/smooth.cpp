#include "smooth/smooth.hpp"

#include <algorithm>
#include <cmath>

#include "core/measures.hpp"

namespace mixquad {

double cell_quality(const Mesh& mesh, std::size_t cell) {
  return scaled_jacobian(mesh.xy.data(), mesh.cell_begin(cell), mesh.cell_size(cell));
}

namespace {

// Nodes whose cells are all at least this good are left where they are.
constexpr double kGoodEnough = 0.9;
// Above the mesh's quality floors (quads: scaled Jacobian 0.3; triangles: 15 degrees, 0.3).
constexpr double kFloor = 0.35;
// A move must raise the worst quality around the node by this much: smaller gains are
// creeping that keeps half the band moving sweep after sweep for nothing visible.
constexpr double kMinGain = 1e-3;
// The sine of a sharp corner (40 degrees; or 140).
constexpr double kSharpSine = 0.6427876096865393;
// No move may leave an edge of the moving node shorter than this fraction of the node's
// shortest edge when smoothing began.
constexpr double kMinEdgeRatio = 0.3;

struct NodeCells {
  std::vector<std::uint32_t> offset, cell;
};

NodeCells node_cells(const Mesh& m) {
  NodeCells nc;
  nc.offset.assign(m.num_nodes() + 1, 0);
  for (std::uint32_t n : m.cell_node) ++nc.offset[n + 1];
  for (std::size_t i = 1; i < nc.offset.size(); ++i) nc.offset[i] += nc.offset[i - 1];
  nc.cell.resize(m.cell_node.size());
  std::vector<std::uint32_t> fill(nc.offset.begin(), nc.offset.end() - 1);
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    for (std::size_t k = 0; k < m.cell_size(c); ++k) nc.cell[fill[m.cell_begin(c)[k]]++] = static_cast<std::uint32_t>(c);
  return nc;
}

// The cells around each node and every cell's current quality: a node's cells are scored
// once per change, not again for every node that looks at them.
struct SmoothingState {
  NodeCells nc;
  std::vector<double> quality;       // per cell
  std::vector<double> trial;         // scratch: the cells around the node being moved
  // Per node: the square of its shortest edge when smoothing began. Angles alone do not see an
  // edge shrink: a quad whose corner slides into its neighbour keeps fair angles as it turns
  // into a triangle.
  std::vector<double> start_edge_squared;
  // Compass search serves the nodes whose worst cell is below this.
  double search_below;
  // Per node: the worst quality around it when compass search last failed there (-1: never).
  std::vector<double> search_failed_at;
  // Per corner (cell_node position): its sine when smoothing began, and whether it is a sharp
  // corner no move opens (pinned_corner).
  std::vector<double> start_sine;
  std::vector<char> pinned_corner;
  // How much the sliding moves kept so far changed the mesh's area, and how much they may:
  // a sliding node rounds off its wall by up to half an ulp, and moves that round outwards
  // widen thin cells, which the quality prefers, so in a channel a few ulps wide (a 5.6e5:1
  // rectangle at 1e6) the kept moves grew the area by 0.14 %, past the checkers' 0.1 %.
  double area_drift = 0;
  double area_budget = 0;
};

// The sliding moves together may change the area of the mesh smoothed by this fraction of it:
// far below the checkers' tolerance, and far above what rounding does where cells are not
// thin (a random walk of half-ulp offsets), whose moves it leaves as they were.
constexpr double kAreaDriftFraction = 1e-4;

// The smallest corner sine of cell c's k corners, the pinned ones (below) aside: inlined with a
// constant k for triangles and quads, smoothing's hot loop runs without a modulo per corner.
double worst_smoothing_sine(const Mesh& m, const SmoothingState& st, std::size_t c, std::size_t k) {
  const std::uint32_t* n = m.cell_begin(c);
  const std::uint32_t first = m.cell_offset[c];
  double worst = 1.0;
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t next = i + 1 == k ? 0 : i + 1, prev = i == 0 ? k - 1 : i - 1;
    const double sine = corner_sine(&m.xy[2 * n[i]], &m.xy[2 * n[next]], &m.xy[2 * n[prev]]);
    if (st.pinned_corner[first + i] && sine >= st.start_sine[first + i]) continue;
    worst = std::min(worst, sine);
  }
  return worst;
}

// A cell's quality as smoothing sees it: its worst corner sine (triangles scaled as in
// scaled_jacobian), but a pinned corner counts only once moves made it worse than it began. A
// pinned corner is sharp (its sine below kSharpSine), at a fixed node, and both its edges go
// to nodes that stay on the input: along the input's own edges, so no move opens it, and
// counting it would stop every node around it from improving the rest of its cells.
double smoothing_quality(const Mesh& m, const SmoothingState& st, std::size_t c) {
  switch (m.cell_size(c)) {
    case 3: return worst_smoothing_sine(m, st, c, 3) * kOneOverSin60;
    case 4: return worst_smoothing_sine(m, st, c, 4);
    default: return worst_smoothing_sine(m, st, c, m.cell_size(c));
  }
}

double worst_around(const SmoothingState& st, std::uint32_t n) {
  double w = 1.0;
  for (std::uint32_t i = st.nc.offset[n]; i < st.nc.offset[n + 1]; ++i) w = std::min(w, st.quality[st.nc.cell[i]]);
  return w;
}

// Calls f(w) for each neighbour w of node n along its cells' edges (most twice).
template <class F>
void for_each_neighbour(const Mesh& m, const NodeCells& nc, std::uint32_t n, F&& f) {
  for (std::uint32_t i = nc.offset[n]; i < nc.offset[n + 1]; ++i) {
    const std::size_t c = nc.cell[i], k = m.cell_size(c);
    const std::uint32_t* v = m.cell_begin(c);
    for (std::size_t j = 0; j < k; ++j)
      if (v[j] == n) {
        f(v[(j + 1) % k]);
        f(v[(j + k - 1) % k]);
      }
  }
}

// The square of the shortest edge from node n to a neighbour in its cells (squares: every
// trial move asks, and a square root each edge was a tenth of smoothing's time).
double shortest_edge_squared_at(const Mesh& m, const NodeCells& nc, std::uint32_t n) {
  double shortest = INFINITY;
  const double ox = m.xy[2 * n], oy = m.xy[2 * n + 1];
  for_each_neighbour(m, nc, n, [&](std::uint32_t w) {
    const double dx = m.xy[2 * w] - ox, dy = m.xy[2 * w + 1] - oy;
    shortest = std::min(shortest, dx * dx + dy * dy);
  });
  return shortest;
}

// The shortest edge from node n to a neighbour in its cells: the scale of its moves.
double shortest_edge_at(const Mesh& m, const NodeCells& nc, std::uint32_t n) {
  double shortest = INFINITY;
  const Point2 o{m.xy[2 * n], m.xy[2 * n + 1]};
  for_each_neighbour(m, nc, n, [&](std::uint32_t w) {
    shortest = std::min(shortest, distance(o, Point2{m.xy[2 * w], m.xy[2 * w + 1]}));
  });
  return shortest;
}

// A move is kept when the worst cell around the node gets better by kMinGain and no cell falls
// below the quality floor it was above (fixing the worst cell must not break a good one). The new
// qualities are left in st.trial.
bool improves(const Mesh& m, SmoothingState& st, std::uint32_t n, double worst_before) {
  const std::uint32_t begin = st.nc.offset[n], end = st.nc.offset[n + 1];
  st.trial.resize(end - begin);
  auto acceptable = [&](std::uint32_t i) {
    const std::uint32_t c = st.nc.cell[i];
    const double q = smoothing_quality(m, st, c);
    st.trial[i - begin] = q;
    return q > worst_before + kMinGain && q >= std::min(st.quality[c], kFloor);
  };
  // The cell that was worst is scored first: a trial that fails mostly fails there.
  std::uint32_t first = begin;
  for (std::uint32_t i = begin + 1; i < end; ++i)
    if (st.quality[st.nc.cell[i]] < st.quality[st.nc.cell[first]]) first = i;
  if (!acceptable(first)) return false;
  for (std::uint32_t i = begin; i < end; ++i)
    if (i != first && !acceptable(i)) return false;
  return shortest_edge_squared_at(m, st.nc, n) >= kMinEdgeRatio * kMinEdgeRatio * st.start_edge_squared[n];
}

// The average of the centroids of the cells around n.
Point2 target(const Mesh& m, const NodeCells& nc, std::uint32_t n) {
  Point2 t{0, 0};
  const std::uint32_t count = nc.offset[n + 1] - nc.offset[n];
  for (std::uint32_t i = nc.offset[n]; i < nc.offset[n + 1]; ++i) {
    const std::size_t c = nc.cell[i];
    const std::size_t k = m.cell_size(c);
    for (std::size_t j = 0; j < k; ++j) {
      t.x += m.xy[2 * m.cell_begin(c)[j]] / double(k * count);
      t.y += m.xy[2 * m.cell_begin(c)[j] + 1] / double(k * count);
    }
  }
  return t;
}

// The point of the piece between boundary points ia and ib nearest to p, kept strictly inside.
Point2 onto_piece(const Boundary& b, std::uint32_t ia, std::uint32_t ib, const Point2& p) {
  const Point2& a = b.points[ia];
  const Point2& e = b.points[ib];
  return point_along(a, e, std::clamp(parameter_along(a, e, p), 1e-3, 1.0 - 1e-3));
}

// The signed area of node n's cells.
double area_around(const Mesh& m, const NodeCells& nc, std::uint32_t n) {
  double area = 0;
  for (std::uint32_t i = nc.offset[n]; i < nc.offset[n + 1]; ++i)
    area += polygon_signed_area(m.xy.data(), m.cell_begin(nc.cell[i]), m.cell_size(nc.cell[i]));
  return area;
}

// How much the move of node n from `old` to where it stands changed the area of its cells.
double area_change_of_move(Mesh& m, const NodeCells& nc, std::uint32_t n, const Point2& old) {
  const double now = area_around(m, nc, n);
  const double x = m.xy[2 * n], y = m.xy[2 * n + 1];
  m.xy[2 * n] = old.x;
  m.xy[2 * n + 1] = old.y;
  const double before = area_around(m, nc, n);
  m.xy[2 * n] = x;
  m.xy[2 * n + 1] = y;
  return now - before;
}

// Tries node n at p (onto its piece if it slides): kept, with its cells' new qualities, when it
// improves them (see improves) and, sliding, may go there and keeps the sliding moves within
// their area budget; otherwise n goes back to `old`.
// may_slide_to (a query of the walls near p) is asked of improving moves only: most trials
// are not, and it cost more than the qualities (60 % of a 2000-vertex star's run at -s 2).
bool try_position(Mesh& mesh, SmoothingState& st, const Boundary& boundary, const NodeMotion& motion,
                  const SlideCheck& may_slide_to, std::uint32_t n, Point2 p, const Point2& old, double before) {
  const bool sliding = motion.kind == NodeMotion::Kind::Sliding;
  if (sliding) p = onto_piece(boundary, motion.a, motion.b, p);
  mesh.xy[2 * n] = p.x;
  mesh.xy[2 * n + 1] = p.y;
  if (improves(mesh, st, n, before)) {
    const double area_change = sliding ? area_change_of_move(mesh, st.nc, n, old) : 0.0;
    const bool within_area_budget = std::abs(st.area_drift + area_change) <= st.area_budget;
    if (!sliding || (within_area_budget && (!may_slide_to || may_slide_to(p, motion)))) {
      for (std::uint32_t i = st.nc.offset[n]; i < st.nc.offset[n + 1]; ++i)
        st.quality[st.nc.cell[i]] = st.trial[i - st.nc.offset[n]];
      st.area_drift += area_change;
      return true;
    }
  }
  mesh.xy[2 * n] = old.x;
  mesh.xy[2 * n + 1] = old.y;
  return false;
}

// Where the centroid target does not help (a worst cell that averaging does not reach), a
// compass search climbs the worst quality around n: steps in eight directions (two, along its
// piece, for a sliding node) from a quarter of its shortest edge down to a sixteenth.
bool compass_search(Mesh& mesh, SmoothingState& st, const Boundary& boundary, const NodeMotion& motion,
                    const SlideCheck& may_slide_to, std::uint32_t n) {
  constexpr double kDiagonal = 0.7071067811865476;
  static const Point2 kFree[8] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                  {kDiagonal, kDiagonal}, {-kDiagonal, kDiagonal}, {kDiagonal, -kDiagonal}, {-kDiagonal, -kDiagonal}};
  Point2 along[2] = {{0, 0}, {0, 0}};
  if (motion.kind == NodeMotion::Kind::Sliding) {
    const Point2 &a = boundary.points[motion.a], &b = boundary.points[motion.b];
    const double length = distance(a, b);
    along[0] = {(b.x - a.x) / length, (b.y - a.y) / length};
    along[1] = {-along[0].x, -along[0].y};
  }
  const Point2* directions = motion.kind == NodeMotion::Kind::Sliding ? along : kFree;
  const int num_directions = motion.kind == NodeMotion::Kind::Sliding ? 2 : 8;
  bool moved = false;
  double step = 0.25 * shortest_edge_at(mesh, st.nc, n);
  for (int halvings = 0; halvings < 3; step *= 0.5) {
    const Point2 old{mesh.xy[2 * n], mesh.xy[2 * n + 1]};
    bool improved = false;
    for (int d = 0; d < num_directions && !improved; ++d) {
      const Point2 p{old.x + step * directions[d].x, old.y + step * directions[d].y};
      improved = try_position(mesh, st, boundary, motion, may_slide_to, n, p, old, worst_around(st, n));
    }
    if (improved) {
      moved = true;
      step *= 2.0;  // the same step again
    } else {
      ++halvings;
    }
    if (worst_around(st, n) >= kGoodEnough) break;
  }
  return moved;
}

// Moves node n towards its target if that improves its cells (see improves), trying a full,
// a half and a quarter step; then, while its worst cell is below search_below, by compass
// search.
bool try_move(Mesh& mesh, SmoothingState& st, const Boundary& boundary, const NodeMotion& motion,
              const SlideCheck& may_slide_to, std::uint32_t n) {
  const double before = worst_around(st, n);
  if (before >= kGoodEnough) return false;
  const Point2 old{mesh.xy[2 * n], mesh.xy[2 * n + 1]};
  const Point2 goal = target(mesh, st.nc, n);
  bool moved = false;
  for (double step : {1.0, 0.5, 0.25})
    if (try_position(mesh, st, boundary, motion, may_slide_to, n,
                     Point2{old.x + step * (goal.x - old.x), old.y + step * (goal.y - old.y)}, old, before)) {
      moved = true;
      break;
    }
  // The search goes on from there: centroid moves can creep by a few thousandths a sweep for
  // all the sweeps there are. One that failed is tried again only once the worst cell around
  // changed.
  const double now = worst_around(st, n);
  if (now >= st.search_below || std::abs(now - st.search_failed_at[n]) < kMinGain) return moved;
  if (compass_search(mesh, st, boundary, motion, may_slide_to, n)) return true;
  st.search_failed_at[n] = now;
  return moved;
}

}  // namespace

std::vector<char> nodes_near_band(const Mesh& mesh, int rings) {
  std::vector<char> active(mesh.num_nodes(), 0);
  for (std::size_t c = 0; c < mesh.num_cells(); ++c)
    if (mesh.cell_leaf[c] == kNoLeaf)
      for (std::size_t k = 0; k < mesh.cell_size(c); ++k) active[mesh.cell_begin(c)[k]] = 1;
  for (int r = 0; r < rings; ++r) {
    std::vector<char> grown = active;
    for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
      const std::uint32_t* n = mesh.cell_begin(c);
      const std::size_t k = mesh.cell_size(c);
      if (std::any_of(n, n + k, [&](std::uint32_t v) { return active[v] != 0; }))
        for (std::size_t i = 0; i < k; ++i) grown[n[i]] = 1;
    }
    active = std::move(grown);
  }
  return active;
}

namespace {

// The cells with an active node, as a mesh of their own: its nodes (node[local] in the whole
// mesh) and cells keep the whole mesh's order, so smoothing it visits nodes and cells in the
// same order and moves them the same way, at the cost of the band rather than of the mesh.
struct ActivePart {
  Mesh mesh;
  std::vector<std::uint32_t> node;
  std::vector<NodeMotion> motion;
  std::vector<char> active;
};

bool touches_active(const Mesh& mesh, std::size_t c, const std::vector<char>& active) {
  const std::uint32_t* n = mesh.cell_begin(c);
  return std::any_of(n, n + mesh.cell_size(c), [&](std::uint32_t v) { return active[v] != 0; });
}

ActivePart active_part(const Mesh& mesh, const std::vector<NodeMotion>& motion, const std::vector<char>& active) {
  constexpr std::uint32_t kUnused = 0xFFFFFFFFu;
  std::vector<std::uint32_t> local(mesh.num_nodes(), kUnused);
  for (std::size_t c = 0; c < mesh.num_cells(); ++c)
    if (touches_active(mesh, c, active))
      for (std::size_t k = 0; k < mesh.cell_size(c); ++k) local[mesh.cell_begin(c)[k]] = 0;
  ActivePart part;
  for (std::uint32_t n = 0; n < mesh.num_nodes(); ++n) {
    if (local[n] == kUnused) continue;
    local[n] = part.mesh.add_node(mesh.xy[2 * n], mesh.xy[2 * n + 1]);
    part.node.push_back(n);
    part.motion.push_back(motion[n]);
    part.active.push_back(active[n]);
  }
  std::vector<std::uint32_t> ids;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    if (!touches_active(mesh, c, active)) continue;
    ids.clear();
    for (std::size_t i = 0; i < mesh.cell_size(c); ++i) ids.push_back(local[mesh.cell_begin(c)[i]]);
    part.mesh.add_cell(ids.begin(), ids.end(), mesh.cell_level[c], mesh.cell_leaf[c], mesh.cell_region[c]);
  }
  return part;
}

SmoothStats smooth_active_nodes(Mesh& mesh, const Boundary& boundary, const std::vector<NodeMotion>& motion,
                              const std::vector<char>& active, int iterations, double search_below,
                              const SlideCheck& may_slide_to) {
  SmoothingState st{node_cells(mesh), std::vector<double>(mesh.num_cells(), 1.0), {},
                    std::vector<double>(mesh.num_nodes(), 0.0), search_below,
                    std::vector<double>(mesh.num_nodes(), -1.0), std::vector<double>(mesh.cell_node.size(), 0.0),
                    std::vector<char>(mesh.cell_node.size(), 0)};
  auto on_input = [&](std::uint32_t v) { return motion[v].kind != NodeMotion::Kind::Free; };
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    const std::uint32_t* n = mesh.cell_begin(c);
    const std::size_t k = mesh.cell_size(c);
    if (!touches_active(mesh, c, active)) continue;
    for (std::size_t i = 0; i < k; ++i) {
      const std::uint32_t next = n[(i + 1) % k], prev = n[(i + k - 1) % k];
      const double sine = corner_sine(&mesh.xy[2 * n[i]], &mesh.xy[2 * next], &mesh.xy[2 * prev]);
      st.start_sine[mesh.cell_offset[c] + i] = sine;
      st.pinned_corner[mesh.cell_offset[c] + i] =
          sine < kSharpSine && motion[n[i]].kind == NodeMotion::Kind::Fixed && on_input(next) && on_input(prev);
    }
    st.quality[c] = smoothing_quality(mesh, st, c);
  }
  for (std::uint32_t n = 0; n < mesh.num_nodes(); ++n)
    if (active[n]) st.start_edge_squared[n] = shortest_edge_squared_at(mesh, st.nc, n);
  for (std::size_t c = 0; c < mesh.num_cells(); ++c)
    st.area_budget += polygon_signed_area(mesh.xy.data(), mesh.cell_begin(c), mesh.cell_size(c));
  st.area_budget = kAreaDriftFraction * std::abs(st.area_budget);
  const NodeCells& nc = st.nc;
  SmoothStats stats;
  // A node is reconsidered only when something around it moved in the previous sweep.
  std::vector<char> dirty(active), next(mesh.num_nodes(), 0);
  for (int it = 0; it < iterations; ++it) {
    std::size_t moved = 0;
    std::fill(next.begin(), next.end(), 0);
    for (std::uint32_t n = 0; n < mesh.num_nodes(); ++n) {
      if (!dirty[n] || motion[n].kind == NodeMotion::Kind::Fixed) continue;
      if (!try_move(mesh, st, boundary, motion[n], may_slide_to, n)) continue;
      ++moved;
      for (std::uint32_t i = nc.offset[n]; i < nc.offset[n + 1]; ++i) {
        const std::size_t c = nc.cell[i];
        for (std::size_t k = 0; k < mesh.cell_size(c); ++k) next[mesh.cell_begin(c)[k]] = 1;
      }
    }
    stats.moves += moved;
    if (moved == 0) break;
    for (std::uint32_t n = 0; n < mesh.num_nodes(); ++n) dirty[n] = next[n] && active[n];
  }
  return stats;
}

}  // namespace

SmoothStats smooth(Mesh& mesh, const Boundary& boundary, const std::vector<NodeMotion>& motion,
                   const std::vector<char>& active, int iterations, double search_below, const SlideCheck& may_slide_to) {
  if (iterations <= 0) return {};
  if (std::all_of(active.begin(), active.end(), [](char a) { return a != 0; }))
    return smooth_active_nodes(mesh, boundary, motion, active, iterations, search_below, may_slide_to);
  ActivePart part = active_part(mesh, motion, active);
  const SmoothStats stats =
      smooth_active_nodes(part.mesh, boundary, part.motion, part.active, iterations, search_below, may_slide_to);
  for (std::size_t k = 0; k < part.node.size(); ++k) {
    mesh.xy[2 * part.node[k]] = part.mesh.xy[2 * k];
    mesh.xy[2 * part.node[k] + 1] = part.mesh.xy[2 * k + 1];
  }
  return stats;
}

}  // namespace mixquad
