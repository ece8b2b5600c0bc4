// Tests of duality.h and smoothing.h in double precision (Epick): the barycentric dual, the
// identities of Proposition 3, the linear and least-squares reconstructions, and the three
// smoothers, against invariants, analytic values and independent computations.

#include <boost/test/unit_test.hpp>

#include "duality_test_utils.h"

#include <CGAL/Surface_mesh_analysis/duality.h>
#include <CGAL/Surface_mesh_analysis/smoothing.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

BOOST_AUTO_TEST_SUITE(duality)

namespace SMA = CGAL::Surface_mesh_analysis;
namespace PMP = CGAL::Polygon_mesh_processing;
using namespace sma_test;
using Point = Epick::Point_3;
using Vector = Epick::Vector_3;
using Dual = CGAL::Surface_mesh<Point>;

namespace {

double diagonal(const Mesh& m)
{
  const auto b = PMP::bbox(m);
  return std::sqrt(std::pow(b.xmax() - b.xmin(), 2) + std::pow(b.ymax() - b.ymin(), 2) +
                   std::pow(b.zmax() - b.zmin(), 2));
}

Mesh sphere(int n) { Mesh m; SMA::make_sphere(m, n, 1.0); return m; }
Mesh torus(int n) { Mesh m; SMA::make_torus(m, n, 1.0, 0.4); return m; }
Mesh genus2() { Mesh m; SMA::make_genus_surface(m, 2, 12); return m; }
Mesh disk() { Mesh m; SMA::make_disk(m, 8, 1.0); return m; }

template <class Kind>
void check_throws(Kind kind, const std::function<void()>& f)
{
  try {
    f();
  } catch (const SMA::Invalid_input& e) {
    BOOST_TEST(int(e.kind()) == int(kind), "kind " << SMA::to_string(e.kind()) << ": " << e.what());
    return;
  }
  BOOST_FAIL("no Invalid_input thrown");
}

void check_dual_invariants(const Mesh& tm)
{
  Dual dual;
  const auto corr = SMA::dual_mesh(tm, dual);
  const auto primal = SMA::topology_summary(tm);
  BOOST_TEST(dual.number_of_vertices() == tm.number_of_faces());
  BOOST_TEST(dual.number_of_edges() == tm.number_of_edges());
  BOOST_TEST(dual.number_of_faces() == tm.number_of_vertices());
  BOOST_TEST(SMA::euler_characteristic(dual) == primal.euler_characteristic);
  BOOST_TEST(SMA::genus(dual) == primal.genus);
  BOOST_TEST(CGAL::is_closed(dual));
  // Table 1.1: every dual vertex of a closed mesh has three links; the dual face of v has
  // valence(v) sides
  const auto stats = SMA::dual_statistics(dual);
  BOOST_TEST(stats.vertex_degrees.size() == 4u);
  BOOST_TEST(stats.vertex_degrees[3] == tm.number_of_faces());
  std::map<std::size_t, std::size_t> valences;
  for (auto v : tm.vertices())
    ++valences[tm.degree(v)];
  for (const auto& [k, count] : valences)
    BOOST_TEST(stats.face_degrees.at(k) == count);
  std::size_t classes = 0;
  for (auto c : stats.face_classes)
    classes += c;
  BOOST_TEST(classes == tm.number_of_vertices());
  BOOST_TEST(stats.face_classes[2] == valences[6]);
  // correspondence: dual points are the barycenters, dual faces have valence(v) sides
  for (auto f : tm.faces()) {
    const auto h = tm.halfedge(f);
    const Point c = CGAL::centroid(tm.point(tm.source(h)), tm.point(tm.target(h)),
                                   tm.point(tm.target(tm.next(h))));
    BOOST_TEST(dual.point(corr.dual_vertex[std::size_t(f)]) == c);
    BOOST_TEST(corr.primal_face[std::size_t(corr.dual_vertex[std::size_t(f)])] == f);
  }
  for (auto v : tm.vertices()) {
    const auto df = corr.dual_face[std::size_t(v)];
    BOOST_TEST(CGAL::halfedges_around_face(dual.halfedge(df), dual).size() == tm.degree(v));
    BOOST_TEST(corr.primal_vertex[std::size_t(df)] == v);
  }
  // orientation: the dual face of v turns the same way as the faces around v (Newell normal of
  // the dual face has a positive dot product with the sum of the primal face normals)
  for (auto v : tm.vertices()) {
    Vector newell(0, 0, 0), normals(0, 0, 0);
    std::vector<Point> ring;
    for (auto w : CGAL::vertices_around_face(dual.halfedge(corr.dual_face[std::size_t(v)]), dual))
      ring.push_back(dual.point(w));
    for (std::size_t i = 0; i < ring.size(); ++i)
      newell = newell + CGAL::cross_product(ring[i] - CGAL::ORIGIN, ring[(i + 1) % ring.size()] - CGAL::ORIGIN);
    for (auto f : CGAL::faces_around_target(tm.halfedge(v), tm))
      normals = normals + PMP::compute_face_normal(f, tm);
    BOOST_TEST(newell * normals > 0);
  }
}

} // namespace

BOOST_AUTO_TEST_SUITE(dual_mesh_suite)

BOOST_AUTO_TEST_CASE(closed_meshes_keep_euler_characteristic_and_have_three_links)
{
  const Mesh cow = read_data_mesh("cow.off");
  BOOST_TEST(cow.number_of_vertices() == 2904u);
  BOOST_TEST(cow.number_of_faces() == 5804u);
  check_dual_invariants(cow);
  check_dual_invariants(sphere(4));
  check_dual_invariants(torus(12));
  check_dual_invariants(genus2());
}

BOOST_AUTO_TEST_CASE(border_vertices_have_no_dual_face)
{
  const Mesh m = disk();
  Dual dual;
  const auto corr = SMA::dual_mesh(m, dual);
  std::size_t interior = 0;
  for (auto v : m.vertices()) {
    const bool border = bool(CGAL::is_border(v, m));
    interior += !border;
    BOOST_TEST((corr.dual_face[std::size_t(v)] == Dual::null_face()) == border);
  }
  BOOST_TEST(dual.number_of_faces() == interior);
  BOOST_TEST(dual.number_of_vertices() == m.number_of_faces());
  BOOST_TEST(!CGAL::is_closed(dual));
  // each dual vertex has one dual edge per primal edge of its face with an interior end point
  for (auto f : m.faces()) {
    std::size_t expected = 0;
    for (auto h : CGAL::halfedges_around_face(m.halfedge(f), m))
      expected += !CGAL::is_border(m.source(h), m) || !CGAL::is_border(m.target(h), m);
    const auto d = corr.dual_vertex[std::size_t(f)];
    const std::size_t degree = dual.halfedge(d) == Dual::null_halfedge() ? 0 : dual.degree(d);
    BOOST_TEST(degree == expected);
  }
}

BOOST_AUTO_TEST_CASE(bad_input_is_rejected)
{
  Mesh empty;
  Dual dual;
  check_throws(SMA::Error_kind::empty_mesh, [&] { SMA::dual_mesh(empty, dual); });
  Mesh quad;
  auto a = quad.add_vertex(Point(0, 0, 0)), b = quad.add_vertex(Point(1, 0, 0)),
       c = quad.add_vertex(Point(1, 1, 0)), d = quad.add_vertex(Point(0, 1, 0));
  quad.add_face(a, b, c, d);
  check_throws(SMA::Error_kind::not_triangle_mesh, [&] { SMA::dual_mesh(quad, dual); });
  Mesh nan = sphere(1);
  nan.point(*nan.vertices().begin()) = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  check_throws(SMA::Error_kind::non_finite_coordinates, [&] { SMA::dual_mesh(nan, dual); });
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(proposition_3)

BOOST_AUTO_TEST_CASE(residuals_vanish_up_to_rounding)
{
  for (const Mesh& m : {read_data_mesh("cow.off"), read_data_mesh("armadillo.off"), sphere(5),
                        torus(16), genus2(), disk()}) {
    const auto residuals = SMA::one_ring_residuals(m);
    std::size_t interior = 0, odd = 0;
    for (auto v : m.vertices())
      interior += !CGAL::is_border(v, m);
    BOOST_TEST(residuals.size() == interior);
    double worst = 0;
    for (const auto& r : residuals) {
      BOOST_TEST(r.valence == m.degree(r.vertex));
      odd += r.valence % 2;
      worst = (std::max)(worst, std::sqrt(r.residual.squared_length()));
    }
    BOOST_TEST(worst <= 1e-12 * diagonal(m), "max residual " << worst);
    BOOST_TEST_MESSAGE("max residual " << worst << " of bbox " << diagonal(m) << ", odd " << odd);
  }
}

BOOST_AUTO_TEST_CASE(a_moved_vertex_breaks_the_identities_of_its_neighbours)
{
  Mesh m = read_data_mesh("cow.off");
  const Mesh original = m;
  const auto v = *m.vertices().begin();
  m.point(v) = m.point(v) + Vector(1e-3, 0, 0);
  const auto moved = SMA::one_ring_residuals(m);
  // barycenters are recomputed from the moved mesh: the identities still hold everywhere (they
  // hold for every mesh), so compare instead against the barycenters of the original mesh
  const auto b = SMA::face_barycenters(original);
  std::size_t broken = 0;
  for (auto w : m.vertices()) {
    std::size_t k = 0;
    auto bary = [&](auto f) { return b[std::size_t(f)]; };
    const auto r = SMA::internal::duality::one_ring_residual<Vector>(w, m, bary, m.points(), k);
    broken += std::sqrt(r.squared_length()) > 1e-6;
  }
  for (const auto& r : moved)
    BOOST_TEST(std::sqrt(r.residual.squared_length()) <= 1e-12 * diagonal(m));
  // with the original barycenters, (1.2) breaks at the odd vertices whose x_v or x_w moved, and
  // nowhere else: the identities are local
  std::size_t expected = 0;
  for (auto w : m.vertices())
    expected += m.degree(w) % 2 == 1 && (w == v || m.source(m.halfedge(w)) == v);
  BOOST_TEST(expected >= 1u);
  BOOST_TEST(broken == expected);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(reconstruction)

BOOST_AUTO_TEST_CASE(cow_from_its_dual_in_doubles)
{
  const Mesh cow = read_data_mesh("cow.off");
  Dual dual;
  SMA::dual_mesh(cow, dual);
  Mesh out;
  const auto r = SMA::reconstruct_from_dual(dual, out);
  BOOST_TEST(out.number_of_vertices() == cow.number_of_vertices());
  BOOST_TEST(out.number_of_faces() == cow.number_of_faces());
  BOOST_TEST(r.report.steps == cow.number_of_faces());
  BOOST_TEST(r.report.starts.size() == 1u);
  BOOST_TEST(int(r.report.starts[0].method) == int(SMA::Reconstruction_report::Start_method::odd_valence_edge));
  BOOST_TEST(r.report.starts[0].valence_v % 2 == 1u);
  BOOST_TEST(r.report.starts[0].valence_w % 2 == 1u);
  // same connectivity, same orientation: face i of out is face i of cow, rotated
  for (auto f : cow.faces()) {
    std::vector<std::size_t> a, b;
    for (auto v : CGAL::vertices_around_face(cow.halfedge(f), cow))
      a.push_back(std::size_t(v));
    for (auto v : CGAL::vertices_around_face(out.halfedge(f), out))
      b.push_back(std::size_t(v));
    std::rotate(b.begin(), std::find(b.begin(), b.end(), a[0]), b.end());
    BOOST_TEST(a == b, "face " << std::size_t(f));
  }
  const auto d = SMA::mesh_deviation(cow, out);
  BOOST_TEST(d.max_vertex_distance <= 1e-9 * diagonal(cow), "max vertex error " << d.max_vertex_distance);
  BOOST_TEST_MESSAGE("cow: max vertex error in doubles " << d.max_vertex_distance
                     << ", max face residual " << r.report.max_face_residual);
}

BOOST_AUTO_TEST_CASE(with_boundary_from_barycenters)
{
  // a disk whose interior vertices all have even valence is 3-colourable: not determined
  {
    const Mesh d = disk();
    for (auto v : d.vertices())
      BOOST_TEST((CGAL::is_border(v, d) || d.degree(v) % 2 == 0));
    const auto b = SMA::face_barycenters(d);
    Mesh out = d;
    check_throws(SMA::Error_kind::wrong_topology, [&] {
      SMA::reconstruct_geometry_from_barycenters(out, CGAL::make_property_map(b));
    });
  }
  Mesh m;
  SMA::make_sphere_with_holes(m, 3, 8, 1.0);
  BOOST_TEST(SMA::topology_summary(m).boundaries.size() == 3u);
  const auto b = SMA::face_barycenters(m);
  Mesh out = m;
  for (auto v : out.vertices())
    out.point(v) = Point(0, 0, 0);
  const auto report = SMA::reconstruct_geometry_from_barycenters(
      out, CGAL::make_property_map(b), SMA::Reconstruction_options());
  BOOST_TEST(report.steps == m.number_of_faces());
  const auto d = SMA::mesh_deviation(m, out);
  BOOST_TEST(d.max_vertex_distance <= 1e-10, "max vertex error " << d.max_vertex_distance);
}

BOOST_AUTO_TEST_CASE(symbolic_start_when_no_odd_edge)
{
  // icosphere with n = 2: the 12 vertices of valence 5 are not adjacent
  const Mesh m = sphere(2);
  for (auto e : m.edges())
    BOOST_TEST((m.degree(m.vertex(e, 0)) % 2 == 0 || m.degree(m.vertex(e, 1)) % 2 == 0));
  Dual dual;
  SMA::dual_mesh(m, dual);
  Mesh out;
  const auto r = SMA::reconstruct_from_dual(dual, out);
  BOOST_TEST(int(r.report.starts.at(0).method) == int(SMA::Reconstruction_report::Start_method::symbolic));
  BOOST_TEST(SMA::mesh_deviation(m, out).max_vertex_distance <= 1e-9);
}

BOOST_AUTO_TEST_CASE(large_icosphere_with_doubles_is_rejected_by_the_residual_check)
{
  // On an icosphere of resolution 26 (no edge of two odd-valence vertices: a symbolic start),
  // S and T are fixed early, but the propagation (1.3) in doubles amplifies rounding beyond the
  // tolerance: the documented residual error must come, not a silently wrong mesh, and the
  // mesh must be left as it was.
  const Mesh m = sphere(26);
  for (auto e : m.edges())
    BOOST_TEST_REQUIRE((m.degree(m.vertex(e, 0)) % 2 == 0 || m.degree(m.vertex(e, 1)) % 2 == 0));
  const auto b = SMA::face_barycenters(m);
  Mesh out = m;
  for (auto v : out.vertices())
    out.point(v) = Point(0, 0, 0);
  try {
    SMA::reconstruct_geometry_from_barycenters(out, CGAL::make_property_map(b));
    BOOST_FAIL("no Invalid_input thrown");
  } catch (const SMA::Invalid_input& e) {
    BOOST_TEST(int(e.kind()) == int(SMA::Error_kind::bad_parameter), SMA::to_string(e.kind()));
    BOOST_TEST(std::string(e.what()).find("rounding errors of the doubles were amplified") != std::string::npos,
               e.what());
  }
  for (auto v : out.vertices())
    BOOST_TEST(out.point(v) == Point(0, 0, 0));
}

BOOST_AUTO_TEST_CASE(tolerance_is_relative_to_the_barycenters_box)
{
  // One barycenter of the cow moved: the largest residual r is known from an unvalidated run,
  // and the tolerance relative to the diagonal of the barycenters' box (computed here) must
  // accept r just above r / diagonal and reject it just below. The sweep compares first with a
  // lower bound of the diagonal (the distance between the first and the last face's barycenters)
  // and computes the box only when that bound is too small: both tolerances below are in that
  // case, so that the second pass decides.
  const Mesh cow = read_data_mesh("cow.off");
  auto b = SMA::face_barycenters(cow);
  b[b.size() / 3] = b[b.size() / 3] + Vector(1e-6, -2e-6, 1e-6);
  SMA::Reconstruction_options unvalidated;
  unvalidated.validate = false;
  Mesh out = cow;
  const double r = SMA::reconstruct_geometry_from_barycenters(out, CGAL::make_property_map(b), unvalidated)
                       .max_face_residual;
  BOOST_TEST_REQUIRE(r > 0.0);
  CGAL::Bbox_3 box;
  for (const Point& p : b)
    box += p.bbox();
  const double box_diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                        CGAL::square(box.zmax() - box.zmin()));
  const double first_to_last = std::sqrt(CGAL::squared_distance(b.front(), b.back()));
  SMA::Reconstruction_options accepting, rejecting;
  accepting.relative_tolerance = 1.01 * r / box_diagonal;
  rejecting.relative_tolerance = 0.99 * r / box_diagonal;
  BOOST_TEST_REQUIRE(accepting.relative_tolerance * first_to_last < r);
  out = cow;
  const auto report = SMA::reconstruct_geometry_from_barycenters(out, CGAL::make_property_map(b), accepting);
  BOOST_TEST(report.max_face_residual == r);
  out = cow;
  check_throws(SMA::Error_kind::bad_parameter, [&] {
    SMA::reconstruct_geometry_from_barycenters(out, CGAL::make_property_map(b), rejecting);
  });
  BOOST_TEST(SMA::mesh_deviation(cow, out).max_vertex_distance == 0.0); // left unchanged
}

BOOST_AUTO_TEST_CASE(non_finite_barycenters_are_rejected)
{
  // the sweep only sums the coordinates and looks for the culprit when the sum is not finite:
  // the face named must be the one, wherever it is, and a sum that merely overflows must not
  // reject finite barycenters
  const Mesh m = torus(12);
  const auto clean = SMA::face_barycenters(m);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = HUGE_VAL;
  for (const std::size_t k : {std::size_t(0), clean.size() / 2, clean.size() - 1})
    for (const Point bad : {Point(nan, 0, 0), Point(0, 0, -inf)}) {
      auto b = clean;
      b[k] = bad;
      Mesh out = m;
      try {
        SMA::reconstruct_geometry_from_barycenters(out, CGAL::make_property_map(b));
        BOOST_FAIL("no Invalid_input thrown");
      } catch (const SMA::Invalid_input& e) {
        BOOST_TEST(int(e.kind()) == int(SMA::Error_kind::non_finite_coordinates), e.what());
        BOOST_TEST(std::string(e.what()).find("face " + std::to_string(k) + " ") != std::string::npos,
                   e.what());
      }
    }
  // coordinates up to about 2^1015, multiples of 3 * 2^992 (exact barycenters and steps of
  // (1.3)): their sum over the faces overflows, each one is finite
  Mesh big = torus(48);
  CGAL::Euler::flip_edge(big.halfedge(*big.edges().begin()), big); // odd valences: (1.4) applies
  for (auto v : big.vertices()) {
    auto scaled = [](double x) { return std::ldexp(3 * std::round((x + 2) * (1 << 20)), 992); };
    big.point(v) = Point(scaled(big.point(v).x()), scaled(big.point(v).y()), scaled(big.point(v).z()));
  }
  const auto b = SMA::face_barycenters(big);
  double sum = 0;
  for (const Point& p : b)
    sum += p.x() + p.y() + p.z();
  BOOST_TEST_REQUIRE(!std::isfinite(sum));
  Mesh out = big;
  const auto report = SMA::reconstruct_geometry_from_barycenters(out, CGAL::make_property_map(b));
  BOOST_TEST(report.max_face_residual == 0.0);
  BOOST_TEST(SMA::mesh_deviation(big, out).max_vertex_distance == 0.0);
}

BOOST_AUTO_TEST_CASE(undetermined_meshes_are_reported)
{
  for (const Mesh& m : {octahedron<Point>(), triakis_tetrahedron<Point>()}) {
    Dual dual;
    SMA::dual_mesh(m, dual);
    Mesh out;
    check_throws(SMA::Error_kind::wrong_topology, [&] { SMA::reconstruct_from_dual(dual, out); });
    const auto b = SMA::face_barycenters(m);
    Mesh copy = m;
    check_throws(SMA::Error_kind::wrong_topology,
                 [&] { SMA::least_squares_reconstruction(copy, CGAL::make_property_map(b)); });
  }
  // the triakis kernel vector really is in the kernel: an independent check of the claim
  const Mesh t = triakis_tetrahedron<Point>();
  for (auto f : t.faces()) {
    int sum = 0;
    for (auto v : CGAL::vertices_around_face(t.halfedge(f), t))
      sum += std::size_t(v) >= 4 ? -2 : 1;
    BOOST_TEST(sum == 0);
  }
}

BOOST_AUTO_TEST_CASE(not_a_dual_is_rejected)
{
  Mesh out;
  // vertices of degree 5
  check_throws(SMA::Error_kind::wrong_topology, [&] { SMA::reconstruct_from_dual(sphere(1), out); });
  // a dual with a border
  Dual d;
  SMA::dual_mesh(disk(), d);
  check_throws(SMA::Error_kind::wrong_topology, [&] { SMA::reconstruct_from_dual(d, out); });
  // a moved dual vertex: (1.1) or (1.3) fails
  const Mesh cow = read_data_mesh("cow.off");
  Dual dual;
  SMA::dual_mesh(cow, dual);
  for (std::size_t i : {0u, 100u, 2000u}) {
    Dual moved = dual;
    auto v = *std::next(moved.vertices().begin(), long(i));
    moved.point(v) = moved.point(v) + Vector(1e-3, 0, 0);
    check_throws(SMA::Error_kind::bad_parameter, [&] { SMA::reconstruct_from_dual(moved, out); });
  }
  Dual empty;
  check_throws(SMA::Error_kind::empty_mesh, [&] { SMA::reconstruct_from_dual(empty, out); });
  SMA::Reconstruction_options bad;
  bad.relative_tolerance = -1;
  check_throws(SMA::Error_kind::bad_parameter, [&] { SMA::reconstruct_from_dual(dual, out, bad); });
}

BOOST_AUTO_TEST_CASE(least_squares_agrees_with_the_linear_one)
{
  const Mesh cow = read_data_mesh("cow.off");
  const auto b = SMA::face_barycenters(cow);
  Mesh out = cow;
  const auto report = SMA::least_squares_reconstruction(out, CGAL::make_property_map(b));
  const auto d = SMA::mesh_deviation(cow, out);
  BOOST_TEST(d.max_vertex_distance <= 1e-6 * diagonal(cow), "max " << d.max_vertex_distance);
  BOOST_TEST(report.max_face_residual <= 1e-9 * diagonal(cow));
}

BOOST_AUTO_TEST_CASE(start_noise_moves_the_result)
{
  const Mesh cow = read_data_mesh("cow.off");
  const auto b = SMA::face_barycenters(cow);
  Mesh out = cow;
  SMA::Reconstruction_options o;
  o.start_noise = 5e-6;
  const auto report = SMA::reconstruct_geometry_from_barycenters(out, CGAL::make_property_map(b), o);
  const auto d = SMA::mesh_deviation(cow, out);
  // the start vertices themselves move by |(e, e, e)| = e sqrt(3) (up to rounding)
  BOOST_TEST(d.vertex_distances[report.starts[0].v] == 5e-6 * std::sqrt(3.0),
             boost::test_tools::tolerance(1e-6));
  // (1.3) propagates -2e on the third vertex of the first face: the 3-colouring pattern
  BOOST_TEST(d.max_vertex_distance >= 2 * 5e-6 * std::sqrt(3.0) * (1 - 1e-6));
  BOOST_TEST(report.max_face_residual > 0);
}

// The plan replays the propagation of reconstruct_geometry_from_barycenters (the sweep over the
// faces for the first component, breadth-first for the others) as precomputed steps: the points
// must be the one-shot call's bit for bit, on real meshes with one and two components, for
// several sets of barycenters, with the report's counts and starts; a mesh the plan cannot
// precompute (symbolic start) goes through the one-shot algorithm and gives its points too.
BOOST_AUTO_TEST_CASE(plan_gives_the_points_of_the_one_shot_call)
{
  for (const std::string name : {"cow.off", "knot2.off", "elephant.off", "mech-holes-shark.off"}) {
    const Mesh m = read_data_mesh(name);
    Mesh planned = m;
    const SMA::Linear_reconstruction_plan<Mesh> plan(planned);
    BOOST_TEST(plan.is_planned() == (name != "mech-holes-shark.off"), name);
    auto b = SMA::face_barycenters(m);
    SMA::Reconstruction_options unvalidated; // the shark's residuals exceed the tolerance
    unvalidated.validate = name != "mech-holes-shark.off";
    for (int round = 0; round < 2; ++round) {
      Mesh one_shot = m;
      const auto expected = SMA::reconstruct_geometry_from_barycenters(one_shot, CGAL::make_property_map(b),
                                                                       unvalidated);
      const auto report = plan(CGAL::make_property_map(b), unvalidated);
      BOOST_TEST(report.steps == m.number_of_faces(), name);
      BOOST_TEST(report.checked_faces == expected.checked_faces, name);
      BOOST_TEST(report.max_face_residual == expected.max_face_residual, name);
      BOOST_TEST_REQUIRE(report.starts.size() == expected.starts.size(), name);
      for (std::size_t i = 0; i < report.starts.size(); ++i) {
        BOOST_TEST(report.starts[i].v == expected.starts[i].v, name);
        BOOST_TEST(report.starts[i].w == expected.starts[i].w, name);
        BOOST_TEST(report.starts[i].valence_v == expected.starts[i].valence_v, name);
        BOOST_TEST(report.starts[i].faces == expected.starts[i].faces, name);
      }
      std::size_t different = 0;
      for (auto v : m.vertices())
        different += !(planned.point(v) == one_shot.point(v));
      BOOST_TEST(different == 0u, name << ", round " << round << ": " << different << " points differ");
      for (Point& p : b) // the next round: the barycenters of the mesh scaled by 2 and moved
        p = Point(2 * p.x() + 1, 2 * p.y() - 3, 2 * p.z());
    }
  }
  const Mesh symbolic = sphere(2);
  Mesh planned = symbolic, one_shot = symbolic;
  const SMA::Linear_reconstruction_plan<Mesh> plan(planned);
  BOOST_TEST(!plan.is_planned());
  const auto b = SMA::face_barycenters(symbolic);
  const auto report = plan(CGAL::make_property_map(b));
  SMA::reconstruct_geometry_from_barycenters(one_shot, CGAL::make_property_map(b));
  BOOST_TEST(int(report.starts.at(0).method) == int(SMA::Reconstruction_report::Start_method::symbolic));
  BOOST_TEST(SMA::mesh_deviation(planned, one_shot).max_vertex_distance == 0.0);
}

BOOST_AUTO_TEST_CASE(plan_rejects_what_the_call_rejects)
{
  Mesh empty;
  check_throws(SMA::Error_kind::empty_mesh, [&] { SMA::Linear_reconstruction_plan<Mesh> plan(empty); });
  Mesh quad;
  auto a = quad.add_vertex(Point(0, 0, 0)), b = quad.add_vertex(Point(1, 0, 0)),
       c = quad.add_vertex(Point(1, 1, 0)), d = quad.add_vertex(Point(0, 1, 0));
  quad.add_face(a, b, c, d);
  check_throws(SMA::Error_kind::not_triangle_mesh, [&] { SMA::Linear_reconstruction_plan<Mesh> plan(quad); });
  Mesh bow_tie; // two triangles sharing one vertex
  auto v0 = bow_tie.add_vertex(Point(0, 0, 0));
  bow_tie.add_face(v0, bow_tie.add_vertex(Point(1, 0, 0)), bow_tie.add_vertex(Point(1, 1, 0)));
  bow_tie.add_face(v0, bow_tie.add_vertex(Point(-1, 0, 0)), bow_tie.add_vertex(Point(-1, -1, 0)));
  check_throws(SMA::Error_kind::non_manifold_vertex,
               [&] { SMA::Linear_reconstruction_plan<Mesh> plan(bow_tie); });

  const Mesh cow = read_data_mesh("cow.off");
  Mesh out = cow;
  const SMA::Linear_reconstruction_plan<Mesh> plan(out);
  const auto clean = SMA::face_barycenters(cow);
  auto moved = clean; // not the barycenters of a mesh: a residual beyond the tolerance
  moved[100] = moved[100] + Vector(1e-3, 0, 0);
  for (auto v : out.vertices())
    out.point(v) = Point(1, 2, 3);
  check_throws(SMA::Error_kind::bad_parameter, [&] { plan(CGAL::make_property_map(moved)); });
  std::size_t changed = 0;
  for (auto v : out.vertices())
    changed += !(out.point(v) == Point(1, 2, 3));
  BOOST_TEST(changed == 0u); // left unchanged
  for (const std::size_t k : {std::size_t(0), clean.size() / 2, clean.size() - 1}) {
    auto b = clean;
    b[k] = Point(0, std::numeric_limits<double>::quiet_NaN(), 0);
    try {
      plan(CGAL::make_property_map(b));
      BOOST_FAIL("no Invalid_input thrown");
    } catch (const SMA::Invalid_input& e) {
      BOOST_TEST(int(e.kind()) == int(SMA::Error_kind::non_finite_coordinates), e.what());
      BOOST_TEST(std::string(e.what()).find("face " + std::to_string(k) + " ") != std::string::npos, e.what());
    }
  }
  SMA::Reconstruction_options negative;
  negative.relative_tolerance = -1;
  check_throws(SMA::Error_kind::bad_parameter, [&] { plan(CGAL::make_property_map(clean), negative); });
  BOOST_TEST(plan(CGAL::make_property_map(clean)).max_face_residual <= 1e-9 * diagonal(cow));
  BOOST_TEST(SMA::mesh_deviation(cow, out).max_vertex_distance <= 1e-9 * diagonal(cow));
  out.add_vertex(Point(0, 0, 0)); // the connectivity the plan was made for has changed
  check_throws(SMA::Error_kind::bad_parameter, [&] { plan(CGAL::make_property_map(clean)); });
}

BOOST_AUTO_TEST_CASE(removed_elements_are_rejected_until_collected)
{
  // A Surface_mesh with a removed face keeps its index (a gap): the reconstructions index arrays
  // by element index, so they must say so instead of reading past them (before the check, the
  // one-shot call reported 2 n_F steps and the plan ran out of memory)
  Mesh m = read_data_mesh("cow.off");
  CGAL::Euler::remove_face(m.halfedge(*std::next(m.faces().begin(), 5)), m);
  BOOST_TEST_REQUIRE(m.has_garbage());
  std::vector<Point> b(m.num_faces()); // by index, gap included
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    b[std::size_t(f)] = CGAL::centroid(m.point(m.target(h)), m.point(m.target(m.next(h))), m.point(m.source(h)));
  }
  Mesh out = m;
  check_throws_saying(SMA::Error_kind::bad_parameter, "collect_garbage()", [&] {
    SMA::reconstruct_geometry_from_barycenters(out, CGAL::make_property_map(b));
  });
  check_throws_saying(SMA::Error_kind::bad_parameter, "collect_garbage()",
                      [&] { SMA::Linear_reconstruction_plan<Mesh> plan(out); });
  check_throws_saying(SMA::Error_kind::bad_parameter, "collect_garbage()", [&] {
    SMA::least_squares_reconstruction(out, CGAL::make_property_map(b));
  });
  Dual dual;
  check_throws_saying(SMA::Error_kind::bad_parameter, "collect_garbage()", [&] { SMA::dual_mesh(out, dual); });
  out.collect_garbage();
  const auto collected = SMA::face_barycenters(out);
  Mesh expected = out;
  const auto report = SMA::reconstruct_geometry_from_barycenters(out, CGAL::make_property_map(collected));
  BOOST_TEST(report.steps == out.number_of_faces());
  BOOST_TEST(SMA::mesh_deviation(expected, out).max_vertex_distance <= 1e-9 * diagonal(expected));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(smoothing)

// Independent dense-loop versions of the filters, for comparison.
std::vector<Vector> positions(const Mesh& m)
{
  std::vector<Vector> x;
  for (auto v : m.vertices())
    x.push_back(m.point(v) - CGAL::ORIGIN);
  return x;
}

std::vector<Vector> reference_umbrella_step(const Mesh& m, const std::vector<Vector>& x, double s)
{
  std::vector<Vector> y = x;
  for (auto v : m.vertices()) {
    if (CGAL::is_border(v, m))
      continue;
    Vector sum(0, 0, 0);
    int n = 0;
    for (auto w : CGAL::vertices_around_target(m.halfedge(v), m)) {
      sum = sum + x[std::size_t(w)];
      ++n;
    }
    y[std::size_t(v)] = x[std::size_t(v)] * (1 - s) + sum * (s / n);
  }
  return y;
}

std::vector<Vector> reference_dual(const Mesh& m, double lambda, double mu, int k)
{
  std::vector<Vector> b;
  for (auto f : m.faces()) {
    Vector s(0, 0, 0);
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      s = s + (m.point(v) - CGAL::ORIGIN);
    b.push_back(s / 3);
  }
  auto step = [&](double s) {
    std::vector<Vector> c = b;
    for (auto f : m.faces()) {
      Vector sum(0, 0, 0);
      int n = 0;
      for (auto g : CGAL::faces_around_face(m.halfedge(f), m))
        if (g != Mesh::null_face()) {
          sum = sum + b[std::size_t(g)];
          ++n;
        }
      c[std::size_t(f)] = b[std::size_t(f)] * (1 - s) + sum * (s / n);
    }
    b = c;
  };
  for (int i = 0; i < k; ++i) {
    step(lambda);
    step(mu);
  }
  std::vector<Vector> x;
  for (auto v : m.vertices()) {
    Vector sum(0, 0, 0);
    int n = 0;
    for (auto f : CGAL::faces_around_target(m.halfedge(v), m))
      if (f != Mesh::null_face()) {
        sum = sum + b[std::size_t(f)];
        ++n;
      }
    x.push_back(CGAL::is_border(v, m) ? m.point(v) - CGAL::ORIGIN : sum / n);
  }
  return x;
}

double max_difference(const Mesh& m, const std::vector<Vector>& x)
{
  double worst = 0;
  for (auto v : m.vertices())
    worst = (std::max)(worst, std::sqrt((m.point(v) - CGAL::ORIGIN - x[std::size_t(v)]).squared_length()));
  return worst;
}

Mesh noisy_sphere(double sigma)
{
  Mesh m = sphere(8);
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0, sigma);
  for (auto v : m.vertices()) {
    const Vector n = m.point(v) - CGAL::ORIGIN;
    m.point(v) = m.point(v) + n * noise(random);
  }
  return m;
}

double mean_radius_error(const Mesh& m)
{
  double sum = 0;
  for (auto v : m.vertices())
    sum += std::abs(std::sqrt((m.point(v) - CGAL::ORIGIN).squared_length()) - 1);
  return sum / double(m.number_of_vertices());
}

// The fused sweeps (used for large meshes: several lambda and mu steps per pass over the points)
// must give, bit for bit, the values of plain steps: checked with the threshold lowered, with at
// most 2, 3 and 5 steps per sweep and as many as the plan allows, for Taubin's filter (6 steps)
// and the Laplacian one (7 steps: with 2 per sweep, the last is a plain step), on the closed dual
// graph (rows of 3), the vertex graph of a closed mesh, and on a disk (fixed border rows,
// weighted rows); rows are deferred at every step of the sweeps (on the torus and the disk).
BOOST_AUTO_TEST_CASE(fused_sweeps_equal_plain_steps)
{
  namespace D = SMA::internal::duality;
  // cases where sweeps were planned, of more than 2 steps, with rows deferred from step 3 on
  std::size_t fused = 0, multi_step = 0, deep_deferral = 0;
  auto check = [&](D::Stochastic_operator W, const D::Point_array& input, const std::string& name,
                   bool expect_far = false) {
    for (std::size_t limit : {2, 3, 5, 0}) {
      W.fusion_threshold_rows = 0;
      W.steps_per_sweep_limit = limit;
      W.deferred_rows_divisor = 2; // deferred rows at every step of the sweep, on the torus
      W.prepare();
      BOOST_TEST_MESSAGE(name << ", limit " << limit << ": band " << W.band << ", "
                         << W.fused_steps << " steps per sweep, " << W.far_count() << " far rows, "
                         << W.kept_count() << " kept rows");
      if (W.band == 0)
        return;
      ++fused;
      multi_step += W.fused_steps > 2;
      deep_deferral += std::any_of(W.deferred_from.begin(), W.deferred_from.end(),
                                   [&](unsigned f) { return f >= 3 && f <= W.fused_steps; });
      BOOST_TEST((limit == 0 || W.fused_steps <= limit), name);
      if (expect_far) { // the deferred rows are exercised too
        BOOST_TEST(W.far_count() > 0u, name);
        BOOST_TEST(W.kept_count() > W.far_count(), name);
      }
      for (double mu : {-0.564, 0.0}) {
        const unsigned k = mu != 0 ? 3 : 7, steps = mu != 0 ? 2 * k : k;
        D::Point_array x = input, y = input, tmp, plain(input.size());
        W.filter(0.6, mu, k, x, tmp);
        for (unsigned t = 0; t < steps; ++t) {
          W.step(y, plain, mu != 0 && t % 2 == 1 ? mu : 0.6);
          y.swap(plain);
        }
        BOOST_TEST((x == y), name << ", limit " << limit << ", mu " << mu);
        BOOST_TEST((x != input), name); // the filter moved the points
      }
    }
  };
  for (const Mesh& m : {torus(24), read_data_mesh("cow.off")}) {
    const bool wraps = m.number_of_faces() != 5804u; // the torus's last ring meets its first
    const auto vpm = get(CGAL::vertex_point, m);
    const auto vim = get(CGAL::vertex_index, m);
    const auto fim = get(CGAL::face_index, m);
    const D::Dual_smoother dual(m, vpm, fim, vim, false, true);
    check(dual.face_operator(), dual.barycenters(), "dual graph", wraps);
    std::vector<char> border;
    check(D::vertex_operator(m, vim, true, border), D::vertex_points(m, vpm, vim), "vertex graph", wraps);
  }
  Mesh disk;
  SMA::make_disk(disk, 24, 1.0);
  const auto vpm = get(CGAL::vertex_point, disk);
  const auto vim = get(CGAL::vertex_index, disk);
  const D::Point_array x = D::vertex_points(disk, vpm, vim);
  std::vector<char> border;
  D::Stochastic_operator W = D::vertex_operator(disk, vim, true, border);
  check(W, x, "disk, fixed border");
  W.set_inverse_distance_weights(x);
  check(W, x, "disk, inverse-distance weights");
  // the dual graphs, and the disk's vertex graph with and without weights, at four limits each
  BOOST_TEST(fused >= 16u);
  BOOST_TEST(multi_step >= 4u);
  BOOST_TEST(deep_deferral >= 2u);
}

BOOST_AUTO_TEST_CASE(filters_match_independent_loops)
{
  const Mesh cow = read_data_mesh("cow.off");
  SMA::Smoothing_options o; // thesis defaults
  BOOST_TEST(o.lambda == 0.6);
  BOOST_TEST(o.mu == -0.5640);
  BOOST_TEST(o.iterations == 10u);
  Mesh dual = cow;
  SMA::dual_laplacian_smoothing(dual, o);
  BOOST_TEST(max_difference(dual, reference_dual(cow, o.lambda, o.mu, 10)) <= 1e-12 * diagonal(cow));

  Mesh taubin = cow;
  SMA::taubin_smoothing(taubin, o);
  auto x = positions(cow);
  for (int i = 0; i < 10; ++i)
    x = reference_umbrella_step(cow, reference_umbrella_step(cow, x, o.lambda), o.mu);
  BOOST_TEST(max_difference(taubin, x) <= 1e-12 * diagonal(cow));

  Mesh laplace = cow;
  SMA::laplacian_smoothing(laplace, o);
  x = positions(cow);
  for (int i = 0; i < 10; ++i)
    x = reference_umbrella_step(cow, x, o.lambda);
  BOOST_TEST(max_difference(laplace, x) <= 1e-12 * diagonal(cow));
}

BOOST_AUTO_TEST_CASE(noise_is_reduced_and_laplacian_shrinks_most)
{
  const Mesh noisy = noisy_sphere(0.02);
  const double before = mean_radius_error(noisy);
  SMA::Smoothing_options o;
  Mesh d = noisy, t = noisy, l = noisy;
  SMA::dual_laplacian_smoothing(d, o);
  SMA::taubin_smoothing(t, o);
  SMA::laplacian_smoothing(l, o);
  BOOST_TEST(mean_radius_error(d) < 0.75 * before);
  BOOST_TEST(mean_radius_error(t) < 0.5 * before);
  const double v0 = PMP::volume(noisy), vd = PMP::volume(d), vt = PMP::volume(t), vl = PMP::volume(l);
  BOOST_TEST(vl < vt);
  BOOST_TEST(vl < vd);
  BOOST_TEST(std::abs(vt - v0) < std::abs(vl - v0));
  BOOST_TEST_MESSAGE("noise " << before << " -> dual " << mean_radius_error(d) << ", taubin "
                     << mean_radius_error(t) << ", laplacian " << mean_radius_error(l)
                     << "; volume " << v0 << " -> " << vd << ", " << vt << ", " << vl);
  // inverse-distance weights also reduce the noise
  o.weights = SMA::Smoothing_weights::inverse_distance;
  Mesh di = noisy, ti = noisy;
  SMA::dual_laplacian_smoothing(di, o);
  SMA::taubin_smoothing(ti, o);
  BOOST_TEST(mean_radius_error(di) < 0.75 * before);
  BOOST_TEST(mean_radius_error(ti) < 0.5 * before);
}

BOOST_AUTO_TEST_CASE(translation_invariance_and_fixed_border)
{
  const Mesh m = disk();
  for (bool fix : {true, false})
    for (auto method : {0, 1, 2}) {
      SMA::Smoothing_options o;
      o.fix_border = fix;
      o.weights = SMA::Smoothing_weights::inverse_distance;
      Mesh a = m, b = m;
      const Vector t(3, -2, 5);
      for (auto v : b.vertices())
        b.point(v) = b.point(v) + t;
      auto run = [&](Mesh& x) {
        if (method == 0) SMA::laplacian_smoothing(x, o);
        if (method == 1) SMA::taubin_smoothing(x, o);
        if (method == 2) SMA::dual_laplacian_smoothing(x, o);
      };
      run(a);
      run(b);
      bool border_kept = true, interior_moved = false;
      for (auto v : a.vertices()) {
        BOOST_TEST(std::sqrt((a.point(v) + t - b.point(v)).squared_length()) <= 1e-12);
        // the disk is planar (z = 0): smoothing keeps it in its plane
        BOOST_TEST(std::abs(a.point(v).z()) <= 1e-15);
        if (CGAL::is_border(v, m))
          border_kept = border_kept && a.point(v) == m.point(v);
        else
          interior_moved = interior_moved || a.point(v) != m.point(v);
      }
      BOOST_TEST(border_kept == fix, "method " << method);
      BOOST_TEST(interior_moved);
    }
}

BOOST_AUTO_TEST_CASE(parameters_out_of_range_are_rejected)
{
  Mesh m = sphere(2);
  const Mesh original = m;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double lambda : {0.0, -0.1, 1.5, nan}) {
    SMA::Smoothing_options o;
    o.lambda = lambda;
    check_throws(SMA::Error_kind::bad_parameter, [&] { SMA::laplacian_smoothing(m, o); });
    check_throws(SMA::Error_kind::bad_parameter, [&] { SMA::taubin_smoothing(m, o); });
    check_throws(SMA::Error_kind::bad_parameter, [&] { SMA::dual_laplacian_smoothing(m, o); });
  }
  for (double mu : {0.0, 0.3, -1.5, nan}) {
    SMA::Smoothing_options o;
    o.mu = mu;
    check_throws(SMA::Error_kind::bad_parameter, [&] { SMA::taubin_smoothing(m, o); });
    check_throws(SMA::Error_kind::bad_parameter, [&] { SMA::dual_laplacian_smoothing(m, o); });
  }
  for (unsigned k : {0u, 2000000u}) {
    SMA::Smoothing_options o;
    o.iterations = k;
    check_throws(SMA::Error_kind::bad_parameter, [&] { SMA::taubin_smoothing(m, o); });
    check_throws(SMA::Error_kind::bad_parameter, [&] { SMA::dual_laplacian_smoothing(m, o); });
  }
  // nothing was moved by the rejected calls
  for (auto v : m.vertices())
    BOOST_TEST(m.point(v) == original.point(v));
  Mesh empty;
  check_throws(SMA::Error_kind::empty_mesh, [&] { SMA::dual_laplacian_smoothing(empty); });
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE_END()
