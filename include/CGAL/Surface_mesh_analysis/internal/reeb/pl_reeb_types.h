// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_PL_REEB_TYPES_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_PL_REEB_TYPES_H

// The input and output of the PL Reeb graph's sweep (pl_reeb_graph.h), and the union-find it
// shares with reeb_graph.h, apart from the sweep so that its callers need not parse it
// (internal/compiled/pl_reeb_graph.h).

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace reeb {

// The package's one union-find, over indices 0 … n-1 (path halving; the root of a class is its
// smallest index, which keeps the numbering of classes independent of the order of the unions).
// Not CGAL::Union_find: that one is a list of handles with an allocation per element, made for
// sets of objects, while every use here is over dense indices in a tight loop.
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

} // namespace reeb
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_PL_REEB_TYPES_H
