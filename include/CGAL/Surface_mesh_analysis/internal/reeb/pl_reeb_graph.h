// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_PL_REEB_GRAPH_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_PL_REEB_GRAPH_H

// The exact Reeb graph of a piecewise-linear field from the order of its vertices: Definition 11
// of the thesis (Section 3.2) for the linear interpolation of Section 3.2.1, with the critical
// vertices found from the components of their lower and upper links (after [Ban67, EHNP03],
// cited in Section 3.2.1) and ties broken by simulation of simplicity: vertices are ordered by
// (f(v), index of v), so no two vertices are at the same level. The Reeb graph only depends on
// this order; its nodes are the critical vertices and its arcs are the connected components of
// the surface minus the level-set components through the critical vertices.
//
// Those components are computed with two union-find structures over "pieces", without touching
// the mesh (in the spirit of the level-set tracking of Cole-McLaughlin et al. 2004 / Parsa 2012,
// but with a union-find per level instead of a balanced tree per contour):
//   P(e, i)  the part of edge e in the open slab between critical ranks K_i and K_{i+1};
//   Q(e, j)  the point of edge e at the critical rank K_j (when K_j is strictly inside e);
//   V(j)     the critical vertex of rank K_j.
// A triangle meets every slab in a convex (connected) set: its pieces of a slab are united. It
// meets the level K_j in one segment: its two points at that level are united (level structure).
// Across level K_j, P(e, j-1) and P(e, j) are united unless Q(e, j) is in the component of V(j)
// (the singular component, which becomes the node). The work is O(n log n + X α(n)), X the
// number of (edge, critical level) crossings; X is O(n) for fields with O(1) critical values per
// edge, which is the common case, and O(n k) in the worst case for k critical vertices.

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace reeb {

struct Union_find
{
  std::vector<std::size_t> parent;
  explicit Union_find(std::size_t n = 0) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t x)
  {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  void unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
      parent[(std::max)(a, b)] = (std::min)(a, b);
  }
};

/// The PL Reeb graph in indices: `rank[v]` is the SoS order of vertex v (0 … n-1),
/// `neighbors`/`triangles` the connectivity, `border[v]` whether v is on the border (with its
/// link as a path). Output: critical vertices (by rank order), and arcs between them.
struct Pl_reeb_input
{
  std::vector<std::size_t> rank;                     // per vertex index
  std::vector<std::array<std::size_t, 2>> edges;     // vertex indices
  std::vector<std::array<std::size_t, 3>> triangles; // edge indices, any order
  std::vector<std::vector<std::size_t>> link;        // per vertex: link vertices in order
  std::vector<bool> border;                          // per vertex
};

struct Pl_reeb_output
{
  std::vector<std::size_t> critical;              // vertex indices, by increasing rank
  std::vector<int> link_changes;                  // per critical vertex: lower/upper alternations
  struct Arc
  {
    std::size_t lower = 0, upper = 0;             // indices into `critical`
    std::vector<std::size_t> vertices;            // regular vertices of the arc
  };
  std::vector<Arc> arcs;
  std::size_t anomalies = 0;                      // arcs without exactly one end each side
};

/// Number of alternations between lower and upper neighbours around v (cyclic for an interior
/// vertex, along the path for a border vertex).
inline int link_alternations(std::size_t v, const Pl_reeb_input& in)
{
  const auto& link = in.link[v];
  const std::size_t d = link.size();
  if (d == 0)
    return 0;
  int changes = 0;
  const std::size_t steps = in.border[v] ? d - 1 : d;
  for (std::size_t i = 0; i < steps; ++i) {
    const bool a = in.rank[link[i]] < in.rank[v], b = in.rank[link[(i + 1) % d]] < in.rank[v];
    changes += (a != b);
  }
  return changes;
}

inline Pl_reeb_output compute_pl_reeb_graph(const Pl_reeb_input& in)
{
  const std::size_t n = in.rank.size();
  Pl_reeb_output out;
  // critical vertices: interior with other than 2 alternations, border with other than 1
  std::vector<std::size_t> by_rank(n);
  for (std::size_t v = 0; v < n; ++v)
    by_rank[in.rank[v]] = v;
  std::vector<std::size_t> K; // critical ranks
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t v = by_rank[r];
    const int changes = link_alternations(v, in);
    if (changes != (in.border[v] ? 1 : 2)) {
      out.critical.push_back(v);
      out.link_changes.push_back(changes);
      K.push_back(r);
    }
  }
  const std::size_t k = K.size();
  // pieces of each edge: slabs s_lo .. s_hi, crossings j = s_lo+1 .. s_hi (1-based critical)
  const std::size_t m = in.edges.size();
  std::vector<std::size_t> lo(m), hi(m), p_offset(m), q_offset(m);
  std::size_t pieces = 0, crossings = 0;
  for (std::size_t e = 0; e < m; ++e) {
    std::size_t a = in.rank[in.edges[e][0]], b = in.rank[in.edges[e][1]];
    if (b < a)
      std::swap(a, b);
    lo[e] = std::size_t(std::upper_bound(K.begin(), K.end(), a) - K.begin()); // criticals <= a
    hi[e] = std::size_t(std::lower_bound(K.begin(), K.end(), b) - K.begin()); // criticals < b
    p_offset[e] = pieces;
    q_offset[e] = crossings;
    pieces += hi[e] - lo[e] + 1;
    crossings += hi[e] - lo[e];
  }
  const auto P = [&](std::size_t e, std::size_t slab) { return p_offset[e] + slab - lo[e]; };
  // Q(e, j) for critical index j (0-based) with lo[e] <= j < hi[e]
  const auto Q = [&](std::size_t e, std::size_t j) { return q_offset[e] + j - lo[e]; };
  Union_find main_uf(pieces), level_uf(crossings + k);
  const auto V = [&](std::size_t j) { return crossings + j; };
  std::vector<std::size_t> critical_index(n, std::size_t(-1));
  for (std::size_t j = 0; j < k; ++j)
    critical_index[out.critical[j]] = j;

  for (const auto& t : in.triangles) {
    // order the three vertices by rank; find the edges
    std::array<std::size_t, 3> vs;
    {
      std::vector<std::size_t> all = {in.edges[t[0]][0], in.edges[t[0]][1], in.edges[t[1]][0],
                                      in.edges[t[1]][1]};
      std::sort(all.begin(), all.end());
      all.erase(std::unique(all.begin(), all.end()), all.end());
      std::copy(all.begin(), all.begin() + 3, vs.begin());
    }
    std::sort(vs.begin(), vs.end(), [&](std::size_t a, std::size_t b) { return in.rank[a] < in.rank[b]; });
    const auto edge_of = [&](std::size_t a, std::size_t b) {
      for (std::size_t e : t)
        if ((in.edges[e][0] == a && in.edges[e][1] == b) || (in.edges[e][0] == b && in.edges[e][1] == a))
          return e;
      return t[0];
    };
    const std::size_t e_ab = edge_of(vs[0], vs[1]), e_bc = edge_of(vs[1], vs[2]),
                      e_ac = edge_of(vs[0], vs[2]);
    // slabs: every slab of e_ac; the slab pieces of e_ab and e_bc lie in it
    for (std::size_t s = lo[e_ac]; s <= hi[e_ac]; ++s) {
      const std::size_t base = P(e_ac, s);
      if (s >= lo[e_ab] && s <= hi[e_ab])
        main_uf.unite(base, P(e_ab, s));
      if (s >= lo[e_bc] && s <= hi[e_bc])
        main_uf.unite(base, P(e_bc, s));
    }
    // levels strictly inside e_ac: one segment each
    const std::size_t rb = in.rank[vs[1]];
    for (std::size_t j = lo[e_ac]; j < hi[e_ac]; ++j) {
      if (K[j] == rb)
        level_uf.unite(V(j), Q(e_ac, j));
      else if (K[j] < rb)
        level_uf.unite(Q(e_ab, j), Q(e_ac, j));
      else
        level_uf.unite(Q(e_bc, j), Q(e_ac, j));
    }
  }
  // across regular level components
  std::vector<std::size_t> singular(k);
  for (std::size_t j = 0; j < k; ++j)
    singular[j] = level_uf.find(V(j));
  for (std::size_t e = 0; e < m; ++e)
    for (std::size_t j = lo[e]; j < hi[e]; ++j)
      if (level_uf.find(Q(e, j)) != singular[j])
        main_uf.unite(P(e, j), P(e, j + 1));

  // arcs: classes of pieces; their ends
  std::vector<std::size_t> arc_of_root(pieces, std::size_t(-1));
  struct Ends
  {
    std::vector<std::size_t> lower, upper;
  };
  std::vector<Ends> ends;
  std::vector<std::vector<std::size_t>> arc_vertices;
  const auto arc_id = [&](std::size_t piece) {
    const std::size_t r = main_uf.find(piece);
    if (arc_of_root[r] == std::size_t(-1)) {
      arc_of_root[r] = ends.size();
      ends.push_back({});
      arc_vertices.push_back({});
    }
    return arc_of_root[r];
  };
  for (std::size_t e = 0; e < m; ++e) {
    const std::size_t a = in.edges[e][0], b = in.edges[e][1];
    const std::size_t low = in.rank[a] < in.rank[b] ? a : b, high = low == a ? b : a;
    if (critical_index[low] != std::size_t(-1))
      ends[arc_id(P(e, lo[e]))].lower.push_back(critical_index[low]);
    if (critical_index[high] != std::size_t(-1))
      ends[arc_id(P(e, hi[e]))].upper.push_back(critical_index[high]);
    for (std::size_t j = lo[e]; j < hi[e]; ++j)
      if (level_uf.find(Q(e, j)) == singular[j]) {
        ends[arc_id(P(e, j))].upper.push_back(j);
        ends[arc_id(P(e, j + 1))].lower.push_back(j);
      }
  }
  // regular vertices: in the arc of the slab pieces of their first incident edge
  {
    std::vector<bool> placed(n, false);
    for (std::size_t e = 0; e < m; ++e)
      for (std::size_t end = 0; end < 2; ++end) {
        const std::size_t v = in.edges[e][end];
        if (placed[v] || critical_index[v] != std::size_t(-1))
          continue;
        placed[v] = true;
        const bool v_is_low = in.rank[v] < in.rank[in.edges[e][1 - end]];
        arc_vertices[arc_id(P(e, v_is_low ? lo[e] : hi[e]))].push_back(v);
      }
  }
  for (std::size_t a = 0; a < ends.size(); ++a) {
    auto& L = ends[a].lower;
    auto& U = ends[a].upper;
    std::sort(L.begin(), L.end());
    L.erase(std::unique(L.begin(), L.end()), L.end());
    std::sort(U.begin(), U.end());
    U.erase(std::unique(U.begin(), U.end()), U.end());
    if (L.size() != 1 || U.size() != 1) {
      ++out.anomalies;
      continue;
    }
    Pl_reeb_output::Arc arc;
    arc.lower = L[0];
    arc.upper = U[0];
    arc.vertices = std::move(arc_vertices[a]);
    out.arcs.push_back(std::move(arc));
  }
  return out;
}

} // namespace reeb
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_PL_REEB_GRAPH_H
