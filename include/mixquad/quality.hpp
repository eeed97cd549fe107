// Element quality measures (plain doubles: they measure, they do not decide).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "mixquad/mesh.hpp"

namespace mixquad {

double cell_signed_area(const Mesh& mesh, std::size_t cell);
// Smallest interior angle of the cell, in degrees.
double cell_min_angle_deg(const Mesh& mesh, std::size_t cell);
// Largest interior angle of the cell, in degrees.
double cell_max_angle_deg(const Mesh& mesh, std::size_t cell);
// Minimum over the corners of the normalised corner Jacobian (sine of the corner angle,
// signed); 1 for a square, <= 0 for an inverted or non-convex corner. Triangles use the
// Verdict normalisation (2/sqrt(3) * sine), so an equilateral triangle gives 1.
double cell_scaled_jacobian(const Mesh& mesh, std::size_t cell);

// The mesh's quality summary, as --report prints it.
struct QualityReport {
  std::size_t quads = 0, triangles = 0, polygons = 0;
  double area = 0;                        // of the cells
  double min_angle = 180, max_angle = 0;  // degrees, over all cells
  double min_jacobian = 1;                // over all cells
  double min_quad_jacobian = 1;           // over quads
  std::array<std::size_t, 9> min_angle_histogram{};  // cells by their min angle: [0,10), ..., [80,90]
  std::array<std::size_t, 10> jacobian_histogram{};  // cells by scaled Jacobian: (<0.1), [0.1,0.2), ..., [0.9,1]
};

QualityReport quality_report(const Mesh& mesh);
// The same per region label, labels in increasing order, in one pass over the cells.
struct LabelQuality {
  std::int32_t label = 0;
  QualityReport quality;
};
std::vector<LabelQuality> quality_by_label(const Mesh& mesh);
// A few lines of text: counts, extremes and both histograms.
std::string format_quality_report(const QualityReport& report);
// One line per region label: cells, quads, triangles, area, smallest angle and scaled Jacobian.
std::string format_region_report(const Mesh& mesh);

}  // namespace mixquad
