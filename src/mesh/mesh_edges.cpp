#include "mesh/mesh_edges.hpp"

#include <algorithm>
#include <memory>

namespace mixquad {

namespace {

// The edges of the kept cells bucketed by their lower node (a counting sort): bucket n is
// entry[start[n] .. start[n + 1]), one entry per cell edge, encode(cell, lower node, other
// node) each.
template <class Entry>
struct EdgeBuckets {
  std::vector<std::uint32_t> start;
  std::unique_ptr<Entry[]> entry;  // not zeroed first: every entry is written once
};

template <class Entry, class Encode>
EdgeBuckets<Entry> bucket_edges(const Mesh& mesh, const std::vector<char>* keep, Encode encode) {
  EdgeBuckets<Entry> buckets;
  buckets.start.assign(mesh.num_nodes() + 1, 0);
  auto for_each_edge = [&](auto&& visit) {
    for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
      if (keep && !(*keep)[c]) continue;
      const std::uint32_t* n = mesh.cell_begin(c);
      const std::size_t k = mesh.cell_size(c);
      const auto cell = static_cast<std::uint32_t>(c);
      if (k == 4) {  // most cells: straight code
        visit(cell, n[3], n[0]), visit(cell, n[0], n[1]), visit(cell, n[1], n[2]), visit(cell, n[2], n[3]);
        continue;
      }
      for (std::size_t prev = k - 1, i = 0; i < k; prev = i++) visit(cell, n[prev], n[i]);
    }
  };
  // Counted into start[n + 1] and summed, start[n + 1] is where bucket n ends; each entry is
  // then put at --start[lower + 1], which leaves start[n] where bucket n begins.
  std::vector<std::uint32_t>& start = buckets.start;
  for_each_edge([&](std::uint32_t, std::uint32_t a, std::uint32_t b) { ++start[std::min(a, b) + 1]; });
  for (std::size_t n = 1; n < start.size(); ++n) start[n] += start[n - 1];
  const std::uint32_t entries = start.back();
  buckets.entry.reset(new Entry[entries]);
  for_each_edge([&](std::uint32_t c, std::uint32_t a, std::uint32_t b) {
    buckets.entry[--start[std::min(a, b) + 1]] = encode(c, a, b);
  });
  // Bucket n went to start[n + 1]; shifting down by one puts it at start[n] again.
  std::copy(start.begin() + 1, start.end(), start.begin());
  start.back() = entries;
  return buckets;
}

// Sorts a bucket: by insertion where it holds a handful of entries, as most do (std::sort's
// call and set-up cost more than the sort there).
template <class Entry>
void sort_bucket(Entry* first, Entry* last) {
  if (last - first > 16) return std::sort(first, last);
  for (Entry* i = first + (first != last); i < last; ++i) {
    const Entry v = *i;
    Entry* j = i;
    for (; j != first && *(j - 1) > v; --j) *j = *(j - 1);
    *j = v;
  }
}

// Whether a bucket of two or four entries is one or two interior edges (each walked once either
// way), which most buckets of a quad mesh are: sorted by a branchless network, a pair is one
// edge's two directions where its second entry is its first plus one, its first even. A bucket
// this does not settle is sorted again and walked in full.
template <class Entry>
bool interior_pairs(Entry* first, Entry* last) {
  auto exchange = [](Entry& a, Entry& b) {
    const Entry low = std::min(a, b), high = std::max(a, b);
    a = low, b = high;
  };
  auto pair_is_edge = [](const Entry* p) { return (p[0] & 1) == 0 && p[1] == p[0] + 1; };
  if (last - first == 2) {
    exchange(first[0], first[1]);
    return pair_is_edge(first);
  }
  if (last - first != 4) return false;
  exchange(first[0], first[1]);
  exchange(first[2], first[3]);
  exchange(first[0], first[2]);
  exchange(first[1], first[3]);
  exchange(first[1], first[2]);
  return pair_is_edge(first) && pair_is_edge(first + 2);  // sorted, the two are different edges
}

// mesh_edges with entries of type Entry, each (other node - lower node) << 1 | (the cell walks
// lower -> other): the order of the other node, and half the memory in 32 bits.
template <class Entry>
MeshEdges edges_with(const Mesh& mesh, const std::vector<char>* keep) {
  EdgeBuckets<Entry> buckets = bucket_edges<Entry>(mesh, keep, [](std::uint32_t, std::uint32_t a, std::uint32_t b) {
    return static_cast<Entry>((Entry{std::max(a, b) - std::min(a, b)} << 1) | (a < b ? 1u : 0u));
  });
  const std::vector<std::uint32_t>& start = buckets.start;
  Entry* entry = buckets.entry.get();
  MeshEdges out;
  for (std::uint32_t lo = 0; lo + 1 < start.size(); ++lo) {
    Entry* first = entry + start[lo];
    Entry* last = entry + start[lo + 1];
    if (interior_pairs(first, last)) continue;
    sort_bucket(first, last);
    for (Entry* e = first; e != last;) {
      Entry* group = e;
      while (e != last && (*e >> 1) == (*group >> 1)) ++e;
      const std::ptrdiff_t uses = e - group;
      const auto hi = static_cast<std::uint32_t>(lo + (*group >> 1));
      if (uses > 2 || (uses == 2 && (group[0] & 1) == (group[1] & 1))) ++out.bad;
      if (uses == 1) out.boundary.push_back((*group & 1) ? std::array<std::uint32_t, 2>{lo, hi}
                                                         : std::array<std::uint32_t, 2>{hi, lo});
    }
  }
  return out;
}

}  // namespace

MeshEdges mesh_edges(const Mesh& mesh, const std::vector<char>* keep) {
  // A node difference and a direction bit fit 32 bits while the nodes number under 2^31.
  return mesh.num_nodes() < (std::size_t{1} << 31) ? edges_with<std::uint32_t>(mesh, keep)
                                                   : edges_with<std::uint64_t>(mesh, keep);
}

std::vector<SharedEdge> shared_edges(const Mesh& mesh, const std::vector<char>* keep) {
  // Each entry is (other node << 32 | cell).
  EdgeBuckets<std::uint64_t> buckets = bucket_edges<std::uint64_t>(mesh, keep, [](std::uint32_t c, std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t{std::max(a, b)} << 32) | c;
  });
  std::vector<SharedEdge> out;
  for (std::uint32_t lo = 0; lo + 1 < buckets.start.size(); ++lo) {
    const std::size_t begin = buckets.start[lo], end = buckets.start[lo + 1];
    std::uint64_t* bucket = buckets.entry.get() + begin;  // end - begin entries (maybe none)
    const std::size_t n = end - begin;
    sort_bucket(bucket, bucket + n);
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
