// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_RING_EXPANSION_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_RING_EXPANSION_H

// Reeb graph from curvature extrema by topological ring expansion, thesis Sections 3.3-3.4:
// rings of the representative vertices grow simultaneously one edge at a time (the
// neighbourhoods N^k of Section 3.3, i.e. a breadth-first search from all seeds at once); at
// each step the newly reached vertices are grouped into rings (connected components through
// mesh edges) and compared with the rings they grew from:
//   - one ring grows into one ring: the arc continues;
//   - several rings grow into one (a collision, "union"), or one ring grows into several (the
//     ring meets itself around a handle or a protrusion, "split"), or both: a branching node,
//     and new arcs start from it;
//   - a ring that reaches no new vertex terminates: an end node.
// Each representative vertex is a terminal node. Proposition 8: the graph is the Reeb graph of
// the minimum topological distance f(x) = min_k f_{p_k}(x) (the ring index). O(n).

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
    std::vector<std::size_t> rings; // rings at that node (the seed ring, the rings met, ...)
  };
  struct Arc
  {
    std::size_t from = 0, to = 0;   // nodes
    std::vector<std::size_t> rings; // consecutive rings of the arc
  };
  std::vector<std::size_t> ring_of;                // per vertex, or npos when not reached
  std::vector<std::size_t> level_of;               // per vertex (the topological distance)
  std::vector<std::vector<std::size_t>> rings;     // vertices of each ring
  std::vector<std::size_t> ring_level;             // level of each ring
  std::vector<Node> nodes;
  std::vector<Arc> arcs;
  std::size_t unions = 0, splits = 0, terminations = 0;
};

/// `adjacency[v]`: neighbours of vertex v; `seeds`: distinct vertex indices.
inline Ring_expansion_output expand_rings(const std::vector<std::vector<std::size_t>>& adjacency,
                                          const std::vector<std::size_t>& seeds)
{
  constexpr std::size_t npos = std::size_t(-1);
  const std::size_t n = adjacency.size();
  Ring_expansion_output out;
  out.ring_of.assign(n, npos);
  out.level_of.assign(n, npos);
  // the open arcs: for each active ring, the arc it continues
  std::vector<std::size_t> active;   // rings of the current level
  std::vector<std::size_t> arc_of;   // per ring: its arc
  for (std::size_t s : seeds) {
    if (out.ring_of[s] != npos)
      continue;
    const std::size_t r = out.rings.size();
    out.rings.push_back({s});
    out.ring_level.push_back(0);
    out.ring_of[s] = r;
    out.level_of[s] = 0;
    out.nodes.push_back({Ring_expansion_output::seed, 0, {r}});
    out.arcs.push_back({out.nodes.size() - 1, npos, {r}});
    arc_of.push_back(out.arcs.size() - 1);
    active.push_back(r);
  }
  std::vector<std::size_t> component(n, npos), stack;
  for (std::size_t level = 1; !active.empty(); ++level) {
    // 1. the vertices reached at this level, and which active ring reached each
    std::vector<std::size_t> reached;
    for (std::size_t r : active)
      for (std::size_t v : out.rings[r])
        for (std::size_t w : adjacency[v])
          if (out.level_of[w] == npos) {
            out.level_of[w] = level;
            reached.push_back(w);
          }
    // 2. rings of this level: components of the reached vertices through mesh edges
    std::vector<std::vector<std::size_t>> children;
    for (std::size_t v : reached) {
      if (component[v] != npos)
        continue;
      const std::size_t c = children.size();
      children.push_back({});
      component[v] = c;
      stack.assign(1, v);
      while (!stack.empty()) {
        const std::size_t x = stack.back();
        stack.pop_back();
        children[c].push_back(x);
        for (std::size_t y : adjacency[x])
          if (out.level_of[y] == level && component[y] == npos) {
            component[y] = c;
            stack.push_back(y);
          }
      }
    }
    // 3. the bipartite graph parents (active rings) - children, by adjacency
    const std::size_t P = active.size(), C = children.size();
    std::vector<std::size_t> parent_index(out.rings.size(), npos);
    for (std::size_t i = 0; i < P; ++i)
      parent_index[active[i]] = i;
    std::vector<std::size_t> uf(P + C);
    std::iota(uf.begin(), uf.end(), 0);
    const auto find = [&](std::size_t x) {
      while (uf[x] != x)
        x = uf[x] = uf[uf[x]];
      return x;
    };
    std::vector<std::vector<std::size_t>> parents_of(C);
    std::vector<std::size_t> child_count(P, 0);
    for (std::size_t c = 0; c < C; ++c) {
      for (std::size_t v : children[c])
        for (std::size_t w : adjacency[v])
          if (out.level_of[w] == level - 1 && out.ring_of[w] != npos &&
              parent_index[out.ring_of[w]] != npos)
            parents_of[c].push_back(parent_index[out.ring_of[w]]);
      std::sort(parents_of[c].begin(), parents_of[c].end());
      parents_of[c].erase(std::unique(parents_of[c].begin(), parents_of[c].end()), parents_of[c].end());
      for (std::size_t p : parents_of[c]) {
        uf[find(P + c)] = find(p);
        ++child_count[p];
      }
    }
    // new rings
    std::vector<std::size_t> child_ring(C);
    for (std::size_t c = 0; c < C; ++c) {
      child_ring[c] = out.rings.size();
      for (std::size_t v : children[c])
        out.ring_of[v] = child_ring[c];
      out.rings.push_back(std::move(children[c]));
      out.ring_level.push_back(level);
      arc_of.push_back(npos);
    }
    for (std::size_t v : reached)
      component[v] = npos;
    // 4. events per bipartite component
    std::vector<std::vector<std::size_t>> group_parents(P + C), group_children(P + C);
    for (std::size_t i = 0; i < P; ++i)
      group_parents[find(i)].push_back(i);
    for (std::size_t c = 0; c < C; ++c)
      group_children[find(P + c)].push_back(c);
    std::vector<std::size_t> next_active;
    for (std::size_t g = 0; g < P + C; ++g) {
      const auto& gp = group_parents[g];
      const auto& gc = group_children[g];
      if (gp.empty() && gc.empty())
        continue;
      if (gp.size() == 1 && gc.size() == 1) { // the arc goes on
        const std::size_t arc = arc_of[active[gp[0]]];
        out.arcs[arc].rings.push_back(child_ring[gc[0]]);
        arc_of[child_ring[gc[0]]] = arc;
        next_active.push_back(child_ring[gc[0]]);
        continue;
      }
      // an event: the parents' arcs end at a new node, the children start new arcs
      Ring_expansion_output::Node node;
      node.level = level;
      if (gc.empty()) {
        node.kind = Ring_expansion_output::end;
        node.level = level - 1;
        ++out.terminations;
      } else {
        node.kind = Ring_expansion_output::branching;
        out.unions += gp.size() > 1;
        out.splits += gc.size() > 1;
      }
      for (std::size_t p : gp)
        node.rings.push_back(active[p]);
      out.nodes.push_back(node);
      const std::size_t id = out.nodes.size() - 1;
      for (std::size_t p : gp)
        out.arcs[arc_of[active[p]]].to = id;
      for (std::size_t c : gc) {
        out.arcs.push_back({id, npos, {child_ring[c]}});
        arc_of[child_ring[c]] = out.arcs.size() - 1;
        next_active.push_back(child_ring[c]);
      }
    }
    active.swap(next_active);
  }
  return out;
}

} // namespace reeb
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_RING_EXPANSION_H
