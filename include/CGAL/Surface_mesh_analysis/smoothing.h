// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_SMOOTHING_H
#define CGAL_SURFACE_MESH_ANALYSIS_SMOOTHING_H

/// \file smoothing.h
/// Smoothing of triangle meshes (Section 1.4 of the thesis): Laplacian smoothing with uniform
/// (1.6) or inverse-distance weights, Taubin's λ|μ filter, and the dual Laplacian smoothing (1.7)
/// M_smooth = N_VF f^(k)_{λ,μ}(L′) N_FV M, which smooths the barycentric dual (whose vertices have
/// at most three neighbours) and takes each vertex back as the barycenter of its dual face.
///
/// All three move the points of the mesh in place (their names say so: they smooth the mesh
/// given) and keep its connectivity. They work in double precision whatever the kernel and write
/// the result back through the `vertex_point_map`. Each iteration is a sparse matrix product with
/// O(n) non-zeros: linear cost per iteration. The weights are computed once from the input
/// geometry, so that k iterations apply the fixed linear filter f^(k)(L) of the thesis.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/duality/dual_laplacian_smoothing.h>
#include <CGAL/Surface_mesh_analysis/internal/duality/laplacian_smoothing.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <string>

namespace CGAL {
namespace Surface_mesh_analysis {

/// The weights w_i of a vertex's neighbours in the Laplacian (Section 1.4).
enum class Smoothing_weights {
  uniform,         ///< w_i = 1: the "constant weights" (1.6)
  inverse_distance ///< w_i = 1 / |x_v − x_{v_i}|: the "adaptive weights" of Taubin [Tau95b]
};

/// Parameters of the smoothing functions. The defaults are those of the thesis's experiments
/// (Figures 1.7 and 1.9): λ = 0.6, μ = −0.5640, k = 10. Note that these values give
/// 1/λ + 1/μ ≈ −0.106, not the +0.1 the thesis recommends for Taubin's filter: with them the
/// filter attenuates every frequency a little, and the thesis's figures were made so.
struct Smoothing_options
{
  double lambda = 0.6;   ///< λ ∈ (0, 1]: the shrinking step
  double mu = -0.5640;   ///< μ ∈ [−1, 0): the inflating step (Taubin and dual; ignored by Laplacian)
  unsigned iterations = 10; ///< k ∈ [1, 1000000]: number of λ (Laplacian) or λ|μ (Taubin, dual) pairs
  Smoothing_weights weights = Smoothing_weights::uniform; ///< neighbour weights
  /// true: border vertices keep their positions (the thesis updates "each internal vertex");
  /// false: they are smoothed too (primal: over their neighbours; dual: as the average of the
  /// smoothed barycenters of their faces).
  bool fix_border = true;
};

namespace internal {
namespace duality {

inline void check_smoothing_options(const Smoothing_options& o, bool uses_mu, const std::string& caller)
{
  if (!(o.lambda > 0 && o.lambda <= 1))
    throw_input_error(Error_kind::bad_parameter, caller, ": lambda = ", o.lambda,
                      " is out of range; it must be in (0, 1]");
  if (uses_mu && !(o.mu >= -1 && o.mu < 0))
    throw_input_error(Error_kind::bad_parameter, caller, ": mu = ", o.mu,
                      " is out of range; it must be in [-1, 0) (Taubin's inflating step)");
  if (o.iterations < 1 || o.iterations > 1000000)
    throw_input_error(Error_kind::bad_parameter, caller, ": iterations = ", o.iterations,
                      " is out of range; it must be in [1, 1000000]");
}

} // namespace duality
} // namespace internal

/// Laplacian smoothing (1.6) of `tm`, k times x_v ← (1 − λ) x_v + λ Σ w_i x_{v_i} / Σ w_i, i.e.
/// M ← f_λ(L)^k M. It shrinks the mesh (all non-zero frequencies are damped).
///
/// \ingroup PkgSmaDuality
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the mesh, smoothed in place
/// \param options λ, k, weights, border handling (μ is not used)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointWritable
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \pre `tm` is a non-empty manifold triangle mesh with finite coordinates (checked)
/// \throws Invalid_input `bad_parameter` when λ ∉ (0, 1] or k ∉ [1, 10⁶]; the kinds of
///         `check_surface_mesh()` for a bad mesh
/// \note O(k (n_V + n_E)) time, O(n_V + n_E) memory.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void laplacian_smoothing(TriangleMesh& tm, const Smoothing_options& options = Smoothing_options(),
                         const NamedParameters& np = parameters::default_values())
{
  internal::duality::check_smoothing_options(options, false, "laplacian_smoothing");
  internal::check_surface_mesh(tm, "laplacian_smoothing", Surface_requirements(), np);
  auto vpm = internal::writable_vertex_point_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  internal::duality::primal_smoothing(tm, vpm, vim, options.lambda, 0.0, options.iterations,
                                      options.weights == Smoothing_weights::inverse_distance,
                                      options.fix_border);
}

/// Taubin's λ|μ smoothing [Tau95b] of `tm`: M ← (f_λ(L) f_μ(L))^k M, the shrinking step λ
/// followed by the inflating step μ, k times.
///
/// \ingroup PkgSmaDuality
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the mesh, smoothed in place
/// \param options λ, μ, k, weights, border handling
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointWritable
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \pre `tm` is a non-empty manifold triangle mesh with finite coordinates (checked)
/// \throws Invalid_input `bad_parameter` when λ ∉ (0, 1], μ ∉ [−1, 0) or k ∉ [1, 10⁶]; the kinds
///         of `check_surface_mesh()` for a bad mesh
/// \note O(k (n_V + n_E)) time, O(n_V + n_E) memory.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void taubin_smoothing(TriangleMesh& tm, const Smoothing_options& options = Smoothing_options(),
                      const NamedParameters& np = parameters::default_values())
{
  internal::duality::check_smoothing_options(options, true, "taubin_smoothing");
  internal::check_surface_mesh(tm, "taubin_smoothing", Surface_requirements(), np);
  auto vpm = internal::writable_vertex_point_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  internal::duality::primal_smoothing(tm, vpm, vim, options.lambda, options.mu, options.iterations,
                                      options.weights == Smoothing_weights::inverse_distance,
                                      options.fix_border);
}

/// Dual Laplacian smoothing (1.7) of `tm` (Section 1.4.1 of the thesis): the barycenters
/// B = N_FV M are smoothed on the dual graph by Taubin's filter, B ← (f_λ(L′) f_μ(L′))^k B with
/// L′ = I − N_FF (N_FF over the at most three faces sharing an edge with each face, uniform or
/// inverse-distance weights), and each vertex becomes the average of the smoothed barycenters of
/// its faces, M ← N_VF B. It uses only the connectivity of `tm`, not the reconstruction of
/// Section 1.3.2 (smoothed barycenters violate (1.1)/(1.2)).
///
/// \ingroup PkgSmaDuality
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the mesh, smoothed in place
/// \param options λ, μ, k, weights, border handling (see `Smoothing_options::fix_border`)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointWritable
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \pre `tm` is a non-empty manifold triangle mesh with finite coordinates (checked)
/// \throws Invalid_input `bad_parameter` when λ ∉ (0, 1], μ ∉ [−1, 0) or k ∉ [1, 10⁶]; the kinds
///         of `check_surface_mesh()` for a bad mesh
/// \note O(k n_F + n_V) time and O(n_F + n_V) memory: every matrix has at most three non-zeros
///       per row (N_VF: the valence), so an iteration costs about what one of Taubin costs.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void dual_laplacian_smoothing(TriangleMesh& tm, const Smoothing_options& options = Smoothing_options(),
                              const NamedParameters& np = parameters::default_values())
{
  internal::duality::check_smoothing_options(options, true, "dual_laplacian_smoothing");
  internal::check_surface_mesh(tm, "dual_laplacian_smoothing", Surface_requirements(), np);
  auto vpm = internal::writable_vertex_point_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  internal::duality::dual_smoothing(tm, vpm, fim, vim, options.lambda, options.mu, options.iterations,
                                    options.weights == Smoothing_weights::inverse_distance,
                                    options.fix_border);
}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_SMOOTHING_H
