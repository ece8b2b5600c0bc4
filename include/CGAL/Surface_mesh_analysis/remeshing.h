// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_REMESHING_H
#define CGAL_SURFACE_MESH_ANALYSIS_REMESHING_H

/// \file remeshing.h
/// Remeshing through a parameterization (thesis Section 5.2): the surface is cut open and mapped
/// onto convex domains, a coarse triangulation S^0 of every chart's domain is refined, and the
/// refined domain is lifted back onto the surface. The charts (`Remeshing_charts`) are one per
/// connected component (`parameterize_surface()`: a disk map for a disk, the global
/// parameterization with its cut graph for any genus), or the charts of the graph-based atlas of a
/// segmentation into 0-genus patches (`parameterize_atlas()`, Section 4.7.2): with
/// `regular_remesh_atlas()` and `adaptive_remesh_atlas()` for the caller's patches, with
/// `Remeshing_charts::atlas` for those of `segment_into_zero_genus_patches()`, and by default for a
/// closed component of genus 0 (whose cut graph, a path, would fold its chart's border).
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
/// the ends of the sides (where the cut graph branches, where a seam meets a boundary of the
/// surface, where three charts meet or a chart border meets a boundary), the corners of the convex
/// domain (so that every base edge lies on one straight side and no domain triangle folds; on the
/// circle, points that split the border into arcs of about 1/8), at least six of them (so that
/// the centre of a disk is a regular vertex), and, with every base vertex inside a side, its copy
/// on the other side: across a seam of the same chart or across the border into the adjacent
/// chart. A side and its twin are thus cut at the same points of the surface; the points along a
/// base border edge are placed by 3D arc length, computed on one side and used for both, and every
/// vertex has one canonical name in an integer barycentric lattice (no coordinate comparison). The
/// sides of every seam and the borders between charts are stitched: the remesh is one watertight
/// mesh with the boundaries and the genus of the input, the vertices inside a seam or a chart
/// border are regular (valence 6), and the red-green refinement sees a border edge split by one
/// chart from the other (its midpoint has one name), so the adaptive remesh has no T-vertex there.
///
/// **Domain.** One chart per component: the unit square; when no square border fits the cut disk
/// (see `parameterize_disk()`), the circle. The atlas: the border of `Atlas_options::patch`
/// (the circle by default). On the circle, the samples on a base edge lie on the circle's polygon.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/atlas.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/segmentation.h>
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

/// The charts a remesh resamples.
enum class Remeshing_charts {
  /// `components`, unless a connected component is a closed surface of genus 0: then `atlas`.
  automatic,
  /// One chart per connected component (`parameterize_surface()`): a disk, or a component cut
  /// open along its cut graph. A closed component of genus 0 is refused (`wrong_topology`).
  components,
  /// The atlas of a segmentation into 0-genus patches (`segment_into_zero_genus_patches()` with
  /// `Remeshing_options::segmentation`, then `parameterize_atlas()` with
  /// `Remeshing_options::atlas`): one chart per patch, any topology.
  atlas
};

/// Options of `regular_remesh()`, `adaptive_remesh()`, `regular_remesh_atlas()` and
/// `adaptive_remesh_atlas()`.
struct Remeshing_options
{
  /// Which charts are resampled (`regular_remesh()`, `adaptive_remesh()`; the `_atlas` functions
  /// take their patches from the caller).
  Remeshing_charts charts = Remeshing_charts::automatic;
  /// `Remeshing_charts::components`: the cut graph and the convex-combination map;
  /// `parameterization.map.border` is replaced by `Border_shape::square` (then
  /// `Border_shape::circle` when no square border fits).
  Global_parameterization_options parameterization;
  /// `Remeshing_charts::atlas`: the segmentation into 0-genus patches (it reports to the
  /// `callback` named parameter).
  Segmentation_options segmentation;
  /// The atlas's charts (`Remeshing_charts::atlas` and the `_atlas` functions): the map of each
  /// patch (its border shape is the domain of the chart) and the gap between charts.
  Atlas_options atlas;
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
  circle, ///< the circle (when no square border fits the cut disk, or the atlas's charts' default)
  polygon ///< the user polygon of the atlas's charts (`Border_shape::polygon`)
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
  /// The charts that were resampled: `Remeshing_charts::components` or `Remeshing_charts::atlas`.
  Remeshing_charts charts = Remeshing_charts::components;
  /// The chart of every face of `mesh`, by face index: the connected component of the input, or
  /// the patch of the atlas.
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
  /// Vertices of `mesh` on the borders between two charts of an atlas (0 for
  /// `Remeshing_charts::components`): each is one vertex that both charts use, placed once by 3D
  /// arc length along the border curve.
  std::size_t chart_border_vertices = 0;
  /// The domain of the parameterization.
  Remeshing_domain domain = Remeshing_domain::square;
  /// Why the square was not used (`Remeshing_domain::circle`); empty otherwise.
  std::string square_failure;
  /// `Remeshing_charts::components`: the parameterization that was resampled (empty otherwise).
  Surface_parameterization<Kernel> parameterization;
  /// `Remeshing_charts::atlas`: the atlas that was resampled (empty otherwise); `face_uv` is in its
  /// UV space.
  Atlas<Kernel> atlas;
  /// `Remeshing_charts::atlas` from `regular_remesh()` or `adaptive_remesh()`: the segmentation
  /// whose patches are the charts (empty otherwise).
  Zero_genus_segmentation<Kernel> segmentation;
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
  /// \returns the count of `interior_valences` for valence 6 (0 when there is none)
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

inline void check_level(int levels, const char* caller)
{
  if (levels < 1 || levels > 12)
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the level r = ", levels,
                                " must be in [1, 12] (each level multiplies the faces by 4)");
}

inline void check_epsilon(double epsilon, const char* caller)
{
  if (!(epsilon > 0) || !std::isfinite(epsilon))
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the error bound epsilon = ", epsilon,
                                " must be a finite positive distance");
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
  result.chart_border_vertices = r.chart_border_vertices();
}

/// S^0 of the disks of `source` (`disks` their mesh) and the refinement, ready to refine.
template <class Mesh, class Kernel>
Refinement start_refinement(const Mesh& disks, const Source& source, Remeshing_result<Kernel>& result,
                            const char* caller)
{
  Base_domain d = base_domain(chart_loops(disks, source), source, caller);
  result.base_vertices = d.vertices();
  result.base_faces = d.faces();
  return Refinement(source, std::move(d));
}

/// One chart per component: parameterization, S^0 and the refinement.
template <class TriangleMesh, class NamedParameters, class Kernel>
Refinement start_components(const TriangleMesh& tm, const Remeshing_options& options, const NamedParameters& np,
                            Remeshing_result<Kernel>& result, Source& source, const char* caller)
{
  result.charts = Remeshing_charts::components;
  parameterize(tm, options, np, result);
  const auto& p = result.parameterization;
  if (!p.bijective)
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the map onto the ",
                                result.domain == Remeshing_domain::square ? "square" : "circle",
                                " is not bijective (flipped UV triangles), so its inverse is not defined; "
                                "choose other weights, such as Tutte's (uniform)");
  source = make_source(p.disks, p.disk_uv, p.disk_to_mesh);
  return start_refinement(p.disks, source, result, caller);
}

/// One chart per patch of `face_patch`: the atlas, S^0 and the refinement.
template <class TriangleMesh, class FacePatchMap, class NamedParameters, class Kernel>
Refinement start_atlas(const TriangleMesh& tm, FacePatchMap face_patch, const Remeshing_options& options,
                       const NamedParameters& np, Remeshing_result<Kernel>& result, Source& source, const char* caller)
{
  result.charts = Remeshing_charts::atlas;
  const Border_shape border = options.atlas.patch.map.border;
  result.domain = border == Border_shape::square    ? Remeshing_domain::square
                  : border == Border_shape::polygon ? Remeshing_domain::polygon
                                                    : Remeshing_domain::circle;
  result.atlas = parameterize_atlas(tm, face_patch, options.atlas, np);
  const auto& a = result.atlas;
  if (!a.bijective) {
    std::size_t folded = 0;
    while (folded < a.charts.size() && a.charts[folded].bijective)
      ++folded;
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the map of chart ", folded,
                                " of the atlas is not bijective (flipped UV triangles), so its inverse is not "
                                "defined; choose other weights, such as Tutte's (uniform), or the circle");
  }
  source = make_source(a.disks, a.disk_uv, a.disk_to_mesh);
  return start_refinement(a.disks, source, result, caller);
}

/// True when `options.charts` asks for the atlas, or leaves it to the topology and a component
/// is a closed surface of genus 0.
template <class TriangleMesh, class NamedParameters>
bool uses_atlas(const TriangleMesh& tm, const Remeshing_options& options, const NamedParameters& np)
{
  if (options.charts != Remeshing_charts::automatic)
    return options.charts == Remeshing_charts::atlas;
  for (const Component_summary& c : topology_summary(tm, np).components)
    if (c.boundaries == 0 && c.genus == 0)
      return true;
  return false;
}

/// The charts of `options.charts`: parameterization or segmentation and atlas, S^0 and the
/// refinement.
template <class TriangleMesh, class NamedParameters, class Kernel>
Refinement start(const TriangleMesh& tm, const Remeshing_options& options, const NamedParameters& np,
                 Remeshing_result<Kernel>& result, Source& source, const char* caller)
{
  if (!uses_atlas(tm, options, np))
    return start_components(tm, options, np, result, source, caller);
  result.segmentation = segment_into_zero_genus_patches(tm, options.segmentation, np);
  return start_atlas(result.segmentation.mesh, CGAL::make_property_map(result.segmentation.face_patch), options,
                     parameters::geom_traits(Kernel()), result, source, caller);
}

/// S^r: every leaf split 1-to-4 `levels` times, within the face budget.
template <class Kernel>
void refine_regularly(Refinement& refinement, int levels, const Remeshing_options& options,
                      Remeshing_result<Kernel>& result, const char* caller)
{
  const double faces = double(result.base_faces) * std::pow(4.0, levels);
  if (faces > double(options.max_faces))
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": level r = ", levels, " would make ",
                                result.base_faces, " x 4^", levels, " = ", faces, " faces, more than the budget of ",
                                options.max_faces, " (about 150 bytes each); choose a smaller r");
  for (int level = 0; level < levels; ++level)
    for (std::size_t i = 0, n = refinement.leaves().size(); i < n; ++i)
      refinement.refine(i);
  assemble(refinement, result, caller);
}

/// From S^1, red-green refinement of the faces whose error exceeds `epsilon` (the decision is
/// the faces', their edges are shared: a border edge split on one side is split on the other).
template <class Kernel>
void refine_adaptively(Refinement& refinement, double epsilon, const Remeshing_options& options,
                       Remeshing_result<Kernel>& result, const char* caller)
{
  for (std::size_t i = 0, n = refinement.leaves().size(); i < n; ++i)
    refinement.refine(i);
  for (;;) {
    std::vector<char> marked(refinement.leaves().size(), 0);
    std::size_t count = 0, too_deep = 0;
    for (const Remesh_face& f : refinement.faces())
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
  assemble(refinement, result, caller);
}

} // namespace remeshing
} // namespace internal

/// \name Remeshing
/// @{

/// The regular remesh S^r of `tm` (thesis Section 5.2): each chart's base domain subdivided
/// 1-to-4 `levels` times and lifted onto the surface by exact point location in the UV
/// triangulation and barycentric interpolation; the seams of the cuts, and the borders between
/// charts, are stitched (see the file's description). The charts are those of `options.charts`:
/// by default one per connected component, or, when a component is a closed surface of genus 0,
/// the patches of a segmentation (see `regular_remesh_atlas()`). With one chart per component,
/// the vertex count is V_0 + E_0 (2^r - 1) + F_0 (2^r - 1)(2^r - 2) / 2 for S^0's counts V_0, E_0,
/// F_0, minus the copies merged along the seams.
///
/// \ingroup PkgSmaApplications
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm an orientable manifold triangle mesh (not modified), any genus and boundaries, one or
///        several components; no zero-area face for the atlas (the segmentation inserts contours)
/// \param levels r, in [1, 12], with `base_faces` · 4^r <= `options.max_faces`
/// \param options the charts, their parameterization and the budget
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
///   \smaParamFaceIndex
///   \smaParamCallbackExtra{reports the making of the charts (the segmentation or the global parameterization\, as `options.charts` chooses); the refinement does not report}
/// \cgalNamedParamsEnd
///
/// \returns the remesh, its faces' charts and UVs, and its statistics
/// \complexity the parameterization (or the segmentation and the atlas), then O(F_0 4^r k) for k UV
///             triangles per bucket (about one)
/// \throws Invalid_input the kinds of `parameterize_surface()` (or of
///         `segment_into_zero_genus_patches()` and `parameterize_atlas()`); `bad_parameter` when
///         `levels` is outside [1, 12] or the remesh would exceed `options.max_faces`, or the map
///         is not bijective; `wrong_topology` for a closed component of genus 0 with
///         `Remeshing_charts::components`
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Remeshing_result<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
regular_remesh(const TriangleMesh& tm, int levels, const Remeshing_options& options = Remeshing_options(),
               const NamedParameters& np = parameters::default_values())
{
  namespace R = internal::remeshing;
  const char* caller = "regular_remesh";
  R::check_level(levels, caller);
  R::check_options(options, caller);
  Remeshing_result<typename GetGeomTraits<TriangleMesh, NamedParameters>::type> result;
  R::Source source;
  R::Refinement refinement = R::start(tm, options, np, result, source, caller);
  R::refine_regularly(refinement, levels, options, result, caller);
  return result;
}

/// The adaptive remesh of `tm` (thesis Section 5.2, after Lee et al. 1998): from S^1, the domain
/// triangles whose error E(t) exceeds `epsilon` are split by red-green refinement until
/// E(t) <= epsilon everywhere (`converged`) or the depth or face budget is reached; the result has
/// no T-vertex, and its seams and chart borders are stitched as in `regular_remesh()`.
///
/// \ingroup PkgSmaApplications
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm as in `regular_remesh()` (not modified)
/// \param epsilon the largest distance allowed from an input vertex to the plane of the remesh
///        triangle above it, finite and > 0, in the units of the points
/// \param options the charts, their parameterization, `max_depth` and `max_faces`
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
///   \smaParamFaceIndex
///   \smaParamCallbackExtra{reports the making of the charts (the segmentation or the global parameterization\, as `options.charts` chooses); the refinement does not report}
/// \cgalNamedParamsEnd
///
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
  R::check_epsilon(epsilon, caller);
  R::check_options(options, caller);
  Remeshing_result<typename GetGeomTraits<TriangleMesh, NamedParameters>::type> result;
  R::Source source;
  R::Refinement refinement = R::start(tm, options, np, result, source, caller);
  R::refine_adaptively(refinement, epsilon, options, result, caller);
  return result;
}

/// The regular remesh S^r of the graph-based atlas of `tm` (thesis Sections 4.7.2 and 5.2.1):
/// `parameterize_atlas(tm, face_patch, options.atlas, np)` maps every patch onto its own domain,
/// each chart's base domain is subdivided 1-to-4 `levels` times and lifted as in
/// `regular_remesh()`. The border between two adjacent charts is sampled once: its base vertices
/// are closed under the identification of the two sides (a base vertex chosen by one chart is a
/// base vertex of the other), the points along it are placed by 3D arc length on one side and
/// used by both, and each is one vertex of the remesh (one canonical lattice name, no coordinate
/// comparison). The remesh is therefore one watertight mesh with the boundaries and the genus of
/// `tm`, and its vertices inside a chart border have valence 6.
///
/// \ingroup PkgSmaApplications
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam FacePatchMap a readable face property map of `tm` with integer values (the patch id)
/// \smaTParamNP
/// \param tm the mesh the patches are made of (not modified), as `parameterize_atlas()` takes it:
///        e.g. `Zero_genus_segmentation::mesh`
/// \param face_patch the patch of every face, as `parameterize_atlas()` takes it: every patch
///        connected, of genus 0, with at least one boundary (e.g. `Zero_genus_segmentation::face_patch`)
/// \param levels r, in [1, 12], with `base_faces` · 4^r <= `options.max_faces`
/// \param options `atlas` (the map of each patch) and `max_faces`; `charts`, `parameterization`
///        and `segmentation` are not used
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
///   \smaParamFaceIndex
///   \smaParamCallbackExtra{reports the atlas (`parameterize_atlas()`); the refinement does not report}
/// \cgalNamedParamsEnd
///
/// \returns the remesh (`charts` is `Remeshing_charts::atlas`, `atlas` the atlas resampled)
/// \complexity `parameterize_atlas()`, then O(F_0 4^r k)
/// \throws Invalid_input the kinds of `parameterize_atlas()`; `bad_parameter` for `levels` or the
///         budget as `regular_remesh()`, or when a chart's map is not bijective
template <class TriangleMesh, class FacePatchMap, class NamedParameters = parameters::Default_named_parameters>
Remeshing_result<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
regular_remesh_atlas(const TriangleMesh& tm, FacePatchMap face_patch, int levels,
                     const Remeshing_options& options = Remeshing_options(),
                     const NamedParameters& np = parameters::default_values())
{
  namespace R = internal::remeshing;
  const char* caller = "regular_remesh_atlas";
  R::check_level(levels, caller);
  R::check_options(options, caller);
  Remeshing_result<typename GetGeomTraits<TriangleMesh, NamedParameters>::type> result;
  R::Source source;
  R::Refinement refinement = R::start_atlas(tm, face_patch, options, np, result, source, caller);
  R::refine_regularly(refinement, levels, options, result, caller);
  return result;
}

/// The adaptive remesh of the graph-based atlas of `tm`: the charts of `regular_remesh_atlas()`,
/// refined as in `adaptive_remesh()`. A chart border edge is one edge of the lattice for both
/// charts (its midpoint has one name), so when the red-green refinement splits it on one side,
/// the other side sees the split and closes it (green or red): the result has no T-vertex across
/// chart borders either.
///
/// \ingroup PkgSmaApplications
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam FacePatchMap as in `regular_remesh_atlas()`
/// \smaTParamNP
/// \param tm as in `regular_remesh_atlas()` (not modified)
/// \param face_patch as in `regular_remesh_atlas()`
/// \param epsilon as in `adaptive_remesh()`
/// \param options `atlas`, `max_depth` and `max_faces`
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
///   \smaParamFaceIndex
///   \smaParamCallbackExtra{reports the atlas (`parameterize_atlas()`); the refinement does not report}
/// \cgalNamedParamsEnd
///
/// \returns the remesh and its statistics (`max_error`, `converged`)
/// \throws Invalid_input as `regular_remesh_atlas()`; `bad_parameter` for `epsilon`, `max_depth`
///         or `max_faces` as `adaptive_remesh()`
template <class TriangleMesh, class FacePatchMap, class NamedParameters = parameters::Default_named_parameters>
Remeshing_result<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
adaptive_remesh_atlas(const TriangleMesh& tm, FacePatchMap face_patch, double epsilon,
                      const Remeshing_options& options = Remeshing_options(),
                      const NamedParameters& np = parameters::default_values())
{
  namespace R = internal::remeshing;
  const char* caller = "adaptive_remesh_atlas";
  R::check_epsilon(epsilon, caller);
  R::check_options(options, caller);
  Remeshing_result<typename GetGeomTraits<TriangleMesh, NamedParameters>::type> result;
  R::Source source;
  R::Refinement refinement = R::start_atlas(tm, face_patch, options, np, result, source, caller);
  R::refine_adaptively(refinement, epsilon, options, result, caller);
  return result;
}

/// The shape statistics of `tm`: counts, boundaries, genus, smallest angle, valence histograms.
///
/// \ingroup PkgSmaApplications
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm a triangle mesh (not modified)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the statistics of `tm` (`min_angle_degrees` is 0 when `tm` has no face)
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
