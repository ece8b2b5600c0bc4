// Tests of sphere_intersection.h and blowing_bubbles.h (thesis, Chapter 2, Sections 2.3–2.5):
// analytic answers on generated surfaces and an exact brute-force reference on integer meshes.

#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>
#include <CGAL/Surface_mesh_analysis/sphere_intersection.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <vector>

BOOST_AUTO_TEST_SUITE(bubbles)

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using vertex_descriptor = Mesh::Vertex_index;
using face_descriptor = Mesh::Face_index;

namespace {

const double pi = 3.14159265358979323846;

vertex_descriptor closest_vertex(const Mesh& tm, const Point& q)
{
  vertex_descriptor best;
  double d = std::numeric_limits<double>::infinity();
  for (vertex_descriptor v : tm.vertices()) {
    const double dv = CGAL::to_double(CGAL::squared_distance(tm.point(v), q));
    if (dv < d) {
      d = dv;
      best = v;
    }
  }
  return best;
}

// ---- the independent exact reference ------------------------------------------------------------
// A closed genus-0 surface with integer coordinates: two height fields over the grid [0, N]²
// glued along their common border (z = 0), the top one with heights in {1, 2, 3}, the bottom one
// in {-1, -2}. Diagonals are chosen so that no triangle has its three vertices on the border.
Mesh integer_pillow(int N)
{
  Mesh tm;
  std::map<std::pair<int, int>, vertex_descriptor> top, bottom;
  for (int i = 0; i <= N; ++i)
    for (int j = 0; j <= N; ++j) {
      const bool border = (i == 0 || j == 0 || i == N || j == N);
      if (border) {
        top[{i, j}] = bottom[{i, j}] = tm.add_vertex(Point(i, j, 0));
      } else {
        top[{i, j}] = tm.add_vertex(Point(i, j, 1 + (7 * i + 13 * j + i * j) % 3));
        bottom[{i, j}] = tm.add_vertex(Point(i, j, -1 - (5 * i + 3 * j) % 2));
      }
    }
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      const bool main_diagonal = ((2 * i < N) == (2 * j < N));
      for (int side = 0; side < 2; ++side) {
        auto& m = side == 0 ? top : bottom;
        vertex_descriptor a = m[{i, j}], b = m[{i + 1, j}], c = m[{i + 1, j + 1}], d = m[{i, j + 1}];
        std::vector<std::array<vertex_descriptor, 3>> tris;
        if (main_diagonal)
          tris = {{a, b, c}, {a, c, d}};
        else
          tris = {{a, b, d}, {b, c, d}};
        for (auto t : tris) {
          if (side == 1)
            std::swap(t[1], t[2]);
          BOOST_REQUIRE(tm.add_face(t[0], t[1], t[2]) != Mesh::null_face());
        }
      }
    }
  return tm;
}

using Q = CGAL::Exact_rational;
struct QP { Q x, y, z; };
QP q_point(const Point& p) { return {Q(p.x()), Q(p.y()), Q(p.z())}; }
Q q_dot(const QP& a, const QP& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
QP q_sub(const QP& a, const QP& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

// Squared distance from c to the segment [a, b], in rationals.
Q q_segment_distance2(const QP& c, const QP& a, const QP& b)
{
  const QP d = q_sub(b, a), w = q_sub(c, a);
  const Q dd = q_dot(d, d);
  Q t = q_dot(w, d) / dd;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const QP x{a.x + t * d.x - c.x, a.y + t * d.y - c.y, a.z + t * d.z - c.z};
  return q_dot(x, x);
}

struct Reference
{
  std::size_t components = 0; // 2 − χ(U) for the planar region U
  std::size_t on_sphere_vertices = 0, touching_edges = 0;
};

// Brute force: U by a breadth-first search over faces through edges at squared distance < R²,
// then χ(U) = (inside vertices) − (edges meeting the open ball) + (faces) by the cell structure of
// the perturbed region (crossing points and arcs cancel on a closed mesh), and the number of
// boundary curves of a planar region is 2 − χ.
Reference exact_reference(const Mesh& tm, vertex_descriptor p, int R)
{
  const QP c = q_point(tm.point(p));
  const Q R2 = Q(R) * Q(R);
  std::set<face_descriptor> U;
  std::queue<face_descriptor> queue;
  for (face_descriptor f : CGAL::faces_around_target(tm.halfedge(p), tm)) {
    U.insert(f);
    queue.push(f);
  }
  auto edge_d2 = [&](Mesh::Halfedge_index h) {
    return q_segment_distance2(c, q_point(tm.point(tm.source(h))), q_point(tm.point(tm.target(h))));
  };
  while (!queue.empty()) {
    const face_descriptor f = queue.front();
    queue.pop();
    for (auto h : CGAL::halfedges_around_face(tm.halfedge(f), tm)) {
      const face_descriptor g = tm.face(tm.opposite(h));
      if (g == Mesh::null_face() || U.count(g) || !(edge_d2(h) < R2))
        continue;
      U.insert(g);
      queue.push(g);
    }
  }
  Reference ref;
  std::set<vertex_descriptor> vin, von;
  std::set<Mesh::Edge_index> ein, eon;
  for (face_descriptor f : U)
    for (auto h : CGAL::halfedges_around_face(tm.halfedge(f), tm)) {
      const QP v = q_point(tm.point(tm.target(h)));
      const Q dv = q_dot(q_sub(v, c), q_sub(v, c));
      if (dv < R2) vin.insert(tm.target(h));
      if (dv == R2) von.insert(tm.target(h));
      const Q de = edge_d2(h);
      if (de < R2) ein.insert(tm.edge(h));
      if (de == R2) eon.insert(tm.edge(h));
    }
  const long chi = long(vin.size()) - long(ein.size()) + long(U.size());
  ref.components = std::size_t(2 - chi);
  ref.on_sphere_vertices = von.size();
  ref.touching_edges = eon.size();
  return ref;
}

} // namespace

// ---- core: known answers ------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(sphere_one_component_and_length)
{
  // On a sphere of radius ρ, the sphere of radius R around a point of it cuts a circle of radius
  // R √(1 − R²/(4ρ²)): L/R = 2π √(1 − R²/(4ρ²)). The polyhedron lies inside the sphere by the
  // sagitta of its edges, hence the tolerance.
  const double rho = 1;
  Mesh tm;
  SMA::make_sphere(tm, 12, rho);
  const std::vector<double> radii{0.3, 0.8, 1.5, 1.9};
  double worst = 0;
  for (vertex_descriptor v : tm.vertices()) {
    const auto result = SMA::sphere_intersections(tm, v, radii);
    BOOST_REQUIRE_EQUAL(result.size(), radii.size());
    for (std::size_t i = 0; i < radii.size(); ++i) {
      BOOST_REQUIRE_EQUAL(result[i].curves.size(), 1u);
      BOOST_CHECK(result[i].curves[0].closed);
      const double R = radii[i];
      const double expected = 2 * pi * std::sqrt(1 - R * R / (4 * rho * rho));
      worst = (std::max)(worst, std::abs(result[i].curves[0].length / R - expected) / expected);
    }
  }
  BOOST_TEST_MESSAGE("sphere: worst relative error of L/R " << worst);
  BOOST_CHECK_LT(worst, 0.01);
}

BOOST_AUTO_TEST_CASE(cone_apex_length)
{
  // Around the apex of a cone of half-apex angle α, L/R = 2π sin α. Inside the apex fan the
  // center lies in every crossed face's plane, and the fan's angles sum to 2π sin α exactly, so
  // both the exact arcs and R·θ give 2π sin α to rounding; farther out, up to discretisation.
  for (double alpha : {pi / 6, pi / 4, pi / 3}) {
    Mesh tm;
    const int rings = 10;
    SMA::make_cone(tm, alpha, rings, 1.0);
    const vertex_descriptor apex = closest_vertex(tm, Point(0, 0, std::cos(alpha)));
    const double expected = 2 * pi * std::sin(alpha);
    const std::vector<double> radii{0.5 / rings, 0.6};
    for (SMA::Arc_length mode : {SMA::Arc_length::exact_arc, SMA::Arc_length::chord_angle}) {
      SMA::Sphere_intersection_options options;
      options.arc_length = mode;
      const auto result = SMA::sphere_intersections(tm, apex, radii, options);
      BOOST_REQUIRE_EQUAL(result[0].curves.size(), 1u);
      BOOST_REQUIRE_EQUAL(result[1].curves.size(), 1u);
      BOOST_CHECK_CLOSE(result[0].curves[0].length / radii[0], expected, 1e-9);
      BOOST_CHECK_CLOSE(result[1].curves[0].length / radii[1], expected, 1.0);
    }
  }
}

BOOST_AUTO_TEST_CASE(sphere_through_a_ring_of_vertices)
{
  // R = 4/8 is the distance of ring 4 of the cone: its vertices are on the sphere up to rounding,
  // so crossing points nearly coincide with them and tiny arcs join points near one vertex; they
  // must be measured as tiny arcs, not as nearly full circles (which would multiply L/R). Ring 2
  // has only 6 vertices (a hexagon: 3/π of the circle), hence the 5 % tolerance.
  Mesh tm;
  SMA::make_cone(tm, pi / 6, 8, 1.0);
  const vertex_descriptor apex = closest_vertex(tm, Point(0, 0, std::cos(pi / 6)));
  for (double R : {0.25, 0.5, 0.75}) {
    const auto result = SMA::sphere_intersection(tm, apex, R);
    BOOST_REQUIRE_EQUAL(result.curves.size(), 1u);
    BOOST_CHECK_CLOSE(result.curves[0].length / R, pi, 5.0);
  }
}

BOOST_AUTO_TEST_CASE(thin_cylinder_two_components)
{
  // A tube of radius r: one curve while R < 2r, two equal circles-like curves beyond; their
  // average-plane normals point towards the center (a full tube, normals outwards).
  const double r = 0.1;
  Mesh tm;
  SMA::make_cylinder(tm, 24, r, 4);
  const vertex_descriptor p = closest_vertex(tm, Point(r, 0, 2));
  const std::vector<double> radii{0.05, 0.15, 0.5, 1.0};
  SMA::Sphere_intersection_options options;
  options.keep_region = true;
  const auto result = SMA::sphere_intersections(tm, p, radii, options);
  BOOST_CHECK_EQUAL(result[0].curves.size(), 1u);
  BOOST_CHECK_EQUAL(result[1].curves.size(), 1u);
  for (std::size_t i : {2u, 3u}) {
    BOOST_REQUIRE_EQUAL(result[i].curves.size(), 2u);
    const auto& c1 = result[i].curves[0];
    const auto& c2 = result[i].curves[1];
    BOOST_CHECK(c1.closed && c2.closed);
    const double ratio = (std::min)(c1.length, c2.length) / (std::max)(c1.length, c2.length);
    BOOST_CHECK_GT(ratio, 0.97);
    // each curve is about a circle of radius r: length ≈ 2πr
    BOOST_CHECK_CLOSE(c1.length, 2 * pi * r, 2.0);
    for (const auto& c : result[i].curves)
      BOOST_CHECK_GT(c.plane_normal * (tm.point(p) - c.centroid), 0);
  }
  // the regions grow with R
  BOOST_CHECK_LT(result[0].region.size(), result[1].region.size());
  BOOST_CHECK_LT(result[2].region.size(), result[3].region.size());
}

BOOST_AUTO_TEST_CASE(pants_three_components)
{
  // Sphere with three holes centred on a great circle: from the vertex farthest from the border
  // (a pole of that circle), the sphere of radius √2 cuts the surface along the great circle
  // through the three holes: three open arcs, from border to border.
  Mesh tm;
  SMA::make_sphere_with_holes(tm, 3, 12);
  vertex_descriptor junction;
  double best = -1;
  for (vertex_descriptor v : tm.vertices()) {
    double nearest = std::numeric_limits<double>::infinity();
    for (vertex_descriptor w : tm.vertices())
      if (tm.is_border(w))
        nearest = (std::min)(nearest, CGAL::to_double(CGAL::squared_distance(tm.point(v), tm.point(w))));
    if (nearest > best) {
      best = nearest;
      junction = v;
    }
  }
  const auto result = SMA::sphere_intersections(tm, junction, {0.3, std::sqrt(2.)});
  BOOST_CHECK_EQUAL(result[0].curves.size(), 1u);
  BOOST_CHECK(result[0].curves[0].closed);
  BOOST_REQUIRE_EQUAL(result[1].curves.size(), 3u);
  for (const auto& c : result[1].curves)
    BOOST_CHECK(!c.closed);
}

BOOST_AUTO_TEST_CASE(point_center_inside_a_face)
{
  // A center inside a face with a ball that meets no edge: one closed circle of radius R.
  Mesh tm;
  SMA::make_disk(tm, 4, 1.0);
  const face_descriptor f = *tm.faces().begin();
  std::vector<Point> corners;
  for (vertex_descriptor v : CGAL::vertices_around_face(tm.halfedge(f), tm))
    corners.push_back(tm.point(v));
  const Point c = CGAL::centroid(corners[0], corners[1], corners[2]);
  const auto result = SMA::sphere_intersections(tm, f, c, {1e-3, 0.5});
  BOOST_REQUIRE_EQUAL(result[0].curves.size(), 1u);
  BOOST_CHECK_CLOSE(result[0].curves[0].length, 2 * pi * 1e-3, 1e-6);
  BOOST_REQUIRE_EQUAL(result[1].curves.size(), 1u);
  BOOST_CHECK_CLOSE(result[1].curves[0].length, pi, 1e-6); // a flat disk: L = 2πR
}

// ---- exactness ----------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(exact_counts_against_rational_reference)
{
  const Mesh tm = integer_pillow(6);
  std::size_t on_sphere = 0, touching = 0, cases = 0, multi = 0;
  for (vertex_descriptor p : tm.vertices()) {
    const std::vector<double> radii{1, 2, 3, 4, 5, 6, 7, 8, 9};
    const auto ours = SMA::sphere_intersections(tm, p, radii);
    for (std::size_t i = 0; i < radii.size(); ++i) {
      const Reference ref = exact_reference(tm, p, int(radii[i]));
      BOOST_CHECK_EQUAL(ours[i].curves.size(), ref.components);
      for (const auto& c : ours[i].curves)
        BOOST_CHECK(c.closed);
      on_sphere += ref.on_sphere_vertices;
      touching += ref.touching_edges;
      multi += (ref.components > 1);
      ++cases;
    }
  }
  BOOST_TEST_MESSAGE("exact: " << cases << " cases, " << on_sphere << " vertices on spheres, "
                               << touching << " edges at distance exactly R, " << multi
                               << " cases with several curves");
  // the configurations really exercise the ties and non-trivial topology
  BOOST_CHECK_GT(on_sphere, 100u);
  BOOST_CHECK_GT(touching, 100u);
  BOOST_CHECK_GT(multi, 10u);
}

BOOST_AUTO_TEST_CASE(one_pass_equals_one_radius_at_a_time)
{
  // All radii of a center are traced in one pass (entry indices by the bucket Dijkstra, vertex
  // indices guessed by a binary search over the R_i² and certified): lists of 2 to 9 integer radii
  // (spheres through vertices and tangent to edges among them) must give, radius by radius, the
  // curve counts, lengths and faces of U of separate one-radius runs; and so must a list of 17
  // radii (1, 1.5, …, 9), which takes the search's path for more than 15 radii.
  const Mesh tm = integer_pillow(4);
  std::vector<double> seventeen;
  for (int twice = 2; twice <= 18; ++twice)
    seventeen.push_back(0.5 * twice);
  const std::vector<std::vector<double>> lists{
      {1, 2}, {2, 4, 6}, {1, 3, 5, 7}, {2, 3, 5, 7, 8}, {1, 2, 3, 4, 5, 6, 7, 8, 9}, seventeen};
  SMA::Sphere_intersection_options options;
  options.keep_region = true;
  std::size_t compared = 0;
  for (vertex_descriptor p : tm.vertices())
    for (const auto& radii : lists) {
      const auto together = SMA::sphere_intersections(tm, p, radii, options);
      BOOST_REQUIRE_EQUAL(together.size(), radii.size());
      for (std::size_t i = 0; i < radii.size(); ++i) {
        const auto alone = SMA::sphere_intersections(tm, p, {radii[i]}, options);
        BOOST_CHECK_EQUAL(together[i].curves.size(), alone[0].curves.size());
        std::set<face_descriptor> together_region(together[i].region.begin(), together[i].region.end());
        std::set<face_descriptor> alone_region(alone[0].region.begin(), alone[0].region.end());
        BOOST_CHECK(together_region == alone_region);
        double together_length = 0, alone_length = 0;
        for (const auto& c : together[i].curves)
          together_length += c.length;
        for (const auto& c : alone[0].curves)
          alone_length += c.length;
        BOOST_CHECK_CLOSE(together_length + 1, alone_length + 1, 1e-9); // summed in another order
        ++compared;
      }
    }
  BOOST_CHECK_EQUAL(compared, tm.number_of_vertices() * (2 + 3 + 4 + 5 + 9 + 17));
}

BOOST_AUTO_TEST_CASE(exact_kernel_gives_same_counts)
{
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  using EMesh = CGAL::Surface_mesh<EK::Point_3>;
  const Mesh tm = integer_pillow(4);
  EMesh em;
  std::map<vertex_descriptor, EMesh::Vertex_index> to;
  for (vertex_descriptor v : tm.vertices())
    to[v] = em.add_vertex(EK::Point_3(tm.point(v).x(), tm.point(v).y(), tm.point(v).z()));
  for (face_descriptor f : tm.faces()) {
    std::vector<EMesh::Vertex_index> vs;
    for (vertex_descriptor v : CGAL::vertices_around_face(tm.halfedge(f), tm))
      vs.push_back(to[v]);
    em.add_face(vs);
  }
  const std::vector<double> radii{1, 2, 3, 4, 5};
  for (vertex_descriptor p : tm.vertices()) {
    const auto a = SMA::sphere_intersections(tm, p, radii);
    const auto b = SMA::sphere_intersections(em, to[p], radii);
    for (std::size_t i = 0; i < radii.size(); ++i) {
      BOOST_CHECK_EQUAL(a[i].curves.size(), b[i].curves.size());
      BOOST_CHECK_EQUAL(a[i].curves.size(), exact_reference(tm, p, int(radii[i])).components);
    }
  }
}

// ---- bad input ----------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(bad_input_is_rejected)
{
  auto kind_is = [](SMA::Error_kind k) {
    return [k](const SMA::Invalid_input& e) { return e.kind() == k; };
  };
  Mesh quad;
  auto a = quad.add_vertex(Point(0, 0, 0)), b = quad.add_vertex(Point(1, 0, 0)),
       c = quad.add_vertex(Point(1, 1, 0)), d = quad.add_vertex(Point(0, 1, 0));
  quad.add_face(a, b, c, d);
  BOOST_CHECK_EXCEPTION(SMA::sphere_intersection(quad, a, 0.5), SMA::Invalid_input,
                        kind_is(SMA::Error_kind::not_triangle_mesh));

  Mesh tm;
  SMA::make_sphere(tm, 2);
  const vertex_descriptor v = *tm.vertices().begin();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const std::vector<double>& radii : std::vector<std::vector<double>>{
         {}, {0}, {-1}, {nan}, {0.5, 0.5}, {0.5, 0.2}, {0.5, std::numeric_limits<double>::infinity()}})
    BOOST_CHECK_EXCEPTION(SMA::sphere_intersections(tm, v, radii), SMA::Invalid_input,
                          kind_is(SMA::Error_kind::bad_parameter));
}

// ---- radii and labels ---------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(automatic_and_fraction_radii)
{
  Mesh tm;
  SMA::make_cylinder(tm, 12, 1.0, 3.0);
  const auto radii = SMA::automatic_radii(tm, 5);
  BOOST_REQUIRE_EQUAL(radii.size(), 5u);
  // R_min: the shortest edge; R_max: half the bounding-box diagonal of [-1,1]² × [0,3].
  double shortest = std::numeric_limits<double>::infinity();
  for (auto e : tm.edges())
    shortest = (std::min)(shortest, std::sqrt(CGAL::to_double(CGAL::squared_distance(
                                        tm.point(tm.source(tm.halfedge(e))), tm.point(tm.target(tm.halfedge(e)))))));
  BOOST_CHECK_CLOSE(radii.front(), shortest, 1e-9);
  BOOST_CHECK_CLOSE(radii.back(), 0.5 * std::sqrt(4 + 4 + 9.), 1e-6); // vertices reach x = ±1, y = ±sin
  for (std::size_t i = 1; i + 1 < radii.size(); ++i)
    BOOST_CHECK_CLOSE(radii[i] - radii[i - 1], radii[i + 1] - radii[i], 1e-9);
  const auto f = SMA::diagonal_fraction_radii(tm, {0.1, 0.2});
  BOOST_CHECK_CLOSE(f[1], 2 * f[0], 1e-12);
  BOOST_CHECK_EXCEPTION(SMA::automatic_radii(tm, 1), SMA::Invalid_input,
                        [](const SMA::Invalid_input& e) { return e.kind() == SMA::Error_kind::bad_parameter; });
  BOOST_CHECK_EXCEPTION(SMA::diagonal_fraction_radii(tm, {0.2, 0.1}), SMA::Invalid_input,
                        [](const SMA::Invalid_input& e) { return e.kind() == SMA::Error_kind::bad_parameter; });
}

namespace {
std::size_t count_label(const SMA::Bubble_classification& c, std::size_t scale, SMA::Bubble_label l)
{
  std::size_t n = 0;
  for (std::size_t v = 0; v < c.vertex_count; ++v)
    n += (c.at(v, scale).label == l);
  return n;
}
} // namespace

BOOST_AUTO_TEST_CASE(labels_on_sphere_and_dent)
{
  // Outside of a sphere: convex everywhere; L/R = 2π√(1 − R²/4) is ≤ 2π (mount) and drops below
  // √2π (tip) for R > 2√(1 − 1/2)… i.e. R > √2. Reversed orientation (a dent seen from inside):
  // concave, dip / pit.
  Mesh tm;
  SMA::make_sphere(tm, 6);
  const std::vector<double> radii{0.3, 1.6};
  const auto c = SMA::classify_vertices(tm, radii);
  const std::size_t nv = tm.number_of_vertices();
  BOOST_CHECK_EQUAL(count_label(c, 0, SMA::Bubble_label::mount), nv);
  BOOST_CHECK_EQUAL(count_label(c, 1, SMA::Bubble_label::tip), nv);
  CGAL::Polygon_mesh_processing::reverse_face_orientations(tm);
  const auto d = SMA::classify_vertices(tm, radii);
  BOOST_CHECK_EQUAL(count_label(d, 0, SMA::Bubble_label::dip), nv);
  BOOST_CHECK_EQUAL(count_label(d, 1, SMA::Bubble_label::pit), nv);
  for (std::size_t v = 0; v < nv; ++v) {
    BOOST_CHECK_EQUAL(c.at(v, 1).components, 1u);
    BOOST_CHECK_CLOSE(c.at(v, 1).length_ratio, d.at(v, 1).length_ratio, 1e-9);
  }
  // property-map output and range checks
  auto map = tm.add_property_map<vertex_descriptor, SMA::Bubble_measure>("v:bubble").first;
  SMA::write_scale(tm, d, 1, map);
  BOOST_CHECK(map[*tm.vertices().begin()].label == SMA::Bubble_label::pit);
  auto bad = [](const SMA::Invalid_input& e) { return e.kind() == SMA::Error_kind::bad_parameter; };
  BOOST_CHECK_EXCEPTION(SMA::write_scale(tm, d, 2, map), SMA::Invalid_input, bad);
  BOOST_CHECK_EXCEPTION(d.at(0, 2), SMA::Invalid_input, bad);
  BOOST_CHECK_EXCEPTION(d.at(nv, 0), SMA::Invalid_input, bad);
}

BOOST_AUTO_TEST_CASE(labels_on_tube_cone_pants)
{
  // Tube: limb once R exceeds the diameter; reversed (a well through a solid): well.
  Mesh tube;
  SMA::make_cylinder(tube, 12, 0.1, 4);
  const std::size_t mid = std::size_t(closest_vertex(tube, Point(0.1, 0, 2)));
  const auto c = SMA::classify_vertices(tube, {0.05, 0.5});
  BOOST_CHECK(c.at(mid, 1).label == SMA::Bubble_label::limb);
  BOOST_CHECK_GT(c.at(mid, 1).length_quotient, 0.97);
  BOOST_CHECK_EQUAL(c.at(mid, 1).components, 2u);
  CGAL::Polygon_mesh_processing::reverse_face_orientations(tube);
  BOOST_CHECK(SMA::classify_vertices(tube, {0.05, 0.5}).at(mid, 1).label == SMA::Bubble_label::well);

  // Cone apex, α = 30°: L/R = π ≤ √2π and convex: tip.
  Mesh cone;
  SMA::make_cone(cone, pi / 6, 10);
  const std::size_t apex = std::size_t(closest_vertex(cone, Point(0, 0, std::cos(pi / 6))));
  const auto k = SMA::classify_vertices(cone, {0.05, 0.5});
  BOOST_CHECK(k.at(apex, 0).label == SMA::Bubble_label::tip);
  BOOST_CHECK(k.at(apex, 1).label == SMA::Bubble_label::tip);
  BOOST_CHECK_CLOSE(k.at(apex, 0).length_ratio, pi, 1e-9);

  // Pants junction: three curves, full (split); reversed: hollow.
  Mesh pants;
  SMA::make_sphere_with_holes(pants, 3, 10);
  std::size_t junction = 0;
  double best = -1;
  for (vertex_descriptor v : pants.vertices()) {
    double nearest = std::numeric_limits<double>::infinity();
    for (vertex_descriptor w : pants.vertices())
      if (pants.is_border(w))
        nearest = (std::min)(nearest, CGAL::to_double(CGAL::squared_distance(pants.point(v), pants.point(w))));
    if (nearest > best) {
      best = nearest;
      junction = std::size_t(v);
    }
  }
  const auto s = SMA::classify_vertices(pants, {std::sqrt(2.)});
  BOOST_CHECK(s.at(junction, 0).label == SMA::Bubble_label::split);
  CGAL::Polygon_mesh_processing::reverse_face_orientations(pants);
  BOOST_CHECK(SMA::classify_vertices(pants, {std::sqrt(2.)}).at(junction, 0).label ==
              SMA::Bubble_label::hollow);
}

BOOST_AUTO_TEST_CASE(parallel_equals_sequential)
{
  Mesh tm;
  SMA::make_torus(tm, 16, 1.0, 0.3);
  const auto radii = SMA::automatic_radii(tm, 4);
  const auto a = SMA::classify_vertices<CGAL::Sequential_tag>(tm, radii);
  const auto b = SMA::classify_vertices<CGAL::Parallel_if_available_tag>(tm, radii);
  BOOST_REQUIRE_EQUAL(a.measures.size(), b.measures.size());
  std::size_t two = 0;
  for (std::size_t k = 0; k < a.measures.size(); ++k) {
    BOOST_CHECK(a.measures[k].label == b.measures[k].label);
    BOOST_CHECK_EQUAL(a.measures[k].components, b.measures[k].components);
    BOOST_CHECK_EQUAL(a.measures[k].length_ratio, b.measures[k].length_ratio);
    two += (a.measures[k].components == 2);
  }
  BOOST_CHECK_EQUAL(a.faces_visited, b.faces_visited);
  BOOST_CHECK_GT(two, 0u); // the torus tube gives two curves at the larger radii
  // Parallel_tag derives from Sequential_tag in CGAL: the parallel path must still be taken.
  BOOST_CHECK(!SMA::internal::bubbles::runs_in_parallel<CGAL::Sequential_tag>());
#ifdef CGAL_LINKED_WITH_TBB
  BOOST_CHECK(SMA::internal::bubbles::runs_in_parallel<CGAL::Parallel_tag>());
#endif
}

BOOST_AUTO_TEST_CASE(query_language)
{
  // A hand-made classification of 3 vertices at 3 scales.
  SMA::Bubble_classification c;
  c.radii = {1, 2, 3};
  c.vertex_count = 3;
  using L = SMA::Bubble_label;
  const L table[3][3] = {{L::tip, L::mount, L::limb}, {L::tip, L::tip, L::tip}, {L::pit, L::dip, L::none}};
  for (std::size_t v = 0; v < 3; ++v)
    for (std::size_t i = 0; i < 3; ++i) {
      SMA::Bubble_measure m;
      m.label = table[v][i];
      c.measures.push_back(m);
    }
  auto run = [&](const std::string& q) { return SMA::query_vertices(SMA::parse_bubble_query(q, 3), c); };
  using V = std::vector<std::size_t>;
  BOOST_CHECK(run("AND [T,*,*]") == V({0, 1}));
  BOOST_CHECK(run("AND [T, M, *]") == V({0}));
  BOOST_CHECK(run("and [*, (M T), *]") == V({0, 1}));
  BOOST_CHECK(run("AND [*,(M,D),*]") == V({0, 2}));
  BOOST_CHECK(run("OR [P, *, L]") == V({0, 2}));
  BOOST_CHECK(run("OR [*,*,*]") == V({0, 1, 2}));
  BOOST_CHECK(run("AND [*,*,.]") == V({2}));
  BOOST_CHECK(run("OR [S, H, W]").empty());
  auto error_at = [&](const std::string& q, const std::string& where) {
    try {
      SMA::parse_bubble_query(q, 3);
    } catch (const SMA::Invalid_input& e) {
      return e.kind() == SMA::Error_kind::bad_parameter &&
             std::string(e.what()).find("position " + where) != std::string::npos;
    }
    return false;
  };
  BOOST_CHECK(error_at("AND [T,*]", "8"));      // two scales instead of three (at the ']')
  BOOST_CHECK(error_at("AND [T,X,*]", "7"));    // unknown label X
  BOOST_CHECK(error_at("XOR [T,*,*]", "0"));    // unknown keyword
  BOOST_CHECK(error_at("AND [T,*,*", "10"));    // missing ']'
  BOOST_CHECK(error_at("AND [(T M,*,*]", "10")); // '*' inside parentheses
  BOOST_CHECK(error_at("AND [T,*,*] x", "12")); // trailing text
  BOOST_CHECK_EXCEPTION(SMA::matches(SMA::parse_bubble_query("AND [*,*]", 2), c, 0), SMA::Invalid_input,
                        [](const SMA::Invalid_input& e) { return e.kind() == SMA::Error_kind::bad_parameter; });
}

namespace {

// Every labelling of 3 scales by T, M, D or none: 64 vertices, vertex index = base-4 digits.
const SMA::Bubble_label query_alphabet[4] = {SMA::Bubble_label::tip, SMA::Bubble_label::mount,
                                             SMA::Bubble_label::dip, SMA::Bubble_label::none};
const char query_letters[4] = {'T', 'M', 'D', '.'};

SMA::Bubble_classification all_labellings()
{
  SMA::Bubble_classification c;
  c.radii = {1, 2, 3};
  c.vertex_count = 64;
  for (std::size_t v = 0; v < 64; ++v)
    for (std::size_t i = 0, code = v; i < 3; ++i, code /= 4) {
      SMA::Bubble_measure m;
      m.label = query_alphabet[code % 4];
      c.measures.push_back(m);
    }
  return c;
}

// The letters of vertex v at its 3 scales, as the test writes them by hand (independent of the
// classification's storage).
std::array<char, 3> letters_of(std::size_t v)
{
  return {query_letters[v % 4], query_letters[(v / 4) % 4], query_letters[(v / 16) % 4]};
}

template <class Predicate>
std::vector<std::size_t> brute_force(Predicate predicate)
{
  std::vector<std::size_t> out;
  for (std::size_t v = 0; v < 64; ++v)
    if (predicate(letters_of(v)))
      out.push_back(v);
  return out;
}

// A random query tree of the test's own, printed as text and evaluated directly.
struct Test_expression
{
  int kind = 0;                        // 0 vector, 1 AND of children, 2 OR of children
  bool all = true;                     // vector: AND / OR over its scales
  std::vector<std::string> entries;    // vector: "*", or the allowed letters
  std::vector<Test_expression> children;

  bool eval(const std::array<char, 3>& l) const
  {
    if (kind == 0) {
      bool constrained = false, every = true, some = false;
      for (std::size_t i = 0; i < 3; ++i) {
        if (entries[i] == "*")
          continue;
        constrained = true;
        const bool ok = entries[i].find(l[i]) != std::string::npos;
        every = every && ok;
        some = some || ok;
      }
      return !constrained || (all ? every : some);
    }
    bool r = (kind == 1);
    for (const auto& c : children)
      r = (kind == 1) ? (r && c.eval(l)) : (r || c.eval(l));
    return r;
  }

  // Parentheses only where precedence needs them (an OR inside an AND), or at random.
  std::string text(std::mt19937& g, bool inside_and) const
  {
    std::string t;
    if (kind == 0) {
      t = std::string(g() % 2 ? (all ? "AND" : "OR") : (all ? "and" : "Or")) + (g() % 2 ? " [" : "[");
      for (std::size_t i = 0; i < 3; ++i) {
        const std::string& e = entries[i];
        if (e == "*" || (e.size() == 1 && g() % 2))
          t += e;
        else {
          t += '(';
          for (std::size_t k = 0; k < e.size(); ++k)
            t += (k > 0 ? (g() % 2 ? ", " : " ") : "") + std::string(1, char(g() % 2 ? e[k] : std::tolower(e[k])));
          t += ')';
        }
        t += i < 2 ? (g() % 2 ? "," : " , ") : "]";
      }
      return t;
    }
    for (std::size_t k = 0; k < children.size(); ++k)
      t += (k > 0 ? (kind == 1 ? " AND " : " or ") : "") + children[k].text(g, kind == 1);
    return (kind == 2 && inside_and) || g() % 4 == 0 ? "(" + t + ")" : t;
  }
};

Test_expression random_expression(std::mt19937& g, int depth)
{
  Test_expression e;
  e.kind = depth == 0 ? 0 : int(g() % 3);
  if (e.kind == 0) {
    e.all = g() % 2;
    for (int i = 0; i < 3; ++i) {
      std::string set;
      for (char c : query_letters)
        if (g() % 3 == 0)
          set += c;
      e.entries.push_back(set.empty() ? "*" : set);
    }
    return e;
  }
  const int n = 2 + int(g() % 2);
  for (int k = 0; k < n; ++k)
    e.children.push_back(random_expression(g, depth - 1));
  return e;
}

// Refused with bad_parameter, the message naming position `at` and containing `what`.
bool refused_at(const std::string& q, std::size_t at, const std::string& what, std::size_t scales = 3)
{
  try {
    SMA::parse_bubble_query(q, scales);
  } catch (const SMA::Invalid_input& e) {
    const std::string m = e.reason();
    const bool ok = e.kind() == SMA::Error_kind::bad_parameter &&
                    m.find(" at position " + std::to_string(at) + " of ") != std::string::npos &&
                    m.find(what) != std::string::npos;
    if (!ok)
      BOOST_TEST_MESSAGE("query \"" << q << "\": " << m);
    return ok;
  }
  BOOST_TEST_MESSAGE("query \"" << q << "\" was accepted");
  return false;
}

} // namespace

BOOST_AUTO_TEST_CASE(query_language_wild_cards_and_compounds)
{
  const auto c = all_labellings();
  auto run = [&](const std::string& q) { return SMA::query_vertices(SMA::parse_bubble_query(q, 3), c); };
  using A = std::array<char, 3>;

  // '*' is no constraint: OR of the constrained scales; differs from AND as soon as two scales
  // are constrained, coincides with it for one; a vector of wild cards matches every vertex.
  BOOST_CHECK(run("OR [T,*,M]") == brute_force([](A l) { return l[0] == 'T' || l[2] == 'M'; }));
  BOOST_CHECK(run("AND [T,*,M]") == brute_force([](A l) { return l[0] == 'T' && l[2] == 'M'; }));
  BOOST_CHECK(run("OR [T,*,M]").size() == 16 + 16 - 4 && run("AND [T,*,M]").size() == 4);
  BOOST_CHECK(run("OR [T,*,*]") == run("AND [T,*,*]"));
  BOOST_CHECK_EQUAL(run("OR [T,*,*]").size(), 16u);
  BOOST_CHECK_EQUAL(run("OR [*,*,*]").size(), 64u);
  BOOST_CHECK_EQUAL(run("AND [*,*,*]").size(), 64u);
  BOOST_CHECK(run("OR [(T M),*,(D .)]") ==
              brute_force([](A l) { return l[0] == 'T' || l[0] == 'M' || l[2] == 'D' || l[2] == '.'; }));

  // Compounds, nesting and precedence (AND before OR), against predicates written by hand.
  BOOST_CHECK(run("(AND [T,*,M]) OR (AND [*,D,D])") ==
              brute_force([](A l) { return (l[0] == 'T' && l[2] == 'M') || (l[1] == 'D' && l[2] == 'D'); }));
  BOOST_CHECK(run("AND [T,*,*] AND OR [*,M,D]") ==
              brute_force([](A l) { return l[0] == 'T' && (l[1] == 'M' || l[2] == 'D'); }));
  const auto a_or_b_and_c = brute_force([](A l) { return l[0] == 'T' || (l[1] == 'M' && l[2] == 'D'); });
  const auto a_or_b_then_c = brute_force([](A l) { return (l[0] == 'T' || l[1] == 'M') && l[2] == 'D'; });
  BOOST_REQUIRE(a_or_b_and_c != a_or_b_then_c); // the data tell the two readings apart
  BOOST_CHECK(run("AND [T,*,*] OR AND [*,M,*] AND AND [*,*,D]") == a_or_b_and_c);
  BOOST_CHECK(run("AND [T,*,*] OR (AND [*,M,*] AND AND [*,*,D])") == a_or_b_and_c);
  BOOST_CHECK(run("(AND [T,*,*] OR AND [*,M,*]) AND AND [*,*,D]") == a_or_b_then_c);
  BOOST_CHECK(run(" ( ( (and[t,*,*]) ) )") == run("AND [T,*,*]"));
  BOOST_CHECK(run("((AND [T,*,*] OR (OR [*,.,*])) AND (AND [*,*,(M D)] OR (AND [.,*,*])))") ==
              brute_force([](A l) {
                return (l[0] == 'T' || l[1] == '.') && ((l[2] == 'M' || l[2] == 'D') || l[0] == '.');
              }));

  // Random trees of the test's own, printed with random case, blanks and commas.
  std::mt19937 g(12345);
  for (int trial = 0; trial < 300; ++trial) {
    const auto e = random_expression(g, 3);
    const std::string text = e.text(g, false);
    BOOST_CHECK_MESSAGE(run(text) == brute_force([&](A l) { return e.eval(l); }), text);
  }

  // Depth: 64 nested parentheses are fine, 65 (or a bomb of 100000) refused at the 65th '('.
  auto nested = [](std::size_t depth) {
    return std::string(depth, '(') + "AND [T,*,*]" + std::string(depth, ')');
  };
  BOOST_CHECK(run(nested(64)) == run("AND [T,*,*]"));
  BOOST_CHECK(refused_at(nested(65), 64, "more than 64 nested parentheses"));
  BOOST_CHECK(refused_at(std::string(100000, '('), 64, "more than 64 nested parentheses"));
  // A long flat chain is no deep tree: neither parsing nor evaluation recurses on its length.
  std::string chain = "AND [T,*,*]";
  for (int k = 0; k < 20000; ++k)
    chain += k % 2 ? " OR AND [T,*,*]" : " AND OR [T,*,*]";
  BOOST_CHECK(run(chain) == run("AND [T,*,*]"));
}

BOOST_AUTO_TEST_CASE(query_language_errors)
{
  // Every malformed form: bad_parameter, the 0-based position and what was expected there.
  BOOST_CHECK(refused_at("", 0, "expected a vector (AND [...] or OR [...]) or '('"));
  BOOST_CHECK(refused_at("   ", 3, "found the end of the query"));
  BOOST_CHECK(refused_at("AND", 3, "expected '[' after AND"));
  BOOST_CHECK(refused_at("OR (T,*,*)", 3, "expected '[' after OR"));
  BOOST_CHECK(refused_at("[T,*,*]", 0, "expected AND or OR before '['"));
  BOOST_CHECK(refused_at("XOR [T,*,*]", 0, "unknown keyword 'XOR'"));
  BOOST_CHECK(refused_at("ANDX [T,*,*]", 0, "unknown keyword 'ANDX'"));
  BOOST_CHECK(refused_at("AND [T,*,*] AND NOT (OR [M,M,M])", 16, "unknown keyword 'NOT'"));
  BOOST_CHECK(refused_at("AND []", 5, "expected '*', a label or '('"));
  BOOST_CHECK(refused_at("AND [T,,*]", 7, "expected '*', a label or '('"));
  BOOST_CHECK(refused_at("AND [T,Q,*]", 7, "unknown label 'Q'"));
  BOOST_CHECK(refused_at("AND [(),*,*]", 6, "expected a label"));
  BOOST_CHECK(refused_at("AND [(T *),*,*]", 8, "expected a label or ')'"));
  BOOST_CHECK(refused_at("AND [(T M,*,*]", 10, "expected a label or ')'"));
  BOOST_CHECK(refused_at("AND [TM,*,*]", 6, "between parentheses"));
  BOOST_CHECK(refused_at("AND [T,*,*", 10, "expected ',' or ']', found the end of the query"));
  BOOST_CHECK(refused_at("AND [T,*,*,M]", 10, "too many entries: the classification has 3 scales"));
  BOOST_CHECK(refused_at("AND [T,*]", 8, "too few entries (2): the classification has 3 scales"));
  BOOST_CHECK(refused_at("AND [T,*,*] OR", 14, "expected a vector"));
  BOOST_CHECK(refused_at("AND [T,*,*] AND", 15, "expected a vector"));
  BOOST_CHECK(refused_at("AND [T,*,*] AND [M,*,*]", 16, "expected AND or OR before '['"));
  BOOST_CHECK(refused_at("AND [T,*,*] (AND [T,*,*])", 12, "expected AND, OR or the end of the query"));
  BOOST_CHECK(refused_at("AND [T,*,*] x", 12, "expected AND, OR or the end of the query"));
  BOOST_CHECK(refused_at("AND [T,*,*])", 11, "')' without a matching '('"));
  BOOST_CHECK(refused_at("(AND [T,*,*]", 12, "closing the '(' at position 0"));
  BOOST_CHECK(refused_at("(AND [T,*,*] OR (OR [M,*,*])", 28, "closing the '(' at position 0"));
  BOOST_CHECK(refused_at("()", 1, "expected a vector"));
  BOOST_CHECK(refused_at(std::string("AND [T,\0,*]", 11), 7, "byte 0x00"));
  BOOST_CHECK(refused_at("AND [T]", 6, "too few entries (1): the classification has 2 scales", 2));
  BOOST_CHECK(refused_at("AND [T,M]", 6, "too many entries: the classification has 1 scale ", 1));
  // A long hostile text is quoted as an excerpt, not in full.
  try {
    SMA::parse_bubble_query(std::string(5000, ' ') + "?", 3);
    BOOST_ERROR("accepted");
  } catch (const SMA::Invalid_input& e) {
    BOOST_CHECK(std::string(e.what()).size() < 300);
    BOOST_CHECK(std::string(e.what()).find("position 5000") != std::string::npos);
  }
  BOOST_CHECK_EXCEPTION(SMA::parse_bubble_query("AND [T]", 0), SMA::Invalid_input,
                        [](const SMA::Invalid_input& e) { return e.kind() == SMA::Error_kind::bad_parameter; });

  // Queries built by hand are checked before they are evaluated.
  const auto c = all_labellings();
  auto bad = [](const SMA::Invalid_input& e) { return e.kind() == SMA::Error_kind::bad_parameter; };
  SMA::Bubble_query q = SMA::parse_bubble_query("(AND [T,*,*]) OR (OR [*,M,D])", 3);
  BOOST_REQUIRE_EQUAL(q.nodes.size(), 3u);
  BOOST_CHECK(q.nodes.back().kind == SMA::Bubble_query::Node_kind::any_of);
  BOOST_CHECK(q.nodes.back().operands == std::vector<std::size_t>({0, 1}));
  BOOST_CHECK(!q.nodes[1].all_scales && q.nodes[1].allowed[0].empty());
  BOOST_CHECK(SMA::matches(q, c, 0) && !SMA::matches(q, c, 63)); // T T T; . . .
  BOOST_CHECK_EXCEPTION(SMA::matches(q, c, 64), SMA::Invalid_input, bad);
  auto cycle = q;
  cycle.nodes.back().operands.push_back(2);
  BOOST_CHECK_EXCEPTION(SMA::query_vertices(cycle, c), SMA::Invalid_input, bad);
  auto no_operand = q;
  no_operand.nodes.back().operands.clear();
  BOOST_CHECK_EXCEPTION(SMA::query_vertices(no_operand, c), SMA::Invalid_input, bad);
  BOOST_CHECK_EXCEPTION(SMA::query_vertices(SMA::Bubble_query(), c), SMA::Invalid_input, bad);
  BOOST_CHECK_EXCEPTION(SMA::query_vertices(SMA::parse_bubble_query("AND [T,*]", 2), c), SMA::Invalid_input, bad);
  auto short_measures = c;
  short_measures.measures.pop_back();
  BOOST_CHECK_EXCEPTION(SMA::query_vertices(q, short_measures), SMA::Invalid_input, bad);
}

BOOST_AUTO_TEST_CASE(segmentations)
{
  // Sphere at a small radius: every vertex is a mount, one patch; L/R is uniform (to 1 %).
  Mesh sphere;
  SMA::make_sphere(sphere, 6);
  const auto c = SMA::classify_vertices(sphere, {0.3});
  const auto labels = SMA::label_patches(sphere, c, 0);
  BOOST_CHECK_EQUAL(labels.patch_count, 1u);
  BOOST_CHECK_EQUAL(labels.patch_class[0], int(SMA::Bubble_label::mount));
  BOOST_CHECK(labels.adjacency.empty());
  BOOST_CHECK_EQUAL(SMA::curvature_patches(sphere, c, 0, 0.1).patch_count, 1u);
  BOOST_CHECK_EQUAL(SMA::curvature_patches(sphere, c, 0, 0.0).patch_count > 1, true);

  // Tube of length 4: two curves at 3 of 4 scales in the middle (persistently handle-like), one
  // near the ends; the middle band is one "two" patch, adjacent to the end patches.
  Mesh tube;
  SMA::make_cylinder(tube, 12, 0.1, 4);
  const auto t = SMA::classify_vertices(tube, {0.05, 0.5, 0.6, 0.7});
  const std::size_t mid = std::size_t(closest_vertex(tube, Point(0.1, 0, 2)));
  const std::size_t end = std::size_t(closest_vertex(tube, Point(0.1, 0, 0)));
  BOOST_CHECK(SMA::persistence_class(t, mid) == SMA::Persistence_class::two);
  BOOST_CHECK(SMA::persistence_class(t, end) != SMA::Persistence_class::two);
  const auto p = SMA::persistence_patches(tube, t);
  BOOST_CHECK_GE(p.patch_count, 3u);
  BOOST_CHECK_EQUAL(p.patch_class[p.vertex_patch[mid]], int(SMA::Persistence_class::two));
  std::size_t two_patches = 0;
  for (int k : p.patch_class)
    two_patches += (k == int(SMA::Persistence_class::two));
  BOOST_CHECK_EQUAL(two_patches, 1u);
  for (auto e : tube.edges()) { // every edge between patches is in the adjacency graph
    const std::size_t a = p.vertex_patch[std::size_t(tube.source(tube.halfedge(e)))];
    const std::size_t b = p.vertex_patch[std::size_t(tube.target(tube.halfedge(e)))];
    if (a != b)
      BOOST_CHECK(std::binary_search(p.adjacency.begin(), p.adjacency.end(),
                                     std::make_pair((std::min)(a, b), (std::max)(a, b))));
  }
  auto bad = [](const SMA::Invalid_input& e) { return e.kind() == SMA::Error_kind::bad_parameter; };
  BOOST_CHECK_EXCEPTION(SMA::label_patches(tube, t, 4), SMA::Invalid_input, bad);
  BOOST_CHECK_EXCEPTION(SMA::persistence_patches(tube, t, 0.4), SMA::Invalid_input, bad);
  BOOST_CHECK_EXCEPTION(SMA::curvature_patches(tube, t, 0, -1.0), SMA::Invalid_input, bad);
  BOOST_CHECK_EXCEPTION(SMA::label_patches(sphere, t, 0), SMA::Invalid_input, bad);
}

// ---- face subsets ---------------------------------------------------------------------------------

namespace {

// The mesh made of the faces of `tm` with `keep[face]` alone, with vertices and faces in the same
// relative order and every face starting at the same halfedge, so that the tracer meets the same
// corners in the same order: its answers must then be the same to the last bit.
Mesh submesh(const Mesh& tm, const std::vector<bool>& keep)
{
  // Which halfedge Surface_mesh::add_face makes halfedge(f): find the rotation once.
  Mesh probe;
  const auto a = probe.add_vertex(Point(0, 0, 0)), b = probe.add_vertex(Point(1, 0, 0)),
             c = probe.add_vertex(Point(0, 1, 0));
  const auto pf = probe.add_face(a, b, c);
  const std::size_t first = std::size_t(probe.source(probe.halfedge(pf))); // position of the source
  std::vector<vertex_descriptor> copy(tm.number_of_vertices());
  std::vector<bool> used(tm.number_of_vertices(), false);
  for (face_descriptor f : tm.faces())
    if (keep[std::size_t(f)])
      for (vertex_descriptor v : CGAL::vertices_around_face(tm.halfedge(f), tm))
        used[std::size_t(v)] = true;
  Mesh out;
  for (vertex_descriptor v : tm.vertices())
    if (used[std::size_t(v)])
      copy[std::size_t(v)] = out.add_vertex(tm.point(v));
  for (face_descriptor f : tm.faces()) {
    if (!keep[std::size_t(f)])
      continue;
    auto h = tm.halfedge(f);
    std::array<vertex_descriptor, 3> cycle;
    for (std::size_t k = 0; k < 3; ++k, h = tm.next(h)) // source of halfedge(f) at position `first`
      cycle[(first + k) % 3] = copy[std::size_t(tm.source(h))];
    const face_descriptor g = out.add_face(cycle[0], cycle[1], cycle[2]);
    BOOST_REQUIRE(g != Mesh::null_face());
    BOOST_REQUIRE(out.source(out.halfedge(g)) == copy[std::size_t(tm.source(tm.halfedge(f)))]);
  }
  return out;
}

} // namespace

BOOST_AUTO_TEST_CASE(face_subset_equals_the_submesh)
{
  // The upper hemisphere's faces (centroid above z = 0) of a sphere: a sphere centered on the cut
  // gives open arcs ending on it; the answers equal those on the mesh of those faces alone.
  Mesh tm;
  SMA::make_sphere(tm, 10);
  std::vector<bool> upper(tm.number_of_faces());
  for (face_descriptor f : tm.faces()) {
    double z = 0;
    for (vertex_descriptor v : CGAL::vertices_around_face(tm.halfedge(f), tm))
      z += tm.point(v).z();
    upper[std::size_t(f)] = z > 0;
  }
  const Mesh cap = submesh(tm, upper);
  BOOST_REQUIRE_LT(cap.number_of_faces(), tm.number_of_faces());
  SMA::Sphere_intersection_options restricted;
  restricted.face_subset = upper;
  restricted.keep_region = true;
  SMA::Sphere_intersection_options whole;
  whole.keep_region = true;
  const std::vector<double> radii{0.2, 0.5, 1.2, 1.9};
  std::vector<std::size_t> cap_index(tm.number_of_vertices(), 0);
  std::size_t next = 0;
  std::vector<bool> in_cap(tm.number_of_vertices(), false);
  for (face_descriptor f : tm.faces())
    if (upper[std::size_t(f)])
      for (vertex_descriptor v : CGAL::vertices_around_face(tm.halfedge(f), tm))
        in_cap[std::size_t(v)] = true;
  for (vertex_descriptor v : tm.vertices())
    if (in_cap[std::size_t(v)])
      cap_index[std::size_t(v)] = next++;
  std::size_t rim_centers = 0;
  for (vertex_descriptor v : tm.vertices()) {
    if (!in_cap[std::size_t(v)])
      continue;
    const vertex_descriptor w(static_cast<Mesh::size_type>(cap_index[std::size_t(v)]));
    const auto a = SMA::sphere_intersections(tm, v, radii, restricted);
    const auto b = SMA::sphere_intersections(cap, w, radii, whole);
    for (std::size_t i = 0; i < radii.size(); ++i) {
      BOOST_REQUIRE_EQUAL(a[i].curves.size(), b[i].curves.size());
      BOOST_CHECK_EQUAL(a[i].region.size(), b[i].region.size());
      for (std::size_t k = 0; k < a[i].curves.size(); ++k) {
        BOOST_CHECK_EQUAL(a[i].curves[k].length, b[i].curves[k].length);
        BOOST_CHECK_EQUAL(a[i].curves[k].closed, b[i].curves[k].closed);
        BOOST_CHECK_EQUAL(a[i].curves[k].arc_count, b[i].curves[k].arc_count);
      }
    }
    if (!cap.is_border(w))
      continue;
    // On the (zigzag) cut, the smallest sphere cuts one open arc, a part of the closed curve that
    // the whole sphere gives.
    ++rim_centers;
    BOOST_REQUIRE_EQUAL(a[0].curves.size(), 1u);
    BOOST_CHECK(!a[0].curves[0].closed);
    const auto full = SMA::sphere_intersection(tm, v, radii[0]);
    BOOST_REQUIRE_EQUAL(full.curves.size(), 1u);
    BOOST_CHECK(full.curves[0].closed);
    BOOST_CHECK_LT(a[0].curves[0].length, full.curves[0].length);
    BOOST_CHECK_GT(a[0].curves[0].length, 0.1 * full.curves[0].length);
  }
  BOOST_CHECK_GT(rim_centers, 10u);

  auto bad = [](const SMA::Invalid_input& e) { return e.kind() == SMA::Error_kind::bad_parameter; };
  SMA::Sphere_intersection_options wrong;
  wrong.face_subset.assign(3, true);
  BOOST_CHECK_EXCEPTION(SMA::sphere_intersections(tm, *tm.vertices().begin(), radii, wrong), SMA::Invalid_input, bad);
  const vertex_descriptor south = closest_vertex(tm, Point(0, 0, -1));
  BOOST_CHECK_EXCEPTION(SMA::sphere_intersections(tm, south, radii, restricted), SMA::Invalid_input, bad);
}

// ---- refinement of the persistence voting ---------------------------------------------------------

BOOST_AUTO_TEST_CASE(refined_persistence_on_cone_sphere_tube)
{
  // Cone, α = 30°, at radii below half the ring spacing: every vertex has one curve at every
  // scale (one class, one persistence patch). The apex has L = 2π sin α = π; a flank vertex away
  // from the rim sits in a flat fan, L ≈ 2π; a rim vertex sees half a fan, L ≈ π. With the
  // breakpoint T_s they are three patches: the apex (sharp), the flank, the rim ring (sharp).
  Mesh cone;
  SMA::make_cone(cone, pi / 6, 10);
  const auto c = SMA::classify_vertices(cone, {0.03, 0.045});
  BOOST_CHECK_EQUAL(SMA::persistence_patches(cone, c).patch_count, 1u);
  SMA::Persistence_refinement by_curvature;
  by_curvature.length_ratio_breaks = {SMA::Label_thresholds().sharp};
  by_curvature.split_by_status = false; // the flat flank has no sign of curvature
  const auto r = SMA::refined_persistence_patches(cone, c, by_curvature);
  BOOST_CHECK_EQUAL(r.patches.patch_count, 3u);
  const std::size_t apex = std::size_t(closest_vertex(cone, Point(0, 0, std::cos(pi / 6))));
  const auto apex_class = SMA::refined_persistence_class(c, apex, by_curvature);
  BOOST_CHECK(apex_class.persistence == SMA::Persistence_class::one);
  BOOST_CHECK_EQUAL(apex_class.level, 0u);
  BOOST_CHECK_CLOSE(apex_class.descriptor, pi, 1e-9);
  const std::size_t apex_patch = r.patches.vertex_patch[apex];
  BOOST_CHECK_EQUAL(std::count(r.patches.vertex_patch.begin(), r.patches.vertex_patch.end(), apex_patch), 1);
  std::size_t rim = 0, flank = 0;
  for (vertex_descriptor v : cone.vertices()) {
    const auto k = SMA::refined_persistence_class(c, std::size_t(v), by_curvature);
    if (cone.is_border(v)) {
      ++rim;
      BOOST_CHECK_EQUAL(k.level, 0u);
    } else if (std::size_t(v) != apex) {
      ++flank;
      BOOST_CHECK_EQUAL(k.level, 1u);
      BOOST_CHECK_GT(k.descriptor, 0.9 * 2 * pi);
    }
  }
  BOOST_CHECK_GT(rim, 0u);
  BOOST_CHECK_GT(flank, 0u);

  // Sphere: one class, rounded (T_s < L ≤ T_b), convex; reversed: concave. One patch each.
  Mesh sphere;
  SMA::make_sphere(sphere, 8);
  for (int pass = 0; pass < 2; ++pass) {
    const auto s = SMA::classify_vertices(sphere, {0.3, 0.5});
    const auto p = SMA::refined_persistence_patches(sphere, s);
    BOOST_REQUIRE_EQUAL(p.patches.patch_count, 1u);
    BOOST_CHECK(p.patch_refinement[0].persistence == SMA::Persistence_class::one);
    BOOST_CHECK_EQUAL(p.patch_refinement[0].level, 1u);
    BOOST_CHECK_EQUAL(p.patch_refinement[0].convex_or_full, pass == 0);
    CGAL::Polygon_mesh_processing::reverse_face_orientations(sphere);
  }

  // Tube: the middle is "two", cylindrical (l2/l1 ≈ 1 > T_c: level 1) and full; reversed: empty.
  Mesh tube;
  SMA::make_cylinder(tube, 12, 0.1, 4);
  const std::size_t mid = std::size_t(closest_vertex(tube, Point(0.1, 0, 2)));
  for (int pass = 0; pass < 2; ++pass) {
    const auto t = SMA::classify_vertices(tube, {0.05, 0.5, 0.6, 0.7});
    const auto k = SMA::refined_persistence_class(t, mid);
    BOOST_CHECK(k.persistence == SMA::Persistence_class::two);
    BOOST_CHECK_EQUAL(k.level, 1u);
    BOOST_CHECK_GT(k.descriptor, 0.97);
    BOOST_CHECK_EQUAL(k.convex_or_full, pass == 0);
    // Without breakpoints or status, the refinement is the plain persistence voting.
    SMA::Persistence_refinement none;
    none.length_ratio_breaks.clear();
    none.length_quotient_breaks.clear();
    none.split_by_status = false;
    BOOST_CHECK(SMA::refined_persistence_patches(tube, t, none).patches.vertex_patch ==
                SMA::persistence_patches(tube, t).vertex_patch);
    CGAL::Polygon_mesh_processing::reverse_face_orientations(tube);
  }
  auto bad = [](const SMA::Invalid_input& e) { return e.kind() == SMA::Error_kind::bad_parameter; };
  SMA::Persistence_refinement unsorted;
  unsorted.length_ratio_breaks = {2, 1};
  BOOST_CHECK_EXCEPTION(SMA::refined_persistence_class(c, 0, unsorted), SMA::Invalid_input, bad);
}

// ---- progress -------------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(classify_vertices_reports_progress_and_cancels)
{
  Mesh tm;
  SMA::make_torus(tm, 12, 1.0, 0.3);
  const std::vector<double> radii{0.2, 0.6};
  for (int parallel = 0; parallel < 2; ++parallel) {
    std::vector<double> seen;
    const SMA::Bubble_options options;
    const auto record = CGAL::parameters::callback([&](double f) {
      seen.push_back(f);
      return true;
    });
    const auto c = parallel ? SMA::classify_vertices<CGAL::Parallel_if_available_tag>(tm, radii, options, record)
                            : SMA::classify_vertices<CGAL::Sequential_tag>(tm, radii, options, record);
    BOOST_CHECK_EQUAL(c.vertex_count, tm.number_of_vertices());
    BOOST_REQUIRE_GE(seen.size(), 2u);
    BOOST_CHECK(std::is_sorted(seen.begin(), seen.end()));
    BOOST_CHECK_GT(seen.front(), 0.0);
    BOOST_CHECK_EQUAL(seen.back(), 1.0);
    int calls = 0;
    const auto cancel_third = CGAL::parameters::callback([&](double) { return ++calls < 3; });
    auto run = [&] {
      return parallel ? SMA::classify_vertices<CGAL::Parallel_if_available_tag>(tm, radii, options, cancel_third)
                      : SMA::classify_vertices<CGAL::Sequential_tag>(tm, radii, options, cancel_third);
    };
    BOOST_CHECK_THROW(run(), SMA::Operation_cancelled);
    BOOST_CHECK_EQUAL(calls, 3);
  }
}

// ---- work counters and center subsets (what bench_bubbles reports) -------------------------------

// faces_crossed = Σ over centers and radii of the faces of U(p, R_i) with a vertex not strictly
// inside the ball (the (face, radius) pairs the tracer traces), computed here from the regions of
// sphere_intersections() and an independent inside test.
BOOST_AUTO_TEST_CASE(faces_crossed_counts_the_traced_pairs)
{
  Mesh tm;
  SMA::make_torus(tm, 14, 1.0, 0.35);
  const auto radii = SMA::automatic_radii(tm, 5);
  const auto c = SMA::classify_vertices(tm, radii);
  SMA::Sphere_intersection_options keep;
  keep.keep_region = true;
  std::size_t pairs = 0, largest_regions = 0;
  for (vertex_descriptor v : tm.vertices()) {
    const auto all = SMA::sphere_intersections(tm, v, radii, keep);
    for (std::size_t i = 0; i < radii.size(); ++i)
      for (face_descriptor f : all[i].region) {
        bool all_inside = true;
        for (vertex_descriptor w : CGAL::vertices_around_face(tm.halfedge(f), tm))
          all_inside = all_inside && CGAL::compare_squared_distance(tm.point(v), tm.point(w), radii[i] * radii[i]) ==
                                         CGAL::SMALLER;
        pairs += all_inside ? 0 : 1;
      }
    largest_regions += all.back().region.size();
  }
  BOOST_CHECK_GT(pairs, 0u);
  BOOST_CHECK_EQUAL(c.faces_crossed, pairs);
  BOOST_CHECK_EQUAL(c.faces_visited, largest_regions);
  const auto p = SMA::classify_vertices<CGAL::Parallel_if_available_tag>(tm, radii);
  BOOST_CHECK_EQUAL(p.faces_crossed, c.faces_crossed);
}

// The benchmark's subset of centers (every k-th vertex) gets the measures of the full run.
BOOST_AUTO_TEST_CASE(subset_of_centers_equals_the_full_run)
{
  Mesh tm;
  SMA::make_sphere(tm, 10, 1.0);
  const auto radii = SMA::automatic_radii(tm, 4);
  const auto full = SMA::classify_vertices(tm, radii);
  std::vector<vertex_descriptor> centers;
  for (std::size_t k = 0; k < tm.number_of_vertices(); k += 7)
    centers.push_back(vertex_descriptor(static_cast<Mesh::size_type>(k)));
  const auto part = SMA::classify_centers<CGAL::Sequential_tag>(
      tm, radii, centers, SMA::Bubble_options(), CGAL::parameters::default_values());
  BOOST_REQUIRE_EQUAL(part.measures.size(), full.measures.size());
  std::size_t compared = 0;
  for (vertex_descriptor v : centers)
    for (std::size_t i = 0; i < radii.size(); ++i) {
      const auto& a = part.at(std::size_t(v), i);
      const auto& b = full.at(std::size_t(v), i);
      BOOST_CHECK(a.label == b.label);
      BOOST_CHECK_EQUAL(a.components, b.components);
      BOOST_CHECK_EQUAL(a.length_ratio, b.length_ratio);
      ++compared;
    }
  BOOST_CHECK_EQUAL(compared, centers.size() * radii.size());
  BOOST_CHECK_GT(part.faces_visited, 0u);
  BOOST_CHECK_LT(part.faces_visited, full.faces_visited);
}

BOOST_AUTO_TEST_SUITE_END()
