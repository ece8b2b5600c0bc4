// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_ONE_RING_IDENTITIES_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_ONE_RING_IDENTITIES_H

// Proposition 3 of the thesis (Section 1.3.1, seed lines 287-336): around an interior vertex v of
// valence k, with f_1, ..., f_k the faces around v in order, f_1 and f_k the two faces of the edge
// (v, w), and b_i the barycenter of f_i,
//   k even:  sum_{i=1..k} (-1)^i b_i = 0                          (1.1)
//   k odd:   3 sum_{i=1..k} (-1)^{i+1} b_i = x_v + 2 x_w          (1.2)
// The coefficients do not depend on the positions. For odd k the left side of (1.2) does not
// depend on the direction in which the ring is walked (reversing it keeps every sign), so only
// the edge (v, w) matters; for even k reversing flips the sign of (1.1).

#include <CGAL/Surface_mesh_analysis/internal/duality/barycentric_dual.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstddef>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace duality {

/// sum_i (-1)^{i+1} b_i over the faces around `v` starting at one face of the edge (v, w) and
/// ending at the other, where w = source(h) and h is a halfedge from w to v. `barycenter(f)`
/// returns the barycenter of the face f; `Vector` is the traits' Vector_3.
template <class Vector, class TriangleMesh, class Barycenter>
Vector alternating_barycenter_sum(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                                  const TriangleMesh& tm, const Barycenter& barycenter,
                                  std::size_t& valence)
{
  Vector sum = CGAL::NULL_VECTOR;
  bool plus = true;
  valence = 0;
  for (auto g : CGAL::halfedges_around_target(h, tm)) {
    const Vector b = barycenter(face(g, tm)) - CGAL::ORIGIN;
    sum = plus ? sum + b : sum - b;
    plus = !plus;
    ++valence;
  }
  return sum;
}

/// The residual of (1.1) (k even) or (1.2) (k odd) at the interior vertex `v`, with w =
/// source(halfedge(v)): the vector that is zero when the barycenters are those of the mesh.
template <class Vector, class TriangleMesh, class Barycenter, class VertexPointMap>
Vector one_ring_residual(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                         const TriangleMesh& tm, const Barycenter& barycenter,
                         const VertexPointMap& vpm, std::size_t& valence)
{
  const auto h = halfedge(v, tm);
  const Vector alpha = alternating_barycenter_sum<Vector>(h, tm, barycenter, valence);
  if (valence % 2 == 0)
    return alpha; // (1.1): sum (-1)^{i+1} b_i = -sum (-1)^i b_i, zero either way
  const Vector xv = get(vpm, v) - CGAL::ORIGIN;
  const Vector xw = get(vpm, source(h, tm)) - CGAL::ORIGIN;
  return alpha * 3 - xv - xw * 2; // (1.2)
}

} // namespace duality
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_ONE_RING_IDENTITIES_H
