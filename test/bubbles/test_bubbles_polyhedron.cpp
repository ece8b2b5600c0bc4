// The blowing-bubbles classification on a CGAL::Polyhedron_3 (no index maps made by hand): its
// labels, written by vertex descriptor, and the descriptor form of the query give the answers of
// the same surface as a Surface_mesh.

#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <cmath>
#include <iterator>
#include <set>
#include <string>
#include <utility>
#include <vector>

BOOST_AUTO_TEST_SUITE(bubbles_polyhedron)

namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Polyhedron = CGAL::Polyhedron_3<K>;
using Pv = Polyhedron::Vertex_handle;

} // namespace

BOOST_AUTO_TEST_CASE(polyhedron_labels_and_query_by_descriptor)
{
  Mesh sm;
  SMA::make_torus(sm, 12);
  Polyhedron poly;
  std::vector<std::pair<Mesh::Vertex_index, Pv>> v2v;
  CGAL::copy_face_graph(sm, poly, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(v2v)));
  BOOST_REQUIRE_EQUAL(v2v.size(), sm.number_of_vertices());

  const std::vector<double> radii{0.2, 0.6, 1.2};
  const SMA::Bubble_classification from_mesh = SMA::classify_vertices(sm, radii);
  const SMA::Bubble_classification from_poly = SMA::classify_vertices(poly, radii);
  BOOST_CHECK_EQUAL(from_poly.vertex_count, poly.size_of_vertices());

  // the labels by descriptor agree vertex for vertex at every scale
  auto poly_labels = get(CGAL::dynamic_vertex_property_t<SMA::Bubble_label>(), poly);
  auto mesh_labels = sm.add_property_map<Mesh::Vertex_index, SMA::Bubble_label>("v:label").first;
  std::set<SMA::Bubble_label> seen;
  for (std::size_t scale = 0; scale < radii.size(); ++scale) {
    SMA::write_labels(poly, from_poly, scale, poly_labels);
    SMA::write_labels(sm, from_mesh, scale, mesh_labels);
    for (const auto& [v, w] : v2v) {
      BOOST_CHECK(get(poly_labels, w) == mesh_labels[v]);
      seen.insert(mesh_labels[v]);
    }
  }
  BOOST_REQUIRE(seen.size() >= 2); // the torus is not labelled uniformly: the query below selects

  // the query by descriptor: exactly the vertices with the label of the first vertex at scale 0
  SMA::write_labels(poly, from_poly, 0, poly_labels);
  const SMA::Bubble_label wanted = get(poly_labels, v2v.front().second);
  const std::string text = std::string("AND [") + SMA::label_letter(wanted) + ",*,*]";
  const auto matched = SMA::query_vertices(poly, SMA::parse_bubble_query(text, radii.size()), from_poly);
  std::set<Pv> expected;
  for (auto w : vertices(poly))
    if (get(poly_labels, w) == wanted)
      expected.insert(w);
  BOOST_CHECK(std::set<Pv>(matched.begin(), matched.end()) == expected);
  BOOST_CHECK(!matched.empty());
  // and the index form on the Surface_mesh finds as many
  BOOST_CHECK_EQUAL(SMA::query_vertices(SMA::parse_bubble_query(text, radii.size()), from_mesh).size(),
                    matched.size());

  // a classification of another mesh is refused
  Polyhedron smaller;
  SMA::make_sphere(smaller, 4);
  BOOST_CHECK_THROW(SMA::query_vertices(smaller, SMA::parse_bubble_query(text, radii.size()), from_poly),
                    SMA::Invalid_input);
}

// The public check of radii (the one `sma --radii` uses): the message names the failing radius.
BOOST_AUTO_TEST_CASE(check_radii_names_the_failing_radius)
{
  BOOST_CHECK_NO_THROW(SMA::check_radii({0.1, 0.2, 0.4}));
  const auto message = [](const std::vector<double>& radii) {
    try {
      SMA::check_radii(radii);
    } catch (const SMA::Invalid_input& e) {
      BOOST_CHECK(e.kind() == SMA::Error_kind::bad_parameter);
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  BOOST_CHECK_EQUAL(message({}), "no radius given");
  BOOST_CHECK_EQUAL(message({0.1, -2}), "radius 1 is -2; radii must be finite and positive");
  BOOST_CHECK_EQUAL(message({0.5, 0.25}), "radii must be strictly increasing (radius 1 = 0.25 follows 0.5)");
  BOOST_CHECK(message({0.1, std::nan("")}).find("radius 1 is nan") == 0);
}

BOOST_AUTO_TEST_SUITE_END()
