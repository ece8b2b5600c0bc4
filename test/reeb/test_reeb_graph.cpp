// Reeb graphs (reeb_graph.h): Proposition 6 (closed surface: cycles = genus; b >= 1 boundaries:
// g <= cycles <= 2g + b - 1) and the Morse relation (3.1) for height, harmonic and geodesic
// fields on generated surfaces of genus 0..6 and on CGAL's meshes; the exact PL graph (item 4)
// and the extended Reeb graph by slicing (item 3) agree on the critical counts and cycles when
// the slicing separates the critical values.

#include <boost/test/unit_test.hpp>

#include "reeb_test_utils.h"
#include "test_data.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>
#include <CGAL/Surface_mesh_analysis/isocontours.h>
#include <CGAL/Surface_mesh_analysis/reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/scalar_fields.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>
#include <CGAL/Surface_mesh_analysis/internal/reeb/pl_reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/topological_rings.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

BOOST_AUTO_TEST_SUITE(reeb_graph)

namespace {

using reeb_test::field_of;
using reeb_test::kind_of;

enum class Kind { height, harmonic, geodesic };

void fill(Mesh& m, Field f, Kind kind)
{
  switch (kind) {
    case Kind::height: SMA::height_field(m, {0.31, 0.17, 1.0}, f); break;
    case Kind::harmonic: SMA::harmonic_field_between_far_vertices(m, f); break;
    case Kind::geodesic: SMA::geodesic_distance_field(m, {*m.vertices().begin()}, f); break;
  }
}

const char* name_of(Kind k)
{
  return k == Kind::height ? "height" : (k == Kind::harmonic ? "harmonic" : "geodesic");
}

/// Proposition 6 and the Morse relation on a Reeb graph of a connected surface.
template <class G>
void check_graph(const G& g, long genus, long boundaries, long chi, const std::string& name)
{
  BOOST_TEST_CONTEXT(name)
  {
    BOOST_TEST(g.components == 1u);
    if (boundaries == 0)
      BOOST_TEST(g.cycle_count() == genus);
    else {
      BOOST_TEST(g.cycle_count() >= genus);
      BOOST_TEST(g.cycle_count() <= 2 * genus + boundaries - 1);
    }
    if (boundaries == 0) {
      // Morse relation: chi = sum over nodes of (2 - degree) = min - saddles (with multiplicity) + max
      long sum = 0;
      for (std::size_t i = 0; i < g.nodes.size(); ++i)
        sum += 2 - long(g.degree(i));
      BOOST_TEST(sum == chi);
      BOOST_TEST(g.count(SMA::Reeb_node_kind::minimum) >= 1u);
      BOOST_TEST(g.count(SMA::Reeb_node_kind::maximum) >= 1u);
    }
    for (const auto& a : g.arcs) {
      BOOST_TEST(g.nodes[a.lower].value <= g.nodes[a.upper].value);
      BOOST_TEST(a.polyline.size() >= 2u);
    }
  }
}

/// The extended Reeb graph checks: every region genus 0 after refinement, Morse relations.
void check_extended(const SMA::Extended_reeb_graph<Mesh>& er, const Mesh& m, long genus,
                    long boundaries, long chi, const std::string& name)
{
  BOOST_TEST_CONTEXT(name)
  {
    BOOST_TEST(er.regions_with_genus == 0u);
    long sum_chi = 0, arcs = 0, critical = 0;
    for (const auto& c : er.contours)
      arcs += !c.curve.closed;
    for (const auto& r : er.regions) {
      BOOST_TEST(r.genus == 0);
      sum_chi += r.euler_characteristic;
      if (r.kind != SMA::Reeb_node_kind::regular)
        critical += 2 - long(r.boundary_components);
    }
    BOOST_TEST(sum_chi == chi + arcs);
    if (boundaries == 0)
      BOOST_TEST(critical == chi); // Section 3.2.1: chi = sum over critical areas of (2 - b~)
    check_graph(er.graph, genus, boundaries, chi, name + " (ER)");
    // every face in exactly one region, every region linked to its node or arc
    std::size_t faces = 0;
    for (const auto& r : er.regions) {
      faces += r.faces.size();
      BOOST_TEST((r.node != SMA::Reeb_graph<Mesh>::none) != (r.arc != SMA::Reeb_graph<Mesh>::none));
    }
    BOOST_TEST(faces == m.number_of_faces());
  }
}

/// Levels separating the values of the PL graph's nodes, each strictly between vertex values.
std::vector<double> separating_levels(const Mesh& m, Field f, const SMA::Reeb_graph<Mesh>& pl)
{
  std::vector<double> values, critical;
  for (auto v : m.vertices())
    values.push_back(f[v]);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  for (const auto& n : pl.nodes)
    critical.push_back(n.value);
  std::sort(critical.begin(), critical.end());
  std::vector<double> levels;
  for (std::size_t i = 0; i + 1 < critical.size(); ++i) {
    auto it = std::upper_bound(values.begin(), values.end(), critical[i]);
    const double level = critical[i] + (*it - critical[i]) / 2;
    if (critical[i] < level && level < *it && (levels.empty() || levels.back() != level))
      levels.push_back(level);
  }
  return levels;
}

void run_surface(Mesh m, const std::string& name, Kind kind, bool cross_check = true)
{
  const auto t = SMA::topology_summary(m);
  const long genus = t.genus, b = long(t.boundaries.size()), chi = t.euler_characteristic;
  Field f = field_of(m);
  fill(m, f, kind);
  const std::string label = name + " / " + name_of(kind);
  const auto pl = SMA::pl_reeb_graph(m, f);
  check_graph(pl, genus, b, chi, label + " (PL)");
  // the extended Reeb graph with a uniform slicing and refinement
  {
    Mesh copy = m;
    Field g = copy.property_map<Mesh::Vertex_index, double>("v:f").first;
    SMA::Extended_reeb_options options;
    options.level_count = 12;
    const auto er = SMA::extended_reeb_graph(copy, g, options);
    check_extended(er, copy, genus, b, chi, label);
  }
  // cross-check: slicing between every pair of consecutive critical values of the PL graph
  if (cross_check && b == 0 && kind == Kind::height) {
    Mesh copy = m;
    Field g = copy.property_map<Mesh::Vertex_index, double>("v:f").first;
    SMA::Extended_reeb_options options;
    options.levels = separating_levels(m, f, pl);
    options.max_refinement_rounds = 0;
    const auto er = SMA::extended_reeb_graph(copy, g, options);
    BOOST_TEST_CONTEXT(label << " (PL vs ER)")
    {
      BOOST_TEST(er.regions_with_genus == 0u);
      BOOST_TEST(er.graph.count(SMA::Reeb_node_kind::minimum) == pl.count(SMA::Reeb_node_kind::minimum));
      BOOST_TEST(er.graph.count(SMA::Reeb_node_kind::maximum) == pl.count(SMA::Reeb_node_kind::maximum));
      BOOST_TEST(er.graph.count(SMA::Reeb_node_kind::saddle) == pl.count(SMA::Reeb_node_kind::saddle));
      BOOST_TEST(er.graph.cycle_count() == pl.cycle_count());
      BOOST_TEST(er.graph.arcs.size() == pl.arcs.size());
    }
  }
}

} // namespace

namespace {

/// A named generator of a test surface.
using Surface_maker = std::pair<std::string, std::function<void(Mesh&)>>;

/// `run_surface()` on every surface of `makers`, for every field of `kinds`.
void run_generated(const std::vector<Surface_maker>& makers, const std::vector<Kind>& kinds)
{
  for (Kind kind : kinds)
    for (const auto& maker : makers) {
      Mesh m;
      maker.second(m);
      run_surface(m, maker.first, kind);
    }
}

} // namespace

BOOST_AUTO_TEST_CASE(generated_closed_surfaces_genus_0_to_6)
{
  std::vector<Surface_maker> makers = {{"sphere", [](Mesh& m) { SMA::make_sphere(m, 6); }},
                                       {"torus", [](Mesh& m) { SMA::make_torus(m, 16); }}};
  for (int g = 2; g <= 6; ++g)
    makers.push_back({"genus " + std::to_string(g), [g](Mesh& m) {
                        SMA::make_genus_surface(m, g, 8);
                        BOOST_TEST(SMA::genus(m) == g);
                      }});
  run_generated(makers, {Kind::height, Kind::harmonic, Kind::geodesic});
}

BOOST_AUTO_TEST_CASE(generated_bordered_surfaces)
{
  run_generated({{"disk", [](Mesh& m) { SMA::make_disk(m, 6); }},
                 {"cylinder", [](Mesh& m) { SMA::make_cylinder(m, 16); }},
                 {"sphere with 4 holes", [](Mesh& m) { SMA::make_sphere_with_holes(m, 4, 6); }},
                 {"torus with 2 holes", [](Mesh& m) { SMA::make_torus_with_holes(m, 2, 24); }}},
                {Kind::height, Kind::harmonic});
}

BOOST_AUTO_TEST_CASE(cgal_meshes)
{
  struct Case
  {
    const char* file;
    long genus;
  };
  for (const Case& c : {Case{"eight.off", 2}, Case{"knot1.off", 1}, Case{"femur.off", 2},
                        Case{"elephant.off", 3}, Case{"cow.off", 0}, Case{"mech-holes-shark.off", 0}}) {
    Mesh m;
    SMA::IO::read_surface_mesh(sma_test::data_path(c.file), m);
    BOOST_TEST(SMA::genus(m) == c.genus, c.file);
    for (Kind kind : {Kind::height, Kind::harmonic})
      run_surface(m, c.file, kind);
  }
}

BOOST_AUTO_TEST_CASE(torus_graph_is_known)
{
  // the torus of revolution standing up (height along x): one minimum, two saddles, one
  // maximum, one cycle; lying flat (height z, tilted slightly): the same counts
  Mesh t;
  SMA::make_torus(t, 24);
  Field f = field_of(t);
  SMA::height_field(t, {1.0, 0.05, 0.02}, f);
  const auto pl = SMA::pl_reeb_graph(t, f);
  BOOST_TEST(pl.nodes.size() == 4u);
  BOOST_TEST(pl.arcs.size() == 4u);
  BOOST_TEST(pl.count(SMA::Reeb_node_kind::minimum) == 1u);
  BOOST_TEST(pl.count(SMA::Reeb_node_kind::saddle) == 2u);
  BOOST_TEST(pl.count(SMA::Reeb_node_kind::maximum) == 1u);
  BOOST_TEST(pl.cycle_count() == 1);
  // the minimum is the vertex of smallest x
  double xmin = 1e300;
  for (auto v : t.vertices())
    xmin = std::min(xmin, t.point(v).x());
  for (const auto& n : pl.nodes)
    if (n.kind == SMA::Reeb_node_kind::minimum)
      BOOST_TEST(t.point(n.vertex).x() == xmin);
  // every regular vertex belongs to exactly one arc
  std::size_t listed = 0;
  for (const auto& a : pl.arcs)
    listed += a.vertices.size();
  BOOST_TEST(listed + pl.nodes.size() == t.number_of_vertices());
}

BOOST_AUTO_TEST_CASE(plateaus_and_ties_by_simulation_of_simplicity)
{
  // a constant field: every vertex ties; SoS orders them by index and the graph is still a
  // valid Reeb graph of the torus
  Mesh t;
  SMA::make_torus(t, 10);
  Field f = field_of(t);
  for (auto v : t.vertices())
    f[v] = 1.0;
  const auto pl = SMA::pl_reeb_graph(t, f);
  BOOST_TEST(pl.cycle_count() == 1);
  long sum = 0;
  for (std::size_t i = 0; i < pl.nodes.size(); ++i)
    sum += 2 - long(pl.degree(i));
  BOOST_TEST(sum == 0);
  // a rounded height (plateaus)
  Mesh g;
  SMA::make_genus_surface(g, 3, 8);
  Field h = field_of(g);
  for (auto v : g.vertices())
    h[v] = std::round(4 * g.point(v).x());
  const auto pg = SMA::pl_reeb_graph(g, h);
  BOOST_TEST(pg.cycle_count() == 3);
}

BOOST_AUTO_TEST_CASE(bad_input)
{
  Mesh s;
  SMA::make_sphere(s, 2);
  Field f = field_of(s);
  f[*s.vertices().begin()] = std::nan("");
  BOOST_TEST((kind_of([&] { SMA::pl_reeb_graph(s, f); }) == SMA::Error_kind::bad_parameter));
  BOOST_TEST((kind_of([&] { SMA::extended_reeb_graph(s, f); }) == SMA::Error_kind::bad_parameter));
  f[*s.vertices().begin()] = 0;
  SMA::Extended_reeb_options none;
  none.level_count = 0;
  BOOST_TEST((kind_of([&] { SMA::extended_reeb_graph(s, f, none); }) == SMA::Error_kind::bad_parameter));
}

namespace {

/// Checks of every ring graph: rings cover each vertex exactly once, levels are the topological
/// distance (Proposition 8), seeds are terminal nodes of degree 1, arcs go up in level.
void check_rings(const Mesh& m, const std::vector<Mesh::Vertex_index>& seeds,
                 const SMA::Topological_ring_graph<Mesh>& g, const std::string& name)
{
  BOOST_TEST_CONTEXT(name)
  {
    std::vector<int> seen(m.number_of_vertices(), 0);
    std::vector<double> level(m.number_of_vertices(), -1);
    for (std::size_t r = 0; r < g.rings.size(); ++r)
      for (auto v : g.rings[r]) {
        ++seen[std::size_t(v)];
        level[std::size_t(v)] = double(g.ring_level[r]);
      }
    BOOST_TEST(std::count(seen.begin(), seen.end(), 1) == long(m.number_of_vertices()));
    BOOST_TEST(g.unreached == 0u);
    Mesh copy = m;
    Field d = field_of(copy);
    SMA::topological_distance_field(copy, seeds, d);
    for (auto v : m.vertices())
      BOOST_TEST(level[std::size_t(v)] == d[v]);
    std::vector<std::size_t> degree(g.nodes.size(), 0);
    for (const auto& a : g.arcs) {
      ++degree[a.from];
      ++degree[a.to];
      BOOST_TEST(g.nodes[a.from].level <= g.nodes[a.to].level);
      BOOST_TEST(a.polyline.size() == a.rings.size() + 2);
    }
    std::size_t terminals = 0;
    for (std::size_t i = 0; i < g.nodes.size(); ++i)
      if (g.nodes[i].kind == SMA::Topological_ring_graph<Mesh>::Node_kind::terminal) {
        ++terminals;
        BOOST_TEST(degree[i] == 1u);
        BOOST_TEST(bool(std::find(seeds.begin(), seeds.end(), g.nodes[i].seed) != seeds.end()));
      }
    BOOST_TEST(terminals == seeds.size());
    BOOST_TEST(g.components == 1u);
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(topological_rings_on_bumpy_spheres_and_tori)
{
  // a sphere with k bumps along well separated directions, one seed at the tip of each bump
  const std::vector<std::array<double, 3>> directions = {
      {0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  for (std::size_t k = 1; k <= directions.size(); ++k) {
    Mesh s;
    SMA::make_sphere(s, 10);
    std::vector<Mesh::Vertex_index> seeds;
    for (std::size_t b = 0; b < k; ++b) {
      const auto& d = directions[b];
      Mesh::Vertex_index tip = *s.vertices().begin();
      double best = -2;
      for (auto v : s.vertices()) {
        const auto& p = s.point(v);
        const double c = p.x() * d[0] + p.y() * d[1] + p.z() * d[2];
        if (c > best) {
          best = c;
          tip = v;
        }
      }
      seeds.push_back(tip);
    }
    for (auto v : s.vertices()) {
      const auto p = s.point(v);
      double scale = 1;
      for (std::size_t b = 0; b < k; ++b) {
        const auto& d = directions[b];
        const double c = p.x() * d[0] + p.y() * d[1] + p.z() * d[2];
        scale += 0.8 * std::exp(-(1 - c) * 12);
      }
      s.point(v) = Kernel::Point_3(p.x() * scale, p.y() * scale, p.z() * scale);
    }
    const auto g = SMA::topological_ring_graph(s, seeds);
    check_rings(s, seeds, g, "sphere with " + std::to_string(k) + " bumps");
    BOOST_TEST(g.cycle_count() == 0);
    if (k >= 2)
      BOOST_TEST(g.unions >= 1u);
    // the representative of a bump region (the vertices of the cap) is near its tip
    std::vector<Mesh::Vertex_index> cap;
    for (auto v : s.vertices())
      if (CGAL::to_double(CGAL::squared_distance(s.point(v), s.point(seeds[0]))) < 0.5)
        cap.push_back(v);
    const auto rep = SMA::region_representative(s, cap);
    BOOST_TEST(CGAL::to_double(CGAL::squared_distance(s.point(rep), s.point(seeds[0]))) < 0.05);
  }
  // a torus: exactly one cycle, with one seed or two
  Mesh t;
  SMA::make_torus(t, 16);
  const std::vector<Mesh::Vertex_index> one = {*t.vertices().begin()};
  const auto g1 = SMA::topological_ring_graph(t, one);
  check_rings(t, one, g1, "torus, one seed");
  BOOST_TEST(g1.cycle_count() == 1);
  BOOST_TEST(g1.splits >= 1u);
  const std::vector<Mesh::Vertex_index> two = {*t.vertices().begin(),
                                               Mesh::Vertex_index(std::uint32_t(t.number_of_vertices() / 2))};
  const auto g2 = SMA::topological_ring_graph(t, two);
  check_rings(t, two, g2, "torus, two seeds");
  BOOST_TEST(g2.cycle_count() == 1);
  // genus 2 and 3 plates, one seed or three: as many cycles as handles (Propositions 6, 8)
  for (int genus : {2, 3}) {
    Mesh plate;
    SMA::make_genus_surface(plate, genus, 10);
    const std::vector<Mesh::Vertex_index> seeds1 = {*plate.vertices().begin()};
    const std::size_t nv = plate.number_of_vertices();
    const std::vector<Mesh::Vertex_index> seeds3 = {Mesh::Vertex_index(0), Mesh::Vertex_index(std::uint32_t(nv / 3)),
                                                    Mesh::Vertex_index(std::uint32_t(2 * nv / 3))};
    for (const auto* seeds : {&seeds1, &seeds3}) {
      const std::string name = "genus " + std::to_string(genus) + ", " + std::to_string(seeds->size()) + " seeds";
      const auto g = SMA::topological_ring_graph(plate, *seeds);
      check_rings(plate, *seeds, g, name);
      BOOST_TEST_INFO(name);
      BOOST_TEST(g.cycle_count() == genus);
      BOOST_TEST_MESSAGE(name << ": " << g.refined_rings << " refined rings");
    }
  }
  BOOST_TEST((kind_of([&] { SMA::topological_ring_graph(t, {}); }) == SMA::Error_kind::bad_parameter));
}

BOOST_AUTO_TEST_CASE(topological_rings_on_cgal_meshes)
{
  // closed real meshes of genus 2 and 3: the ring graph has genus-many cycles
  struct Case
  {
    const char* file;
    long genus;
  };
  for (const Case& c : {Case{"eight.off", 2}, Case{"elephant.off", 3}, Case{"femur.off", 2}}) {
    Mesh m;
    SMA::IO::read_surface_mesh(sma_test::data_path(c.file), m);
    const std::vector<Mesh::Vertex_index> seeds = {Mesh::Vertex_index(0),
                                                   Mesh::Vertex_index(std::uint32_t(m.number_of_vertices() / 2))};
    const auto g = SMA::topological_ring_graph(m, seeds);
    check_rings(m, seeds, g, c.file);
    BOOST_TEST_INFO(c.file);
    BOOST_TEST(g.cycle_count() == c.genus);
    // these meshes have rings that wrap a handle: without refinement the quotient lost a cycle
    if (std::string(c.file) != "elephant.off")
      BOOST_TEST(g.refined_rings >= 1u);
    BOOST_TEST_MESSAGE(c.file << ": " << g.refined_rings << " refined rings");
  }
}

namespace {

/// The torus of make_torus() standing up (height along x, tilted a little so no two vertices tie).
Mesh standing_torus(Field& f)
{
  Mesh t;
  SMA::make_torus(t, 24);
  f = field_of(t);
  SMA::height_field(t, {1.0, 0.05, 0.02}, f);
  return t;
}

/// The regions of `er` that are maxima or minima with several contours, as (kind, shape).
std::vector<std::pair<SMA::Reeb_node_kind, SMA::Reeb_area_shape>> extremal_areas(
    const SMA::Extended_reeb_graph<Mesh>& er)
{
  std::vector<std::pair<SMA::Reeb_node_kind, SMA::Reeb_area_shape>> out;
  for (const auto& r : er.regions) {
    BOOST_TEST((r.shape != SMA::Reeb_area_shape::simple) == r.multiple_contours);
    if (r.multiple_contours)
      out.push_back({r.kind, r.shape});
  }
  for (const auto& n : er.graph.nodes)
    BOOST_TEST((n.shape == er.regions[n.region].shape));
  return out;
}

} // namespace

BOOST_AUTO_TEST_CASE(degenerate_and_handle_like_areas)
{
  // the standing torus (x from -1.4 to 1.4, saddles near x = ±0.6) cut at x = 0 only: the half
  // above is the top of the handle, an annulus whose two contours at x = 0 are joined through
  // the half below (handle-like maximum); cut at x = 0 and x = -1, the half below also splits
  // into a disk (minimum) and a pair of pants (saddle); the graph keeps its cycle
  for (const std::vector<double>& levels : {std::vector<double>{0.0123}, std::vector<double>{-1.0123, 0.0123}}) {
    Field f;
    Mesh t = standing_torus(f);
    SMA::Extended_reeb_options options;
    options.levels = levels;
    options.max_refinement_rounds = 0;
    const auto er = SMA::extended_reeb_graph(t, f, options);
    BOOST_TEST(er.regions_with_genus == 0u);
    const auto areas = extremal_areas(er);
    std::size_t handle_max = 0, handle_min = 0, degenerate = 0;
    for (const auto& a : areas) {
      handle_max += a.first == SMA::Reeb_node_kind::maximum && a.second == SMA::Reeb_area_shape::handle_like;
      handle_min += a.first == SMA::Reeb_node_kind::minimum && a.second == SMA::Reeb_area_shape::handle_like;
      degenerate += a.second == SMA::Reeb_area_shape::degenerate;
    }
    BOOST_TEST(handle_max == 1u);
    BOOST_TEST(handle_min == (levels.size() == 1 ? 1u : 0u)); // with one cut, the bottom half too
    BOOST_TEST(degenerate == 0u);
    BOOST_TEST(er.graph.cycle_count() == 1);
  }
  // a ring of maxima on the sphere: f = -(z - 1/2)², cut at f = -0.1. The band around z = 1/2 is
  // a maximum area with two contours, one containing the other: beyond each lies its own cap
  // (degenerate); the caps are minima with one contour each
  Mesh s;
  SMA::make_sphere(s, 16);
  Field f = field_of(s);
  for (auto v : s.vertices()) {
    const double z = s.point(v).z() - 0.5;
    f[v] = -z * z;
  }
  SMA::Extended_reeb_options options;
  options.levels = {-0.1};
  options.max_refinement_rounds = 0;
  const auto er = SMA::extended_reeb_graph(s, f, options);
  const auto areas = extremal_areas(er);
  BOOST_TEST_REQUIRE(areas.size() == 1u);
  BOOST_TEST((areas[0].first == SMA::Reeb_node_kind::maximum));
  BOOST_TEST((areas[0].second == SMA::Reeb_area_shape::degenerate));
  BOOST_TEST(er.graph.count(SMA::Reeb_node_kind::minimum) == 2u);
  BOOST_TEST(er.graph.cycle_count() == 0);
  BOOST_TEST(std::string(SMA::to_string(SMA::Reeb_area_shape::handle_like)) == "handle-like");
}

BOOST_AUTO_TEST_CASE(ring_seeds_from_the_bubbles_classification)
{
  // a sphere with k conical spikes (half apex angle about 20°, each apex a vertex): the apexes are
  // the only "tip" vertices (Table 2.1: one short curve, convex) at radius 0.3; each tip region
  // gives one seed on its spike, and the ring graph from those seeds has them as its terminal
  // nodes and no cycle
  const std::vector<std::array<double, 3>> wanted = {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}, {-0.6, 0.8, 0}};
  for (std::size_t k = 1; k <= wanted.size(); ++k) {
    Mesh s;
    SMA::make_sphere(s, 8);
    std::vector<std::array<double, 3>> directions; // the unit sphere's vertices nearest to `wanted`
    for (const auto& d : wanted) {
      auto best = *s.vertices().begin();
      for (auto v : s.vertices()) {
        const auto &p = s.point(v), &q = s.point(best);
        if (p.x() * d[0] + p.y() * d[1] + p.z() * d[2] > q.x() * d[0] + q.y() * d[1] + q.z() * d[2])
          best = v;
      }
      const auto& p = s.point(best);
      const double r = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, Kernel::Point_3(0, 0, 0))));
      directions.push_back({p.x() / r, p.y() / r, p.z() / r});
    }
    for (auto v : s.vertices()) {
      const auto p = s.point(v);
      const double r = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, Kernel::Point_3(0, 0, 0))));
      double scale = 1;
      for (std::size_t b = 0; b < k; ++b) {
        const auto& d = directions[b];
        const double angle = std::acos(std::clamp((p.x() * d[0] + p.y() * d[1] + p.z() * d[2]) / r, -1.0, 1.0));
        scale += 1.2 * std::max(0.0, 1 - angle / 0.5);
      }
      s.point(v) = Kernel::Point_3(p.x() * scale, p.y() * scale, p.z() * scale);
    }
    const auto classification = SMA::classify_vertices(s, {0.3});
    const auto seeds = SMA::bubble_seeds(s, classification, 0, std::vector<SMA::Bubble_label>{SMA::Bubble_label::tip});
    const std::string name = std::to_string(k) + " bumps";
    BOOST_TEST_INFO(name);
    BOOST_TEST_REQUIRE(seeds.size() == k);
    std::vector<int> hits(k, 0);
    for (auto v : seeds) {
      const auto& p = s.point(v);
      const double r = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, Kernel::Point_3(0, 0, 0))));
      for (std::size_t b = 0; b < k; ++b) {
        const auto& d = directions[b];
        hits[b] += (p.x() * d[0] + p.y() * d[1] + p.z() * d[2]) / r > 0.95; // within ~18° of the tip
      }
    }
    for (std::size_t b = 0; b < k; ++b)
      BOOST_TEST(hits[b] == 1, name << ", bump " << b);
    const auto g = SMA::topological_ring_graph(s, seeds);
    check_rings(s, seeds, g, name);
    BOOST_TEST(g.cycle_count() == 0);
    BOOST_TEST((reeb_test::kind_of([&] { SMA::bubble_seeds(s, classification, 1, std::vector<SMA::Bubble_label>{SMA::Bubble_label::tip}); }) ==
                SMA::Error_kind::bad_parameter));
  }
}

namespace {

/// The arcs of a PL sweep output as sorted (lower, upper, sorted regular vertices).
std::vector<std::tuple<std::size_t, std::size_t, std::vector<std::size_t>>> arc_set(const SMA::internal::reeb::Pl_reeb_output& out)
{
  std::vector<std::tuple<std::size_t, std::size_t, std::vector<std::size_t>>> arcs;
  for (const auto& a : out.arcs) {
    auto vs = a.vertices;
    std::sort(vs.begin(), vs.end());
    arcs.emplace_back(a.lower, a.upper, vs);
  }
  std::sort(arcs.begin(), arcs.end());
  return arcs;
}

} // namespace

BOOST_AUTO_TEST_CASE(pl_sweep_against_the_slab_reference_on_random_fields)
{
  // random fields, continuous (no tie) and on 4 values (ties everywhere, broken by simulation of
  // simplicity), on closed and bordered surfaces: the link-cut sweep and the slab/union-find
  // algorithm, which share nothing but the critical-vertex test, find the same critical
  // vertices and the same arcs, each with the same vertices; random fields have many critical
  // values, so pl_reeb_graph() takes the sweep there (X > 8 m), and height fields the slabs
  std::mt19937 random(12345);
  std::vector<Surface_maker> makers = {{"sphere", [](Mesh& m) { SMA::make_sphere(m, 5); }},
                                       {"genus 3", [](Mesh& m) { SMA::make_genus_surface(m, 3, 6); }},
                                       {"torus with 2 holes", [](Mesh& m) { SMA::make_torus_with_holes(m, 2, 16); }},
                                       {"disk", [](Mesh& m) { SMA::make_disk(m, 5); }}};
  for (const auto& maker : makers)
    for (int trial = 0; trial < 6; ++trial) {
      Mesh m;
      maker.second(m);
      Field f = field_of(m);
      std::uniform_real_distribution<double> uniform(0, 1);
      for (auto v : m.vertices())
        f[v] = trial % 2 ? std::floor(4 * uniform(random)) : uniform(random);
      std::vector<Mesh::Vertex_index> by_index;
      std::vector<double> value;
      const auto in = SMA::internal::reeb::pl_reeb_input(m, f, get(CGAL::vertex_index, m), by_index, value);
      const auto sweep = SMA::internal::reeb::sweep_reeb_graph(in);
      const auto reference = SMA::internal::reeb::slab_reeb_graph(in);
      const std::string name = maker.first + " trial " + std::to_string(trial);
      if (trial % 2 == 0 && maker.first != "disk")
        BOOST_TEST(SMA::internal::reeb::level_crossings(in) > 8 * in.edges.size(), name);
      BOOST_TEST(sweep.anomalies == 0u, name);
      BOOST_TEST(reference.anomalies == 0u, name);
      BOOST_TEST((sweep.critical == reference.critical), name);
      BOOST_TEST((arc_set(sweep) == arc_set(reference)), name);
      const auto t = SMA::topology_summary(m);
      if (t.boundaries.empty())
        BOOST_TEST(SMA::pl_reeb_graph(m, f).cycle_count() == t.genus, name);
    }
}

BOOST_AUTO_TEST_CASE(progress_of_contours_and_extended_reeb_graph)
{
  reeb_test::check_progress([](SMA::Progress_callback callback) {
    Mesh m;
    SMA::make_genus_surface(m, 2, 8);
    Field f = field_of(m);
    SMA::height_field(m, {0.31, 0.17, 1.0}, f);
    SMA::insert_isocontours(m, f, SMA::levels_between_vertex_values(m, f, 8), SMA::Isocontour_options<Mesh>(),
                            CGAL::parameters::callback(callback));
  });
  reeb_test::check_progress([](SMA::Progress_callback callback) {
    Mesh m;
    SMA::make_genus_surface(m, 2, 8);
    Field f = field_of(m);
    SMA::height_field(m, {0.31, 0.17, 1.0}, f);
    SMA::Extended_reeb_options options;
    options.level_count = 4; // coarse: regions of genus 1 force refinement rounds
    const auto er = SMA::extended_reeb_graph(m, f, options, CGAL::parameters::callback(callback));
    BOOST_TEST(er.graph.cycle_count() == 2);
  });
}

BOOST_AUTO_TEST_SUITE_END()
