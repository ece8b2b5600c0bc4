// Tests of the body split of skeleton_deformation.h (end of thesis Section 5.1): generated
// spheres with k holes split into k cylinders, each holding one hole, checked against an
// independent count of each sub-patch's topology and against the nearest hole by angle; the
// split unchanged (up to relabelling) when the vertices and faces are shuffled; the skeleton
// tree; a sub-patch deformed; CGAL's cow and elephant bodies split and a limb sub-patch turned;
// bad input refused with its message.

#include <boost/test/unit_test.hpp>

#include "deformation_checks.h"

#include "test_data.h"

#include <CGAL/Surface_mesh_analysis/segmentation.h>
#include <CGAL/Surface_mesh_analysis/skeleton_deformation.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(body_split)

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Split = SMA::Body_split<K>;

namespace {

const double pi = 3.14159265358979323846;

Mesh sphere_with_holes(int holes)
{
  Mesh tm;
  SMA::make_sphere_with_holes(tm, holes, 8);
  return tm;
}

/// Faces `label == id` of `tm` as a mesh of their own.
Mesh sub_mesh(const Mesh& tm, const std::vector<std::size_t>& label, std::size_t id)
{
  Mesh out;
  std::vector<Mesh::Vertex_index> map(tm.number_of_vertices());
  for (auto f : tm.faces()) {
    if (label[std::size_t(f)] != id)
      continue;
    std::vector<Mesh::Vertex_index> corners;
    for (auto v : CGAL::vertices_around_face(tm.halfedge(f), tm)) {
      if (map[std::size_t(v)] == Mesh::null_vertex())
        map[std::size_t(v)] = out.add_vertex(tm.point(v));
      corners.push_back(map[std::size_t(v)]);
    }
    BOOST_REQUIRE(out.add_face(corners) != Mesh::null_face());
  }
  return out;
}

/// The invariants of every split: each face of the body in exactly one sub-patch, and each
/// sub-patch, counted independently as a mesh of its own, connected, of genus 0, with the
/// boundaries and the kind the split reports.
void check_split(const Mesh& tm, const std::vector<std::size_t>& face_patch, std::size_t patch, const Split& s)
{
  BOOST_REQUIRE_EQUAL(s.face_sub_patch.size(), tm.number_of_faces());
  std::vector<std::size_t> count(s.kinds.size(), 0);
  for (auto f : tm.faces()) {
    const std::size_t k = s.face_sub_patch[std::size_t(f)];
    BOOST_CHECK_EQUAL(k == SMA::no_sub_patch, face_patch[std::size_t(f)] != patch);
    if (k != SMA::no_sub_patch) {
      BOOST_REQUIRE_LT(k, s.kinds.size());
      ++count[k];
    }
  }
  for (std::size_t k = 0; k < s.kinds.size(); ++k) {
    BOOST_CHECK_EQUAL(count[k], s.sub_patch_faces[k]);
    const auto t = SMA::topology_summary(sub_mesh(tm, s.face_sub_patch, k));
    BOOST_CHECK_EQUAL(t.components.size(), 1u);
    BOOST_CHECK_EQUAL(t.genus, 0);
    BOOST_CHECK_EQUAL(t.boundaries.size(), s.sub_patch_boundaries[k]);
    BOOST_CHECK_EQUAL(s.sub_patch_euler[k], 2 - long(t.boundaries.size()));
    const auto expected = t.boundaries.size() == 1   ? SMA::Patch_kind::cone
                          : t.boundaries.size() == 2 ? SMA::Patch_kind::cylinder
                                                     : SMA::Patch_kind::body;
    BOOST_CHECK(s.kinds[k] == expected);
    if (s.kinds[k] == SMA::Patch_kind::body)
      BOOST_CHECK_LT(s.sub_patch_area[k], SMA::Body_split_options().small_body_fraction * s.body_area);
  }
}

Point barycenter(const Mesh& tm, const std::vector<std::size_t>& loop)
{
  double x = 0, y = 0, z = 0;
  for (std::size_t v : loop) {
    const Point& p = tm.point(Mesh::Vertex_index(Mesh::size_type(v)));
    x += p.x();
    y += p.y();
    z += p.z();
  }
  return Point(x / double(loop.size()), y / double(loop.size()), z / double(loop.size()));
}

Point centroid(const Mesh& tm, Mesh::Face_index f)
{
  std::vector<Point> p;
  for (auto v : CGAL::vertices_around_face(tm.halfedge(f), tm))
    p.push_back(tm.point(v));
  return CGAL::centroid(p[0], p[1], p[2]);
}

/// `tm` with its vertices and faces in a random order (fixed seed); `face_map[f]` is the new face
/// of face f.
Mesh shuffled(const Mesh& tm, std::vector<std::size_t>& face_map, unsigned seed)
{
  std::mt19937 random(seed);
  std::vector<std::size_t> vertex_order(tm.number_of_vertices()), face_order(tm.number_of_faces());
  for (std::size_t i = 0; i < vertex_order.size(); ++i)
    vertex_order[i] = i;
  for (std::size_t i = 0; i < face_order.size(); ++i)
    face_order[i] = i;
  for (auto* order : {&vertex_order, &face_order}) // Fisher-Yates with the generator's own draws
    for (std::size_t i = order->size(); i > 1; --i)
      std::swap((*order)[i - 1], (*order)[random() % i]);
  Mesh out;
  std::vector<Mesh::Vertex_index> new_vertex(tm.number_of_vertices());
  for (std::size_t i : vertex_order)
    new_vertex[i] = out.add_vertex(tm.point(Mesh::Vertex_index(Mesh::size_type(i))));
  face_map.assign(tm.number_of_faces(), 0);
  for (std::size_t i : face_order) {
    std::vector<Mesh::Vertex_index> corners;
    for (auto v : CGAL::vertices_around_face(tm.halfedge(Mesh::Face_index(Mesh::size_type(i))), tm))
      corners.push_back(new_vertex[std::size_t(v)]);
    std::rotate(corners.begin(), corners.begin() + long(i % 3), corners.end()); // another first corner
    face_map[i] = std::size_t(out.add_face(corners));
  }
  return out;
}

/// True when `b` is `a` up to a bijective relabelling of the sub-patches.
bool same_partition(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b,
                    const std::vector<std::size_t>& face_map)
{
  std::map<std::size_t, std::size_t> forward, backward;
  for (std::size_t f = 0; f < a.size(); ++f) {
    const std::size_t x = a[f], y = b[face_map[f]];
    const auto fx = forward.emplace(x, y).first;
    const auto by = backward.emplace(y, x).first;
    if (fx->second != y || by->second != x)
      return false;
  }
  return true;
}

using deformation_checks::bad_parameter_message;
using deformation_checks::contains;

/// CGAL's mesh segmented by the Reeb graph of its height along y.
SMA::Zero_genus_segmentation<K> segmented(const std::string& name)
{
  Mesh tm;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(sma_test::data_path(name), tm));
  SMA::Segmentation_options o;
  o.field = SMA::Segmentation_field::height;
  o.direction = {{0, 1, 0}};
  return SMA::segment_into_zero_genus_patches(tm, o);
}

} // namespace

BOOST_AUTO_TEST_CASE(spheres_with_holes_split_into_one_cylinder_per_hole)
{
  for (int holes : {3, 4, 6}) {
    const Mesh tm = sphere_with_holes(holes);
    const Split s = SMA::split_body_patch(tm);
    BOOST_TEST_MESSAGE(holes << " holes: " << s.kinds.size() << " sub-patches, " << s.pinch_repairs << " repairs");
    BOOST_REQUIRE_EQUAL(s.kinds.size(), std::size_t(holes));
    BOOST_CHECK_EQUAL(s.boundaries.size(), std::size_t(holes));
    BOOST_CHECK_EQUAL(s.body_nodes.size(), 1u);
    check_split(tm, std::vector<std::size_t>(tm.number_of_faces(), 0), 0, s);
    for (std::size_t k = 0; k < s.kinds.size(); ++k) {
      BOOST_CHECK(s.kinds[k] == SMA::Patch_kind::cylinder);
      BOOST_CHECK(s.original_boundaries[k] == std::vector<std::size_t>{k}); // the first split follows the ranks
    }
    // Independently: a face lies in the sub-patch of the hole nearest to it by angle on the
    // sphere (the geodesic distance to a round hole), except along the borders, which follow
    // mesh edges: at most one face in 20 elsewhere.
    std::vector<Vector> axes;
    for (const auto& loop : s.boundaries)
      axes.push_back(barycenter(tm, loop) - CGAL::ORIGIN);
    std::size_t elsewhere = 0;
    for (auto f : tm.faces()) {
      const Vector c = centroid(tm, f) - CGAL::ORIGIN;
      std::size_t nearest = 0;
      for (std::size_t j = 1; j < axes.size(); ++j)
        if (CGAL::approximate_angle(c, axes[j]) < CGAL::approximate_angle(c, axes[nearest]))
          nearest = j;
      elsewhere += s.face_sub_patch[std::size_t(f)] != nearest ? 1 : 0;
    }
    BOOST_TEST_MESSAGE("  faces not in the sub-patch of the nearest hole by angle: " << elsewhere << " of "
                                                                                       << tm.number_of_faces());
    BOOST_CHECK_LT(elsewhere * 20, tm.number_of_faces());
  }
}

BOOST_AUTO_TEST_CASE(the_split_does_not_depend_on_the_numbering)
{
  // A generated body and a real one (the cow's, whose split repairs pinches and splits a
  // sub-body again): shuffled vertices, faces and first corners give the same partition.
  const auto cow = segmented("cow.off");
  std::size_t repaired = 0;
  for (std::size_t patch = 0; patch < cow.patch_kind.size(); ++patch) {
    if (cow.patch_kind[patch] != SMA::Patch_kind::body)
      continue;
    const Split a = SMA::split_body_patch(cow.mesh, CGAL::make_property_map(cow.face_patch), patch);
    std::vector<std::size_t> face_map;
    const Mesh other = shuffled(cow.mesh, face_map, 7 + unsigned(patch));
    std::vector<std::size_t> other_patch(other.number_of_faces());
    for (std::size_t f = 0; f < face_map.size(); ++f)
      other_patch[face_map[f]] = cow.face_patch[f];
    const Split b = SMA::split_body_patch(other, CGAL::make_property_map(other_patch), patch);
    BOOST_TEST_MESSAGE("cow patch " << patch << ": " << a.kinds.size() << " sub-patches, " << a.pinch_repairs
                                    << " repairs");
    BOOST_CHECK_EQUAL(a.kinds.size(), b.kinds.size());
    BOOST_CHECK_EQUAL(a.pinch_repairs, b.pinch_repairs);
    BOOST_CHECK(same_partition(a.face_sub_patch, b.face_sub_patch, face_map));
    repaired += a.pinch_repairs;
  }
  BOOST_CHECK_GT(repaired, 0u); // the repairs were exercised
  const Mesh pants = sphere_with_holes(4);
  std::vector<std::size_t> face_map;
  const Mesh other = shuffled(pants, face_map, 3);
  BOOST_CHECK(same_partition(SMA::split_body_patch(pants).face_sub_patch, SMA::split_body_patch(other).face_sub_patch,
                             face_map));
}

BOOST_AUTO_TEST_CASE(the_skeleton_tree_joins_the_cylinders_at_the_body_node)
{
  const Mesh tm = sphere_with_holes(3);
  const Split s = SMA::split_body_patch(tm);
  SMA::Skeleton_options o;
  o.nodes = 9;
  const auto tree = SMA::compute_body_skeleton(tm, s, o);
  BOOST_REQUIRE_EQUAL(tree.sub_skeletons.size(), 3u);
  BOOST_CHECK_EQUAL(tree.joins.size(), 3u);
  const Point& node = s.body_nodes.front().point;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& sk = tree.sub_skeletons[k];
    BOOST_REQUIRE_EQUAL(sk.nodes.size(), 9u);
    BOOST_CHECK(sk.kind == SMA::Patch_kind::cylinder);
    const std::size_t joint = tree.joints[k], free_end = joint == 0 ? 8 : 0;
    BOOST_CHECK(joint == 0 || joint == 8);
    // the free end is the barycenter of the hole, the joint that of the split curve
    const auto& split_curve = *std::find_if(s.split_curves.begin(), s.split_curves.end(),
                                            [&](const auto& c) { return c.sub_patch == k; });
    BOOST_CHECK_LT(std::sqrt(CGAL::squared_distance(sk.nodes[joint], split_curve.barycenter)), 1e-12);
    BOOST_CHECK_LT(std::sqrt(CGAL::squared_distance(sk.nodes[free_end], barycenter(tm, s.boundaries[k]))), 0.05);
    BOOST_CHECK(tree.joins[k][0] == node && tree.joins[k][1] == sk.nodes[joint]);
    BOOST_CHECK_EQUAL(sk.codes.size() > 0, true);
  }
  // the body node, the centroid of the three split curves' barycenters, is inside the sphere
  BOOST_CHECK_LT(std::sqrt(CGAL::squared_distance(node, Point(CGAL::ORIGIN))), 1.);
}

BOOST_AUTO_TEST_CASE(a_sub_patch_is_deformed_alone)
{
  const Mesh tm = sphere_with_holes(4);
  const Split s = SMA::split_body_patch(tm);
  const auto sub_patch = CGAL::make_property_map(s.face_sub_patch);
  SMA::Skeleton_options o;
  o.nodes = 8;
  const auto skeleton = SMA::compute_patch_skeleton(tm, sub_patch, 2, o);
  const auto none = SMA::deform_patch(tm, skeleton, SMA::Skeleton_edit<K>());
  BOOST_CHECK_EQUAL(none.moved_vertices, 0u);
  for (auto v : tm.vertices())
    BOOST_CHECK(none.points[std::size_t(v)] == tm.point(v));
  // Turn the half of the cylinder at its free end (the hole) by 15 degrees.
  SMA::Skeleton_operation<K> turn;
  turn.kind = SMA::Skeleton_operation_kind::rotate;
  const std::size_t joint = CGAL::squared_distance(skeleton.nodes.front(), s.body_nodes[0].point) <
                                    CGAL::squared_distance(skeleton.nodes.back(), s.body_nodes[0].point)
                                ? 0
                                : 7;
  turn.first = joint == 0 ? 4 : 0;
  turn.last = joint == 0 ? 7 : 3;
  turn.angle = 15 * pi / 180;
  const auto d = SMA::deform_patch(tm, skeleton, SMA::Skeleton_edit<K>{turn});
  std::vector<char> in_sub(tm.number_of_vertices(), 0);
  for (auto f : tm.faces())
    if (s.face_sub_patch[std::size_t(f)] == 2)
      for (auto v : CGAL::vertices_around_face(tm.halfedge(f), tm))
        in_sub[std::size_t(v)] = 1;
  std::size_t outside_moved = 0;
  for (auto v : tm.vertices())
    if (!in_sub[std::size_t(v)])
      outside_moved += d.points[std::size_t(v)] == tm.point(v) ? 0 : 1;
  BOOST_CHECK_EQUAL(outside_moved, 0u);
  BOOST_CHECK_GT(d.moved_vertices, skeleton.codes.size() / 4);
  const auto exact = SMA::exact_self_intersection_test(tm, d.points);
  BOOST_TEST_MESSAGE("sub-patch 2 turned: " << d.moved_vertices << " moved, envelope " << d.envelope.self_intersects
                                            << ", exact " << exact.self_intersects);
  BOOST_CHECK(!exact.self_intersects);
}

BOOST_AUTO_TEST_CASE(real_bodies_split_and_a_limb_turned)
{
  for (const std::string name : {"cow.off", "elephant.off"}) {
    const auto seg = segmented(name);
    std::size_t bodies = 0, split_ok = 0;
    for (std::size_t patch = 0; patch < seg.patch_kind.size(); ++patch) {
      if (seg.patch_kind[patch] != SMA::Patch_kind::body)
        continue;
      ++bodies;
      try {
        const Split s = SMA::split_body_patch(seg.mesh, CGAL::make_property_map(seg.face_patch), patch);
        check_split(seg.mesh, seg.face_patch, patch, s);
        std::size_t holding = 0; // sub-patches holding one of the body's boundaries
        for (const auto& o : s.original_boundaries)
          holding += o.empty() ? 0 : 1;
        BOOST_CHECK_GE(holding, 1u);
        ++split_ok;
        BOOST_TEST_MESSAGE(name << " body " << patch << " (" << s.boundaries.size() << " boundaries, "
                                << seg.patch_boundaries[patch] << "): " << s.kinds.size() << " sub-patches, "
                                << s.body_nodes.size() << " splits, " << s.pinch_repairs << " repairs");
      } catch (const SMA::Invalid_input& e) {
        BOOST_CHECK(e.kind() == SMA::Error_kind::bad_parameter);
        BOOST_CHECK(contains(e.what(), "the body cannot be split by nearest boundary"));
        BOOST_TEST_MESSAGE(name << " body " << patch << ": " << e.what());
      }
    }
    BOOST_CHECK_GT(bodies, 0u);
    BOOST_CHECK_GE(split_ok * 4, bodies * 3); // three in four at least
  }

  // The cow's body with 4 boundaries of the first split into 4 cylinders: turn the smallest
  // (a limb's attachment) by 10 degrees over the half of its skeleton at the limb.
  const auto seg = segmented("cow.off");
  const auto face_patch = CGAL::make_property_map(seg.face_patch);
  std::size_t body = 0;
  for (; body < seg.patch_kind.size(); ++body)
    if (seg.patch_kind[body] == SMA::Patch_kind::body && seg.patch_boundaries[body] == 4 &&
        SMA::split_body_patch(seg.mesh, face_patch, body).kinds.size() == 4)
      break;
  BOOST_REQUIRE_LT(body, seg.patch_kind.size());
  const Split s = SMA::split_body_patch(seg.mesh, face_patch, body);
  std::size_t limb = 0;
  for (std::size_t k = 0; k < s.kinds.size(); ++k) {
    BOOST_CHECK(s.kinds[k] == SMA::Patch_kind::cylinder);
    BOOST_CHECK_EQUAL(s.original_boundaries[k].size(), 1u);
    if (s.sub_patch_area[k] < s.sub_patch_area[limb])
      limb = k;
  }
  SMA::Skeleton_options o;
  o.nodes = 10;
  const auto tree = SMA::compute_body_skeleton(seg.mesh, s, o);
  const auto& skeleton = tree.sub_skeletons[limb];
  SMA::Skeleton_operation<K> turn;
  turn.kind = SMA::Skeleton_operation_kind::rotate;
  turn.first = tree.joints[limb] == 0 ? 5 : 0;
  turn.last = tree.joints[limb] == 0 ? 9 : 4;
  turn.vector = Vector(0, 0, 1);
  turn.angle = 10 * pi / 180;
  const auto d = SMA::deform_patch(seg.mesh, skeleton, SMA::Skeleton_edit<K>{turn});
  const auto exact = SMA::exact_self_intersection_test(seg.mesh, d.points);
  BOOST_TEST_MESSAGE("cow body " << body << ", limb sub-patch " << limb << " (" << s.sub_patch_faces[limb]
                                 << " faces): " << d.moved_vertices << " vertices moved, up to " << d.max_displacement
                                 << "; envelope " << d.envelope.self_intersects << ", exact " << exact.self_intersects
                                 << " (" << exact.new_pairs << " new pairs)");
  BOOST_CHECK_GT(d.moved_vertices, 0u);
  BOOST_CHECK(!d.envelope.self_intersects);
  BOOST_CHECK(!exact.self_intersects);
}

BOOST_AUTO_TEST_CASE(small_bodies_get_a_star)
{
  // With every sub-body small, the cow's bodies that split twice keep their sub-bodies: each
  // gets its centre of mass joined to its boundaries' barycenters.
  const auto seg = segmented("cow.off");
  SMA::Body_split_options keep;
  keep.small_body_fraction = 1;
  std::size_t stars = 0;
  for (std::size_t patch = 0; patch < seg.patch_kind.size(); ++patch) {
    if (seg.patch_kind[patch] != SMA::Patch_kind::body)
      continue;
    const Split s = SMA::split_body_patch(seg.mesh, CGAL::make_property_map(seg.face_patch), patch, keep);
    BOOST_CHECK_EQUAL(s.body_nodes.size(), 1u);
    const auto tree = SMA::compute_body_skeleton(seg.mesh, s);
    std::size_t expected_joins = 0;
    for (std::size_t k = 0; k < s.kinds.size(); ++k) {
      if (s.kinds[k] != SMA::Patch_kind::body) {
        ++expected_joins;
        continue;
      }
      ++stars;
      expected_joins += 1 + s.sub_patch_boundaries[k];
      BOOST_CHECK(tree.sub_skeletons[k].nodes.empty());
      BOOST_CHECK_EQUAL(tree.joints[k], SMA::no_sub_patch);
    }
    BOOST_CHECK_EQUAL(tree.joins.size(), expected_joins);
  }
  BOOST_CHECK_GT(stars, 0u);
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_with_a_message)
{
  const Mesh pants = sphere_with_holes(3);
  BOOST_CHECK(contains(bad_parameter_message([&] {
                         SMA::split_body_patch(pants, CGAL::Constant_property_map<Mesh::Face_index, int>(0), 5);
                       }),
                       "patch 5 has no face"));
  Mesh tube;
  SMA::make_cylinder(tube, 12, 0.5, 1);
  BOOST_CHECK(contains(bad_parameter_message([&] { SMA::split_body_patch(tube); }),
                       "genus 0 and 2 boundaries (a cylinder: compute_patch_skeleton takes it as it is)"));
  Mesh torus;
  SMA::make_torus_with_holes(torus, 3, 24);
  BOOST_CHECK(contains(bad_parameter_message([&] { SMA::split_body_patch(torus); }), "has genus 1 and 3 boundaries"));
  SMA::Body_split_options o;
  o.small_body_fraction = std::nan("");
  BOOST_CHECK(contains(bad_parameter_message([&] { SMA::split_body_patch(pants, o); }), "is not in [0, 1]"));
  o = SMA::Body_split_options();
  o.max_levels = 0;
  BOOST_CHECK(contains(bad_parameter_message([&] { SMA::split_body_patch(pants, o); }), "max_levels 0 is not in [1, 64]"));
  // A body that cannot be split in one level: a cow body whose first split leaves a large
  // sub-body, with max_levels 1 and no small body.
  const auto seg = segmented("cow.off");
  o.max_levels = 1;
  o.small_body_fraction = 0;
  std::size_t refused = 0;
  for (std::size_t patch = 0; patch < seg.patch_kind.size(); ++patch)
    if (seg.patch_kind[patch] == SMA::Patch_kind::body)
      refused += contains(bad_parameter_message([&] {
                            SMA::split_body_patch(seg.mesh, CGAL::make_property_map(seg.face_patch), patch, o);
                          }),
                          "the body cannot be split by nearest boundary: a sub-patch is still a body after 1 levels")
                     ? 1
                     : 0;
  BOOST_CHECK_GT(refused, 0u);
  Split wrong;
  BOOST_CHECK(contains(bad_parameter_message([&] { SMA::compute_body_skeleton(pants, wrong); }), "the split has 0 faces"));
}

BOOST_AUTO_TEST_SUITE_END()
