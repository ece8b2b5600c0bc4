// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_CUT_MESH_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_CUT_MESH_H

// The working representation of the k-boundary parameterization (thesis, Section 4.7, proof of
// Proposition 16): the *refined* mesh R (the input with the link segments inserted, never cut),
// seam flags on its edges, and a UV per face corner (the UV of target(h) seen from face(h)), as
// CGAL's Seam_mesh stores them. The *cut* mesh D ("duplicating the cut [p, q] to [q, p]") is
// rebuilt from R whenever a step needs it: each vertex of R becomes one vertex of D per fan of
// faces between two seam or border edges. D's faces have the indices of R's faces, so faces and
// corners correspond one to one.

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace parameterization {

template <class K>
struct Refined_mesh
{
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
  using vertex_descriptor = typename Mesh::Vertex_index;
  using halfedge_descriptor = typename Mesh::Halfedge_index;
  using edge_descriptor = typename Mesh::Edge_index;
  using face_descriptor = typename Mesh::Face_index;

  Mesh mesh;
  typename Mesh::template Property_map<halfedge_descriptor, typename K::Point_2> corner_uv;
  typename Mesh::template Property_map<edge_descriptor, bool> seam;
  // Seams given before the first step (the meridians of a cut graph), not links: they bound
  // loops to join like border edges do.
  typename Mesh::template Property_map<edge_descriptor, bool> preset;
  // Halfedges (on the side of their face) of the chosen outer loop: a halfedge, not an edge,
  // because the outer loop may be one side of a preset seam.
  typename Mesh::template Property_map<halfedge_descriptor, bool> outer;
  typename Mesh::template Property_map<face_descriptor, std::size_t> origin;

  void init_properties()
  {
    corner_uv = mesh.template add_property_map<halfedge_descriptor, typename K::Point_2>(
                        "h:sma_uv", typename K::Point_2(0, 0)).first;
    seam = mesh.template add_property_map<edge_descriptor, bool>("e:sma_seam", false).first;
    preset = mesh.template add_property_map<edge_descriptor, bool>("e:sma_preset", false).first;
    outer = mesh.template add_property_map<halfedge_descriptor, bool>("h:sma_outer", false).first;
    origin = mesh.template add_property_map<face_descriptor, std::size_t>("f:sma_origin", 0).first;
  }

  /// A border of the cut surface: an edge of R on its border or a seam.
  bool is_cut(edge_descriptor e) const { return mesh.is_border(e) || seam[e]; }

  /// A seam made by a link (not preset).
  bool is_link(edge_descriptor e) const { return seam[e] && !preset[e]; }

  /// An edge of a loop to join: on the border or a preset seam.
  bool bounds_loop(edge_descriptor e) const { return mesh.is_border(e) || preset[e]; }
};

/// The cut surface D of a refined mesh.
template <class K>
struct Cut_mesh
{
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
  Mesh mesh;
  std::vector<typename Mesh::Vertex_index> to_refined;    ///< D vertex -> R vertex
  std::vector<typename Mesh::Vertex_index> corner_vertex; ///< R halfedge -> D vertex (its corner)
};

/// Builds the cut surface of `R`: one vertex per fan of corners of each vertex, fans separated
/// by the edges where `is_cut(edge)` holds (the border edges must be among them).
template <class K, class IsCut>
Cut_mesh<K> cut_mesh_along(const typename Refined_mesh<K>::Mesh& R, const IsCut& is_cut)
{
  using Mesh = typename Refined_mesh<K>::Mesh;
  using halfedge_descriptor = typename Mesh::Halfedge_index;
  using vertex_descriptor = typename Mesh::Vertex_index;
  Cut_mesh<K> d;
  d.corner_vertex.assign(R.number_of_halfedges(), Mesh::null_vertex());
  for (vertex_descriptor v : R.vertices()) {
    // Corners of v: halfedges h with target v and a face. Rotation h -> opposite(next(h))
    // crosses edge(next(h)); a fan starts at a corner whose edge(h) is cut.
    std::vector<halfedge_descriptor> starts;
    halfedge_descriptor any = Mesh::null_halfedge();
    for (halfedge_descriptor h : CGAL::halfedges_around_target(v, R)) {
      if (R.is_border(h))
        continue;
      any = h;
      if (is_cut(R.edge(h)))
        starts.push_back(h);
    }
    if (any == Mesh::null_halfedge())
      continue;
    if (starts.empty())
      starts.push_back(any);
    for (halfedge_descriptor s : starts) {
      const vertex_descriptor dv = d.mesh.add_vertex(R.point(v));
      d.to_refined.push_back(v);
      halfedge_descriptor h = s;
      while (true) {
        d.corner_vertex[std::size_t(h)] = dv;
        const halfedge_descriptor n = R.next(h);
        if (is_cut(R.edge(n)))
          break;
        h = R.opposite(n);
        if (h == s)
          break;
      }
    }
  }
  for (auto f : R.faces()) {
    const halfedge_descriptor h0 = R.halfedge(f), h1 = R.next(h0), h2 = R.next(h1);
    d.mesh.add_face(d.corner_vertex[std::size_t(h0)], d.corner_vertex[std::size_t(h1)],
                    d.corner_vertex[std::size_t(h2)]);
  }
  return d;
}

/// Builds D: one vertex per fan of corners of each R vertex, fans separated by cut edges.
template <class K>
Cut_mesh<K> cut_refined_mesh(const Refined_mesh<K>& r)
{
  return cut_mesh_along<K>(r.mesh, [&r](typename Refined_mesh<K>::edge_descriptor e) { return r.is_cut(e); });
}

/// The R halfedge of a non-border D halfedge (same face, same target).
template <class K>
typename Refined_mesh<K>::halfedge_descriptor
refined_halfedge(const Refined_mesh<K>& r, const Cut_mesh<K>& d,
                 typename Refined_mesh<K>::halfedge_descriptor hd)
{
  const auto f = d.mesh.face(hd);
  const auto target_r = d.to_refined[std::size_t(d.mesh.target(hd))];
  for (auto h : CGAL::halfedges_around_face(r.mesh.halfedge(f), r.mesh))
    if (r.mesh.target(h) == target_r)
      return h;
  return Refined_mesh<K>::Mesh::null_halfedge();
}

} // namespace parameterization
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_CUT_MESH_H
