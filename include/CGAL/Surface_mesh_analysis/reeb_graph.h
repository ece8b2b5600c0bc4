// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_REEB_GRAPH_H
#define CGAL_SURFACE_MESH_ANALYSIS_REEB_GRAPH_H

/// \file reeb_graph.h
/// Reeb graphs of a scalar field on a triangle mesh (thesis Section 3.2, Definition 11):
/// - `pl_reeb_graph()`: the exact Reeb graph of the piecewise-linear field, from the order of
///   the vertices (ties by simulation of simplicity: vertices ordered by (f(v), index)); nodes
///   are the critical vertices, found from their lower and upper links; the mesh is not modified;
/// - `extended_reeb_graph()`: the extended Reeb graph of Section 3.2.1: slice the mesh by
///   iso-contours inserted as constraints (the mesh is modified), classify the regions between
///   contours, refine the slicing where a region has genus ≥ 1, and merge the chains of regular
///   regions into arcs. Each node and arc keeps its mesh region and its contours.
///
/// Proposition 6: on a closed connected surface of genus g the Reeb graph has g independent
/// cycles; with b ≥ 1 boundaries, g ≤ cycles ≤ 2g + b − 1. `Reeb_graph::cycle_count()` is the
/// first Betti number arcs − nodes + components.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/property_map_checks.h>
#include <CGAL/Surface_mesh_analysis/internal/point_array.h>
#include <CGAL/Surface_mesh_analysis/internal/reeb/extended_reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/internal/compiled/pl_reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/isocontours.h>
#include <CGAL/Surface_mesh_analysis/progress.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/functional/hash.hpp>
#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// What a node of a Reeb graph (or a region of an extended Reeb graph) is.
enum class Reeb_node_kind {
  minimum,  ///< no arc below: the level sets appear here
  maximum,  ///< no arc above: the level sets vanish here
  saddle,   ///< arcs below and above, at least three in all: level sets merge or split
  regular,  ///< a region of an extended Reeb graph with one contour below and one above
  component ///< a whole connected component that no contour crosses (both a minimum and a maximum)
};

/// A short stable name of a node kind.
/// \ingroup PkgSmaFieldsReeb
/// \param kind the kind
/// \returns "minimum", "maximum", "saddle", "regular" or "component"
inline const char* to_string(Reeb_node_kind kind)
{
  switch (kind) {
    case Reeb_node_kind::minimum: return "minimum";
    case Reeb_node_kind::maximum: return "maximum";
    case Reeb_node_kind::saddle: return "saddle";
    case Reeb_node_kind::regular: return "regular";
    case Reeb_node_kind::component: return "component";
  }
  return "unknown";
}

/// How a maximum or minimum area with several contours meets the rest of the surface (Section
/// 3.2.1: "a region with two boundary components with the same iso-value identifies either a
/// degenerate critical area of f, or a handle-like maximum or minimum critical point", told apart
/// by the inclusion relations of its contours).
///
/// On a surface we read the inclusion intrinsically: the contours of the area are nested when
/// each of them separates the rest of the surface, i.e. beyond each contour lies its own part of
/// the surface (a plateau with pits: the outer contour contains the pits' contours, and the area
/// is a non-isolated extremum, a crest or a crater rim); they are side by side, joined beyond the
/// area, when two of them lead to the same part (the two feet of an arch standing on the body):
/// the area is the top (or bottom) of a handle and lies on a cycle of the Reeb graph.
enum class Reeb_area_shape {
  simple,     ///< not a maximum or minimum area with two or more contours
  degenerate, ///< every contour separates: one contains all the others (non-isolated extremum)
  handle_like ///< two of its contours are joined beyond the area: the top or bottom of a handle
};

/// A short stable name of an area shape.
/// \ingroup PkgSmaFieldsReeb
/// \param shape the shape
/// \returns "simple", "degenerate" or "handle-like"
inline const char* to_string(Reeb_area_shape shape)
{
  switch (shape) {
    case Reeb_area_shape::simple: return "simple";
    case Reeb_area_shape::degenerate: return "degenerate";
    case Reeb_area_shape::handle_like: return "handle-like";
  }
  return "unknown";
}

/// A Reeb graph: nodes (critical points or critical areas) and arcs oriented by increasing f.
template <class TriangleMesh>
struct Reeb_graph
{
  /// Vertex of the mesh.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// The index that refers to nothing.
  static constexpr std::size_t none = std::size_t(-1);

  /// A node: a critical point (PL graph) or a critical area (extended Reeb graph).
  struct Node
  {
    Reeb_node_kind kind = Reeb_node_kind::regular; ///< minimum, maximum, saddle (or component)
    double value = 0;                               ///< f at the node (ER: mean f of its region)
    std::array<double, 3> position{{0, 0, 0}};      ///< the vertex, or the region's barycenter
    /// PL graph: the critical vertex; ER graph: null_vertex().
    vertex_descriptor vertex = boost::graph_traits<TriangleMesh>::null_vertex();
    /// ER graph: index of the critical region in `Extended_reeb_graph::regions`; PL: none.
    std::size_t region = none;
    /// PL graph: alternations between lower and upper neighbours around the vertex.
    int link_alternations = 0;
    /// ER graph: degenerate or handle-like for a maximum or minimum area with several contours
    /// (see `Reeb_area_shape`); `simple` otherwise and for the PL graph.
    Reeb_area_shape shape = Reeb_area_shape::simple;
  };

  /// An arc, from a lower to an upper node.
  struct Arc
  {
    std::size_t lower = 0; ///< index of the node below
    std::size_t upper = 0; ///< index of the node above
    /// Polyline from the lower node to the upper node (through the barycenters of the arc's
    /// regions and contours, or of groups of its vertices for the PL graph).
    std::vector<std::array<double, 3>> polyline;
    /// ER graph: regular regions along the arc, from below to above.
    std::vector<std::size_t> regions;
    /// ER graph: contours crossed by the arc, from below to above (indices into
    /// `Extended_reeb_graph::contours`); the first touches the lower node, the last the upper.
    std::vector<std::size_t> contours;
    /// PL graph: the regular vertices whose level-set component the arc represents.
    std::vector<vertex_descriptor> vertices;
  };

  std::vector<Node> nodes;      ///< the nodes
  std::vector<Arc> arcs;        ///< the arcs
  std::size_t components = 0;   ///< connected components of the graph (= of the mesh)

  /// \returns the number of independent cycles: arcs − nodes + components (the first Betti number)
  long cycle_count() const { return long(arcs.size()) - long(nodes.size()) + long(components); }
  /// \param kind a node kind
  /// \returns the number of nodes of that kind
  std::size_t count(Reeb_node_kind kind) const
  {
    return std::size_t(std::count_if(nodes.begin(), nodes.end(),
                                     [&](const Node& n) { return n.kind == kind; }));
  }
  /// \param i a node index
  /// \returns the number of arcs at node `i` (below + above)
  std::size_t degree(std::size_t i) const
  {
    std::size_t d = 0;
    for (const auto& a : arcs)
      d += (a.lower == i) + (a.upper == i);
    return d;
  }
  /// \returns the graph as a `boost::adjacency_list` (vertex i = node i, one edge per arc, in order)
  boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS> to_adjacency_list() const
  {
    boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS> g(nodes.size());
    for (const auto& a : arcs)
      boost::add_edge(a.lower, a.upper, g);
    return g;
  }
};

namespace internal {
namespace reeb {

/// Connected components of a node/arc graph.
inline std::size_t graph_components(std::size_t nodes,
                                    const std::vector<std::pair<std::size_t, std::size_t>>& arcs)
{
  Union_find uf(nodes);
  for (const auto& a : arcs)
    uf.unite(a.first, a.second);
  std::size_t c = 0;
  for (std::size_t i = 0; i < nodes; ++i)
    c += uf.find(i) == i;
  return c;
}

/// Degenerate or handle-like (Reeb_area_shape) for region `r` of an extended Reeb graph: the
/// parts of the surface beyond its contours are the classes of the other regions joined across
/// every contour that does not bound `r`; the contours are nested when they all lead to
/// different classes. O(regions + contours) per area.
template <class ER>
Reeb_area_shape area_shape(const ER& er, std::size_t r)
{
  Union_find beyond(er.regions.size());
  for (const auto& c : er.contours)
    if (c.below != r && c.above != r)
      beyond.unite(c.below, c.above);
  std::vector<std::size_t> parts;
  for (const auto& c : er.contours) {
    if (c.below == c.above) // a contour with r on both sides closes a loop through r by itself
      continue;
    if (c.below == r || c.above == r)
      parts.push_back(beyond.find(c.below == r ? c.above : c.below));
  }
  std::sort(parts.begin(), parts.end());
  const bool joined = std::adjacent_find(parts.begin(), parts.end()) != parts.end();
  return joined ? Reeb_area_shape::handle_like : Reeb_area_shape::degenerate;
}

template <class Graph>
void set_components(Graph& g)
{
  std::vector<std::pair<std::size_t, std::size_t>> arcs;
  for (const auto& a : g.arcs)
    arcs.push_back({a.lower, a.upper});
  g.components = graph_components(g.nodes.size(), arcs);
}

/// The input of the sweep (`compute_pl_reeb_graph()`) for `field` on `tm`: ranks by (f, index),
/// edges, triangles as edge triples, links around the vertices; also the vertices by index and
/// the field's values by index.
template <class TM, class VertexScalarMap, class VIM>
Pl_reeb_input pl_reeb_input(const TM& tm, const VertexScalarMap& field, const VIM& vim,
                            std::vector<typename boost::graph_traits<TM>::vertex_descriptor>& by_index,
                            std::vector<double>& value)
{
  using edge_descriptor = typename boost::graph_traits<TM>::edge_descriptor;
  const std::size_t n = num_vertices(tm);
  by_index.resize(n);
  value.resize(n);
  for (auto v : vertices(tm)) {
    by_index[get(vim, v)] = v;
    value[get(vim, v)] = get(field, v);
  }
  Pl_reeb_input in;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return value[a] < value[b] || (value[a] == value[b] && a < b);
  });
  in.rank.resize(n);
  for (std::size_t r = 0; r < n; ++r)
    in.rank[order[r]] = r;
  std::unordered_map<edge_descriptor, std::size_t, boost::hash<edge_descriptor>> edge_index;
  for (auto e : edges(tm)) {
    edge_index[e] = in.edges.size();
    in.edges.push_back({get(vim, source(e, tm)), get(vim, target(e, tm))});
  }
  for (auto f : faces(tm)) {
    std::array<std::size_t, 3> t;
    std::size_t i = 0;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      t[i++] = edge_index[edge(h, tm)];
    in.triangles.push_back(t);
  }
  in.link.resize(n);
  in.border.assign(n, false);
  for (auto v : vertices(tm)) {
    const std::size_t i = get(vim, v);
    auto start = halfedge(v, tm);
    for (auto h : CGAL::halfedges_around_target(v, tm))
      if (is_border(h, tm)) {
        in.border[i] = true;
        start = opposite(next(h, tm), tm);
      }
    for (auto h : CGAL::halfedges_around_target(start, tm))
      in.link[i].push_back(get(vim, source(h, tm)));
  }
  return in;
}

} // namespace reeb
} // namespace internal

/// \name The exact PL Reeb graph
/// @{

/// The Reeb graph of the piecewise-linear field `field` from the order of the vertices (see
/// `internal/reeb/pl_reeb_graph.h`). Critical vertices: an interior vertex whose link does not
/// alternate exactly twice between lower and upper neighbours, a border vertex whose link path
/// does not alternate exactly once. Nodes of degree 2 (one arc below and one above) are merged
/// into their arcs, so every node is a minimum, a maximum or a saddle; a monkey saddle of
/// multiplicity m has degree m + 2. Each arc lists the regular vertices it represents and a
/// polyline through the barycenters of groups of them.
///
/// \ingroup PkgSmaFieldsReeb
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam VertexScalarMap readable vertex property map with `double` values
/// \smaTParamNP
/// \param tm a manifold triangle mesh (not modified)
/// \param field the scalar field, finite
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the Reeb graph
/// \throws Invalid_input: the kinds of `check_surface_mesh()`; `bad_parameter` for a NaN or
///         infinite value. (`Internal_error` would signal an internal inconsistency.)
/// \note O((n + m) log m) amortized for m edges: union-find over edge pieces between critical
///       levels when there are at most 8m (edge, critical level) crossings, otherwise a sweep
///       with a link-cut tree (see `internal/reeb/pl_reeb_graph.h`); the mesh is not modified.
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
Reeb_graph<TriangleMesh> pl_reeb_graph(const TriangleMesh& tm, const VertexScalarMap& field,
                                       const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::reads_double<VertexScalarMap>,
                "pl_reeb_graph: the field must be a readable vertex property map with double values");
  using Traits = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename Traits::vertex_descriptor;
  internal::check_surface_mesh(tm, "pl_reeb_graph", Surface_requirements(), np);
  internal::check_scalar_field(tm, field, "pl_reeb_graph", np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto vpm = internal::vertex_point_map(tm, np);
  const std::size_t n = num_vertices(tm);
  std::vector<vertex_descriptor> by_index(n);
  std::vector<double> value(n);
  const internal::reeb::Pl_reeb_input in = internal::reeb::pl_reeb_input(tm, field, vim, by_index, value);
  const auto out = internal::compiled::compute_pl_reeb_graph(in);
  if (out.anomalies != 0) // never seen; a bug, not bad input: say so rather than answer wrongly
    throw Internal_error("pl_reeb_graph: internal error: " + std::to_string(out.anomalies) +
                           " arcs without exactly one end below and one above");

  // nodes, arcs; then merge the nodes of degree 2
  const auto point_of = [&](std::size_t i) {
    return internal::to_array(get(vpm, by_index[i]));
  };
  const std::size_t k = out.critical.size();
  std::vector<std::size_t> down(k, 0), up(k, 0);
  for (const auto& a : out.arcs) {
    ++up[a.lower];
    ++down[a.upper];
  }
  // chains: follow each arc upwards through degree-2 nodes
  std::vector<bool> kept(k);
  for (std::size_t j = 0; j < k; ++j)
    kept[j] = !(down[j] == 1 && up[j] == 1);
  std::vector<std::size_t> arc_above(k, std::size_t(-1)); // for degree-2 nodes: the arc above
  for (std::size_t a = 0; a < out.arcs.size(); ++a)
    if (!kept[out.arcs[a].lower])
      arc_above[out.arcs[a].lower] = a;
  Reeb_graph<TriangleMesh> g;
  std::vector<std::size_t> node_of(k, Reeb_graph<TriangleMesh>::none);
  for (std::size_t j = 0; j < k; ++j) {
    if (!kept[j])
      continue;
    node_of[j] = g.nodes.size();
    typename Reeb_graph<TriangleMesh>::Node node;
    const std::size_t vi = out.critical[j];
    node.vertex = by_index[vi];
    node.value = value[vi];
    node.position = point_of(vi);
    node.link_alternations = out.link_changes[j];
    node.kind = down[j] == 0 ? (up[j] == 0 ? Reeb_node_kind::component : Reeb_node_kind::minimum)
                             : (up[j] == 0 ? Reeb_node_kind::maximum : Reeb_node_kind::saddle);
    g.nodes.push_back(node);
  }
  for (std::size_t a = 0; a < out.arcs.size(); ++a) {
    if (!kept[out.arcs[a].lower])
      continue; // a continuation, reached from below
    typename Reeb_graph<TriangleMesh>::Arc arc;
    arc.lower = node_of[out.arcs[a].lower];
    std::vector<std::size_t> vs;
    std::size_t cur = a;
    for (std::size_t guard = 0; guard <= out.arcs.size(); ++guard) {
      const auto& piece = out.arcs[cur];
      vs.insert(vs.end(), piece.vertices.begin(), piece.vertices.end());
      if (kept[piece.upper]) {
        arc.upper = node_of[piece.upper];
        break;
      }
      vs.push_back(out.critical[piece.upper]); // a merged regular node
      cur = arc_above[piece.upper];
    }
    std::sort(vs.begin(), vs.end(), [&](std::size_t x, std::size_t y) { return in.rank[x] < in.rank[y]; });
    for (std::size_t i : vs)
      arc.vertices.push_back(by_index[i]);
    // polyline: lower node, barycenters of up to 8 groups of vertices by rank, upper node
    arc.polyline.push_back(g.nodes[arc.lower].position);
    const std::size_t groups = (std::min)(std::size_t(8), vs.size());
    for (std::size_t q = 0; q < groups; ++q) {
      const std::size_t b = q * vs.size() / groups, e = (q + 1) * vs.size() / groups;
      std::array<double, 3> c{{0, 0, 0}};
      for (std::size_t i = b; i < e; ++i) {
        const auto p = point_of(vs[i]);
        for (int d = 0; d < 3; ++d)
          c[std::size_t(d)] += p[std::size_t(d)] / double(e - b);
      }
      arc.polyline.push_back(c);
    }
    arc.polyline.push_back(g.nodes[arc.upper].position);
    g.arcs.push_back(std::move(arc));
  }
  internal::reeb::set_components(g);
  return g;
}

/// @}

/// \name The extended Reeb graph by slicing
/// @{

/// One curve of a contour inserted by `extended_reeb_graph()`.
template <class TriangleMesh>
struct Reeb_contour
{
  std::size_t level = 0;                   ///< index into `Extended_reeb_graph::levels`
  Isocontour_curve<TriangleMesh> curve;    ///< its halfedges (region below on their left)
  std::size_t below = 0;                   ///< the region below it
  std::size_t above = 0;                   ///< the region above it
  std::array<double, 3> barycenter{{0, 0, 0}}; ///< mean of its vertices
};

/// One region of the sliced mesh: a connected set of faces between two consecutive levels.
template <class TriangleMesh>
struct Reeb_region
{
  std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor> faces; ///< its faces
  std::vector<std::size_t> contours_below; ///< its contours lying below it
  std::vector<std::size_t> contours_above; ///< its contours lying above it
  long euler_characteristic = 0;          ///< χ of the region as a surface
  std::size_t boundary_components = 0;    ///< b̃: boundary cycles (contours and mesh border)
  long genus = 0;                         ///< (2 − χ − b̃)/2
  Reeb_node_kind kind = Reeb_node_kind::regular; ///< classification (Section 3.2.1)
  /// A maximum or minimum area with two or more contours (degenerate or handle-like in the
  /// thesis' terms, told apart by `shape`).
  bool multiple_contours = false;
  /// Degenerate or handle-like when `multiple_contours`, `simple` otherwise.
  Reeb_area_shape shape = Reeb_area_shape::simple;
  double value = 0;                        ///< mean f over its vertices
  std::array<double, 3> barycenter{{0, 0, 0}}; ///< area-weighted barycenter
  std::size_t node = Reeb_graph<TriangleMesh>::none; ///< its node in the merged graph, if critical
  std::size_t arc = Reeb_graph<TriangleMesh>::none;  ///< its arc in the merged graph, if regular
};

/// What `extended_reeb_graph()` returns.
template <class TriangleMesh>
struct Extended_reeb_graph
{
  std::vector<double> levels;                          ///< all inserted levels, sorted
  std::vector<Reeb_contour<TriangleMesh>> contours;    ///< every contour curve
  std::vector<Reeb_region<TriangleMesh>> regions;      ///< every region (the ER graph's points)
  /// The merged Reeb graph: nodes = critical regions, arcs = chains of regular regions.
  Reeb_graph<TriangleMesh> graph;
  std::size_t refinement_rounds = 0;                   ///< rounds of refinement done
  std::size_t regions_with_genus = 0;                  ///< regions still of genus ≥ 1 at the end
  /// The ER graph as a bipartite graph: vertices 0 … R−1 the regions, R … R+C−1 the contours
  /// (connecting points), one edge between each contour and each of its two regions.
  /// \returns the bipartite graph
  boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> er_graph() const
  {
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> g(regions.size() + contours.size());
    for (std::size_t c = 0; c < contours.size(); ++c) {
      boost::add_edge(contours[c].below, regions.size() + c, g);
      boost::add_edge(contours[c].above, regions.size() + c, g);
    }
    return g;
  }
};

/// Options of `extended_reeb_graph()`.
struct Extended_reeb_options
{
  /// Number of uniformly spaced levels of the first slicing (strictly between vertex values,
  /// see `levels_between_vertex_values()`); ignored when `levels` is not empty.
  int level_count = 16;
  /// Explicit levels of the first slicing (finite, distinct; they may hit vertex values).
  std::vector<double> levels;
  /// Rounds of refinement allowed: each round adds one level inside every region of genus ≥ 1.
  int max_refinement_rounds = 32;
};

/// The extended Reeb graph of `field` (Section 3.2.1). Inserts the contours of the levels into
/// `tm` (the mesh is modified, `field` is written for the new vertices), labels the regions
/// between them, computes their χ, boundary count and genus, inserts one more level in the
/// middle of the vertex values of every region of genus ≥ 1 until none is left (or
/// `max_refinement_rounds`), classifies the regions and merges chains of regular regions into
/// arcs. Every level chosen by the function lies strictly between vertex values, so contours
/// never touch a vertex.
///
/// \tparam VertexScalarMap read-write vertex property map (double) that grows with the mesh
/// \param np optional `vertex_point_map`, `geom_traits`, `vertex_index_map`, `face_index_map`
/// \throws Invalid_input: the kinds of `insert_isocontours()`; `bad_parameter` when
///         `level_count` < 1 and no level is given; `Operation_cancelled` when the callback
///         returns false.
/// \note O(R (n log n + K)) for R rounds: each round re-labels the regions.
namespace internal {
namespace reeb {

// The regions between the contours inserted so far, with their χ and boundary count; returns
// the regions of genus ≥ 1.
template <class TriangleMesh>
std::vector<std::size_t> label_regions(
    const TriangleMesh& tm, const std::vector<Isocontour<TriangleMesh>>& all_contours,
    std::unordered_map<typename boost::graph_traits<TriangleMesh>::face_descriptor, std::size_t,
                       boost::hash<typename boost::graph_traits<TriangleMesh>::face_descriptor>>& region_of,
    std::vector<std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>>& regions,
    std::vector<long>& chi, std::vector<std::size_t>& boundaries)
{
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  std::unordered_set<halfedge_descriptor, boost::hash<halfedge_descriptor>> cuts;
  for (const auto& c : all_contours)
    for (const auto& curve : c.curves)
      cuts.insert(curve.halfedges.begin(), curve.halfedges.end());
  regions = face_regions(tm, cuts, region_of);
  chi.assign(regions.size(), 0);
  boundaries.assign(regions.size(), 0);
  std::vector<std::size_t> with_genus;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    region_topology(tm, regions[r], r, region_of, chi[r], boundaries[r]);
    if ((2 - chi[r] - long(boundaries[r])) / 2 >= 1)
      with_genus.push_back(r);
  }
  return with_genus;
}

// One new level per region of genus >= 1: between the median of its vertex values and the next
// value the field takes anywhere (so it never touches a vertex). Sorted, without duplicates.
template <class TriangleMesh, class VertexScalarMap>
std::vector<double> refinement_levels(
    const TriangleMesh& tm, const VertexScalarMap& field,
    const std::vector<std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>>& regions,
    const std::vector<std::size_t>& with_genus)
{
  std::vector<double> all_values;
  for (auto v : vertices(tm))
    all_values.push_back(get(field, v));
  std::sort(all_values.begin(), all_values.end());
  all_values.erase(std::unique(all_values.begin(), all_values.end()), all_values.end());
  std::vector<double> next_levels;
  for (std::size_t r : with_genus) {
    std::vector<double> vals;
    for (auto f : regions[r])
      for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
        vals.push_back(get(field, target(h, tm)));
    std::sort(vals.begin(), vals.end());
    vals.erase(std::unique(vals.begin(), vals.end()), vals.end());
    if (vals.size() < 3)
      continue; // only contour values: cannot be cut further
    // from the median outwards, the first value followed by a gap that holds a double
    const std::size_t mid = (vals.size() - 1) / 2;
    for (std::size_t step = 0; step <= mid + 1; ++step) {
      bool placed = false;
      for (int sign : {+1, -1}) {
        const long i = long(mid) + sign * long(step);
        if (i < 1 || i + 1 >= long(vals.size()))
          continue; // never the region's extreme values (its contour levels)
        const double m = vals[std::size_t(i)];
        auto it = std::upper_bound(all_values.begin(), all_values.end(), m);
        if (it == all_values.end())
          continue;
        const double level = m + (*it - m) / 2;
        if (m < level && level < *it) {
          next_levels.push_back(level);
          placed = true;
          break;
        }
      }
      if (placed)
        break;
    }
  }
  std::sort(next_levels.begin(), next_levels.end());
  next_levels.erase(std::unique(next_levels.begin(), next_levels.end()), next_levels.end());
  return next_levels;
}

// The sorted levels and the contours of `er`, each with its level index, its two regions and
// the barycenter of its vertices.
template <class TriangleMesh, class PointOf, class RegionOf>
void set_er_contours(const TriangleMesh& tm, const std::vector<Isocontour<TriangleMesh>>& all_contours,
                     const RegionOf& region_of, const PointOf& point_of, Extended_reeb_graph<TriangleMesh>& er)
{
  for (const auto& c : all_contours)
    er.levels.push_back(c.value);
  std::sort(er.levels.begin(), er.levels.end());
  for (const auto& c : all_contours) {
    const std::size_t level =
        std::size_t(std::lower_bound(er.levels.begin(), er.levels.end(), c.value) - er.levels.begin());
    for (const auto& curve : c.curves) {
      Reeb_contour<TriangleMesh> rc;
      rc.level = level;
      rc.curve.closed = curve.closed;
      for (auto h : curve.halfedges) // not `rc.curve = curve`: GCC 12's -Wnonnull false positive
        rc.curve.halfedges.push_back(h);
      rc.below = region_of.at(face(curve.halfedges.front(), tm));
      rc.above = region_of.at(face(opposite(curve.halfedges.front(), tm), tm));
      for (auto h : curve.halfedges) {
        const auto p = point_of(source(h, tm));
        for (int d = 0; d < 3; ++d)
          rc.barycenter[std::size_t(d)] += p[std::size_t(d)] / double(curve.halfedges.size());
      }
      er.contours.push_back(std::move(rc));
    }
  }
}

// The regions of `er`: faces, topology, area barycenter, mean field value.
template <class TriangleMesh, class VertexScalarMap, class PointOf>
void set_er_regions(const TriangleMesh& tm, const VertexScalarMap& field,
                    const std::vector<std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>>& regions,
                    const std::vector<long>& chi, const std::vector<std::size_t>& boundaries,
                    const PointOf& point_of, Extended_reeb_graph<TriangleMesh>& er)
{
  er.regions.resize(regions.size());
  for (std::size_t r = 0; r < regions.size(); ++r) {
    auto& R = er.regions[r];
    R.faces = regions[r];
    R.euler_characteristic = chi[r];
    R.boundary_components = boundaries[r];
    R.genus = (2 - chi[r] - long(boundaries[r])) / 2;
    double area = 0, sum = 0;
    std::size_t count = 0;
    for (auto f : R.faces) {
      auto h = halfedge(f, tm);
      const auto a = point_of(source(h, tm)), b = point_of(target(h, tm)), c = point_of(target(next(h, tm), tm));
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      const double cr[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      const double A = 0.5 * std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
      for (int d = 0; d < 3; ++d)
        R.barycenter[std::size_t(d)] += A * (a[std::size_t(d)] + b[std::size_t(d)] + c[std::size_t(d)]) / 3;
      area += A;
      for (auto hv : CGAL::halfedges_around_face(h, tm)) {
        sum += get(field, target(hv, tm));
        ++count;
      }
    }
    if (area > 0)
      for (double& x : R.barycenter)
        x /= area;
    R.value = count ? sum / double(count) : 0;
  }
}

// Links regions and contours, and classifies every region (minimum, maximum, regular, saddle,
// component) and the shape of the areas with several contours.
template <class TriangleMesh>
void classify_er_regions(Extended_reeb_graph<TriangleMesh>& er)
{
  for (std::size_t c = 0; c < er.contours.size(); ++c) {
    er.regions[er.contours[c].below].contours_above.push_back(c);
    er.regions[er.contours[c].above].contours_below.push_back(c);
  }
  for (auto& R : er.regions) {
    const std::size_t down = R.contours_below.size(), up = R.contours_above.size();
    if (down == 0 && up == 0)
      R.kind = Reeb_node_kind::component;
    else if (down == 0)
      R.kind = Reeb_node_kind::minimum;
    else if (up == 0)
      R.kind = Reeb_node_kind::maximum;
    else if (down == 1 && up == 1 && R.genus == 0) {
      const bool closed_below = er.contours[R.contours_below[0]].curve.closed;
      const bool closed_above = er.contours[R.contours_above[0]].curve.closed;
      const std::size_t expected = closed_below ? 2 : 1;
      R.kind = (closed_below == closed_above && R.boundary_components == expected)
                   ? Reeb_node_kind::regular
                   : Reeb_node_kind::saddle;
    } else
      R.kind = Reeb_node_kind::saddle;
    R.multiple_contours = (R.kind == Reeb_node_kind::minimum && up >= 2) ||
                          (R.kind == Reeb_node_kind::maximum && down >= 2);
  }
  for (std::size_t r = 0; r < er.regions.size(); ++r)
    if (er.regions[r].multiple_contours)
      er.regions[r].shape = area_shape(er, r);
}

// The merged graph of `er`: one node per critical region, one arc from each critical region
// upwards through each contour above it, across the chain of regular regions.
template <class TriangleMesh>
void merge_regular_regions(Extended_reeb_graph<TriangleMesh>& er)
{
  auto& g = er.graph;
  for (std::size_t r = 0; r < er.regions.size(); ++r) {
    auto& R = er.regions[r];
    if (R.kind == Reeb_node_kind::regular)
      continue;
    R.node = g.nodes.size();
    typename Reeb_graph<TriangleMesh>::Node node;
    node.kind = R.kind;
    node.value = R.value;
    node.position = R.barycenter;
    node.region = r;
    node.shape = R.shape;
    g.nodes.push_back(node);
  }
  for (std::size_t r = 0; r < er.regions.size(); ++r) {
    if (er.regions[r].kind == Reeb_node_kind::regular)
      continue;
    for (std::size_t c0 : er.regions[r].contours_above) {
      typename Reeb_graph<TriangleMesh>::Arc arc;
      arc.lower = er.regions[r].node;
      arc.polyline.push_back(er.regions[r].barycenter);
      std::size_t c = c0;
      for (std::size_t guard = 0; guard <= er.regions.size(); ++guard) {
        arc.contours.push_back(c);
        arc.polyline.push_back(er.contours[c].barycenter);
        const std::size_t next_region = er.contours[c].above;
        auto& R = er.regions[next_region];
        if (R.kind != Reeb_node_kind::regular) {
          arc.upper = R.node;
          arc.polyline.push_back(R.barycenter);
          break;
        }
        R.arc = g.arcs.size();
        arc.regions.push_back(next_region);
        arc.polyline.push_back(R.barycenter);
        c = R.contours_above.front();
      }
      g.arcs.push_back(std::move(arc));
    }
  }
  set_components(g);
}

} // namespace reeb
} // namespace internal

/// The extended Reeb graph of `field` (Section 3.2.1). Inserts the contours of the levels into
/// `tm` (the mesh is modified, `field` is written for the new vertices), labels the regions
/// between them, computes their χ, boundary count and genus, inserts one more level in the
/// middle of the vertex values of every region of genus ≥ 1 until none is left (or
/// `max_refinement_rounds`), classifies the regions and merges chains of regular regions into
/// arcs. Every level chosen by the function lies strictly between vertex values, so contours
/// never touch a vertex.
///
/// \ingroup PkgSmaFieldsReeb
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` and `FaceListGraph`
/// \tparam VertexScalarMap read-write vertex property map (double) that grows with the mesh
/// \smaTParamNP
/// \param tm a manifold triangle mesh with no zero-area face (modified: the contours are inserted)
/// \param field the scalar field, finite; written for the new vertices
/// \param options the levels and the refinement rounds
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointWritable
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
///   \smaParamCallbackExtra{round r of the slicing covers [1 − 2^−r\, 1 − 2^−(r+1)]; after a cancellation the mesh holds the contours inserted so far}
/// \cgalNamedParamsEnd
///
/// \returns the extended Reeb graph
/// \throws Invalid_input: the kinds of `insert_isocontours()`; `bad_parameter` when
///         `level_count` < 1 and no level is given; `Operation_cancelled` when the callback
///         returns false.
/// \note O(R (n log n + K)) for R rounds: each round re-labels the regions.
template <class TriangleMesh, class VertexScalarMap,
          class NamedParameters = parameters::Default_named_parameters>
Extended_reeb_graph<TriangleMesh>
extended_reeb_graph(TriangleMesh& tm, VertexScalarMap field,
                    const Extended_reeb_options& options = Extended_reeb_options(),
                    const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::reads_double<VertexScalarMap> && internal::writes_double<VertexScalarMap>,
                "extended_reeb_graph: the scalar field must be a read-write vertex property map with double values");
  using Traits = boost::graph_traits<TriangleMesh>;
  using face_descriptor = typename Traits::face_descriptor;
  const std::string caller = "extended_reeb_graph";
  Surface_requirements requirements;
  requirements.allow_degenerate_faces = false;
  internal::check_surface_mesh(tm, caller, requirements, np);
  internal::check_scalar_field(tm, field, caller, np);
  if (options.levels.empty() && options.level_count < 1)
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": level_count is ",
                                options.level_count, "; at least one level is needed");
  if (!options.levels.empty())
    internal::reeb::check_levels(options.levels, caller);
  auto vpm = internal::vertex_point_map(tm, np);
  const auto point_of = [&](typename Traits::vertex_descriptor v) { return internal::to_array(get(vpm, v)); };

  Extended_reeb_graph<TriangleMesh> er;
  std::vector<double> next_levels =
      options.levels.empty() ? levels_between_vertex_values(tm, field, options.level_count) : options.levels;
  std::vector<Isocontour<TriangleMesh>> all_contours;
  std::unordered_map<face_descriptor, std::size_t, boost::hash<face_descriptor>> region_of;
  std::vector<std::vector<face_descriptor>> regions;
  std::vector<long> chi;
  std::vector<std::size_t> boundaries;

  // progress: round r spans [1 - 2^-r, 1 - 2^-(r+1)], 90% of it for its contours
  constexpr std::size_t progress_units = std::size_t(1) << 30;
  const Progress_callback callback = internal::progress_callback(np);
  internal::Progress_reporter reporter(callback, progress_units, caller);
  std::size_t reported = 0;
  const auto report = [&](double fraction) {
    const std::size_t target = (std::min)(progress_units, std::size_t(fraction * double(progress_units)));
    if (target > reported) {
      reporter.advance(target - reported);
      reported = target;
    }
  };
  for (int round = 0;; ++round) {
    const double round_begin = 1 - std::ldexp(1.0, -round), round_end = 1 - std::ldexp(1.0, -round - 1);
    if (!next_levels.empty()) {
      Progress_callback each_level;
      if (callback)
        each_level = [&](double x) {
          report(round_begin + 0.9 * (round_end - round_begin) * x);
          return true;
        };
      // the mesh and the field were checked at the entry; insertion keeps them valid
      auto inserted = internal::reeb::insert_isocontours_unchecked(tm, field, next_levels,
                                                                   Isocontour_options<TriangleMesh>(), each_level,
                                                                   np, caller);
      for (auto& c : inserted.contours)
        all_contours.push_back(std::move(c));
    }
    const std::vector<std::size_t> with_genus =
        internal::reeb::label_regions(tm, all_contours, region_of, regions, chi, boundaries);
    report(round_end);
    er.refinement_rounds = std::size_t(round);
    er.regions_with_genus = with_genus.size();
    if (with_genus.empty() || round >= options.max_refinement_rounds)
      break;
    next_levels = internal::reeb::refinement_levels(tm, field, regions, with_genus);
    if (next_levels.empty())
      break;
  }
  internal::reeb::set_er_contours(tm, all_contours, region_of, point_of, er);
  internal::reeb::set_er_regions(tm, field, regions, chi, boundaries, point_of, er);
  internal::reeb::classify_er_regions(er);
  internal::reeb::merge_regular_regions(er);
  reporter.finish();
  return er;
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_REEB_GRAPH_H
