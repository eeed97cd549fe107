#include "mesh/mesh_edges.hpp"

#include <algorithm>

namespace mixquad {

MeshEdges mesh_edges(const Mesh& mesh, const std::vector<char>* keep) {
  // Counting sort by the lower node: start[n] .. start[n + 1] hold the edges whose lower node
  // is n, as (other node << 1 | the cell walks lower -> other).
  std::vector<std::uint32_t> start(mesh.num_nodes() + 1, 0);
  auto for_each_edge = [&](auto&& visit) {
    for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
      if (keep && !(*keep)[c]) continue;
      const std::uint32_t* n = mesh.cell_begin(c);
      const std::size_t k = mesh.cell_size(c);
      for (std::size_t i = 0; i < k; ++i) visit(n[i], n[(i + 1) % k]);
    }
  };
  for_each_edge([&](std::uint32_t a, std::uint32_t b) { ++start[std::min(a, b) + 1]; });
  for (std::size_t n = 1; n < start.size(); ++n) start[n] += start[n - 1];
  std::vector<std::uint64_t> entry(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for_each_edge([&](std::uint32_t a, std::uint32_t b) {
    entry[fill[std::min(a, b)]++] = (std::uint64_t{std::max(a, b)} << 1) | (a < b ? 1u : 0u);
  });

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

}  // namespace mixquad
