// Using mixquad from another program: read a domain, mesh it, check it, write it.
//   mesh_a_file INPUT.poly OUTPUT.vtk [SURFACE_LEVEL]
#include <cstdlib>
#include <iostream>

#include <mixquad/mixquad.hpp>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: mesh_a_file INPUT.poly OUTPUT.vtk [SURFACE_LEVEL]\n";
    return 2;
  }
  mixquad::Options options;
  options.all_level = 2;
  options.surface_level = argc > 3 ? std::atoi(argv[3]) : 5;
  try {
    const mixquad::Domain domain = mixquad::Domain::from_file(argv[1], options);
    const mixquad::MeshResult result = mixquad::generate_mesh(domain, options);
    const mixquad::MeshCheckReport report = mixquad::check_mesh(result.mesh);
    if (!report.valid()) {
      std::cerr << "invalid mesh: " << report.problems() << "\n";
      return 1;
    }
    mixquad::write_vtk(result.mesh, argv[2], /*with_quality=*/true);
    std::cout << result.mesh.num_cells() << " elements (" << result.stats.quads << " quads) written to " << argv[2]
              << "\n";
  } catch (const mixquad::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
