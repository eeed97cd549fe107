#include "mixquad/mesh_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <type_traits>

#include "core/measures.hpp"
#include "core/parallel.hpp"
#include "geometry/geometry.hpp"
#include "mesh/mesh_edges.hpp"
#include "mixquad/quality.hpp"

namespace mixquad {

namespace {

double cross(const double* o, const double* a, const double* b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

double squared_distance(const double* a, const double* b) {
  return (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]);
}

enum class CellFault { None, Degenerate, Inverted, Nonconvex };

// The duplicate search goes through runs of one x while no point has more later runs within the
// tolerance in x than this; otherwise through a grid.
constexpr std::size_t kMaxRunsSearched = 32;

// What is wrong with the cell nodes[0..k), in one pass along its edges. Degenerate is no element
// at all, whatever its orientation (meshcheck.py's definition, plus flat corners): a repeated
// node, a zero-length edge, an area of at most 1e-12 times the longest edge squared, or a corner
// of 0 or 180 degrees. Otherwise a cell of no positive area is inverted, and a polygon with a
// corner that does not turn left is not convex. A corner's cross product from its two edges,
// (o - a) x (b - o), is exactly minus (a - o) x (b - o) in doubles (negation is exact), and at a
// corner that is not flat its sign is the turn's.
// Written without an early return, so that with k a constant (a triangle, a quad) the loops
// unroll into straight code: a zero-length edge makes a flat corner (a turn of 0 <= 0).
template <class Size>
CellFault cell_fault_of(const double* xy, const std::uint32_t* nodes, Size k, double& area) {
  bool repeated = false;
  for (std::size_t i = 1; i < k; ++i)
    for (std::size_t j = 0; j < i; ++j) repeated |= nodes[i] == nodes[j];
  const double* o = &xy[2 * nodes[0]];
  const double* last = &xy[2 * nodes[k - 1]];
  double in_x = o[0] - last[0], in_y = o[1] - last[1];  // the edge into corner o
  double in2 = in_x * in_x + in_y * in_y;
  double longest2 = 0;
  bool flat_corner = false, reflex_corner = false;
  for (std::size_t i = 0; i < k; ++i) {
    const double* b = &xy[2 * nodes[i + 1 < k ? i + 1 : 0]];
    const double out_x = b[0] - o[0], out_y = b[1] - o[1];
    const double out2 = out_x * out_x + out_y * out_y;
    longest2 = std::max(longest2, out2);
    const double turn = in_x * out_y - in_y * out_x;
    flat_corner |= turn * turn <= 1e-24 * in2 * out2;  // |sine| <= 1e-12
    reflex_corner |= turn <= 0;
    o = b;
    in_x = out_x, in_y = out_y, in2 = out2;
  }
  area = polygon_signed_area(xy, nodes, k);
  if (repeated || !std::isfinite(area) || std::abs(area) <= 1e-12 * longest2 || flat_corner) return CellFault::Degenerate;
  if (area <= 0) return CellFault::Inverted;
  return k > 3 && reflex_corner ? CellFault::Nonconvex : CellFault::None;
}

CellFault cell_fault(const double* xy, const std::uint32_t* nodes, std::size_t k, double& area) {
  if (k == 4) return cell_fault_of(xy, nodes, std::integral_constant<std::size_t, 4>{}, area);
  if (k == 3) return cell_fault_of(xy, nodes, std::integral_constant<std::size_t, 3>{}, area);
  return cell_fault_of(xy, nodes, k, area);
}

// The positions of the nodes with finite coordinates (a node with others is in a degenerate
// cell), sorted by x, then y: bucketed by x first (a counting sort; the bucket of x is monotone
// in x), then each bucket sorted on its own, the buckets on the threads. The result is
// std::sort's: equal points are the same values. A quadtree mesh's nodes stand in columns of one
// x, so a bucket is about one column, which fits the cache, and comes sorted where the nodes are
// numbered in Morton order (in a column of one x, that is the order of y): the counting sort
// keeps the nodes' order.
// Also the largest coordinate magnitude among them (zero for none), for the duplicate tolerance.
std::vector<std::pair<double, double>> sorted_positions(const Mesh& mesh, double& largest) {
  const std::size_t n = mesh.num_nodes();
  const double* xy = mesh.xy.data();
  auto finite = [xy](std::size_t i) { return std::isfinite(xy[2 * i]) && std::isfinite(xy[2 * i + 1]); };
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, largest_y = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {  // without branches (selects), which vectorises
    const bool keep = finite(i);
    const double x = xy[2 * i];
    xmin = keep ? std::min(xmin, x) : xmin;
    xmax = keep ? std::max(xmax, x) : xmax;
    largest_y = keep ? std::max(largest_y, std::abs(xy[2 * i + 1])) : largest_y;
    count += keep;
  }
  std::vector<std::pair<double, double>> sorted(count);
  largest = count == 0 ? 0.0 : std::max({std::abs(xmin), std::abs(xmax), largest_y});
  if (count == 0) return sorted;
  const std::size_t buckets = count / 8 + 1;
  const double scale = xmax > xmin ? static_cast<double>(buckets) / (xmax - xmin) : 0.0;
  auto bucket_of = [&](double x) {
    const double t = (x - xmin) * scale;
    return t >= 1.0 ? std::min(buckets - 1, static_cast<std::size_t>(t)) : std::size_t{0};
  };
  // Counted into end[b] and summed, end[b] is where bucket b ends; nodes are put at --end[b],
  // last node first, which keeps their order and leaves end[b] where bucket b begins.
  std::vector<std::uint32_t> end(buckets + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (finite(i)) ++end[bucket_of(xy[2 * i])];
  for (std::size_t b = 1; b <= buckets; ++b) end[b] += end[b - 1];
  for (std::size_t i = n; i-- > 0;)
    if (finite(i)) sorted[--end[bucket_of(xy[2 * i])]] = {xy[2 * i], xy[2 * i + 1]};
  end[buckets] = static_cast<std::uint32_t>(count);
  const std::vector<std::uint32_t>& start = end;
  const auto bucket_count = static_cast<std::int64_t>(buckets);
#pragma omp parallel for schedule(dynamic, 256) if (bucket_count * 8 >= kMinParallelItems)
  for (std::int64_t b = 0; b < bucket_count; ++b) {
    const auto first = sorted.begin() + start[b];
    const auto last = sorted.begin() + start[b + 1];
    if (!std::is_sorted(first, last)) std::sort(first, last);
  }
  return sorted;
}

// Whether the sorted positions p and a later q are within the tolerance of each other in x and
// in y, by the differences (exact between near doubles), as meshcheck.py measures: y - tolerance
// would round.
bool within_tolerance(const std::pair<double, double>& p, const std::pair<double, double>& q, double tolerance) {
  return q.first - p.first <= tolerance && q.second - p.second <= tolerance && p.second - q.second <= tolerance;
}

// The sorted positions with a later one within the tolerance, through the runs of one x (the
// columns of a quadtree mesh are thousands of nodes long): in its own run a point's nearest
// later point is the next one; the later runs within the tolerance in x are searched for a y
// within it. Linear while a point has few runs within the tolerance in x.
std::size_t count_duplicates_by_runs(const std::vector<std::pair<double, double>>& pos,
                                     const std::vector<std::uint32_t>& run_start, double tolerance) {
  const auto runs = static_cast<std::int64_t>(run_start.size() - 1);
  std::size_t duplicates = 0;
#pragma omp parallel for schedule(dynamic, 16) reduction(+ : duplicates) if (pos.size() >= kMinParallelItems)
  for (std::int64_t r = 0; r < runs; ++r) {
    const std::size_t end = run_start[r + 1];
    for (std::size_t i = run_start[r]; i < end; ++i) {
      const double x = pos[i].first, y = pos[i].second;  // not a structured binding: the lambda below reads y
      bool close = i + 1 < end && within_tolerance(pos[i], pos[i + 1], tolerance);
      for (auto later = static_cast<std::size_t>(r) + 1; !close && later < run_start.size() - 1 && pos[run_start[later]].first - x <= tolerance; ++later) {
        const auto first = pos.begin() + run_start[later];
        const auto last = pos.begin() + run_start[later + 1];
        // The first point of the run not more than the tolerance below y.
        const auto at = std::partition_point(first, last, [&](const auto& p) { return y - p.second > tolerance; });
        close = at != last && within_tolerance(pos[i], *at, tolerance);
      }
      duplicates += close;
    }
  }
  return duplicates;
}

// The same through a grid of cells twice the tolerance wide: a point within the tolerance of
// another lies in its cell or a neighbouring one (rounding in the cell's index moves it by less
// than half a cell). A cell holds at most nine points with none of the others within the
// tolerance and later, so each cell's points are looked at a bounded number of times: O(n log n)
// for any layout, such as a needle so long that the tolerance (a fraction of the diagonal)
// spans thousands of distinct x across it, where the runs take quadratic time.
std::size_t count_duplicates_by_grid(const std::vector<std::pair<double, double>>& pos, double tolerance) {
  double xmin = pos[0].first, ymin = pos[0].second;
  for (const auto& p : pos) ymin = std::min(ymin, p.second);
  const double cell = 2 * tolerance;
  struct Entry {
    std::int64_t cx, cy;
    std::uint32_t point;
    bool operator<(const Entry& o) const { return cx != o.cx ? cx < o.cx : cy != o.cy ? cy < o.cy : point < o.point; }
  };
  auto entry_of = [&](std::uint32_t i) {
    return Entry{static_cast<std::int64_t>(std::floor((pos[i].first - xmin) / cell)),
                 static_cast<std::int64_t>(std::floor((pos[i].second - ymin) / cell)), i};
  };
  std::vector<Entry> sorted(pos.size());
  for (std::uint32_t i = 0; i < pos.size(); ++i) sorted[i] = entry_of(i);
  std::sort(sorted.begin(), sorted.end());
  std::size_t duplicates = 0;
  for (std::uint32_t i = 0; i < pos.size(); ++i) {
    const Entry own = entry_of(i);
    bool close = false;
    for (std::int64_t dx = -1; dx <= 1 && !close; ++dx)
      for (std::int64_t dy = -1; dy <= 1 && !close; ++dy) {
        const Entry key{own.cx + dx, own.cy + dy, i + 1};  // the cell's points after i
        for (auto e = std::lower_bound(sorted.begin(), sorted.end(), key);
             !close && e != sorted.end() && e->cx == key.cx && e->cy == key.cy; ++e)
          close = within_tolerance(pos[i], pos[e->point], tolerance);
      }
    duplicates += close;
  }
  return duplicates;
}

// Sorted positions within the tolerance (at least kDuplicateNodeUlps ulps of the largest
// coordinate magnitude, `largest`) of a later one (each counted once but the last of a cluster).
std::size_t count_duplicates(const std::vector<std::pair<double, double>>& pos, double largest, double length_tolerance) {
  const double tolerance = duplicate_node_tolerance(length_tolerance, largest);
  std::vector<std::uint32_t> run_start;
  for (std::size_t i = 0; i < pos.size(); ++i)
    if (i == 0 || pos[i].first != pos[i - 1].first) run_start.push_back(static_cast<std::uint32_t>(i));
  run_start.push_back(static_cast<std::uint32_t>(pos.size()));
  // The most runs within the tolerance in x after one run (two pointers over the runs' x).
  std::size_t widest = 0;
  for (std::size_t r = 0, last = 0; r + 1 < run_start.size(); ++r) {
    last = std::max(last, r);
    while (last + 2 < run_start.size() && pos[run_start[last + 1]].first - pos[run_start[r]].first <= tolerance) ++last;
    widest = std::max(widest, last - r);
  }
  return widest <= kMaxRunsSearched ? count_duplicates_by_runs(pos, run_start, tolerance)
                                    : count_duplicates_by_grid(pos, tolerance);
}

// Whether node p lies strictly inside the edge a-b: within the tolerance of the edge's inside
// (meshcheck.py's rule: strictly closer than it to the edge, farther from both ends), or
// exactly on it between its ends.
bool hangs_on_edge(const double* p, const double* a, const double* b, double tolerance) {
  // Beyond the edge's box widened by the tolerance, p is farther than that from the edge.
  if (p[0] < std::min(a[0], b[0]) - tolerance || p[0] > std::max(a[0], b[0]) + tolerance ||
      p[1] < std::min(a[1], b[1]) - tolerance || p[1] > std::max(a[1], b[1]) + tolerance)
    return false;
  const double len2 = squared_distance(a, b);
  const double t = ((p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1])) / len2;
  if (t <= 0 || t >= 1) return false;
  const double len = std::sqrt(len2);
  const double off = std::abs(cross(a, b, p)) / len;
  if (off < tolerance && t * len > tolerance && (1 - t) * len > tolerance) return true;
  if (off > 1e-12 * len) return false;
  const bool between = std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) &&
                       std::min(a[1], b[1]) <= p[1] && p[1] <= std::max(a[1], b[1]);
  return between && exact_orientation(Point2{a[0], a[1]}, Point2{b[0], b[1]}, Point2{p[0], p[1]}) == 0;
}

// The boundary edges in a uniform grid: cell (i, j) lists the edges whose box, widened by the
// tolerance, overlaps it, so that a node is tested against the edges of its own cell only.
class EdgeGrid {
 public:
  EdgeGrid(const Mesh& mesh, const std::vector<std::array<std::uint32_t, 2>>& edges, double tolerance)
      : mesh_(mesh), edges_(edges), tolerance_(tolerance) {
    x0_ = y0_ = std::numeric_limits<double>::infinity();
    x1_ = y1_ = -x0_;
    for (const auto& e : edges)
      for (const std::uint32_t v : e) {
        x0_ = std::min(x0_, mesh.xy[2 * v]);
        x1_ = std::max(x1_, mesh.xy[2 * v]);
        y0_ = std::min(y0_, mesh.xy[2 * v + 1]);
        y1_ = std::max(y1_, mesh.xy[2 * v + 1]);
      }
    x0_ -= tolerance;
    y0_ -= tolerance;
    x1_ += tolerance;
    y1_ += tolerance;
    // About sixteen cells an edge (boundary edges are short beside the box, and a node tests
    // the edges of its cell); fewer where long edges would each cover many cells.
    for (g_ = std::max(1, static_cast<int>(4 * std::sqrt(static_cast<double>(edges.size())))); ; g_ = (g_ + 1) / 2) {
      per_x_ = g_ / std::max(x1_ - x0_, 1e-300);
      per_y_ = g_ / std::max(y1_ - y0_, 1e-300);
      std::size_t entries = 0;
      for (std::uint32_t e = 0; e < edges.size(); ++e) {
        const std::array<int, 4> r = cells_of(e);
        entries += std::size_t(r[2] - r[0] + 1) * std::size_t(r[3] - r[1] + 1);
      }
      if (g_ == 1 || entries <= 32 * edges.size()) break;
    }
    start_.assign(std::size_t(g_) * g_ + 1, 0);
    auto for_each_entry = [&](auto&& visit) {
      for (std::uint32_t e = 0; e < edges.size(); ++e) {
        const std::array<int, 4> r = cells_of(e);
        for (int cy = r[1]; cy <= r[3]; ++cy)
          for (int cx = r[0]; cx <= r[2]; ++cx) visit(std::size_t(cy) * g_ + cx, e);
      }
    };
    for_each_entry([&](std::size_t cell, std::uint32_t) { ++start_[cell + 1]; });
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    entry_.resize(start_.back());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for_each_entry([&](std::size_t cell, std::uint32_t e) { entry_[fill[cell]++] = e; });
    split_crowded_cells();
  }

  // The boundary edges node v hangs on.
  std::size_t hanging_count(std::uint32_t v) const {
    const double* p = &mesh_.xy[2 * v];
    if (!(x0_ <= p[0] && p[0] <= x1_ && y0_ <= p[1] && p[1] <= y1_)) return 0;  // beyond every edge's box
    const double tx = (p[0] - x0_) * per_x_, ty = (p[1] - y0_) * per_y_;
    const int cx = cell_at(tx), cy = cell_at(ty);
    const std::size_t cell = std::size_t(cy) * g_ + cx;
    const std::uint32_t* first = entry_.data() + start_[cell];
    const std::uint32_t* last = entry_.data() + start_[cell + 1];
    if (const SubGrid* sub = sub_grid(cell)) {
      const std::size_t fine = sub->first + std::size_t(sub->fine_at(ty, cy)) * sub->side + sub->fine_at(tx, cx);
      first = sub_entry_.data() + sub_start_[fine];
      last = sub_entry_.data() + sub_start_[fine + 1];
    }
    std::size_t count = 0;
    for (const std::uint32_t* k = first; k != last; ++k) {
      const std::array<std::uint32_t, 2>& e = edges_[*k];
      if (v != e[0] && v != e[1]) count += hangs_on_edge(p, &mesh_.xy[2 * e[0]], &mesh_.xy[2 * e[1]], tolerance_);
    }
    return count;
  }

 private:
  // A crowded cell's finer grid of side x side cells: where the boundary edges gather along a
  // line (a thin channel turned off the axes: every node a boundary node, hundreds of edges in
  // each cell the line crosses) a node tests the edges of its finer cell only.
  struct SubGrid {
    int side;
    std::size_t first;  // its first cell in sub_start_
    // The finer cell (0..side-1) of grid coordinate t (cells of the coarse grid per unit) in
    // coarse cell `cell`: monotone in t, as cell_at is, so a box's range holds its points' cells.
    int fine_at(double t, int cell) const {
      const double f = (t - cell) * side;
      return f >= 1 ? (f < side ? static_cast<int>(f) : side - 1) : 0;
    }
  };
  static constexpr std::uint32_t kCrowded = 32;  // entries in a cell worth a finer grid
  static constexpr int kMaxSide = 16;

  const SubGrid* sub_grid(std::size_t cell) const {
    if (sub_of_.empty() || sub_of_[cell] == kNoSubGrid) return nullptr;
    return &subs_[sub_of_[cell]];
  }

  // Gives each cell of more than kCrowded entries a finer grid (about eight entries a finer
  // cell along a line through it) and lists its edges there.
  void split_crowded_cells() {
    for (std::size_t c = 0; c + 1 < start_.size(); ++c) {
      const std::uint32_t count = start_[c + 1] - start_[c];
      if (count <= kCrowded) continue;
      if (sub_of_.empty()) sub_of_.assign(start_.size() - 1, kNoSubGrid);
      const int side = std::min<int>(kMaxSide, static_cast<int>((count + 7) / 8));
      sub_of_[c] = static_cast<std::uint32_t>(subs_.size());
      subs_.push_back(SubGrid{side, subs_.empty() ? 0 : subs_.back().first + std::size_t(subs_.back().side) * subs_.back().side});
    }
    if (subs_.empty()) return;
    sub_start_.assign(subs_.back().first + std::size_t(subs_.back().side) * subs_.back().side + 1, 0);
    auto for_each_sub_entry = [&](auto&& visit) {
      for (std::size_t c = 0; c + 1 < start_.size(); ++c) {
        const SubGrid* sub = sub_grid(c);
        if (!sub) continue;
        const int cx = static_cast<int>(c % g_), cy = static_cast<int>(c / g_);
        for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
          const std::array<double, 4> t = grid_box(entry_[k]);
          const int fx0 = sub->fine_at(t[0], cx), fy0 = sub->fine_at(t[1], cy);
          const int fx1 = sub->fine_at(t[2], cx), fy1 = sub->fine_at(t[3], cy);
          for (int fy = fy0; fy <= fy1; ++fy)
            for (int fx = fx0; fx <= fx1; ++fx) visit(sub->first + std::size_t(fy) * sub->side + fx, entry_[k]);
        }
      }
    };
    for_each_sub_entry([&](std::size_t fine, std::uint32_t) { ++sub_start_[fine + 1]; });
    for (std::size_t f = 1; f < sub_start_.size(); ++f) sub_start_[f] += sub_start_[f - 1];
    sub_entry_.resize(sub_start_.back());
    std::vector<std::uint32_t> fill(sub_start_.begin(), sub_start_.end() - 1);
    for_each_sub_entry([&](std::size_t fine, std::uint32_t e) { sub_entry_[fill[fine]++] = e; });
  }

  // Clamped in doubles before the conversion: NaN (a node without finite coordinates, which
  // makes its cells degenerate) and values beyond int must not reach it.
  int cell_at(double t) const { return t >= 1 ? (t < g_ ? static_cast<int>(t) : g_ - 1) : 0; }
  // Edge e's box, widened by the tolerance, in grid coordinates (cells per unit from the
  // grid's corner): x from, y from, x to, y to.
  std::array<double, 4> grid_box(std::uint32_t e) const {
    const double* a = &mesh_.xy[2 * edges_[e][0]];
    const double* b = &mesh_.xy[2 * edges_[e][1]];
    return {(std::min(a[0], b[0]) - tolerance_ - x0_) * per_x_, (std::min(a[1], b[1]) - tolerance_ - y0_) * per_y_,
            (std::max(a[0], b[0]) + tolerance_ - x0_) * per_x_, (std::max(a[1], b[1]) + tolerance_ - y0_) * per_y_};
  }
  // The cells edge e's widened box overlaps: x from, y from, x to, y to.
  std::array<int, 4> cells_of(std::uint32_t e) const {
    const std::array<double, 4> t = grid_box(e);
    return {cell_at(t[0]), cell_at(t[1]), cell_at(t[2]), cell_at(t[3])};
  }

  const Mesh& mesh_;
  const std::vector<std::array<std::uint32_t, 2>>& edges_;
  double tolerance_;
  double x0_, y0_, x1_, y1_;  // the edges' box, widened by the tolerance
  double per_x_ = 1, per_y_ = 1;  // cells per unit of length
  int g_ = 1;
  std::vector<std::uint32_t> start_, entry_;
  static constexpr std::uint32_t kNoSubGrid = 0xFFFFFFFFu;
  std::vector<std::uint32_t> sub_of_;  // per cell: its finer grid in subs_ (kNoSubGrid: none); empty: no cell has one
  std::vector<SubGrid> subs_;
  std::vector<std::uint32_t> sub_start_, sub_entry_;
};

// Pairs of a node and a boundary edge it lies strictly inside (hangs on).
std::size_t count_hanging_nodes(const Mesh& mesh, const std::vector<std::array<std::uint32_t, 2>>& edges,
                                double tolerance) {
  if (mesh.num_nodes() == 0 || edges.empty()) return 0;
  const EdgeGrid grid(mesh, edges, tolerance);
  std::size_t hanging = 0;
  const auto nodes = static_cast<std::int64_t>(mesh.num_nodes());
#pragma omp parallel for schedule(static) reduction(+ : hanging) if (nodes >= kMinParallelItems)
  for (std::int64_t v = 0; v < nodes; ++v) hanging += grid.hanging_count(static_cast<std::uint32_t>(v));
  return hanging;
}

// The cells' faults, the unused nodes and the signed area of each region's cells (one serial
// pass: it runs beside the other parts, and sums the areas in one order whatever the threads).
void check_cells(const Mesh& mesh, MeshCheckReport& r, std::vector<double>& region_area) {
  region_area.assign(mesh.region_label.size(), 0.0);
  std::vector<char> used(mesh.num_nodes(), 0);
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    const std::uint32_t* nodes = mesh.cell_begin(c);
    const std::size_t k = mesh.cell_size(c);
    double area = 0;
    switch (cell_fault(mesh.xy.data(), nodes, k, area)) {
      case CellFault::Degenerate: ++r.degenerate; break;
      case CellFault::Inverted: ++r.inverted; break;
      case CellFault::Nonconvex: ++r.nonconvex; break;
      case CellFault::None: break;
    }
    if (c < mesh.cell_region.size() && mesh.cell_region[c] < region_area.size()) region_area[mesh.cell_region[c]] += area;
    for (std::size_t i = 0; i < k; ++i) used[nodes[i]] = 1;
  }
  r.unused_nodes = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));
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
  MeshFindings findings;
  return check_mesh(mesh, length_tolerance, findings);
}

MeshCheckReport check_mesh(const Mesh& mesh, double length_tolerance, MeshFindings& findings,
                           const BoundaryEdgesVisit& after_edges) {
  MeshCheckReport r;
  // Three independent parts of about equal cost on a million-element mesh: with two threads,
  // the edges (one serial counting sort) run beside the cells and the node positions (a loop
  // inside a section runs on its section's thread).
  const bool large = static_cast<std::int64_t>(mesh.num_cells()) >= kMinParallelItems;
#pragma omp parallel sections if (large)
  {
#pragma omp section
    {
      MeshEdges edges = mesh_edges(mesh);
      r.bad_edges = edges.bad;
      findings.boundary = std::move(edges.boundary);
      r.boundary_edges = findings.boundary.size();
      r.hanging_nodes = count_hanging_nodes(mesh, findings.boundary, length_tolerance);
      if (after_edges) after_edges(findings.boundary);
    }
#pragma omp section
    check_cells(mesh, r, findings.region_area);
#pragma omp section
    {
      double largest = 0;
      findings.positions = sorted_positions(mesh, largest);
      r.duplicate_nodes = count_duplicates(findings.positions, largest, length_tolerance);
    }
  }
  return r;
}

}  // namespace mixquad
