#include "mixquad/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mixquad {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegrees = 180.0 / kPi;

struct Vec {
  double x, y;
};

Vec node(const Mesh& mesh, std::uint32_t i) { return {mesh.xy[2 * i], mesh.xy[2 * i + 1]}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y}; }
double cross(Vec a, Vec b) { return a.x * b.y - a.y * b.x; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y; }

struct Corners {
  double min_angle = std::numeric_limits<double>::infinity();  // radians
  double max_angle = 0.0;
  double min_sine = std::numeric_limits<double>::infinity();  // signed
};

// At each corner of a counter-clockwise cell the interior angle turns counter-clockwise from
// the edge to the next node to the edge to the previous one: above pi at a reflex corner,
// and a negative sine there (or everywhere, for a clockwise cell).
Corners corners(const Mesh& mesh, std::size_t cell) {
  const std::size_t n = mesh.cell_size(cell);
  const std::uint32_t* nodes = mesh.cell_begin(cell);
  Corners c;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec here = node(mesh, nodes[k]);
    const Vec to_next = node(mesh, nodes[(k + 1) % n]) - here;
    const Vec to_prev = node(mesh, nodes[(k + n - 1) % n]) - here;
    const double turn = std::atan2(cross(to_next, to_prev), dot(to_next, to_prev));
    const double angle = turn < 0.0 ? turn + 2.0 * kPi : turn;
    c.min_angle = std::min(c.min_angle, angle);
    c.max_angle = std::max(c.max_angle, angle);
    // A zero-length edge has no direction: its corners count as degenerate (sine 0).
    const double lengths = std::hypot(to_next.x, to_next.y) * std::hypot(to_prev.x, to_prev.y);
    c.min_sine = std::min(c.min_sine, lengths > 0.0 ? cross(to_next, to_prev) / lengths : 0.0);
  }
  return c;
}

}  // namespace

double cell_signed_area(const Mesh& mesh, std::size_t cell) {
  const std::size_t n = mesh.cell_size(cell);
  const std::uint32_t* nodes = mesh.cell_begin(cell);
  // Shoelace about the first node: smaller products, less cancellation far from the origin.
  const Vec origin = node(mesh, nodes[0]);
  double twice = 0.0;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    twice += cross(node(mesh, nodes[k]) - origin, node(mesh, nodes[k + 1]) - origin);
  }
  return 0.5 * twice;
}

double cell_min_angle_deg(const Mesh& mesh, std::size_t cell) {
  return kDegrees * corners(mesh, cell).min_angle;
}

double cell_max_angle_deg(const Mesh& mesh, std::size_t cell) {
  return kDegrees * corners(mesh, cell).max_angle;
}

double cell_scaled_jacobian(const Mesh& mesh, std::size_t cell) {
  const double sine = corners(mesh, cell).min_sine;
  // Verdict: the best triangle corner is 60 degrees, so its sines are scaled by 1/sin(60).
  return mesh.cell_type(cell) == CellType::Triangle ? sine * 2.0 / std::sqrt(3.0) : sine;
}

}  // namespace mixquad
