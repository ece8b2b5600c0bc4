// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_SPARSE_SOLVERS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_SPARSE_SOLVERS_H

// The sparse solves of the parameterizations and harmonic fields, as the mesh algorithms call
// them (see config.h): the solvers themselves are internal/solvers/krylov.h and
// internal/solvers/cotangent_dirichlet.h.

#include <CGAL/Surface_mesh_analysis/internal/compiled/config.h>
#include <CGAL/Surface_mesh_analysis/internal/solvers/solver_types.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace compiled {

// `solvers::solve()` for a system assembled by rows: A X = B, directly or by AMG-preconditioned
// Krylov iterations (`iterative`), falling back to the direct solve.
CGAL_SMA_COMPILED_FUNCTION solvers::Solve_outcome
solve_sparse_system(const solvers::Row_matrix& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                    bool symmetric, bool iterative, const solvers::Iterative_settings& settings);

// `solvers::solve_cotangent_dirichlet()` with its default iterative threshold.
CGAL_SMA_COMPILED_FUNCTION bool
solve_cotangent_dirichlet(const std::vector<std::array<std::size_t, 3>>& triangles,
                          const std::vector<std::array<double, 3>>& points,
                          const std::vector<bool>& fixed, std::vector<double>& values);

// What solve_normal_equations() found.
struct Normal_equations_outcome
{
  bool solved = false;       // factored, pivots above the threshold, X computed
  double smallest_pivot = 0; // min |D_ii| / max |D_ii| of the LDL^T factorisation (0 if it failed)
  double max_residual = 0;   // max over the rows of |N X - B| (when solved)
};

// The least-squares solution X of N X = B from the normal equations N^T N X = N^T B, by a sparse
// LDL^T factorisation (SimplicialLDLT); X is computed only when the smallest relative pivot is
// above `min_relative_pivot`.
CGAL_SMA_COMPILED_FUNCTION Normal_equations_outcome
solve_normal_equations(const solvers::Row_matrix& N, const Eigen::MatrixX3d& B, Eigen::MatrixX3d& X,
                       double min_relative_pivot);

} // namespace compiled
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#ifndef CGAL_SURFACE_MESH_ANALYSIS_COMPILED_LIBRARY
#include <CGAL/Surface_mesh_analysis/internal/compiled/sparse_solvers_impl.h>
#endif

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_SPARSE_SOLVERS_H
