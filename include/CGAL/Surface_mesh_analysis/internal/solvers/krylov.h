// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_KRYLOV_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_KRYLOV_H

// Sparse solves A X = B for several right-hand sides, directly or by a Krylov method
// preconditioned with the algebraic multigrid of algebraic_multigrid.h:
// - symmetric positive definite A: conjugate gradients (the V-cycle is symmetric);
// - otherwise (the M-matrices of mean-value and shape-preserving rows): BiCGSTAB, right
//   preconditioned.
// One hierarchy serves every column, and the columns are iterated side by side (one pass over
// the matrices for all of them; each column keeps its own scalars and stops on its own). An
// iteration stops when the relative residual
// ||b - A x|| / ||b||, recomputed from scratch (not the recurrence), is below the tolerance; a
// column that does not get there within the iteration cap, a breakdown, a non-finite value, or a
// hierarchy that cannot be built, make the whole solve fall back to the direct factorisation:
// the iterative path never returns an unconverged answer. Everything runs in a fixed order, so
// results are deterministic.
//
// Eigen's own ConjugateGradient / BiCGSTAB are not used because their preconditioner interface
// requires a default-constructible, matrix-analysing type and they do not recompute the true
// residual before declaring convergence.

#include <CGAL/Surface_mesh_analysis/internal/solvers/algebraic_multigrid.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace solvers {

// Direct solve: SimplicialLDLT when `symmetric` (falling back to LU if it fails), else SparseLU.
inline Solve_outcome direct_solve(const Col_matrix& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                                  bool symmetric)
{
  Solve_outcome out;
  if (symmetric) {
    Eigen::SimplicialLDLT<Col_matrix> ldlt(A);
    if (ldlt.info() == Eigen::Success) {
      X = ldlt.solve(B);
      out.ok = ldlt.info() == Eigen::Success && X.allFinite();
      out.solver = "SimplicialLDLT";
    }
  }
  if (!out.ok) {
    Eigen::SparseLU<Col_matrix, Eigen::COLAMDOrdering<int>> lu;
    lu.analyzePattern(A);
    lu.factorize(A);
    if (lu.info() == Eigen::Success) {
      X = lu.solve(B);
      out.ok = lu.info() == Eigen::Success && X.allFinite();
    }
    out.solver = "SparseLU";
  }
  return out;
}

// Progress within one column: the share of the way from ||b|| down to tol ||b|| in log scale.
inline double column_fraction(double relative_residual, double tolerance)
{
  if (!(relative_residual > tolerance))
    return 1;
  if (!(relative_residual < 1))
    return 0;
  return std::log(relative_residual) / std::log(tolerance);
}

// What a block solve did: every column converged, iterations of the block, largest residual.
struct Block_result
{
  bool converged = false;
  int iterations = 0;
  double relative_residual = 1;
};

inline Eigen::VectorXd column_dots(const Block& X, const Block& Y)
{
  return (X.array() * Y.array()).colwise().sum().transpose();
}

inline Eigen::VectorXd column_norms(const Block& X) { return X.colwise().norm().transpose(); }

// The columns of a block iterated in lockstep by conjugate_gradient() and bicgstab(): each has its
// own scalars and stops on its own; the matrix products and V-cycles serve all at once.
struct Columns
{
  Eigen::VectorXd b_norm, rel; // norm of the right-hand side, current relative residual
  std::vector<char> active;    // not converged yet

  explicit Columns(const Block& B) : b_norm(column_norms(B)), rel(B.cols()), active(std::size_t(B.cols()))
  {
    for (long c = 0; c < B.cols(); ++c) {
      active[std::size_t(c)] = b_norm[c] > 0; // x = 0 solves a zero right-hand side
      rel[c] = active[std::size_t(c)] ? 1 : 0;
    }
  }
  bool is_active(long c) const { return active[std::size_t(c)] != 0; }
  bool any_active() const
  {
    for (char a : active)
      if (a)
        return true;
    return false;
  }
  // 1 for the active columns, 0 for the others: multiplies the updates of the search directions.
  Eigen::VectorXd mask() const
  {
    Eigen::VectorXd m(long(active.size()));
    for (long c = 0; c < m.size(); ++c)
      m[c] = is_active(c) ? 1 : 0;
    return m;
  }
};

// Checks the columns whose recurrence residual is below the tolerance against the true residual
// B - A X (the recurrence drifts from it): those that pass are done; the others get their true
// residual in R and `restart(c)` is called. Returns false on a non-finite residual.
template <class Restart>
bool verify(const Csr_view& A, const Block& B, const Block& X, Block& R, Columns& cols,
            double tolerance, Restart&& restart)
{
  bool claim = false;
  for (long c = 0; c < B.cols(); ++c)
    claim |= cols.is_active(c) && cols.rel[c] <= tolerance;
  if (!claim)
    return true;
  Block T;
  residual(A, X, B, T);
  const Eigen::VectorXd norms = column_norms(T);
  for (long c = 0; c < B.cols(); ++c) {
    if (!cols.is_active(c) || !(cols.rel[c] <= tolerance))
      continue;
    cols.rel[c] = norms[c] / cols.b_norm[c];
    if (!std::isfinite(cols.rel[c]))
      return false;
    if (cols.rel[c] <= tolerance) {
      cols.active[std::size_t(c)] = 0;
    } else {
      R.col(c) = T.col(c);
      restart(c);
    }
  }
  return true;
}

// Records the relative residuals of the active columns from the residual norms; false if one is
// not finite.
inline bool record(const Eigen::VectorXd& norms, Columns& cols, const std::vector<char>& skip)
{
  for (long c = 0; c < norms.size(); ++c)
    if (cols.is_active(c) && !skip[std::size_t(c)]) {
      cols.rel[c] = norms[c] / cols.b_norm[c];
      if (!std::isfinite(cols.rel[c]))
        return false;
    }
  return true;
}

inline Block_result finish(const Columns& cols, int iterations)
{
  Block_result out;
  out.iterations = iterations;
  out.converged = !cols.any_active();
  out.relative_residual = cols.rel.size() > 0 ? cols.rel.maxCoeff() : 0;
  return out;
}

// Q = A P and the column dots P . Q, in one pass (the products are bound by memory traffic).
template <int K>
void multiply_and_dot(const Csr_view& A, const Block& P, Block& Q, Eigen::VectorXd& pq)
{
  const long k = K > 0 ? K : P.cols();
  Q.resize(A.rows, P.cols());
  double dot[max_block] = {0, 0, 0, 0};
  const double* p = P.data();
  double* q = Q.data();
  row_products(A, P, [&](long i, const double* s) {
    for (long c = 0; c < k; ++c) {
      q[i * k + c] = s[c];
      dot[c] += p[i * k + c] * s[c];
    }
  });
  pq = Eigen::Map<const Eigen::VectorXd>(dot, k);
}

// X += P alpha, R -= Q alpha (alpha one scalar per column), and the squared column norms of
// the new R, in one pass.
template <int K>
void update_iterate(const Eigen::VectorXd& alpha, const Block& P, const Block& Q, Block& X,
                    Block& R, Eigen::VectorXd& rr)
{
  const long n = P.rows(), k = K > 0 ? K : P.cols();
  double sum[max_block] = {0, 0, 0, 0}, a[max_block];
  for (long c = 0; c < k; ++c)
    a[c] = alpha[c];
  const double* p = P.data();
  const double* q = Q.data();
  double* x = X.data();
  double* r = R.data();
  for (long i = 0; i < n * k; i += k)
    for (long c = 0; c < k; ++c) {
      x[i + c] += a[c] * p[i + c];
      r[i + c] -= a[c] * q[i + c];
      sum[c] += r[i + c] * r[i + c];
    }
  rr = Eigen::Map<const Eigen::VectorXd>(sum, k);
}

// P = Z mask + P beta, in one pass: the new search directions (a converged column's mask and
// beta are 0, so its direction stops moving X).
template <int K>
void update_directions(const Eigen::VectorXd& mask, const Eigen::VectorXd& beta, const Block& Z,
                       Block& P)
{
  const long n = P.rows(), k = K > 0 ? K : P.cols();
  double m[max_block], b[max_block];
  for (long c = 0; c < k; ++c) {
    m[c] = mask[c];
    b[c] = beta[c];
  }
  const double* z = Z.data();
  double* p = P.data();
  for (long i = 0; i < n * k; i += k)
    for (long c = 0; c < k; ++c)
      p[i + c] = m[c] * z[i + c] + b[c] * p[i + c];
}

// The steps of conjugate_gradient() whose loops are fused, for a block width fixed at compile
// time (K > 0) or not (K = 0).
template <int K, class Preconditioner, class Report>
Block_result conjugate_gradient_k(const Csr_view& A, const Block& B, Block& X,
                                  const Preconditioner& M, const Iterative_settings& s,
                                  Report&& report)
{
  const long k = B.cols();
  Columns cols(B);
  X = Block::Zero(B.rows(), k);
  Block R = B, Z, P, Q;
  M.apply(R, Z);
  P = Z;
  Eigen::VectorXd rz = column_dots(R, Z), alpha(k), beta(k), pq, rr;
  std::vector<char> restarted(std::size_t(k), 0);
  int iterations = 0;
  while (cols.any_active() && iterations < s.max_iterations) {
    ++iterations;
    multiply_and_dot<K>(A, P, Q, pq);
    for (long c = 0; c < k; ++c) {
      alpha[c] = 0;
      if (!cols.is_active(c))
        continue;
      if (!(pq[c] > 0) || !(rz[c] > 0) || !std::isfinite(pq[c]))
        return finish(cols, iterations); // not positive definite here
      alpha[c] = rz[c] / pq[c];
    }
    update_iterate<K>(alpha, P, Q, X, R, rr);
    std::fill(restarted.begin(), restarted.end(), 0);
    if (!record(rr.cwiseSqrt(), cols, restarted) ||
        !verify(A, B, X, R, cols, s.tolerance, [&](long c) { restarted[std::size_t(c)] = 1; }))
      return finish(cols, iterations);
    report(cols);
    if (!cols.any_active())
      break;
    M.apply(R, Z);
    const Eigen::VectorXd rz_next = column_dots(R, Z);
    for (long c = 0; c < k; ++c)
      beta[c] = cols.is_active(c) && !restarted[std::size_t(c)] ? rz_next[c] / rz[c] : 0;
    update_directions<K>(cols.mask(), beta, Z, P);
    rz = rz_next;
  }
  return finish(cols, iterations);
}

// Preconditioned conjugate gradients from X = 0 on every column of B. `report(cols)` after each
// step. Stops early (not converged) when a column meets a non-positive curvature.
template <class Preconditioner, class Report>
Block_result conjugate_gradient(const Csr_view& A, const Block& B, Block& X,
                                const Preconditioner& M, const Iterative_settings& s,
                                Report&& report)
{
  if (B.cols() == 1)
    return conjugate_gradient_k<1>(A, B, X, M, s, report);
  if (B.cols() == 2)
    return conjugate_gradient_k<2>(A, B, X, M, s, report);
  return conjugate_gradient_k<0>(A, B, X, M, s, report);
}

// Right-preconditioned BiCGSTAB (van der Vorst 1992) from X = 0 on every column of B, a column
// restarted when its shadow residual becomes orthogonal to its residual or its omega vanishes.
// Each half step counts as one iteration.
template <class Preconditioner, class Report>
Block_result bicgstab(const Csr_view& A, const Block& B, Block& X, const Preconditioner& M,
                      const Iterative_settings& s, Report&& report)
{
  const long n = B.rows(), k = B.cols();
  Columns cols(B);
  X = Block::Zero(n, k);
  Block R = B, shadow = B, P = Block::Zero(n, k), V = Block::Zero(n, k), Y, Z, S, T;
  Eigen::VectorXd rho = Eigen::VectorXd::Ones(k), alpha = rho, omega = rho;
  Eigen::VectorXd step(k), beta(k);
  std::vector<char> skip(std::size_t(k), 0);
  const auto restart = [&](long c) {
    shadow.col(c) = R.col(c);
    P.col(c).setZero();
    V.col(c).setZero();
    rho[c] = alpha[c] = omega[c] = 1;
    skip[std::size_t(c)] = 1;
  };
  int iterations = 0;
  while (cols.any_active() && iterations < s.max_iterations) {
    Eigen::VectorXd rho_next = column_dots(shadow, R);
    for (long c = 0; c < k; ++c) {
      beta[c] = 0;
      if (!cols.is_active(c))
        continue;
      if (!(std::abs(rho_next[c]) > 1e-30 * shadow.col(c).norm() * R.col(c).norm())) {
        restart(c); // breakdown
        rho_next[c] = R.col(c).squaredNorm();
      }
      beta[c] = (rho_next[c] / rho[c]) * (alpha[c] / omega[c]);
    }
    std::fill(skip.begin(), skip.end(), 0); // a restart here does not skip this iteration
    P = (R + (P - V * omega.asDiagonal()) * beta.asDiagonal()) * cols.mask().asDiagonal();
    M.apply(P, Y);
    multiply(A, Y, V);
    const Eigen::VectorXd sv = column_dots(shadow, V);
    for (long c = 0; c < k; ++c) {
      step[c] = 0;
      if (!cols.is_active(c))
        continue;
      if (!(std::abs(sv[c]) > 0) || !std::isfinite(sv[c]))
        return finish(cols, iterations);
      alpha[c] = step[c] = rho_next[c] / sv[c];
    }
    S = R - V * step.asDiagonal();
    X += Y * step.asDiagonal();
    ++iterations;
    // Half step: a column may already be done; one that fails the true-residual check restarts
    // and skips the second half.
    if (!record(column_norms(S), cols, skip) || !verify(A, B, X, R, cols, s.tolerance, restart))
      return finish(cols, iterations);
    report(cols);
    if (!cols.any_active())
      break;
    M.apply(S, Z);
    multiply(A, Z, T);
    for (long c = 0; c < k; ++c) {
      step[c] = 0;
      if (!cols.is_active(c) || skip[std::size_t(c)])
        continue;
      const double tt = T.col(c).squaredNorm();
      if (!(tt > 0) || !std::isfinite(tt))
        return finish(cols, iterations);
      omega[c] = step[c] = T.col(c).dot(S.col(c)) / tt;
    }
    X += Z * step.asDiagonal();
    for (long c = 0; c < k; ++c)
      if (cols.is_active(c) && !skip[std::size_t(c)]) {
        R.col(c) = S.col(c) - step[c] * T.col(c);
        rho[c] = rho_next[c];
      }
    ++iterations;
    const std::vector<char> skipped = skip;
    if (!record(column_norms(R), cols, skipped) || !verify(A, B, X, R, cols, s.tolerance, restart))
      return finish(cols, iterations);
    for (long c = 0; c < k; ++c)
      if (cols.is_active(c) && !skip[std::size_t(c)] && !(std::abs(omega[c]) > 0))
        restart(c); // stagnation
    report(cols);
  }
  return finish(cols, iterations);
}

// The iterative path of solve(): AMG-preconditioned CG (`symmetric`) or BiCGSTAB on the rows
// `A` of the system. True when every column converged (X then holds the solution); otherwise
// `why` says what went wrong.
inline bool solve_iteratively(const Csr_view& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                              bool symmetric, const Iterative_settings& settings,
                              Solve_outcome& out, std::string& why)
{
  const char* name = symmetric ? "AMG-CG" : "AMG-BiCGSTAB";
  const Amg_preconditioner M(A, symmetric, settings.amg);
  if (!M.ok()) {
    why = std::string(" (no ") + name + " hierarchy: " + to_string(M.failure()) + ")";
    return false;
  }
  X.resize(A.rows, B.cols());
  for (long first = 0; first < B.cols(); first += max_block) {
    const long width = (std::min)(max_block, long(B.cols()) - first);
    const Block Bc = B.middleCols(first, width);
    Block Xc;
    auto report = [&](const Columns& cols) {
      if (!settings.progress)
        return;
      double done = double(first);
      for (long c = 0; c < width; ++c)
        done += column_fraction(cols.rel[c], settings.tolerance);
      settings.progress(done / double(B.cols()));
    };
    const Block_result r = symmetric ? conjugate_gradient(A, Bc, Xc, M, settings, report)
                                     : bicgstab(A, Bc, Xc, M, settings, report);
    out.iterations = (std::max)(out.iterations, r.iterations);
    out.relative_residual = (std::max)(out.relative_residual, r.relative_residual);
    if (!r.converged || !Xc.allFinite()) {
      why = std::string(" (") + name + " did not converge in " +
            std::to_string(settings.max_iterations) + " iterations)";
      return false;
    }
    X.middleCols(first, width) = Xc;
  }
  out.ok = true;
  out.solver = name;
  return true;
}

// The direct solve after an abandoned iteration, saying why.
inline Solve_outcome fall_back(const Col_matrix& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                               bool symmetric, const Solve_outcome& iterated, const std::string& why)
{
  Solve_outcome direct = direct_solve(A, B, X, symmetric);
  direct.solver += why;
  direct.fell_back = true;
  direct.iterations = iterated.iterations;
  direct.relative_residual = iterated.relative_residual;
  return direct;
}

// Solves A X = B. With `iterative`, by AMG-preconditioned CG (`symmetric`) or BiCGSTAB, falling
// back to `direct_solve` when the iteration does not converge; otherwise directly. The columns
// are iterated in blocks of up to max_block, all with the same hierarchy. `symmetric` means
// exactly symmetric (bit for bit, as the symmetric systems here are assembled: one weight per
// edge written in both rows): the iteration then reads A's column-major arrays as its rows.
inline Solve_outcome solve(const Col_matrix& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                           bool symmetric, bool iterative,
                           const Iterative_settings& settings = Iterative_settings())
{
  if (!iterative)
    return direct_solve(A, B, X, symmetric);
  Row_matrix rows_of_A;
  Col_matrix compressed;
  if (!symmetric)
    rows_of_A = A;
  else if (!A.isCompressed()) {
    compressed = A;
    compressed.makeCompressed();
  }
  const Csr_view rows = !symmetric        ? view_of(rows_of_A)
                        : A.isCompressed() ? transposed_view_of(A)
                                           : transposed_view_of(compressed);
  Solve_outcome out;
  std::string why;
  if (solve_iteratively(rows, B, X, symmetric, settings, out, why))
    return out;
  return fall_back(A, B, X, symmetric, out, why);
}

// The same for a system assembled by rows (compressed): the iteration reads A itself, and only
// the direct path needs the column-major copy.
inline Solve_outcome solve(const Row_matrix& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                           bool symmetric, bool iterative,
                           const Iterative_settings& settings = Iterative_settings())
{
  Solve_outcome out;
  std::string why;
  if (iterative && solve_iteratively(view_of(A), B, X, symmetric, settings, out, why))
    return out;
  // A symmetric A's rows are its columns: copied as they are, not transposed.
  const Col_matrix columns =
      symmetric ? Col_matrix(Eigen::Map<const Col_matrix>(A.rows(), A.cols(), A.nonZeros(),
                                                          A.outerIndexPtr(), A.innerIndexPtr(),
                                                          A.valuePtr()))
                : Col_matrix(A);
  if (!iterative)
    return direct_solve(columns, B, X, symmetric);
  return fall_back(columns, B, X, symmetric, out, why);
}

} // namespace solvers
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_KRYLOV_H
