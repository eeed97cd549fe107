#include "mixquad/mesh_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "geometry/geometry.hpp"
#include "mesh/mesh_edges.hpp"
#include "mixquad/quality.hpp"

namespace mixquad {

namespace {

double cross(const double* o, const double* a, const double* b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

bool has_reflex_corner(const Mesh& mesh, std::size_t c) {
  const std::uint32_t* n = mesh.cell_begin(c);
  const std::size_t k = mesh.cell_size(c);
  for (std::size_t i = 0; i < k; ++i)
    if (cross(&mesh.xy[2 * n[(i + k - 1) % k]], &mesh.xy[2 * n[i]], &mesh.xy[2 * n[(i + 1) % k]]) <= 0) return true;
  return false;
}

// No element at all, whatever its orientation (meshcheck.py's definition, plus flat corners):
// a repeated node, a zero-length edge, an area of at most 1e-12 times the longest edge
// squared, or a corner of 0 or 180 degrees.
bool is_degenerate(const Mesh& mesh, std::size_t c) {
  const std::uint32_t* n = mesh.cell_begin(c);
  const std::size_t k = mesh.cell_size(c);
  for (std::size_t i = 1; i < k; ++i)
    if (std::find(n, n + i, n[i]) != n + i) return true;
  double longest2 = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const double* a = &mesh.xy[2 * n[i]];
    const double* b = &mesh.xy[2 * n[(i + 1) % k]];
    const double len2 = (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]);
    if (len2 == 0) return true;
    longest2 = std::max(longest2, len2);
  }
  if (std::abs(cell_signed_area(mesh, c)) <= 1e-12 * longest2) return true;
  for (std::size_t i = 0; i < k; ++i) {
    const double* o = &mesh.xy[2 * n[i]];
    const double* a = &mesh.xy[2 * n[(i + k - 1) % k]];
    const double* b = &mesh.xy[2 * n[(i + 1) % k]];
    const double la2 = (a[0] - o[0]) * (a[0] - o[0]) + (a[1] - o[1]) * (a[1] - o[1]);
    const double lb2 = (b[0] - o[0]) * (b[0] - o[0]) + (b[1] - o[1]) * (b[1] - o[1]);
    const double x = cross(o, a, b);
    if (x * x <= 1e-24 * la2 * lb2) return true;  // |sine| <= 1e-12
  }
  return false;
}

// Sorts points by x, then y: bucketed by x first (a counting sort; the bucket of x is monotone
// in x), then each bucket sorted on its own, the buckets on the threads. The result is
// std::sort's: equal points are the same values. A quadtree mesh's nodes stand in columns of
// one x, so a bucket is about one column, which fits the cache.
void sort_by_x_then_y(std::vector<std::pair<double, double>>& pos) {
  if (pos.size() < 2) return;
  double xmin = pos[0].first, xmax = xmin;
  for (const auto& p : pos) {
    xmin = std::min(xmin, p.first);
    xmax = std::max(xmax, p.first);
  }
  const std::size_t buckets = pos.size() / 8 + 1;
  const double scale = xmax > xmin ? static_cast<double>(buckets) / (xmax - xmin) : 0.0;
  auto bucket_of = [&](double x) {
    const double t = (x - xmin) * scale;
    return t >= 1.0 ? std::min(buckets - 1, static_cast<std::size_t>(t)) : std::size_t{0};  // NaN too: 0
  };
  std::vector<std::size_t> start(buckets + 1, 0);
  for (const auto& p : pos) ++start[bucket_of(p.first) + 1];
  for (std::size_t b = 1; b <= buckets; ++b) start[b] += start[b - 1];
  std::vector<std::pair<double, double>> sorted(pos.size());
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (const auto& p : pos) sorted[fill[bucket_of(p.first)]++] = p;
  const auto count = static_cast<std::int64_t>(buckets);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t b = 0; b < count; ++b)
    std::sort(sorted.begin() + static_cast<std::ptrdiff_t>(start[b]), sorted.begin() + static_cast<std::ptrdiff_t>(start[b + 1]));
  pos = std::move(sorted);
}

// Nodes at the same position or within the tolerance (at least kDuplicateNodeUlps ulps of the
// largest coordinate) of another node (counted once each but the first of a cluster).
std::size_t count_duplicate_nodes(const Mesh& mesh, double length_tolerance) {
  std::vector<std::pair<double, double>> pos(mesh.num_nodes());
  double largest = 0;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    pos[i] = {mesh.xy[2 * i], mesh.xy[2 * i + 1]};
    largest = std::max({largest, std::abs(pos[i].first), std::abs(pos[i].second)});
  }
  const double tolerance = std::max(length_tolerance, kDuplicateNodeUlps * std::numeric_limits<double>::epsilon() * largest);
  sort_by_x_then_y(pos);
  // Runs of one x (the columns of a quadtree mesh are thousands of nodes long): in its own run
  // a node's nearest later node is the next one; later runs within the tolerance in x are
  // searched for a y within it.
  std::vector<std::size_t> run_end(pos.size());
  for (std::size_t i = pos.size(); i-- > 0;)
    run_end[i] = i + 1 < pos.size() && pos[i + 1].first == pos[i].first ? run_end[i + 1] : i + 1;
  std::size_t duplicates = 0;
  const auto count = static_cast<std::int64_t>(pos.size());
#pragma omp parallel for schedule(static) reduction(+ : duplicates)
  for (std::int64_t k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const auto [x, y] = pos[i];
    bool close = i + 1 < run_end[i] && pos[i + 1].second - y <= tolerance;
    for (std::size_t run = run_end[i]; !close && run < pos.size() && pos[run].first - x <= tolerance; run = run_end[run]) {
      const auto first = pos.begin() + static_cast<std::ptrdiff_t>(run);
      const auto last = pos.begin() + static_cast<std::ptrdiff_t>(run_end[run]);
      const auto at = std::lower_bound(first, last, std::make_pair(pos[run].first, y - tolerance));
      close = at != last && at->second <= y + tolerance;
    }
    duplicates += close;
  }
  return duplicates;
}

// Nodes strictly inside boundary edges, found with a uniform grid over the nodes.
std::size_t count_hanging_nodes(const Mesh& mesh, const std::vector<std::array<std::uint32_t, 2>>& edges,
                                double tolerance) {
  const std::size_t n = mesh.num_nodes();
  if (n == 0 || edges.empty()) return 0;
  double xmin = mesh.xy[0], xmax = xmin, ymin = mesh.xy[1], ymax = ymin;
  for (std::size_t i = 0; i < n; ++i) {
    xmin = std::min(xmin, mesh.xy[2 * i]);
    xmax = std::max(xmax, mesh.xy[2 * i]);
    ymin = std::min(ymin, mesh.xy[2 * i + 1]);
    ymax = std::max(ymax, mesh.xy[2 * i + 1]);
  }
  const int g = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(n))));
  const double cw = std::max(xmax - xmin, 1e-300) / g, ch = std::max(ymax - ymin, 1e-300) / g;
  auto cell_x = [&](double x) { return std::clamp(static_cast<int>((x - xmin) / cw), 0, g - 1); };
  auto cell_y = [&](double y) { return std::clamp(static_cast<int>((y - ymin) / ch), 0, g - 1); };
  std::vector<std::uint32_t> start(static_cast<std::size_t>(g) * g + 1, 0), order(n);
  for (std::size_t i = 0; i < n; ++i) ++start[cell_y(mesh.xy[2 * i + 1]) * g + cell_x(mesh.xy[2 * i]) + 1];
  for (std::size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order[fill[cell_y(mesh.xy[2 * i + 1]) * g + cell_x(mesh.xy[2 * i])]++] = static_cast<std::uint32_t>(i);

  std::size_t hanging = 0;
  for (const auto& e : edges) {
    const double* a = &mesh.xy[2 * e[0]];
    const double* b = &mesh.xy[2 * e[1]];
    const double len2 = (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]);
    for (int cy = cell_y(std::min(a[1], b[1]) - tolerance); cy <= cell_y(std::max(a[1], b[1]) + tolerance); ++cy)
      for (int cx = cell_x(std::min(a[0], b[0]) - tolerance); cx <= cell_x(std::max(a[0], b[0]) + tolerance); ++cx)
        for (std::uint32_t k = start[cy * g + cx]; k < start[cy * g + cx + 1]; ++k) {
          const std::uint32_t v = order[k];
          if (v == e[0] || v == e[1]) continue;
          const double* p = &mesh.xy[2 * v];
          const double t = ((p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1])) / len2;
          if (t <= 0 || t >= 1) continue;
          // Within the tolerance of the edge's inside (meshcheck.py's rule: strictly closer than
          // it to the edge, farther from both ends), or exactly on it between its ends.
          const double len = std::sqrt(len2);
          const double off = std::abs(cross(a, b, p)) / len;
          if (off < tolerance && t * len > tolerance && (1 - t) * len > tolerance) {
            ++hanging;
            continue;
          }
          if (off > 1e-12 * len) continue;
          const Point2 pa{a[0], a[1]}, pb{b[0], b[1]}, pp{p[0], p[1]};
          const bool between = std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) &&
                               std::min(a[1], b[1]) <= p[1] && p[1] <= std::max(a[1], b[1]);
          if (between && exact_orientation(pa, pb, pp) == 0) ++hanging;
        }
  }
  return hanging;
}

}  // namespace

std::string MeshCheckReport::problems() const {
  std::ostringstream s;
  const char* sep = "";
  auto item = [&](const char* name, std::size_t v) {
    if (v) { s << sep << name << "=" << v; sep = " "; }
  };
  item("inverted", inverted);
  item("degenerate", degenerate);
  item("bad_edges", bad_edges);
  item("hanging_nodes", hanging_nodes);
  item("duplicate_nodes", duplicate_nodes);
  item("unused_nodes", unused_nodes);
  item("open_boundary_nodes", open_boundary_nodes);
  if (boundary_loops != input_loops) {
    s << sep << "boundary_loops=" << boundary_loops << "/" << input_loops;
    sep = " ";
  }
  item("nodes_off_boundary", nodes_off_boundary);
  item("missing_features", missing_features);
  item("cells_outside", cells_outside);
  if (area_error > area_tolerance) {
    s << sep << "area_error=" << area_error;
    sep = " ";
  }
  item("misfit_regions", misfit_regions);
  item("unfollowed_constraints", unfollowed_constraints);
  return s.str();
}

MeshCheckReport check_mesh(const Mesh& mesh, double length_tolerance) {
  std::vector<std::array<std::uint32_t, 2>> boundary;
  return check_mesh(mesh, length_tolerance, boundary);
}

MeshCheckReport check_mesh(const Mesh& mesh, double length_tolerance, std::vector<std::array<std::uint32_t, 2>>& boundary) {
  MeshCheckReport r;
  std::size_t degenerate = 0, inverted = 0, nonconvex = 0;
  const auto cells = static_cast<std::int64_t>(mesh.num_cells());
#pragma omp parallel for schedule(static) reduction(+ : degenerate, inverted, nonconvex)
  for (std::int64_t c = 0; c < cells; ++c) {
    const auto cell = static_cast<std::size_t>(c);
    if (is_degenerate(mesh, cell)) ++degenerate;
    else if (cell_signed_area(mesh, cell) <= 0) ++inverted;
    else if (mesh.cell_size(cell) > 3 && has_reflex_corner(mesh, cell)) ++nonconvex;
  }
  r.degenerate = degenerate;
  r.inverted = inverted;
  r.nonconvex = nonconvex;
  std::vector<char> used(mesh.num_nodes(), 0);
  for (const std::uint32_t n : mesh.cell_node) used[n] = 1;
  r.unused_nodes = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));

  MeshEdges edges = mesh_edges(mesh);
  r.bad_edges = edges.bad;
  boundary = std::move(edges.boundary);
  r.boundary_edges = boundary.size();
  r.hanging_nodes = count_hanging_nodes(mesh, boundary, length_tolerance);

  r.duplicate_nodes = count_duplicate_nodes(mesh, length_tolerance);
  return r;
}

}  // namespace mixquad
