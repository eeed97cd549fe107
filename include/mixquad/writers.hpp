// Mesh writers. Every writer writes to a temporary file beside the target and renames it,
// so a failed run never leaves a half-written or truncated output.
#pragma once

#include <string>

#include "mixquad/input.hpp"
#include "mixquad/mesh.hpp"

namespace mixquad {

// Legacy VTK ASCII unstructured grid (VTK_TRIANGLE 5, VTK_QUAD 9, VTK_POLYGON 7), 17 significant
// digits. With quality: CELL_DATA arrays level (int), type (int: 3 tri, 4 quad, 5 polygon),
// min_angle (double, degrees) and scaled_jacobian (double).
void write_vtk(const Mesh& mesh, const std::string& path, bool with_quality);

// SVG picture: elements filled by type (quads, triangles, polygons), thin element edges,
// the input loops drawn on top. `input` may be null.
void write_svg(const Mesh& mesh, const InputPolylines* input, const std::string& path);

}  // namespace mixquad
