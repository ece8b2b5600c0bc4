// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_SPHERE_INTERSECTION_H
#define CGAL_SURFACE_MESH_ANALYSIS_SPHERE_INTERSECTION_H

/// \file sphere_intersection.h
/// Exact sphere–mesh intersection (thesis, Sections 2.3.1 and 2.4): for a center p on the
/// surface and radii R_1 < … < R_n, the region U(p, R) — the connected component containing p of
/// the part of the mesh inside the ball B(p, R) — and its boundary curves γ(p, R) on the sphere.
///
/// **Exactness.** Every inside / outside / crossing decision is an exact predicate of the kernel
/// (`compare_squared_distance` between the center and a point, or a segment, against R², with R²
/// computed in the kernel's number type from the given double R). The ball is *open*: a vertex
/// exactly on the sphere is outside and an edge whose closest point is exactly at distance R
/// (a tangency, or a vertex on the sphere with its edge going away) is not crossed. This is the
/// combinatorics of the sphere of radius R − ε for every small enough ε > 0, so every decision
/// agrees with every other one. Curves are traced combinatorially: a crossing point is named by
/// its edge and its rank along the edge (an edge crosses the sphere 0, 1 or 2 times), so both
/// faces of an edge name it the same way and no rounding can change a component count. Two
/// curves may touch geometrically at a vertex lying exactly on the sphere; they are counted as
/// two curves, as for the sphere of radius R − ε.
///
/// **Algorithm** (all radii of one center in one traversal): each vertex and edge met gets the
/// index of the smallest ball it meets (a vertex: a guess from its double distance certified by
/// a floating-point filter or verified by two exact tests, a binary search of exact tests in the
/// rare remaining case; an edge: its ends' smaller index unless the center projects strictly
/// inside it, then a binary search of point–segment tests); the index of the first ball whose
/// region U contains a face is a bottleneck path value, computed by a Dijkstra whose queue has
/// one bucket per radius index (a breadth-first search inside each bucket, O(1) per face); a face
/// is crossed by the spheres from its entry index up to the index of its last vertex to enter,
/// and its arcs for exactly those radii are made when it is popped; each radius's arcs are then
/// chained into curves. Cost: O(F_n + n + Σ_i C_i) for F_n the faces of U(p, R_n) (plus their
/// neighbours) and C_i the faces crossed by the i-th sphere, instead of n full traversals. The
/// mesh is copied once into flat 32-bit arrays, and the per-center scratch is reused (one word
/// per vertex, edge and face, invalidated by a growing base), so a center costs nothing
/// proportional to the mesh outside U(p, R_n) (measured costs: the bubbles documentation page).
///
/// **Meshes with boundary.** A curve that reaches a border edge ends there: it is reported as an
/// open curve (`Sphere_curve::closed` false), and the pieces of the mesh border inside the ball
/// are not part of γ. So a sphere centered near a border gives open arcs, and on a sphere with
/// three holes (the pants) a sphere crossing the three holes gives three open curves.
///
/// **Face subsets.** `Sphere_intersection_options::face_subset` restricts everything to a subset
/// of the faces: U(p, R) grows only through faces of the subset, and an edge between a face of the
/// subset and one outside it (or the mesh border) is a border, on which curves end as above. The
/// answer is the one for the mesh made of the subset's faces alone (the test builds that mesh and
/// compares): a sphere centered on the rim of a hemisphere cut out of a sphere gives one open arc.
///
/// **Geometry** is computed in double from the kernel's coordinates, once per crossing point
/// (from the edge's canonical direction, so both faces use the same point), and never feeds back
/// into a decision: the length of an arc is the exact length r·φ of the arc of the circle (q, r)
/// that the sphere cuts in the face's plane, or (option) the thesis's approximation R·θ with θ the
/// angle between the arc's end points seen from the center.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/point_array.h>
#include <CGAL/Surface_mesh_analysis/internal/bubbles/sphere_tracing.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// How the length of each arc of γ(p, R) is measured.
enum class Arc_length {
  exact_arc,  ///< the exact length r·φ of the arc of the circle cut by the sphere in the face's plane
  chord_angle ///< the thesis's approximation R·θ, θ the angle a p b between the arc's end points
};

/// Options of `sphere_intersections()` that do not fit CGAL's named parameters.
struct Sphere_intersection_options
{
  Arc_length arc_length = Arc_length::exact_arc; ///< how arc lengths are measured
  bool keep_curve_points = false; ///< fill `Sphere_curve::points` (the crossing points in order)
  bool keep_region = false;       ///< fill `Sphere_intersection::region` (the faces of U(p, R))
  /// The face subset, by face index (the `face_index_map`'s): empty for every face, else one
  /// entry per face, true for the faces of the subset (see the file's description).
  std::vector<bool> face_subset;
};

/// One connected component of γ(p, R).
template <class GeomTraits>
struct Sphere_curve
{
  /// The length of the curve, as chosen by `Sphere_intersection_options::arc_length`.
  double length = 0;
  /// The centre of mass of the curve (of its exact arcs, whatever the length option).
  typename GeomTraits::Point_3 centroid;
  /// The normalised sum of the unit normals of the faces the curve crosses, one per arc
  /// (N of Section 2.3.4); the zero vector if it vanishes.
  typename GeomTraits::Vector_3 average_normal;
  /// The unit normal of the average plane of the curve oriented by the surface: the curve runs
  /// with U(p, R) on its left (seen from the faces' normals), and this is its normalised vector
  /// area ½ ∮ (x − b) × dx (an open curve is closed by its chord); the zero vector if it vanishes.
  /// On a tube with outward normals the normals of both curves point towards p.
  typename GeomTraits::Vector_3 plane_normal;
  /// False when the curve ends on the mesh border (both its ends are on border edges).
  bool closed = true;
  /// The number of arcs (one per face crossing; a face may hold several arcs).
  std::size_t arc_count = 0;
  /// The crossing points of the curve in order (an open curve includes its last point), when
  /// `Sphere_intersection_options::keep_curve_points`; empty for a curve inside a single face.
  std::vector<typename GeomTraits::Point_3> points;
};

/// U(p, R) and γ(p, R) for one radius.
template <class TriangleMesh, class GeomTraits>
struct Sphere_intersection
{
  /// The radius R.
  double radius = 0;
  /// The connected components of γ(p, R), in an order that depends only on the mesh and the
  /// center. Empty when the ball contains the whole connected component of p.
  std::vector<Sphere_curve<GeomTraits>> curves;
  /// The faces of U(p, R) (when `Sphere_intersection_options::keep_region`).
  std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor> region;
};

namespace internal {
namespace bubbles {

// `check_radii()` whose message starts with `caller` (none when it is empty).
inline void check_radii(const std::vector<double>& radii, const std::string& caller)
{
  const std::string at = caller.empty() ? std::string() : caller + ": ";
  if (radii.empty())
    throw_input_error(Error_kind::bad_parameter, at, "no radius given");
  for (std::size_t i = 0; i < radii.size(); ++i) {
    if (!std::isfinite(radii[i]) || !(radii[i] > 0))
      throw_input_error(Error_kind::bad_parameter, at, "radius ", i, " is ", radii[i],
                        "; radii must be finite and positive");
    if (i > 0 && !(radii[i] > radii[i - 1]))
      throw_input_error(Error_kind::bad_parameter, at, "radii must be strictly increasing (radius ", i, " = ",
                        radii[i], " follows ", radii[i - 1], ")");
  }
}

template <class TriangleMesh, class NamedParameters>
double bounding_box_diagonal(const TriangleMesh& tm, const NamedParameters& np)
{
  auto vpm = internal::vertex_point_map(tm, np);
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  bool first = true;
  for (auto v : vertices(tm)) {
    const std::array<double, 3> c = to_array(get(vpm, v));
    for (int k = 0; k < 3; ++k) {
      lo[k] = first ? c[k] : (std::min)(lo[k], c[k]);
      hi[k] = first ? c[k] : (std::max)(hi[k], c[k]);
    }
    first = false;
  }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

template <class GeomTraits>
Sphere_curve<GeomTraits> to_public(const Traced_curve& t)
{
  using P = typename GeomTraits::Point_3;
  using V = typename GeomTraits::Vector_3;
  Sphere_curve<GeomTraits> c;
  c.length = t.length;
  c.centroid = P(t.centroid[0], t.centroid[1], t.centroid[2]);
  c.average_normal = V(t.average_normal[0], t.average_normal[1], t.average_normal[2]);
  c.plane_normal = V(t.plane_normal[0], t.plane_normal[1], t.plane_normal[2]);
  c.closed = t.closed;
  c.arc_count = t.arcs;
  for (const Vec3& p : t.points)
    c.points.push_back(P(p[0], p[1], p[2]));
  return c;
}

template <class TriangleMesh, class NamedParameters>
auto make_tracer(const TriangleMesh& tm, const NamedParameters& np, const std::vector<bool>& face_subset,
                 const std::string& caller)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  if (!face_subset.empty() && face_subset.size() != num_faces(tm))
    throw_input_error(Error_kind::bad_parameter, caller, ": the face subset has ", face_subset.size(),
                      " entries, the mesh ", num_faces(tm), " faces");
  if (!fits_flat_indices(num_vertices(tm), num_faces(tm)))
    throw_input_error(Error_kind::bad_parameter, caller, ": the mesh has ", num_vertices(tm), " vertices and ",
                      num_faces(tm), " faces; the sphere tracer indexes them in 32 bits (at most ",
                      std::size_t(no_index) / 8, " of each)");
  auto vpm = internal::vertex_point_map(tm, np);
  const GT gt = choose_parameter<GT>(get_parameter(np, internal_np::geom_traits));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  return Sphere_tracer<GT, face_descriptor>(
      make_flat_mesh<typename GT::Point_3>(tm, vpm, vim, fim, face_subset), gt);
}

// The face indices around vertex p that belong to the tracer's face subset.
template <class TriangleMesh, class Tracer, class FaceIndexMap>
std::vector<std::size_t> start_faces(const TriangleMesh& tm,
                                     typename boost::graph_traits<TriangleMesh>::vertex_descriptor p,
                                     const Tracer& tracer, FaceIndexMap fim)
{
  std::vector<std::size_t> start;
  for (auto f : faces_around_target(halfedge(p, tm), tm))
    if (f != boost::graph_traits<TriangleMesh>::null_face() && tracer.mesh().allowed[get(fim, f)])
      start.push_back(get(fim, f));
  return start;
}

template <class TriangleMesh, class GT, class Tracer>
std::vector<Sphere_intersection<TriangleMesh, GT>>
run_public(Tracer& tracer, const typename GT::Point_3& c, const std::vector<std::size_t>& start,
           const std::vector<double>& radii, const Sphere_intersection_options& options)
{
  tracer.chord_angle = (options.arc_length == Arc_length::chord_angle);
  tracer.keep_points = options.keep_curve_points;
  tracer.keep_region = options.keep_region;
  auto traced = tracer.run(c, start, radii);
  std::vector<Sphere_intersection<TriangleMesh, GT>> out(radii.size());
  for (std::size_t i = 0; i < radii.size(); ++i) {
    out[i].radius = radii[i];
    for (const Traced_curve& t : traced[i].curves)
      out[i].curves.push_back(to_public<GT>(t));
    out[i].region = std::move(traced[i].region);
  }
  return out;
}

} // namespace bubbles
} // namespace internal

/// Throws `Invalid_input` (`bad_parameter`) unless `radii` is what `sphere_intersections()` and
/// `classify_vertices()` need: at least one radius, each finite and positive, strictly
/// increasing. The message names the first radius that fails, by its 0-based position
/// ("radius 1 is -2; radii must be finite and positive"). O(number of radii).
/// \ingroup PkgSmaBubbles
/// \param radii the radii to check
inline void check_radii(const std::vector<double>& radii)
{
  internal::bubbles::check_radii(radii, std::string());
}

/// Computes U(p, R_i) and γ(p, R_i) for the center p = the point of vertex `p` and every radius
/// R_i of `radii`, in one traversal (see the file's description).
///
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \smaTParamNP
/// \param tm a manifold triangle mesh, with or without boundary, any number of components
/// \param p the center vertex
/// \param radii finite, positive, strictly increasing
/// \param options arc length measure, whether to keep curve points and regions, face subset
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \return one `Sphere_intersection` per radius, in the order of `radii`
/// \pre `p` is a vertex of `tm` (not checked; the rest is)
/// \throws Invalid_input (`empty_mesh`, `not_triangle_mesh`, `non_finite_coordinates`,
///         `non_manifold_vertex`, `non_manifold_edge`) from `check_surface_mesh()`;
///         (`bad_parameter`) when `radii` is empty, a radius is not finite and positive, or the
///         radii are not strictly increasing, when `options.face_subset` is neither empty nor of
///         one entry per face, when no face around `p` is in it, or when the mesh has more than
///         2²⁹ vertices or faces (the tracer's indices are 32-bit)
/// \note O(V + F) to set up, then O(F_n + n + Σ_i C_i) (F_n: faces of U(p, R_n) and their
///       neighbours, C_i: faces crossed by the i-th sphere); the entry check is O(V + F) too.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
std::vector<Sphere_intersection<TriangleMesh, typename GetGeomTraits<TriangleMesh, NamedParameters>::type>>
sphere_intersections(const TriangleMesh& tm,
                     typename boost::graph_traits<TriangleMesh>::vertex_descriptor p,
                     const std::vector<double>& radii,
                     const Sphere_intersection_options& options = Sphere_intersection_options(),
                     const NamedParameters& np = parameters::default_values())
{
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  internal::check_surface_mesh(tm, "sphere_intersections", Surface_requirements(), np);
  internal::bubbles::check_radii(radii, "sphere_intersections");
  auto tracer = internal::bubbles::make_tracer(tm, np, options.face_subset, "sphere_intersections");
  const auto start =
      internal::bubbles::start_faces(tm, p, tracer, CGAL::get_initialized_face_index_map(tm, np));
  if (start.empty())
    internal::throw_input_error(Error_kind::bad_parameter,
                                "sphere_intersections: no face of the center vertex is in the face subset");
  auto vpm = internal::vertex_point_map(tm, np);
  return internal::bubbles::run_public<TriangleMesh, GT>(tracer, get(vpm, p), start, radii, options);
}

/// Computes U(c, R_i) and γ(c, R_i) for a center `c` on face `f` (for example a point given by
/// barycentric coordinates); the region grows from `f`, which is declared to contain `c`. When no
/// edge of `f` meets the ball, γ is one closed curve inside `f` (the circle cut in its plane).
///
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \smaTParamNP
/// \param tm a manifold triangle mesh, with or without boundary, any number of components
/// \param f the face of the center
/// \param c the center, assumed to lie on `f` (not checked: the region grows from `f` anyway)
/// \param radii finite, positive, strictly increasing
/// \param options as for the vertex overload
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns one `Sphere_intersection` per radius, in the order of `radii`
/// \pre `c` lies on `f`
/// \throws Invalid_input as the vertex overload, and (`bad_parameter`) when `f` is the null face
///         or not in `options.face_subset`
/// \note same complexity as the vertex overload.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
std::vector<Sphere_intersection<TriangleMesh, typename GetGeomTraits<TriangleMesh, NamedParameters>::type>>
sphere_intersections(const TriangleMesh& tm,
                     typename boost::graph_traits<TriangleMesh>::face_descriptor f,
                     const typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Point_3& c,
                     const std::vector<double>& radii,
                     const Sphere_intersection_options& options = Sphere_intersection_options(),
                     const NamedParameters& np = parameters::default_values())
{
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  internal::check_surface_mesh(tm, "sphere_intersections", Surface_requirements(), np);
  internal::bubbles::check_radii(radii, "sphere_intersections");
  if (f == boost::graph_traits<TriangleMesh>::null_face())
    internal::throw_input_error(Error_kind::bad_parameter, "sphere_intersections: the face of the center is the null face");
  auto tracer = internal::bubbles::make_tracer(tm, np, options.face_subset, "sphere_intersections");
  const std::size_t fi = get(CGAL::get_initialized_face_index_map(tm, np), f);
  if (!tracer.mesh().allowed[fi])
    internal::throw_input_error(Error_kind::bad_parameter,
                                "sphere_intersections: the face of the center is not in the face subset");
  return internal::bubbles::run_public<TriangleMesh, GT>(tracer, c, {fi}, radii, options);
}

/// U(p, R) and γ(p, R) for one radius: `sphere_intersections(tm, p, {R}, options, np)[0]`.
/// \ingroup PkgSmaBubbles
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \smaTParamNP
/// \param tm a manifold triangle mesh
/// \param p the center vertex
/// \param R the radius, finite and positive
/// \param options as for `sphere_intersections()`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the intersection
/// \pre `p` is a vertex of `tm`
/// \throws Invalid_input as `sphere_intersections()`; (`bad_parameter`) when R is not finite and
///         positive
/// \note O(V + F) (entry check and set-up) plus O(F_R) for the faces of U(p, R).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Sphere_intersection<TriangleMesh, typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
sphere_intersection(const TriangleMesh& tm,
                    typename boost::graph_traits<TriangleMesh>::vertex_descriptor p, double R,
                    const Sphere_intersection_options& options = Sphere_intersection_options(),
                    const NamedParameters& np = parameters::default_values())
{
  return sphere_intersections(tm, p, std::vector<double>{R}, options, np).front();
}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_SPHERE_INTERSECTION_H
