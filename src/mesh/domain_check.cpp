// The fitted mesh against its domain (check_fitted_mesh).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "core/disjoint_sets.hpp"
#include "core/measures.hpp"
#include "geometry/geometry.hpp"
#include "mesh/mesh_edges.hpp"
#include "mixquad/mesh_check.hpp"
#include "mesh/domain_check.hpp"

namespace mixquad {

namespace {

constexpr double kMaxAreaTolerance = 1e-3;
// Cells thinner than this many length tolerances are not judged by their centroid.
constexpr double kUnjudgedThickness = 4;

// Twice the cell's area (`area`, signed) over its longest edge: its height, for a triangle.
double cell_thickness(const Mesh& m, std::size_t c, double area) {
  const std::uint32_t* n = m.cell_begin(c);
  const std::size_t k = m.cell_size(c);
  double longest = 0;
  for (std::size_t prev = k - 1, i = 0; i < k; prev = i++)
    longest = std::max(longest, std::hypot(m.xy[2 * n[i]] - m.xy[2 * n[prev]], m.xy[2 * n[i] + 1] - m.xy[2 * n[prev] + 1]));
  return longest > 0 ? 2 * std::abs(area) / longest : 0;
}

// The loops the edges form (union-find over their nodes): visit(node, degree, stands_for_loop)
// for every node with an edge, in the order of the nodes, where exactly one node of each
// connected set of edges stands for it. The work follows the edges, not the mesh: their nodes
// are numbered apart (a search of the sorted list).
template <class Visit>
void visit_edge_loops(const std::vector<std::array<std::uint32_t, 2>>& edges, Visit visit) {
  std::vector<std::uint32_t> nodes;
  nodes.reserve(2 * edges.size());
  for (const auto& e : edges) nodes.insert(nodes.end(), e.begin(), e.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  auto index_of = [&](std::uint32_t n) {
    return static_cast<std::uint32_t>(std::lower_bound(nodes.begin(), nodes.end(), n) - nodes.begin());
  };
  std::vector<std::uint32_t> degree(nodes.size(), 0);
  DisjointSets sets(nodes.size());
  for (const auto& [a, c] : edges) {
    const std::uint32_t i = index_of(a), j = index_of(c);
    ++degree[i];
    ++degree[j];
    sets.unite(i, j);
  }
  for (std::uint32_t i = 0; i < nodes.size(); ++i) visit(nodes[i], degree[i], sets.find(i) == i);
}

// Loops formed by the boundary edges, and the nodes that do not have exactly two of them.
void boundary_loops(const std::vector<std::array<std::uint32_t, 2>>& edges, MeshCheckReport& r) {
  visit_edge_loops(edges, [&](std::uint32_t, std::uint32_t degree, bool stands_for_loop) {
    if (degree != 2) ++r.open_boundary_nodes;
    if (stands_for_loop) ++r.boundary_loops;
  });
}

// Whether a boundary segment passes within `tolerance` of p (a query of the segments near a
// box that small, cheaper than a nearest-segment search); with a region, a segment of a loop
// that region lies beside.
bool near_polyline(const Geometry& g, const Point2& p, double tolerance, std::vector<std::uint32_t>& near,
                   std::int32_t region = kNoRegion) {
  near.clear();
  g.segments_near_box(Box{p.x - tolerance, p.y - tolerance, p.x + tolerance, p.y + tolerance}, near);
  const Boundary& b = g.boundary();
  for (const std::uint32_t s : near) {
    const std::uint32_t l = b.loop[s];
    if (region != kNoRegion && b.left_region[l] != region && b.right_region[l] != region) continue;
    if (distance_to_segment(p, b.points[s], b.points[b.next[s]]) <= tolerance) return true;
  }
  return false;
}

// The mesh with each node split into one copy per region of the cells around it: the copy of
// node n in region r stands for n as region r's cells see it. Its boundary edges are then the
// edges around each region (the domain's boundary and both sides of every interface).
struct RegionSplitMesh {
  Mesh mesh;
  std::vector<std::uint32_t> node;    // per copy: the node it copies
  std::vector<std::uint32_t> region;  // per copy: its region
};

RegionSplitMesh split_by_region(const Mesh& m) {
  std::vector<std::uint64_t> keys(m.cell_node.size());
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    for (std::uint32_t k = m.cell_offset[c]; k < m.cell_offset[c + 1]; ++k)
      keys[k] = (std::uint64_t{m.cell_node[k]} << 32) | m.cell_region[c];
  std::vector<std::uint64_t> copies = keys;
  std::sort(copies.begin(), copies.end());
  copies.erase(std::unique(copies.begin(), copies.end()), copies.end());
  RegionSplitMesh split;
  split.mesh.cell_offset = m.cell_offset;
  split.mesh.cell_node.resize(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k)
    split.mesh.cell_node[k] = static_cast<std::uint32_t>(std::lower_bound(copies.begin(), copies.end(), keys[k]) - copies.begin());
  for (const std::uint64_t key : copies) {
    split.node.push_back(static_cast<std::uint32_t>(key >> 32));
    split.region.push_back(static_cast<std::uint32_t>(key));
    split.mesh.add_node(m.xy[2 * (key >> 32)], m.xy[2 * (key >> 32) + 1]);
  }
  return split;
}

double loop_perimeter(const Boundary& b, std::size_t l) {
  double perimeter = 0;
  for (std::uint32_t s = b.loop_offset[l]; s < b.loop_offset[l + 1]; ++s)
    if (b.starts_segment(s)) perimeter += distance(b.points[s], b.points[b.next[s]]);
  return perimeter;
}

// The constraints (chains with one region on both sides) that the mesh's edges do not cover end
// to end: the edges along each must add up to its length.
std::size_t unfollowed_constraints(const Mesh& mesh, const Geometry& g, double tolerance) {
  const Boundary& b = g.boundary();
  if (!b.has_constraints()) return 0;
  std::vector<double> covered(b.num_loops(), 0.0);
  std::vector<std::uint32_t> near;
  for (const SharedEdge& e : shared_edges(mesh)) {
    const Point2 p{mesh.xy[2 * e.nodes[0]], mesh.xy[2 * e.nodes[0] + 1]};
    const Point2 q{mesh.xy[2 * e.nodes[1]], mesh.xy[2 * e.nodes[1] + 1]};
    const std::uint32_t chain = constraint_along(g, p, q, tolerance, near);
    if (chain != kChainEnd) covered[chain] += distance(p, q);
  }
  std::size_t unfollowed = 0;
  for (std::uint32_t l = 0; l < b.num_loops(); ++l) {
    if (!b.is_constraint(l)) continue;
    const double length = loop_perimeter(b, l);
    unfollowed += std::abs(covered[l] - length) > 1e-6 * length + 4 * tolerance;
  }
  return unfollowed;
}

// The closed outlines the loops and chains `lines` form, chains joined at their junctions.
std::size_t closed_outlines(const Boundary& b, const std::vector<std::uint32_t>& lines) {
  std::vector<std::array<std::uint32_t, 2>> ends;
  std::vector<std::uint32_t> points;
  for (const std::uint32_t l : lines) {
    const std::uint32_t first = b.loop_offset[l], last = b.loop_offset[l + 1] - 1;
    ends.push_back({b.first_copy[first], b.first_copy[b.is_closed(l) ? first : last]});
    points.insert(points.end(), ends.back().begin(), ends.back().end());
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  auto local = [&](std::uint32_t p) {
    return static_cast<std::uint32_t>(std::lower_bound(points.begin(), points.end(), p) - points.begin());
  };
  DisjointSets sets(points.size());
  for (const auto& [p, q] : ends) sets.unite(local(p), local(q));
  std::size_t outlines = 0;
  for (std::uint32_t k = 0; k < points.size(); ++k) outlines += sets.find(k) == k;
  return outlines;
}

// Per region, the closed outlines around it in the input.
std::vector<std::size_t> input_outlines(const Boundary& b) {
  std::vector<std::vector<std::uint32_t>> beside(b.regions.size());
  for (std::uint32_t l = 0; l < b.num_loops(); ++l) {
    if (b.is_constraint(l)) continue;  // inside the region, not around it
    for (const std::int32_t r : {b.left_region[l], b.right_region[l]})
      if (r != kNoRegion) beside[r].push_back(l);
  }
  std::vector<std::size_t> outlines(b.regions.size(), 0);
  for (std::size_t r = 0; r < b.regions.size(); ++r) outlines[r] = closed_outlines(b, beside[r]);
  return outlines;
}

// The closed outlines of the domain: its outer loops, and its outer chains joined.
std::size_t domain_outlines(const Boundary& b) {
  std::vector<std::uint32_t> outer;
  for (std::uint32_t l = 0; l < b.num_loops(); ++l)
    if (!b.is_interface(l)) outer.push_back(l);
  return closed_outlines(b, outer);
}

// The regions whose outline is not closed into the loops of the input around them: around
// each region, every node must have two edges, and the loops must number as in the input.
std::vector<char> misfit_outlines(const RegionSplitMesh& split, const std::vector<std::array<std::uint32_t, 2>>& edges,
                                  const Boundary& b) {
  std::vector<std::size_t> found(b.regions.size(), 0);
  std::vector<char> open(b.regions.size(), 0);
  visit_edge_loops(edges, [&](std::uint32_t n, std::uint32_t degree, bool stands_for_loop) {
    if (degree != 2) open[split.region[n]] = 1;
    if (stands_for_loop) ++found[split.region[n]];
  });
  const std::vector<std::size_t> expected = input_outlines(b);
  for (std::size_t r = 0; r < b.regions.size(); ++r) open[r] = open[r] || found[r] != expected[r];
  return open;
}

// The area error the boundary-node tolerance allows for a piece of the domain of this area and
// perimeter: 1e-6, or perimeter x tolerance / area where doubles are that coarse, never above a
// thousandth (meshcheck.py's coverage tolerance): a shape so few ulps wide that rounding its
// boundary nodes moves more area is refused rather than meshed that loosely.
double area_tolerance(double perimeter, double area, double node_tolerance) {
  return std::clamp(perimeter * node_tolerance / area, MeshCheckReport{}.area_tolerance, kMaxAreaTolerance);
}

// Whether the mesh's regions are the domain's: a region per cell, each in range, and the
// domain's labels. The region checks below read them unchecked.
bool regions_match(const Mesh& mesh, const Boundary& b) {
  if (mesh.cell_region.size() != mesh.num_cells() || mesh.region_label.size() != b.regions.size()) return false;
  for (std::size_t k = 0; k < b.regions.size(); ++k)
    if (mesh.region_label[k] != b.regions[k].label) return false;
  for (const std::uint32_t region : mesh.cell_region)
    if (region >= b.regions.size()) return false;
  return true;
}

// The cells with a marked node, in order. Every cell is looked at, its nodes' marks or'ed
// without a branch (quads and triangles in straight code): a search that stops at the first
// mark mispredicts (the pie at -a 10: 930 k cells, 9 k touching, the pass 2.5 -> 1.4 ms).
std::vector<std::uint32_t> cells_touching(const Mesh& mesh, const std::vector<char>& mark) {
  std::vector<std::uint32_t> out;
  const std::uint32_t* node = mesh.cell_node.data();
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    const std::uint32_t first = mesh.cell_offset[c], k = mesh.cell_offset[c + 1] - first;
    const std::uint32_t* n = node + first;
    int any;
    if (k == 4) any = mark[n[0]] | mark[n[1]] | mark[n[2]] | mark[n[3]];
    else if (k == 3) any = mark[n[0]] | mark[n[1]] | mark[n[2]];
    else any = std::any_of(n, n + k, [&](std::uint32_t v) { return mark[v] != 0; });
    if (any) out.push_back(static_cast<std::uint32_t>(c));
  }
  return out;
}

}  // namespace

MeshCheckReport check_fitted_mesh(const Mesh& mesh, const Geometry& g) {
  const Boundary& b = g.boundary();
  const bool regions_fit = regions_match(mesh, b);
  const bool several = b.regions.size() > 1;
  const double diag = std::hypot(b.xmax - b.xmin, b.ymax - b.ymin);
  const double tolerance = std::max(1e-10 * diag, 16 * std::numeric_limits<double>::epsilon() * b.largest_coordinate());
  const double node_tolerance = length_tolerance(b);
  std::vector<char> misfit(b.regions.size(), 0);
  std::size_t nodes_off_boundary = 0, cells_outside = 0;
  // The boundary's nodes and cells against the input, on the thread that found the boundary's
  // edges, beside the checks of the cells and of the node positions: the only part that asks
  // the geometry, whose queries are not concurrent (the pie at -a 10: a check of 43 -> 37 ms
  // at two threads).
  auto fit_to_input = [&](const std::vector<std::array<std::uint32_t, 2>>& edges) {
    if (!regions_fit) return;
    // Nodes on the boundary or on an interface: on the edges around the regions.
    std::vector<std::uint32_t> near;
    std::vector<char> on_boundary(mesh.num_nodes(), 0);
    for (const auto& [a, c] : edges) on_boundary[a] = on_boundary[c] = 1;
    if (several) {
      const RegionSplitMesh split = split_by_region(mesh);
      const std::vector<std::array<std::uint32_t, 2>> outlines = mesh_edges(split.mesh).boundary;
      misfit = misfit_outlines(split, outlines, b);
      std::vector<char> on_outline(split.node.size(), 0);  // per node copy
      for (const auto& [a, c] : outlines) on_outline[a] = on_outline[c] = 1;
      // Each copy on a region's outline lies on a loop beside that region: an outline that ran
      // along another region's loop would put the region's cells where they do not belong.
      for (std::uint32_t k = 0; k < split.node.size(); ++k) {
        if (!on_outline[k]) continue;
        const std::uint32_t n = split.node[k];
        on_boundary[n] = 1;
        const Point2 p{mesh.xy[2 * n], mesh.xy[2 * n + 1]};
        if (!near_polyline(g, p, tolerance, near, static_cast<std::int32_t>(split.region[k]))) misfit[split.region[k]] = 1;
      }
    }
    // Those nodes within a few rounding errors of the polyline (they are constructed on it), and
    // not outside the domain by more than the length tolerance (meshcheck.py's inside criterion:
    // at a large offset that is one ulp, below the few rounding errors allowed inside).
    for (std::uint32_t n = 0; n < mesh.num_nodes(); ++n) {
      if (!on_boundary[n]) continue;
      const Point2 p{mesh.xy[2 * n], mesh.xy[2 * n + 1]};
      const bool off = !near_polyline(g, p, tolerance, near) ||
                       (node_tolerance < tolerance && !g.on_boundary(p) && g.region_at(p) == kNoRegion &&
                        !near_polyline(g, p, node_tolerance, near));
      if (off) ++nodes_off_boundary;
    }
    // Only cells at the boundary or an interface can lie outside their region: with the
    // outlines closed, on the polyline and one loop per input loop, and the areas right, a cell
    // away from them that lay outside would bring edges of its own around the region, and one
    // covering a hole would close that hole's loop into interior edges.
    // A cell thinner than a few length tolerances (a gap a couple of ulps wide between a vertex
    // and a wall) is left to those checks: its centroid, rounded, may fall on or across the
    // wall, and no point of doubles need lie inside it.
    for (const std::uint32_t c : cells_touching(mesh, on_boundary)) {
      const double area = polygon_signed_area(mesh.xy.data(), mesh.cell_begin(c), mesh.cell_size(c));
      if (cell_thickness(mesh, c, area) <= kUnjudgedThickness * node_tolerance) continue;
      const Point2 centroid = cell_centroid(mesh, c);
      if (g.on_boundary(centroid) || g.region_at(centroid) != static_cast<std::int32_t>(mesh.cell_region[c])) ++cells_outside;
    }
  };
  MeshFindings findings;
  MeshCheckReport r = check_mesh(mesh, node_tolerance, findings, fit_to_input);
  r.input_loops = domain_outlines(b);
  boundary_loops(findings.boundary, r);
  if (!regions_fit) {
    // Regions that are not the domain's cannot be checked one by one: the mesh is refused.
    r.misfit_regions = std::max<std::size_t>(b.regions.size(), 1);
    return r;
  }
  r.nodes_off_boundary = nodes_off_boundary;
  r.cells_outside = cells_outside;

  // Every feature vertex (each position once) must be a node, exactly: a search of the sorted
  // node positions.
  std::vector<std::pair<double, double>> features;
  for (std::size_t v = 0; v < b.points.size(); ++v)
    if (b.is_feature[v]) features.emplace_back(b.points[v].x, b.points[v].y);
  std::sort(features.begin(), features.end());
  features.erase(std::unique(features.begin(), features.end()), features.end());
  for (const auto& f : features)
    r.missing_features += !std::binary_search(findings.positions.begin(), findings.positions.end(), f);

  const std::vector<double>& region_area = findings.region_area;  // regions_match: the domain's regions
  double area = 0;
  for (const double a : region_area) area += a;
  r.area_error = std::abs(area - b.area) / b.area;
  // Each loop's perimeter counts for the domain and for the regions beside it.
  double perimeter = 0;
  std::vector<double> region_perimeter(b.regions.size(), 0.0);
  for (std::size_t l = 0; l < b.num_loops(); ++l) {
    const double loop = loop_perimeter(b, l);
    perimeter += loop;
    for (const std::int32_t side : {b.left_region[l], b.right_region[l]})
      if (side != kNoRegion) region_perimeter[side] += loop;
  }
  r.area_tolerance = area_tolerance(perimeter, b.area, tolerance);
  if (several) {
    for (std::size_t k = 0; k < b.regions.size(); ++k) {
      const double a = b.regions[k].area;
      if (std::abs(region_area[k] - a) / a > area_tolerance(region_perimeter[k], a, tolerance)) misfit[k] = 1;
    }
    r.misfit_regions = static_cast<std::size_t>(std::count(misfit.begin(), misfit.end(), 1));
  }
  r.unfollowed_constraints = unfollowed_constraints(mesh, g, tolerance);
  return r;
}

}  // namespace mixquad
