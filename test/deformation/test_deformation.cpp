// Tests of skeleton_deformation.h (thesis Section 5.1): skeletons of generated cones and
// cylinders against their axes and apices, the coding R = Σ + D N decoded bit for bit without
// an edit, edits against independent computations (Eigen's rotations, exact translations and
// scalings), the envelope and exact self-intersection verdicts on bends, CGAL's cow and elephant
// deformed through their segmentation, and bad input with its messages.

#include <boost/test/unit_test.hpp>

#include "deformation_checks.h"

#include "test_data.h"

#include <CGAL/Surface_mesh_analysis/segmentation.h>
#include <CGAL/Surface_mesh_analysis/skeleton_deformation.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(deformation)

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Skeleton = SMA::Patch_skeleton<K>;
using Operation = SMA::Skeleton_operation<K>;
using Edit = SMA::Skeleton_edit<K>;
using Kind = SMA::Skeleton_operation_kind;

namespace {

const double pi = 3.14159265358979323846;

Skeleton skeleton_of(const Mesh& tm, std::size_t nodes, std::size_t center = std::size_t(-1))
{
  SMA::Skeleton_options o;
  o.nodes = nodes;
  o.center_vertex = center;
  return SMA::compute_patch_skeleton(tm, o);
}

Operation operation(Kind kind, std::size_t first, std::size_t last)
{
  Operation op;
  op.kind = kind;
  op.first = first;
  op.last = last;
  return op;
}

double longest_edge(const Mesh& tm)
{
  double e = 0;
  for (auto h : tm.edges())
    e = std::max(e, std::sqrt(CGAL::squared_distance(tm.point(tm.vertex(h, 0)), tm.point(tm.vertex(h, 1)))));
  return e;
}

using deformation_checks::bad_parameter_message;
using deformation_checks::contains;

/// The code of vertex `v`.
const SMA::Skeleton_vertex_code<K>& code_of(const Skeleton& s, Mesh::Vertex_index v)
{
  return *std::find_if(s.codes.begin(), s.codes.end(), [&](const auto& c) { return c.vertex == std::size_t(v); });
}

/// Same points, bit for bit.
bool identical(const Mesh& tm, const std::vector<Point>& points)
{
  for (auto v : tm.vertices())
    if (!(tm.point(v) == points[std::size_t(v)]))
      return false;
  return true;
}

Mesh cylinder(double radius, double height, int resolution)
{
  Mesh tm;
  SMA::make_cylinder(tm, resolution, radius, height);
  return tm;
}

Mesh read_data_mesh(const std::string& name)
{
  Mesh tm;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(sma_test::data_path(name), tm));
  return tm;
}

/// The extreme vertex of `tm` along `d`.
Mesh::Vertex_index extreme_vertex(const Mesh& tm, const Vector& d)
{
  auto best = *tm.vertices().begin();
  for (auto v : tm.vertices())
    if ((tm.point(v) - CGAL::ORIGIN) * d > (tm.point(best) - CGAL::ORIGIN) * d)
      best = v;
  return best;
}

/// The Reeb segmentation of the height along y, and the patch of the faces around `v` of its mesh.
struct Segmented
{
  SMA::Zero_genus_segmentation<K> s;
  std::size_t patch = 0;
};

Segmented patch_at_extreme(const Mesh& tm, const Vector& d)
{
  SMA::Segmentation_options o;
  o.field = SMA::Segmentation_field::height;
  o.direction = {{0, 1, 0}};
  Segmented r{SMA::segment_into_zero_genus_patches(tm, o), 0};
  const auto v = extreme_vertex(r.s.mesh, d);
  r.patch = r.s.face_patch[std::size_t(r.s.mesh.face(r.s.mesh.halfedge(v)))];
  return r;
}

} // namespace

BOOST_AUTO_TEST_CASE(cylinder_skeleton_is_its_axis)
{
  const double radius = 0.5, height = 3;
  const Mesh tm = cylinder(radius, height, 24);
  const double e = longest_edge(tm);
  for (std::size_t n : {2u, 7u, 60u}) { // 60 nodes: more than the mesh's 27 rings
    const Skeleton s = skeleton_of(tm, n);
    BOOST_REQUIRE_EQUAL(s.nodes.size(), n);
    BOOST_CHECK(s.kind == SMA::Patch_kind::cylinder);
    const double z0 = s.nodes.front().z(); // one end or the other (equal lengths: the first loop)
    BOOST_CHECK(std::abs(z0) < 1e-12 || std::abs(z0 - height) < 1e-12);
    double axis = 0, along = 0, radial = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const Point& p = s.nodes[j];
      axis = std::max(axis, std::hypot(p.x(), p.y()));
      along = std::max(along, std::abs(std::abs(p.z() - z0) - height * s.levels[j]));
      radial = std::max({radial, std::abs(s.min_radius[j] - radius), std::abs(s.max_radius[j] - radius)});
    }
    BOOST_TEST_MESSAGE(n << " nodes: distance to the axis " << axis << ", along the axis " << along
                         << ", envelope radii " << radial << " (edge " << e << ")");
    BOOST_CHECK_LT(axis, 1e-3 * e);
    BOOST_CHECK_LT(along, 0.25 * e);
    BOOST_CHECK_LT(radial, 0.25 * e);
    BOOST_CHECK_EQUAL(s.codes.size(), tm.number_of_vertices());
    BOOST_CHECK_EQUAL(s.interpolated_nodes, 0u);
  }
}

BOOST_AUTO_TEST_CASE(cone_skeleton_ends_at_its_apex)
{
  const double alpha = 0.5, slant = 1;
  Mesh tm;
  SMA::make_cone(tm, alpha, 10, slant);
  const Point apex(0, 0, slant * std::cos(alpha));
  const auto apex_vertex = extreme_vertex(tm, Vector(0, 0, 1));
  BOOST_REQUIRE(tm.point(apex_vertex) == apex);
  const double e = longest_edge(tm);
  const Skeleton centred = skeleton_of(tm, 12);
  BOOST_CHECK(centred.kind == SMA::Patch_kind::cone);
  // Centred at the disk's centre, the first node is phi^-1 of the centre: the map is not
  // symmetric about the apex (the rings have 3, 6, 9, ... vertices), so it is within about an
  // edge of the apex, not at it.
  const double apex_gap = std::sqrt(CGAL::squared_distance(centred.nodes.front(), apex));
  BOOST_TEST_MESSAGE("disk centre: first node " << apex_gap << " from the apex (edge " << e << "), apex level "
                                                << code_of(centred, apex_vertex).level);
  BOOST_CHECK_LT(apex_gap, 1.5 * e);
  const Skeleton at_apex = skeleton_of(tm, 12, std::size_t(apex_vertex));
  BOOST_CHECK(at_apex.nodes.front() == apex); // the first node is the chosen vertex
  BOOST_CHECK_EQUAL(at_apex.max_radius.front(), 0.);
  BOOST_CHECK_EQUAL(code_of(at_apex, apex_vertex).level, 0.);
  // The other nodes on the axis, going down to the rim's centre.
  double axis = 0;
  for (std::size_t j = 0; j < at_apex.nodes.size(); ++j) {
    axis = std::max(axis, std::hypot(at_apex.nodes[j].x(), at_apex.nodes[j].y()));
    if (j > 0)
      BOOST_CHECK_LT(at_apex.nodes[j].z(), at_apex.nodes[j - 1].z());
  }
  BOOST_TEST_MESSAGE("cone: largest distance of a node to the axis " << axis);
  BOOST_CHECK_LT(axis, 0.1 * e);
  BOOST_CHECK_SMALL(std::hypot(at_apex.nodes.back().x(), at_apex.nodes.back().y()) + std::abs(at_apex.nodes.back().z()), 1e-12);
}

BOOST_AUTO_TEST_CASE(decoding_without_an_edit_is_bit_for_bit)
{
  Mesh cone;
  SMA::make_cone(cone, 0.7, 8, 1);
  for (const Mesh& tm : {cylinder(0.4, 2, 16), cone}) {
    const Skeleton s = skeleton_of(tm, 9);
    const auto none = SMA::deform_patch(tm, s, Edit());
    BOOST_CHECK(identical(tm, none.points));
    BOOST_CHECK_EQUAL(none.moved_vertices, 0u);
    BOOST_CHECK(!none.envelope.self_intersects);
    // Operations that change nothing are no edit either.
    Edit idle{operation(Kind::rotate, 0, 8), operation(Kind::bend, 2, 6), operation(Kind::scale, 0, 3),
              operation(Kind::translate, 4, 4)};
    const auto still = SMA::deform_patch(tm, s, idle);
    BOOST_CHECK(identical(tm, still.points));
    BOOST_CHECK(!SMA::exact_self_intersection_test(tm, still.points).self_intersects);
  }
}

BOOST_AUTO_TEST_CASE(rotating_the_whole_range_is_a_rigid_rotation)
{
  Mesh cone;
  SMA::make_cone(cone, 0.6, 8, 1.5);
  for (const Mesh& tm : {cylinder(0.5, 2, 16), cone}) {
    const Skeleton s = skeleton_of(tm, 11);
    Operation op = operation(Kind::rotate, 0, std::size_t(-1));
    op.vector = Vector(1, 2, -0.5);
    op.angle = 1.1;
    op.pivot = Point(0.3, -0.2, 0.7);
    const auto d = SMA::deform_patch(tm, s, Edit{op});
    // Independently: Eigen's angle-axis rotation about the pivot.
    const Eigen::Matrix3d r = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
    const Eigen::Vector3d c(0.3, -0.2, 0.7);
    double worst = 0;
    for (auto v : tm.vertices()) {
      const Point& p = tm.point(v);
      const Eigen::Vector3d q = c + r * (Eigen::Vector3d(p.x(), p.y(), p.z()) - c);
      const Point& got = d.points[std::size_t(v)];
      worst = std::max(worst, (q - Eigen::Vector3d(got.x(), got.y(), got.z())).norm());
    }
    BOOST_TEST_MESSAGE("rigid rotation: largest difference " << worst);
    BOOST_CHECK_LT(worst, 1e-13);
    BOOST_CHECK_EQUAL(d.moved_vertices, tm.number_of_vertices());
    BOOST_CHECK(!d.envelope.self_intersects);
    BOOST_CHECK(!SMA::exact_self_intersection_test(tm, d.points).self_intersects);
  }
}

BOOST_AUTO_TEST_CASE(translating_and_scaling_sections)
{
  const Mesh tm = cylinder(0.5, 2, 16);
  const Skeleton s = skeleton_of(tm, 9);
  // A vertex coded between two translated nodes moves by the translation.
  Operation move = operation(Kind::translate, 3, 8);
  move.vector = Vector(0.25, 0, 0);
  const auto moved = SMA::deform_patch(tm, s, Edit{move});
  // Scaling D by 2 doubles every vertex's distance to its anchor.
  Operation grow = operation(Kind::scale, 0, std::size_t(-1));
  grow.factor = 2;
  const auto grown = SMA::deform_patch(tm, s, Edit{grow});
  std::size_t inside = 0, outside = 0;
  for (const auto& c : s.codes) {
    const Point& p = moved.points[c.vertex];
    if (c.segment >= 3) {
      BOOST_CHECK_SMALL(std::sqrt(CGAL::squared_distance(p, c.point + move.vector)), 1e-15);
      ++inside;
    } else if (c.segment + 1 < 3) {
      BOOST_CHECK(p == c.point); // both nodes untouched: not moved at all
      ++outside;
    }
    const double d = std::sqrt(CGAL::squared_distance(grown.points[c.vertex], c.anchor));
    BOOST_CHECK_SMALL(d - 2 * c.distance, 1e-14);
  }
  BOOST_CHECK_GT(inside, 0u);
  BOOST_CHECK_GT(outside, 0u);
  BOOST_CHECK(moved.nodes[5] == s.nodes[5] + move.vector);
  BOOST_CHECK_EQUAL(grown.section_scales.front(), 2.);
}

BOOST_AUTO_TEST_CASE(a_big_bend_self_intersects_a_small_one_does_not)
{
  const Mesh tm = cylinder(0.2, 6, 16);
  const Skeleton s = skeleton_of(tm, 40);
  // A full turn over six segments (0.9 long): a loop of radius 0.15 < 0.2, the tube's radius,
  // so the inner side folds through itself and the tube beyond goes back through the loop.
  Operation loop = operation(Kind::bend, 10, 16);
  loop.vector = Vector(1, 0, 0);
  loop.angle = 2 * pi;
  const auto coil = SMA::deform_patch(tm, s, Edit{loop});
  BOOST_TEST_MESSAGE("loop: envelope clearance " << coil.envelope.clearance << ", " << coil.envelope.colliding_pairs
                                                 << " colliding pairs of " << coil.envelope.checked_pairs);
  BOOST_CHECK(coil.envelope.self_intersects);
  const auto exact_coil = SMA::exact_self_intersection_test(tm, coil.points);
  BOOST_CHECK(exact_coil.self_intersects);
  BOOST_CHECK_GT(exact_coil.new_pairs, 0u);
  BOOST_CHECK_EQUAL(exact_coil.input_pairs, 0u);

  // A gentle arc of the whole tube: neither test finds anything.
  Operation bend = operation(Kind::bend, 0, std::size_t(-1));
  bend.vector = Vector(1, 0, 0);
  bend.angle = pi / 3;
  const auto arc = SMA::deform_patch(tm, s, Edit{bend});
  BOOST_TEST_MESSAGE("arc: envelope clearance " << arc.envelope.clearance);
  BOOST_CHECK(!arc.envelope.self_intersects);
  BOOST_CHECK_GT(arc.envelope.clearance, 0.);
  BOOST_CHECK(!SMA::exact_self_intersection_test(tm, arc.points).self_intersects);
  // The bent skeleton keeps its segment lengths (each segment only turns).
  for (std::size_t j = 1; j < s.nodes.size(); ++j)
    BOOST_CHECK_SMALL(std::sqrt(CGAL::squared_distance(arc.nodes[j], arc.nodes[j - 1])) -
                          std::sqrt(CGAL::squared_distance(s.nodes[j], s.nodes[j - 1])),
                      1e-12);
}

BOOST_AUTO_TEST_CASE(exact_kernel_decoding_is_exact)
{
  // With Epeck the points are exact numbers: decoding without an edit gives them back as they
  // are (not rounded to doubles); a rotation moves them.
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  CGAL::Surface_mesh<EK::Point_3> tm;
  SMA::make_cylinder(tm, 12, 0.5, 1);
  for (auto v : tm.vertices()) // a coordinate no double holds
    tm.point(v) = tm.point(v) + EK::Vector_3(EK::FT(1) / 3, 0, 0);
  const auto s = SMA::compute_patch_skeleton(tm);
  const auto none = SMA::deform_patch(tm, s, SMA::Skeleton_edit<EK>());
  std::size_t same = 0;
  for (auto v : tm.vertices())
    same += none.points[std::size_t(v)] == tm.point(v) ? 1 : 0;
  BOOST_CHECK_EQUAL(same, tm.number_of_vertices());
  SMA::Skeleton_operation<EK> turn;
  turn.kind = SMA::Skeleton_operation_kind::rotate;
  turn.angle = 0.3; // the whole range: a rigid rotation about node 0
  turn.vector = EK::Vector_3(1, 0, 0);
  const auto d = SMA::deform_patch(tm, s, SMA::Skeleton_edit<EK>{turn});
  BOOST_CHECK_GT(d.moved_vertices, tm.number_of_vertices() / 2);
  BOOST_CHECK(!d.envelope.self_intersects);
  // (exact_self_intersection_test() also compiles with Epeck, but GCC 12 at -O3 reports a false
  // -Wmaybe-uninitialized inside CGAL's self_intersections.h for that kernel, an error here.)
}

/// A real patch: the leg or trunk at the extreme vertex along `d` of CGAL's mesh, turned by the
/// edit; the rest of the mesh and the patch's boundary must not move.
void deform_real_patch(const std::string& name, const Vector& d, const Edit& edit, std::size_t nodes)
{
  const Mesh input = read_data_mesh(name);
  const Segmented seg = patch_at_extreme(input, d);
  const Mesh& tm = seg.s.mesh;
  BOOST_REQUIRE(seg.s.patch_kind[seg.patch] == SMA::Patch_kind::cone);
  // The circles centred at the tip, the critical point of the height (Section 5.1): the first
  // node is the tip; the last node, the barycenter of the boundary, is farther from it than node 1.
  const auto tip = extreme_vertex(tm, d);
  SMA::Skeleton_options o;
  o.nodes = nodes;
  o.center_vertex = std::size_t(tip);
  const Skeleton s = SMA::compute_patch_skeleton(tm, CGAL::make_property_map(seg.s.face_patch), seg.patch, o);
  BOOST_CHECK(s.nodes.front() == tm.point(tip));
  BOOST_CHECK_LT(CGAL::squared_distance(s.nodes[1], tm.point(tip)), CGAL::squared_distance(s.nodes.back(), tm.point(tip)));
  const auto none = SMA::deform_patch(tm, s, Edit());
  BOOST_CHECK(identical(tm, none.points));
  const auto result = SMA::deform_patch(tm, s, edit);
  std::vector<char> in_patch(tm.number_of_vertices(), 0);
  for (const auto& c : s.codes)
    in_patch[c.vertex] = c.level < 1 ? 1 : 2; // 2: on the boundary (g >= 1)
  std::size_t fixed_ok = 0, fixed = 0;
  for (auto v : tm.vertices())
    if (in_patch[std::size_t(v)] != 1) {
      ++fixed;
      fixed_ok += tm.point(v) == result.points[std::size_t(v)] ? 1 : 0;
    }
  BOOST_CHECK_EQUAL(fixed_ok, fixed);
  const auto exact = SMA::exact_self_intersection_test(tm, result.points);
  BOOST_TEST_MESSAGE(name << ": patch " << seg.patch << " of " << seg.s.patch_kind.size() << ", " << s.codes.size()
                          << " vertices, " << result.moved_vertices << " moved, up to " << result.max_displacement
                          << "; envelope " << result.envelope.self_intersects << " (clearance "
                          << result.envelope.clearance << "), exact " << exact.self_intersects << " ("
                          << exact.new_pairs << " new pairs, input " << exact.input_pairs << ")");
  BOOST_CHECK_GT(result.moved_vertices, s.codes.size() / 4);
  BOOST_CHECK_GT(result.max_displacement, 0.);
  BOOST_CHECK(!result.envelope.self_intersects);
  BOOST_CHECK(!exact.self_intersects);
}

BOOST_AUTO_TEST_CASE(cow_leg_turned)
{
  // The cow stands along -y; the lowest vertex is on a hoof. Turn the lower half of its leg
  // (nodes 0 to 6 of 12, node 0 at the hoof) by 25 degrees about z, hinged at node 6.
  Operation turn = operation(Kind::rotate, 0, 6);
  turn.vector = Vector(0, 0, 1);
  turn.angle = 25 * pi / 180;
  deform_real_patch("cow.off", Vector(0, -1, 0), Edit{turn}, 12);
}

BOOST_AUTO_TEST_CASE(elephant_trunk_bent)
{
  // The trunk's tip is the elephant's highest vertex; bend the half of the trunk's skeleton
  // next to its tip by 30 degrees, hinged at node 5 (the nodes from there to the boundary stay).
  Operation bend = operation(Kind::bend, 0, 5);
  bend.vector = Vector(1, 0, 0);
  bend.angle = 30 * pi / 180;
  deform_real_patch("elephant.off", Vector(0, 1, 0), Edit{bend}, 10);
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_with_a_message)
{
  Mesh pants;
  SMA::make_sphere_with_holes(pants, 3, 4);
  BOOST_CHECK(contains(bad_parameter_message([&] { skeleton_of(pants, 8); }), "3 boundaries (a body)"));
  Mesh sphere;
  SMA::make_sphere(sphere, 3);
  BOOST_CHECK(contains(bad_parameter_message([&] { skeleton_of(sphere, 8); }), "(a closed surface)"));
  const Mesh tube = cylinder(0.5, 1, 12);
  for (std::size_t n : {0u, 1u, 100001u})
    BOOST_CHECK(contains(bad_parameter_message([&] { skeleton_of(tube, n); }), "from 2 to 100000 nodes"));
  BOOST_CHECK(contains(bad_parameter_message([&] { skeleton_of(tube, 8, 3); }), "is only for a cone"));
  Mesh cone;
  SMA::make_cone(cone, 0.5, 6, 1);
  const std::size_t rim = std::size_t(cone.source(*std::find_if(cone.halfedges().begin(), cone.halfedges().end(),
                                                                  [&](auto h) { return cone.is_border(h); })));
  BOOST_CHECK(contains(bad_parameter_message([&] { skeleton_of(cone, 8, rim); }), "is on the boundary"));
  BOOST_CHECK(contains(bad_parameter_message([&] { skeleton_of(cone, 8, 100000); }), "is not a vertex of patch 0"));
  BOOST_CHECK(contains(bad_parameter_message([&] {
                         SMA::compute_patch_skeleton(tube, CGAL::Constant_property_map<Mesh::Face_index, int>(0), 4);
                       }),
                       "patch 4 has no face"));

  const Skeleton s = skeleton_of(tube, 8);
  const auto refused = [&](Operation op) {
    return bad_parameter_message([&] { SMA::deform_patch(tube, s, Edit{op}); });
  };
  Operation rot = operation(Kind::rotate, 0, 7);
  rot.angle = std::nan("");
  BOOST_CHECK(contains(refused(rot), "operation 0 (rotate): the angle nan is not finite"));
  rot.angle = 1;
  rot.vector = Vector(0, std::numeric_limits<double>::infinity(), 0);
  BOOST_CHECK(contains(refused(rot), "the axis (0, inf, 0) is not finite"));
  BOOST_CHECK(contains(refused(operation(Kind::translate, 3, 8)), "the node range [3, 8] is not inside [0, 7]"));
  BOOST_CHECK(contains(refused(operation(Kind::translate, 5, 2)), "the node range [5, 2]"));
  Operation shrink = operation(Kind::scale, 0, 7);
  shrink.factor = 0;
  BOOST_CHECK(contains(refused(shrink), "the factor 0 is not a finite positive number"));
  Operation fold = operation(Kind::bend, 4, 4);
  fold.angle = 1;
  BOOST_CHECK(contains(refused(fold), "a bend needs at least two nodes"));
  std::vector<Point> few(3, Point(0, 0, 0));
  BOOST_CHECK(contains(bad_parameter_message([&] { SMA::exact_self_intersection_test(tube, few); }),
                       "3 deformed points for a mesh of"));
}

BOOST_AUTO_TEST_SUITE_END()
