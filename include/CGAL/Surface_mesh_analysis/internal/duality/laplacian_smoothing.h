// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_LAPLACIAN_SMOOTHING_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_LAPLACIAN_SMOOTHING_H

// Laplacian and Taubin smoothing, Section 1.4 of the thesis (seed lines 501-548):
//   x_v <- (1 - lambda) x_v + lambda / (sum_i w_i) sum_i w_i x_{v_i}     (1.6 for w_i = 1)
// i.e. M <- f_lambda(L) M with f_lambda(t) = 1 - lambda t and L = I - N_VV (N_VV row-stochastic,
// uniform or inverse-distance weights w_i = 1 / |x_v - x_{v_i}|), and Taubin's lambda|mu filter
// M <- f_lambda(L) f_mu(L) M, applied k times: f^(k)_{lambda,mu}(L) M.
//
// The weights are computed once from the input geometry, so that the filter is the linear
// operator f^(k)(L) of the thesis (Taubin's "linear" filter); each step is one sparse product with
// a matrix of n_V + n_E*2 non-zeros, hence linear in the size of the mesh.

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace duality {

using Row_matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

/// Normalised adjacency matrix of a point set with the given neighbour lists: row i holds
/// w_ij / sum_j w_ij, w_ij = 1 (uniform) or 1 / |p_i - p_j| (inverse distance; a row with a zero
/// distance falls back to uniform weights). Rows listed in `fixed` are the identity row, so that
/// f_lambda(L) leaves them in place.
inline Row_matrix normalized_adjacency(const std::vector<std::vector<int>>& neighbours,
                                       const Eigen::MatrixX3d& points, bool inverse_distance,
                                       const std::vector<char>& fixed)
{
  std::vector<Eigen::Triplet<double>> entries;
  std::size_t count = 0;
  for (const auto& n : neighbours)
    count += n.size();
  entries.reserve(count + neighbours.size());
  std::vector<double> w;
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    const auto& n = neighbours[i];
    if ((!fixed.empty() && fixed[i]) || n.empty()) {
      entries.emplace_back(int(i), int(i), 1.0);
      continue;
    }
    w.assign(n.size(), 1.0);
    if (inverse_distance) {
      bool zero = false;
      for (std::size_t j = 0; j < n.size() && !zero; ++j) {
        const double d = (points.row(int(i)) - points.row(n[j])).norm();
        zero = !(d > 0);
        w[j] = zero ? 1.0 : 1.0 / d;
      }
      if (zero)
        w.assign(n.size(), 1.0);
    }
    double sum = 0;
    for (double x : w)
      sum += x;
    for (std::size_t j = 0; j < n.size(); ++j)
      entries.emplace_back(int(i), n[j], w[j] / sum);
  }
  Row_matrix W(int(neighbours.size()), int(neighbours.size()));
  W.setFromTriplets(entries.begin(), entries.end());
  return W;
}

/// One step M <- f_s(L) M = M + s (W M - M).
inline void laplacian_step(const Row_matrix& W, double s, Eigen::MatrixX3d& M, Eigen::MatrixX3d& tmp)
{
  tmp.noalias() = W * M;
  M += s * (tmp - M);
}

/// k times M <- f_lambda(L) f_mu(L) M (mu == 0: k times f_lambda only, plain Laplacian).
inline void lambda_mu_filter(const Row_matrix& W, double lambda, double mu, unsigned k,
                             Eigen::MatrixX3d& M)
{
  Eigen::MatrixX3d tmp(M.rows(), 3);
  for (unsigned i = 0; i < k; ++i) {
    laplacian_step(W, lambda, M, tmp);
    if (mu != 0)
      laplacian_step(W, mu, M, tmp);
  }
}

/// Vertex positions as an n_V x 3 matrix, row = vertex index.
template <class PolygonMesh, class VertexPointMap, class VertexIndexMap>
Eigen::MatrixX3d vertex_matrix(const PolygonMesh& pm, const VertexPointMap& vpm,
                               const VertexIndexMap& vim)
{
  Eigen::MatrixX3d M(int(num_vertices(pm)), 3);
  for (auto v : vertices(pm)) {
    const auto& p = get(vpm, v);
    for (int k = 0; k < 3; ++k)
      M(int(get(vim, v)), k) = CGAL::to_double(p[k]);
  }
  return M;
}

/// Writes the rows of `M` back to the points of the mesh.
template <class PolygonMesh, class VertexPointMap, class VertexIndexMap>
void write_vertex_matrix(const PolygonMesh& pm, const VertexPointMap& vpm, const VertexIndexMap& vim,
                         const Eigen::MatrixX3d& M)
{
  using Point = typename boost::property_traits<VertexPointMap>::value_type;
  for (auto v : vertices(pm)) {
    const int i = int(get(vim, v));
    put(vpm, v, Point(M(i, 0), M(i, 1), M(i, 2)));
  }
}

/// VV neighbour lists by vertex index, and the border flags.
template <class TriangleMesh, class VertexIndexMap>
std::vector<std::vector<int>> vertex_neighbours(const TriangleMesh& tm, const VertexIndexMap& vim,
                                                std::vector<char>& border)
{
  std::vector<std::vector<int>> n(num_vertices(tm));
  border.assign(num_vertices(tm), 0);
  for (auto h : halfedges(tm)) {
    n[get(vim, target(h, tm))].push_back(int(get(vim, source(h, tm))));
    if (is_border(h, tm))
      border[get(vim, target(h, tm))] = 1;
  }
  return n;
}

/// The primal filter: Laplacian (mu == 0) or Taubin's lambda|mu, k times.
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
void primal_smoothing(const TriangleMesh& tm, const VertexPointMap& vpm, const VertexIndexMap& vim,
                      double lambda, double mu, unsigned k, bool inverse_distance, bool fix_border)
{
  std::vector<char> border;
  const auto neighbours = vertex_neighbours(tm, vim, border);
  Eigen::MatrixX3d M = vertex_matrix(tm, vpm, vim);
  const Row_matrix W = normalized_adjacency(neighbours, M, inverse_distance,
                                            fix_border ? border : std::vector<char>());
  lambda_mu_filter(W, lambda, mu, k, M);
  write_vertex_matrix(tm, vpm, vim, M);
}

} // namespace duality
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_LAPLACIAN_SMOOTHING_H
