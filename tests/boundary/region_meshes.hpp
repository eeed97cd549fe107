// Helpers of the multi-region tests (test_regions.cpp, test_junctions.cpp): a domain meshed at
// -s/-a levels, and cell areas per region label.
#pragma once

#include <cstdint>
#include <map>

#include "mixquad/mixquad.hpp"
#include "mixquad/quality.hpp"

namespace mixquad::test {

inline MeshResult mesh_of(const Domain& domain, int surface, int all = 0) {
  Options options;
  options.surface_level = surface;
  options.all_level = all;
  return generate_mesh(domain, options);
}

// Cell areas summed per region label.
inline std::map<std::int32_t, double> area_by_label(const Mesh& m) {
  std::map<std::int32_t, double> area;
  for (std::size_t c = 0; c < m.num_cells(); ++c) area[m.cell_label(c)] += cell_signed_area(m, c);
  return area;
}

}  // namespace mixquad::test
