// Conforming closure: every leaf becomes the elements of its transition pattern, with nodes
// shared exactly through their lattice coordinates.
#pragma once

#include <cstdint>
#include <vector>

#include "mixquad/mesh.hpp"
#include "mixquad/options.hpp"
#include "quadtree/quadtree.hpp"

namespace mixquad {

// Bit e set when edge e of leaf i carries a midpoint node, i.e. a leaf across it (in either
// half) is finer. The tree must be balanced.
std::vector<std::uint8_t> split_masks(const Quadtree& tree);

// The conforming mesh of a balanced tree.
Mesh conform(const Quadtree& tree, TransitionStyle style);

}  // namespace mixquad
