// Refinement requests beyond -a and -s: block regions (-b), region and drawing shapes (-r,
// -w), a size field (--size-at, --grading, --max-size) and listed leaves (-l). Each says
// which level it wants for a leaf; refinement takes the highest of all.
#pragma once

#include <memory>
#include <vector>

#include "geometry/geometry.hpp"
#include "mixquad/options.hpp"
#include "quadtree/quadtree.hpp"

namespace mixquad {

class LevelRequest {
 public:
  virtual ~LevelRequest() = default;
  // The level the request wants for leaf q (0 or q's own level or less: none).
  virtual int level_for(const Lattice& lattice, const Quadrant& q) const = 0;
};

// Leaves meeting a block (closed boxes) get the block's level.
std::unique_ptr<LevelRequest> make_block_request(std::vector<BlockRefinement> blocks);
// Leaves meeting the shape get `level`.
std::unique_ptr<LevelRequest> make_shape_request(std::unique_ptr<RefinementShape> shape, int level);
// Leaves wider than the size field allows anywhere in them are split: near a point p_i the
// field is size_i, growing as size_i + grading * distance; max_size (if > 0) bounds it all.
std::unique_ptr<LevelRequest> make_size_request(std::vector<SizePoint> points, double grading, double max_size);
// Exactly these leaves (matched by corner and level) are split once.
std::unique_ptr<LevelRequest> make_leaf_split_request(std::vector<Quadrant> leaves);

// Every request the options ask for (shapes built with the options' kernel).
std::vector<std::unique_ptr<LevelRequest>> level_requests_from(const Options& options);

}  // namespace mixquad
