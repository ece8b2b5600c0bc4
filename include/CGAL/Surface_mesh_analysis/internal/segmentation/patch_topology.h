// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SEGMENTATION_PATCH_TOPOLOGY_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SEGMENTATION_PATCH_TOPOLOGY_H

// The topology of every patch of a face partition in one pass (thesis Section 4.6.3: "this last
// constraint ... is simply tested by evaluating the Euler formula on R_i"): faces, edges,
// vertices, boundary cycles, edge-connected components, and the vertices where a patch pinches
// (its faces around the vertex form two or more fans, so its boundary is not a union of simple
// closed curves there). Labels are read through a function face -> label; the label `npos`
// means "in no patch".

#include <CGAL/Surface_mesh_analysis/internal/reeb/pl_reeb_types.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace segmentation {

constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();

/// The counts of one patch.
struct Patch_counts
{
  long vertices = 0, edges = 0, faces = 0;
  std::size_t boundaries = 0; ///< boundary cycles (border of the mesh and cuts together)
  long euler() const { return vertices - edges + faces; }
  long genus() const { return (2 - euler() - long(boundaries)) / 2; }
  /// Genus 0 with at least one boundary: a cone, a cylinder or a body.
  bool zero_genus_with_boundary() const { return boundaries >= 1 && euler() == 2 - long(boundaries); }
};

/// The runs of faces of one label around `v` (cyclic for an interior vertex, linear for a
/// border vertex): fills `runs[label]` += 1 for each maximal run, for the labels met.
template <class TM, class Label>
void runs_around(const TM& tm, typename boost::graph_traits<TM>::vertex_descriptor v, const Label& label,
                 std::vector<std::pair<std::size_t, std::size_t>>& runs)
{
  runs.clear();
  std::vector<std::size_t> around; // labels of the faces in order, npos for the border
  for (auto h : CGAL::halfedges_around_target(v, tm))
    around.push_back(is_border(h, tm) ? npos : label(face(h, tm)));
  const std::size_t n = around.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t l = around[i];
    if (l == npos || around[(i + n - 1) % n] == l)
      continue; // not the start of a run (a full cycle of one label is handled below)
    bool found = false;
    for (auto& r : runs)
      if (r.first == l) {
        ++r.second;
        found = true;
      }
    if (!found)
      runs.push_back({l, 1});
  }
  if (runs.empty() && n > 0 && around[0] != npos)
    runs.push_back({around[0], 1}); // one label all around an interior vertex
}

/// True when some label has two or more fans of faces around `v`.
template <class TM, class Label>
bool is_pinch(const TM& tm, typename boost::graph_traits<TM>::vertex_descriptor v, const Label& label)
{
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  runs_around(tm, v, label, runs);
  for (const auto& r : runs)
    if (r.second >= 2)
      return true;
  return false;
}

/// Counts of every patch 0 … count−1 (vertices counted once per patch: exact when no vertex is
/// a pinch), O(n).
template <class TM, class Label>
std::vector<Patch_counts> patch_counts(const TM& tm, const Label& label, std::size_t count)
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  std::vector<Patch_counts> c(count);
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (auto v : vertices(tm)) {
    runs_around(tm, v, label, runs);
    for (const auto& r : runs)
      ++c[r.first].vertices;
  }
  const auto side = [&](halfedge_descriptor h) { return is_border(h, tm) ? npos : label(face(h, tm)); };
  for (auto e : edges(tm)) {
    const auto h = halfedge(e, tm);
    const std::size_t a = side(h), b = side(opposite(h, tm));
    if (a != npos)
      ++c[a].edges;
    if (b != npos && b != a)
      ++c[b].edges;
  }
  for (auto f : faces(tm))
    if (label(f) != npos)
      ++c[label(f)].faces;
  // boundary cycles: halfedges of a patch whose opposite is not in it, followed around targets
  std::vector<halfedge_descriptor> border;
  for (auto h : halfedges(tm)) {
    const std::size_t a = side(h);
    if (a != npos && side(opposite(h, tm)) != a)
      border.push_back(h);
  }
  std::vector<char> seen(num_halfedges(tm), 0);
  const auto index = [](halfedge_descriptor h) { return std::size_t(h); }; // Surface_mesh indices
  for (auto start : border) {
    if (seen[index(start)])
      continue;
    const std::size_t a = side(start);
    ++c[a].boundaries;
    halfedge_descriptor h = start;
    do {
      seen[index(h)] = 1;
      halfedge_descriptor g = next(h, tm);
      while (side(opposite(g, tm)) == a)
        g = next(opposite(g, tm), tm);
      h = g;
    } while (!seen[index(h)]);
  }
  return c;
}

/// Edge-connected components of each label: `component[face index]` in [0, result); faces in no
/// patch get npos. Components are numbered by their first face in the order of `faces(tm)`.
template <class TM, class Label, class FaceIndex>
std::size_t patch_components(const TM& tm, const Label& label, const FaceIndex& fi,
                             std::vector<std::size_t>& component)
{
  reeb::Union_find uf(num_faces(tm));
  for (auto e : edges(tm)) {
    const auto h = halfedge(e, tm);
    if (is_border(h, tm) || is_border(opposite(h, tm), tm))
      continue;
    const auto f = face(h, tm), g = face(opposite(h, tm), tm);
    if (label(f) != npos && label(f) == label(g))
      uf.unite(fi(f), fi(g));
  }
  component.assign(num_faces(tm), npos);
  std::vector<std::size_t> id(num_faces(tm), npos);
  std::size_t count = 0;
  for (auto f : faces(tm)) {
    if (label(f) == npos)
      continue;
    const std::size_t r = uf.find(fi(f));
    if (id[r] == npos)
      id[r] = count++;
    component[fi(f)] = id[r];
  }
  return count;
}

} // namespace segmentation
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SEGMENTATION_PATCH_TOPOLOGY_H
