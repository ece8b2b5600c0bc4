// Tests of topology.h, soup_diagnosis.h and IO/read_mesh.h: invariants of real meshes against known values and
// against an independent computation on the raw polygon soup, every entry check, every soup
// check, and the reader's handling of broken files.

#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/soup_diagnosis.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include "test_data.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/generators.h>

#include <boost/mpl/list.hpp>

#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(topology)

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Surface_mesh = CGAL::Surface_mesh<Point>;
using Polyhedron = CGAL::Polyhedron_3<K>;
using Mesh_types = boost::mpl::list<Surface_mesh, Polyhedron>;
using Polygons = std::vector<std::vector<std::size_t>>;

namespace {

/// Known topology of CGAL's meshes (computed outside this package; see doc/pages/developer.md: Tests).
struct Known_topology
{
  const char* file;
  std::size_t components;
  long genus_per_component;
  std::size_t boundaries;
};

const Known_topology known_meshes[] = {
    {"eight.off", 1, 2, 0},    {"knot1.off", 1, 1, 0},
    {"femur.off", 1, 2, 0},    {"elephant.off", 1, 3, 0},
    {"cow.off", 1, 0, 0},      {"armadillo.off", 1, 0, 0},
    {"mech-holes-shark.off", 1, 0, 4}, {"mushroom.off", 1, 0, 1},
    {"knot2.off", 2, 1, 0},
};

/// χ, boundary count and component count computed directly on the polygon soup, with no
/// halfedge structure: unique undirected edges, edges used once, union-find on shared vertices.
struct Soup_invariants
{
  long euler_characteristic = 0;
  std::size_t boundaries = 0;
  std::size_t components = 0;
};

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i)
{
  while (parent[i] != i)
    i = parent[i] = parent[parent[i]];
  return i;
}

Soup_invariants soup_invariants(std::size_t point_count, const Polygons& polygons)
{
  std::map<std::pair<std::size_t, std::size_t>, int> edge_uses;
  std::set<std::size_t> used_points;
  std::vector<std::size_t> parent(point_count);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  for (const auto& polygon : polygons)
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      std::size_t a = polygon[i], b = polygon[(i + 1) % polygon.size()];
      used_points.insert(a);
      parent[find_root(parent, a)] = find_root(parent, b);
      ++edge_uses[{std::min(a, b), std::max(a, b)}];
    }
  Soup_invariants result;
  result.euler_characteristic =
      long(used_points.size()) - long(edge_uses.size()) + long(polygons.size());
  // Boundary edges form disjoint cycles on a manifold soup: count their connected components.
  std::vector<std::size_t> boundary_parent(point_count);
  std::iota(boundary_parent.begin(), boundary_parent.end(), std::size_t(0));
  std::set<std::size_t> boundary_points;
  for (const auto& [edge, uses] : edge_uses)
    if (uses == 1) {
      boundary_points.insert(edge.first);
      boundary_points.insert(edge.second);
      boundary_parent[find_root(boundary_parent, edge.first)] = find_root(boundary_parent, edge.second);
    }
  std::set<std::size_t> boundary_roots, component_roots;
  for (auto p : boundary_points)
    boundary_roots.insert(find_root(boundary_parent, p));
  for (auto p : used_points)
    component_roots.insert(find_root(parent, p));
  result.boundaries = boundary_roots.size();
  result.components = component_roots.size();
  return result;
}

template <class Exception_kind>
auto has_kind(Exception_kind kind)
{
  return [kind](const SMA::Invalid_input& e) { return e.kind() == kind; };
}

auto message_contains(const std::string& text)
{
  return [text](const SMA::Invalid_input& e) {
    const bool found = std::string(e.what()).find(text) != std::string::npos;
    if (!found)
      BOOST_TEST_MESSAGE("message was: " << e.what());
    return found;
  };
}

/// An n x m grid of quads on a torus (R = 2, r = 1), split into triangles: genus 1, closed.
template <class Mesh>
void make_grid_torus(Mesh& mesh, int n, int m)
{
  std::vector<Point> points;
  Polygons triangles;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * CGAL_PI * i / n, v = 2 * CGAL_PI * j / m;
      points.emplace_back((2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u),
                          std::sin(v));
    }
  auto id = [&](int i, int j) { return std::size_t(((i + n) % n) * m + (j + m) % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, mesh);
}

} // namespace

// ------------------------------------------------------------------ real meshes

BOOST_AUTO_TEST_CASE_TEMPLATE(known_topology_of_cgal_meshes, Mesh, Mesh_types)
{
  for (const auto& known : known_meshes) {
    BOOST_TEST_CONTEXT(known.file)
    {
      Mesh mesh;
      SMA::IO::read_surface_mesh(sma_test::data_path(known.file), mesh);
      const auto summary = SMA::topology_summary(mesh);
      BOOST_TEST(summary.components.size() == known.components);
      for (const auto& c : summary.components)
        BOOST_TEST(c.genus == known.genus_per_component);
      BOOST_TEST(summary.genus == long(known.components) * known.genus_per_component);
      BOOST_TEST(summary.boundaries.size() == known.boundaries);
      BOOST_TEST(summary.is_closed() == (known.boundaries == 0));
      BOOST_TEST(summary.is_manifold());
      BOOST_TEST(SMA::internal::is_quickly_seen_manifold(mesh)); // check_manifold's fast path
      BOOST_TEST(SMA::internal::is_quickly_seen_manifold<true>(mesh)); // and with the triangles
      BOOST_TEST(summary.is_triangle_mesh());
      BOOST_TEST(summary.isolated_vertices == 0u);
      BOOST_TEST(summary.faces == num_faces(mesh));
      BOOST_TEST(SMA::genus(mesh) == summary.genus);
      // The entry checks' summary, which counts the vertices per component from their halfedges
      // once the mesh is seen manifold, agrees with the walk of the fans.
      const auto seen = SMA::internal::compute_topology_summary<SMA::Topology_summary<Mesh>>(
          mesh, CGAL::parameters::default_values(), true);
      BOOST_TEST(seen.components.size() == summary.components.size());
      for (std::size_t i = 0; i < seen.components.size() && i < summary.components.size(); ++i) {
        BOOST_TEST(seen.components[i].vertices == summary.components[i].vertices);
        BOOST_TEST(seen.components[i].edges == summary.components[i].edges);
        BOOST_TEST(seen.components[i].faces == summary.components[i].faces);
        BOOST_TEST(seen.components[i].boundaries == summary.components[i].boundaries);
        BOOST_TEST(seen.components[i].genus == summary.components[i].genus);
      }
      BOOST_TEST(seen.euler_characteristic == summary.euler_characteristic);
      BOOST_TEST(seen.non_manifold_vertices.empty());
      BOOST_TEST(seen.isolated_vertices == 0u);
    }
  }
}

BOOST_AUTO_TEST_CASE(invariants_agree_with_the_raw_soup)
{
  for (const auto& known : known_meshes) {
    BOOST_TEST_CONTEXT(known.file)
    {
      std::vector<Point> points;
      Polygons polygons;
      BOOST_REQUIRE(CGAL::IO::read_polygon_soup(sma_test::data_path(known.file), points, polygons));
      const Soup_invariants expected = soup_invariants(points.size(), polygons);
      Surface_mesh mesh;
      SMA::IO::read_surface_mesh(sma_test::data_path(known.file), mesh);
      const auto summary = SMA::topology_summary(mesh);
      BOOST_TEST(summary.euler_characteristic == expected.euler_characteristic);
      BOOST_TEST(summary.boundaries.size() == expected.boundaries);
      BOOST_TEST(summary.components.size() == expected.components);
      // CGAL's own component labelling agrees too.
      auto fcc = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
      BOOST_TEST(CGAL::Polygon_mesh_processing::connected_components(mesh, fcc) ==
                 summary.components.size());
    }
  }
}

BOOST_AUTO_TEST_CASE(boundary_cycles_are_closed_ordered_loops)
{
  Surface_mesh mesh;
  SMA::IO::read_surface_mesh(sma_test::data_path("mech-holes-shark.off"), mesh);
  const auto cycles = SMA::boundary_cycles(mesh);
  BOOST_REQUIRE(cycles.size() == 4u);
  std::size_t border_halfedges = 0;
  for (auto h : halfedges(mesh))
    border_halfedges += is_border(h, mesh) ? 1 : 0;
  std::size_t total = 0;
  for (const auto& cycle : cycles) {
    double length = 0;
    for (std::size_t i = 0; i < cycle.halfedges.size(); ++i) {
      const auto h = cycle.halfedges[i];
      BOOST_TEST(is_border(h, mesh));
      BOOST_TEST(next(h, mesh) == cycle.halfedges[(i + 1) % cycle.halfedges.size()]);
      length += std::sqrt(CGAL::squared_distance(mesh.point(source(h, mesh)), mesh.point(target(h, mesh))));
    }
    BOOST_TEST(cycle.length == length, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(cycle.length > 0);
    total += cycle.halfedges.size();
  }
  BOOST_TEST(total == border_halfedges);
}

// ------------------------------------------------------------------ hand-made meshes

BOOST_AUTO_TEST_CASE_TEMPLATE(single_triangle_and_tetrahedron, Mesh, Mesh_types)
{
  Mesh triangle;
  CGAL::make_triangle(Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), triangle);
  auto s = SMA::topology_summary(triangle);
  BOOST_TEST(s.euler_characteristic == 1);
  BOOST_TEST(s.genus == 0);
  BOOST_REQUIRE(s.boundaries.size() == 1u);
  BOOST_TEST(s.boundaries[0].halfedges.size() == 3u);
  BOOST_TEST(s.boundaries[0].length == 2 + std::sqrt(2.0), boost::test_tools::tolerance(1e-15));

  Mesh tetrahedron;
  CGAL::make_tetrahedron(Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), tetrahedron);
  s = SMA::topology_summary(tetrahedron);
  BOOST_TEST(s.euler_characteristic == 2);
  BOOST_TEST(s.genus == 0);
  BOOST_TEST(s.is_closed());
  BOOST_TEST(s.components.size() == 1u);
  BOOST_TEST(s.components[0].vertices == 4u);
  BOOST_TEST(s.components[0].edges == 6u);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(grid_torus_has_genus_one, Mesh, Mesh_types)
{
  Mesh torus;
  make_grid_torus(torus, 12, 8);
  const auto s = SMA::topology_summary(torus);
  BOOST_TEST(s.euler_characteristic == 0);
  BOOST_TEST(s.genus == 1);
  BOOST_TEST(s.is_closed());
  BOOST_TEST(s.vertices == 96u);
  BOOST_TEST(s.edges == 288u);
}

BOOST_AUTO_TEST_CASE(disjoint_pieces_are_separate_components)
{
  Surface_mesh mesh;
  CGAL::make_tetrahedron(Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), mesh);
  CGAL::make_triangle(Point(5, 0, 0), Point(6, 0, 0), Point(5, 1, 0), mesh);
  const auto s = SMA::topology_summary(mesh);
  BOOST_REQUIRE(s.components.size() == 2u);
  BOOST_TEST(s.components[0].euler_characteristic == 2);
  BOOST_TEST(s.components[0].boundaries == 0u);
  BOOST_TEST(s.components[1].euler_characteristic == 1);
  BOOST_TEST(s.components[1].boundaries == 1u);
  BOOST_REQUIRE(s.boundaries.size() == 1u);
  BOOST_TEST(s.boundaries[0].component == 1u);
  BOOST_TEST(s.euler_characteristic == 3);
  BOOST_CHECK_EXCEPTION(SMA::check_surface_mesh(mesh, SMA::Surface_requirements{true, true, false}),
                        SMA::Invalid_input, message_contains("the mesh has 2 connected components"));
  BOOST_CHECK_EXCEPTION(SMA::internal::check_surface_mesh(mesh, "f", SMA::Surface_requirements{true, true, false}),
                        SMA::Invalid_input, message_contains("f: the mesh has 2 connected components"));
  BOOST_CHECK_EXCEPTION(SMA::check_surface_mesh(mesh, SMA::Surface_requirements{true, false, true}),
                        SMA::Invalid_input, has_kind(SMA::Error_kind::wrong_topology));
}

BOOST_AUTO_TEST_CASE(surface_mesh_with_removed_elements_is_rejected_until_collected)
{
  Surface_mesh mesh;
  SMA::IO::read_surface_mesh(sma_test::data_path("cow.off"), mesh);
  CGAL::Euler::remove_face(mesh.halfedge(*mesh.faces().begin()), mesh);
  BOOST_REQUIRE(mesh.has_garbage());
  BOOST_CHECK_EXCEPTION(SMA::check_surface_mesh(mesh), SMA::Invalid_input,
                        message_contains("the Surface_mesh has removed elements not yet collected"));
  mesh.collect_garbage();
  BOOST_CHECK_NO_THROW(SMA::check_surface_mesh(mesh));
}

BOOST_AUTO_TEST_CASE(bow_tie_vertex_is_non_manifold)
{
  // Two triangles sharing only vertex v0: representable in a halfedge mesh, but not manifold.
  Surface_mesh mesh;
  auto v0 = mesh.add_vertex(Point(0, 0, 0));
  auto a = mesh.add_vertex(Point(1, 0, 0)), b = mesh.add_vertex(Point(1, 1, 0));
  auto c = mesh.add_vertex(Point(-1, 0, 0)), d = mesh.add_vertex(Point(-1, -1, 0));
  BOOST_REQUIRE(mesh.add_face(v0, a, b) != Surface_mesh::null_face());
  BOOST_REQUIRE(mesh.add_face(v0, c, d) != Surface_mesh::null_face());
  const auto s = SMA::topology_summary(mesh);
  BOOST_REQUIRE(s.non_manifold_vertices.size() == 1u);
  BOOST_TEST(s.non_manifold_vertices[0] == v0);
  // Counted as if split: two triangles, χ = 1 each.
  BOOST_REQUIRE(s.components.size() == 2u);
  BOOST_TEST(s.components[0].euler_characteristic == 1);
  BOOST_TEST(s.components[1].euler_characteristic == 1);
  BOOST_TEST(!SMA::internal::is_quickly_seen_manifold(mesh));
  BOOST_CHECK_EXCEPTION(SMA::check_manifold(mesh), SMA::Invalid_input,
                        message_contains("non-manifold vertex: the faces around vertex 0"));
}

BOOST_AUTO_TEST_CASE(fast_manifold_test_agrees_with_the_fans_after_removing_faces)
{
  // Removing faces along the border removes edges (garbage in the Surface_mesh) and can pinch
  // vertices; the fast path of check_manifold() must agree with the full fan analysis each time.
  Surface_mesh mesh;
  SMA::IO::read_surface_mesh(sma_test::data_path("mech-holes-shark.off"), mesh);
  int pinched = 0;
  for (int k = 0; k < 40; ++k) {
    Surface_mesh::Halfedge_index border;
    for (auto h : mesh.halfedges())
      if (mesh.is_border(h) && !mesh.is_border(mesh.opposite(h))) {
        border = h;
        if (k % 2 == 0)
          break; // alternate between the first and the last border halfedge
      }
    BOOST_REQUIRE(border != Surface_mesh::null_halfedge());
    CGAL::Euler::remove_face(mesh.opposite(border), mesh);
    const auto summary = SMA::topology_summary(mesh);
    const bool manifold = summary.non_manifold_vertices.empty() && summary.isolated_vertices == 0;
    pinched += !manifold;
    BOOST_TEST(SMA::internal::is_quickly_seen_manifold(mesh) == manifold);
    BOOST_TEST(SMA::internal::is_quickly_seen_manifold<true>(mesh) == manifold);
    if (manifold)
      BOOST_CHECK_NO_THROW(SMA::check_manifold(mesh));
    else
      BOOST_CHECK_THROW(SMA::check_manifold(mesh), SMA::Invalid_input);
  }
  BOOST_TEST_MESSAGE(pinched << " of 40 removals left a non-manifold vertex");
}

namespace {

// Merges the face of `h` with the face across it (an edge of the mesh that is not on the
// border) and returns the merged face.
Surface_mesh::Face_index join_across(Surface_mesh::Halfedge_index h, Surface_mesh& mesh)
{
  BOOST_REQUIRE(!CGAL::is_border_edge(h, mesh));
  return mesh.face(CGAL::Euler::join_face(h, mesh));
}

// The first halfedge from the edge of index `start` on whose edge two faces meet.
Surface_mesh::Halfedge_index interior_halfedge_from(std::size_t start, const Surface_mesh& mesh)
{
  for (std::size_t e = start; e < num_edges(mesh); ++e) {
    const auto h = mesh.halfedge(Surface_mesh::Edge_index(Surface_mesh::size_type(e)));
    if (!CGAL::is_border_edge(h, mesh))
      return h;
  }
  return Surface_mesh::null_halfedge();
}

} // namespace

BOOST_AUTO_TEST_CASE(fused_walk_also_rejects_every_non_triangle_face)
{
  // The entry checks accept a manifold triangle mesh in one walk that also tests the faces'
  // degrees: a quadrilateral or a pentagon made anywhere in a triangle mesh must be caught,
  // while border cycles (holes) of any length are not faces and are accepted.
  Surface_mesh mesh;
  SMA::IO::read_surface_mesh(sma_test::data_path("mech-holes-shark.off"), mesh);
  BOOST_REQUIRE(SMA::internal::is_quickly_seen_manifold<true>(mesh)); // four long holes
  const std::size_t edges_of_mesh = num_edges(mesh);
  for (std::size_t start : {std::size_t(0), edges_of_mesh / 2, edges_of_mesh - 40}) {
    BOOST_TEST_CONTEXT("edge " << start)
    {
      Surface_mesh copy = mesh;
      const auto quad = join_across(interior_halfedge_from(start, copy), copy);
      BOOST_REQUIRE(SMA::internal::face_degree(quad, copy) == 4u);
      BOOST_TEST(SMA::internal::is_quickly_seen_manifold(copy));        // still manifold
      BOOST_TEST(!SMA::internal::is_quickly_seen_manifold<true>(copy)); // not all triangles
      BOOST_CHECK_EXCEPTION(SMA::check_surface_mesh(copy), SMA::Invalid_input,
                            message_contains("not a triangle mesh: face " +
                                             std::to_string(std::size_t(quad)) + " has 4"));
      Surface_mesh::Halfedge_index inside;
      for (auto g : CGAL::halfedges_around_face(copy.halfedge(quad), copy))
        if (!CGAL::is_border_edge(g, copy))
          inside = g;
      const auto pentagon = join_across(inside, copy);
      BOOST_REQUIRE(SMA::internal::face_degree(pentagon, copy) == 5u);
      BOOST_TEST(!SMA::internal::is_quickly_seen_manifold<true>(copy));
    }
  }
}

// ------------------------------------------------------------------ entry checks

BOOST_AUTO_TEST_CASE(entry_checks_name_the_element)
{
  Surface_mesh quad;
  CGAL::make_quad(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), quad);
  BOOST_CHECK_EXCEPTION(SMA::check_triangle_mesh(quad), SMA::Invalid_input,
                        message_contains("not a triangle mesh: face 0 has 4 vertices"));
  BOOST_CHECK_EXCEPTION(SMA::internal::check_surface_mesh(quad, "dual_mesh"), SMA::Invalid_input,
                        message_contains("dual_mesh: not a triangle mesh: face 0 has 4 vertices"));
  BOOST_TEST(!SMA::topology_summary(quad).is_triangle_mesh());

  Surface_mesh empty;
  BOOST_CHECK_EXCEPTION(SMA::check_surface_mesh(empty), SMA::Invalid_input,
                        has_kind(SMA::Error_kind::empty_mesh));

  Surface_mesh with_nan;
  CGAL::make_triangle(Point(0, 0, 0), Point(1, 0, 0), Point(0, std::nan(""), 0), with_nan);
  BOOST_CHECK_EXCEPTION(SMA::check_surface_mesh(with_nan), SMA::Invalid_input,
                        message_contains("non-finite coordinates: vertex 2 has y"));

  Surface_mesh flat;
  CGAL::make_triangle(Point(0, 0, 0), Point(1, 1, 1), Point(2, 2, 2), flat);
  BOOST_TEST(SMA::topology_summary(flat).degenerate_faces.size() == 1u);
  BOOST_CHECK_NO_THROW(SMA::check_surface_mesh(flat));
  BOOST_CHECK_EXCEPTION(SMA::check_surface_mesh(flat, SMA::Surface_requirements{false, false, false}),
                        SMA::Invalid_input, message_contains("degenerate face: face 0 has zero area"));

  Surface_mesh with_isolated;
  CGAL::make_triangle(Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), with_isolated);
  with_isolated.add_vertex(Point(3, 3, 3));
  BOOST_TEST(SMA::topology_summary(with_isolated).isolated_vertices == 1u);
  BOOST_TEST(!SMA::internal::is_quickly_seen_manifold(with_isolated));
  BOOST_CHECK_EXCEPTION(SMA::check_manifold(with_isolated), SMA::Invalid_input,
                        message_contains("isolated vertex: vertex 3"));
}

BOOST_AUTO_TEST_CASE(degenerate_test_is_exact)
{
  // Nearly collinear points that a tolerance would call degenerate: the exact predicate says
  // no; exactly collinear points with non-representable ratios: it says yes.
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  CGAL::Surface_mesh<EK::Point_3> exact_mesh;
  CGAL::make_triangle(EK::Point_3(0, 0, 0), EK::Point_3(1, 1, 1),
                      EK::Point_3(EK::FT(1) / 3, EK::FT(1) / 3, EK::FT(1) / 3), exact_mesh);
  BOOST_TEST(SMA::topology_summary(exact_mesh).degenerate_faces.size() == 1u);

  Surface_mesh thin;
  CGAL::make_triangle(Point(0, 0, 0), Point(1, 0, 0), Point(0.5, 1e-300, 0), thin);
  BOOST_TEST(SMA::topology_summary(thin).degenerate_faces.empty());
}

// ------------------------------------------------------------------ soup checks

BOOST_AUTO_TEST_CASE(polygon_soup_problems)
{
  const std::vector<Point> square = {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0),
                                     Point(0, 0, 1)};
  auto check = [&](const Polygons& polygons, SMA::Error_kind kind, const std::string& text) {
    BOOST_TEST_CONTEXT(text)
    {
      BOOST_CHECK_EXCEPTION(SMA::check_polygon_soup(square, polygons), SMA::Invalid_input,
                            [&](const SMA::Invalid_input& e) {
                              return e.kind() == kind && message_contains(text)(e);
                            });
    }
  };
  check({}, SMA::Error_kind::empty_mesh, "empty mesh");
  check({{0, 1}}, SMA::Error_kind::invalid_polygon, "face 0 has 2 vertices");
  check({{0, 1, 9}}, SMA::Error_kind::invalid_polygon, "refers to vertex 9");
  check({{0, 1, 0}}, SMA::Error_kind::invalid_polygon, "visits vertex 0 twice");
  check({{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}, SMA::Error_kind::non_manifold_edge,
        "the edge (0, 1) is shared by 3 faces");
  check({{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}, {0, 2, 1}}, SMA::Error_kind::non_manifold_edge,
        "is shared by 3 faces");
  check({{0, 1, 2}, {1, 2, 3}}, SMA::Error_kind::inconsistent_orientation,
        "faces 0 and 1 traverse the edge (1, 2) in the same direction");
  check({{0, 1, 2}, {0, 3, 4}}, SMA::Error_kind::non_manifold_vertex, "vertex 0 form more than one fan");
  BOOST_CHECK_NO_THROW(SMA::check_polygon_soup(square, Polygons{{0, 1, 2}, {0, 2, 3}}));

  std::vector<Point> with_inf = square;
  with_inf[3] = Point(0, std::numeric_limits<double>::infinity(), 0);
  BOOST_CHECK_EXCEPTION(SMA::check_polygon_soup(with_inf, Polygons{{0, 1, 2}}), SMA::Invalid_input,
                        message_contains("vertex 3 has y = inf"));
}

BOOST_AUTO_TEST_CASE(moebius_strip_is_not_orientable)
{
  // A strip of 2n triangles closed with a half twist.
  const int n = 8;
  std::vector<Point> points;
  Polygons triangles;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * CGAL_PI * i / n;
    for (double s : {-0.3, 0.3}) {
      const double w = s * std::cos(t / 2);
      points.emplace_back((1 + w) * std::cos(t), (1 + w) * std::sin(t), s * std::sin(t / 2));
    }
  }
  for (std::size_t i = 0; i < std::size_t(n); ++i) {
    const std::size_t a = 2 * i, b = 2 * i + 1;
    const std::size_t c = (i + 1 < std::size_t(n)) ? 2 * i + 2 : 1, d = (i + 1 < std::size_t(n)) ? 2 * i + 3 : 0;
    triangles.push_back({a, b, d});
    triangles.push_back({a, d, c});
  }
  BOOST_CHECK_EXCEPTION(SMA::check_polygon_soup(points, triangles), SMA::Invalid_input,
                        has_kind(SMA::Error_kind::not_orientable));
}

// ------------------------------------------------------------------ reader

BOOST_AUTO_TEST_CASE(reader_round_trips_every_format)
{
  // eight.off has no two vertices at the same position, which STL (points only) would merge.
  Surface_mesh eight;
  SMA::IO::read_surface_mesh(sma_test::data_path("eight.off"), eight);
  for (const std::string ext : {"off", "obj", "ply", "stl"}) {
    BOOST_TEST_CONTEXT(ext)
    {
      const std::string path = "round_trip." + ext;
      BOOST_REQUIRE(CGAL::IO::write_polygon_mesh(path, eight, CGAL::parameters::stream_precision(17)));
      Surface_mesh back;
      const auto report = SMA::IO::read_surface_mesh(path, back);
      BOOST_TEST(report.format == ext);
      BOOST_TEST(num_vertices(back) == num_vertices(eight));
      BOOST_TEST(num_faces(back) == num_faces(eight));
      BOOST_TEST(SMA::topology_summary(back).genus == 2);
    }
  }
}

BOOST_AUTO_TEST_CASE(reader_triangulates_polygons_with_a_note)
{
  sma_test::write_text_file("two_quads.off",
                            "OFF\n6 2 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n"
                            "4 0 1 4 3\n4 1 2 5 4\n");
  Surface_mesh mesh;
  const auto report = SMA::IO::read_surface_mesh("two_quads.off", mesh);
  BOOST_TEST(report.triangulated_polygons == 2u);
  BOOST_TEST(num_faces(mesh) == 4u);
  BOOST_REQUIRE(report.notes.size() == 1u);
  BOOST_TEST(report.notes[0].find("triangulated 2 polygonal faces") != std::string::npos);
}

// Faces of five or more sides: the triangulated mesh is returned whole (its removed elements
// collected), with the area and the Euler characteristic of the polygonal one.
BOOST_AUTO_TEST_CASE(reader_triangulates_pentagons_and_larger_polygons)
{
  sma_test::write_text_file("pentagon.off", "OFF\n5 1 0\n0 0 0\n2 0 0\n3 2 0\n1 3 0\n-1 2 0\n"
                                            "5 0 1 2 3 4\n");
  Surface_mesh pentagon;
  const auto report = SMA::IO::read_surface_mesh("pentagon.off", pentagon);
  BOOST_TEST(report.triangulated_polygons == 1u);
  BOOST_TEST(num_faces(pentagon) == 3u);
  BOOST_TEST(!pentagon.has_garbage());
  // shoelace area of the pentagon: 8
  BOOST_TEST(CGAL::Polygon_mesh_processing::area(pentagon) == 8.0, boost::test_tools::tolerance(1e-12));
  const auto summary = SMA::topology_summary(pentagon);
  BOOST_TEST(summary.euler_characteristic == 1);
  BOOST_TEST(summary.boundaries.size() == 1u);

  // CGAL's corner_poly.off: a closed polyhedron with polygonal faces, genus 0
  Surface_mesh corner;
  const auto corner_report = SMA::IO::read_surface_mesh(sma_test::data_path("corner_poly.off"), corner);
  BOOST_TEST(corner_report.triangulated_polygons > 0u);
  BOOST_TEST(!corner.has_garbage());
  BOOST_TEST(SMA::topology_summary(corner).euler_characteristic == 2);
  BOOST_TEST(SMA::topology_summary(corner).boundaries.empty());
}

// Non-convex polygons, polygons with corners on their sides (straight angles) and non-planar
// ones are cut into triangles of positive area exactly (ear clipping in a projection checked to
// be simple), never by CGAL's constrained Delaunay triangulation, whose assertions fired on them
// (test/fuzz/regressions/fuzz_read_obj/).
BOOST_AUTO_TEST_CASE(reader_triangulates_non_convex_polygons_exactly)
{
  struct Case
  {
    const char* name;
    std::string content;
    std::size_t faces;
    double area;
  };
  const std::vector<Case> cases = {
      // an L of six corners
      {"l_shape.off", "OFF\n6 1 0\n0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n6 0 1 2 3 4 5\n", 4, 3.0},
      // a five-pointed star, clockwise in the file
      {"star.off",
       "OFF\n10 1 0\n0 3 0\n1 1 0\n3 1 0\n1.5 -0.5 0\n2 -3 0\n0 -1.5 0\n-2 -3 0\n-1.5 -0.5 0\n-3 1 0\n"
       "-1 1 0\n10 0 9 8 7 6 5 4 3 2 1\n",
       8, 14.5},
      // an arrow head: the corner 3 is reflex
      {"dart.obj", "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 1 0.5 0\nv 0 2 0\nf 1 2 3 4 5\n", 3, 2.5},
      // three corners on one side: no triangle of zero area may be made
      {"straight_angles.off", "OFF\n6 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n3 1 0\n0 1 0\n6 0 1 2 3 4 5\n", 4, 3.0},
      // a quadrilateral that is not planar (its projection on z = 0 is a square)
      {"skew.off", "OFF\n4 1 0\n0 0 0\n1 0 1\n1 1 0\n0 1 1\n4 0 1 2 3\n", 2, -1},
      // not planar, and no projection on a coordinate plane is simple (corners 4 and 5 project on
      // one point of z = 0): a fan of triangles of positive area (CGAL's triangulation allocated
      // 2 GB on it)
      {"spike.obj", "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nv 1 1 0\nv 1 1 1\nf 1 2 3 4 5 6\n", 4, -1},
  };
  for (const auto& c : cases) {
    BOOST_TEST_CONTEXT(c.name)
    {
      sma_test::write_text_file(c.name, c.content);
      Surface_mesh mesh;
      const auto report = SMA::IO::read_surface_mesh(c.name, mesh);
      BOOST_TEST(report.triangulated_polygons == 1u);
      BOOST_TEST(num_faces(mesh) == c.faces);
      if (c.area > 0)
        BOOST_TEST(CGAL::Polygon_mesh_processing::area(mesh) == c.area, boost::test_tools::tolerance(1e-12));
      for (auto f : faces(mesh)) {
        const auto h = halfedge(f, mesh);
        BOOST_TEST(!CGAL::collinear(mesh.point(source(h, mesh)), mesh.point(target(h, mesh)),
                                    mesh.point(target(next(h, mesh), mesh))));
      }
      const auto summary = SMA::topology_summary(mesh);
      BOOST_TEST(summary.euler_characteristic == 1);
      BOOST_TEST(summary.boundaries.size() == 1u);
    }
  }
}

/// A file the reader must refuse: its name, content, and the kind and a fragment of the reason.
struct Refused_file
{
  const char* name;
  std::string content;
  SMA::Error_kind kind;
  const char* text;
};

/// Writes each file and checks that reading it throws its kind, with its text and its name.
void expect_refused(const std::vector<Refused_file>& cases)
{
  for (const auto& c : cases) {
    BOOST_TEST_CONTEXT(c.name)
    {
      sma_test::write_text_file(c.name, c.content);
      Surface_mesh mesh;
      BOOST_CHECK_EXCEPTION(SMA::IO::read_surface_mesh(c.name, mesh), SMA::Invalid_input,
                            [&](const SMA::Invalid_input& e) {
                              BOOST_TEST_MESSAGE(e.what());
                              return e.kind() == c.kind && message_contains(c.text)(e) &&
                                     message_contains(c.name)(e);
                            });
    }
  }
}

// Polygons that no triangulation of positive area can cut are refused with a reason that names
// the polygon, as are OFF headers that CGAL's reader would misread (an int overflow of its edge
// count, a '#' right after the keyword that it does not read as a comment).
BOOST_AUTO_TEST_CASE(reader_refuses_what_it_cannot_read_with_a_reason)
{
  std::string binary_edges("OFF BINARY\n", 11);
  for (unsigned char byte : {0, 0, 0, 3, 0, 0, 0, 1, 0x40, 0, 0, 0})
    binary_edges += char(byte);
  binary_edges += std::string(9 * 4 + 5 * 4, '\0');
  const std::vector<Refused_file> cases = {
      // a corner on a side that is not its own (CGAL's triangulation allocated 2 GB on it)
      {"corner_on_a_side.obj", "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 1 0 0\nv 0 2 0\nf 1 2 3 4 5\n",
       SMA::Error_kind::invalid_polygon, "polygon 0 cannot be triangulated: it is not simple"},
      {"bow_tie.off", "OFF\n4 1 0\n0 0 0\n1 1 0\n1 0 0\n0 1 0\n4 0 1 2 3\n", SMA::Error_kind::invalid_polygon,
       "polygon 0 cannot be triangulated: it is not simple: its side from vertex 0 to vertex 1 and its side from "
       "vertex 2 to vertex 3 intersect"},
      {"fold_back.obj", "v 0 0 0\nv 2 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4 5\n", SMA::Error_kind::invalid_polygon,
       "polygon 0 cannot be triangulated: it is not simple: its side from vertex 0 to vertex 1 and its side from "
       "vertex 1 to vertex 2 overlap"},
      {"edge_count_overflow.off", "OFF\n3 1 1073741824\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       SMA::Error_kind::unreadable_file, "edge count ' 1073741824' is not one integer from 0 to 2^30 - 1"},
      {"edge_count_missing.off", "OFF\n3 1\n2000000000 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", SMA::Error_kind::unreadable_file,
       "takes the next number, '2000000000', as the edge count"},
      {"binary_edge_count.off", binary_edges, SMA::Error_kind::unreadable_file,
       "binary OFF header's edge count 1073741824 is not an integer from 0 to 2^30 - 1"},
      {"keyword_hash.off", "STOFF#8 2 0\n3 1 0\n0 0 0 0 0\n1 0 0 0 0\n0 1 0 0 0\n3 0 1 2\n",
       SMA::Error_kind::unreadable_file, "the OFF keyword 'STOFF' is followed by '#8'"},
      // CGAL 5.5 reads the texture coordinates of a file without colours at an uninitialised index
      {"textures_without_colours.off", "STOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n",
       SMA::Error_kind::unreadable_file, "texture coordinates but no colours (STOFF) are not supported"},
      // one fraction makes the three values fractions: 200 * 255 does not fit a byte
      {"face_colour_fraction.off", "COFF\n3 1 0\n0 0 0 1 1 1\n1 0 0 1 1 1\n0 1 0 1 1 1\n3 0 1 2 0.5 200 100\n",
       SMA::Error_kind::invalid_polygon, "face 0's colour value 200 is not a fraction from 0 to 1"},
      // a property of no PLY type: CGAL's reader would loop over 2e9 vertices of unknown size
      {"unknown_property_type.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty ft x\n"
                                    "end_header\n",
       SMA::Error_kind::unreadable_file, "in the PLY header's line 'property ft ...', 'ft' is not a PLY type"},
      // no end_header: CGAL's reader takes the whole file as the header and loops over 2e9 vertices
      {"no_end_header.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n",
       SMA::Error_kind::unreadable_file, "the PLY header has no 'end_header' line"},
      // CGAL's scanner reads '3-3' as the two numbers 3 and -3: two colour values, and the third read
      // past the numbers of the line (found by the fuzzer as an out-of-range byte conversion)
      {"vertex_token_two_numbers.off", "COFF\n3 1 0\n0 0 0 1 1 1\n1 0 0 3-3\n0 1 0 1 1 1\n3 0 1 2\n",
       SMA::Error_kind::unreadable_file, "vertex 1 has '3-3' on its line, which is not a number"},
      // once a face has a colour, CGAL's scanner reads one for every face
      {"face_colour_missing.off",
       "COFF\n4 2 0\n0 0 0 1 1 1\n1 0 0 1 1 1\n0 1 0 1 1 1\n1 1 0 1 1 1\n3 0 1 2 255 0 0\n3 1 3 2\n",
       SMA::Error_kind::invalid_polygon, "face 1 has no colour, but an earlier face has one"},
  };
  expect_refused(cases);
}

BOOST_AUTO_TEST_CASE(reader_rejects_broken_files_with_their_reason)
{
  const std::string triangle_header = "OFF\n3 1 0\n";
  const std::vector<Refused_file> cases = {
      {"empty.off", "", SMA::Error_kind::unreadable_file, "the file is empty"},
      {"garbage.off", std::string("\x01\xff\x13garbage\x00\x7f", 12), SMA::Error_kind::unreadable_file,
       "does not start with an OFF header"},
      {"garbage.ply", "ply\nnonsense\n\x02\x03", SMA::Error_kind::unreadable_file, "truncated or malformed"},
      {"garbage.stl", std::string(40, '\x07'), SMA::Error_kind::unreadable_file, "too short (40 bytes)"},
      {"truncated.stl", std::string(80, ' ') + std::string("\x02\0\0\0", 4) + std::string(60, '\0'),
       SMA::Error_kind::unreadable_file, "announces 2 triangles, which need 184 bytes"},
      {"truncated.off", triangle_header + "0 0 0\n1 0 0\n", SMA::Error_kind::unreadable_file,
       "announces 3 vertices but ends after 2"},
      {"truncated_faces.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       SMA::Error_kind::unreadable_file, "announces 2 faces but ends after 1"},
      {"nan.off", triangle_header + "0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n",
       SMA::Error_kind::non_finite_coordinates, "vertex 1 has x = nan"},
      {"inf.off", triangle_header + "0 0 0\n1 0 0\n0 -inf 0\n3 0 1 2\n",
       SMA::Error_kind::non_finite_coordinates, "vertex 2 has y = -inf"},
      {"index.off", triangle_header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", SMA::Error_kind::invalid_polygon,
       "refers to vertex 5"},
      {"no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", SMA::Error_kind::empty_mesh, "no face"},
      {"unknown.xyz", "1 2 3\n", SMA::Error_kind::unreadable_file, "unknown format 'xyz'"},
  };
  expect_refused(cases);
  Surface_mesh mesh;
  BOOST_CHECK_EXCEPTION(SMA::IO::read_surface_mesh("does/not/exist.off", mesh), SMA::Invalid_input,
                        message_contains("cannot open 'does/not/exist.off'"));
}

// ------------------------------------------------------------------ soup diagnosis

namespace {

using Indices = std::vector<std::size_t>;

/// Edges as text, "(0,1) (2,3)", so that a failed comparison prints them.
std::string edges_text(const std::vector<SMA::Soup_edge>& edges)
{
  std::string text;
  for (const auto& e : edges)
    text += (text.empty() ? "(" : " (") + std::to_string(e[0]) + "," + std::to_string(e[1]) + ")";
  return text;
}

/// "true", "false" or "null" (not manifold), as `sma info --lenient` prints it.
std::string orientability(const SMA::Soup_diagnosis& d)
{
  const std::optional<bool> orientable = d.is_orientable();
  return orientable ? (*orientable ? "true" : "false") : "null";
}

/// A strip of 2n triangles around the z axis, closed with a half twist (a Moebius strip) or
/// without (an annulus). Points 2i and 2i+1 are the two ends of the i-th rung.
void make_strip(int n, bool twisted, std::vector<Point>& points, Polygons& triangles)
{
  for (int i = 0; i < n; ++i) {
    const double t = 2 * CGAL_PI * i / n;
    for (double s : {-0.3, 0.3}) {
      const double w = twisted ? s * std::cos(t / 2) : s;
      points.emplace_back((1 + w) * std::cos(t), (1 + w) * std::sin(t),
                          twisted ? s * std::sin(t / 2) : 0.0);
    }
  }
  for (std::size_t i = 0; i < std::size_t(n); ++i) {
    const bool last = i + 1 == std::size_t(n);
    const std::size_t a = 2 * i, b = 2 * i + 1;
    const std::size_t c = last ? (twisted ? 1 : 0) : 2 * i + 2;
    const std::size_t d = last ? (twisted ? 0 : 1) : 2 * i + 3;
    triangles.push_back({a, b, d});
    triangles.push_back({a, d, c});
  }
}

/// The diagnosis agrees with check_polygon_soup(): it throws exactly when the diagnosis finds
/// one of the problems it rejects (isolated points, degenerate and duplicate polygons pass).
void check_agrees_with_soup_check(const std::vector<Point>& points, const Polygons& polygons,
                                  const SMA::Soup_diagnosis& d)
{
  const bool rejected = polygons.empty() || !d.is_manifold() || d.non_finite_points.count > 0 ||
                        d.inconsistently_oriented_edges.count > 0 ||
                        d.non_orientable_components.count > 0;
  bool threw = false;
  try {
    SMA::check_polygon_soup(points, polygons);
  } catch (const SMA::Invalid_input&) {
    threw = true;
  }
  BOOST_TEST(threw == rejected);
}

/// Only the classes named in `nonzero` have elements (boundary edges aside).
void check_only_problems(const SMA::Soup_diagnosis& d, const std::set<std::string>& nonzero)
{
  const std::map<std::string, std::size_t> counts = {
      {"short", d.short_polygons.count},
      {"repeated", d.repeated_vertices.count},
      {"out_of_range", d.out_of_range_indices.count},
      {"non_finite", d.non_finite_points.count},
      {"isolated", d.isolated_points.count},
      {"degenerate", d.degenerate_polygons.count},
      {"duplicate", d.duplicate_polygons.count},
      {"nm_edge", d.non_manifold_edges.count},
      {"nm_vertex", d.non_manifold_vertices.count},
      {"same_direction", d.inconsistently_oriented_edges.count},
      {"non_orientable", d.non_orientable_components.count}};
  for (const auto& [name, count] : counts)
    BOOST_TEST_CONTEXT(name) { BOOST_TEST((count > 0) == (nonzero.count(name) > 0)); }
}

const std::vector<Point> six_points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0),
                                       Point(1, 1, 0), Point(0, 0, 1), Point(-1, 0, -1)};

} // namespace

BOOST_AUTO_TEST_CASE(diagnosis_of_moebius_strip_and_annulus)
{
  // 8 rungs, 16 points, 16 triangles; χ = 0 for both, hence 32 edges, 16 of them on the border
  // (one circle through all points for the strip, two circles of 8 for the annulus).
  for (const bool twisted : {true, false}) {
    BOOST_TEST_CONTEXT((twisted ? "Moebius strip" : "annulus"))
    {
      std::vector<Point> points;
      Polygons triangles;
      make_strip(8, twisted, points, triangles);
      const auto d = SMA::diagnose_polygon_soup(points, triangles);
      BOOST_TEST(d.used_points == 16u);
      BOOST_TEST(d.edges == 32u);
      BOOST_TEST(d.euler_characteristic() == 0);
      BOOST_TEST(d.boundary_edges.count == 16u);
      BOOST_TEST(d.is_manifold());
      BOOST_REQUIRE(d.components.size() == 1u);
      BOOST_TEST(d.components[0].polygons == 16u);
      BOOST_TEST(orientability(d) == (twisted ? "false" : "true"));
      BOOST_TEST(d.components[0].orientable == !twisted);
      if (twisted) {
        // The gluing of the last rung to the first reverses it: triangles 0 and 15 both walk
        // 0 -> 1, the only edge whose two triangles disagree.
        BOOST_TEST(edges_text(d.inconsistently_oriented_edges.first) == "(0,1)");
        BOOST_TEST(d.non_orientable_components.count == 1u);
        check_only_problems(d, {"same_direction", "non_orientable"});
      } else {
        check_only_problems(d, {});
      }
      check_agrees_with_soup_check(points, triangles, d);
    }
  }
}

BOOST_AUTO_TEST_CASE(diagnosis_of_edges_walked_in_the_same_direction)
{
  const Polygons polygons = {{0, 1, 2}, {1, 2, 3}};
  const auto d = SMA::diagnose_polygon_soup(six_points, polygons);
  BOOST_TEST(d.inconsistently_oriented_edges.count == 1u);
  BOOST_TEST(edges_text(d.inconsistently_oriented_edges.first) == "(1,2)");
  BOOST_TEST(d.is_manifold());
  BOOST_TEST(orientability(d) == "true"); // flipping face 1 repairs it
  BOOST_TEST(d.edges == 5u);
  BOOST_TEST(edges_text(d.boundary_edges.first) == "(0,1) (0,2) (1,3) (2,3)");
  // points 4 and 5 are named by no polygon
  BOOST_TEST(d.isolated_points.first == Indices({4, 5}), boost::test_tools::per_element());
  check_only_problems(d, {"same_direction", "isolated"});
  check_agrees_with_soup_check(six_points, polygons, d);
}

BOOST_AUTO_TEST_CASE(diagnosis_of_a_book_of_three_triangles)
{
  const Polygons polygons = {{0, 1, 2}, {1, 0, 4}, {0, 1, 5}, {2, 1, 3}};
  const auto d = SMA::diagnose_polygon_soup(six_points, polygons);
  BOOST_TEST(d.non_manifold_edges.count == 1u);
  BOOST_TEST(edges_text(d.non_manifold_edges.first) == "(0,1)");
  // Across the manifold edges only, the corners at 0 and at 1 form three fans each.
  BOOST_TEST(d.non_manifold_vertices.first == Indices({0, 1}), boost::test_tools::per_element());
  BOOST_TEST(!d.is_manifold());
  BOOST_TEST(orientability(d) == "null");
  BOOST_REQUIRE(d.components.size() == 1u); // joined through the edge (0, 1)
  BOOST_TEST(d.components[0].polygons == 4u);
  BOOST_TEST(d.edges == 9u);
  BOOST_TEST(d.boundary_edges.count == 7u); // all but (0, 1) and (1, 2)
  BOOST_TEST(d.euler_characteristic() == 6 - 9 + 4);
  check_only_problems(d, {"nm_edge", "nm_vertex"});
  check_agrees_with_soup_check(six_points, polygons, d);
}

BOOST_AUTO_TEST_CASE(diagnosis_of_a_bowtie)
{
  // Two triangles that share point 0 only, plus a third glued to the first along (1, 2).
  const Polygons polygons = {{0, 1, 2}, {0, 4, 5}, {2, 1, 3}};
  const auto d = SMA::diagnose_polygon_soup(six_points, polygons);
  BOOST_TEST(d.non_manifold_vertices.first == Indices({0}), boost::test_tools::per_element());
  BOOST_TEST(d.non_manifold_edges.count == 0u);
  BOOST_TEST(!d.is_manifold());
  BOOST_TEST(orientability(d) == "null");
  BOOST_REQUIRE(d.components.size() == 2u); // a vertex does not join components
  BOOST_TEST(d.components[0].first_polygon == 0u);
  BOOST_TEST(d.components[0].polygons == 2u);
  BOOST_TEST(d.components[1].first_polygon == 1u);
  BOOST_TEST(d.components[1].polygons == 1u);
  check_only_problems(d, {"nm_vertex"});
  check_agrees_with_soup_check(six_points, polygons, d);
}

BOOST_AUTO_TEST_CASE(diagnosis_of_degenerate_and_duplicate_polygons)
{
  const std::vector<Point> points = {Point(0, 0, 0), Point(1, 1, 1), Point(2, 2, 2), Point(3, 3, 3),
                                     Point(1, 0, 0), Point(0.5, 1e-300, 0), Point(0, 0, 0)};
  const Polygons polygons = {
      {0, 1, 2},     // collinear
      {0, 4, 5},     // a sliver, exactly not degenerate
      {0, 1, 2, 3},  // four corners on one line
      {0, 6, 4},     // two corners at one position
      {5, 4, 0},     // the points of polygon 1 again
      {4, 0, 5},     // and again
  };
  const auto d = SMA::diagnose_polygon_soup(points, polygons);
  BOOST_TEST(d.degenerate_polygons.first == Indices({0, 2, 3}), boost::test_tools::per_element());
  BOOST_TEST(d.duplicate_polygons.first == Indices({4, 5}), boost::test_tools::per_element());
  // the exact answer on the sliver, checked with the exact kernel
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  BOOST_TEST(!CGAL::collinear(EK::Point_3(0, 0, 0), EK::Point_3(1, 0, 0), EK::Point_3(0.5, 1e-300, 0)));
}

BOOST_AUTO_TEST_CASE(diagnosis_of_invalid_polygons_and_points)
{
  std::vector<Point> points = six_points;
  points[3] = Point(std::nan(""), 0, 0);
  const Polygons polygons = {{0, 1, 2}, {0, 1}, {0, 1, 9}, {2, 1, 0, 1}, {2, 1, 3}, {}};
  const auto d = SMA::diagnose_polygon_soup(points, polygons);
  BOOST_TEST(d.short_polygons.first == Indices({1, 5}), boost::test_tools::per_element());
  BOOST_TEST(d.out_of_range_indices.first == Indices({2}), boost::test_tools::per_element());
  BOOST_TEST(d.repeated_vertices.first == Indices({3}), boost::test_tools::per_element());
  BOOST_TEST(d.non_finite_points.first == Indices({3}), boost::test_tools::per_element());
  BOOST_TEST(d.isolated_points.first == Indices({4, 5}), boost::test_tools::per_element());
  // Only polygons 0 and 4 are valid: two triangles glued along (1, 2), oppositely walked.
  BOOST_TEST(d.valid_polygons == 2u);
  BOOST_TEST(d.used_points == 4u);
  BOOST_TEST(d.edges == 5u);
  BOOST_TEST(d.inconsistently_oriented_edges.count == 0u);
  BOOST_TEST(d.degenerate_polygons.count == 0u); // polygon 4 has a NaN point: not tested
  BOOST_TEST(!d.is_manifold());
  check_only_problems(d, {"short", "out_of_range", "repeated", "non_finite", "isolated"});
  check_agrees_with_soup_check(points, polygons, d);

  // Counts are complete; lists stop at max_listed.
  std::vector<Point> many(20, Point(0, 0, 0));
  const auto lone = SMA::diagnose_polygon_soup(many, Polygons{{0, 1, 2}}, 4);
  BOOST_TEST(lone.isolated_points.count == 17u);
  BOOST_TEST(lone.isolated_points.first == Indices({3, 4, 5, 6}), boost::test_tools::per_element());

  const auto empty = SMA::diagnose_polygon_soup(std::vector<Point>(), Polygons());
  BOOST_TEST(empty.components.empty());
  BOOST_TEST(empty.euler_characteristic() == 0);
}

BOOST_AUTO_TEST_CASE(diagnosis_of_valid_meshes_finds_no_problem)
{
  const Known_topology meshes[] = {{"cow.off", 1, 0, 0}, {"mech-holes-shark.off", 1, 0, 4},
                                   {"knot2.off", 2, 1, 0}};
  for (const auto& known : meshes) {
    BOOST_TEST_CONTEXT(known.file)
    {
      std::vector<Point> points;
      Polygons polygons;
      BOOST_REQUIRE(CGAL::IO::read_polygon_soup(sma_test::data_path(known.file), points, polygons));
      const auto d = SMA::diagnose_polygon_soup(points, polygons);
      check_only_problems(d, {});
      BOOST_TEST(orientability(d) == "true");
      BOOST_TEST(d.components.size() == known.components);
      BOOST_TEST((d.boundary_edges.count == 0) == (known.boundaries == 0));
      // χ = Σ (2 − 2g − b) over the components
      BOOST_TEST(d.euler_characteristic() ==
                 long(known.components) * (2 - 2 * known.genus_per_component) - long(known.boundaries));
      const Soup_invariants independent = soup_invariants(points.size(), polygons);
      BOOST_TEST(d.euler_characteristic() == independent.euler_characteristic);
      BOOST_TEST(d.used_points == points.size());
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
