#include <boost/test/unit_test.hpp>

#include "data_mesh.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/domain_field.h>
#include <CGAL/Surface_mesh_analysis/isocontours.h>
#include <CGAL/Surface_mesh_analysis/scalar_fields.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <limits>
#include <vector>

BOOST_AUTO_TEST_SUITE(domain_field)

namespace SMA = CGAL::Surface_mesh_analysis;

namespace domain_field_test {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Analysis = SMA::Domain_field_analysis<Mesh>;

/// f = <p, d> per vertex index, computed here.
std::vector<double> height(const Mesh& m, double dx, double dy, double dz)
{
  std::vector<double> f(m.number_of_vertices());
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    f[std::size_t(v)] = dx * p.x() + dy * p.y() + dz * p.z();
  }
  return f;
}

std::vector<double> harmonic(const Mesh& m)
{
  auto map = get(CGAL::dynamic_vertex_property_t<double>(), m);
  SMA::harmonic_field_between_far_vertices(m, map);
  std::vector<double> f(m.number_of_vertices());
  for (auto v : m.vertices())
    f[std::size_t(v)] = get(map, v);
  return f;
}

/// The critical points of f on the surface by brute force over the mesh, independently of the
/// library: a vertex is below another when (f, index) is smaller; the alternations of its link
/// are the faces around it whose two other corners lie on different sides (no ordering of the
/// link needed); the doubled index sum weighs boundary vertices 1 and the others 2.
SMA::Critical_point_counts brute_force_counts(const Mesh& m, const std::vector<double>& f)
{
  const auto below = [&](Mesh::Vertex_index a, Mesh::Vertex_index b) {
    return f[std::size_t(a)] < f[std::size_t(b)] ||
           (f[std::size_t(a)] == f[std::size_t(b)] && std::size_t(a) < std::size_t(b));
  };
  SMA::Critical_point_counts counts;
  for (auto v : m.vertices()) {
    int changes = 0, lower = 0, upper = 0;
    for (auto h : CGAL::halfedges_around_target(m.halfedge(v), m)) {
      if (m.is_border(h))
        continue;
      const auto a = m.source(h), b = m.target(m.next(h));
      changes += below(a, v) != below(b, v);
    }
    for (auto w : CGAL::vertices_around_target(m.halfedge(v), m))
      (below(w, v) ? lower : upper) += 1;
    const bool border = m.is_border(v);
    const long weight = border ? 1 : 2;
    if (changes == (border ? 1 : 2))
      continue;
    if (changes == 0) {
      BOOST_REQUIRE(lower == 0 || upper == 0);
      (lower == 0 ? counts.minima : counts.maxima) += 1;
      counts.doubled_index_sum += weight;
    } else {
      const std::size_t multiplicity = std::size_t(border ? changes - 1 : changes / 2 - 1);
      counts.saddles += 1;
      counts.saddle_multiplicity += multiplicity;
      counts.doubled_index_sum -= weight * long(multiplicity);
    }
  }
  return counts;
}

long chi(const Mesh& m)
{
  return long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces());
}

/// The invariants every analysis must have: domain = surface = brute force, the Morse relations,
/// critical points consistent with the counts, copies on the domain.
void check_analysis(const Mesh& m, const std::vector<double>& f, const Analysis& a)
{
  const auto brute = brute_force_counts(m, f);
  BOOST_CHECK_EQUAL(a.domain_counts.minima, brute.minima);
  BOOST_CHECK_EQUAL(a.domain_counts.maxima, brute.maxima);
  BOOST_CHECK_EQUAL(a.domain_counts.saddles, brute.saddles);
  BOOST_CHECK_EQUAL(a.domain_counts.saddle_multiplicity, brute.saddle_multiplicity);
  BOOST_CHECK_EQUAL(a.domain_counts.doubled_index_sum, brute.doubled_index_sum);
  BOOST_CHECK(a.surface_counts.same_counts(brute));
  BOOST_CHECK_EQUAL(a.mismatched_vertices, 0u);
  BOOST_CHECK_EQUAL(a.euler_characteristic, chi(m));
  BOOST_CHECK_EQUAL(brute.doubled_index_sum, 2 * chi(m)); // the Morse relation, independently
  BOOST_CHECK(a.morse_relation_holds);
  BOOST_CHECK(a.unglued_morse_relation_holds);
  // the domain is one disk per component, and cutting creates critical points, never removes them
  BOOST_CHECK_EQUAL(a.domain.disks, a.domain.components);
  BOOST_CHECK_EQUAL(a.domain.euler_characteristic, long(a.domain.components));
  BOOST_CHECK_GE(a.unglued_counts.minima + a.unglued_counts.maxima + a.unglued_counts.saddles,
                 a.domain_counts.minima + a.domain_counts.maxima + a.domain_counts.saddles);
  // the split by location adds up; every critical point has its copies on the domain
  std::size_t seam = 0, interior = 0;
  for (const auto& p : a.critical_points) {
    BOOST_CHECK(!p.copies.empty());
    for (std::size_t c : p.copies) {
      BOOST_CHECK(a.domain.vertex[c] == p.vertex);
      BOOST_CHECK_EQUAL(a.domain.value[c], f[std::size_t(p.vertex)]);
    }
    seam += p.location == SMA::Domain_location::seam;
    interior += p.location == SMA::Domain_location::interior;
    if (p.location == SMA::Domain_location::interior)
      BOOST_CHECK_EQUAL(p.copies.size(), 1u);
  }
  BOOST_CHECK_EQUAL(a.seam_counts.minima + a.seam_counts.maxima + a.seam_counts.saddles, seam);
  BOOST_CHECK_EQUAL(a.interior_counts.minima + a.interior_counts.maxima + a.interior_counts.saddles, interior);
  BOOST_CHECK_EQUAL(a.domain_counts.saddles,
                    a.interior_counts.saddles + a.seam_counts.saddles + a.border_counts.saddles);
  BOOST_CHECK_EQUAL(a.critical_points.size(),
                    a.domain_counts.minima + a.domain_counts.maxima + a.domain_counts.saddles);
  // copies: every face of the input is a triangle of the domain; UVs finite
  BOOST_CHECK_EQUAL(a.domain.triangles.size(), m.number_of_faces());
  BOOST_CHECK_GE(a.domain.uv.size(), m.number_of_vertices());
  for (const auto& p : a.domain.uv)
    BOOST_CHECK(std::isfinite(p[0]) && std::isfinite(p[1]));
}

Analysis analyze(const Mesh& m, const std::vector<double>& f, int levels = 8)
{
  SMA::Domain_field_options options;
  options.level_count = levels;
  const auto a = SMA::analyze_field_on_domain(m, f, options);
  BOOST_CHECK(a.parameterized);
  check_analysis(m, f, a);
  return a;
}

Mesh read(const std::string& name) { return sma_test::read_data_mesh<Mesh>(name); }

} // namespace domain_field_test

using namespace domain_field_test;

BOOST_AUTO_TEST_CASE(torus_height_has_one_minimum_one_maximum_two_saddles)
{
  Mesh m;
  SMA::make_torus(m, 16);
  const auto f = height(m, 1, 0.31, 0.17);
  const auto a = analyze(m, f);
  BOOST_CHECK_EQUAL(a.genus, 1);
  BOOST_CHECK_EQUAL(a.domain_counts.minima, 1u);
  BOOST_CHECK_EQUAL(a.domain_counts.maxima, 1u);
  BOOST_CHECK_EQUAL(a.domain_counts.saddles, 2u);
  BOOST_CHECK_EQUAL(a.domain_counts.saddle_multiplicity, 2u);
  BOOST_CHECK(a.bijective);
  // the cut of a torus: two loops through one vertex; the domain's border is the seam only
  BOOST_CHECK(!a.domain.seam_edges.empty());
  BOOST_CHECK(a.domain.border_edges.empty());
  // the two points of the cut's base vertex: four copies; somewhere a seam copy
  BOOST_CHECK_GT(a.domain.uv.size(), m.number_of_vertices());
}

BOOST_AUTO_TEST_CASE(sphere_and_genus_surfaces)
{
  Mesh sphere;
  SMA::make_sphere(sphere, 6);
  const auto s = analyze(sphere, height(sphere, 0.2, 0.3, 1));
  BOOST_CHECK_EQUAL(s.domain_counts.minima, 1u);
  BOOST_CHECK_EQUAL(s.domain_counts.maxima, 1u);
  BOOST_CHECK_EQUAL(s.domain_counts.saddles, 0u);
  for (int genus : {2, 3}) {
    Mesh m;
    SMA::make_genus_surface(m, genus, 10);
    const auto a = analyze(m, height(m, 1, 0.05, 0.02));
    BOOST_CHECK_EQUAL(a.genus, genus);
    BOOST_CHECK_EQUAL(long(a.domain_counts.minima + a.domain_counts.maxima) -
                          long(a.domain_counts.saddle_multiplicity),
                      2 - 2 * genus);
    analyze(m, harmonic(m));
  }
}

BOOST_AUTO_TEST_CASE(bordered_surfaces_follow_the_boundary_rule)
{
  Mesh disk;
  SMA::make_disk(disk, 8);
  const auto d = analyze(disk, height(disk, 1, 0.3, 0));
  // the linear field on a flat disk: no interior critical point, a minimum and a maximum on
  // the boundary (each counting one half)
  BOOST_CHECK_EQUAL(d.interior_counts.minima + d.interior_counts.maxima + d.interior_counts.saddles, 0u);
  BOOST_CHECK_EQUAL(d.domain_counts.minima, 1u);
  BOOST_CHECK_EQUAL(d.domain_counts.maxima, 1u);
  BOOST_CHECK_EQUAL(d.domain_counts.saddles, 0u);
  BOOST_CHECK(d.domain.seam_edges.empty());
  Mesh holes;
  SMA::make_genus_surface_with_holes(holes, 2, 2, 10);
  analyze(holes, height(holes, 1, 0.2, 0.1));
  analyze(holes, harmonic(holes));
  Mesh torus_holes;
  SMA::make_torus_with_holes(torus_holes, 3);
  analyze(torus_holes, height(torus_holes, 0.1, 1, 0.3));
}

BOOST_AUTO_TEST_CASE(cgal_meshes)
{
  for (const char* name : {"eight.off", "mushroom.off", "elephant.off"}) {
    BOOST_TEST_MESSAGE(name);
    const Mesh m = read(name);
    analyze(m, harmonic(m), 4);
    analyze(m, height(m, 0.3, 1, 0.2), 4);
  }
}

BOOST_AUTO_TEST_CASE(ties_follow_the_vertex_order)
{
  Mesh m;
  SMA::make_torus(m, 12);
  // a plateau: f = max(0, x) is constant on half the torus; and f rounded to a few values
  auto plateau = height(m, 1, 0, 0);
  for (double& x : plateau)
    x = std::max(0.0, x);
  analyze(m, plateau);
  auto steps = height(m, 1, 0.4, 0.2);
  for (double& x : steps)
    x = std::round(3 * x);
  analyze(m, steps);
  Mesh g;
  SMA::make_genus_surface(g, 2, 8);
  auto rounded = height(g, 1, 0, 0);
  for (double& x : rounded)
    x = std::round(2 * x);
  analyze(g, rounded);
}

BOOST_AUTO_TEST_CASE(given_uvs_and_seams)
{
  Mesh m;
  SMA::make_genus_surface(m, 2, 8);
  const auto f = height(m, 1, 0.1, 0.05);
  auto uv = m.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:test_uv").first;
  auto seam = m.add_property_map<Mesh::Edge_index, bool>("e:test_seam", false).first;
  auto seam_v = m.add_property_map<Mesh::Vertex_index, bool>("v:test_seam", false).first;
  SMA::parameterize_surface(m, uv, seam, seam_v);
  const auto given = SMA::analyze_field_on_domain(m, f, uv, seam);
  BOOST_CHECK(!given.parameterized);
  check_analysis(m, f, given);
  const auto computed = SMA::analyze_field_on_domain(m, f);
  BOOST_CHECK(given.domain_counts.same_counts(computed.domain_counts));
  BOOST_CHECK_EQUAL(given.domain.uv.size(), computed.domain.uv.size());
  // a property map as the field gives the same answer as the vector
  auto fmap = m.add_property_map<Mesh::Vertex_index, double>("v:test_f", 0).first;
  for (auto v : m.vertices())
    fmap[v] = f[std::size_t(v)];
  const auto by_map = SMA::analyze_field_on_domain(m, fmap, uv, seam);
  BOOST_CHECK_EQUAL(by_map.critical_points.size(), given.critical_points.size());
  // a seam less: the copies of its vertices get two UVs between seams: refused
  for (auto e : m.edges())
    if (seam[e]) {
      seam[e] = false;
      break;
    }
  BOOST_CHECK_THROW(SMA::analyze_field_on_domain(m, f, uv, seam), SMA::Invalid_input);
  // an infinite UV
  auto h0 = *m.halfedges().begin();
  if (m.is_border(h0))
    h0 = m.opposite(h0);
  SMA::parameterize_surface(m, uv, seam, seam_v);
  uv[h0] = K::Point_2(std::numeric_limits<double>::infinity(), 0);
  try {
    SMA::analyze_field_on_domain(m, f, uv, seam);
    BOOST_ERROR("an infinite UV was accepted");
  } catch (const SMA::Invalid_input& e) {
    BOOST_CHECK(e.kind() == SMA::Error_kind::bad_parameter);
  }
}

BOOST_AUTO_TEST_CASE(contours_on_a_disk_match_the_inserted_contours)
{
  // mushroom.off is a disk: no seam, so each contour on the domain is a contour on the surface
  const Mesh m = read("mushroom.off");
  const auto f = harmonic(m);
  SMA::Domain_field_options options;
  options.level_count = 7;
  const auto a = SMA::analyze_field_on_domain(m, f, options);
  BOOST_REQUIRE_EQUAL(a.contours.size(), 7u);
  Mesh copy = m;
  auto field = copy.add_property_map<Mesh::Vertex_index, double>("v:test_contour_f", 0).first;
  for (auto v : copy.vertices())
    field[v] = f[std::size_t(v)];
  std::vector<double> levels;
  for (const auto& c : a.contours)
    levels.push_back(c.value);
  const auto inserted = SMA::insert_isocontours(copy, field, levels);
  for (std::size_t k = 0; k < levels.size(); ++k) {
    BOOST_CHECK_GT(a.contours[k].value, a.min_value);
    BOOST_CHECK_LT(a.contours[k].value, a.max_value);
    BOOST_CHECK_EQUAL(a.contours[k].polylines.size(), inserted.contours[k].curves.size());
    std::size_t closed = 0, inserted_closed = 0;
    for (const auto& p : a.contours[k].polylines)
      closed += p.closed;
    for (const auto& c : inserted.contours[k].curves)
      inserted_closed += c.closed;
    BOOST_CHECK_EQUAL(closed, inserted_closed);
  }
  // on a torus the contours stop at the seams: arcs, ends on the domain's border, in pairs
  Mesh torus;
  SMA::make_torus(torus, 12);
  const auto t = SMA::analyze_field_on_domain(torus, height(torus, 1, 0.3, 0.1));
  BOOST_REQUIRE_EQUAL(t.contours.size(), 16u);
  for (const auto& c : t.contours) {
    BOOST_CHECK(!c.polylines.empty());
    for (const auto& p : c.polylines)
      for (const auto& q : p.points)
        BOOST_CHECK(q[0] >= 0 && q[0] <= 1 && q[1] >= 0 && q[1] <= 1);
  }
  // a level at a vertex value is allowed (the vertex counts as above)
  options.levels = {f[0], f[1] == f[0] ? f[2] : f[1]};
  const auto at_vertices = SMA::analyze_field_on_domain(m, f, options);
  BOOST_CHECK_EQUAL(at_vertices.contours.size(), 2u);
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_and_the_input_is_unchanged)
{
  Mesh m;
  SMA::make_torus(m, 8);
  const Mesh before = m;
  auto f = height(m, 1, 0.2, 0.1);
  const auto f_before = f;
  const auto kind_of = [&](auto&& call) {
    try {
      call();
    } catch (const SMA::Invalid_input& e) {
      return e.kind();
    }
    return SMA::Error_kind::unreadable_file; // not thrown: fails the checks below
  };
  auto nan_field = f;
  nan_field[3] = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK(kind_of([&] { SMA::analyze_field_on_domain(m, nan_field); }) == SMA::Error_kind::bad_parameter);
  auto inf_field = f;
  inf_field[0] = std::numeric_limits<double>::infinity();
  BOOST_CHECK(kind_of([&] { SMA::analyze_field_on_domain(m, inf_field); }) == SMA::Error_kind::bad_parameter);
  const std::vector<double> constant(m.number_of_vertices(), 2.5);
  BOOST_CHECK(kind_of([&] { SMA::analyze_field_on_domain(m, constant); }) == SMA::Error_kind::bad_parameter);
  const std::vector<double> short_field(m.number_of_vertices() - 1, 1.0);
  BOOST_CHECK(kind_of([&] { SMA::analyze_field_on_domain(m, short_field); }) == SMA::Error_kind::bad_parameter);
  SMA::Domain_field_options options;
  options.level_count = -1;
  BOOST_CHECK(kind_of([&] { SMA::analyze_field_on_domain(m, f, options); }) == SMA::Error_kind::bad_parameter);
  options.level_count = 4;
  options.levels = {0.1, 0.1};
  BOOST_CHECK(kind_of([&] { SMA::analyze_field_on_domain(m, f, options); }) == SMA::Error_kind::bad_parameter);
  options.levels = {std::numeric_limits<double>::quiet_NaN()};
  BOOST_CHECK(kind_of([&] { SMA::analyze_field_on_domain(m, f, options); }) == SMA::Error_kind::bad_parameter);
  options.levels.clear();
  options.parameterization.cut.method = SMA::Cut_method::reeb_meridians;
  BOOST_CHECK(kind_of([&] { SMA::analyze_field_on_domain(m, f, options); }) == SMA::Error_kind::bad_parameter);
  Mesh empty;
  BOOST_CHECK(kind_of([&] { SMA::analyze_field_on_domain(empty, std::vector<double>()); }) ==
              SMA::Error_kind::empty_mesh);
  // a successful run leaves the mesh and the field as they were
  SMA::analyze_field_on_domain(m, f);
  BOOST_CHECK(f == f_before);
  BOOST_REQUIRE_EQUAL(m.number_of_vertices(), before.number_of_vertices());
  BOOST_CHECK_EQUAL(m.number_of_faces(), before.number_of_faces());
  for (auto v : m.vertices())
    BOOST_CHECK(m.point(v) == before.point(v));
  for (auto h : m.halfedges())
    BOOST_CHECK(m.target(h) == before.target(h) && m.next(h) == before.next(h));
}

BOOST_AUTO_TEST_SUITE_END()
