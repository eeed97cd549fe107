// The validated input domain of the public API, and the checks that take it.
#include "geometry/geometry.hpp"
#include "mesh/domain_check.hpp"
#include "mixquad/mixquad.hpp"

namespace mixquad {

struct Domain::Impl {
  InputPolylines input;
  std::unique_ptr<Geometry> geometry;
};

Domain::Domain(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Domain::Domain(Domain&&) noexcept = default;
Domain& Domain::operator=(Domain&&) noexcept = default;
Domain::~Domain() = default;

Domain Domain::from_file(const std::string& path, const Options& options) {
  return from_polylines(read_input(path), options);
}

Domain Domain::from_polylines(InputPolylines input, const Options& options) {
  if (!options.constraints.empty()) {
    add_constraints(input, options.constraints);
    input.loops.clear();
  }
  if (input.loops.empty()) assemble_loops(input);
  auto impl = std::make_unique<Impl>();
  impl->geometry = make_geometry(input, options.kernel, options.features);
  impl->input = std::move(input);
  return Domain(std::move(impl));
}

const InputPolylines& Domain::input() const { return impl_->input; }
const std::vector<std::string>& Domain::warnings() const { return impl_->geometry->warnings(); }
std::size_t Domain::num_loops() const { return impl_->geometry->boundary().num_loops(); }
std::size_t Domain::num_vertices() const {
  const Boundary& b = impl_->geometry->boundary();
  std::size_t n = 0;
  for (std::size_t v = 0; v < b.points.size(); ++v) n += b.first_copy[v] == v;  // a junction once
  return n;
}
double Domain::area() const { return impl_->geometry->boundary().area; }
const Geometry& Domain::geometry() const { return *impl_->geometry; }

std::vector<DomainRegion> Domain::regions() const {
  std::vector<DomainRegion> out;
  for (const Region& r : impl_->geometry->boundary().regions) out.push_back(DomainRegion{r.label, r.area, r.max_area});
  return out;
}

std::size_t Domain::num_interfaces() const {
  const Boundary& b = impl_->geometry->boundary();
  return b.num_loops() - b.num_outer_loops() - num_constraints();
}

bool Domain::has_junctions() const { return impl_->geometry->boundary().has_junctions(); }

std::size_t Domain::num_constraints() const { return impl_->geometry->boundary().num_constraints(); }

std::size_t Domain::num_features() const {
  std::size_t n = 0;
  const Boundary& b = impl_->geometry->boundary();
  for (std::size_t v = 0; v < b.points.size(); ++v) n += b.is_feature[v] && b.first_copy[v] == v;  // a junction once
  return n;
}

MeshCheckReport check_fitted_mesh(const Mesh& mesh, const Domain& domain) {
  return check_fitted_mesh(mesh, domain.geometry());
}

QualityFloorReport check_quality_floors(const Mesh& mesh, const Domain& domain, const QualityFloors& floors) {
  return check_quality_floors(mesh, domain.geometry(), floors);
}

}  // namespace mixquad
