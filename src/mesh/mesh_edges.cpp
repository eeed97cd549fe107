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
    const std::size_t begin = buckets.start[lo], end = buckets.start[lo + 1];
    std::uint64_t* bucket = buckets.entry.data() + begin;  // end - begin entries (maybe none)
    const std::size_t n = end - begin;
    std::sort(bucket, bucket + n);
    auto other = [&](std::size_t k) { return bucket[k] >> 32; };
    // A run of exactly two entries of one other node is an edge two cells share.
    for (std::size_t k = 0; k + 1 < n; ++k)
      if (other(k) == other(k + 1) && (k + 2 == n || other(k + 2) != other(k)) && (k == 0 || other(k - 1) != other(k)))
        out.push_back(SharedEdge{{static_cast<std::uint32_t>(bucket[k]), static_cast<std::uint32_t>(bucket[k + 1])},
                                 {lo, static_cast<std::uint32_t>(other(k))}});
  }
  return out;
}

}  // namespace mixquad
