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
};

// The conforming mesh of a balanced tree.
ConformingMesh conform(const Quadtree& tree, TransitionStyle style);

// Lattice coordinates of a node key.
void node_lattice_point(std::uint64_t key, std::uint32_t& x, std::uint32_t& y);

}  // namespace mixquad
