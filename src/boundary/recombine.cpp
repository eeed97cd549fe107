#include "boundary/recombine.hpp"

#include "core/measures.hpp"
#include "mesh/keep_cells.hpp"
#include "mixquad/mesh_check.hpp"

#include <algorithm>
#include <cmath>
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

std::vector<Candidate> candidates(const std::vector<double>& xy, const std::vector<std::array<std::uint32_t, 3>>& tris,
                                  const std::vector<std::uint32_t>& part, double min_jacobian, const KeptEdge& kept) {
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
  const std::vector<Candidate> pairs = candidates(xy, triangles, part, rules.min_quad_jacobian, kept);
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

}  // namespace mixquad
