#include "boundary/boundary_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "boundary/band_graph.hpp"
#include "boundary/chords.hpp"
#include "boundary/core_cells.hpp"
#include "core/disjoint_sets.hpp"
#include "core/measures.hpp"
#include "geometry/constrained_triangulation.hpp"
#include "mesh/keep_cells.hpp"
#include "mesh/mesh_edges.hpp"

namespace mixquad {

namespace {

constexpr std::uint32_t kNone = kNoPoint;

double squared_length(const Point2& a, const Point2& b) { return (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y); }

// The domain region each triangulation region of the band lies in, kNoRegion for those that
// are not band. A triangulation region with a triangle on a boundary piece lies in the region
// on the piece's left or right, which the piece's direction tells exactly; the others (no
// piece survived the triangulation whole) are located at the centroid of their largest
// triangle. Either way a triangulation region in a core cell is not band.
std::vector<std::int32_t> band_regions(const TriangulationResult& tri, const BandGraph& band, const Mesh& m,
                                       const Quadtree& tree, const std::vector<char>& core, const Geometry& g) {
  const Boundary& boundary = g.boundary();
  std::vector<BoundaryPiece> pieces = band.boundary_pieces;
  auto by_ends = [](const BoundaryPiece& x, const BoundaryPiece& y) { return x.ends < y.ends; };
  std::sort(pieces.begin(), pieces.end(), by_ends);
  // The loop of the piece from a to b, or kNone.
  auto piece_loop = [&](std::uint32_t a, std::uint32_t b) {
    const BoundaryPiece key{{a, b}, 0};
    const auto at = std::lower_bound(pieces.begin(), pieces.end(), key, by_ends);
    return at != pieces.end() && at->ends == key.ends ? at->loop : kNone;
  };
  constexpr std::int32_t kUnknown = kNoRegion - 1;
  std::vector<std::int32_t> side(tri.num_regions, kUnknown);
  std::vector<double> best_area(tri.num_regions, -1.0);
  std::vector<std::uint32_t> best(tri.num_regions, 0);
  for (std::uint32_t t = 0; t < tri.triangles.size(); ++t) {
    const auto& v = tri.triangles[t];
    const std::uint32_t r = tri.region[t];
    for (int k = 0; k < 3 && side[r] == kUnknown; ++k) {
      if (const std::uint32_t l = piece_loop(v[k], v[(k + 1) % 3]); l != kNone) side[r] = boundary.left_region[l];
      else if (const std::uint32_t l2 = piece_loop(v[(k + 1) % 3], v[k]); l2 != kNone) side[r] = boundary.right_region[l2];
    }
    const Point2 &a = tri.points[v[0]], &b = tri.points[v[1]], &c = tri.points[v[2]];
    const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (area > best_area[r]) {
      best_area[r] = area;
      best[r] = t;
    }
  }
  std::vector<std::int32_t> band_region(tri.num_regions, kNoRegion);
  for (std::uint32_t r = 0; r < tri.num_regions; ++r) {
    const auto& t = tri.triangles[best[r]];
    const Point2 centroid{(tri.points[t[0]].x + tri.points[t[1]].x + tri.points[t[2]].x) / 3,
                          (tri.points[t[0]].y + tri.points[t[1]].y + tri.points[t[2]].y) / 3};
    // A region of no piece whose largest triangle is flat (meshcheck's degenerate: area at most
    // 1e-12 of its longest edge squared) is a hair between boundary points rounded a little
    // off their line (on doubles), outside the boundary whatever its centroid rounds to.
    const Point2 &a = tri.points[t[0]], &b = tri.points[t[1]], &c = tri.points[t[2]];
    const double longest2 = std::max({squared_length(a, b), squared_length(b, c), squared_length(c, a)});
    if (side[r] == kUnknown && best_area[r] <= 2e-12 * longest2) continue;
    if (core_cell_at(m, tree, core, centroid) != kNone) continue;
    band_region[r] = side[r] != kUnknown ? side[r] : g.region_at(centroid);
  }
  return band_region;
}

// The core's boundary: the edges of exactly one core cell, directed as in it. Only an edge with
// both ends on the rim (nodes of non-core cells, and the classified nodes: near the boundary or
// beside removed quadrants) can be one: every cell around a node off the rim is core. So only
// the core cells with two rim nodes are looked at, and the edges they do not share among
// themselves are kept when both ends are on the rim: work that follows the band, not the mesh.
CoreEdges core_boundary(const Mesh& m, const std::vector<char>& core, const NodeInfos& nodes) {
  std::vector<char> rim(m.num_nodes(), 0);
  for (std::size_t n = 0; n < nodes.size(); ++n)
    rim[n] = nodes[n].status != NodeStatus::Inside || std::isfinite(nodes[n].distance);
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (!core[c])
      for (std::size_t k = 0; k < m.cell_size(c); ++k) rim[m.cell_begin(c)[k]] = 1;
  std::vector<char> near_rim(m.num_cells(), 0);
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    if (!core[c]) continue;
    const std::uint32_t* n = m.cell_begin(c);
    near_rim[c] = std::count_if(n, n + m.cell_size(c), [&](std::uint32_t v) { return rim[v] != 0; }) >= 2;
  }
  CoreEdges edges = mesh_edges(m, &near_rim).boundary;
  edges.erase(std::remove_if(edges.begin(), edges.end(), [&](const auto& e) { return !rim[e[0]] || !rim[e[1]]; }),
              edges.end());
  return edges;
}

// The region of each core cell. Core cells joined by an edge lie in one region unless the
// edge lies on an interface, which only an edge with both ends on the boundary can: the
// components across the other edges are located once each, at a cell's centroid (a core cell
// meets no boundary segment, so its centroid is well inside its region).
std::vector<std::int32_t> core_cell_regions(const Mesh& m, const std::vector<char>& core,
                                            const NodeInfos& nodes, const Geometry& g) {
  std::vector<std::int32_t> region(m.num_cells(), kNoRegion);
  if (g.boundary().regions.size() == 1) {
    for (std::size_t c = 0; c < m.num_cells(); ++c)
      if (core[c]) region[c] = 0;
    return region;
  }
  DisjointSets components(m.num_cells());
  for (const SharedEdge& e : shared_edges(m, &core))
    if (nodes[e.nodes[0]].status != NodeStatus::OnBoundary || nodes[e.nodes[1]].status != NodeStatus::OnBoundary)
      components.unite(e.cells[0], e.cells[1]);
  for (std::uint32_t c = 0; c < m.num_cells(); ++c) {
    if (!core[c]) continue;
    const std::uint32_t root = components.find(c);
    if (region[root] == kNoRegion) region[root] = g.region_at(cell_centroid(m, c));
    region[c] = region[root];
  }
  return region;
}

// A cell's region as the mesh stores it. The core and the band lie in the domain; a cell found
// in none (a bug) is stored in region 0, where the checker finds it in the wrong region.
std::uint32_t region_index(std::int32_t region) { return region == kNoRegion ? 0 : static_cast<std::uint32_t>(region); }

// How a point the triangulation added may move: refinement's interior points freely; a
// midpoint of a boundary piece along that piece's chord; a point where constraints overlap
// not at all.
NodeMotion added_point_motion(const BandGraph& band, const Chords& chords, const TriangulationResult::Added& added) {
  if (added.pinned) return NodeMotion{NodeMotion::Kind::Fixed, 0, 0};
  if (added.interior) return NodeMotion{NodeMotion::Kind::Free, 0, 0};
  const auto [a, b] = added.on;
  if (a == kNone) return NodeMotion{NodeMotion::Kind::Fixed, 0, 0};
  // Ends that are not input vertices know their chord; two kept vertices are a chord's ends.
  for (std::uint32_t end : {a, b})
    if (band.motion[end].kind == NodeMotion::Kind::Sliding) return band.motion[end];
  const std::uint32_t c = chord_of(band, chords, {a, b});
  if (c == kNone) return NodeMotion{NodeMotion::Kind::Fixed, 0, 0};
  return NodeMotion{NodeMotion::Kind::Sliding, c, chords.chord_end[c]};
}

// The output node of triangulation point p: a core node keeps its node; a new point gets one,
// with the motion its origin allows.
template <class MapNode>
std::uint32_t band_point_node(const BandGraph& band, const Chords& chords, const TriangulationResult& tri, std::uint32_t p,
                              Mesh& out, std::vector<NodeMotion>& motion, MapNode& map_node) {
  if (p < band.mesh_node.size() && band.mesh_node[p] != kNone) return map_node(band.mesh_node[p], band.motion[p]);
  const std::uint32_t id = out.add_node(tri.points[p].x, tri.points[p].y);
  motion.push_back(p < band.motion.size() ? band.motion[p]
                                          : added_point_motion(band, chords, tri.added[p - band.motion.size()]));
  return id;
}
// A band cell's level is that of the finest leaf around its first corner.
std::uint8_t band_cell_level(const Quadtree& tree, const TriangulationResult& tri, std::size_t t) {
  const double h = local_cell_size(tree, tri.points[tri.triangles[t][0]]);
  return static_cast<std::uint8_t>(std::lround(std::log2(tree.lattice.root_size / h)));
}

}  // namespace

FittedMesh fit_boundary(ConformingMesh&& conforming, const Quadtree& tree, const Geometry& geometry,
                        const BoundaryFitOptions& options) {
  Mesh& m = conforming.mesh;
  NodeInfos nodes = classify_nodes(conforming, tree, geometry);
  std::vector<char>().swap(conforming.leaf_open);  // classify's only; the fit's peak is later
  const std::vector<char> core = core_cells(m, tree, geometry, nodes, options.core_margin, options.snap_fraction);
  const CoreEdges core_edges = core_boundary(m, core, nodes);
  // The chords and their walls outlive the fit: smoothing asks them where nodes may slide.
  const auto guard = std::make_shared<const ChordWalls>(geometry, band_chords(m, geometry, nodes, core_edges));
  const Chords& chords = guard->chords;
  const Walls& walls = guard->walls;
  const BandGraph band =
      build_band_graph(m, tree, geometry, chords, walls, nodes, core, core_edges, options.snap_fraction);
  RefinementRequest refinement;
  refinement.refine_region = [&](const Point2& p) { return geometry.contains(p) && core_cell_at(m, tree, core, p) == kNone; };
  refinement.frozen = band.core_edges;
  refinement.may_place_on_constraint = [&](const Point2& p, const std::array<std::uint32_t, 2>& ends) {
    const std::uint32_t chord = chord_of(band, chords, ends);
    return chord == kNone || walls.clear_of_other_walls(p, chord);
  };
  refinement.local_size = [&](const Point2& p) { return local_cell_size(tree, p); };
  refinement.min_angle_deg = options.refine_angle_deg;
  refinement.goal_angle_deg = options.refine_angle_goal_deg;
  refinement.min_edge_length = std::ldexp(tree.lattice.root_size, -tree.max_level()) / 8;
  // Refinement adds under a tenth of the band's points where it converges (glyph A 1.4 %, the
  // 100k circle 8.7 %); half is reached where it cannot win (needles far narrower than their
  // cells, found by fuzzing), and bounds the work there.
  refinement.max_points = band.points.size() / 2 + 100;
  TriangulationTally tally;
  TriangulationTally* counting = geometry.counts_decisions() ? &tally : nullptr;
  const TriangulationResult tri =
      constrained_triangulation(band.points, band.constraints, &refinement,
                                options.exact_constructions ? Kernel::Epeck : geometry.kernel(), counting);
  if (counting) {
    geometry.record_decisions("band orientation", tally.orientation.calls, tally.orientation.disagreements);
    geometry.record_decisions("band in-circle", tally.in_circle.calls, tally.in_circle.disagreements);
  }
  const std::vector<std::int32_t> band_region = band_regions(tri, band, m, tree, core, geometry);
  const std::vector<std::int32_t> core_region = core_cell_regions(m, core, nodes, geometry);
  // The fitted mesh: the core cells with their nodes renumbered in the order they first
  // appear, then the band's triangles. The core cells close up in place in the conforming
  // mesh's arrays, which the fitted mesh then takes over: the core is most of the mesh, and a
  // copy of it would be the run's peak memory.
  FittedMesh fitted;
  Mesh& out = fitted.mesh;
  out.region_label.clear();
  for (const Region& r : geometry.boundary().regions) out.region_label.push_back(r.label);
  out.xy.reserve(m.xy.size());
  fitted.motion.reserve(m.num_nodes());
  std::vector<std::uint32_t> new_id(m.num_nodes(), kNone);
  auto map_node = [&](std::uint32_t n, NodeMotion motion) {
    if (new_id[n] == kNone) {
      new_id[n] = out.add_node(m.xy[2 * n], m.xy[2 * n + 1]);
      fitted.motion.push_back(motion);
    }
    return new_id[n];
  };
  // A core node on the boundary is either on the core's edge (the band gives it its motion
  // below) or amid core cells on both sides of an interface: it stays where it is.
  fitted.core_cells = keep_cells(
      m, [&](std::size_t c) { return core[c] != 0; },
      [&](std::uint32_t n) {
        const bool on_boundary = nodes[n].status == NodeStatus::OnBoundary;
        return map_node(n, NodeMotion{on_boundary ? NodeMotion::Kind::Fixed : NodeMotion::Kind::Free, 0, 0});
      },
      [&](std::size_t c) { return region_index(core_region[c]); });
  out.cell_offset = std::move(m.cell_offset);
  out.cell_node = std::move(m.cell_node);
  out.cell_level = std::move(m.cell_level);
  out.cell_leaf = std::move(m.cell_leaf);
  out.cell_region = std::move(m.cell_region);
  m.cell_offset = {0};
  std::vector<std::uint32_t> point_id(tri.points.size(), kNone);
  for (std::size_t t = 0; t < tri.triangles.size(); ++t) {
    const std::int32_t region = band_region[tri.region[t]];
    if (region == kNoRegion) continue;
    std::uint32_t ids[3];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t p = tri.triangles[t][k];
      if (point_id[p] == kNone) point_id[p] = band_point_node(band, chords, tri, p, out, fitted.motion, map_node);
      ids[k] = point_id[p];
    }
    out.add_cell(ids, ids + 3, band_cell_level(tree, tri, t), kNoLeaf, region_index(region));
  }
  // A core node on the core's edge takes the band's motion (sliding along its chord, or fixed
  // at a vertex): the core cells registered it as fixed.
  for (std::size_t p = 0; p < band.mesh_node.size(); ++p)
    if (band.mesh_node[p] != kNone && new_id[band.mesh_node[p]] != kNone) fitted.motion[new_id[band.mesh_node[p]]] = band.motion[p];
  fitted.boundary_points_added = band.projected;
  fitted.may_slide_to = [guard](const Point2& p, const NodeMotion& motion) {
    return guard->walls.clear_of_other_walls(p, guard->chords.chord[motion.a]);
  };
  fitted.motion_between = [guard](std::uint32_t i, std::uint32_t j) {
    const Chords& c = guard->chords;
    if (c.kept[i] && c.chord_end[i] == j) return NodeMotion{NodeMotion::Kind::Sliding, i, j};
    if (c.kept[j] && c.chord_end[j] == i) return NodeMotion{NodeMotion::Kind::Sliding, j, i};
    return NodeMotion{NodeMotion::Kind::Fixed, 0, 0};
  };
  return fitted;
}

}  // namespace mixquad
