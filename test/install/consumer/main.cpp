// Uses the installed package: the genus of a tetrahedron must be 0, that of a generated torus 1
// (its soup comes from the compiled library when the consumer links it), and a quad must be
// rejected.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>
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
  CGAL::Surface_mesh<K::Point_3> torus;
  SMA::make_torus(torus, 8);
  const auto torus_genus = SMA::topology_summary(torus).genus;
  bool rejected = false;
  try {
    SMA::check_triangle_mesh(quad);
  } catch (const SMA::Invalid_input& e) {
    rejected = (e.kind() == SMA::Error_kind::not_triangle_mesh);
  }
  std::cout << "consumer: chi = " << summary.euler_characteristic << ", genus = " << summary.genus
            << ", torus genus = " << torus_genus << ", quad rejected = " << rejected << "\n";
  return (summary.euler_characteristic == 2 && summary.genus == 0 && torus_genus == 1 && rejected)
             ? 0
             : 1;
}
