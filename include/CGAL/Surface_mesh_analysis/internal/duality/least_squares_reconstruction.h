// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_LEAST_SQUARES_RECONSTRUCTION_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_LEAST_SQUARES_RECONSTRUCTION_H

// The least-squares reconstruction of Section 1.3.3 of the thesis (seed lines 470-497): the face
// barycenters B satisfy N_FV M = B (1.5), N_FV the normalised vertex-face matrix (1/3 at the
// three vertices of every face); we solve the normal equations N_FV^T N_FV M = N_FV^T B per
// coordinate. The thesis quotes O(n_V^3) for a dense solve; with a sparse Cholesky factorisation
// (Eigen's SimplicialLDLT, fill-reducing AMD ordering) it is far less, but still well above the
// linear algorithm of Section 1.3.2, which is what the benchmark measures.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/number_utils.h>

#include <CGAL/Surface_mesh_analysis/internal/compiled/sparse_solvers.h>

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace duality {

/// The normalised vertex-face matrix N_FV (n_F x n_V) of a triangle mesh: row f has 1/3 at the
/// columns of the three vertices of f.
template <class TriangleMesh, class FaceIndexMap, class VertexIndexMap>
Eigen::SparseMatrix<double, Eigen::RowMajor>
face_vertex_matrix(const TriangleMesh& tm, const FaceIndexMap& fim, const VertexIndexMap& vim)
{
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(3 * num_faces(tm));
  for (auto f : faces(tm))
    for (auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      entries.emplace_back(int(get(fim, f)), int(get(vim, v)), 1.0 / 3.0);
  Eigen::SparseMatrix<double, Eigen::RowMajor> N(int(num_faces(tm)), int(num_vertices(tm)));
  N.setFromTriplets(entries.begin(), entries.end());
  return N;
}

struct Least_squares_stats
{
  double max_face_residual = 0; // max over faces of |b - (x_u + x_v + x_w)/3| after the solve
  double smallest_pivot = 0;    // min |D_ii| / max |D_ii| of the LDL^T factorisation
};

/// Solves (1.5) in the least-squares sense and writes the positions with `set_point(v, x, y, z)`.
/// Throws `Invalid_input` (wrong_topology) when N_FV^T N_FV is singular (the barycenters do not
/// determine the mesh) and `bad_parameter` when a barycenter is not finite.
template <class TriangleMesh, class Barycenter, class FaceIndexMap, class VertexIndexMap,
          class SetPoint>
Least_squares_stats least_squares_reconstruction(const TriangleMesh& tm, const Barycenter& barycenter,
                                                 const FaceIndexMap& fim, const VertexIndexMap& vim,
                                                 const SetPoint& set_point, const char* caller)
{
  const auto N = face_vertex_matrix(tm, fim, vim);
  Eigen::MatrixX3d B(int(num_faces(tm)), 3);
  for (auto f : faces(tm)) {
    const auto b = barycenter(f);
    for (int k = 0; k < 3; ++k) {
      const double x = CGAL::to_double(b[k]);
      if (!std::isfinite(x))
        throw_input_error(Error_kind::bad_parameter, caller, ": barycenter of face ", get(fim, f),
                          " is not finite");
      B(int(get(fim, f)), k) = x;
    }
  }
  // Pivots are relative to the largest; N_FV^T N_FV has entries in [1/9, m/9], so a relative
  // pivot below 1e-12 is a zero pivot up to rounding: the matrix is singular.
  Eigen::MatrixX3d M;
  const compiled::Normal_equations_outcome solved = compiled::solve_normal_equations(N, B, M, 1e-12);
  Least_squares_stats stats;
  stats.smallest_pivot = solved.smallest_pivot;
  stats.max_face_residual = solved.max_residual;
  if (!solved.solved)
    throw_input_error(Error_kind::wrong_topology, caller, ": N_FV^T N_FV is singular (relative ",
                      "pivot ", stats.smallest_pivot, "): the barycenters do not determine the ",
                      "vertices (a mesh whose vertices all have even valence is 3-colourable and ",
                      "has a 2-dimensional family of solutions)");
  for (auto v : vertices(tm)) {
    const int i = int(get(vim, v));
    set_point(v, M(i, 0), M(i, 1), M(i, 2));
  }
  return stats;
}

} // namespace duality
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_LEAST_SQUARES_RECONSTRUCTION_H
