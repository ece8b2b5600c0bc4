// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_TOPOLOGY_H
#define CGAL_SURFACE_MESH_ANALYSIS_TOPOLOGY_H

/// \file topology.h
/// Mesh checks and topological invariants: the preconditions every capability of the package
/// verifies at entry (triangle mesh, manifold, finite, non-empty), and the invariants it reasons
/// with (connected components, boundary cycles, Euler characteristic, genus).
///
/// All functions are templates on a model of CGAL's `FaceListGraph` (for example
/// `CGAL::Surface_mesh` or `CGAL::Polyhedron_3`) and read `vertex_point_map`, `geom_traits`,
/// `vertex_index_map` and `face_index_map` from the named parameters as CGAL's
/// Polygon_mesh_processing does. None of them modifies the mesh.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/polygon_soup_checks.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// One boundary of a mesh: its border halfedges in the order of `next()` (each `h` has
/// `is_border(h, tm)` true, so the hole lies to the left of the halfedges' direction), and its
/// length.
template <class PolygonMesh>
struct Boundary_cycle
{
  /// Border halfedges, in order; `next(halfedges[i]) == halfedges[i+1]`, cyclically.
  std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor> halfedges;
  /// Sum of the lengths of the halfedges' segments.
  double length = 0;
  /// Index of the connected component the cycle bounds (see `Topology_summary::components`).
  std::size_t component = 0;
};

/// Counts and invariants of one connected component (faces connected through edges).
///
/// A non-manifold vertex is counted once per fan of faces around it, as if it were split:
/// the invariants are those of the manifold surface obtained by splitting such vertices.
struct Component_summary
{
  std::size_t vertices = 0;        ///< vertex fans in the component
  std::size_t edges = 0;           ///< edges with at least one face in the component
  std::size_t faces = 0;           ///< faces of the component
  std::size_t boundaries = 0;      ///< boundary cycles of the component
  long euler_characteristic = 0;   ///< V − E + F
  long genus = 0;                  ///< (2 − χ − b) / 2
};

/// Everything `topology_summary()` computes in one pass.
template <class PolygonMesh>
struct Topology_summary
{
  /// Vertex of the mesh.
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  /// Face of the mesh.
  using face_descriptor = typename boost::graph_traits<PolygonMesh>::face_descriptor;

  std::size_t vertices = 0;          ///< all vertices, isolated ones included
  std::size_t edges = 0;             ///< all edges
  std::size_t faces = 0;             ///< all faces
  std::size_t isolated_vertices = 0; ///< vertices with no incident face
  std::size_t non_triangle_faces = 0;///< faces with other than three vertices
  /// Vertices whose incident faces form more than one fan.
  std::vector<vertex_descriptor> non_manifold_vertices;
  /// Faces whose three points are collinear (exact predicate); only triangles are tested.
  std::vector<face_descriptor> degenerate_faces;
  /// Connected components, ordered by their smallest face index.
  std::vector<Component_summary> components;
  /// Boundary cycles, grouped by component and ordered by their smallest halfedge.
  std::vector<Boundary_cycle<PolygonMesh>> boundaries;
  /// χ of the whole mesh: the sum over components (isolated vertices not counted).
  long euler_characteristic = 0;
  /// Sum of the components' genera.
  long genus = 0;

  /// \returns true when every face is a triangle
  bool is_triangle_mesh() const { return non_triangle_faces == 0; }
  /// \returns true when every vertex is manifold (edges of a halfedge mesh always are)
  bool is_manifold() const { return non_manifold_vertices.empty(); }
  /// \returns true when there is no boundary
  bool is_closed() const { return boundaries.empty(); }
};

/// \name Topological invariants
/// @{

/// Computes the counts, components, boundary cycles, χ and genus of `pm` in O(n) time, plus the
/// list of non-manifold vertices and of degenerate triangles.
///
/// \ingroup PkgSmaTopology
///
/// \tparam PolygonMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \smaTParamNP
/// \param pm the mesh; it need not be a triangle mesh, closed, manifold or connected
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the summary
/// \throws nothing for any mesh CGAL can represent
template <class PolygonMesh, class NamedParameters = parameters::Default_named_parameters>
Topology_summary<PolygonMesh> topology_summary(const PolygonMesh& pm,
                                               const NamedParameters& np = parameters::default_values())
{
  return internal::compute_topology_summary<Topology_summary<PolygonMesh>>(pm, np);
}

/// The boundary cycles of `pm`, each as an ordered loop of border halfedges with its length.
/// \ingroup PkgSmaTopology
///
/// \tparam PolygonMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \smaTParamNP
/// \param pm the mesh
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the cycles, as in `Topology_summary::boundaries`
/// \throws nothing
template <class PolygonMesh, class NamedParameters = parameters::Default_named_parameters>
std::vector<Boundary_cycle<PolygonMesh>>
boundary_cycles(const PolygonMesh& pm, const NamedParameters& np = parameters::default_values())
{
  return topology_summary(pm, np).boundaries;
}

/// Euler characteristic V − E + F of `pm`, isolated vertices not counted, each non-manifold
/// vertex counted once per fan.
/// \ingroup PkgSmaTopology
/// \tparam PolygonMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \param pm the mesh
/// \returns χ
/// \throws nothing
template <class PolygonMesh>
long euler_characteristic(const PolygonMesh& pm)
{
  return topology_summary(pm).euler_characteristic;
}

/// Genus of `pm`: the sum over connected components of (2 − χ − b)/2, b the number of
/// boundary cycles of the component.
/// \ingroup PkgSmaTopology
/// \tparam PolygonMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \param pm the mesh
/// \returns the genus
/// \throws nothing
template <class PolygonMesh>
long genus(const PolygonMesh& pm)
{
  return topology_summary(pm).genus;
}

/// Minimum, mean and maximum edge length of a mesh.
struct Edge_length_statistics
{
  double min = 0;  ///< shortest edge
  double mean = 0; ///< arithmetic mean over the edges
  double max = 0;  ///< longest edge
};

/// Minimum, mean and maximum of the lengths of the edges of `pm` (all zero when it has no edge).
/// \ingroup PkgSmaTopology
///
/// \tparam PolygonMesh a model of `HalfedgeListGraph`
/// \smaTParamNP
/// \param pm the mesh
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
/// \cgalNamedParamsEnd
///
/// \returns the statistics
/// \throws nothing
template <class PolygonMesh, class NamedParameters = parameters::Default_named_parameters>
Edge_length_statistics edge_length_statistics(const PolygonMesh& pm,
                                              const NamedParameters& np = parameters::default_values())
{
  auto vpm = internal::vertex_point_map(pm, np);
  Edge_length_statistics stats;
  stats.min = std::numeric_limits<double>::infinity();
  std::size_t count = 0;
  for (auto e : edges(pm)) {
    auto h = halfedge(e, pm);
    const double length = internal::edge_length(get(vpm, source(h, pm)), get(vpm, target(h, pm)));
    stats.min = (std::min)(stats.min, length);
    stats.max = (std::max)(stats.max, length);
    stats.mean += length;
    ++count;
  }
  if (count == 0)
    return Edge_length_statistics();
  stats.mean /= double(count);
  return stats;
}

/// @}

/// \name Entry checks
/// Each throws `Invalid_input` naming the first offending element by its index in the
/// `face_index_map` / `vertex_index_map` (for `CGAL::Surface_mesh`, its index).
/// @{

/// Throws `Invalid_input` of kind `not_triangle_mesh` ("not a triangle mesh: face 12 has 4
/// vertices") unless every face of `pm` has three vertices. O(n).
/// \ingroup PkgSmaTopology
///
/// \tparam PolygonMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param pm the mesh
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
template <class PolygonMesh, class NamedParameters = parameters::Default_named_parameters>
void check_triangle_mesh(const PolygonMesh& pm, const NamedParameters& np = parameters::default_values())
{
  auto fim = CGAL::get_initialized_face_index_map(pm, np);
  for (auto f : faces(pm)) {
    const std::size_t d = internal::face_degree(f, pm);
    if (d != 3)
      internal::throw_input_error(Error_kind::not_triangle_mesh, "not a triangle mesh: face ",
                                  get(fim, f), " has ", d, " vertices");
  }
}

/// Throws `Invalid_input` of kind `bad_parameter` when `sm` has removed elements that
/// `collect_garbage()` has not yet freed: its element indices, which the package's functions use
/// as indices of arrays of `num_vertices()` or `num_faces()` entries, then have gaps.
/// \ingroup PkgSmaTopology
/// \tparam Point the point type of the mesh
/// \param sm the mesh
template <class Point>
void check_no_removed_elements(const CGAL::Surface_mesh<Point>& sm)
{
  if (sm.has_garbage())
    throw Invalid_input(Error_kind::bad_parameter,
                        "the Surface_mesh has removed elements not yet collected (its indices have gaps)",
                        "call collect_garbage() first");
}

/// Nothing to check for other graphs, whose index maps are initialized from 0 without gaps.
/// \ingroup PkgSmaTopology
/// \tparam PolygonMesh a model of `FaceGraph`
template <class PolygonMesh>
void check_no_removed_elements(const PolygonMesh&)
{
}

/// Throws `Invalid_input` of kind `empty_mesh` when `pm` has no face.
/// \ingroup PkgSmaTopology
/// \tparam PolygonMesh a model of `FaceListGraph`
/// \param pm the mesh
template <class PolygonMesh>
void check_not_empty(const PolygonMesh& pm)
{
  if (faces(pm).empty())
    internal::throw_input_error(Error_kind::empty_mesh, "empty mesh: it has no face");
}

/// Throws `Invalid_input` of kind `non_finite_coordinates` when a vertex has a NaN or infinite
/// coordinate. O(n).
/// \ingroup PkgSmaTopology
///
/// \tparam PolygonMesh a model of `VertexListGraph`
/// \smaTParamNP
/// \param pm the mesh
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
template <class PolygonMesh, class NamedParameters = parameters::Default_named_parameters>
void check_finite_coordinates(const PolygonMesh& pm,
                              const NamedParameters& np = parameters::default_values())
{
  auto vpm = internal::vertex_point_map(pm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(pm, np);
  for (auto v : vertices(pm)) {
    const auto& p = get(vpm, v);
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(CGAL::to_double(p[i])))
        internal::throw_input_error(Error_kind::non_finite_coordinates,
                                    "non-finite coordinates: vertex ", get(vim, v), " has ",
                                    "xyz"[i], " = ", CGAL::to_double(p[i]));
  }
}

/// Throws `Invalid_input` of kind `non_manifold_vertex` when the faces around a vertex form
/// more than one fan, of kind `non_manifold_edge` when an edge has no incident face, and of kind
/// `isolated_vertex` when a vertex has no incident face. O(n).
/// \ingroup PkgSmaTopology
///
/// \tparam PolygonMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \smaTParamNP
/// \param pm the mesh
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
template <class PolygonMesh, class NamedParameters = parameters::Default_named_parameters>
void check_manifold(const PolygonMesh& pm, const NamedParameters& np = parameters::default_values())
{
  if (internal::is_quickly_seen_manifold(pm))
    return;
  auto vim = CGAL::get_initialized_vertex_index_map(pm, np);
  for (auto e : edges(pm)) {
    auto h = halfedge(e, pm);
    if (is_border(h, pm) && is_border(opposite(h, pm), pm))
      internal::throw_input_error(Error_kind::non_manifold_edge, "non-manifold edge: the edge (",
                                  get(vim, source(h, pm)), ", ", get(vim, target(h, pm)),
                                  ") has no incident face");
  }
  for (auto v : vertices(pm))
    if (halfedge(v, pm) == boost::graph_traits<PolygonMesh>::null_halfedge())
      throw Invalid_input(Error_kind::isolated_vertex,
                          "isolated vertex: vertex " + std::to_string(get(vim, v)) + " has no incident face",
                          "remove it with CGAL::Polygon_mesh_processing::remove_isolated_vertices()");
  auto non_manifold = internal::non_manifold_vertices(pm, internal::vertex_fans(pm));
  if (!non_manifold.empty())
    internal::throw_input_error(Error_kind::non_manifold_vertex, "non-manifold vertex: the faces ",
                                "around vertex ", get(vim, non_manifold.front()),
                                " form more than one fan");
}

/// Throws `Invalid_input` of kind `degenerate_face` when a triangle's three points are
/// collinear, decided by the exact predicate `Collinear_3` of the traits. O(n).
/// \ingroup PkgSmaTopology
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void check_no_degenerate_faces(const TriangleMesh& tm,
                               const NamedParameters& np = parameters::default_values())
{
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  for (auto f : faces(tm))
    if (internal::is_degenerate_triangle(f, tm, np))
      internal::throw_input_error(Error_kind::degenerate_face, "degenerate face: face ",
                                  get(fim, f), " has zero area (its points are collinear)");
}

/// What `check_surface_mesh()` requires beyond a non-empty finite manifold triangle mesh.
struct Surface_requirements
{
  bool allow_degenerate_faces = true; ///< false: zero-area faces are rejected
  bool require_connected = false;     ///< true: more than one component is rejected
  bool require_closed = false;        ///< true: a boundary is rejected
};

namespace internal {

/// `check_triangle_mesh()` then `check_manifold()`, in one walk around each vertex when the mesh
/// passes both (`is_quickly_seen_manifold<true>()`); otherwise the two checks in turn, which name
/// the culprit.
template <class PolygonMesh, class NamedParameters>
void check_manifold_triangle_mesh(const PolygonMesh& pm, const NamedParameters& np)
{
  if (is_quickly_seen_manifold<true>(pm))
    return;
  check_triangle_mesh(pm, np);
  check_manifold(pm, np);
}

/// `check_surface_mesh()`, returning the topology summary when it had to compute one (for the
/// connected or closed requirements), so that a caller that needs it does not compute it again;
/// otherwise an empty summary.
template <class TriangleMesh, class NamedParameters>
Topology_summary<TriangleMesh> checked_topology_summary(const TriangleMesh& tm,
                                                        const std::string& caller,
                                                        const Surface_requirements& requirements,
                                                        const NamedParameters& np)
{
  try {
    check_not_empty(tm);
    // One walk accepts a manifold triangle mesh; otherwise the checks run in the documented
    // order, the first to fail naming the culprit.
    const bool manifold_triangle_mesh = is_quickly_seen_manifold<true>(tm);
    if (!manifold_triangle_mesh)
      check_triangle_mesh(tm, np);
    check_finite_coordinates(tm, np);
    if (!manifold_triangle_mesh)
      check_manifold(tm, np);
    check_no_removed_elements(tm);
    if (!requirements.allow_degenerate_faces)
      check_no_degenerate_faces(tm, np);
    if (!requirements.require_connected && !requirements.require_closed)
      return Topology_summary<TriangleMesh>();
    auto summary = compute_topology_summary<Topology_summary<TriangleMesh>>(tm, np, manifold_triangle_mesh);
    if (requirements.require_connected && summary.components.size() != 1)
      internal::throw_input_error(Error_kind::wrong_topology, "the mesh has ",
                                  summary.components.size(), " connected components; one is needed");
    if (requirements.require_closed && !summary.is_closed())
      internal::throw_input_error(Error_kind::wrong_topology, "the mesh has ",
                                  summary.boundaries.size(), " boundaries; a closed surface is needed");
    return summary;
  } catch (const Invalid_input& e) {
    if (caller.empty())
      throw;
    throw e.prefixed(caller + ": ");
  }
}

/// `check_surface_mesh()` with the name of the calling function: the message of the exception
/// starts with `caller` ("dual_mesh: not a triangle mesh: face 12 has 4 vertices"). The
/// package's functions check their input with it.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void check_surface_mesh(const TriangleMesh& tm, const std::string& caller,
                        const Surface_requirements& requirements = Surface_requirements(),
                        const NamedParameters& np = parameters::default_values())
{
  checked_topology_summary(tm, caller, requirements, np);
}

} // namespace internal

/// The entry check of the package's capabilities: `tm` is non-empty, a triangle mesh, with finite
/// coordinates, manifold, without isolated vertices, and meets `requirements`. The message of the
/// exception says what was found and where ("not a triangle mesh: face 12 has 4 vertices").
///
/// \ingroup PkgSmaTopology
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \smaTParamNP
/// \param tm the mesh to check (not modified)
/// \param requirements what is required beyond a non-empty finite manifold triangle mesh
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input of the kind of the first failed check, in the order: empty, not a
///         triangle mesh, non-finite, non-manifold, a `Surface_mesh` with removed elements not
///         yet collected (`bad_parameter`), degenerate face, wrong topology.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void check_surface_mesh(const TriangleMesh& tm,
                        const Surface_requirements& requirements = Surface_requirements(),
                        const NamedParameters& np = parameters::default_values())
{
  internal::checked_topology_summary(tm, std::string(), requirements, np);
}

/// Checks a polygon soup before it is made into a mesh, and throws `Invalid_input` at the first
/// problem, in this order: no polygon (`empty_mesh`); a polygon with fewer than three vertices,
/// an index out of range or a repeated vertex (`invalid_polygon`); a NaN or infinite coordinate
/// (`non_finite_coordinates`); an edge shared by more than two polygons (`non_manifold_edge`);
/// no consistent orientation (`not_orientable`); two polygons that traverse their common edge in
/// the same direction (`inconsistent_orientation`); a vertex whose polygons form more than one
/// fan (`non_manifold_vertex`). Indices in the messages are positions in `points` / `polygons`,
/// as in the file they came from. A soup that passes can be made into a manifold halfedge mesh by
/// `CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh()` without loss.
///
/// \tparam PointRange a random-access range of 3D points
/// \ingroup PkgSmaTopology
/// \tparam PolygonRange a random-access range of random-access ranges of integer indices
/// \param points the points of the soup
/// \param polygons the polygons, as indices into `points`
/// \pre nothing; O(n log n) for n polygon corners
template <class PointRange, class PolygonRange>
void check_polygon_soup(const PointRange& points, const PolygonRange& polygons)
{
  internal::check_soup_polygons(points, polygons);
  internal::check_soup_points_finite(points);
  const auto uses = internal::sorted_edge_uses(polygons);
  internal::check_edge_multiplicity(uses);
  internal::check_soup_orientation(polygons, uses);
  internal::check_soup_vertex_fans(points.size(), polygons, uses);
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_TOPOLOGY_H
