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
//   the non-symmetric M-matrices of mean-value and shape-preserving rows; for a symmetric matrix
//   this is |a_ij| >= theta sqrt(a_ii a_jj), read from A itself);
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
// The cost of a solve is reading the matrices from memory, so:
// - the cycle works on blocks of up to `max_block` right-hand sides at once (row-major n x k):
//   one pass over a matrix serves every column (Eigen's sparse x dense product rereads the
//   matrix for each column);
// - the first forward sweep starts from x = 0, so it reads only the strictly lower part of each
//   row, and the residual it leaves, b - A x, is exactly -U x (U the strictly upper part: the
//   lower part and the diagonal are what the sweep zeroed): the sweep and the residual read A once
//   between them instead of twice;
// - the finest matrix is not copied: the hierarchy reads the caller's arrays (Csr_view), and
//   the setup builds its matrices row by row with dense accumulators (no triplets, no sorting of
//   duplicates, no conversions between storage orders).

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

// A compressed sparse row matrix read through its arrays (column indices increasing in each
// row), owned elsewhere: a Row_matrix, or the column-major storage of an exactly symmetric
// matrix, which is also its row-major storage.
struct Csr_view
{
  long rows = 0, cols = 0;
  const int* outer = nullptr;
  const int* inner = nullptr;
  const double* values = nullptr;
};

inline Csr_view view_of(const Row_matrix& A)
{
  return {A.rows(), A.cols(), A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr()};
}

// The rows of A^T, that is the columns of A: for a symmetric A, A itself.
inline Csr_view transposed_view_of(const Col_matrix& A)
{
  return {A.cols(), A.rows(), A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr()};
}

// Calls finish(i, s) for every row i with s[c] = (A X)(i, c), c < X.cols() <= max_block, the
// row restricted to the entries p in [first(i), last(i)).
template <int K, class First, class Last, class Finish>
void for_each_partial_row_product(const Csr_view& A, const Block& X, First&& first, Last&& last,
                                  Finish&& finish)
{
  const long k = K > 0 ? K : X.cols();
  const double* x = X.data();
  for (long i = 0; i < A.rows; ++i) {
    double s[max_block] = {0, 0, 0, 0};
    for (int p = first(i), end = last(i); p < end; ++p) {
      const double* xj = x + long(A.inner[p]) * k;
      for (long c = 0; c < k; ++c)
        s[c] += A.values[p] * xj[c];
    }
    finish(i, s);
  }
}

// Dispatches on the block width, so that the usual widths 1 and 2 have fixed inner loops.
template <class First, class Last, class Finish>
void partial_row_products(const Csr_view& A, const Block& X, First&& first, Last&& last,
                          Finish&& finish)
{
  if (X.cols() == 1)
    for_each_partial_row_product<1>(A, X, first, last, finish);
  else if (X.cols() == 2)
    for_each_partial_row_product<2>(A, X, first, last, finish);
  else
    for_each_partial_row_product<0>(A, X, first, last, finish);
}

template <class Finish>
void row_products(const Csr_view& A, const Block& X, Finish&& finish)
{
  partial_row_products(
      A, X, [&](long i) { return A.outer[i]; }, [&](long i) { return A.outer[i + 1]; }, finish);
}

// Y = A X.
inline void multiply(const Csr_view& A, const Block& X, Block& Y)
{
  Y.resize(A.rows, X.cols());
  const long k = X.cols();
  double* y = Y.data();
  row_products(A, X, [&](long i, const double* s) {
    for (long c = 0; c < k; ++c)
      y[i * k + c] = s[c];
  });
}

// Y += A X.
inline void multiply_add(const Csr_view& A, const Block& X, Block& Y)
{
  const long k = X.cols();
  double* y = Y.data();
  row_products(A, X, [&](long i, const double* s) {
    for (long c = 0; c < k; ++c)
      y[i * k + c] += s[c];
  });
}

// Y = B - A X.
inline void residual(const Csr_view& A, const Block& X, const Block& B, Block& Y)
{
  Y.resize(A.rows, X.cols());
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

// Position of the diagonal entry of every row in A's arrays; false if a row has none.
inline bool find_diagonal(const Csr_view& A, std::vector<int>& position)
{
  position.assign(std::size_t(A.rows), -1);
  for (long i = 0; i < A.rows; ++i) {
    const int* begin = A.inner + A.outer[i];
    const int* end = A.inner + A.outer[i + 1];
    const int* d = std::lower_bound(begin, end, int(i));
    if (d == end || *d != i)
      return false;
    position[std::size_t(i)] = int(d - A.inner);
  }
  return true;
}

// Aggregate of every unknown (numbered 0..count-1); returns the count. `S` holds the strengths
// (their absolute values are used), `diag` the diagonal of A, and j is a strong neighbour of i
// when |s_ij| >= scale theta sqrt(diag_i diag_j).
inline long aggregate(const Csr_view& S, const std::vector<double>& diag, double scale_theta,
                      std::vector<long>& agg)
{
  const long n = S.rows;
  // Strong neighbours of every row, in CSR form.
  std::vector<long> start(std::size_t(n) + 1, 0), nbr;
  nbr.reserve(std::size_t(S.outer[n]));
  for (long i = 0; i < n; ++i) {
    for (int p = S.outer[i]; p < S.outer[i + 1]; ++p) {
      const long j = S.inner[p];
      if (j != i && std::abs(S.values[p]) >= scale_theta * std::sqrt(diag[std::size_t(i)] * diag[std::size_t(j)]))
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

// Builds a sparse matrix row by row: add() entries in any column order (duplicates summed in
// the order they come, so the result is deterministic), then end_row(); exact zeros are dropped.
class Row_builder
{
public:
  Row_builder(long rows, long cols, long expected_nonzeros)
      : matrix_(rows, cols), sum_(std::size_t(cols), 0.), seen_(std::size_t(cols), 0)
  {
    matrix_.reserve(expected_nonzeros);
  }

  void add(int col, double value)
  {
    if (!seen_[std::size_t(col)]) {
      seen_[std::size_t(col)] = 1;
      touched_.push_back(col);
    }
    sum_[std::size_t(col)] += value;
  }

  void end_row()
  {
    matrix_.startVec(row_);
    std::sort(touched_.begin(), touched_.end());
    for (int col : touched_) {
      if (sum_[std::size_t(col)] != 0)
        matrix_.insertBack(row_, col) = sum_[std::size_t(col)];
      sum_[std::size_t(col)] = 0;
      seen_[std::size_t(col)] = 0;
    }
    touched_.clear();
    ++row_;
  }

  // Hands the matrix over (Eigen 3.4's SparseMatrix has no move constructor: swapped, not copied).
  void finish(Row_matrix& out)
  {
    matrix_.finalize();
    out.swap(matrix_);
  }

private:
  Row_matrix matrix_;
  std::vector<double> sum_;
  std::vector<char> seen_;
  std::vector<int> touched_;
  long row_ = 0;
};

// C = L R, row by row.
inline void sparse_product(const Csr_view& L, const Csr_view& R, Row_matrix& C)
{
  Row_builder out(L.rows, R.cols, 2 * L.outer[L.rows]);
  for (long i = 0; i < L.rows; ++i) {
    for (int p = L.outer[i]; p < L.outer[i + 1]; ++p) {
      const long k = L.inner[p];
      for (int q = R.outer[k]; q < R.outer[k + 1]; ++q)
        out.add(R.inner[q], L.values[p] * R.values[q]);
    }
    out.end_row();
  }
  out.finish(C);
}

class Amg_preconditioner
{
public:
  // Builds the hierarchy of `A`, whose arrays must outlive the preconditioner; `ok()` tells
  // whether it is usable (positive finite diagonals on every level and a successful coarse
  // factorisation).
  Amg_preconditioner(const Csr_view& A, bool symmetric, const Amg_settings& settings = {})
      : symmetric_(symmetric), settings_(settings)
  {
    // Level l's matrix is the caller's (l = 0) or the Galerkin product of level l - 1, held in
    // `coarser` until the level that owns it is made.
    levels_.reserve(std::size_t((std::max)(settings.max_levels, 1)));
    Row_matrix coarser;
    bool callers = true;
    const auto rows = [&] { return callers ? A.rows : long(coarser.rows()); };
    while (rows() > settings.coarsest_size && int(levels_.size()) + 1 < settings.max_levels) {
      levels_.emplace_back(); // built in place: the level's view points into its own storage
      Level& level = levels_.back();
      level.own.swap(coarser);
      level.A = callers ? A : view_of(level.own);
      std::vector<double> diag;
      if (!diagonal(level, diag))
        return;
      std::vector<long> agg;
      const long coarse = aggregate_level(level.A, diag, agg);
      if (coarse >= level.A.rows || coarse == 0) { // no coarsening: factorise this level
        coarser.swap(level.own);
        levels_.pop_back();
        break;
      }
      smoothed_prolongation(level.A, level.inv_diag, agg, coarse, level.P);
      level.R = level.P.transpose();
      Row_matrix AP;
      sparse_product(level.A, view_of(level.P), AP);
      sparse_product(view_of(level.R), view_of(AP), coarser);
      callers = false;
    }
    if (callers)
      coarsest_ = Eigen::Map<const Row_matrix>(A.rows, A.cols, A.outer[A.rows], A.outer, A.inner,
                                               A.values);
    else
      coarsest_ = coarser;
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

  // The levels view their own storage: the preconditioner stays where it was built.
  Amg_preconditioner(const Amg_preconditioner&) = delete;
  Amg_preconditioner& operator=(const Amg_preconditioner&) = delete;

  bool ok() const { return ok_; }
  std::size_t levels() const { return levels_.size() + 1; }

  // Operator complexity: nonzeros of all levels over those of the finest.
  double complexity() const
  {
    double total = double(coarsest_.nonZeros());
    for (const auto& level : levels_)
      total += double(level.A.outer[level.A.rows]);
    const double fine =
        levels_.empty() ? double(coarsest_.nonZeros()) : double(levels_[0].A.outer[levels_[0].A.rows]);
    return total / fine;
  }

  // Z = M^-1 R column by column: one V-cycle from a zero guess; R has at most max_block columns.
  void apply(const Block& r, Block& z) const
  {
    if (levels_.empty()) {
      z = coarse_solve(r);
      return;
    }
    cycle(0, r, z);
  }

private:
  struct Level
  {
    Row_matrix own; // the matrix of this level, unless it is the caller's
    Csr_view A;
    Row_matrix P, R;
    Eigen::VectorXd inv_diag;
    std::vector<int> diag_pos; // where each row's diagonal entry is in A's arrays
    mutable Block x, r, b;     // work blocks of the cycle (x, b unused on the finest level)
  };

  // The diagonal of the level's matrix, its inverse and positions; false unless positive finite.
  static bool diagonal(Level& L, std::vector<double>& diag)
  {
    if (!find_diagonal(L.A, L.diag_pos))
      return false;
    diag.resize(std::size_t(L.A.rows));
    L.inv_diag.resize(L.A.rows);
    for (long i = 0; i < L.A.rows; ++i) {
      const double d = L.A.values[L.diag_pos[std::size_t(i)]];
      if (!(d > 0) || !std::isfinite(d))
        return false;
      diag[std::size_t(i)] = d;
      L.inv_diag[i] = 1 / d;
    }
    return true;
  }

  // Aggregates of a level: strengths read from A itself when it is symmetric, from
  // |A| + |A|^T (hence the factor 2 of the threshold) otherwise.
  long aggregate_level(const Csr_view& A, const std::vector<double>& diag, std::vector<long>& agg) const
  {
    if (symmetric_)
      return aggregate(A, diag, settings_.strength_threshold, agg);
    const Row_matrix S = symmetrised_strength(A);
    return aggregate(view_of(S), diag, 2 * settings_.strength_threshold, agg);
  }

  // |A| + |A|^T: the strength graph of a non-symmetric matrix.
  static Row_matrix symmetrised_strength(const Csr_view& A)
  {
    const Eigen::Map<const Row_matrix> M(A.rows, A.cols, A.outer[A.rows], A.outer, A.inner, A.values);
    return Row_matrix(M.cwiseAbs()) + Row_matrix(Row_matrix(M.cwiseAbs().transpose()));
  }

  static void smoothed_prolongation(const Csr_view& A, const Eigen::VectorXd& inv_diag,
                                    const std::vector<long>& agg, long coarse, Row_matrix& out)
  {
    const long n = A.rows;
    double rho = 0; // Gershgorin bound of the spectral radius of D^-1 A
    for (long i = 0; i < n; ++i) {
      double sum = 0;
      for (int p = A.outer[i]; p < A.outer[i + 1]; ++p)
        sum += std::abs(A.values[p]);
      rho = (std::max)(rho, sum * inv_diag[i]);
    }
    const double omega = 4. / (3. * rho);
    // Row i of P = P_tent(i) - omega / a_ii sum_j a_ij P_tent(j): one entry per aggregate met
    // in row i of A, summed in the order of the row (the tentative 1 first).
    Row_builder P(n, coarse, A.outer[n]);
    for (long i = 0; i < n; ++i) {
      const double s = omega * inv_diag[i];
      P.add(int(agg[std::size_t(i)]), 1.);
      for (int p = A.outer[i]; p < A.outer[i + 1]; ++p)
        P.add(int(agg[std::size_t(A.inner[p])]), -s * A.values[p]);
      P.end_row();
    }
    P.finish(out);
  }

  Block coarse_solve(const Block& b) const
  {
    const Eigen::MatrixXd rhs = b;
    return symmetric_ ? Block(Eigen::MatrixXd(ldlt_.solve(rhs))) : Block(Eigen::MatrixXd(lu_.solve(rhs)));
  }

  // The first forward Gauss-Seidel sweep on A X = B from X = 0: x_i = (b_i - sum_{j<i} a_ij x_j)
  // / a_ii reads only the strictly lower part of the rows.
  template <int K>
  static void sweep_from_zero(const Level& L, const Block& B, Block& X)
  {
    const long n = L.A.rows;
    const long k = K > 0 ? K : B.cols();
    X.resize(n, B.cols());
    const int* outer = L.A.outer;
    const int* inner = L.A.inner;
    const double* val = L.A.values;
    const double* b = B.data();
    double* x = X.data();
    for (long i = 0; i < n; ++i) {
      double s[max_block];
      for (long c = 0; c < k; ++c)
        s[c] = b[i * k + c];
      for (int p = outer[i]; p < L.diag_pos[std::size_t(i)]; ++p) {
        const double* xj = x + long(inner[p]) * k;
        for (long c = 0; c < k; ++c)
          s[c] -= val[p] * xj[c];
      }
      for (long c = 0; c < k; ++c)
        x[i * k + c] = s[c] * L.inv_diag[i];
    }
  }

  // One Gauss-Seidel sweep on A X = B, forward or backward: x_i += (b_i - (A X)_i) / a_ii.
  template <int K>
  static void sweep(const Level& L, const Block& B, Block& X, bool forward)
  {
    const long n = L.A.rows;
    const long k = K > 0 ? K : X.cols();
    const int* outer = L.A.outer;
    const int* inner = L.A.inner;
    const double* val = L.A.values;
    const double* inv = L.inv_diag.data();
    const double* b = B.data();
    double* x = X.data();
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

  static void gauss_seidel_from_zero(const Level& L, const Block& B, Block& X)
  {
    if (B.cols() == 1)
      sweep_from_zero<1>(L, B, X);
    else if (B.cols() == 2)
      sweep_from_zero<2>(L, B, X);
    else
      sweep_from_zero<0>(L, B, X);
  }

  static void gauss_seidel(const Level& L, const Block& B, Block& X, bool forward)
  {
    if (X.cols() == 1)
      sweep<1>(L, B, X, forward);
    else if (X.cols() == 2)
      sweep<2>(L, B, X, forward);
    else
      sweep<0>(L, B, X, forward);
  }

  // Pre-smoothing from X = 0 and the residual R = B - A X it leaves. After the single sweep from
  // zero, b_i - sum_{j<=i} a_ij x_j vanishes (up to rounding) by construction, so the residual
  // is -sum_{j>i} a_ij x_j: only the strictly upper parts of the rows are read.
  static void presmooth(const Level& L, const Block& B, Block& X, Block& R, int sweeps)
  {
    gauss_seidel_from_zero(L, B, X);
    for (int s = 1; s < sweeps; ++s)
      gauss_seidel(L, B, X, true);
    if (sweeps > 1) {
      residual(L.A, X, B, R);
      return;
    }
    R.resize(L.A.rows, X.cols());
    const long k = X.cols();
    double* r = R.data();
    partial_row_products(
        L.A, X, [&](long i) { return L.diag_pos[std::size_t(i)] + 1; },
        [&](long i) { return L.A.outer[i + 1]; },
        [&](long i, const double* s) {
          for (long c = 0; c < k; ++c)
            r[i * k + c] = -s[c];
        });
  }

  // One V-cycle on level l: X = M_l^-1 B.
  void cycle(std::size_t l, const Block& B, Block& X) const
  {
    const Level& L = levels_[l];
    presmooth(L, B, X, L.r, settings_.smoothing_sweeps);
    if (l + 1 < levels_.size()) {
      const Level& C = levels_[l + 1];
      multiply(view_of(L.R), L.r, C.b);
      cycle(l + 1, C.b, C.x);
      multiply_add(view_of(L.P), C.x, X);
    } else {
      Block bc;
      multiply(view_of(L.R), L.r, bc);
      multiply_add(view_of(L.P), coarse_solve(bc), X);
    }
    for (int s = 0; s < settings_.smoothing_sweeps; ++s)
      gauss_seidel(L, B, X, false);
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
