// Conforming closure: every leaf becomes the elements of its transition pattern, with nodes
// shared exactly through their lattice coordinates.
#pragma once

#include <cstdint>
#include <vector>

#include "mixquad/mesh.hpp"
#include "mixquad/options.hpp"
#include "quadtree/quadtree.hpp"

namespace mixquad {

struct ConformingMesh {
  Mesh mesh;
  std::vector<std::uint64_t> node_key;  // per node: Morton key of its lattice point
  // Per leaf: whether a removed quadrant or the root grid's far side is beside it (across an
  // edge or its upper-right corner). Every node next to a removed quadrant is a node of such a
  // leaf's cells.
  std::vector<char> leaf_open;
};

// How far (in leaves of its level, breadth first) a quad-rich leaf with an odd number of split
// edges looks for another to pair with; each pair is a triangle fewer. The mixed mode looks far:
// Greece at -s 6 75.1 % quads with 4 steps, 76.7 % with 16. The all-quad mode splits every
// triangle into quads anyway, and the splits along long paths only add elements: it keeps 4.
constexpr int kMixedJoinSteps = 16;
constexpr int kAllQuadJoinSteps = 4;

// The conforming mesh of a balanced tree.
ConformingMesh conform(const Quadtree& tree, TransitionStyle style, int max_join_steps = kMixedJoinSteps);

// Lattice coordinates of a node key.
void node_lattice_point(std::uint64_t key, std::uint32_t& x, std::uint32_t& y);

}  // namespace mixquad
