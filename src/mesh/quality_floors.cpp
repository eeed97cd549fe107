// The quality floors against the domain's input angles (check_quality_floors).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "core/measures.hpp"
#include "geometry/geometry.hpp"
#include "mixquad/mesh_check.hpp"
#include "mesh/domain_check.hpp"
#include "mixquad/quality.hpp"

namespace mixquad {
namespace {

// The wedge of an input vertex whose angle on a domain side is small (below the floors'
// small_input_angle_deg): the triangle it makes with its two neighbours, and that angle.
struct SmallInputAngle {
  Point2 vertex, prev, next;
  double angle_deg;
};

// The angle counter-clockwise from the direction o->n to o->p, in degrees (0..360).
double turn_deg(const Point2& o, const Point2& n, const Point2& p) {
  const double angle = std::atan2(p.y - o.y, p.x - o.x) - std::atan2(n.y - o.y, n.x - o.x);
  return std::fmod(angle * 180.0 / M_PI + 720.0, 360.0);
}

std::vector<SmallInputAngle> small_input_angles(const Boundary& b, double small_deg) {
  std::vector<SmallInputAngle> out;
  std::vector<std::pair<std::uint32_t, Point2>> junction_neighbours;  // (junction, the chain's next point)
  for (std::uint32_t v = 0; v < b.points.size(); ++v) {
    const std::uint32_t prev = b.previous(v);
    if (b.is_chain_end(v)) {
      junction_neighbours.emplace_back(b.first_copy[v], b.points[prev == kChainEnd ? b.next[v] : prev]);
      continue;
    }
    const Point2 o = b.points[v], n = b.points[b.next[v]], p = b.points[prev];
    // The domain lies left of every loop: its angle at v turns counter-clockwise from the
    // outgoing edge to the incoming one.
    const double angle = turn_deg(o, n, p);
    if (angle < small_deg) out.push_back({o, p, n, angle});
    // An interface has a region on its right too, where the angle is the rest of the turn.
    if (b.is_interface(b.loop[v]) && 360.0 - angle < small_deg) out.push_back({o, n, p, 360.0 - angle});
  }
  // At a junction, the angles between neighbouring chains (some may lie outside the domain:
  // excusing a corner there excuses nothing).
  std::sort(junction_neighbours.begin(), junction_neighbours.end(), [&](const auto& x, const auto& y) {
    if (x.first != y.first) return x.first < y.first;
    const Point2& o = b.points[x.first];
    return std::atan2(x.second.y - o.y, x.second.x - o.x) < std::atan2(y.second.y - o.y, y.second.x - o.x);
  });
  for (std::size_t i = 0; i < junction_neighbours.size();) {
    std::size_t j = i;
    while (j < junction_neighbours.size() && junction_neighbours[j].first == junction_neighbours[i].first) ++j;
    const Point2 o = b.points[junction_neighbours[i].first];
    for (std::size_t k = i; k < j && j - i > 1; ++k) {  // a constraint's free end has no angle
      const Point2& n = junction_neighbours[k].second;
      const Point2& p = junction_neighbours[k + 1 < j ? k + 1 : i].second;
      const double angle = turn_deg(o, n, p);
      if (angle < small_deg) out.push_back({o, p, n, angle});
    }
    i = j;
  }
  return out;
}

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Whether p lies in the wedge's triangle (closed, up to rounding of nodes placed on its edges).
bool in_wedge(const SmallInputAngle& w, const Point2& p) {
  const double scale = std::hypot(w.prev.x - w.vertex.x, w.prev.y - w.vertex.y) +
                       std::hypot(w.next.x - w.vertex.x, w.next.y - w.vertex.y);
  const double tolerance = 1e-12 * scale * scale;
  // The domain side of v is counter-clockwise from next to prev: triangle (v, next, prev).
  return cross(w.vertex, w.next, p) >= -tolerance && cross(w.next, w.prev, p) >= -tolerance &&
         cross(w.prev, w.vertex, p) >= -tolerance;
}

// The angle floor for a corner at p: half the smallest input angle whose wedge holds p, else
// `floor`.
double angle_floor_at(const std::vector<SmallInputAngle>& wedges, const Point2& p, double floor) {
  for (const SmallInputAngle& w : wedges)
    if (0.5 * w.angle_deg < floor && in_wedge(w, p)) floor = 0.5 * w.angle_deg;
  return floor;
}

double sine_deg(double deg) { return std::sin(deg * M_PI / 180.0); }

}  // namespace

std::string QualityFloorReport::problems() const {
  std::ostringstream s;
  if (low_jacobian_quads)
    s << low_jacobian_quads << " quads below scaled Jacobian " << floors.min_quad_jacobian << " (worst " << worst_quad_jacobian << ") ";
  if (small_angle_cells)
    s << small_angle_cells << " cells with an angle below " << floors.min_angle_deg << " deg (worst " << worst_angle_deg << " deg)";
  return s.str();
}

QualityFloorReport check_quality_floors(const Mesh& mesh, const Geometry& geometry, const QualityFloors& floors) {
  const std::vector<SmallInputAngle> wedges = small_input_angles(geometry.boundary(), floors.small_input_angle_deg);
  QualityFloorReport r;
  r.floors = floors;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    const std::uint32_t* n = mesh.cell_begin(c);
    const std::size_t k = mesh.cell_size(c);
    const bool quad = k == 4;
    auto at = [&](std::size_t j) { return Point2{mesh.xy[2 * n[j % k]], mesh.xy[2 * n[j % k] + 1]}; };
    bool small = false, low = false;
    for (std::size_t i = 0; i < k; ++i) {
      const Point2 o = at(i);
      const double angle = corner_angle_deg(o, at(i + 1), at(i + k - 1));
      // Signed: a reflex corner of a quad is below every floor.
      const double sine = corner_sine(&mesh.xy[2 * n[i]], &mesh.xy[2 * n[(i + 1) % k]], &mesh.xy[2 * n[(i + k - 1) % k]]);
      const bool angle_met = angle >= floors.min_angle_deg;
      const bool sine_met = !quad || sine >= floors.min_quad_jacobian;
      if (angle_met && sine_met) continue;
      // Excused inside a small input angle, down to its own floors.
      const double floor = angle_floor_at(wedges, o, floors.min_angle_deg);
      if (!angle_met && angle < floor) {
        small = true;
        r.worst_angle_deg = std::min(r.worst_angle_deg, angle);
      }
      if (!sine_met && sine < std::min(floors.min_quad_jacobian, sine_deg(floor))) {
        low = true;
        r.worst_quad_jacobian = std::min(r.worst_quad_jacobian, sine);
      }
    }
    r.small_angle_cells += small;
    r.low_jacobian_quads += low;
  }
  return r;
}

}  // namespace mixquad
