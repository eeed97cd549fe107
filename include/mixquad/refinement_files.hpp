// The files refinement reads and writes besides the domain: the quadtree file (.oct) a run
// writes and -c starts from, block regions (-b FILE.reg) and element lists (-l LIST).
// docs/formats.md describes each layout. Every reader throws InputError "FILE:LINE: ...".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mixquad/options.hpp"

namespace mixquad {

// A quadtree on its integer lattice (see src/quadtree/quadtree.hpp): root squares of side
// root_size from (origin_x, origin_y), roots_x by roots_y of them; a leaf's corner is given
// in lattice units of root_size / 2^23. Leaves outside the domain are not listed.
struct QuadtreeLeaf {
  std::uint32_t x = 0, y = 0;
  std::uint8_t level = 0;
};

struct QuadtreeSnapshot {
  std::string file;  // where it was read from, for messages (empty when made in memory)
  double origin_x = 0, origin_y = 0, root_size = 1;
  int roots_x = 1, roots_y = 1;
  std::vector<QuadtreeLeaf> leaves;  // Morton order
  // Per element of the mesh made from this quadtree: the leaf it lies in (for -l).
  std::vector<std::uint32_t> element_leaf;
};

// Version written in the first line; readers accept this version only.
constexpr int kQuadtreeFileVersion = 1;

void write_quadtree_file(const QuadtreeSnapshot& snapshot, const std::string& path);
// Checks the layout and the tree's shape: leaves aligned to their level, inside the root grid,
// in Morton order and not overlapping; element leaves in range.
QuadtreeSnapshot read_quadtree_file(const std::string& path);

// "n_regions K", then per region a min point and a max point (x y z, z ignored) and a level.
std::vector<BlockRefinement> read_block_file(const std::string& path);

// One 0-based element index per line ('#' comments allowed), each below num_elements.
std::vector<std::uint32_t> read_element_list(const std::string& path, std::size_t num_elements);

}  // namespace mixquad
