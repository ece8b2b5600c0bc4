// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_BLOWING_BUBBLES_H
#define CGAL_SURFACE_MESH_ANALYSIS_BLOWING_BUBBLES_H

/// \file blowing_bubbles.h
/// "Blowing bubbles" (thesis, Sections 2.3–2.5): radii, and the morphological label of every
/// vertex at every scale from the exact sphere–mesh intersection of `sphere_intersection.h`.
///
/// A vertex p at scale R_i gets one of the labels of Table 2.1 from γ(p, R_i):
/// | components | geometric rule (L = length(γ)/R, l1 ≥ l2 the two longest) | status | label |
/// |---|---|---|---|
/// | 1 | L ≤ T_s | convex / concave | T tip / P pit |
/// | 1 | T_s < L ≤ T_b | convex / concave | M mount / D dip |
/// | 1 | L > T_b | – | B blend |
/// | 2 | l2/l1 ≥ T_c | full / empty | L limb / W well |
/// | 2 | l2/l1 < T_c | full / empty | J joint / F funnel |
/// | ≥ 3 | – | full / empty | S split / H hollow |
/// | 0 | (the ball contains p's whole connected component) | – | `none` ('.') |
///
/// Status (Section 2.3.4): with one curve, p is concave when ⟨N, b − p⟩ > 0 (b the curve's
/// centroid) and convex otherwise (ties: convex). For N we use the normal of the curve's
/// average plane (`Sphere_curve::plane_normal`), which for a closed curve is, by Stokes, the
/// area-weighted mean normal of the region U(p, R) it bounds, rather than the thesis's average
/// normal of the crossed triangles (`Sphere_curve::average_normal`): the latter turns away from
/// p once the curve passes a "equator" (on a sphere of radius ρ, for R > √2 ρ) and would call
/// the outside of a sphere concave;
/// with several curves, p is full when Σ_k ⟨n_k, (p − b_k)/|p − b_k|⟩ ≥ 0 (n_k the unit normal
/// of the average plane of curve k oriented by the surface, `Sphere_curve::plane_normal`): on a
/// tube with outward normals they point towards p. Curves ending on the mesh border count as
/// components like closed ones (see `sphere_intersection.h`).

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/bubbles/labels.h>
#include <CGAL/Surface_mesh_analysis/internal/bubbles/query.h>
#include <CGAL/Surface_mesh_analysis/internal/bubbles/segmentation.h>
#include <CGAL/Surface_mesh_analysis/internal/bubbles/sphere_tracing.h>
#include <CGAL/Surface_mesh_analysis/internal/property_map_checks.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>
#include <CGAL/Surface_mesh_analysis/progress.h>
#include <CGAL/Surface_mesh_analysis/sphere_intersection.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// \name Radii
/// @{

/// The thesis's automatic radii (Section 2.3.1): n values uniformly spaced from R_min = the
/// length of the shortest edge to R_max = half the diagonal of the bounding box, both included.
///
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm a manifold triangle mesh (not modified)
/// \param n the number of radii, n ≥ 2
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the n radii, increasing
/// \throws Invalid_input as `check_surface_mesh()`; (`bad_parameter`) when n < 2, or when the
///         shortest edge is not shorter than half the diagonal (the interval would be empty), or
///         has zero length
/// \note O(V + E).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
std::vector<double> automatic_radii(const TriangleMesh& tm, int n,
                                    const NamedParameters& np = parameters::default_values())
{
  internal::check_surface_mesh(tm, "automatic_radii", Surface_requirements(), np);
  if (n < 2)
    internal::throw_input_error(Error_kind::bad_parameter, "automatic_radii: n = ", n,
                                "; at least 2 radii are needed (R_min and R_max)");
  const double rmin = edge_length_statistics(tm, np).min;
  const double rmax = 0.5 * internal::bubbles::bounding_box_diagonal(tm, np);
  if (!(rmin > 0) || !(rmin < rmax))
    internal::throw_input_error(Error_kind::bad_parameter, "automatic_radii: the shortest edge (",
                                rmin, ") must be positive and shorter than half the bounding-box diagonal (",
                                rmax, ")");
  std::vector<double> radii(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    radii[std::size_t(i)] = (i == n - 1) ? rmax : rmin + (rmax - rmin) * double(i) / double(n - 1);
  return radii;
}

/// Radii given as fractions of the diagonal of the bounding box of `tm`: R_i = f_i · diagonal.
///
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm a manifold triangle mesh (not modified)
/// \param fractions finite, positive, strictly increasing
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the radii, one per fraction
/// \throws Invalid_input as `check_surface_mesh()`; (`bad_parameter`) when `fractions` is empty,
///         a fraction is not finite and positive, or they are not strictly increasing
/// \note O(V).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
std::vector<double> diagonal_fraction_radii(const TriangleMesh& tm, const std::vector<double>& fractions,
                                            const NamedParameters& np = parameters::default_values())
{
  internal::check_surface_mesh(tm, "diagonal_fraction_radii", Surface_requirements(), np);
  internal::bubbles::check_radii(fractions, "diagonal_fraction_radii");
  const double d = internal::bubbles::bounding_box_diagonal(tm, np);
  std::vector<double> radii;
  for (double f : fractions)
    radii.push_back(f * d);
  internal::bubbles::check_radii(radii, "diagonal_fraction_radii");
  return radii;
}

/// @}

/// \name Labels
/// @{

/// The morphological labels of Table 2.1, plus `none`.
enum class Bubble_label {
  tip,    ///< T: one curve, L ≤ T_s, convex (red)
  pit,    ///< P: one curve, L ≤ T_s, concave (blue)
  mount,  ///< M: one curve, T_s < L ≤ T_b, convex (orange)
  dip,    ///< D: one curve, T_s < L ≤ T_b, concave (cyan)
  blend,  ///< B: one curve, L > T_b (pink)
  limb,   ///< L: two curves, l2/l1 ≥ T_c, full (yellow)
  well,   ///< W: two curves, l2/l1 ≥ T_c, empty (violet)
  joint,  ///< J: two curves, l2/l1 < T_c, full (brown)
  funnel, ///< F: two curves, l2/l1 < T_c, empty (gray)
  split,  ///< S: three or more curves, full (green)
  hollow, ///< H: three or more curves, empty ("hollow-Y", black)
  none    ///< '.': no curve (the ball contains the whole connected component of the vertex) (white)
};

/// The letter of a label in Table 2.1.
/// \ingroup PkgSmaBubbles
/// \param label the label
/// \returns 'T', 'P', …, 'H'; '.' for `none`
inline char label_letter(Bubble_label label)
{
  return "TPMDBLWJFSH."[static_cast<int>(label)];
}

/// The feature name of a label.
/// \ingroup PkgSmaBubbles
/// \param label the label
/// \returns "tip", "pit", …, "hollow", "none"
inline const char* label_name(Bubble_label label)
{
  static const char* names[] = {"tip",   "pit",   "mount",  "dip",   "blend",  "limb",
                                "well",  "joint", "funnel", "split", "hollow", "none"};
  return names[static_cast<int>(label)];
}

/// The colour of a label in Table 2.1.
/// \ingroup PkgSmaBubbles
/// \param label the label
/// \returns 8-bit RGB (`none`: white)
inline std::array<unsigned char, 3> label_color(Bubble_label label)
{
  static const unsigned char colors[12][3] = {
    {230, 25, 25},  {30, 60, 220},  {255, 150, 20}, {0, 210, 230},  {255, 140, 200}, {250, 230, 30},
    {150, 60, 200}, {130, 80, 30},  {140, 140, 140}, {40, 170, 60}, {20, 20, 20},     {255, 255, 255}};
  const int i = static_cast<int>(label);
  return {colors[i][0], colors[i][1], colors[i][2]};
}

/// The thresholds of Sections 2.3.2–2.3.3 (defaults: the thesis's).
struct Label_thresholds
{
  double sharp = 4.442882938158366;  ///< T_s = √2·π: one curve with L ≤ T_s is sharp (tip / pit)
  double blend = 6.283185307179586;  ///< T_b = 2π: one curve with L > T_b is a blend
  double conic = 0.5;                ///< T_c: two curves with l2/l1 < T_c are conic (joint / funnel)
};

/// What a vertex is at one scale.
struct Bubble_measure
{
  Bubble_label label = Bubble_label::none; ///< the label of Table 2.1
  std::size_t components = 0;  ///< the number of components of γ(p, R)
  double length_ratio = 0;     ///< L = (total length of γ) / R
  double length_quotient = 0;  ///< l2/l1 of the two longest components (0 with fewer than two)
  bool convex_or_full = true;  ///< the status: convex (one curve) or full (several), see the file
};

/// The label of the center `p` of `intersection` (Table 2.1, Sections 2.3.1–2.3.4).
///
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh the mesh type of the intersection
/// \tparam GeomTraits the kernel of the intersection
/// \param intersection γ(p, R) as computed by `sphere_intersections()`
/// \param p the center of the sphere
/// \param thresholds T_s, T_b, T_c
/// \returns the label and the measures of `p`
/// \throws nothing
/// \note O(number of curves · log).
template <class TriangleMesh, class GeomTraits>
Bubble_measure classify_intersection(const Sphere_intersection<TriangleMesh, GeomTraits>& intersection,
                                     const typename GeomTraits::Point_3& p,
                                     const Label_thresholds& thresholds = Label_thresholds())
{
  std::vector<internal::bubbles::Curve_summary> summary;
  const bool single = intersection.curves.size() == 1;
  for (const auto& c : intersection.curves) {
    const auto bp = c.centroid - p;
    double status;
    if (single) {
      status = CGAL::to_double(c.plane_normal * bp);
    } else {
      const double l = std::sqrt(CGAL::to_double(bp * bp));
      status = l > 0 ? -CGAL::to_double(c.plane_normal * bp) / l : 0;
    }
    summary.push_back({c.length, status});
  }
  const auto r = internal::bubbles::label(summary, intersection.radius, thresholds.sharp,
                                          thresholds.blend, thresholds.conic);
  Bubble_measure m;
  m.label = static_cast<Bubble_label>(r.code);
  m.components = intersection.curves.size();
  m.length_ratio = r.length_ratio;
  m.length_quotient = r.length_quotient;
  m.convex_or_full = r.convex_or_full;
  return m;
}

/// @}

/// \name Multi-scale classification
/// @{

/// Options of `classify_vertices()`.
struct Bubble_options
{
  Label_thresholds thresholds;                  ///< T_s, T_b, T_c
  Arc_length arc_length = Arc_length::exact_arc; ///< how curve lengths are measured
};

/// The labels of every vertex at every scale.
struct Bubble_classification
{
  /// The radii R_1 < … < R_n (the scales).
  std::vector<double> radii;
  /// The number of vertices (the size of the `vertex_index_map` range).
  std::size_t vertex_count = 0;
  /// The measures, vertex-major: `measures[v * radii.size() + i]` for vertex index v, scale i.
  std::vector<Bubble_measure> measures;
  /// Faces visited per center (faces of the largest region and their neighbours), summed over
  /// all centers: the work of the traversal.
  std::size_t faces_visited = 0;
  /// (Face, radius) pairs traced, summed over all centers: Σ_i C_i per center, the faces crossed
  /// by each sphere, the work of the tracing.
  std::size_t faces_crossed = 0;

  /// The measure of vertex index `v` at scale `i`.
  /// \param v a vertex index, in [0, `vertex_count`)
  /// \param i a scale, in [0, `radii.size()`)
  /// \returns the measure
  /// \throws Invalid_input (`bad_parameter`) when `v` ≥ `vertex_count` or `i` ≥ `radii.size()`
  const Bubble_measure& at(std::size_t v, std::size_t i) const
  {
    if (i >= radii.size())
      internal::throw_input_error(Error_kind::bad_parameter, "Bubble_classification: scale index ", i,
                                  " is out of range (", radii.size(), " scales)");
    if (v >= vertex_count)
      internal::throw_input_error(Error_kind::bad_parameter, "Bubble_classification: vertex index ", v,
                                  " is out of range (", vertex_count, " vertices)");
    return measures[v * radii.size() + i];
  }
};

namespace internal {
namespace bubbles {

// Whether classify_vertices() runs the centers of `ConcurrencyTag` in parallel: Parallel_tag with
// TBB. CGAL's Parallel_tag derives from Sequential_tag, so the test must be for Parallel_tag (a
// test "not convertible to Sequential_tag" is false for both: it made every call sequential).
template <class ConcurrencyTag>
constexpr bool runs_in_parallel()
{
#ifdef CGAL_LINKED_WITH_TBB
  return std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
#else
  return false;
#endif
}

// classify_vertices() on the vertices `centers` only (the others keep the default measure and
// count no visited face), reporting the fraction of the centers done to `callback`.
template <class ConcurrencyTag, class TriangleMesh, class NamedParameters>
Bubble_classification
classify_centers(const TriangleMesh& tm, const std::vector<double>& radii,
                 const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& centers,
                 const Bubble_options& options, const Progress_callback& callback, const NamedParameters& np)
{
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  internal::check_surface_mesh(tm, "classify_vertices", Surface_requirements(), np);
  check_radii(radii, "classify_vertices");
  auto vpm = internal::vertex_point_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);

  Bubble_classification out;
  out.radii = radii;
  out.vertex_count = num_vertices(tm);
  out.measures.resize(out.vertex_count * radii.size());
  std::vector<std::size_t> visited(centers.size(), 0), crossed(centers.size(), 0);
  Sphere_intersection_options so;
  so.arc_length = options.arc_length;
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const auto prototype = make_tracer(tm, np, std::vector<bool>(), "classify_vertices");
  Progress_reporter reporter(callback, centers.size(), "classify_vertices");

  auto process = [&](auto& tracer, std::size_t k) {
    const auto v = centers[k];
    const auto start = start_faces(tm, v, tracer, fim);
    const auto p = get(vpm, v);
    const auto result = run_public<TriangleMesh, GT>(tracer, p, start, radii, so);
    const std::size_t vi = get(vim, v);
    visited[k] = tracer.faces_visited;
    crossed[k] = tracer.faces_crossed;
    for (std::size_t i = 0; i < radii.size(); ++i)
      out.measures[vi * radii.size() + i] = classify_intersection(result[i], p, options.thresholds);
    reporter.advance();
  };

#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "classify_vertices: Parallel_tag needs TBB (CGAL_LINKED_WITH_TBB)");
#endif
  constexpr bool parallel = runs_in_parallel<ConcurrencyTag>();
  if constexpr (parallel) {
#ifdef CGAL_LINKED_WITH_TBB
    tbb::enumerable_thread_specific<std::decay_t<decltype(prototype)>> tracers(prototype);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, centers.size()),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        auto& tracer = tracers.local();
                        for (std::size_t k = range.begin(); k != range.end() && !reporter.cancelled(); ++k)
                          process(tracer, k);
                      });
#endif
  } else {
    auto tracer = prototype;
    for (std::size_t k = 0; k < centers.size(); ++k)
      process(tracer, k);
  }
  reporter.throw_if_cancelled();
  reporter.finish();
  for (std::size_t k = 0; k < centers.size(); ++k) {
    out.faces_visited += visited[k];
    out.faces_crossed += crossed[k];
  }
  return out;
}

} // namespace bubbles
} // namespace internal

/// Classifies every vertex of `tm` at every radius of `radii` (Sections 2.3–2.4): for each
/// vertex, one traversal computes γ(p, R_i) for all radii (`sphere_intersections()`), then
/// `classify_intersection()` labels it. Vertices are processed in parallel with
/// `CGAL::Parallel_tag` (TBB); each vertex's result depends only on the mesh and the vertex, so
/// the output is identical for every tag and thread count.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` (needs TBB) or
///         `CGAL::Parallel_if_available_tag`
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm a manifold triangle mesh (not modified)
/// \param radii finite, positive, strictly increasing (see `automatic_radii()`)
/// \param options thresholds and arc length measure
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
///   \smaParamCallbackExtra{the fraction of the vertices done; called from any thread\, serialised}
/// \cgalNamedParamsEnd
///
/// \returns the measures of every vertex at every radius
/// \throws Invalid_input as `check_surface_mesh()` (not a triangle mesh, non-manifold, …);
///         (`bad_parameter`) for bad radii, as `sphere_intersections()`
/// \throws Operation_cancelled when the callback returns false (nothing is returned)
/// \note O(Σ_p (F_n(p) + n + Σ_i C_i(p))): per vertex, the faces inside its largest ball and
///       the faces crossed by each sphere (`Bubble_classification::faces_visited` and
///       `faces_crossed` count them); O(V²) in the worst case (a ball containing the mesh, as
///       with the automatic radii, whose largest is half the diagonal). Measured costs: the
///       bubbles documentation page.
template <class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh,
          class NamedParameters = parameters::Default_named_parameters>
Bubble_classification classify_vertices(const TriangleMesh& tm, const std::vector<double>& radii,
                                        const Bubble_options& options = Bubble_options(),
                                        const NamedParameters& np = parameters::default_values())
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  const std::vector<vertex_descriptor> all(vertices(tm).begin(), vertices(tm).end());
  return internal::bubbles::classify_centers<ConcurrencyTag>(tm, radii, all, options,
                                                             internal::progress_callback(np), np);
}

/// `classify_vertices()` on the vertices `centers` only, for a sampled analysis of a large mesh:
/// the other vertices keep the default `Bubble_measure` (label `none`, no component) and count
/// no visited face. Each center's measures are those `classify_vertices()` gives it.
///
/// \tparam ConcurrencyTag as for `classify_vertices()`
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm a manifold triangle mesh (not modified)
/// \param radii finite, positive, strictly increasing
/// \param centers vertices of `tm`
/// \param options thresholds and arc length measure
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
///   \smaParamCallbackExtra{the fraction of the centers done}
/// \cgalNamedParamsEnd
///
/// \returns the measures, those of the vertices not in `centers` left at their default
/// \pre every center is a vertex of `tm`
/// \throws as `classify_vertices()`
/// \note O(Σ over the centers of the work of one center, see `classify_vertices()`).
template <class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh,
          class NamedParameters = parameters::Default_named_parameters>
Bubble_classification
classify_centers(const TriangleMesh& tm, const std::vector<double>& radii,
                 const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& centers,
                 const Bubble_options& options = Bubble_options(),
                 const NamedParameters& np = parameters::default_values())
{
  return internal::bubbles::classify_centers<ConcurrencyTag>(tm, radii, centers, options,
                                                             internal::progress_callback(np), np);
}

namespace internal {
namespace bubbles {
// Throws unless `c` has `vertices` vertices and one measure per vertex and scale.
inline void check_classification(const Bubble_classification& c, std::size_t vertices, const char* caller)
{
  if (c.vertex_count != vertices || c.measures.size() != c.vertex_count * c.radii.size())
    throw_input_error(Error_kind::bad_parameter, caller, ": the classification has ", c.vertex_count,
                      " vertices, the mesh ", vertices);
}
// Throws unless `scale` is a scale of `c`, and as check_classification().
inline void check_scale(const Bubble_classification& c, std::size_t scale, std::size_t vertices,
                        const char* caller)
{
  if (scale >= c.radii.size())
    throw_input_error(Error_kind::bad_parameter, caller, ": scale index ", scale, " is out of range (",
                      c.radii.size(), " scales)");
  check_classification(c, vertices, caller);
}
} // namespace bubbles
} // namespace internal

/// Writes the measures of scale `scale` into a vertex property map (label, L/R, l2/l1 and
/// component count per vertex).
///
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \tparam VertexMeasureMap a writable property map from vertex descriptors to `Bubble_measure`
/// \param tm the triangle mesh
/// \param classification the output of `classify_vertices()` on `tm` (same `vertex_index_map`)
/// \param scale the index of the radius in `classification.radii`
/// \param measures the output map
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) when `scale` ≥ the number of radii, or the
///         classification has not as many vertices as `tm`
/// \note O(V).
template <class TriangleMesh, class VertexMeasureMap,
          class NamedParameters = parameters::Default_named_parameters>
void write_scale(const TriangleMesh& tm, const Bubble_classification& classification, std::size_t scale,
                 VertexMeasureMap measures, const NamedParameters& np = parameters::default_values())
{
  static_assert(std::is_convertible<Bubble_measure,
                                    typename boost::property_traits<VertexMeasureMap>::value_type>::value,
                "write_scale: the output must be a writable vertex property map with Bubble_measure values");
  internal::bubbles::check_scale(classification, scale, num_vertices(tm), "write_scale");
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  for (auto v : vertices(tm))
    put(measures, v, classification.at(get(vim, v), scale));
}

/// Writes the label of every vertex at scale `scale` into a vertex property map: the labels by
/// vertex descriptor, for any mesh (`CGAL::Polyhedron_3` included, whose vertex indices CGAL's
/// `get_initialized_vertex_index_map()` provides).
///
/// \tparam VertexLabelMap a writable property map from vertex descriptors to `Bubble_label`
///         (for example `CGAL::dynamic_vertex_property_t<Bubble_label>`)
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param classification the output of `classify_vertices()` on `tm` (same `vertex_index_map`)
/// \param scale the index of the radius in `classification.radii`
/// \param labels the output map
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the vertex index given to `classify_vertices()`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one\, otherwise one is built}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) as `write_scale()`
/// \note O(V).
template <class TriangleMesh, class VertexLabelMap,
          class NamedParameters = parameters::Default_named_parameters>
void write_labels(const TriangleMesh& tm, const Bubble_classification& classification, std::size_t scale,
                  VertexLabelMap labels, const NamedParameters& np = parameters::default_values())
{
  static_assert(std::is_convertible<Bubble_label, typename boost::property_traits<VertexLabelMap>::value_type>::value,
                "write_labels: the output must be a writable vertex property map with Bubble_label values");
  internal::bubbles::check_scale(classification, scale, num_vertices(tm), "write_labels");
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  for (auto v : vertices(tm))
    put(labels, v, classification.at(get(vim, v), scale).label);
}

/// @}

/// \name Queries (Section 2.5)
/// @{

/// A parsed query (Section 2.5, Figure 2.17), such as `AND [*,*,T,*,*,M,*,*,*,*]`,
/// `OR [(T M),*,L]` or `(AND [T,*,M]) OR (AND [*,D,D])`: query vectors (per scale a set of
/// allowed labels or the wild card, the scales combined by AND or OR) combined by AND / OR.
///
/// A plain expression tree stored flat: every operand comes before the nodes that use it, and
/// the last node is the whole query. It may also be built by hand; `matches()` and
/// `query_vertices()` check it.
struct Bubble_query
{
  /// What a node is.
  enum class Node_kind {
    scale_vector, ///< a vector of per-scale entries (`allowed`, `all_scales`)
    all_of,       ///< AND of the nodes `operands`
    any_of        ///< OR of the nodes `operands`
  };

  /// One node of the expression.
  struct Node
  {
    /// What the node is.
    Node_kind kind = Node_kind::scale_vector;
    /// `scale_vector`: true when every constrained scale must match (AND), false when one is
    /// enough (OR). A wild-card scale is no constraint; a vector without constraint matches
    /// every vertex under both.
    bool all_scales = true;
    /// `scale_vector`: per scale, the allowed labels; an empty set is the wild card `*`.
    std::vector<std::vector<Bubble_label>> allowed;
    /// `all_of` / `any_of`: the indices in `nodes` of the operands, each smaller than this
    /// node's index.
    std::vector<std::size_t> operands;
  };

  /// The nodes, operands first; `nodes.back()` is the query.
  std::vector<Node> nodes;
};

/// Parses a query of the language of Section 2.5, extended to combinations of query vectors:
///
/// \code{.unparsed}
/// query       = disjunction ;
/// disjunction = conjunction , { "OR" , conjunction } ;
/// conjunction = primary , { "AND" , primary } ;
/// primary     = vector | "(" , query , ")" ;
/// vector      = ( "AND" | "OR" ) , "[" , entry , { "," , entry } , "]" ;
/// entry       = "*" | label | "(" , label , { [ "," ] , label } , ")" ;
/// label       = "T" | "P" | "M" | "D" | "B" | "L" | "W" | "J" | "F" | "S" | "H" | "." ;
/// \endcode
///
/// A vector has one entry per scale. Its keyword says how its scales combine: AND, every
/// constrained scale matches; OR, at least one does. An entry is the wild card `*` (no
/// constraint at that scale: `OR [T,*,M]` is "T at scale 1 or M at scale 3", and hence
/// `OR [T,*,*]` equals `AND [T,*,*]`), a label of Table 2.1 (a dot for `none`), or labels
/// between parentheses, any of which matches at that scale. A vector of wild cards only
/// matches every vertex. Between vectors, AND binds more tightly than OR
/// (`A OR B AND C` is `A OR (B AND C)`), and parentheses group; they nest at most 64 deep.
/// Blanks are free; keywords and labels are case-insensitive. There is no NOT: the thesis's
/// language has none.
///
/// \ingroup PkgSmaBubbles
/// \param text the query
/// \param scales the number of scales of the classification it will be applied to (≥ 1)
/// \returns the query as a tree; a single vector gives one node
/// \throws Invalid_input (`bad_parameter`) on a syntax error, an unknown keyword or label, a
///         vector whose number of entries is not `scales`, parentheses nested more than 64 deep,
///         or `scales` = 0; the message gives the 0-based character (byte) offset in `text`
///         and what was expected there
/// \note O(length of `text`).
inline Bubble_query parse_bubble_query(const std::string& text, std::size_t scales)
{
  auto parsed = internal::bubbles::Query_parser(text, scales).parse();
  Bubble_query q;
  for (auto& p : parsed.nodes) {
    Bubble_query::Node node;
    node.kind = p.kind == internal::bubbles::Query_node_kind::scale_vector ? Bubble_query::Node_kind::scale_vector
                : p.kind == internal::bubbles::Query_node_kind::all_of    ? Bubble_query::Node_kind::all_of
                                                                          : Bubble_query::Node_kind::any_of;
    node.all_scales = p.all_scales;
    for (const auto& set : p.allowed) {
      node.allowed.emplace_back();
      for (int code : set)
        node.allowed.back().push_back(static_cast<Bubble_label>(code));
    }
    node.operands = std::move(p.operands);
    q.nodes.push_back(std::move(node));
  }
  return q;
}

namespace internal {
namespace bubbles {
// Throws unless `query` fits `c` and `c`'s measures are as many as its vertices × scales.
inline void check_query_and_classification(const Bubble_query& query, const Bubble_classification& c,
                                           const char* caller)
{
  if (c.measures.size() != c.vertex_count * c.radii.size())
    throw_input_error(Error_kind::bad_parameter, caller, ": the classification has ", c.measures.size(),
                      " measures for ", c.vertex_count, " vertices and ", c.radii.size(), " scales");
  check_query(query, c.radii.size(), caller);
}
} // namespace bubbles
} // namespace internal

/// Whether vertex index `v` matches `query` (see `parse_bubble_query()` for the meaning).
/// \ingroup PkgSmaBubbles
///
/// \param query the query
/// \param classification the output of `classify_vertices()`
/// \param v a vertex index
/// \returns true when the vertex matches
/// \throws Invalid_input (`bad_parameter`) when a vector of the query has not one entry per
///         scale of the classification, the query is not a tree as `Bubble_query` describes,
///         or `v` ≥ `classification.vertex_count`
/// \note O(size of the query).
inline bool matches(const Bubble_query& query, const Bubble_classification& classification, std::size_t v)
{
  internal::bubbles::check_query_and_classification(query, classification, "matches");
  if (v >= classification.vertex_count)
    internal::throw_input_error(Error_kind::bad_parameter, "matches: vertex index ", v, " is out of range (",
                                classification.vertex_count, " vertices)");
  std::vector<char> scratch;
  return internal::bubbles::evaluate_query(
      query, [&](std::size_t i) { return classification.measures[v * classification.radii.size() + i].label; },
      scratch);
}

/// The vertex indices that match `query`, in increasing order.
/// \ingroup PkgSmaBubbles
/// \param query the query
/// \param classification the output of `classify_vertices()`
/// \returns the matching vertex indices
/// \throws Invalid_input as `matches()`
/// \note O(V · size of the query).
inline std::vector<std::size_t> query_vertices(const Bubble_query& query,
                                               const Bubble_classification& classification)
{
  internal::bubbles::check_query_and_classification(query, classification, "query_vertices");
  const std::size_t n = classification.radii.size();
  std::vector<char> scratch;
  std::vector<std::size_t> out;
  for (std::size_t v = 0; v < classification.vertex_count; ++v)
    if (internal::bubbles::evaluate_query(
            query, [&](std::size_t i) { return classification.measures[v * n + i].label; }, scratch))
      out.push_back(v);
  return out;
}

/// The vertices of `tm` that match `query`, in the order of `vertices(tm)`: the descriptor form of
/// `query_vertices()`, for any mesh (`CGAL::Polyhedron_3` included).
///
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param query the query
/// \param classification the output of `classify_vertices()` on `tm` (same `vertex_index_map`)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
///
/// \returns the matching vertices
/// \throws Invalid_input as `matches()`, and (`bad_parameter`) when the classification has not
///         as many vertices as `tm`
/// \note O(V · size of the query).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
query_vertices(const TriangleMesh& tm, const Bubble_query& query, const Bubble_classification& classification,
               const NamedParameters& np = parameters::default_values())
{
  internal::bubbles::check_query_and_classification(query, classification, "query_vertices");
  internal::bubbles::check_classification(classification, num_vertices(tm), "query_vertices");
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const std::size_t n = classification.radii.size();
  std::vector<char> scratch;
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> out;
  for (auto v : vertices(tm)) {
    const std::size_t i = get(vim, v);
    if (internal::bubbles::evaluate_query(
            query, [&](std::size_t k) { return classification.measures[i * n + k].label; }, scratch))
      out.push_back(v);
  }
  return out;
}

/// @}

/// \name Segmentation (Sections 2.5–2.6)
/// @{

/// Patches of vertices: connected components of the mesh edges whose ends share a class.
struct Bubble_patches
{
  /// The patch of each vertex, in [0, `patch_count`), indexed by the `vertex_index_map` given to
  /// the function that made the patches; `write_patch_ids()` writes it into a vertex property map.
  std::vector<std::size_t> vertex_patch;
  /// The number of patches.
  std::size_t patch_count = 0;
  /// The class of each patch: a `Bubble_label` as int for `label_patches()`, a
  /// `Persistence_class` as int for `persistence_patches()`, 0 for `curvature_patches()`.
  std::vector<int> patch_class;
  /// The patch adjacency graph: pairs (a, b), a < b, of patches joined by a mesh edge, sorted.
  std::vector<std::pair<std::size_t, std::size_t>> adjacency;
};

/// The class of a vertex in the persistence voting of Section 2.5.
enum class Persistence_class {
  one,       ///< one curve at no fewer than the threshold fraction of the scales (protrusion-like)
  two,       ///< two curves at no fewer than the threshold fraction of the scales (handle-like)
  many,      ///< three or more curves at no fewer than the threshold fraction (branch-like)
  transition ///< none of the above
};

namespace internal {
namespace bubbles {
template <class Classes>
Bubble_patches finish(Grown_patches g, const Classes& classes)
{
  Bubble_patches p;
  p.patch_class.assign(g.patch_count, 0);
  for (std::size_t v = 0; v < g.vertex_patch.size(); ++v)
    p.patch_class[g.vertex_patch[v]] = classes(v);
  p.vertex_patch = std::move(g.vertex_patch);
  p.patch_count = g.patch_count;
  p.adjacency = std::move(g.adjacency);
  return p;
}
} // namespace bubbles
} // namespace internal

/// Region growing into connected patches of uniform label at scale `scale` (Section 2.5).
///
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param classification the output of `classify_vertices()` on `tm` (same `vertex_index_map`)
/// \param scale the index of the radius in `classification.radii`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
///
/// \returns the patches
/// \throws Invalid_input (`bad_parameter`) when `scale` is out of range or the classification
///         does not match the mesh's vertex count
/// \note O(V + E) (plus sorting the adjacency pairs).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Bubble_patches label_patches(const TriangleMesh& tm, const Bubble_classification& classification,
                             std::size_t scale, const NamedParameters& np = parameters::default_values())
{
  internal::bubbles::check_scale(classification, scale, num_vertices(tm), "label_patches");
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto label = [&](std::size_t v) { return static_cast<int>(classification.at(v, scale).label); };
  return internal::bubbles::finish(
      internal::bubbles::grow_patches(tm, vim, [&](std::size_t a, std::size_t b) { return label(a) == label(b); }),
      label);
}

/// Writes the patch of every vertex into a vertex property map: `patches.vertex_patch` by vertex
/// descriptor, for any mesh (`CGAL::Polyhedron_3` included).
///
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexPatchMap a writable property map from vertex descriptors to an integer type
///         that holds the patch ids (for example `CGAL::dynamic_vertex_property_t<std::size_t>`)
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param patches the output of `label_patches()`, `persistence_patches()`,
///        `curvature_patches()` or `refined_persistence_patches()` on `tm` (same `vertex_index_map`)
/// \param vertex_patch_map the output map: the patch of each vertex, in [0, `patches.patch_count`)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) when `patches` has not one patch per vertex of `tm`,
///         a vertex index is out of range or a patch id is not below `patches.patch_count`
/// \note O(V).
template <class TriangleMesh, class VertexPatchMap, class NamedParameters = parameters::Default_named_parameters>
void write_patch_ids(const TriangleMesh& tm, const Bubble_patches& patches, VertexPatchMap vertex_patch_map,
                     const NamedParameters& np = parameters::default_values())
{
  static_assert(std::is_integral<internal::map_value_t<VertexPatchMap>>::value,
                "write_patch_ids: the output must be a writable vertex property map with integer values "
                "(std::size_t holds every patch id)");
  if (patches.vertex_patch.size() != num_vertices(tm))
    internal::throw_input_error(Error_kind::bad_parameter, "write_patch_ids: the patches have ",
                                patches.vertex_patch.size(), " vertices, the mesh ", num_vertices(tm));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  for (auto v : vertices(tm)) {
    const std::size_t i = get(vim, v);
    if (i >= patches.vertex_patch.size())
      internal::throw_input_error(Error_kind::bad_parameter, "write_patch_ids: vertex index ", i,
                                  " is out of range (", patches.vertex_patch.size(), " vertices)");
    const std::size_t k = patches.vertex_patch[i];
    if (k >= patches.patch_count)
      internal::throw_input_error(Error_kind::bad_parameter, "write_patch_ids: vertex index ", i, " has patch ",
                                  k, " but there are ", patches.patch_count, " patches");
    put(vertex_patch_map, v, static_cast<internal::map_value_t<VertexPatchMap>>(k));
  }
}

/// The class of vertex index `v` in the persistence voting (Section 2.5): one, two or many
/// curves at a fraction of the scales at least `threshold`, transition otherwise.
/// \ingroup PkgSmaBubbles
/// \param classification the output of `classify_vertices()`
/// \param v a vertex index, as given by the `vertex_index_map` of `classify_vertices()` (the
///        descriptor form below takes a vertex descriptor)
/// \param threshold the fraction of the scales, in (0.5, 1]
/// \returns the class
/// \throws Invalid_input (`bad_parameter`) when `v` is out of range or `threshold` is not in (0.5, 1]
/// \note O(number of scales).
inline Persistence_class persistence_class(const Bubble_classification& classification, std::size_t v,
                                           double threshold = 0.75)
{
  if (!(threshold > 0.5 && threshold <= 1))
    internal::throw_input_error(Error_kind::bad_parameter, "persistence_class: threshold ", threshold,
                                " must be in (0.5, 1] (a majority)");
  std::size_t count[3] = {0, 0, 0};
  const std::size_t n = classification.radii.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = classification.at(v, i).components;
    if (k >= 1)
      ++count[(std::min)(k, std::size_t(3)) - 1];
  }
  for (int c = 0; c < 3; ++c)
    if (double(count[c]) >= threshold * double(n))
      return static_cast<Persistence_class>(c);
  return Persistence_class::transition;
}

/// The class of vertex `v` of `tm` in the persistence voting: the descriptor form of
/// `persistence_class()`, for any mesh (`CGAL::Polyhedron_3` included).
///
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param classification the output of `classify_vertices()` on `tm` (same `vertex_index_map`)
/// \param v a vertex of `tm`
/// \param threshold the fraction of the scales, in (0.5, 1]
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
///
/// \returns the class
/// \throws Invalid_input (`bad_parameter`) when the classification has not as many vertices as
///         `tm`, or `threshold` is not in (0.5, 1]
/// \note O(number of scales), plus O(V) to build the index of a mesh without one.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Persistence_class persistence_class(const TriangleMesh& tm, const Bubble_classification& classification,
                                    typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                    double threshold = 0.75, const NamedParameters& np = parameters::default_values())
{
  internal::bubbles::check_classification(classification, num_vertices(tm), "persistence_class");
  return persistence_class(classification, get(CGAL::get_initialized_vertex_index_map(tm, np), v), threshold);
}

/// Writes the persistence class of every vertex into a vertex property map (the classes of
/// `persistence_patches()` before the region growing).
///
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexClassMap a writable property map from vertex descriptors to `Persistence_class`
///         (for example `CGAL::dynamic_vertex_property_t<Persistence_class>`)
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param classification the output of `classify_vertices()` on `tm` (same `vertex_index_map`)
/// \param class_map the output map
/// \param threshold the fraction of the scales, in (0.5, 1]
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) as the descriptor form of `persistence_class()`
/// \note O(V · number of scales).
template <class TriangleMesh, class VertexClassMap, class NamedParameters = parameters::Default_named_parameters>
void write_persistence_classes(const TriangleMesh& tm, const Bubble_classification& classification,
                               VertexClassMap class_map, double threshold = 0.75,
                               const NamedParameters& np = parameters::default_values())
{
  static_assert(std::is_convertible<Persistence_class, internal::map_value_t<VertexClassMap>>::value,
                "write_persistence_classes: the output must be a writable vertex property map with "
                "Persistence_class values");
  internal::bubbles::check_classification(classification, num_vertices(tm), "write_persistence_classes");
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  for (auto v : vertices(tm))
    put(class_map, v, persistence_class(classification, get(vim, v), threshold));
}

/// The persistence voting segmentation (Section 2.5): patches of vertices of the same
/// `persistence_class()` (75 % of the scales by default, as in the thesis).
/// \ingroup PkgSmaBubbles
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param classification the output of `classify_vertices()` on `tm` (same `vertex_index_map`)
/// \param threshold the fraction of the scales, in (0.5, 1]
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
///
/// \returns the patches
/// \throws Invalid_input (`bad_parameter`) when `threshold` is not in (0.5, 1] or the
///         classification does not match the mesh
/// \note O(V · number of scales + E).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Bubble_patches persistence_patches(const TriangleMesh& tm, const Bubble_classification& classification,
                                   double threshold = 0.75,
                                   const NamedParameters& np = parameters::default_values())
{
  internal::bubbles::check_classification(classification, num_vertices(tm), "persistence_patches");
  std::vector<int> cls(classification.vertex_count);
  for (std::size_t v = 0; v < cls.size(); ++v)
    cls[v] = static_cast<int>(persistence_class(classification, v, threshold));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  return internal::bubbles::finish(
      internal::bubbles::grow_patches(tm, vim, [&](std::size_t a, std::size_t b) { return cls[a] == cls[b]; }),
      [&](std::size_t v) { return cls[v]; });
}

/// The refinement of the persistence voting by the geometric descriptors (Section 2.5,
/// Figure 2.18(b)): within the class `one`, vertices are told apart by their curvature, the mean
/// of L = length/R over the scales where they have one curve; within the class `two`, by the
/// mean relative length l2/l1 over the scales where they have two curves (near 1: cylindrical;
/// small: conic); and, optionally, every class by its majority status over those scales
/// (convex / concave, full / empty). A descriptor is binned by increasing breakpoints.
struct Persistence_refinement
{
  /// The persistence threshold of `persistence_class()`, in (0.5, 1].
  double threshold = 0.75;
  /// Breakpoints of the mean L splitting the class `one`: level k when exactly k breakpoints are
  /// < the mean. Default T_s and T_b of Table 2.1: sharp (≤ T_s), rounded, blend-like (> T_b).
  std::vector<double> length_ratio_breaks = {Label_thresholds().sharp, Label_thresholds().blend};
  /// Breakpoints of the mean l2/l1 splitting the class `two`, as above. Default T_c: conic
  /// (l2/l1 ≤ T_c, level 0) or cylindrical (level 1).
  std::vector<double> length_quotient_breaks = {Label_thresholds().conic};
  /// Whether to split the classes `one`, `two` and `many` by their majority status too.
  bool split_by_status = true;
};

/// The refined class of a vertex (see `Persistence_refinement`).
struct Refined_persistence_class
{
  /// The persistence class.
  Persistence_class persistence = Persistence_class::transition;
  /// The level of the class's descriptor (mean L for `one`, mean l2/l1 for `two`); 0 otherwise.
  std::size_t level = 0;
  /// The majority status over the scales of the class, ties counting as convex / full; true
  /// when not split by status and for `transition`.
  bool convex_or_full = true;
  /// The mean descriptor (mean L for `one`, mean l2/l1 for `two`, 0 otherwise).
  double descriptor = 0;

  /// \param other another class
  /// \returns true for the same class, level and status (the descriptor is not compared)
  bool same_class(const Refined_persistence_class& other) const
  {
    return persistence == other.persistence && level == other.level && convex_or_full == other.convex_or_full;
  }
};

namespace internal {
namespace bubbles {
inline void check_breaks(const std::vector<double>& breaks, const char* what)
{
  for (std::size_t i = 0; i < breaks.size(); ++i)
    if (!std::isfinite(breaks[i]) || (i > 0 && !(breaks[i] > breaks[i - 1])))
      throw_input_error(Error_kind::bad_parameter, "Persistence_refinement: ", what,
                        " must be finite and strictly increasing (entry ", i, " is ", breaks[i], ")");
}
inline std::size_t level_of(double value, const std::vector<double>& breaks)
{
  return std::size_t(std::lower_bound(breaks.begin(), breaks.end(), value) - breaks.begin());
}
} // namespace bubbles
} // namespace internal

/// The refined persistence class of vertex index `v` (see `Persistence_refinement`).
/// \ingroup PkgSmaBubbles
/// \param classification the output of `classify_vertices()`
/// \param v a vertex index, as given by the `vertex_index_map` of `classify_vertices()` (the
///        descriptor form below takes a vertex descriptor)
/// \param refinement the threshold and the breakpoints of the descriptors
/// \returns the refined class
/// \throws Invalid_input (`bad_parameter`) when `v` is out of range, the threshold is not in
///         (0.5, 1] or a list of breakpoints is not finite and strictly increasing
/// \note O(number of scales + number of breakpoints).
inline Refined_persistence_class refined_persistence_class(const Bubble_classification& classification,
                                                           std::size_t v,
                                                           const Persistence_refinement& refinement = {})
{
  internal::bubbles::check_breaks(refinement.length_ratio_breaks, "length_ratio_breaks");
  internal::bubbles::check_breaks(refinement.length_quotient_breaks, "length_quotient_breaks");
  Refined_persistence_class r;
  r.persistence = persistence_class(classification, v, refinement.threshold);
  if (r.persistence == Persistence_class::transition)
    return r;
  // The scales that voted for the class: their descriptors and statuses.
  const std::size_t wanted = std::size_t(r.persistence) + 1; // 1, 2, or 3 for "3 or more"
  double sum = 0;
  std::size_t count = 0, convex = 0;
  for (std::size_t i = 0; i < classification.radii.size(); ++i) {
    const Bubble_measure& m = classification.at(v, i);
    if ((std::min)(m.components, std::size_t(3)) != wanted)
      continue;
    ++count;
    convex += m.convex_or_full ? 1 : 0;
    sum += (r.persistence == Persistence_class::one) ? m.length_ratio : m.length_quotient;
  }
  if (refinement.split_by_status)
    r.convex_or_full = 2 * convex >= count;
  if (r.persistence == Persistence_class::one) {
    r.descriptor = sum / double(count);
    r.level = internal::bubbles::level_of(r.descriptor, refinement.length_ratio_breaks);
  } else if (r.persistence == Persistence_class::two) {
    r.descriptor = sum / double(count);
    r.level = internal::bubbles::level_of(r.descriptor, refinement.length_quotient_breaks);
  }
  return r;
}

/// The refined persistence class of vertex `v` of `tm`: the descriptor form of
/// `refined_persistence_class()`, for any mesh (`CGAL::Polyhedron_3` included).
///
/// \ingroup PkgSmaBubbles
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param classification the output of `classify_vertices()` on `tm` (same `vertex_index_map`)
/// \param v a vertex of `tm`
/// \param refinement the threshold and the breakpoints of the descriptors
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
///
/// \returns the refined class
/// \throws Invalid_input (`bad_parameter`) as the index form, and when the classification has
///         not as many vertices as `tm`
/// \note O(number of scales + number of breakpoints), plus O(V) to build the index of a mesh
///       without one.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Refined_persistence_class
refined_persistence_class(const TriangleMesh& tm, const Bubble_classification& classification,
                          typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                          const Persistence_refinement& refinement = {},
                          const NamedParameters& np = parameters::default_values())
{
  internal::bubbles::check_classification(classification, num_vertices(tm), "refined_persistence_class");
  return refined_persistence_class(classification, get(CGAL::get_initialized_vertex_index_map(tm, np), v),
                                   refinement);
}

/// The persistence voting segmentation refined by the geometric descriptors (Section 2.5): patches
/// of vertices of the same `refined_persistence_class()`.
struct Refined_persistence_patches
{
  /// The patches; `patch_class` holds the `Persistence_class` as int, as `persistence_patches()`.
  Bubble_patches patches;
  /// The refined class of each patch, its descriptor averaged over the patch's vertices.
  std::vector<Refined_persistence_class> patch_refinement;
};

/// The persistence voting segmentation refined by the geometric descriptors (Section 2.5,
/// Figure 2.18(b)): region growing over mesh edges whose ends have the same refined class
/// (persistence class, descriptor level and status). With no breakpoints and no status split,
/// the patches are those of `persistence_patches()`.
/// \ingroup PkgSmaBubbles
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param classification the output of `classify_vertices()` on `tm` (same `vertex_index_map`)
/// \param refinement the threshold and the breakpoints of the descriptors
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
///
/// \returns the patches
/// \throws Invalid_input (`bad_parameter`) as `refined_persistence_class()`, or when the
///         classification does not match the mesh
/// \note O(V · (number of scales + breakpoints) + E).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Refined_persistence_patches refined_persistence_patches(const TriangleMesh& tm,
                                                        const Bubble_classification& classification,
                                                        const Persistence_refinement& refinement = {},
                                                        const NamedParameters& np = parameters::default_values())
{
  internal::bubbles::check_classification(classification, num_vertices(tm), "refined_persistence_patches");
  std::vector<Refined_persistence_class> cls;
  cls.reserve(classification.vertex_count);
  for (std::size_t v = 0; v < classification.vertex_count; ++v)
    cls.push_back(refined_persistence_class(classification, v, refinement));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  Refined_persistence_patches out;
  out.patches = internal::bubbles::finish(
      internal::bubbles::grow_patches(tm, vim, [&](std::size_t a, std::size_t b) { return cls[a].same_class(cls[b]); }),
      [&](std::size_t v) { return int(cls[v].persistence); });
  out.patch_refinement.resize(out.patches.patch_count);
  std::vector<std::size_t> size(out.patches.patch_count, 0);
  std::vector<double> sum(out.patches.patch_count, 0);
  for (std::size_t v = 0; v < cls.size(); ++v) {
    const std::size_t k = out.patches.vertex_patch[v];
    out.patch_refinement[k] = cls[v];
    ++size[k];
    sum[k] += cls[v].descriptor;
  }
  for (std::size_t k = 0; k < size.size(); ++k)
    out.patch_refinement[k].descriptor = sum[k] / double(size[k]);
  return out;
}

/// The curvature segmentation of Section 2.6: region growing that joins the two ends p, q of a
/// mesh edge when |L(p, R_i) − L(q, R_i)| ≤ `epsilon` (L = length/R at scale `scale`); a patch is
/// a connected component of such edges, so values may drift along a patch by more than ε.
/// \ingroup PkgSmaBubbles
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param classification the output of `classify_vertices()` on `tm` (same `vertex_index_map`)
/// \param scale the index of the radius in `classification.radii`
/// \param epsilon the largest difference of L across a joined edge, ≥ 0
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
///
/// \returns the patches
/// \throws Invalid_input (`bad_parameter`) when `scale` is out of range, `epsilon` is negative
///         or not finite, or the classification does not match the mesh
/// \note O(V + E).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Bubble_patches curvature_patches(const TriangleMesh& tm, const Bubble_classification& classification,
                                 std::size_t scale, double epsilon,
                                 const NamedParameters& np = parameters::default_values())
{
  internal::bubbles::check_scale(classification, scale, num_vertices(tm), "curvature_patches");
  if (!(epsilon >= 0) || !std::isfinite(epsilon))
    internal::throw_input_error(Error_kind::bad_parameter, "curvature_patches: epsilon ", epsilon,
                                " must be finite and non-negative");
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto L = [&](std::size_t v) { return classification.at(v, scale).length_ratio; };
  return internal::bubbles::finish(
      internal::bubbles::grow_patches(tm, vim,
                                      [&](std::size_t a, std::size_t b) { return std::abs(L(a) - L(b)) <= epsilon; }),
      [](std::size_t) { return 0; });
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_BLOWING_BUBBLES_H
