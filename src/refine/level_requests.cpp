#include "refine/level_requests.hpp"

#include <algorithm>
#include <cmath>

namespace mixquad {
namespace {

bool boxes_meet(const Box& a, const BlockRefinement& b) {
  return a.xmin <= b.xmax && b.xmin <= a.xmax && a.ymin <= b.ymax && b.ymin <= a.ymax;
}

class BlockRequest final : public LevelRequest {
 public:
  explicit BlockRequest(std::vector<BlockRefinement> blocks) : blocks_(std::move(blocks)) {}
  int level_for(const Lattice& lattice, const Quadrant& q, LeafSegments) const override {
    const Box box = lattice.box(q);
    int level = 0;
    for (const BlockRefinement& b : blocks_)
      if (b.level > level && boxes_meet(box, b)) level = b.level;
    return level;
  }

 private:
  std::vector<BlockRefinement> blocks_;
};

class ShapeRequest final : public LevelRequest {
 public:
  ShapeRequest(std::unique_ptr<RefinementShape> shape, int level) : shape_(std::move(shape)), level_(level) {}
  int level_for(const Lattice& lattice, const Quadrant& q, LeafSegments) const override {
    return level_ > q.level && shape_->meets_box(lattice.box(q)) ? level_ : 0;
  }

 private:
  std::unique_ptr<RefinementShape> shape_;
  int level_;
};

double distance_to_box(const SizePoint& p, const Box& b) {
  const double dx = std::max({b.xmin - p.x, 0.0, p.x - b.xmax});
  const double dy = std::max({b.ymin - p.y, 0.0, p.y - b.ymax});
  return std::hypot(dx, dy);
}

// The shallowest level whose side is at most `allowed`, if q is wider (0 otherwise), never
// beyond what -a and -s may ask.
int level_to_fit(const Lattice& lattice, const Quadrant& q, double allowed) {
  if (std::ldexp(lattice.root_size, -q.level) <= allowed) return 0;
  const int level = static_cast<int>(std::ceil(std::log2(lattice.root_size / allowed)));
  return std::min(std::max(level, q.level + 1), kMaxRequestedLevel);
}

class SizeRequest final : public LevelRequest {
 public:
  SizeRequest(std::vector<SizePoint> points, double grading, double max_size)
      : points_(std::move(points)), grading_(grading), max_size_(max_size) {}
  int level_for(const Lattice& lattice, const Quadrant& q, LeafSegments) const override {
    const Box box = lattice.box(q);
    double allowed = max_size_ > 0 ? max_size_ : HUGE_VAL;
    for (const SizePoint& p : points_) allowed = std::min(allowed, p.size + grading_ * distance_to_box(p, box));
    return level_to_fit(lattice, q, allowed);
  }

 private:
  std::vector<SizePoint> points_;
  double grading_;
  double max_size_;
};

class RegionSizeRequest final : public LevelRequest {
 public:
  explicit RegionSizeRequest(const Geometry& geometry) : geometry_(geometry) {
    for (const Region& r : geometry.boundary().regions) {
      side_.push_back(r.max_area > 0 ? std::sqrt(r.max_area) : HUGE_VAL);
      smallest_ = std::min(smallest_, side_.back());
    }
  }
  bool any() const { return std::isfinite(smallest_); }
  int level_for(const Lattice& lattice, const Quadrant& q, LeafSegments segments) const override {
    if (std::ldexp(lattice.root_size, -q.level) <= smallest_) return 0;
    // A leaf its segments cross or touch meets the regions on their two sides; one they miss
    // lies in one region.
    const Boundary& b = geometry_.boundary();
    double allowed = HUGE_VAL;
    auto meet = [&](std::int32_t region) {
      if (region != kNoRegion) allowed = std::min(allowed, side_[region]);
    };
    if (segments.empty()) meet(geometry_.region_at(lattice.center(q)));
    for (const std::uint32_t* s = segments.first; s != segments.last; ++s) {
      meet(b.left_region[b.loop[*s]]);
      meet(b.right_region[b.loop[*s]]);
    }
    return level_to_fit(lattice, q, allowed);
  }

 private:
  const Geometry& geometry_;
  std::vector<double> side_;  // per region: the widest leaf allowed
  double smallest_ = HUGE_VAL;
};

class LeafSplitRequest final : public LevelRequest {
 public:
  explicit LeafSplitRequest(std::vector<Quadrant> leaves) {
    for (const Quadrant& q : leaves) keys_.push_back({morton_key(q.x, q.y), q.level});
    std::sort(keys_.begin(), keys_.end());
  }
  int level_for(const Lattice&, const Quadrant& q, LeafSegments) const override {
    return std::binary_search(keys_.begin(), keys_.end(), std::pair{morton_key(q.x, q.y), q.level}) ? q.level + 1 : 0;
  }

 private:
  std::vector<std::pair<std::uint64_t, std::uint8_t>> keys_;
};

}  // namespace

std::unique_ptr<LevelRequest> make_block_request(std::vector<BlockRefinement> blocks) {
  return std::make_unique<BlockRequest>(std::move(blocks));
}
std::unique_ptr<LevelRequest> make_shape_request(std::unique_ptr<RefinementShape> shape, int level) {
  return std::make_unique<ShapeRequest>(std::move(shape), level);
}
std::unique_ptr<LevelRequest> make_size_request(std::vector<SizePoint> points, double grading, double max_size) {
  return std::make_unique<SizeRequest>(std::move(points), grading, max_size);
}
std::unique_ptr<LevelRequest> make_leaf_split_request(std::vector<Quadrant> leaves) {
  return std::make_unique<LeafSplitRequest>(std::move(leaves));
}

std::unique_ptr<LevelRequest> make_region_size_request(const Geometry& geometry) {
  auto request = std::make_unique<RegionSizeRequest>(geometry);
  if (!request->any()) return nullptr;
  return request;
}

std::vector<std::unique_ptr<LevelRequest>> level_requests_from(const Options& options) {
  std::vector<std::unique_ptr<LevelRequest>> requests;
  if (!options.blocks.empty()) requests.push_back(make_block_request(options.blocks));
  for (const ShapeRefinement& r : options.regions)
    requests.push_back(make_shape_request(make_region_shape(r.shape, options.kernel), r.level));
  for (const ShapeRefinement& w : options.drawings)
    requests.push_back(make_shape_request(make_drawing_shape(w.shape, options.kernel), w.level));
  if (!options.size_points.empty() || options.max_size > 0)
    requests.push_back(make_size_request(options.size_points, options.grading, options.max_size));
  return requests;
}

}  // namespace mixquad
