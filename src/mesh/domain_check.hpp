// The checks of a mesh against its domain, on the geometry layer's domain (the public versions
// taking a Domain forward here).
#pragma once

#include "geometry/geometry.hpp"
#include "mixquad/mesh.hpp"
#include "mixquad/mesh_check.hpp"

namespace mixquad {

MeshCheckReport check_fitted_mesh(const Mesh& mesh, const Geometry& geometry);
QualityFloorReport check_quality_floors(const Mesh& mesh, const Geometry& geometry, const QualityFloors& floors);

}  // namespace mixquad
