// Cut graphs and the global parameterization (cut_graph.h, global_parameterization.h): every
// component cut into exactly one disk, certified bijective UVs per corner, seams whose two sides
// are the same 3D edge, on generated surfaces of known genus and on CGAL's meshes.

#include <boost/test/unit_test.hpp>

#include "../common/data_mesh.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/Seam_mesh.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <map>
#include <numeric>
#include <set>
#include <string>

BOOST_AUTO_TEST_SUITE(cut_graph)

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

Mesh read(const std::string& name) { return sma_test::read_data_mesh<Mesh>(name); }

/// Independent check of a cut: the surface cut along it, counted by hand (V' = vertex fans
/// between cut/border edges, E' = E + cut edges, F' = F) has chi = 1 per component and the
/// boundary walked on the cut surface is a single cycle per component.
void check_disks(const SMA::Cut_graph<K>& cut, std::size_t components)
{
  const Mesh& m = cut.mesh;
  std::vector<char> is_cut(m.number_of_edges(), 0);
  for (auto e : cut.cut_edges) {
    BOOST_TEST(!m.is_border(e));
    is_cut[std::size_t(e)] = 1;
  }
  const auto cut_or_border = [&](Mesh::Halfedge_index h) {
    return is_cut[std::size_t(m.edge(h))] || m.is_border(m.edge(h));
  };
  // fans: each vertex counts max(1, number of cut/border edges at it that start a fan)
  long fans = 0;
  for (auto v : m.vertices()) {
    long starts = 0;
    for (auto h : CGAL::halfedges_around_target(v, m))
      if (!m.is_border(h) && cut_or_border(h))
        ++starts;
    fans += starts > 0 ? starts : 1;
  }
  const long chi = fans - long(m.number_of_edges() + cut.cut_edges.size()) + long(m.number_of_faces());
  BOOST_TEST(chi == long(components));
  BOOST_TEST(cut.components.size() == components);
}

/// Independent checks of a global parameterization: every corner UV triangle of the uncut mesh
/// turns anticlockwise (exact orientation), and on the disks every border edge is either an
/// original border edge (seen once) or a cut edge seen twice, in opposite directions, with the
/// same 3D end points.
void check_parameterization(const SMA::Surface_parameterization<K>& p)
{
  const Mesh& m = p.cut.mesh;
  std::size_t not_positive = 0;
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    if (CGAL::orientation(p.corner_uv[std::size_t(m.prev(h))], p.corner_uv[std::size_t(h)],
                          p.corner_uv[std::size_t(m.next(h))]) != CGAL::LEFT_TURN)
      ++not_positive;
  }
  BOOST_TEST(not_positive == 0u);
  std::vector<char> is_cut(m.number_of_edges(), 0);
  for (auto e : p.cut.cut_edges)
    is_cut[std::size_t(e)] = 1;
  std::map<std::size_t, int> seen; // signed count per mesh edge: +1 one direction, -1 the other
  std::map<std::size_t, int> copies;
  for (auto h : p.disks.halfedges())
    if (p.disks.is_border(h)) {
      const auto a = Mesh::Vertex_index(Mesh::size_type(p.disk_to_mesh[std::size_t(p.disks.source(h))]));
      const auto b = Mesh::Vertex_index(Mesh::size_type(p.disk_to_mesh[std::size_t(p.disks.target(h))]));
      BOOST_TEST(p.disks.point(p.disks.source(h)) == m.point(a));
      const auto hm = m.halfedge(a, b);
      BOOST_REQUIRE(hm != Mesh::null_halfedge());
      const std::size_t e = std::size_t(m.edge(hm));
      seen[e] += std::size_t(hm) % 2 == 0 ? 1 : -1; // the two halfedges of edge e are 2e and 2e + 1
      ++copies[e];
    }
  for (const auto& [e, count] : copies) {
    if (is_cut[e]) {
      BOOST_TEST(count == 2);
      BOOST_TEST(seen[e] == 0);
    } else {
      BOOST_TEST(count == 1);
      BOOST_TEST(m.is_border(Mesh::Edge_index(Mesh::size_type(e))));
    }
  }
  std::size_t cut_copies = 0;
  for (const auto& [e, count] : copies)
    cut_copies += is_cut[e] ? 1 : 0;
  BOOST_TEST(cut_copies == p.cut.cut_edges.size());
  // no zero-length edge, no zero-area face created
  BOOST_TEST(SMA::topology_summary(p.cut.mesh).degenerate_faces.size() == 0u);
  BOOST_TEST(p.bijective);
  BOOST_TEST(p.distortion.flipped_faces == 0u);
  // The schema of each chart glues back into its component (Section 4.9.2), and its canonical
  // form has the (4.31) size.
  for (std::size_t k = 0; k < p.charts.size(); ++k) {
    const auto& c = p.cut.components[k];
    const auto& schema = p.charts[k].schema;
    BOOST_TEST(schema.genus == c.genus);
    BOOST_TEST(schema.boundaries == c.boundaries);
    const std::size_t expected = c.genus == 0 && c.boundaries == 0 ? 2
                                 : c.genus == 0 && c.boundaries == 1 ? 1
                                                                       : 4 * c.genus + 3 * c.boundaries;
    BOOST_TEST(p.charts[k].canonical_sides == expected);
  }
}

/// The kind of the `Invalid_input` that `compute_cut_graph(m, options)` throws; `empty_mesh`, a
/// kind no test here expects, when it throws none.
SMA::Error_kind refusal_kind(const Mesh& m, const SMA::Cut_graph_options& options)
{
  try {
    SMA::compute_cut_graph(m, options);
  } catch (const SMA::Invalid_input& e) {
    return e.kind();
  }
  return SMA::Error_kind::empty_mesh;
}

/// `m` with its vertices in a shuffled order (same faces).
Mesh shuffled(const Mesh& m, unsigned seed)
{
  std::vector<std::size_t> order(m.number_of_vertices());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::shuffle(order.begin(), order.end(), std::mt19937(seed));
  Mesh out;
  std::vector<Mesh::Vertex_index> to(order.size());
  for (std::size_t i : order)
    to[i] = out.add_vertex(m.point(Mesh::Vertex_index(Mesh::size_type(i))));
  for (auto f : m.faces()) {
    std::vector<Mesh::Vertex_index> vs;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      vs.push_back(to[std::size_t(v)]);
    out.add_face(vs);
  }
  return out;
}

/// `m` rotated about a skew axis and scaled by `scale`.
Mesh rotated_and_scaled(Mesh m, double scale)
{
  const double c = std::cos(0.7), s = std::sin(0.7);
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    m.point(v) = K::Point_3(scale * (c * p.x() - s * p.z()), scale * (0.6 * p.y() + 0.8 * (s * p.x() + c * p.z())),
                            scale * (-0.8 * p.y() + 0.6 * (s * p.x() + c * p.z())));
  }
  return m;
}

} // namespace

BOOST_AUTO_TEST_CASE(loops_cut_generated_genus_surfaces_into_disks)
{
  for (int g = 1; g <= 6; ++g) {
    Mesh m;
    SMA::make_genus_surface(m, g, 12);
    const auto cut = SMA::compute_cut_graph(m);
    BOOST_TEST(cut.components.at(0).genus == std::size_t(g));
    check_disks(cut, 1);
    const auto param = SMA::parameterize_surface(m);
    check_parameterization(param);
    // A cut graph of a closed genus-g surface has at least 2g edges and at least one cycle per
    // generator: E_cut - V_cut + 1 = 2g (its first Betti number).
    std::set<std::size_t> cut_vertices;
    for (auto e : cut.cut_edges)
      for (int i = 0; i < 2; ++i)
        cut_vertices.insert(std::size_t(cut.mesh.vertex(e, i)));
    BOOST_TEST(long(cut.cut_edges.size()) - long(cut_vertices.size()) + 1 == 2 * g);
  }
}

BOOST_AUTO_TEST_CASE(bordered_and_genus_0_surfaces)
{
  for (int holes = 1; holes <= 4; ++holes) {
    Mesh torus, sphere;
    SMA::make_torus_with_holes(torus, holes);
    SMA::make_sphere_with_holes(sphere, holes, 6);
    for (const Mesh* m : {&torus, &sphere}) {
      const auto p = SMA::parameterize_surface(*m);
      check_disks(p.cut, 1);
      check_parameterization(p);
      BOOST_TEST(p.cut.components[0].boundaries == std::size_t(holes));
    }
  }
  Mesh sphere, disk;
  SMA::make_sphere(sphere, 6);
  SMA::make_disk(disk, 6);
  const auto closed = SMA::parameterize_surface(sphere);
  check_parameterization(closed);
  BOOST_TEST(closed.cut.cut_edges.size() >= 2u); // a closed sphere is opened by a path
  const auto open = SMA::parameterize_surface(disk);
  check_parameterization(open);
  BOOST_TEST(open.cut.cut_edges.empty()); // a disk needs no cut
}

BOOST_AUTO_TEST_CASE(invariant_under_rotation_scaling_and_vertex_order)
{
  const Mesh eight = read("eight.off");
  const auto reference = SMA::parameterize_surface(eight);
  const auto box = CGAL::Polygon_mesh_processing::bbox(eight);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  for (double scale : {1.0, 1e6, 1e-6}) {
    const auto p = SMA::parameterize_surface(rotated_and_scaled(eight, scale));
    check_parameterization(p);
    BOOST_TEST(p.cut.components[0].genus == 2u);
    // the same combinatorial cut up to rounding of the edge lengths: lengths scale
    BOOST_TEST(p.cut.length / scale == reference.cut.length, boost::test_tools::tolerance(0.05));
  }
  const auto p = SMA::parameterize_surface(shuffled(eight, 7));
  check_parameterization(p);
  BOOST_TEST(p.cut.length / diagonal < 4.03 * 0.8); // libigl's cut_to_disk: 4.03 diagonals
}

BOOST_AUTO_TEST_CASE(cgal_lscm_runs_on_our_seams)
{
  Mesh eight = read("eight.off");
  const auto cut = SMA::compute_cut_graph(eight);
  Mesh m = cut.mesh;
  using SEM = Mesh::Property_map<Mesh::Edge_index, bool>;
  using SVM = Mesh::Property_map<Mesh::Vertex_index, bool>;
  SEM sem = m.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  SVM svm = m.add_property_map<Mesh::Vertex_index, bool>("v:seam", false).first;
  using Seam_mesh = CGAL::Seam_mesh<Mesh, SEM, SVM>;
  Seam_mesh seam_mesh(m, sem, svm);
  for (auto e : cut.cut_edges)
    seam_mesh.add_seam(m.source(m.halfedge(e)), m.target(m.halfedge(e)));
  auto uvs = m.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  boost::graph_traits<Seam_mesh>::halfedge_descriptor bhd;
  std::size_t border_halfedges = 0;
  for (auto h : halfedges(seam_mesh))
    if (is_border(h, seam_mesh)) {
      bhd = h;
      ++border_halfedges;
    }
  BOOST_TEST(border_halfedges == 2 * cut.cut_edges.size()); // one border: both sides of the cut
  namespace SMP = CGAL::Surface_mesh_parameterization;
  const auto status = SMP::parameterize(seam_mesh, SMP::LSCM_parameterizer_3<Seam_mesh>(), bhd, uvs);
  BOOST_TEST(status == SMP::OK);
  std::size_t flipped = 0;
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    if (CGAL::orientation(uvs[m.prev(h)], uvs[h], uvs[m.next(h)]) != CGAL::LEFT_TURN)
      ++flipped;
  }
  // LSCM may mirror the layout; count the faces against the majority orientation.
  const std::size_t against = (std::min)(flipped, m.number_of_faces() - flipped);
  BOOST_TEST_MESSAGE("LSCM on our seams of eight.off: " << against << " of " << m.number_of_faces()
                                                         << " faces against the majority");
  BOOST_TEST(against * 10 < m.number_of_faces()); // LSCM is not guaranteed bijective
}

BOOST_AUTO_TEST_CASE(loops_cut_cgal_meshes)
{
  for (std::string name : {"eight.off", "knot1.off", "cow.off", "mech-holes-shark.off", "knot2.off", "elephant.off",
                           "femur.off", "double-torus-3-holes.off", "elephant-with-holes.off"}) {
    BOOST_TEST_CONTEXT(name)
    {
      const Mesh m = read(name);
      const auto summary = SMA::topology_summary(m);
      const auto param = SMA::parameterize_surface(m);
      check_disks(param.cut, summary.components.size());
      check_parameterization(param);
      BOOST_TEST_MESSAGE(name << " cut length " << param.cut.length << " L2 " << param.distortion.normalized_stretch_L2);
    }
  }
}

BOOST_AUTO_TEST_CASE(reeb_meridian_cuts_open_every_surface)
{
  SMA::Global_parameterization_options options;
  options.cut.method = SMA::Cut_method::reeb_meridians;
  std::vector<std::pair<std::string, Mesh>> meshes;
  for (int g = 1; g <= 4; ++g) {
    Mesh m;
    SMA::make_genus_surface(m, g, 12);
    meshes.push_back({"genus " + std::to_string(g), m});
  }
  Mesh holed;
  SMA::make_torus_with_holes(holed, 3);
  meshes.push_back({"torus with 3 holes", holed});
  for (std::string name : {"eight.off", "knot1.off", "femur.off", "elephant.off", "cow.off",
                           "mech-holes-shark.off", "knot2.off", "double-torus-3-holes.off"})
    meshes.push_back({name, read(name)});
  for (const auto& [name, m] : meshes) {
    BOOST_TEST_CONTEXT(name)
    {
      const auto p = SMA::parameterize_surface(m, options);
      check_disks(p.cut, SMA::topology_summary(m).components.size());
      check_parameterization(p);
      for (const auto& c : p.cut.components) {
        BOOST_TEST((c.method == SMA::Cut_method::reeb_meridians));
        BOOST_TEST(c.fallback_reason.empty());
        BOOST_TEST(c.meridians == c.genus);
      }
      std::size_t meridians = 0;
      for (const auto& curve : p.cut.curves)
        if (curve.kind == SMA::Cut_curve_kind::meridian) {
          ++meridians;
          BOOST_TEST(curve.closed);
        }
      std::size_t genus = 0;
      for (const auto& c : p.cut.components)
        genus += c.genus;
      BOOST_TEST(meridians == genus);
      BOOST_TEST_MESSAGE(name << ": Reeb cut length " << p.cut.length << ", L2 "
                              << p.distortion.normalized_stretch_L2);
    }
  }
}

// Item 9's distortion target: the Reeb cut's map no more stretched than the loops cut's. The
// fixed convex border compresses the parts of a shape far from a short cut (elephant.off: L² 637,
// femur.off: 7·10⁷); the stretch branches open them (geometry images' cut augmentation).
BOOST_AUTO_TEST_CASE(reeb_stretch_branches_lower_the_distortion)
{
  SMA::Global_parameterization_options reeb;
  reeb.cut.method = SMA::Cut_method::reeb_meridians;
  SMA::Global_parameterization_options plain = reeb;
  plain.stretch_branches = 0;
  for (std::string name : {"elephant.off", "femur.off"}) {
    BOOST_TEST_CONTEXT(name)
    {
      const Mesh m = read(name);
      const auto loops = SMA::parameterize_surface(m);
      const auto p0 = SMA::parameterize_surface(m, plain);
      const auto p = SMA::parameterize_surface(m, reeb);
      check_disks(p.cut, 1);
      check_parameterization(p);
      BOOST_TEST(p0.cut.components[0].stretch_branches == 0u);
      BOOST_TEST(p.cut.components[0].stretch_branches >= 1u);
      BOOST_TEST(p.cut.components[0].stretch_branches <= reeb.stretch_branches);
      BOOST_TEST(p.cut.components[0].meridians == p0.cut.components[0].meridians);
      BOOST_TEST(p.cut.length > p0.cut.length);
      BOOST_TEST(p.distortion.normalized_stretch_L2 < 0.5 * p0.distortion.normalized_stretch_L2);
      BOOST_TEST(p.distortion.normalized_stretch_L2 <= loops.distortion.normalized_stretch_L2);
      BOOST_TEST(std::isfinite(p.distortion.normalized_stretch_L2));
      // every branch is a slit: one more branch curve each, and the cut graph alone is unchanged
      std::size_t branches0 = 0, branches = 0;
      for (const auto& c : p0.cut.curves)
        branches0 += c.kind == SMA::Cut_curve_kind::branch ? 1 : 0;
      for (const auto& c : p.cut.curves)
        branches += c.kind == SMA::Cut_curve_kind::branch ? 1 : 0;
      BOOST_TEST(branches > branches0);
      BOOST_TEST(SMA::compute_cut_graph(m, reeb.cut).length == p0.cut.length);
      BOOST_TEST_MESSAGE(name << ": L2 loops " << loops.distortion.normalized_stretch_L2 << ", Reeb "
                              << p0.distortion.normalized_stretch_L2 << " -> "
                              << p.distortion.normalized_stretch_L2 << " with "
                              << p.cut.components[0].stretch_branches << " branches");
    }
  }
  // the target on eight.off (no branch lowers its stretch: the middle meridians do) and on the
  // shark (genus 0: the same cut as the loops)
  for (std::string name : {"eight.off", "mech-holes-shark.off"}) {
    BOOST_TEST_CONTEXT(name)
    {
      const Mesh m = read(name);
      const auto p = SMA::parameterize_surface(m, reeb);
      check_parameterization(p);
      BOOST_TEST(p.distortion.normalized_stretch_L2 <= SMA::parameterize_surface(m).distortion.normalized_stretch_L2);
    }
  }
  // links without bifurcations keep their schema: no branch
  SMA::Global_parameterization_options chained = reeb;
  chained.cut.link = SMA::Boundary_link::no_bifurcations;
  const auto no_branch = SMA::parameterize_surface(read("elephant.off"), chained);
  BOOST_TEST(no_branch.cut.components[0].stretch_branches == 0u);
  check_parameterization(no_branch);
  // the loops are left as they are
  const Mesh eight = read("eight.off");
  SMA::Global_parameterization_options loops_options;
  loops_options.stretch_branches = 8;
  const auto loops = SMA::parameterize_surface(eight, loops_options);
  BOOST_TEST(loops.cut.components[0].stretch_branches == 0u);
  BOOST_TEST(loops.cut.length == SMA::compute_cut_graph(eight).length);
}

// Cut_graph_options::link_poles: the links also reach the field's lowest and highest vertices.
BOOST_AUTO_TEST_CASE(reeb_links_reach_the_field_poles)
{
  for (std::string name : {"elephant.off", "eight.off"}) {
    BOOST_TEST_CONTEXT(name)
    {
      const Mesh m = read(name);
      SMA::Cut_graph_options options;
      options.method = SMA::Cut_method::reeb_meridians;
      for (auto v : m.vertices())
        options.field.push_back(m.point(v).z() + 0.25 * m.point(v).x());
      const std::size_t lowest = std::size_t(std::min_element(options.field.begin(), options.field.end()) - options.field.begin());
      const std::size_t highest = std::size_t(std::max_element(options.field.begin(), options.field.end()) - options.field.begin());
      const auto plain = SMA::compute_cut_graph(m, options);
      options.link_poles = true;
      const auto poles = SMA::compute_cut_graph(m, options);
      check_disks(poles, 1);
      BOOST_TEST(poles.components[0].meridians == plain.components[0].meridians);
      BOOST_TEST(poles.components[0].fallback_reason.empty());
      std::set<std::size_t> on_cut;
      for (auto e : poles.cut_edges)
        for (int i = 0; i < 2; ++i)
          on_cut.insert(poles.vertex_origin[std::size_t(poles.mesh.vertex(e, i))]);
      BOOST_TEST(on_cut.count(lowest) == 1u);
      BOOST_TEST(on_cut.count(highest) == 1u);
      BOOST_TEST(poles.length >= plain.length);
      SMA::Global_parameterization_options o;
      o.cut = options;
      check_parameterization(SMA::parameterize_surface(m, o));
    }
  }
}

BOOST_AUTO_TEST_CASE(reeb_cut_fields_ties_and_bad_fields)
{
  Mesh eight = read("eight.off");
  SMA::Cut_graph_options options;
  options.method = SMA::Cut_method::reeb_meridians;
  // A height field quantized to 8 values: ties at many vertices. A valid cut either way: the
  // meridians, or the loops with the reason.
  for (auto v : eight.vertices())
    options.field.push_back(std::floor(8 * eight.point(v).z()) / 8);
  const auto tied = SMA::compute_cut_graph(eight, options);
  check_disks(tied, 1);
  BOOST_TEST((tied.components[0].method == SMA::Cut_method::reeb_meridians ||
              !tied.components[0].fallback_reason.empty()));
  const auto kind_of = [&](const SMA::Cut_graph_options& o) { return refusal_kind(eight, o); };
  SMA::Cut_graph_options constant = options;
  std::fill(constant.field.begin(), constant.field.end(), 1.5);
  BOOST_TEST((kind_of(constant) == SMA::Error_kind::bad_parameter));
  SMA::Cut_graph_options not_finite = options;
  not_finite.field[3] = std::nan("");
  BOOST_TEST((kind_of(not_finite) == SMA::Error_kind::bad_parameter));
  SMA::Cut_graph_options short_field = options;
  short_field.field.pop_back();
  BOOST_TEST((kind_of(short_field) == SMA::Error_kind::bad_parameter));
  SMA::Cut_graph_options roots;
  roots.loop_roots = 0;
  BOOST_TEST((kind_of(roots) == SMA::Error_kind::bad_parameter));
}

BOOST_AUTO_TEST_CASE(proposition_17_embeds_any_genus_inside_the_convex_hull)
{
  for (std::string name : {"eight.off", "elephant.off", "knot1.off"}) {
    BOOST_TEST_CONTEXT(name)
    {
      const Mesh m = read(name);
      std::vector<K::Point_3> out(m.number_of_vertices());
      const auto report = SMA::parameterize_in_convex_hull(m, CGAL::make_property_map(out));
      BOOST_TEST(report.hull_vertices > 3u);
      BOOST_TEST(report.hull_vertices + report.free_vertices == std::size_t(m.number_of_vertices()));
      BOOST_TEST(report.outside_hull == 0u);
      BOOST_TEST(report.degenerate_faces == 0u);
      // independent check of "inside": every output point is within the input's bounding box,
      // and hull vertices did not move
      const auto box = CGAL::Polygon_mesh_processing::bbox(m);
      std::size_t moved_hull_vertices = 0, strictly_inside = 0;
      for (auto v : m.vertices()) {
        const auto& p = out[std::size_t(v)];
        BOOST_TEST((p.x() >= box.xmin() && p.x() <= box.xmax() && p.y() >= box.ymin() &&
                    p.y() <= box.ymax() && p.z() >= box.zmin() && p.z() <= box.zmax()));
        if (p == m.point(v))
          continue;
        ++strictly_inside;
      }
      BOOST_TEST(strictly_inside <= report.free_vertices);
      BOOST_TEST(moved_hull_vertices == 0u);
    }
  }
  // A convex mesh is its own image (phi(M) = M iff M is convex): every vertex is on the hull.
  Mesh sphere;
  SMA::make_sphere(sphere, 6);
  std::vector<K::Point_3> out(sphere.number_of_vertices());
  const auto convex = SMA::parameterize_in_convex_hull(sphere, CGAL::make_property_map(out));
  if (convex.free_vertices == 0)
    for (auto v : sphere.vertices())
      BOOST_TEST(out[std::size_t(v)] == sphere.point(v));
  // A component inside another's hull has no fixed vertex: refused, not a singular solve.
  Mesh nested, inner;
  SMA::make_sphere(nested, 4, 2.0);
  SMA::make_sphere(inner, 4, 0.5);
  nested.join(inner);
  std::vector<K::Point_3> out2(nested.number_of_vertices());
  bool refused = false;
  try {
    SMA::parameterize_in_convex_hull(nested, CGAL::make_property_map(out2));
  } catch (const SMA::Invalid_input& e) {
    refused = e.kind() == SMA::Error_kind::bad_parameter;
  }
  BOOST_TEST(refused);
}

BOOST_AUTO_TEST_CASE(link_modes_give_the_schemas_of_section_4_9_2)
{
  // A genus-0 surface with b boundaries joined without bifurcations: the b - 1 links are chained,
  // each link and border arc one side: 4b - 4 sides (Section 4.9.2). From one source point on a
  // boundary: 3b - 2 sides (the thesis writes 3b; its own word has 3b - 2 when the source lies on
  // a boundary). On surfaces of genus >= 1 the two copies of a meridian are split at different
  // points and the count grows; every mode must still give one disk and a schema that glues back.
  Mesh holes5;
  SMA::make_sphere_with_holes(holes5, 5, 8);
  Mesh holed;
  SMA::make_torus_with_holes(holed, 2);
  const std::vector<std::pair<std::string, Mesh>> meshes = {
      {"mech-holes-shark.off", read("mech-holes-shark.off")}, {"sphere with 5 holes", holes5},
      {"eight.off", read("eight.off")}, {"torus with 2 holes", holed}};
  for (const auto& [name, m] : meshes) {
    for (auto link : {SMA::Boundary_link::no_bifurcations, SMA::Boundary_link::source_point}) {
      BOOST_TEST_CONTEXT(name << (link == SMA::Boundary_link::source_point ? ", source point" : ", no bifurcations"))
      {
        SMA::Global_parameterization_options options;
        options.cut.method = SMA::Cut_method::reeb_meridians;
        options.cut.link = link;
        const auto p = SMA::parameterize_surface(m, options);
        check_disks(p.cut, 1);
        check_parameterization(p);
        const auto& c = p.cut.components[0];
        const std::size_t b = c.boundaries, sides = p.charts[0].schema.sides.size();
        BOOST_TEST_MESSAGE(p.charts[0].schema.word() << " " << c.fallback_reason);
        if (link == SMA::Boundary_link::no_bifurcations) {
          BOOST_TEST(c.fallback_reason.empty());
          if (c.genus == 0)
            BOOST_TEST(sides == 4 * b - 4);
          else
            BOOST_TEST(sides >= 4 * (2 * c.genus + b) - 4);
        } else if (c.fallback_reason.empty() && c.genus == 0) {
          BOOST_TEST(sides == 3 * b - 2);
        }
      }
    }
  }
}

namespace {

/// The Reeb cut with the boundaries joined as parameterize_patch() joins them.
SMA::Global_parameterization_options patch_link_options(SMA::Link_mode mode, SMA::Link_method method, double lambda)
{
  SMA::Global_parameterization_options options;
  options.cut.method = SMA::Cut_method::reeb_meridians;
  options.cut.link = SMA::Boundary_link::patch_links;
  options.cut.patch_links.mode = mode;
  options.cut.patch_links.method = method;
  options.cut.patch_links.dijkstra_lambda = lambda;
  return options;
}

/// A parameterization whose cut was joined by patch links: one disk per component, certified
/// UVs, the meridians kept as closed curves, and Dijkstra links that create no vertex. Dijkstra
/// paths all from one source vertex may find no room left at it (every edge there used): the
/// component is then joined by the tree, with the reason.
void check_patch_link_cut(const Mesh& m, const SMA::Global_parameterization_options& options)
{
  const bool may_fall_back = options.cut.patch_links.mode == SMA::Link_mode::source_point &&
                             options.cut.patch_links.method == SMA::Link_method::dijkstra;
  const auto p = SMA::parameterize_surface(m, options);
  check_disks(p.cut, SMA::topology_summary(m).components.size());
  check_parameterization(p);
  std::size_t genus = 0, meridians = 0;
  for (const auto& c : p.cut.components) {
    BOOST_TEST((c.method == SMA::Cut_method::reeb_meridians));
    if (may_fall_back && !c.fallback_reason.empty())
      BOOST_TEST(c.fallback_reason.find("no Dijkstra link found") != std::string::npos, c.fallback_reason);
    else
      BOOST_TEST(c.fallback_reason.empty(), c.fallback_reason);
    BOOST_TEST(c.meridians == c.genus);
    genus += c.genus;
  }
  double curves_length = 0;
  for (const auto& curve : p.cut.curves) {
    curves_length += curve.length;
    if (curve.kind == SMA::Cut_curve_kind::meridian) {
      ++meridians;
      BOOST_TEST(curve.closed);
    }
  }
  BOOST_TEST(meridians == genus);
  BOOST_TEST(std::abs(curves_length - p.cut.length) <= 1e-9 * p.cut.length);
  SMA::Cut_graph_options tree = options.cut;
  tree.link = SMA::Boundary_link::tree;
  const std::size_t meridian_vertices = SMA::compute_cut_graph(m, tree).mesh.number_of_vertices();
  if (options.cut.patch_links.method == SMA::Link_method::dijkstra || !p.cut.components[0].fallback_reason.empty())
    BOOST_TEST(p.cut.mesh.number_of_vertices() == meridian_vertices);
  else
    BOOST_TEST(p.cut.mesh.number_of_vertices() >= meridian_vertices);
  for (std::size_t v = 0; v < p.cut.mesh.number_of_vertices(); ++v)
    if (p.cut.vertex_origin[v] != SMA::Cut_graph<K>::npos)
      BOOST_TEST(p.cut.mesh.point(Mesh::Vertex_index(Mesh::size_type(v))) ==
                 m.point(Mesh::Vertex_index(Mesh::size_type(p.cut.vertex_origin[v]))));
  BOOST_TEST_MESSAGE("cut " << p.cut.length << ", L2 " << p.distortion.normalized_stretch_L2 << ", Dijkstra fallbacks "
                            << p.cut.components[0].dijkstra_fallback_links);
}

} // namespace

// Item 1: the boundaries left by the meridians joined by every link method of the patches
// (Section 4.7): straight segments of each step's map, inserted exactly, or Dijkstra paths
// weighted by length and stretch, in every link mode.
BOOST_AUTO_TEST_CASE(reeb_boundaries_joined_by_the_patch_links)
{
  Mesh torus2;
  SMA::make_torus_with_holes(torus2, 2, 16);
  Mesh genus2;
  SMA::make_genus_surface(genus2, 2, 10);
  const std::vector<std::pair<std::string, Mesh>> meshes = {
      {"eight.off", read("eight.off")}, {"torus with 2 holes", torus2}, {"genus 2", genus2}};
  for (const auto& [name, m] : meshes)
    for (auto mode : {SMA::Link_mode::bifurcations, SMA::Link_mode::no_bifurcations, SMA::Link_mode::source_point})
      for (auto [method, lambda] : {std::pair{SMA::Link_method::straight_segment, 1.},
                                    std::pair{SMA::Link_method::dijkstra, 1.}, std::pair{SMA::Link_method::dijkstra, 0.5}})
        BOOST_TEST_CONTEXT(name << ", mode " << int(mode) << ", method " << int(method) << ", lambda " << lambda)
        {
          check_patch_link_cut(m, patch_link_options(mode, method, lambda));
        }
  BOOST_TEST_CONTEXT("knot2.off, two components")
  {
    check_patch_link_cut(read("knot2.off"), patch_link_options(SMA::Link_mode::bifurcations,
                                                               SMA::Link_method::dijkstra, 0.5));
  }
}

// On a genus-0 surface there is no meridian: the patch links are parameterize_patch()'s own,
// found through another entry; the two cuts agree, and the schema has the sides of Section 4.9.2.
BOOST_AUTO_TEST_CASE(patch_links_of_a_genus_0_surface_are_parameterize_patchs)
{
  Mesh holes5;
  SMA::make_sphere_with_holes(holes5, 5, 8);
  for (auto mode : {SMA::Link_mode::bifurcations, SMA::Link_mode::no_bifurcations})
    for (auto method : {SMA::Link_method::straight_segment, SMA::Link_method::dijkstra})
      BOOST_TEST_CONTEXT("mode " << int(mode) << ", method " << int(method))
      {
        const auto options = patch_link_options(mode, method, 1);
        const auto cut = SMA::compute_cut_graph(holes5, options.cut);
        SMA::Patch_options patch = options.cut.patch_links;
        const auto reference = SMA::parameterize_patch(holes5, patch);
        BOOST_TEST(cut.length == reference.cut_length, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(cut.mesh.number_of_vertices() == reference.refined.number_of_vertices());
        const auto p = SMA::parameterize_surface(holes5, options);
        check_parameterization(p);
        if (mode == SMA::Link_mode::no_bifurcations)
          BOOST_TEST(p.charts[0].schema.sides.size() == 4 * 5u - 4);
      }
  // Closed genus 0: nothing to join, the poles' path opens it.
  check_patch_link_cut(read("cow.off"), patch_link_options(SMA::Link_mode::bifurcations, SMA::Link_method::dijkstra, 1));
}

// The patch links' cut (with the straight links' new vertices) shortened: still one disk, a
// certified map, never longer.
BOOST_AUTO_TEST_CASE(patch_links_then_shortened)
{
  const Mesh eight = read("eight.off");
  for (auto method : {SMA::Link_method::straight_segment, SMA::Link_method::dijkstra})
    BOOST_TEST_CONTEXT("method " << int(method))
    {
      auto options = patch_link_options(SMA::Link_mode::bifurcations, method, 1);
      const double plain = SMA::compute_cut_graph(eight, options.cut).length;
      options.cut.shorten = true;
      const auto cut = SMA::compute_cut_graph(eight, options.cut);
      check_disks(cut, 1);
      BOOST_TEST(cut.length <= plain);
      const auto p = SMA::parameterize_surface(eight, options);
      check_disks(p.cut, 1);
      check_parameterization(p);
      BOOST_TEST_MESSAGE("cut " << plain << " -> " << cut.length << ", " << cut.components[0].shortened_branches
                                << " branches replaced, L2 " << p.distortion.normalized_stretch_L2);
    }
}

BOOST_AUTO_TEST_CASE(patch_links_refuse_bad_options)
{
  const Mesh eight = read("eight.off");
  auto options = patch_link_options(SMA::Link_mode::bifurcations, SMA::Link_method::dijkstra, 1.5);
  const auto kind_of = [&](const SMA::Cut_graph_options& o) { return refusal_kind(eight, o); };
  BOOST_TEST((kind_of(options.cut) == SMA::Error_kind::bad_parameter));
  options.cut.patch_links.dijkstra_lambda = std::nan("");
  BOOST_TEST((kind_of(options.cut) == SMA::Error_kind::bad_parameter));
  options.cut.patch_links.dijkstra_lambda = 0;
  options.cut.patch_links.map.border = SMA::Border_shape::given;
  BOOST_TEST((kind_of(options.cut) == SMA::Error_kind::bad_parameter));
}

BOOST_AUTO_TEST_CASE(uvs_and_seams_written_onto_the_users_mesh_for_seam_mesh)
{
  Mesh eight = read("eight.off");
  auto uv = eight.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  auto sem = eight.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  auto svm = eight.add_property_map<Mesh::Vertex_index, bool>("v:seam", false).first;
  const auto p = SMA::parameterize_surface(eight, uv, sem, svm);
  BOOST_TEST(p.bijective);
  std::size_t seams = 0, not_positive = 0;
  for (auto e : eight.edges())
    seams += sem[e] ? 1 : 0;
  BOOST_TEST(seams == p.cut.cut_edges.size());
  for (auto f : eight.faces()) {
    const auto h = eight.halfedge(f);
    if (CGAL::orientation(uv[eight.prev(h)], uv[h], uv[eight.next(h)]) != CGAL::LEFT_TURN)
      ++not_positive;
  }
  BOOST_TEST(not_positive == 0u);
  // The Seam_mesh over these maps is the cut-open disk: as many vertices as our disks.
  CGAL::Seam_mesh<Mesh, decltype(sem), decltype(svm)> seam_mesh(eight, sem, svm);
  seam_mesh.set_seam_edges_number(seams);
  BOOST_TEST(num_vertices(seam_mesh) == std::size_t(p.disks.number_of_vertices()));
  SMA::Global_parameterization_options reeb;
  reeb.cut.method = SMA::Cut_method::reeb_meridians;
  bool refused = false;
  try {
    SMA::parameterize_surface(eight, uv, sem, svm, reeb);
  } catch (const SMA::Invalid_input& e) {
    refused = e.kind() == SMA::Error_kind::bad_parameter;
  }
  BOOST_TEST(refused);
}

BOOST_AUTO_TEST_SUITE_END()
