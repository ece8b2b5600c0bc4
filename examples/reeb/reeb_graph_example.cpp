// The Reeb graph of a harmonic field on a mesh (CGAL's eight.off by default), two ways: exactly
// from the vertex order (pl_reeb_graph) and by slicing with iso-contours inserted into the mesh
// (extended_reeb_graph, Section 3.2.1 of the thesis). On a closed surface both have as many
// independent cycles as the surface has handles (Proposition 6).
//
//   example_reeb_graph [FILE] [LEVELS]
//
// Exits with 2 on bad input, 1 if a graph does not have genus-many cycles on a closed surface.

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/scalar_fields.h>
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

template <class Graph>
void print(const char* title, const Graph& g)
{
  std::cout << title << ": " << g.nodes.size() << " nodes (" << g.count(SMA::Reeb_node_kind::minimum)
            << " minima, " << g.count(SMA::Reeb_node_kind::saddle) << " saddles, "
            << g.count(SMA::Reeb_node_kind::maximum) << " maxima), " << g.arcs.size() << " arcs, "
            << g.cycle_count() << " cycles\n";
}

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/eight.off");
  const int levels = argc > 2 ? std::atoi(argv[2]) : 16;
  Mesh mesh;
  try {
    SMA::IO::read_surface_mesh(path, mesh);
    const auto topology = SMA::topology_summary(mesh);
    std::cout << path << ": genus " << topology.genus << ", " << topology.boundaries.size()
              << " boundaries\n";

    // a harmonic field with its minimum and maximum at two far-apart vertices
    auto f = mesh.add_property_map<Mesh::Vertex_index, double>("v:f", 0).first;
    SMA::harmonic_field_between_far_vertices(mesh, f);

    const auto pl = SMA::pl_reeb_graph(mesh, f); // the mesh is not modified
    print("exact PL Reeb graph", pl);

    SMA::Extended_reeb_options options;
    options.level_count = levels;
    const auto er = SMA::extended_reeb_graph(mesh, f, options); // inserts the contours
    std::cout << "extended Reeb graph: " << er.levels.size() << " levels ("
              << er.refinement_rounds << " refinement rounds), " << er.regions.size()
              << " regions, " << er.contours.size() << " contours\n";
    print("merged Reeb graph", er.graph);
    for (const auto& node : er.graph.nodes)
      std::cout << "  " << SMA::to_string(node.kind) << " area of "
                << er.regions[node.region].faces.size() << " faces, "
                << er.regions[node.region].boundary_components << " boundary components, at ("
                << node.position[0] << ", " << node.position[1] << ", " << node.position[2] << ")\n";
    if (topology.is_closed() &&
        (pl.cycle_count() != topology.genus || er.graph.cycle_count() != topology.genus)) {
      std::cerr << "the number of cycles differs from the genus\n";
      return 1;
    }
  } catch (const SMA::Invalid_input& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
