// Reads a mesh (CGAL's eight.off by default), checks it, and prints its topological invariants:
// components, boundary cycles with their lengths, Euler characteristic and genus.
//
//   example_mesh_report [FILE] [EXPECTED_GENUS]
//
// Exits with status 2 (and the reason on stderr) if the file is not a valid surface, and 1 if
// EXPECTED_GENUS is given and differs.

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/config.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/eight.off");
  Mesh mesh;
  try {
    SMA::IO::read_surface_mesh(path, mesh);
  } catch (const SMA::Invalid_input& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  const auto summary = SMA::topology_summary(mesh);
  std::cout << path << ": " << summary.vertices << " vertices, " << summary.edges << " edges, "
            << summary.faces << " faces\n";
  for (std::size_t i = 0; i < summary.components.size(); ++i) {
    const auto& c = summary.components[i];
    std::cout << "  component " << i << ": chi = " << c.euler_characteristic
              << ", genus = " << c.genus << ", boundaries = " << c.boundaries << "\n";
  }
  for (const auto& cycle : summary.boundaries)
    std::cout << "  boundary of component " << cycle.component << ": " << cycle.halfedges.size()
              << " edges, length " << cycle.length << "\n";
  std::cout << "  total: chi = " << summary.euler_characteristic << ", genus = " << summary.genus
            << "\n";
  if (argc > 2 && summary.genus != std::atol(argv[2])) {
    std::cerr << "expected genus " << argv[2] << "\n";
    return 1;
  }
  return 0;
}
