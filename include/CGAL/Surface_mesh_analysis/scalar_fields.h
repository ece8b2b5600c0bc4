// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_SCALAR_FIELDS_H
#define CGAL_SURFACE_MESH_ANALYSIS_SCALAR_FIELDS_H

/// \file scalar_fields.h
/// Scalar fields on triangle meshes for Reeb graphs (thesis Section 3.2.2) and their gradients
/// (Section 3.2.3). Every field is written into a writable vertex property map with `double`
/// values and is extended linearly over the triangles.
///
/// Invariances (what a user must know before comparing Reeb graphs):
/// - `height_field()` depends on a direction: invariant under translations (up to a constant) and
///   under rotations that fix the direction, not under general rotations;
/// - `pca_height_direction()` is computed from the normals, so the PCA height is invariant under
///   rotations and translations (the direction rotates with the mesh, up to its sign) and under
///   uniform scaling (up to a factor), not under non-uniform scaling;
/// - `distance_field()` from the barycenter: invariant under rigid motions, scaled by a scaling;
/// - geodesic fields (`geodesic_distance_field()`, `integral_geodesic_field()`) are intrinsic:
///   invariant under isometric bending; the integral geodesic field is normalised (thesis:
///   h_n = (h − min h)/max h) so it is also invariant under uniform scaling;
/// - `harmonic_field()` with given constraints: invariant under rigid motions and uniform scaling
///   (the cotangent weights are angle-based), not under general affine maps;
/// - `topological_distance_field()` depends on the connectivity only: invariant under any
///   deformation that keeps the mesh (the affine-invariance of Section 3.4).

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/point_array.h>
#include <CGAL/Surface_mesh_analysis/internal/property_map_checks.h>
#include <CGAL/Surface_mesh_analysis/internal/reeb/harmonic_field.h>
#include <CGAL/Surface_mesh_analysis/internal/compiled/sparse_solvers.h>
#include <CGAL/Surface_mesh_analysis/isocontours.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstddef>
#include <deque>
#include <limits>
#include <queue>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

namespace internal {
namespace reeb {

template <class TM, class NP>
std::array<double, 3> point_of(const TM& tm, typename boost::graph_traits<TM>::vertex_descriptor v,
                               const NP& np)
{
  return to_array(get(internal::vertex_point_map(tm, np), v));
}

template <class PointOrVector>
void check_finite_vector(const PointOrVector& d, const char* caller, const char* what)
{
  for (double c : to_array(d))
    if (!std::isfinite(c))
      internal::throw_input_error(Error_kind::bad_parameter, caller, ": the ", what,
                                  " has a non-finite coordinate");
}

// CGAL's heat method (intrinsic Delaunay) on the `vertex_point_map` and `geom_traits` of `np`.
template <class TriangleMesh, class NamedParameters>
using Heat_distances = CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<
    TriangleMesh, CGAL::Heat_method_3::Intrinsic_Delaunay,
    typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type, CGAL::Default,
    typename GetGeomTraits<TriangleMesh, NamedParameters>::type>;

} // namespace reeb
} // namespace internal

/// \name Fields defined in space
/// @{

/// Height along `direction`: f(v) = ⟨p(v), d⟩ (d need not be unit; it is used as given).
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexScalarMap a writable vertex property map with `double` values
/// \smaTParamNP
/// \param tm a manifold triangle mesh (not modified)
/// \param direction finite, non-zero, a `Vector_3` of the `geom_traits`
/// \param field writable vertex property map (double)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input: the kinds of `check_surface_mesh()`; `bad_parameter` for a zero or
///         non-finite direction. O(n).
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
void height_field(const TriangleMesh& tm,
                  const typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Vector_3& direction,
                  VertexScalarMap field, const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::writes_double<VertexScalarMap>,
                "height_field: the field must be a writable vertex property map with double values");
  internal::check_surface_mesh(tm, "height_field", Surface_requirements(), np);
  internal::reeb::check_finite_vector(direction, "height_field", "direction");
  const std::array<double, 3> d = internal::to_array(direction);
  if (d[0] == 0 && d[1] == 0 && d[2] == 0)
    internal::throw_input_error(Error_kind::bad_parameter, "height_field: the direction is zero");
  for (auto v : vertices(tm)) {
    const auto p = internal::reeb::point_of(tm, v, np);
    put(field, v, p[0] * d[0] + p[1] * d[1] + p[2] * d[2]);
  }
}

/// The best view direction of Section 3.2.2 and the spectrum it comes from.
struct Pca_direction
{
  /// Unit direction w minimising the mean face degeneracy d̂(v) = 1 − mean ⟨n_i, v⟩² (the
  /// eigenvector of the largest eigenvalue of A); its sign makes its largest |coordinate|
  /// positive.
  std::array<double, 3> direction{{0, 0, 1}};
  /// Eigenvalues 0 ≤ λ1 ≤ λ2 ≤ λ3 of A = Σ w_i n_i n_iᵀ / Σ w_i (trace 1).
  std::array<double, 3> eigenvalues{{0, 0, 0}};
  /// d̂(w) = 1 − λ3, the degeneracy of the chosen direction.
  double degeneracy = 0;
};

/// PCA of the unit face normals (Section 3.2.2): the eigenvector of the largest eigenvalue of
/// A = (1/n_F) Σ n_i n_iᵀ, or of its weighted variant A = Σ w_i n_i n_iᵀ / Σ w_i with the face
/// areas as weights when `area_weighted` is true. Degenerate faces (no normal) are skipped.
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm a manifold triangle mesh (not modified)
/// \param area_weighted whether the normals are weighted by the face areas
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the direction and the spectrum
/// \throws Invalid_input: the kinds of `check_surface_mesh()`; `degenerate_face` when every
///         face is degenerate. O(n).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Pca_direction pca_height_direction(const TriangleMesh& tm, bool area_weighted = false,
                                   const NamedParameters& np = parameters::default_values())
{
  internal::check_surface_mesh(tm, "pca_height_direction", Surface_requirements(), np);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  double total = 0;
  for (auto f : faces(tm)) {
    auto h = halfedge(f, tm);
    const auto a = internal::reeb::point_of(tm, source(h, tm), np);
    const auto b = internal::reeb::point_of(tm, target(h, tm), np);
    const auto c = internal::reeb::point_of(tm, target(next(h, tm), tm), np);
    const Eigen::Vector3d u(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    const Eigen::Vector3d w(c[0] - a[0], c[1] - a[1], c[2] - a[2]);
    const Eigen::Vector3d n = u.cross(w);
    const double len = n.norm();
    if (!(len > 0))
      continue;
    const double weight = area_weighted ? len / 2 : 1.0;
    const Eigen::Vector3d unit = n / len;
    A += weight * unit * unit.transpose();
    total += weight;
  }
  if (!(total > 0))
    internal::throw_input_error(Error_kind::degenerate_face,
                                "pca_height_direction: every face is degenerate (no normal)");
  A /= total;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(A);
  Pca_direction result;
  Eigen::Vector3d w = eigen.eigenvectors().col(2);
  Eigen::Index largest = 0;
  w.cwiseAbs().maxCoeff(&largest);
  if (w[largest] < 0)
    w = -w;
  result.direction = {w[0], w[1], w[2]};
  for (int i = 0; i < 3; ++i)
    result.eigenvalues[std::size_t(i)] = eigen.eigenvalues()[i];
  result.degeneracy = 1 - eigen.eigenvalues()[2];
  return result;
}

/// Height along the PCA direction of `pca_height_direction()`; returns that direction.
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexScalarMap a writable vertex property map with `double` values
/// \smaTParamNP
/// \param tm a manifold triangle mesh (not modified)
/// \param field writable vertex property map (double)
/// \param area_weighted as for `pca_height_direction()`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the direction, as `pca_height_direction()`
/// \throws as `pca_height_direction()`. O(n).
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
Pca_direction pca_height_field(const TriangleMesh& tm, VertexScalarMap field,
                               bool area_weighted = false,
                               const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::writes_double<VertexScalarMap>,
                "pca_height_field: the field must be a writable vertex property map with double values");
  using Vector_3 = typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Vector_3;
  const Pca_direction d = pca_height_direction(tm, area_weighted, np);
  height_field(tm, Vector_3(d.direction[0], d.direction[1], d.direction[2]), field, np);
  return d;
}

/// The barycenter of the vertices (the mean of their points; "due to its linear dependence on
/// all the vertices, stable to small perturbations", Section 3.2.2), computed in doubles.
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm a manifold triangle mesh (not modified)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns a `Point_3` of the `geom_traits`
/// \throws the kinds of `check_surface_mesh()`. O(n).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Point_3
vertex_barycenter(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  internal::check_surface_mesh(tm, "vertex_barycenter", Surface_requirements(), np);
  std::array<double, 3> c{{0, 0, 0}};
  std::size_t n = 0;
  for (auto v : vertices(tm)) {
    const auto p = internal::reeb::point_of(tm, v, np);
    for (int i = 0; i < 3; ++i)
      c[std::size_t(i)] += p[std::size_t(i)];
    ++n;
  }
  for (double& x : c)
    x /= double(n);
  return typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Point_3(c[0], c[1], c[2]);
}

/// Euclidean distance from `center`: f(v) = ‖p(v) − c‖, computed in doubles.
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexScalarMap a writable vertex property map with `double` values
/// \smaTParamNP
/// \param tm a manifold triangle mesh (not modified)
/// \param center a finite `Point_3` of the `geom_traits`
/// \param field writable vertex property map (double)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \throws the kinds of `check_surface_mesh()`; `bad_parameter` for a non-finite center. O(n).
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
void distance_field(const TriangleMesh& tm,
                    const typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Point_3& center,
                    VertexScalarMap field, const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::writes_double<VertexScalarMap>,
                "distance_field: the field must be a writable vertex property map with double values");
  internal::check_surface_mesh(tm, "distance_field", Surface_requirements(), np);
  internal::reeb::check_finite_vector(center, "distance_field", "center");
  const std::array<double, 3> c = internal::to_array(center);
  for (auto v : vertices(tm)) {
    const auto p = internal::reeb::point_of(tm, v, np);
    const double dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
    put(field, v, std::sqrt(dx * dx + dy * dy + dz * dz));
  }
}

/// @}

/// \name Geodesic fields
/// @{

/// How `geodesic_distance_field()` computes distances.
enum class Geodesic_method {
  heat,  ///< CGAL's Heat_method_3 on an intrinsic Delaunay triangulation (approximate, fast)
  exact  ///< CGAL's Surface_mesh_shortest_path (exact polyhedral geodesics, slower)
};

/// Geodesic distance from the set `sources`, by CGAL's `Heat_method_3` (intrinsic Delaunay mode)
/// or its exact `Surface_mesh_shortest_path`. Negative heat estimates (a rounding artefact near
/// the sources) are clamped to 0.
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh `CGAL::Surface_mesh` or a model of the concepts both CGAL packages need
/// \tparam VertexScalarMap a writable vertex property map with `double` values
/// \smaTParamNP
/// \param tm a connected manifold triangle mesh (not modified)
/// \param sources the source vertices, at least one
/// \param field writable vertex property map (double)
/// \param method heat (approximate) or exact
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamHalfedgeIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \pre the mesh is connected
/// \pre every source is a vertex of `tm`
/// \throws Invalid_input: the kinds of `check_surface_mesh()`, `wrong_topology` when the mesh is
///         not connected, `bad_parameter` when `sources` is empty.
/// \note heat: one sparse factorisation and two solves; exact: O(n² log n) worst case.
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
void geodesic_distance_field(
    const TriangleMesh& tm,
    const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& sources,
    VertexScalarMap field, Geodesic_method method = Geodesic_method::heat,
    const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::writes_double<VertexScalarMap>,
                "geodesic_distance_field: the field must be a writable vertex property map with double values");
  Surface_requirements req;
  req.require_connected = true;
  internal::check_surface_mesh(tm, "geodesic_distance_field", req, np);
  if (sources.empty())
    internal::throw_input_error(Error_kind::bad_parameter,
                                "geodesic_distance_field: the set of sources is empty");
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using VPM = typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type;
  const VPM vpm = internal::vertex_point_map(tm, np);
  if (method == Geodesic_method::heat) {
    internal::reeb::Heat_distances<TriangleMesh, NamedParameters> heat(tm, vpm);
    for (auto s : sources)
      heat.add_source(s);
    auto distances = get(CGAL::dynamic_vertex_property_t<double>(), tm);
    heat.estimate_geodesic_distances(distances);
    for (auto v : vertices(tm))
      put(field, v, (std::max)(0.0, double(get(distances, v))));
    for (auto s : sources)
      put(field, s, 0.0);
  } else {
    const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
    const auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
    const auto fim = CGAL::get_initialized_face_index_map(tm, np);
    using Traits = CGAL::Surface_mesh_shortest_path_traits<GT, TriangleMesh>;
    CGAL::Surface_mesh_shortest_path<Traits, std::decay_t<decltype(vim)>, std::decay_t<decltype(him)>,
                                     std::decay_t<decltype(fim)>, VPM>
        paths(tm, vim, him, fim, vpm);
    for (auto s : sources)
      paths.add_source_point(s);
    paths.build_sequence_tree();
    for (auto v : vertices(tm))
      put(field, v, (std::max)(0.0, CGAL::to_double(paths.shortest_distance_to_source_points(v).first)));
  }
}

/// The normalised integral geodesic distance of Section 3.2.2 (after [HSKK01]):
/// h(x) = Σ_k a_k g(x, s_k) over `base_samples` base vertices s_k spread by farthest-point
/// sampling (each heat solve reuses one factorisation), a_k the area of the vertices nearest to
/// s_k (a discrete ∫_M g(x, p) dp), then h_n = (h − min h) / max h as in the thesis.
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexScalarMap a writable vertex property map with `double` values
/// \smaTParamNP
/// \param tm a connected manifold triangle mesh (not modified)
/// \param base_samples b ≥ 1 (the thesis: "in practice, b is less than 150")
/// \param field writable vertex property map (double)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \pre the mesh is connected
/// \throws Invalid_input: as `geodesic_distance_field()`; `bad_parameter` when b < 1.
/// \note O(b) heat solves after one factorisation.
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
void integral_geodesic_field(const TriangleMesh& tm, int base_samples, VertexScalarMap field,
                             const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::writes_double<VertexScalarMap>,
                "integral_geodesic_field: the field must be a writable vertex property map with double values");
  Surface_requirements req;
  req.require_connected = true;
  internal::check_surface_mesh(tm, "integral_geodesic_field", req, np);
  if (base_samples < 1)
    internal::throw_input_error(Error_kind::bad_parameter, "integral_geodesic_field: ",
                                base_samples, " base samples; at least 1 is needed");
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const std::size_t n = num_vertices(tm);
  // vertex areas (a third of the incident triangles)
  std::vector<double> area(n, 0.0);
  std::vector<vertex_descriptor> by_index(n);
  for (auto v : vertices(tm))
    by_index[get(vim, v)] = v;
  for (auto f : faces(tm)) {
    auto h = halfedge(f, tm);
    const auto a = internal::reeb::point_of(tm, source(h, tm), np);
    const auto b = internal::reeb::point_of(tm, target(h, tm), np);
    const auto c = internal::reeb::point_of(tm, target(next(h, tm), tm), np);
    const Eigen::Vector3d u(b[0] - a[0], b[1] - a[1], b[2] - a[2]), w(c[0] - a[0], c[1] - a[1], c[2] - a[2]);
    const double third = u.cross(w).norm() / 6;
    for (auto hv : CGAL::halfedges_around_face(h, tm))
      area[get(vim, target(hv, tm))] += third;
  }
  internal::reeb::Heat_distances<TriangleMesh, NamedParameters> heat(tm, internal::vertex_point_map(tm, np));
  auto distances = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> owner(n, 0);
  std::vector<std::vector<double>> sample_distances;
  vertex_descriptor s = *vertices(tm).begin();
  const std::size_t b = (std::min)(std::size_t(base_samples), n);
  for (std::size_t k = 0; k < b; ++k) {
    heat.clear_sources();
    heat.add_source(s);
    heat.estimate_geodesic_distances(distances);
    std::vector<double> d(n);
    for (auto v : vertices(tm)) {
      const std::size_t i = get(vim, v);
      d[i] = (std::max)(0.0, double(get(distances, v)));
      if (d[i] < nearest[i]) {
        nearest[i] = d[i];
        owner[i] = k;
      }
    }
    sample_distances.push_back(std::move(d));
    // next sample: the vertex farthest from the samples so far
    std::size_t far = 0;
    for (std::size_t i = 1; i < n; ++i)
      if (nearest[i] > nearest[far])
        far = i;
    s = by_index[far];
  }
  std::vector<double> weight(b, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    weight[owner[i]] += area[i];
  std::vector<double> h(n, 0.0);
  for (std::size_t k = 0; k < b; ++k)
    for (std::size_t i = 0; i < n; ++i)
      h[i] += weight[k] * sample_distances[k][i];
  const double lo = *std::min_element(h.begin(), h.end());
  const double hi = *std::max_element(h.begin(), h.end());
  for (auto v : vertices(tm))
    put(field, v, hi > 0 ? (h[get(vim, v)] - lo) / hi : 0.0);
}

/// @}

/// \name Fields defined by the connectivity
/// @{

/// Topological distance (ring index) from `seeds`: the minimum number of edges from a vertex to
/// a seed (Section 3.3, the function f of Proposition 8). Vertices that no seed reaches get −1.
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexScalarMap a writable vertex property map with `double` values
/// \smaTParamNP
/// \param tm a manifold triangle mesh (not modified)
/// \param seeds the seed vertices, at least one
/// \param field writable vertex property map (double)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \pre every seed is a vertex of `tm`
/// \throws Invalid_input: the kinds of `check_surface_mesh()`; `bad_parameter` when `seeds` is
///         empty. O(n) (breadth-first search).
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
void topological_distance_field(
    const TriangleMesh& tm,
    const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& seeds,
    VertexScalarMap field, const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::writes_double<VertexScalarMap>,
                "topological_distance_field: the field must be a writable vertex property map with double values");
  internal::check_surface_mesh(tm, "topological_distance_field", Surface_requirements(), np);
  if (seeds.empty())
    internal::throw_input_error(Error_kind::bad_parameter,
                                "topological_distance_field: the set of seeds is empty");
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  std::vector<long> ring(num_vertices(tm), -1);
  std::deque<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> queue;
  for (auto s : seeds)
    if (ring[get(vim, s)] < 0) {
      ring[get(vim, s)] = 0;
      queue.push_back(s);
    }
  while (!queue.empty()) {
    auto v = queue.front();
    queue.pop_front();
    for (auto w : CGAL::vertices_around_target(v, tm))
      if (ring[get(vim, w)] < 0) {
        ring[get(vim, w)] = ring[get(vim, v)] + 1;
        queue.push_back(w);
      }
  }
  for (auto v : vertices(tm))
    put(field, v, double(ring[get(vim, v)]));
}

/// A Dirichlet constraint of a harmonic field: the field is `value` at `vertex`.
template <class TriangleMesh>
struct Harmonic_constraint
{
  typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex; ///< constrained vertex
  double value = 0;                                                      ///< its value
};

/// Harmonic field with Dirichlet constraints (Section 3.2.2, system (3.2)): Δf = 0 with the
/// cotangent weights w_ij = cot α_ij + cot β_ij at every free vertex, f = value at each
/// constraint; solved by a sparse Cholesky factorisation (Eigen `SimplicialLDLT`), or, from
/// 25000 free vertices on, by conjugate gradients preconditioned by algebraic multigrid to a
/// relative residual of 1e-13 (falling back to the factorisation if that is not reached). With one
/// minimum and one maximum constraint, f has no other local extremum (discrete maximum
/// principle, exact for non-obtuse meshes).
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexScalarMap a writable vertex property map with `double` values
/// \smaTParamNP
/// \param tm a manifold triangle mesh (not modified)
/// \param constraints the Dirichlet constraints, at least one per connected component
/// \param field writable vertex property map (double)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \pre every connected component holds at least one constraint
/// \pre every constrained vertex is a vertex of `tm`
/// \throws Invalid_input: the kinds of `check_surface_mesh()`; `bad_parameter` when the
///         constraints are empty, a value is not finite, a vertex is constrained twice to
///         different values (contradictory), or a component has no constraint.
/// \note one sparse factorisation, O(n^1.5) typical, below 25000 free vertices; about O(n) above.
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
void harmonic_field(const TriangleMesh& tm,
                    const std::vector<Harmonic_constraint<TriangleMesh>>& constraints,
                    VertexScalarMap field, const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::writes_double<VertexScalarMap>,
                "harmonic_field: the field must be a writable vertex property map with double values");
  const char* caller = "harmonic_field";
  internal::check_surface_mesh(tm, caller, Surface_requirements(), np);
  if (constraints.empty())
    internal::throw_input_error(Error_kind::bad_parameter, caller,
                                ": no constraint; a harmonic field needs at least one per component");
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const std::size_t n = num_vertices(tm);
  std::vector<bool> fixed(n, false);
  std::vector<double> values(n, 0.0);
  for (const auto& c : constraints) {
    const std::size_t i = get(vim, c.vertex);
    if (!std::isfinite(c.value))
      internal::throw_input_error(Error_kind::bad_parameter, caller, ": the constraint at vertex ",
                                  i, " is ", c.value, "; a finite value is needed");
    if (fixed[i] && values[i] != c.value)
      internal::throw_input_error(Error_kind::bad_parameter, caller, ": vertex ", i,
                                  " is constrained to both ", values[i], " and ", c.value);
    fixed[i] = true;
    values[i] = c.value;
  }
  // every component needs a constraint, or the system is singular
  std::vector<std::size_t> component(num_faces(tm));
  const std::size_t components = internal::label_face_components(tm, fim, component);
  std::vector<bool> constrained(components, false);
  for (auto f : faces(tm))
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      if (fixed[get(vim, target(h, tm))])
        constrained[component[get(fim, f)]] = true;
  for (std::size_t k = 0; k < components; ++k)
    if (!constrained[k])
      internal::throw_input_error(Error_kind::bad_parameter, caller, ": connected component ", k,
                                  " has no constraint; the harmonic field is not defined there");
  std::vector<std::array<std::size_t, 3>> triangles;
  for (auto f : faces(tm)) {
    auto h = halfedge(f, tm);
    triangles.push_back({get(vim, source(h, tm)), get(vim, target(h, tm)),
                         get(vim, target(next(h, tm), tm))});
  }
  std::vector<std::array<double, 3>> points(n);
  for (auto v : vertices(tm))
    points[get(vim, v)] = internal::reeb::point_of(tm, v, np);
  if (!internal::compiled::solve_cotangent_dirichlet(triangles, points, fixed, values))
    internal::throw_input_error(Error_kind::bad_parameter, caller,
                                ": the Laplace system could not be factored (degenerate geometry)");
  for (auto v : vertices(tm))
    put(field, v, values[get(vim, v)]);
}

/// Harmonic field with its minimum (0) and maximum (1) at two far-apart vertices chosen
/// automatically: a double sweep of Dijkstra's algorithm on the edge graph (the vertex farthest
/// from an arbitrary vertex, then the vertex farthest from it). Returns the two vertices.
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexScalarMap a writable vertex property map with `double` values
/// \smaTParamNP
/// \param tm a connected manifold triangle mesh (not modified)
/// \param field writable vertex property map (double)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the vertices of the minimum and of the maximum
/// \pre the mesh is connected
/// \throws as `harmonic_field()`; `wrong_topology` when the mesh is not connected.
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
std::pair<typename boost::graph_traits<TriangleMesh>::vertex_descriptor,
          typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
harmonic_field_between_far_vertices(const TriangleMesh& tm, VertexScalarMap field,
                                    const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::writes_double<VertexScalarMap>,
                "harmonic_field_between_far_vertices: the field must be a writable vertex property map with double values");
  Surface_requirements req;
  req.require_connected = true;
  internal::check_surface_mesh(tm, "harmonic_field_between_far_vertices", req, np);
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const std::size_t n = num_vertices(tm);
  std::vector<vertex_descriptor> by_index(n);
  for (auto v : vertices(tm))
    by_index[get(vim, v)] = v;
  const auto farthest = [&](vertex_descriptor s) {
    std::vector<double> d(n, std::numeric_limits<double>::infinity());
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    d[get(vim, s)] = 0;
    queue.push({0.0, get(vim, s)});
    while (!queue.empty()) {
      auto [dv, i] = queue.top();
      queue.pop();
      if (dv > d[i])
        continue;
      const auto p = internal::reeb::point_of(tm, by_index[i], np);
      for (auto w : CGAL::vertices_around_target(by_index[i], tm)) {
        const auto q = internal::reeb::point_of(tm, w, np);
        const double len = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]); // no underflow at 1e-300
        const std::size_t j = get(vim, w);
        if (dv + len < d[j]) {
          d[j] = dv + len;
          queue.push({d[j], j});
        }
      }
    }
    std::size_t best = get(vim, s);
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(d[i]) && d[i] > d[best])
        best = i;
    return by_index[best];
  };
  const vertex_descriptor a = farthest(*vertices(tm).begin());
  const vertex_descriptor b = farthest(a);
  std::vector<Harmonic_constraint<TriangleMesh>> constraints{{b, 0.0}, {a, 1.0}};
  harmonic_field(tm, constraints, field, np);
  return {b, a};
}

/// @}

/// \name Vector fields of a scalar field (Section 3.2.3)
/// @{

/// Per-face gradient g1 = ∇f of the linear interpolation of `field`, and its counter-clockwise
/// rotation by π/2 in the face plane g2 = n × ∇f (the tangent field). Solves the thesis's
/// 3 × 3 system [x_j − x_i; x_k − x_j; n] g1 = [f_j − f_i; f_k − f_j; 0] in closed form
/// (g1 = Σ f_i (n × e_i) / 2A, e_i the edge opposite vertex i). A degenerate face gets 0.
/// \ingroup PkgSmaFieldsReeb
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexScalarMap a readable vertex property map with `double` values
/// \tparam FaceVectorMap writable face property map whose value type is constructible from three
///         doubles (for example the kernel's `Vector_3`)
/// \smaTParamNP
/// \param tm a manifold triangle mesh (not modified)
/// \param field the scalar field, finite
/// \param gradient the output gradient ∇f per face
/// \param rotated the output rotated gradient n × ∇f per face
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \throws the kinds of `check_surface_mesh()` and of `check_scalar_field()`. O(n).
template <class TriangleMesh, class VertexScalarMap, class FaceVectorMap,
          class NamedParameters = parameters::Default_named_parameters>
void face_gradients(const TriangleMesh& tm, const VertexScalarMap& field, FaceVectorMap gradient,
                    FaceVectorMap rotated, const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::reads_double<VertexScalarMap>,
                "face_gradients: the field must be a readable vertex property map with double values");
  static_assert(std::is_constructible<internal::map_value_t<FaceVectorMap>, double, double, double>::value,
                "face_gradients: the gradient maps must be writable face property maps whose value type is "
                "constructible from three doubles (the kernel's Vector_3)");
  internal::check_surface_mesh(tm, "face_gradients", Surface_requirements(), np);
  internal::check_scalar_field(tm, field, "face_gradients", np);
  using Vector = typename boost::property_traits<FaceVectorMap>::value_type;
  for (auto f : faces(tm)) {
    auto h = halfedge(f, tm);
    const typename boost::graph_traits<TriangleMesh>::vertex_descriptor vs[3] = {
        source(h, tm), target(h, tm), target(next(h, tm), tm)};
    Eigen::Vector3d x[3];
    double fv[3];
    for (int i = 0; i < 3; ++i) {
      const auto p = internal::reeb::point_of(tm, vs[i], np);
      x[i] = Eigen::Vector3d(p[0], p[1], p[2]);
      fv[i] = get(field, vs[i]);
    }
    const Eigen::Vector3d N = (x[1] - x[0]).cross(x[2] - x[0]);
    const double twice_area = N.norm();
    Eigen::Vector3d g = Eigen::Vector3d::Zero(), r = Eigen::Vector3d::Zero();
    if (twice_area > 0) {
      const Eigen::Vector3d n = N / twice_area;
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d e = x[(i + 2) % 3] - x[(i + 1) % 3]; // edge opposite i, ccw
        g += fv[i] * n.cross(e);
      }
      g /= twice_area;
      r = n.cross(g);
    }
    put(gradient, f, Vector(g[0], g[1], g[2]));
    put(rotated, f, Vector(r[0], r[1], r[2]));
  }
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_SCALAR_FIELDS_H
