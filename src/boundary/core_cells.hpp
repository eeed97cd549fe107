// The core: the conforming mesh's cells that stay as they are (inside the domain, not crossed
// by the boundary, their nodes a margin away from it or exactly on it), and the lookups of
// cells and cell sizes around a point that the band's construction needs.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "conform/conform.hpp"
#include "geometry/geometry.hpp"
#include "quadtree/quadtree.hpp"

namespace mixquad {

constexpr std::uint32_t kNoPoint = std::numeric_limits<std::uint32_t>::max();

enum class NodeStatus : std::uint8_t { Inside, Outside, OnBoundary };

struct NodeInfo {
  NodeStatus status = NodeStatus::Inside;
  // To the boundary; infinite where the node is known to be far.
  double distance = std::numeric_limits<double>::infinity();
  ClosestPoint nearest;  // valid when distance is finite
};

// What boundary fitting knows of each node of the conforming mesh. Most nodes are far inside
// (the default NodeInfo) and share one entry; those near the boundary or beside removed
// quadrants have one of their own: four bytes a node, not a NodeInfo.
class NodeInfos {
 public:
  explicit NodeInfos(std::size_t nodes) : slot_(nodes, kShared) {}
  std::size_t size() const { return slot_.size(); }
  const NodeInfo& operator[](std::uint32_t n) const { return slot_[n] == kShared ? far_ : own_[slot_[n]]; }
  // Node n's own entry, made (far inside) if it had none.
  NodeInfo& own(std::uint32_t n) {
    if (slot_[n] == kShared) {
      slot_[n] = static_cast<std::uint32_t>(own_.size());
      own_.emplace_back();
    }
    return own_[slot_[n]];
  }

 private:
  static constexpr std::uint32_t kShared = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> slot_;
  std::vector<NodeInfo> own_;
  NodeInfo far_;
};

inline Point2 node_point(const Mesh& m, std::uint32_t n) { return Point2{m.xy[2 * n], m.xy[2 * n + 1]}; }

// The side of a leaf's square.
double leaf_side(const Quadtree& tree, std::uint32_t leaf);

// The side of the smallest leaf around p (p lies on the closure of at least one leaf).
double local_cell_size(const Quadtree& tree, const Point2& p);

// Where each node of the conforming mesh stands: a node whose four surrounding lattice cells
// lie in leaves the boundary does not cross is inside, at least half a cell from the boundary
// (balanced neighbours are at least half as large); every other node is located exactly.
NodeInfos classify_nodes(const ConformingMesh& cm, const Quadtree& tree, const Geometry& g);

// Per cell: whether it belongs to the core. Its nodes keep margin x its cell size from the
// boundary or lie on it, and those on it no nearer than snap x its cell size to an input vertex
// they are not.
std::vector<char> core_cells(const Mesh& m, const Quadtree& tree, const Geometry& g, const NodeInfos& nodes,
                             double margin, double snap);

// The core cell containing p, or kNoPoint.
std::uint32_t core_cell_at(const Mesh& m, const Quadtree& tree, const std::vector<char>& core, const Point2& p);

}  // namespace mixquad
