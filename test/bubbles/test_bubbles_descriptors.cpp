// The descriptor and property-map forms of the bubble segmentation results (write_patch_ids,
// persistence_class / refined_persistence_class by vertex descriptor, write_persistence_classes):
// known answers on a tube, the same answers through Surface_mesh and Polyhedron_3 and through a
// user vertex_index_map, and Invalid_input on mismatched or corrupted input.

#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <cstddef>
#include <iterator>
#include <map>
#include <utility>
#include <vector>

BOOST_AUTO_TEST_SUITE(bubbles_descriptors)

namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Polyhedron = CGAL::Polyhedron_3<K>;
using Pv = Polyhedron::Vertex_handle;

// The tube of the segmentation test: two curves at 3 of 4 scales in the middle, one at the ends.
const std::vector<double> tube_radii{0.05, 0.5, 0.6, 0.7};

Mesh make_tube()
{
  Mesh tube;
  SMA::make_cylinder(tube, 12, 0.1, 4);
  return tube;
}

Mesh::Vertex_index closest_vertex(const Mesh& tm, const Point& q)
{
  Mesh::Vertex_index best = *tm.vertices().begin();
  for (auto v : tm.vertices())
    if (CGAL::squared_distance(tm.point(v), q) < CGAL::squared_distance(tm.point(best), q))
      best = v;
  return best;
}

bool bad_parameter(const SMA::Invalid_input& e) { return e.kind() == SMA::Error_kind::bad_parameter; }

// True when the two labellings of the same vertices induce the same partition (ids may differ).
template <class A, class B>
bool same_partition(const std::vector<A>& a, const std::vector<B>& b)
{
  if (a.size() != b.size())
    return false;
  std::map<A, B> forward;
  std::map<B, A> backward;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto f = forward.emplace(a[i], b[i]).first;
    const auto g = backward.emplace(b[i], a[i]).first;
    if (f->second != b[i] || g->second != a[i])
      return false;
  }
  return true;
}

} // namespace

BOOST_AUTO_TEST_CASE(tube_classes_and_patch_ids_by_descriptor)
{
  Mesh tube = make_tube();
  const auto c = SMA::classify_vertices(tube, tube_radii);
  const auto mid = closest_vertex(tube, Point(0.1, 0, 2));
  const auto end = closest_vertex(tube, Point(0.1, 0, 0));

  // known answers: the middle of the tube is persistently handle-like, its ends are not
  BOOST_CHECK(SMA::persistence_class(tube, c, mid) == SMA::Persistence_class::two);
  BOOST_CHECK(SMA::persistence_class(tube, c, end) != SMA::Persistence_class::two);
  BOOST_CHECK(SMA::refined_persistence_class(tube, c, mid).persistence == SMA::Persistence_class::two);
  // at threshold 1 the middle (two curves at 3 of 4 scales only) is a transition vertex
  BOOST_CHECK(SMA::persistence_class(tube, c, mid, 1.0) == SMA::Persistence_class::transition);
  // the index forms (three arguments) still resolve to themselves
  BOOST_CHECK(SMA::persistence_class(c, std::size_t(mid), 0.75) == SMA::Persistence_class::two);
  BOOST_CHECK(SMA::refined_persistence_class(c, std::size_t(mid), SMA::Persistence_refinement()).same_class(
      SMA::refined_persistence_class(tube, c, mid, SMA::Persistence_refinement())));

  // the class map agrees with the index form at every vertex
  auto classes = tube.add_property_map<Mesh::Vertex_index, SMA::Persistence_class>("v:class").first;
  SMA::write_persistence_classes(tube, c, classes);
  std::size_t two = 0;
  for (auto v : tube.vertices()) {
    BOOST_CHECK(classes[v] == SMA::persistence_class(c, std::size_t(v)));
    two += classes[v] == SMA::Persistence_class::two;
  }
  BOOST_CHECK_GT(two, 0u);
  BOOST_CHECK_LT(two, tube.number_of_vertices());

  // the patch ids are vertex_patch by descriptor; the middle's patch is the single "two" patch
  const auto p = SMA::persistence_patches(tube, c);
  auto ids = tube.add_property_map<Mesh::Vertex_index, std::size_t>("v:patch").first;
  SMA::write_patch_ids(tube, p, ids);
  for (auto v : tube.vertices()) {
    BOOST_CHECK_EQUAL(ids[v], p.vertex_patch[std::size_t(v)]);
    BOOST_CHECK_EQUAL(p.patch_class[ids[v]], int(classes[v]));
  }
  BOOST_CHECK_EQUAL(p.patch_class[ids[mid]], int(SMA::Persistence_class::two));
  // an int map takes the ids too
  auto int_ids = tube.add_property_map<Mesh::Vertex_index, int>("v:patch_int").first;
  SMA::write_patch_ids(tube, SMA::label_patches(tube, c, 0), int_ids);
  for (auto v : tube.vertices())
    BOOST_CHECK_GE(int_ids[v], 0);
}

BOOST_AUTO_TEST_CASE(polyhedron_and_surface_mesh_agree)
{
  const Mesh tube = make_tube();
  Polyhedron poly;
  std::vector<std::pair<Mesh::Vertex_index, Pv>> v2v;
  CGAL::copy_face_graph(tube, poly, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(v2v)));
  BOOST_REQUIRE_EQUAL(v2v.size(), tube.number_of_vertices());
  const auto cm = SMA::classify_vertices(tube, tube_radii);
  const auto cp = SMA::classify_vertices(poly, tube_radii);

  auto poly_classes = get(CGAL::dynamic_vertex_property_t<SMA::Persistence_class>(), poly);
  SMA::write_persistence_classes(poly, cp, poly_classes);
  const auto pp = SMA::persistence_patches(poly, cp);
  const auto pm = SMA::persistence_patches(tube, cm);
  BOOST_CHECK_EQUAL(pp.patch_count, pm.patch_count);
  auto poly_ids = get(CGAL::dynamic_vertex_property_t<std::size_t>(), poly);
  SMA::write_patch_ids(poly, pp, poly_ids);

  std::vector<std::size_t> mesh_patch, poly_patch;
  for (const auto& [v, w] : v2v) {
    BOOST_CHECK(get(poly_classes, w) == SMA::persistence_class(cm, std::size_t(v)));
    BOOST_CHECK(SMA::persistence_class(poly, cp, w) == get(poly_classes, w));
    BOOST_CHECK(SMA::refined_persistence_class(poly, cp, w).same_class(
        SMA::refined_persistence_class(cm, std::size_t(v))));
    BOOST_CHECK_EQUAL(pp.patch_class[get(poly_ids, w)], pm.patch_class[pm.vertex_patch[std::size_t(v)]]);
    mesh_patch.push_back(pm.vertex_patch[std::size_t(v)]);
    poly_patch.push_back(get(poly_ids, w));
  }
  BOOST_CHECK(same_partition(mesh_patch, poly_patch));
}

BOOST_AUTO_TEST_CASE(user_vertex_index_map)
{
  // A reversed vertex index given to classify_vertices() and to the writers gives the classes of
  // the default index, vertex for vertex.
  Mesh tube = make_tube();
  auto reversed = tube.add_property_map<Mesh::Vertex_index, std::size_t>("v:reversed").first;
  const std::size_t n = tube.number_of_vertices();
  for (auto v : tube.vertices())
    reversed[v] = n - 1 - std::size_t(v);
  const auto np = CGAL::parameters::vertex_index_map(reversed);
  const auto cr = SMA::classify_vertices(tube, tube_radii, SMA::Bubble_options(), np);
  const auto cd = SMA::classify_vertices(tube, tube_radii);
  auto classes = tube.add_property_map<Mesh::Vertex_index, SMA::Persistence_class>("v:class").first;
  SMA::write_persistence_classes(tube, cr, classes, 0.75, np);
  const auto p = SMA::persistence_patches(tube, cr, 0.75, np);
  auto ids = tube.add_property_map<Mesh::Vertex_index, std::size_t>("v:patch").first;
  SMA::write_patch_ids(tube, p, ids, np);
  for (auto v : tube.vertices()) {
    BOOST_CHECK(classes[v] == SMA::persistence_class(cd, std::size_t(v)));
    BOOST_CHECK(SMA::persistence_class(tube, cr, v, 0.75, np) == classes[v]);
    BOOST_CHECK_EQUAL(ids[v], p.vertex_patch[reversed[v]]);
    BOOST_CHECK_EQUAL(p.patch_class[ids[v]], int(classes[v]));
  }
}

BOOST_AUTO_TEST_CASE(mismatched_and_corrupted_input)
{
  Mesh tube = make_tube();
  Mesh sphere;
  SMA::make_sphere(sphere, 4);
  const auto c = SMA::classify_vertices(tube, tube_radii);
  const auto s = SMA::classify_vertices(sphere, {0.3});
  const auto v = *tube.vertices().begin();

  // a classification of another mesh
  BOOST_CHECK_EXCEPTION(SMA::persistence_class(tube, s, v), SMA::Invalid_input, bad_parameter);
  BOOST_CHECK_EXCEPTION(SMA::refined_persistence_class(tube, s, v), SMA::Invalid_input, bad_parameter);
  auto classes = tube.add_property_map<Mesh::Vertex_index, SMA::Persistence_class>("v:class").first;
  BOOST_CHECK_EXCEPTION(SMA::write_persistence_classes(tube, s, classes), SMA::Invalid_input, bad_parameter);
  // a threshold that is no majority, breakpoints out of order
  BOOST_CHECK_EXCEPTION(SMA::persistence_class(tube, c, v, 0.4), SMA::Invalid_input, bad_parameter);
  BOOST_CHECK_EXCEPTION(SMA::write_persistence_classes(tube, c, classes, 1.5), SMA::Invalid_input, bad_parameter);
  SMA::Persistence_refinement unsorted;
  unsorted.length_ratio_breaks = {2.0, 1.0};
  BOOST_CHECK_EXCEPTION(SMA::refined_persistence_class(tube, c, v, unsorted), SMA::Invalid_input, bad_parameter);

  // patches of another mesh, and patches whose ids exceed their count
  auto ids = tube.add_property_map<Mesh::Vertex_index, std::size_t>("v:patch").first;
  BOOST_CHECK_EXCEPTION(SMA::write_patch_ids(tube, SMA::label_patches(sphere, s, 0), ids), SMA::Invalid_input,
                        bad_parameter);
  auto corrupted = SMA::persistence_patches(tube, c);
  corrupted.vertex_patch.back() = corrupted.patch_count;
  BOOST_CHECK_EXCEPTION(SMA::write_patch_ids(tube, corrupted, ids), SMA::Invalid_input, bad_parameter);
  // (a vertex_index_map outside [0, V) is refused by CGAL's own check of the map, an assertion)
}

BOOST_AUTO_TEST_SUITE_END()
