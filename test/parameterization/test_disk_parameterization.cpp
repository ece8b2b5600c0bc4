// Disk parameterization (convex_combination_parameterization.h) and distortion (distortion.h):
// reproduction property (Prop. 10), equality with CGAL's parameterizers on the same border,
// exact bijectivity certification, analytic distortion values, and the error policy.

#include <boost/test/unit_test.hpp>

#include "param_test_meshes.h"
#include "data_mesh.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/convex_combination_parameterization.h>
#include <CGAL/Surface_mesh_analysis/distortion.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(disk_parameterization)

namespace SMA = CGAL::Surface_mesh_analysis;
namespace SMP = CGAL::Surface_mesh_parameterization;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using vertex_descriptor = Mesh::Vertex_index;
using Uv_map = Mesh::Property_map<vertex_descriptor, K::Point_2>;

namespace {

Uv_map uv_of(Mesh& m) { return m.add_property_map<vertex_descriptor, K::Point_2>("v:uv").first; }

Mesh read(const std::string& name) { return sma_test::read_data_mesh<Mesh>(name); }

bool is_border_vertex(vertex_descriptor v, const Mesh& m) { return m.is_border(v, false); }

template <class F>
void expect_error(SMA::Error_kind kind, const std::string& fragment, F f)
{
  try {
    f();
    BOOST_ERROR("no Invalid_input thrown (expected " << SMA::to_string(kind) << ")");
  } catch (const SMA::Invalid_input& e) {
    BOOST_CHECK_MESSAGE(e.kind() == kind, "kind " << SMA::to_string(e.kind()) << ": " << e.what());
    BOOST_CHECK_MESSAGE(std::string(e.what()).find(fragment) != std::string::npos,
                        "message '" << e.what() << "' lacks '" << fragment << "'");
  }
}

// A jittered planar grid placed in a tilted plane of R^3; (x, y) are kept as the planar chart.
struct Planar_case
{
  Mesh mesh;
  std::vector<K::Point_2> chart; // by vertex index
};

Planar_case tilted_planar_grid(int n, double jitter)
{
  Planar_case c;
  Mesh flat;
  sma_test::make_grid(flat, n, n, 1. / n, jitter);
  // Orthonormal frame of a tilted plane.
  const K::Vector_3 e1(2. / 3, 2. / 3, 1. / 3), e2(-2. / 3, 1. / 3, 2. / 3);
  c.mesh = flat;
  c.chart.resize(num_vertices(flat));
  for (auto v : vertices(flat)) {
    const auto& p = flat.point(v);
    c.chart[v] = K::Point_2(p.x(), p.y());
    c.mesh.point(v) = K::Point_3(1, 2, 3) + p.x() * e1 + p.y() * e2;
  }
  return c;
}

// The affine map of the reproduction test. Dyadic coefficients on the dyadic border points of a
// 16 x 16 grid: the image of the square border is exactly convex (aligned points stay aligned).
K::Point_2 affine(const K::Point_2& p)
{
  return K::Point_2(0.375 + 1.75 * p.x() - 0.5 * p.y(), -0.25 + 0.5 * p.x() + 0.875 * p.y());
}

double max_deviation_from_affine(const Planar_case& c, Uv_map uv)
{
  double worst = 0;
  for (auto v : vertices(c.mesh)) {
    const K::Point_2 a = affine(c.chart[v]);
    worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(a, get(uv, v))));
  }
  return worst;
}

} // namespace

BOOST_AUTO_TEST_CASE(reproduction_property_of_shape_preserving_and_mean_value)
{
  // Proposition 10: planar triangulation, convex border mapped affinely -> the map is affine.
  for (SMA::Weight_type w : {SMA::Weight_type::shape_preserving, SMA::Weight_type::mean_value,
                             SMA::Weight_type::harmonic, SMA::Weight_type::uniform}) {
    Planar_case c = tilted_planar_grid(16, 0.3);
    Uv_map uv = uv_of(c.mesh);
    for (auto v : vertices(c.mesh))
      if (is_border_vertex(v, c.mesh))
        put(uv, v, affine(c.chart[v]));
    SMA::Convex_combination_options options;
    options.weights = w;
    options.border = SMA::Border_shape::given;
    const auto report = SMA::parameterize_disk(c.mesh, uv, options);
    BOOST_TEST_CONTEXT(SMA::to_string(w))
    {
      BOOST_TEST(report.certification.bijective);
      BOOST_TEST(report.fallback_vertices == 0u);
      const double deviation = max_deviation_from_affine(c, uv);
      // The image has diameter ~2: 1e-12 relative.
      if (w == SMA::Weight_type::uniform) // Tutte's map does not reproduce a jittered grid
        BOOST_TEST(deviation > 1e-4);
      else // harmonic weights have linear precision on planar meshes too
        BOOST_TEST(deviation < 2e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(same_uvs_as_cgal_parameterizers_on_the_same_border)
{
  Mesh cgal_mesh = read("mushroom.off");
  const auto bhd = CGAL::Polygon_mesh_processing::longest_border(cgal_mesh).first;
  struct Case
  {
    SMA::Weight_type ours;
    int which;
  };
  for (Case c : {Case{SMA::Weight_type::uniform, 0}, Case{SMA::Weight_type::mean_value, 1},
                 Case{SMA::Weight_type::harmonic, 2}}) {
    Mesh m = cgal_mesh;
    auto theirs = m.add_property_map<vertex_descriptor, K::Point_2>("v:cgal").first;
    SMP::Error_code status;
    if (c.which == 0)
      status = SMP::parameterize(m, SMP::Barycentric_mapping_parameterizer_3<Mesh>(), bhd, theirs);
    else if (c.which == 1)
      status = SMP::parameterize(m, SMP::Mean_value_coordinates_parameterizer_3<Mesh>(), bhd, theirs);
    else
      status = SMP::parameterize(m, SMP::Discrete_conformal_map_parameterizer_3<Mesh>(), bhd, theirs);
    BOOST_REQUIRE(status == SMP::OK);
    Uv_map ours = uv_of(m);
    for (auto v : vertices(m))
      if (is_border_vertex(v, m))
        put(ours, v, get(theirs, v));
    for (auto solver : {SMA::Linear_solver::direct, SMA::Linear_solver::iterative}) {
      SMA::Convex_combination_options options;
      options.weights = c.ours;
      options.border = SMA::Border_shape::given;
      options.solver = solver;
      const auto report = SMA::parameterize_disk(m, ours, options);
      double worst = 0;
      for (auto v : vertices(m))
        worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(get(ours, v), get(theirs, v))));
      const bool direct = solver == SMA::Linear_solver::direct;
      BOOST_TEST_CONTEXT(SMA::to_string(c.ours) << (direct ? " direct" : " iterative"))
      {
        BOOST_TEST(worst < 1e-9);
        if (direct)
          BOOST_TEST(report.solver == (c.which == 1 ? "SparseLU" : "SimplicialLDLT"));
        else
          BOOST_TEST(report.solver == (c.which == 1 ? "AMG-BiCGSTAB" : "AMG-CG"));
        if (c.which != 2)
          BOOST_TEST(report.certification.bijective);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(circle_border_matches_cgal_circular_arc_length_border)
{
  // Our circle border uses CGAL's convention: same UVs as Barycentric_mapping with its default
  // Circular_border_arc_length_parameterizer_3, starting at the same border halfedge.
  Mesh m = read("mushroom.off");
  const auto summary = SMA::topology_summary(m);
  const auto bhd = summary.boundaries.front().halfedges.front();
  auto theirs = m.add_property_map<vertex_descriptor, K::Point_2>("v:cgal").first;
  BOOST_REQUIRE(SMP::parameterize(m, SMP::Barycentric_mapping_parameterizer_3<Mesh>(), bhd,
                                  theirs) == SMP::OK);
  Uv_map ours = uv_of(m);
  SMA::Convex_combination_options options;
  options.weights = SMA::Weight_type::uniform;
  SMA::parameterize_disk(m, ours, options);
  double worst = 0;
  for (auto v : vertices(m))
    worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(get(ours, v), get(theirs, v))));
  BOOST_TEST(worst < 1e-9);
}

BOOST_AUTO_TEST_CASE(every_positive_family_is_certified_bijective_on_real_disks)
{
  for (const char* name : {"mushroom.off", "mannequin-devil.off"}) {
    Mesh m = read(name);
    for (SMA::Weight_type w :
         {SMA::Weight_type::uniform, SMA::Weight_type::inverse_distance,
          SMA::Weight_type::shape_preserving, SMA::Weight_type::mean_value}) {
      for (SMA::Border_shape b : {SMA::Border_shape::circle, SMA::Border_shape::square}) {
        Uv_map uv = uv_of(m);
        SMA::Convex_combination_options options;
        options.weights = w;
        options.border = b;
        const auto report = SMA::parameterize_disk(m, uv, options);
        BOOST_TEST_CONTEXT(name << " " << SMA::to_string(w) << " border " << int(b))
        {
          BOOST_TEST(report.negative_weights == 0u);
          // On the square too: the corners keep the ears' interior edges off the sides.
          const auto& c = report.certification;
          BOOST_TEST(c.bijective);
          BOOST_TEST(c.degenerate_faces == 0u);
          BOOST_TEST(c.negative_faces == 0u);
          BOOST_TEST(c.outer_loops == 1u);
          // Theorem 10: every point inside the convex border polygon (here the unit box).
          for (auto v : vertices(m)) {
            const auto p = get(uv, v);
            BOOST_TEST((p.x() >= 0 && p.x() <= 1 && p.y() >= 0 && p.y() <= 1));
          }
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(user_polygon_border_and_uniform_spacing)
{
  Mesh m = read("mushroom.off");
  Uv_map uv = uv_of(m);
  SMA::Convex_combination_options options;
  options.border = SMA::Border_shape::polygon;
  options.spacing = SMA::Border_spacing::uniform;
  // A clockwise hexagon: accepted, reoriented.
  for (int k = 0; k < 6; ++k)
    options.polygon.push_back({std::cos(-k * std::acos(-1.) / 3), std::sin(-k * std::acos(-1.) / 3)});
  const auto report = SMA::parameterize_disk(m, uv, options);
  BOOST_TEST(report.certification.bijective);
  // Every border vertex lies on the hexagon: |apothem-distance| on one of its sides.
  std::size_t on_polygon = 0, border = 0;
  for (auto v : vertices(m))
    if (is_border_vertex(v, m)) {
      ++border;
      const auto p = get(uv, v);
      const double angle = std::atan2(p.y(), p.x());
      const double sector = std::floor(angle / (std::acos(-1.) / 3));
      const double mid = (sector + 0.5) * std::acos(-1.) / 3;
      const double apothem = std::cos(std::acos(-1.) / 6);
      if (std::abs(p.x() * std::cos(mid) + p.y() * std::sin(mid) - apothem) < 1e-12)
        ++on_polygon;
    }
  BOOST_TEST(on_polygon == border);

  // A reflex polygon is rejected.
  options.polygon = {{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}};
  expect_error(SMA::Error_kind::bad_parameter, "reflex",
               [&] { SMA::parameterize_disk(m, uv, options); });
  // A pentagram turns twice.
  options.polygon.clear();
  for (int k = 0; k < 5; ++k)
    options.polygon.push_back({std::cos(k * 4 * std::acos(-1.) / 5), std::sin(k * 4 * std::acos(-1.) / 5)});
  expect_error(SMA::Error_kind::bad_parameter, "turns",
               [&] { SMA::parameterize_disk(m, uv, options); });
}

BOOST_AUTO_TEST_CASE(certification_detects_folds_degeneracies_and_boundary_crossings)
{
  Mesh m;
  sma_test::make_grid(m, 4, 4, 1.);
  Uv_map uv = uv_of(m);
  auto reset = [&] {
    for (auto v : vertices(m))
      put(uv, v, K::Point_2(m.point(v).x(), m.point(v).y()));
  };
  reset();
  BOOST_TEST(SMA::is_bijective(m, uv));
  // Move the centre vertex (2,2) across its neighbours: folds.
  vertex_descriptor centre;
  for (auto v : vertices(m))
    if (m.point(v) == K::Point_3(2, 2, 0))
      centre = v;
  put(uv, centre, K::Point_2(3.5, 2.2));
  auto r = SMA::certify_bijectivity(m, uv);
  BOOST_TEST(!r.bijective);
  BOOST_TEST(r.negative_faces > 0u);
  BOOST_TEST(!r.bad_faces.empty());
  // Exactly onto a neighbour's edge line: degenerate face, decided exactly.
  put(uv, centre, K::Point_2(2, 3)); // coincides with the vertex (2,3)'s row: collinear corners
  r = SMA::certify_bijectivity(m, uv);
  BOOST_TEST(!r.bijective);
  BOOST_TEST(r.degenerate_faces > 0u);
  // A border vertex pulled across the opposite side: boundary crosses itself.
  reset();
  for (auto v : vertices(m))
    if (m.point(v) == K::Point_3(0, 2, 0))
      put(uv, v, K::Point_2(5, 2));
  r = SMA::certify_bijectivity(m, uv);
  BOOST_TEST(!r.bijective);
  // Mirror image: all faces clockwise, still a bijection.
  for (auto v : vertices(m))
    put(uv, v, K::Point_2(-m.point(v).x(), m.point(v).y()));
  BOOST_TEST(SMA::is_bijective(m, uv));
}

BOOST_AUTO_TEST_CASE(harmonic_weights_report_negative_weights)
{
  // A sheared grid, (x, y) -> (x + 3y, y): the diagonals face two obtuse angles (~162 degrees),
  // their cotangent weights are negative.
  Mesh m;
  sma_test::make_grid(m, 6, 6, 1., 0, {}, nullptr, 1, false);
  for (auto v : vertices(m))
    m.point(v) = K::Point_3(m.point(v).x() + 3 * m.point(v).y(), m.point(v).y(), 0);
  Uv_map uv = uv_of(m);
  SMA::Convex_combination_options options;
  options.weights = SMA::Weight_type::harmonic;
  const auto report = SMA::parameterize_disk(m, uv, options);
  BOOST_TEST(report.negative_weights > 0u);
  // Whatever happened, the certification agrees with an independent count of flipped faces.
  std::size_t flipped = 0;
  for (auto f : faces(m)) {
    auto h = halfedge(f, m);
    if (CGAL::orientation(get(uv, source(h, m)), get(uv, target(h, m)),
                          get(uv, target(next(h, m), m))) != CGAL::LEFT_TURN)
      ++flipped;
  }
  BOOST_TEST(report.certification.bijective == (flipped == 0));
}

BOOST_AUTO_TEST_CASE(distortion_of_single_triangles_is_analytic)
{
  const K::Point_3 p0(0, 0, 0), p1(1, 0, 0), p2(0, 1, 0);
  // Isometry (a rotation): sigma = 1, 1.
  const double c = std::cos(0.7), s = std::sin(0.7);
  auto d = SMA::face_distortion(p0, p1, p2, K::Point_2(0, 0), K::Point_2(c, s), K::Point_2(-s, c));
  BOOST_TEST(d.sigma1 == 1., boost::test_tools::tolerance(1e-14));
  BOOST_TEST(d.sigma2 == 1., boost::test_tools::tolerance(1e-14));
  BOOST_TEST(d.conformal == 0., boost::test_tools::tolerance(1e-14));
  BOOST_TEST(d.angle_distortion < 1e-14);
  // Stretch by 2 along x: sigma = 2, 1; rho = 2.
  d = SMA::face_distortion(p0, p1, p2, K::Point_2(0, 0), K::Point_2(2, 0), K::Point_2(0, 1));
  BOOST_TEST(d.sigma1 == 2., boost::test_tools::tolerance(1e-14));
  BOOST_TEST(d.sigma2 == 1., boost::test_tools::tolerance(1e-14));
  BOOST_TEST(d.rho == 2., boost::test_tools::tolerance(1e-14));
  BOOST_TEST(d.E2 == 2.5, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(d.E3 == 4., boost::test_tools::tolerance(1e-14));
  BOOST_TEST(d.E4 == 4.25, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(d.stretch_L2 == std::sqrt((0.25 + 1) / 2), boost::test_tools::tolerance(1e-14));
  BOOST_TEST(d.stretch_Linf == 1., boost::test_tools::tolerance(1e-14));
  BOOST_TEST(d.area_ratio == 2., boost::test_tools::tolerance(1e-14));
  BOOST_TEST(d.angle_distortion == std::atan(2.) - std::acos(-1.) / 4,
             boost::test_tools::tolerance(1e-12));
  // The same triangle in a tilted plane gives the same values (intrinsic).
  const K::Vector_3 e1(2. / 3, 2. / 3, 1. / 3), e2(-2. / 3, 1. / 3, 2. / 3);
  d = SMA::face_distortion(K::Point_3(1, 1, 1), K::Point_3(1, 1, 1) + e1, K::Point_3(1, 1, 1) + e2,
                           K::Point_2(0, 0), K::Point_2(2, 0), K::Point_2(0, 1));
  BOOST_TEST(d.sigma1 == 2., boost::test_tools::tolerance(1e-13));
  // A shear (1 1; 0 1): singular values golden ratio phi and 1/phi.
  d = SMA::face_distortion(p0, p1, p2, K::Point_2(0, 0), K::Point_2(1, 0), K::Point_2(1, 1));
  const double phi = (1 + std::sqrt(5.)) / 2;
  BOOST_TEST(d.sigma1 == phi, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(d.sigma2 == 1 / phi, boost::test_tools::tolerance(1e-14));
  // Flipped and degenerate UV faces: decided exactly, no NaN.
  d = SMA::face_distortion(p0, p1, p2, K::Point_2(0, 0), K::Point_2(0, 1), K::Point_2(1, 0));
  BOOST_TEST(d.flipped);
  d = SMA::face_distortion(p0, p1, p2, K::Point_2(0, 0), K::Point_2(1, 1), K::Point_2(2, 2));
  BOOST_TEST(d.degenerate_uv);
  BOOST_TEST(std::isinf(d.rho));
  d = SMA::face_distortion(p0, p1, K::Point_3(2, 0, 0), K::Point_2(0, 0), K::Point_2(1, 0),
                           K::Point_2(0, 1));
  BOOST_TEST(d.degenerate_3d);
  BOOST_TEST(!std::isnan(d.sigma1 + d.sigma2 + d.stretch_L2));
}

BOOST_AUTO_TEST_CASE(distortion_summaries_satisfy_the_energy_identities)
{
  // Identity chart of a planar mesh: isometric.
  Planar_case c = tilted_planar_grid(8, 0.2);
  Uv_map uv = uv_of(c.mesh);
  for (auto v : vertices(c.mesh))
    put(uv, v, c.chart[v]);
  auto s = SMA::distortion_summary(c.mesh, uv);
  BOOST_TEST(s.stretch_L2 == 1., boost::test_tools::tolerance(1e-12));
  BOOST_TEST(s.normalized_stretch_L2 == 1., boost::test_tools::tolerance(1e-12));
  BOOST_TEST(s.area_3d == 1., boost::test_tools::tolerance(1e-12));
  BOOST_TEST(s.conformal_energy < 1e-20);
  // Parameterized mushroom: E_C = E_D - A(phi) (Section 4.5.3) and normalised L2 stretch >= 1.
  Mesh m = read("mushroom.off");
  Uv_map muv = uv_of(m);
  SMA::parameterize_disk(m, muv);
  auto per_face = m.add_property_map<Mesh::Face_index, SMA::Face_distortion>("f:d").first;
  s = SMA::measure_distortion(m, muv, per_face);
  BOOST_TEST(s.flipped_faces == 0u);
  BOOST_TEST(s.conformal_energy == s.dirichlet_energy - s.area_uv,
             boost::test_tools::tolerance(1e-9));
  BOOST_TEST(s.normalized_stretch_L2 >= 1.);
  BOOST_TEST(s.area_uv == std::acos(-1.) / 4, boost::test_tools::tolerance(0.01));
  // The per-face map holds the values the summary was made of.
  double area = 0;
  for (auto f : faces(m))
    area += get(per_face, f).area_3d;
  BOOST_TEST(area == s.area_3d, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(bad_input_is_rejected_with_the_right_kind)
{
  Mesh sphere;
  CGAL::make_icosahedron(sphere, K::Point_3(0, 0, 0), 1.);
  Uv_map uv = uv_of(sphere);
  expect_error(SMA::Error_kind::wrong_topology, "genus 0 and 0 boundaries",
               [&] { SMA::parameterize_disk(sphere, uv); });
  Mesh tube;
  sma_test::make_tube(tube, 12, 3, 1.);
  Uv_map tuv = uv_of(tube);
  expect_error(SMA::Error_kind::wrong_topology, "parameterize_patch",
               [&] { SMA::parameterize_disk(tube, tuv); });
  Mesh torus_like = read("knot1.off");
  Uv_map kuv = uv_of(torus_like);
  expect_error(SMA::Error_kind::wrong_topology, "global_parameterization",
               [&] { SMA::parameterize_disk(torus_like, kuv); });

  // A zero-area face: geometric weights refuse, Tutte's map works and is certified.
  Mesh flat;
  sma_test::make_grid(flat, 3, 3, 1.);
  for (auto v : vertices(flat))
    if (flat.point(v) == K::Point_3(1, 1, 0))
      flat.point(v) = K::Point_3(2, 1.5, 0); // onto the edge (2,1)-(2,2): a collinear face
  Uv_map fuv = uv_of(flat);
  SMA::Convex_combination_options options;
  options.weights = SMA::Weight_type::mean_value;
  expect_error(SMA::Error_kind::degenerate_face, "zero area",
               [&] { SMA::parameterize_disk(flat, fuv, options); });
  options.weights = SMA::Weight_type::uniform;
  BOOST_TEST(SMA::parameterize_disk(flat, fuv, options).certification.bijective);
  auto s = SMA::distortion_summary(flat, fuv);
  BOOST_TEST(s.degenerate_3d_faces > 0u);
  BOOST_TEST(!std::isnan(s.stretch_L2));
  options.inverse_distance_power = -1;
  expect_error(SMA::Error_kind::bad_parameter, "power",
               [&] { SMA::parameterize_disk(flat, fuv, options); });
}

// ---- Floater's shape-preserving weights against an independent implementation.

namespace {

// Floater 1997 from its definition, written independently of shape_preserving_weights.h: the
// geodesic polar map of the closed 1-ring (lengths kept, angles at x0 from acos, scaled to 2 pi),
// then for every neighbour l the triangle (p_l, p_r, p_{r+1}) that contains the origin, found by
// testing every r with the signs of the solution of a 2x2 system, and the average of the
// barycentric coordinates of the origin there.
std::vector<double> floater_reference(const K::Point_3& x0, const std::vector<K::Point_3>& ring)
{
  const std::size_t d = ring.size();
  const double pi = std::acos(-1.);
  std::vector<double> length(d), angle(d);
  for (std::size_t k = 0; k < d; ++k) {
    const K::Vector_3 a = ring[k] - x0, b = ring[(k + 1) % d] - x0;
    length[k] = std::sqrt(a.squared_length());
    const double c = (a * b) / std::sqrt(a.squared_length() * b.squared_length());
    angle[k] = std::acos((std::max)(-1., (std::min)(1., c)));
  }
  double total = 0;
  for (double a : angle)
    total += a;
  std::vector<std::array<double, 2>> p(d);
  double phi = 0;
  for (std::size_t k = 0; k < d; ++k) {
    p[k] = {length[k] * std::cos(phi), length[k] * std::sin(phi)};
    phi += angle[k] * 2 * pi / total;
  }
  std::vector<double> lambda(d, 0.);
  for (std::size_t l = 0; l < d; ++l) {
    bool found = false;
    for (std::size_t r = 0; r < d && !found; ++r) {
      const std::size_t s = (r + 1) % d;
      if (r == l || s == l)
        continue;
      // 0 = p_l + u (p_r - p_l) + v (p_s - p_l), by Cramer's rule.
      const double a11 = p[r][0] - p[l][0], a12 = p[s][0] - p[l][0];
      const double a21 = p[r][1] - p[l][1], a22 = p[s][1] - p[l][1];
      const double det = a11 * a22 - a12 * a21;
      const double u = (-p[l][0] * a22 + p[l][1] * a12) / det;
      const double v = (-a11 * p[l][1] + a21 * p[l][0]) / det;
      if (u >= -1e-12 && v >= -1e-12 && u + v <= 1 + 1e-12) {
        lambda[l] += 1 - u - v;
        lambda[r] += u;
        lambda[s] += v;
        found = true;
      }
    }
    BOOST_REQUIRE(found);
  }
  for (double& x : lambda)
    x /= double(d);
  return lambda;
}

// The coefficients of our implementation for the same closed 1-ring.
std::vector<double> floater_ours(const K::Point_3& x0, const std::vector<K::Point_3>& ring)
{
  namespace P = SMA::internal::parameterization;
  const std::size_t d = ring.size();
  std::vector<double> lengths, angles, lambda;
  for (std::size_t k = 0; k < d; ++k) {
    const K::Vector_3 a = ring[k] - x0, b = ring[(k + 1) % d] - x0;
    lengths.push_back(std::sqrt(a.squared_length()));
    angles.push_back(std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b));
  }
  BOOST_REQUIRE(P::shape_preserving_coefficients(lengths, angles, true, lambda));
  return lambda;
}

// A point of the plane through (1, 2, 3) spanned by an orthonormal frame.
K::Point_3 in_tilted_plane(double x, double y)
{
  const K::Vector_3 e1(2. / 3, 2. / 3, 1. / 3), e2(-2. / 3, 1. / 3, 2. / 3);
  return K::Point_3(1, 2, 3) + x * e1 + y * e2;
}

} // namespace

BOOST_AUTO_TEST_CASE(floater_weights_match_hand_computed_values_and_an_independent_implementation)
{
  const double pi = std::acos(-1.);
  // A regular hexagon, flat and as the 1-ring of a cone tip: all six weights are 1/6.
  for (double height : {0., 0.7}) {
    std::vector<K::Point_3> ring;
    for (int k = 0; k < 6; ++k)
      ring.emplace_back(std::cos(k * pi / 3), std::sin(k * pi / 3), -height);
    for (double w : floater_ours(K::Point_3(0, 0, 0), ring))
      BOOST_TEST(w == 1. / 6, boost::test_tools::tolerance(1e-14));
  }
  // A planar asymmetric 1-ring A(1,0), B(0,1), C(-2,-1), D(1,-2) (anticlockwise), every ray
  // through the origin leaving through the interior of an edge. By hand: the covering triangles
  // of A, B, C, D are ABC, BCD, CAB, DBC with coordinates (1/2, 1/4, 1/4), (5/8, 1/8, 1/4),
  // (1/4, 1/2, 1/4), (1/4, 5/8, 1/8), whose average is (1/4, 7/16, 3/16, 1/8).
  const std::vector<K::Point_3> asymmetric = {in_tilted_plane(1, 0), in_tilted_plane(0, 1),
                                              in_tilted_plane(-2, -1), in_tilted_plane(1, -2)};
  const std::vector<double> by_hand = {1. / 4, 7. / 16, 3. / 16, 1. / 8};
  const auto ours = floater_ours(in_tilted_plane(0, 0), asymmetric);
  const auto reference = floater_reference(in_tilted_plane(0, 0), asymmetric);
  for (std::size_t k = 0; k < 4; ++k) {
    BOOST_TEST(ours[k] == by_hand[k], boost::test_tools::tolerance(1e-13));
    BOOST_TEST(reference[k] == by_hand[k], boost::test_tools::tolerance(1e-13));
  }
  // Non-planar 1-rings of 3 to 9 neighbours, irregular angles and lengths.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0., 1.);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t d = 3 + std::size_t(trial % 7);
    std::vector<double> gaps(d);
    double total = 0;
    for (double& g : gaps)
      total += (g = 0.3 + unit(rng));
    std::vector<K::Point_3> ring;
    double phi = 0;
    for (std::size_t k = 0; k < d; ++k) {
      const double r = 0.2 + 2 * unit(rng);
      ring.emplace_back(r * std::cos(phi), r * std::sin(phi), unit(rng) - 0.5);
      phi += gaps[k] * 2 * pi / total;
    }
    const auto a = floater_ours(K::Point_3(0, 0, 0), ring);
    const auto b = floater_reference(K::Point_3(0, 0, 0), ring);
    double sum = 0;
    for (std::size_t k = 0; k < d; ++k) {
      BOOST_TEST(a[k] == b[k], boost::test_tools::tolerance(1e-10));
      BOOST_TEST(a[k] > 0);
      sum += a[k];
    }
    BOOST_TEST(sum == 1., boost::test_tools::tolerance(1e-13));
  }
}

BOOST_AUTO_TEST_CASE(floater_weights_are_the_ones_the_solver_uses)
{
  // One interior vertex x0 over the asymmetric 1-ring above, lifted off the plane (so that the
  // flattening matters), the border given: the solved UV of x0 is sum_k lambda_k u_k with the
  // reference weights.
  Mesh m;
  const std::vector<K::Point_3> ring = {K::Point_3(1, 0, 0.3), K::Point_3(0, 1, -0.2),
                                        K::Point_3(-2, -1, 0.5), K::Point_3(1, -2, 0.1)};
  const K::Point_3 x0(0, 0, 0.4);
  const auto centre = m.add_vertex(x0);
  std::vector<vertex_descriptor> vs;
  for (const auto& p : ring)
    vs.push_back(m.add_vertex(p));
  for (std::size_t k = 0; k < 4; ++k)
    m.add_face(centre, vs[k], vs[(k + 1) % 4]);
  Uv_map uv = uv_of(m);
  const std::vector<K::Point_2> border = {K::Point_2(1, 0), K::Point_2(0.5, 1), K::Point_2(-1, 0.5),
                                          K::Point_2(0, -1)};
  for (std::size_t k = 0; k < 4; ++k)
    put(uv, vs[k], border[k]);
  SMA::Convex_combination_options options;
  options.border = SMA::Border_shape::given;
  SMA::parameterize_disk(m, uv, options);
  const auto lambda = floater_reference(x0, ring);
  double x = 0, y = 0;
  for (std::size_t k = 0; k < 4; ++k)
    x += lambda[k] * border[k].x(), y += lambda[k] * border[k].y();
  BOOST_TEST(get(uv, centre).x() == x, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(get(uv, centre).y() == y, boost::test_tools::tolerance(1e-12));
}

// ---- Polygonal borders: no face flattened onto a side.

namespace {

// Count of UV faces that are not strictly anticlockwise, by the exact orientation predicate.
template <class Graph, class UvMap>
std::size_t not_positive_faces(const Graph& g, UvMap uv)
{
  std::size_t count = 0;
  for (auto f : faces(g)) {
    const auto h = halfedge(f, g);
    if (CGAL::orientation(get(uv, source(h, g)), get(uv, target(h, g)),
                          get(uv, target(next(h, g), g))) != CGAL::LEFT_TURN)
      ++count;
  }
  return count;
}

// A pentagon fanned around a centre, with an ear triangle on each of its sides: 10 border
// vertices, and each pentagon side is an interior edge cutting one ear tip off the border.
Mesh pentagon_with_ears()
{
  Mesh m;
  const double pi = std::acos(-1.);
  const auto c = m.add_vertex(K::Point_3(0, 0, 0));
  std::vector<vertex_descriptor> p, tip;
  for (int k = 0; k < 5; ++k)
    p.push_back(m.add_vertex(K::Point_3(std::cos(2 * pi * k / 5), std::sin(2 * pi * k / 5), 0)));
  for (int k = 0; k < 5; ++k)
    tip.push_back(m.add_vertex(K::Point_3(1.3 * std::cos(2 * pi * (k + 0.5) / 5),
                                          1.3 * std::sin(2 * pi * (k + 0.5) / 5), 0)));
  for (int k = 0; k < 5; ++k) {
    m.add_face(c, p[k], p[(k + 1) % 5]);
    m.add_face(p[k], tip[k], p[(k + 1) % 5]);
  }
  return m;
}

} // namespace

BOOST_AUTO_TEST_CASE(square_corners_keep_every_interior_edge_off_the_sides)
{
  // A strip of 6 triangles: every vertex on the border and every interior edge joins two of
  // them; the two end ears force corners at their tips. The map must still be a bijection.
  Mesh strip;
  std::vector<vertex_descriptor> bottom, top;
  for (int i = 0; i < 4; ++i) {
    bottom.push_back(strip.add_vertex(K::Point_3(i, 0, 0)));
    top.push_back(strip.add_vertex(K::Point_3(i, 1, 0)));
  }
  for (int i = 0; i < 3; ++i) {
    strip.add_face(bottom[i], bottom[i + 1], top[i + 1]);
    strip.add_face(bottom[i], top[i + 1], top[i]);
  }
  for (SMA::Border_spacing spacing : {SMA::Border_spacing::arc_length, SMA::Border_spacing::uniform}) {
    Uv_map uv = uv_of(strip);
    SMA::Convex_combination_options options;
    options.border = SMA::Border_shape::square;
    options.spacing = spacing;
    options.weights = SMA::Weight_type::uniform;
    const auto report = SMA::parameterize_disk(strip, uv, options);
    BOOST_TEST(report.certification.bijective);
    BOOST_TEST(not_positive_faces(strip, uv) == 0u);
  }

  // Five ears need five corners: refused on the square (with the reason and the C++ advice
  // apart), bijective on a circle and on a pentagon.
  Mesh ears = pentagon_with_ears();
  Uv_map uv = uv_of(ears);
  SMA::Convex_combination_options options;
  options.border = SMA::Border_shape::square;
  try {
    SMA::parameterize_disk(ears, uv, options);
    BOOST_ERROR("the square border was accepted");
  } catch (const SMA::Invalid_input& e) {
    BOOST_TEST((e.kind() == SMA::Error_kind::bad_parameter));
    BOOST_TEST(e.reason().find("cannot be mapped onto the square") != std::string::npos);
    BOOST_TEST(e.reason().find("Border_shape") == std::string::npos);
    BOOST_TEST(e.api_hint().find("Border_shape::circle") != std::string::npos);
  }
  options.border = SMA::Border_shape::circle;
  BOOST_TEST(SMA::parameterize_disk(ears, uv, options).certification.bijective);
  options.border = SMA::Border_shape::polygon;
  for (int k = 0; k < 5; ++k)
    options.polygon.push_back({std::cos(2 * std::acos(-1.) * k / 5), std::sin(2 * std::acos(-1.) * k / 5)});
  BOOST_TEST(SMA::parameterize_disk(ears, uv, options).certification.bijective);
  BOOST_TEST(not_positive_faces(ears, uv) == 0u);
}

BOOST_AUTO_TEST_SUITE_END()
