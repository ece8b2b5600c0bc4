// Tests of remeshing.h (thesis Section 5.2): regular and adaptive remeshing through the
// parameterization, seams stitched, bad parameters refused.
#include <boost/test/unit_test.hpp>

#include "test_data.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/remeshing.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(remeshing)

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Result = SMA::Remeshing_result<K>;

namespace {

/// V_0 + E_0 (2^r - 1) + F_0 (2^r - 1)(2^r - 2) / 2 for a fan of F_0 triangles per chart, one chart.
std::size_t regular_vertex_count(std::size_t fan_triangles, int r)
{
  const std::size_t n = std::size_t(1) << r, v0 = fan_triangles + 1, e0 = 2 * fan_triangles;
  return v0 + e0 * (n - 1) + fan_triangles * (n - 1) * (n - 2) / 2;
}

/// Every edge has two faces or is a border edge, and the border edges form exactly `boundaries`
/// cycles: a T-vertex would open a slit (an extra boundary or a border edge inside).
void check_conforming(const Result& r, std::size_t boundaries, long genus)
{
  const SMA::Mesh_quality q = SMA::mesh_quality(r.mesh);
  BOOST_TEST(q.faces == r.face_uv.size());
  BOOST_TEST(q.boundaries == boundaries);
  BOOST_TEST(q.genus == genus);
  BOOST_TEST(r.flipped_domain_triangles == 0u);
  for (auto e : r.mesh.edges()) {
    std::size_t sides = 0;
    for (auto h : {r.mesh.halfedge(e), r.mesh.opposite(r.mesh.halfedge(e))})
      sides += r.mesh.is_border(h) ? 0 : 1;
    BOOST_TEST((sides == 2 || r.mesh.is_border(e)));
  }
  for (auto p : r.mesh.points())
    BOOST_TEST((std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())));
}

/// For every vertex of the input (a disk vertex of the parameterization), the distance to the
/// plane of each remesh face whose domain triangle contains its UV (brute force over the faces,
/// exact containment): the largest of them.
double largest_sample_error(const Result& r)
{
  const bool atlas = r.charts == SMA::Remeshing_charts::atlas;
  const Mesh& disks = atlas ? r.atlas.disks : r.parameterization.disks;
  const std::vector<K::Point_2>& disk_uv = atlas ? r.atlas.disk_uv : r.parameterization.disk_uv;
  double largest = 0;
  for (auto v : disks.vertices()) {
    const K::Point_2& q = disk_uv[std::size_t(v)];
    for (std::size_t f = 0; f < r.face_uv.size(); ++f) {
      const auto& t = r.face_uv[f];
      if (CGAL::orientation(t[0], t[1], q) == CGAL::RIGHT_TURN || CGAL::orientation(t[1], t[2], q) == CGAL::RIGHT_TURN ||
          CGAL::orientation(t[2], t[0], q) == CGAL::RIGHT_TURN)
        continue;
      const auto& fv = r.face_vertices[f];
      const K::Plane_3 plane(r.mesh.point(Mesh::Vertex_index(Mesh::size_type(fv[0]))),
                             r.mesh.point(Mesh::Vertex_index(Mesh::size_type(fv[1]))),
                             r.mesh.point(Mesh::Vertex_index(Mesh::size_type(fv[2]))));
      largest = std::max(largest, std::sqrt(CGAL::squared_distance(plane, disks.point(v))));
    }
  }
  return largest;
}

/// Every vertex of the remesh lies on the input surface (an AABB tree, not the parameterization):
/// its distance to `input`, relative to the bounding-box diagonal, is rounding only.
void check_on_surface(const Mesh& input, const Result& r)
{
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
  Tree tree(faces(input).first, faces(input).second, input);
  const auto b = CGAL::Polygon_mesh_processing::bbox(input);
  const double diagonal = std::hypot(b.xmax() - b.xmin(), b.ymax() - b.ymin(), b.zmax() - b.zmin());
  double farthest = 0;
  for (auto p : r.mesh.points())
    farthest = std::max(farthest, std::sqrt(tree.squared_distance(p)));
  BOOST_TEST(farthest <= 1e-12 * diagonal);
}

Mesh bumpy_disk()
{
  Mesh m;
  SMA::make_disk(m, 10);
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    m.point(v) = K::Point_3(p.x(), p.y(), 0.4 * std::exp(-8 * ((p.x() - 0.3) * (p.x() - 0.3) + p.y() * p.y())));
  }
  return m;
}

/// The vertices of a remesh on the borders between charts, found from the charts of their faces
/// (independently of the remesh's own count), and those of them with valence 6.
struct Border_census
{
  std::size_t vertices = 0, regular = 0;
};

Border_census chart_border_census(const Result& r)
{
  Border_census census;
  for (auto v : r.mesh.vertices()) {
    std::set<std::size_t> charts;
    for (auto f : r.mesh.faces_around_target(r.mesh.halfedge(v)))
      if (f != Mesh::null_face())
        charts.insert(r.face_chart[std::size_t(f)]);
    if (charts.size() < 2)
      continue;
    ++census.vertices;
    if (r.mesh.degree(v) == 6)
      ++census.regular;
  }
  return census;
}

/// The remesh of an atlas: watertight with the input's boundaries and genus (check_conforming),
/// χ kept, every vertex on the input, one chart per patch with faces, the border samples shared
/// (one vertex each, counted independently) and, for a regular remesh, mostly of valence 6.
void check_atlas_remesh(const Mesh& input, const Result& r, bool regular)
{
  const auto summary = SMA::topology_summary(input);
  BOOST_TEST((r.charts == SMA::Remeshing_charts::atlas));
  check_conforming(r, summary.boundaries.size(), summary.genus);
  check_on_surface(input, r);
  const SMA::Mesh_quality q = SMA::mesh_quality(r.mesh);
  BOOST_TEST(long(q.vertices + q.faces) - long(r.mesh.number_of_edges()) == summary.euler_characteristic);
  if (summary.boundaries.empty())
    BOOST_TEST(q.border_edges == 0u); // no border vertex duplicated: no slit along a chart border
  BOOST_TEST(std::set<std::size_t>(r.face_chart.begin(), r.face_chart.end()).size() == r.atlas.charts.size());
  const Border_census census = chart_border_census(r);
  BOOST_TEST(census.vertices == r.chart_border_vertices);
  BOOST_TEST(census.vertices > 0u);
  if (regular)
    BOOST_TEST(4 * census.regular >= 3 * census.vertices, census.regular << " of " << census.vertices);
}

template <class F>
void check_refused(F f, SMA::Error_kind kind, const std::string& words)
{
  try {
    f();
    BOOST_ERROR("no exception; expected: " + words);
  } catch (const SMA::Invalid_input& e) {
    BOOST_TEST((e.kind() == kind), e.what());
    BOOST_TEST(std::string(e.what()).find(words) != std::string::npos, e.what());
  }
}

template <class F>
void check_bad_parameter(F f, const std::string& words)
{
  try {
    f();
    BOOST_ERROR("no exception; expected: " + words);
  } catch (const SMA::Invalid_input& e) {
    BOOST_TEST((e.kind() == SMA::Error_kind::bad_parameter));
    BOOST_TEST(std::string(e.what()).find(words) != std::string::npos, e.what());
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(regular_remesh_of_a_planar_disk_is_planar_and_regular)
{
  Mesh disk;
  SMA::make_disk(disk, 8);
  const Mesh copy = disk;
  for (int r = 1; r <= 4; ++r) {
    const Result result = SMA::regular_remesh(disk, r);
    BOOST_TEST(result.base_faces == 6u); // the square's four corners and two more: a regular centre
    BOOST_TEST(result.mesh.number_of_vertices() == regular_vertex_count(result.base_faces, r));
    BOOST_TEST(result.mesh.number_of_faces() == result.base_faces << (2 * r));
    BOOST_TEST(result.levels == r);
    check_conforming(result, 1, 0);
    const SMA::Mesh_quality q = SMA::mesh_quality(result.mesh);
    BOOST_TEST(q.regular_interior_vertices() == q.vertices - q.border_edges); // valence 6 inside
    BOOST_TEST(q.interior_valences.size() == 1u);
    const K::Point_3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    for (auto p : result.mesh.points())
      BOOST_TEST((CGAL::orientation(a, b, c, p) == CGAL::COPLANAR)); // exact
    BOOST_TEST(result.max_error == 0);
  }
  BOOST_TEST(disk.number_of_vertices() == copy.number_of_vertices());
  for (auto v : disk.vertices())
    BOOST_TEST((disk.point(v) == copy.point(v))); // the input is not modified
}

BOOST_AUTO_TEST_CASE(adaptive_remesh_error_is_below_epsilon_at_every_sample)
{
  const Mesh bump = bumpy_disk();
  for (double epsilon : {0.02, 0.005}) {
    const Result adaptive = SMA::adaptive_remesh(bump, epsilon);
    BOOST_TEST(adaptive.converged);
    BOOST_TEST(adaptive.max_error <= epsilon);
    BOOST_TEST(largest_sample_error(adaptive) <= epsilon * (1 + 1e-9));
    check_conforming(adaptive, 1, 0);
    // adaptive: fewer vertices than the regular remesh of the same depth
    const Result regular = SMA::regular_remesh(bump, adaptive.levels);
    BOOST_TEST(adaptive.mesh.number_of_vertices() < regular.mesh.number_of_vertices());
    BOOST_TEST(regular.max_error > 0);
  }
  // a planar disk needs no refinement beyond S^1
  Mesh flat;
  SMA::make_disk(flat, 6);
  const Result plane = SMA::adaptive_remesh(flat, 1e-9);
  BOOST_TEST(plane.levels == 1);
  BOOST_TEST(plane.converged);
}

BOOST_AUTO_TEST_CASE(closed_surfaces_are_stitched_along_their_seams)
{
  Mesh torus, two_holes;
  SMA::make_torus(torus, 16);
  SMA::make_genus_surface(two_holes, 2, 8);
  for (const Mesh* m : {&torus, &two_holes}) {
    const long genus = SMA::topology_summary(*m).genus;
    const Result regular = SMA::regular_remesh(*m, 3);
    check_conforming(regular, 0, genus);
    check_on_surface(*m, regular);
    const SMA::Mesh_quality q = SMA::mesh_quality(regular.mesh);
    BOOST_TEST(q.border_edges == 0u); // closed, watertight
    BOOST_TEST(long(q.vertices) - long(q.border_edges) >= 0);
    BOOST_TEST(long(q.vertices + q.faces) - long(regular.mesh.number_of_edges()) == 2 - 2 * genus);
    // far more regular vertices than others: the seams have valence 6 inside a side
    BOOST_TEST(q.regular_interior_vertices() > 3 * (q.vertices - q.regular_interior_vertices()));
    const Result adaptive = SMA::adaptive_remesh(*m, 0.01);
    check_conforming(adaptive, 0, genus);
    BOOST_TEST(largest_sample_error(adaptive) <= 0.01 * (1 + 1e-9));
  }
}

BOOST_AUTO_TEST_CASE(a_closed_genus_0_surface_is_refused_with_one_chart_per_component)
{
  Mesh sphere;
  SMA::make_sphere(sphere, 4);
  SMA::Remeshing_options options;
  options.charts = SMA::Remeshing_charts::components;
  try {
    SMA::regular_remesh(sphere, 2, options);
    BOOST_ERROR("no exception");
  } catch (const SMA::Invalid_input& e) {
    BOOST_TEST((e.kind() == SMA::Error_kind::wrong_topology));
    BOOST_TEST(std::string(e.what()).find("atlas") != std::string::npos, e.what());
  }
}

BOOST_AUTO_TEST_CASE(bad_parameters_are_refused)
{
  Mesh disk;
  SMA::make_disk(disk, 4);
  check_bad_parameter([&] { SMA::regular_remesh(disk, 0); }, "must be in [1, 12]");
  check_bad_parameter([&] { SMA::regular_remesh(disk, 13); }, "must be in [1, 12]");
  check_bad_parameter([&] { SMA::regular_remesh(disk, 12); }, "budget");
  for (double epsilon : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    check_bad_parameter([&] { SMA::adaptive_remesh(disk, epsilon); }, "finite positive");
  SMA::Remeshing_options options;
  options.max_depth = 0;
  check_bad_parameter([&] { SMA::adaptive_remesh(disk, 0.1, options); }, "[1, 16]");
  options.max_depth = 4;
  options.max_faces = 0;
  check_bad_parameter([&] { SMA::regular_remesh(disk, 2, options); }, "[1, 50000000]");
  // a small budget stops the adaptive refinement, which says so
  options.max_faces = 100;
  const Result stopped = SMA::adaptive_remesh(bumpy_disk(), 1e-6, options);
  BOOST_TEST(!stopped.converged);
  BOOST_TEST(stopped.mesh.number_of_faces() <= 100u);
}

BOOST_AUTO_TEST_CASE(cgal_meshes_are_remeshed)
{
  for (const char* name : {"mushroom.off", "lion-head.off"}) {
    Mesh m;
    SMA::IO::read_surface_mesh(sma_test::data_path(name), m);
    const auto summary = SMA::topology_summary(m);
    const Result regular = SMA::regular_remesh(m, 3);
    check_conforming(regular, summary.boundaries.size(), summary.genus);
    check_on_surface(m, regular);
    const Result adaptive = SMA::adaptive_remesh(m, 0.002 * std::sqrt(CGAL::to_double(
                                                     CGAL::squared_distance(m.point(*m.vertices().begin()),
                                                                            m.point(*std::prev(m.vertices().end()))))));
    check_conforming(adaptive, summary.boundaries.size(), summary.genus);
    BOOST_TEST(adaptive.nearest_located <= adaptive.mesh.number_of_vertices() / 100, name);
  }
}

BOOST_AUTO_TEST_CASE(atlas_remesh_of_a_closed_genus_2_surface_is_watertight)
{
  Mesh two_holes;
  SMA::make_genus_surface(two_holes, 2, 8);
  const auto segmentation = SMA::segment_into_zero_genus_patches(two_holes);
  BOOST_TEST(segmentation.patch_kind.size() >= 2u);
  const auto patches = CGAL::make_property_map(segmentation.face_patch);
  const Result regular = SMA::regular_remesh_atlas(segmentation.mesh, patches, 2);
  BOOST_TEST(regular.atlas.charts.size() == segmentation.patch_kind.size());
  check_atlas_remesh(two_holes, regular, true);
  // adaptive: a border edge split on one side is split on the other (no slit), E <= epsilon
  const Result adaptive = SMA::adaptive_remesh_atlas(segmentation.mesh, patches, 0.01);
  check_atlas_remesh(two_holes, adaptive, false);
  BOOST_TEST(adaptive.converged);
  BOOST_TEST(largest_sample_error(adaptive) <= 0.01 * (1 + 1e-9));
  // the option runs the segmentation itself: the same charts
  SMA::Remeshing_options options;
  options.charts = SMA::Remeshing_charts::atlas;
  const Result through_option = SMA::regular_remesh(two_holes, 2, options);
  BOOST_TEST(through_option.mesh.number_of_vertices() == regular.mesh.number_of_vertices());
  BOOST_TEST(through_option.segmentation.face_patch == segmentation.face_patch);
}

BOOST_AUTO_TEST_CASE(closed_genus_0_surfaces_are_remeshed_through_an_atlas)
{
  Mesh sphere;
  SMA::make_sphere(sphere, 4);
  const Result regular = SMA::regular_remesh(sphere, 3); // the default charts: an atlas
  check_atlas_remesh(sphere, regular, true);
  BOOST_TEST(regular.atlas.charts.size() >= 2u);
  const Result adaptive = SMA::adaptive_remesh(sphere, 0.01);
  check_atlas_remesh(sphere, adaptive, false);
  BOOST_TEST(largest_sample_error(adaptive) <= 0.01 * (1 + 1e-9));
  Mesh cow;
  SMA::IO::read_surface_mesh(sma_test::data_path("cow.off"), cow);
  check_atlas_remesh(cow, SMA::regular_remesh(cow, 2), true);
}

BOOST_AUTO_TEST_CASE(a_cgal_mesh_with_a_boundary_is_remeshed_through_its_atlas)
{
  Mesh mushroom;
  SMA::IO::read_surface_mesh(sma_test::data_path("mushroom.off"), mushroom);
  SMA::Remeshing_options options;
  options.charts = SMA::Remeshing_charts::atlas;
  const Result regular = SMA::regular_remesh(mushroom, 2, options);
  BOOST_TEST(regular.atlas.charts.size() >= 2u);
  check_atlas_remesh(mushroom, regular, true); // one boundary: a duplicated vertex would add one
}

BOOST_AUTO_TEST_CASE(bad_atlas_input_is_refused)
{
  Mesh torus, disk;
  SMA::make_torus(torus, 8);
  SMA::make_disk(disk, 4);
  const std::vector<std::size_t> one_patch(torus.number_of_faces(), 0);
  check_refused([&] { SMA::regular_remesh_atlas(torus, CGAL::make_property_map(one_patch), 2); },
                SMA::Error_kind::wrong_topology, "genus 1");
  const std::vector<std::size_t> unused(disk.number_of_faces(), 1);
  check_refused([&] { SMA::regular_remesh_atlas(disk, CGAL::make_property_map(unused), 2); },
                SMA::Error_kind::bad_parameter, "no face has patch id 0");
  const std::vector<std::size_t> whole(disk.number_of_faces(), 0);
  const auto patches = CGAL::make_property_map(whole);
  check_bad_parameter([&] { SMA::regular_remesh_atlas(disk, patches, 0); }, "must be in [1, 12]");
  check_bad_parameter([&] { SMA::adaptive_remesh_atlas(disk, patches, -1.0); }, "finite positive");
  // one patch, a disk: the atlas remesh of a disk is its regular remesh on the circle
  const Result one = SMA::regular_remesh_atlas(disk, patches, 2);
  check_conforming(one, 1, 0);
  BOOST_TEST(one.chart_border_vertices == 0u);
}

BOOST_AUTO_TEST_SUITE_END()
