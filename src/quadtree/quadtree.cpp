#include "quadtree/quadtree.hpp"

#include <algorithm>
#include <cmath>

namespace mixquad {

double Lattice::unit() const { return std::ldexp(root_size, -kMaxDepth); }

double Lattice::largest_coordinate() const {
  return std::max({std::abs(origin_x), std::abs(origin_y), std::abs(origin_x + roots_x * root_size),
                   std::abs(origin_y + roots_y * root_size)});
}

int Lattice::finest_resolvable_level() const {
  const double ulp = std::ldexp(1.0, std::ilogb(std::max(largest_coordinate(), 1e-300)) - 52);
  const int level = static_cast<int>(std::floor(std::log2(root_size / (kMinCellUlps * ulp))));
  return std::clamp(level, 0, kMaxLeafLevel);
}

Box Lattice::box(const Quadrant& q) const {
  const std::uint32_t s = q.side();
  return Box{to_x(q.x), to_y(q.y), to_x(q.x + s), to_y(q.y + s)};
}

Point2 Lattice::center(const Quadrant& q) const {
  const std::uint32_t h = q.side() >> 1;
  return Point2{to_x(q.x + h), to_y(q.y + h)};
}

Lattice Lattice::covering(double xmin, double ymin, double xmax, double ymax) {
  const double w = xmax - xmin;
  const double h = ymax - ymin;
  const double longer = std::max(w, h);
  double side = kReferenceRootFactor * std::min(w, h);
  if (!(side > 0.0)) side = longer;
  int exponent = 0;
  std::frexp(side, &exponent);  // side in [2^(e-1), 2^e)
  Lattice l;
  l.root_size = std::ldexp(1.0, exponent - 1);
  // One root of the axis's budget is kept for the margin the origin snap may add below.
  while (std::ceil(longer / l.root_size) > kMaxRootsPerAxis - 1) l.root_size *= 2;
  l.roots_x = std::max(1, static_cast<int>(std::ceil(w / l.root_size)));
  l.roots_y = std::max(1, static_cast<int>(std::ceil(h / l.root_size)));
  // Centre the grid, then snap the origin down to a multiple of the lattice unit so every
  // lattice point is origin + integer * unit with few rounding steps. Far from the origin the
  // unit may be below the coordinates' ulp: then snap to twice the ulp of the largest
  // coordinate (a power of two), so that the lattice points of every level down to
  // finest_resolvable_level are exact. The snap can move the grid by up to one step, so keep
  // a step of margin on the far side.
  const double cx = 0.5 * (xmin + xmax) - 0.5 * l.roots_x * l.root_size;
  const double cy = 0.5 * (ymin + ymax) - 0.5 * l.roots_y * l.root_size;
  const double reach = std::max({std::abs(cx), std::abs(cy), std::abs(cx) + (l.roots_x + 1) * l.root_size,
                                 std::abs(cy) + (l.roots_y + 1) * l.root_size});
  int reach_exponent = 0;
  std::frexp(reach, &reach_exponent);  // reach < 2^reach_exponent
  const double step = std::max(l.unit(), std::ldexp(1.0, reach_exponent - 52));
  l.origin_x = std::floor(cx / step) * step;
  l.origin_y = std::floor(cy / step) * step;
  if (l.origin_x + l.roots_x * l.root_size < xmax) ++l.roots_x;
  if (l.origin_y + l.roots_y * l.root_size < ymax) ++l.roots_y;
  return l;
}

std::int64_t Quadtree::find_leaf(std::int64_t px, std::int64_t py) const {
  if (px < 0 || py < 0 || px > 0xFFFFFFFFll || py > 0xFFFFFFFFll) return -1;
  const auto ux = static_cast<std::uint32_t>(px);
  const auto uy = static_cast<std::uint32_t>(py);
  const std::uint64_t key = morton_key(ux, uy);
  // The leaf containing p is the last leaf whose corner key is <= key(p).
  const auto it = std::upper_bound(keys.begin(), keys.end(), key);
  if (it == keys.begin()) return -1;
  const std::int64_t i = it - keys.begin() - 1;
  return leaves[i].contains(ux, uy) ? i : -1;
}

std::int64_t Quadtree::find_leaf_near(std::size_t hint, std::int64_t px, std::int64_t py) const {
  if (px < 0 || py < 0 || px > 0xFFFFFFFFll || py > 0xFFFFFFFFll || keys.empty()) return -1;
  const auto ux = static_cast<std::uint32_t>(px);
  const auto uy = static_cast<std::uint32_t>(py);
  const std::uint64_t key = morton_key(ux, uy);
  // Bracket the last leaf whose corner key is <= key between lo (<= key) and hi (> key, or
  // the end) by doubling steps from the hint, then search the bracket.
  const std::size_t n = keys.size();
  std::size_t lo = 0, hi = n, step = 1;
  if (keys[hint] <= key) {
    lo = hint;
    for (; lo + step < n && keys[lo + step] <= key; step *= 2) lo += step;
    hi = std::min(n, lo + step);
  } else {
    hi = hint;
    for (; hi >= step && keys[hi - step] > key; step *= 2) hi -= step;
    if (hi < step && keys[0] > key) return -1;
    lo = hi < step ? 0 : hi - step;
  }
  const auto it = std::upper_bound(keys.begin() + static_cast<std::ptrdiff_t>(lo), keys.begin() + static_cast<std::ptrdiff_t>(hi), key);
  const std::int64_t i = it - keys.begin() - 1;
  return leaves[i].contains(ux, uy) ? i : -1;
}

LeafLocator::LeafLocator(const Quadtree& tree) : tree_(tree) {
  const std::vector<std::uint64_t>& keys = tree.keys;
  if (keys.empty()) return;
  base_ = keys.front();
  const std::uint64_t range = keys.back() - base_;
  // Bucket width 2^shift_: the smallest that gives no more buckets than leaves.
  while ((range >> shift_) >= keys.size()) ++shift_;
  const std::size_t buckets = static_cast<std::size_t>(range >> shift_) + 1;
  first_.resize(buckets + 1);
  std::size_t j = 0;
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::uint64_t start = base_ + (static_cast<std::uint64_t>(b) << shift_);
    while (j < keys.size() && keys[j] < start) ++j;
    first_[b] = static_cast<std::uint32_t>(j);
  }
  first_[buckets] = static_cast<std::uint32_t>(keys.size());
}

std::int64_t LeafLocator::find_leaf(std::size_t hint, std::int64_t px, std::int64_t py) const {
  if (px < 0 || py < 0 || px > 0xFFFFFFFFll || py > 0xFFFFFFFFll || first_.empty()) return -1;
  const auto ux = static_cast<std::uint32_t>(px);
  const auto uy = static_cast<std::uint32_t>(py);
  const std::uint64_t key = morton_key(ux, uy);
  if (key < base_) return -1;
  const std::uint64_t* keys = tree_.keys.data();
  const std::size_t n = tree_.keys.size();
  constexpr std::size_t kNear = 8;
  // The last key <= key lies in [lo, hi): beside the hint when the keys there bracket it,
  // else in its bucket (bucket b's keys are keys[first_[b] .. first_[b + 1]); beyond the last
  // leaf's key, the last bucket).
  std::size_t lo, hi;
  if (keys[hint] <= key && (hint + kNear >= n || keys[hint + kNear] > key)) {
    lo = hint;
    hi = std::min(n, hint + kNear);
  } else if (keys[hint] > key && hint >= kNear && keys[hint - kNear] <= key) {
    lo = hint - kNear;
    hi = hint;
  } else {
    const std::size_t b = std::min(static_cast<std::size_t>((key - base_) >> shift_), first_.size() - 2);
    lo = first_[b];
    hi = first_[b + 1];
  }
  const std::int64_t i = std::upper_bound(keys + lo, keys + hi, key) - keys - 1;
  return i >= 0 && tree_.leaves[i].contains(ux, uy) ? i : -1;
}

int Quadtree::max_level() const {
  int m = 0;
  for (const Quadrant& q : leaves) m = std::max(m, int{q.level});
  return m;
}

int Quadtree::min_level() const {
  int m = kMaxLeafLevel;
  for (const Quadrant& q : leaves) m = std::min(m, int{q.level});
  return m;
}

void Quadtree::push(const Quadrant& q, const std::uint32_t* segs_begin, const std::uint32_t* segs_end) {
  leaves.push_back(q);
  keys.push_back(morton_key(q.x, q.y));
  seg_id.insert(seg_id.end(), segs_begin, segs_end);
  seg_offset.push_back(static_cast<std::uint32_t>(seg_id.size()));
}

}  // namespace mixquad
