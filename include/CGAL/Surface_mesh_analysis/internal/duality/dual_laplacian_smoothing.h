// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_DUAL_LAPLACIAN_SMOOTHING_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_DUAL_LAPLACIAN_SMOOTHING_H

// Dual Laplacian smoothing, Section 1.4.1 of the thesis (seed lines 550-590):
//   M_smooth^(k) = N_VF f^(k)_{lambda,mu}(L') B = N_VF f^(k)_{lambda,mu}(L') N_FV M       (1.7)
// with B = N_FV M the face barycenters (the dual vertices), L' = I - N_FF the Laplacian of the
// dual graph (N_FF row-stochastic over the at most three faces sharing an edge with a face:
// uniform or inverse-distance weights), and N_VF the normalised face-vertex matrix (each vertex
// becomes the average of the smoothed barycenters of its faces: the barycenter of its dual face).
// The thesis's reconstruction is not used: the smoothed barycenters violate (1.1)/(1.2).
// Every matrix has at most three non-zeros per row (N_VF: the valence), so an iteration costs
// O(n_F) and (1.7) O(k n_F + n_V).

#include <CGAL/Surface_mesh_analysis/internal/duality/laplacian_smoothing.h>
#include <CGAL/Surface_mesh_analysis/internal/duality/least_squares_reconstruction.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace duality {

/// FF neighbour lists by face index: the faces across the non-border edges of each face.
template <class TriangleMesh, class FaceIndexMap>
std::vector<std::vector<int>> face_neighbours(const TriangleMesh& tm, const FaceIndexMap& fim)
{
  std::vector<std::vector<int>> n(num_faces(tm));
  for (auto f : faces(tm)) {
    auto& row = n[get(fim, f)];
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      if (!is_border(opposite(h, tm), tm))
        row.push_back(int(get(fim, face(opposite(h, tm), tm))));
  }
  return n;
}

/// The normalised face-vertex matrix N_VF (n_V x n_F): row v has 1/m_v at the m_v faces of v.
template <class TriangleMesh, class FaceIndexMap, class VertexIndexMap>
Row_matrix vertex_face_matrix(const TriangleMesh& tm, const FaceIndexMap& fim, const VertexIndexMap& vim)
{
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(3 * num_faces(tm));
  for (auto v : vertices(tm)) {
    std::size_t m = 0;
    for (auto f : CGAL::faces_around_target(halfedge(v, tm), tm))
      if (f != boost::graph_traits<TriangleMesh>::null_face())
        ++m;
    for (auto f : CGAL::faces_around_target(halfedge(v, tm), tm))
      if (f != boost::graph_traits<TriangleMesh>::null_face())
        entries.emplace_back(int(get(vim, v)), int(get(fim, f)), 1.0 / double(m));
  }
  Row_matrix N(int(num_vertices(tm)), int(num_faces(tm)));
  N.setFromTriplets(entries.begin(), entries.end());
  return N;
}

/// (1.7) on the mesh's points; border vertices keep their input positions when `fix_border`.
template <class TriangleMesh, class VertexPointMap, class FaceIndexMap, class VertexIndexMap>
void dual_smoothing(const TriangleMesh& tm, const VertexPointMap& vpm, const FaceIndexMap& fim,
                    const VertexIndexMap& vim, double lambda, double mu, unsigned k,
                    bool inverse_distance, bool fix_border)
{
  const Eigen::MatrixX3d M = vertex_matrix(tm, vpm, vim);
  const Row_matrix NFV = face_vertex_matrix(tm, fim, vim);
  Eigen::MatrixX3d B = NFV * M;
  const Row_matrix W = normalized_adjacency(face_neighbours(tm, fim), B, inverse_distance,
                                            std::vector<char>());
  lambda_mu_filter(W, lambda, mu, k, B);
  Eigen::MatrixX3d smooth = vertex_face_matrix(tm, fim, vim) * B;
  if (fix_border)
    for (auto v : vertices(tm))
      if (CGAL::is_border(v, tm))
        smooth.row(int(get(vim, v))) = M.row(int(get(vim, v)));
  write_vertex_matrix(tm, vpm, vim, smooth);
}

} // namespace duality
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_DUAL_LAPLACIAN_SMOOTHING_H
