// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_PLUMBER_H
#define CGAL_SURFACE_MESH_ANALYSIS_PLUMBER_H

/// \file plumber.h
/// Plumber (thesis, Sections 2.7–2.8): tubular features (tubes ending in caps, handles) found by
/// rolling spheres of increasing radii, and the remaining bodies.
///
/// For each radius R of R_1 < … < R_n (fine to coarse), `plumber_segmentation()`:
/// 1. classifies the vertices at R − ε, R and R + ε with the exact sphere–mesh intersection of
///    `sphere_intersection.h` (`classify_vertices()`, all 3n radii in one traversal per vertex,
///    on the whole mesh): a vertex is a *limb vertex* when γ(p, ·) has two or more components at
///    one of the three radii (non-strict mode) or at all three (strict mode);
/// 2. grows *limb regions*: a triangle whose three vertices are limb vertices and which is in no
///    tube yet is a seed, and neighbouring such triangles (across edges) are added;
/// 3. keeps a region with two or more boundary loops and takes its two longest, L and R; a region
///    with one boundary loop is not around a tube and is discarded (Figure 2.26); a region
///    without boundary (a whole closed component is limb, as on a thin torus) is replaced by the
///    band U(p, R) around its vertex p of smallest position (lexicographic), whose two sphere
///    curves bound it (an extension: the thesis does not say);
/// 4. builds the *medial loop* by two-front propagation: breadth-first searches from L and from
///    R over the region's edges give each vertex its edge-path distances d_L, d_R (numbers of
///    edges: integers, so the comparison is exact); a vertex with d_L ≤ d_R is on L's side; the
///    *medial edges* join the two sides, and the medial loop is the polyline through their
///    midpoints (the thesis's construction). The mesh is not modified: the loop is its
///    barycenter (of the polyline, by length), its mean radius and the faces holding it;
/// 5. traces the *medial sphere* S(b, R), b the medial loop's barycenter, on the faces in no tube
///    yet; unless it cuts them in exactly two curves, the candidate is discarded; otherwise its
///    region U(b, R) starts a tube, and the tube grows from each of the two curves: the sphere
///    rolls to the barycenter of the last loop. Each sphere is traced twice from the same start
///    faces: on the faces in no tube ("new loops": the backward loop, on marked faces, is not
///    seen) and on the faces in no other tube (the "section", backward loop included). Then
///    - a new loop longer than the limit (non-strict: `Plumber_options::growth_factor` × the
///      last loop; strict: `Plumber_options::strict_factor` × the mean of the medial sphere's
///      two loops) stops the growth, the sphere's faces left unmarked;
///    - two or more closed new loops: a bifurcation, the growth stops, the faces left unmarked;
///    - no new loop: the ball contains what is left on this side: a *cap* (a segment of its own)
///      when the section has one curve (the backward loop), otherwise (the tube met itself, as a
///      torus does) the faces are marked as tube and it stops;
///    - a section of fewer than two curves: the sphere is not around a tube any more (it has
///      rolled onto a body): the growth stops, the faces left unmarked (the thesis's condition
///      "the intersection generates two loops");
///    - new loops ending on marked faces or on the mesh border: the faces are marked; when the
///      section is two closed curves (the tube closing on itself) it goes on, otherwise (another
///      tube, the border) it stops;
///    - one closed new loop: the faces are marked, the loop's barycenter is a new skeleton node.
///    Every step marks at least one new face or stops, so the growth ends (also guarded by the
///    number of faces).
/// After the coarsest radius, the *bodies* are the connected components (through edges) of the
/// faces in no tube or cap.
///
/// **Exactness.** Every inside / crossing decision is an exact predicate of the tracer (see
/// `sphere_intersection.h`); the face subsets are updated in place in the tracer's flat copy of
/// the mesh, which is never modified otherwise (nor is `tm`). Loop lengths and
/// barycenters are doubles: they choose between loops (the two longest, the length limits) and
/// place the next sphere, never decide an inside test.
///
/// **Meshes with boundary** are accepted: a sphere curve ending on the mesh border is a
/// component of γ in the classification (as in the tracer), and a tube whose sphere reaches the
/// border ends there (no cap).

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>
#include <CGAL/Surface_mesh_analysis/internal/plumber/tube_growth.h>
#include <CGAL/Surface_mesh_analysis/progress.h>
#include <CGAL/Surface_mesh_analysis/sphere_intersection.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// What a segment of a Plumber segmentation is.
enum class Plumber_segment_kind {
  tube, ///< a tubular part swept by a sphere of one radius (a limb, a handle, a tunnel)
  cap,  ///< the end of a tube that terminates in a tip: the sphere found no further loop
  body  ///< a connected component of the faces that are neither tubes nor caps
};

/// One segment of a Plumber segmentation.
/// \tparam GeomTraits the kernel of the points
template <class GeomTraits>
struct Plumber_segment
{
  /// "No index" for `scale` of a body and `tube` of a segment that is not a cap.
  static constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();
  /// Tube, cap or body.
  Plumber_segment_kind kind = Plumber_segment_kind::body;
  /// For a tube or a cap: the index in `Plumber_result::radii` of the scale it was found at;
  /// `npos` for a body.
  std::size_t scale = npos;
  /// For a tube or a cap: `Plumber_result::radii[scale]`; 0 for a body.
  double radius = 0;
  /// For a cap: the segment index of the tube it ends; `npos` otherwise.
  std::size_t tube = npos;
  /// For a tube: its skeleton, the barycenters of its loops in order from one end to the other;
  /// for a cap: from the barycenter of its basis loop to its farthest vertex; empty for a body.
  std::vector<typename GeomTraits::Point_3> skeleton;
  /// The radius of each skeleton node: the mean distance from the loop's points to its
  /// barycenter (0 at a cap's tip).
  std::vector<double> skeleton_radius;
  /// The face indices (the `face_index_map`'s) of the segment, increasing.
  std::vector<std::size_t> faces;
};

/// A Plumber segmentation: every face in exactly one segment.
/// \tparam GeomTraits the kernel of the points
template <class GeomTraits>
struct Plumber_result
{
  /// The radii R_1 < … < R_n, fine to coarse, as given.
  std::vector<double> radii;
  /// The segment of each face index, in [0, `segments.size()`).
  std::vector<std::size_t> face_segment;
  /// The segments; tubes and caps first in the order they were found, then bodies.
  std::vector<Plumber_segment<GeomTraits>> segments;
};

/// Options of `plumber_segmentation()` that do not fit CGAL's named parameters.
struct Plumber_options
{
  /// Strict mode (thesis, "Strict/non strict mode"): a vertex is a limb vertex when γ has two or
  /// more components at all three radii R − ε, R, R + ε (instead of at one of them), and a new
  /// loop is accepted when its length is at most `strict_factor` times the mean length of the
  /// medial sphere's two loops (instead of `growth_factor` times the previous loop's).
  bool strict = false;
  /// ε of the three radii R − ε, R, R + ε; 0 chooses it: a tenth of the shortest edge, lowered to
  /// half the smallest gap between two radii and half R_1 when those are smaller. A given ε must
  /// be finite, non-negative, smaller than R_1 and smaller than every gap R_{i+1} − R_i.
  double epsilon = 0;
  /// Non-strict mode: a loop is accepted when its length is at most this times the previous
  /// loop's (the thesis: twice). Finite, at least 1.
  double growth_factor = 2;
  /// Strict mode: a loop is accepted when its length is at most this times the mean length of
  /// the medial sphere's two loops. Finite, at least 1.
  double strict_factor = 1.2;
};

namespace internal {
namespace plumber {

// The ε of `Plumber_options::epsilon` (see there), checked against the radii.
template <class TriangleMesh, class NamedParameters>
double resolve_epsilon(const TriangleMesh& tm, const std::vector<double>& radii, const Plumber_options& options,
                       const NamedParameters& np)
{
  double gap = radii.front();
  for (std::size_t i = 1; i < radii.size(); ++i)
    gap = (std::min)(gap, radii[i] - radii[i - 1]);
  if (!std::isfinite(options.epsilon) || options.epsilon < 0)
    throw_input_error(Error_kind::bad_parameter, "plumber_segmentation: epsilon is ", options.epsilon,
                      "; it must be finite and non-negative (0: automatic)");
  if (options.epsilon == 0)
    return (std::min)(0.1 * edge_length_statistics(tm, np).min, 0.5 * gap);
  if (!(options.epsilon < radii.front()))
    throw_input_error(Error_kind::bad_parameter, "plumber_segmentation: epsilon ", options.epsilon,
                      " is not smaller than the smallest radius ", radii.front());
  for (std::size_t i = 1; i < radii.size(); ++i)
    if (!(options.epsilon < radii[i] - radii[i - 1]))
      throw_input_error(Error_kind::bad_parameter, "plumber_segmentation: epsilon ", options.epsilon,
                        " is not smaller than the gap ", radii[i] - radii[i - 1], " between radii ", i - 1,
                        " and ", i);
  return options.epsilon;
}

inline void check_factors(const Plumber_options& options)
{
  for (double f : {options.growth_factor, options.strict_factor})
    if (!std::isfinite(f) || !(f >= 1))
      throw_input_error(Error_kind::bad_parameter, "plumber_segmentation: growth_factor and strict_factor must be ",
                        "finite and at least 1 (", f, " given)");
}

// The radii R_i − ε, R_i, R_i + ε of all scales, sorted without repeats, and where each is.
struct Classification_radii
{
  std::vector<double> all;
  std::vector<std::array<std::size_t, 3>> of_scale; // indices in `all` of R − ε, R, R + ε
};

inline Classification_radii classification_radii(const std::vector<double>& radii, double epsilon)
{
  Classification_radii c;
  for (double r : radii)
    for (double d : {r - epsilon, r, r + epsilon})
      c.all.push_back(d);
  std::sort(c.all.begin(), c.all.end());
  c.all.erase(std::unique(c.all.begin(), c.all.end()), c.all.end());
  for (double r : radii) {
    std::array<std::size_t, 3> at;
    const double values[3] = {r - epsilon, r, r + epsilon};
    for (int k = 0; k < 3; ++k)
      at[k] = std::size_t(std::lower_bound(c.all.begin(), c.all.end(), values[k]) - c.all.begin());
    c.of_scale.push_back(at);
  }
  return c;
}

// The limb vertices of scale i (by vertex index).
inline std::vector<char> limb_vertices(const Bubble_classification& bc, const Classification_radii& c, std::size_t i,
                                       bool strict)
{
  std::vector<char> limb(bc.vertex_count, 0);
  for (std::size_t v = 0; v < bc.vertex_count; ++v) {
    int count = 0;
    for (std::size_t k : c.of_scale[i])
      count += bc.at(v, k).components >= 2 ? 1 : 0;
    limb[v] = strict ? count == 3 : count >= 1;
  }
  return limb;
}

/// What the benchmark measures besides the result: the time of each stage.
struct Timings
{
  double classification_ms = 0;
  Statistics stages;
};

template <class GT>
typename GT::Point_3 to_point(const Vec3& p)
{
  return typename GT::Point_3(p[0], p[1], p[2]);
}

template <class GT, class Grower>
Plumber_result<GT> to_result(const std::vector<double>& radii, Grower& grower)
{
  Plumber_result<GT> out;
  out.radii = radii;
  out.face_segment = grower.face_segment;
  for (const Raw_segment& raw : grower.segments) {
    Plumber_segment<GT> s;
    s.kind = static_cast<Plumber_segment_kind>(raw.kind);
    if (raw.kind != 2) {
      s.scale = raw.scale;
      s.radius = radii[raw.scale];
    }
    s.tube = raw.kind == 1 ? raw.tube : Plumber_segment<GT>::npos;
    for (const Node& n : raw.skeleton) {
      s.skeleton.push_back(to_point<GT>(n.center));
      s.skeleton_radius.push_back(n.radius);
    }
    out.segments.push_back(std::move(s));
  }
  for (std::size_t f = 0; f < out.face_segment.size(); ++f)
    out.segments[out.face_segment[f]].faces.push_back(f);
  return out;
}

template <class ConcurrencyTag, class TriangleMesh, class NamedParameters>
Plumber_result<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
plumber(const TriangleMesh& tm, const std::vector<double>& radii, const Plumber_options& options,
        const NamedParameters& np, Timings* timings)
{
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const char* caller = "plumber_segmentation";
  internal::check_surface_mesh(tm, caller, Surface_requirements(), np);
  bubbles::check_radii(radii, caller);
  check_factors(options);
  const double epsilon = resolve_epsilon(tm, radii, options, np);
  if (!bubbles::fits_flat_indices(num_vertices(tm), num_faces(tm)))
    throw_input_error(Error_kind::bad_parameter, caller, ": the mesh has ", num_vertices(tm), " vertices and ",
                      num_faces(tm), " faces; the sphere tracer indexes them in 32 bits");
  const Progress_callback callback = internal::progress_callback(np);
  using clock_type = std::chrono::steady_clock;
  const auto origin = clock_type::now();
  auto clock = [origin] { return std::chrono::duration<double, std::milli>(clock_type::now() - origin).count(); };

  // 1. Vertex classification at the 3n radii (90 % of the reported progress).
  const Classification_radii cr = classification_radii(radii, epsilon);
  const double t0 = clock();
  Bubble_classification bc;
  try {
    bc = classify_vertices<ConcurrencyTag>(tm, cr.all, Bubble_options(), np.callback(internal::rescaled(callback, 0, 0.9)));
  } catch (const Operation_cancelled&) {
    throw Operation_cancelled(caller);
  }
  if (timings)
    timings->classification_ms = clock() - t0;

  // 2. Tubes, fine to coarse, on the tracer's flat copy of the mesh.
  auto vpm = internal::vertex_point_map(tm, np);
  const GT gt = choose_parameter<GT>(get_parameter(np, internal_np::geom_traits));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  auto flat = std::make_shared<bubbles::Flat_mesh<typename GT::Point_3, face_descriptor>>(
      *bubbles::make_flat_mesh<typename GT::Point_3>(tm, vpm, vim, fim, std::vector<bool>()));
  Growth_settings settings{options.strict, options.growth_factor, options.strict_factor};
  Tube_grower<GT, face_descriptor, decltype(fim)> grower(flat, gt, fim, settings);
  for (std::size_t i = 0; i < radii.size(); ++i) {
    grower.run_scale(i, radii[i], limb_vertices(bc, cr, i, options.strict), clock);
    if (callback && !callback(0.9 + 0.1 * double(i + 1) / double(radii.size())))
      throw Operation_cancelled(caller);
  }
  grower.make_bodies();
  if (timings)
    timings->stages = grower.stats;
  return to_result<GT>(radii, grower);
}

} // namespace plumber
} // namespace internal

/// Segments `tm` into tubes, caps and bodies by Plumber (thesis, Section 2.8; see the file's
/// description for every step and rule).
///
/// \tparam ConcurrencyTag the vertex classification's (`CGAL::Sequential_tag`,
///         `CGAL::Parallel_tag` with TBB); the result is the same for every tag
/// \ingroup PkgSmaSegmentation
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \smaTParamNP
/// \param tm a manifold triangle mesh, closed or not, any number of components
/// \param radii the scales R_1 < … < R_n: finite, positive, strictly increasing (for example
///        `automatic_radii()`); a tube is found at the first scale whose sphere goes around it,
///        R > its diameter
/// \param options strict mode, ε, length limits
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
///     \cgalParamDescription{an index of the faces of `tm` in [0\, `num_faces(tm)`)\, also the face indices of the result}
///     \cgalParamType{a model of `ReadablePropertyMap` from `face_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{callback}
///     \cgalParamDescription{called with the fraction of the work done\, in [0\, 1]; returning `false` stops the computation\, which throws `Operation_cancelled`}
///     \cgalParamType{a `Progress_callback`\, i.e. `std::function<bool(double)>`}
///     \cgalParamDefault{none: no report\, no cancellation}
///     \cgalParamExtra{the classification of the vertices is the first 90 % of the work}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns every face in exactly one segment; tubes (with their caps after them) in the order
///          found, then bodies; a mesh without tube at any scale gives one body per component
/// \throws Invalid_input (`empty_mesh`, `not_triangle_mesh`, `non_finite_coordinates`,
///         `non_manifold_vertex`, `non_manifold_edge`, `isolated_vertex`) from
///         `check_surface_mesh()`; (`bad_parameter`) when `radii` is empty, not finite, not
///         positive or not strictly increasing, when a given ε is negative, not finite, not
///         smaller than R_1 or than a gap between radii, when a factor is below 1 or not finite,
///         or when the mesh has more than 2²⁹ vertices or faces
/// \throws Operation_cancelled when the callback returns `false`
/// \note The classification costs O(Σ_p F(p)), F(p) the faces inside the largest ball around p
///       (O(V²) at worst, as `classify_vertices()`); the rest is linear in the faces of each
///       sphere traced, each tube face being in O(1) spheres: the thesis's "predominant cost" is
///       the classification (see the documentation page for measurements).
template <class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh,
          class NamedParameters = parameters::Default_named_parameters>
Plumber_result<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
plumber_segmentation(const TriangleMesh& tm, const std::vector<double>& radii,
                     const Plumber_options& options = Plumber_options(),
                     const NamedParameters& np = parameters::default_values())
{
  return internal::plumber::plumber<ConcurrencyTag>(tm, radii, options, np, nullptr);
}

/// Writes the segment index of every face of a Plumber segmentation of `tm` into a face
/// property map (per-element results in property maps: \ref developer_calling).
///
/// \ingroup PkgSmaSegmentation
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam GeomTraits the kernel of the result
/// \tparam FaceSegmentMap a model of `WritablePropertyMap` with `face_descriptor` as key type and
///         `std::size_t` as value type
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param result the output of `plumber_segmentation()` on `tm` with the same `face_index_map`
/// \param face_segment receives the segment index of every face
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{the face index given to `plumber_segmentation()`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `face_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one\, otherwise one is built}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) when `result` has not one entry per face of `tm`
/// \note O(F).
template <class TriangleMesh, class GeomTraits, class FaceSegmentMap,
          class NamedParameters = parameters::Default_named_parameters>
void write_plumber_segments(const TriangleMesh& tm, const Plumber_result<GeomTraits>& result,
                            FaceSegmentMap face_segment, const NamedParameters& np = parameters::default_values())
{
  if (result.face_segment.size() != num_faces(tm))
    internal::throw_input_error(Error_kind::bad_parameter, "write_plumber_segments: the result has ",
                                result.face_segment.size(), " faces, the mesh ", num_faces(tm));
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  for (auto f : faces(tm))
    put(face_segment, f, result.face_segment[get(fim, f)]);
}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_PLUMBER_H
