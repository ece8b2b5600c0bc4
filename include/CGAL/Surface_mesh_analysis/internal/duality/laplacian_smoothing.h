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
// operator f^(k)(L) of the thesis (Taubin's "linear" filter).
//
// Implementation. The operator N_VV (and N_FF of the dual smoothing, which shares this code) is
// built once per call as flat compressed rows (offsets, neighbour indices, and weights unless
// they are uniform), and each filter step is one tight loop over these arrays, reading the points
// of one buffer (x, y, z contiguous per point) and writing the other: no sparse-matrix assembly,
// no per-step allocation. A step costs O(n + nnz) = O(n_V + 2 n_E).

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace duality {

using Point_array = std::vector<std::array<double, 3>>;

/// A row-stochastic matrix W (n x n) in compressed rows. An empty row stands for the identity row
/// (a fixed point: f_s(L) leaves it in place). `weights` is empty when every row is uniform
/// (1 / row size); `stride` > 0 when every row has exactly `stride` entries (the dual graph of a
/// closed triangle mesh: 3), which lets the loop skip the offsets.
struct Stochastic_operator
{
  std::vector<std::uint32_t> offsets; // n + 1
  std::vector<std::uint32_t> columns;
  std::vector<double> weights;        // empty: uniform
  std::size_t stride = 0;

  std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }

  /// Sets `stride` when all rows have the same non-zero size.
  void detect_stride()
  {
    stride = 0;
    const std::size_t n = size();
    if (n == 0)
      return;
    const std::size_t s = offsets[1] - offsets[0];
    for (std::size_t i = 0; i < n; ++i)
      if (offsets[i + 1] - offsets[i] != s)
        return;
    stride = s;
  }

  /// Replaces uniform rows by inverse-distance weights 1 / |p_i - p_j| normalised per row; a row
  /// with a zero distance keeps uniform weights.
  void set_inverse_distance_weights(const Point_array& p)
  {
    weights.assign(columns.size(), 0.0);
    const std::size_t n = size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t b = offsets[i], e = offsets[i + 1];
      bool zero = false;
      double sum = 0;
      for (std::size_t k = b; k < e && !zero; ++k) {
        const auto& q = p[columns[k]];
        const double dx = p[i][0] - q[0], dy = p[i][1] - q[1], dz = p[i][2] - q[2];
        const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
        zero = !(d > 0);
        weights[k] = zero ? 1.0 : 1.0 / d;
        sum += weights[k];
      }
      if (zero) {
        for (std::size_t k = b; k < e; ++k)
          weights[k] = 1.0 / double(e - b);
      } else {
        for (std::size_t k = b; k < e; ++k)
          weights[k] /= sum;
      }
    }
  }

  /// One step y = f_s(L) x = x + s (W x - x).
  void step(const Point_array& x, Point_array& y, double s) const
  {
    const std::size_t n = size();
    const std::uint32_t* col = columns.data();
    const std::array<double, 3>* X = x.data();
    std::array<double, 3>* Y = y.data();
    if (stride == 3 && weights.empty()) {
      // closed dual graph, uniform weights: the common case of (1.7), unrolled
      const double third = 1.0 / 3.0;
      for (std::size_t i = 0; i < n; ++i, col += 3) {
        const auto& a = X[col[0]];
        const auto& b = X[col[1]];
        const auto& c = X[col[2]];
        const auto& xi = X[i];
        for (int k = 0; k < 3; ++k)
          Y[i][k] = xi[k] + s * ((a[k] + b[k] + c[k]) * third - xi[k]);
      }
      return;
    }
    const std::uint32_t* off = offsets.data();
    const double* w = weights.empty() ? nullptr : weights.data();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t b = off[i], e = off[i + 1];
      const auto& xi = X[i];
      if (b == e) {
        Y[i] = xi;
        continue;
      }
      double sx = 0, sy = 0, sz = 0;
      if (w) {
        for (std::size_t k = b; k < e; ++k) {
          const auto& q = X[col[k]];
          sx += w[k] * q[0];
          sy += w[k] * q[1];
          sz += w[k] * q[2];
        }
      } else {
        for (std::size_t k = b; k < e; ++k) {
          const auto& q = X[col[k]];
          sx += q[0];
          sy += q[1];
          sz += q[2];
        }
        const double inv = 1.0 / double(e - b);
        sx *= inv;
        sy *= inv;
        sz *= inv;
      }
      Y[i][0] = xi[0] + s * (sx - xi[0]);
      Y[i][1] = xi[1] + s * (sy - xi[1]);
      Y[i][2] = xi[2] + s * (sz - xi[2]);
    }
  }

  /// k times x <- f_lambda(L) f_mu(L) x (mu == 0: k times f_lambda only, plain Laplacian);
  /// `tmp` is a work buffer of the size of x.
  void filter(double lambda, double mu, unsigned k, Point_array& x, Point_array& tmp) const
  {
    tmp.resize(x.size());
    for (unsigned i = 0; i < k; ++i) {
      step(x, tmp, lambda);
      x.swap(tmp);
      if (mu != 0) {
        step(x, tmp, mu);
        x.swap(tmp);
      }
    }
  }
};

/// Vertex positions by vertex index.
template <class PolygonMesh, class VertexPointMap, class VertexIndexMap>
Point_array vertex_points(const PolygonMesh& pm, const VertexPointMap& vpm, const VertexIndexMap& vim)
{
  Point_array M(num_vertices(pm));
  for (auto v : vertices(pm)) {
    const auto& p = get(vpm, v);
    auto& q = M[get(vim, v)];
    for (int k = 0; k < 3; ++k)
      q[k] = CGAL::to_double(p[k]);
  }
  return M;
}

/// Writes the positions back to the points of the mesh.
template <class PolygonMesh, class VertexPointMap, class VertexIndexMap>
void write_vertex_points(const PolygonMesh& pm, const VertexPointMap& vpm, const VertexIndexMap& vim,
                         const Point_array& M)
{
  using Point = typename boost::property_traits<VertexPointMap>::value_type;
  for (auto v : vertices(pm)) {
    const auto& q = M[get(vim, v)];
    put(vpm, v, Point(q[0], q[1], q[2]));
  }
}

/// The uniform vertex-vertex operator N_VV (its rows list the sources of the halfedges that
/// point to each vertex), and the border flags; border rows are left empty (fixed) when
/// `fix_border`.
template <class TriangleMesh, class VertexIndexMap>
Stochastic_operator vertex_operator(const TriangleMesh& tm, const VertexIndexMap& vim, bool fix_border,
                                    std::vector<char>& border)
{
  const std::size_t nv = num_vertices(tm);
  border.assign(nv, 0);
  Stochastic_operator W;
  W.offsets.assign(nv + 1, 0);
  for (auto h : halfedges(tm)) {
    const std::size_t t = get(vim, target(h, tm));
    ++W.offsets[t + 1];
    if (is_border(h, tm))
      border[t] = 1;
  }
  if (fix_border)
    for (std::size_t i = 0; i < nv; ++i)
      if (border[i])
        W.offsets[i + 1] = 0;
  for (std::size_t i = 0; i < nv; ++i)
    W.offsets[i + 1] += W.offsets[i];
  W.columns.resize(W.offsets[nv]);
  std::vector<std::uint32_t> fill(W.offsets.begin(), W.offsets.end() - 1);
  for (auto h : halfedges(tm)) {
    const std::size_t t = get(vim, target(h, tm));
    if (fill[t] < W.offsets[t + 1])
      W.columns[fill[t]++] = std::uint32_t(get(vim, source(h, tm)));
  }
  W.detect_stride();
  return W;
}

/// The primal smoother, its operator built once: Laplacian (mu == 0) or Taubin's lambda|mu.
class Primal_smoother
{
public:
  template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
  Primal_smoother(const TriangleMesh& tm, const VertexPointMap& vpm, const VertexIndexMap& vim,
                  bool inverse_distance, bool fix_border)
    : points_(vertex_points(tm, vpm, vim))
  {
    std::vector<char> border;
    W_ = vertex_operator(tm, vim, fix_border, border);
    if (inverse_distance)
      W_.set_inverse_distance_weights(points_);
  }

  /// The positions, by vertex index (the input, then the filtered ones).
  Point_array& points() { return points_; }

  /// k iterations of the filter on `points()`.
  void iterate(double lambda, double mu, unsigned k) { W_.filter(lambda, mu, k, points_, tmp_); }

private:
  Point_array points_, tmp_;
  Stochastic_operator W_;
};

/// The primal filter: Laplacian (mu == 0) or Taubin's lambda|mu, k times.
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
void primal_smoothing(const TriangleMesh& tm, const VertexPointMap& vpm, const VertexIndexMap& vim,
                      double lambda, double mu, unsigned k, bool inverse_distance, bool fix_border)
{
  Primal_smoother smoother(tm, vpm, vim, inverse_distance, fix_border);
  smoother.iterate(lambda, mu, k);
  write_vertex_points(tm, vpm, vim, smoother.points());
}

} // namespace duality
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_LAPLACIAN_SMOOTHING_H
