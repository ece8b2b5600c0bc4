// Tests of test_surfaces.h: for every generator, at several resolutions and with both
// CGAL::Surface_mesh and CGAL::Polyhedron_3, the exact topology (through topology_summary),
// validity, no degenerate face, the documented smallest angle, and geometric known answers
// computed from the shapes' formulas (never from the generators' own output); then the
// rejection of every kind of bad parameter.

#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/test_surfaces.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/mpl/list.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <set>
#include <vector>

BOOST_AUTO_TEST_SUITE(test_surfaces)

namespace SMA = CGAL::Surface_mesh_analysis;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Surface_mesh = CGAL::Surface_mesh<Point>;
using Polyhedron = CGAL::Polyhedron_3<K>;
using Mesh_types = boost::mpl::list<Surface_mesh, Polyhedron>;

namespace {

const double pi = 3.14159265358979323846;
const double not_a_number = std::numeric_limits<double>::quiet_NaN();
const double infinity = std::numeric_limits<double>::infinity();

double degrees(double radians) { return radians * 180 / pi; }

// ------------------------------------------------------------------ mesh measurements

template <class Mesh>
Point point(const Mesh& tm, typename boost::graph_traits<Mesh>::vertex_descriptor v)
{
  return get(CGAL::vertex_point, tm, v);
}

template <class Mesh>
std::vector<Point> all_points(const Mesh& tm)
{
  std::vector<Point> points;
  for (auto v : vertices(tm))
    points.push_back(point(tm, v));
  return points;
}

/// Angle at `b` of the triangle (a, b, c).
double angle_at(const Point& a, const Point& b, const Point& c)
{
  const Vector u = a - b, w = c - b;
  return std::atan2(std::sqrt(CGAL::cross_product(u, w).squared_length()), u * w);
}

template <class Mesh>
double min_angle_degrees(const Mesh& tm)
{
  double smallest = 180;
  for (auto f : faces(tm)) {
    auto h = halfedge(f, tm);
    const Point p[3] = {point(tm, source(h, tm)), point(tm, target(h, tm)),
                        point(tm, target(next(h, tm), tm))};
    for (int i = 0; i < 3; ++i)
      smallest = std::min(smallest, degrees(angle_at(p[(i + 2) % 3], p[i], p[(i + 1) % 3])));
  }
  return smallest;
}

/// Sum of the angles of the faces around `v`.
template <class Mesh>
double angle_sum(const Mesh& tm, typename boost::graph_traits<Mesh>::vertex_descriptor v)
{
  double sum = 0;
  for (auto h : CGAL::halfedges_around_target(v, tm))
    if (!is_border(h, tm))
      sum += angle_at(point(tm, source(h, tm)), point(tm, v), point(tm, target(next(h, tm), tm)));
  return sum;
}

template <class Mesh>
Vector face_normal(const Mesh& tm, typename boost::graph_traits<Mesh>::face_descriptor f)
{
  auto h = halfedge(f, tm);
  const Point a = point(tm, source(h, tm)), b = point(tm, target(h, tm)),
              c = point(tm, target(next(h, tm), tm));
  return CGAL::cross_product(b - a, c - a);
}

template <class Mesh>
Point face_centroid(const Mesh& tm, typename boost::graph_traits<Mesh>::face_descriptor f)
{
  auto h = halfedge(f, tm);
  return CGAL::centroid(point(tm, source(h, tm)), point(tm, target(h, tm)),
                        point(tm, target(next(h, tm), tm)));
}

double distance_to_origin(const Point& p) { return std::sqrt((p - CGAL::ORIGIN).squared_length()); }
double distance_to_z_axis(const Point& p) { return std::hypot(p.x(), p.y()); }

/// The points of a boundary cycle.
template <class Mesh>
std::vector<Point> cycle_points(const Mesh& tm, const SMA::Boundary_cycle<Mesh>& cycle)
{
  std::vector<Point> points;
  for (auto h : cycle.halfedges)
    points.push_back(point(tm, target(h, tm)));
  return points;
}

/// Direction of the centroid of a closed polygon seen as a curve (each edge weighted by its
/// length), which stays near the centre of the circle the polygon is inscribed in however
/// unevenly its vertices are spread.
Vector curve_centroid_direction(const std::vector<Point>& polygon)
{
  Vector sum = CGAL::NULL_VECTOR;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point& a = polygon[i];
    const Point& b = polygon[(i + 1) % polygon.size()];
    sum = sum + std::sqrt(CGAL::squared_distance(a, b)) * (CGAL::midpoint(a, b) - CGAL::ORIGIN);
  }
  return sum / std::sqrt(sum.squared_length());
}

double angle_between(const Vector& a, const Vector& b)
{
  return std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b);
}

// ------------------------------------------------------------------ shared checks

struct Expected_topology
{
  long euler_characteristic;
  long genus;
  std::size_t boundaries;
};

/// Everything every generated surface must satisfy, and its documented smallest angle.
template <class Mesh>
SMA::Topology_summary<Mesh> check_surface(const Mesh& tm, const Expected_topology& expected,
                                          double min_angle_bound)
{
  BOOST_TEST_REQUIRE(num_faces(tm) > 0u);
  BOOST_TEST(CGAL::is_valid_polygon_mesh(tm));
  const auto summary = SMA::topology_summary(tm);
  BOOST_TEST(summary.euler_characteristic == expected.euler_characteristic);
  BOOST_TEST(summary.genus == expected.genus);
  BOOST_TEST(summary.boundaries.size() == expected.boundaries);
  BOOST_TEST(summary.components.size() == 1u);
  BOOST_TEST(summary.is_manifold());
  BOOST_TEST(summary.is_triangle_mesh());
  BOOST_TEST(summary.degenerate_faces.empty());
  BOOST_TEST(summary.isolated_vertices == 0u);
  BOOST_TEST(min_angle_degrees(tm) >= min_angle_bound);
  return summary;
}

bool is_bad_parameter(const SMA::Invalid_input& e) { return e.kind() == SMA::Error_kind::bad_parameter; }

/// The message names the function and the offending argument.
auto bad_parameter_mentioning(const std::string& caller, const std::string& word)
{
  return [caller, word](const SMA::Invalid_input& e) {
    const std::string message = e.what();
    return is_bad_parameter(e) && message.find(caller) == 0 && message.find(word) != std::string::npos;
  };
}

double relative_error(double value, double exact) { return std::abs(value - exact) / std::abs(exact); }

} // namespace

// ====================================================================== sphere

BOOST_AUTO_TEST_CASE_TEMPLATE(sphere_topology_counts_and_radius, Mesh, Mesh_types)
{
  for (int n : {1, 4, 16})
    for (double radius : {1., 2.5}) {
      BOOST_TEST_CONTEXT("n = " << n << ", radius = " << radius)
      {
        Mesh tm;
        SMA::make_sphere(tm, n, radius);
        check_surface(tm, {2, 0, 0}, 45.);
        BOOST_TEST(num_vertices(tm) == std::size_t(10 * n * n + 2));
        BOOST_TEST(num_faces(tm) == std::size_t(20 * n * n));
        for (const Point& p : all_points(tm))
          BOOST_TEST(distance_to_origin(p) == radius, boost::test_tools::tolerance(1e-12));
        // Inscribed: a smaller volume, by O(1/n²); positive means outward normals.
        const double exact = 4 * pi * radius * radius * radius / 3, volume = PMP::volume(tm);
        BOOST_TEST(volume > 0);
        BOOST_TEST(volume < exact);
        BOOST_TEST(relative_error(volume, exact) <= 1. / (n * n));
      }
    }
}

// ====================================================================== torus

BOOST_AUTO_TEST_CASE_TEMPLATE(torus_topology_and_geometry, Mesh, Mesh_types)
{
  struct Radii { double R, r; };
  for (int n : {6, 12, 24})
    for (Radii radii : {Radii{1, 0.4}, Radii{3, 1}}) {
      BOOST_TEST_CONTEXT("n = " << n << ", R = " << radii.R << ", r = " << radii.r)
      {
        Mesh tm;
        SMA::make_torus(tm, n, radii.R, radii.r);
        check_surface(tm, {0, 1, 0}, 35.);
        for (const Point& p : all_points(tm)) {
          const double d = distance_to_z_axis(p) - radii.R;
          BOOST_TEST(d * d + p.z() * p.z() == radii.r * radii.r, boost::test_tools::tolerance(1e-12));
        }
        // Inscribed polygons of m sides lose a fraction (π/m)²/6 of a circle's length: the
        // area is off by about that for m = n; we allow three times as much.
        const double area = PMP::area(tm), volume = PMP::volume(tm);
        BOOST_TEST(relative_error(area, 4 * pi * pi * radii.R * radii.r) <= pi * pi / (2. * n * n));
        BOOST_TEST(volume > 0);
        BOOST_TEST(relative_error(volume, 2 * pi * pi * radii.R * radii.r * radii.r) <= pi * pi / (n * n));
      }
    }
}

// ====================================================================== genus g

namespace {

/// The documented plate: domain D of rim radius 0.9 around hole centres 1.5 apart, holes of
/// radius 0.6, at distance t = 0.3; area by Pappus' theorem.
double plate_surface_area(int g)
{
  const double t = 0.3, rho = 0.6, rim = 0.9, row = 1.5 * (g - 1);
  const double domain = pi * rim * rim + 2 * rim * row - g * pi * rho * rho;
  const double boundary_length = 2 * pi * rim + 2 * row + g * 2 * pi * rho;
  const double total_turning = 2 * pi - g * 2 * pi;
  return 2 * domain + pi * t * boundary_length + 2 * t * t * total_turning;
}

template <class Mesh>
void check_genus_surface(int g, int n)
{
  BOOST_TEST_CONTEXT("genus " << g << ", n = " << n)
  {
    Mesh tm;
    SMA::make_genus_surface(tm, g, n);
    check_surface(tm, {2 - 2 * g, g, 0}, 20.);
    const double t = 0.3, edge = (0.6 + 0.6 * pi) / n;
    for (const Point& p : all_points(tm)) {
      BOOST_TEST(std::abs(p.z()) <= t + 1e-12);
      BOOST_TEST(p.x() >= -1.2 - 1e-12);
      BOOST_TEST(p.x() <= 1.5 * (g - 1) + 1.2 + 1e-12);
      BOOST_TEST(std::abs(p.y()) <= 1.2 + 1e-12);
    }
    // The half tubes' cross-sections are inscribed polygons with sides of about `edge` on a
    // circle of radius t: a fraction (edge / t)² / 24 of their length is lost; flat parts lose
    // less. We allow twice that fraction of the whole area.
    BOOST_TEST(relative_error(PMP::area(tm), plate_surface_area(g)) <= (edge / t) * (edge / t) / 12);
    BOOST_TEST(PMP::volume(tm) > 0);
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(genus_1_to_6_surface_mesh)
{
  for (int g = 1; g <= 6; ++g)
    for (int n : {8, 16})
      check_genus_surface<Surface_mesh>(g, n);
}

BOOST_AUTO_TEST_CASE(genus_polyhedron_and_large_genus)
{
  for (int g : {1, 2, 3})
    check_genus_surface<Polyhedron>(g, 12);
  check_genus_surface<Surface_mesh>(11, 6);
  check_genus_surface<Surface_mesh>(2, 40);
}

// ====================================================================== genus g with holes

BOOST_AUTO_TEST_CASE(genus_surfaces_with_holes)
{
  for (int g : {1, 2, 3})
    for (int k : {1, 2, 3}) {
      BOOST_TEST_CONTEXT("genus " << g << ", " << k << " holes")
      {
        Surface_mesh tm, closed;
        SMA::make_genus_surface_with_holes(tm, g, k, 16);
        SMA::make_genus_surface(closed, g, 16);
        check_surface(tm, {2 - 2 * g - k, g, std::size_t(k)}, 20.);
        const auto kept = all_points(closed);
        const std::set<Point> of_closed(kept.begin(), kept.end());
        for (const Point& p : all_points(tm)) // the holes only remove
          BOOST_TEST(of_closed.count(p) == 1u);
        BOOST_TEST(num_faces(tm) < num_faces(closed));
      }
    }
  Polyhedron p;
  SMA::make_genus_surface_with_holes(p, 2, 2, 12);
  check_surface(p, {-4, 2, 2u}, 20.);
  Surface_mesh tm;
  BOOST_CHECK_EXCEPTION(SMA::make_genus_surface_with_holes(tm, 2, 0, 16), SMA::Invalid_input,
                        bad_parameter_mentioning("make_genus_surface_with_holes", "holes"));
  BOOST_CHECK_EXCEPTION(SMA::make_genus_surface_with_holes(tm, 1, 500, 8), SMA::Invalid_input,
                        bad_parameter_mentioning("make_genus_surface_with_holes", "higher resolution"));
  BOOST_CHECK_EXCEPTION(SMA::make_genus_surface_with_holes(tm, 0, 1, 16), SMA::Invalid_input, is_bad_parameter);
}

// ====================================================================== disk

BOOST_AUTO_TEST_CASE_TEMPLATE(disk_hexagonal_rings, Mesh, Mesh_types)
{
  for (int n : {1, 5, 20})
    for (double radius : {1., 3.}) {
      BOOST_TEST_CONTEXT("n = " << n << ", radius = " << radius)
      {
        Mesh tm;
        SMA::make_disk(tm, n, radius);
        const auto summary = check_surface(tm, {1, 0, 1}, 40.);
        BOOST_TEST(num_vertices(tm) == std::size_t(3 * n * (n + 1) + 1));
        BOOST_TEST(num_faces(tm) == std::size_t(6 * n * n));
        for (const Point& p : all_points(tm)) {
          BOOST_TEST(p.z() == 0.);
          BOOST_TEST(distance_to_origin(p) <= radius * (1 + 1e-12));
        }
        for (auto f : faces(tm))
          BOOST_TEST(face_normal(tm, f).z() > 0);
        // The boundary is the regular 6n-gon inscribed in the circle; the mesh covers it.
        const auto& rim = summary.boundaries.front();
        BOOST_TEST(rim.halfedges.size() == std::size_t(6 * n));
        for (const Point& p : cycle_points(tm, rim))
          BOOST_TEST(distance_to_origin(p) == radius, boost::test_tools::tolerance(1e-12));
        const int m = 6 * n;
        BOOST_TEST(rim.length == 2 * m * radius * std::sin(pi / m), boost::test_tools::tolerance(1e-12));
        BOOST_TEST(PMP::area(tm) == m * radius * radius * std::sin(2 * pi / m) / 2,
                   boost::test_tools::tolerance(1e-12));
        BOOST_TEST(relative_error(PMP::area(tm), pi * radius * radius) <= std::pow(2 * pi / m, 2) / 6);
      }
    }
}

// ====================================================================== cylinder

BOOST_AUTO_TEST_CASE_TEMPLATE(cylinder_two_boundaries, Mesh, Mesh_types)
{
  struct Size { double radius, height; };
  for (int n : {3, 8, 32})
    for (Size size : {Size{1, 2}, Size{0.5, 3}}) {
      BOOST_TEST_CONTEXT("n = " << n << ", radius = " << size.radius << ", height = " << size.height)
      {
        Mesh tm;
        SMA::make_cylinder(tm, n, size.radius, size.height);
        const auto summary = check_surface(tm, {0, 0, 2}, 40.); // height ≥ one edge
        for (const Point& p : all_points(tm)) {
          BOOST_TEST(distance_to_z_axis(p) == size.radius, boost::test_tools::tolerance(1e-12));
          BOOST_TEST(p.z() >= 0.);
          BOOST_TEST(p.z() <= size.height);
        }
        for (auto f : faces(tm)) {
          const Point c = face_centroid(tm, f);
          BOOST_TEST(face_normal(tm, f) * Vector(c.x(), c.y(), 0) > 0); // away from the axis
        }
        for (const auto& cycle : summary.boundaries) {
          BOOST_TEST(cycle.halfedges.size() == std::size_t(n));
          BOOST_TEST(cycle.length == 2 * n * size.radius * std::sin(pi / n),
                     boost::test_tools::tolerance(1e-12));
          BOOST_TEST(relative_error(cycle.length, 2 * pi * size.radius) <= std::pow(pi / n, 2) / 6);
          const double z = point(tm, target(cycle.halfedges.front(), tm)).z();
          for (const Point& p : cycle_points(tm, cycle))
            BOOST_TEST(p.z() == z); // an end circle, at z = 0 or z = height
        }
        BOOST_TEST(relative_error(PMP::area(tm), 2 * pi * size.radius * size.height) <= std::pow(pi / n, 2) / 2);
      }
    }
}

// ====================================================================== sphere with holes

namespace {

/// Checks the sphere with k holes: vertices on the sphere, outward normals, round holes of equal
/// size, the first at the north pole, holes well apart, and the area of the sphere minus the
/// caps whose boundary circles have the boundaries' lengths.
template <class Mesh>
void check_sphere_with_holes(int k, int n, double radius)
{
  BOOST_TEST_CONTEXT(k << " holes, n = " << n << ", radius = " << radius)
  {
    Mesh tm;
    SMA::make_sphere_with_holes(tm, k, n, radius);
    const auto summary = check_surface(tm, {2 - k, 0, std::size_t(k)}, 20.);
    for (const Point& p : all_points(tm))
      BOOST_TEST(distance_to_origin(p) == radius, boost::test_tools::tolerance(1e-12));
    for (auto f : faces(tm))
      BOOST_TEST(face_normal(tm, f) * (face_centroid(tm, f) - CGAL::ORIGIN) > 0);

    const double edge = pi / (3 * n); // on the unit sphere
    std::vector<Vector> centres;
    std::vector<double> cap_radii; // angular
    double caps_area = 0;
    for (const auto& cycle : summary.boundaries) {
      const auto points = cycle_points(tm, cycle);
      const Vector c = curve_centroid_direction(points);
      double smallest = pi, largest = 0;
      for (const Point& p : points) {
        smallest = std::min(smallest, angle_between(c, p - CGAL::ORIGIN));
        largest = std::max(largest, angle_between(c, p - CGAL::ORIGIN));
      }
      BOOST_TEST(largest - smallest <= 0.2 * largest); // round
      const double beta = std::asin(cycle.length / (2 * pi * radius));
      caps_area += 2 * pi * radius * radius * (1 - std::cos(beta));
      centres.push_back(c);
      cap_radii.push_back(beta);
    }
    // Same size: the lengths agree up to the chords' shortening.
    const auto [shortest, longest] = std::minmax_element(cap_radii.begin(), cap_radii.end());
    BOOST_TEST(*longest - *shortest <= 0.05 * *longest);
    // One hole centred at the north pole, up to the bias of the vertices inserted on the
    // boundary, which are off the circle by at most the sagitta edge² / (8 sin β).
    const double sagitta = edge * edge / (8 * std::sin(*shortest));
    BOOST_TEST(std::any_of(centres.begin(), centres.end(), [sagitta](const Vector& c) {
      return angle_between(c, Vector(0, 0, 1)) < 2 * sagitta;
    }));
    // Well apart: gaps between holes at least about 0.4 of their centres' smallest angle.
    double closest = pi, smallest_gap = pi;
    for (std::size_t i = 0; i < centres.size(); ++i)
      for (std::size_t j = i + 1; j < centres.size(); ++j) {
        const double angle = angle_between(centres[i], centres[j]);
        closest = std::min(closest, angle);
        smallest_gap = std::min(smallest_gap, angle - cap_radii[i] - cap_radii[j]);
      }
    if (k > 1)
      BOOST_TEST(smallest_gap >= 0.38 * closest);
    // Inscribed triangles with edges about `edge` lose a fraction of order edge² of the area;
    // each hole's boundary polygon (and the caps deduced from its length) is off by as much.
    const double exact = 4 * pi * radius * radius - caps_area;
    BOOST_TEST(relative_error(PMP::area(tm), exact) <= (0.5 + k / 10.) * edge * edge);
    if (k == 2)
      BOOST_TEST(angle_between(centres[0], centres[1]) == pi, boost::test_tools::tolerance(1e-3));
    if (k == 4) // a regular tetrahedron
      for (std::size_t i = 1; i < centres.size(); ++i)
        BOOST_TEST(angle_between(centres[0], centres[i]) == std::acos(-1. / 3),
                   boost::test_tools::tolerance(1e-2));
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(sphere_with_1_to_8_holes)
{
  for (int k = 1; k <= 8; ++k)
    check_sphere_with_holes<Surface_mesh>(k, 8, 1.);
}

BOOST_AUTO_TEST_CASE(pants_at_several_resolutions_and_polyhedron)
{
  for (int n : {4, 16})
    check_sphere_with_holes<Surface_mesh>(3, n, 2.);
  check_sphere_with_holes<Polyhedron>(3, 6, 1.);
  check_sphere_with_holes<Polyhedron>(6, 6, 1.);
  check_sphere_with_holes<Surface_mesh>(30, 12, 1.);
}

// ====================================================================== torus with holes

namespace {

template <class Mesh>
void check_torus_with_holes(int k, int n, double R, double r)
{
  BOOST_TEST_CONTEXT(k << " holes, n = " << n << ", R = " << R << ", r = " << r)
  {
    Mesh tm;
    SMA::make_torus_with_holes(tm, k, n, R, r);
    const auto summary = check_surface(tm, {-k, 1, std::size_t(k)}, 20.);
    for (const Point& p : all_points(tm)) {
      const double d = distance_to_z_axis(p) - R;
      BOOST_TEST(d * d + p.z() * p.z() == r * r, boost::test_tools::tolerance(1e-12));
    }
    for (auto f : faces(tm)) { // out of the solid torus: along the direction from the tube's core
      const Point c = face_centroid(tm, f);
      const Vector radial = Vector(c.x(), c.y(), 0) / distance_to_z_axis(c);
      const Vector from_core = (c - CGAL::ORIGIN) - R * radial;
      BOOST_TEST(face_normal(tm, f) * from_core > 0);
    }
    // Congruent holes (the mesh is symmetric): equal lengths; centred on the outer equator
    // at the angles 2πj/k (each hole is symmetric about its meridian plane and about z = 0, so
    // the mean of its boundary points lies on that line).
    std::vector<double> azimuths;
    for (const auto& cycle : summary.boundaries) {
      BOOST_TEST(cycle.length == summary.boundaries.front().length, boost::test_tools::tolerance(1e-9));
      const auto points = cycle_points(tm, cycle);
      const Vector c = curve_centroid_direction(points);
      BOOST_TEST(std::abs(c.z()) <= 1e-9);
      azimuths.push_back(std::atan2(c.y(), c.x()));
    }
    for (double a : azimuths) {
      const double steps = a / (2 * pi / k);
      BOOST_TEST(std::abs(steps - std::round(steps)) <= 1e-9);
    }
    BOOST_TEST(PMP::area(tm) < 4 * pi * pi * R * r);
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(torus_with_holes_surface_mesh)
{
  for (int k : {1, 2, 3, 5, 8})
    check_torus_with_holes<Surface_mesh>(k, 24, 1, 0.4);
  check_torus_with_holes<Surface_mesh>(3, 40, 1, 0.4);
  check_torus_with_holes<Surface_mesh>(4, 16, 3, 1);
}

BOOST_AUTO_TEST_CASE(torus_with_holes_polyhedron)
{
  check_torus_with_holes<Polyhedron>(1, 12, 1, 0.4);
  check_torus_with_holes<Polyhedron>(2, 12, 1, 0.4);
}

// ====================================================================== cone

namespace {

template <class Mesh>
void check_cone(double alpha, int n, double slant, double min_angle_bound)
{
  BOOST_TEST_CONTEXT("alpha = " << alpha << ", n = " << n << ", slant = " << slant)
  {
    Mesh tm;
    SMA::make_cone(tm, alpha, n, slant);
    const auto summary = check_surface(tm, {1, 0, 1}, min_angle_bound);
    const double sin_a = std::sin(alpha), cos_a = std::cos(alpha);

    // The apex: the highest vertex, at (0, 0, L cos α), total angle 2π sin α.
    auto apex = *vertices(tm).begin();
    for (auto v : vertices(tm))
      if (point(tm, v).z() > point(tm, apex).z())
        apex = v;
    BOOST_TEST(CGAL::squared_distance(point(tm, apex), Point(0, 0, slant * cos_a)) <= 1e-24);
    BOOST_TEST(angle_sum(tm, apex) == 2 * pi * sin_a, boost::test_tools::tolerance(1e-12));

    // Every vertex but the apex's neighbours (documented) is on the cone.
    std::vector<Point> first_ring;
    for (auto h : CGAL::halfedges_around_target(apex, tm))
      first_ring.push_back(point(tm, source(h, tm)));
    for (const Point& p : all_points(tm)) {
      if (std::find(first_ring.begin(), first_ring.end(), p) != first_ring.end())
        continue;
      BOOST_TEST(distance_to_z_axis(p) == (slant * cos_a - p.z()) * sin_a / cos_a,
                 boost::test_tools::tolerance(1e-9));
    }
    for (auto f : faces(tm)) { // on the side of the cone's outer normal
      const Point c = face_centroid(tm, f);
      const Vector radial = Vector(c.x(), c.y(), 0) / distance_to_z_axis(c);
      BOOST_TEST(face_normal(tm, f) * (cos_a * radial + Vector(0, 0, sin_a)) > 0);
    }

    // The rim: ring n, a regular polygon of max(3, round(6 n sin α)) vertices inscribed in the
    // circle of radius L sin α in the plane z = 0.
    const auto& rim = summary.boundaries.front();
    const int m = std::max(3, int(std::lround(6 * n * sin_a)));
    BOOST_TEST(rim.halfedges.size() == std::size_t(m));
    for (const Point& p : cycle_points(tm, rim)) {
      BOOST_TEST(std::abs(p.z()) <= 1e-12);
      BOOST_TEST(distance_to_z_axis(p) == slant * sin_a, boost::test_tools::tolerance(1e-12));
    }
    BOOST_TEST(rim.length == 2 * m * slant * sin_a * std::sin(pi / m), boost::test_tools::tolerance(1e-12));

    // Area π L² sin α: band k (a fraction (2k - 1)/n² of it) is inscribed with circles of
    // c_k vertices, losing about (π/c_k)²/6 of its area; we allow twice that.
    double tolerance = 0;
    for (int k = 1; k <= n; ++k) {
      const int c = std::max(3, int(std::lround(6 * k * sin_a)));
      tolerance += (2 * k - 1) * std::pow(pi / c, 2) / 3 / (double(n) * n);
    }
    BOOST_TEST(relative_error(PMP::area(tm), pi * slant * slant * sin_a) <= tolerance);
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(cone_apex_angle_rim_and_area)
{
  for (double alpha : {pi / 6, pi / 4, pi / 3})
    for (int n : {2, 6, 20})
      check_cone<Surface_mesh>(alpha, n, 1, 20.);
  check_cone<Surface_mesh>(pi / 18, 10, 2.5, 20.); // 10°: the narrowest with 20° angles
  check_cone<Polyhedron>(pi / 5, 8, 1, 20.);
  check_cone<Surface_mesh>(1.5, 8, 1, 20.);
}

BOOST_AUTO_TEST_CASE(narrow_cones_keep_their_topology_and_apex)
{
  // Rings of three vertices near the apex: the documented smallest angle, 1.9 sin α radians,
  // just below the apex angles (2π/3) sin α of the fan of three triangles.
  for (double alpha : {0.01, 0.05, 0.15})
    check_cone<Surface_mesh>(alpha, 10, 1, degrees(1.9 * std::sin(alpha)));
}

// ====================================================================== common behaviour

BOOST_AUTO_TEST_CASE(output_mesh_is_cleared_first)
{
  Surface_mesh tm;
  SMA::make_torus(tm, 8);
  SMA::make_sphere(tm, 3);
  check_surface(tm, {2, 0, 0}, 45.);
  BOOST_TEST(num_faces(tm) == 180u);
  Polyhedron p;
  SMA::make_genus_surface(p, 3, 8);
  SMA::make_disk(p, 2);
  check_surface(p, {1, 0, 1}, 40.);
}

BOOST_AUTO_TEST_CASE(output_is_deterministic)
{
  auto same = [](auto make) {
    Surface_mesh a, b;
    make(a);
    make(b);
    return all_points(a) == all_points(b) && num_faces(a) == num_faces(b);
  };
  BOOST_TEST(same([](Surface_mesh& m) { SMA::make_genus_surface(m, 2, 10); }));
  BOOST_TEST(same([](Surface_mesh& m) { SMA::make_sphere_with_holes(m, 5, 6); }));
  BOOST_TEST(same([](Surface_mesh& m) { SMA::make_torus_with_holes(m, 3, 12); }));
}

BOOST_AUTO_TEST_CASE(writes_through_the_given_vertex_point_map)
{
  Surface_mesh tm;
  auto other = tm.add_property_map<Surface_mesh::Vertex_index, Point>("v:other", CGAL::ORIGIN).first;
  SMA::make_sphere(tm, 2, 3., CGAL::parameters::vertex_point_map(other));
  BOOST_TEST_REQUIRE(num_vertices(tm) == 42u);
  for (auto v : vertices(tm))
    BOOST_TEST(distance_to_origin(get(other, v)) == 3., boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(exact_kernel_points)
{
  using Exact_mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_exact_constructions_kernel::Point_3>;
  Exact_mesh tm;
  SMA::make_disk(tm, 3);
  const auto summary = SMA::topology_summary(tm);
  BOOST_TEST(summary.euler_characteristic == 1);
  BOOST_TEST(summary.boundaries.size() == 1u);
  BOOST_TEST(summary.degenerate_faces.empty()); // decided exactly
  for (auto v : vertices(tm))
    BOOST_TEST(tm.point(v).z() == 0);
}

// ====================================================================== bad parameters

BOOST_AUTO_TEST_CASE(bad_resolutions)
{
  Surface_mesh tm;
  const auto resolution = [](const char* caller) { return bad_parameter_mentioning(caller, "resolution"); };
  BOOST_CHECK_EXCEPTION(SMA::make_sphere(tm, 0), SMA::Invalid_input, resolution("make_sphere"));
  BOOST_CHECK_EXCEPTION(SMA::make_sphere(tm, -3), SMA::Invalid_input, resolution("make_sphere"));
  BOOST_CHECK_EXCEPTION(SMA::make_sphere(tm, 100000), SMA::Invalid_input, resolution("make_sphere"));
  BOOST_CHECK_EXCEPTION(SMA::make_torus(tm, 2), SMA::Invalid_input, resolution("make_torus"));
  BOOST_CHECK_EXCEPTION(SMA::make_torus(tm, 1 << 30), SMA::Invalid_input, resolution("make_torus"));
  BOOST_CHECK_EXCEPTION(SMA::make_genus_surface(tm, 2, 5), SMA::Invalid_input, resolution("make_genus_surface"));
  BOOST_CHECK_EXCEPTION(SMA::make_genus_surface(tm, 2, 5000), SMA::Invalid_input, resolution("make_genus_surface"));
  BOOST_CHECK_EXCEPTION(SMA::make_disk(tm, 0), SMA::Invalid_input, resolution("make_disk"));
  BOOST_CHECK_EXCEPTION(SMA::make_disk(tm, 2000), SMA::Invalid_input, resolution("make_disk"));
  BOOST_CHECK_EXCEPTION(SMA::make_cylinder(tm, 2), SMA::Invalid_input, resolution("make_cylinder"));
  BOOST_CHECK_EXCEPTION(SMA::make_cylinder(tm, 20, 1e-6, 1e6), SMA::Invalid_input, resolution("make_cylinder"));
  BOOST_CHECK_EXCEPTION(SMA::make_sphere_with_holes(tm, 3, 0), SMA::Invalid_input, resolution("make_sphere_with_holes"));
  BOOST_CHECK_EXCEPTION(SMA::make_sphere_with_holes(tm, 3, 10000), SMA::Invalid_input, resolution("make_sphere_with_holes"));
  BOOST_CHECK_EXCEPTION(SMA::make_torus_with_holes(tm, 1, 2), SMA::Invalid_input, resolution("make_torus_with_holes"));
  BOOST_CHECK_EXCEPTION(SMA::make_cone(tm, 0.5, 1), SMA::Invalid_input, resolution("make_cone"));
  BOOST_CHECK_EXCEPTION(SMA::make_cone(tm, 0.5, 100000), SMA::Invalid_input, resolution("make_cone"));
  BOOST_TEST(num_faces(tm) == 0u); // nothing was built
}

BOOST_AUTO_TEST_CASE(bad_sizes)
{
  Surface_mesh tm;
  for (double bad : {0., -1., not_a_number, infinity}) {
    BOOST_TEST_CONTEXT("size " << bad)
    {
      BOOST_CHECK_EXCEPTION(SMA::make_sphere(tm, 4, bad), SMA::Invalid_input, bad_parameter_mentioning("make_sphere", "radius"));
      BOOST_CHECK_EXCEPTION(SMA::make_torus(tm, 8, bad, 0.4), SMA::Invalid_input, bad_parameter_mentioning("make_torus", "R"));
      BOOST_CHECK_EXCEPTION(SMA::make_torus(tm, 8, 1, bad), SMA::Invalid_input, bad_parameter_mentioning("make_torus", "r"));
      BOOST_CHECK_EXCEPTION(SMA::make_disk(tm, 4, bad), SMA::Invalid_input, bad_parameter_mentioning("make_disk", "radius"));
      BOOST_CHECK_EXCEPTION(SMA::make_cylinder(tm, 8, bad, 1), SMA::Invalid_input, bad_parameter_mentioning("make_cylinder", "radius"));
      BOOST_CHECK_EXCEPTION(SMA::make_cylinder(tm, 8, 1, bad), SMA::Invalid_input, bad_parameter_mentioning("make_cylinder", "height"));
      BOOST_CHECK_EXCEPTION(SMA::make_sphere_with_holes(tm, 2, 4, bad), SMA::Invalid_input, bad_parameter_mentioning("make_sphere_with_holes", "radius"));
      BOOST_CHECK_EXCEPTION(SMA::make_torus_with_holes(tm, 2, 12, bad, 0.4), SMA::Invalid_input, bad_parameter_mentioning("make_torus_with_holes", "R"));
      BOOST_CHECK_EXCEPTION(SMA::make_cone(tm, 0.5, 4, bad), SMA::Invalid_input, bad_parameter_mentioning("make_cone", "slant_length"));
    }
  }
  // Not a ring torus.
  BOOST_CHECK_EXCEPTION(SMA::make_torus(tm, 8, 1, 1), SMA::Invalid_input, bad_parameter_mentioning("make_torus", "smaller"));
  BOOST_CHECK_EXCEPTION(SMA::make_torus(tm, 8, 1, 2), SMA::Invalid_input, bad_parameter_mentioning("make_torus", "smaller"));
  BOOST_CHECK_EXCEPTION(SMA::make_torus_with_holes(tm, 2, 12, 0.4, 1), SMA::Invalid_input, bad_parameter_mentioning("make_torus_with_holes", "smaller"));
}

BOOST_AUTO_TEST_CASE(bad_counts_and_angles)
{
  Surface_mesh tm;
  BOOST_CHECK_EXCEPTION(SMA::make_genus_surface(tm, 0, 16), SMA::Invalid_input, bad_parameter_mentioning("make_genus_surface", "make_sphere"));
  BOOST_CHECK_EXCEPTION(SMA::make_genus_surface(tm, -2, 16), SMA::Invalid_input, bad_parameter_mentioning("make_genus_surface", "genus"));
  for (int holes : {0, -1}) {
    BOOST_CHECK_EXCEPTION(SMA::make_sphere_with_holes(tm, holes, 8), SMA::Invalid_input, bad_parameter_mentioning("make_sphere_with_holes", "holes"));
    BOOST_CHECK_EXCEPTION(SMA::make_torus_with_holes(tm, holes, 24), SMA::Invalid_input, bad_parameter_mentioning("make_torus_with_holes", "holes"));
  }
  BOOST_CHECK_EXCEPTION(SMA::make_sphere_with_holes(tm, 501, 100), SMA::Invalid_input, bad_parameter_mentioning("make_sphere_with_holes", "500"));
  // Too many holes for the resolution: the message says which resolution would do.
  BOOST_CHECK_EXCEPTION(SMA::make_sphere_with_holes(tm, 40, 3), SMA::Invalid_input, bad_parameter_mentioning("make_sphere_with_holes", "use resolution"));
  BOOST_CHECK_EXCEPTION(SMA::make_torus_with_holes(tm, 9, 16), SMA::Invalid_input, bad_parameter_mentioning("make_torus_with_holes", "use resolution"));
  for (double angle : {0., -0.1, pi / 2, 2., not_a_number, infinity})
    BOOST_CHECK_EXCEPTION(SMA::make_cone(tm, angle, 8), SMA::Invalid_input, bad_parameter_mentioning("make_cone", "half_apex_angle"));
  BOOST_TEST(num_faces(tm) == 0u);
}

BOOST_AUTO_TEST_CASE(suggested_resolution_works)
{
  // The smallest resolution the message suggests for 40 holes is accepted, one less is not.
  Surface_mesh tm;
  std::string message;
  try {
    SMA::make_sphere_with_holes(tm, 40, 3);
  } catch (const SMA::Invalid_input& e) {
    message = e.what();
  }
  const auto at = message.find("use resolution ");
  BOOST_TEST_REQUIRE(at != std::string::npos);
  const int suggested = std::stoi(message.substr(at + 15));
  BOOST_CHECK_THROW(SMA::make_sphere_with_holes(tm, 40, suggested - 1), SMA::Invalid_input);
  SMA::make_sphere_with_holes(tm, 40, suggested);
  check_surface(tm, {2 - 40, 0, 40}, 20.);
}

BOOST_AUTO_TEST_SUITE_END()
