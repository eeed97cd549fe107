// Drops cells from a mesh in place: the kept cells close up, in order, over the arrays they had
// (no copy of the mesh, whose kept part is most of it).
#pragma once

#include <cstddef>
#include <cstdint>

#include "mixquad/mesh.hpp"

namespace mixquad {

// Keeps the cells c with keep(c), in order: each node n of a kept cell becomes map_node(n)
// (called cell by cell, node by node) and the cell's region region_of(c). Returns how many
// cells are kept. A kept cell moves forwards only and is read before anything overwrites it;
// keep and region_of may read cell c's level, leaf and region then, but not its offsets or
// nodes, which earlier cells may have moved over.
template <class Keep, class MapNode, class RegionOf>
std::size_t keep_cells(Mesh& m, Keep&& keep, MapNode&& map_node, RegionOf&& region_of) {
  std::size_t kept = 0;
  std::uint32_t begin = m.cell_offset[0];
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const std::uint32_t end = m.cell_offset[c + 1];
    if (keep(c)) {
      const std::uint32_t region = region_of(c);
      const std::uint32_t to = m.cell_offset[kept];
      for (std::uint32_t k = 0; k < end - begin; ++k) m.cell_node[to + k] = map_node(m.cell_node[begin + k]);
      m.cell_offset[kept + 1] = to + (end - begin);
      m.cell_level[kept] = m.cell_level[c];
      m.cell_leaf[kept] = m.cell_leaf[c];
      m.cell_region[kept] = region;
      ++kept;
    }
    begin = end;
  }
  m.cell_offset.resize(kept + 1);
  m.cell_node.resize(m.cell_offset.back());
  m.cell_level.resize(kept);
  m.cell_leaf.resize(kept);
  m.cell_region.resize(kept);
  return kept;
}

}  // namespace mixquad
