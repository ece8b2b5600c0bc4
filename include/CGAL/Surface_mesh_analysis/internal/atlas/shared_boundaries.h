// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_ATLAS_SHARED_BOUNDARIES_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_ATLAS_SHARED_BOUNDARIES_H

// Adjacent charts of the atlas (thesis Section 4.7.2: the arcs of the shape graph glue the
// patches) must be sampled identically along the curve they share. The patches share the
// input's vertices, but `parameterize_patch()` may split a boundary edge where a link path
// starts or ends (Proposition 16: the ends p and q of a straight link lie anywhere on their
// boundaries). Each such point is inserted into the other chart too, on the same input edge, at
// the same 3D point: the border edge of that chart is split there in 3D and UV (its UV by linear
// interpolation on the border edge, which keeps a convex border convex) and its face split
// through the opposite vertex. Points are ordered along an input edge by the exact comparison of
// their distances to one end (`compare_distance_3`), so both sides agree on the order.

#include <CGAL/Surface_mesh_analysis/internal/atlas/patches.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/segment_insertion.h>
#include <CGAL/Surface_mesh_analysis/patch_parameterization.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace atlas {

/// A chart being built: the refined patch mesh with its corner UVs and seams (the working
/// representation of `parameterize_patch()`), and how many of its vertices are patch vertices
/// (the first ones: `parameterize_patch()` copies the patch, then only adds vertices).
template <class K>
struct Chart_work
{
  parameterization::Refined_mesh<K> r;
  std::size_t patch_vertices = 0;
  std::size_t inserted_on_shared = 0; ///< vertices added here for the neighbours' link ends
};

/// Fills `c` with the refined mesh of a patch parameterization, the UV of every corner, its
/// seams and the patch face of every face. In place: the property maps of a Refined_mesh point
/// into its mesh, so a Chart_work must not be copied or moved once filled.
template <class K>
void fill_chart_work(Chart_work<K>& c, Patch_parameterization<K>&& p, std::size_t patch_vertices)
{
  c.patch_vertices = patch_vertices;
  auto& r = c.r;
  r.mesh = std::move(p.refined);
  r.init_properties();
  for (auto e : p.seam_edges)
    r.seam[e] = true;
  // The disk has the faces of the refined mesh (same indices): match corners by their target.
  for (auto f : r.mesh.faces()) {
    r.origin[f] = p.face_origin[std::size_t(f)];
    for (auto h : CGAL::halfedges_around_face(r.mesh.halfedge(f), r.mesh))
      for (auto hd : CGAL::halfedges_around_face(p.disk.halfedge(f), p.disk))
        if (p.disk_to_refined[std::size_t(p.disk.target(hd))] == r.mesh.target(h))
          r.corner_uv[h] = p.uv[std::size_t(p.disk.target(hd))];
  }
}

/// The border of a chart cut at its patch vertices: each run goes from a patch vertex to the
/// next along the border (the direction of the border halfedges), through the vertices that
/// `parameterize_patch()` inserted on that patch edge.
template <class K>
std::vector<std::vector<typename parameterization::Refined_mesh<K>::vertex_descriptor>>
border_runs(const Chart_work<K>& c)
{
  using Mesh = typename parameterization::Refined_mesh<K>::Mesh;
  const Mesh& m = c.r.mesh;
  std::vector<std::vector<typename Mesh::Vertex_index>> runs;
  std::vector<char> seen(m.number_of_halfedges(), 0);
  auto original = [&](typename Mesh::Vertex_index v) { return std::size_t(v) < c.patch_vertices; };
  for (auto h0 : m.halfedges()) {
    if (!m.is_border(h0) || seen[std::size_t(h0)] || !original(m.source(h0)))
      continue;
    // Runs of the cycle of h0, starting at its patch vertex source(h0).
    auto h = h0;
    std::vector<typename Mesh::Vertex_index> run{m.source(h0)};
    do {
      seen[std::size_t(h)] = 1;
      run.push_back(m.target(h));
      if (original(m.target(h))) {
        runs.push_back(run);
        run.assign(1, m.target(h));
      }
      h = m.next(h);
    } while (h != h0);
  }
  return runs;
}

/// One side of a shared input edge: the run of one chart on it.
template <class K>
struct Edge_side
{
  std::size_t chart;
  std::vector<typename parameterization::Refined_mesh<K>::vertex_descriptor> run;
};

/// Splits the border edge (u, v) of the chart at the point z (exactly z in 3D; the UV
/// interpolated at its distance ratio along the edge) and returns the new vertex.
template <class K>
typename parameterization::Refined_mesh<K>::vertex_descriptor
split_border_edge_at(Chart_work<K>& c, typename parameterization::Refined_mesh<K>::vertex_descriptor u,
                     typename parameterization::Refined_mesh<K>::vertex_descriptor v,
                     const typename K::Point_3& z)
{
  auto& m = c.r.mesh;
  auto h = m.halfedge(u, v);
  if (m.is_border(h))
    h = m.opposite(h);
  const double to_z = std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(m.source(h)), z)));
  const double all = std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h)))));
  const auto xw = parameterization::split_edge_at(c.r, h, typename K::FT(all > 0 ? to_z / all : 0.5));
  const auto w = m.target(xw);
  m.point(w) = z;
  ++c.inserted_on_shared;
  return w;
}

/// Inserts into `to` (a run from a to b) every inner point of `from` that it lacks, each on the
/// edge of the run between the points just before and just after it along the input edge.
template <class K>
void insert_missing_points(Chart_work<K>& chart, Edge_side<K>& to, const Chart_work<K>& other,
                           const Edge_side<K>& from)
{
  const auto& m = chart.r.mesh;
  const auto& om = other.r.mesh;
  const typename K::Point_3 a = m.point(to.run.front());
  const auto compare = K().compare_distance_3_object();
  for (std::size_t i = 1; i + 1 < from.run.size(); ++i) {
    const typename K::Point_3 z = om.point(from.run[i]);
    std::size_t after = 1; // the first run vertex not closer to a than z
    while (after + 1 < to.run.size() && compare(a, m.point(to.run[after]), z) == CGAL::SMALLER)
      ++after;
    if (after + 1 < to.run.size() && m.point(to.run[after]) == z)
      continue;
    const auto w = split_border_edge_at(chart, to.run[after - 1], to.run[after], z);
    to.run.insert(to.run.begin() + std::ptrdiff_t(after), w);
  }
}

/// Makes every input edge shared by two charts carry the same points on both sides.
/// `patches[c].vertex_origin` maps the patch vertices of chart c to input vertices.
template <class K, class Point>
void conform_shared_boundaries(std::vector<Chart_work<K>>& charts, const std::vector<Patch_mesh<Point>>& patches)
{
  std::map<std::pair<std::size_t, std::size_t>, std::vector<Edge_side<K>>> sides;
  for (std::size_t c = 0; c < charts.size(); ++c)
    for (auto& run : border_runs(charts[c])) {
      std::size_t a = patches[c].vertex_origin[std::size_t(run.front())];
      std::size_t b = patches[c].vertex_origin[std::size_t(run.back())];
      if (a > b) { // orient every side from the smaller input vertex
        std::swap(a, b);
        std::reverse(run.begin(), run.end());
      }
      sides[{a, b}].push_back({c, std::move(run)});
    }
  for (auto& entry : sides) {
    auto& s = entry.second;
    if (s.size() != 2 || (s[0].run.size() == 2 && s[1].run.size() == 2))
      continue; // a border edge of the input, or nothing inserted on either side
    const Edge_side<K> first = s[0], second = s[1];
    insert_missing_points(charts[s[0].chart], s[0], charts[second.chart], second);
    insert_missing_points(charts[s[1].chart], s[1], charts[first.chart], first);
  }
}

} // namespace atlas
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_ATLAS_SHARED_BOUNDARIES_H
