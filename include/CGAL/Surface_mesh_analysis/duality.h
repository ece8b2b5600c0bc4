// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_DUALITY_H
#define CGAL_SURFACE_MESH_ANALYSIS_DUALITY_H

/// \file duality.h
/// Triangle mesh duality (Chapter 1 of the thesis, Sections 1.2-1.3): the barycentric dual mesh,
/// the 1-ring identities of Proposition 3, the linear reconstruction of a triangle mesh from its
/// dual (exact with an exact constructions kernel), and the least-squares reconstruction (1.5)
/// as its baseline. Smoothing through the dual is in `smoothing.h`.
///
/// Conventions. Element indices are those of the `vertex_index_map` / `face_index_map` of the
/// named parameters (for `CGAL::Surface_mesh`, the element's index). Geometry is computed in the
/// number type of the `geom_traits` (default: the kernel of the points): with
/// `CGAL::Exact_predicates_exact_constructions_kernel` or `CGAL::Simple_cartesian<CGAL::Gmpq>`
/// every construction here is exact, and a mesh reconstructed from its dual is equal to the
/// original (`==` on the points).

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/duality/barycentric_dual.h>
#include <CGAL/Surface_mesh_analysis/internal/duality/least_squares_reconstruction.h>
#include <CGAL/Surface_mesh_analysis/internal/duality/linear_reconstruction.h>
#include <CGAL/Surface_mesh_analysis/internal/duality/one_ring_identities.h>
#include <CGAL/Surface_mesh_analysis/internal/duality/reconstruction_plan.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// The correspondence between a triangle mesh and its barycentric dual, filled by `dual_mesh()`
/// and `reconstruct_from_dual()`.
///
/// Border vertices: a vertex on the border of the triangle mesh has no closed fan of faces, hence
/// no dual face (the thesis's dual has one face per interior vertex); its entry in `dual_face` is
/// the null face. As a consequence the dual of a mesh with boundary has a boundary, its vertices
/// of the faces along the border have one or two dual edges instead of three, and a face whose
/// three vertices are all on the border gives an isolated dual vertex. χ(dual) = χ(primal) holds
/// for closed meshes.
template <class TriangleMesh, class PolygonMesh>
struct Dual_correspondence
{
  /// Vertex of the primal mesh.
  using primal_vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// Face of the primal mesh.
  using primal_face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// Vertex of the dual mesh.
  using dual_vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  /// Face of the dual mesh.
  using dual_face_descriptor = typename boost::graph_traits<PolygonMesh>::face_descriptor;

  /// The dual vertex (barycenter) of the primal face of index i.
  std::vector<dual_vertex_descriptor> dual_vertex;
  /// The dual face of the primal vertex of index i; the null face for a border vertex.
  std::vector<dual_face_descriptor> dual_face;
  /// The primal face of the i-th dual vertex, in the order the dual vertices were created
  /// (for a `CGAL::Surface_mesh` dual, the dual vertex of index i).
  std::vector<primal_face_descriptor> primal_face;
  /// The primal vertex of the i-th dual face, in creation order (for a `CGAL::Surface_mesh` dual,
  /// the dual face of index i).
  std::vector<primal_vertex_descriptor> primal_vertex;
};

/// \name Barycentric dual
/// @{

/// Builds the barycentric dual of `tm` (Section 1.2 of the thesis) into `dual`: one dual vertex
/// per face of `tm`, placed at its barycenter (exact with an exact constructions kernel), and one
/// dual face per interior vertex of `tm`, whose vertices are the barycenters of the faces around
/// it in counterclockwise order, so that the dual is oriented like `tm`. Border vertices get no
/// dual face (see `Dual_correspondence`). `dual` is cleared first.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam PolygonMesh a model of `MutableFaceGraph` whose points are constructible from the
///         traits' `Point_3` (the same kernel)
/// \ingroup PkgSmaDuality
/// \tparam NamedParameters a sequence of named parameters for `tm`
/// \tparam DualNamedParameters a sequence of named parameters for `dual`
/// \param tm the primal triangle mesh (not modified)
/// \param dual the output dual mesh
/// \param np an optional sequence of named parameters for `tm` among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
/// \param np_dual an optional sequence of named parameters for `dual` among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of `dual`\, written}
///     \cgalParamType{a model of `WritablePropertyMap` from the vertices of `dual` to its point type}
///     \cgalParamDefault{`get(CGAL::vertex_point\, dual)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \pre `tm` is a non-empty manifold triangle mesh with finite coordinates (checked)
/// \throws Invalid_input (`empty_mesh`, `not_triangle_mesh`, `non_finite_coordinates`,
///         `non_manifold_vertex`, `non_manifold_edge`, `isolated_vertex`) when `tm` is not such a
///         mesh; `wrong_topology` when an interior vertex has valence 2 (its dual face would have
///         two sides)
/// \returns the maps between primal and dual elements
/// \note O(n_F + n_E) time and memory.
template <class TriangleMesh, class PolygonMesh,
          class NamedParameters = parameters::Default_named_parameters,
          class DualNamedParameters = parameters::Default_named_parameters>
Dual_correspondence<TriangleMesh, PolygonMesh>
dual_mesh(const TriangleMesh& tm, PolygonMesh& dual,
          const NamedParameters& np = parameters::default_values(),
          const DualNamedParameters& np_dual = parameters::default_values())
{
  internal::check_surface_mesh(tm, "dual_mesh", Surface_requirements(), np);
  auto vpm = internal::vertex_point_map(tm, np);
  const auto gt = internal::geom_traits<TriangleMesh>(np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto dual_vpm = internal::writable_vertex_point_map(dual, np_dual);
  Dual_correspondence<TriangleMesh, PolygonMesh> result;
  internal::duality::build_barycentric_dual(tm, dual, vpm, dual_vpm, gt, fim, vim,
                                            result.dual_vertex, result.dual_face,
                                            result.primal_face, result.primal_vertex);
  return result;
}

/// Degrees of the faces and vertices of a dual mesh, with the classes of Table 1.1 of the thesis.
struct Dual_statistics
{
  /// Dual faces by number of sides k, in the classes of Table 1.1: [0] k = 1, [1] 2 ≤ k < 6,
  /// [2] k = 6, [3] 7 ≤ k < 10, [4] k ≥ 10.
  std::array<std::size_t, 5> face_classes{{0, 0, 0, 0, 0}};
  /// face_degrees[k]: number of dual faces with k sides (the valence of their primal vertex).
  std::vector<std::size_t> face_degrees;
  /// vertex_degrees[k]: number of dual vertices with k incident dual edges (3 for a primal face
  /// whose three edges each have an interior end point; 0 for an isolated dual vertex).
  std::vector<std::size_t> vertex_degrees;
};

/// The degree statistics of a polygon mesh, typically a dual built by `dual_mesh()`.
/// \ingroup PkgSmaDuality
/// \tparam PolygonMesh a model of `FaceListGraph`
/// \param dual the polygon mesh
/// \returns the statistics
/// \throws nothing
/// \note O(n) time.
template <class PolygonMesh>
Dual_statistics dual_statistics(const PolygonMesh& dual)
{
  Dual_statistics s;
  for (auto f : faces(dual)) {
    const std::size_t k = internal::face_degree(f, dual);
    if (s.face_degrees.size() <= k)
      s.face_degrees.resize(k + 1, 0);
    ++s.face_degrees[k];
    ++s.face_classes[k <= 1 ? 0 : k < 6 ? 1 : k == 6 ? 2 : k < 10 ? 3 : 4];
  }
  for (auto v : vertices(dual)) {
    std::size_t k = 0;
    if (halfedge(v, dual) != boost::graph_traits<PolygonMesh>::null_halfedge())
      for (auto h : CGAL::halfedges_around_target(halfedge(v, dual), dual)) {
        (void)h;
        ++k;
      }
    if (s.vertex_degrees.size() <= k)
      s.vertex_degrees.resize(k + 1, 0);
    ++s.vertex_degrees[k];
  }
  return s;
}

/// The barycenters of the faces of `tm`, by face index (exact with an exact constructions kernel).
/// \ingroup PkgSmaDuality
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the barycenters, indexed by the `face_index_map`
/// \pre `tm` is a non-empty manifold triangle mesh with finite coordinates (checked)
/// \throws Invalid_input as `dual_mesh()`
/// \note O(n_F).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
std::vector<typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Point_3>
face_barycenters(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  internal::check_surface_mesh(tm, "face_barycenters", Surface_requirements(), np);
  auto vpm = internal::vertex_point_map(tm, np);
  const auto gt = internal::geom_traits<TriangleMesh>(np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  std::vector<typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Point_3> b(num_faces(tm));
  for (auto f : faces(tm))
    b[get(fim, f)] = internal::duality::face_barycenter(f, tm, vpm, gt);
  return b;
}

/// @}

/// \name 1-ring identities (Proposition 3)
/// @{

/// The residual of Proposition 3 at one interior vertex.
template <class TriangleMesh, class Vector_3>
struct One_ring_residual
{
  typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex;    ///< the vertex v
  /// The neighbour w of (1.2), source(halfedge(v)): the faces f_1 and f_k share the edge (v, w).
  typename boost::graph_traits<TriangleMesh>::vertex_descriptor neighbour;
  std::size_t valence = 0; ///< k, the number of faces around v
  /// Σ (−1)^i b_i (1.1) when k is even, 3 Σ (−1)^{i+1} b_i − x_v − 2 x_w (1.2) when k is odd:
  /// the null vector, exactly with an exact constructions kernel.
  Vector_3 residual;
};

/// The residuals of the identities (1.1) (even valence) and (1.2) (odd valence) of Proposition 3
/// at every interior vertex of `tm`, in vertex order; border vertices are skipped.
///
/// \ingroup PkgSmaDuality
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the residuals, one per interior vertex
/// \pre `tm` is a non-empty manifold triangle mesh with finite coordinates (checked)
/// \throws Invalid_input as `dual_mesh()`
/// \note O(n_F) time: each face's barycenter is computed once.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
std::vector<One_ring_residual<TriangleMesh,
                              typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Vector_3>>
one_ring_residuals(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  using Vector = typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Vector_3;
  const auto b = face_barycenters(tm, np);
  auto vpm = internal::vertex_point_map(tm, np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  auto barycenter = [&](auto f) -> const auto& { return b[get(fim, f)]; };
  std::vector<One_ring_residual<TriangleMesh, Vector>> result;
  for (auto v : vertices(tm)) {
    if (CGAL::is_border(v, tm))
      continue;
    One_ring_residual<TriangleMesh, Vector> r;
    r.vertex = v;
    r.neighbour = source(halfedge(v, tm), tm);
    r.residual = internal::duality::one_ring_residual<Vector>(v, tm, barycenter, vpm, r.valence);
    result.push_back(r);
  }
  return result;
}

/// @}

/// \name Reconstruction from the dual
/// @{

/// Options of the linear reconstruction.
struct Reconstruction_options
{
  /// With an inexact number type: the largest accepted |3 b − (x_u + x_v + x_w)| over the faces
  /// and |Σ (−1)^i b_i| over the even dual faces, relative to the diagonal of the bounding box of
  /// the barycenters. With an exact number type every residual must be exactly 0.
  double relative_tolerance = 1e-7;
  /// false: do not check the residuals (noise studies of Section 1.3.3; the report still has them).
  bool validate = true;
  /// Added to the three coordinates of the two start vertices of every component after they are
  /// computed (the noise e of Section 1.3.3, Figure 1.5(a)); 0 by default. Turns `validate` off.
  double start_noise = 0;
};

/// What the linear reconstruction did.
struct Reconstruction_report
{
  /// How the two first vertices of a connected component were found.
  enum class Start_method {
    odd_valence_edge, ///< (1.4) of the thesis, on an edge of two interior odd-valence vertices
    symbolic          ///< no such edge: two symbolic vertices fixed by two face equations
  };
  /// One entry per connected component.
  struct Start
  {
    Start_method method;        ///< see `Start_method`
    std::size_t v;              ///< index of the first start vertex
    std::size_t w;              ///< index of the second start vertex
    std::size_t valence_v;      ///< valence of `v` (odd with `odd_valence_edge`)
    std::size_t valence_w;      ///< valence of `w` (odd with `odd_valence_edge`)
    std::size_t faces;          ///< faces of the component
  };
  std::vector<Start> starts;      ///< per connected component
  std::size_t steps = 0;          ///< faces visited by (1.3): n_F
  std::size_t checked_faces = 0;  ///< faces reached with their three vertices known (checks)
  /// Max over the faces of |3 b − (x_u + x_v + x_w)| of the result: 0 exactly when the input was
  /// exact; with doubles the rounding error of the reconstruction in the barycenters' units.
  double max_face_residual = 0;
  bool exact = false;             ///< the number type was exact
};

namespace internal {
namespace duality {

// The entry check of the reconstructions from barycenters, which read no coordinate of `tm`:
// a non-empty manifold triangle mesh; the message starts with `caller`.
template <class TriangleMesh, class NamedParameters>
void check_connectivity(const TriangleMesh& tm, const NamedParameters& np, const char* caller)
{
  try {
    check_not_empty(tm);
    internal::check_manifold_triangle_mesh(tm, np);
    check_no_removed_elements(tm);
  } catch (const Invalid_input& e) {
    throw e.prefixed(std::string(caller) + ": ");
  }
}

// Throws on a negative or non-finite tolerance or a non-finite start noise; returns whether the
// residuals are to be validated (noise turns the validation off).
inline bool checked_validation(const Reconstruction_options& options, const char* caller)
{
  if (!std::isfinite(options.relative_tolerance) || options.relative_tolerance < 0 ||
      !std::isfinite(options.start_noise))
    throw_input_error(Error_kind::bad_parameter, caller, ": relative_tolerance must be a finite ",
                      "number ≥ 0 and start_noise finite; got ", options.relative_tolerance, " and ",
                      options.start_noise);
  return options.validate && options.start_noise == 0;
}

// The public report of the propagation's statistics.
template <class GT>
Reconstruction_report report_of(const Linear_reconstruction_stats& stats)
{
  Reconstruction_report report;
  for (const auto& s : stats.starts)
    report.starts.push_back({s.method == Start_method::odd_valence_edge
                                 ? Reconstruction_report::Start_method::odd_valence_edge
                                 : Reconstruction_report::Start_method::symbolic,
                             s.v, s.w, s.valence_v, s.valence_w, s.faces});
  report.steps = stats.steps;
  report.checked_faces = stats.checked_faces;
  report.max_face_residual = stats.max_face_residual;
  report.exact = is_exact_number_type<typename GT::FT>();
  return report;
}

template <class GT, class TriangleMesh, class Barycenter, class FaceIndexMap, class VertexIndexMap,
          class SetPoint>
Reconstruction_report run_linear_reconstruction(const TriangleMesh& tm, const Barycenter& barycenter,
                                                const FaceIndexMap& fim, const VertexIndexMap& vim,
                                                const SetPoint& set_point,
                                                const Reconstruction_options& options,
                                                const char* caller)
{
  const bool validate = checked_validation(options, caller);
  return report_of<GT>(linear_reconstruction<GT>(tm, barycenter, fim, vim, set_point, options.relative_tolerance,
                                                 validate, options.start_noise, caller));
}

} // namespace duality
} // namespace internal

/// Sets the points of `tm` from the barycenters of its faces by the linear algorithm of Section
/// 1.3.2 of the thesis: on each connected component, the two end points of an edge of interior
/// vertices with odd valences by (1.4), then the third vertex of every face reached across an
/// edge by (1.3), n_F steps in all. When a component has no such edge (every Loop-subdivided
/// mesh), two symbolic start vertices are fixed by the first two independent face equations
/// instead (the footnote's face split needs the primal positions, see
/// `internal/duality/linear_reconstruction.h`). Their integer coefficients are 64-bit; where
/// they would overflow before the second independent equation, the component is grown again
/// with big integers, whose bit length is at most the breadth-first depth of the component
/// plus 3. The connectivity of `tm` is used as is; only its points change.
///
/// With an exact number type, the points are the unique solution of N_FV M = B exactly: if
/// `barycenters` are those of a mesh with this connectivity, its points are recovered with `==`,
/// whatever the size of the symbolic start's coefficients.
///
/// \ingroup PkgSmaDuality
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam BarycenterMap a readable property map from the faces of `tm` to the traits' `Point_3`
/// \smaTParamNP
/// \param tm the triangle mesh whose points are set
/// \param barycenters the barycenter of every face
/// \param options the validation tolerance and the start noise
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointOut
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns what the reconstruction found
/// \pre `tm` is a non-empty manifold triangle mesh (checked; its coordinates are not read)
/// \throws Invalid_input `wrong_topology` when a component's barycenters do not determine its
///         vertices (no edge of two interior odd-valence vertices and fewer than two independent
///         face equations: for example every vertex of even valence), and, with an inexact
///         number type only, when the coefficients of the symbolic start exceed 53 bits before
///         two independent equations fix it (the rounding errors would be amplified as much: use
///         an exact kernel; the points of `tm` are then left unchanged); `bad_parameter` when
///         `options.validate` and a face residual exceeds the tolerance (the barycenters are not
///         those of a mesh with this connectivity); `non_finite_coordinates` for a non-finite
///         barycenter; `bad_parameter` for a negative or non-finite tolerance
/// \note O(n_F) time and memory.
template <class TriangleMesh, class BarycenterMap,
          class NamedParameters = parameters::Default_named_parameters>
Reconstruction_report
reconstruct_geometry_from_barycenters(TriangleMesh& tm, const BarycenterMap& barycenters,
                                      const Reconstruction_options& options = Reconstruction_options(),
                                      const NamedParameters& np = parameters::default_values())
{
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  internal::duality::check_connectivity(tm, np, "reconstruct_geometry_from_barycenters");
  auto vpm = internal::writable_vertex_point_map(tm, np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  using Point = typename boost::property_traits<decltype(vpm)>::value_type;
  auto barycenter = [&](auto f) { return get(barycenters, f); };
  auto set_point = [&](auto v, const typename GT::Vector_3& x) { put(vpm, v, Point(CGAL::ORIGIN + x)); };
  return internal::duality::run_linear_reconstruction<GT>(tm, barycenter, fim, vim, set_point, options,
                                                          "reconstruct_geometry_from_barycenters");
}

/// The linear reconstruction of `reconstruct_geometry_from_barycenters()` prepared once for the
/// connectivity of `tm`, for reconstructing its points from many sets of barycenters (noise
/// studies, animations, a mesh whose dual is smoothed or edited): the constructor runs the entry
/// checks and computes, from the connectivity alone, the start edge of every component and the
/// order of the steps (1.3); each call then only does the arithmetic, in two loops over
/// precomputed steps, and validates as `reconstruct_geometry_from_barycenters()` does.
///
/// The starts, the order of the steps and their operations are those of
/// `reconstruct_geometry_from_barycenters()`, so that the points are the same bit for bit, with
/// doubles as with an exact number type. A component without an edge of two interior
/// odd-valence vertices (symbolic start, whose two unknowns depend on the barycenters) is not
/// planned: then every call runs the algorithm of `reconstruct_geometry_from_barycenters()`
/// (`is_planned()` says which).
///
/// The object holds a reference to `tm`, whose connectivity must not change while the object is
/// used (checked: a different number of vertices or faces throws `bad_parameter`); its points are
/// written by each call.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `MutableFaceGraph`
/// \tparam NamedParameters as for `reconstruct_geometry_from_barycenters()`
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
class Linear_reconstruction_plan
{
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Vector = typename GT::Vector_3;
  using Vertex_point_map = typename GetVertexPointMap<TriangleMesh, NamedParameters>::type;
  using Face_index_map = typename GetInitializedFaceIndexMap<TriangleMesh, NamedParameters>::const_type;
  using Vertex_index_map = typename GetInitializedVertexIndexMap<TriangleMesh, NamedParameters>::const_type;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  static constexpr const char* caller = "Linear_reconstruction_plan";

public:
  /// Checks `tm` and plans the reconstruction of its points.
  /// \param tm the triangle mesh whose points the calls set
  /// \param np an optional sequence of named parameters among the ones listed below
  ///
  /// \cgalNamedParamsBegin
  ///   \smaParamVertexPointOut
  ///   \smaParamGeomTraits
  ///   \smaParamVertexIndex
  ///   \smaParamFaceIndex
  /// \cgalNamedParamsEnd
  ///
  /// \throws Invalid_input as the entry checks of `reconstruct_geometry_from_barycenters()`: an
  ///         empty, non-triangle or non-manifold mesh, one with isolated vertices, a
  ///         `Surface_mesh` with removed elements not yet collected
  /// \note O(n_F) time and memory (24 bytes of connectivity and about 16 of steps per face).
  explicit Linear_reconstruction_plan(TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
    : tm_(tm),
      vpm_(internal::writable_vertex_point_map(tm, np)),
      fim_(CGAL::get_initialized_face_index_map(tm, np)), vim_(CGAL::get_initialized_vertex_index_map(tm, np))
  {
    internal::duality::check_connectivity(tm, np, caller);
    internal::duality::check_indices_fit(tm, caller);
    internal::duality::Flat_triangles flat;
    flat.faces.resize(num_faces(tm));
    face_of_.resize(num_faces(tm));
    for (auto f : faces(tm))
      internal::duality::read_flat_face(tm, f, fim_, vim_, flat, face_of_);
    plan_ = internal::duality::make_reconstruction_plan(flat, num_vertices(tm));
  }

  /// \returns true when every connected component has an edge of two interior odd-valence
  /// vertices, so that the calls run the precomputed steps
  bool is_planned() const { return plan_.complete(); }

  /// Sets the points of the mesh from `barycenters`, as `reconstruct_geometry_from_barycenters()`
  /// with the same options; the points are left unchanged when it throws.
  /// \tparam BarycenterMap a readable property map from the faces to the traits' `Point_3`
  /// \param barycenters the barycenter of every face
  /// \param options the validation tolerance and the start noise
  /// \returns what the reconstruction found
  /// \throws Invalid_input as `reconstruct_geometry_from_barycenters()` (a residual beyond the
  ///         tolerance, a non-finite barycenter, bad options), and `bad_parameter` when the
  ///         number of vertices or faces of the mesh has changed since the construction
  /// \note O(n_F) time: a loop over the n_V - 2c steps and one over the n_F - n_V + 2c checks
  ///       (c components), then one over the vertices to write the points.
  template <class BarycenterMap>
  Reconstruction_report operator()(const BarycenterMap& barycenters,
                                   const Reconstruction_options& options = Reconstruction_options()) const
  {
    if (num_faces(tm_) != plan_.faces || num_vertices(tm_) != plan_.vertices)
      internal::throw_input_error(Error_kind::bad_parameter, caller, ": the mesh has ", num_faces(tm_),
                                  " faces and ", num_vertices(tm_), " vertices, the plan was made for ",
                                  plan_.faces, " and ", plan_.vertices, ": its connectivity has changed");
    using Point = typename boost::property_traits<Vertex_point_map>::value_type;
    auto barycenter = [&](face_descriptor f) { return get(barycenters, f); };
    auto set_point = [&](auto v, const Vector& x) { put(vpm_, v, Point(CGAL::ORIGIN + x)); };
    if (!plan_.complete())
      return internal::duality::run_linear_reconstruction<GT>(tm_, barycenter, fim_, vim_, set_point, options,
                                                              caller);
    const bool validate = internal::duality::checked_validation(options, caller);
    std::vector<Vector> P;
    const auto stats = internal::duality::run_reconstruction_plan<GT>(
        plan_, [&](std::uint32_t f) { return barycenter(face_of_[f]) - CGAL::ORIGIN; }, P,
        options.relative_tolerance, validate, options.start_noise,
        [&] { return internal::duality::barycenter_box_diagonal(tm_, barycenter, fim_, caller); }, caller);
    for (auto v : vertices(tm_))
      set_point(v, P[get(vim_, v)]);
    return internal::duality::report_of<GT>(stats);
  }

private:
  TriangleMesh& tm_;
  Vertex_point_map vpm_;
  Face_index_map fim_;
  Vertex_index_map vim_;
  std::vector<face_descriptor> face_of_;
  internal::duality::Reconstruction_plan plan_;
};

/// The result of `reconstruct_from_dual()`.
template <class TriangleMesh, class PolygonMesh>
struct Dual_reconstruction
{
  Dual_correspondence<TriangleMesh, PolygonMesh> correspondence; ///< primal ↔ dual elements
  Reconstruction_report report;                                 ///< what the algorithm did
};

namespace internal {
namespace duality {

// The entry checks of reconstruct_from_dual() on the dual's combinatorics: faces, no removed
// element, no border, three faces at every vertex, at least three sides per face.
template <class PolygonMesh, class VertexIndexMap, class FaceIndexMap>
void check_dual_combinatorics(const PolygonMesh& dual, const VertexIndexMap& dual_vim,
                              const FaceIndexMap& dual_fim, const char* caller)
{
  if (faces(dual).empty())
    throw_input_error(Error_kind::empty_mesh, caller, ": the dual has no face");
  try {
    check_no_removed_elements(dual);
  } catch (const Invalid_input& e) {
    throw e.prefixed(std::string(caller) + ": the dual: ");
  }
  for (auto h : halfedges(dual))
    if (is_border(h, dual))
      throw_input_error(
          Error_kind::wrong_topology, caller, ": the dual has a border edge (dual vertices ",
          get(dual_vim, source(h, dual)), ", ", get(dual_vim, target(h, dual)), "): it is not the dual "
          "of a closed triangle mesh; the dual of a mesh with boundary has no face for the border "
          "vertices, so their fans are lost: use reconstruct_geometry_from_barycenters with the "
          "primal connectivity");
  for (auto v : vertices(dual)) {
    std::size_t k = 0;
    if (halfedge(v, dual) != boost::graph_traits<PolygonMesh>::null_halfedge())
      for (auto h : CGAL::halfedges_around_target(halfedge(v, dual), dual)) {
        (void)h;
        ++k;
      }
    if (k != 3)
      throw_input_error(Error_kind::wrong_topology, caller, ": dual vertex ", get(dual_vim, v), " has ", k,
                        " incident dual faces; every vertex of the dual of a triangle mesh has 3 (one per "
                        "corner of its triangle)");
  }
  for (auto f : faces(dual)) {
    const std::size_t k = face_degree(f, dual);
    if (k < 3)
      throw_input_error(Error_kind::wrong_topology, caller, ": dual face ", get(dual_fim, f), " has ", k,
                        " sides; a dual face has as many sides as the valence of its primal vertex, at least 3");
  }
}

// (1.1) on the even dual faces, before anything is built: the alternating sum of their points is
// 0 (exactly with an exact number type, within the tolerance of the options otherwise); also
// rejects non-finite points.
template <class GT, class PolygonMesh, class VertexPointMap, class VertexIndexMap, class FaceIndexMap>
void check_even_dual_faces(const PolygonMesh& dual, const VertexPointMap& dual_vpm, const VertexIndexMap& dual_vim,
                           const FaceIndexMap& dual_fim, const Reconstruction_options& options, const char* caller)
{
  using Vector = typename GT::Vector_3;
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (auto v : vertices(dual))
    for (int k = 0; k < 3; ++k) {
      const double x = CGAL::to_double(get(dual_vpm, v)[k]);
      if (!std::isfinite(x))
        throw_input_error(Error_kind::non_finite_coordinates, caller, ": dual vertex ", get(dual_vim, v),
                          " has a non-finite coordinate");
      lo[k] = (std::min)(lo[k], x);
      hi[k] = (std::max)(hi[k], x);
    }
  const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                    (hi[2] - lo[2]) * (hi[2] - lo[2]));
  constexpr bool exact = is_exact_number_type<typename GT::FT>();
  const bool validate = options.validate && options.start_noise == 0;
  for (auto f : faces(dual)) {
    if (!validate || face_degree(f, dual) % 2 != 0)
      continue;
    Vector sum = CGAL::NULL_VECTOR;
    bool plus = false;
    for (auto v : CGAL::vertices_around_face(halfedge(f, dual), dual)) {
      sum = plus ? sum + (get(dual_vpm, v) - CGAL::ORIGIN) : sum - (get(dual_vpm, v) - CGAL::ORIGIN);
      plus = !plus;
    }
    const bool bad = exact ? sum != CGAL::NULL_VECTOR
                           : !(std::sqrt(CGAL::to_double(sum.squared_length())) <=
                               options.relative_tolerance * diagonal);
    if (bad)
      throw_input_error(Error_kind::bad_parameter, caller, ": the points of dual face ", get(dual_fim, f), " (",
                        face_degree(f, dual), " sides) violate (1.1): |Σ (−1)^i b_i| = ",
                        std::sqrt(CGAL::to_double(sum.squared_length())),
                        exact ? " (exact arithmetic: it must be 0)" : "",
                        "; they are not the barycenters of a triangle mesh");
  }
}

// The connectivity of the primal (cleared first): one vertex per dual face, one triangle per dual
// vertex, recorded in `corr`; throws unless it is a closed manifold triangle mesh whose vertex
// valences are the sides of the dual faces. Returns the primal face of each dual vertex index.
template <class PolygonMesh, class TriangleMesh, class VertexIndexMap, class FaceIndexMap>
std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>
build_primal_connectivity(const PolygonMesh& dual, const VertexIndexMap& dual_vim, const FaceIndexMap& dual_fim,
                          TriangleMesh& primal, Dual_correspondence<TriangleMesh, PolygonMesh>& corr,
                          const char* caller)
{
  using Primal_traits = boost::graph_traits<TriangleMesh>;
  clear(primal);
  std::vector<typename Primal_traits::vertex_descriptor> vertex_of_dual_face(num_faces(dual));
  for (auto f : faces(dual)) {
    const auto v = add_vertex(primal);
    vertex_of_dual_face[get(dual_fim, f)] = v;
    corr.dual_face.push_back(f);
    corr.primal_vertex.push_back(v);
  }
  std::vector<typename Primal_traits::vertex_descriptor> triangle;
  std::vector<typename Primal_traits::face_descriptor> face_of_dual_vertex(num_vertices(dual));
  for (auto d : vertices(dual)) {
    triangle.clear();
    for (auto f : faces_around_counterclockwise(d, dual))
      triangle.push_back(vertex_of_dual_face[get(dual_fim, f)]);
    const auto f = CGAL::Euler::add_face(triangle, primal);
    if (f == Primal_traits::null_face())
      throw_input_error(Error_kind::wrong_topology, caller, ": inconsistent adjacency: the "
                        "triangle of dual vertex ", get(dual_vim, d), " cannot be added "
                        "(its primal edges are already used twice, or it repeats a vertex)");
    face_of_dual_vertex[get(dual_vim, d)] = f;
    corr.dual_vertex.push_back(d);
    corr.primal_face.push_back(f);
  }
  try {
    check_not_empty(primal);
    check_manifold_triangle_mesh(primal, parameters::default_values());
    const auto summary = topology_summary(primal);
    if (!summary.is_closed())
      throw_input_error(Error_kind::wrong_topology, "the triangles described by the dual have ",
                        summary.boundaries.size(), " boundaries");
  } catch (const Invalid_input& e) {
    throw Invalid_input(Error_kind::wrong_topology,
                        std::string(caller) + ": inconsistent adjacency: the dual does not describe "
                        "a closed manifold triangle mesh: " + e.what());
  }
  // The faces of the dual around a dual vertex d must be the three vertices of its triangle, and
  // the sides of a dual face the valence of its vertex: a consistent dual passes by construction.
  for (auto f : faces(dual))
    if (face_degree(f, dual) != degree(vertex_of_dual_face[get(dual_fim, f)], primal))
      throw_input_error(Error_kind::wrong_topology, caller, ": inconsistent adjacency: dual face ",
                        get(dual_fim, f), " has ", face_degree(f, dual), " sides but its primal vertex has valence ",
                        degree(vertex_of_dual_face[get(dual_fim, f)], primal));
  return face_of_dual_vertex;
}

} // namespace duality
} // namespace internal

/// Reconstructs into `primal` (cleared first) the triangle mesh whose barycentric dual is `dual`:
/// its connectivity from the dual's (one primal vertex per dual face, one triangle per dual
/// vertex, oriented like the dual), then its geometry by `reconstruct_geometry_from_barycenters()`.
/// `reconstruct_from_dual(dual_of_tm, out)` gives back `tm` with the same orientation, vertex i of
/// `out` being the vertex of the i-th dual face and face i the face of the i-th dual vertex.
///
/// \tparam PolygonMesh a model of `FaceListGraph`
/// \tparam TriangleMesh a model of `MutableFaceGraph` with the same point type
/// \ingroup PkgSmaDuality
/// \tparam DualNamedParameters a sequence of named parameters for `dual`
/// \tparam PrimalNamedParameters a sequence of named parameters for `primal`
/// \param dual the dual mesh (not modified)
/// \param primal the output triangle mesh
/// \param options the validation tolerance, as for `reconstruct_geometry_from_barycenters()`
/// \param np_dual an optional sequence of named parameters for `dual` among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of `dual`\, read}
///     \cgalParamType{a model of `ReadablePropertyMap` from the vertices of `dual` to its point type}
///     \cgalParamDefault{`get(CGAL::vertex_point\, dual)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type of `dual`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{an index of the vertexes of `dual`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one\, otherwise one is built}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{an index of the facees of `dual`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `face_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one\, otherwise one is built}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \param np_primal an optional sequence of named parameters for `primal` among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of `primal`\, written}
///     \cgalParamType{a model of `WritablePropertyMap` from the vertices of `primal` to its point type}
///     \cgalParamDefault{`get(CGAL::vertex_point\, primal)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the maps between the dual's and the primal's elements, and the reconstruction's report
/// \pre `dual` is the dual of a closed manifold triangle mesh with at least one interior edge
///      whose end points have odd valence, or otherwise determined by its barycenters (checked)
/// \throws Invalid_input `empty_mesh` for a dual without faces; `wrong_topology` when `dual` is
///         not the dual of a closed triangle mesh: a border edge (the duals of meshes with
///         boundary lose the fans of the border vertices; use
///         `reconstruct_geometry_from_barycenters()` with the primal connectivity), a dual
///         vertex with other than 3 incident faces, a face with fewer than 3 sides, or an
///         adjacency that makes a non-manifold primal; `bad_parameter` when the points violate
///         (1.1) on an even dual face or (1.3) after reconstruction beyond the tolerance (always
///         with an exact number type); and what `reconstruct_geometry_from_barycenters()` throws
/// \note O(n_F) time and memory.
template <class PolygonMesh, class TriangleMesh,
          class DualNamedParameters = parameters::Default_named_parameters,
          class PrimalNamedParameters = parameters::Default_named_parameters>
Dual_reconstruction<TriangleMesh, PolygonMesh>
reconstruct_from_dual(const PolygonMesh& dual, TriangleMesh& primal,
                      const Reconstruction_options& options = Reconstruction_options(),
                      const DualNamedParameters& np_dual = parameters::default_values(),
                      const PrimalNamedParameters& np_primal = parameters::default_values())
{
  using GT = typename GetGeomTraits<PolygonMesh, DualNamedParameters>::type;
  using Vector = typename GT::Vector_3;
  const char* caller = "reconstruct_from_dual";
  auto dual_vpm = internal::vertex_point_map(dual, np_dual);
  auto dual_vim = CGAL::get_initialized_vertex_index_map(dual, np_dual);
  auto dual_fim = CGAL::get_initialized_face_index_map(dual, np_dual);
  auto primal_vpm = internal::writable_vertex_point_map(primal, np_primal);
  using Primal_point = typename boost::property_traits<decltype(primal_vpm)>::value_type;
  static_assert(std::is_same<Primal_point, typename GT::Point_3>::value,
                "reconstruct_from_dual: the primal and the dual must have the same point type");

  internal::duality::check_dual_combinatorics(dual, dual_vim, dual_fim, caller);
  internal::duality::check_even_dual_faces<GT>(dual, dual_vpm, dual_vim, dual_fim, options, caller);
  Dual_reconstruction<TriangleMesh, PolygonMesh> result;
  const auto face_of_dual_vertex =
      internal::duality::build_primal_connectivity(dual, dual_vim, dual_fim, primal, result.correspondence, caller);

  // geometry: the points of the dual are the barycenters of the primal's faces
  auto pvim = CGAL::get_initialized_vertex_index_map(primal);
  auto pfim = CGAL::get_initialized_face_index_map(primal);
  std::vector<typename GT::Point_3> b(num_faces(primal));
  for (auto d : vertices(dual))
    b[get(pfim, face_of_dual_vertex[get(dual_vim, d)])] = get(dual_vpm, d);
  auto barycenter = [&](auto f) -> const auto& { return b[get(pfim, f)]; };
  auto set_point = [&](auto v, const Vector& x) { put(primal_vpm, v, Primal_point(CGAL::ORIGIN + x)); };
  result.report = internal::duality::run_linear_reconstruction<GT>(primal, barycenter, pfim, pvim,
                                                                    set_point, options, caller);
  return result;
}

/// What `least_squares_reconstruction()` found.
struct Least_squares_report
{
  /// Max over the faces of |b − (x_u + x_v + x_w)/3| of the solution (0 up to rounding when the
  /// barycenters are consistent; the least-squares misfit otherwise).
  double max_face_residual = 0;
  /// Smallest pivot of the LDLᵀ factorisation of N_FVᵀ N_FV relative to the largest: a small
  /// value means an ill-conditioned reconstruction.
  double smallest_relative_pivot = 0;
};

/// The least-squares reconstruction (1.5) of Section 1.3.3, the baseline of the linear one: sets
/// the points of `tm` to the solution of N_FVᵀ N_FV M = N_FVᵀ B by a sparse Cholesky (LDLᵀ)
/// factorisation in double precision. Unlike the linear algorithm it accepts barycenters that are
/// not those of a mesh (smoothed, rounded, noisy), returning the closest mesh in the least-squares
/// sense.
///
/// \ingroup PkgSmaDuality
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam BarycenterMap a readable property map from the faces of `tm` to 3D points
/// \smaTParamNP
/// \param tm the triangle mesh whose points are set
/// \param barycenters the barycenter of every face
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointOut
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns what the solve found
/// \pre `tm` is a non-empty manifold triangle mesh (checked; its coordinates are not read)
/// \throws Invalid_input `wrong_topology` when N_FVᵀ N_FV is singular (the barycenters do not
///         determine the vertices, for example every valence even); `bad_parameter` for a
///         non-finite barycenter; the kinds of `check_manifold()` for a bad mesh
/// \note O(nnz(L)) memory and time of a sparse Cholesky factorisation: super-linear, far above
///       the O(n_F) of `reconstruct_geometry_from_barycenters()` (see the benchmark).
template <class TriangleMesh, class BarycenterMap,
          class NamedParameters = parameters::Default_named_parameters>
Least_squares_report least_squares_reconstruction(TriangleMesh& tm, const BarycenterMap& barycenters,
                                                  const NamedParameters& np = parameters::default_values())
{
  internal::duality::check_connectivity(tm, np, "least_squares_reconstruction");
  auto vpm = internal::writable_vertex_point_map(tm, np);
  using Point = typename boost::property_traits<decltype(vpm)>::value_type;
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto barycenter = [&](auto f) { return get(barycenters, f); };
  auto set_point = [&](auto v, double x, double y, double z) { put(vpm, v, Point(x, y, z)); };
  const auto stats = internal::duality::least_squares_reconstruction(tm, barycenter, fim, vim, set_point,
                                                                     "least_squares_reconstruction");
  Least_squares_report report;
  report.max_face_residual = stats.max_face_residual;
  report.smallest_relative_pivot = stats.smallest_pivot;
  return report;
}

/// @}

/// \name Comparing two meshes with the same connectivity (Section 1.3.3)
/// @{

/// The error vectors d_v and d_n of Section 1.3.3, un-normalised (C_V = C_N = 1).
struct Mesh_deviation
{
  std::vector<double> vertex_distances; ///< d_v: |x_i − x̃_i| by vertex index
  std::vector<double> normal_distances; ///< d_n: |n_i − ñ_i| of the unit face normals, by face index
  double max_vertex_distance = 0;       ///< C_V
  double max_normal_distance = 0;       ///< C_N
  double mean_vertex_distance = 0;      ///< mean of d_v
  double mean_normal_distance = 0;      ///< mean of d_n
};

/// d_v and d_n between `a` and `b`, two triangle meshes with the same connectivity (vertex i of
/// `a` is vertex i of `b`, face i of `a` is face i of `b`), in double precision. A zero-area face
/// has the null normal.
/// \ingroup PkgSmaDuality
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam NamedParametersA a sequence of named parameters for `a`
/// \tparam NamedParametersB a sequence of named parameters for `b`
/// \param a the first mesh
/// \param b the second mesh
/// \param np_a an optional sequence of named parameters for `a` among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of `a`\, read}
///     \cgalParamType{a model of `ReadablePropertyMap` from the vertices of `a` to its point type}
///     \cgalParamDefault{`get(CGAL::vertex_point\, a)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{an index of the vertexes of `a`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one\, otherwise one is built}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{an index of the facees of `a`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `face_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one\, otherwise one is built}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \param np_b the same named parameters for `b`
/// \returns the error vectors
/// \pre `a` and `b` have the same connectivity: the same faces on the same vertex indices (only the counts are checked)
/// \throws Invalid_input `bad_parameter` when the vertex or face counts differ
/// \note O(n_V + n_F).
template <class TriangleMesh, class NamedParametersA = parameters::Default_named_parameters,
          class NamedParametersB = parameters::Default_named_parameters>
Mesh_deviation mesh_deviation(const TriangleMesh& a, const TriangleMesh& b,
                              const NamedParametersA& np_a = parameters::default_values(),
                              const NamedParametersB& np_b = parameters::default_values())
{
  if (num_vertices(a) != num_vertices(b) || num_faces(a) != num_faces(b))
    internal::throw_input_error(Error_kind::bad_parameter, "mesh_deviation: the meshes have ",
                                num_vertices(a), " and ", num_vertices(b), " vertices, ", num_faces(a),
                                " and ", num_faces(b), " faces; the same connectivity is needed");
  auto vpm_a = internal::vertex_point_map(a, np_a);
  auto vpm_b = internal::vertex_point_map(b, np_b);
  auto vim_a = CGAL::get_initialized_vertex_index_map(a, np_a);
  auto vim_b = CGAL::get_initialized_vertex_index_map(b, np_b);
  auto fim_a = CGAL::get_initialized_face_index_map(a, np_a);
  auto fim_b = CGAL::get_initialized_face_index_map(b, np_b);
  using Vec = std::array<double, 3>;
  auto to_vec = [](const auto& p) { return Vec{{CGAL::to_double(p[0]), CGAL::to_double(p[1]),
                                                CGAL::to_double(p[2])}}; };
  Mesh_deviation d;
  std::vector<Vec> xa(num_vertices(a)), xb(num_vertices(b));
  for (auto v : vertices(a))
    xa[get(vim_a, v)] = to_vec(get(vpm_a, v));
  for (auto v : vertices(b))
    xb[get(vim_b, v)] = to_vec(get(vpm_b, v));
  d.vertex_distances.resize(xa.size());
  for (std::size_t i = 0; i < xa.size(); ++i) {
    const double dx = xa[i][0] - xb[i][0], dy = xa[i][1] - xb[i][1], dz = xa[i][2] - xb[i][2];
    d.vertex_distances[i] = std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  auto unit_normals = [&](const TriangleMesh& m, const auto& vpm, const auto& fim) {
    std::vector<Vec> n(num_faces(m));
    for (auto f : faces(m)) {
      const auto h = halfedge(f, m);
      const Vec p = to_vec(get(vpm, source(h, m))), q = to_vec(get(vpm, target(h, m))),
                r = to_vec(get(vpm, target(next(h, m), m)));
      const Vec u{{q[0] - p[0], q[1] - p[1], q[2] - p[2]}}, w{{r[0] - p[0], r[1] - p[1], r[2] - p[2]}};
      Vec c{{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]}};
      const double l = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
      if (l > 0)
        c = Vec{{c[0] / l, c[1] / l, c[2] / l}};
      n[get(fim, f)] = c;
    }
    return n;
  };
  const auto na = unit_normals(a, vpm_a, fim_a), nb = unit_normals(b, vpm_b, fim_b);
  d.normal_distances.resize(na.size());
  for (std::size_t i = 0; i < na.size(); ++i) {
    const double dx = na[i][0] - nb[i][0], dy = na[i][1] - nb[i][1], dz = na[i][2] - nb[i][2];
    d.normal_distances[i] = std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  for (double x : d.vertex_distances) {
    d.max_vertex_distance = (std::max)(d.max_vertex_distance, x);
    d.mean_vertex_distance += x;
  }
  for (double x : d.normal_distances) {
    d.max_normal_distance = (std::max)(d.max_normal_distance, x);
    d.mean_normal_distance += x;
  }
  if (!d.vertex_distances.empty())
    d.mean_vertex_distance /= double(d.vertex_distances.size());
  if (!d.normal_distances.empty())
    d.mean_normal_distance /= double(d.normal_distances.size());
  return d;
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_DUALITY_H
