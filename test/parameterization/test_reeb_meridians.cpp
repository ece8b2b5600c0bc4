// Reeb-meridian handle cuts (internal/cut_graph/reeb_meridians.h, thesis Section 4.9.1): on
// generated surfaces of genus 1..4, tori with holes and CGAL's eight, knot1, femur and elephant, with a
// harmonic and a height field and both choices of level, every meridian is a simple closed cycle
// of the returned mesh, disjoint from the others, at a level strictly between vertex values;
// cutting the mesh along them (with cut_mesh.h, independently of the header's own test) leaves one
// component of genus g - m with b + 2m boundaries; closed surfaces get all g meridians. CGAL's
// Surface_mesh_topology shows independently that every meridian is non-contractible. Fields with
// ties and plateaus give valid meridians or an honest shortfall; bad input throws Invalid_input.

#include <boost/test/unit_test.hpp>

#include "test_data.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/internal/cut_graph/reeb_meridians.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/cut_mesh.h>
#include <CGAL/Surface_mesh_analysis/scalar_fields.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Curves_on_surface_topology.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/Path_on_surface.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(reeb_meridians)

namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
namespace CG = CGAL::Surface_mesh_analysis::internal::cut_graph;
namespace P = CGAL::Surface_mesh_analysis::internal::parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Exact_kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using CG::Meridian_level;

const Meridian_level both_levels[] = {Meridian_level::shortest_contour, Meridian_level::middle_node};

const char* name_of(Meridian_level l)
{
  return l == Meridian_level::shortest_contour ? "shortest" : "middle";
}

/// The field by vertex index, computed on a copy so that the input mesh keeps no property map.
template <class M>
std::vector<double> harmonic_values(const M& m)
{
  M copy = m;
  auto f = copy.template add_property_map<typename M::Vertex_index, double>("v:h", 0).first;
  SMA::harmonic_field_between_far_vertices(copy, f);
  std::vector<double> values(m.number_of_vertices());
  for (auto v : copy.vertices())
    values[std::size_t(v)] = f[v];
  return values;
}

template <class M>
std::vector<double> height_values(const M& m, const std::array<double, 3>& d = {{0.31, 0.17, 1.0}})
{
  std::vector<double> values(m.number_of_vertices());
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    values[std::size_t(v)] = CGAL::to_double(p.x()) * d[0] + CGAL::to_double(p.y()) * d[1] +
                             CGAL::to_double(p.z()) * d[2];
  }
  return values;
}

template <class M>
double triangle_area(const M& m, typename M::Face_index f)
{
  const auto h = m.halfedge(f);
  return std::sqrt(CGAL::to_double(CGAL::squared_area(m.point(m.source(h)), m.point(m.target(h)),
                                                      m.point(m.target(m.next(h))))));
}

/// Everything the result must satisfy, checked without the header's own code: the meridians are
/// simple closed disjoint cycles at levels strictly between input values; the mesh is the input
/// refined (same topology, origins consistent, no degenerate element); cutting it along the
/// meridians with cut_mesh.h gives one component of genus g - m with b + 2m boundaries.
template <class K>
void check_result(const CGAL::Surface_mesh<typename K::Point_3>& input, const std::vector<double>& field,
                  const CG::Meridian_cuts<K>& r, const std::string& name)
{
  using M = CGAL::Surface_mesh<typename K::Point_3>;
  BOOST_TEST_CONTEXT(name)
  {
    const auto in = SMA::topology_summary(input);
    const long g = in.genus;
    const std::size_t b = in.boundaries.size(), m = r.meridians.size();
    const M& mesh = r.mesh;
    BOOST_TEST_REQUIRE(r.vertex_origin.size() == mesh.number_of_vertices());
    BOOST_TEST_REQUIRE(r.face_origin.size() == mesh.number_of_faces());
    BOOST_TEST_REQUIRE(r.field.size() == mesh.number_of_vertices());
    BOOST_TEST(long(m) <= g);
    BOOST_TEST(r.arcs_examined >= m);

    // the refined mesh: same topology, no zero-length edge, no zero-area face
    const auto out = SMA::topology_summary(mesh);
    BOOST_TEST(out.genus == g);
    BOOST_TEST(out.boundaries.size() == b);
    BOOST_TEST(out.components.size() == 1u);
    BOOST_TEST(out.degenerate_faces.empty());
    std::size_t zero_edges = 0;
    for (auto e : mesh.edges())
      zero_edges += mesh.point(mesh.source(mesh.halfedge(e))) == mesh.point(mesh.target(mesh.halfedge(e)));
    BOOST_TEST(zero_edges == 0u);

    // origins: input vertices keep point and value; new vertices are inserted ones; the faces of
    // each input face tile it (areas add up)
    std::vector<double> input_values(field.begin(), field.end());
    std::sort(input_values.begin(), input_values.end());
    std::size_t bad_vertices = 0, inserted = 0;
    for (auto v : mesh.vertices()) {
      const std::size_t o = r.vertex_origin[std::size_t(v)];
      if (o == std::size_t(-1)) {
        ++inserted;
        bad_vertices += std::binary_search(input_values.begin(), input_values.end(), r.field[std::size_t(v)]);
        continue;
      }
      bad_vertices += o >= input.number_of_vertices() ||
                      !(mesh.point(v) == input.point(typename M::Vertex_index(std::uint32_t(o)))) ||
                      r.field[std::size_t(v)] != field[o];
    }
    BOOST_TEST(bad_vertices == 0u);
    BOOST_TEST(mesh.number_of_vertices() == input.number_of_vertices() + inserted);
    std::vector<double> area(input.number_of_faces(), 0.0);
    std::size_t bad_faces = 0;
    for (auto f : mesh.faces()) {
      const std::size_t o = r.face_origin[std::size_t(f)];
      if (o >= input.number_of_faces()) {
        ++bad_faces;
        continue;
      }
      area[o] += triangle_area(mesh, f);
    }
    for (auto f : input.faces()) {
      const double a = triangle_area(input, f);
      bad_faces += std::abs(area[std::size_t(f)] - a) > 1e-9 * a + 1e-300;
    }
    BOOST_TEST(bad_faces == 0u);

    // each meridian: a simple closed cycle of interior edges at its level, made of inserted
    // vertices only; the meridians are pairwise disjoint
    std::vector<int> owner(mesh.number_of_vertices(), -1);
    for (std::size_t i = 0; i < m; ++i) {
      const auto& mer = r.meridians[i];
      BOOST_TEST_CONTEXT("meridian " << i)
      {
        BOOST_TEST_REQUIRE(mer.halfedges.size() >= 3u);
        BOOST_TEST(!std::binary_search(input_values.begin(), input_values.end(), mer.level));
        BOOST_TEST(input_values.front() < mer.level);
        BOOST_TEST(mer.level < input_values.back());
        double length = 0;
        std::size_t breaks = 0, off_level = 0, shared = 0, border = 0;
        for (std::size_t k = 0; k < mer.halfedges.size(); ++k) {
          const auto h = mer.halfedges[k], next = mer.halfedges[(k + 1) % mer.halfedges.size()];
          breaks += mesh.target(h) != mesh.source(next);
          border += mesh.is_border(mesh.edge(h));
          const auto v = mesh.source(h);
          off_level += r.field[std::size_t(v)] != mer.level || r.vertex_origin[std::size_t(v)] != std::size_t(-1);
          shared += owner[std::size_t(v)] != -1; // seen before: in this meridian or another
          owner[std::size_t(v)] = int(i);
          length += std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)))));
        }
        BOOST_TEST(breaks == 0u);
        BOOST_TEST(off_level == 0u);
        BOOST_TEST(shared == 0u);
        BOOST_TEST(border == 0u);
        BOOST_TEST(length > 0.0);
        BOOST_TEST(std::abs(length - mer.length) <= 1e-9 * length);
      }
    }

    // the postcondition, with the cut of the parameterization (cut_mesh.h) and topology.h
    P::Refined_mesh<K> refined;
    refined.mesh = mesh;
    refined.init_properties();
    for (const auto& mer : r.meridians)
      for (auto h : mer.halfedges)
        refined.seam[refined.mesh.edge(h)] = true;
    const auto cut = P::cut_refined_mesh(refined);
    const auto c = SMA::topology_summary(cut.mesh);
    BOOST_TEST(c.components.size() == 1u);
    BOOST_TEST(c.genus == g - long(m));
    BOOST_TEST(c.boundaries.size() == b + 2 * m);
  }
}

/// Runs both choices of level on `input` with `field`, checks the results, and returns the
/// meridian counts (shortest, middle).
template <class K = Kernel>
std::array<std::size_t, 2> run_both(const CGAL::Surface_mesh<typename K::Point_3>& input,
                                    const std::vector<double>& field, const std::string& name)
{
  const long g = SMA::genus(input);
  std::array<std::size_t, 2> counts{{0, 0}};
  std::array<std::vector<double>, 2> lengths;
  for (int i = 0; i < 2; ++i) {
    const auto r = CG::cut_handles_along_meridians<K>(input, field, both_levels[i], std::size_t(g));
    check_result<K>(input, field, r, name + " " + name_of(both_levels[i]));
    BOOST_TEST_MESSAGE(name << " " << name_of(both_levels[i]) << ": " << r.meridians.size() << " of " << g
                            << " meridians, " << r.arcs_examined << " arcs examined, "
                            << r.candidates_rejected << " candidates refused");
    counts[std::size_t(i)] = r.meridians.size();
    for (const auto& m : r.meridians)
      lengths[std::size_t(i)].push_back(m.length);
  }
  // the middle level is among the levels the shortest choice measures, on the same arcs when
  // both find the same number of meridians on a closed surface (no candidate is refused there)
  if (SMA::topology_summary(input).boundaries.empty() && counts[0] == counts[1])
    for (std::size_t k = 0; k < counts[0]; ++k)
      BOOST_TEST(lengths[0][k] <= lengths[1][k] * (1 + 1e-9), name << " meridian " << k);
  return counts;
}

/// Every meridian is non-contractible on the surface (CGAL's Surface_mesh_topology), while the
/// boundary of a face, as a control, is contractible.
void check_non_contractible(const CG::Meridian_cuts<Kernel>& r, const std::string& name)
{
  BOOST_TEST_CONTEXT(name)
  {
    CGAL::Surface_mesh_topology::Curves_on_surface_topology<Mesh> topology(r.mesh);
    for (std::size_t i = 0; i < r.meridians.size(); ++i) {
      CGAL::Surface_mesh_topology::Path_on_surface<Mesh> path(r.mesh);
      for (auto h : r.meridians[i].halfedges)
        path.push_back(h);
      BOOST_TEST(path.is_closed());
      BOOST_TEST(!topology.is_contractible(path), "meridian " << i);
    }
    CGAL::Surface_mesh_topology::Path_on_surface<Mesh> control(r.mesh);
    for (auto h : CGAL::halfedges_around_face(r.mesh.halfedge(*r.mesh.faces().begin()), r.mesh))
      control.push_back(h);
    BOOST_TEST(topology.is_contractible(control));
  }
}

/// An N x M grid on the torus of revolution: vertex (i, j), of index i M + j, at the angles
/// (2πi/N, 2πj/M); each grid square split in two. Its rows i and columns j are edge cycles.
Mesh grid_torus(int N, int M)
{
  Mesh torus;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < M; ++j) {
      const double u = 2 * CGAL_PI * i / N, w = 2 * CGAL_PI * j / M;
      torus.add_vertex(Kernel::Point_3((2 + std::cos(w)) * std::cos(u), (2 + std::cos(w)) * std::sin(u),
                                       std::sin(w)));
    }
  const auto vertex = [&](int i, int j) {
    return Mesh::Vertex_index(std::uint32_t(((i + N) % N) * M + (j + M) % M));
  };
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < M; ++j) {
      torus.add_face(vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1));
      torus.add_face(vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1));
    }
  return torus;
}

Mesh genus_surface(int g, int resolution = 12)
{
  Mesh m;
  SMA::make_genus_surface(m, g, resolution);
  return m;
}

Mesh read(const std::string& file)
{
  Mesh m;
  SMA::IO::read_surface_mesh(sma_test::data_path(file), m);
  return m;
}

/// The name of the kind of Invalid_input that `call()` throws; "none" when it throws none.
template <class Call>
std::string kind_of(Call&& call)
{
  try {
    call();
  } catch (const SMA::Invalid_input& e) {
    return SMA::to_string(e.kind());
  }
  return "none";
}

} // namespace

BOOST_AUTO_TEST_CASE(cut_topology_known_answers)
{
  // The acceptance test of a candidate, on a hand-made torus (see grid_torus()).
  const int N = 6, M = 5;
  const Mesh torus = grid_torus(N, M);
  const auto vertex = [&](int i, int j) {
    return Mesh::Vertex_index(std::uint32_t(((i + N) % N) * M + (j + M) % M));
  };
  BOOST_TEST_REQUIRE(SMA::genus(torus) == 1);
  using CG::reeb_meridians::cut_topology;
  const auto flag = [&](std::vector<char>& cut, Mesh::Vertex_index a, Mesh::Vertex_index b) {
    const auto h = torus.halfedge(a, b);
    BOOST_TEST_REQUIRE((h != Mesh::null_halfedge()));
    cut[std::size_t(torus.edge(h))] = 1;
  };
  const auto none = [&] { return std::vector<char>(torus.number_of_edges(), 0); };
  const auto meridian = [&](std::vector<char>& cut, int i) {
    for (int j = 0; j < M; ++j)
      flag(cut, vertex(i, j), vertex(i, j + 1));
  };
  const auto longitude = [&](std::vector<char>& cut, int j) {
    for (int i = 0; i < N; ++i)
      flag(cut, vertex(i, j), vertex(i + 1, j));
  };
  struct Expected { std::size_t components; long chi; std::size_t boundaries; long genus; };
  const auto expect = [&](const std::vector<char>& cut, Expected e, const char* what) {
    const auto t = cut_topology(torus, cut);
    BOOST_TEST(t.components == e.components, what);
    BOOST_TEST(t.euler_characteristic == e.chi, what);
    BOOST_TEST(t.boundaries == e.boundaries, what);
    BOOST_TEST(t.genus() == e.genus, what);
  };
  expect(none(), {1, 0, 0, 1}, "no cut");
  auto one = none();
  meridian(one, 0);
  expect(one, {1, 0, 2, 0}, "a meridian: an annulus");
  auto two = one;
  meridian(two, 3);
  expect(two, {2, 0, 4, 0}, "two meridians: two annuli");
  auto cross = one;
  longitude(cross, 0);
  expect(cross, {1, 1, 1, 0}, "a meridian and a longitude: a disk");
  auto edge = none();
  flag(edge, vertex(0, 0), vertex(1, 0));
  expect(edge, {1, -1, 1, 1}, "one edge: a slit");
  auto link = none();
  for (auto h : CGAL::halfedges_around_target(vertex(2, 2), torus))
    flag(link, torus.source(h), torus.target(torus.next(h)));
  expect(link, {2, 0, 2, 1}, "the link of a vertex: a disk and a holed torus");
}

BOOST_AUTO_TEST_CASE(generated_closed_surfaces_get_all_their_meridians)
{
  for (int g = 1; g <= 4; ++g) {
    const Mesh m = genus_surface(g);
    BOOST_TEST_REQUIRE(SMA::genus(m) == g);
    for (const auto& [field, label] : {std::make_pair(harmonic_values(m), "harmonic"),
                                       std::make_pair(height_values(m, {{1.0, 0.13, 0.07}}), "height x"),
                                       std::make_pair(height_values(m), "height z")}) {
      const std::string name = "genus " + std::to_string(g) + " " + label;
      const auto counts = run_both(m, field, name);
      BOOST_TEST(counts[0] == std::size_t(g), name);
      BOOST_TEST(counts[1] == std::size_t(g), name);
    }
  }
}

BOOST_AUTO_TEST_CASE(closed_surfaces_take_exactly_g_candidates)
{
  // On a closed surface a contour on a non-bridge arc never separates, and arcs that became
  // bridges are skipped: no candidate is refused. The height z on the plate has g + 1 parallel
  // arcs (one per rim of the plate): the last one is a bridge once g are cut.
  for (int g : {2, 3}) {
    const Mesh m = genus_surface(g);
    const auto r = CG::cut_handles_along_meridians<Kernel>(m, height_values(m), Meridian_level::middle_node,
                                                           std::size_t(g));
    BOOST_TEST(r.meridians.size() == std::size_t(g));
    BOOST_TEST(r.candidates_rejected == 0u);
  }
}

BOOST_AUTO_TEST_CASE(torus_with_holes)
{
  for (int holes : {1, 3}) {
    Mesh m;
    SMA::make_torus_with_holes(m, holes, 24);
    BOOST_TEST_REQUIRE(SMA::genus(m) == 1);
    for (const auto& [field, label] : {std::make_pair(harmonic_values(m), "harmonic"),
                                       std::make_pair(height_values(m), "height z"),
                                       std::make_pair(height_values(m, {{1.0, 0.2, 0.1}}), "height x")}) {
      const std::string name = "torus with " + std::to_string(holes) + " holes " + label;
      const auto counts = run_both(m, field, name);
      BOOST_TEST_MESSAGE(name << ": " << counts[0] << " / " << counts[1] << " meridians");
      BOOST_TEST(counts[0] == 1u, name);
      BOOST_TEST(counts[1] == 1u, name);
    }
  }
}

BOOST_AUTO_TEST_CASE(coarse_meshes)
{
  // Few vertices: arcs between adjacent critical vertices have no regular vertex, and the contours
  // of an arc are found through the stars of its nodes.
  for (const auto& [N, M] : {std::make_pair(3, 3), std::make_pair(4, 3), std::make_pair(6, 5)}) {
    const Mesh torus = grid_torus(N, M);
    for (const auto& [field, label] : {std::make_pair(harmonic_values(torus), "harmonic"),
                                       std::make_pair(height_values(torus), "height z"),
                                       std::make_pair(height_values(torus, {{1.0, 0.3, 0.2}}), "height x")}) {
      const std::string name = "grid torus " + std::to_string(N) + "x" + std::to_string(M) + " " + label;
      const auto counts = run_both(torus, field, name);
      BOOST_TEST(counts[0] == 1u, name);
      BOOST_TEST(counts[1] == 1u, name);
    }
  }
  for (int g : {2, 3}) {
    const Mesh m = genus_surface(g, 6);
    const std::string name = "coarse genus " + std::to_string(g);
    const auto counts = run_both(m, harmonic_values(m), name);
    BOOST_TEST(counts[0] == std::size_t(g), name);
    BOOST_TEST(counts[1] == std::size_t(g), name);
  }
}

BOOST_AUTO_TEST_CASE(genus_surfaces_with_holes)
{
  // genus 2 and 3 with k one-face holes spread over the surface (faces far apart in index order)
  for (int g : {2, 3})
    for (std::size_t holes : {1u, 4u}) {
      Mesh m = genus_surface(g);
      const std::size_t step = m.number_of_faces() / holes;
      for (std::size_t k = 0; k < holes; ++k)
        CGAL::Euler::remove_face(m.halfedge(Mesh::Face_index(std::uint32_t(k * step + step / 2))), m);
      m.collect_garbage();
      const auto summary = SMA::topology_summary(m);
      BOOST_TEST_REQUIRE(summary.genus == g);
      BOOST_TEST_REQUIRE(summary.boundaries.size() == holes);
      for (const auto& [field, label] : {std::make_pair(harmonic_values(m), "harmonic"),
                                         std::make_pair(height_values(m, {{1.0, 0.13, 0.07}}), "height x")}) {
        const std::string name = "genus " + std::to_string(g) + " with " + std::to_string(holes) + " holes " + label;
        const auto counts = run_both(m, field, name);
        BOOST_TEST(counts[0] == std::size_t(g), name);
        BOOST_TEST(counts[1] == std::size_t(g), name);
      }
    }
}

BOOST_AUTO_TEST_CASE(cgal_meshes)
{
  const std::pair<const char*, long> meshes[] = {
      {"eight.off", 2}, {"knot1.off", 1}, {"femur.off", 2}, {"elephant.off", 3}};
  for (const auto& [file, g] : meshes) {
    const Mesh m = read(file);
    BOOST_TEST_REQUIRE(SMA::genus(m) == g);
    BOOST_TEST_REQUIRE(SMA::topology_summary(m).boundaries.empty());
    for (const auto& [field, label] : {std::make_pair(harmonic_values(m), "harmonic"),
                                       std::make_pair(height_values(m), "height")}) {
      const std::string name = std::string(file) + " " + label;
      const auto counts = run_both(m, field, name);
      BOOST_TEST(counts[0] == std::size_t(g), name);
      BOOST_TEST(counts[1] == std::size_t(g), name);
    }
  }
}

BOOST_AUTO_TEST_CASE(meridians_are_not_contractible)
{
  const Mesh eight = read("eight.off");
  for (Meridian_level level : both_levels) {
    const auto r = CG::cut_handles_along_meridians<Kernel>(eight, harmonic_values(eight), level, 2);
    BOOST_TEST_REQUIRE(r.meridians.size() == 2u);
    check_non_contractible(r, std::string("eight.off ") + name_of(level));
  }
  const Mesh g3 = genus_surface(3);
  const auto r = CG::cut_handles_along_meridians<Kernel>(g3, height_values(g3, {{1.0, 0.13, 0.07}}),
                                                         Meridian_level::shortest_contour, 3);
  BOOST_TEST_REQUIRE(r.meridians.size() == 3u);
  check_non_contractible(r, "genus 3 height x");
}

BOOST_AUTO_TEST_CASE(ties_and_plateaus_give_valid_meridians_or_a_shortfall)
{
  // quantized heights (many vertices share a value), a field constant above a level (a plateau
  // holding a whole handle), a field with two values only, and a noisy field (many critical
  // points, hence many arcs)
  const Mesh g2 = genus_surface(2);
  const Mesh eight = read("eight.off");
  for (const Mesh* m : {&g2, &eight}) {
    const std::vector<double> h = height_values(*m, {{1.0, 0.13, 0.07}});
    const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
    std::vector<double> quantized(h.size()), plateau(h.size()), two(h.size()), noise(h.size());
    std::mt19937 random(7);
    std::uniform_int_distribution<int> digit(0, 9);
    for (std::size_t i = 0; i < h.size(); ++i) {
      const double t = (h[i] - *lo) / (*hi - *lo);
      quantized[i] = std::round(t * 6) / 6;
      plateau[i] = std::min(t, 0.6);
      two[i] = t < 0.5 ? 0.0 : 1.0;
      noise[i] = t + 0.05 * digit(random); // many critical points, and ties
    }
    const std::string mesh_name = m == &g2 ? "genus 2" : "eight.off";
    for (const auto& [field, label] : {std::make_pair(quantized, "quantized"), std::make_pair(plateau, "plateau"),
                                       std::make_pair(two, "two values"), std::make_pair(noise, "noisy")}) {
      const std::string name = mesh_name + " " + label;
      const auto counts = run_both(*m, field, name);
      BOOST_TEST_MESSAGE(name << ": " << counts[0] << " / " << counts[1] << " meridians");
    }
  }
}

BOOST_AUTO_TEST_CASE(genus_zero_and_bad_input)
{
  Mesh sphere;
  SMA::make_sphere(sphere, 4);
  const auto r = CG::cut_handles_along_meridians<Kernel>(sphere, height_values(sphere),
                                                         Meridian_level::middle_node, 0);
  BOOST_TEST(r.meridians.empty());
  Mesh with_user_map = genus_surface(1, 8);
  with_user_map.add_property_map<Mesh::Vertex_index, int>("v:user", 7);
  const auto u = CG::cut_handles_along_meridians<Kernel>(with_user_map, height_values(with_user_map),
                                                         Meridian_level::middle_node, 1);
  BOOST_TEST(u.meridians.size() == 1u);
  const bool user_map_copied = u.mesh.property_map<Mesh::Vertex_index, int>("v:user").second;
  BOOST_TEST(!user_map_copied); // its values on inserted vertices would mean nothing
  const std::size_t maps = u.mesh.properties<Mesh::Vertex_index>().size();
  BOOST_TEST(maps == sphere.properties<Mesh::Vertex_index>().size()); // the field's map is removed
  BOOST_TEST(r.mesh.number_of_vertices() == sphere.number_of_vertices());
  BOOST_TEST(r.mesh.number_of_faces() == sphere.number_of_faces());
  check_result<Kernel>(sphere, height_values(sphere), r, "sphere");

  const Mesh torus = genus_surface(1, 8);
  const std::vector<double> f = height_values(torus);
  const auto cut = [&](const Mesh& m, const std::vector<double>& values, std::size_t g) {
    return [&m, values, g] { CG::cut_handles_along_meridians<Kernel>(m, values, Meridian_level::middle_node, g); };
  };
  BOOST_TEST(kind_of(cut(torus, std::vector<double>(f.begin(), f.end() - 1), 1)) == "bad_parameter");
  std::vector<double> with_nan = f;
  with_nan[3] = std::nan("");
  BOOST_TEST(kind_of(cut(torus, with_nan, 1)) == "bad_parameter");
  BOOST_TEST(kind_of(cut(torus, std::vector<double>(f.size(), 2.5), 1)) == "bad_parameter");
  BOOST_TEST(kind_of(cut(torus, f, 2)) == "bad_parameter"); // wrong genus
  Mesh flat = grid_torus(6, 5);
  flat.point(Mesh::Vertex_index(0)) = flat.point(Mesh::Vertex_index(5)); // face (0, 5, 6) is flat
  BOOST_TEST(kind_of(cut(flat, height_values(flat), 1)) == "degenerate_face");
  const Mesh two_components = read("knot2.off");
  BOOST_TEST(kind_of(cut(two_components, height_values(two_components), 1)) == "wrong_topology");
  try {
    CG::cut_handles_along_meridians<Kernel>(torus, f, Meridian_level::middle_node, 3);
    BOOST_TEST(false);
  } catch (const SMA::Invalid_input& e) {
    BOOST_TEST(std::string(e.what()).find("genus 3 was given, but the mesh has genus 1") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(exact_constructions)
{
  // Epeck: the same algorithm with exact points; the postcondition holds.
  using EMesh = CGAL::Surface_mesh<Exact_kernel::Point_3>;
  EMesh m;
  SMA::make_genus_surface(m, 2, 8);
  const std::vector<double> f = height_values(m, {{1.0, 0.13, 0.07}});
  const auto counts = run_both<Exact_kernel>(m, f, "Epeck genus 2");
  BOOST_TEST(counts[0] == 2u);
  BOOST_TEST(counts[1] == 2u);
}

BOOST_AUTO_TEST_SUITE_END()
