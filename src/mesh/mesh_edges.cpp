#include "mesh/mesh_edges.hpp"

#include <algorithm>

namespace mixquad {

namespace {

// The edges of the kept cells bucketed by their lower node (a counting sort): bucket n is
// entry[start[n] .. start[n + 1]), one entry per cell edge, encode(cell, lower node, other
// node) each.
struct EdgeBuckets {
  std::vector<std::uint32_t> start;
  std::vector<std::uint64_t> entry;
};

template <class Encode>
EdgeBuckets bucket_edges(const Mesh& mesh, const std::vector<char>* keep, Encode encode) {
  EdgeBuckets buckets;
  buckets.start.assign(mesh.num_nodes() + 1, 0);
  auto for_each_edge = [&](auto&& visit) {
    for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
      if (keep && !(*keep)[c]) continue;
      const std::uint32_t* n = mesh.cell_begin(c);
      const std::size_t k = mesh.cell_size(c);
      for (std::size_t i = 0; i < k; ++i) visit(static_cast<std::uint32_t>(c), n[i], n[(i + 1) % k]);
    }
  };
  std::vector<std::uint32_t>& start = buckets.start;
  for_each_edge([&](std::uint32_t, std::uint32_t a, std::uint32_t b) { ++start[std::min(a, b) + 1]; });
  for (std::size_t n = 1; n < start.size(); ++n) start[n] += start[n - 1];
  buckets.entry.resize(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for_each_edge([&](std::uint32_t c, std::uint32_t a, std::uint32_t b) {
    buckets.entry[fill[std::min(a, b)]++] = encode(c, a, b);
  });
  return buckets;
}

}  // namespace

MeshEdges mesh_edges(const Mesh& mesh, const std::vector<char>* keep) {
  // Each entry is (other node << 1 | the cell walks lower -> other).
  EdgeBuckets buckets = bucket_edges(mesh, keep, [](std::uint32_t, std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t{std::max(a, b)} << 1) | (a < b ? 1u : 0u);
  });
  const std::vector<std::uint32_t>& start = buckets.start;
  std::vector<std::uint64_t>& entry = buckets.entry;
  MeshEdges out;
  for (std::uint32_t lo = 0; lo + 1 < start.size(); ++lo) {
    std::uint64_t* first = entry.data() + start[lo];
    std::uint64_t* last = entry.data() + start[lo + 1];
    std::sort(first, last);
    for (std::uint64_t* e = first; e != last;) {
      std::uint64_t* group = e;
      while (e != last && (*e >> 1) == (*group >> 1)) ++e;
      const std::ptrdiff_t uses = e - group;
      const auto hi = static_cast<std::uint32_t>(*group >> 1);
      if (uses > 2 || (uses == 2 && (group[0] & 1) == (group[1] & 1))) ++out.bad;
      if (uses == 1) out.boundary.push_back((*group & 1) ? std::array<std::uint32_t, 2>{lo, hi}
                                                         : std::array<std::uint32_t, 2>{hi, lo});
    }
  }
  return out;
}

std::vector<SharedEdge> shared_edges(const Mesh& mesh, const std::vector<char>* keep) {
  // Each entry is (other node << 32 | cell).
  EdgeBuckets buckets = bucket_edges(mesh, keep, [](std::uint32_t c, std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t{std::max(a, b)} << 32) | c;
  });
  std::vector<SharedEdge> out;
  for (std::uint32_t lo = 0; lo + 1 < buckets.start.size(); ++lo) {
    std::uint64_t* first = buckets.entry.data() + buckets.start[lo];
    std::uint64_t* last = buckets.entry.data() + buckets.start[lo + 1];
    std::sort(first, last);
    for (std::uint64_t* e = first; e + 1 < last; ++e)
      if ((e[0] >> 32) == (e[1] >> 32) && (e + 2 == last || (e[2] >> 32) != (e[0] >> 32)) &&
          (e == first || (e[-1] >> 32) != (e[0] >> 32)))
        out.push_back(SharedEdge{{static_cast<std::uint32_t>(e[0]), static_cast<std::uint32_t>(e[1])},
                                 {lo, static_cast<std::uint32_t>(e[0] >> 32)}});
  }
  return out;
}

}  // namespace mixquad
