// The linear quadtree: leaves on an integer lattice, kept in Morton order.
//
// Lattice: the root squares form a grid of roots_x x roots_y squares of side root_size; a
// lattice unit is root_size / 2^kMaxDepth. A quadrant of level l has side 2^(kMaxDepth-l)
// units and its lower-left corner at a multiple of that side. Node identity is exact: two
// corners are the same node iff their lattice coordinates are equal.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/box.hpp"
#include "core/lattice.hpp"
#include "mixquad/input.hpp"

namespace mixquad {


enum class Location : std::uint8_t { Outside = 0, Inside = 1, Crossing = 2 };

struct Quadrant {
  std::uint32_t x = 0;  // lower-left corner, lattice units
  std::uint32_t y = 0;
  std::uint8_t level = 0;
  Location location = Location::Inside;

  std::uint32_t side() const { return std::uint32_t{1} << (kMaxDepth - level); }
  // Children in Morton order: lower-left, lower-right, upper-left, upper-right.
  Quadrant child(int k) const {
    const std::uint32_t h = side() >> 1;
    return Quadrant{x + ((k & 1) ? h : 0), y + ((k & 2) ? h : 0),
                    static_cast<std::uint8_t>(level + 1), location};
  }
  bool contains(std::uint32_t px, std::uint32_t py) const {
    return px - x < side() && py - y < side();  // unsigned wrap makes px < x fail too
  }
};



// mesher_roi's roots are squares of this many times the domain box's shorter extent.
constexpr double kReferenceRootFactor = 1.01;

// Maps lattice coordinates to the plane.
struct Lattice {
  double origin_x = 0.0;
  double origin_y = 0.0;
  double root_size = 1.0;
  int roots_x = 1;
  int roots_y = 1;

  double unit() const;
  double to_x(std::uint32_t lx) const { return origin_x + lx * unit(); }
  double to_y(std::uint32_t ly) const { return origin_y + ly * unit(); }
  Box box(const Quadrant& q) const;
  Point2 center(const Quadrant& q) const;
  // Root squares covering the box [xmin,xmax]x[ymin,ymax], the grid centred on the box. The
  // reference program (mesher_roi) has roots of side kReferenceRootFactor x the shorter
  // extent, and its level L means cells of that side / 2^L. Ours are the largest power of two
  // not above that side (every lattice point stays an exact double), so that level L never
  // means coarser cells than the reference's, and at most twice finer; larger only when the
  // longer extent would need more than kMaxRootsPerAxis - 1 roots.
  static Lattice covering(double xmin, double ymin, double xmax, double ymax);
  // The deepest level whose cells are at least kMinCellUlps ulps of the lattice's largest
  // coordinate wide (0 at least, kMaxLeafLevel at most). Deeper, lattice points stop being
  // exact doubles and the points constructed in a cell (projections, band points) round to
  // neighbouring doubles: a shape a few thousand ulps wide far from the origin is meshed no
  // finer than this.
  int finest_resolvable_level() const;
  // The magnitude of the largest coordinate of the lattice's extent.
  double largest_coordinate() const;
};

// A cell of finest_resolvable_level is at least this many ulps wide.
constexpr double kMinCellUlps = 1024;

// Leaves in Morton order; for Crossing leaves the boundary segments that cross the open
// quadrant are kept (CSR), so children only test their parent's segments.
struct Quadtree {
  Lattice lattice;
  std::vector<Quadrant> leaves;
  std::vector<std::uint64_t> keys;           // Morton key of each leaf's corner (sorted)
  std::vector<std::uint32_t> seg_offset{0};  // leaf i: seg_id[seg_offset[i] .. seg_offset[i+1])
  std::vector<std::uint32_t> seg_id;

  std::size_t size() const { return leaves.size(); }
  // Index of the leaf containing lattice point (px, py), or -1 when no leaf does (outside the
  // root grid or in a removed quadrant).
  std::int64_t find_leaf(std::int64_t px, std::int64_t py) const;
  // The same, searching outwards from leaf `hint` (galloping): a neighbour of the hint lies a
  // few leaves away in Morton order on average, so this costs O(log distance), not O(log n).
  std::int64_t find_leaf_near(std::size_t hint, std::int64_t px, std::int64_t py) const;
  // The lattice unit cell p lies in (its lower-left lattice point; p on a lattice line belongs
  // to the cell above or to the right), as signed coordinates: points outside the grid give
  // coordinates find_leaf rejects.
  void lattice_cell_of(const Point2& p, std::int64_t& lx, std::int64_t& ly) const {
    const double u = lattice.unit();
    lx = static_cast<std::int64_t>(std::floor((p.x - lattice.origin_x) / u));
    ly = static_cast<std::int64_t>(std::floor((p.y - lattice.origin_y) / u));
  }
  // Index of the leaf holding point p (see lattice_cell_of), or -1.
  std::int64_t leaf_at(const Point2& p) const {
    std::int64_t lx, ly;
    lattice_cell_of(p, lx, ly);
    return find_leaf(lx, ly);
  }
  int max_level() const;
  int min_level() const;  // kMaxLeafLevel for an empty tree
  void reserve(std::size_t n) {
    leaves.reserve(n);
    keys.reserve(n);
    seg_offset.reserve(n + 1);
  }
  // Appends a leaf with its segment list.
  void push(const Quadrant& q, const std::uint32_t* segs_begin, const std::uint32_t* segs_end);
};

// Finds leaves in a tree that no longer changes, in about constant time: the range of the
// leaves' keys is cut into about as many buckets of equal width as there are leaves, and a
// lookup searches its own bucket's leaves only. Conform looks up every leaf's neighbours and
// foreign nodes, some of them far away in Morton order (across a large quadrant's edge), where
// galloping from a hint costs two binary searches over the distance.
class LeafLocator {
 public:
  explicit LeafLocator(const Quadtree& tree);
  // As Quadtree::find_leaf; the leaf is first looked for among the few beside leaf `hint`,
  // whose keys are in cache.
  std::int64_t find_leaf(std::size_t hint, std::int64_t px, std::int64_t py) const;

 private:
  const Quadtree& tree_;
  std::uint64_t base_ = 0;  // the first leaf's key: bucket b starts at base_ + (b << shift_)
  int shift_ = 0;
  std::vector<std::uint32_t> first_;  // per bucket and one past: the number of keys before it
};

}  // namespace mixquad
