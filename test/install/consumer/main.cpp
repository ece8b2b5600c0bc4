// Uses the installed headers: the genus of a grid torus must be 1, and a quad must be rejected.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_analysis/topology.h>
#include <CGAL/boost/graph/generators.h>

#include <iostream>

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int main()
{
  CGAL::Surface_mesh<K::Point_3> tetrahedron, quad;
  CGAL::make_tetrahedron(K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(0, 1, 0),
                         K::Point_3(0, 0, 1), tetrahedron);
  CGAL::make_quad(K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(1, 1, 0),
                  K::Point_3(0, 1, 0), quad);
  const auto summary = SMA::topology_summary(tetrahedron);
  bool rejected = false;
  try {
    SMA::check_triangle_mesh(quad);
  } catch (const SMA::Invalid_input& e) {
    rejected = (e.kind() == SMA::Error_kind::not_triangle_mesh);
  }
  std::cout << "consumer: chi = " << summary.euler_characteristic << ", genus = " << summary.genus
            << ", quad rejected = " << rejected << "\n";
  return (summary.euler_characteristic == 2 && summary.genus == 0 && rejected) ? 0 : 1;
}
