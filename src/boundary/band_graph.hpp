// The band's planar straight-line graph: the core's boundary edges, the chords of the input
// boundary and the points put on them (core nodes lying on them, projections of the core's
// boundary nodes, feet of vertices hovering over another wall, pieces as long as the cells
// beside them), ready for the constrained triangulation.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "boundary/chords.hpp"
#include "boundary/core_cells.hpp"
#include "core/node_motion.hpp"
#include "geometry/constrained_triangulation.hpp"

namespace mixquad {

// A constraint along the input boundary, directed as its loop runs (the domain on its left).
struct BoundaryPiece {
  std::array<std::uint32_t, 2> ends;
  std::uint32_t loop;
};

// Points 0..nb-1 are the boundary vertices.
struct BandGraph {
  std::vector<TriangulationPoint> points;
  std::vector<std::uint32_t> mesh_node;  // per point: the conforming mesh node it is, or kNoPoint
  std::vector<NodeMotion> motion;        // per point
  std::vector<std::array<std::uint32_t, 2>> constraints;
  std::vector<std::array<std::uint32_t, 2>> core_edges;  // the constraints that must not be split
  // The constraints along the input boundary: they tell which region a triangle beside them
  // lies in without constructing anything.
  std::vector<BoundaryPiece> boundary_pieces;
  // The chords with a junction copy at an end, by their ends as graph points (each junction is
  // its first copy there), sorted: chord_of finds them.
  std::vector<std::pair<std::array<std::uint32_t, 2>, std::uint32_t>> junction_chords;
  std::size_t projected = 0;
};

// The core's boundary: edges of exactly one core cell, directed as in that cell (the core on
// their left).
using CoreEdges = std::vector<std::array<std::uint32_t, 2>>;

// The boundary's chords as the band follows them: through the features, the input vertices
// core nodes stand on, and what Douglas-Peucker keeps.
Chords band_chords(const Mesh& m, const Geometry& g, const NodeInfos& nodes, const CoreEdges& core_edges);

// The graph of the band between the core (its cells `core`, its boundary `core_edges`) and
// the input boundary. A projection nearer than snap_fraction x its cell size to another point
// on its chord is dropped. Nodes' nearest boundary points are filled in where needed.
BandGraph build_band_graph(const Mesh& m, const Quadtree& tree, const Geometry& g, const Chords& chords,
                           const Walls& walls, NodeInfos& nodes, const std::vector<char>& core,
                           const CoreEdges& core_edges, double snap_fraction);

// The chord a constraint of the band lies on, from its two ends (graph points): a sliding end
// knows it, two kept vertices are its ends; kNoPoint for a constraint off the boundary.
std::uint32_t chord_of(const BandGraph& graph, const Chords& chords, const std::array<std::uint32_t, 2>& ends);

}  // namespace mixquad
