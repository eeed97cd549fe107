#include "mixquad/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mixquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Vec {
  double x, y;
};

Vec node(const Mesh& mesh, std::uint32_t i) { return {mesh.xy[2 * i], mesh.xy[2 * i + 1]}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y}; }
double cross(Vec a, Vec b) { return a.x * b.y - a.y * b.x; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y; }

// The two edges leaving corner k of a counter-clockwise cell: to the next node and to the
// previous one. The interior angle turns counter-clockwise from the first to the second.
struct Corner {
  Vec to_next, to_prev;
};

Corner corner(const Mesh& mesh, std::size_t cell, std::size_t k) {
  const std::size_t n = mesh.cell_size(cell);
  const std::uint32_t* nodes = mesh.cell_begin(cell);
  const Vec here = node(mesh, nodes[k]);
  return {node(mesh, nodes[(k + 1) % n]) - here, node(mesh, nodes[(k + n - 1) % n]) - here};
}

// Interior angle in [0, 2 pi): above pi at a reflex corner.
double interior_angle(const Corner& c) {
  const double a = std::atan2(cross(c.to_next, c.to_prev), dot(c.to_next, c.to_prev));
  return a < 0.0 ? a + 2.0 * kPi : a;
}

// Signed sine of the corner angle; 0 at a corner with a zero-length edge.
double corner_sine(const Corner& c) {
  const double lengths = std::hypot(c.to_next.x, c.to_next.y) * std::hypot(c.to_prev.x, c.to_prev.y);
  return lengths > 0.0 ? cross(c.to_next, c.to_prev) / lengths : 0.0;
}

template <class Reduce>
double over_corners(const Mesh& mesh, std::size_t cell, double init, Reduce reduce) {
  double result = init;
  for (std::size_t k = 0; k < mesh.cell_size(cell); ++k) result = reduce(result, corner(mesh, cell, k));
  return result;
}

constexpr double kDegrees = 180.0 / kPi;

}  // namespace

double cell_signed_area(const Mesh& mesh, std::size_t cell) {
  const std::size_t n = mesh.cell_size(cell);
  const std::uint32_t* nodes = mesh.cell_begin(cell);
  // Shoelace about the first node: smaller products, so less cancellation far from 0.
  const Vec origin = node(mesh, nodes[0]);
  double twice = 0.0;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    twice += cross(node(mesh, nodes[k]) - origin, node(mesh, nodes[k + 1]) - origin);
  }
  return 0.5 * twice;
}

double cell_min_angle_deg(const Mesh& mesh, std::size_t cell) {
  return kDegrees * over_corners(mesh, cell, std::numeric_limits<double>::infinity(),
                                 [](double m, const Corner& c) { return std::min(m, interior_angle(c)); });
}

double cell_max_angle_deg(const Mesh& mesh, std::size_t cell) {
  return kDegrees * over_corners(mesh, cell, 0.0,
                                 [](double m, const Corner& c) { return std::max(m, interior_angle(c)); });
}

double cell_scaled_jacobian(const Mesh& mesh, std::size_t cell) {
  const double sine = over_corners(mesh, cell, std::numeric_limits<double>::infinity(),
                                   [](double m, const Corner& c) { return std::min(m, corner_sine(c)); });
  // Verdict: the best triangle corner is 60 degrees, so sines are scaled by 1/sin(60).
  return mesh.cell_type(cell) == CellType::Triangle ? sine * 2.0 / std::sqrt(3.0) : sine;
}

}  // namespace mixquad
