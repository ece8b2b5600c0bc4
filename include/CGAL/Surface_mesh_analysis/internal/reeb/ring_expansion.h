// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_RING_EXPANSION_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_RING_EXPANSION_H

// Reeb graph from curvature extrema by topological ring expansion, thesis Sections 3.3-3.4:
// rings of the representative vertices grow simultaneously one edge at a time (the
// neighbourhoods N^k of Section 3.3, i.e. a breadth-first search from all seeds at once).
//
// Proposition 8 says the graph is the Reeb graph of the minimum topological distance
// f(x) = min_k f_{p_k}(x), extended linearly over the triangles. We build exactly that quotient:
//   - the level set f = k (k an integer) is the subcomplex spanned by the vertices at distance
//     k; its connected components, through mesh edges, are the rings of level k (the seeds are
//     the rings of level 0; adjacent seeds form one ring, their level set being connected);
//   - a level set f = t with k - 1 < t < k crosses the "crossing edges" (one end at k - 1, the
//     other at k); its components are the classes of crossing edges united across each triangle
//     with both levels (such a triangle has exactly two crossing edges). Each class, a "band",
//     is an arc of the quotient from the ring of its lower ends to the ring of its upper ends.
// A ring with one band below and one above is regular (it continues an arc); the other rings are
// the events: a ring with several bands below is a union (rings collided), one with several
// bands above a split (the ring met itself), one with none above a termination.
//
// Why bands and not "which rings touch which": a ring that goes around a small hole meets the
// next ring through two bands, one on each side of the hole; counting the pair of rings once
// (or merging every ring that touches another at one level into one event) contracts that loop
// and loses a cycle of the graph, which is what happened on surfaces of genus >= 2.
//
// The quotient itself loses a cycle where a ring carries a handle: a ring R is a whole level
// set, collapsed to a point, and when its neighbourhood (R with the half-bands around it) has
// genus h >= 1, h cycles vanish. That genus is (2 - chi(R) - b(R)) / 2 on a closed surface, with
// chi(R) = V - E + F of the ring's subcomplex and b(R) its bands; this is the thesis' test of
// Section 3.2.1 ("if a region contains a hole ... a more dense distribution is used"). Such a
// ring is refined: its vertices are swept one at a time in the order of their indices
// (simulation of simplicity inside the ring), so its events are vertices and no handle is
// collapsed. The other rings stay whole events.
//
// The graph is then computed by one sweep over the events (whole rings, or vertices of refined
// rings) in increasing order, tracking the components of the level set between events with the
// link-cut forest of pl_reeb_graph.h (each triangle's link knows its deletion time). An event
// with one component below and one above continues an arc; the others are nodes.
// O((n + m) log m) amortized, plus O(degree) per edge lookup in the adjacency lists.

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

struct Ring_expansion_output
{
  enum Node_kind { seed, branching, end };
  struct Node
  {
    Node_kind kind = seed;
    std::size_t level = 0;
    std::vector<std::size_t> rings; // the ring of the event (or of the seed)
    std::size_t vertex = std::size_t(-1); // the vertex of an event of a refined ring
  };
  struct Arc
  {
    std::size_t from = 0, to = 0;   // nodes
    std::vector<std::size_t> rings; // the rings the arc passes through, from `from` to `to`
  };
  std::vector<std::size_t> ring_of;                // per vertex, or npos when not reached
  std::vector<std::size_t> level_of;               // per vertex (the topological distance)
  std::vector<std::vector<std::size_t>> rings;     // vertices of each ring
  std::vector<std::size_t> ring_level;             // level of each ring
  std::vector<char> refined;                       // per ring: swept vertex by vertex
  std::vector<Node> nodes;
  std::vector<Arc> arcs;
  std::size_t unions = 0, splits = 0, terminations = 0;
};

/// Multi-source breadth-first search: the levels, and the vertices in the order reached.
inline std::vector<std::size_t> ring_levels(const std::vector<std::vector<std::size_t>>& adjacency,
                                            const std::vector<std::size_t>& seeds,
                                            std::vector<std::size_t>& level_of)
{
  constexpr std::size_t npos = std::size_t(-1);
  level_of.assign(adjacency.size(), npos);
  std::vector<std::size_t> order;
  for (std::size_t s : seeds)
    if (level_of[s] == npos) {
      level_of[s] = 0;
      order.push_back(s);
    }
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t w : adjacency[order[i]])
      if (level_of[w] == npos) {
        level_of[w] = level_of[order[i]] + 1;
        order.push_back(w);
      }
  return order;
}

/// The rings: components of equal-level vertices through mesh edges, by increasing level.
inline void label_rings(const std::vector<std::vector<std::size_t>>& adjacency,
                        const std::vector<std::size_t>& order, Ring_expansion_output& out)
{
  constexpr std::size_t npos = std::size_t(-1);
  out.ring_of.assign(adjacency.size(), npos);
  std::vector<std::size_t> stack;
  for (std::size_t v : order) {
    if (out.ring_of[v] != npos)
      continue;
    const std::size_t r = out.rings.size(), level = out.level_of[v];
    out.rings.push_back({});
    out.ring_level.push_back(level);
    out.ring_of[v] = r;
    stack.assign(1, v);
    while (!stack.empty()) {
      const std::size_t x = stack.back();
      stack.pop_back();
      out.rings[r].push_back(x);
      for (std::size_t y : adjacency[x])
        if (out.level_of[y] == level && out.ring_of[y] == npos) {
          out.ring_of[y] = r;
          stack.push_back(y);
        }
    }
  }
}

/// Numbers the edges of an adjacency structure: edge {a, b}, a < b, is the position of b in the
/// list of a, after the lists of the vertices before a. O(degree) per query.
class Edge_numbering
{
public:
  explicit Edge_numbering(const std::vector<std::vector<std::size_t>>& adjacency)
    : adjacency_(adjacency), offset_(adjacency.size() + 1, 0)
  {
    for (std::size_t v = 0; v < adjacency.size(); ++v)
      offset_[v + 1] = offset_[v] + adjacency[v].size();
  }
  std::size_t size() const { return offset_.back(); }
  std::size_t operator()(std::size_t a, std::size_t b) const
  {
    if (b < a)
      std::swap(a, b);
    const auto& list = adjacency_[a];
    return offset_[a] + std::size_t(std::find(list.begin(), list.end(), b) - list.begin());
  }

private:
  const std::vector<std::vector<std::size_t>>& adjacency_;
  std::vector<std::size_t> offset_;
};

/// Per ring: true when its neighbourhood has genus >= 1 (see the file's comment). The bands
/// (components of the level sets between two integer levels) are counted with union-find over
/// the edges between consecutive levels, united across each triangle with both levels.
inline std::vector<char> rings_with_handles(const std::vector<std::vector<std::size_t>>& adjacency,
                                            const std::vector<std::array<std::size_t, 3>>& triangles,
                                            const Ring_expansion_output& out)
{
  constexpr std::size_t npos = std::size_t(-1);
  const std::size_t n = adjacency.size(), R = out.rings.size();
  const Edge_numbering edge_id(adjacency);
  const auto level = [&](std::size_t v) { return out.level_of[v]; };
  std::vector<long> chi(R, 0);
  for (std::size_t r = 0; r < R; ++r)
    chi[r] = long(out.rings[r].size());
  Union_find bands(edge_id.size());
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t w : adjacency[v])
      if (v < w && level(v) != npos && level(v) == level(w))
        --chi[out.ring_of[v]]; // an edge of the ring
  for (const auto& t : triangles) {
    if (level(t[0]) == npos)
      continue;
    if (level(t[0]) == level(t[1]) && level(t[1]) == level(t[2])) {
      ++chi[out.ring_of[t[0]]]; // a triangle of the ring
      continue;
    }
    std::size_t found[2] = {0, 0}, count = 0;
    for (std::size_t i = 0; i < 3; ++i)
      if (level(t[i]) != level(t[(i + 1) % 3]))
        found[count++ % 2] = edge_id(t[i], t[(i + 1) % 3]);
    bands.unite(found[0], found[1]); // a triangle with two levels has two crossing edges
  }
  // each band touches one ring below and one above: count it once at each
  std::vector<long> band_count(R, 0);
  std::vector<std::size_t> seen_below(edge_id.size(), npos), seen_above(edge_id.size(), npos);
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t w : adjacency[v])
      if (level(v) != npos && level(w) == level(v) + 1) {
        const std::size_t root = bands.find(edge_id(v, w));
        if (seen_above[root] == npos) { // the ring below sees this band above it
          seen_above[root] = out.ring_of[v];
          ++band_count[out.ring_of[v]];
        }
        if (seen_below[root] == npos) {
          seen_below[root] = out.ring_of[w];
          ++band_count[out.ring_of[w]];
        }
      }
  std::vector<char> handle(R, 0);
  for (std::size_t r = 0; r < R; ++r)
    handle[r] = chi[r] + band_count[r] <= 0; // genus (2 - chi - b) / 2 >= 1
  return handle;
}

/// `adjacency[v]`: neighbours of vertex v; `triangles`: the faces as vertex triples; `seeds`:
/// vertex indices (duplicates ignored).
inline Ring_expansion_output expand_rings(const std::vector<std::vector<std::size_t>>& adjacency,
                                          const std::vector<std::array<std::size_t, 3>>& triangles,
                                          const std::vector<std::size_t>& seeds)
{
  constexpr std::size_t npos = std::size_t(-1);
  const std::size_t n = adjacency.size(), T = triangles.size();
  Ring_expansion_output out;
  label_rings(adjacency, ring_levels(adjacency, seeds, out.level_of), out);
  const std::size_t R = out.rings.size();
  out.refined = rings_with_handles(adjacency, triangles, out);

  // events by increasing (level, ring, vertex index in a refined ring): the rings are numbered
  // by level already; time_of[v] is the event of vertex v
  std::vector<std::vector<std::size_t>> event_vertices;
  std::vector<std::size_t> event_ring, time_of(n, npos);
  for (std::size_t r = 0; r < R; ++r) {
    auto vs = out.rings[r];
    if (!out.refined[r]) {
      for (std::size_t v : vs)
        time_of[v] = event_vertices.size();
      event_vertices.push_back(std::move(vs));
      event_ring.push_back(r);
      continue;
    }
    std::sort(vs.begin(), vs.end());
    for (std::size_t v : vs) {
      time_of[v] = event_vertices.size();
      event_vertices.push_back({v});
      event_ring.push_back(r);
    }
  }
  // the edges between different events are the nodes of the level-set graph
  const Edge_numbering edge_id(adjacency);
  // the links of the triangles: (edge, edge, start, end) at most two per triangle
  std::vector<std::vector<std::size_t>> starting(event_vertices.size()), ending(event_vertices.size());
  struct Link
  {
    std::size_t triangle, x, y, end;
  };
  std::vector<Link> links;
  for (std::size_t t = 0; t < T; ++t) {
    std::array<std::size_t, 3> v = triangles[t];
    if (time_of[v[0]] == npos)
      continue; // a component without seed
    std::sort(v.begin(), v.end(), [&](std::size_t a, std::size_t b) { return time_of[a] < time_of[b]; });
    const std::size_t ta = time_of[v[0]], tb = time_of[v[1]], tc = time_of[v[2]];
    if (ta < tb) { // between a and b the level set joins ab and ac
      starting[ta].push_back(links.size());
      ending[tb].push_back(links.size());
      links.push_back({t, edge_id(v[0], v[1]), edge_id(v[0], v[2]), tb});
    }
    if (tb < tc) { // between b and c it joins ac and bc
      starting[tb].push_back(links.size());
      ending[tc].push_back(links.size());
      links.push_back({t, edge_id(v[0], v[2]), edge_id(v[1], v[2]), tc});
    }
  }
  const std::size_t E = edge_id.size();
  Link_cut_forest forest(E + T);
  std::vector<std::size_t> tree_link(T, npos); // per triangle: its link in the forest, if any
  const auto remove = [&](std::size_t t) {
    if (tree_link[t] == npos)
      return;
    forest.cut(E + t, links[tree_link[t]].x);
    forest.cut(E + t, links[tree_link[t]].y);
    tree_link[t] = npos;
  };
  const auto insert = [&](std::size_t l) {
    const Link& k = links[l];
    forest.set_weight(E + k.triangle, k.end);
    if (forest.connected(k.x, k.y)) {
      const std::size_t u = forest.path_min(k.x, k.y);
      if (forest.weight(u) >= k.end)
        return; // every link on the cycle outlives this one
      remove(u - E);
    }
    forest.link(E + k.triangle, k.x);
    forest.link(E + k.triangle, k.y);
    tree_link[k.triangle] = l;
  };

  std::vector<std::size_t> arc_at_root(E + T, npos), lower_arcs, upper_roots;
  for (std::size_t e = 0; e < event_vertices.size(); ++e) {
    // components just below and just above the event, through its lower and upper edges
    lower_arcs.clear();
    for (std::size_t v : event_vertices[e])
      for (std::size_t w : adjacency[v])
        if (time_of[w] < e)
          lower_arcs.push_back(arc_at_root[forest.find_root(edge_id(v, w))]);
    std::sort(lower_arcs.begin(), lower_arcs.end());
    lower_arcs.erase(std::unique(lower_arcs.begin(), lower_arcs.end()), lower_arcs.end());
    for (std::size_t l : ending[e])
      remove(links[l].triangle);
    for (std::size_t l : starting[e])
      insert(l);
    upper_roots.clear();
    for (std::size_t v : event_vertices[e])
      for (std::size_t w : adjacency[v])
        if (time_of[w] != npos && time_of[w] > e)
          upper_roots.push_back(forest.find_root(edge_id(v, w)));
    std::sort(upper_roots.begin(), upper_roots.end());
    upper_roots.erase(std::unique(upper_roots.begin(), upper_roots.end()), upper_roots.end());

    const std::size_t r = event_ring[e];
    const bool is_seed = out.ring_level[r] == 0;
    if (!is_seed && lower_arcs.size() == 1 && upper_roots.size() == 1 && lower_arcs[0] != npos) {
      const std::size_t a = lower_arcs[0]; // a regular event: the arc goes on
      arc_at_root[upper_roots[0]] = a;
      if (out.arcs[a].rings.empty() || out.arcs[a].rings.back() != r)
        out.arcs[a].rings.push_back(r);
      continue;
    }
    Ring_expansion_output::Node node;
    node.level = out.ring_level[r];
    node.rings = {r};
    if (out.refined[r])
      node.vertex = event_vertices[e].front();
    if (is_seed)
      node.kind = Ring_expansion_output::seed;
    else {
      node.kind = (upper_roots.empty() && lower_arcs.size() == 1) ? Ring_expansion_output::end
                                                                   : Ring_expansion_output::branching;
      out.unions += lower_arcs.size() > 1;
      out.splits += upper_roots.size() > 1;
      out.terminations += upper_roots.empty();
    }
    const std::size_t id = out.nodes.size();
    out.nodes.push_back(node);
    for (std::size_t a : lower_arcs)
      if (a != npos)
        out.arcs[a].to = id;
    for (std::size_t root : upper_roots) {
      arc_at_root[root] = out.arcs.size();
      out.arcs.push_back({id, npos, {}});
    }
  }
  // an arc that never reached a node would be an internal error; none is kept
  out.arcs.erase(std::remove_if(out.arcs.begin(), out.arcs.end(),
                                [](const Ring_expansion_output::Arc& a) { return a.to == std::size_t(-1); }),
                 out.arcs.end());
  return out;
}

} // namespace reeb
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_RING_EXPANSION_H
