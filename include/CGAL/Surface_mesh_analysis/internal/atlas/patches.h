// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_ATLAS_PATCHES_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_ATLAS_PATCHES_H

// The patches of a segmentation as meshes of their own (thesis Section 4.7.2: the atlas is the
// collection of the patches R_i with their maps phi_i). A patch is copied out of the input with
// one vertex per fan of its faces around each input vertex: two faces of the patch meet at a
// vertex in one patch vertex only when they are joined through edges of the patch around it. So
// a patch that touches itself at a vertex (a contour through a vertex) becomes a manifold mesh,
// and its invariants are those topology.h computes for it ("as if the vertex were split").

#include <CGAL/Surface_mesh_analysis/Exception.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace atlas {

/// One patch as a Surface_mesh, with the origin of its elements.
template <class Point>
struct Patch_mesh
{
  CGAL::Surface_mesh<Point> mesh;
  std::vector<std::size_t> vertex_origin; ///< patch vertex -> input vertex index
  std::vector<std::size_t> face_origin;   ///< patch face -> input face index
};

/// Union-find with path halving over 0..n-1.
class Disjoint_sets
{
public:
  explicit Disjoint_sets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
  std::size_t find(std::size_t i)
  {
    while (parent_[i] != i)
      i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void unite(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

private:
  std::vector<std::size_t> parent_;
};

/// Position (0, 1, 2) of the halfedge `h` in its face, counted from `halfedge(face(h))`.
template <class TriangleMesh>
std::size_t corner_position(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                            const TriangleMesh& tm)
{
  std::size_t j = 0;
  for (auto g : CGAL::halfedges_around_face(halfedge(face(h, tm), tm), tm)) {
    if (g == h)
      return j;
    ++j;
  }
  return j;
}

/// Copies each patch of `tm` (`patch_of[face index]` in [0, k)) into its own mesh, one vertex
/// per fan of patch faces around each input vertex (see the file comment). Faces keep their
/// relative order. \pre `tm` is a manifold triangle mesh.
template <class Point, class TriangleMesh, class VPM, class VIM, class FIM>
std::vector<Patch_mesh<Point>> split_patches(const TriangleMesh& tm, const std::vector<std::size_t>& patch_of,
                                             std::size_t k, VPM vpm, VIM vim, FIM fim)
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using Mesh = CGAL::Surface_mesh<Point>;
  const std::size_t nf = num_faces(tm);
  std::vector<face_descriptor> face_of(nf);
  for (auto f : faces(tm))
    face_of[get(fim, f)] = f;
  // Corner 3 i + j is the corner at target(h_j) of face i. The corner of h and the corner of
  // opposite(next(h)) (same target, across the edge next(h)) are one fan when both faces are in
  // the same patch.
  Disjoint_sets fans(3 * nf);
  for (std::size_t i = 0; i < nf; ++i) {
    std::size_t j = 0;
    for (auto h : CGAL::halfedges_around_face(halfedge(face_of[i], tm), tm)) {
      const auto o = opposite(next(h, tm), tm);
      if (!is_border(o, tm) && patch_of[get(fim, face(o, tm))] == patch_of[i])
        fans.unite(3 * i + j, 3 * get(fim, face(o, tm)) + corner_position(o, tm));
      ++j;
    }
  }
  std::vector<Patch_mesh<Point>> patches(k);
  std::vector<typename Mesh::Vertex_index> vertex_of_fan(3 * nf, Mesh::null_vertex());
  for (std::size_t i = 0; i < nf; ++i) {
    Patch_mesh<Point>& patch = patches[patch_of[i]];
    std::vector<typename Mesh::Vertex_index> corners;
    std::size_t j = 0;
    for (auto h : CGAL::halfedges_around_face(halfedge(face_of[i], tm), tm)) {
      const std::size_t root = fans.find(3 * i + j++);
      if (vertex_of_fan[root] == Mesh::null_vertex()) {
        vertex_of_fan[root] = patch.mesh.add_vertex(Point(get(vpm, target(h, tm))));
        patch.vertex_origin.push_back(get(vim, target(h, tm)));
      }
      corners.push_back(vertex_of_fan[root]);
    }
    if (patch.mesh.add_face(corners) == Mesh::null_face())
      throw Internal_error("parameterize_atlas: a patch face could not be copied");
    patch.face_origin.push_back(i);
  }
  return patches;
}

} // namespace atlas
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_ATLAS_PATCHES_H
