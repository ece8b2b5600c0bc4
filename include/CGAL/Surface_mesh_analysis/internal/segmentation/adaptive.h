// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SEGMENTATION_ADAPTIVE_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SEGMENTATION_ADAPTIVE_H

// The adaptive refinement of Section 4.6.2: for each patch R_i whose measure exceeds the
// threshold (the L2 or Linf stretch of its map, or the multi-scale curvature of its vertices),
// insert the iso-contour f^-1(ᾱ) of the averaged value ᾱ of f on its boundary components, and
// subdivide R_i along it. Cutting a 0-genus patch along disjoint simple curves leaves 0-genus
// pieces, so the pieces "always fall in the previous classification".
//
// ᾱ is the mean over the boundary components of the mean of f on each. When the boundaries all
// have the same mean (a cone, or a patch between two contours of one level), that value is the
// boundary itself, so ᾱ is taken half way to the value of f in the patch farthest from it; ᾱ is
// then moved, when it equals a vertex value of the patch, half way to the next larger one
// (doc/pages/developer.md: Exactness: our own levels lie strictly between vertex values).
//
// The contour is inserted into the whole refined mesh with the field f on the patch's vertices
// and ᾱ itself on every other vertex: an edge with an end at ᾱ is never split, so only the
// patch's edges are (and, where the patch's boundary edges are crossed, the neighbouring faces,
// which keep their patch: a refinement that does not change their topology).

#include <CGAL/Surface_mesh_analysis/internal/segmentation/zero_genus.h>
#include <CGAL/Surface_mesh_analysis/patch_parameterization.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace segmentation {

/// The normalized L2 (or Linf) stretch of the map of Proposition 15 of patch `p` (its longest
/// boundary on a circle, the others free; `parameterize_with_free_boundaries()`); +infinity when
/// the patch cannot be mapped.
template <class K>
double patch_stretch(const State<K>& s, std::size_t p, bool linf)
{
  using Mesh = typename State<K>::Mesh;
  std::vector<typename Mesh::Vertex_index> to_mesh;
  const Mesh sub = extract_patch(s, p, to_mesh);
  auto uv = get(CGAL::dynamic_vertex_property_t<typename K::Point_2>(), sub);
  try {
    parameterize_with_free_boundaries(sub, uv, Mesh::null_halfedge());
    const Distortion_summary d = distortion_summary(sub, uv);
    return linf ? d.normalized_stretch_Linf : d.normalized_stretch_L2;
  } catch (const Invalid_input&) {
    return std::numeric_limits<double>::infinity();
  }
}

/// ᾱ of patch `p` (see the file comment); false when no level strictly inside the patch's range
/// of values exists.
template <class K>
bool averaged_level(const State<K>& s, std::size_t p, double& alpha)
{
  const auto& m = s.mesh;
  const auto in = [&](typename State<K>::halfedge_descriptor h) { return !m.is_border(h) && s.patch[m.face(h)] == p; };
  std::vector<char> seen(m.number_of_halfedges(), 0);
  std::vector<double> means, values;
  for (auto h : m.halfedges()) {
    if (in(h))
      values.push_back(s.field[m.target(h)]);
    if (!in(h) || in(m.opposite(h)) || seen[std::size_t(h)])
      continue;
    double sum = 0;
    std::size_t n = 0;
    auto g = h;
    do { // the boundary cycle of h, as in patch_counts()
      seen[std::size_t(g)] = 1;
      sum += s.field[m.target(g)];
      ++n;
      auto k = m.next(g);
      while (in(m.opposite(k)))
        k = m.next(m.opposite(k));
      g = k;
    } while (!seen[std::size_t(g)]);
    means.push_back(sum / double(n));
  }
  if (means.empty() || values.empty())
    return false;
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  double a = 0;
  for (double x : means)
    a += x / double(means.size());
  if (std::all_of(means.begin(), means.end(), [&](double x) { return x == means.front(); })) {
    const double far = std::abs(values.front() - a) > std::abs(values.back() - a) ? values.front() : values.back();
    a = a + (far - a) / 2;
  }
  auto it = std::lower_bound(values.begin(), values.end(), a);
  if (it != values.end() && *it == a) {
    if (it + 1 == values.end())
      return false;
    a = *it + (*(it + 1) - *it) / 2;
  }
  if (!(values.front() < a && a < values.back()) ||
      std::binary_search(values.begin(), values.end(), a))
    return false;
  alpha = a;
  return true;
}

/// Inserts f^-1(ᾱ) into patch `p` and splits it along it; false when nothing was cut.
template <class K>
bool refine_patch(State<K>& s, std::size_t p)
{
  using Mesh = typename State<K>::Mesh;
  using V = typename Mesh::Vertex_index;
  using F = typename Mesh::Face_index;
  double alpha = 0;
  if (!averaged_level(s, p, alpha))
    return false;
  auto& m = s.mesh;
  auto g = m.template add_property_map<V, double>("v:sma_adaptive", alpha).first;
  for (auto v : m.vertices())
    g[v] = alpha;
  for (auto f : m.faces())
    if (s.patch[f] == p)
      for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
        g[v] = s.field[v];
  Isocontour_options<Mesh> iso;
  iso.on_new_vertex = interpolate_on_split<Mesh>(s.field);
  const std::vector<std::pair<F, F>> new_faces =
      insert_isocontours(m, g, std::vector<double>{alpha}, iso).new_faces;
  for (const auto& nf : new_faces) {
    s.patch[nf.first] = s.patch[nf.second];
    s.origin[nf.first] = s.origin[nf.second];
  }
  // the sides of the contour: components of the patch's faces on one side
  std::vector<std::size_t> side(m.number_of_faces(), npos);
  for (auto f : m.faces())
    if (s.patch[f] == p)
      side[std::size_t(f)] = is_below_isovalue(f, m, g, alpha) ? 0 : 1;
  m.remove_property_map(g);
  std::vector<std::size_t> component;
  const std::size_t pieces =
      patch_components(m, [&](F f) { return side[std::size_t(f)]; }, [](F f) { return std::size_t(f); }, component);
  if (pieces < 2)
    return false;
  for (auto f : m.faces())
    if (component[std::size_t(f)] != npos)
      s.patch[f] = component[std::size_t(f)] == 0 ? p : s.patch_count + component[std::size_t(f)] - 1;
  s.patch_count += pieces - 1;
  return true;
}

} // namespace segmentation
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SEGMENTATION_ADAPTIVE_H
