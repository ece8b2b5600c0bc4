// The comparison of Table 4.2 of the thesis on our data: for genus-0 patches with several
// boundaries, the cut length and the normalised L2 stretch of the final map for each way of
// joining the boundaries (bifurcations admitted, not admitted, through a source point) and for
// the Dijkstra cut (lambda = 1: length only; lambda = 0.5: length and stretch).
// Prints a Markdown table (used by doc/pages/parameterization.md).
//
// usage: example_compare_cuts [PATCH.off ...]   (the pants and spheres with 4 and 6 holes are
// always included). Exits with status 1 when a final map is not certified bijective.

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/patch_parameterization.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

int main(int argc, char** argv)
{
  std::vector<std::pair<std::string, Mesh>> patches;
  for (int k : {3, 4, 6}) {
    Mesh m;
    SMA::make_sphere_with_holes(m, k, 8);
    patches.emplace_back(k == 3 ? "pants (sphere, 3 holes)" : "sphere, " + std::to_string(k) + " holes",
                         std::move(m));
  }
  for (int i = 1; i < argc; ++i) {
    Mesh m;
    SMA::IO::read_surface_mesh(argv[i], m);
    std::string name = argv[i];
    patches.emplace_back(name.substr(name.find_last_of('/') + 1), std::move(m));
  }
  std::printf("| patch | faces | boundaries | cut | cut length | L2 stretch (normalised) | inserted vertices |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  bool all_bijective = true;
  for (const auto& [name, mesh] : patches) {
    // The source vertex: the first vertex of the longest boundary.
    const auto summary = SMA::topology_summary(mesh);
    std::size_t longest = 0;
    for (std::size_t l = 1; l < summary.boundaries.size(); ++l)
      if (summary.boundaries[l].length > summary.boundaries[longest].length)
        longest = l;
    const auto source = mesh.source(summary.boundaries[longest].halfedges.front());
    for (int option = 0; option < 5; ++option) {
      SMA::Patch_options options;
      const char* label = "bifurcations";
      if (option == 1)
        options.mode = SMA::Link_mode::no_bifurcations, label = "no bifurcations";
      if (option == 2)
        options.mode = SMA::Link_mode::source_point, label = "source point";
      if (option == 3)
        options.method = SMA::Link_method::dijkstra, label = "Dijkstra, lambda = 1";
      if (option == 4)
        options.method = SMA::Link_method::dijkstra, options.dijkstra_lambda = 0.5,
        label = "Dijkstra, lambda = 0.5";
      // the source vertex is read by Link_mode::source_point only
      const auto r = SMA::parameterize_patch(mesh, options, SMA::named_parameters::source_vertex(source));
      all_bijective = all_bijective && r.bijective;
      std::printf("| %s | %zu | %zu | %s | %.3f | %.3f | %zu |\n", name.c_str(),
                  std::size_t(mesh.number_of_faces()), summary.boundaries.size(), label, r.cut_length,
                  r.distortion.normalized_stretch_L2, r.inserted_vertices);
    }
  }
  return all_bijective ? 0 : 1;
}
