// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_LINK_PATHS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_LINK_PATHS_H

// The choice of the next link path of the k-boundary parameterization (thesis, Section 4.7):
//  - the minimal straight segment [p, q] of the parameter domain from the outer boundary to the
//    closest inner boundary (proof of Proposition 16); with bifurcations admitted p may lie on a
//    previous link path, without them p is restricted to the edges of the original boundaries,
//    and with a source point p is the image of the source ("Joining boundary components with a
//    given source point");
//  - the 3D alternative: Dijkstra's shortest path on the mesh from the outer boundary to the
//    closest other boundary with edge weights rho_ij = lambda ||x_i - x_j|| + (1 - lambda) /
//    (s_ij^1 + s_ij^2), s the L2 stretch of the two faces of the edge in the current map, cut
//    edges excluded (weight +infinity), as printed at line 2494 of the thesis.
// Because the outer boundary of the domain is convex and the segment joins it to the *closest*
// inner boundary, the segment crosses no other inner boundary: one that it crossed would be
// closer. The search is numeric (a minimisation); the insertion of the chosen segment is exact.

#include <CGAL/Surface_mesh_analysis/internal/parameterization/border.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/cut_mesh.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace parameterization {

/// A point on a border loop of D: source(h) + t (target(h) - source(h)), h a D border halfedge.
template <class Halfedge>
struct Loop_point
{
  Halfedge h;
  double t = 0;
};

template <class Halfedge>
struct Segment_choice
{
  bool found = false;
  std::size_t hole = 0; ///< index of the inner loop
  Loop_point<Halfedge> p, q;
  double length = std::numeric_limits<double>::infinity();
};

/// Distance from c to [a, b] and the parameter of the closest point.
inline double point_segment(const Uv& c, const Uv& a, const Uv& b, double& t)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double l2 = dx * dx + dy * dy;
  t = l2 > 0 ? ((c[0] - a[0]) * dx + (c[1] - a[1]) * dy) / l2 : 0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  // Snap to an end when the closest point is within 1e-6 of the edge length of it: a split
  // there would make a needle triangle for no gain in length.
  if (t < 1e-6)
    t = 0;
  else if (t > 1 - 1e-6)
    t = 1;
  const double x = a[0] + t * dx - c[0], y = a[1] + t * dy - c[1];
  return std::sqrt(x * x + y * y);
}

/// Minimal segment from the allowed part of the outer loop (or from the given start points) to
/// the closest inner loop. `uv(v)` gives a D vertex's UV; loops are D border halfedges.
template <class Mesh, class UvOf>
Segment_choice<typename Mesh::Halfedge_index>
minimal_segment(const Mesh& D, UvOf uv,
                const std::vector<std::vector<typename Mesh::Halfedge_index>>& loops,
                std::size_t outer, const std::vector<char>& allowed_outer_edge,
                const std::vector<typename Mesh::Halfedge_index>& sources)
{
  using H = typename Mesh::Halfedge_index;
  Segment_choice<H> best;
  auto consider = [&](double d, std::size_t hole, Loop_point<H> p, Loop_point<H> q) {
    if (d < best.length) {
      best.found = true;
      best.length = d;
      best.hole = hole;
      best.p = p;
      best.q = q;
    }
  };
  const auto& O = loops[outer];
  for (std::size_t l = 0; l < loops.size(); ++l) {
    if (l == outer)
      continue;
    const auto& Hs = loops[l];
    if (!sources.empty()) {
      for (H s : sources) {
        const Uv ps = uv(D.source(s));
        for (H h : Hs) {
          double t;
          const double d = point_segment(ps, uv(D.source(h)), uv(D.target(h)), t);
          consider(d, l, {s, 0.}, {h, t});
        }
      }
      continue;
    }
    for (std::size_t i = 0; i < O.size(); ++i) {
      if (!allowed_outer_edge[i])
        continue;
      const H ho = O[i];
      const Uv a = uv(D.source(ho)), b = uv(D.target(ho));
      for (H h : Hs) {
        double t;
        // Inner vertex to outer edge, and outer end vertices to inner edge.
        const Uv c = uv(D.source(h));
        double d = point_segment(c, a, b, t);
        consider(d, l, {ho, t}, {h, 0.});
        d = point_segment(a, c, uv(D.target(h)), t);
        consider(d, l, {ho, 0.}, {h, t});
        d = point_segment(b, c, uv(D.target(h)), t);
        consider(d, l, {ho, 1.}, {h, t});
      }
    }
  }
  return best;
}

/// Dijkstra on the cut surface D from the vertices `sources` to the first vertex with
/// `is_target`, through interior vertices of D only, along interior edges of D. Working on D, not
/// on R, keeps the two sides of a seam apart: a vertex of R on two loops is two vertices of D.
/// Returns the vertex path, in D.
template <class Mesh, class EdgeWeight, class IsTarget>
std::vector<typename Mesh::Vertex_index>
dijkstra_link(const Mesh& D, const std::vector<typename Mesh::Vertex_index>& sources, IsTarget is_target,
              EdgeWeight weight)
{
  using vertex_descriptor = typename Mesh::Vertex_index;
  const std::size_t n = D.number_of_vertices();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<vertex_descriptor> pred(n, D.null_vertex());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::vector<char> source_flag(n, 0);
  for (vertex_descriptor s : sources) {
    dist[std::size_t(s)] = 0;
    queue.push({0., std::size_t(s)});
    source_flag[std::size_t(s)] = 1;
  }
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[i])
      continue;
    const vertex_descriptor v(static_cast<typename vertex_descriptor::size_type>(i));
    if (is_target(v) && !source_flag[i]) {
      std::vector<vertex_descriptor> path{v};
      while (pred[std::size_t(path.back())] != D.null_vertex())
        path.push_back(pred[std::size_t(path.back())]);
      return std::vector<vertex_descriptor>(path.rbegin(), path.rend());
    }
    if (!source_flag[i] && D.is_border(v))
      continue; // border vertices end paths, they do not relay them
    for (auto h : CGAL::halfedges_around_source(v, D)) {
      if (D.is_border(D.edge(h)))
        continue;
      const vertex_descriptor w = D.target(h);
      if (source_flag[std::size_t(w)])
        continue;
      const double nd = d + weight(h);
      if (nd < dist[std::size_t(w)]) {
        dist[std::size_t(w)] = nd;
        pred[std::size_t(w)] = v;
        queue.push({nd, std::size_t(w)});
      }
    }
  }
  return {};
}

} // namespace parameterization
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_LINK_PATHS_H
