// The library's own mesh validity checker: the properties meshcheck.py checks.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "mixquad/mesh.hpp"

namespace mixquad {

class Domain;

// Two nodes within this many ulps of the mesh's largest coordinate are one node twice (the
// floor of meshcheck.py's length tolerance).
constexpr double kDuplicateNodeUlps = 1.0;

// The checker's duplicate tolerance: two nodes within it in x and in y are one node twice.
inline double duplicate_node_tolerance(double length_tolerance, double largest_coordinate) {
  return std::max(length_tolerance, kDuplicateNodeUlps * std::numeric_limits<double>::epsilon() * largest_coordinate);
}

struct MeshCheckReport {
  std::size_t inverted = 0;        // cells with signed area <= 0 (and not degenerate)
  // Cells with a repeated node, a zero-length edge, an area of at most 1e-12 times the square
  // of their longest edge, or a corner of 0 or 180 degrees (its sine under 1e-12): no element
  // at all, whatever its orientation.
  std::size_t degenerate = 0;
  std::size_t nonconvex = 0;       // quads or polygons with a reflex or flat corner
  std::size_t bad_edges = 0;       // edges used by more than two cells or twice the same way
  std::size_t hanging_nodes = 0;   // nodes lying inside an edge they are not an end of
  // Distinct nodes at the same position or within kDuplicateNodeUlps ulps of the largest
  // coordinate of each other (constructed points that rounded to neighbouring doubles).
  std::size_t duplicate_nodes = 0;
  std::size_t unused_nodes = 0;
  std::size_t boundary_edges = 0;  // edges of one cell
  // Against the domain (check_fitted_mesh only):
  std::size_t open_boundary_nodes = 0;  // nodes without exactly two boundary edges
  std::size_t boundary_loops = 0;       // loops the boundary edges form
  std::size_t input_loops = 0;
  // Boundary nodes not on the input polyline, or outside the domain by more than the length
  // tolerance (one ulp of the largest coordinate at large offsets).
  std::size_t nodes_off_boundary = 0;
  std::size_t missing_features = 0;     // sharp input vertices that are not mesh nodes
  // Cells whose centroid is not inside the domain, or not in the region the cell claims.
  std::size_t cells_outside = 0;
  double area_error = 0;                // |mesh area - domain area| / domain area
  // Regions (with more than one) whose cells' area or outline is not the region's: the area
  // off by more than its tolerance, or the edges around the region's cells not closed into one
  // loop per input loop around it.
  std::size_t misfit_regions = 0;
  // Constraints (chains with one region on both sides) that mesh edges do not cover from end
  // to end.
  std::size_t unfollowed_constraints = 0;
  // The area error the boundary-node tolerance allows: 1e-6, or more where boundary nodes
  // may lie that far off the polyline because doubles are that coarse (a shape a few
  // thousand ulps wide far from the origin): perimeter x node tolerance / area, at most 1e-3.
  double area_tolerance = 1e-6;

  bool valid() const {
    return inverted == 0 && degenerate == 0 && bad_edges == 0 && hanging_nodes == 0 && duplicate_nodes == 0 && unused_nodes == 0 &&
           open_boundary_nodes == 0 && boundary_loops == input_loops && nodes_off_boundary == 0 &&
           missing_features == 0 && cells_outside == 0 && area_error <= area_tolerance && misfit_regions == 0 &&
           unfollowed_constraints == 0;
  }
  // One line listing the failed properties (empty when valid).
  std::string problems() const;
};

// generate_mesh made a mesh its checker rejects (a mixquad bug): the mesh is not returned.
// what() is one line naming the failed properties; report() has the counts.
class InvalidMeshError : public std::runtime_error {
 public:
  explicit InvalidMeshError(const MeshCheckReport& report)
      : std::runtime_error("the mesh is invalid: " + report.problems()), report_(report) {}
  const MeshCheckReport& report() const { return report_; }

 private:
  MeshCheckReport report_;
};

// Structural validity: orientation, conformity, duplicate and unused nodes. Nodes within
// length_tolerance (at least kDuplicateNodeUlps ulps of the largest coordinate) of each other
// are duplicates, and a node within it of the inside of a boundary edge (farther than it from
// the edge's ends) hangs, as does a node exactly on such an edge.
MeshCheckReport check_mesh(const Mesh& mesh, double length_tolerance = 0);

// Structural validity and the fit to the domain: closed boundary with one loop per outer input
// loop (interfaces lie inside the mesh), boundary and interface nodes on the input polyline,
// every sharp feature a node, no cell outside or in another region than its own, the area of
// the domain and of each region, and each region closed by one loop per input loop around it.
// The length tolerance is the domain's (meshcheck.py's): 1e-9 of the diagonal, less where the
// input's own features are closer.
MeshCheckReport check_fitted_mesh(const Mesh& mesh, const Domain& domain);

// The quality floors a meshing mode guarantees: every corner angle at least min_angle_deg, and
// every quad corner's sine at least min_quad_jacobian (the quad's scaled Jacobian: its corners
// lie within [asin J, 180 - asin J] degrees). Inside an input angle below small_input_angle_deg
// (a corner in the triangle an input vertex makes with its two neighbours) the floors are half
// of that input angle and its sine.
struct QualityFloors {
  double min_angle_deg;
  double min_quad_jacobian;
  double small_input_angle_deg;
};
// The floors the CLI reports against for the mixed mode, and the all-quad mode's guarantee
// (the guarantee matrix asserts them there).
constexpr QualityFloors kMixedFloors{15.0, 0.3, 30.0};
// The mixed mode's target: every angle at least 20 degrees, quad corners within [30, 150]
// (scaled Jacobian 0.5), half the input angle inside input angles under 40. The guarantee
// matrix asserts it for every mixed mesh.
constexpr QualityFloors kMixedTargetFloors{20.0, 0.5, 40.0};
// The all-quad mode's target, corners within [40, 140] degrees: most meshes meet it (the
// guarantee matrix counts them), not yet all.
constexpr QualityFloors kAllQuadFloors{40.0, 0.6427876096865393, 40.0};
inline const QualityFloors& floors_of_mode(bool all_quad) { return all_quad ? kAllQuadFloors : kMixedFloors; }

struct QualityFloorReport {
  std::size_t low_jacobian_quads = 0;
  std::size_t small_angle_cells = 0;
  double worst_quad_jacobian = 1.0;
  double worst_angle_deg = 180.0;  // smallest corner angle that was not excused
  QualityFloors floors{};          // the floors checked
  bool met() const { return low_jacobian_quads == 0 && small_angle_cells == 0; }
  std::string problems() const;  // one line, empty when met
};

QualityFloorReport check_quality_floors(const Mesh& mesh, const Domain& domain, const QualityFloors& floors);

}  // namespace mixquad
