// Tests of plumber.h (thesis, Section 2.8): known answers on generated bodies with tubes (arms
// found at the first scale above their diameter and ending in caps, a pot's handle, a thin
// torus, a sphere without tube, strict against non-strict mode), legs and trunks of real meshes,
// the invariants of every segmentation, and bad input.

#include <boost/test/unit_test.hpp>

#include "../common/test_data.h"

#include <CGAL/Surface_mesh_analysis/plumber.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Surface_mesh.h>
#include <functional>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <vector>

BOOST_AUTO_TEST_SUITE(plumber)

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Result = SMA::Plumber_result<K>;
using Kind = SMA::Plumber_segment_kind;

namespace {

std::size_t count_kind(const Result& r, Kind kind)
{
  return std::size_t(std::count_if(r.segments.begin(), r.segments.end(), [&](const auto& s) { return s.kind == kind; }));
}

double mean_radius(const SMA::Plumber_segment<K>& s)
{
  return std::accumulate(s.skeleton_radius.begin(), s.skeleton_radius.end(), 0.) / double(s.skeleton_radius.size());
}

// The invariants of every segmentation: every face in exactly one segment (both views agree),
// kinds and their fields consistent, skeletons inside the bounding box with finite radii,
// positive except at a cap's tip.
void check_invariants(const Mesh& tm, const Result& r)
{
  BOOST_REQUIRE_EQUAL(r.face_segment.size(), tm.number_of_faces());
  std::vector<int> seen(tm.number_of_faces(), 0);
  const CGAL::Bbox_3 box = CGAL::bbox_3(tm.points().begin(), tm.points().end());
  auto inside = [&](const Point& p) {
    const double slack = 1e-9;
    return p.x() >= box.xmin() - slack && p.x() <= box.xmax() + slack && p.y() >= box.ymin() - slack &&
           p.y() <= box.ymax() + slack && p.z() >= box.zmin() - slack && p.z() <= box.zmax() + slack;
  };
  bool bodies_started = false;
  for (std::size_t i = 0; i < r.segments.size(); ++i) {
    const auto& s = r.segments[i];
    BOOST_CHECK(!s.faces.empty());
    BOOST_CHECK(std::is_sorted(s.faces.begin(), s.faces.end()));
    for (std::size_t f : s.faces) {
      BOOST_REQUIRE_LT(f, seen.size());
      ++seen[f];
      BOOST_CHECK_EQUAL(r.face_segment[f], i);
    }
    BOOST_CHECK_EQUAL(s.skeleton.size(), s.skeleton_radius.size());
    if (s.kind == Kind::body) {
      bodies_started = true;
      BOOST_CHECK(s.skeleton.empty());
      BOOST_CHECK_EQUAL(s.scale, s.npos);
      continue;
    }
    BOOST_CHECK(!bodies_started); // tubes and caps first
    BOOST_REQUIRE_LT(s.scale, r.radii.size());
    BOOST_CHECK_EQUAL(s.radius, r.radii[s.scale]);
    if (s.kind == Kind::cap) {
      BOOST_REQUIRE_LT(s.tube, i);
      BOOST_CHECK(r.segments[s.tube].kind == Kind::tube);
      BOOST_CHECK_EQUAL(r.segments[s.tube].scale, s.scale);
      BOOST_CHECK_EQUAL(s.skeleton.size(), 2u);
      BOOST_CHECK_EQUAL(s.skeleton_radius.back(), 0.);
    } else {
      BOOST_CHECK_EQUAL(s.tube, s.npos);
      BOOST_CHECK_GE(s.skeleton.size(), 3u); // the medial loop and the medial sphere's two loops
    }
    for (std::size_t k = 0; k < s.skeleton.size(); ++k) {
      BOOST_CHECK(inside(s.skeleton[k]));
      BOOST_CHECK(std::isfinite(s.skeleton_radius[k]));
      if (!(s.kind == Kind::cap && k + 1 == s.skeleton.size()))
        BOOST_CHECK_GT(s.skeleton_radius[k], 0.);
    }
  }
  for (int c : seen)
    BOOST_CHECK_EQUAL(c, 1);
}

Result run(const Mesh& tm, const std::vector<double>& radii, const SMA::Plumber_options& options = {})
{
  Result r = SMA::plumber_segmentation(tm, radii, options);
  check_invariants(tm, r);
  return r;
}

// The face indices holding vertex v.
std::vector<std::size_t> faces_of(const Mesh& tm, Mesh::Vertex_index v)
{
  std::vector<std::size_t> out;
  for (auto f : CGAL::faces_around_target(tm.halfedge(v), tm))
    if (f != Mesh::null_face())
      out.push_back(std::size_t(f));
  return out;
}

Mesh::Vertex_index extreme_vertex(const Mesh& tm, const K::Vector_3& direction)
{
  Mesh::Vertex_index best = *tm.vertices().begin();
  for (auto v : tm.vertices())
    if ((tm.point(v) - CGAL::ORIGIN) * direction > (tm.point(best) - CGAL::ORIGIN) * direction)
      best = v;
  return best;
}

// Number of connected components of the boundary of a face set (its boundary edges' graph).
std::size_t boundary_components(const Mesh& tm, const std::vector<std::size_t>& faces)
{
  std::set<std::size_t> in(faces.begin(), faces.end());
  std::map<std::size_t, std::size_t> parent;
  std::function<std::size_t(std::size_t)> find = [&](std::size_t x) {
    return parent[x] == x ? x : parent[x] = find(parent[x]);
  };
  for (auto h : tm.halfedges()) {
    if (tm.is_border(h) || !in.count(std::size_t(tm.face(h))))
      continue;
    const auto o = tm.opposite(h);
    if (!tm.is_border(o) && in.count(std::size_t(tm.face(o))))
      continue;
    const std::size_t a = std::size_t(tm.source(h)), b = std::size_t(tm.target(h));
    if (!parent.count(a))
      parent[a] = a;
    if (!parent.count(b))
      parent[b] = b;
    parent[find(a)] = find(b);
  }
  std::set<std::size_t> roots;
  for (auto& [v, p] : parent)
    roots.insert(find(v));
  return roots.size();
}

// The segments other than `s` that share an edge with it.
std::set<std::size_t> neighbour_segments(const Mesh& tm, const Result& r, std::size_t s)
{
  std::set<std::size_t> out;
  for (auto h : tm.halfedges()) {
    if (tm.is_border(h) || tm.is_border(tm.opposite(h)))
      continue;
    if (r.face_segment[std::size_t(tm.face(h))] == s) {
      const std::size_t t = r.face_segment[std::size_t(tm.face(tm.opposite(h)))];
      if (t != s)
        out.insert(t);
    }
  }
  return out;
}

Mesh read_mesh(const std::string& name)
{
  Mesh tm;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(sma_test::data_path(name), tm));
  return tm;
}

} // namespace

BOOST_AUTO_TEST_CASE(generated_surfaces_are_closed_manifold)
{
  Mesh arms, pot, changing;
  SMA::make_body_with_arms(arms, {0.1, 0.15, 0.2}, 1.2, 12);
  SMA::make_pot(pot, 12, 0.15);
  SMA::make_body_with_arms(changing, {0.12}, 1.6, 12, 1.3);
  for (const Mesh* tm : {&arms, &pot, &changing}) {
    SMA::Surface_requirements closed;
    closed.allow_degenerate_faces = false;
    closed.require_closed = true;
    closed.require_connected = true;
    SMA::check_surface_mesh(*tm, closed);
    BOOST_CHECK(CGAL::Polygon_mesh_processing::is_outward_oriented(*tm));
  }
  BOOST_CHECK_EQUAL(SMA::euler_characteristic(arms), 2);
  BOOST_CHECK_EQUAL(SMA::euler_characteristic(changing), 2);
  BOOST_CHECK_EQUAL(SMA::euler_characteristic(pot), 0);
  BOOST_CHECK_EQUAL(SMA::genus(pot), 1);
  // The arms reach out to 1 + length + radius (the tip), the body has radius 1.
  const double tip = std::sqrt(CGAL::squared_distance(arms.point(extreme_vertex(arms, {0, 0, 1})), Point(CGAL::ORIGIN)));
  BOOST_CHECK_CLOSE(tip, std::cos(std::asin(0.1)) + 1.2 + 0.1, 1.);
  Mesh bad;
  BOOST_CHECK_THROW(SMA::make_body_with_arms(bad, {0.6}), SMA::Invalid_input);
  BOOST_CHECK_THROW(SMA::make_body_with_arms(bad, {}), SMA::Invalid_input);
  BOOST_CHECK_THROW(SMA::make_pot(bad, 12, 0.5), SMA::Invalid_input);
}

BOOST_AUTO_TEST_CASE(arms_are_tubes_ending_in_caps_at_the_scale_above_their_diameter)
{
  Mesh tm;
  const std::vector<double> arm_radii{0.1, 0.15, 0.2};
  SMA::make_body_with_arms(tm, arm_radii, 1.2, 12);
  const std::vector<double> radii{0.15, 0.25, 0.35, 0.45};
  const Result r = run(tm, radii);
  BOOST_CHECK_EQUAL(count_kind(r, Kind::tube), 3u);
  BOOST_CHECK_EQUAL(count_kind(r, Kind::cap), 3u);
  BOOST_CHECK_EQUAL(count_kind(r, Kind::body), 1u);
  // Arm j follows the j-th direction of make_sphere_with_holes() (see make_body_with_arms()).
  const auto directions = SMA::internal::test_surfaces::spread_unit_vectors(3);
  for (std::size_t j = 0; j < arm_radii.size(); ++j) {
    const double a = arm_radii[j];
    const K::Vector_3 d(directions[j][0], directions[j][1], directions[j][2]);
    // The first scale whose sphere goes around the arm: R > 2a.
    const std::size_t expected = std::size_t(std::upper_bound(radii.begin(), radii.end(), 2 * a) - radii.begin());
    std::size_t matches = 0;
    for (const auto& c : r.segments) {
      if (c.kind != Kind::cap)
        continue;
      // The cap's tip: near the arm's end, 1 + 1.2 + a from the centre along d.
      const K::Vector_3 tip = c.skeleton.back() - CGAL::ORIGIN;
      const double along = tip * d;
      if (along < 0.9 * std::sqrt(tip.squared_length()))
        continue;
      ++matches;
      BOOST_CHECK_CLOSE(along, std::cos(std::asin(a)) + 1.2 + a, 5.);
      const auto& tube = r.segments[c.tube];
      BOOST_CHECK_EQUAL(tube.scale, expected);
      // The tube runs along the arm: its median section radius is the arm's.
      std::vector<double> sections = tube.skeleton_radius;
      std::nth_element(sections.begin(), sections.begin() + long(sections.size() / 2), sections.end());
      BOOST_CHECK_CLOSE(sections[sections.size() / 2], a, 15.);
    }
    BOOST_CHECK_EQUAL(matches, 1u);
  }
}

BOOST_AUTO_TEST_CASE(pot_handle_is_one_tube_whose_two_ends_touch_the_body)
{
  Mesh tm;
  SMA::make_pot(tm, 12, 0.15);
  const Result r = run(tm, {0.2, 0.35, 0.5});
  BOOST_REQUIRE_EQUAL(count_kind(r, Kind::tube), 1u);
  BOOST_CHECK_EQUAL(count_kind(r, Kind::cap), 0u);
  BOOST_CHECK_EQUAL(r.segments[0].scale, 1u);
  BOOST_CHECK_CLOSE(mean_radius(r.segments[0]), 0.15, 10.);
  // An H-junction: the tube's boundary is two loops, and all its neighbours are one body.
  BOOST_CHECK_EQUAL(boundary_components(tm, r.segments[0].faces), 2u);
  const auto around = neighbour_segments(tm, r, 0);
  BOOST_REQUIRE_EQUAL(around.size(), 1u);
  BOOST_CHECK(r.segments[*around.begin()].kind == Kind::body);
  // The handle is most of the faces far from the body (the sphere of radius 1).
  std::size_t far = 0, far_in_tube = 0;
  for (auto f : tm.faces()) {
    const Point c = CGAL::centroid(tm.point(tm.source(tm.halfedge(f))), tm.point(tm.target(tm.halfedge(f))),
                                   tm.point(tm.target(tm.next(tm.halfedge(f)))));
    if (std::sqrt(CGAL::squared_distance(c, Point(CGAL::ORIGIN))) > 1.3) {
      ++far;
      far_in_tube += r.face_segment[std::size_t(f)] == 0 ? 1 : 0;
    }
  }
  BOOST_CHECK_EQUAL(far_in_tube, far);
}

BOOST_AUTO_TEST_CASE(thin_torus_is_a_tube_at_the_scale_above_its_diameter_only)
{
  Mesh tm;
  SMA::make_torus(tm, 12, 1, 0.1);
  const Result r = run(tm, {0.12, 0.18, 0.24, 0.3});
  BOOST_REQUIRE_GE(count_kind(r, Kind::tube), 1u);
  std::size_t in_tubes = 0;
  for (const auto& s : r.segments)
    if (s.kind == Kind::tube) {
      BOOST_CHECK_EQUAL(s.scale, 2u); // 0.24 > diameter 0.2 > 0.18
      in_tubes += s.faces.size();
    }
  BOOST_CHECK_EQUAL(count_kind(r, Kind::cap), 0u);
  BOOST_CHECK_GE(double(in_tubes), 0.9 * double(tm.number_of_faces()));
}

BOOST_AUTO_TEST_CASE(sphere_is_one_body)
{
  Mesh tm;
  SMA::make_sphere(tm, 8);
  const Result r = run(tm, {0.3, 0.6, 0.9, 1.2});
  BOOST_REQUIRE_EQUAL(r.segments.size(), 1u);
  BOOST_CHECK(r.segments[0].kind == Kind::body);
  BOOST_CHECK_EQUAL(r.segments[0].faces.size(), tm.number_of_faces());
}

BOOST_AUTO_TEST_CASE(strict_mode_stops_where_the_section_grows_by_30_percent)
{
  // One arm at the north pole: radius 0.12 over its first 60 %, then 0.156 up to the tip.
  Mesh tm;
  SMA::make_body_with_arms(tm, {0.12}, 1.6, 12, 1.3);
  const std::vector<double> radii{0.27, 0.45};
  const auto tip_faces = faces_of(tm, extreme_vertex(tm, {0, 0, 1}));
  auto tip_segment = [&](const Result& r) { return r.segments[r.face_segment[tip_faces.front()]]; };

  const Result loose = run(tm, radii);
  const auto& a = tip_segment(loose);
  BOOST_CHECK(a.kind == Kind::cap); // non-strict: one tube up to the tip, closed by a cap
  BOOST_CHECK_EQUAL(a.scale, 0u);

  SMA::Plumber_options strict;
  strict.strict = true;
  const Result tight = run(tm, radii, strict);
  const auto& b = tip_segment(tight);
  BOOST_CHECK(!(b.kind != Kind::body && b.scale == 0u)); // the scale-0 tube stops before the tip
  bool thin_tube = false;
  for (const auto& s : tight.segments)
    thin_tube = thin_tube || (s.kind == Kind::tube && s.scale == 0);
  BOOST_CHECK(thin_tube);
}

BOOST_AUTO_TEST_CASE(cow_legs_are_tubes)
{
  const Mesh tm = read_mesh("cow.off");
  const std::vector<double> radii = SMA::diagonal_fraction_radii(tm, {0.02, 0.04, 0.06, 0.08, 0.1, 0.12});
  const Result r = run(tm, radii);
  // The cow stands along -y: a leg tube reaches the lowest tenth of the height (the hooves).
  const CGAL::Bbox_3 box = CGAL::bbox_3(tm.points().begin(), tm.points().end());
  const double low = box.ymin() + 0.1 * (box.ymax() - box.ymin());
  std::size_t legs = 0;
  for (std::size_t i = 0; i < r.segments.size(); ++i) {
    const auto& s = r.segments[i];
    if (s.kind != Kind::tube)
      continue;
    bool reaches = false;
    for (const auto& t : r.segments)
      if (&t == &s || (t.kind == Kind::cap && t.tube == i))
        for (const Point& p : t.skeleton)
          reaches = reaches || p.y() < low + 0.05 * (box.ymax() - box.ymin());
    legs += reaches ? 1 : 0;
    BOOST_TEST_MESSAGE("cow tube " << i << " scale " << s.scale << " faces " << s.faces.size());
  }
  BOOST_CHECK_GE(legs, 4u);
  BOOST_CHECK_LE(count_kind(r, Kind::tube), 15u);
}

BOOST_AUTO_TEST_CASE(elephant_legs_and_trunk_are_tubes_ending_in_caps)
{
  const Mesh tm = read_mesh("elephant.off");
  const std::vector<double> radii = SMA::diagonal_fraction_radii(tm, {0.02, 0.04, 0.06, 0.08, 0.1, 0.12});
  const Result r = run(tm, radii);
  const CGAL::Bbox_3 box = CGAL::bbox_3(tm.points().begin(), tm.points().end());
  const double height = box.ymax() - box.ymin();
  std::size_t feet = 0, legs = 0;
  for (const auto& s : r.segments) {
    if (s.kind == Kind::cap && s.skeleton.back().y() < box.ymin() + 0.1 * height)
      ++feet;
    if (s.kind == Kind::tube && s.skeleton.front().y() < box.ymin() + 0.3 * height &&
        s.skeleton.back().y() < box.ymin() + 0.3 * height)
      ++legs;
  }
  BOOST_TEST_MESSAGE("elephant: " << feet << " feet caps, " << legs << " leg tubes");
  BOOST_CHECK_GE(feet, 2u);
  BOOST_CHECK_GE(legs, 3u);
  // The trunk's tip, the highest vertex, is in a cap.
  const auto top = faces_of(tm, extreme_vertex(tm, {0, 1, 0}));
  BOOST_CHECK(r.segments[r.face_segment[top.front()]].kind == Kind::cap);
  BOOST_CHECK_GE(count_kind(r, Kind::tube), 5u);
  BOOST_CHECK_LE(count_kind(r, Kind::tube), 15u);
}

BOOST_AUTO_TEST_CASE(same_answer_with_vertices_shuffled)
{
  // The same surface with its vertices in another order (faces in the same order): the
  // decisions depend on the geometry only, so the segmentation is the same.
  const Mesh tm = read_mesh("cow.off");
  std::vector<std::size_t> order(tm.number_of_vertices());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 random(7);
  std::shuffle(order.begin(), order.end(), random);
  std::vector<std::size_t> new_index(order.size());
  std::vector<Point> points(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    new_index[order[i]] = i;
    points[i] = tm.point(Mesh::Vertex_index(Mesh::size_type(order[i])));
  }
  Mesh shuffled;
  std::vector<Mesh::Vertex_index> vs;
  for (const Point& p : points)
    vs.push_back(shuffled.add_vertex(p));
  for (auto f : tm.faces()) {
    std::vector<Mesh::Vertex_index> corners;
    for (auto v : CGAL::vertices_around_face(tm.halfedge(f), tm))
      corners.push_back(vs[new_index[std::size_t(v)]]);
    shuffled.add_face(corners);
  }
  const std::vector<double> radii = SMA::diagonal_fraction_radii(tm, {0.02, 0.04, 0.06});
  const Result a = run(tm, radii), b = run(shuffled, radii);
  BOOST_CHECK(a.face_segment == b.face_segment);
  BOOST_REQUIRE_EQUAL(a.segments.size(), b.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    BOOST_CHECK(a.segments[i].kind == b.segments[i].kind);
    BOOST_CHECK_EQUAL(a.segments[i].scale, b.segments[i].scale);
    BOOST_REQUIRE_EQUAL(a.segments[i].skeleton.size(), b.segments[i].skeleton.size());
    for (std::size_t k = 0; k < a.segments[i].skeleton.size(); ++k)
      BOOST_CHECK_LT(CGAL::squared_distance(a.segments[i].skeleton[k], b.segments[i].skeleton[k]), 1e-18);
  }
}

BOOST_AUTO_TEST_CASE(property_map_and_progress)
{
  Mesh tm;
  SMA::make_pot(tm, 8, 0.15);
  const Result r = SMA::plumber_segmentation(tm, {0.2, 0.35});
  auto map = tm.add_property_map<Mesh::Face_index, std::size_t>("f:segment", 0).first;
  SMA::write_plumber_segments(tm, r, map);
  for (auto f : tm.faces())
    BOOST_CHECK_EQUAL(map[f], r.face_segment[std::size_t(f)]);
  Result other = r;
  other.face_segment.pop_back();
  BOOST_CHECK_THROW(SMA::write_plumber_segments(tm, other, map), SMA::Invalid_input);

  std::vector<double> seen;
  const Result again = SMA::plumber_segmentation(tm, {0.2, 0.35}, SMA::Plumber_options(),
                                                 CGAL::parameters::callback([&](double f) {
                                                   seen.push_back(f);
                                                   return true;
                                                 }));
  BOOST_CHECK(again.face_segment == r.face_segment);
  BOOST_REQUIRE(!seen.empty());
  BOOST_CHECK(std::is_sorted(seen.begin(), seen.end()));
  BOOST_CHECK_EQUAL(seen.back(), 1.);
  BOOST_CHECK_THROW(SMA::plumber_segmentation(tm, {0.2, 0.35}, SMA::Plumber_options(),
                                              CGAL::parameters::callback([](double f) { return f < 0.5; })),
                    SMA::Operation_cancelled);
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused)
{
  Mesh tm;
  SMA::make_sphere(tm, 3);
  auto kind_of = [&](const std::vector<double>& radii, const SMA::Plumber_options& o) {
    try {
      SMA::plumber_segmentation(tm, radii, o);
    } catch (const SMA::Invalid_input& e) {
      return e.kind();
    }
    return SMA::Error_kind::unreadable_file; // (nothing thrown)
  };
  const SMA::Plumber_options none;
  auto with = [](double eps, double growth = 2, double strict = 1.2) {
    SMA::Plumber_options o;
    o.epsilon = eps;
    o.growth_factor = growth;
    o.strict_factor = strict;
    return o;
  };
  const auto bad = SMA::Error_kind::bad_parameter;
  BOOST_CHECK(kind_of({}, none) == bad);
  BOOST_CHECK(kind_of({0.2, -0.1}, none) == bad);
  BOOST_CHECK(kind_of({0.3, 0.2}, none) == bad);
  BOOST_CHECK(kind_of({0.3, 0.3}, none) == bad);
  BOOST_CHECK(kind_of({std::nan(""), 0.3}, none) == bad);
  BOOST_CHECK(kind_of({0.2, 0.3}, with(0.1)) == bad);   // ε = the gap
  BOOST_CHECK(kind_of({0.05, 0.3}, with(0.06)) == bad); // ε > R_1
  BOOST_CHECK(kind_of({0.2, 0.3}, with(-0.01)) == bad);
  BOOST_CHECK(kind_of({0.2, 0.3}, with(0, 0.5)) == bad);
  BOOST_CHECK(kind_of({0.2, 0.3}, with(0, 2, std::numeric_limits<double>::infinity())) == bad);
  BOOST_CHECK(kind_of({0.2, 0.3}, with(0.05)) == SMA::Error_kind::unreadable_file); // valid

  Mesh quad;
  const auto a = quad.add_vertex(Point(0, 0, 0)), b = quad.add_vertex(Point(1, 0, 0)),
             c = quad.add_vertex(Point(1, 1, 0)), d = quad.add_vertex(Point(0, 1, 0));
  quad.add_face(a, b, c, d);
  try {
    SMA::plumber_segmentation(quad, {0.5});
    BOOST_ERROR("a quad was accepted");
  } catch (const SMA::Invalid_input& e) {
    BOOST_CHECK(e.kind() == SMA::Error_kind::not_triangle_mesh);
  }
  Mesh empty;
  BOOST_CHECK_THROW(SMA::plumber_segmentation(empty, {0.5}), SMA::Invalid_input);
}

BOOST_AUTO_TEST_SUITE_END()
