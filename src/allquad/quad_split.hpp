// All-quad meshes by splitting: every cell of n nodes becomes n quads through its edges'
// midpoints and its centre (a quad gives four, a triangle three). Each edge is split at its
// midpoint on both of its sides, so a conforming mesh stays conforming and a mesh of quads and
// triangles becomes one of quads only, with every cell half as wide.
#pragma once

#include <vector>

#include "boundary/recombine.hpp"
#include "core/node_motion.hpp"
#include "geometry/geometry.hpp"
#include "mixquad/mesh.hpp"

namespace mixquad {

struct QuadSplit {
  Mesh mesh;
  std::vector<NodeMotion> motion;  // empty when the mesh split had none
};

// Splits every cell of `mesh`. Node i of the mesh stays node i. A midpoint of an edge on the
// input (on the mesh's boundary, between two regions, or along a kept edge: a constraint)
// slides on the chord both its ends lie on (placed on it, with `boundary`'s points), or as
// motion_between says between two fixed input vertices, and is fixed otherwise; every other new
// node is free. Each new cell keeps its parent's level, leaf and region.
QuadSplit split_into_quads(const Mesh& mesh, const std::vector<NodeMotion>& motion, const Boundary* boundary = nullptr,
                           const KeptEdge& kept = {}, const MotionBetween& motion_between = {});

}  // namespace mixquad
