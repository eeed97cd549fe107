// The edges of a mesh, each counted once: the one place that finds which edges are shared,
// which are on the boundary and which are used wrongly (the checker, boundary fitting).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "mixquad/mesh.hpp"
#include "mixquad/mesh_check.hpp"

namespace mixquad {

struct MeshEdges {
  std::size_t bad = 0;  // edges used by more than two cells, or by two walking it the same way
  std::vector<std::array<std::uint32_t, 2>> boundary;  // edges of one cell, directed as it walks them
};

// The edges of the cells c with keep[c] (every cell when keep is null). Linear time: edges are
// bucketed by their lower node, and each bucket holds a handful.
MeshEdges mesh_edges(const Mesh& mesh, const std::vector<char>* keep = nullptr);

// An edge two cells share (exactly two), with the nodes it joins.
struct SharedEdge {
  std::array<std::uint32_t, 2> cells;
  std::array<std::uint32_t, 2> nodes;
};
// The edges that exactly two of the cells c with keep[c] share (every cell when keep is null),
// in the same linear time.
std::vector<SharedEdge> shared_edges(const Mesh& mesh, const std::vector<char>* keep = nullptr);

// What check_mesh finds on its way that check_fitted_mesh goes on with.
struct MeshFindings {
  std::vector<std::array<std::uint32_t, 2>> boundary;  // the edges of one cell, in its direction
  std::vector<std::pair<double, double>> positions;     // the nodes' (finite) positions, sorted
  std::vector<double> region_area;  // per region of the mesh (region_label), its cells' signed area
};
// With `after_edges`, called with findings.boundary as soon as the edges are known, on the
// thread that found them, while the check's other parts run on the others.
using BoundaryEdgesVisit = std::function<void(const std::vector<std::array<std::uint32_t, 2>>&)>;
MeshCheckReport check_mesh(const Mesh& mesh, double length_tolerance, MeshFindings& findings,
                           const BoundaryEdgesVisit& after_edges = {});

}  // namespace mixquad
