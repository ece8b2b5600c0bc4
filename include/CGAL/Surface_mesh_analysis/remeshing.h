// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_REMESHING_H
#define CGAL_SURFACE_MESH_ANALYSIS_REMESHING_H

/// \file remeshing.h
/// Remeshing through a parameterization (thesis Section 5.2): the surface is cut open and mapped
/// onto a convex domain (`parameterize_surface()`, one chart per connected component: a disk
/// map for a disk, the global parameterization with its cut graph for any genus), a coarse
/// triangulation S^0 of every chart's domain is refined, and the refined domain is lifted back
/// onto the surface.
///
/// - **Regular remeshing** (`regular_remesh()`): S^0 subdivided 1-to-4 r times, S^r. Every
///   domain vertex p is lifted to phi^-1(p) = alpha v_i + beta v_j + gamma v_k, the barycentric
///   combination of the corners of the UV triangle that contains p, found by exact orientation
///   tests (a point on an edge or a vertex counts as inside). The remesh has subdivision
///   connectivity: its interior vertices have valence 6 except the base vertices.
/// - **Adaptive remeshing** (`adaptive_remesh()`): starting from S^1, the triangles t whose error
///   E(t) = max { dist(phi^-1(p_i), pi(t)) : p_i a vertex of the input whose UV lies in t } (pi(t) the
///   plane of the lifted triangle) exceeds epsilon are split 1-to-4 (red); the neighbours are then
///   closed by the red-green rule [Bank, Sherman, Weiser 1983]: a triangle with two split edges, or
///   an edge split twice, is split red; one with one split edge is split in two (green), so that the
///   result has no T-vertex. The iteration stops when E(t) <= epsilon for every triangle, or at
///   `Remeshing_options::max_depth`.
///
/// **Base domain and coherent borders** (Section 5.2.1). S^0 is, per chart, the fan from the
/// centroid of the base vertices to the base vertices, which are border vertices of the chart:
/// the ends of the seam sides (where the cut graph branches, or where a seam meets a boundary of
/// the surface), the corners of the convex domain (so that every base edge lies on one straight
/// side and no domain triangle folds), at least six of them (so that the centre of a disk is a
/// regular vertex), and, with every base vertex inside a seam side, its copy on the other side of
/// the seam. A seam side and its twin are thus cut at the same points of the surface; the points
/// along a base border edge are placed by 3D arc length, computed on one side of the seam and used
/// for both, and every vertex has one canonical name in an integer barycentric lattice (no
/// coordinate comparison): the sides of every seam are stitched, the remesh of a closed surface is
/// closed and watertight, and the vertices along a seam are regular (valence 6 inside a side).
///
/// **Domain.** The convex domain is the unit square; when no square border fits the cut disk
/// (see `parameterize_disk()`), the circle, whose base vertices then include eight points spread
/// along it (the samples on a base edge then lie on the circle's polygon).
///
/// Not handled: a closed surface of genus 0, whose cut graph is a path whose two ends fold the
/// chart's border onto itself (`Error_kind::wrong_topology`); the atlas of a segmentation (one
/// chart per patch, `atlas.h`) is not yet remeshed with shared borders.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/internal/remeshing/base_domain.h>
#include <CGAL/Surface_mesh_analysis/internal/remeshing/refinement.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// Options of `regular_remesh()` and `adaptive_remesh()`.
struct Remeshing_options
{
  /// The cut graph and the convex-combination map; `parameterization.map.border` is replaced by
  /// `Border_shape::square` (then `Border_shape::circle` when no square border fits).
  Global_parameterization_options parameterization;
  /// `adaptive_remesh()`: the deepest subdivision level, in [1, 16].
  int max_depth = 10;
  /// The largest remesh allowed (faces), in [1, 50 000 000]: `regular_remesh()` refuses a level
  /// whose 4^r growth exceeds it (about 150 bytes per face are needed), `adaptive_remesh()` stops
  /// refining before exceeding it (and reports `converged == false`).
  std::size_t max_faces = 4000000;
};

/// The domain a remesh's parameterization maps onto.
enum class Remeshing_domain {
  square, ///< the unit square
  circle  ///< the circle, when no square border fits the cut disk
};

/// The result of `regular_remesh()` and `adaptive_remesh()`.
/// \tparam Kernel the kernel of the input's points
template <class Kernel>
struct Remeshing_result
{
  /// The mesh type of the remesh.
  using Mesh = CGAL::Surface_mesh<typename Kernel::Point_3>;
  /// The remesh: counterclockwise as the input, every vertex on the input surface (up to the
  /// rounding of the barycentric combination).
  Mesh mesh;
  /// The chart (connected component of the input) of every face of `mesh`, by face index.
  std::vector<std::size_t> face_chart;
  /// The three vertices of every face of `mesh` (by face index), as vertex indices of `mesh`,
  /// counterclockwise.
  std::vector<std::array<std::size_t, 3>> face_vertices;
  /// The UVs of those three vertices on the face's chart (`face_uv[f][k]` is the UV of
  /// `face_vertices[f][k]`), in `parameterization`'s UV space: the domain triangle of the face.
  std::vector<std::array<typename Kernel::Point_2, 3>> face_uv;
  std::size_t base_vertices = 0; ///< the number of vertices of S^0
  std::size_t base_faces = 0;    ///< the number of faces of S^0
  /// The deepest subdivision level of a face (r for a regular remesh).
  int levels = 0;
  /// The largest E(t) over the faces (the distance from an input vertex to the plane of the remesh
  /// triangle whose domain triangle contains its UV).
  double max_error = 0;
  /// `adaptive_remesh()`: E(t) <= epsilon for every face (false when `max_depth` or `max_faces`
  /// stopped the refinement); always true for `regular_remesh()`.
  bool converged = true;
  /// Domain triangles that are not counterclockwise (exact orientation; 0 expected).
  std::size_t flipped_domain_triangles = 0;
  /// Vertices whose UV no UV triangle contained exactly (rounding at the domain's border), lifted
  /// from the nearest triangle.
  std::size_t nearest_located = 0;
  /// The domain of the parameterization.
  Remeshing_domain domain = Remeshing_domain::square;
  /// Why the square was not used (`Remeshing_domain::circle`); empty otherwise.
  std::string square_failure;
  /// The parameterization that was resampled.
  Surface_parameterization<Kernel> parameterization;
};

/// Shape statistics of a triangle mesh: what a remesh is judged by.
struct Mesh_quality
{
  std::size_t vertices = 0;            ///< vertex count
  std::size_t faces = 0;               ///< face count
  std::size_t border_edges = 0;        ///< edges with one face
  std::size_t boundaries = 0;          ///< boundary cycles
  long genus = 0;                      ///< sum of the components' genera
  double min_angle_degrees = 0;        ///< smallest angle of a face (0 for a degenerate face)
  /// Number of interior vertices of each valence (valence -> count).
  std::map<std::size_t, std::size_t> interior_valences;
  /// Number of border vertices of each valence (edges incident to the vertex).
  std::map<std::size_t, std::size_t> border_valences;
  /// Interior vertices of valence 6.
  std::size_t regular_interior_vertices() const
  {
    const auto found = interior_valences.find(6);
    return found == interior_valences.end() ? 0 : found->second;
  }
};

namespace internal {
namespace remeshing {

inline void check_options(const Remeshing_options& options, const char* caller)
{
  if (options.max_depth < 1 || options.max_depth > 16)
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the deepest level ", options.max_depth,
                                " must be in [1, 16]");
  if (options.max_faces < 1 || options.max_faces > 50000000)
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the face budget ", options.max_faces,
                                " must be in [1, 50000000]");
}

/// The parameterization onto the square, else onto the circle (as `geometry_image()`).
template <class TriangleMesh, class NamedParameters, class Result>
void parameterize(const TriangleMesh& tm, const Remeshing_options& options, const NamedParameters& np,
                  Result& result)
{
  result.parameterization =
      internal::parameterize_on_square_else_circle(tm, options.parameterization, np, result.square_failure);
  if (!result.square_failure.empty())
    result.domain = Remeshing_domain::circle;
}

/// The remesh of the conforming faces of `r`, with their charts and UVs and their errors.
template <class Kernel>
void assemble(const Refinement& r, Remeshing_result<Kernel>& result, const char* caller)
{
  using Point_3 = typename Kernel::Point_3;
  const std::vector<Remesh_face> faces = r.faces();
  std::vector<Point_3> points;
  for (const Xyz& x : r.points())
    points.push_back(Point_3(x[0], x[1], x[2]));
  std::vector<std::array<std::size_t, 3>> polygons;
  for (const Remesh_face& f : faces) {
    polygons.push_back(f.vertex);
    result.face_vertices.push_back(f.vertex);
    result.face_chart.push_back(r.domain().border[r.leaves()[f.leaf].face].chart);
    std::array<typename Kernel::Point_2, 3> uv;
    for (std::size_t k = 0; k < 3; ++k)
      uv[k] = typename Kernel::Point_2(f.uv[k].x(), f.uv[k].y());
    result.face_uv.push_back(uv);
    if (CGAL::orientation(f.uv[0], f.uv[1], f.uv[2]) != CGAL::LEFT_TURN)
      ++result.flipped_domain_triangles;
    result.max_error = (std::max)(result.max_error, r.error(f));
    result.levels = (std::max)(result.levels, r.leaves()[f.leaf].level);
  }
  if (!Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
    internal::throw_input_error(Error_kind::wrong_topology, caller,
                                ": the remeshed charts do not stitch into a manifold mesh (an unsupported cut; "
                                "please report this mesh)");
  Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, result.mesh);
  result.nearest_located = r.nearest_located();
}

/// Parameterization, S^0 and the refinement, ready to refine.
template <class TriangleMesh, class NamedParameters, class Kernel>
Refinement start(const TriangleMesh& tm, const Remeshing_options& options, const NamedParameters& np,
                 Remeshing_result<Kernel>& result, Source& source, const char* caller)
{
  parameterize(tm, options, np, result);
  const auto& p = result.parameterization;
  if (!p.bijective)
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the map onto the ",
                                result.domain == Remeshing_domain::square ? "square" : "circle",
                                " is not bijective (flipped UV triangles), so its inverse is not defined; "
                                "choose other weights, such as Tutte's (uniform)");
  source = make_source(p);
  Base_domain d = base_domain(chart_loops(p, source), source, caller);
  result.base_vertices = d.vertices();
  result.base_faces = d.faces();
  return Refinement(source, std::move(d));
}

} // namespace remeshing
} // namespace internal

/// \name Remeshing
/// @{

/// The regular remesh S^r of `tm` (thesis Section 5.2): each chart's base domain subdivided
/// 1-to-4 `levels` times and lifted onto the surface by exact point location in the UV
/// triangulation and barycentric interpolation; the seams of the cut are stitched (see the
/// file's description). Its vertex count is V_0 + E_0 (2^r - 1) + F_0 (2^r - 1)(2^r - 2) / 2 for
/// S^0's counts V_0, E_0, F_0, minus the copies merged along the seams.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \param tm an orientable manifold triangle mesh (not modified), any genus and boundaries, one or
///        several components, no closed component of genus 0
/// \param levels r, in [1, 12], with `base_faces` · 4^r <= `options.max_faces`
/// \param options the parameterization and the budget
/// \param np optional `vertex_point_map`, `geom_traits`, `vertex_index_map`, `face_index_map`
///        (as `parameterize_surface()`)
/// \returns the remesh, its faces' charts and UVs, and its statistics
/// \complexity the parameterization, then O(F_0 4^r k) for k UV triangles per bucket (about one)
/// \throws Invalid_input the kinds of `parameterize_surface()`; `bad_parameter` when `levels` is
///         outside [1, 12] or the remesh would exceed `options.max_faces`, or the map is not
///         bijective; `wrong_topology` for a closed component of genus 0
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Remeshing_result<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
regular_remesh(const TriangleMesh& tm, int levels, const Remeshing_options& options = Remeshing_options(),
               const NamedParameters& np = parameters::default_values())
{
  namespace R = internal::remeshing;
  const char* caller = "regular_remesh";
  if (levels < 1 || levels > 12)
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the level r = ", levels,
                                " must be in [1, 12] (each level multiplies the faces by 4)");
  R::check_options(options, caller);
  Remeshing_result<typename GetGeomTraits<TriangleMesh, NamedParameters>::type> result;
  R::Source source;
  R::Refinement refinement = R::start(tm, options, np, result, source, caller);
  const double faces = double(result.base_faces) * std::pow(4.0, levels);
  if (faces > double(options.max_faces))
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": level r = ", levels, " would make ",
                                result.base_faces, " x 4^", levels, " = ", faces, " faces, more than the budget of ",
                                options.max_faces, " (about 150 bytes each); choose a smaller r");
  for (int level = 0; level < levels; ++level)
    for (std::size_t i = 0, n = refinement.leaves().size(); i < n; ++i)
      refinement.refine(i);
  R::assemble(refinement, result, caller);
  return result;
}

/// The adaptive remesh of `tm` (thesis Section 5.2, after Lee et al. 1998): from S^1, the domain
/// triangles whose error E(t) exceeds `epsilon` are split by red-green refinement until
/// E(t) <= epsilon everywhere (`converged`) or the depth or face budget is reached; the result has
/// no T-vertex, and its seams are stitched as in `regular_remesh()`.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \param tm as in `regular_remesh()` (not modified)
/// \param epsilon the largest distance allowed from an input vertex to the plane of the remesh
///        triangle above it, finite and > 0, in the units of the points
/// \param options the parameterization, `max_depth` and `max_faces`
/// \param np as in `regular_remesh()`
/// \returns the remesh and its statistics (`max_error`, `converged`)
/// \complexity the parameterization, then per level O(F k + n) for F faces and n input vertices
/// \throws Invalid_input as `regular_remesh()`; `bad_parameter` when `epsilon` is not finite and
///         positive, or `max_depth` or `max_faces` is out of range
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Remeshing_result<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
adaptive_remesh(const TriangleMesh& tm, double epsilon, const Remeshing_options& options = Remeshing_options(),
                const NamedParameters& np = parameters::default_values())
{
  namespace R = internal::remeshing;
  const char* caller = "adaptive_remesh";
  if (!(epsilon > 0) || !std::isfinite(epsilon))
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the error bound epsilon = ", epsilon,
                                " must be a finite positive distance");
  R::check_options(options, caller);
  Remeshing_result<typename GetGeomTraits<TriangleMesh, NamedParameters>::type> result;
  R::Source source;
  R::Refinement refinement = R::start(tm, options, np, result, source, caller);
  for (std::size_t i = 0, n = refinement.leaves().size(); i < n; ++i)
    refinement.refine(i);
  for (;;) {
    std::vector<char> marked(refinement.leaves().size(), 0);
    std::size_t count = 0, too_deep = 0;
    for (const R::Remesh_face& f : refinement.faces())
      if (!marked[f.leaf] && refinement.error(f) > epsilon) {
        if (refinement.leaves()[f.leaf].level >= options.max_depth) {
          ++too_deep;
          continue;
        }
        marked[f.leaf] = 1;
        ++count;
      }
    if (count == 0) {
      result.converged = too_deep == 0;
      break;
    }
    // each red split adds three leaves, each green pair one face: stop before the budget
    if (2 * (refinement.leaves().size() + 3 * count) > options.max_faces) {
      result.converged = false;
      break;
    }
    for (std::size_t i = 0; i < marked.size(); ++i)
      if (marked[i])
        refinement.refine(i);
    refinement.make_conforming();
  }
  R::assemble(refinement, result, caller);
  return result;
}

/// The shape statistics of `tm`: counts, boundaries, genus, smallest angle, valence histograms.
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \param tm a triangle mesh (not modified)
/// \param np optional `vertex_point_map`
/// \throws nothing but `std::bad_alloc`
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Mesh_quality mesh_quality(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  Mesh_quality q;
  auto vpm = internal::vertex_point_map(tm, np);
  q.vertices = num_vertices(tm);
  q.faces = num_faces(tm);
  for (auto e : edges(tm))
    if (is_border(e, tm))
      ++q.border_edges;
  for (auto v : vertices(tm)) {
    const std::size_t valence = degree(v, tm);
    (is_border(v, tm) ? q.border_valences : q.interior_valences)[valence] += 1;
  }
  const auto summary = topology_summary(tm, np);
  q.boundaries = summary.boundaries.size();
  q.genus = summary.genus;
  q.min_angle_degrees = 180;
  for (auto f : faces(tm)) {
    std::array<std::array<double, 3>, 3> p;
    std::size_t k = 0;
    for (auto v : vertices_around_face(halfedge(f, tm), tm)) {
      const auto& x = get(vpm, v);
      p[k++] = {{CGAL::to_double(x.x()), CGAL::to_double(x.y()), CGAL::to_double(x.z())}};
    }
    for (std::size_t c = 0; c < 3; ++c) {
      const auto& a = p[c];
      const auto& b = p[(c + 1) % 3];
      const auto& d = p[(c + 2) % 3];
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
      const double dot = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
      const double cross = std::hypot(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]);
      const double angle = cross > 0 || dot > 0 ? std::atan2(cross, dot) * 180 / CGAL_PI : 0;
      q.min_angle_degrees = (std::min)(q.min_angle_degrees, angle);
    }
  }
  if (q.faces == 0)
    q.min_angle_degrees = 0;
  return q;
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_REMESHING_H
