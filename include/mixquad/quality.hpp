// Element quality measures (plain doubles: they measure, they do not decide).
#pragma once

#include <cstddef>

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

}  // namespace mixquad
