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
// The level sets are tracked by a sweep in that order (Parsa 2012, "A deterministic O(m log m)
// time algorithm for the Reeb graph"): just above the rank of the vertex being swept, the level
// set is a graph whose nodes are the mesh edges it crosses and whose links are the triangles it
// crosses, each triangle joining its two crossed edges; its connected components are the
// level-set components, i.e. the open arcs of the Reeb graph. A triangle with vertices of ranks
// p < q < r joins (pq, pr) from p to q, then (pr, qr) from q to r: every link is inserted knowing
// when it will be deleted. Such offline dynamic connectivity is a maximum spanning forest keyed
// by deletion time, kept with a link-cut tree: a new link closing a cycle replaces the link of
// earliest deletion on the cycle when that one leaves earlier, so a tree link, when it leaves,
// has no alive replacement. Each component keeps the arc it belongs to at its tree's root: a
// tree changes only at the vertex being swept, and every changed tree then contains an edge of
// that vertex's upper star (or vanishes), which relabels it. O((n + m) log m) amortized for m
// edges, whatever the number of critical values.
//
// The former algorithm of the package, `slab_reeb_graph()`, computes the arcs as the classes of
// "pieces" of edges between consecutive critical levels with two union-find structures:
//   P(e, i)  the part of edge e in the open slab between critical ranks K_i and K_{i+1};
//   Q(e, j)  the point of edge e at the critical rank K_j (when K_j is strictly inside e);
//   V(j)     the critical vertex of rank K_j.
// A triangle meets every slab in a connected set: its pieces of a slab are united. It meets the
// level K_j in one segment: its two points at that level are united (level structure). Across
// level K_j, P(e, j-1) and P(e, j) are united unless Q(e, j) is in the component of V(j).
// O(n log n + X alpha(n)) for X (edge, critical level) crossings: O(n k) in the worst case, but
// with a constant several times smaller than the sweep's. `compute_pl_reeb_graph()` counts X
// first (O(m log k)) and uses it when X <= 8 m, the sweep otherwise: O(m log m) always.

#include <CGAL/Surface_mesh_analysis/internal/reeb/link_cut_tree.h>
#include <CGAL/Surface_mesh_analysis/internal/reeb/pl_reeb_types.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace reeb {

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

/// The sweep of the file's comment.
inline Pl_reeb_output sweep_reeb_graph(const Pl_reeb_input& in)
{
  constexpr std::size_t npos = std::size_t(-1);
  const std::size_t n = in.rank.size(), m = in.edges.size(), T = in.triangles.size();
  Pl_reeb_output out;
  std::vector<std::size_t> by_rank(n);
  for (std::size_t v = 0; v < n; ++v)
    by_rank[in.rank[v]] = v;
  // per vertex: the edges of its lower and upper star, the triangles where it is the lowest,
  // middle or highest vertex; per triangle its edges pq, pr, qr
  std::vector<std::vector<std::size_t>> lower_edges(n), upper_edges(n), tri_at(n);
  for (std::size_t e = 0; e < m; ++e) {
    std::size_t a = in.edges[e][0], b = in.edges[e][1];
    if (in.rank[b] < in.rank[a])
      std::swap(a, b);
    upper_edges[a].push_back(e);
    lower_edges[b].push_back(e);
  }
  const auto low_end = [&](std::size_t e) {
    return in.rank[in.edges[e][0]] < in.rank[in.edges[e][1]] ? in.edges[e][0] : in.edges[e][1];
  };
  const auto high_end = [&](std::size_t e) {
    return in.rank[in.edges[e][0]] < in.rank[in.edges[e][1]] ? in.edges[e][1] : in.edges[e][0];
  };
  std::vector<std::array<std::size_t, 3>> tri_edges(T); // pq, pr, qr
  std::vector<std::array<std::size_t, 3>> tri_ranks(T); // p, q, r
  for (std::size_t t = 0; t < T; ++t) {
    // pr is the edge whose ends are the lowest and the highest vertex of the triangle
    std::array<std::size_t, 3> es = in.triangles[t];
    std::sort(es.begin(), es.end(), [&](std::size_t x, std::size_t y) {
      return in.rank[high_end(x)] - in.rank[low_end(x)] < in.rank[high_end(y)] - in.rank[low_end(y)];
    });
    const std::size_t pr = es[2];
    const bool first_low = low_end(es[0]) == low_end(pr);
    const std::size_t pq = first_low ? es[0] : es[1], qr = first_low ? es[1] : es[0];
    tri_edges[t] = {pq, pr, qr};
    tri_ranks[t] = {in.rank[low_end(pr)], in.rank[high_end(pq)], in.rank[high_end(pr)]};
    for (std::size_t k = 0; k < 3; ++k)
      tri_at[by_rank[tri_ranks[t][k]]].push_back(t);
  }

  // the forest: nodes 0..m-1 the edges, m + t the link of triangle t
  Link_cut_forest forest(m + T);
  std::vector<char> in_tree(T, 0);
  std::vector<std::array<std::size_t, 2>> joined(T); // the two edges a triangle's link joins
  const auto remove_link = [&](std::size_t t) {
    if (in_tree[t]) {
      forest.cut(m + t, joined[t][0]);
      forest.cut(m + t, joined[t][1]);
      in_tree[t] = 0;
    }
  };
  const auto add_link = [&](std::size_t t, std::size_t x, std::size_t y, std::size_t deletion) {
    joined[t] = {x, y};
    forest.set_weight(m + t, deletion);
    if (forest.connected(x, y)) {
      const std::size_t u = forest.path_min(x, y); // a triangle's link: edges weigh infinite
      if (forest.weight(u) >= deletion)
        return; // the cycle's links all outlive this one: it stays out of the forest
      remove_link(u - m);
    }
    forest.link(m + t, x);
    forest.link(m + t, y);
    in_tree[t] = 1;
  };

  std::vector<std::size_t> arc_at_root(m + T, npos); // per tree root: the arc of its component
  std::vector<std::size_t> lower_arcs, upper_roots;
  for (std::size_t rv = 0; rv < n; ++rv) {
    const std::size_t v = by_rank[rv];
    // the arcs arriving at v: components just below v through its lower star
    lower_arcs.clear();
    for (std::size_t e : lower_edges[v])
      lower_arcs.push_back(arc_at_root[forest.find_root(e)]);
    std::sort(lower_arcs.begin(), lower_arcs.end());
    lower_arcs.erase(std::unique(lower_arcs.begin(), lower_arcs.end()), lower_arcs.end());
    // sweep past v: links ending at v leave, then the links starting at v come
    for (std::size_t t : tri_at[v])
      if (tri_ranks[t][0] != rv)
        remove_link(t);
    for (std::size_t t : tri_at[v]) {
      const auto& e = tri_edges[t];
      if (tri_ranks[t][0] == rv)
        add_link(t, e[0], e[1], tri_ranks[t][1]);
      else if (tri_ranks[t][1] == rv)
        add_link(t, e[1], e[2], tri_ranks[t][2]);
    }
    upper_roots.clear();
    for (std::size_t e : upper_edges[v])
      upper_roots.push_back(forest.find_root(e));
    std::sort(upper_roots.begin(), upper_roots.end());
    upper_roots.erase(std::unique(upper_roots.begin(), upper_roots.end()), upper_roots.end());

    const int changes = link_alternations(v, in);
    if (changes == (in.border[v] ? 1 : 2)) { // regular: one component continues its arc
      if (lower_arcs.size() != 1 || upper_roots.size() != 1 || lower_arcs[0] == npos) {
        ++out.anomalies;
        continue;
      }
      arc_at_root[upper_roots[0]] = lower_arcs[0];
      out.arcs[lower_arcs[0]].vertices.push_back(v);
      continue;
    }
    const std::size_t j = out.critical.size();
    out.critical.push_back(v);
    out.link_changes.push_back(changes);
    for (std::size_t a : lower_arcs) {
      if (a == npos) {
        ++out.anomalies;
        continue;
      }
      out.arcs[a].upper = j;
    }
    for (std::size_t root : upper_roots) {
      arc_at_root[root] = out.arcs.size();
      Pl_reeb_output::Arc arc;
      arc.lower = j;
      arc.upper = npos;
      out.arcs.push_back(std::move(arc));
    }
  }
  // every arc ends at a critical vertex; one that does not is an internal error
  std::vector<Pl_reeb_output::Arc> closed;
  for (auto& a : out.arcs) {
    if (a.upper == npos)
      ++out.anomalies;
    else
      closed.push_back(std::move(a));
  }
  out.arcs.swap(closed);
  return out;
}

/// The critical vertices of the slab algorithm, by increasing rank, into `out` (with their link
/// alternations); returns their ranks. A vertex is critical when it is interior with other than
/// 2 alternations, or on the border with other than 1.
inline std::vector<std::size_t> slab_critical_ranks(const Pl_reeb_input& in, Pl_reeb_output& out)
{
  const std::size_t n = in.rank.size();
  std::vector<std::size_t> by_rank(n);
  for (std::size_t v = 0; v < n; ++v)
    by_rank[in.rank[v]] = v;
  std::vector<std::size_t> K;
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t v = by_rank[r];
    const int changes = link_alternations(v, in);
    if (changes != (in.border[v] ? 1 : 2)) {
      out.critical.push_back(v);
      out.link_changes.push_back(changes);
      K.push_back(r);
    }
  }
  return K;
}

/// The pieces of the edges between critical levels: edge e spans the slabs lo[e] … hi[e] and
/// crosses the critical levels j = lo[e] … hi[e] − 1 (0-based critical indices); its pieces and
/// crossings are numbered consecutively from p_offset[e] and q_offset[e].
struct Slab_pieces
{
  std::vector<std::size_t> lo, hi, p_offset, q_offset;
  std::size_t pieces = 0, crossings = 0;

  Slab_pieces(const Pl_reeb_input& in, const std::vector<std::size_t>& K)
  {
    const std::size_t m = in.edges.size();
    lo.resize(m);
    hi.resize(m);
    p_offset.resize(m);
    q_offset.resize(m);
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
  }
  /// The piece of edge e in slab `slab`.
  std::size_t P(std::size_t e, std::size_t slab) const { return p_offset[e] + slab - lo[e]; }
  /// The crossing of edge e with critical level j, lo[e] <= j < hi[e].
  std::size_t Q(std::size_t e, std::size_t j) const { return q_offset[e] + j - lo[e]; }
};

/// Unites, in every triangle, the pieces of its edges in the same slab (`main_uf`) and the
/// crossings of its edges with the same critical level (`level_uf`, whose element
/// `crossings + j` is the critical vertex of level j); then the pieces on both sides of a
/// crossing that is not in the level component of the critical vertex.
inline void unite_slab_pieces(const Pl_reeb_input& in, const std::vector<std::size_t>& K, const Slab_pieces& sp,
                              Union_find& main_uf, Union_find& level_uf, std::vector<std::size_t>& singular)
{
  const auto V = [&](std::size_t j) { return sp.crossings + j; };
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
    for (std::size_t s = sp.lo[e_ac]; s <= sp.hi[e_ac]; ++s) {
      const std::size_t base = sp.P(e_ac, s);
      if (s >= sp.lo[e_ab] && s <= sp.hi[e_ab])
        main_uf.unite(base, sp.P(e_ab, s));
      if (s >= sp.lo[e_bc] && s <= sp.hi[e_bc])
        main_uf.unite(base, sp.P(e_bc, s));
    }
    // levels strictly inside e_ac: one segment each
    const std::size_t rb = in.rank[vs[1]];
    for (std::size_t j = sp.lo[e_ac]; j < sp.hi[e_ac]; ++j) {
      if (K[j] == rb)
        level_uf.unite(V(j), sp.Q(e_ac, j));
      else if (K[j] < rb)
        level_uf.unite(sp.Q(e_ab, j), sp.Q(e_ac, j));
      else
        level_uf.unite(sp.Q(e_bc, j), sp.Q(e_ac, j));
    }
  }
  // across regular level components
  singular.resize(K.size());
  for (std::size_t j = 0; j < K.size(); ++j)
    singular[j] = level_uf.find(V(j));
  for (std::size_t e = 0; e < in.edges.size(); ++e)
    for (std::size_t j = sp.lo[e]; j < sp.hi[e]; ++j)
      if (level_uf.find(sp.Q(e, j)) != singular[j])
        main_uf.unite(sp.P(e, j), sp.P(e, j + 1));
}

/// The arcs of the slab algorithm: the classes of pieces of `main_uf`, with their lower and upper
/// critical ends and their regular vertices; a class without exactly one end of each kind is
/// counted in `out.anomalies`.
inline void collect_slab_arcs(const Pl_reeb_input& in, const Slab_pieces& sp, Union_find& main_uf,
                              Union_find& level_uf, const std::vector<std::size_t>& singular,
                              Pl_reeb_output& out)
{
  const std::size_t n = in.rank.size();
  std::vector<std::size_t> critical_index(n, std::size_t(-1));
  for (std::size_t j = 0; j < out.critical.size(); ++j)
    critical_index[out.critical[j]] = j;
  std::vector<std::size_t> arc_of_root(sp.pieces, std::size_t(-1));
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
  for (std::size_t e = 0; e < in.edges.size(); ++e) {
    const std::size_t a = in.edges[e][0], b = in.edges[e][1];
    const std::size_t low = in.rank[a] < in.rank[b] ? a : b, high = low == a ? b : a;
    if (critical_index[low] != std::size_t(-1))
      ends[arc_id(sp.P(e, sp.lo[e]))].lower.push_back(critical_index[low]);
    if (critical_index[high] != std::size_t(-1))
      ends[arc_id(sp.P(e, sp.hi[e]))].upper.push_back(critical_index[high]);
    for (std::size_t j = sp.lo[e]; j < sp.hi[e]; ++j)
      if (level_uf.find(sp.Q(e, j)) == singular[j]) {
        ends[arc_id(sp.P(e, j))].upper.push_back(j);
        ends[arc_id(sp.P(e, j + 1))].lower.push_back(j);
      }
  }
  // regular vertices: in the arc of the slab pieces of their first incident edge
  std::vector<bool> placed(n, false);
  for (std::size_t e = 0; e < in.edges.size(); ++e)
    for (std::size_t end = 0; end < 2; ++end) {
      const std::size_t v = in.edges[e][end];
      if (placed[v] || critical_index[v] != std::size_t(-1))
        continue;
      placed[v] = true;
      const bool v_is_low = in.rank[v] < in.rank[in.edges[e][1 - end]];
      arc_vertices[arc_id(sp.P(e, v_is_low ? sp.lo[e] : sp.hi[e]))].push_back(v);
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
}

/// The slab algorithm of the file's comment: the critical vertices, the pieces of the edges
/// between critical levels, their union within slabs and across regular level components, and
/// the arcs as the classes of pieces.
inline Pl_reeb_output slab_reeb_graph(const Pl_reeb_input& in)
{
  Pl_reeb_output out;
  const std::vector<std::size_t> K = slab_critical_ranks(in, out);
  const Slab_pieces sp(in, K);
  Union_find main_uf(sp.pieces), level_uf(sp.crossings + K.size());
  std::vector<std::size_t> singular;
  unite_slab_pieces(in, K, sp, main_uf, level_uf, singular);
  collect_slab_arcs(in, sp, main_uf, level_uf, singular, out);
  return out;
}

/// The critical ranks (by the link test) and X, the number of (edge, critical level) crossings.
inline std::size_t level_crossings(const Pl_reeb_input& in)
{
  const std::size_t n = in.rank.size();
  std::vector<std::size_t> K; // critical ranks, increasing
  std::vector<std::size_t> by_rank(n);
  for (std::size_t v = 0; v < n; ++v)
    by_rank[in.rank[v]] = v;
  for (std::size_t r = 0; r < n; ++r)
    if (link_alternations(by_rank[r], in) != (in.border[by_rank[r]] ? 1 : 2))
      K.push_back(r);
  std::size_t X = 0;
  for (const auto& e : in.edges) {
    const std::size_t a = (std::min)(in.rank[e[0]], in.rank[e[1]]), b = (std::max)(in.rank[e[0]], in.rank[e[1]]);
    X += std::size_t(std::lower_bound(K.begin(), K.end(), b) - std::upper_bound(K.begin(), K.end(), a));
  }
  return X;
}

/// The PL Reeb graph: the slab algorithm when its O(n log n + X) is O(m) (X <= 8 m, fields with
/// few critical values per edge, the common case, where it is several times faster), the sweep
/// otherwise; O(m log m) in all cases. Both give the same graph (tested).
inline Pl_reeb_output compute_pl_reeb_graph(const Pl_reeb_input& in)
{
  return level_crossings(in) <= 8 * in.edges.size() ? slab_reeb_graph(in) : sweep_reeb_graph(in);
}

} // namespace reeb
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_PL_REEB_GRAPH_H
