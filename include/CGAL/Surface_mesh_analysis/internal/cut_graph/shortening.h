// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_CUT_GRAPH_SHORTENING_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_CUT_GRAPH_SHORTENING_H

// Local homotopic shortening of a cut graph on the edges of its mesh (no vertex created). A
// branch P of the graph (a maximal path of cut edges whose inner vertices have cut degree 2 and
// lie on no border) is uncut; when the surface cut along the rest is an annulus (checked
// exactly), P joins its two boundaries, and so does the shortest path Q of the annulus from one
// boundary to the other through interior vertices: cut along Q instead of P, the annulus is a
// disk again. Q replaces P when it is strictly shorter and the result, pruned of the dangling
// edges it may leave, opens the surface into one disk (checked exactly). Lengths only choose
// among cuts that are verified combinatorially.

#include <CGAL/Surface_mesh_analysis/internal/parameterization/cut_mesh.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace cut_graph {

/// The surface `m` cut along the edges flagged in `cut` (per edge index) and its border.
template <class K>
parameterization::Cut_mesh<K> cut_along(const CGAL::Surface_mesh<typename K::Point_3>& m,
                                         const std::vector<char>& cut)
{
  return parameterization::cut_mesh_along<K>(
      m, [&](typename CGAL::Surface_mesh<typename K::Point_3>::Edge_index e) {
        return m.is_border(e) || cut[std::size_t(e)] != 0;
      });
}

/// True when `summary` is that of one connected manifold surface of genus 0 with `holes`
/// boundaries (exact: counts and connectivity).
template <class Summary>
bool is_sphere_with_holes(const Summary& summary, std::size_t holes)
{
  return summary.components.size() == 1 && summary.genus == 0 &&
         summary.boundaries.size() == holes && summary.is_manifold();
}

/// Cut degree of every vertex of `m`.
template <class Mesh>
std::vector<std::size_t> cut_degrees(const Mesh& m, const std::vector<char>& cut)
{
  std::vector<std::size_t> degree(m.number_of_vertices(), 0);
  for (auto e : m.edges())
    if (cut[std::size_t(e)])
      for (int i = 0; i < 2; ++i)
        ++degree[std::size_t(m.vertex(e, i))];
  return degree;
}

/// The open branches of `cut` as halfedge paths of `m` from a node to a node (a node: cut degree
/// other than 2, or on the border); closed cycles without a node are left out.
template <class Mesh>
std::vector<std::vector<typename Mesh::Halfedge_index>> cut_branches(const Mesh& m, const std::vector<char>& cut)
{
  using Halfedge = typename Mesh::Halfedge_index;
  const std::vector<std::size_t> degree = cut_degrees(m, cut);
  const auto is_node = [&](typename Mesh::Vertex_index v) {
    return degree[std::size_t(v)] != 2 || m.is_border(v);
  };
  std::vector<char> used(m.number_of_edges(), 0);
  const auto next_cut_halfedge = [&](Halfedge h) {
    for (auto g : CGAL::halfedges_around_source(m.target(h), m))
      if (cut[std::size_t(m.edge(g))] && !used[std::size_t(m.edge(g))])
        return g;
    return Mesh::null_halfedge();
  };
  std::vector<std::vector<Halfedge>> branches;
  for (auto v : m.vertices())
    if (is_node(v))
      for (auto h : CGAL::halfedges_around_source(v, m))
        if (cut[std::size_t(m.edge(h))] && !used[std::size_t(m.edge(h))]) {
          std::vector<Halfedge> path;
          for (Halfedge g = h; g != Mesh::null_halfedge();
               g = is_node(m.target(g)) ? Mesh::null_halfedge() : next_cut_halfedge(g)) {
            used[std::size_t(m.edge(g))] = 1;
            path.push_back(g);
          }
          branches.push_back(std::move(path));
        }
  return branches;
}

/// Removes, repeatedly, the cut edge of every vertex of cut degree 1 that is on no border and
/// not flagged in `keep`.
template <class Mesh>
void prune_cut(const Mesh& m, std::vector<char>& cut, const std::vector<char>& keep)
{
  std::vector<std::size_t> degree = cut_degrees(m, cut);
  std::vector<typename Mesh::Vertex_index> leaves;
  const auto is_leaf = [&](typename Mesh::Vertex_index v) {
    return degree[std::size_t(v)] == 1 && !keep[std::size_t(v)] && !m.is_border(v);
  };
  for (auto v : m.vertices())
    if (is_leaf(v))
      leaves.push_back(v);
  while (!leaves.empty()) {
    const auto v = leaves.back();
    leaves.pop_back();
    if (!is_leaf(v))
      continue;
    for (auto h : CGAL::halfedges_around_source(v, m))
      if (cut[std::size_t(m.edge(h))]) {
        cut[std::size_t(m.edge(h))] = 0;
        --degree[std::size_t(v)];
        --degree[std::size_t(m.target(h))];
        if (is_leaf(m.target(h)))
          leaves.push_back(m.target(h));
        break;
      }
  }
}

/// The edge of `m` that the non-border halfedge `g` of the cut surface `d` is a copy of (faces
/// of `d` have the indices of the faces of `m`).
template <class K>
typename CGAL::Surface_mesh<typename K::Point_3>::Edge_index
original_edge(const CGAL::Surface_mesh<typename K::Point_3>& m, const parameterization::Cut_mesh<K>& d,
              typename CGAL::Surface_mesh<typename K::Point_3>::Halfedge_index g)
{
  const auto source = d.to_refined[std::size_t(d.mesh.source(g))];
  const auto first = m.halfedge(d.mesh.face(g));
  auto h = first;
  while (m.source(h) != source && m.next(h) != first) // a face of d has the vertices of its face of m
    h = m.next(h);
  CGAL_assertion(m.source(h) == source);
  return m.edge(h);
}

/// The shortest path of the annulus `d` (the surface `m` cut open, boundaries `annulus`) from
/// boundary 0 to boundary 1 whose inner vertices are interior, as edges of `m`, and its length;
/// empty when the boundaries cannot be joined that way.
template <class K, class Summary>
std::pair<std::vector<std::size_t>, double>
shortest_crossing(const CGAL::Surface_mesh<typename K::Point_3>& m, const parameterization::Cut_mesh<K>& d,
                  const Summary& annulus, const std::vector<double>& length)
{
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
  const Mesh& dm = d.mesh;
  constexpr std::size_t none = std::size_t(-1);
  std::vector<std::size_t> boundary_of(dm.number_of_vertices(), none);
  for (std::size_t b = 0; b < 2; ++b)
    for (auto h : annulus.boundaries[b].halfedges)
      boundary_of[std::size_t(dm.source(h))] = b;
  std::vector<double> distance(dm.number_of_vertices(), std::numeric_limits<double>::infinity());
  std::vector<typename Mesh::Halfedge_index> reached_by(dm.number_of_vertices(), Mesh::null_halfedge());
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (auto v : dm.vertices())
    if (boundary_of[std::size_t(v)] == 0) {
      distance[std::size_t(v)] = 0;
      queue.push({0., std::size_t(v)});
    }
  while (!queue.empty()) {
    const auto [dist, i] = queue.top();
    queue.pop();
    if (dist > distance[i])
      continue;
    const typename Mesh::Vertex_index v{typename Mesh::size_type(i)};
    if (boundary_of[i] == 1) { // the first vertex of the other boundary: walk the path back
      std::vector<std::size_t> path;
      for (auto x = v; reached_by[std::size_t(x)] != Mesh::null_halfedge(); x = dm.source(reached_by[std::size_t(x)]))
        path.push_back(std::size_t(original_edge(m, d, reached_by[std::size_t(x)])));
      return {path, dist};
    }
    for (auto h : CGAL::halfedges_around_source(v, dm)) {
      if (dm.is_border(dm.edge(h)))
        continue; // a copy of a cut or border edge
      const std::size_t w = std::size_t(dm.target(h));
      const double dw = dist + length[std::size_t(original_edge(m, d, h))];
      if (boundary_of[w] != 0 && dw < distance[w]) {
        distance[w] = dw;
        reached_by[w] = h;
        queue.push({dw, w});
      }
    }
  }
  return {{}, 0.};
}

/// Replaces the branch `branch` of the cut graph `cut` of `m` by a strictly shorter path, as the
/// file's description says, then prunes the edges left dangling (but the vertices in `keep`).
/// False, and `cut` unchanged, when the branch is not replaced.
template <class K>
bool shorten_branch(const CGAL::Surface_mesh<typename K::Point_3>& m, const std::vector<double>& length,
                    const std::vector<typename CGAL::Surface_mesh<typename K::Point_3>::Halfedge_index>& branch,
                    const std::vector<char>& keep, std::vector<char>& cut)
{
  std::vector<char> trial = cut;
  double old_length = 0;
  for (auto h : branch) {
    if (!trial[std::size_t(m.edge(h))])
      return false; // the branch changed since it was listed
    trial[std::size_t(m.edge(h))] = 0;
    old_length += length[std::size_t(m.edge(h))];
  }
  const auto annulus = cut_along<K>(m, trial);
  const auto summary = topology_summary(annulus.mesh);
  if (!is_sphere_with_holes(summary, 2))
    return false;
  const auto [path, new_length] = shortest_crossing(m, annulus, summary, length);
  if (path.empty() || !(new_length < old_length))
    return false;
  for (std::size_t e : path)
    trial[e] = 1;
  prune_cut(m, trial, keep);
  if (!is_sphere_with_holes(topology_summary(cut_along<K>(m, trial).mesh), 1))
    return false;
  cut = std::move(trial);
  return true;
}

/// Shortens the cut graph `cut` (per edge of the connected mesh `m`; cut along it and its border,
/// `m` is one disk) branch by branch, as the file's description says, in passes over all
/// branches until a pass replaces none or `max_passes` passes are done. Dangling branches of the
/// input (the vertices of cut degree 1 on no border) are kept. The result is a cut graph on the
/// edges of `m`, never longer than `cut`.
/// \returns the number of branches replaced
template <class K>
std::size_t shorten_cut(const CGAL::Surface_mesh<typename K::Point_3>& m, const std::vector<double>& length,
                        std::vector<char>& cut, std::size_t max_passes = 8)
{
  const std::vector<std::size_t> degree = cut_degrees(m, cut);
  std::vector<char> keep(m.number_of_vertices(), 0);
  for (std::size_t v = 0; v < keep.size(); ++v)
    keep[v] = degree[v] == 1;
  std::size_t replaced = 0;
  for (std::size_t pass = 0; pass < max_passes; ++pass) {
    const std::size_t before = replaced;
    for (const auto& branch : cut_branches(m, cut))
      if (shorten_branch<K>(m, length, branch, keep, cut))
        ++replaced;
    if (replaced == before)
      break;
  }
  return replaced;
}

} // namespace cut_graph
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_CUT_GRAPH_SHORTENING_H
