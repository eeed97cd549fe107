// The output mesh: plain data, flat arrays.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace mixquad {

// cell_leaf of a cell that no single quadtree leaf produced (the boundary band's cells).
constexpr std::uint32_t kNoLeaf = 0xFFFFFFFFu;

enum class CellType : std::uint8_t { Triangle = 3, Quad = 4, Polygon = 5 };

struct Mesh {
  std::vector<double> xy;                  // node i at xy[2i], xy[2i+1]
  std::vector<std::uint32_t> cell_offset;  // cell c uses cell_node[cell_offset[c] .. cell_offset[c+1])
  std::vector<std::uint32_t> cell_node;    // counter-clockwise node lists
  std::vector<std::uint8_t> cell_level;    // quadtree level of the leaf the cell came from
  std::vector<std::uint32_t> cell_leaf;    // index of that leaf in the final quadtree, or kNoLeaf
  // Regions: the faces of the domain the input's loops bound (each outer loop's inside, less the
  // loops in it; an interface separates two). Each cell lies in one; a region's label is its
  // seed's (Triangle's regional attribute), 0 without.
  std::vector<std::uint32_t> cell_region;  // per cell: its region
  std::vector<std::int32_t> region_label{0};  // per region

  Mesh() : cell_offset{0} {}
  std::size_t num_nodes() const { return xy.size() / 2; }
  std::size_t num_cells() const { return cell_offset.size() - 1; }
  std::size_t cell_size(std::size_t c) const { return cell_offset[c + 1] - cell_offset[c]; }
  const std::uint32_t* cell_begin(std::size_t c) const { return cell_node.data() + cell_offset[c]; }
  CellType cell_type(std::size_t c) const {
    const std::size_t n = cell_size(c);
    return n == 3 ? CellType::Triangle : n == 4 ? CellType::Quad : CellType::Polygon;
  }
  std::uint32_t add_node(double x, double y) {
    xy.push_back(x);
    xy.push_back(y);
    return static_cast<std::uint32_t>(num_nodes() - 1);
  }
  // Nodes are given counter-clockwise.
  template <class It>
  void add_cell(It first, It last, std::uint8_t level, std::uint32_t leaf, std::uint32_t region = 0) {
    cell_node.insert(cell_node.end(), first, last);
    cell_offset.push_back(static_cast<std::uint32_t>(cell_node.size()));
    cell_level.push_back(level);
    cell_leaf.push_back(leaf);
    cell_region.push_back(region);
  }
  std::size_t num_regions() const { return region_label.size(); }
  // Whether the regions say anything: a label other than 0. The writers add region data then
  // (a mesh without labels, of one region or several, is written as before regions existed).
  bool has_regions() const {
    for (const std::int32_t label : region_label)
      if (label != 0) return true;
    return false;
  }
  // The labels in increasing order, each once.
  std::vector<std::int32_t> distinct_labels() const {
    std::vector<std::int32_t> labels = region_label;
    std::sort(labels.begin(), labels.end());
    labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
    return labels;
  }
  std::vector<std::int32_t> cell_labels() const {
    std::vector<std::int32_t> labels(num_cells());
    for (std::size_t c = 0; c < labels.size(); ++c) labels[c] = cell_label(c);
    return labels;
  }
  std::int32_t cell_label(std::size_t c) const { return region_label[cell_region[c]]; }
};

}  // namespace mixquad
