#include "geometry/constrained_triangulation.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <limits>

namespace mixquad {

namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
// Vertices the triangulation creates itself (where constraints overlap) keep kNone.
struct VertexIndex {
  std::uint32_t value = kNone;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexIndex, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, CGAL::Triangulation_face_base_with_info_2<std::uint32_t, K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// Flood fill over edges that are not constrained.
std::uint32_t label_regions(Cdt& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = kNone;
  std::uint32_t regions = 0;
  std::vector<Cdt::Face_handle> stack;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info() != kNone) continue;
    f->info() = regions;
    stack.push_back(f);
    while (!stack.empty()) {
      const Cdt::Face_handle g = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle n = g->neighbor(i);
        if (g->is_constrained(i) || cdt.is_infinite(n) || n->info() != kNone) continue;
        n->info() = regions;
        stack.push_back(n);
      }
    }
    ++regions;
  }
  return regions;
}

}  // namespace

TriangulationResult constrained_triangulation(const std::vector<TriangulationPoint>& points,
                                              const std::vector<std::array<std::uint32_t, 2>>& constraints) {
  Cdt cdt;
  std::vector<K::Point_2> exact;
  exact.reserve(points.size());
  for (const TriangulationPoint& p : points)
    exact.push_back(p.a == kNone ? K::Point_2(p.xy.x, p.xy.y) : exact[p.a] + (exact[p.b] - exact[p.a]) * K::FT(p.t));
  std::vector<Cdt::Vertex_handle> handle(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].used) continue;
    handle[i] = cdt.insert(exact[i]);
    handle[i]->info().value = static_cast<std::uint32_t>(i);
  }
  for (const auto& c : constraints)
    if (handle[c[0]] != handle[c[1]]) cdt.insert_constraint(handle[c[0]], handle[c[1]]);

  TriangulationResult out;
  for (const TriangulationPoint& p : points) out.points.push_back(p.xy);
  // Number the vertices the constraints created after the input points.
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (v->info().value != kNone) continue;
    v->info().value = static_cast<std::uint32_t>(out.points.size());
    out.points.push_back(Point2{CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y())});
  }
  out.num_regions = label_regions(cdt);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    out.triangles.push_back({f->vertex(0)->info().value, f->vertex(1)->info().value, f->vertex(2)->info().value});
    out.region.push_back(f->info());
  }
  return out;
}

}  // namespace mixquad
