// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_CUT_GRAPH_SHORTEST_LOOPS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_CUT_GRAPH_SHORTEST_LOOPS_H

// The greedy shortest system of loops (Erickson and Whittlesey, "Greedy optimal homotopy and
// homology generators", SODA 2005) as a cut graph: a shortest-path tree T from a root, a
// maximum spanning co-tree C* of the dual graph on the edges not in T, weighted by the length of
// the loop each edge closes with T; the 2g edges in neither close the loops, and T plus those
// edges, pruned of its dangling branches, is a cut graph. Boundaries (thesis Section 4.9: the
// same cut must join them) are capped by one virtual vertex each, joined to the boundary's
// vertices by zero-length virtual edges; virtual vertices are never pruned, so the cut reaches
// every boundary, and walking along a boundary is free.

#include <CGAL/Surface_mesh_analysis/internal/reeb/pl_reeb_types.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace cut_graph {

constexpr std::size_t npos = std::size_t(-1);

/// The capped surface: the mesh's vertices, edges and faces, then one virtual vertex per
/// boundary, one virtual edge and one virtual face per border halfedge.
struct Capped_graph
{
  std::size_t real_vertices = 0, real_edges = 0, real_faces = 0;
  std::vector<std::array<std::size_t, 2>> edge_ends;  ///< every edge, real then virtual
  std::vector<std::array<std::size_t, 2>> edge_faces; ///< the two faces of every edge
  std::vector<double> edge_length;                    ///< 0 on virtual edges
  std::size_t vertices = 0, faces = 0;
  std::vector<std::size_t> first_incident;            ///< CSR: edges at v are incident[first[v] .. first[v+1])
  std::vector<std::size_t> incident;

  /// Fills the vertex -> incident edges table.
  void index_incidences()
  {
    first_incident.assign(vertices + 1, 0);
    for (const auto& ends : edge_ends)
      for (std::size_t v : ends)
        ++first_incident[v + 1];
    for (std::size_t v = 0; v < vertices; ++v)
      first_incident[v + 1] += first_incident[v];
    incident.resize(2 * edge_ends.size());
    std::vector<std::size_t> fill(first_incident.begin(), first_incident.end() - 1);
    for (std::size_t e = 0; e < edge_ends.size(); ++e)
      for (std::size_t v : edge_ends[e])
        incident[fill[v]++] = e;
  }

  bool is_virtual_vertex(std::size_t v) const { return v >= real_vertices; }
};

/// Builds the capped surface of a connected Surface_mesh without removed elements.
template <class Mesh>
Capped_graph capped_graph(const Mesh& m, const std::vector<double>& edge_length)
{
  Capped_graph g;
  g.real_vertices = m.number_of_vertices();
  g.real_edges = m.number_of_edges();
  g.real_faces = m.number_of_faces();
  g.vertices = g.real_vertices;
  g.faces = g.real_faces;
  g.edge_ends.resize(g.real_edges);
  g.edge_faces.resize(g.real_edges);
  g.edge_length = edge_length;
  std::vector<std::size_t> virtual_face_of(m.number_of_halfedges(), npos);
  for (auto e : m.edges()) {
    const auto h = m.halfedge(e);
    g.edge_ends[std::size_t(e)] = {std::size_t(m.source(h)), std::size_t(m.target(h))};
  }
  std::vector<char> visited(m.number_of_halfedges(), 0);
  for (auto start : m.halfedges()) {
    if (!m.is_border(start) || visited[std::size_t(start)])
      continue;
    const std::size_t cap = g.vertices++;
    const std::size_t first_face = g.faces;
    std::size_t count = 0;
    auto h = start;
    do {
      visited[std::size_t(h)] = 1;
      virtual_face_of[std::size_t(h)] = g.faces++;
      ++count;
      h = m.next(h);
    } while (h != start);
    // Virtual edge j joins source(h_j) to the cap, between virtual faces j - 1 and j.
    h = start;
    for (std::size_t j = 0; j < count; ++j, h = m.next(h)) {
      g.edge_ends.push_back({std::size_t(m.source(h)), cap});
      g.edge_faces.push_back({first_face + (j + count - 1) % count, first_face + j});
      g.edge_length.push_back(0.);
    }
  }
  for (auto e : m.edges()) {
    const auto h = m.halfedge(e), o = m.opposite(h);
    const auto face_of = [&](typename Mesh::Halfedge_index x) {
      return m.is_border(x) ? virtual_face_of[std::size_t(x)] : std::size_t(m.face(x));
    };
    g.edge_faces[std::size_t(e)] = {face_of(h), face_of(o)};
  }
  g.index_incidences();
  return g;
}

/// Shortest-path tree of the capped graph from `root`: distances and parent edges.
struct Shortest_path_tree
{
  std::vector<double> distance;
  std::vector<std::size_t> parent_edge; ///< npos at the root
};

inline Shortest_path_tree shortest_path_tree(const Capped_graph& g, std::size_t root)
{
  Shortest_path_tree t;
  t.distance.assign(g.vertices, std::numeric_limits<double>::infinity());
  t.parent_edge.assign(g.vertices, npos);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  t.distance[root] = 0;
  queue.push({0., root});
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > t.distance[v])
      continue;
    for (std::size_t i = g.first_incident[v]; i < g.first_incident[v + 1]; ++i) {
      const std::size_t e = g.incident[i];
      const std::size_t w = g.edge_ends[e][0] == v ? g.edge_ends[e][1] : g.edge_ends[e][0];
      const double dw = d + g.edge_length[e];
      // Strict improvement only: zero-length virtual edges must not close a parent cycle.
      if (dw < t.distance[w]) {
        t.distance[w] = dw;
        t.parent_edge[w] = e;
        queue.push({dw, w});
      }
    }
  }
  return t;
}

/// Edges in neither T nor the maximum co-tree: each closes one generator loop.
inline std::vector<std::size_t> loop_closing_edges(const Capped_graph& g, const Shortest_path_tree& t)
{
  std::vector<char> in_tree(g.edge_ends.size(), 0);
  for (std::size_t e : t.parent_edge)
    if (e != npos)
      in_tree[e] = 1;
  std::vector<std::size_t> candidates;
  std::vector<double> loop_length(g.edge_ends.size(), 0.);
  for (std::size_t e = 0; e < g.edge_ends.size(); ++e)
    if (!in_tree[e]) {
      candidates.push_back(e);
      loop_length[e] = t.distance[g.edge_ends[e][0]] + t.distance[g.edge_ends[e][1]] + g.edge_length[e];
    }
  // The co-tree keeps the longest loops out of the system: Kruskal in decreasing loop length.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](std::size_t a, std::size_t b) { return loop_length[a] > loop_length[b]; });
  reeb::Union_find faces(g.faces);
  std::vector<std::size_t> closing;
  for (std::size_t e : candidates) {
    const std::size_t a = faces.find(g.edge_faces[e][0]), b = faces.find(g.edge_faces[e][1]);
    if (a == b)
      closing.push_back(e);
    else
      faces.unite(a, b);
  }
  return closing;
}

/// T plus the closing edges, without the branches that end at a real vertex.
inline std::vector<char> pruned_cut(const Capped_graph& g, const Shortest_path_tree& t,
                                    const std::vector<std::size_t>& closing)
{
  std::vector<char> in_cut(g.edge_ends.size(), 0);
  for (std::size_t e : t.parent_edge)
    if (e != npos)
      in_cut[e] = 1;
  for (std::size_t e : closing)
    in_cut[e] = 1;
  std::vector<std::size_t> degree(g.vertices, 0);
  for (std::size_t e = 0; e < in_cut.size(); ++e)
    if (in_cut[e])
      for (std::size_t v : g.edge_ends[e])
        ++degree[v];
  std::vector<std::size_t> leaves;
  for (std::size_t v = 0; v < g.vertices; ++v)
    if (degree[v] == 1 && !g.is_virtual_vertex(v))
      leaves.push_back(v);
  while (!leaves.empty()) {
    const std::size_t v = leaves.back();
    leaves.pop_back();
    if (degree[v] != 1)
      continue;
    for (std::size_t i = g.first_incident[v]; i < g.first_incident[v + 1]; ++i)
      if (const std::size_t e = g.incident[i]; in_cut[e]) {
        in_cut[e] = 0;
        --degree[v];
        const std::size_t w = g.edge_ends[e][0] == v ? g.edge_ends[e][1] : g.edge_ends[e][0];
        if (--degree[w] == 1 && !g.is_virtual_vertex(w))
          leaves.push_back(w);
        break;
      }
  }
  return in_cut;
}

/// The tree path from `v` up to the root, as edges.
inline std::vector<std::size_t> tree_path(const Capped_graph& g, const Shortest_path_tree& t, std::size_t v)
{
  std::vector<std::size_t> path;
  while (t.parent_edge[v] != npos) {
    const std::size_t e = t.parent_edge[v];
    path.push_back(e);
    v = g.edge_ends[e][0] == v ? g.edge_ends[e][1] : g.edge_ends[e][0];
  }
  return path;
}

/// The real vertex farthest from the root of `t` (smallest index among ties).
inline std::size_t farthest_real_vertex(const Capped_graph& g, const Shortest_path_tree& t)
{
  std::size_t best = 0;
  for (std::size_t v = 1; v < g.real_vertices; ++v)
    if (t.distance[v] > t.distance[best])
      best = v;
  return best;
}

/// A cut graph found by the greedy system of loops.
struct Loop_cut
{
  std::vector<char> cut_edge;   ///< per real edge: on the cut graph
  std::size_t loops = 0;        ///< generator loops (2g)
  std::size_t root = npos;      ///< root of the shortest-path tree (a virtual vertex: a boundary)
  double length = 0;            ///< sum of the real cut edges' lengths
};

/// The greedy-loop cut graph of a connected mesh from the shortest-path tree `t` of `root` (a
/// vertex of the capped graph). A closed genus-0 surface gets the tree path from the root to its
/// farthest vertex.
inline Loop_cut loop_cut_from_root(const Capped_graph& g, std::size_t root, const Shortest_path_tree& t)
{
  const std::vector<std::size_t> closing = loop_closing_edges(g, t);
  std::vector<char> in_cut = pruned_cut(g, t, closing);
  const bool closed = g.vertices == g.real_vertices;
  if (closed && closing.empty()) {
    std::fill(in_cut.begin(), in_cut.end(), 0);
    for (std::size_t e : tree_path(g, t, farthest_real_vertex(g, t)))
      in_cut[e] = 1;
  }
  Loop_cut cut;
  cut.cut_edge.assign(in_cut.begin(), in_cut.begin() + std::ptrdiff_t(g.real_edges));
  cut.loops = closing.size();
  cut.root = root;
  for (std::size_t e = 0; e < g.real_edges; ++e)
    if (cut.cut_edge[e])
      cut.length += g.edge_length[e];
  return cut;
}

/// The shortest of the greedy-loop cut graphs from up to `max_roots` roots: every boundary's
/// virtual vertex, or on a closed surface real vertices spread by farthest-point sampling, the
/// first the farthest from vertex 0 (an end of a long path: the pole of a closed genus-0 cut).
/// Each sampling tree is the tree of the next root's cut, so a root costs one tree.
template <class Mesh>
Loop_cut shortest_loop_cut(const Mesh& m, const std::vector<double>& edge_length, std::size_t max_roots)
{
  const Capped_graph g = capped_graph(m, edge_length);
  Loop_cut best;
  const auto keep_shorter = [&](std::size_t root, const Shortest_path_tree& t) {
    Loop_cut cut = loop_cut_from_root(g, root, t);
    if (best.root == npos || cut.length < best.length)
      best = std::move(cut);
  };
  max_roots = (std::max)(std::size_t(1), max_roots);
  if (g.vertices > g.real_vertices) {
    for (std::size_t v = g.real_vertices; v < g.vertices && v - g.real_vertices < max_roots; ++v)
      keep_shorter(v, shortest_path_tree(g, v));
    return best;
  }
  std::vector<double> nearest(g.vertices, std::numeric_limits<double>::infinity());
  std::size_t root = farthest_real_vertex(g, shortest_path_tree(g, 0));
  for (std::size_t k = 0; k < max_roots; ++k) {
    const Shortest_path_tree t = shortest_path_tree(g, root);
    keep_shorter(root, t);
    for (std::size_t v = 0; v < g.vertices; ++v)
      nearest[v] = (std::min)(nearest[v], t.distance[v]);
    root = std::size_t(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
    if (!(nearest[root] > 0))
      break;
  }
  return best;
}

} // namespace cut_graph
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_CUT_GRAPH_SHORTEST_LOOPS_H
