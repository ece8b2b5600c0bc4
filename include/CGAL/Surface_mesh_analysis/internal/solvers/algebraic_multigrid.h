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
//   P = (I - omega D^-1 A) P_tent with omega = 4 / (3 rho), rho the spectral radius of D^-1 A
//   estimated by a few power iterations (as Vanek et al. and PyAMG do) and capped by the
//   Gershgorin bound;
// - Galerkin coarse operator A_c = P^T A P (symmetric when A is);
// - a guard on the operator complexity (Amg_settings::max_operator_complexity): a hierarchy
//   that would get heavier is abandoned, so that the caller solves directly instead.
// The coarsest system is factorised directly (SimplicialLDLT when symmetric, else SparseLU).
// The V-cycle smooths by forward Gauss-Seidel before and backward Gauss-Seidel after the coarse
// correction, so that for a symmetric A the preconditioner is symmetric positive definite, as
// conjugate gradients need.
//
// The cost of a solve is reading the matrices from memory, so:
// - the V-cycle reads single-precision copies of the matrices' values and works on
//   single-precision vectors (see Amg_preconditioner), while the setup and the Krylov iteration
//   around the cycle stay in double;
// - the cycle works on blocks of up to `max_block` right-hand sides at once (row-major n x k):
//   one pass over a matrix serves every column (Eigen's sparse x dense product rereads the
//   matrix for each column);
// - the first forward sweep starts from x = 0, so it reads only the strictly lower part of each
//   row, and the residual it leaves, b - A x, is exactly -U x (U the strictly upper part: the
//   lower part and the diagonal are what the sweep zeroed): the sweep and the residual read A once
//   between them instead of twice;
// - the finest matrix is not copied but for its single-precision values: the hierarchy reads
//   the caller's index arrays (Csr_view), and
//   the setup builds its matrices row by row with dense accumulators (no triplets, no sorting of
//   duplicates, no conversions between storage orders).

#include <CGAL/Surface_mesh_analysis/internal/solvers/solver_types.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace solvers {

// Several vectors side by side, row-major so that a row of the matrix meets all of them at once.
template <class T>
using Block_of = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Block = Block_of<double>;
using Float_block = Block_of<float>; // the work vectors of the V-cycle
constexpr long max_block = 4;

// A compressed sparse row matrix read through its arrays (column indices increasing in each
// row), owned elsewhere: a Row_matrix, or the column-major storage of an exactly symmetric
// matrix, which is also its row-major storage; with T = float, the single-precision copy of the
// values that the V-cycle reads beside the double matrix's index arrays.
template <class T>
struct Basic_csr_view
{
  long rows = 0, cols = 0;
  const int* outer = nullptr;
  const int* inner = nullptr;
  const T* values = nullptr;
};
using Csr_view = Basic_csr_view<double>;

inline Csr_view view_of(const Row_matrix& A)
{
  return {A.rows(), A.cols(), A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr()};
}

// The rows of A^T, that is the columns of A: for a symmetric A, A itself.
inline Csr_view transposed_view_of(const Col_matrix& A)
{
  return {A.cols(), A.rows(), A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr()};
}

// v rounded to single precision; beyond its range, the infinity of v's sign (the plain
// conversion would be undefined behaviour there), which the finiteness checks of the Krylov
// iteration then catch.
inline float single(double v)
{
  constexpr double largest = double(std::numeric_limits<float>::max());
  if (v > largest)
    return std::numeric_limits<float>::infinity();
  if (v < -largest)
    return -std::numeric_limits<float>::infinity();
  return float(v);
}

inline float single(float v) { return v; }

// The values of `A` rounded to single precision, and the view that reads them with A's indices.
inline std::vector<float> single_precision_values(const Csr_view& A)
{
  std::vector<float> values(std::size_t(A.outer[A.rows]));
  for (std::size_t p = 0; p < values.size(); ++p)
    values[p] = single(A.values[p]);
  return values;
}

inline Basic_csr_view<float> with_values(const Csr_view& A, const std::vector<float>& values)
{
  return {A.rows, A.cols, A.outer, A.inner, values.data()};
}

// Calls finish(i, s) for every row i with s[c] = (A X)(i, c), c < X.cols() <= max_block, the
// row restricted to the entries p in [first(i), last(i)); the sums are in the precision of the
// product of a matrix entry and a vector entry.
template <int K, class T, class U, class First, class Last, class Finish>
void for_each_partial_row_product(const Basic_csr_view<T>& A, const Block_of<U>& X, First&& first,
                                  Last&& last, Finish&& finish)
{
  using Sum = decltype(T() * U());
  const long k = K > 0 ? K : X.cols();
  const U* x = X.data();
  for (long i = 0; i < A.rows; ++i) {
    Sum s[max_block] = {0, 0, 0, 0};
    for (int p = first(i), end = last(i); p < end; ++p) {
      const U* xj = x + long(A.inner[p]) * k;
      for (long c = 0; c < k; ++c)
        s[c] += A.values[p] * xj[c];
    }
    finish(i, s);
  }
}

// Dispatches on the block width, so that the usual widths 1 and 2 have fixed inner loops.
template <class T, class U, class First, class Last, class Finish>
void partial_row_products(const Basic_csr_view<T>& A, const Block_of<U>& X, First&& first,
                          Last&& last, Finish&& finish)
{
  if (X.cols() == 1)
    for_each_partial_row_product<1>(A, X, first, last, finish);
  else if (X.cols() == 2)
    for_each_partial_row_product<2>(A, X, first, last, finish);
  else
    for_each_partial_row_product<0>(A, X, first, last, finish);
}

template <class T, class U, class Finish>
void row_products(const Basic_csr_view<T>& A, const Block_of<U>& X, Finish&& finish)
{
  partial_row_products(
      A, X, [&](long i) { return A.outer[i]; }, [&](long i) { return A.outer[i + 1]; }, finish);
}

// Y = A X.
template <class T, class U>
void multiply(const Basic_csr_view<T>& A, const Block_of<U>& X, Block_of<U>& Y)
{
  Y.resize(A.rows, X.cols());
  const long k = X.cols();
  U* y = Y.data();
  row_products(A, X, [&](long i, const auto* s) {
    for (long c = 0; c < k; ++c)
      y[i * k + c] = U(s[c]);
  });
}

// Y += A X.
template <class T, class U>
void multiply_add(const Basic_csr_view<T>& A, const Block_of<U>& X, Block_of<U>& Y)
{
  const long k = X.cols();
  U* y = Y.data();
  row_products(A, X, [&](long i, const auto* s) {
    for (long c = 0; c < k; ++c)
      y[i * k + c] += U(s[c]);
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

// Deterministic start vector of the power iteration: values spread over [-0.5, 0.5) by a
// multiplicative hash of the index, so that every eigenvector has a share of it (a smooth start
// vector has almost none of the high-frequency ones, whose eigenvalue is the one sought).
inline double power_start_value(long i)
{
  const std::uint32_t h = std::uint32_t(i) * 2654435761u;
  return double(h >> 8) / double(1u << 24) - 0.5;
}

// Estimate of the spectral radius of D^-1 A by `iterations` power iterations (the norm ratio
// of the last step, in the Euclidean norm); 0 when it cannot be estimated (no iterations, or a
// zero or non-finite iterate). D^-1 A is similar to the symmetric D^-1/2 A D^-1/2 when A is
// symmetric with a positive diagonal, so the ratio tends to rho; in the Euclidean norm it can
// exceed rho only through the non-normality of D^-1 A (the spread of the diagonal), which the
// caller's cap by the Gershgorin bound covers, and from a start vector spread over all
// eigenvectors it is in practice a little below rho (tested against a dense eigensolver).
inline double estimated_spectral_radius(const Csr_view& A, const Eigen::VectorXd& inv_diag,
                                        int iterations)
{
  const long n = A.rows;
  Eigen::VectorXd v(n), w(n);
  for (long i = 0; i < n; ++i)
    v[i] = power_start_value(i);
  double v_norm = v.norm(), estimate = 0;
  for (int t = 0; t < iterations && v_norm > 0 && std::isfinite(v_norm); ++t) {
    for (long i = 0; i < n; ++i) {
      double s = 0;
      for (int p = A.outer[i]; p < A.outer[i + 1]; ++p)
        s += A.values[p] * v[A.inner[p]];
      w[i] = s * inv_diag[i];
    }
    const double w_norm = w.norm();
    estimate = w_norm / v_norm;
    v.swap(w);
    v_norm = w_norm;
  }
  return std::isfinite(estimate) ? estimate : 0;
}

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
  // Strong neighbours of every row, in CSR form (int, like the matrix's indices: half the
  // memory of long, which a large system pays in page faults).
  std::vector<int> start(std::size_t(n) + 1, 0), nbr;
  nbr.reserve(std::size_t(S.outer[n]));
  for (long i = 0; i < n; ++i) {
    for (int p = S.outer[i]; p < S.outer[i + 1]; ++p) {
      const int j = S.inner[p];
      if (j != i && std::abs(S.values[p]) >= scale_theta * std::sqrt(diag[std::size_t(i)] * diag[std::size_t(j)]))
        nbr.push_back(j);
    }
    start[std::size_t(i) + 1] = int(nbr.size());
  }
  agg.assign(std::size_t(n), -1);
  long count = 0;
  // Pass 1: a node whose strong neighbours are all free takes them all.
  for (long i = 0; i < n; ++i) {
    if (agg[std::size_t(i)] >= 0)
      continue;
    bool free = true;
    for (int k = start[std::size_t(i)]; k < start[std::size_t(i) + 1] && free; ++k)
      free = agg[std::size_t(nbr[std::size_t(k)])] < 0;
    if (!free)
      continue;
    agg[std::size_t(i)] = count;
    for (int k = start[std::size_t(i)]; k < start[std::size_t(i) + 1]; ++k)
      agg[std::size_t(nbr[std::size_t(k)])] = count;
    ++count;
  }
  // Pass 2: attach a leftover to the aggregate of a strong neighbour made in pass 1.
  const std::vector<long> first = agg;
  for (long i = 0; i < n; ++i)
    if (agg[std::size_t(i)] < 0)
      for (int k = start[std::size_t(i)]; k < start[std::size_t(i) + 1]; ++k)
        if (first[std::size_t(nbr[std::size_t(k)])] >= 0) {
          agg[std::size_t(i)] = first[std::size_t(nbr[std::size_t(k)])];
          break;
        }
  // Pass 3: group what remains with its free strong neighbours.
  for (long i = 0; i < n; ++i) {
    if (agg[std::size_t(i)] >= 0)
      continue;
    agg[std::size_t(i)] = count;
    for (int k = start[std::size_t(i)]; k < start[std::size_t(i) + 1]; ++k)
      if (agg[std::size_t(nbr[std::size_t(k)])] < 0)
        agg[std::size_t(nbr[std::size_t(k)])] = count;
    ++count;
  }
  return count;
}

// Builds a sparse matrix row by row: the entries of a row are added in any column order to the
// accumulator that start_row() returns (duplicates summed in the order they come, so the result
// is deterministic), then end_row() sorts its columns and appends the row; exact zeros are
// dropped. Why an accumulator held by the caller: it is a local object of plain pointers and a
// count, so that its add() in the caller's loop keeps them in registers; a member array of chars
// marking the columns seen made the compiler reload every pointer of the loop after each add
// (a char store may alias anything): without it the setup of the 1M-face cotangent system is 12
// to 14% cheaper. The stamps need no reset between rows.
class Row_builder
{
public:
  struct Accumulator
  {
    double* sum;    // by column: the row's sum, valid where stamp == row
    int* stamp;     // by column: the last row that added to it
    int* touched;   // the columns of the row, in the order first added
    int row;
    int count;

    void add(int col, double value)
    {
      if (stamp[col] != row) {
        stamp[col] = row;
        touched[count++] = col;
        sum[col] = 0;
      }
      sum[col] += value;
    }
  };

  Row_builder(long rows, long cols, long expected_nonzeros)
      : matrix_(rows, cols), sum_(std::size_t(cols)), stamp_(std::size_t(cols), -1),
        touched_(std::size_t(cols))
  {
    matrix_.reserve(expected_nonzeros);
  }

  Accumulator start_row() { return {sum_.data(), stamp_.data(), touched_.data(), int(row_), 0}; }

  void end_row(const Accumulator& acc)
  {
    matrix_.startVec(row_);
    std::sort(acc.touched, acc.touched + acc.count);
    for (int k = 0; k < acc.count; ++k) {
      const int col = acc.touched[k];
      if (acc.sum[col] != 0) {
        matrix_.insertBack(row_, col) = acc.sum[col];
        ++entries_;
      }
    }
    ++row_;
  }

  long entries() const { return entries_; }

  // Hands the matrix over (Eigen 3.4's SparseMatrix has no move constructor: swapped, not copied).
  void finish(Row_matrix& out)
  {
    matrix_.finalize();
    out.swap(matrix_);
  }

private:
  Row_matrix matrix_;
  std::vector<double> sum_;
  std::vector<int> stamp_, touched_;
  long row_ = 0, entries_ = 0;
};

// C = L R, row by row; false (C unset) as soon as C would have more than `max_nonzeros`
// entries: a product that fills in is abandoned before it costs its full price.
inline bool sparse_product(const Csr_view& L, const Csr_view& R, Row_matrix& C, long max_nonzeros)
{
  Row_builder out(L.rows, R.cols, (std::min)(2L * L.outer[L.rows], (std::max)(max_nonzeros, 0L)));
  for (long i = 0; i < L.rows; ++i) {
    auto row = out.start_row();
    for (int p = L.outer[i]; p < L.outer[i + 1]; ++p) {
      const long k = L.inner[p];
      const double l = L.values[p];
      for (int q = R.outer[k]; q < R.outer[k + 1]; ++q)
        row.add(R.inner[q], l * R.values[q]);
    }
    out.end_row(row);
    if (out.entries() > max_nonzeros)
      return false;
  }
  out.finish(C);
  return true;
}

// Why a hierarchy could not be built (the caller then solves directly).
enum class Hierarchy_failure
{
  none,
  non_positive_diagonal,    // no Gauss-Seidel smoother on some level (a diagonal entry not
                            // positive, or beyond the range of single precision)
  too_heavy,                // the operator complexity would pass Amg_settings' bound
  coarse_factorisation      // the coarsest system could not be factorised
};

inline const char* to_string(Hierarchy_failure f)
{
  switch (f) {
    case Hierarchy_failure::none: return "built";
    case Hierarchy_failure::non_positive_diagonal:
      return "non-positive diagonal or one beyond single precision";
    case Hierarchy_failure::too_heavy: return "operator complexity above the bound";
    default: return "coarsest system not factorised";
  }
}

// The setup runs in double precision; the V-cycle in single precision (its matrices' values and
// work vectors are floats), except where it meets the caller: the first sweep reads the double
// right-hand side and the last one writes the double result. Why: the cycle is bound by memory
// traffic, which floats halve for the values and the vectors, and a preconditioner needs no more
// than a few digits; the Krylov iteration around it (krylov.h) keeps its vectors, the products
// with A and the true-residual checks in double, so the accuracy reached is the same. The
// rounding makes the cycle symmetric only to single precision, which conjugate gradients
// tolerate: on the 1M-face disks the iteration counts were those of the double cycle (18
// uniform, 20 harmonic, 22 BiCGSTAB half steps for mean value, with the Gershgorin omega and a
// tolerance of 1e-13).
class Amg_preconditioner
{
public:
  // Builds the hierarchy of `A`, whose arrays must outlive the preconditioner; `ok()` tells
  // whether it is usable (positive finite diagonals on every level, an operator complexity
  // within the bound of the settings and a successful coarse factorisation).
  Amg_preconditioner(const Csr_view& A, bool symmetric, const Amg_settings& settings = {})
      : symmetric_(symmetric), settings_(settings)
  {
    if (!build_levels(A))
      return;
    for (Level& level : levels_)
      round_to_single_precision(level);
    coarsest_.makeCompressed();
    if (symmetric) {
      ldlt_.compute(coarsest_);
      ok_ = ldlt_.info() == Eigen::Success;
    } else {
      lu_.analyzePattern(coarsest_);
      lu_.factorize(coarsest_);
      ok_ = lu_.info() == Eigen::Success;
    }
    failure_ = ok_ ? Hierarchy_failure::none : Hierarchy_failure::coarse_factorisation;
  }

  // The levels view their own storage: the preconditioner stays where it was built.
  Amg_preconditioner(const Amg_preconditioner&) = delete;
  Amg_preconditioner& operator=(const Amg_preconditioner&) = delete;

  bool ok() const { return ok_; }
  Hierarchy_failure failure() const { return failure_; }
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
    const Level& L = levels_[0];
    presmooth(L, r, L.x, L.r, settings_.smoothing_sweeps);
    coarse_correction(0, L.x);
    for (int s = 1; s < settings_.smoothing_sweeps; ++s)
      gauss_seidel(L, r, L.x, false);
    last_backward_sweep(L, r, L.x, z);
  }

private:
  struct Level
  {
    Row_matrix own; // the matrix of this level, unless it is the caller's
    Csr_view A;
    Row_matrix P, R;
    // Single-precision copies of the values of A, P and R, read with their index arrays.
    std::vector<float> a_values, p_values, r_values;
    std::vector<float> inv_diag;
    std::vector<int> diag_pos;    // where each row's diagonal entry is in A's arrays
    mutable Float_block x, r, b;  // work blocks of the cycle (b unused on the finest level)

    Basic_csr_view<float> matrix() const { return with_values(A, a_values); }
    Basic_csr_view<float> prolongation() const { return with_values(view_of(P), p_values); }
    Basic_csr_view<float> restriction() const { return with_values(view_of(R), r_values); }
  };

  // The levels above the coarsest, and the coarsest matrix; false (with failure_ set) when a
  // level has no smoother or the hierarchy gets heavier than the bound of the settings.
  bool build_levels(const Csr_view& A)
  {
    // Level l's matrix is the caller's (l = 0) or the Galerkin product of level l - 1, held in
    // `coarser` until the level that owns it is made.
    levels_.reserve(std::size_t((std::max)(settings_.max_levels, 1)));
    const long budget = long(settings_.max_operator_complexity * double(A.outer[A.rows]));
    long total = A.outer[A.rows]; // nonzeros of the levels made so far
    Row_matrix coarser;
    bool callers = true;
    const auto rows = [&] { return callers ? A.rows : long(coarser.rows()); };
    while (rows() > settings_.coarsest_size && int(levels_.size()) + 1 < settings_.max_levels) {
      levels_.emplace_back(); // built in place: the level's view points into its own storage
      Level& level = levels_.back();
      level.own.swap(coarser);
      level.A = callers ? A : view_of(level.own);
      std::vector<double> diag;
      Eigen::VectorXd inv_diag;
      if (!diagonal(level, diag, inv_diag)) {
        failure_ = Hierarchy_failure::non_positive_diagonal;
        return false;
      }
      std::vector<long> agg;
      const long coarse = aggregate_level(level.A, diag, agg);
      if (coarse >= level.A.rows || coarse == 0) { // no coarsening: factorise this level
        coarser.swap(level.own);
        levels_.pop_back();
        break;
      }
      smoothed_prolongation(level.A, inv_diag, agg, coarse, settings_.spectral_radius_iterations,
                            level.P);
      level.R = level.P.transpose();
      // A P is a temporary of about the size of A when the coarsening suits the matrix; it is
      // allowed the whole budget before the product is abandoned.
      Row_matrix AP;
      if (!sparse_product(level.A, view_of(level.P), AP, budget) ||
          !sparse_product(view_of(level.R), view_of(AP), coarser, budget - total)) {
        failure_ = Hierarchy_failure::too_heavy;
        return false;
      }
      total += long(coarser.nonZeros());
      callers = false;
    }
    if (callers)
      coarsest_ = Eigen::Map<const Row_matrix>(A.rows, A.cols, A.outer[A.rows], A.outer, A.inner,
                                               A.values);
    else
      coarsest_ = coarser;
    return true;
  }

  // The single-precision values the cycle reads.
  static void round_to_single_precision(Level& L)
  {
    L.a_values = single_precision_values(L.A);
    L.p_values = single_precision_values(view_of(L.P));
    L.r_values = single_precision_values(view_of(L.R));
  }

  // The diagonal of the level's matrix, its inverse (in double, and in single precision for the
  // cycle) and positions; false unless positive and finite in both precisions.
  static bool diagonal(Level& L, std::vector<double>& diag, Eigen::VectorXd& inv_diag)
  {
    if (!find_diagonal(L.A, L.diag_pos))
      return false;
    diag.resize(std::size_t(L.A.rows));
    inv_diag.resize(L.A.rows);
    L.inv_diag.resize(std::size_t(L.A.rows));
    for (long i = 0; i < L.A.rows; ++i) {
      const double d = L.A.values[L.diag_pos[std::size_t(i)]];
      const float f = single(1 / d);
      if (!(d > 0) || !std::isfinite(d) || !std::isfinite(single(d)) || !(f > 0) ||
          !std::isfinite(f))
        return false;
      diag[std::size_t(i)] = d;
      inv_diag[i] = 1 / d;
      L.inv_diag[std::size_t(i)] = f;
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
                                    const std::vector<long>& agg, long coarse,
                                    int power_iterations, Row_matrix& out)
  {
    const long n = A.rows;
    double rho = 0; // Gershgorin bound of the spectral radius of D^-1 A
    for (long i = 0; i < n; ++i) {
      double sum = 0;
      for (int p = A.outer[i]; p < A.outer[i + 1]; ++p)
        sum += std::abs(A.values[p]);
      rho = (std::max)(rho, sum * inv_diag[i]);
    }
    // The estimate when there is one below the bound (the bound stays an upper limit, so that a
    // poor estimate of a non-symmetric matrix cannot under-smooth more than the bound alone).
    const double estimate = estimated_spectral_radius(A, inv_diag, power_iterations);
    if (estimate > 0 && estimate < rho)
      rho = estimate;
    const double omega = 4. / (3. * rho);
    // Row i of P = P_tent(i) - omega / a_ii sum_j a_ij P_tent(j): one entry per aggregate met
    // in row i of A, summed in the order of the row (the tentative 1 first).
    Row_builder P(n, coarse, A.outer[n]);
    for (long i = 0; i < n; ++i) {
      const double s = omega * inv_diag[i];
      auto row = P.start_row();
      row.add(int(agg[std::size_t(i)]), 1.);
      for (int p = A.outer[i]; p < A.outer[i + 1]; ++p)
        row.add(int(agg[std::size_t(A.inner[p])]), -s * A.values[p]);
      P.end_row(row);
    }
    P.finish(out);
  }

  // The coarsest system solved in double, whatever the precision of the block.
  template <class T>
  Block_of<T> coarse_solve(const Block_of<T>& b) const
  {
    const Eigen::MatrixXd rhs = b.template cast<double>();
    const Eigen::MatrixXd x = symmetric_ ? Eigen::MatrixXd(ldlt_.solve(rhs)) : Eigen::MatrixXd(lu_.solve(rhs));
    if constexpr (std::is_same_v<T, double>)
      return x;
    else
      return x.unaryExpr([](double v) { return single(v); });
  }

  // s[c] -= a_ip x(j_p, c) for the entries p in [first, last) of the level's matrix and the k
  // columns c of the row-major block x, the products in the precision of s (float in the cycle,
  // double where the last sweep meets the caller's result).
  template <class S, class T>
  static void subtract_entries(const Level& L, int first, int last, const T* x, long k, S* s)
  {
    const int* inner = L.A.inner;
    const float* val = L.a_values.data();
    for (int p = first; p < last; ++p) {
      const T* xj = x + long(inner[p]) * k;
      for (long c = 0; c < k; ++c)
        s[c] -= S(val[p]) * xj[c];
    }
  }

  // The first forward Gauss-Seidel sweep on A X = B from X = 0: x_i = (b_i - sum_{j<i} a_ij x_j)
  // / a_ii reads only the strictly lower part of the rows. B is double on the finest level.
  template <int K, class T>
  static void sweep_from_zero(const Level& L, const Block_of<T>& B, Float_block& X)
  {
    const long n = L.A.rows;
    const long k = K > 0 ? K : B.cols();
    X.resize(n, B.cols());
    const T* b = B.data();
    float* x = X.data();
    for (long i = 0; i < n; ++i) {
      float s[max_block];
      for (long c = 0; c < k; ++c)
        s[c] = single(b[i * k + c]);
      subtract_entries(L, L.A.outer[i], L.diag_pos[std::size_t(i)], x, k, s);
      for (long c = 0; c < k; ++c)
        x[i * k + c] = s[c] * L.inv_diag[std::size_t(i)];
    }
  }

  // One Gauss-Seidel sweep on A X = B, forward or backward: x_i += (b_i - (A X)_i) / a_ii.
  template <int K, class T>
  static void sweep(const Level& L, const Block_of<T>& B, Float_block& X, bool forward)
  {
    const long n = L.A.rows;
    const long k = K > 0 ? K : X.cols();
    const float* inv = L.inv_diag.data();
    const T* b = B.data();
    float* x = X.data();
    for (long step = 0; step < n; ++step) {
      const long i = forward ? step : n - 1 - step;
      float s[max_block];
      for (long c = 0; c < k; ++c)
        s[c] = single(b[i * k + c]);
      subtract_entries(L, L.A.outer[i], L.A.outer[i + 1], x, k, s);
      for (long c = 0; c < k; ++c)
        x[i * k + c] += s[c] * inv[i];
    }
  }

  // The last backward sweep of the finest level, which writes the double result Z instead of
  // updating X: row i reads the entries j > i from Z (already swept) and j <= i from X, and sums
  // in double against the double right-hand side B.
  template <int K>
  static void last_sweep(const Level& L, const Block& B, const Float_block& X, Block& Z)
  {
    const long n = L.A.rows;
    const long k = K > 0 ? K : X.cols();
    Z.resize(n, X.cols());
    const float* inv = L.inv_diag.data();
    const double* b = B.data();
    const float* x = X.data();
    double* z = Z.data();
    for (long i = n - 1; i >= 0; --i) {
      double s[max_block];
      for (long c = 0; c < k; ++c)
        s[c] = b[i * k + c];
      const int diag = L.diag_pos[std::size_t(i)];
      subtract_entries(L, L.A.outer[i], diag + 1, x, k, s);
      subtract_entries(L, diag + 1, L.A.outer[i + 1], z, k, s);
      for (long c = 0; c < k; ++c)
        z[i * k + c] = x[i * k + c] + s[c] * double(inv[i]);
    }
  }

  template <class T>
  static void gauss_seidel_from_zero(const Level& L, const Block_of<T>& B, Float_block& X)
  {
    if (B.cols() == 1)
      sweep_from_zero<1>(L, B, X);
    else if (B.cols() == 2)
      sweep_from_zero<2>(L, B, X);
    else
      sweep_from_zero<0>(L, B, X);
  }

  template <class T>
  static void gauss_seidel(const Level& L, const Block_of<T>& B, Float_block& X, bool forward)
  {
    if (X.cols() == 1)
      sweep<1>(L, B, X, forward);
    else if (X.cols() == 2)
      sweep<2>(L, B, X, forward);
    else
      sweep<0>(L, B, X, forward);
  }

  static void last_backward_sweep(const Level& L, const Block& B, const Float_block& X, Block& Z)
  {
    if (X.cols() == 1)
      last_sweep<1>(L, B, X, Z);
    else if (X.cols() == 2)
      last_sweep<2>(L, B, X, Z);
    else
      last_sweep<0>(L, B, X, Z);
  }

  // Pre-smoothing from X = 0 and the residual R = B - A X it leaves. After the single sweep from
  // zero, b_i - sum_{j<=i} a_ij x_j vanishes (up to rounding) by construction, so the residual
  // is -sum_{j>i} a_ij x_j: only the strictly upper parts of the rows are read.
  template <class T>
  static void presmooth(const Level& L, const Block_of<T>& B, Float_block& X, Float_block& R,
                        int sweeps)
  {
    gauss_seidel_from_zero(L, B, X);
    for (int s = 1; s < sweeps; ++s)
      gauss_seidel(L, B, X, true);
    R.resize(L.A.rows, X.cols());
    const long k = X.cols();
    float* r = R.data();
    if (sweeps > 1) {
      const T* b = B.data();
      row_products(L.matrix(), X, [&](long i, const float* s) {
        for (long c = 0; c < k; ++c)
          r[i * k + c] = single(b[i * k + c]) - s[c];
      });
      return;
    }
    partial_row_products(
        L.matrix(), X, [&](long i) { return L.diag_pos[std::size_t(i)] + 1; },
        [&](long i) { return L.A.outer[i + 1]; },
        [&](long i, const float* s) {
          for (long c = 0; c < k; ++c)
            r[i * k + c] = -s[c];
        });
  }

  // X += P M_{l+1}^-1 R_l r_l: the coarse correction of level l, whose residual is in L.r.
  void coarse_correction(std::size_t l, Float_block& X) const
  {
    const Level& L = levels_[l];
    if (l + 1 < levels_.size()) {
      const Level& C = levels_[l + 1];
      multiply(L.restriction(), L.r, C.b);
      cycle(l + 1, C.b, C.x);
      multiply_add(L.prolongation(), C.x, X);
    } else {
      Float_block bc;
      multiply(L.restriction(), L.r, bc);
      multiply_add(L.prolongation(), coarse_solve(bc), X);
    }
  }

  // One V-cycle on level l > 0: X = M_l^-1 B.
  void cycle(std::size_t l, const Float_block& B, Float_block& X) const
  {
    const Level& L = levels_[l];
    presmooth(L, B, X, L.r, settings_.smoothing_sweeps);
    coarse_correction(l, X);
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
  Hierarchy_failure failure_ = Hierarchy_failure::none;
};

} // namespace solvers
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_ALGEBRAIC_MULTIGRID_H
