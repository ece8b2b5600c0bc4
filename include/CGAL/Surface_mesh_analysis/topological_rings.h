// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_TOPOLOGICAL_RINGS_H
#define CGAL_SURFACE_MESH_ANALYSIS_TOPOLOGICAL_RINGS_H

/// \file topological_rings.h
/// Reeb graph from curvature extrema (thesis Sections 3.3–3.4): topological rings grown one edge
/// at a time from representative vertices (the seeds), at once from all of them; union, split and
/// termination events make the nodes, and the rings between two events make an arc drawn through
/// the rings' centroids. Proposition 8: the graph is the Reeb graph of the minimum topological
/// distance from the seeds (`topological_distance_field()` in scalar_fields.h). It depends on the
/// connectivity only, hence it is invariant under every affine map of the mesh.
///
/// The graph is built as that quotient (see `internal/reeb/ring_expansion.h`): the rings are the
/// level sets at integer levels, and between two consecutive levels each connected piece of the
/// level sets (a "band" of triangles) is one arc of the quotient. A ring that meets the next one
/// on both sides of a hole is therefore joined to it twice. A ring collapsed to a point would
/// still lose a cycle where it carries a handle itself (its neighbourhood has genus ≥ 1, the
/// test of Section 3.2.1 for regions); such a ring is refined: its vertices become events one
/// at a time, in the order of their indices (simulation of simplicity). Then on a closed surface
/// the graph has as many independent cycles as the surface has handles (Proposition 6). On a
/// surface with border the genus test counts bands, not boundary curves, and may miss a handle:
/// g ≤ cycles ≤ 2g + b − 1 is not guaranteed there.
///
/// Seeds (Section 3.3: the centroids of the high-curvature regions) are given, or computed from
/// the blowing-bubbles classification by `bubble_seeds()`.
///
/// Decision where the thesis is silent: a ring that terminates gives an end node, so that every
/// arc has two ends and the graph is the Reeb graph of Proposition 8 (the thesis draws no branch
/// for a ring that terminates without a union or a split; drop such arcs with
/// `Topological_ring_graph::is_bare_termination()` if that is wanted).

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/point_array.h>
#include <CGAL/Surface_mesh_analysis/internal/reeb/pl_reeb_types.h>
#include <CGAL/Surface_mesh_analysis/internal/reeb/ring_expansion.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <deque>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// The graph of `topological_ring_graph()`.
template <class TriangleMesh>
struct Topological_ring_graph
{
  /// Vertex of the mesh.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// The index that refers to nothing.
  static constexpr std::size_t none = std::size_t(-1);

  /// What a node is.
  enum class Node_kind {
    terminal,  ///< a representative vertex (a seed; adjacent seeds share one ring and one node)
    branching, ///< rings collided (union) and/or a ring met itself (split), at a ring or at a
               ///< vertex of a refined ring
    end        ///< a ring that could not expand any more (termination) and is no union
  };
  /// A node of the graph: a seed or an event of the ring expansion.
  struct Node
  {
    Node_kind kind = Node_kind::terminal;   ///< the kind
    std::size_t level = 0;                  ///< ring index (topological distance) of the event
    std::array<double, 3> position{{0, 0, 0}}; ///< seed point, or centroid of the rings involved
    vertex_descriptor seed = boost::graph_traits<TriangleMesh>::null_vertex(); ///< terminal only
    std::vector<std::size_t> rings;         ///< the ring of the event (or of the seed)
  };
  /// An arc: consecutive rings between two events.
  struct Arc
  {
    std::size_t from = 0;                    ///< node where the arc starts (lower level)
    std::size_t to = 0;                      ///< node where it ends
    std::vector<std::size_t> rings;          ///< its regular rings, in order (may be empty)
    std::vector<std::array<double, 3>> polyline; ///< from, ring centroids, to
  };

  /// Every ring: its vertices (each vertex reached from a seed is in exactly one ring).
  std::vector<std::vector<vertex_descriptor>> rings;
  std::vector<std::size_t> ring_level;          ///< ring index of each ring
  std::vector<std::array<double, 3>> ring_centroid; ///< centroid of each ring's vertices
  std::vector<Node> nodes;                      ///< nodes
  std::vector<Arc> arcs;                        ///< arcs
  std::size_t unions = 0;        ///< rings joined to two or more bands below (rings collided)
  std::size_t splits = 0;        ///< rings joined to two or more bands above (a ring split)
  std::size_t terminations = 0;  ///< rings that terminated
  std::size_t unreached = 0;     ///< vertices of components without a seed (in no ring)
  /// Rings whose neighbourhood carries a handle, swept one vertex at a time (see the file).
  std::size_t refined_rings = 0;
  std::size_t components = 0;    ///< connected components of the graph

  /// \returns the number of independent cycles of the graph: arcs − nodes + components
  long cycle_count() const { return long(arcs.size()) - long(nodes.size()) + long(components); }
  /// \param arc the index of an arc in `arcs`
  /// \returns true for an arc from a terminal node straight to an end node (no union nor split on it)
  bool is_bare_termination(std::size_t arc) const
  {
    return nodes[arcs[arc].from].kind == Node_kind::terminal && nodes[arcs[arc].to].kind == Node_kind::end;
  }
};

/// Grows topological rings from `seeds` at once and returns the graph of their union, split and
/// termination events (Sections 3.3–3.4).
/// \ingroup PkgSmaFieldsReeb
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm a manifold triangle mesh (not modified)
/// \param seeds representative vertices (for example the centroids of high-curvature regions,
///        see `region_representative()`); duplicates are ignored
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the graph of the rings' events
/// \pre every seed is a vertex of `tm`
/// \throws Invalid_input: the kinds of `check_surface_mesh()`; `bad_parameter` when `seeds` is
///         empty. O((n + m) log m) amortized for m edges (plus O(degree) per edge lookup).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Topological_ring_graph<TriangleMesh> topological_ring_graph(
    const TriangleMesh& tm,
    const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& seeds,
    const NamedParameters& np = parameters::default_values())
{
  using G = Topological_ring_graph<TriangleMesh>;
  internal::check_surface_mesh(tm, "topological_ring_graph", Surface_requirements(), np);
  if (seeds.empty())
    internal::throw_input_error(Error_kind::bad_parameter,
                                "topological_ring_graph: no representative vertex (seed) given");
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto vpm = internal::vertex_point_map(tm, np);
  const std::size_t n = num_vertices(tm);
  std::vector<typename G::vertex_descriptor> by_index(n);
  std::vector<std::vector<std::size_t>> adjacency(n);
  for (auto v : vertices(tm)) {
    by_index[get(vim, v)] = v;
    for (auto w : CGAL::vertices_around_target(v, tm))
      adjacency[get(vim, v)].push_back(get(vim, w));
  }
  std::vector<std::array<std::size_t, 3>> triangles;
  triangles.reserve(num_faces(tm));
  for (auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    triangles.push_back({get(vim, source(h, tm)), get(vim, target(h, tm)), get(vim, target(next(h, tm), tm))});
  }
  std::vector<std::size_t> s;
  for (auto v : seeds)
    s.push_back(get(vim, v));
  const auto out = internal::reeb::expand_rings(adjacency, triangles, s);
  const auto point = [&](std::size_t i) {
    return internal::to_array(get(vpm, by_index[i]));
  };
  G g;
  for (std::size_t r = 0; r < out.rings.size(); ++r) {
    std::vector<typename G::vertex_descriptor> ring;
    std::array<double, 3> c{{0, 0, 0}};
    for (std::size_t v : out.rings[r]) {
      ring.push_back(by_index[v]);
      const auto p = point(v);
      for (int d = 0; d < 3; ++d)
        c[std::size_t(d)] += p[std::size_t(d)] / double(out.rings[r].size());
    }
    g.rings.push_back(std::move(ring));
    g.ring_level.push_back(out.ring_level[r]);
    g.ring_centroid.push_back(c);
  }
  for (const auto& node : out.nodes) {
    typename G::Node gn;
    gn.kind = node.kind == internal::reeb::Ring_expansion_output::seed
                  ? G::Node_kind::terminal
                  : (node.kind == internal::reeb::Ring_expansion_output::branching ? G::Node_kind::branching
                                                                                  : G::Node_kind::end);
    gn.level = node.level;
    gn.rings = node.rings;
    if (gn.kind == G::Node_kind::terminal) {
      gn.seed = by_index[out.rings[node.rings.front()].front()];
      gn.position = point(out.rings[node.rings.front()].front());
    } else if (node.vertex != std::size_t(-1)) {
      gn.position = point(node.vertex); // an event at one vertex of a refined ring
    } else {
      for (std::size_t r : node.rings)
        for (int d = 0; d < 3; ++d)
          gn.position[std::size_t(d)] += g.ring_centroid[r][std::size_t(d)] / double(node.rings.size());
    }
    g.nodes.push_back(gn);
  }
  for (const auto& arc : out.arcs) {
    typename G::Arc ga;
    ga.from = arc.from;
    ga.to = arc.to;
    ga.rings = arc.rings;
    ga.polyline.push_back(g.nodes[arc.from].position);
    for (std::size_t r : arc.rings)
      ga.polyline.push_back(g.ring_centroid[r]);
    ga.polyline.push_back(g.nodes[arc.to].position);
    g.arcs.push_back(std::move(ga));
  }
  g.unions = out.unions;
  g.splits = out.splits;
  g.terminations = out.terminations;
  g.refined_rings = std::size_t(std::count(out.refined.begin(), out.refined.end(), char(1)));
  for (std::size_t v = 0; v < n; ++v)
    g.unreached += out.ring_of[v] == std::size_t(-1);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const auto& a : g.arcs)
    pairs.push_back({a.from, a.to});
  internal::reeb::Union_find uf(g.nodes.size());
  for (const auto& p : pairs)
    uf.unite(p.first, p.second);
  for (std::size_t i = 0; i < g.nodes.size(); ++i)
    g.components += uf.find(i) == i;
  return g;
}

/// The representative vertex of a region (Section 3.3: "the farthest vertex from the region
/// boundary" in topological distance): breadth-first search inside the region from its vertices
/// that have a neighbour outside it (or lie on the mesh border); the last vertex reached. When
/// the region has no such vertex (it is a whole component), its first vertex.
/// \ingroup PkgSmaFieldsReeb
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param region the vertices of the region, connected through mesh edges
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
///
/// \returns the representative vertex
/// \pre the vertices of `region` are vertices of `tm`
/// \throws Invalid_input (`bad_parameter`) when `region` is empty. O(size of the region).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
typename boost::graph_traits<TriangleMesh>::vertex_descriptor region_representative(
    const TriangleMesh& tm,
    const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& region,
    const NamedParameters& np = parameters::default_values())
{
  if (region.empty())
    internal::throw_input_error(Error_kind::bad_parameter, "region_representative: empty region");
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  std::vector<char> in(num_vertices(tm), 0);
  std::vector<long> dist(num_vertices(tm), -1);
  for (auto v : region)
    in[get(vim, v)] = 1;
  std::deque<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> queue;
  for (auto v : region) {
    bool boundary = is_border(v, tm) != boost::none;
    for (auto w : CGAL::vertices_around_target(v, tm))
      boundary = boundary || !in[get(vim, w)];
    if (boundary && dist[get(vim, v)] < 0) {
      dist[get(vim, v)] = 0;
      queue.push_back(v);
    }
  }
  if (queue.empty())
    return region.front();
  auto last = queue.front();
  while (!queue.empty()) {
    last = queue.front();
    queue.pop_front();
    for (auto w : CGAL::vertices_around_target(last, tm))
      if (in[get(vim, w)] && dist[get(vim, w)] < 0) {
        dist[get(vim, w)] = dist[get(vim, last)] + 1;
        queue.push_back(w);
      }
  }
  return last;
}

/// Representative vertices (seeds) from the blowing-bubbles classification, Section 3.3 step 1:
/// the high-curvature regions are the connected components (through mesh edges) of the vertices
/// whose label at scale `scale` is one of `labels` (the thesis's red areas: tips, the ends of
/// protrusions); each region gives its `region_representative()`, the vertex farthest from the
/// region's boundary ("the centroid of Γ_i"). Regions are listed by their smallest vertex index.
///
/// \tparam Classification `Bubble_classification` of blowing_bubbles.h (include that header);
///         any type with `at(vertex index, scale).label` and `radii`
/// \ingroup PkgSmaFieldsReeb
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam Label `Bubble_label`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param classification the output of `classify_vertices()` on `tm` (same `vertex_index_map`)
/// \param scale the index of the radius in `classification.radii`
/// \param labels the labels of the high-curvature regions, for example `{Bubble_label::tip}`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexIndex
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) when `labels` is empty, `scale` is out of range or
///         the classification does not have one entry per vertex of `tm`. O(n).
/// \returns the seeds, possibly none (no vertex has one of the labels)
template <class TriangleMesh, class Classification, class Label,
          class NamedParameters = parameters::Default_named_parameters>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
bubble_seeds(const TriangleMesh& tm, const Classification& classification, std::size_t scale,
             const std::vector<Label>& labels, const NamedParameters& np = parameters::default_values())
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  if (labels.empty())
    internal::throw_input_error(Error_kind::bad_parameter, "bubble_seeds: no label given");
  if (scale >= classification.radii.size())
    internal::throw_input_error(Error_kind::bad_parameter, "bubble_seeds: scale ", scale,
                                " is out of range (", classification.radii.size(), " scales)");
  if (classification.vertex_count != num_vertices(tm))
    internal::throw_input_error(Error_kind::bad_parameter, "bubble_seeds: the classification has ",
                                classification.vertex_count, " vertices, the mesh ", num_vertices(tm));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const std::size_t n = num_vertices(tm);
  std::vector<vertex_descriptor> by_index(n);
  std::vector<char> feature(n, 0), done(n, 0);
  for (auto v : vertices(tm)) {
    const std::size_t i = get(vim, v);
    by_index[i] = v;
    const auto label = classification.at(i, scale).label;
    feature[i] = std::find(labels.begin(), labels.end(), label) != labels.end();
  }
  std::vector<vertex_descriptor> seeds, region, stack;
  for (std::size_t i = 0; i < n; ++i) {
    if (!feature[i] || done[i])
      continue;
    region.clear();
    done[i] = 1;
    stack.assign(1, by_index[i]);
    while (!stack.empty()) {
      const vertex_descriptor v = stack.back();
      stack.pop_back();
      region.push_back(v);
      for (auto w : CGAL::vertices_around_target(v, tm)) {
        const std::size_t j = get(vim, w);
        if (feature[j] && !done[j]) {
          done[j] = 1;
          stack.push_back(w);
        }
      }
    }
    seeds.push_back(region_representative(tm, region, np));
  }
  return seeds;
}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_TOPOLOGICAL_RINGS_H
