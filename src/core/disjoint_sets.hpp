// Disjoint sets over 0..n-1 (union-find with path halving): which cells, nodes or edges hang
// together, for the checker's loops and boundary fitting's core components.
#pragma once

#include <cstdint>
#include <numeric>
#include <vector>

namespace mixquad {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  // The representative of x's set.
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace mixquad
