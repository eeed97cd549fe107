// Constrained smoothing: nodes move towards the centroid of the cells around them (or by
// compass search where that fails); boundary
// nodes slide between the two input vertices they lie between; input vertices (and so every
// sharp feature) stay fixed.
// A move is kept only if the worst cell around the node gets better, so smoothing never
// inverts a cell and never lowers the mesh's worst quality.
#pragma once

#include <cstdint>
#include <vector>

#include "core/node_motion.hpp"
#include "geometry/geometry.hpp"
#include "mixquad/mesh.hpp"

namespace mixquad {


struct SmoothStats {
  std::size_t moves = 0;
};

// The quality smoothing improves: the cell's worst corner scaled Jacobian (1 for squares and
// equilateral triangles, <= 0 when inverted).
double cell_quality(const Mesh& mesh, std::size_t cell);

// The nodes of the band's cells (cell_leaf kNoLeaf) and of the cells `rings` layers around them.
std::vector<char> nodes_near_band(const Mesh& mesh, int rings);

// Smooths the nodes with active[n] set, `iterations` sweeps. A node moves towards the centroid
// of its cells; where that does not help and its worst cell is below `search_below`, a compass
// search climbs its worst cell's quality (worth its cost only where quality is short).
// A sliding node moves only to points may_slide_to allows (all when it is empty).
SmoothStats smooth(Mesh& mesh, const Boundary& boundary, const std::vector<NodeMotion>& motion,
                   const std::vector<char>& active, int iterations, double search_below,
                   const SlideCheck& may_slide_to = {});

}  // namespace mixquad
