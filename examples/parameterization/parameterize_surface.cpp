// Global parameterization tour (thesis Sections 4.8-4.9): "my mesh has genus 2 (or several
// components, or holes): give me a cut and a UV map". Each component is cut open into a disk
// along a cut graph, mapped by a convex-combination map, and the charts are packed into the unit
// square; the UVs are per face corner, as CGAL::Seam_mesh keeps them.
//
// usage: example_parameterize_surface MESH...
// Exits with status 1 when a map is not certified bijective.

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

int main(int argc, char** argv)
{
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " MESH...\n";
    return 2;
  }
  bool all_bijective = true;
  for (int i = 1; i < argc; ++i) {
    Mesh mesh;
    SMA::IO::read_surface_mesh(argv[i], mesh);
    SMA::Global_parameterization_options options;
    options.map.weights = SMA::Weight_type::mean_value;
    const auto p = SMA::parameterize_surface(mesh, options);
    std::cout << argv[i] << ": " << p.charts.size() << " chart(s), cut length " << p.cut.length
              << ", bijective " << p.bijective << "\n";
    for (std::size_t k = 0; k < p.charts.size(); ++k) {
      const auto& c = p.cut.components[k];
      std::cout << "  chart " << k << ": genus " << c.genus << ", " << c.boundaries
                << " boundaries, schema " << p.charts[k].schema.word() << " ("
                << p.charts[k].schema.sides.size() << " sides, canonical "
                << p.charts[k].canonical_sides << "), normalised L2 stretch "
                << p.charts[k].distortion.normalized_stretch_L2 << "\n";
    }
    // The UV of the corner of face f at vertex v: p.corner_uv[h] for the halfedge h of f that
    // ends at v; the seams, for CGAL::Seam_mesh, are p.cut.cut_edges.
    all_bijective = all_bijective && p.bijective;
  }
  return all_bijective ? 0 : 1;
}
