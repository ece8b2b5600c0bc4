// Scalar fields (scalar_fields.h) against analytic values: heights, the PCA direction of a
// flat and a rotated disk, the distance from the barycenter of a sphere, geodesic distances on a
// sphere (exact and heat), linear precision of the cotangent harmonic field on a planar mesh, the
// maximum principle, the breadth-first characterisation of the topological distance, gradients
// of linear fields; bad input.

#include <boost/test/unit_test.hpp>

#include "reeb_test_utils.h"

#include <CGAL/Surface_mesh_analysis/scalar_fields.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <cmath>
#include <limits>
#include <vector>

BOOST_AUTO_TEST_SUITE(scalar_fields)

namespace {

using reeb_test::field_of;
using reeb_test::kind_of;

Mesh::Vertex_index extreme_vertex(const Mesh& m, int axis, bool largest)
{
  auto best = *m.vertices().begin();
  for (auto v : m.vertices()) {
    const double a = m.point(v)[axis], b = m.point(best)[axis];
    if (largest ? a > b : a < b)
      best = v;
  }
  return best;
}

} // namespace

BOOST_AUTO_TEST_CASE(height_distance_and_pca)
{
  Mesh s;
  SMA::make_sphere(s, 6, 2.0);
  Field f = field_of(s);
  SMA::height_field(s, {0, 0, 3}, f);
  for (auto v : s.vertices())
    BOOST_TEST(f[v] == 3 * s.point(v).z());
  // barycenter of the icosphere is the origin (symmetry) and every vertex is at distance 2
  const auto c = SMA::vertex_barycenter(s);
  for (double x : {c.x(), c.y(), c.z()})
    BOOST_TEST(std::abs(x) < 1e-12);
  SMA::distance_field(s, c, f);
  for (auto v : s.vertices())
    BOOST_TEST(std::abs(f[v] - 2.0) < 1e-12);

  // a flat disk: all normals along z; rotated about x by 30 degrees, the direction rotates too
  Mesh d;
  SMA::make_disk(d, 5);
  for (bool weighted : {false, true}) {
    const auto pca = SMA::pca_height_direction(d, weighted);
    BOOST_TEST(std::abs(pca.direction[2] - 1) < 1e-12);
    BOOST_TEST(std::abs(pca.eigenvalues[2] - 1) < 1e-12);
    BOOST_TEST(std::abs(pca.degeneracy) < 1e-12);
  }
  const double a = M_PI / 6;
  for (auto v : d.vertices()) {
    const auto p = d.point(v);
    d.point(v) = Kernel::Point_3(p.x(), std::cos(a) * p.y() - std::sin(a) * p.z(),
                                 std::sin(a) * p.y() + std::cos(a) * p.z());
  }
  const auto pca = SMA::pca_height_direction(d);
  BOOST_TEST(std::abs(pca.direction[0]) < 1e-12);
  BOOST_TEST(std::abs(pca.direction[1] + std::sin(a)) < 1e-12);
  BOOST_TEST(std::abs(pca.direction[2] - std::cos(a)) < 1e-12);
  // a cube-like closed surface of normals: the sphere gives A close to I/3
  const auto ps = SMA::pca_height_direction(s, true);
  for (double l : ps.eigenvalues)
    BOOST_TEST(std::abs(l - 1.0 / 3) < 0.02);
  Field h = field_of(d, "v:h");
  const auto used = SMA::pca_height_field(d, h);
  for (auto v : d.vertices()) {
    const auto& p = d.point(v);
    BOOST_TEST(std::abs(h[v] - (p.x() * used.direction[0] + p.y() * used.direction[1] +
                                p.z() * used.direction[2])) < 1e-15);
  }
}

BOOST_AUTO_TEST_CASE(geodesic_distances_on_a_sphere)
{
  Mesh s;
  SMA::make_sphere(s, 8);
  const auto north = extreme_vertex(s, 2, true);
  Field exact = field_of(s, "v:exact"), heat = field_of(s, "v:heat");
  SMA::geodesic_distance_field(s, {north}, exact, SMA::Geodesic_method::exact);
  SMA::geodesic_distance_field(s, {north}, heat, SMA::Geodesic_method::heat);
  double worst_exact = 0, worst_heat = 0;
  for (auto v : s.vertices()) {
    const double truth = std::acos(std::max(-1.0, std::min(1.0, s.point(v).z())));
    worst_exact = std::max(worst_exact, std::abs(exact[v] - truth));
    worst_heat = std::max(worst_heat, std::abs(heat[v] - truth));
    // polyhedral geodesics are never longer than... the chord is a lower bound
    const double chord = std::sqrt(CGAL::to_double(CGAL::squared_distance(s.point(v), s.point(north))));
    BOOST_TEST(exact[v] >= chord - 1e-9);
  }
  BOOST_TEST(exact[north] == 0.0);
  BOOST_TEST(worst_exact < 0.03);
  BOOST_TEST(worst_heat < 0.15);

  // integral geodesic distance on a sphere: almost constant by symmetry, normalised in [0, 1)
  Field ig = field_of(s, "v:ig");
  SMA::integral_geodesic_field(s, 12, ig);
  double lo = 1e300, hi = -1e300;
  for (auto v : s.vertices()) {
    lo = std::min(lo, ig[v]);
    hi = std::max(hi, ig[v]);
  }
  BOOST_TEST(lo == 0.0);
  BOOST_TEST(hi < 0.15);
  // on an elongated cylinder it grows from the middle towards the ends
  Mesh c;
  SMA::make_cylinder(c, 12, 0.5, 6);
  Field ic = field_of(c, "v:ic");
  SMA::integral_geodesic_field(c, 16, ic);
  const auto end = extreme_vertex(c, 2, true);
  double middle_value = 1e300;
  for (auto v : c.vertices())
    if (std::abs(c.point(v).z() - 3) < 0.3)
      middle_value = std::min(middle_value, ic[v]);
  BOOST_TEST(ic[end] > middle_value + 0.3);
}

BOOST_AUTO_TEST_CASE(harmonic_fields)
{
  // linear precision: on a planar mesh a linear function is discrete-harmonic for the cotangent
  // weights, so with the boundary fixed to x + 2y the solution is x + 2y everywhere
  Mesh d;
  SMA::make_disk(d, 6);
  Field f = field_of(d);
  std::vector<SMA::Harmonic_constraint<Mesh>> constraints;
  for (auto v : d.vertices())
    if (d.is_border(v))
      constraints.push_back({v, d.point(v).x() + 2 * d.point(v).y()});
  SMA::harmonic_field(d, constraints, f);
  double worst = 0;
  for (auto v : d.vertices())
    worst = std::max(worst, std::abs(f[v] - (d.point(v).x() + 2 * d.point(v).y())));
  BOOST_TEST(worst < 1e-10);

  // maximum principle on a well-shaped sphere: no local extremum but the two constraints
  Mesh s;
  SMA::make_sphere(s, 6);
  Field g = field_of(s);
  const auto ends = SMA::harmonic_field_between_far_vertices(s, g);
  BOOST_TEST(g[ends.first] == 0.0);
  BOOST_TEST(g[ends.second] == 1.0);
  // the two vertices are far apart: nearly antipodal
  BOOST_TEST(CGAL::to_double(CGAL::squared_distance(s.point(ends.first), s.point(ends.second))) > 3.9);
  std::size_t extrema = 0;
  for (auto v : s.vertices()) {
    if (v == ends.first || v == ends.second)
      continue;
    bool lower = true, higher = true;
    for (auto w : CGAL::vertices_around_target(s.halfedge(v), s)) {
      lower = lower && g[w] > g[v];
      higher = higher && g[w] < g[v];
    }
    extrema += lower || higher;
    BOOST_TEST(g[v] > 0.0);
    BOOST_TEST(g[v] < 1.0);
  }
  BOOST_TEST(extrema == 0u);

  // bad constraints
  BOOST_TEST((kind_of([&] { SMA::harmonic_field(s, {}, g); }) == SMA::Error_kind::bad_parameter));
  const auto v0 = *s.vertices().begin();
  BOOST_TEST((kind_of([&] { SMA::harmonic_field(s, {{v0, 0.0}, {v0, 1.0}}, g); }) ==
              SMA::Error_kind::bad_parameter));
  BOOST_TEST((kind_of([&] { SMA::harmonic_field(s, {{v0, std::nan("")}}, g); }) ==
              SMA::Error_kind::bad_parameter));
  // two spheres, constraints on one only
  Mesh two = s;
  two.join(s);
  Field t = field_of(two, "v:t");
  BOOST_TEST((kind_of([&] { SMA::harmonic_field(two, {{v0, 0.0}, {ends.second, 1.0}}, t); }) ==
              SMA::Error_kind::bad_parameter));
  BOOST_TEST((kind_of([&] { SMA::harmonic_field_between_far_vertices(two, t); }) ==
              SMA::Error_kind::wrong_topology));
  BOOST_TEST((kind_of([&] { SMA::geodesic_distance_field(two, {v0}, t); }) == SMA::Error_kind::wrong_topology));
}

BOOST_AUTO_TEST_CASE(topological_distance)
{
  Mesh t;
  SMA::make_torus(t, 12);
  Field r = field_of(t);
  const auto a = *t.vertices().begin();
  const auto b = extreme_vertex(t, 0, false);
  SMA::topological_distance_field(t, {a, b}, r);
  BOOST_TEST(r[a] == 0.0);
  BOOST_TEST(r[b] == 0.0);
  // breadth-first characterisation: |r(u) - r(v)| <= 1 on edges, and every vertex at k > 0
  // has a neighbour at k - 1
  for (auto e : t.edges()) {
    const auto h = t.halfedge(e);
    BOOST_TEST(std::abs(r[t.source(h)] - r[t.target(h)]) <= 1.0);
  }
  for (auto v : t.vertices()) {
    BOOST_TEST(r[v] >= 0.0);
    BOOST_TEST(r[v] == std::floor(r[v]));
    if (r[v] == 0) {
      BOOST_TEST((v == a || v == b));
      continue;
    }
    bool has_parent = false;
    for (auto w : CGAL::vertices_around_target(t.halfedge(v), t))
      has_parent = has_parent || r[w] == r[v] - 1;
    BOOST_TEST(has_parent);
  }
  BOOST_TEST((kind_of([&] { SMA::topological_distance_field(t, {}, r); }) == SMA::Error_kind::bad_parameter));
}

BOOST_AUTO_TEST_CASE(gradients_of_linear_fields)
{
  Mesh s;
  SMA::make_sphere(s, 4);
  Field f = field_of(s);
  const Kernel::Vector_3 a(0.3, -1.2, 2.0);
  for (auto v : s.vertices())
    f[v] = (s.point(v) - CGAL::ORIGIN) * a;
  auto grad = s.add_property_map<Mesh::Face_index, Kernel::Vector_3>("f:g").first;
  auto rot = s.add_property_map<Mesh::Face_index, Kernel::Vector_3>("f:r").first;
  SMA::face_gradients(s, f, grad, rot);
  for (auto face : s.faces()) {
    const auto h = s.halfedge(face);
    const auto n = CGAL::unit_normal(s.point(s.source(h)), s.point(s.target(h)), s.point(s.target(s.next(h))));
    const Kernel::Vector_3 expected = a - (a * n) * n; // projection onto the face plane
    BOOST_TEST(std::sqrt(CGAL::to_double((grad[face] - expected).squared_length())) < 1e-12);
    BOOST_TEST(std::abs(CGAL::to_double(rot[face] * grad[face])) < 1e-12); // orthogonal
    BOOST_TEST(std::abs(CGAL::to_double(rot[face] * n)) < 1e-12);          // tangent
    // counter-clockwise: n · (g × r) > 0 when g != 0
    BOOST_TEST(CGAL::to_double(CGAL::cross_product(grad[face], rot[face]) * n) > 0);
    // the system of Section 3.2.3: (x_j - x_i) · g = f_j - f_i
    const auto i = s.source(h), j = s.target(h);
    BOOST_TEST(std::abs(CGAL::to_double((s.point(j) - s.point(i)) * grad[face]) - (f[j] - f[i])) < 1e-12);
  }
  f[*s.vertices().begin()] = std::numeric_limits<double>::infinity();
  BOOST_TEST((kind_of([&] { SMA::face_gradients(s, f, grad, rot); }) == SMA::Error_kind::bad_parameter));
  BOOST_TEST((kind_of([&] { SMA::height_field(s, {0, 0, 0}, f); }) == SMA::Error_kind::bad_parameter));
  BOOST_TEST((kind_of([&] { SMA::geodesic_distance_field(s, {}, f); }) == SMA::Error_kind::bad_parameter));
  BOOST_TEST((kind_of([&] { SMA::integral_geodesic_field(s, 0, f); }) == SMA::Error_kind::bad_parameter));
}

BOOST_AUTO_TEST_SUITE_END()
