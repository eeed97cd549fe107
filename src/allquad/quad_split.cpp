#include "allquad/quad_split.hpp"

#include <cstdint>
#include <optional>
#include <tuple>
#include <utility>
#include <stdexcept>

#include "core/measures.hpp"
#include "geometry/geometry.hpp"

namespace mixquad {
namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;

// The mesh's edges, each once, bucketed by its lower node (linear time: a bucket holds the few
// edges of one node). Slot s of bucket n holds an edge (n, upper[s]); cell_edge_slot gives the
// slot of each cell's edge k (cell_node position of its first node).
struct EdgeSlots {
  std::vector<std::uint32_t> upper;         // kNone: an unused slot
  std::vector<std::uint8_t> uses;           // cells using the edge
  std::vector<std::uint32_t> first_cell, second_cell;  // its users (kNone: none)
  std::vector<char> between_regions;        // two users of different regions
  std::vector<std::uint32_t> cell_edge_slot;
};

EdgeSlots edge_slots(const Mesh& mesh) {
  const std::size_t n_nodes = mesh.num_nodes();
  auto ends = [&](std::size_t c, std::size_t k, std::uint32_t& lo, std::uint32_t& hi) {
    const std::uint32_t* n = mesh.cell_begin(c);
    const std::size_t size = mesh.cell_size(c);
    lo = std::min(n[k], n[(k + 1) % size]);
    hi = std::max(n[k], n[(k + 1) % size]);
  };
  std::vector<std::uint32_t> offset(n_nodes + 1, 0);
  std::uint32_t lo = 0, hi = 0;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c)
    for (std::size_t k = 0; k < mesh.cell_size(c); ++k) ends(c, k, lo, hi), ++offset[lo + 1];
  for (std::size_t i = 1; i <= n_nodes; ++i) offset[i] += offset[i - 1];
  EdgeSlots s;
  s.upper.assign(mesh.cell_node.size(), kNone);
  s.uses.assign(mesh.cell_node.size(), 0);
  s.first_cell.assign(mesh.cell_node.size(), kNone);
  s.second_cell.assign(mesh.cell_node.size(), kNone);
  s.between_regions.assign(mesh.cell_node.size(), 0);
  s.cell_edge_slot.resize(mesh.cell_node.size());
  for (std::size_t c = 0; c < mesh.num_cells(); ++c)
    for (std::size_t k = 0; k < mesh.cell_size(c); ++k) {
      ends(c, k, lo, hi);
      std::uint32_t slot = offset[lo];
      while (s.upper[slot] != kNone && s.upper[slot] != hi) ++slot;
      if (s.upper[slot] == kNone) {
        s.upper[slot] = hi;
        s.first_cell[slot] = static_cast<std::uint32_t>(c);
      } else {
        s.second_cell[slot] = static_cast<std::uint32_t>(c);
        s.between_regions[slot] |= mesh.cell_region[s.first_cell[slot]] != mesh.cell_region[c];
      }
      ++s.uses[slot];
      s.cell_edge_slot[mesh.cell_offset[c] + k] = slot;
    }
  return s;
}

// The lower node of each slot (the bucket it lies in).
std::vector<std::uint32_t> slot_lower_nodes(const EdgeSlots& s, const Mesh& mesh) {
  std::vector<std::uint32_t> lower(s.upper.size(), kNone);
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    const std::uint32_t* n = mesh.cell_begin(c);
    const std::size_t size = mesh.cell_size(c);
    for (std::size_t k = 0; k < size; ++k)
      lower[s.cell_edge_slot[mesh.cell_offset[c] + k]] = std::min(n[k], n[(k + 1) % size]);
  }
  return lower;
}

// A boundary vertex whose angle its cells share at less than this each is crowded: the split
// gives it one quad per cell, and smoothing cannot open their corners.
constexpr double kCrowdedDeg = 45.0;
// Merged cells are convex, with corners of at least this sine (20 degrees), and small enough
// for their split to stay fair (a hexagon's centre has six 60-degree corners).
constexpr double kMinMergedSine = 0.34202014332566866;
constexpr std::size_t kMaxMergedCorners = 6;

Point2 node_point(const Mesh& m, std::uint32_t n) { return Point2{m.xy[2 * n], m.xy[2 * n + 1]}; }

// The corner sums and cell counts of the nodes.
struct NodeFans {
  std::vector<double> angle_deg;
  std::vector<std::uint32_t> cells;
};

NodeFans node_fans(const Mesh& m) {
  NodeFans f{std::vector<double>(m.num_nodes(), 0.0), std::vector<std::uint32_t>(m.num_nodes(), 0)};
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const std::uint32_t* n = m.cell_begin(c);
    const std::size_t k = m.cell_size(c);
    for (std::size_t i = 0; i < k; ++i) {
      f.angle_deg[n[i]] += corner_angle_deg(node_point(m, n[i]), node_point(m, n[(i + 1) % k]), node_point(m, n[(i + k - 1) % k]));
      ++f.cells[n[i]];
    }
  }
  return f;
}

// The union of cells c and d across their edge from v to w (c walks it v -> w, d w -> v),
// counter-clockwise from w: c's nodes from w round to v, then d's from v round to before w.
std::vector<std::uint32_t> merged_polygon(const Mesh& m, std::size_t c, std::size_t d, std::uint32_t v, std::uint32_t w) {
  std::vector<std::uint32_t> out;
  for (const auto& [cell, from, to] : {std::tuple{c, w, v}, std::tuple{d, v, w}}) {
    const std::uint32_t* n = m.cell_begin(cell);
    const std::size_t k = m.cell_size(cell);
    std::size_t start = 0;
    while (n[start] != from) ++start;
    for (std::size_t i = start; n[i % k] != to; ++i) out.push_back(n[i % k]);
  }
  return out;
}

// Merges pairs of cells crowding a boundary vertex (kCrowdedDeg) across an edge from it that
// is not on the input, where their union is a fair convex polygon; each cell merges once.
// Nodes on an interface are left alone (their cells are two regions' fans). Empty when no pair
// merges.
std::optional<Mesh> merge_crowded_corners(const Mesh& mesh, const EdgeSlots& slots,
                                          const std::vector<std::uint32_t>& lower, const KeptEdge& kept) {
  std::vector<char> boundary(mesh.num_nodes(), 0);
  for (std::size_t s = 0; s < slots.upper.size(); ++s) {
    if (slots.upper[s] == kNone) continue;
    const char mark = slots.between_regions[s] ? 2 : slots.uses[s] == 1 ? 1 : 0;
    for (const std::uint32_t n : {lower[s], slots.upper[s]}) boundary[n] = std::max(boundary[n], mark);
  }
  NodeFans fans = node_fans(mesh);
  std::vector<std::uint32_t> partner(mesh.num_cells(), kNone);
  std::vector<std::vector<std::uint32_t>> merged;
  std::vector<std::uint32_t> merged_of(mesh.num_cells(), kNone);
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    const std::uint32_t* n = mesh.cell_begin(c);
    const std::size_t k = mesh.cell_size(c);
    for (std::size_t i = 0; i < k && partner[c] == kNone; ++i) {
      const std::uint32_t v = n[i], w = n[(i + 1) % k];
      if (boundary[v] != 1 || fans.cells[v] < 2 || fans.angle_deg[v] >= kCrowdedDeg * fans.cells[v]) continue;
      const std::uint32_t s = slots.cell_edge_slot[mesh.cell_offset[c] + i];
      if (slots.uses[s] != 2 || slots.between_regions[s] || (kept && kept(v, w))) continue;
      const std::uint32_t d = slots.first_cell[s] == c ? slots.second_cell[s] : slots.first_cell[s];
      if (partner[d] != kNone) continue;
      std::vector<std::uint32_t> polygon = merged_polygon(mesh, c, d, v, w);
      if (polygon.size() > kMaxMergedCorners ||
          worst_corner_sine(mesh.xy.data(), polygon.data(), polygon.size()) < kMinMergedSine)
        continue;
      partner[c] = d, partner[d] = static_cast<std::uint32_t>(c);
      merged_of[c] = static_cast<std::uint32_t>(merged.size());
      merged.push_back(std::move(polygon));
      --fans.cells[v], --fans.cells[w];
    }
  }
  if (merged.empty()) return std::nullopt;
  Mesh out;
  out.xy = mesh.xy;
  out.region_label = mesh.region_label;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    if (partner[c] == kNone) {
      out.add_cell(mesh.cell_begin(c), mesh.cell_begin(c) + mesh.cell_size(c), mesh.cell_level[c], mesh.cell_leaf[c],
                   mesh.cell_region[c]);
    } else if (merged_of[c] != kNone) {
      const std::vector<std::uint32_t>& polygon = merged[merged_of[c]];
      out.add_cell(polygon.begin(), polygon.end(), mesh.cell_level[c], mesh.cell_leaf[c], mesh.cell_region[c]);
    }
  }
  return out;
}

// Whether a node moving as `m` lies on the chord a sliding node moves on.
bool on_chord_of(const NodeMotion& m, const NodeMotion& sliding) {
  if (m.kind == NodeMotion::Kind::Sliding) return m.a == sliding.a;
  return m.kind == NodeMotion::Kind::Fixed && (m.vertex == sliding.a || m.vertex == sliding.b);
}

// How the midpoint of edge (a, b) may move: along the input's chord where both ends lie on it.
// An edge on the mesh's boundary may also cut across a spike's tip too thin for any cell, its
// ends on two chords: its midpoint stays where it is.
NodeMotion midpoint_motion(const std::vector<NodeMotion>& motion, std::uint32_t a, std::uint32_t b, bool on_input,
                           const MotionBetween& motion_between) {
  if (!on_input) return NodeMotion{NodeMotion::Kind::Free, 0, 0};
  for (const auto& [end, other] : {std::pair{a, b}, std::pair{b, a}})
    if (motion[end].kind == NodeMotion::Kind::Sliding)
      return on_chord_of(motion[other], motion[end]) ? motion[end] : NodeMotion{NodeMotion::Kind::Fixed, 0, 0};
  const std::uint32_t i = motion[a].vertex, j = motion[b].vertex;
  if (motion_between && i != NodeMotion::kNoVertex && j != NodeMotion::kNoVertex) return motion_between(i, j);
  return NodeMotion{NodeMotion::Kind::Fixed, 0, 0};
}

// The point of a sliding node's chord nearest p, constructed as smoothing and the band construct
// theirs: the midpoint of two ends half an ulp off the chord can be an ulp off, outside.
Point2 onto_chord(const Boundary& boundary, const NodeMotion& sliding, const Point2& p) {
  const Point2 &a = boundary.points[sliding.a], &b = boundary.points[sliding.b];
  return point_along(a, b, parameter_along(a, b, p));
}

// A constraint edge joins two nodes on the input; asking `kept` of others would cost a
// geometric query each for nothing.
bool along_kept_edge(const KeptEdge& kept, const std::vector<NodeMotion>& motion, std::uint32_t a, std::uint32_t b) {
  if (!kept) return false;
  if (!motion.empty() && (motion[a].kind == NodeMotion::Kind::Free || motion[b].kind == NodeMotion::Kind::Free))
    return false;
  return kept(a, b);
}

// A quad's corner wider than this is halved by a diagonal before the split: smoothing cannot
// narrow a corner at a fixed input vertex that is one cell's alone.
constexpr double kWidestKeptCornerDeg = 140.0;
constexpr std::size_t kNoCorner = ~std::size_t{0};
// Cells with more corners are not made (the transition patterns and the band make at most 5).
constexpr std::size_t kMaxSplitCorners = 16;

struct CellTag {
  std::uint8_t level;
  std::uint32_t leaf, region;
};

Point2 midpoint_of(const Mesh& m, std::uint32_t a, std::uint32_t b) {
  return Point2{0.5 * (m.xy[2 * a] + m.xy[2 * b]), 0.5 * (m.xy[2 * a + 1] + m.xy[2 * b + 1])};
}

std::uint32_t add_free_node(QuadSplit& out, const Point2& p) {
  if (!out.motion.empty()) out.motion.push_back(NodeMotion{NodeMotion::Kind::Free, 0, 0});
  return out.mesh.add_node(p.x, p.y);
}

// The corner of quad n wider than kWidestKeptCornerDeg, if any (the widest).
std::size_t widest_corner(const Mesh& m, const std::uint32_t* n) {
  std::size_t widest = kNoCorner;
  double widest_deg = kWidestKeptCornerDeg;
  for (std::size_t k = 0; k < 4; ++k) {
    const double deg = corner_angle_deg(node_point(m, n[k]), node_point(m, n[(k + 1) % 4]), node_point(m, n[(k + 3) % 4]));
    if (deg > widest_deg) widest = k, widest_deg = deg;
  }
  return widest;
}

// The quads of one polygon (corners n, counter-clockwise; mids[k] the node halving its edge
// from corner k to k + 1) through a new node at its centre.
void add_polygon_quads(QuadSplit& out, const std::uint32_t* n, const std::uint32_t* mids, std::size_t size,
                       const CellTag& tag) {
  Point2 centre{0, 0};
  for (std::size_t k = 0; k < size; ++k) {
    centre.x += out.mesh.xy[2 * n[k]] / double(size);
    centre.y += out.mesh.xy[2 * n[k] + 1] / double(size);
  }
  const std::uint32_t o = add_free_node(out, centre);
  for (std::size_t k = 0; k < size; ++k) {
    // Corner k, the midpoint of its outgoing edge, the centre, the midpoint of its incoming one.
    const std::uint32_t quad[4] = {n[k], mids[k], o, mids[(k + size - 1) % size]};
    out.mesh.add_cell(quad, quad + 4, tag.level, tag.leaf, tag.region);
  }
}

}  // namespace

QuadSplit split_into_quads(const Mesh& mixed, const std::vector<NodeMotion>& motion, const Boundary* boundary,
                           const KeptEdge& kept, const MotionBetween& motion_between) {
  EdgeSlots slots = edge_slots(mixed);
  std::vector<std::uint32_t> lower = slot_lower_nodes(slots, mixed);
  const std::optional<Mesh> merged = merge_crowded_corners(mixed, slots, lower, kept);
  if (merged) {
    slots = edge_slots(*merged);
    lower = slot_lower_nodes(slots, *merged);
  }
  const Mesh& mesh = merged ? *merged : mixed;
  QuadSplit out;
  Mesh& m = out.mesh;
  m.region_label = mesh.region_label;
  m.xy = mesh.xy;
  if (!motion.empty()) out.motion = motion;
  std::vector<std::uint32_t> midpoint(slots.upper.size(), kNone);
  for (std::size_t s = 0; s < slots.upper.size(); ++s) {
    if (slots.upper[s] == kNone) continue;
    const std::uint32_t a = lower[s], b = slots.upper[s];
    Point2 p = midpoint_of(mesh, a, b);
    if (!motion.empty()) {
      const bool on_input = slots.uses[s] == 1 || slots.between_regions[s] || along_kept_edge(kept, motion, a, b);
      out.motion.push_back(midpoint_motion(motion, a, b, on_input, motion_between));
      if (boundary && out.motion.back().kind == NodeMotion::Kind::Sliding) p = onto_chord(*boundary, out.motion.back(), p);
    }
    midpoint[s] = m.add_node(p.x, p.y);
  }
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    const std::uint32_t* n = mesh.cell_begin(c);
    const std::uint32_t* edge_slot = slots.cell_edge_slot.data() + mesh.cell_offset[c];
    const std::size_t size = mesh.cell_size(c);
    if (size > kMaxSplitCorners) throw std::logic_error("split_into_quads: a cell of more than 16 corners");
    std::uint32_t mids[kMaxSplitCorners];
    for (std::size_t k = 0; k < size; ++k) mids[k] = midpoint[edge_slot[k]];
    const CellTag tag{mesh.cell_level[c], mesh.cell_leaf[c], mesh.cell_region[c]};
    const std::size_t wide = size == 4 ? widest_corner(mesh, n) : kNoCorner;
    if (wide == kNoCorner) {
      add_polygon_quads(out, n, mids, size, tag);
      continue;
    }
    // The diagonal from the wide corner halves its angle: two triangles, six quads.
    const std::uint32_t j = n[wide], far = n[(wide + 2) % 4];
    const std::uint32_t diagonal = add_free_node(out, midpoint_of(mesh, j, far));
    const std::uint32_t first[3] = {j, n[(wide + 1) % 4], far}, second[3] = {far, n[(wide + 3) % 4], j};
    const std::uint32_t first_mids[3] = {mids[wide], mids[(wide + 1) % 4], diagonal};
    const std::uint32_t second_mids[3] = {mids[(wide + 2) % 4], mids[(wide + 3) % 4], diagonal};
    add_polygon_quads(out, first, first_mids, 3, tag);
    add_polygon_quads(out, second, second_mids, 3, tag);
  }
  return out;
}

}  // namespace mixquad
