// Splitting a leaf: its children are classified against the parent's segments only (exact
// box/segment predicates); children that cross nothing are inside or outside as a whole,
// decided by one point query at their centre. A leaf keeps the segments that cross it
// (Crossing), or, inside the domain, those that only touch its closed square: the boundary
// runs along its edges, which -s refinement counts as meeting the boundary.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/geometry.hpp"
#include "quadtree/quadtree.hpp"

namespace mixquad {

struct ClassifiedChild {
  Quadrant quadrant;
  std::uint32_t seg_begin;  // into ChildBuffer::segs
  std::uint32_t seg_end;
};

struct ChildBuffer {
  ClassifiedChild child[4];
  int count = 0;  // children kept (not outside), in Morton order
  std::vector<std::uint32_t> segs;
  std::vector<std::uint32_t> near;  // scratch: candidates from the segment tree
};

// Classifies the four children of leaf `leaf` of `tree`; outside children are dropped.
void classify_children(const Quadtree& tree, std::size_t leaf, const Geometry& geometry, ChildBuffer& out);

// Classifies the root squares of a new tree over the domain's bounding box.
Quadtree make_root_grid(const Geometry& geometry);

// A tree of the given leaves (sorted, not overlapping), classified against the domain; leaves
// outside it are dropped. Empty when the leaves do not cover the domain (made for another
// domain): every part of the root grid they leave out must lie outside it.
std::optional<Quadtree> tree_from_leaves(const Lattice& lattice, const std::vector<Quadrant>& leaves,
                                         const Geometry& geometry);

}  // namespace mixquad
