// The README's example, as it is there: read a mesh, print its genus and number of boundaries.
//
//   example_readme [FILE]       (default: CGAL's eight.off, which prints "2 0")
//
// scripts/header_weight measures how long this file takes to compile.

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <string>

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/eight.off");
  try {
    CGAL::Surface_mesh<Kernel::Point_3> mesh;
    SMA::IO::read_surface_mesh(path, mesh);         // throws SMA::Invalid_input, naming the problem
    auto summary = SMA::topology_summary(mesh);      // components, boundaries, χ, genus in O(n)
    std::cout << summary.genus << " " << summary.boundaries.size() << "\n";
  } catch (const SMA::Invalid_input& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
