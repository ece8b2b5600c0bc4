// A family of cut graphs of one surface (thesis Figure 4.25): the greedy loops from one or
// several roots, Reeb meridians of several fields (harmonic between far vertices, heights along
// the three axes, geodesic distance from a vertex) with either meridian choice, and the harmonic
// meridians joined in every way (a tree, without bifurcations, from a source point, by the
// straight or Dijkstra links of each step's map). Each is a valid cut graph; the table gives its
// length, the L2 stretch of the map it leads to, and the size of its polygonal schema.
//
// usage: example_family_of_cuts MESH
// Exits with status 1 when a cut does not give a certified bijective map.

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/scalar_fields.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

struct Variant
{
  std::string name;
  SMA::Global_parameterization_options options;
};

std::vector<double> height(const Mesh& m, const K::Vector_3& direction)
{
  std::vector<double> f(m.number_of_vertices());
  SMA::height_field(m, direction, CGAL::make_property_map(f));
  return f;
}

int main(int argc, char** argv)
{
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " MESH\n";
    return 2;
  }
  Mesh mesh;
  SMA::IO::read_surface_mesh(argv[1], mesh);
  std::vector<Variant> variants;
  for (std::size_t roots : {1, 4, 16}) {
    Variant v{"loops, " + std::to_string(roots) + " root(s)", {}};
    v.options.cut.loop_roots = roots;
    variants.push_back(v);
  }
  std::vector<std::pair<std::string, std::vector<double>>> fields = {
      {"harmonic", {}},
      {"height x", height(mesh, {1, 0, 0})},
      {"height y", height(mesh, {0, 1, 0})},
      {"height z", height(mesh, {0, 0, 1})}};
  std::vector<double> geodesic(mesh.number_of_vertices());
  SMA::geodesic_distance_field(mesh, {*mesh.vertices().begin()}, CGAL::make_property_map(geodesic));
  fields.push_back({"geodesic from v0", geodesic});
  for (const auto& [name, field] : fields)
    for (bool shortest : {true, false}) {
      Variant v{"reeb " + name + (shortest ? ", shortest" : ", middle"), {}};
      v.options.cut.method = SMA::Cut_method::reeb_meridians;
      v.options.cut.field = field;
      v.options.cut.shortest_meridian = shortest;
      variants.push_back(v);
    }
  const std::vector<std::pair<std::string, SMA::Boundary_link>> joins = {
      {"no bifurcations", SMA::Boundary_link::no_bifurcations},
      {"source point", SMA::Boundary_link::source_point},
      {"straight links", SMA::Boundary_link::patch_links},
      {"Dijkstra links", SMA::Boundary_link::patch_links}};
  for (const auto& [name, link] : joins) {
    Variant v{"reeb harmonic, " + name, {}};
    v.options.cut.method = SMA::Cut_method::reeb_meridians;
    v.options.cut.link = link;
    if (name == "Dijkstra links")
      v.options.cut.patch_links.method = SMA::Link_method::dijkstra;
    variants.push_back(v);
  }
  std::printf("%-30s %10s %12s %8s %10s  %s\n", "cut", "length", "L2 stretch", "sides", "canonical", "method used");
  bool all_valid = true;
  for (const auto& v : variants) {
    const auto p = SMA::parameterize_surface(mesh, v.options);
    const auto& component = p.cut.components.front();
    std::printf("%-30s %10.4f %12.4g %8zu %10zu  %s%s%s\n", v.name.c_str(), p.cut.length,
                p.distortion.normalized_stretch_L2, p.charts.front().schema.sides.size(),
                p.charts.front().canonical_sides, SMA::to_string(component.method),
                component.fallback_reason.empty() ? "" : ": ", component.fallback_reason.c_str());
    all_valid = all_valid && p.bijective;
  }
  return all_valid ? 0 : 1;
}
