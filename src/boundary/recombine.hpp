// Recombination: pairs of triangles sharing an edge become convex quads, best pairs first.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "mixquad/mesh.hpp"

namespace mixquad {

struct PolygonList {
  std::vector<std::uint32_t> offset{0};
  std::vector<std::uint32_t> node;  // counter-clockwise
  std::vector<std::uint32_t> part;  // per polygon: the part of its triangles
  std::size_t size() const { return offset.size() - 1; }
};

// Whether the edge between two nodes must stay (it lies on a constraint); empty: none must.
using KeptEdge = std::function<bool(std::uint32_t a, std::uint32_t b)>;

// How triangles pair into quads.
struct RecombineRules {
  // A quad's worst corner scaled Jacobian (sine of the corner angle) must reach this; a quad
  // that takes in a sliver (a corner under 15 degrees) needs only the mixed mode's floor.
  double min_quad_jacobian;
  // After the greedy pairing (best quads first), pair the triangles left over through
  // augmenting paths: more quads, some worse than the greedy's (the all-quad mode, whose split
  // keeps every quad corner, is better off with the greedy's alone).
  bool augment;
  // Only quads whose longer sides are at least twice the shorter (their triangles have corners
  // under 27 degrees): the rectangles across a channel thinner than its pieces are long.
  bool thin_only = false;
};

// Node i of the triangles is at xy[2i], xy[2i+1]. A pair is merged when the quad meets the
// rules, both lie in the same part (part[t] per triangle; all in part 0 when part is empty) and
// their shared edge need not stay; each triangle joins at most one quad. Appends quads and the
// remaining triangles to out, in the order of the triangles (a quad at its first).
void recombine_triangles(const std::vector<double>& xy, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                         const std::vector<std::uint32_t>& part, const RecombineRules& rules, PolygonList& out,
                         const KeptEdge& kept = {});

// Replaces the band's triangles (cells with kNoLeaf) by quads where pairs recombine well,
// never across an interface (two triangles of different regions) nor a kept edge. Returns the
// number of quads made.
std::size_t recombine_band(Mesh& mesh, const RecombineRules& rules, const KeptEdge& kept = {});

// Where a band quad and a band triangle of one region share an edge that need not stay, and the
// two have a corner whose sine is under `below`: their pentagon has five cuts into a triangle
// and a quad (the nodes stay), and the cut whose worst corner (smallest sine) is best replaces
// theirs if it beats them, meets the mixed mode's target floors and leaves the quad's scaled
// Jacobian no lower than it was or than 0.75 and the band's worst quad, and no corner larger than
// the band's largest (worst pairs first). The quad share stays.
// Returns the number of pairs cut again.
std::size_t recut_quad_triangle_pairs(Mesh& mesh, double below, const KeptEdge& kept = {});

// A band quad with a corner outside [45, 135] degrees becomes two triangles along the diagonal
// that gives the better pair, where both have every corner at least 35 degrees and the band's
// smallest: the mesh's smallest and largest angles stay (a diagonal only splits corners) and
// its worst quads go where triangles serve better. Returns the number of quads split.
std::size_t split_poor_quads(Mesh& mesh);

}  // namespace mixquad
