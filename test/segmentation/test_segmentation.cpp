// Tests of segmentation.h (thesis Section 4.6): every segmentation is checked by an independent
// computation from the face sets (each face in one patch, each patch edge-connected, its χ and
// its boundary cycles counted here, every boundary a simple cycle, kinds, face origins by area),
// and known answers derived from the methods: a sphere with a height field gives two cones,
// the bodies of a torus or a genus-2 surface account for the saddles of the PL Reeb graph.

#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/segmentation.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include "../common/test_data.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <vector>

BOOST_AUTO_TEST_SUITE(segmentation)

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Segmentation = SMA::Zero_genus_segmentation<K>;

namespace {

struct Counts
{
  std::size_t cones = 0, cylinders = 0, bodies = 0;
  long sum_b_minus_2 = 0; // Σ over bodies of (b − 2)
};

std::size_t find(std::vector<std::size_t>& p, std::size_t x)
{
  while (p[x] != x)
    x = p[x] = p[p[x]];
  return x;
}

/// The invariants, computed here from the face sets only.
Counts check_invariants(const Mesh& input, const Segmentation& s)
{
  const Mesh& m = s.mesh;
  const std::size_t P = s.patch_kind.size();
  BOOST_REQUIRE_EQUAL(s.face_patch.size(), m.number_of_faces());
  BOOST_REQUIRE_EQUAL(s.face_origin.size(), m.number_of_faces());
  BOOST_REQUIRE_EQUAL(s.patch_boundaries.size(), P);
  BOOST_REQUIRE(P >= 1);
  std::vector<std::size_t> faces_of(P, 0);
  for (std::size_t p : s.face_patch) {
    BOOST_REQUIRE(p < P);
    ++faces_of[p];
  }
  for (std::size_t p = 0; p < P; ++p)
    BOOST_CHECK_MESSAGE(faces_of[p] > 0, "patch " << p << " is empty");
  const auto patch = [&](Mesh::Halfedge_index h) {
    return m.is_border(h) ? std::size_t(-1) : s.face_patch[std::size_t(m.face(h))];
  };
  // connected: union-find across edges inside a patch
  std::vector<std::size_t> uf(m.number_of_faces());
  std::iota(uf.begin(), uf.end(), 0);
  for (auto e : m.edges()) {
    const auto h = m.halfedge(e);
    if (!m.is_border(e) && patch(h) == patch(m.opposite(h)))
      uf[find(uf, std::size_t(m.face(h)))] = find(uf, std::size_t(m.face(m.opposite(h))));
  }
  std::vector<std::set<std::size_t>> roots(P);
  for (auto f : m.faces())
    roots[s.face_patch[std::size_t(f)]].insert(find(uf, std::size_t(f)));
  // χ = V − E + F per patch, and boundary edges per patch
  std::vector<std::set<std::size_t>> verts(P), edges(P);
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> bedges(P);
  for (auto f : m.faces()) {
    const std::size_t p = s.face_patch[std::size_t(f)];
    for (auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      verts[p].insert(std::size_t(m.target(h)));
      edges[p].insert(std::size_t(m.edge(h)));
      if (patch(m.opposite(h)) != p)
        bedges[p].push_back({std::size_t(m.source(h)), std::size_t(m.target(h))});
    }
  }
  Counts c;
  for (std::size_t p = 0; p < P; ++p) {
    BOOST_CHECK_MESSAGE(roots[p].size() == 1, "patch " << p << " has " << roots[p].size() << " components");
    const long chi = long(verts[p].size()) - long(edges[p].size()) + long(faces_of[p]);
    // simple cycles: every boundary vertex has one outgoing and one incoming boundary edge
    std::map<std::size_t, int> out, in;
    std::map<std::size_t, std::size_t> parent;
    for (const auto& be : bedges[p]) {
      ++out[be.first];
      ++in[be.second];
      parent.emplace(be.first, be.first);
      parent.emplace(be.second, be.second);
    }
    for (const auto& o : out)
      BOOST_CHECK_MESSAGE(o.second == 1 && in[o.first] == 1, "patch " << p << " pinches at vertex " << o.first);
    const auto root = [&](std::size_t x) {
      while (parent[x] != x)
        x = parent[x] = parent[parent[x]];
      return x;
    };
    for (const auto& be : bedges[p])
      parent[root(be.first)] = root(be.second);
    std::size_t cycles = 0;
    for (const auto& q : parent)
      cycles += root(q.first) == q.first;
    BOOST_CHECK_EQUAL(cycles, s.patch_boundaries[p]);
    BOOST_CHECK_MESSAGE(cycles >= 1, "patch " << p << " is closed");
    BOOST_CHECK_MESSAGE(chi == 2 - long(cycles), "patch " << p << ": chi " << chi << ", " << cycles << " boundaries");
    const SMA::Patch_kind expected =
        cycles == 1 ? SMA::Patch_kind::cone : cycles == 2 ? SMA::Patch_kind::cylinder : SMA::Patch_kind::body;
    BOOST_CHECK(s.patch_kind[p] == expected);
    if (cycles == 1)
      ++c.cones;
    else if (cycles == 2)
      ++c.cylinders;
    else {
      ++c.bodies;
      c.sum_b_minus_2 += long(cycles) - 2;
    }
  }
  // face origins: the refined faces of an input face cover its area
  std::vector<double> area(input.number_of_faces(), 0.0);
  for (auto f : m.faces()) {
    BOOST_REQUIRE(s.face_origin[std::size_t(f)] < input.number_of_faces());
    area[s.face_origin[std::size_t(f)]] += CGAL::Polygon_mesh_processing::face_area(f, m);
  }
  double worst = 0;
  for (auto f : input.faces()) {
    const double a = CGAL::Polygon_mesh_processing::face_area(f, input);
    worst = (std::max)(worst, std::abs(area[std::size_t(f)] - a) / a);
  }
  BOOST_CHECK_SMALL(worst, 1e-6);
  return c;
}

Mesh read_data_mesh(const std::string& name)
{
  Mesh m;
  std::ifstream in(sma_test::data_path(name));
  BOOST_REQUIRE_MESSAGE(in && CGAL::IO::read_OFF(in, m), "cannot read " << name);
  return m;
}

SMA::Segmentation_options height(std::array<double, 3> d)
{
  SMA::Segmentation_options o;
  o.field = SMA::Segmentation_field::height;
  o.direction = d;
  return o;
}

/// Saddles of the PL Reeb graph of the height field (an independent count of the field's saddles).
std::size_t pl_saddles(const Mesh& m, std::array<double, 3> d, std::size_t& extrema)
{
  Mesh copy = m;
  auto f = copy.add_property_map<Mesh::Vertex_index, double>("v:h", 0).first;
  SMA::height_field(copy, K::Vector_3(d[0], d[1], d[2]), f);
  const auto g = SMA::pl_reeb_graph(copy, f);
  extrema = g.count(SMA::Reeb_node_kind::minimum) + g.count(SMA::Reeb_node_kind::maximum);
  std::size_t saddles = 0;
  for (std::size_t i = 0; i < g.nodes.size(); ++i)
    if (g.nodes[i].kind == SMA::Reeb_node_kind::saddle)
      saddles += g.degree(i) - 2; // a monkey saddle of multiplicity k has degree k + 2
  return saddles;
}

} // namespace

BOOST_AUTO_TEST_CASE(sphere_height_two_cones)
{
  // the height field on a sphere has one minimum, one maximum and no saddle: the extended Reeb
  // graph is one arc between two terminal regions, whose regular regions the two cones share
  Mesh m;
  SMA::make_sphere(m, 8);
  const auto s = SMA::segment_into_zero_genus_patches(m, height({0.1, 0.2, 1}));
  const Counts c = check_invariants(m, s);
  BOOST_CHECK_EQUAL(c.cones, 2u);
  BOOST_CHECK_EQUAL(c.cylinders, 0u);
  BOOST_CHECK_EQUAL(c.bodies, 0u);
  BOOST_CHECK_EQUAL(s.zero_genus_splits, 0u);
  BOOST_CHECK_GT(s.mesh.number_of_faces(), m.number_of_faces()); // the contours were inserted
}

BOOST_AUTO_TEST_CASE(torus_and_genus_two_bodies_match_saddles)
{
  // a closed surface cut into 0-genus patches along closed curves: χ = Σ (2 − b_i) = cones −
  // Σ_bodies (b − 2). With the Reeb method, cones are the extrema and Σ_bodies (b − 2) the
  // saddles, counted here by the PL Reeb graph of the same field.
  Mesh torus;
  SMA::make_torus(torus, 16);
  const std::array<double, 3> d{1, 0.15, 0.1}; // across the axis: two saddles
  std::size_t extrema = 0;
  const std::size_t saddles = pl_saddles(torus, d, extrema);
  BOOST_CHECK_EQUAL(saddles, 2u);
  const auto s = SMA::segment_into_zero_genus_patches(torus, height(d));
  Counts c = check_invariants(torus, s);
  BOOST_CHECK_EQUAL(c.cones, extrema);
  BOOST_CHECK_EQUAL(c.sum_b_minus_2, long(saddles));
  BOOST_CHECK_EQUAL(c.bodies, 2u); // the saddles at x = ±0.6 are several slices apart
  BOOST_CHECK_EQUAL(long(c.cones) - c.sum_b_minus_2, 0);   // χ(torus)

  Mesh g2;
  SMA::make_genus_surface(g2, 2, 10);
  const std::array<double, 3> d2{1, 0.2, 0.1};
  const std::size_t saddles2 = pl_saddles(g2, d2, extrema);
  const auto s2 = SMA::segment_into_zero_genus_patches(g2, height(d2));
  c = check_invariants(g2, s2);
  BOOST_CHECK_EQUAL(c.cones, extrema);
  BOOST_CHECK_EQUAL(c.sum_b_minus_2, long(saddles2));
  BOOST_CHECK_EQUAL(long(c.cones) - c.sum_b_minus_2, -2); // χ(genus 2)
  BOOST_CHECK_GE(c.bodies, 1u);
}

BOOST_AUTO_TEST_CASE(sphere_with_holes_harmonic)
{
  Mesh m;
  SMA::make_sphere_with_holes(m, 3, 8);
  const auto s = SMA::segment_into_zero_genus_patches(m); // harmonic between far vertices
  check_invariants(m, s);
  // every border cycle of the input lies in the boundary of the patches: the patches' boundary
  // count is at least the number of holes
  std::size_t total = 0;
  for (std::size_t b : s.patch_boundaries)
    total += b;
  BOOST_CHECK_GE(total, 3u);
  BOOST_CHECK_GE(s.patch_kind.size(), 2u);
}

BOOST_AUTO_TEST_CASE(closed_mesh_as_one_patch_is_split)
{
  for (int genus = 0; genus <= 1; ++genus) {
    Mesh m;
    if (genus == 0)
      SMA::make_sphere(m, 6);
    else
      SMA::make_torus(m, 12);
    auto one = m.add_property_map<Mesh::Face_index, int>("f:one", 7).first;
    const auto s = SMA::make_zero_genus(m, one);
    check_invariants(m, s);
    BOOST_CHECK_GE(s.patch_kind.size(), 2u);
    BOOST_CHECK_GE(s.zero_genus_splits, 1u);
  }
}

BOOST_AUTO_TEST_CASE(disk_kept_and_pinch_repaired)
{
  // a sphere split into two halves by a plane through vertices is already 0-genus: kept as is
  Mesh m;
  SMA::make_sphere(m, 6);
  auto half = m.add_property_map<Mesh::Face_index, int>("f:half", 0).first;
  for (auto f : m.faces()) {
    double z = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      z += m.point(v).z();
    half[f] = z > 0 ? 1 : 0;
  }
  auto s = SMA::make_zero_genus(m, half);
  Counts c = check_invariants(m, s);
  BOOST_CHECK_EQUAL(c.cones, 2u);
  BOOST_CHECK_EQUAL(s.mesh.number_of_faces(), m.number_of_faces());
  // a patch made of two opposite faces of a vertex's star (and a ring touching them) pinches
  // at that vertex: faces around v alternate between patches 0 and 1
  auto alt = m.add_property_map<Mesh::Face_index, int>("f:alt", 0).first;
  const auto v = *m.vertices().begin();
  int k = 0;
  for (auto h : CGAL::halfedges_around_target(m.halfedge(v), m))
    alt[m.face(h)] = (k++ % 2) ? 1 : 0;
  s = SMA::make_zero_genus(m, alt);
  check_invariants(m, s);
  BOOST_CHECK_GE(s.pinch_repairs, 1u);
}

BOOST_AUTO_TEST_CASE(bubble_methods)
{
  Mesh m;
  SMA::make_torus(m, 12);
  SMA::Segmentation_options o;
  o.method = SMA::Segmentation_method::persistence;
  o.radii = {0.1, 0.3, 0.6};
  const auto s = SMA::segment_into_zero_genus_patches(m, o);
  Counts c = check_invariants(m, s);
  BOOST_CHECK_EQUAL(long(c.cones) - c.sum_b_minus_2, 0); // χ of the torus, whatever the cuts
  o.method = SMA::Segmentation_method::curvature;
  o.curvature_scale = 1;
  o.curvature_epsilon = 0.2;
  const auto s2 = SMA::segment_into_zero_genus_patches(m, o);
  c = check_invariants(m, s2);
}

BOOST_AUTO_TEST_CASE(plumber_method_on_a_body_with_three_arms)
{
  // Plumber finds each arm as a tube ending in a cap (test_plumber): caps are disks, tubes
  // annuli, the body a sphere with three holes, so nothing is left to split.
  Mesh m;
  SMA::make_body_with_arms(m, {0.1, 0.15, 0.2}, 1.2, 12);
  SMA::Segmentation_options o;
  o.method = SMA::Segmentation_method::plumber;
  o.radii = {0.15, 0.25, 0.35, 0.45};
  const auto s = SMA::segment_into_zero_genus_patches(m, o);
  const Counts c = check_invariants(m, s);
  BOOST_CHECK_EQUAL(c.cones, 3u);
  BOOST_CHECK_EQUAL(c.cylinders, 3u);
  BOOST_CHECK_EQUAL(c.bodies, 1u);
  BOOST_CHECK_EQUAL(s.zero_genus_splits, 0u);
  o.radii = {0.45, 0.25};
  BOOST_CHECK_THROW(SMA::segment_into_zero_genus_patches(m, o), SMA::Invalid_input);
}

BOOST_AUTO_TEST_CASE(adaptive_refinement)
{
  // a hemisphere is not isometric to a disk: its stretch is above 1, so a threshold of 1 is
  // never met and every round cuts; a huge threshold is met by the Reeb segmentation itself
  Mesh m;
  SMA::make_sphere(m, 8);
  SMA::Segmentation_options o = height({0.1, 0.2, 1});
  o.method = SMA::Segmentation_method::adaptive;
  o.adaptive_threshold = 1e9;
  auto s = SMA::segment_into_zero_genus_patches(m, o);
  check_invariants(m, s);
  BOOST_CHECK_EQUAL(s.refinements, 0u);
  BOOST_CHECK(s.threshold_met);
  BOOST_CHECK_EQUAL(s.patch_kind.size(), 2u);
  o.adaptive_threshold = 1;
  o.max_refinements = 2;
  s = SMA::segment_into_zero_genus_patches(m, o);
  Counts c = check_invariants(m, s);
  BOOST_CHECK(!s.threshold_met);
  BOOST_CHECK_GE(s.refinements, 2u);
  BOOST_CHECK_GE(s.patch_kind.size(), 4u);
  BOOST_CHECK_EQUAL(long(c.cones) - c.sum_b_minus_2, 2); // χ of the sphere
  // L∞ stretch and the curvature criterion on a torus
  Mesh torus;
  SMA::make_torus(torus, 12);
  o = height({1, 0.15, 0.1});
  o.method = SMA::Segmentation_method::adaptive;
  o.adaptive_criterion = SMA::Adaptive_criterion::stretch_Linf;
  o.adaptive_threshold = 3;
  o.max_refinements = 3;
  s = SMA::segment_into_zero_genus_patches(torus, o);
  c = check_invariants(torus, s);
  BOOST_CHECK_EQUAL(long(c.cones) - c.sum_b_minus_2, 0);
  o.adaptive_criterion = SMA::Adaptive_criterion::curvature;
  o.radii = {0.05, 0.1};
  o.adaptive_threshold = 0.01;
  s = SMA::segment_into_zero_genus_patches(torus, o);
  c = check_invariants(torus, s);
  BOOST_CHECK_EQUAL(long(c.cones) - c.sum_b_minus_2, 0);
  BOOST_CHECK_GE(s.refinements, 1u);
  o.adaptive_threshold = 0;
  BOOST_CHECK_THROW(SMA::segment_into_zero_genus_patches(torus, o), SMA::Invalid_input);
}

BOOST_AUTO_TEST_CASE(real_meshes_of_table_4_1)
{
  for (const char* name : {"elephant.off", "cow.off", "homer.off", "eight.off"}) {
    const Mesh m = read_data_mesh(name);
    const auto s = SMA::segment_into_zero_genus_patches(m);
    const Counts c = check_invariants(m, s);
    const long chi = long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces());
    BOOST_TEST_MESSAGE(name << ": " << s.patch_kind.size() << " patches, " << c.cones << " cones, " << c.cylinders
                            << " cylinders, " << c.bodies << " bodies");
    BOOST_CHECK_EQUAL(long(c.cones) - c.sum_b_minus_2, chi); // closed meshes: χ = Σ (2 − b)
    BOOST_CHECK_GE(c.cones, 2u);
    BOOST_CHECK_LE(s.patch_kind.size(), 200u);
  }
}

BOOST_AUTO_TEST_CASE(bad_input)
{
  const auto kind_of = [](auto&& f) {
    try {
      f();
    } catch (const SMA::Invalid_input& e) {
      return e.kind();
    }
    return SMA::Error_kind::unreadable_file; // "nothing thrown"
  };
  Mesh empty;
  BOOST_CHECK(kind_of([&] { SMA::segment_into_zero_genus_patches(empty); }) == SMA::Error_kind::empty_mesh);
  // two triangles sharing one vertex only: a non-manifold vertex
  Mesh bow;
  const auto o = bow.add_vertex(K::Point_3(0, 0, 0));
  const auto a = bow.add_vertex(K::Point_3(1, 0, 0)), b = bow.add_vertex(K::Point_3(0, 1, 0));
  const auto c = bow.add_vertex(K::Point_3(-1, 0, 0)), d = bow.add_vertex(K::Point_3(0, -1, 0));
  bow.add_face(o, a, b);
  bow.add_face(o, c, d);
  BOOST_CHECK(kind_of([&] { SMA::segment_into_zero_genus_patches(bow); }) == SMA::Error_kind::non_manifold_vertex);
  Mesh flat;
  flat.add_face(flat.add_vertex(K::Point_3(0, 0, 0)), flat.add_vertex(K::Point_3(1, 0, 0)),
                flat.add_vertex(K::Point_3(2, 0, 0)));
  BOOST_CHECK(kind_of([&] { SMA::segment_into_zero_genus_patches(flat); }) == SMA::Error_kind::degenerate_face);
  Mesh m;
  SMA::make_sphere(m, 3);
  SMA::Segmentation_options bad;
  bad.level_count = 0;
  BOOST_CHECK(kind_of([&] { SMA::segment_into_zero_genus_patches(m, bad); }) == SMA::Error_kind::bad_parameter);
  bad = SMA::Segmentation_options();
  bad.field = SMA::Segmentation_field::values;
  bad.values = {1, 2, 3};
  BOOST_CHECK(kind_of([&] { SMA::segment_into_zero_genus_patches(m, bad); }) == SMA::Error_kind::bad_parameter);
  bad = SMA::Segmentation_options();
  bad.method = SMA::Segmentation_method::persistence;
  bad.radii = {0.3, 0.2};
  BOOST_CHECK(kind_of([&] { SMA::segment_into_zero_genus_patches(m, bad); }) == SMA::Error_kind::bad_parameter);
  bad.radii = {0.2, 0.3};
  bad.persistence_threshold = 0.4;
  BOOST_CHECK(kind_of([&] { SMA::segment_into_zero_genus_patches(m, bad); }) == SMA::Error_kind::bad_parameter);
  bad = height({0, 0, 0});
  BOOST_CHECK(kind_of([&] { SMA::segment_into_zero_genus_patches(m, bad); }) == SMA::Error_kind::bad_parameter);
  // the input is not modified
  const std::size_t faces = m.number_of_faces();
  SMA::segment_into_zero_genus_patches(m);
  BOOST_CHECK_EQUAL(m.number_of_faces(), faces);
}

BOOST_AUTO_TEST_SUITE_END()
