// Homotopic shortening of cut graphs (Cut_graph_options::shorten, internal/cut_graph/shortening.h):
// the shortened cut still opens every component into one disk, is never longer, gives back the
// genus, and is strictly shorter on a deliberately long cut whose shortest answer is known.

#include <boost/test/unit_test.hpp>

#include "../common/data_mesh.h"

#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(cut_shortening)

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

SMA::Cut_graph<K> cut_of(const Mesh& m, SMA::Cut_method method, bool shorten, std::size_t roots = 4)
{
  SMA::Cut_graph_options options;
  options.method = method;
  options.shorten = shorten;
  options.loop_roots = roots;
  return SMA::compute_cut_graph(m, options);
}

/// The cut is a cut graph of the right genus: the mesh cut along it is one disk per component,
/// the graph with the border has chi = chi(surface) - 1 per component (so the genus is
/// (components - boundaries - V + E) / 2 from the graph alone), the curves cover it once, and
/// each meridian left is still cut.
void check_cut_graph(const SMA::Cut_graph<K>& cut, long genus)
{
  const Mesh& m = cut.mesh;
  std::vector<char> is_cut(m.number_of_edges(), 0);
  double length = 0;
  for (auto e : cut.cut_edges) {
    is_cut[std::size_t(e)] = 1;
    length += std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1)))));
  }
  BOOST_TEST(length == cut.length, boost::test_tools::tolerance(1e-9));
  const auto opened = SMA::internal::cut_graph::cut_along<K>(m, is_cut);
  const auto summary = SMA::topology_summary(opened.mesh);
  const std::size_t components = cut.components.size();
  BOOST_TEST(summary.components.size() == components);
  BOOST_TEST(summary.genus == 0);
  BOOST_TEST(summary.boundaries.size() == components);
  for (const auto& c : summary.components)
    BOOST_TEST(c.boundaries == 1u);
  std::set<std::size_t> graph_vertices;
  long graph_edges = 0, boundaries = 0, recorded_genus = 0;
  for (auto e : m.edges())
    if (is_cut[std::size_t(e)] || m.is_border(e)) {
      ++graph_edges;
      graph_vertices.insert(std::size_t(m.vertex(e, 0)));
      graph_vertices.insert(std::size_t(m.vertex(e, 1)));
    }
  for (const auto& c : cut.components) {
    boundaries += long(c.boundaries);
    recorded_genus += long(c.genus);
  }
  BOOST_TEST((long(components) - boundaries - long(graph_vertices.size()) + graph_edges) == 2 * genus);
  BOOST_TEST(recorded_genus == genus);
  std::size_t curve_edges = 0, meridians = 0, recorded_meridians = 0;
  for (const auto& curve : cut.curves) {
    const std::size_t n = curve.vertices.size();
    curve_edges += curve.closed ? n : n - 1;
    if (curve.kind != SMA::Cut_curve_kind::meridian)
      continue;
    ++meridians;
    for (std::size_t i = 0; i < n; ++i)
      BOOST_TEST(is_cut[std::size_t(m.edge(m.halfedge(curve.vertices[i], curve.vertices[(i + 1) % n])))]);
  }
  BOOST_TEST(curve_edges == cut.cut_edges.size());
  for (const auto& c : cut.components)
    recorded_meridians += c.meridians;
  BOOST_TEST(meridians == recorded_meridians);
}

/// Both methods, shortened and not: cut graphs of the genus, the shortened one never longer.
void check_shortening(const Mesh& m, long genus)
{
  for (auto method : {SMA::Cut_method::shortest_loops, SMA::Cut_method::reeb_meridians}) {
    BOOST_TEST_CONTEXT("method " << SMA::to_string(method))
    {
      const auto plain = cut_of(m, method, false);
      const auto shortened = cut_of(m, method, true);
      check_cut_graph(plain, genus);
      check_cut_graph(shortened, genus);
      BOOST_TEST(shortened.length <= plain.length);
      std::size_t replaced = 0;
      for (const auto& c : shortened.components)
        replaced += c.shortened_branches;
      if (replaced == 0)
        BOOST_TEST(shortened.length == plain.length);
      for (const auto& c : plain.components)
        BOOST_TEST(c.shortened_branches == 0u);
    }
  }
}

/// A tube of radius 1 and height `height`, `rings` + 1 rings of `around` vertices, each quad
/// (j, i), (j + 1, i), (j + 1, i + 1), (j, i + 1) split along its diagonal from (j, i).
Mesh grid_tube(int around, int rings, double height)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < around; ++j) {
      const double a = 2 * CGAL_PI * j / around;
      v.push_back(m.add_vertex(K::Point_3(std::cos(a), std::sin(a), height * i / rings)));
    }
  const auto at = [&](int j, int i) { return v[std::size_t(i * around + (j % around))]; };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < around; ++j) {
      m.add_face(at(j, i), at(j + 1, i), at(j + 1, i + 1));
      m.add_face(at(j, i), at(j + 1, i + 1), at(j, i + 1));
    }
  return m;
}

} // namespace

BOOST_AUTO_TEST_CASE(cgal_meshes_stay_cut_graphs)
{
  check_shortening(sma_test::read_data_mesh<Mesh>("eight.off"), 2);
  check_shortening(sma_test::read_data_mesh<Mesh>("knot1.off"), 1);
}

BOOST_AUTO_TEST_CASE(femur_and_bordered_shark)
{
  const Mesh femur = sma_test::read_data_mesh<Mesh>("femur.off");
  check_shortening(femur, SMA::topology_summary(femur).genus);
  const Mesh shark = sma_test::read_data_mesh<Mesh>("mech-holes-shark.off");
  BOOST_TEST(!SMA::topology_summary(shark).is_closed());
  check_shortening(shark, SMA::topology_summary(shark).genus);
}

BOOST_AUTO_TEST_CASE(generated_genus_2_with_holes)
{
  Mesh m;
  SMA::make_genus_surface_with_holes(m, 2, 3, 12);
  check_shortening(m, 2);
}

// A staircase from the bottom ring to the top one: cut along it the tube is a disk. Every path
// from one ring to the other rises by `height`, and the vertical edges do it with no more, so the
// shortened cut is `height` long: one branch replaced, then nothing shorter.
BOOST_AUTO_TEST_CASE(long_cut_on_a_tube_becomes_vertical)
{
  namespace C = SMA::internal::cut_graph;
  const int around = 12, rings = 4;
  const double height = 2;
  const Mesh m = grid_tube(around, rings, height);
  const auto vertex = [&](int j, int i) { return Mesh::Vertex_index(Mesh::size_type(i * around + j)); };
  std::vector<char> cut(m.number_of_edges(), 0);
  const auto cut_edge = [&](int j0, int i0, int j1, int i1) {
    cut[std::size_t(m.edge(m.halfedge(vertex(j0, i0), vertex(j1, i1))))] = 1;
  };
  cut_edge(0, 0, 0, 1);
  for (int j = 0; j < 4; ++j)
    cut_edge(j, 1, j + 1, 1);
  for (int i = 1; i < rings; ++i)
    cut_edge(4, i, 4, i + 1);
  const std::vector<double> length = C::edge_lengths(m);
  const auto cut_length = [&] {
    double l = 0;
    for (std::size_t e = 0; e < cut.size(); ++e)
      l += cut[e] ? length[e] : 0;
    return l;
  };
  BOOST_TEST(C::is_one_disk(C::cut_along<K>(m, cut)));
  const double before = cut_length();
  BOOST_TEST(before > height + 1);
  BOOST_TEST(C::shorten_cut<K>(m, length, cut) == 1u);
  BOOST_TEST(C::is_one_disk(C::cut_along<K>(m, cut)));
  BOOST_TEST(cut_length() == height, boost::test_tools::tolerance(1e-12));
  std::size_t edges = 0;
  for (char c : cut)
    edges += c ? 1 : 0;
  BOOST_TEST(edges == std::size_t(rings));
  BOOST_TEST(C::shorten_cut<K>(m, length, cut) == 0u); // already shortest: nothing replaced
}

// The loops from one root only are longer than from four on eight.off; shortened, they are no
// longer, and still a cut graph of genus 2.
BOOST_AUTO_TEST_CASE(one_root_loops)
{
  const Mesh m = sma_test::read_data_mesh<Mesh>("eight.off");
  const auto plain = cut_of(m, SMA::Cut_method::shortest_loops, false, 1);
  const auto shortened = cut_of(m, SMA::Cut_method::shortest_loops, true, 1);
  check_cut_graph(shortened, 2);
  BOOST_TEST(shortened.length <= plain.length);
}

BOOST_AUTO_TEST_CASE(parameterize_surface_with_shorten_is_bijective)
{
  Mesh holes;
  SMA::make_genus_surface_with_holes(holes, 2, 3, 12);
  for (const Mesh* m : {&holes}) {
    for (auto method : {SMA::Cut_method::shortest_loops, SMA::Cut_method::reeb_meridians}) {
      SMA::Global_parameterization_options options;
      options.cut.method = method;
      options.cut.shorten = true;
      const auto result = SMA::parameterize_surface(*m, options);
      BOOST_TEST(result.bijective);
      check_cut_graph(result.cut, 2);
    }
  }
  const Mesh eight = sma_test::read_data_mesh<Mesh>("eight.off");
  SMA::Global_parameterization_options options;
  options.cut.method = SMA::Cut_method::reeb_meridians;
  options.cut.shorten = true;
  const auto result = SMA::parameterize_surface(eight, options);
  BOOST_TEST(result.bijective);
  check_cut_graph(result.cut, 2);
}

// The stretch branches of parameterize_surface() grow from the shortened Reeb cut: on
// elephant.off the first one lowers the stretch, and the map stays certified.
BOOST_AUTO_TEST_CASE(stretch_branches_on_a_shortened_cut)
{
  const Mesh elephant = sma_test::read_data_mesh<Mesh>("elephant.off");
  SMA::Global_parameterization_options options;
  options.cut.method = SMA::Cut_method::reeb_meridians;
  options.cut.shorten = true;
  options.stretch_branches = 1;
  const auto result = SMA::parameterize_surface(elephant, options);
  BOOST_TEST(result.bijective);
  BOOST_TEST(result.cut.components.front().stretch_branches == 1u);
  BOOST_TEST(result.cut.components.front().shortened_branches > 0u);
  check_cut_graph(result.cut, 3);
}

BOOST_AUTO_TEST_SUITE_END()
