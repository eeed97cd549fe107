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

// The boundary segments a leaf's list holds (those crossing it, or touching it when it is
// inside), sorted.
struct LeafSegments {
  const std::uint32_t* first = nullptr;
  const std::uint32_t* last = nullptr;
  bool empty() const { return first == last; }
};

class LevelRequest {
 public:
  virtual ~LevelRequest() = default;
  // The level the request wants for leaf q with its segments (0 or q's own level or less: none).
  virtual int level_for(const Lattice& lattice, const Quadrant& q, LeafSegments segments) const = 0;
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

// Leaves meeting a region with a size bound (its seed's maximum area A) are split until they
// are at most sqrt(A) wide, so that their quads are at most A large; none when no region has
// a bound.
std::unique_ptr<LevelRequest> make_region_size_request(const Geometry& geometry);

// Every request the options ask for (shapes built with the options' kernel).
std::vector<std::unique_ptr<LevelRequest>> level_requests_from(const Options& options);

}  // namespace mixquad
