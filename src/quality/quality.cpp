#include "mixquad/quality.hpp"

#include "core/measures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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
  }
  return c;
}

}  // namespace

double cell_signed_area(const Mesh& mesh, std::size_t cell) {
  return polygon_signed_area(mesh.xy.data(), mesh.cell_begin(cell), mesh.cell_size(cell));
}

double cell_min_angle_deg(const Mesh& mesh, std::size_t cell) {
  return kDegrees * corners(mesh, cell).min_angle;
}

double cell_max_angle_deg(const Mesh& mesh, std::size_t cell) {
  return kDegrees * corners(mesh, cell).max_angle;
}

double cell_scaled_jacobian(const Mesh& mesh, std::size_t cell) {
  return scaled_jacobian(mesh.xy.data(), mesh.cell_begin(cell), mesh.cell_size(cell));
}

namespace {

void add_cell(const Mesh& mesh, std::size_t c, QualityReport& r) {
  const double lo = cell_min_angle_deg(mesh, c), hi = cell_max_angle_deg(mesh, c), sj = cell_scaled_jacobian(mesh, c);
  const std::size_t n = mesh.cell_size(c);
  (n == 3 ? r.triangles : n == 4 ? r.quads : r.polygons) += 1;
  r.area += cell_signed_area(mesh, c);
  r.min_angle = std::min(r.min_angle, lo);
  r.max_angle = std::max(r.max_angle, hi);
  r.min_jacobian = std::min(r.min_jacobian, sj);
  if (n == 4) r.min_quad_jacobian = std::min(r.min_quad_jacobian, sj);
  r.min_angle_histogram[std::clamp(static_cast<int>(lo / 10.0), 0, 8)] += 1;
  r.jacobian_histogram[std::clamp(static_cast<int>(sj * 10.0), 0, 9)] += 1;
}

}  // namespace

QualityReport quality_report(const Mesh& mesh) {
  QualityReport r;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) add_cell(mesh, c, r);
  return r;
}

std::vector<LabelQuality> quality_by_label(const Mesh& mesh) {
  std::vector<LabelQuality> out;
  const std::vector<std::int32_t> labels = mesh.distinct_labels();
  for (const std::int32_t label : labels) out.push_back(LabelQuality{label, QualityReport{}});
  // Each region's place in `out`, found once.
  std::vector<std::size_t> slot(mesh.num_regions());
  for (std::size_t r = 0; r < slot.size(); ++r)
    slot[r] = static_cast<std::size_t>(std::lower_bound(labels.begin(), labels.end(), mesh.region_label[r]) - labels.begin());
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) add_cell(mesh, c, out[slot[mesh.cell_region[c]]].quality);
  return out;
}

std::string format_quality_report(const QualityReport& r) {
  const std::size_t cells = r.quads + r.triangles + r.polygons;
  auto bar = [&](std::size_t n) {
    const int width = cells ? static_cast<int>(std::lround(40.0 * n / cells)) : 0;
    return std::string(static_cast<std::size_t>(width), '#');
  };
  char line[160];
  std::string s;
  std::snprintf(line, sizeof line, "quality   %zu cells: %zu quads, %zu triangles, %zu polygons\n", cells, r.quads,
                r.triangles, r.polygons);
  s += line;
  std::snprintf(line, sizeof line, "  angles %.2f .. %.2f deg, min scaled Jacobian %.3f (quads %.3f)\n", r.min_angle,
                r.max_angle, r.min_jacobian, r.min_quad_jacobian);
  s += line;
  s += "  min angle per cell (deg)\n";
  for (std::size_t i = 0; i < r.min_angle_histogram.size(); ++i) {
    std::snprintf(line, sizeof line, "    %2zu-%-3zu %9zu %s\n", 10 * i, 10 * i + 10, r.min_angle_histogram[i],
                  bar(r.min_angle_histogram[i]).c_str());
    s += line;
  }
  s += "  scaled Jacobian per cell\n";
  for (std::size_t i = 0; i < r.jacobian_histogram.size(); ++i) {
    std::snprintf(line, sizeof line, "    %.1f-%.1f %9zu %s\n", 0.1 * i, 0.1 * i + 0.1,
                  r.jacobian_histogram[i], bar(r.jacobian_histogram[i]).c_str());
    s += line;
  }
  return s;
}

std::string format_region_report(const Mesh& mesh) {
  std::string s = "regions   label      cells      quads  triangles           area  min angle  min sJ\n";
  char line[160];
  for (const auto& [label, r] : quality_by_label(mesh)) {
    std::snprintf(line, sizeof line, "  %12d %10zu %10zu %10zu %14.6g %10.2f %7.3f\n", label, r.quads + r.triangles + r.polygons,
                  r.quads, r.triangles, r.area, r.min_angle, r.min_jacobian);
    s += line;
  }
  return s;
}

}  // namespace mixquad
