// Boundary fitting: from the conforming quadtree mesh (whose boundary is a staircase) to a mesh
// whose boundary is exactly the input polyline.
//
// Method (Schneiders' isomorphism idea, made robust by a constrained triangulation):
//  1. The core: conforming elements that are inside the domain, not crossed by the boundary,
//     and whose nodes keep a margin of about half their cell size from the boundary (or lie on
//     it exactly). Its elements stay as they are.
//  2. The band between the core and the input boundary is a polygonal region whose vertices
//     are the core's boundary nodes, every input vertex (so every sharp feature and the exact
//     polyline are kept) and the projections of the core's boundary nodes onto the input
//     boundary (the isomorphic image of the core boundary).
//  3. The band is triangulated with a constrained Delaunay triangulation (exact predicates):
//     whatever the topology (narrow gaps between loops, channels thinner than a cell, tiny
//     islands with no core at all) the result is a valid conforming triangulation of exactly
//     the band. Pairs of band triangles are then recombined into convex quads, best first,
//     which recovers the isomorphism's layer of quads wherever the band is regular.
// Projection alone (moving nodes onto the boundary) and isomorphism alone both need
// case-by-case repair of inverted elements at concave corners and between close loops; the
// triangulated band never inverts, so validity does not depend on the input's shape.
#pragma once

#include <cstddef>

#include "conform/conform.hpp"
#include "geometry/geometry.hpp"
#include "quadtree/quadtree.hpp"
#include "core/node_motion.hpp"

namespace mixquad {

struct FittedMesh {
  Mesh mesh;                       // core cells, then the band's triangles (cell_leaf kNoLeaf)
  std::vector<NodeMotion> motion;  // how smoothing may move each node
  // Whether a sliding node may go to p: clear of every wall but its own chord, by the margin
  // the band keeps for the points it constructs (Walls::clear_of_other_walls). Sliding into a
  // taper would otherwise bring a node within the checker's tolerance of the other wall.
  SlideCheck may_slide_to;
  MotionBetween motion_between;
  std::size_t core_cells = 0;
  std::size_t boundary_points_added = 0;  // projections and splits on the input segments
};

// Takes the conforming mesh's cell arrays (the core cells stay where they are): what is left of
// it is its nodes.
FittedMesh fit_boundary(ConformingMesh&& conforming, const Quadtree& tree, const Geometry& geometry,
                        const BoundaryFitOptions& options);

}  // namespace mixquad
