#include "boundary/recombine.hpp"

#include "core/measures.hpp"
#include "mesh/mesh_edges.hpp"
#include "mesh/keep_cells.hpp"
#include "mixquad/mesh_check.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

namespace mixquad {

namespace {

struct HalfEdge {
  std::uint32_t lo, hi;      // the edge's nodes, sorted
  std::uint32_t triangle;
  std::uint8_t corner;       // the edge runs from corner to corner+1
  bool operator<(const HalfEdge& o) const { return std::tie(lo, hi, triangle) < std::tie(o.lo, o.hi, o.triangle); }
};

// A triangle with a corner below the quality floor's angle (sine of 15 degrees): pairing it
// into a quad is worth more than any pairing of two good triangles, and a quad down to the
// mode's floor is better than the sliver (a gap a few ulps wide has no better partner).
constexpr double kSliverSine = 0.25881904510252074;

struct Candidate {
  bool rescues_sliver;
  double score;
  std::uint32_t t1, t2;
  std::array<std::uint32_t, 4> quad;
};

// Whether the quad's longer opposite sides are both at least twice its shorter ones.
bool is_thin(const std::vector<double>& xy, const std::array<std::uint32_t, 4>& quad) {
  constexpr double kThinRatio2 = 4;  // squared
  double side2[4];
  for (int k = 0; k < 4; ++k) {
    const std::uint32_t a = quad[k], b = quad[(k + 1) % 4];
    const double dx = xy[2 * b] - xy[2 * a], dy = xy[2 * b + 1] - xy[2 * a + 1];
    side2[k] = dx * dx + dy * dy;
  }
  const int k = side2[0] + side2[2] > side2[1] + side2[3] ? 0 : 1;  // the longer pair: k and k + 2
  return std::min(side2[k], side2[k + 2]) >= kThinRatio2 * std::max(side2[k + 1], side2[(k + 3) % 4]);
}

std::vector<Candidate> candidates(const std::vector<double>& xy, const std::vector<std::array<std::uint32_t, 3>>& tris,
                                  const std::vector<std::uint32_t>& part, const RecombineRules& rules, const KeptEdge& kept) {
  const double min_jacobian = rules.min_quad_jacobian;
  std::vector<HalfEdge> edges;
  edges.reserve(3 * tris.size());
  for (std::uint32_t t = 0; t < tris.size(); ++t)
    for (std::uint8_t k = 0; k < 3; ++k) {
      const std::uint32_t a = tris[t][k], b = tris[t][(k + 1) % 3];
      edges.push_back(HalfEdge{std::min(a, b), std::max(a, b), t, k});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<Candidate> out;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const HalfEdge& e = edges[i];
    const HalfEdge& f = edges[i + 1];
    if (e.lo != f.lo || e.hi != f.hi) continue;
    if (!part.empty() && part[e.triangle] != part[f.triangle]) continue;
    if (kept && kept(e.lo, e.hi)) continue;
    // Triangle e is (a, b, c) with the shared edge a-b; triangle f holds b-a and its apex d.
    const auto& te = tris[e.triangle];
    const std::uint32_t a = te[e.corner], b = te[(e.corner + 1) % 3], c = te[(e.corner + 2) % 3];
    const std::uint32_t d = tris[f.triangle][(f.corner + 2) % 3];
    const std::array<std::uint32_t, 4> quad{a, d, b, c};
    const double score = worst_corner_sine(xy.data(), quad.data(), 4);
    const bool sliver = worst_corner_sine(xy.data(), te.data(), 3) < kSliverSine ||
                        worst_corner_sine(xy.data(), tris[f.triangle].data(), 3) < kSliverSine;
    if (score < (sliver ? kMixedFloors.min_quad_jacobian : min_jacobian)) continue;
    if (rules.thin_only && !is_thin(xy, quad)) continue;
    out.push_back(Candidate{sliver, score, e.triangle, f.triangle, quad});
  }
  // Slivers first (a gap's triangle and its trapezoid partner), then best quads first.
  std::sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.rescues_sliver, x.score) > std::tie(y.rescues_sliver, y.score);
  });
  return out;
}

// Greedy pairing, best quads first, leaves triangles whose every partner is taken. Each can then
// be given an augmenting path where one exists within kMaxAugmentingPairs: a chain of candidate
// pairs alternating between untaken and taken ones, from the triangle to another free one;
// swapping the chain's pairs keeps every triangle paired that was and pairs both ends (the
// alternating-path step of maximum matching, without blossoms: a path it misses only leaves a
// triangle).
constexpr int kMaxAugmentingPairs = 4;

class Pairing {
 public:
  Pairing(const std::vector<Candidate>& candidates, std::size_t triangles, bool augmenting)
      : candidates_(candidates), mate_(triangles, kFree), visited_(triangles, 0), of_triangle_(triangles) {
    for (std::uint32_t c = 0; c < candidates.size(); ++c) {
      of_triangle_[candidates[c].t1].push_back(c);
      of_triangle_[candidates[c].t2].push_back(c);
    }
    for (std::uint32_t c = 0; c < candidates.size(); ++c)
      if (mate_[candidates[c].t1] == kFree && mate_[candidates[c].t2] == kFree) take(c);
    for (std::uint32_t t = 0; augmenting && t < triangles; ++t) {
      if (mate_[t] != kFree || of_triangle_[t].empty()) continue;
      ++round_;
      visited_[t] = round_;
      augment(t, kMaxAugmentingPairs);
    }
  }
  // The candidate pairing triangle t, or kFree.
  std::uint32_t mate(std::uint32_t t) const { return mate_[t]; }
  static constexpr std::uint32_t kFree = 0xFFFFFFFFu;

 private:
  std::uint32_t other(std::uint32_t c, std::uint32_t t) const { return candidates_[c].t1 == t ? candidates_[c].t2 : candidates_[c].t1; }
  void take(std::uint32_t c) { mate_[candidates_[c].t1] = mate_[candidates_[c].t2] = c; }
  // Pairs free triangle t through an alternating path of at most `pairs` taken pairs.
  bool augment(std::uint32_t t, int pairs) {
    for (const std::uint32_t c : of_triangle_[t]) {
      const std::uint32_t u = other(c, t);
      if (visited_[u] == round_) continue;
      visited_[u] = round_;
      if (mate_[u] == kFree) {
        take(c);
        return true;
      }
      if (pairs == 0) continue;
      const std::uint32_t w = other(mate_[u], u);  // u's partner, freed if the path goes on from it
      if (visited_[w] == round_) continue;
      visited_[w] = round_;
      mate_[w] = kFree;
      if (augment(w, pairs - 1)) {
        take(c);
        return true;
      }
      mate_[w] = mate_[u];
    }
    return false;
  }

  const std::vector<Candidate>& candidates_;
  std::vector<std::uint32_t> mate_;
  std::vector<std::uint32_t> visited_;  // the round that last visited each triangle
  std::uint32_t round_ = 0;
  std::vector<std::vector<std::uint32_t>> of_triangle_;
};

}  // namespace

void recombine_triangles(const std::vector<double>& xy, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                         const std::vector<std::uint32_t>& part, const RecombineRules& rules, PolygonList& out,
                         const KeptEdge& kept) {
  auto part_of = [&](std::uint32_t t) { return part.empty() ? 0u : part[t]; };
  const std::vector<Candidate> pairs = candidates(xy, triangles, part, rules, kept);
  const Pairing pairing(pairs, triangles.size(), rules.augment);
  for (std::uint32_t t = 0; t < triangles.size(); ++t) {
    const std::uint32_t c = pairing.mate(t);
    if (c != Pairing::kFree && pairs[c].t1 != t) continue;  // the pair is written at its first triangle
    const auto begin = c != Pairing::kFree ? pairs[c].quad.begin() : triangles[t].begin();
    const auto end = c != Pairing::kFree ? pairs[c].quad.end() : triangles[t].end();
    out.node.insert(out.node.end(), begin, end);
    out.offset.push_back(static_cast<std::uint32_t>(out.node.size()));
    out.part.push_back(part_of(t));
  }
}

std::size_t recombine_band(Mesh& mesh, const RecombineRules& rules, const KeptEdge& kept) {
  // The band's triangles leave the mesh, the other cells close up in place (in order), and the
  // recombined cells come back at the end: no copy of the mesh, whose core is most of it.
  std::vector<char> in_band(mesh.num_cells(), 0);
  std::vector<std::array<std::uint32_t, 3>> band;
  std::vector<std::uint32_t> band_region;
  std::vector<std::uint8_t> band_level;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    in_band[c] = mesh.cell_leaf[c] == kNoLeaf && mesh.cell_size(c) == 3;
    if (!in_band[c]) continue;
    const std::uint32_t* n = mesh.cell_begin(c);
    band.push_back({n[0], n[1], n[2]});
    band_region.push_back(mesh.cell_region[c]);
    band_level.push_back(mesh.cell_level[c]);
  }
  keep_cells(
      mesh, [&](std::size_t c) { return !in_band[c]; }, [](std::uint32_t n) { return n; },
      [&mesh](std::size_t c) { return mesh.cell_region[c]; });
  PolygonList cells;
  recombine_triangles(mesh.xy, band, band_region, rules, cells, kept);
  const std::uint8_t level = band_level.empty() ? 0 : *std::max_element(band_level.begin(), band_level.end());
  for (std::size_t c = 0; c < cells.size(); ++c)
    mesh.add_cell(cells.node.begin() + cells.offset[c], cells.node.begin() + cells.offset[c + 1], level, kNoLeaf,
                  cells.part[c]);
  return cells.node.size() - 3 * cells.size();
}

namespace {

// The worst corner sines of a quad and a triangle (a quad's is its scaled Jacobian; a
// triangle's is its smallest angle's); the pair's score is the smaller, a corner far from 90
// degrees either way.
struct PairSines {
  double quad, triangle;
  double score() const { return std::min(quad, triangle); }
};

PairSines pair_sines(const double* xy, const std::uint32_t* quad, const std::uint32_t* triangle) {
  return {worst_corner_sine(xy, quad, 4), worst_corner_sine(xy, triangle, 3)};
}

// A cut may lower a quad's scaled Jacobian down to this or to the band's worst quad, whichever
// is higher, and may not make a corner larger than the band's largest: what the mesh's worst
// cells measure stays, where cutting a triangle's small angle away trades some of a good quad.
constexpr double kGoodQuad = 0.75;

// The band's worst quad corner sine and its smallest and largest corners (degrees), which cuts
// and splits keep to.
struct BandExtremes {
  double worst_quad_sine = 1.0;
  double smallest_corner_deg = 180.0;
  double largest_corner_deg = 0.0;
};

// The smallest and the largest corner of the polygon nodes[0..n), in degrees.
struct CornerRange {
  double smallest = 180.0, largest = 0.0;
};

CornerRange corner_range_deg(const double* xy, const std::uint32_t* nodes, std::size_t n) {
  CornerRange range;
  for (std::size_t i = 0; i < n; ++i) {
    const double* o = &xy[2 * nodes[i]];
    const double* a = &xy[2 * nodes[(i + 1) % n]];
    const double* b = &xy[2 * nodes[(i + n - 1) % n]];
    const double angle = corner_angle_deg(Point2{o[0], o[1]}, Point2{a[0], a[1]}, Point2{b[0], b[1]});
    range.smallest = std::min(range.smallest, angle);
    range.largest = std::max(range.largest, angle);
  }
  return range;
}

BandExtremes band_extremes(const Mesh& mesh) {
  BandExtremes e;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    if (mesh.cell_leaf[c] != kNoLeaf) continue;
    const std::size_t n = mesh.cell_size(c);
    if (n == 4) e.worst_quad_sine = std::min(e.worst_quad_sine, worst_corner_sine(mesh.xy.data(), mesh.cell_begin(c), 4));
    const CornerRange corners = corner_range_deg(mesh.xy.data(), mesh.cell_begin(c), n);
    e.smallest_corner_deg = std::min(e.smallest_corner_deg, corners.smallest);
    e.largest_corner_deg = std::max(e.largest_corner_deg, corners.largest);
  }
  return e;
}

// Whether a cut meets the mixed mode's target floors: the quad's scaled Jacobian, the
// triangle's smallest angle.
bool within_target(const PairSines& sines) {
  static const double triangle_floor = std::sin(kMixedTargetFloors.min_angle_deg * M_PI / 180);
  return sines.quad >= kMixedTargetFloors.min_quad_jacobian && sines.triangle >= triangle_floor;
}

// A band quad and a band triangle of one region that share an edge which need not stay, with
// their score (PairSines::score).
struct QuadTrianglePair {
  double score;
  std::uint32_t quad, triangle;
  double quad_sine;  // the quad's worst corner sine (scaled Jacobian)
  bool operator<(const QuadTrianglePair& o) const { return std::tie(score, quad, triangle) < std::tie(o.score, o.quad, o.triangle); }
};

std::vector<QuadTrianglePair> quad_triangle_pairs(const Mesh& mesh, double below, const KeptEdge& kept) {
  std::vector<char> band(mesh.num_cells());
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) band[c] = mesh.cell_leaf[c] == kNoLeaf;
  std::vector<QuadTrianglePair> pairs;
  for (const SharedEdge& e : shared_edges(mesh, &band)) {
    std::uint32_t quad = e.cells[0], triangle = e.cells[1];
    if (mesh.cell_size(quad) == 3) std::swap(quad, triangle);
    if (mesh.cell_size(quad) != 4 || mesh.cell_size(triangle) != 3) continue;
    if (mesh.cell_region[quad] != mesh.cell_region[triangle] || (kept && kept(e.nodes[0], e.nodes[1]))) continue;
    const PairSines sines = pair_sines(mesh.xy.data(), mesh.cell_begin(quad), mesh.cell_begin(triangle));
    if (sines.score() < below) pairs.push_back({sines.score(), quad, triangle, sines.quad});
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

// The pentagon the quad and the triangle make, counter-clockwise: the quad's nodes from the end
// of the shared edge round to its start, then the triangle's third node (none if the triangle
// does not walk a quad edge the other way).
std::optional<std::array<std::uint32_t, 5>> pentagon(const Mesh& mesh, std::uint32_t quad, std::uint32_t triangle) {
  const std::uint32_t* q = mesh.cell_begin(quad);
  const std::uint32_t* t = mesh.cell_begin(triangle);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
      // The triangle walks the quad's edge q[i] -> q[i + 1] the other way.
      if (t[j] == q[(i + 1) % 4] && t[(j + 1) % 3] == q[i])
        return std::array<std::uint32_t, 5>{q[(i + 1) % 4], q[(i + 2) % 4], q[(i + 3) % 4], q[i], t[(j + 2) % 3]};
  return std::nullopt;
}

// The pentagon's cut k is the triangle p[k], p[k+1], p[k+2] and the quad p[k+2], p[k+3], p[k+4],
// p[k]. The cut whose worst corner is best, if it beats the pair's, meets the target floors and
// keeps to the band's extremes (see kGoodQuad); -1 if none does.
int best_cut(const double* xy, const std::array<std::uint32_t, 5>& p, const QuadTrianglePair& pair,
             const BandExtremes& band) {
  const double quad_floor = std::min(pair.quad_sine, std::max(band.worst_quad_sine, kGoodQuad));
  double best = pair.score;
  int cut = -1;
  for (int k = 0; k < 5; ++k) {
    const std::uint32_t triangle[3] = {p[k], p[(k + 1) % 5], p[(k + 2) % 5]};
    const std::uint32_t quad[4] = {p[(k + 2) % 5], p[(k + 3) % 5], p[(k + 4) % 5], p[k]};
    const PairSines sines = pair_sines(xy, quad, triangle);
    if (sines.score() > best + 1e-9 && within_target(sines) && sines.quad >= quad_floor &&
        std::max(corner_range_deg(xy, quad, 4).largest, corner_range_deg(xy, triangle, 3).largest) <= band.largest_corner_deg)
      best = sines.score(), cut = k;
  }
  return cut;
}

}  // namespace

std::size_t recut_quad_triangle_pairs(Mesh& mesh, double below, const KeptEdge& kept) {
  std::size_t recut = 0;
  const BandExtremes band = band_extremes(mesh);
  // A cut changes the pairs around it: a few passes, each over pairs of cells not yet changed in it.
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<char> changed(mesh.num_cells(), 0);
    std::size_t recut_this_pass = 0;
    for (const QuadTrianglePair& pair : quad_triangle_pairs(mesh, below, kept)) {
      if (changed[pair.quad] || changed[pair.triangle]) continue;
      const std::optional<std::array<std::uint32_t, 5>> five = pentagon(mesh, pair.quad, pair.triangle);
      const int k = five ? best_cut(mesh.xy.data(), *five, pair, band) : -1;
      if (k < 0) continue;
      const std::array<std::uint32_t, 5>& p = *five;
      std::uint32_t* quad = mesh.cell_node.data() + mesh.cell_offset[pair.quad];
      std::uint32_t* triangle = mesh.cell_node.data() + mesh.cell_offset[pair.triangle];
      for (int i = 0; i < 3; ++i) triangle[i] = p[(k + i) % 5];
      for (int i = 0; i < 4; ++i) quad[i] = p[(k + 2 + i) % 5];
      changed[pair.quad] = changed[pair.triangle] = 1;
      ++recut_this_pass;
    }
    recut += recut_this_pass;
    if (recut_this_pass == 0) break;
  }
  return recut;
}

namespace {

// A band quad with a corner outside [45, 135] degrees (its scaled Jacobian under sin 45) is
// cut into two triangles along a diagonal where both triangles have every corner at least this
// and at least the band's smallest (degrees).
constexpr double kPoorQuadSine = 0.70710678118654746;
constexpr double kSplitTriangleFloorDeg = 35.0;

// The diagonal (0: nodes 0-2, 1: nodes 1-3) whose two triangles' smallest corner is larger,
// and that corner.
std::pair<int, double> best_diagonal(const double* xy, const std::uint32_t* q) {
  double smallest[2];
  for (int d = 0; d < 2; ++d) {
    const std::uint32_t first[3] = {q[d], q[d + 1], q[(d + 2) % 4]};
    const std::uint32_t second[3] = {q[(d + 2) % 4], q[(d + 3) % 4], q[d]};
    smallest[d] = std::min(corner_range_deg(xy, first, 3).smallest, corner_range_deg(xy, second, 3).smallest);
  }
  return smallest[1] > smallest[0] ? std::pair<int, double>{1, smallest[1]} : std::pair<int, double>{0, smallest[0]};
}

}  // namespace

std::size_t split_poor_quads(Mesh& mesh) {
  const BandExtremes band = band_extremes(mesh);
  const double floor = std::max(kSplitTriangleFloorDeg, band.smallest_corner_deg);
  struct Half {
    std::array<std::uint32_t, 3> nodes;
    std::uint8_t level;
    std::uint32_t region;
  };
  std::vector<char> split(mesh.num_cells(), 0);
  std::vector<Half> halves;  // the split quads' triangles, with their quad's level and region
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    if (mesh.cell_leaf[c] != kNoLeaf || mesh.cell_size(c) != 4) continue;
    const std::uint32_t* q = mesh.cell_begin(c);
    if (worst_corner_sine(mesh.xy.data(), q, 4) >= kPoorQuadSine) continue;
    const auto [d, smallest] = best_diagonal(mesh.xy.data(), q);
    if (smallest < floor) continue;
    split[c] = 1;
    halves.push_back({{q[d], q[d + 1], q[(d + 2) % 4]}, mesh.cell_level[c], mesh.cell_region[c]});
    halves.push_back({{q[(d + 2) % 4], q[(d + 3) % 4], q[d]}, mesh.cell_level[c], mesh.cell_region[c]});
  }
  if (halves.empty()) return 0;
  keep_cells(
      mesh, [&](std::size_t c) { return !split[c]; }, [](std::uint32_t n) { return n; },
      [&mesh](std::size_t c) { return mesh.cell_region[c]; });
  for (const Half& h : halves) mesh.add_cell(h.nodes.begin(), h.nodes.end(), h.level, kNoLeaf, h.region);
  return halves.size() / 2;
}

}  // namespace mixquad
