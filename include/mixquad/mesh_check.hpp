// The library's own mesh validity checker (the structural properties meshcheck.py checks).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mixquad/mesh.hpp"

namespace mixquad {

struct MeshCheckReport {
  std::size_t inverted = 0;        // cells with signed area <= 0 or a repeated node
  std::size_t nonconvex = 0;       // quads or polygons with a reflex or flat corner
  std::size_t bad_edges = 0;       // edges used by more than two cells or twice the same way
  std::size_t hanging_nodes = 0;   // nodes lying inside an edge they are not an end of
  std::size_t duplicate_nodes = 0; // distinct nodes at the same position
  std::size_t unused_nodes = 0;
  std::size_t boundary_edges = 0;  // edges of one cell

  bool valid() const {
    return inverted == 0 && bad_edges == 0 && hanging_nodes == 0 && duplicate_nodes == 0 && unused_nodes == 0;
  }
  // One line listing the failed properties (empty when valid).
  std::string problems() const;
};

MeshCheckReport check_mesh(const Mesh& mesh);

}  // namespace mixquad
