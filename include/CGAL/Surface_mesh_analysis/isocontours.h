// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_ISOCONTOURS_H
#define CGAL_SURFACE_MESH_ANALYSIS_ISOCONTOURS_H

/// \file isocontours.h
/// Exact insertion of iso-contours f = α of a piecewise-linear scalar field into a triangle mesh
/// (thesis Section 3.2.1: "iso-contours inserted in the mesh as constraints"), and the tracing
/// of contours already present in a mesh.
///
/// **The field.** A scalar field is a vertex property map with `double` values, extended
/// linearly over each triangle. Insertion writes α into the map for every vertex it creates, so
/// the map must be writable and must grow with the mesh (the property maps of
/// `CGAL::Surface_mesh` and CGAL's dynamic property maps do).
///
/// **Exactness and ties (\ref developer_exactness, simulation of simplicity).** Every side decision compares
/// the stored doubles `f(v)` and `α` exactly. A vertex with `f(v) == α` counts as *above* α: the
/// contour is the boundary between {f < α} and {f ≥ α} of the perturbed field. Hence
/// - an edge is split exactly when f(low) < α < f(high), at one new vertex whose field value is
///   α exactly; an edge with an end at α is never split: the contour passes through that vertex;
/// - an edge whose two ends are at α is part of the contour exactly when the faces on its two
///   sides lie on different sides;
/// - after insertion every face lies on one side: it is *below* when one of its vertices has
///   f < α, *above* otherwise (a face whose three vertices are at α is above);
/// - no zero-length edge and no zero-area triangle is created: split points lie strictly inside
///   their edges, and every new triangle has three non-collinear points (with an exact
///   constructions kernel by construction; with inexact constructions a rounded point that would
///   make a triangle flat, as decided by the exact `collinear_3` predicate, is moved along its
///   edge by the smallest step that makes its triangles proper; `moved_vertices` counts them);
/// - contours are closed curves or border-to-border arcs; two curves, or a curve and itself, may
///   touch at a vertex at α but never cross.
///
/// Constructions are made once per split edge in the number type of the `geom_traits`
/// (`Exact_predicates_exact_constructions_kernel` gives exact points).

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/property_map_checks.h>
#include <CGAL/Surface_mesh_analysis/progress.h>
#include <CGAL/Surface_mesh_analysis/internal/reeb/contour_insertion.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// One connected curve of an iso-contour: a chain of halfedges with `target(halfedges[i]) ==
/// source(halfedges[i+1])`. Each halfedge has the face below α on its left (`face(h)`) and the
/// face above on its right (`face(opposite(h))`).
template <class TriangleMesh>
struct Isocontour_curve
{
  /// The halfedges, in order.
  std::vector<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor> halfedges;
  /// True for a closed curve (the last halfedge ends where the first starts); false for an arc
  /// from a border vertex to a border vertex.
  bool closed = false;
};

/// The iso-contour f = `value` after its insertion.
template <class TriangleMesh>
struct Isocontour
{
  /// One curve of the contour.
  using Curve = Isocontour_curve<TriangleMesh>;
  /// The iso-value α.
  double value = 0;
  /// Its curves: first the arcs (border to border), then the closed curves. Empty when α is
  /// outside the range of the field or the contour is reduced to points.
  std::vector<Curve> curves;
  /// The vertices created for this contour (each on an edge it crossed), f = α on each.
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> new_vertices;
};

/// What `insert_isocontours()` returns.
template <class TriangleMesh>
struct Isocontour_insertion
{
  /// Face of the mesh.
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// The contour of one level.
  using Contour = Isocontour<TriangleMesh>;
  /// One curve of a contour.
  using Curve = Isocontour_curve<TriangleMesh>;
  /// One contour per requested level, in the order of the levels given.
  std::vector<Contour> contours;
  /// Every face created, with the face of the input mesh it is part of. A face of the output
  /// that is not listed is an input face (possibly reduced to a part of itself by a split).
  std::vector<std::pair<face_descriptor, face_descriptor>> new_faces;
  /// Number of split vertices moved off their rounded position to avoid a flat triangle (always
  /// 0 with exact constructions).
  std::size_t moved_vertices = 0;
};

/// Options of `insert_isocontours()` that are not CGAL named parameters.
template <class TriangleMesh>
struct Isocontour_options
{
  /// Vertex of the mesh.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// Called for each created vertex `v` on the edge from `a` to `b`: its point is
  /// (1 − t) a + t b, 0 < t < 1. Use it to interpolate other vertex properties (see
  /// `interpolate_on_split()`).
  std::function<void(vertex_descriptor v, vertex_descriptor a, vertex_descriptor b, double t)>
      on_new_vertex;
};

/// A callback for `Isocontour_options::on_new_vertex` that sets `map[v] = (1 − t) map[a] +
/// t map[b]` for a vertex property map whose values support `+` and multiplication by a double.
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh the mesh type of the options
/// \tparam VertexMap a read-write vertex property map
/// \param map the map to interpolate (copied into the callback)
/// \returns the callback
template <class TriangleMesh, class VertexMap>
std::function<void(typename boost::graph_traits<TriangleMesh>::vertex_descriptor,
                   typename boost::graph_traits<TriangleMesh>::vertex_descriptor,
                   typename boost::graph_traits<TriangleMesh>::vertex_descriptor, double)>
interpolate_on_split(VertexMap map)
{
  return [map](auto v, auto a, auto b, double t) {
    put(map, v, (1 - t) * get(map, a) + t * get(map, b));
  };
}

namespace internal {

// `check_scalar_field()` whose message starts with `caller`.
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
void check_scalar_field(const TriangleMesh& tm, const VertexScalarMap& field, const std::string& caller,
                        const NamedParameters& np = parameters::default_values())
{
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  for (auto v : vertices(tm)) {
    const double value = get(field, v);
    if (!std::isfinite(value))
      throw_input_error(Error_kind::bad_parameter, caller, ": the scalar field is ", value, " at vertex ",
                        get(vim, v), "; a finite value is needed");
  }
}

// `check_scalar_field()` of a vector indexed by the `vertex_index_map`, message starting with `caller`.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void check_scalar_field(const TriangleMesh& tm, const std::vector<double>& values, const std::string& caller,
                        const NamedParameters& np = parameters::default_values())
{
  if (values.size() != num_vertices(tm))
    throw_input_error(Error_kind::bad_parameter, caller, ": the scalar field has ", values.size(),
                      " values for ", num_vertices(tm), " vertices");
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  for (auto v : vertices(tm))
    if (!std::isfinite(values[get(vim, v)]))
      throw_input_error(Error_kind::bad_parameter, caller, ": the scalar field is ", values[get(vim, v)],
                        " at vertex ", get(vim, v), "; a finite value is needed");
}

} // namespace internal

/// \name Scalar field checks
/// @{

/// Throws `Invalid_input` (`bad_parameter`) naming the first vertex whose value in `field` is
/// NaN or infinite. O(n).
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `VertexListGraph`
/// \tparam VertexScalarMap a readable vertex property map with `double` values
/// \smaTParamNP
/// \param tm the mesh
/// \param field the scalar field
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
///
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
void check_scalar_field(const TriangleMesh& tm, const VertexScalarMap& field,
                        const NamedParameters& np = parameters::default_values())
{
  internal::check_scalar_field(tm, field, "check_scalar_field", np);
}

/// Throws `Invalid_input` (`bad_parameter`) when `values` (indexed by the `vertex_index_map`)
/// does not have one value per vertex, or a value is NaN or infinite. O(n).
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `VertexListGraph`
/// \smaTParamNP
/// \param tm the mesh
/// \param values the values of the field, indexed by the `vertex_index_map`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
///
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void check_scalar_field(const TriangleMesh& tm, const std::vector<double>& values,
                        const NamedParameters& np = parameters::default_values())
{
  internal::check_scalar_field(tm, values, "check_scalar_field", np);
}

/// @}

namespace internal {
namespace reeb {

// Throws unless every level is finite and no two are equal.
inline void check_levels(const std::vector<double>& levels, const std::string& caller)
{
  for (double level : levels)
    if (!std::isfinite(level))
      throw_input_error(Error_kind::bad_parameter, caller, ": the level ", level, " is not finite");
  std::vector<double> sorted = levels;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i] == sorted[i - 1])
      throw_input_error(Error_kind::bad_parameter, caller, ": the level ", sorted[i],
                        " is given twice; levels must be distinct");
}

// `insert_isocontours()` after its entry checks, reporting to `callback` after each level:
// composite functions that insert levels round after round check the mesh once and call this.
template <class TriangleMesh, class VertexScalarMap, class NamedParameters>
Isocontour_insertion<TriangleMesh>
insert_isocontours_unchecked(TriangleMesh& tm, VertexScalarMap field, const std::vector<double>& levels,
                             const Isocontour_options<TriangleMesh>& options, const Progress_callback& callback,
                             const NamedParameters& np, const std::string& caller)
{
  auto vpm = internal::writable_vertex_point_map(tm, np);
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  GT gt = parameters::choose_parameter<GT>(parameters::get_parameter(np, internal_np::geom_traits));

  Isocontour_insertion<TriangleMesh> result;
  Contour_inserter<TriangleMesh, VertexScalarMap, decltype(vpm), GT, Isocontour_insertion<TriangleMesh>>
      inserter(tm, field, vpm, gt, options.on_new_vertex);
  Progress_reporter reporter(callback, levels.size(), caller);
  const std::function<bool(double)> each_level = [&](double) {
    reporter.advance();
    return true;
  };
  inserter.run(levels, result, callback ? each_level : std::function<bool(double)>());
  reporter.finish();
  return result;
}

} // namespace reeb
} // namespace internal

/// \name Iso-contour insertion
/// @{

/// Inserts the iso-contours f = α for every α in `levels` into `tm` as chains of edges, by
/// splitting edges and faces, and returns each contour as ordered curves of halfedges (see the
/// file comment for the exact rules). Writes α into `field` for every created vertex.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` and `FaceListGraph`
/// \tparam VertexScalarMap a read-write vertex property map with `double` values that grows
///         with the mesh
/// \param tm a manifold triangle mesh with finite coordinates and no zero-area face
/// \param field the scalar field; finite at every vertex
/// \param levels the iso-values, finite and pairwise distinct, in any order; a level outside the
///        range of the field inserts nothing and gives an empty contour
/// \ingroup PkgSmaFieldsReeb
/// \smaTParamNP
/// \param options the callback for new vertices
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointWritable
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
///   \smaParamCallbackExtra{called after each level with the fraction of the levels inserted; after a cancellation the mesh is a valid mesh with the levels inserted so far}
/// \cgalNamedParamsEnd
///
/// \returns the contours in the order of `levels`, and the origin of every new face
///
/// \pre none beyond the checks listed under "throws"
/// \throws Invalid_input of the kind found by `check_surface_mesh()` (degenerate input faces
///         included, kind `degenerate_face`); `bad_parameter` when the field is NaN or infinite
///         at a vertex, or a level is not finite, or two levels are equal. The mesh is not
///         modified when it throws these. `Operation_cancelled` when the callback returns false
///         (the mesh then holds the levels inserted so far).
/// \note O(n log n + K) time for n input elements and K created vertices (each level touches
///       only the edges it crosses).
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
Isocontour_insertion<TriangleMesh>
insert_isocontours(TriangleMesh& tm, VertexScalarMap field, const std::vector<double>& levels,
                   const Isocontour_options<TriangleMesh>& options = Isocontour_options<TriangleMesh>(),
                   const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::reads_double<VertexScalarMap> && internal::writes_double<VertexScalarMap>,
                "insert_isocontours: the scalar field must be a read-write vertex property map with double values");
  const std::string caller = "insert_isocontours";
  Surface_requirements requirements;
  requirements.allow_degenerate_faces = false;
  internal::check_surface_mesh(tm, caller, requirements, np);
  internal::check_scalar_field(tm, field, caller, np);
  internal::reeb::check_levels(levels, caller);
  return internal::reeb::insert_isocontours_unchecked(tm, field, levels, options, internal::progress_callback(np),
                                                      np, caller);
}

/// Inserts the one iso-contour f = `alpha`; see `insert_isocontours()` (which also reports the
/// origin of the new faces).
/// \ingroup PkgSmaFieldsReeb
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` and `FaceListGraph`
/// \tparam VertexScalarMap as for `insert_isocontours()`
/// \smaTParamNP
/// \param tm a manifold triangle mesh with finite coordinates and no zero-area face
/// \param field the scalar field; finite at every vertex
/// \param alpha the iso-value, finite
/// \param options the callback for new vertices
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointWritable
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
///   \smaParamCallback
/// \cgalNamedParamsEnd
///
/// \returns the contour
/// \throws as `insert_isocontours()`
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
Isocontour<TriangleMesh>
insert_isocontour(TriangleMesh& tm, VertexScalarMap field, double alpha,
                  const Isocontour_options<TriangleMesh>& options = Isocontour_options<TriangleMesh>(),
                  const NamedParameters& np = parameters::default_values())
{
  auto result = insert_isocontours(tm, field, std::vector<double>{alpha}, options, np);
  return std::move(result.contours.front());
}

/// @}

/// \name Contours already in a mesh
/// @{

/// The side of the face `f` with respect to α once the contour of α is in the mesh: true when
/// it is below (one of its vertices has f < α). O(1).
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam VertexScalarMap a readable vertex property map with `double` values
/// \param f a face of `tm`
/// \param tm the mesh
/// \param field the scalar field
/// \param alpha the iso-value
/// \returns true when `f` is below α
/// \pre the contour of α is inserted (`is_isocontour_inserted()`)
template <class TriangleMesh, class VertexScalarMap>
bool is_below_isovalue(typename boost::graph_traits<TriangleMesh>::face_descriptor f,
                       const TriangleMesh& tm, const VertexScalarMap& field, double alpha)
{
  return internal::reeb::face_is_below(f, tm, field, alpha);
}

/// True when every face of `tm` lies on one side of α (all its vertices ≤ α or all ≥ α), that
/// is, when the contour of α is made of edges of the mesh. O(n).
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexScalarMap a readable vertex property map with `double` values
/// \param tm the mesh
/// \param field the scalar field
/// \param alpha the iso-value
/// \returns true when the contour of α is inserted
template <class TriangleMesh, class VertexScalarMap>
bool is_isocontour_inserted(const TriangleMesh& tm, const VertexScalarMap& field, double alpha)
{
  for (auto f : faces(tm)) {
    bool lower = false, higher = false;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const double value = get(field, target(h, tm));
      lower = lower || value < alpha;
      higher = higher || value > alpha;
    }
    if (lower && higher)
      return false;
  }
  return true;
}

/// The curves of the iso-contour f = α of a mesh where it is already inserted
/// (`is_isocontour_inserted()`), traced with the rules of the file comment. O(n).
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam VertexScalarMap a readable vertex property map with `double` values
/// \smaTParamNP
/// \param tm a manifold triangle mesh
/// \param field the scalar field
/// \param alpha the iso-value
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the curves of the contour
/// \throws Invalid_input (`bad_parameter`) when the contour of α is not made of edges, or the
///         field is not finite; the kinds of `check_surface_mesh()` for a bad mesh
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
Isocontour<TriangleMesh> isocontour_curves(const TriangleMesh& tm, const VertexScalarMap& field,
                                           double alpha,
                                           const NamedParameters& np = parameters::default_values())
{
  const std::string caller = "isocontour_curves";
  internal::check_surface_mesh(tm, caller, Surface_requirements(), np);
  internal::check_scalar_field(tm, field, caller, np);
  if (!is_isocontour_inserted(tm, field, alpha))
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the contour of ", alpha,
                                " crosses faces; insert it first with insert_isocontours");
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> at_level;
  for (auto v : vertices(tm))
    if (double(get(field, v)) == alpha)
      at_level.push_back(v);
  Isocontour<TriangleMesh> contour;
  contour.value = alpha;
  contour.curves = internal::reeb::trace_contour<TriangleMesh, VertexScalarMap,
                                                 Isocontour_curve<TriangleMesh>>(tm, field, alpha,
                                                                                 at_level);
  return contour;
}

/// `n` iso-values spread uniformly over the open range (min f, max f), each strictly between
/// two values the field takes at vertices, as the slicing of the extended Reeb graph needs
/// (where we choose α ourselves, we choose it strictly between vertex values: \ref developer_exactness).
/// Level k is min + k (max − min)/(n + 1), k = 1 … n; when it equals a vertex value it is moved
/// to the middle of that value and the next larger one. Levels that cannot be placed (no double
/// strictly between two consecutive values) and duplicates are dropped, so fewer than `n` may be
/// returned; the result is sorted. O(n_V log n_V).
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `VertexListGraph`
/// \tparam VertexScalarMap a readable vertex property map with `double` values
/// \param tm the mesh
/// \param field the scalar field
/// \param n the number of levels wanted, ≥ 0
/// \returns the levels, sorted
/// \throws Invalid_input (`bad_parameter`) when n < 0 or the field is not finite
template <class TriangleMesh, class VertexScalarMap>
std::vector<double> levels_between_vertex_values(const TriangleMesh& tm,
                                                 const VertexScalarMap& field, int n)
{
  if (n < 0)
    internal::throw_input_error(Error_kind::bad_parameter,
                                "levels_between_vertex_values: the number of levels is ", n,
                                "; it must be at least 0");
  internal::check_scalar_field(tm, field, "levels_between_vertex_values");
  std::vector<double> values;
  for (auto v : vertices(tm))
    values.push_back(get(field, v));
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  std::vector<double> levels;
  if (values.size() < 2)
    return levels;
  const double lo = values.front(), hi = values.back();
  for (int k = 1; k <= n; ++k) {
    double level = lo + (hi - lo) * (double(k) / double(n + 1));
    auto it = std::lower_bound(values.begin(), values.end(), level);
    if (it != values.end() && *it == level) {
      if (it + 1 == values.end())
        continue;
      level = *it + (*(it + 1) - *it) / 2;
      if (!(*it < level && level < *(it + 1)))
        continue;
    }
    if (!(lo < level && level < hi))
      continue;
    levels.push_back(level);
  }
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  return levels;
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_ISOCONTOURS_H
