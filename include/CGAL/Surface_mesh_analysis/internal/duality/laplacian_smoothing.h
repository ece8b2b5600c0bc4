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

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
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
///
/// Taubin's pair of steps f_mu(L) f_lambda(L) is applied in one sweep when the rows' neighbours
/// are close in index (a band of half-width `band`): the lambda step of row i is written to a
/// ring buffer of the last 2 band + 1 rows, and the mu step of row i - band, whose neighbours'
/// lambda values are all in the ring by then, is written in place over x (no later lambda step
/// reads it). The few rows with a neighbour beyond the band (on a torus, where the last ring of
/// faces meets the first) keep their lambda values aside and take their mu step at the end. Each
/// value is computed by the same expression as in `step()`, so the result is bit for bit that of
/// two separate steps; the sweep reads and writes x once per pair instead of twice each, which
/// is what an iteration costs once the points no longer fit in the cache.
struct Stochastic_operator
{
  using Point = std::array<double, 3>;
  std::vector<std::uint32_t> offsets; // n + 1
  std::vector<std::uint32_t> columns;
  std::vector<double> weights;        // empty: uniform
  std::size_t stride = 0;
  /// The fused sweep is planned from this many rows on: where the two buffers of the plain steps
  /// (2 x 24 bytes per row) exceed 2 MiB, half the L2 cache of the machines measured, and the
  /// plain steps become bound by memory traffic; below, two plain steps are as fast (the tests
  /// lower it to check that both give the same values).
  std::size_t fusion_threshold_rows = (std::size_t(1) << 20) / sizeof(Point);
  // the fused sweep (see above); band == 0: not used
  std::size_t band = 0, ring_size = 0;
  std::vector<std::uint32_t> far_rows;  // rows taking their mu step at the end, sorted
  std::vector<std::uint32_t> kept_rows; // rows whose lambda value is kept for them, sorted
  std::vector<std::uint32_t> kept_slot; // kept_rows[kept_slot[i]] == i for a kept row i

  std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }

  /// To be called once the rows are built: sets `stride` when all rows have the same non-zero
  /// size, and plans the fused sweep.
  void prepare()
  {
    stride = 0;
    const std::size_t n = size();
    if (n == 0)
      return;
    const std::size_t s = offsets[1] - offsets[0];
    bool same = true;
    for (std::size_t i = 0; i < n && same; ++i)
      same = offsets[i + 1] - offsets[i] == s;
    stride = same ? s : 0;
    plan_fused_sweep();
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
    with_layout([&](auto layout) {
      const Point* X = x.data();
      auto read = [X](std::uint32_t k) -> const Point& { return X[k]; };
      for (std::size_t i = 0; i < size(); ++i)
        row<decltype(layout)::value>(i, X[i], read, s, y[i]);
    });
  }

  /// k times x <- f_lambda(L) f_mu(L) x (mu == 0: k times f_lambda only, plain Laplacian);
  /// `tmp` is a work buffer.
  void filter(double lambda, double mu, unsigned k, Point_array& x, Point_array& tmp) const
  {
    if (mu != 0 && band > 0) {
      for (unsigned i = 0; i < k; ++i)
        with_layout([&](auto layout) { fused_pair<decltype(layout)::value>(lambda, mu, x, tmp); });
      return;
    }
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

private:
  /// The three shapes of rows, each with its own loop: the closed dual graph with uniform
  /// weights (the common case of (1.7), unrolled), compressed rows with uniform weights, and
  /// compressed rows with weights.
  enum Layout { uniform_stride_3, uniform_rows, weighted_rows };

  /// Calls `run(std::integral_constant<Layout, L>())` with the layout of this matrix.
  template <class Run>
  void with_layout(const Run& run) const
  {
    if (!weights.empty())
      run(std::integral_constant<Layout, weighted_rows>());
    else if (stride == 3)
      run(std::integral_constant<Layout, uniform_stride_3>());
    else
      run(std::integral_constant<Layout, uniform_rows>());
  }

  /// out = f_s(L) x at row i, with x_i = `xi` and the neighbours' values read by `read(j)`.
  template <Layout L, class Read>
  void row(std::size_t i, const Point& xi, const Read& read, double s, Point& out) const
  {
    if constexpr (L == uniform_stride_3) {
      const std::uint32_t* col = columns.data() + 3 * i;
      const Point& a = read(col[0]);
      const Point& b = read(col[1]);
      const Point& c = read(col[2]);
      const double keep = 1 - s, share = s * (1.0 / 3.0);
      // computed into a local first: `out` might alias the inputs, and the compiler would
      // reload them after each store
      const Point r = {{keep * xi[0] + share * (a[0] + b[0] + c[0]),
                        keep * xi[1] + share * (a[1] + b[1] + c[1]),
                        keep * xi[2] + share * (a[2] + b[2] + c[2])}};
      out = r;
    } else {
      const std::size_t b = offsets[i], e = offsets[i + 1];
      if (b == e) {
        out = xi;
        return;
      }
      double sx = 0, sy = 0, sz = 0;
      if constexpr (L == weighted_rows) {
        for (std::size_t k = b; k < e; ++k) {
          const Point& q = read(columns[k]);
          sx += weights[k] * q[0];
          sy += weights[k] * q[1];
          sz += weights[k] * q[2];
        }
      } else {
        for (std::size_t k = b; k < e; ++k) {
          const Point& q = read(columns[k]);
          sx += q[0];
          sy += q[1];
          sz += q[2];
        }
      }
      // f_s(L) x_i = (1 - s) x_i + s (W x)_i
      const double keep = 1 - s, share = L == weighted_rows ? s : s / double(e - b);
      const Point r = {{keep * xi[0] + share * sx, keep * xi[1] + share * sy, keep * xi[2] + share * sz}};
      out = r;
    }
  }

  /// Chooses the band: the smallest power of two (up to 2^13, a ring of at most 768 KiB) beyond
  /// which at most 1/8 of the rows have a neighbour; band = 0 (two plain steps) when none fits
  /// or the matrix is small.
  void plan_fused_sweep()
  {
    band = 0;
    far_rows.clear();
    kept_rows.clear();
    kept_slot.clear();
    const std::size_t n = size();
    if (n < 64 || n < fusion_threshold_rows)
      return;
    std::vector<std::uint32_t> reach(n, 0); // farthest neighbour of each row, in index distance
    std::size_t beyond[15] = {0};           // rows whose reach exceeds 2^b
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
        const std::size_t j = columns[k];
        reach[i] = std::uint32_t((std::max)(std::size_t(reach[i]), j > i ? j - i : i - j));
      }
      for (int b = 0; b < 15; ++b)
        beyond[b] += reach[i] > (std::size_t(1) << b);
    }
    int chosen = -1;
    for (int b = 0; b < 14 && chosen < 0; ++b)
      if (beyond[b] <= n / 8 && (std::size_t(4) << b) < n)
        chosen = b;
    if (chosen < 0)
      return;
    band = std::size_t(1) << chosen;
    ring_size = 4 * band; // a power of two (indices are masked) of at least 2 band + 1 rows
    // both ends of every link beyond the band are far; a far row's mu step needs its neighbours'
    // lambda values, and its own
    std::vector<char> far(n, 0), kept(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      if (reach[i] > band) {
        far[i] = 1;
        for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
          const std::size_t j = columns[k];
          if ((j > i ? j - i : i - j) > band)
            far[j] = 1;
        }
      }
    for (std::size_t i = 0; i < n; ++i)
      if (far[i]) {
        kept[i] = 1;
        for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k)
          kept[columns[k]] = 1;
      }
    kept_slot.assign(n, 0); // read at the kept rows only
    for (std::size_t i = 0; i < n; ++i) {
      if (far[i])
        far_rows.push_back(std::uint32_t(i));
      if (kept[i]) {
        kept_slot[i] = std::uint32_t(kept_rows.size());
        kept_rows.push_back(std::uint32_t(i));
      }
    }
  }

  /// x <- f_mu(L) f_lambda(L) x in one sweep (see the class comment); `buffer` holds the ring
  /// and then the kept lambda values.
  template <Layout L>
  void fused_pair(double lambda, double mu, Point_array& x, Point_array& buffer) const
  {
    const std::size_t n = size(), mask = ring_size - 1;
    buffer.resize(ring_size + kept_rows.size());
    Point* X = x.data();
    Point* ring = buffer.data();
    Point* kept = ring + ring_size;
    auto read_x = [X](std::uint32_t k) -> const Point& { return X[k]; };
    auto read_ring = [ring, mask](std::uint32_t k) -> const Point& { return ring[k & mask]; };
    std::size_t next_kept = 0, next_far = 0;
    auto lambda_step = [&](std::size_t i) {
      Point& t = ring[i & mask];
      row<L>(i, X[i], read_x, lambda, t);
      if (next_kept < kept_rows.size() && kept_rows[next_kept] == i)
        kept[next_kept++] = t;
    };
    auto mu_step = [&](std::size_t j) {
      if (next_far < far_rows.size() && far_rows[next_far] == j)
        ++next_far; // its neighbours are not all in the ring: at the end
      else
        row<L>(j, ring[j & mask], read_ring, mu, X[j]);
    };
    for (std::size_t i = 0; i < band; ++i)
      lambda_step(i);
    for (std::size_t i = band; i < n; ++i) {
      lambda_step(i);
      mu_step(i - band);
    }
    for (std::size_t j = n - band; j < n; ++j)
      mu_step(j);
    auto read_kept = [&](std::uint32_t k) -> const Point& { return kept[kept_slot[k]]; };
    for (const std::uint32_t j : far_rows)
      row<L>(j, read_kept(j), read_kept, mu, X[j]);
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
  W.prepare();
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
  /// The positions, by vertex index (as `Dual_smoother::vertex_positions()`).
  const Point_array& vertex_positions() const { return points_; }

  /// k iterations of the filter on `points()`.
  void iterate(double lambda, double mu, unsigned k) { W_.filter(lambda, mu, k, points_, tmp_); }

private:
  Point_array points_, tmp_;
  Stochastic_operator W_;
};

/// k iterations of `smoother` (a `Primal_smoother` or a `Dual_smoother`), then its vertex
/// positions written to the points of the mesh.
template <class Smoother, class TriangleMesh, class VertexPointMap, class VertexIndexMap>
void smooth_and_write(Smoother&& smoother, const TriangleMesh& tm, const VertexPointMap& vpm,
                      const VertexIndexMap& vim, double lambda, double mu, unsigned k)
{
  smoother.iterate(lambda, mu, k);
  write_vertex_points(tm, vpm, vim, smoother.vertex_positions());
}

/// The primal filter: Laplacian (mu == 0) or Taubin's lambda|mu, k times.
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
void primal_smoothing(const TriangleMesh& tm, const VertexPointMap& vpm, const VertexIndexMap& vim,
                      double lambda, double mu, unsigned k, bool inverse_distance, bool fix_border)
{
  smooth_and_write(Primal_smoother(tm, vpm, vim, inverse_distance, fix_border), tm, vpm, vim, lambda, mu, k);
}

} // namespace duality
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_LAPLACIAN_SMOOTHING_H
