// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_ALGEBRAIC_MULTIGRID_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_ALGEBRAIC_MULTIGRID_H

// Smoothed-aggregation algebraic multigrid (Vanek, Mandel, Brezina 1996), used as a
// preconditioner by krylov.h. Why: a direct factorisation of the Laplacian-like systems of a
// planar or surface mesh costs about n^1.5 (nested-dissection fill), while one V-cycle costs O(n)
// and, on these elliptic systems, reduces the error by a factor independent of n. Eigen 3.4 and
// CGAL 5.5 have no multigrid, hence this file.
//
// Setup, level by level until the system is small:
// - strength of connection: i and j are strongly connected when
//   |a_ij| + |a_ji| >= 2 theta sqrt(|a_ii a_jj|) (symmetrised so that the graph is undirected for
//   the non-symmetric M-matrices of mean-value and shape-preserving rows);
// - greedy aggregation in three passes (the standard one: whole strong neighbourhoods, then
//   attach the leftovers to a neighbouring aggregate, then group what remains), in index order,
//   so the hierarchy is deterministic;
// - prolongation: the piecewise-constant tentative P smoothed by one damped Jacobi step,
//   P = (I - omega D^-1 A) P_tent with omega = 4 / (3 rho), rho bounded by Gershgorin;
// - Galerkin coarse operator A_c = P^T A P (symmetric when A is).
// The coarsest system is factorised directly (SimplicialLDLT when symmetric, else SparseLU).
// The V-cycle smooths by forward Gauss-Seidel before and backward Gauss-Seidel after the coarse
// correction, so that for a symmetric A the preconditioner is symmetric positive definite, as
// conjugate gradients need.
//
// The cycle works on blocks of up to `max_block` right-hand sides at once (row-major n x k):
// the solves are bound by reading the matrices from memory, and one pass over a matrix then
// serves every column (Eigen's sparse x dense product rereads the matrix for each column).

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace solvers {

using Row_matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using Col_matrix = Eigen::SparseMatrix<double>;
// Several vectors side by side, row-major so that a row of the matrix meets all of them at once.
using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
constexpr long max_block = 4;

// Calls finish(i, s) for every row i with s[c] = (A X)(i, c), c < X.cols() <= max_block.
template <int K, class Finish>
void for_each_row_product(const Row_matrix& A, const Block& X, Finish&& finish)
{
  const long k = K > 0 ? K : X.cols();
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* val = A.valuePtr();
  const double* x = X.data();
  for (long i = 0; i < A.rows(); ++i) {
    double s[max_block] = {0, 0, 0, 0};
    for (int p = outer[i]; p < outer[i + 1]; ++p) {
      const double* xj = x + long(inner[p]) * k;
      for (long c = 0; c < k; ++c)
        s[c] += val[p] * xj[c];
    }
    finish(i, s);
  }
}

// Dispatches on the block width, so that the usual widths 1 and 2 have fixed inner loops.
template <class Finish>
void row_products(const Row_matrix& A, const Block& X, Finish&& finish)
{
  if (X.cols() == 1)
    for_each_row_product<1>(A, X, finish);
  else if (X.cols() == 2)
    for_each_row_product<2>(A, X, finish);
  else
    for_each_row_product<0>(A, X, finish);
}

// Y = A X.
inline void multiply(const Row_matrix& A, const Block& X, Block& Y)
{
  Y.resize(A.rows(), X.cols());
  const long k = X.cols();
  double* y = Y.data();
  row_products(A, X, [&](long i, const double* s) {
    for (long c = 0; c < k; ++c)
      y[i * k + c] = s[c];
  });
}

// Y += A X.
inline void multiply_add(const Row_matrix& A, const Block& X, Block& Y)
{
  const long k = X.cols();
  double* y = Y.data();
  row_products(A, X, [&](long i, const double* s) {
    for (long c = 0; c < k; ++c)
      y[i * k + c] += s[c];
  });
}

// Y = B - A X.
inline void residual(const Row_matrix& A, const Block& X, const Block& B, Block& Y)
{
  Y.resize(A.rows(), X.cols());
  const long k = X.cols();
  double* y = Y.data();
  const double* b = B.data();
  row_products(A, X, [&](long i, const double* s) {
    for (long c = 0; c < k; ++c)
      y[i * k + c] = b[i * k + c] - s[c];
  });
}

struct Amg_settings
{
  double strength_threshold = 0.08; // theta above
  long coarsest_size = 2000;        // factorise directly below this many unknowns
  int max_levels = 30;
  int smoothing_sweeps = 1;         // Gauss-Seidel sweeps before and after the coarse correction
};

// Aggregate of every unknown of `A` (numbered 0..count-1); returns the count.
inline long aggregate(const Row_matrix& A, double theta, std::vector<long>& agg)
{
  const long n = A.rows();
  const Row_matrix S = Row_matrix(A.cwiseAbs()) + Row_matrix(Row_matrix(A.cwiseAbs().transpose()));
  std::vector<double> diag(std::size_t(n), 0.);
  for (long i = 0; i < n; ++i)
    diag[std::size_t(i)] = std::abs(A.coeff(i, i));
  // Strong neighbours of every row, in CSR form.
  std::vector<long> start(std::size_t(n) + 1, 0), nbr;
  nbr.reserve(std::size_t(S.nonZeros()));
  for (long i = 0; i < n; ++i) {
    for (Row_matrix::InnerIterator it(S, i); it; ++it) {
      const long j = it.col();
      if (j != i && it.value() >= 2 * theta * std::sqrt(diag[std::size_t(i)] * diag[std::size_t(j)]))
        nbr.push_back(j);
    }
    start[std::size_t(i) + 1] = long(nbr.size());
  }
  agg.assign(std::size_t(n), -1);
  long count = 0;
  // Pass 1: a node whose strong neighbours are all free takes them all.
  for (long i = 0; i < n; ++i) {
    if (agg[std::size_t(i)] >= 0)
      continue;
    bool free = true;
    for (long k = start[std::size_t(i)]; k < start[std::size_t(i) + 1] && free; ++k)
      free = agg[std::size_t(nbr[std::size_t(k)])] < 0;
    if (!free)
      continue;
    agg[std::size_t(i)] = count;
    for (long k = start[std::size_t(i)]; k < start[std::size_t(i) + 1]; ++k)
      agg[std::size_t(nbr[std::size_t(k)])] = count;
    ++count;
  }
  // Pass 2: attach a leftover to the aggregate of a strong neighbour made in pass 1.
  const std::vector<long> first = agg;
  for (long i = 0; i < n; ++i)
    if (agg[std::size_t(i)] < 0)
      for (long k = start[std::size_t(i)]; k < start[std::size_t(i) + 1]; ++k)
        if (first[std::size_t(nbr[std::size_t(k)])] >= 0) {
          agg[std::size_t(i)] = first[std::size_t(nbr[std::size_t(k)])];
          break;
        }
  // Pass 3: group what remains with its free strong neighbours.
  for (long i = 0; i < n; ++i) {
    if (agg[std::size_t(i)] >= 0)
      continue;
    agg[std::size_t(i)] = count;
    for (long k = start[std::size_t(i)]; k < start[std::size_t(i) + 1]; ++k)
      if (agg[std::size_t(nbr[std::size_t(k)])] < 0)
        agg[std::size_t(nbr[std::size_t(k)])] = count;
    ++count;
  }
  return count;
}

class Amg_preconditioner
{
public:
  // Builds the hierarchy of `A`; `ok()` tells whether it is usable (positive finite diagonals on
  // every level and a successful coarse factorisation).
  Amg_preconditioner(const Col_matrix& A, bool symmetric, const Amg_settings& settings = {})
      : symmetric_(symmetric), settings_(settings)
  {
    Row_matrix current(A);
    current.makeCompressed();
    while (current.rows() > settings.coarsest_size && int(levels_.size()) + 1 < settings.max_levels) {
      Level level;
      level.A = current;
      if (!inverse_diagonal(level.A, level.inv_diag))
        return;
      std::vector<long> agg;
      const long coarse = aggregate(level.A, settings.strength_threshold, agg);
      if (coarse >= current.rows() || coarse == 0)
        break; // no coarsening: stop here and factorise
      level.P = smoothed_prolongation(level.A, level.inv_diag, agg, coarse);
      level.R = level.P.transpose();
      current = Row_matrix(level.R * Row_matrix(level.A * level.P));
      current.prune(0.);
      current.makeCompressed();
      levels_.push_back(std::move(level));
    }
    coarsest_ = Col_matrix(current);
    coarsest_.makeCompressed();
    if (symmetric) {
      ldlt_.compute(coarsest_);
      ok_ = ldlt_.info() == Eigen::Success;
    } else {
      lu_.analyzePattern(coarsest_);
      lu_.factorize(coarsest_);
      ok_ = lu_.info() == Eigen::Success;
    }
  }

  bool ok() const { return ok_; }
  std::size_t levels() const { return levels_.size() + 1; }

  // Operator complexity: nonzeros of all levels over those of the finest.
  double complexity() const
  {
    double total = double(coarsest_.nonZeros());
    for (const auto& level : levels_)
      total += double(level.A.nonZeros());
    const double fine = levels_.empty() ? double(coarsest_.nonZeros()) : double(levels_[0].A.nonZeros());
    return total / fine;
  }

  // Z = M^-1 R column by column: one V-cycle from a zero guess; R has at most max_block columns.
  void apply(const Block& r, Block& z) const
  {
    if (levels_.empty()) {
      z = coarse_solve(r);
      return;
    }
    levels_[0].b = r;
    cycle(0);
    z = levels_[0].x;
  }

private:
  struct Level
  {
    Row_matrix A, P, R;
    Eigen::VectorXd inv_diag;
    mutable Block x, r, b; // work blocks of the cycle
  };

  static bool inverse_diagonal(const Row_matrix& A, Eigen::VectorXd& inv)
  {
    inv.resize(A.rows());
    for (long i = 0; i < A.rows(); ++i) {
      const double d = A.coeff(i, i);
      if (!(d > 0) || !std::isfinite(d))
        return false;
      inv[i] = 1 / d;
    }
    return true;
  }

  static Row_matrix smoothed_prolongation(const Row_matrix& A, const Eigen::VectorXd& inv_diag,
                                          const std::vector<long>& agg, long coarse)
  {
    const long n = A.rows();
    double rho = 0; // Gershgorin bound of the spectral radius of D^-1 A
    for (long i = 0; i < n; ++i) {
      double sum = 0;
      for (Row_matrix::InnerIterator it(A, i); it; ++it)
        sum += std::abs(it.value());
      rho = (std::max)(rho, sum * inv_diag[i]);
    }
    const double omega = 4. / (3. * rho);
    // Row i of P = P_tent(i) - omega / a_ii sum_j a_ij P_tent(j): one entry per aggregate met
    // in row i of A, merged in a small sorted buffer and appended row by row (much cheaper than
    // setFromTriplets on these millions of duplicates).
    std::vector<int> outer(std::size_t(n) + 1, 0), inner;
    std::vector<double> values;
    inner.reserve(std::size_t(A.nonZeros()));
    values.reserve(std::size_t(A.nonZeros()));
    std::vector<std::pair<long, double>> row;
    for (long i = 0; i < n; ++i) {
      const double s = omega * inv_diag[i];
      row.clear();
      row.emplace_back(agg[std::size_t(i)], 1.);
      for (Row_matrix::InnerIterator it(A, i); it; ++it)
        row.emplace_back(agg[std::size_t(it.col())], -s * it.value());
      std::stable_sort(row.begin(), row.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      for (std::size_t k = 0; k < row.size();) {
        double sum = 0;
        const long col = row[k].first;
        for (; k < row.size() && row[k].first == col; ++k)
          sum += row[k].second; // stable sort: the same order, hence the same sum, every run
        if (sum != 0) {
          inner.push_back(int(col));
          values.push_back(sum);
        }
      }
      outer[std::size_t(i) + 1] = int(inner.size());
    }
    return Eigen::Map<const Row_matrix>(n, coarse, long(inner.size()), outer.data(), inner.data(),
                                        values.data());
  }

  Block coarse_solve(const Block& b) const
  {
    const Eigen::MatrixXd rhs = b;
    return symmetric_ ? Block(Eigen::MatrixXd(ldlt_.solve(rhs))) : Block(Eigen::MatrixXd(lu_.solve(rhs)));
  }

  // One Gauss-Seidel sweep on A X = B, forward or backward: x_i += (b_i - (A X)_i) / a_ii.
  template <int K>
  static void sweep(const Level& L, bool forward)
  {
    const long n = L.A.rows();
    const long k = K > 0 ? K : L.x.cols();
    const int* outer = L.A.outerIndexPtr();
    const int* inner = L.A.innerIndexPtr();
    const double* val = L.A.valuePtr();
    const double* inv = L.inv_diag.data();
    const double* b = L.b.data();
    double* x = L.x.data();
    for (long step = 0; step < n; ++step) {
      const long i = forward ? step : n - 1 - step;
      double s[max_block];
      for (long c = 0; c < k; ++c)
        s[c] = b[i * k + c];
      for (int p = outer[i]; p < outer[i + 1]; ++p) {
        const double* xj = x + long(inner[p]) * k;
        for (long c = 0; c < k; ++c)
          s[c] -= val[p] * xj[c];
      }
      for (long c = 0; c < k; ++c)
        x[i * k + c] += s[c] * inv[i];
    }
  }

  static void gauss_seidel(const Level& L, bool forward)
  {
    if (L.x.cols() == 1)
      sweep<1>(L, forward);
    else if (L.x.cols() == 2)
      sweep<2>(L, forward);
    else
      sweep<0>(L, forward);
  }

  void cycle(std::size_t l) const
  {
    const Level& L = levels_[l];
    L.x.setZero(L.b.rows(), L.b.cols());
    for (int s = 0; s < settings_.smoothing_sweeps; ++s)
      gauss_seidel(L, true);
    residual(L.A, L.x, L.b, L.r);
    if (l + 1 < levels_.size()) {
      multiply(L.R, L.r, levels_[l + 1].b);
      cycle(l + 1);
      multiply_add(L.P, levels_[l + 1].x, L.x);
    } else {
      Block bc;
      multiply(L.R, L.r, bc);
      multiply_add(L.P, coarse_solve(bc), L.x);
    }
    for (int s = 0; s < settings_.smoothing_sweeps; ++s)
      gauss_seidel(L, false);
  }

  bool symmetric_;
  Amg_settings settings_;
  std::vector<Level> levels_;
  Col_matrix coarsest_;
  Eigen::SimplicialLDLT<Col_matrix> ldlt_;
  Eigen::SparseLU<Col_matrix, Eigen::COLAMDOrdering<int>> lu_;
  bool ok_ = false;
};

} // namespace solvers
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_ALGEBRAIC_MULTIGRID_H
