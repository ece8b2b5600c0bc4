// Regular and adaptive remeshing of a surface through its parameterization (thesis Section 5.2):
//   example_remesh_surface [mesh.off] [r] [epsilon]
// prints the vertex counts, the plane error and the valence of the interior vertices, and writes
// remesh_regular.off and remesh_adaptive.off.

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/remeshing.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

void print(const std::string& name, const SMA::Remeshing_result<K>& r)
{
  const SMA::Mesh_quality q = SMA::mesh_quality(r.mesh);
  std::cout << name << ": " << q.vertices << " vertices, " << q.faces << " faces, " << q.boundaries
            << " boundaries, genus " << q.genus << ", level " << r.levels << ", plane error " << r.max_error
            << ", min angle " << q.min_angle_degrees << " deg, " << q.regular_interior_vertices()
            << " interior vertices of valence 6\n";
}

int main(int argc, char** argv)
{
  Mesh mesh;
  if (argc > 1)
    SMA::IO::read_surface_mesh(argv[1], mesh);
  else
    SMA::make_torus(mesh, 16);
  const int r = argc > 2 ? std::atoi(argv[2]) : 3;
  const double epsilon = argc > 3 ? std::atof(argv[3]) : 0.01;
  try {
    const auto regular = SMA::regular_remesh(mesh, r);
    print("regular", regular);
    const auto adaptive = SMA::adaptive_remesh(mesh, epsilon);
    print("adaptive", adaptive);
    CGAL::IO::write_polygon_mesh("remesh_regular.off", regular.mesh, CGAL::parameters::stream_precision(17));
    CGAL::IO::write_polygon_mesh("remesh_adaptive.off", adaptive.mesh, CGAL::parameters::stream_precision(17));
  } catch (const SMA::Invalid_input& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
