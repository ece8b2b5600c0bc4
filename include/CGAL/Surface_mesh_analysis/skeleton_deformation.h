// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_SKELETON_DEFORMATION_H
#define CGAL_SURFACE_MESH_ANALYSIS_SKELETON_DEFORMATION_H

/// \file skeleton_deformation.h
/// Skeletons aligned with the parameterization and skeleton-driven deformation (thesis
/// Section 5.1):
///  - `compute_patch_skeleton()`: the skeletal line Σ of a cone patch (one boundary: the
///    barycenters of φ⁻¹ of concentric circles of its disk map, centred at the disk's centre or
///    at φ(p) of a chosen vertex p) or of a cylinder patch (two boundaries: the barycenters of
///    φ⁻¹(t = const) of its annulus map, t along the axis), with as many nodes as asked whatever
///    the mesh, and the coding R = Σ + D N (5.2) of every vertex of the patch relative to Σ;
///  - `split_body_patch()`: a body patch (genus 0, three or more boundaries) split into
///    Voronoi-like sub-patches by nearest boundary on the surface, recursively until only cones,
///    cylinders and small bodies remain; `compute_body_skeleton()`: the skeletons of its cone and
///    cylinder sub-patches joined at the split nodes into a skeleton tree (end of Section 5.1);
///  - `deform_patch()`: edits of Σ (translate, rotate, bend a node range) and of D (scale the
///    sections of a node range), decoded into new vertex positions, with the thesis's envelope
///    test for self-intersection;
///  - `exact_self_intersection_test()`: the exact verdict of CGAL's
///    `Polygon_mesh_processing::does_self_intersect()` on the deformed mesh.
///
/// Exactness: decoding without an edit gives back every input point bit for bit (the edit is
/// applied as a displacement that is exactly zero when nothing is edited), and vertices outside
/// the patch are never moved. The sections are iso-contours of the patch's level function with
/// the tie rule of \ref developer_exactness (a vertex at the level counts as above it); no epsilon decides
/// which faces a section crosses.
///
/// `compute_patch_skeleton()` refuses a body; its sub-patches from `split_body_patch()` are
/// patches like any other (`Body_split::face_sub_patch` is a face → patch map). Σ is the
/// polyline of the nodes (the thesis's optional B-spline approximation of Σ is not offered).

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/convex_combination_parameterization.h>
#include <CGAL/Surface_mesh_analysis/internal/deformation/body_split.h>
#include <CGAL/Surface_mesh_analysis/internal/deformation/envelope.h>
#include <CGAL/Surface_mesh_analysis/internal/deformation/level_function.h>
#include <CGAL/Surface_mesh_analysis/internal/deformation/node_edits.h>
#include <CGAL/Surface_mesh_analysis/internal/deformation/sections.h>
#include <CGAL/Surface_mesh_analysis/segmentation.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// \name Skeletons of cones and cylinders (Section 5.1)
/// @{

/// The range of `Skeleton_options::nodes`.
constexpr std::size_t min_skeleton_nodes = 2;
/// The range of `Skeleton_options::nodes`.
constexpr std::size_t max_skeleton_nodes = 100000;

/// Options of `compute_patch_skeleton()`.
struct Skeleton_options
{
  /// Nodes of Σ, in [`min_skeleton_nodes`, `max_skeleton_nodes`], whatever the mesh's size
  /// (the multi-resolution structure of Section 5.1.2).
  std::size_t nodes = 16;
  /// Cone only: index (in the `vertex_index_map`) of an inner vertex p of the patch; the circles
  /// are then centred at φ(p) and the first node is p (Section 5.1: "choosing φ(p) as center of
  /// the circles, where p is a critical point"). Unset (-1): the centre of the disk. For a cone
  /// of a segmentation by a field, the field's extremum in the patch (the tip of a leg) is the
  /// natural centre: the disk map compresses a long or sharp tip towards a point that can lie
  /// well away from the disk's centre, and circles about the centre then cut the tip obliquely.
  std::size_t center_vertex = std::size_t(-1);
  /// The convex-combination map φ (weights; the border is always the circle). Positive weights
  /// (every family but harmonic and conformal) make φ a bijection and t free of inner extrema.
  Convex_combination_options map;
};

/// The coding of one vertex of the patch relative to Σ (equation (5.2)): the vertex lies on
/// the section of level `level`, between nodes `segment` and `segment + 1`; its anchor on Σ is
/// b = (1 − `fraction`) Σ[segment] + `fraction` Σ[segment + 1], and p = b + D N with
/// D = `distance`, N = `direction`.
template <class Kernel>
struct Skeleton_vertex_code
{
  std::size_t vertex = 0;       ///< index of the vertex in the `vertex_index_map` of the mesh
  typename Kernel::Point_3 point; ///< its point, as read (decoding starts from it)
  double level = 0;             ///< g(p) in [0, 1]: |φ(p) − c| / R for a cone, t for a cylinder
  std::size_t segment = 0;      ///< the first of its two nodes, in [0, nodes − 2]
  double fraction = 0;          ///< its position between them, in [0, 1]
  typename Kernel::Point_3 anchor;  ///< b, its point of Σ
  typename Kernel::Vector_3 offset; ///< p − b = D N (as doubles: what the decoding transforms)
  double distance = 0;          ///< D = |p − b|
  typename Kernel::Vector_3 direction; ///< N = (p − b) / D; the zero vector when D = 0
  /// p − b in the frame (tangent, normal, binormal) of node `segment`.
  std::array<double, 3> frame_coordinates{{0, 0, 0}};
};

/// The skeleton of a cone or cylinder patch and the coding of its vertices.
template <class Kernel>
struct Patch_skeleton
{
  Patch_kind kind = Patch_kind::cone; ///< cone (one boundary) or cylinder (two)
  /// Σ: node j is the barycenter of section j, the iso-contour of level j / (nodes − 1). For a
  /// cone node 0 is φ⁻¹(c) (the apex when c is its image) and the last node the barycenter of the
  /// boundary; for a cylinder the first (last) node is the barycenter of the boundary at t = 0
  /// (t = 1), the shorter (longer) boundary.
  std::vector<typename Kernel::Point_3> nodes;
  std::vector<double> levels;              ///< the level of each node, j / (nodes − 1)
  std::vector<typename Kernel::Vector_3> tangents;  ///< unit tangent of Σ at each node
  std::vector<typename Kernel::Vector_3> normals;   ///< unit normal (parallel transport along Σ)
  std::vector<typename Kernel::Vector_3> binormals; ///< tangent × normal
  std::vector<double> section_lengths;     ///< length of each section (0 for a cone's first node)
  /// Envelope radii (end of Section 5.1.2): the smallest distance from each node to its section.
  std::vector<double> min_radius;
  /// The largest distance from each node to its section.
  std::vector<double> max_radius;
  /// Inner sections no face crosses (a circle inside the triangle around the centre): their
  /// nodes are interpolated by level between the nearest sections that exist.
  std::size_t interpolated_nodes = 0;
  std::vector<Skeleton_vertex_code<Kernel>> codes; ///< one per vertex of the patch
  std::size_t patch_faces = 0;             ///< faces of the patch
  std::array<double, 2> center{{0.5, 0.5}};  ///< cone: the centre c of the circles in the domain
  double domain_radius = 1;                ///< cone: R, the smallest |φ(v) − c| over its boundary
  bool bijective = true;                   ///< cone: the disk map is a certified bijection
};

namespace internal {
namespace deformation {

template <class K, class TM, class FacePatchMap, class NP>
Patch_copy<K> copy_patch(const TM& tm, FacePatchMap face_patch, std::size_t patch, const NP& np,
                         const char* caller)
{
  using V = typename CGAL::Surface_mesh<typename K::Point_3>::Vertex_index;
  auto vpm = internal::vertex_point_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  Patch_copy<K> copy;
  std::vector<V> to_copy(num_vertices(tm), V());
  for (auto f : faces(tm)) {
    if (std::size_t(get(face_patch, f)) != patch)
      continue;
    std::array<V, 3> corners;
    std::array<std::size_t, 3> triangle;
    int k = 0;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const auto v = target(h, tm);
      const std::size_t i = get(vim, v);
      if (to_copy[i] == V()) {
        to_copy[i] = copy.mesh.add_vertex(get(vpm, v));
        copy.to_input.push_back(i);
        copy.points.push_back({{CGAL::to_double(get(vpm, v).x()), CGAL::to_double(get(vpm, v).y()),
                                CGAL::to_double(get(vpm, v).z())}});
      }
      corners[k] = to_copy[i];
      triangle[k] = std::size_t(to_copy[i]);
      ++k;
    }
    if (copy.mesh.add_face(corners[0], corners[1], corners[2]) == CGAL::Surface_mesh<typename K::Point_3>::null_face())
      internal::throw_input_error(Error_kind::bad_parameter, caller, ": patch ", patch,
                                  " is not a manifold surface (its face ", get(fim, f),
                                  " cannot be added to the faces before it)");
    copy.triangles.push_back(triangle);
    copy.to_input_face.push_back(std::size_t(get(fim, f)));
  }
  if (copy.triangles.empty())
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": patch ", patch, " has no face");
  return copy;
}

/// The kind of the patch, or `bad_parameter` with a message naming what it is.
template <class K>
Patch_kind check_patch_kind(Patch_copy<K>& copy, std::size_t patch, const Skeleton_options& options,
                            const char* caller)
{
  Surface_requirements requirements;
  requirements.allow_degenerate_faces = options.map.weights == Weight_type::uniform;
  requirements.require_connected = true;
  const std::string where = std::string(caller) + ": patch " + std::to_string(patch) + ": ";
  const auto summary = internal::checked_topology_summary(copy.mesh, where, requirements, parameters::default_values());
  const std::size_t b = summary.boundaries.size();
  if (summary.genus != 0 || b == 0 || b > 2)
    parameterization::throw_hinted_error(
        Error_kind::bad_parameter,
        b > 2 ? "split it by nearest boundary (split_body_patch) and take a sub-patch"
              : "segment the surface first (segment_into_zero_genus_patches)",
        where, "a skeleton needs a cone (genus 0, one boundary) or a cylinder (genus 0, two boundaries); the patch has genus ",
        summary.genus, " and ", b, b == 1 ? " boundary" : " boundaries",
        b > 2 && summary.genus == 0 ? " (a body)" : b == 0 ? " (a closed surface)" : "");
  for (const auto& loop : summary.boundaries) {
    copy.loops.emplace_back();
    for (auto h : loop.halfedges)
      copy.loops.back().push_back(std::size_t(copy.mesh.source(h)));
    copy.loop_length.push_back(loop.length);
  }
  return b == 1 ? Patch_kind::cone : Patch_kind::cylinder;
}

inline Section point_section(const Vec3& p)
{
  Section s;
  s.center = p;
  s.found = true;
  s.min_radius = s.max_radius = 0;
  return s;
}

inline std::vector<Vec3> loop_points(const std::vector<Vec3>& points, const std::vector<std::size_t>& loop)
{
  std::vector<Vec3> out;
  for (std::size_t v : loop)
    out.push_back(points[v]);
  return out;
}

/// A unit vector orthogonal to the unit vector t.
inline Vec3 orthogonal_unit(const Vec3& t)
{
  CGAL_SMA_USE_VECTOR_3_HELPERS;
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(t[i]) < std::abs(t[axis]))
      axis = i;
  Vec3 e{{0, 0, 0}};
  e[axis] = 1;
  return normalized(e - dot(e, t) * t);
}

/// Tangents by central differences (one-sided at the ends, the previous one where nodes
/// coincide), normals by parallel transport (projection of the previous normal).
inline void node_frames(const std::vector<Vec3>& nodes, std::vector<Vec3>& T, std::vector<Vec3>& N,
                        std::vector<Vec3>& B)
{
  CGAL_SMA_USE_VECTOR_3_HELPERS;
  const std::size_t n = nodes.size();
  T.assign(n, Vec3{{0, 0, 0}});
  for (std::size_t j = 0; j < n; ++j)
    T[j] = normalized(nodes[std::min(j + 1, n - 1)] - nodes[j > 0 ? j - 1 : 0]);
  for (std::size_t j = 1; j < n; ++j) // where nodes coincide, the previous tangent
    if (!(norm(T[j]) > 0))
      T[j] = T[j - 1];
  for (std::size_t j = n; j-- > 1;) // leading zero tangents take the next one
    if (!(norm(T[j - 1]) > 0))
      T[j - 1] = T[j];
  for (auto& t : T) // all nodes at one point
    if (!(norm(t) > 0))
      t = Vec3{{0, 0, 1}};
  N.assign(n, Vec3{{0, 0, 0}});
  B.assign(n, Vec3{{0, 0, 0}});
  for (std::size_t j = 0; j < n; ++j) {
    const Vec3 prev = j > 0 ? N[j - 1] : orthogonal_unit(T[0]);
    const Vec3 projected = normalized(prev - dot(prev, T[j]) * T[j]);
    N[j] = norm(projected) > 0 ? projected : orthogonal_unit(T[j]);
    B[j] = cross(T[j], N[j]);
  }
}

template <class K>
typename K::Point_3 to_point(const Vec3& p)
{
  return typename K::Point_3(p[0], p[1], p[2]);
}
template <class K>
typename K::Vector_3 to_vector(const Vec3& p)
{
  return typename K::Vector_3(p[0], p[1], p[2]);
}
template <class P>
Vec3 to_vec3(const P& p)
{
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

/// The sections of the patch: the inner iso-contours and the two ends.
template <class K>
std::vector<Section> patch_sections(const Patch_copy<K>& copy, Patch_kind kind, const Level_function& f,
                                    std::size_t n, std::size_t& interpolated)
{
  std::vector<Section> sections = inner_sections(copy.triangles, copy.points, f.g, n);
  const bool cone = kind == Patch_kind::cone;
  sections.front() = cone ? point_section(f.first_point) : loop_section(loop_points(copy.points, f.first_loop));
  sections.back() = loop_section(loop_points(copy.points, cone ? copy.loops.front() : f.last_loop));
  interpolated = interpolate_missing_sections(sections);
  return sections;
}

/// Fills the nodes, frames, radii and codes of `s` from the sections.
template <class K>
void fill_skeleton(const Patch_copy<K>& copy, const Level_function& f, const std::vector<Section>& sections,
                   Patch_skeleton<K>& s)
{
  CGAL_SMA_USE_VECTOR_3_HELPERS;
  const std::size_t n = sections.size();
  std::vector<Vec3> nodes, T, N, B;
  for (std::size_t j = 0; j < n; ++j) {
    nodes.push_back(sections[j].center);
    s.nodes.push_back(to_point<K>(sections[j].center));
    s.levels.push_back(section_level(j, n));
    s.section_lengths.push_back(sections[j].length);
    s.min_radius.push_back(sections[j].min_radius);
    s.max_radius.push_back(sections[j].max_radius);
  }
  node_frames(nodes, T, N, B);
  for (std::size_t j = 0; j < n; ++j) {
    s.tangents.push_back(to_vector<K>(T[j]));
    s.normals.push_back(to_vector<K>(N[j]));
    s.binormals.push_back(to_vector<K>(B[j]));
  }
  for (std::size_t v = 0; v < copy.points.size(); ++v) {
    Skeleton_vertex_code<K> c;
    c.vertex = copy.to_input[v];
    c.point = copy.mesh.point(typename CGAL::Surface_mesh<typename K::Point_3>::Vertex_index(
        typename CGAL::Surface_mesh<typename K::Point_3>::size_type(v)));
    c.level = f.g[v];
    const double position = std::clamp(c.level * double(n - 1), 0.0, double(n - 1));
    c.segment = std::min(std::size_t(std::floor(position)), n - 2);
    c.fraction = position - double(c.segment);
    const Vec3 b = (1 - c.fraction) * nodes[c.segment] + c.fraction * nodes[c.segment + 1];
    const Vec3 o = copy.points[v] - b;
    c.anchor = to_point<K>(b);
    c.offset = to_vector<K>(o);
    c.distance = norm(o);
    c.direction = to_vector<K>(normalized(o));
    c.frame_coordinates = {{dot(o, T[c.segment]), dot(o, N[c.segment]), dot(o, B[c.segment])}};
    s.codes.push_back(c);
  }
}

} // namespace deformation
} // namespace internal

/// The skeleton of patch `patch` of `tm` (the faces f with `get(face_patch, f) == patch`), a
/// cone or a cylinder, and the coding of its vertices (Section 5.1, equation (5.2)).
///
/// The patch is parameterized (see `Skeleton_options::map`): a cone by its disk map φ onto the
/// circle of centre (1/2, 1/2), radius 1/2, with level function g = |φ − c| / R (c the centre,
/// or φ of `options.center_vertex`; R the smallest |φ(v) − c| over the boundary vertices, so
/// that the circles of levels below 1 lie inside the domain); a cylinder by the t coordinate of
/// its annulus map, t = 0 on the shorter boundary and 1 on the longer, every inner vertex the
/// convex combination of its neighbours (t is that of the thesis's unit-square map, solved
/// without the cut, across which it is continuous). Node j is the barycenter of the iso-contour
/// {g = j / (nodes − 1)} (length-weighted; see `Patch_skeleton::nodes` for the end nodes), so
/// the node count does not depend on the mesh. Each vertex is coded on the segment of Σ between
/// the nodes whose levels bracket its g (`Skeleton_vertex_code`).
///
/// \ingroup PkgSmaApplications
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam FacePatchMap a readable face property map with integer values
/// \smaTParamNP
/// \param tm the mesh; not modified
/// \param face_patch the patch of every face (a `Zero_genus_segmentation::face_patch`, for one)
/// \param patch the patch to skeletonize: its faces must form a connected manifold surface of
///        genus 0 with one or two boundaries
/// \param options node count, centre, weights of the map
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel\, also that of the result}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type of `vertex_point_map`\, deduced by `CGAL::Kernel_traits`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{an index of the vertices of `tm` in [0\, `num_vertices(tm)`)\, those of `Skeleton_vertex_code::vertex` and `Skeleton_options::center_vertex`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the kind of the patch, its skeleton Σ (nodes, normals, radii) and the code of every
///          vertex of the patch
/// \throws Invalid_input `bad_parameter`: the patch has no face, is not manifold, is a body
///         (three or more boundaries), closed, or of genus > 0; the node count is out of range;
///         the centre vertex is not an inner vertex of a cone patch; the disk map folds (the
///         centre is in no UV triangle). The kinds of `check_surface_mesh()` for `tm` and the
///         patch (such as `degenerate_face` for a zero-area face with geometric weights), and
///         those of `parameterize_disk()`.
/// \complexity one convex-combination solve on the patch, then O(F + C) for F faces and C
///         section crossings (each face is visited once for all sections it crosses)
template <class TriangleMesh, class FacePatchMap, class NamedParameters = parameters::Default_named_parameters>
Patch_skeleton<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
compute_patch_skeleton(const TriangleMesh& tm, FacePatchMap face_patch, std::size_t patch,
                       const Skeleton_options& options = Skeleton_options(),
                       const NamedParameters& np = parameters::default_values())
{
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  namespace D = internal::deformation;
  const char* caller = "compute_patch_skeleton";
  internal::check_surface_mesh(tm, caller, Surface_requirements(), np);
  if (options.nodes < min_skeleton_nodes || options.nodes > max_skeleton_nodes)
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the skeleton needs from ", min_skeleton_nodes,
                                " to ", max_skeleton_nodes, " nodes; ", options.nodes, " were asked for");
  D::Patch_copy<K> copy = D::copy_patch<K>(tm, face_patch, patch, np, caller);
  Patch_skeleton<K> s;
  s.kind = D::check_patch_kind(copy, patch, options, caller);
  s.patch_faces = copy.triangles.size();
  std::size_t center = std::size_t(-1);
  if (options.center_vertex != std::size_t(-1)) {
    const auto it = std::find(copy.to_input.begin(), copy.to_input.end(), options.center_vertex);
    const bool on_boundary =
        it != copy.to_input.end() && !copy.loops.empty() &&
        std::any_of(copy.loops.begin(), copy.loops.end(), [&](const auto& loop) {
          return std::find(loop.begin(), loop.end(), std::size_t(it - copy.to_input.begin())) != loop.end();
        });
    if (s.kind != Patch_kind::cone || it == copy.to_input.end() || on_boundary)
      internal::throw_input_error(Error_kind::bad_parameter, caller, ": the centre vertex ", options.center_vertex,
                                  s.kind != Patch_kind::cone ? " is only for a cone; patch " + std::to_string(patch) +
                                                                   " is a cylinder (its sections are t = const)"
                                  : on_boundary ? " is on the boundary of the patch; an inner vertex is needed"
                                                : " is not a vertex of patch " + std::to_string(patch));
    center = std::size_t(it - copy.to_input.begin());
  }
  const D::Level_function f = s.kind == Patch_kind::cone ? D::cone_levels(copy, options.map, center)
                                                          : D::cylinder_levels(copy, options.map, caller);
  if (!f.bijective || f.g.size() != copy.points.size())
    internal::parameterization::throw_hinted_error(Error_kind::bad_parameter, "use positive weights (mean value, shape preserving)",
                                         caller, ": patch ", patch, ": the disk map folds, the centre of its circles "
                                         "cannot be placed on the surface");
  s.center = f.center;
  s.domain_radius = f.radius;
  s.bijective = f.bijective;
  const auto sections = D::patch_sections(copy, s.kind, f, options.nodes, s.interpolated_nodes);
  D::fill_skeleton(copy, f, sections, s);
  return s;
}

/// The skeleton of `tm` itself, a cone (a disk) or a cylinder (an annulus): as the other
/// overload, every face in one patch.
/// \ingroup PkgSmaApplications
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the mesh, a disk or an annulus; not modified
/// \param options node count, centre, weights of the map
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel\, also that of the result}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type of `vertex_point_map`\, deduced by `CGAL::Kernel_traits`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{an index of the vertices of `tm` in [0\, `num_vertices(tm)`)\, those of `Skeleton_vertex_code::vertex` and `Skeleton_options::center_vertex`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the skeleton of `tm` and the coding of its vertices
/// \throws as the other overload
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Patch_skeleton<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
compute_patch_skeleton(const TriangleMesh& tm, const Skeleton_options& options = Skeleton_options(),
                       const NamedParameters& np = parameters::default_values())
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  return compute_patch_skeleton(tm, CGAL::Constant_property_map<face_descriptor, std::size_t>(0), 0, options, np);
}

/// @}

/// \name Bodies: the split by nearest boundary (Section 5.1)
/// @{

/// The sub-patch of a face outside the body (`Body_split::face_sub_patch`), and the parent of
/// the root body node (`Body_node::parent`).
constexpr std::size_t no_sub_patch = std::size_t(-1);

/// The range of `Body_split_options::max_levels`.
constexpr std::size_t max_body_split_levels = 64;

/// Options of `split_body_patch()`.
struct Body_split_options
{
  /// A sub-patch with three or more boundaries whose area is below this fraction of the body's
  /// area is a *small body*, kept as it is (the thesis's ε: its skeleton joins its centre of
  /// mass to the barycenters of its boundaries); a larger one is split again. In [0, 1]; 0
  /// splits every body until only cones and cylinders remain.
  double small_body_fraction = 0.05;
  /// The deepest split, in [1, `max_body_split_levels`]: a sub-patch that is still a body
  /// (and not small) after this many levels of splits makes the split fail.
  std::size_t max_levels = 8;
};

/// A split curve: a boundary cycle of a region made by a split that runs, at least in part,
/// along a sibling region (the other boundaries of a region are the body's boundaries or curves
/// of an earlier split). The curves of one split share their arcs: each region records its own
/// closed cycle.
template <class Kernel>
struct Split_curve
{
  /// The cycle's vertices (indices in the `vertex_index_map`), in order, the region on the left.
  std::vector<std::size_t> vertices;
  /// The sub-patch it bounds; `no_sub_patch` when it bounds a body split further.
  std::size_t sub_patch = no_sub_patch;
  std::size_t body_node = 0; ///< the split (`Body_split::body_nodes`) that made it
  typename Kernel::Point_3 barycenter; ///< its length-weighted barycenter
  double length = 0;                 ///< its length
};

/// One split of the recursion: the body, or a sub-body split further.
template <class Kernel>
struct Body_node
{
  /// The node of the skeleton tree: the centroid of the barycenters of its split curves.
  typename Kernel::Point_3 point;
  std::size_t parent = no_sub_patch; ///< the split that made the region it splits; `no_sub_patch` for the body
  std::size_t level = 1;             ///< 1 for the body, its parent's + 1 otherwise
  std::size_t faces = 0;             ///< faces of the region it splits
};

/// The split of a body patch by `split_body_patch()`.
template <class Kernel>
struct Body_split
{
  std::size_t patch = 0; ///< the patch split
  /// The sub-patch of every face, by its index in the `face_index_map`; `no_sub_patch` for the
  /// faces outside the body. Every face of the body is in exactly one sub-patch. Usable as the
  /// face → patch map of `compute_patch_skeleton()` (`CGAL::make_property_map(face_sub_patch)`
  /// for a `Surface_mesh`).
  std::vector<std::size_t> face_sub_patch;
  /// The kind of each sub-patch, by its counted topology: cone (one boundary), cylinder (two),
  /// body (three or more: a small body).
  std::vector<Patch_kind> kinds;
  std::vector<std::size_t> sub_patch_faces;      ///< faces of each sub-patch
  std::vector<double> sub_patch_area;            ///< area of each sub-patch
  std::vector<std::size_t> sub_patch_boundaries; ///< boundary cycles of each sub-patch
  std::vector<long> sub_patch_euler;             ///< Euler characteristic V − E + F of each sub-patch (2 − boundaries)
  /// The body's boundaries (indices into `boundaries`) that are boundary cycles of each sub-patch
  /// (one for every sub-patch of the first split, as a rule).
  std::vector<std::vector<std::size_t>> original_boundaries;
  std::vector<std::size_t> sub_patch_node; ///< the split (index into `body_nodes`) that made each sub-patch
  /// The body's boundary cycles (vertex indices), in the order of their lexicographically
  /// smallest point, which is also the order of the first split's regions.
  std::vector<std::vector<std::size_t>> boundaries;
  std::vector<Split_curve<Kernel>> split_curves; ///< the curves of every split
  std::vector<Body_node<Kernel>> body_nodes;     ///< the splits, the body's first
  std::size_t pinch_repairs = 0; ///< fans given to a neighbouring region to keep the sub-patches manifold
  double body_area = 0;          ///< the body's area
};

namespace internal {
namespace deformation {

/// The boundary cycles of the body `copy`, checked to be of genus 0 with three or more.
template <class K>
void check_body(const Patch_copy<K>& copy, std::size_t patch, const char* caller)
{
  Surface_requirements requirements;
  requirements.allow_degenerate_faces = true; // the split measures distances, nothing divides by an area
  requirements.require_connected = true;
  const std::string where = std::string(caller) + ": patch " + std::to_string(patch) + ": ";
  const auto summary = internal::checked_topology_summary(copy.mesh, where, requirements, parameters::default_values());
  const std::size_t b = summary.boundaries.size();
  if (summary.genus != 0 || b < 3)
    throw_input_error(Error_kind::bad_parameter, where, "a body split needs genus 0 and three or more boundaries; the patch has genus ",
                      summary.genus, " and ", b, b == 1 ? " boundary" : " boundaries",
                      summary.genus == 0 && b == 1 ? " (a cone: compute_patch_skeleton takes it as it is)"
                      : summary.genus == 0 && b == 2 ? " (a cylinder: compute_patch_skeleton takes it as it is)"
                                                     : "");
}

template <class K>
std::vector<std::size_t> to_input_vertices(const Patch_copy<K>& copy, const std::vector<std::size_t>& vertices)
{
  std::vector<std::size_t> out;
  for (std::size_t v : vertices)
    out.push_back(copy.to_input[v]);
  return out;
}

/// The public result from the split of the copy.
template <class K>
Body_split<K> make_body_split(const Patch_copy<K>& copy, const Split_result& r, std::size_t patch, std::size_t faces)
{
  Body_split<K> out;
  out.patch = patch;
  out.face_sub_patch.assign(faces, no_sub_patch);
  for (std::size_t f = 0; f < r.face_sub.size(); ++f)
    out.face_sub_patch[copy.to_input_face[f]] = r.face_sub[f];
  for (const auto& sub : r.subs) {
    out.kinds.push_back(sub.boundaries == 1 ? Patch_kind::cone : sub.boundaries == 2 ? Patch_kind::cylinder : Patch_kind::body);
    out.sub_patch_faces.push_back(sub.faces);
    out.sub_patch_area.push_back(sub.area);
    out.sub_patch_boundaries.push_back(sub.boundaries);
    out.sub_patch_euler.push_back(sub.euler);
    out.original_boundaries.push_back(sub.original);
    out.sub_patch_node.push_back(sub.node);
  }
  for (const auto& loop : r.original_loops)
    out.boundaries.push_back(to_input_vertices(copy, loop));
  for (const auto& c : r.curves)
    out.split_curves.push_back(Split_curve<K>{to_input_vertices(copy, c.vertices), c.sub, c.node, to_point<K>(c.barycenter), c.length});
  for (const auto& n : r.nodes)
    out.body_nodes.push_back(Body_node<K>{to_point<K>(n.point), n.parent, n.level, n.region_faces});
  out.pinch_repairs = r.pinch_repairs;
  out.body_area = r.area;
  return out;
}

} // namespace deformation
} // namespace internal

/// Splits the body patch `patch` of `tm` (genus 0, three or more boundaries) into Voronoi-like
/// sub-patches by nearest boundary (end of Section 5.1), recursively until only cones,
/// cylinders and small bodies remain.
///
/// Every face of the body goes to the boundary nearest to it on the surface: a multi-source
/// Dijkstra on the dual graph, from the faces along each boundary (starting at the distance
/// from their centroid to the midpoint of their boundary edge), a step between neighbouring
/// faces costing the distance between their centroids. Ties are broken by a total order: the
/// boundaries are ranked by their lexicographically smallest point, and a face takes the
/// smallest (distance, rank); every distance is computed symmetrically, so the split does not
/// depend on how the vertices and faces are numbered (only the sub-patch numbers follow the
/// ranks). The borders between the regions are mesh edges (no refinement: `tm` is unchanged
/// and the sub-patches are unions of its faces). A region whose faces form two fans around a
/// vertex gives the smaller fan to its neighbour (`pinch_repairs`). Then each region's topology
/// is counted exactly (boundary cycles, V − E + F): a region with one boundary is a cone, with
/// two a cylinder (the body's boundary and its split curve, as a rule), with three or more a
/// body, split again the same way (by nearest boundary among its own boundaries) unless its
/// area is below `small_body_fraction` of the body's.
///
/// \ingroup PkgSmaApplications
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam FacePatchMap a readable face property map with integer values
/// \smaTParamNP
/// \param tm the mesh; not modified
/// \param face_patch the patch of every face (a `Zero_genus_segmentation::face_patch`, for one)
/// \param patch the body to split
/// \param options the small-body fraction and the depth of the recursion
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel\, also that of the result}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type of `vertex_point_map`\, deduced by `CGAL::Kernel_traits`}
///   \cgalParamNEnd
///   \smaParamVertexIndex
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{an index of the faces of `tm` in [0\, `num_faces(tm)`)\, that of `Body_split::face_sub_patch`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `face_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the sub-patch of every face of the body, the sub-patches and the splits that made
///          them
/// \throws Invalid_input `bad_parameter`: an option out of range; the patch has no face, is not
///         manifold, or is not a body (genus > 0, one or two boundaries, closed); the body
///         cannot be split (a region grown from a boundary would be a lone region, not
///         connected, or keep a pinch no neighbour can take; a sub-body is still not small
///         after `max_levels` splits). The kinds of `check_surface_mesh()` for `tm`.
/// \complexity O(L F log F) for F faces of the body and L levels of splits
template <class TriangleMesh, class FacePatchMap, class NamedParameters = parameters::Default_named_parameters>
Body_split<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
split_body_patch(const TriangleMesh& tm, FacePatchMap face_patch, std::size_t patch,
                 const Body_split_options& options = Body_split_options(),
                 const NamedParameters& np = parameters::default_values())
{
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  namespace D = internal::deformation;
  const char* caller = "split_body_patch";
  internal::check_surface_mesh(tm, caller, Surface_requirements(), np);
  if (!(options.small_body_fraction >= 0 && options.small_body_fraction <= 1))
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the small-body fraction ",
                                options.small_body_fraction, " is not in [0, 1]");
  if (options.max_levels < 1 || options.max_levels > max_body_split_levels)
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": max_levels ", options.max_levels,
                                " is not in [1, ", max_body_split_levels, "]");
  const D::Patch_copy<K> copy = D::copy_patch<K>(tm, face_patch, patch, np, caller);
  D::check_body(copy, patch, caller);
  const D::Split_mesh<CGAL::Surface_mesh<typename K::Point_3>> mesh(copy.mesh, copy.points);
  const auto fail = [&](const std::string& why) {
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": patch ", patch,
                                ": the body cannot be split by nearest boundary: ", why);
  };
  D::Body_splitter<CGAL::Surface_mesh<typename K::Point_3>> splitter(mesh, options.small_body_fraction,
                                                                      options.max_levels, fail);
  return D::make_body_split(copy, splitter.run(), patch, num_faces(tm));
}

/// The split of `tm` itself, a body: as the other overload, every face in one patch.
/// \ingroup PkgSmaApplications
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the body; not modified
/// \param options the small-body fraction and the depth of the recursion
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel\, also that of the result}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type of `vertex_point_map`\, deduced by `CGAL::Kernel_traits`}
///   \cgalParamNEnd
///   \smaParamVertexIndex
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{an index of the faces of `tm` in [0\, `num_faces(tm)`)\, that of `Body_split::face_sub_patch`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `face_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the split of `tm`
/// \throws as the other overload
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Body_split<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
split_body_patch(const TriangleMesh& tm, const Body_split_options& options = Body_split_options(),
                 const NamedParameters& np = parameters::default_values())
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  return split_body_patch(tm, CGAL::Constant_property_map<face_descriptor, std::size_t>(0), 0, options, np);
}

/// The skeleton tree of a body (Section 5.1): the skeletal line of every cone and cylinder
/// sub-patch, joined to the node of the split that made it, and the star of every small body.
template <class Kernel>
struct Body_skeleton
{
  /// The skeleton of each sub-patch by `compute_patch_skeleton()` on the sub-patch; for a small
  /// body, a skeleton of kind body with no node and no code.
  std::vector<Patch_skeleton<Kernel>> sub_skeletons;
  /// The node of each sub-patch's skeleton that joins its body node: the end node (0 or the
  /// last) nearer to it; `no_sub_patch` for a small body.
  std::vector<std::size_t> joints;
  /// Small bodies: the centre of mass of the sub-patch (area-weighted centroids of its faces);
  /// the body node for the other sub-patches.
  std::vector<typename Kernel::Point_3> centers;
  /// The edges of the tree that are not segments of a sub-patch's Σ: body node – joint, body
  /// node – parent body node, body node – small-body centre, small-body centre – barycenter of
  /// each of its boundaries.
  std::vector<std::array<typename Kernel::Point_3, 2>> joins;
};

namespace internal {
namespace deformation {

/// A small body's centre of mass and its boundary barycenters.
template <class K>
std::pair<Vec3, std::vector<Vec3>> small_body_star(const Patch_copy<K>& copy)
{
  CGAL_SMA_USE_VECTOR_3_HELPERS;
  Vec3 sum{{0, 0, 0}};
  double area = 0;
  for (const auto& t : copy.triangles) {
    const Vec3 &a = copy.points[t[0]], &b = copy.points[t[1]], &c = copy.points[t[2]];
    const double w = 0.5 * norm(cross(b - a, c - a));
    sum = sum + (w / 3) * (a + b + c);
    area += w;
  }
  std::vector<Vec3> ends;
  for (const auto& loop : topology_summary(copy.mesh).boundaries) {
    std::vector<Vec3> points;
    for (auto h : loop.halfedges)
      points.push_back(copy.points[std::size_t(copy.mesh.source(h))]);
    ends.push_back(loop_section(points).center);
  }
  return {area > 0 ? (1 / area) * sum : copy.points.front(), ends};
}

} // namespace deformation
} // namespace internal

/// The skeleton tree of a split body: `compute_patch_skeleton()` on each cone and cylinder
/// sub-patch of `split` (with `options`, but no `center_vertex`: a cone sub-patch is centred
/// at its disk's centre), joined at the nodes of the splits (`Body_node::point`); small bodies
/// get the thesis's star, their centre of mass joined to the barycenters of their boundaries.
/// `deform_patch()` takes each `sub_skeletons` entry of a cone or cylinder as it takes the
/// skeleton of a patch: it moves the sub-patch's vertices only.
///
/// \ingroup PkgSmaApplications
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the mesh `split` was computed on; not modified
/// \param split the result of `split_body_patch()` on `tm`
/// \param options the options of the sub-patches' skeletons (`center_vertex` is ignored)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel\, also that of the result}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type of `vertex_point_map`\, deduced by `CGAL::Kernel_traits`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{an index of the vertices of `tm` in [0\, `num_vertices(tm)`)\, those of the codes of the sub-skeletons}
///     \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{an index of the faces of `tm` in [0\, `num_faces(tm)`)\, that of `Body_split::face_sub_patch`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `face_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the skeleton of every sub-patch of `split` and the star of every small body, joined
///          at the nodes of the splits
/// \throws Invalid_input as `compute_patch_skeleton()`; `bad_parameter` when `split` does not
///         have one entry per face of `tm`
/// \complexity that of `compute_patch_skeleton()` on each sub-patch
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Body_skeleton<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
compute_body_skeleton(const TriangleMesh& tm, const Body_split<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>& split,
                      const Skeleton_options& options = Skeleton_options(),
                      const NamedParameters& np = parameters::default_values())
{
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  namespace D = internal::deformation;
  const char* caller = "compute_body_skeleton";
  if (split.face_sub_patch.size() != num_faces(tm))
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the split has ", split.face_sub_patch.size(),
                                " faces, the mesh ", num_faces(tm), " (use the result of split_body_patch on this mesh)");
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const auto sub_patch = boost::make_function_property_map<face_descriptor>(
      [&](face_descriptor f) { return split.face_sub_patch[get(fim, f)]; });
  Skeleton_options o = options;
  o.center_vertex = std::size_t(-1);
  Body_skeleton<K> out;
  const auto join = [&](const typename K::Point_3& a, const typename K::Point_3& b) {
    out.joins.push_back(std::array<typename K::Point_3, 2>{{a, b}});
  };
  for (std::size_t k = 0; k < split.kinds.size(); ++k) {
    const auto& node = split.body_nodes[split.sub_patch_node[k]].point;
    if (split.kinds[k] != Patch_kind::body) {
      out.sub_skeletons.push_back(compute_patch_skeleton(tm, sub_patch, k, o, np));
      const auto& nodes = out.sub_skeletons.back().nodes;
      const bool first = CGAL::compare_distance_to_point(node, nodes.front(), nodes.back()) != CGAL::LARGER;
      out.joints.push_back(first ? 0 : nodes.size() - 1);
      out.centers.push_back(node);
      join(node, nodes[out.joints.back()]);
      continue;
    }
    Patch_skeleton<K> none;
    none.kind = Patch_kind::body;
    none.patch_faces = split.sub_patch_faces[k];
    out.sub_skeletons.push_back(none);
    out.joints.push_back(no_sub_patch);
    const auto star = D::small_body_star(D::copy_patch<K>(tm, sub_patch, k, np, caller));
    out.centers.push_back(D::to_point<K>(star.first));
    join(node, out.centers.back());
    for (const auto& end : star.second)
      join(out.centers.back(), D::to_point<K>(end));
  }
  for (const auto& n : split.body_nodes)
    if (n.parent != no_sub_patch)
      join(n.point, split.body_nodes[n.parent].point);
  return out;
}

/// @}

/// \name Skeleton-driven deformation (Section 5.1.2)
/// @{

/// What a `Skeleton_operation` does to its node range [first, last].
enum class Skeleton_operation_kind {
  translate, ///< move the nodes by `vector`
  rotate,    ///< turn the nodes rigidly by `angle` about `vector` through `pivot`
  bend,      ///< curve Σ over the range into an arc of total turn `angle` about `vector`
  scale      ///< scale the section distances D by `factor`
};

/// One edit of Σ or D. The hinge of the range is the node of the range next to the nodes that
/// stay: `last` when the range starts at node 0 and ends before the last node (the free end of
/// a cone is its node 0), `first` otherwise. The vertices coded between an edited and an
/// unedited node blend the two (linearly in their position between the nodes), which makes the
/// transition smooth.
///  - translate: node j += `vector` for j in the range;
///  - rotate: node j → pivot + R (node j − pivot) and the sections turn with R, for j in the
///    range (pivot: `pivot`, or the hinge); the nodes outside the range stay;
///  - bend: Σ over the range is curved into an arc of total turn `angle`: walking from the
///    hinge (which stays) to the other end, the segment reaching the node k steps away turns by
///    `angle` k / (last − first), each hinged at the node before it; the nodes beyond that end
///    follow rigidly, so the patch does not tear;
///  - scale: the distances D of the sections of the range are multiplied by `factor` (the
///    section is scaled about its node).
/// For rotate and bend, a zero `vector` means the normal of the node frame at the hinge
/// (`Patch_skeleton::normals`).
template <class Kernel>
struct Skeleton_operation
{
  Skeleton_operation_kind kind = Skeleton_operation_kind::translate; ///< what it does
  std::size_t first = 0;                 ///< first node of the range
  std::size_t last = std::size_t(-1);    ///< last node of the range (inclusive); -1: the last node
  typename Kernel::Vector_3 vector = typename Kernel::Vector_3(0, 0, 0); ///< translation, or rotation axis (need not be unit)
  double angle = 0;                      ///< rotate, bend: radians, right-handed about the axis
  double factor = 1;                     ///< scale: > 0
  std::optional<typename Kernel::Point_3> pivot; ///< rotate: a point of the axis; default the hinge
};

/// An edit: operations applied in order (each to the state the previous ones left).
template <class Kernel>
using Skeleton_edit = std::vector<Skeleton_operation<Kernel>>;

/// The thesis's envelope test (end of Section 5.1.2) on an edited skeleton: each section is
/// approximated by its minimum and maximum envelope, spheres about its node of radii
/// `Patch_skeleton::min_radius` and `max_radius` (times the section scale). Two sections
/// collide when their minimum envelopes overlap after the edit while their maximum envelopes
/// were apart before it (neighbouring sections always overlap and are not compared).
struct Envelope_verdict
{
  bool self_intersects = false;  ///< some pair of sections collides
  std::size_t checked_pairs = 0; ///< pairs whose maximum envelopes were apart before the edit
  std::size_t colliding_pairs = 0; ///< of which collide after it
  std::size_t first_node = 0;  ///< the checked pair of smallest clearance: its first node
  std::size_t second_node = 0; ///< and its second node
  /// The smallest distance between the minimum envelopes of a checked pair after the edit
  /// (negative: they overlap); 0 when no pair is checked.
  double clearance = 0;
};

/// The result of `deform_patch()`.
template <class Kernel>
struct Skeleton_deformation
{
  /// The deformed point of every vertex of the mesh, by its index in the `vertex_index_map`;
  /// vertices outside the patch, and patch vertices the edit does not move, keep their input
  /// point bit for bit.
  std::vector<typename Kernel::Point_3> points;
  std::vector<typename Kernel::Point_3> nodes; ///< the edited Σ
  std::vector<double> section_scales;          ///< the scale of D at each node
  std::size_t moved_vertices = 0;              ///< vertices whose displacement is not exactly zero
  double max_displacement = 0;                 ///< the largest displacement
  Envelope_verdict envelope;                   ///< the thesis's test on the edited skeleton
};

namespace internal {
namespace deformation {

template <class K>
void check_operation(const Skeleton_operation<K>& op, std::size_t index, std::size_t nodes, const char* caller)
{
  static const char* names[] = {"translate", "rotate", "bend", "scale"};
  const std::string where = std::string(caller) + ": operation " + std::to_string(index) + " (" +
                            names[int(op.kind)] + ")";
  const std::size_t last = op.last == std::size_t(-1) ? nodes - 1 : op.last;
  if (op.first > last || last >= nodes)
    throw_input_error(Error_kind::bad_parameter, where, ": the node range [", op.first, ", ", last,
                      "] is not inside [0, ", nodes - 1, "] (the skeleton has ", nodes, " nodes)");
  const Vec3 v = to_vec3(op.vector);
  if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    throw_input_error(Error_kind::bad_parameter, where, ": the ",
                      op.kind == Skeleton_operation_kind::translate ? "translation" : "axis", " (", v[0], ", ", v[1],
                      ", ", v[2], ") is not finite");
  if (!std::isfinite(op.angle))
    throw_input_error(Error_kind::bad_parameter, where, ": the angle ", op.angle, " is not finite");
  if (op.kind == Skeleton_operation_kind::scale && !(op.factor > 0 && std::isfinite(op.factor)))
    throw_input_error(Error_kind::bad_parameter, where, ": the factor ", op.factor,
                      " is not a finite positive number");
  if (op.pivot) {
    const Vec3 p = to_vec3(*op.pivot);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw_input_error(Error_kind::bad_parameter, where, ": the pivot is not finite");
  }
  if (op.kind == Skeleton_operation_kind::bend && op.first == last && op.angle != 0)
    throw_input_error(Error_kind::bad_parameter, where, ": a bend needs at least two nodes in its range; [",
                      op.first, ", ", last, "] has one");
}

/// The hinge of the range [first, last] of n nodes (see `Skeleton_operation`).
inline std::size_t skeleton_hinge(std::size_t first, std::size_t last, std::size_t n)
{
  return first == 0 && last + 1 < n ? last : first;
}

/// Applies one checked operation; an operation that changes nothing (zero translation or angle,
/// factor 1) is skipped, so that it leaves the coding exact.
template <class K>
void apply_operation(const Skeleton_operation<K>& op, const Patch_skeleton<K>& s, Node_states& states)
{
  CGAL_SMA_USE_VECTOR_3_HELPERS;
  const std::size_t last = op.last == std::size_t(-1) ? s.nodes.size() - 1 : op.last;
  const Vec3 v = to_vec3(op.vector);
  const std::size_t hinge = skeleton_hinge(op.first, last, s.nodes.size());
  const Vec3 axis = norm(v) > 0 ? normalized(v) : to_vec3(s.normals[hinge]);
  switch (op.kind) {
  case Skeleton_operation_kind::translate:
    if (norm(v) > 0)
      states.translate(op.first, last, v);
    break;
  case Skeleton_operation_kind::rotate:
    if (op.angle != 0)
      states.rotate(op.first, last, op.pivot ? to_vec3(*op.pivot) : states.position[hinge], axis, op.angle);
    break;
  case Skeleton_operation_kind::bend:
    if (op.angle != 0)
      states.bend(op.first, last, hinge == last && hinge != op.first, axis, op.angle);
    break;
  case Skeleton_operation_kind::scale:
    if (op.factor != 1)
      states.scale_sections(op.first, last, op.factor);
    break;
  }
}

} // namespace deformation
} // namespace internal

/// Deforms the patch of `skeleton` by `edit` (Section 5.1.2): Σ and D are edited, N is kept,
/// and every vertex of the patch is decoded from its code (`Skeleton_vertex_code`) as
/// p' = p + δ, δ = Σ over its two nodes of weight_j (ΔP_j + (s_j Q_j − I)(p − b)), where ΔP_j,
/// Q_j and s_j are the displacement, rotation and section scale the edit gives node j (see
/// `Skeleton_operation`). Without an edit, or with operations that change nothing, δ is exactly
/// zero and every point comes back bit for bit; a rotation of the whole node range is the
/// rigid rotation of the patch (to rounding). Then the envelope test (`Envelope_verdict`).
/// The displacement is computed in double precision: with an exact kernel the points that do
/// not move keep their exact coordinates, the moved ones are rounded to doubles.
///
/// \ingroup PkgSmaApplications
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the mesh the skeleton was computed on; not modified
/// \param skeleton the result of `compute_patch_skeleton()` on `tm`
/// \param edit the operations, applied in order
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel\, also that of the result}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type of `vertex_point_map`\, deduced by `CGAL::Kernel_traits`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{an index of the vertices of `tm` in [0\, `num_vertices(tm)`)\, that of `Skeleton_vertex_code::vertex` and of `Skeleton_deformation::points`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the deformed point of every vertex, the edited Σ and section scales, the moved-vertex
///          count and largest displacement, and the envelope verdict
/// \throws Invalid_input `bad_parameter`: a node range outside the skeleton, a non-finite
///         translation, axis, pivot or angle, a factor that is not finite and positive, a bend
///         over one node, or a skeleton whose vertices are not vertices of `tm`
/// \complexity O(k N + V + N²) for k operations, N nodes and V vertices (the envelope test
///         compares every pair of sections)
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Skeleton_deformation<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
deform_patch(const TriangleMesh& tm, const Patch_skeleton<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>& skeleton,
             const Skeleton_edit<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>& edit,
             const NamedParameters& np = parameters::default_values())
{
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  namespace D = internal::deformation;
  CGAL_SMA_USE_VECTOR_3_HELPERS;
  const char* caller = "deform_patch";
  const std::size_t n = skeleton.nodes.size();
  if (n < min_skeleton_nodes || skeleton.normals.size() != n || skeleton.min_radius.size() != n ||
      skeleton.max_radius.size() != n)
    internal::throw_input_error(Error_kind::bad_parameter, caller,
                                ": the skeleton is incomplete (use the result of compute_patch_skeleton)");
  auto vpm = internal::vertex_point_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  Skeleton_deformation<K> out;
  out.points.resize(num_vertices(tm));
  for (auto v : vertices(tm))
    out.points[get(vim, v)] = get(vpm, v);
  for (const auto& c : skeleton.codes)
    if (c.vertex >= out.points.size() || c.segment + 1 >= n)
      internal::throw_input_error(Error_kind::bad_parameter, caller, ": the skeleton codes vertex ", c.vertex,
                                  " on segment ", c.segment, ", which the mesh (", out.points.size(),
                                  " vertices) or the skeleton (", n, " nodes) does not have");
  for (std::size_t i = 0; i < edit.size(); ++i)
    D::check_operation(edit[i], i, n, caller);

  std::vector<Vec3> nodes;
  for (const auto& p : skeleton.nodes)
    nodes.push_back(D::to_vec3(p));
  D::Node_states states(nodes);
  for (const auto& op : edit)
    D::apply_operation(op, skeleton, states);

  for (const auto& c : skeleton.codes) {
    const Vec3 delta = states.delta(c.segment, c.fraction, D::to_vec3(c.offset));
    if (delta[0] == 0 && delta[1] == 0 && delta[2] == 0) {
      out.points[c.vertex] = c.point;
      continue;
    }
    out.points[c.vertex] = D::to_point<K>(D::to_vec3(c.point) + delta);
    ++out.moved_vertices;
    out.max_displacement = std::max(out.max_displacement, norm(delta));
  }
  for (const auto& p : states.position)
    out.nodes.push_back(D::to_point<K>(p));
  out.section_scales = states.scale;
  const auto e = D::envelope_test(nodes, states.position, skeleton.min_radius, skeleton.max_radius, states.scale);
  out.envelope.self_intersects = e.colliding_pairs > 0;
  out.envelope.checked_pairs = e.checked_pairs;
  out.envelope.colliding_pairs = e.colliding_pairs;
  out.envelope.first_node = e.first;
  out.envelope.second_node = e.second;
  out.envelope.clearance = e.clearance;
  return out;
}

/// The exact verdict on a deformed mesh, by CGAL's `Polygon_mesh_processing` (exact predicates
/// on the triangles).
struct Exact_self_intersection_verdict
{
  /// The deformation creates a self-intersection: the deformed mesh self-intersects
  /// (`does_self_intersect()`) and the input does not, or, when the input already does, the
  /// deformed mesh has a pair of intersecting faces the input does not have.
  bool self_intersects = false;
  std::size_t input_pairs = 0; ///< pairs of intersecting faces of the input
  std::size_t new_pairs = 0;   ///< pairs of the deformed mesh that are not pairs of the input
};

namespace internal {
namespace deformation {

/// `tm` as a `Surface_mesh` whose vertex i (by `vim`) has point `points[i]`, faces in order.
template <class K, class TM, class VIM>
CGAL::Surface_mesh<typename K::Point_3> mesh_with_points(const TM& tm, VIM vim,
                                                       const std::vector<typename K::Point_3>& points)
{
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
  Mesh m;
  for (const auto& p : points)
    m.add_vertex(p);
  for (auto f : faces(tm)) {
    std::vector<typename Mesh::Vertex_index> corners;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      corners.push_back(typename Mesh::Vertex_index(typename Mesh::size_type(get(vim, target(h, tm)))));
    if (m.add_face(corners) == Mesh::null_face())
      throw_input_error(Error_kind::bad_parameter, "exact_self_intersection_test: the mesh is not a manifold surface");
  }
  return m;
}

template <class Mesh>
std::vector<std::pair<std::size_t, std::size_t>> intersecting_pairs(const Mesh& m)
{
  std::vector<std::pair<typename Mesh::Face_index, typename Mesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(m, std::back_inserter(pairs));
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const auto& [a, b] : pairs)
    out.push_back(std::minmax(std::size_t(a), std::size_t(b)));
  std::sort(out.begin(), out.end());
  return out;
}

} // namespace deformation
} // namespace internal

/// Whether moving the vertices of `tm` to `deformed_points` (a `Skeleton_deformation::points`)
/// creates a self-intersection, decided exactly by CGAL's
/// `Polygon_mesh_processing::does_self_intersect()` (and `self_intersections()` when the input
/// itself self-intersects, to tell the new pairs from the old).
///
/// \ingroup PkgSmaApplications
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the mesh; not modified
/// \param deformed_points the new point of every vertex, by its index in the `vertex_index_map`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{an index of the vertices of `tm` in [0\, `num_vertices(tm)`)\, that of `deformed_points`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns whether the deformed mesh has pairs of intersecting faces that the input does not
///          have, with the count of the input's pairs and of the new ones
/// \throws Invalid_input the kinds of `check_surface_mesh()`; `bad_parameter` when
///         `deformed_points` does not have one finite point per vertex
/// \complexity O(F log F + I) for F faces and I intersecting pairs (box intersection)
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Exact_self_intersection_verdict
exact_self_intersection_test(const TriangleMesh& tm,
                             const std::vector<typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Point_3>& deformed_points,
                             const NamedParameters& np = parameters::default_values())
{
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  namespace D = internal::deformation;
  const char* caller = "exact_self_intersection_test";
  internal::check_surface_mesh(tm, caller, Surface_requirements(), np);
  if (deformed_points.size() != num_vertices(tm))
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": ", deformed_points.size(),
                                " deformed points for a mesh of ", num_vertices(tm), " vertices");
  for (std::size_t i = 0; i < deformed_points.size(); ++i) {
    const auto p = D::to_vec3(deformed_points[i]);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      internal::throw_input_error(Error_kind::bad_parameter, caller, ": the deformed point of vertex ", i,
                                  " is not finite");
  }
  auto vpm = internal::vertex_point_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  std::vector<typename K::Point_3> input_points(num_vertices(tm));
  for (auto v : vertices(tm))
    input_points[get(vim, v)] = get(vpm, v);
  const auto input = D::mesh_with_points<K>(tm, vim, input_points);
  const auto deformed = D::mesh_with_points<K>(tm, vim, deformed_points);
  Exact_self_intersection_verdict verdict;
  const auto before = D::intersecting_pairs(input);
  verdict.input_pairs = before.size();
  if (before.empty()) {
    verdict.self_intersects = CGAL::Polygon_mesh_processing::does_self_intersect(deformed);
    verdict.new_pairs = verdict.self_intersects ? D::intersecting_pairs(deformed).size() : 0;
    return verdict;
  }
  const auto after = D::intersecting_pairs(deformed);
  std::vector<std::pair<std::size_t, std::size_t>> fresh;
  std::set_difference(after.begin(), after.end(), before.begin(), before.end(), std::back_inserter(fresh));
  verdict.new_pairs = fresh.size();
  verdict.self_intersects = !fresh.empty();
  return verdict;
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_SKELETON_DEFORMATION_H
