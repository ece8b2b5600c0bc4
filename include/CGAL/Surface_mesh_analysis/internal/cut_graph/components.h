// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_CUT_GRAPH_COMPONENTS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_CUT_GRAPH_COMPONENTS_H

// The cut graph and the global parameterization work on each connected component on its own
// (thesis Section 4.8: M is connected); these helpers copy a user mesh of any BGL type into one
// Surface_mesh per component, remembering where every vertex and face came from.

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace cut_graph {

/// One connected component as a Surface_mesh, with the origin of its elements.
template <class Point>
struct Component_mesh
{
  CGAL::Surface_mesh<Point> mesh;
  std::vector<std::size_t> vertex_origin; ///< mesh vertex -> input vertex index (npos: created)
  std::vector<std::size_t> face_origin;   ///< mesh face -> input face index
};

/// Splits `tm` into its edge-connected components, ordered by their smallest face index;
/// vertices keep their relative order within each component.
template <class Point, class TriangleMesh, class VPM, class VIM, class FIM>
std::vector<Component_mesh<Point>> split_components(const TriangleMesh& tm, VPM vpm, VIM vim, FIM fim)
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  const std::size_t nf = num_faces(tm);
  std::vector<face_descriptor> face_of(nf);
  for (auto f : faces(tm))
    face_of[get(fim, f)] = f;
  std::vector<std::size_t> component(nf, std::size_t(-1));
  std::size_t count = 0;
  for (std::size_t seed = 0; seed < nf; ++seed) {
    if (component[seed] != std::size_t(-1))
      continue;
    std::vector<std::size_t> stack{seed};
    component[seed] = count;
    while (!stack.empty()) {
      const face_descriptor f = face_of[stack.back()];
      stack.pop_back();
      for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
        const auto o = opposite(h, tm);
        if (is_border(o, tm))
          continue;
        const std::size_t g = get(fim, face(o, tm));
        if (component[g] == std::size_t(-1)) {
          component[g] = count;
          stack.push_back(g);
        }
      }
    }
    ++count;
  }
  std::vector<Component_mesh<Point>> parts(count);
  std::vector<typename CGAL::Surface_mesh<Point>::Vertex_index> copy(num_vertices(tm));
  std::vector<std::size_t> copied_in(num_vertices(tm), std::size_t(-1));
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertex_of(num_vertices(tm));
  for (auto v : vertices(tm))
    vertex_of[get(vim, v)] = v;
  // Vertices in index order, each into the component of its faces.
  for (std::size_t f = 0; f < nf; ++f)
    for (auto v : CGAL::vertices_around_face(halfedge(face_of[f], tm), tm))
      copied_in[get(vim, v)] = component[f];
  for (std::size_t i = 0; i < vertex_of.size(); ++i) {
    if (copied_in[i] == std::size_t(-1))
      continue;
    auto& part = parts[copied_in[i]];
    copy[i] = part.mesh.add_vertex(Point(get(vpm, vertex_of[i])));
    part.vertex_origin.push_back(i);
  }
  for (std::size_t f = 0; f < nf; ++f) {
    auto& part = parts[component[f]];
    const auto h = halfedge(face_of[f], tm);
    part.mesh.add_face(copy[get(vim, source(h, tm))], copy[get(vim, target(h, tm))],
                       copy[get(vim, target(next(h, tm), tm))]);
    part.face_origin.push_back(f);
  }
  return parts;
}

} // namespace cut_graph
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_CUT_GRAPH_COMPONENTS_H
