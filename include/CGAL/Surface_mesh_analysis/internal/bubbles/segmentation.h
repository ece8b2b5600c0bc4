// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_SEGMENTATION_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_SEGMENTATION_H

// Region growing of the thesis, Section 2.5 ("the input mesh is decomposed into patches using a
// region-growing procedure", the persistence voting) and Section 2.6 (p, q in the same patch
// when |L(p, R_i) − L(q, R_i)| ≤ ε): connected components of the graph of mesh edges whose two
// ends satisfy a predicate, and the adjacency of the components.

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace bubbles {

struct Grown_patches
{
  std::vector<std::size_t> vertex_patch;
  std::size_t patch_count = 0;
  std::vector<std::pair<std::size_t, std::size_t>> adjacency;
};

// `same(a, b)` for vertex indices a, b joined by an edge says whether they are in one patch.
template <class TriangleMesh, class VertexIndexMap, class Same>
Grown_patches grow_patches(const TriangleMesh& tm, VertexIndexMap vim, const Same& same)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  const std::size_t none = std::size_t(-1);
  std::vector<vertex_descriptor> by_index(num_vertices(tm));
  for (vertex_descriptor v : vertices(tm))
    by_index[get(vim, v)] = v;
  Grown_patches out;
  out.vertex_patch.assign(by_index.size(), none);
  std::vector<std::size_t> stack;
  for (std::size_t s = 0; s < by_index.size(); ++s) {
    if (out.vertex_patch[s] != none)
      continue;
    const std::size_t id = out.patch_count++;
    out.vertex_patch[s] = id;
    stack.assign(1, s);
    while (!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      for (vertex_descriptor w : vertices_around_target(halfedge(by_index[a], tm), tm)) {
        const std::size_t b = get(vim, w);
        if (out.vertex_patch[b] == none && same(a, b)) {
          out.vertex_patch[b] = id;
          stack.push_back(b);
        }
      }
    }
  }
  for (auto e : edges(tm)) {
    const std::size_t a = out.vertex_patch[get(vim, source(halfedge(e, tm), tm))];
    const std::size_t b = out.vertex_patch[get(vim, target(halfedge(e, tm), tm))];
    if (a != b)
      out.adjacency.emplace_back((std::min)(a, b), (std::max)(a, b));
  }
  std::sort(out.adjacency.begin(), out.adjacency.end());
  out.adjacency.erase(std::unique(out.adjacency.begin(), out.adjacency.end()), out.adjacency.end());
  return out;
}

} // namespace bubbles
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_SEGMENTATION_H
