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
// no per-step allocation. A step costs O(n + nnz) = O(n_V + 2 n_E). On large meshes whose
// elements are ordered with locality (neighbours close in index), several steps are applied per
// pass over the points (temporal blocking, see Stochastic_operator), with the same values bit
// for bit: an iteration then costs the arithmetic rather than the memory traffic.

#include <CGAL/Surface_mesh_analysis/internal/prefetch.h>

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
/// Temporal blocking. Once the points no longer fit in the cache, a step costs what streaming
/// them from memory costs. When the rows' neighbours are close in index (within a band of
/// half-width `band`), up to `fused_steps` consecutive steps (the lambda and mu steps of several
/// iterations) are applied in one sweep over x, as a pipeline: while the first step is computed
/// at row i, step l is computed at row i - (l - 1) band from the values of step l - 1 at the rows
/// within the band, computed at most 2 band rows earlier and still in a small ring buffer of that
/// step (in the cache); the last step is written in place over x (no earlier step reads that row
/// any more). x is thus read and written once per sweep instead of once per step.
/// Rows with a neighbour beyond the band (on a torus, where the last ring of faces meets the
/// first) cannot take part: they are deferred from the first step on, and from step l + 1 on so
/// is every row that reads a row deferred at step l. The values, at every step, of the rows the
/// deferred ones read ("kept" rows) are saved as the sweep passes, and the deferred rows are
/// computed after it, step by step, from the saved values. Each value is computed by the same
/// expression as in `step()`, so the result is bit for bit that of separate steps (tested).
struct Stochastic_operator
{
  using Point = std::array<double, 3>;
  std::vector<std::uint32_t> offsets; // n + 1
  std::vector<std::uint32_t> columns;
  std::vector<double> weights;        // empty: uniform
  std::size_t stride = 0;
  /// The fused sweeps are planned from this many rows on: where a buffer of the plain steps
  /// (24 bytes per row) exceeds 8 MiB. On the machine measured (bench_duality), fused sweeps cost
  /// 0.5-0.9 times plain steps at 1M faces (24 MB of barycenters, 12 MB of points) but 1.2-1.4
  /// times at 100K faces (2.4 MB), where the plain steps stream from the last-level cache at
  /// little cost and the deferred rows and the chunks of the sweep cost more than they save (the
  /// tests lower it to check that both give the same values).
  std::size_t fusion_threshold_rows = (std::size_t(8) << 20) / sizeof(Point);
  /// The ring buffers of a sweep (one per step but the last) are kept within this many bytes, so
  /// that they stay in the L2 cache with the rows being read and written: it bounds
  /// `fused_steps`.
  std::size_t ring_budget_bytes = std::size_t(1) << 20;
  /// When not 0, at most this many steps per sweep (the tests vary it).
  std::size_t steps_per_sweep_limit = 0;
  /// More steps per sweep are planned only while at most 1 / `deferred_rows_divisor` of the rows
  /// are deferred: the deferred rows cost more (indirect reads) and their number grows with the
  /// steps (by about twice the far rows per step on a torus). The tests lower it.
  std::size_t deferred_rows_divisor = 32;
  static constexpr std::size_t max_steps_per_sweep = 16;

  // the plan of the fused sweeps (see above); band == 0: plain steps only
  std::size_t band = 0, ring_size = 0, fused_steps = 0;
  std::vector<std::uint32_t> kept_rows;       // sorted, then n (a sentinel)
  std::vector<unsigned char> deferred_from;   // per kept row: first step it is deferred at
  std::vector<std::uint32_t> kept_slot;       // kept_rows[kept_slot[i]] == i for a kept row i

  std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }

  /// Number of kept rows (values saved by a sweep).
  std::size_t kept_count() const { return kept_rows.empty() ? 0 : kept_rows.size() - 1; }

  /// Number of rows deferred from the first step of a sweep on (a neighbour beyond the band).
  std::size_t far_count() const
  {
    return std::size_t(std::count(deferred_from.begin(), deferred_from.end(), 1));
  }

  /// To be called once the rows are built: sets `stride` when all rows have the same non-zero
  /// size, and plans the fused sweeps.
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
    plan_fused_sweeps();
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

  /// k times x <- f_mu(L) f_lambda(L) x (mu == 0: k times f_lambda only, plain Laplacian);
  /// `tmp` is a work buffer. The 2 k (or k) steps go by sweeps of at most `fused_steps` when
  /// planned (a last single step is a plain one).
  void filter(double lambda, double mu, unsigned k, Point_array& x, Point_array& tmp) const
  {
    const std::size_t steps = mu != 0 ? 2 * std::size_t(k) : k;
    auto coefficient = [&](std::size_t t) { return mu != 0 && t % 2 == 1 ? mu : lambda; };
    std::size_t done = 0;
    while (band > 0 && steps - done >= 2) {
      // as many sweeps as needed, of balanced lengths (fewer deferred rows than full sweeps
      // followed by a short one, for the same passes over the points)
      const std::size_t left = steps - done, sweeps = (left + fused_steps - 1) / fused_steps;
      const std::size_t count = (left + sweeps - 1) / sweeps;
      double s[max_steps_per_sweep];
      for (std::size_t l = 0; l < count; ++l)
        s[l] = coefficient(done + l);
      with_layout([&](auto layout) { fused_sweep<decltype(layout)::value>(s, count, x, tmp); });
      done += count;
    }
    tmp.resize(x.size());
    for (; done < steps; ++done) {
      step(x, tmp, coefficient(done));
      x.swap(tmp);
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

  /// The farthest neighbour of each row, in index distance.
  std::vector<std::uint32_t> reach_of_rows() const
  {
    std::vector<std::uint32_t> reach(size(), 0);
    for (std::size_t i = 0; i < reach.size(); ++i) {
      std::size_t farthest = 0; // a local: a store to reach[i] might alias columns[k]
      for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
        const std::size_t j = columns[k];
        farthest = (std::max)(farthest, j > i ? j - i : i - j);
      }
      reach[i] = std::uint32_t(farthest);
    }
    return reach;
  }

  /// The band: the largest reach within the smallest power of two 2^b (b <= 13, 2^(b+2) < n)
  /// beyond which at most 1/8 of the rows have a neighbour; 0 when none fits.
  static std::size_t choose_band(const std::vector<std::uint32_t>& reach)
  {
    const std::size_t n = reach.size(), cap = (std::size_t(1) << 13) + 1;
    std::vector<std::size_t> rows(cap + 1, 0); // rows by reach, those beyond 2^13 together
    for (const std::uint32_t r : reach)
      ++rows[(std::min)(std::size_t(r), cap)];
    std::size_t within = 0, tight = 1;
    for (std::size_t r = 0, power = 1; power < cap && (power << 2) < n; ++r) {
      within += rows[r];
      tight = rows[r] > 0 ? (std::max)(tight, r) : tight;
      if (r == power) {
        if (n - within <= n / 8)
          return tight;
        power <<= 1;
      }
    }
    return 0;
  }

  /// The first step of a sweep of `steps` at which each row is deferred (see the class comment):
  /// 1 for a row with a neighbour beyond the band, l + 1 for a row reading a row deferred from
  /// step l; 255 when not within `steps`. A row deferred from step l is within (l - 1) band rows
  /// of a far row, so the relaxation to the fixed point (sweeps in both directions, few as the
  /// rows' neighbours are close in index) only visits the windows of steps x band rows around
  /// the far rows.
  std::vector<unsigned char> deferral_steps(const std::vector<std::uint32_t>& reach, std::size_t steps) const
  {
    const std::size_t n = reach.size(), width = steps * band;
    std::vector<unsigned char> from(n, 255);
    std::vector<std::pair<std::size_t, std::size_t>> windows; // [first, last), increasing
    for (std::size_t i = 0; i < n; ++i)
      if (reach[i] > band) {
        from[i] = 1;
        const std::size_t first = i > width ? i - width : 0, last = (std::min)(n, i + width + 1);
        if (!windows.empty() && first <= windows.back().second)
          windows.back().second = last;
        else
          windows.push_back({first, last});
      }
    bool changed = true;
    auto relax = [&](std::size_t i) {
      for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
        const std::size_t f = from[columns[k]];
        if (f < steps && f + 1 < from[i]) {
          from[i] = static_cast<unsigned char>(f + 1);
          changed = true;
        }
      }
    };
    while (changed) {
      changed = false;
      for (const auto& w : windows)
        for (std::size_t i = w.first; i < w.second; ++i)
          relax(i);
      for (auto w = windows.rbegin(); w != windows.rend(); ++w)
        for (std::size_t i = w->second; i-- > w->first;)
          relax(i);
    }
    return from;
  }

  /// The kept rows of sweeps of `fused_steps`: the rows deferred within a sweep and the rows they
  /// read.
  void collect_kept_rows(const std::vector<unsigned char>& from)
  {
    const std::size_t n = size();
    std::vector<char> kept(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      if (from[i] <= fused_steps) {
        kept[i] = 1;
        for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k)
          kept[columns[k]] = 1;
      }
    kept_slot.assign(n, 0); // read at the kept rows only
    for (std::size_t i = 0; i < n; ++i)
      if (kept[i]) {
        kept_slot[i] = std::uint32_t(kept_rows.size());
        kept_rows.push_back(std::uint32_t(i));
        deferred_from.push_back(from[i]);
      }
    kept_rows.push_back(std::uint32_t(n));
  }

  /// Plans the fused sweeps: the band, the ring size (a power of two, indices are masked), the
  /// number of steps per sweep (as many as the ring budget allows while few rows are deferred; at
  /// least 2) and the kept rows. band = 0 (plain steps) when the matrix is
  /// small or no band fits its order.
  void plan_fused_sweeps()
  {
    band = ring_size = fused_steps = 0;
    kept_rows.clear();
    deferred_from.clear();
    kept_slot.clear();
    const std::size_t n = size();
    if (n < 64 || n < fusion_threshold_rows)
      return;
    const std::vector<std::uint32_t> reach = reach_of_rows();
    band = choose_band(reach);
    if (band == 0)
      return;
    ring_size = 1; // 2 band and a chunk of at least band / 2 + 1 rows (see fused_sweep())
    while (ring_size < 2 * band + band / 2 + 1)
      ring_size *= 2;
    std::size_t most = ring_budget_bytes / (ring_size * sizeof(Point)) + 1;
    if (steps_per_sweep_limit > 0)
      most = (std::min)(most, steps_per_sweep_limit);
    most = (std::max)(std::size_t(2), (std::min)(most, max_steps_per_sweep));
    const std::vector<unsigned char> from = deferral_steps(reach, most);
    std::size_t deferred[max_steps_per_sweep + 1] = {0}; // rows deferred from step l on
    for (const unsigned char f : from)
      if (f <= most)
        ++deferred[f];
    fused_steps = 2;
    std::size_t total = deferred[1] + deferred[2];
    for (std::size_t l = 3; l <= most && total + deferred[l] <= n / deferred_rows_divisor; ++l) {
      total += deferred[l];
      fused_steps = l;
    }
    collect_kept_rows(from);
  }

  /// Rows [a, b) of one step, out(j) = f_s(L) in at row j: a tight loop. With `from_memory`
  /// (the first step of a fused sweep, which reads x itself), the row `band` + 64 ahead is
  /// prefetched, beyond the farthest neighbour the loop reads: a sweep alternates between its
  /// steps chunk by chunk, which breaks the hardware prefetcher's streams over x (measured at 1M
  /// faces, bench_duality's torus: 8% less time per dual iteration, 16% less per Taubin one).
  template <Layout L, bool from_memory = false, class In, class Out>
  void rows(std::size_t a, std::size_t b, const In& in, const Out& out, double s) const
  {
    const std::size_t last = size() - 1, ahead = band + 64;
    for (std::size_t j = a; j < b; ++j) {
      if constexpr (from_memory)
        prefetch_for_reading(&in((std::min)(j + ahead, last)));
      row<L>(j, in(j), in, s, out(j));
    }
  }

  /// Rows [a, b) of step l of a sweep: the kept rows among them (from the one at `next_kept` on)
  /// are deferred at this step, or computed and their values saved in `saved` (unless null).
  template <Layout L, bool from_memory = false, class In, class Out>
  void sweep_rows(std::size_t l, std::size_t a, std::size_t b, const In& in, const Out& out, double s,
                  std::size_t& next_kept, Point* saved) const
  {
    for (; kept_rows[next_kept] < b; ++next_kept) { // the sentinel n stops it
      const std::size_t j = kept_rows[next_kept];
      rows<L, from_memory>(a, j, in, out, s);
      if (deferred_from[next_kept] > l) {
        row<L>(j, in(j), in, s, out(j));
        if (saved)
          saved[next_kept] = out(j);
      }
      a = j + 1;
    }
    rows<L, from_memory>(a, b, in, out, s);
  }

  /// `steps` steps x <- f_{s[l]}(L) x, l = 0 .. steps - 1, in one sweep (see the class comment);
  /// `buffer` holds the rings and the values saved at the kept rows. The sweep goes by chunks of
  /// ring_size - 2 band rows: step l takes the chunk that is (l - 1) band rows behind the first
  /// step's, and every row it reads of step l - 1 (at most band rows ahead, or behind: the
  /// chunk and band rows on either side) is then in the ring.
  template <Layout L>
  void fused_sweep(const double* s, std::size_t steps, Point_array& x, Point_array& buffer) const
  {
    const std::size_t n = size(), mask = ring_size - 1, nk = kept_count(), chunk = ring_size - 2 * band;
    buffer.resize((steps - 1) * ring_size + steps * nk);
    Point* X = x.data();
    Point* rings = buffer.data();                   // step l (1-based, l < steps) in ring l - 1
    Point* saved = rings + (steps - 1) * ring_size; // step l (0: the input) of kept row c at l nk + c
    for (std::size_t c = 0; c < nk; ++c)
      saved[c] = X[kept_rows[c]];
    auto in_x = [X](std::size_t k) -> const Point& { return X[k]; };
    auto out_x = [X](std::size_t k) -> Point& { return X[k]; };
    auto ring = [rings, this](std::size_t l) { return rings + (l - 1) * ring_size; };
    std::size_t next_kept[max_steps_per_sweep] = {0}; // per step
    for (std::size_t i = 0; i < n + (steps - 1) * band; i += chunk)
      for (std::size_t l = 1, lag = 0; l <= steps && lag < i + chunk; ++l, lag += band) {
        const std::size_t a = i > lag ? i - lag : 0, b = (std::min)(n, i + chunk - lag);
        if (a >= b)
          continue;
        Point* in = l > 1 ? ring(l - 1) : nullptr;
        Point* out = l < steps ? ring(l) : nullptr;
        auto in_ring = [in, mask](std::size_t k) -> const Point& { return in[k & mask]; };
        auto out_ring = [out, mask](std::size_t k) -> Point& { return out[k & mask]; };
        Point* keep = l < steps ? saved + l * nk : nullptr;
        if (l == 1)
          sweep_rows<L, true>(l, a, b, in_x, out_ring, s[0], next_kept[0], keep);
        else if (l < steps)
          sweep_rows<L>(l, a, b, in_ring, out_ring, s[l - 1], next_kept[l - 1], keep);
        else
          sweep_rows<L>(l, a, b, in_ring, out_x, s[l - 1], next_kept[l - 1], keep);
      }
    // the deferred rows, step by step, from the saved values
    for (std::size_t l = 1; l <= steps; ++l) {
      const Point* in = saved + (l - 1) * nk;
      auto read_saved = [in, this](std::uint32_t k) -> const Point& { return in[kept_slot[k]]; };
      for (std::size_t c = 0; c < nk; ++c)
        if (deferred_from[c] <= l) {
          const std::size_t j = kept_rows[c];
          row<L>(j, in[c], read_saved, s[l - 1], l == steps ? X[j] : saved[l * nk + c]);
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
