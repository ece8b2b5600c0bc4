// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_ATLAS_ASSEMBLY_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_ATLAS_ASSEMBLY_H

// The charts of the atlas glued back into one mesh (thesis Section 4.7.2: the collection
// {(R_i, phi_i, Omega_i)} with the adjacency of the primitives): the chart faces in chart order,
// the vertices of adjacent charts welded (the input's vertices by their index, the vertices added
// on shared boundaries by their 3D point, identical on both sides after
// conform_shared_boundaries()), and the UV of every face corner.

#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/internal/atlas/shared_boundaries.h>

#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace atlas {

/// The chart of a conformed patch as global_parameterization.h's packing and certification take
/// it: its disk (cut along the seams of its links) with one UV per disk vertex.
template <class K>
cut_graph::Mapped_chart<K> mapped_chart(const Chart_work<K>& c)
{
  const auto& r = c.r;
  cut_graph::Mapped_chart<K> m;
  m.disk = parameterization::cut_refined_mesh(r);
  m.uv.assign(m.disk.mesh.number_of_vertices(), typename K::Point_2(0, 0));
  for (auto h : r.mesh.halfedges())
    if (!r.mesh.is_border(h))
      m.uv[std::size_t(m.disk.corner_vertex[std::size_t(h)])] = r.corner_uv[h];
  m.chart.faces = m.disk.mesh.number_of_faces();
  for (auto v : m.disk.mesh.vertices())
    m.chart.border_vertices += m.disk.mesh.is_border(v) ? 1 : 0;
  return m;
}

/// Welds the vertices of the charts: the vertex of `mesh` of every chart vertex.
template <class K, class Mesh, class Point>
std::vector<std::vector<typename Mesh::Vertex_index>>
weld_vertices(const std::vector<Chart_work<K>>& charts, const std::vector<Patch_mesh<Point>>& patches,
              std::size_t input_vertices, Mesh& mesh)
{
  using Vertex = typename Mesh::Vertex_index;
  std::vector<Vertex> of_input(input_vertices, Mesh::null_vertex());
  std::map<typename K::Point_3, Vertex> on_border; // vertices added on patch boundaries
  std::vector<std::vector<Vertex>> welded(charts.size());
  for (std::size_t c = 0; c < charts.size(); ++c) {
    const auto& m = charts[c].r.mesh;
    for (auto v : m.vertices()) {
      Vertex g;
      if (std::size_t(v) < charts[c].patch_vertices) {
        Vertex& slot = of_input[patches[c].vertex_origin[std::size_t(v)]];
        if (slot == Mesh::null_vertex())
          slot = mesh.add_vertex(m.point(v));
        g = slot;
      } else if (m.is_border(v)) {
        const auto inserted = on_border.insert({m.point(v), Mesh::null_vertex()});
        if (inserted.second)
          inserted.first->second = mesh.add_vertex(m.point(v));
        g = inserted.first->second;
      } else {
        g = mesh.add_vertex(m.point(v));
      }
      welded[c].push_back(g);
    }
  }
  return welded;
}

} // namespace atlas
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_ATLAS_ASSEMBLY_H
