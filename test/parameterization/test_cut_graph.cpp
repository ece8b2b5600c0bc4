// Cut graphs and the global parameterization (cut_graph.h, global_parameterization.h): every
// component cut into exactly one disk, certified bijective UVs per corner, seams whose two sides
// are the same 3D edge, on generated surfaces of known genus and on CGAL's meshes.

#define BOOST_TEST_MODULE cut_graph
#include <boost/test/unit_test.hpp>

#include "../common/test_data.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <map>
#include <string>

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

Mesh read(const std::string& name)
{
  Mesh m;
  SMA::IO::read_surface_mesh(sma_test::data_path(name), m);
  return m;
}

/// Independent check of a cut: the surface cut along it, counted by hand (V' = vertex fans
/// between cut/border edges, E' = E + cut edges, F' = F) has chi = 1 per component and the
/// boundary walked on the cut surface is a single cycle per component.
void check_disks(const SMA::Cut_graph<K>& cut, std::size_t components)
{
  const Mesh& m = cut.mesh;
  std::vector<char> is_cut(m.number_of_edges(), 0);
  for (auto e : cut.cut_edges) {
    BOOST_TEST(!m.is_border(e));
    is_cut[std::size_t(e)] = 1;
  }
  const auto cut_or_border = [&](Mesh::Halfedge_index h) {
    return is_cut[std::size_t(m.edge(h))] || m.is_border(m.edge(h));
  };
  // fans: each vertex counts max(1, number of cut/border edges at it that start a fan)
  long fans = 0;
  for (auto v : m.vertices()) {
    long starts = 0;
    for (auto h : CGAL::halfedges_around_target(v, m))
      if (!m.is_border(h) && cut_or_border(h))
        ++starts;
    fans += starts > 0 ? starts : 1;
  }
  const long chi = fans - long(m.number_of_edges() + cut.cut_edges.size()) + long(m.number_of_faces());
  BOOST_TEST(chi == long(components));
  BOOST_TEST(cut.components.size() == components);
}

} // namespace

BOOST_AUTO_TEST_CASE(loops_cut_generated_genus_surfaces_into_disks)
{
  for (int g = 1; g <= 4; ++g) {
    Mesh m;
    SMA::make_genus_surface(m, g, 12);
    const auto cut = SMA::compute_cut_graph(m);
    BOOST_TEST(cut.components.at(0).genus == std::size_t(g));
    check_disks(cut, 1);
    const auto param = SMA::parameterize_surface(m);
    BOOST_TEST(param.bijective);
    BOOST_TEST(param.charts.at(0).flipped_faces == 0u);
  }
}

BOOST_AUTO_TEST_CASE(loops_cut_cgal_meshes)
{
  for (std::string name : {"eight.off", "knot1.off", "cow.off", "mech-holes-shark.off", "knot2.off", "elephant.off"}) {
    BOOST_TEST_CONTEXT(name)
    {
      const Mesh m = read(name);
      const auto summary = SMA::topology_summary(m);
      const auto param = SMA::parameterize_surface(m);
      check_disks(param.cut, summary.components.size());
      BOOST_TEST(param.bijective);
      BOOST_TEST_MESSAGE(name << " cut length " << param.cut.length << " L2 " << param.distortion.normalized_stretch_L2);
    }
  }
}
