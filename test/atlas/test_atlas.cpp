// Tests of atlas.h (thesis Section 4.7.2, the graph-based atlas): surfaces sliced by exact
// iso-contours of the height into bands, each connected band a patch; every property of the
// atlas is checked by an independent computation on its outputs.

#include <boost/test/unit_test.hpp>

#include "test_data.h"

#include <CGAL/Surface_mesh_analysis/atlas.h>
#include <CGAL/Surface_mesh_analysis/isocontours.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

BOOST_AUTO_TEST_SUITE(atlas)

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Point_2 = K::Point_2;
using Mesh = CGAL::Surface_mesh<Point>;
using Atlas = SMA::Atlas<K>;

namespace {

/// A sliced surface: the mesh with the contours inserted and the patch of every face.
struct Sliced
{
  Mesh mesh;
  Mesh::Property_map<Mesh::Face_index, std::size_t> patch;
  std::size_t patches = 0;
};

/// Inserts the contours of the coordinate `axis` at `levels` into a copy of `input`, and makes
/// each edge-connected component of the faces between two consecutive levels a patch.
Sliced slice(const Mesh& input, int axis, std::vector<double> levels)
{
  Sliced s;
  s.mesh = input;
  auto field = s.mesh.add_property_map<Mesh::Vertex_index, double>("v:height", 0).first;
  for (auto v : s.mesh.vertices())
    field[v] = CGAL::to_double(s.mesh.point(v)[axis]);
  SMA::insert_isocontours(s.mesh, field, levels);
  std::sort(levels.begin(), levels.end());
  // The band of a face: the levels below the mean of its values (its vertices lie in one band).
  std::vector<std::size_t> band(s.mesh.number_of_faces());
  for (auto f : s.mesh.faces()) {
    double mean = 0;
    for (auto v : CGAL::vertices_around_face(s.mesh.halfedge(f), s.mesh))
      mean += field[v] / 3;
    band[std::size_t(f)] = std::size_t(std::lower_bound(levels.begin(), levels.end(), mean) - levels.begin());
  }
  s.patch = s.mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", std::size_t(-1)).first;
  for (auto seed : s.mesh.faces()) {
    if (s.patch[seed] != std::size_t(-1))
      continue;
    std::vector<Mesh::Face_index> stack{seed};
    s.patch[seed] = s.patches;
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      for (auto h : CGAL::halfedges_around_face(s.mesh.halfedge(f), s.mesh)) {
        const auto g = s.mesh.face(s.mesh.opposite(h));
        if (g != Mesh::null_face() && s.patch[g] == std::size_t(-1) && band[std::size_t(g)] == band[std::size_t(f)]) {
          s.patch[g] = s.patches;
          stack.push_back(g);
        }
      }
    }
    ++s.patches;
  }
  return s;
}

/// Genus and boundary count of every patch, computed on a copy of its faces.
std::vector<std::pair<long, std::size_t>> patch_topology(const Sliced& s)
{
  std::vector<std::pair<long, std::size_t>> result;
  for (std::size_t p = 0; p < s.patches; ++p) {
    Mesh m;
    std::map<Mesh::Vertex_index, Mesh::Vertex_index> copy;
    for (auto f : s.mesh.faces())
      if (s.patch[f] == p) {
        std::vector<Mesh::Vertex_index> vs;
        for (auto v : CGAL::vertices_around_face(s.mesh.halfedge(f), s.mesh)) {
          if (!copy.count(v))
            copy[v] = m.add_vertex(s.mesh.point(v));
          vs.push_back(copy[v]);
        }
        m.add_face(vs);
      }
    const auto t = SMA::topology_summary(m);
    result.push_back({t.genus, t.boundaries.size()});
  }
  return result;
}

double triangle_area(const Point& a, const Point& b, const Point& c)
{
  return std::sqrt(CGAL::to_double(CGAL::squared_area(a, b, c)));
}

/// The faces of `disks` of chart c.
std::vector<Mesh::Face_index> chart_faces(const Atlas& atlas, std::size_t c)
{
  std::vector<Mesh::Face_index> faces;
  for (auto f : atlas.disks.faces())
    if (atlas.face_chart[std::size_t(f)] == c)
      faces.push_back(f);
  return faces;
}

/// Every assertion of the issue, each computed here from the outputs.
void check_atlas(const Sliced& s, const Atlas& atlas, bool expect_bijective = true)
{
  const Mesh& in = s.mesh;
  BOOST_REQUIRE_EQUAL(atlas.charts.size(), s.patches);
  BOOST_REQUIRE_EQUAL(atlas.face_chart.size(), atlas.mesh.number_of_faces());
  BOOST_REQUIRE_EQUAL(atlas.disks.number_of_faces(), atlas.mesh.number_of_faces());
  // Every input face in exactly one chart, that of its patch, and covered exactly (area).
  std::vector<double> covered(in.number_of_faces(), 0);
  for (auto f : atlas.mesh.faces()) {
    const std::size_t origin = atlas.face_origin[std::size_t(f)];
    BOOST_REQUIRE_LT(origin, in.number_of_faces());
    BOOST_CHECK_EQUAL(atlas.face_chart[std::size_t(f)], s.patch[Mesh::Face_index(Mesh::size_type(origin))]);
    const auto h = atlas.mesh.halfedge(f);
    covered[origin] += triangle_area(atlas.mesh.point(atlas.mesh.source(h)), atlas.mesh.point(atlas.mesh.target(h)),
                                     atlas.mesh.point(atlas.mesh.target(atlas.mesh.next(h))));
  }
  for (auto f : in.faces()) {
    const auto h = in.halfedge(f);
    const double area = triangle_area(in.point(in.source(h)), in.point(in.target(h)), in.point(in.target(in.next(h))));
    BOOST_CHECK_SMALL(covered[std::size_t(f)] - area, 1e-9 * area + 1e-15);
  }
  // The glued mesh has the topology of the input.
  const auto t_in = SMA::topology_summary(in), t_out = SMA::topology_summary(atlas.mesh);
  BOOST_CHECK_EQUAL(t_out.genus, t_in.genus);
  BOOST_CHECK_EQUAL(t_out.boundaries.size(), t_in.boundaries.size());
  BOOST_CHECK_EQUAL(t_out.components.size(), t_in.components.size());

  // Certification recounted: every UV triangle turns left (exact), boxes from the UVs.
  std::vector<std::array<double, 4>> boxes;
  for (std::size_t c = 0; c < atlas.charts.size(); ++c) {
    std::size_t left = 0;
    std::array<double, 4> box{{HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
    const auto faces = chart_faces(atlas, c);
    BOOST_CHECK_EQUAL(faces.size(), atlas.charts[c].faces);
    for (auto f : faces) {
      std::vector<Point_2> uv;
      for (auto v : CGAL::vertices_around_face(atlas.disks.halfedge(f), atlas.disks)) {
        uv.push_back(atlas.disk_uv[std::size_t(v)]);
        box = {std::min(box[0], uv.back().x()), std::min(box[1], uv.back().y()),
               std::max(box[2], uv.back().x()), std::max(box[3], uv.back().y())};
      }
      left += CGAL::orientation(uv[0], uv[1], uv[2]) == CGAL::LEFT_TURN ? 1 : 0;
    }
    if (expect_bijective) {
      BOOST_CHECK_EQUAL(left, faces.size());
      BOOST_CHECK(atlas.charts[c].bijective);
    } else if (left != faces.size()) {
      BOOST_CHECK(!atlas.charts[c].bijective);
    }
    BOOST_CHECK_EQUAL(atlas.charts[c].flipped_faces + atlas.charts[c].degenerate_faces, faces.size() - left);
    BOOST_CHECK(box[0] >= 0 && box[1] >= 0 && box[2] <= 1 && box[3] <= 1);
    boxes.push_back(box);
  }
  for (std::size_t a = 0; a < boxes.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      BOOST_CHECK(boxes[a][2] < boxes[b][0] || boxes[b][2] < boxes[a][0] || boxes[a][3] < boxes[b][1] ||
                  boxes[b][3] < boxes[a][1]);
  if (expect_bijective)
    BOOST_CHECK(atlas.bijective);

  // Shared boundaries: every border segment of a chart's disk (a pair of 3D points) is either on
  // the input's boundary, or a link (twice in its own chart), or in exactly one other chart,
  // adjacent to it in the input: then both sides are the same polyline of 3D points.
  std::map<std::pair<Point, Point>, std::vector<std::size_t>> segments;
  for (auto h : atlas.disks.halfedges())
    if (atlas.disks.is_border(h)) {
      Point a = atlas.disks.point(atlas.disks.source(h)), b = atlas.disks.point(atlas.disks.target(h));
      if (b < a)
        std::swap(a, b);
      segments[{a, b}].push_back(atlas.face_chart[std::size_t(atlas.disks.face(atlas.disks.opposite(h)))]);
    }
  std::set<std::pair<std::size_t, std::size_t>> adjacent_in_input, adjacent_in_atlas;
  for (auto e : in.edges())
    if (!in.is_border(e)) {
      const std::size_t a = s.patch[in.face(in.halfedge(e, 0))], b = s.patch[in.face(in.halfedge(e, 1))];
      if (a != b)
        adjacent_in_input.insert({std::min(a, b), std::max(a, b)});
    }
  double once_length = 0;
  for (const auto& [segment, charts] : segments) {
    BOOST_REQUIRE_LE(charts.size(), 2u);
    if (charts.size() == 1)
      once_length += std::sqrt(CGAL::to_double(CGAL::squared_distance(segment.first, segment.second)));
    else if (charts[0] != charts[1])
      adjacent_in_atlas.insert({std::min(charts[0], charts[1]), std::max(charts[0], charts[1])});
  }
  double input_border_length = 0;
  for (const auto& b : t_in.boundaries)
    input_border_length += b.length;
  BOOST_CHECK_SMALL(once_length - input_border_length, 1e-9 * (1 + input_border_length));
  BOOST_CHECK(adjacent_in_atlas == adjacent_in_input);
  std::set<std::pair<std::size_t, std::size_t>> reported;
  for (const auto& arc : atlas.adjacency)
    reported.insert({arc.first, arc.second});
  BOOST_CHECK(reported == adjacent_in_input);

  // The OBJ reads back: counts of v, vt, f, g; the same faces, the same points.
  std::ostringstream obj;
  SMA::write_atlas_obj(obj, atlas);
  std::istringstream lines(obj.str());
  std::string line;
  std::vector<Point> v;
  std::size_t vt = 0, f = 0, g = 0;
  bool points_match = true;
  while (std::getline(lines, line)) {
    std::istringstream in_line(line);
    std::string tag;
    in_line >> tag;
    if (tag == "v") {
      double x, y, z;
      in_line >> x >> y >> z;
      v.emplace_back(x, y, z);
    } else if (tag == "vt") {
      ++vt;
    } else if (tag == "g") {
      ++g;
    } else if (tag == "f") {
      const auto face = Mesh::Face_index(Mesh::size_type(f++));
      auto dv = CGAL::vertices_around_face(atlas.disks.halfedge(face), atlas.disks).begin();
      std::string corner;
      while (in_line >> corner) {
        const std::size_t slash = corner.find('/');
        const std::size_t pi = std::stoul(corner.substr(0, slash)), ti = std::stoul(corner.substr(slash + 1));
        points_match = points_match && pi >= 1 && pi <= v.size() && v[pi - 1] == atlas.disks.point(*dv) &&
                       ti == std::size_t(*dv) + 1;
        ++dv;
      }
    }
  }
  BOOST_CHECK_EQUAL(v.size(), atlas.mesh.number_of_vertices());
  BOOST_CHECK_EQUAL(vt, atlas.disks.number_of_vertices());
  BOOST_CHECK_EQUAL(f, atlas.mesh.number_of_faces());
  BOOST_CHECK_EQUAL(g, atlas.charts.size());
  BOOST_CHECK(points_match);
}

Mesh sphere()
{
  Mesh m;
  SMA::make_sphere(m, 8);
  return m;
}

template <class F>
void check_refusal(F f, SMA::Error_kind kind, const std::string& words)
{
  try {
    f();
    BOOST_ERROR("no exception; expected " << words);
  } catch (const SMA::Invalid_input& e) {
    BOOST_CHECK(e.kind() == kind);
    BOOST_CHECK_MESSAGE(std::string(e.what()).find(words) != std::string::npos, e.what());
  }
}

} // namespace

// A sphere cut at three heights: two caps (cones) and two bands (cylinders).
BOOST_AUTO_TEST_CASE(sphere_caps_and_bands)
{
  const Sliced s = slice(sphere(), 2, {-0.5013, 0.0517, 0.6021});
  BOOST_REQUIRE_EQUAL(s.patches, 4u);
  const Atlas atlas = SMA::parameterize_atlas(s.mesh, s.patch);
  std::size_t cones = 0, cylinders = 0, shared = 0;
  for (const auto& c : atlas.charts) {
    cones += c.kind == SMA::Patch_kind::cone ? 1 : 0;
    cylinders += c.kind == SMA::Patch_kind::cylinder ? 1 : 0;
    BOOST_CHECK_EQUAL(c.links, c.boundaries - 1);
    shared += c.shared_boundary_vertices;
  }
  BOOST_CHECK_EQUAL(cones, 2u);
  BOOST_CHECK_EQUAL(cylinders, 2u);
  BOOST_CHECK_EQUAL(atlas.adjacency.size(), 3u);
  BOOST_CHECK_GE(shared, 1u); // this configuration exercises the conforming of shared boundaries
  BOOST_TEST_MESSAGE("sphere: " << atlas.mesh.number_of_faces() << " faces, " << shared
                                << " vertices added on shared boundaries, L2 " << atlas.distortion.normalized_stretch_L2);
  check_atlas(s, atlas);
}

// Every weight family of Patch_options; the positive ones must give bijective charts, and for
// harmonic and conformal weights the certification must agree with the recount.
BOOST_AUTO_TEST_CASE(every_weight_family)
{
  const Sliced s = slice(sphere(), 0, {-0.3011, 0.4057});
  for (auto w : {SMA::Weight_type::uniform, SMA::Weight_type::inverse_distance, SMA::Weight_type::shape_preserving,
                 SMA::Weight_type::mean_value, SMA::Weight_type::harmonic, SMA::Weight_type::conformal}) {
    BOOST_TEST_CONTEXT(SMA::to_string(w))
    {
      SMA::Atlas_options options;
      options.patch.map.weights = w;
      const Atlas atlas = SMA::parameterize_atlas(s.mesh, s.patch, options);
      const bool positive = w != SMA::Weight_type::harmonic && w != SMA::Weight_type::conformal;
      check_atlas(s, atlas, positive);
    }
  }
}

// Square borders, Dijkstra links and no-bifurcation links.
BOOST_AUTO_TEST_CASE(patch_options_pass_through)
{
  const Sliced s = slice(sphere(), 1, {-0.4031, 0.3507});
  SMA::Atlas_options options;
  options.patch.map.border = SMA::Border_shape::square;
  check_atlas(s, SMA::parameterize_atlas(s.mesh, s.patch, options));
  options.patch.map.border = SMA::Border_shape::circle;
  options.patch.method = SMA::Link_method::dijkstra;
  check_atlas(s, SMA::parameterize_atlas(s.mesh, s.patch, options));
}

// A genus-2 surface cut across both handles and between them: bodies with three boundaries
// among the patches, each checked to be of genus 0 before use.
BOOST_AUTO_TEST_CASE(genus_2_bodies)
{
  Mesh m;
  SMA::make_genus_surface(m, 2, 10);
  const Sliced s = slice(m, 0, {-0.0113, 0.7519, 1.5127});
  std::size_t bodies = 0;
  for (const auto& [genus, boundaries] : patch_topology(s)) {
    BOOST_REQUIRE_EQUAL(genus, 0);
    BOOST_REQUIRE_GE(boundaries, 1u);
    bodies += boundaries >= 3 ? 1 : 0;
  }
  BOOST_CHECK_GE(bodies, 1u);
  const Atlas atlas = SMA::parameterize_atlas(s.mesh, s.patch);
  std::size_t reported_bodies = 0;
  for (const auto& c : atlas.charts)
    reported_bodies += c.kind == SMA::Patch_kind::body ? 1 : 0;
  BOOST_CHECK_EQUAL(reported_bodies, bodies);
  check_atlas(s, atlas);
}

// A patch that touches itself at a vertex: a sphere without two faces f1, f4 around a vertex v
// that share only v. Its faces form two fans at v; as if v were split it is a disk (chi = 1,
// one boundary), and the two faces are disks. Nothing is cut, so the glued mesh has exactly the
// input's vertices: v is one vertex again.
BOOST_AUTO_TEST_CASE(pinched_patch)
{
  Sliced s;
  s.mesh = sphere();
  s.patch = s.mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
  const auto v = *s.mesh.vertices().begin();
  std::vector<Mesh::Face_index> around;
  for (auto h : CGAL::halfedges_around_target(s.mesh.halfedge(v), s.mesh))
    around.push_back(s.mesh.face(h));
  BOOST_REQUIRE_GE(around.size(), 5u);
  s.patch[around[1]] = 1;
  s.patch[around[3]] = 2;
  s.patches = 3;
  const Atlas atlas = SMA::parameterize_atlas(s.mesh, s.patch);
  BOOST_CHECK_EQUAL(atlas.charts[0].boundaries, 1u);
  BOOST_CHECK(atlas.charts[0].kind == SMA::Patch_kind::cone);
  BOOST_CHECK_EQUAL(atlas.charts[1].faces, 1u);
  BOOST_CHECK_EQUAL(atlas.mesh.number_of_vertices(), s.mesh.number_of_vertices());
  check_atlas(s, atlas);
}

// A real mesh: CGAL's cow (closed, genus 0) in bands of its height.
BOOST_AUTO_TEST_CASE(cow_in_bands)
{
  Mesh cow;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(sma_test::data_path("cow.off"), cow));
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (auto v : cow.vertices()) {
    lo = std::min(lo, cow.point(v).y());
    hi = std::max(hi, cow.point(v).y());
  }
  const Sliced s = slice(cow, 1, {lo + 0.3137 * (hi - lo), lo + 0.6173 * (hi - lo)});
  for (const auto& [genus, boundaries] : patch_topology(s)) {
    BOOST_REQUIRE_EQUAL(genus, 0);
    BOOST_REQUIRE_GE(boundaries, 1u);
  }
  const Atlas atlas = SMA::parameterize_atlas(s.mesh, s.patch);
  BOOST_TEST_MESSAGE("cow: " << s.patches << " patches, " << atlas.mesh.number_of_faces() << " faces, L2 "
                             << atlas.distortion.normalized_stretch_L2);
  check_atlas(s, atlas);
}

// Patches that are not 0-genus surfaces with a boundary, and bad patch ids.
BOOST_AUTO_TEST_CASE(refusals)
{
  Mesh torus;
  SMA::make_torus(torus, 12);
  const Sliced t = slice(torus, 0, {0.7031});
  const auto topology = patch_topology(t);
  std::size_t genus_1 = 0;
  for (const auto& [genus, boundaries] : topology)
    genus_1 += genus == 1 ? 1 : 0;
  BOOST_REQUIRE_EQUAL(genus_1, 1u);
  check_refusal([&] { SMA::parameterize_atlas(t.mesh, t.patch); }, SMA::Error_kind::wrong_topology, "genus 1 and 1 boundaries");

  Mesh closed = sphere();
  auto one = closed.add_property_map<Mesh::Face_index, int>("f:one", 0).first;
  check_refusal([&] { SMA::parameterize_atlas(closed, one); }, SMA::Error_kind::wrong_topology,
                "patch 0 has genus 0 and 0 boundaries");

  // Two caps with one id: not connected.
  Sliced s = slice(sphere(), 2, {-0.5013, 0.6021});
  BOOST_REQUIRE_EQUAL(s.patches, 3u);
  auto merged = s.mesh.add_property_map<Mesh::Face_index, int>("f:merged", 0).first;
  const auto caps = patch_topology(s);
  for (auto f : s.mesh.faces())
    merged[f] = caps[s.patch[f]].second == 1 ? 1 : 0;
  check_refusal([&] { SMA::parameterize_atlas(s.mesh, merged); }, SMA::Error_kind::wrong_topology, "not connected");

  auto negative = s.mesh.add_property_map<Mesh::Face_index, int>("f:negative", -1).first;
  check_refusal([&] { SMA::parameterize_atlas(s.mesh, negative); }, SMA::Error_kind::bad_parameter, "patch id -1");
  auto gap = s.mesh.add_property_map<Mesh::Face_index, int>("f:gap", 0).first;
  for (auto f : s.mesh.faces())
    gap[f] = s.patch[f] == 0 ? 0 : 2;
  check_refusal([&] { SMA::parameterize_atlas(s.mesh, gap); }, SMA::Error_kind::bad_parameter, "no face has patch id 1");
  SMA::Atlas_options options;
  options.chart_gap = 0;
  check_refusal([&] { SMA::parameterize_atlas(s.mesh, s.patch, options); }, SMA::Error_kind::bad_parameter, "chart_gap");
  options = SMA::Atlas_options();
  options.patch.mode = SMA::Link_mode::source_point;
  check_refusal([&] { SMA::parameterize_atlas(s.mesh, s.patch, options); }, SMA::Error_kind::bad_parameter, "source_point");
  // a source vertex names a vertex of one patch: refused as a named parameter too
  check_refusal([&] {
    SMA::parameterize_atlas(s.mesh, s.patch, SMA::Atlas_options(),
                            SMA::named_parameters::source_vertex(*s.mesh.vertices().begin()));
  }, SMA::Error_kind::bad_parameter, "source_vertex");
}

// Any FaceListGraph: the same sliced sphere as a Polyhedron_3, with the patch ids in a map keyed by
// its face handles, gives the same charts (faces, kinds, certification) as the Surface_mesh.
BOOST_AUTO_TEST_CASE(polyhedron_input)
{
  using Polyhedron = CGAL::Polyhedron_3<K>;
  const Sliced s = slice(sphere(), 2, {-0.2017, 0.4513});
  Polyhedron poly;
  std::vector<std::pair<Mesh::Face_index, Polyhedron::Face_handle>> f2f;
  CGAL::copy_face_graph(s.mesh, poly, CGAL::parameters::face_to_face_output_iterator(std::back_inserter(f2f)));
  std::map<Polyhedron::Face_handle, std::size_t> ids;
  for (const auto& [f, g] : f2f)
    ids[g] = s.patch[f];
  const auto from_mesh = SMA::parameterize_atlas(s.mesh, s.patch);
  const auto from_poly = SMA::parameterize_atlas(poly, boost::make_assoc_property_map(ids));
  BOOST_REQUIRE_EQUAL(from_poly.charts.size(), from_mesh.charts.size());
  for (std::size_t c = 0; c < from_mesh.charts.size(); ++c) {
    BOOST_CHECK_EQUAL(from_poly.charts[c].input_faces, from_mesh.charts[c].input_faces);
    BOOST_CHECK(from_poly.charts[c].kind == from_mesh.charts[c].kind);
    BOOST_CHECK(from_poly.charts[c].bijective);
  }
  BOOST_CHECK(from_poly.bijective);
  BOOST_CHECK_EQUAL(from_poly.mesh.number_of_faces(), from_mesh.mesh.number_of_faces());
}

// The input is not modified.
BOOST_AUTO_TEST_CASE(input_not_modified)
{
  const Sliced s = slice(sphere(), 2, {0.1031});
  const Mesh before = s.mesh;
  SMA::parameterize_atlas(s.mesh, s.patch);
  bool same = before.number_of_vertices() == s.mesh.number_of_vertices() &&
              before.number_of_faces() == s.mesh.number_of_faces();
  for (auto v : before.vertices())
    same = same && before.point(v) == s.mesh.point(v);
  BOOST_CHECK(same);
}

BOOST_AUTO_TEST_SUITE_END()
