// 2:1 edge balance: leaves that share an edge differ by at most one level.
#pragma once

#include <cstddef>

#include "geometry/geometry.hpp"
#include "quadtree/quadtree.hpp"

namespace mixquad {

// A lattice point just across an edge of a quadrant.
struct EdgeProbe {
  std::int64_t x, y;
};
// The edge's two probes: across edge e (0 bottom, 1 right, 2 top, 3 left) at its first half
// and at its second half.
void edge_probes(const Quadrant& q, int edge, EdgeProbe out[2]);

// Ripple propagation from the finest level down: a leaf of level l whose edge neighbour is
// coarser than l-1 makes that neighbour split towards it; new leaves are classified like
// refined ones (outside ones removed). Returns the number of splits.
std::size_t balance(Quadtree& tree, const Geometry& geometry);

bool is_balanced(const Quadtree& tree);

}  // namespace mixquad
