// Builds every test surface of the package, prints its counts and topological invariants next to
// the expected ones, and writes the genus-2 surface to genus_2.off in the working directory.
// Exits with status 1 when a surface does not have the expected topology, so that running it
// as a test checks something.

#include <CGAL/Surface_mesh_analysis/test_surfaces.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <functional>
#include <iomanip>
#include <iostream>
#include <string>

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

struct Surface
{
  std::string name;
  std::function<void(Mesh&)> make;
  long euler_characteristic;
  long genus;
  std::size_t boundaries;
};

/// Prints one line for `s` and says whether its topology is the expected one.
bool report(const Surface& s, const Mesh& mesh)
{
  const auto summary = SMA::topology_summary(mesh);
  const bool expected = summary.euler_characteristic == s.euler_characteristic &&
                        summary.genus == s.genus && summary.boundaries.size() == s.boundaries &&
                        summary.components.size() == 1 && summary.is_manifold() &&
                        summary.is_triangle_mesh() && summary.degenerate_faces.empty();
  std::cout << std::left << std::setw(26) << s.name << std::right << " V " << std::setw(6)
            << summary.vertices << "  F " << std::setw(6) << summary.faces << "  chi "
            << std::setw(3) << summary.euler_characteristic << "  genus " << summary.genus
            << "  boundaries " << summary.boundaries.size()
            << (expected ? "" : "   <-- expected chi " + std::to_string(s.euler_characteristic) +
                                    ", genus " + std::to_string(s.genus) + ", boundaries " +
                                    std::to_string(s.boundaries))
            << '\n';
  return expected;
}

int main()
{
  const Surface surfaces[] = {
      {"sphere", [](Mesh& m) { SMA::make_sphere(m, 8); }, 2, 0, 0},
      {"torus", [](Mesh& m) { SMA::make_torus(m, 16); }, 0, 1, 0},
      {"genus 2", [](Mesh& m) { SMA::make_genus_surface(m, 2, 16); }, -2, 2, 0},
      {"genus 5", [](Mesh& m) { SMA::make_genus_surface(m, 5, 12); }, -8, 5, 0},
      {"disk", [](Mesh& m) { SMA::make_disk(m, 8); }, 1, 0, 1},
      {"cylinder", [](Mesh& m) { SMA::make_cylinder(m, 16); }, 0, 0, 2},
      {"sphere with 1 hole", [](Mesh& m) { SMA::make_sphere_with_holes(m, 1, 8); }, 1, 0, 1},
      {"pants (sphere, 3 holes)", [](Mesh& m) { SMA::make_sphere_with_holes(m, 3, 8); }, -1, 0, 3},
      {"sphere with 8 holes", [](Mesh& m) { SMA::make_sphere_with_holes(m, 8, 8); }, -6, 0, 8},
      {"torus with 1 hole", [](Mesh& m) { SMA::make_torus_with_holes(m, 1, 24); }, -1, 1, 1},
      {"torus with 4 holes", [](Mesh& m) { SMA::make_torus_with_holes(m, 4, 24); }, -4, 1, 4},
      {"cone (half-angle 30 deg)", [](Mesh& m) { SMA::make_cone(m, 3.14159265358979 / 6, 10); }, 1, 0, 1},
  };

  bool all_expected = true;
  for (const Surface& s : surfaces) {
    Mesh mesh;
    s.make(mesh);
    all_expected = report(s, mesh) && all_expected;
    if (s.name == "genus 2" && !CGAL::IO::write_polygon_mesh("genus_2.off", mesh,
                                                             CGAL::parameters::stream_precision(17))) {
      std::cerr << "cannot write genus_2.off\n";
      return 1;
    }
  }
  std::cout << (all_expected ? "all surfaces have the expected topology\n"
                             : "some surfaces do NOT have the expected topology\n");
  return all_expected ? 0 : 1;
}
