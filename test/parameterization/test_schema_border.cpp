// The schema polygon of the global parameterization (Chart_domain, global_parameterization.h):
// the cyclic polygon of given sides, the corners of the chart on the schema's corners, glued
// sides of one UV length, certified maps, and knot1.off's Reeb map no more stretched than its
// loops map (issue 16 item 9).

#include <boost/test/unit_test.hpp>

#include "../common/data_mesh.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(schema_border)

namespace SMA = CGAL::Surface_mesh_analysis;
namespace G = SMA::internal::global_parameterization;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

Mesh read(const std::string& name) { return sma_test::read_data_mesh<Mesh>(name); }

double distance(const G::Uv& a, const G::Uv& b) { return std::hypot(b[0] - a[0], b[1] - a[1]); }

/// The polygon has the given sides, in order, and turns clockwise at every corner (exact).
void check_polygon(const std::vector<double>& side)
{
  const auto corners = G::cyclic_polygon(side);
  const std::size_t m = side.size();
  BOOST_TEST_REQUIRE(corners.size() == m);
  for (std::size_t k = 0; k < m; ++k) {
    BOOST_TEST(distance(corners[k], corners[(k + 1) % m]) == side[k], boost::test_tools::tolerance(1e-9));
    const auto& a = corners[(k + m - 1) % m];
    const auto& b = corners[k];
    const auto& c = corners[(k + 1) % m];
    BOOST_TEST((CGAL::orientation(K::Point_2(a[0], a[1]), K::Point_2(b[0], b[1]), K::Point_2(c[0], c[1])) ==
                CGAL::RIGHT_TURN));
  }
}

/// The boundary cycle of the single disk of `r`, its schema, and the UV of each cycle vertex.
struct Chart_border
{
  std::vector<Mesh::Halfedge_index> cycle;
  std::vector<K::Point_2> uv; ///< uv[i]: source of cycle[i]
  std::vector<double> length; ///< 3D length of cycle[i]
};

Chart_border chart_border(const SMA::Surface_parameterization<K>& r)
{
  Chart_border b;
  b.cycle = SMA::topology_summary(r.disks).boundaries.front().halfedges;
  for (auto h : b.cycle) {
    b.uv.push_back(r.disk_uv[std::size_t(r.disks.source(h))]);
    b.length.push_back(std::sqrt(CGAL::squared_distance(r.disks.point(r.disks.source(h)), r.disks.point(r.disks.target(h)))));
  }
  return b;
}

double uv_distance(const K::Point_2& a, const K::Point_2& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

/// On a chart mapped onto its schema polygon: every schema corner is a corner of the border in
/// UV, the vertices of a side are on the segment between its corners, spread by 3D arc length,
/// and the two copies of a glued side have the same UV length.
void check_schema_polygon(const SMA::Surface_parameterization<K>& r)
{
  BOOST_TEST_REQUIRE(r.charts.size() == 1u);
  const auto& chart = r.charts.front();
  BOOST_TEST_REQUIRE(chart.schema_polygon);
  BOOST_TEST(chart.bijective);
  const Chart_border b = chart_border(r);
  const std::size_t n = b.cycle.size(), m = chart.schema.sides.size();
  BOOST_TEST_REQUIRE(m >= 3u);
  std::map<std::size_t, std::vector<double>> uv_length; // label -> UV lengths of its copies
  double perimeter_uv = 0, perimeter_3d = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const auto& side = chart.schema.sides[k];
    const K::Point_2& a = b.uv[side.first_edge % n];
    const K::Point_2& c = b.uv[(side.first_edge + side.edge_count) % n];
    const double chord = uv_distance(a, c);
    double along_3d = 0, side_3d = 0;
    for (std::size_t j = 0; j < side.edge_count; ++j)
      side_3d += b.length[(side.first_edge + j) % n];
    for (std::size_t j = 0; j < side.edge_count; ++j) {
      // a vertex inside the side is on the chord [a, c] at its arc-length fraction
      const K::Point_2& p = b.uv[(side.first_edge + j) % n];
      BOOST_TEST(uv_distance(a, p) == chord * along_3d / side_3d, boost::test_tools::tolerance(1e-6));
      BOOST_TEST(uv_distance(a, p) + uv_distance(p, c) == chord, boost::test_tools::tolerance(1e-9));
      along_3d += b.length[(side.first_edge + j) % n];
    }
    // the schema corner is a real corner: the next side leaves in another direction
    const auto& next = chart.schema.sides[(k + 1) % m];
    const K::Point_2& d = b.uv[(next.first_edge + next.edge_count) % n];
    BOOST_TEST((CGAL::orientation(a, c, d) == CGAL::RIGHT_TURN));
    uv_length[side.label].push_back(chord);
    perimeter_uv += chord;
    perimeter_3d += side_3d;
  }
  for (const auto& [label, copies] : uv_length)
    if (copies.size() == 2)
      BOOST_TEST(copies[0] == copies[1], boost::test_tools::tolerance(1e-9));
  BOOST_TEST(perimeter_uv > 0);
  BOOST_TEST(perimeter_3d > 0);
}

SMA::Surface_parameterization<K> param(const Mesh& m, SMA::Cut_method method, SMA::Chart_domain domain)
{
  SMA::Global_parameterization_options options;
  options.cut.method = method;
  options.domain = domain;
  return SMA::parameterize_surface(m, options);
}

} // namespace

BOOST_AUTO_TEST_CASE(cyclic_polygon_has_the_given_sides_and_is_convex)
{
  check_polygon({1, 1, 1});
  check_polygon({0.1, 0.4, 0.1, 0.4});
  check_polygon({0.3, 0.05, 0.2, 0.1, 0.35});
  check_polygon({1, 1, 1.8}); // the centre outside the triangle
  // a b a^-1 b^-1 with sides 1, 3: the rectangle 1 x 3 (equal diagonals)
  const auto r = G::cyclic_polygon({1, 3, 1, 3});
  BOOST_TEST(distance(r[0], r[2]) == std::sqrt(10.), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(distance(r[1], r[3]) == std::sqrt(10.), boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(knot1_reeb_map_no_more_stretched_than_the_loops)
{
  const Mesh m = read("meshes/knot1.off");
  const auto reeb = param(m, SMA::Cut_method::reeb_meridians, SMA::Chart_domain::automatic);
  const auto loops = param(m, SMA::Cut_method::shortest_loops, SMA::Chart_domain::automatic);
  BOOST_TEST(reeb.bijective);
  BOOST_TEST(loops.bijective);
  BOOST_TEST((reeb.cut.components.front().method == SMA::Cut_method::reeb_meridians));
  check_schema_polygon(reeb);
  check_schema_polygon(loops);
  // issue 16 item 9 on knot1.off (the circle gave 3.28 against 3.13)
  BOOST_TEST(reeb.distortion.normalized_stretch_L2 <= loops.distortion.normalized_stretch_L2);
  BOOST_TEST(reeb.distortion.normalized_stretch_L2 < 1.2);
  // the torus cut a b a^-1 b^-1 lies on the rectangle of its two loops
  BOOST_TEST(reeb.charts.front().schema.sides.size() == 4u);
  const auto circle = param(m, SMA::Cut_method::reeb_meridians, SMA::Chart_domain::border_shape);
  BOOST_TEST(!circle.charts.front().schema_polygon);
  BOOST_TEST(circle.bijective);
  BOOST_TEST(reeb.distortion.normalized_stretch_L2 < 0.5 * circle.distortion.normalized_stretch_L2);
}

BOOST_AUTO_TEST_CASE(genus_two_schema_polygon_on_request_only)
{
  const Mesh m = read("meshes/eight.off");
  const auto automatic = param(m, SMA::Cut_method::shortest_loops, SMA::Chart_domain::automatic);
  BOOST_TEST(!automatic.charts.front().schema_polygon); // genus 2: the circle
  BOOST_TEST(automatic.bijective);
  const auto schema = param(m, SMA::Cut_method::shortest_loops, SMA::Chart_domain::schema_polygon);
  check_schema_polygon(schema);
  BOOST_TEST(schema.charts.front().schema.sides.size() == automatic.charts.front().schema.sides.size());
  const auto reeb = param(m, SMA::Cut_method::reeb_meridians, SMA::Chart_domain::schema_polygon);
  BOOST_TEST(reeb.bijective);
  BOOST_TEST(reeb.charts.front().schema_polygon);
}

BOOST_AUTO_TEST_CASE(a_sphere_falls_back_to_the_circle)
{
  // a closed sphere opened by one path: the schema a a^-1 has no polygon
  Mesh m;
  SMA::make_sphere(m, 12);
  SMA::Global_parameterization_options options;
  options.domain = SMA::Chart_domain::schema_polygon;
  const auto r = SMA::parameterize_surface(m, options);
  BOOST_TEST(r.bijective);
  BOOST_TEST(r.charts.front().schema.sides.size() == 2u);
  BOOST_TEST(!r.charts.front().schema_polygon);
}

BOOST_AUTO_TEST_CASE(generated_torus_with_holes_on_its_schema_polygon)
{
  // genus 1 with boundaries: the border arcs are sides of the polygon too; certified either way
  for (int holes : {0, 2}) {
    Mesh m;
    if (holes == 0)
      SMA::make_torus(m, 24);
    else
      SMA::make_torus_with_holes(m, holes, 16);
    for (auto method : {SMA::Cut_method::shortest_loops, SMA::Cut_method::reeb_meridians}) {
      const auto r = param(m, method, SMA::Chart_domain::schema_polygon);
      BOOST_TEST(r.bijective);
      BOOST_TEST(r.charts.front().flipped_faces == 0u);
      BOOST_TEST(r.charts.front().degenerate_faces == 0u);
      if (r.charts.front().schema_polygon)
        check_schema_polygon(r);
      if (holes == 0)
        BOOST_TEST(r.charts.front().schema_polygon);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
