// mixquad's public API: read a domain, set options, mesh, write.
//
//   mixquad::Options options;
//   options.surface_level = 6;
//   mixquad::Domain domain = mixquad::Domain::from_file("a.poly", options);
//   mixquad::MeshResult result = mixquad::generate_mesh(domain, options);
//   mixquad::write_vtk(result.mesh, "a.vtk", /*with_quality=*/false);
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mixquad/input.hpp"
#include "mixquad/io.hpp"
#include "mixquad/mesh.hpp"
#include "mixquad/mesh_check.hpp"
#include "mixquad/options.hpp"
#include "mixquad/quality.hpp"
#include "mixquad/refinement_files.hpp"
#include "mixquad/writers.hpp"

namespace mixquad {

class Geometry;

// One region of a domain: a face of its loops that is not a hole (Mesh::cell_region indexes
// them in this order).
struct DomainRegion {
  std::int32_t label = 0;   // its seed's label, 0 without one
  double area = 0.0;
  double max_area = 0.0;    // its seed's element area bound, 0 for none
};

// A validated input domain, immutable once built. Throws InputError for any bad input.
class Domain {
 public:
  static Domain from_file(const std::string& path, const Options& options);
  static Domain from_polylines(InputPolylines input, const Options& options);
  Domain(Domain&&) noexcept;
  Domain& operator=(Domain&&) noexcept;
  ~Domain();

  const InputPolylines& input() const;
  const std::vector<std::string>& warnings() const;
  std::size_t num_loops() const;
  std::size_t num_vertices() const;  // boundary vertices
  std::size_t num_features() const;
  double area() const;
  std::vector<DomainRegion> regions() const;
  std::size_t num_interfaces() const;   // loops and chains between two regions
  std::size_t num_constraints() const;  // chains with one region on both sides (--constraint)
  bool has_junctions() const;           // whether some loops are chains between junctions
  const Geometry& geometry() const;  // internal use

 private:
  struct Impl;
  explicit Domain(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

struct StageTime {
  std::string stage;
  double seconds = 0.0;
  std::size_t peak_rss_bytes = 0;  // the process's peak resident memory when the stage ended
};

// One kind of geometric decision in one stage, checked by --verify-predicates.
struct PredicateCheck {
  std::string stage, query;
  std::size_t calls = 0, disagreements = 0;
};

struct MeshStats {
  std::size_t leaves = 0;
  int max_level = 0;
  std::size_t quads = 0, triangles = 0, polygons = 0;
  std::vector<StageTime> stages;  // in pipeline order
  std::vector<std::string> warnings;  // one line each: what the run could not do as asked
  std::vector<PredicateCheck> predicate_checks;  // with Options::verify_predicates
  MeshCheckReport check;  // the checker's findings (all zero with Options::check off)
  double total_seconds() const;
};

struct MeshResult {
  Mesh mesh;
  MeshStats stats;
  QuadtreeSnapshot quadtree;  // the final quadtree, for NAME.oct and re-meshing
};

// Refines, balances and closes the quadtree into a conforming mesh, fits it to the boundary,
// smooths it and checks it. Throws std::invalid_argument for options out of range,
// ResourceLimitError for a mesh beyond Options::max_elements, and InvalidMeshError when the
// finished mesh fails the checker (never returned: with Options::check on, every mesh this
// returns passed check_fitted_mesh).
MeshResult generate_mesh(const Domain& domain, const Options& options);

// The process's peak resident memory so far (getrusage), in bytes.
std::size_t peak_rss_bytes();

const char* version();

// What one run came to, for --report-json: status "ok" with its result, or the error's kind
// ("invalid mesh", "bad input", "resource limit", "internal error") with its message and, for
// an invalid mesh, the checker's findings.
struct RunOutcome {
  std::string status = "ok";
  std::string error;
  std::optional<MeshCheckReport> check;    // empty when the mesh was not checked
  std::optional<QualityFloorReport> floors;  // the mode's floors, for fitted meshes
  const MeshResult* result = nullptr;      // null when the run failed
};

// The outcome as a JSON object: input, status, error, the checker's counts, and for a run that
// succeeded the element counts, the quality summary (extreme angles, scaled Jacobians,
// histograms) and the seconds of every stage. docs/formats.md describes the fields.
std::string run_report_json(const std::string& input, const RunOutcome& outcome);
// The same, written to `path` atomically.
void write_run_report_json(const std::string& path, const std::string& input, const RunOutcome& outcome);

}  // namespace mixquad
