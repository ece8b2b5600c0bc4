// Tests of shape_graph.h (thesis Sections 2.8 "Shape graph", 4.7.2): known answers on
// segmentations made by hand on generated surfaces (bands of a cylinder, a cut torus, a cone's
// apex, a sphere with six protrusion-like zones), independent computations of the node labels
// (prismatoid volumes, polygon perimeters and areas, cone heights), and the writers read back.

#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/shape_graph.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/centroid.h>

#include <nlohmann/json.hpp>

#include <boost/graph/adjacency_list.hpp>

#include <cmath>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(shape_graph)

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Kind = SMA::Plumber_segment_kind;
using Result = SMA::Plumber_result<K>;
using Segment = SMA::Plumber_segment<K>;

namespace {

const double pi = 3.14159265358979323846;

/// A segmentation of `tm` with the given kinds, face f in segment `rule(f)`.
Result segmentation(const Mesh& tm, const std::vector<Kind>& kinds, const std::function<std::size_t(Mesh::Face_index)>& rule)
{
  Result r;
  r.segments.resize(kinds.size());
  for (std::size_t s = 0; s < kinds.size(); ++s) {
    r.segments[s].kind = kinds[s];
    if (kinds[s] != Kind::body) {
      r.segments[s].scale = 0;
      r.segments[s].radius = 0.5;
    }
  }
  r.radii = {0.5};
  for (auto f : faces(tm)) {
    r.face_segment.push_back(rule(f));
    r.segments[rule(f)].faces.push_back(std::size_t(f));
  }
  return r;
}

Point centroid(const Mesh& tm, Mesh::Face_index f)
{
  auto h = tm.halfedge(f);
  return CGAL::centroid(tm.point(tm.source(h)), tm.point(tm.target(h)), tm.point(tm.target(tm.next(h))));
}

/// The cylinder of `make_cylinder(tm, n, 1, height)`, its band height and band count.
struct Cylinder
{
  Mesh tm;
  int n = 16;
  int bands = 0;
  double band_height = 0;
  explicit Cylinder(double height = 6, int resolution = 16) : n(resolution)
  {
    SMA::make_cylinder(tm, n, 1.0, height);
    bands = int(num_vertices(tm)) / n - 1;
    band_height = height / bands;
  }
  int band(Mesh::Face_index f) const { return int(std::floor(centroid(tm, f).z() / band_height)); }
  /// Skeleton of the rings k0..k1: their barycenters and mean distances to them, from the mesh.
  void set_skeleton(Segment& s, int k0, int k1) const
  {
    for (int k = k0; k <= k1; ++k) {
      std::vector<Point> ring;
      for (auto v : vertices(tm))
        if (std::abs(tm.point(v).z() - k * band_height) < 0.25 * band_height)
          ring.push_back(tm.point(v));
      BOOST_REQUIRE_EQUAL(ring.size(), std::size_t(n));
      const Point c = CGAL::centroid(ring.begin(), ring.end());
      double mean = 0;
      for (const auto& p : ring)
        mean += std::sqrt(CGAL::squared_distance(p, c)) / double(n);
      s.skeleton.push_back(c);
      s.skeleton_radius.push_back(mean);
    }
  }
  double polygon_perimeter() const { return n * 2 * std::sin(pi / n); }
  double polygon_area() const { return 0.5 * n * std::sin(2 * pi / n); }
  /// Volume of k bands closed at both ends: each band is a prismatoid between two regular n-gons
  /// turned by half a step, V = h (A1 + A2 + 4 Am) / 6, Am the regular 2n-gon of mid-edges.
  double bands_volume(int k) const
  {
    const double mid = n * std::pow(std::cos(pi / (2 * n)), 2) * std::sin(pi / n);
    return k * band_height * (2 * polygon_area() + 4 * mid) / 6;
  }
};

const SMA::Shape_graph_arc<K>* find_arc(const SMA::Shape_graph<K>& g, std::size_t a, std::size_t b)
{
  for (const auto& arc : g.arcs)
    if ((arc.source == a && arc.target == b) || (arc.source == b && arc.target == a))
      return &arc;
  return nullptr;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

} // namespace

BOOST_AUTO_TEST_CASE(cylinder_body_tube_tube_cap)
{
  // bands 0-5 body, 6-8 tube A, 9-11 tube B, 12-17 cap (an open cylinder: the ends are mesh border)
  const Cylinder c;
  BOOST_REQUIRE_EQUAL(c.bands, 18);
  auto r = segmentation(c.tm, {Kind::tube, Kind::tube, Kind::cap, Kind::body}, [&](Mesh::Face_index f) {
    const int b = c.band(f);
    return std::size_t(b < 6 ? 3 : b < 9 ? 0 : b < 12 ? 1 : 2);
  });
  r.segments[2].tube = 1;
  c.set_skeleton(r.segments[0], 6, 9);
  c.set_skeleton(r.segments[1], 9, 12);
  c.set_skeleton(r.segments[2], 12, 18);
  const auto g = SMA::shape_graph(c.tm, r);

  BOOST_REQUIRE_EQUAL(g.nodes.size(), 4u);
  BOOST_REQUIRE_EQUAL(g.arcs.size(), 3u);
  BOOST_CHECK_EQUAL(g.count(SMA::Shape_graph_arc_kind::tube_body), 1u);
  BOOST_CHECK_EQUAL(g.count(SMA::Shape_graph_arc_kind::tube_tube), 1u);
  BOOST_CHECK_EQUAL(g.count(SMA::Shape_graph_arc_kind::cap_tube), 1u);
  BOOST_CHECK_EQUAL(g.count(SMA::Shape_graph_junction::t_junction), 3u);
  BOOST_CHECK_EQUAL(g.cycle_count(), 0);
  BOOST_REQUIRE(find_arc(g, 0, 3) && find_arc(g, 0, 1) && find_arc(g, 1, 2));
  for (const auto& a : g.arcs) {
    BOOST_CHECK(a.closed);
    BOOST_CHECK_EQUAL(a.curve.size(), std::size_t(c.n));
    BOOST_CHECK_CLOSE(a.length, c.polygon_perimeter(), 1e-10);
  }
  // tubes: straight skeletons of three bands, loops of radius 1 (points on the unit circle)
  for (std::size_t t : {0u, 1u}) {
    BOOST_CHECK_EQUAL(g.nodes[t].loops.size(), 2u);
    BOOST_CHECK_CLOSE(g.nodes[t].axis_length, 3 * c.band_height, 1e-10);
    BOOST_CHECK_CLOSE(g.nodes[t].mean_radius, 1.0, 1e-10);
    BOOST_CHECK_EQUAL(g.nodes[t].faces, std::size_t(3 * 2 * c.n));
  }
  // body: one hole (its other loop is the mesh border), genus 0, the prismatoid volume
  const auto& body = g.nodes[3];
  BOOST_CHECK_EQUAL(body.holes, 1u);
  BOOST_CHECK_EQUAL(body.genus, 0);
  BOOST_CHECK_EQUAL(body.loops.size(), 2u);
  BOOST_CHECK_CLOSE(body.volume, c.bands_volume(6), 1e-9);
  // area of the body: 6 bands of 2n triangles, each band's area from its triangle's sides
  BOOST_CHECK_CLOSE(g.nodes[0].area * 2, body.area, 1e-9);
  // cap: basis = the ring at z = 12 h, tip on the last ring at height 6 h above its centre
  const auto& cap = g.nodes[2];
  BOOST_CHECK_EQUAL(cap.tube, 1u);
  BOOST_CHECK_CLOSE(cap.basis_length, c.polygon_perimeter(), 1e-10);
  BOOST_CHECK_CLOSE(cap.basis_area, c.polygon_area(), 1e-10);
  BOOST_CHECK_CLOSE(cap.tip_distance, std::sqrt(1 + std::pow(6 * c.band_height, 2)), 1e-10);
  BOOST_CHECK_CLOSE(cap.tip.z(), 18 * c.band_height, 1e-10);
  BOOST_CHECK_CLOSE(cap.axis_length, 6 * c.band_height, 1e-10);
}

BOOST_AUTO_TEST_CASE(torus_handle_is_an_h_junction)
{
  // the faces of a torus within 40 degrees of the +x half-plane are a handle tube, the rest a body
  Mesh tm;
  SMA::make_torus(tm, 16, 1.0, 0.4);
  auto r = segmentation(tm, {Kind::tube, Kind::body}, [&](Mesh::Face_index f) {
    const Point p = centroid(tm, f);
    return std::size_t(std::abs(std::atan2(p.y(), p.x())) < 40 * pi / 180 ? 0 : 1);
  });
  const auto g = SMA::shape_graph(tm, r);
  BOOST_REQUIRE_EQUAL(g.arcs.size(), 2u);
  for (const auto& a : g.arcs) {
    BOOST_CHECK(a.kind == SMA::Shape_graph_arc_kind::tube_body);
    BOOST_CHECK(a.junction == SMA::Shape_graph_junction::h_junction);
    BOOST_CHECK(a.closed);
  }
  BOOST_CHECK(g.arcs[0].source_loop != g.arcs[1].source_loop);
  BOOST_CHECK_EQUAL(g.cycle_count(), 1); // the handle: genus of the torus
  BOOST_CHECK_EQUAL(g.nodes[1].holes, 2u);
  BOOST_CHECK_EQUAL(g.nodes[1].genus, 0);
  // as two bodies, the volumes of the pieces closed by their fans add up to the torus' (the fans
  // cancel): the divergence theorem on the whole mesh
  for (auto& seg : r.segments)
    seg = Segment();
  const auto two = SMA::shape_graph(tm, r);
  BOOST_CHECK_EQUAL(two.count(SMA::Shape_graph_arc_kind::body_body), 2u);
  BOOST_CHECK_EQUAL(two.count(SMA::Shape_graph_junction::none), 2u);
  double torus_volume = 0;
  for (auto f : faces(tm)) {
    auto h = tm.halfedge(f);
    const auto a = tm.point(tm.source(h)) - CGAL::ORIGIN, b = tm.point(tm.target(h)) - CGAL::ORIGIN,
               c = tm.point(tm.target(tm.next(h))) - CGAL::ORIGIN;
    torus_volume += CGAL::scalar_product(a, CGAL::cross_product(b, c)) / 6;
  }
  BOOST_CHECK_GT(torus_volume, 0);
  BOOST_CHECK_CLOSE(two.nodes[0].volume + two.nodes[1].volume, torus_volume, 1e-9);
  BOOST_CHECK_GT(two.nodes[0].volume, 0);
}

BOOST_AUTO_TEST_CASE(torus_body_with_a_cap_has_genus_one)
{
  Mesh tm;
  SMA::make_torus(tm, 16, 1.0, 0.4);
  auto r = segmentation(tm, {Kind::cap, Kind::body}, [&](Mesh::Face_index f) {
    const Point p = centroid(tm, f);
    return std::size_t(CGAL::squared_distance(p, Point(1.4, 0, 0)) < 0.09 ? 0 : 1);
  });
  const auto g = SMA::shape_graph(tm, r);
  BOOST_REQUIRE_EQUAL(g.arcs.size(), 1u);
  BOOST_CHECK(g.arcs[0].kind == SMA::Shape_graph_arc_kind::cap_body);
  BOOST_CHECK(g.arcs[0].junction == SMA::Shape_graph_junction::none);
  BOOST_CHECK_EQUAL(g.nodes[1].genus, 1);
  BOOST_CHECK_EQUAL(g.nodes[1].holes, 1u);
  BOOST_CHECK_EQUAL(g.nodes[0].loops.size(), 1u);
  BOOST_CHECK_CLOSE(g.nodes[0].basis_length, g.arcs[0].length, 1e-12);
}

BOOST_AUTO_TEST_CASE(cone_apex_cap)
{
  // the first 3 of 8 rings of a cone are a cap on the tube of the others: the tip and the
  // curvature extremum are the apex, whose angle defect is 2 pi (1 - sin a)
  const double alpha = 0.5;
  Mesh tm;
  SMA::make_cone(tm, alpha, 8, 1.0);
  const double apex_z = std::cos(alpha);
  auto r = segmentation(tm, {Kind::tube, Kind::cap}, [&](Mesh::Face_index f) {
    // slant distance of the centroid from the apex, in rings of 1/8
    const double d = (apex_z - centroid(tm, f).z()) / std::cos(alpha) * 8;
    return std::size_t(d < 3 ? 1 : 0);
  });
  r.segments[1].tube = 0;
  const auto g = SMA::shape_graph(tm, r);
  BOOST_REQUIRE_EQUAL(g.arcs.size(), 1u);
  BOOST_CHECK(g.arcs[0].kind == SMA::Shape_graph_arc_kind::cap_tube);
  BOOST_CHECK(g.arcs[0].junction == SMA::Shape_graph_junction::t_junction);
  const auto& cap = g.nodes[1];
  BOOST_CHECK_SMALL(std::abs(cap.tip.z() - apex_z), 1e-12);
  BOOST_CHECK_SMALL(std::abs(cap.curvature_extremum.z() - apex_z), 1e-12);
  BOOST_CHECK_CLOSE(cap.angle_defect, 2 * pi * (1 - std::sin(alpha)), 1e-9);
  BOOST_CHECK_CLOSE(cap.tip_distance, 3.0 / 8 * std::cos(alpha), 1e-9);
  const int ring = int(std::lround(6 * 3 * std::sin(alpha))); // vertices of ring 3
  BOOST_CHECK_CLOSE(cap.basis_length, ring * 2 * (3.0 / 8 * std::sin(alpha)) * std::sin(pi / ring), 1e-9);
}

BOOST_AUTO_TEST_CASE(sphere_with_six_protrusions)
{
  // six zones around the axes: a cap inside 20 degrees, a tube band from 20 to 40 degrees
  Mesh tm;
  SMA::make_sphere(tm, 16, 1.0);
  std::vector<Kind> kinds(6, Kind::tube);
  kinds.insert(kinds.end(), 6, Kind::cap);
  kinds.push_back(Kind::body);
  auto r = segmentation(tm, kinds, [&](Mesh::Face_index f) {
    const Point p = centroid(tm, f);
    const double c[3] = {p.x(), p.y(), p.z()};
    int axis = 0;
    for (int d = 1; d < 3; ++d)
      if (std::abs(c[d]) > std::abs(c[axis]))
        axis = d;
    const std::size_t zone = std::size_t(2 * axis + (c[axis] < 0));
    const double angle = std::acos(std::abs(c[axis]) / std::sqrt(CGAL::squared_distance(p, Point(0, 0, 0))));
    return angle < 20 * pi / 180 ? 6 + zone : angle < 40 * pi / 180 ? zone : std::size_t(12);
  });
  for (std::size_t k = 0; k < 6; ++k)
    r.segments[6 + k].tube = k;
  const auto g = SMA::shape_graph(tm, r);
  BOOST_CHECK_EQUAL(g.arcs.size(), 12u);
  BOOST_CHECK_EQUAL(g.count(SMA::Shape_graph_arc_kind::tube_body), 6u);
  BOOST_CHECK_EQUAL(g.count(SMA::Shape_graph_arc_kind::cap_tube), 6u);
  BOOST_CHECK_EQUAL(g.count(SMA::Shape_graph_junction::t_junction), 12u);
  BOOST_CHECK_EQUAL(g.nodes[12].holes, 6u);
  BOOST_CHECK_EQUAL(g.nodes[12].genus, 0);
  BOOST_CHECK_EQUAL(g.cycle_count(), 0);
  for (std::size_t k = 0; k < 6; ++k) {
    BOOST_CHECK(find_arc(g, k, 12) && find_arc(g, k, 6 + k));
    BOOST_CHECK_EQUAL(g.nodes[k].loops.size(), 2u);
  }

  // the writers and the Boost graph agree with the struct
  std::ostringstream json_text;
  json_text.precision(3); // the writer must not depend on the stream's settings
  SMA::write_shape_graph_json(json_text, g);
  BOOST_CHECK_EQUAL(json_text.precision(), 3);
  const auto j = nlohmann::json::parse(json_text.str());
  BOOST_REQUIRE_EQUAL(j["nodes"].size(), g.nodes.size());
  BOOST_REQUIRE_EQUAL(j["arcs"].size(), g.arcs.size());
  BOOST_CHECK_EQUAL(j["cycles"].get<long>(), 0);
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    BOOST_CHECK(same_bits(j["nodes"][i]["area"].get<double>(), g.nodes[i].area));
    BOOST_CHECK(same_bits(j["nodes"][i]["barycenter"][2].get<double>(), g.nodes[i].barycenter.z()));
    BOOST_CHECK_EQUAL(j["nodes"][i]["kind"].get<std::string>(), SMA::to_string(g.nodes[i].kind));
  }
  BOOST_CHECK(same_bits(j["nodes"][12]["volume"].get<double>(), g.nodes[12].volume));
  BOOST_CHECK(same_bits(j["nodes"][6]["basis_area"].get<double>(), g.nodes[6].basis_area));
  for (std::size_t i = 0; i < g.arcs.size(); ++i) {
    BOOST_CHECK(same_bits(j["arcs"][i]["length"].get<double>(), g.arcs[i].length));
    BOOST_CHECK(same_bits(j["arcs"][i]["curve"][0][0].get<double>(), g.arcs[i].curve[0].x()));
    BOOST_CHECK_EQUAL(j["arcs"][i]["junction"].get<std::string>(), "T");
  }

  std::ostringstream dot;
  SMA::write_shape_graph_dot(dot, g);
  std::size_t edges = 0, nodes = 0;
  std::istringstream lines(dot.str());
  for (std::string line; std::getline(lines, line);) {
    edges += line.find(" -- ") != std::string::npos;
    nodes += line.find("[shape=") != std::string::npos;
  }
  BOOST_CHECK_EQUAL(edges, g.arcs.size());
  BOOST_CHECK_EQUAL(nodes, g.nodes.size());

  const auto bg = g.to_adjacency_list();
  BOOST_CHECK_EQUAL(boost::num_vertices(bg), g.nodes.size());
  BOOST_CHECK_EQUAL(boost::num_edges(bg), g.arcs.size());
  BOOST_CHECK_EQUAL(boost::out_degree(boost::vertex(12, bg), bg), 6u);
  for (auto e : boost::make_iterator_range(boost::edges(bg)))
    BOOST_CHECK(bg[e].kind == SMA::Shape_graph_arc_kind::tube_body || bg[e].kind == SMA::Shape_graph_arc_kind::cap_tube);
  BOOST_CHECK_EQUAL(bg[boost::vertex(12, bg)].holes, 6u);

  // the picture: the requested size, and tube-blue pixels where the tubes are
  SMA::IO::Render_options<Mesh> options;
  options.width = 160;
  options.height = 120;
  const auto image = SMA::render_shape_graph(tm, r, g, options);
  BOOST_CHECK_EQUAL(image.width, 160);
  BOOST_CHECK_EQUAL(image.height, 120);
  std::size_t bluish = 0;
  for (std::size_t p = 0; p + 3 < image.rgba.size(); p += 4)
    bluish += image.rgba[p + 2] > image.rgba[p] + 40;
  BOOST_CHECK_GT(bluish, 100u);
}

BOOST_AUTO_TEST_CASE(exact_kernel)
{
  // the same cut of a cylinder with Epeck points: the same graph (lengths within rounding)
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  using EMesh = CGAL::Surface_mesh<EK::Point_3>;
  const Cylinder c(2, 8);
  EMesh em;
  CGAL::copy_face_graph(c.tm, em);
  std::vector<std::size_t> of;
  for (auto f : faces(c.tm))
    of.push_back(std::size_t(c.band(f) < c.bands / 2 ? 0 : 1));
  SMA::Plumber_result<EK> r;
  r.segments.resize(2);
  r.segments[0].kind = Kind::tube;
  r.face_segment = of;
  const auto g = SMA::shape_graph(em, r);
  BOOST_REQUIRE_EQUAL(g.arcs.size(), 1u);
  BOOST_CHECK(g.arcs[0].junction == SMA::Shape_graph_junction::t_junction);
  BOOST_CHECK_CLOSE(g.arcs[0].length, c.polygon_perimeter(), 1e-10);
}

BOOST_AUTO_TEST_CASE(bad_input)
{
  const Cylinder c(2, 8);
  const auto good = segmentation(c.tm, {Kind::tube, Kind::body}, [&](Mesh::Face_index f) {
    return std::size_t(c.band(f) < c.bands / 2 ? 0 : 1);
  });
  BOOST_CHECK_NO_THROW(SMA::shape_graph(c.tm, good));
  const auto expect_bad = [&](const Result& r, const std::string& words) {
    try {
      SMA::shape_graph(c.tm, r);
      BOOST_ERROR("no exception for: " + words);
    } catch (const SMA::Invalid_input& e) {
      BOOST_CHECK(e.kind() == SMA::Error_kind::bad_parameter);
      BOOST_CHECK_MESSAGE(std::string(e.what()).find(words) != std::string::npos, e.what());
    }
  };
  auto r = good;
  r.face_segment.pop_back();
  expect_bad(r, "face_segment has");
  r = good;
  r.face_segment[3] = 7;
  expect_bad(r, "face 3 is in segment 7");
  r = good;
  r.segments.push_back(Segment());
  expect_bad(r, "segment 2 has no face");
  r = good;
  r.segments[1].faces.pop_back();
  expect_bad(r, "not those that face_segment");
  r = good;
  r.segments[1].kind = Kind::cap;
  r.segments[1].tube = 1;
  expect_bad(r, "which is not a tube");
  r = good;
  r.segments[0].skeleton = {Point(0, 0, 0), Point(0, 0, 1)};
  r.segments[0].skeleton_radius = {1};
  expect_bad(r, "skeleton radii");
  // the face lists may be left empty: face_segment decides
  r = good;
  for (auto& s : r.segments)
    s.faces.clear();
  BOOST_CHECK_EQUAL(SMA::shape_graph(c.tm, r).arcs.size(), 1u);
}

BOOST_AUTO_TEST_SUITE_END()
