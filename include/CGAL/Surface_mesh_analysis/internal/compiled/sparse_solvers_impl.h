// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_SPARSE_SOLVERS_IMPL_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_SPARSE_SOLVERS_IMPL_H

// Definitions of sparse_solvers.h: inline in header-only use, compiled once by
// src/library/sparse_solvers.cpp otherwise.

#include <CGAL/Surface_mesh_analysis/internal/compiled/sparse_solvers.h>
#include <CGAL/Surface_mesh_analysis/internal/solvers/cotangent_dirichlet.h>
#include <CGAL/Surface_mesh_analysis/internal/solvers/krylov.h>

#include <Eigen/SparseCholesky>

#include <algorithm>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace compiled {

CGAL_SMA_COMPILED_FUNCTION solvers::Solve_outcome
solve_sparse_system(const solvers::Row_matrix& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                    bool symmetric, bool iterative, const solvers::Iterative_settings& settings)
{
  return solvers::solve(A, B, X, symmetric, iterative, settings);
}

CGAL_SMA_COMPILED_FUNCTION bool
solve_cotangent_dirichlet(const std::vector<std::array<std::size_t, 3>>& triangles,
                          const std::vector<std::array<double, 3>>& points,
                          const std::vector<bool>& fixed, std::vector<double>& values)
{
  return solvers::solve_cotangent_dirichlet(triangles, points, fixed, values);
}

CGAL_SMA_COMPILED_FUNCTION Normal_equations_outcome
solve_normal_equations(const solvers::Row_matrix& N, const Eigen::MatrixX3d& B, Eigen::MatrixX3d& X,
                       double min_relative_pivot)
{
  const solvers::Col_matrix NT = N.transpose();
  const solvers::Col_matrix A = NT * N;
  Eigen::SimplicialLDLT<solvers::Col_matrix> solver(A);
  Normal_equations_outcome out;
  if (solver.info() == Eigen::Success && A.rows() > 0) {
    const auto D = solver.vectorD();
    out.smallest_pivot = D.cwiseAbs().minCoeff() / (std::max)(D.cwiseAbs().maxCoeff(), 1e-300);
  }
  if (solver.info() != Eigen::Success || !(out.smallest_pivot > min_relative_pivot))
    return out;
  X = solver.solve(Eigen::MatrixX3d(NT * B));
  const Eigen::MatrixX3d residual = N * X - B;
  out.max_residual = residual.rows() ? residual.rowwise().norm().maxCoeff() : 0.0;
  out.solved = true;
  return out;
}

} // namespace compiled
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_SPARSE_SOLVERS_IMPL_H
