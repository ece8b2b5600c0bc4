// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_BARYCENTRIC_DUAL_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_BARYCENTRIC_DUAL_H

// The barycentric dual mesh M' = (B, G) of Section 1.2 of the thesis (seed lines 248-283):
// one dual vertex per face f at its barycenter b_f = (1/l) sum_i x_{v_i} (here l = 3), one dual
// face per interior primal vertex, whose vertices are the barycenters of the faces around it in
// counterclockwise order, so that the dual is oriented like the primal. The connectivity G is
// "completely defined by T": dual edges are the primal edges with at least one interior end.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace duality {

/// Barycenter of the triangle `f`, by the traits' `Construct_centroid_3` (exact with an exact
/// constructions kernel).
template <class TriangleMesh, class VertexPointMap, class GeomTraits>
typename GeomTraits::Point_3
face_barycenter(typename boost::graph_traits<TriangleMesh>::face_descriptor f,
                const TriangleMesh& tm, const VertexPointMap& vpm, const GeomTraits& gt)
{
  const auto h = halfedge(f, tm);
  return gt.construct_centroid_3_object()(get(vpm, source(h, tm)), get(vpm, target(h, tm)),
                                          get(vpm, target(next(h, tm), tm)));
}

/// The faces around the interior vertex `v` in counterclockwise order (seen from the side the
/// normals point to). With h0 = halfedge(v), from w = source(h0) to v, the first face is the one
/// of opposite(h0) and the last is face(h0): both contain the edge (v, w). CGAL's
/// `halfedges_around_target` turns clockwise, hence the reversal.
template <class PolygonMesh>
std::vector<typename boost::graph_traits<PolygonMesh>::face_descriptor>
faces_around_counterclockwise(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v,
                              const PolygonMesh& pm)
{
  std::vector<typename boost::graph_traits<PolygonMesh>::face_descriptor> ring;
  for (auto h : CGAL::halfedges_around_target(halfedge(v, pm), pm))
    ring.push_back(face(h, pm));
  std::reverse(ring.begin(), ring.end());
  return ring;
}

/// Builds the dual of `tm` into `dual` (cleared first). On return, `dual_vertex[i]` is the dual
/// vertex of the primal face of index i, `dual_face[j]` the dual face of the primal vertex of
/// index j (the null face for border vertices), and `primal_face`, `primal_vertex` the inverse
/// maps in the order the dual elements were created.
template <class TriangleMesh, class PolygonMesh, class VertexPointMap, class DualVertexPointMap,
          class GeomTraits, class FaceIndexMap, class VertexIndexMap>
void build_barycentric_dual(
    const TriangleMesh& tm, PolygonMesh& dual, const VertexPointMap& vpm,
    const DualVertexPointMap& dual_vpm, const GeomTraits& gt, const FaceIndexMap& fim,
    const VertexIndexMap& vim,
    std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& dual_vertex,
    std::vector<typename boost::graph_traits<PolygonMesh>::face_descriptor>& dual_face,
    std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& primal_face,
    std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& primal_vertex)
{
  using Dual_traits = boost::graph_traits<PolygonMesh>;
  clear(dual);
  dual_vertex.assign(num_faces(tm), Dual_traits::null_vertex());
  dual_face.assign(num_vertices(tm), Dual_traits::null_face());
  primal_face.clear();
  primal_vertex.clear();
  primal_face.reserve(num_faces(tm));
  for (auto f : faces(tm)) {
    const auto d = add_vertex(dual);
    put(dual_vpm, d, face_barycenter(f, tm, vpm, gt));
    dual_vertex[get(fim, f)] = d;
    primal_face.push_back(f);
  }
  std::vector<typename Dual_traits::vertex_descriptor> ring;
  for (auto v : vertices(tm)) {
    if (CGAL::is_border(v, tm))
      continue; // a border vertex has no closed fan of faces: no dual face (documented)
    ring.clear();
    for (auto f : faces_around_counterclockwise(v, tm))
      ring.push_back(dual_vertex[get(fim, f)]);
    if (ring.size() < 3)
      throw_input_error(Error_kind::wrong_topology, "dual_mesh: interior vertex ", get(vim, v),
                        " has valence ", ring.size(),
                        ": its dual face would have fewer than 3 sides");
    const auto df = CGAL::Euler::add_face(ring, dual);
    if (df == Dual_traits::null_face())
      throw_input_error(Error_kind::non_manifold_edge, "dual_mesh: the dual face of vertex ",
                        get(vim, v), " cannot be added: two faces around it share more than one "
                        "edge, so the dual would not be a manifold polygon mesh");
    dual_face[get(vim, v)] = df;
    primal_vertex.push_back(v);
  }
}

} // namespace duality
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_BARYCENTRIC_DUAL_H
