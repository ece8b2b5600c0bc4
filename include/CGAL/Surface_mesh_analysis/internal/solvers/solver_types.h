// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_SOLVER_TYPES_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_SOLVER_TYPES_H

// The types through which the mesh algorithms talk to the sparse solvers (krylov.h,
// algebraic_multigrid.h): the matrices, the settings and what a solve did. Kept apart from the
// solvers so that a translation unit that only calls them (internal/compiled/sparse_solvers.h)
// does not parse Eigen's factorisations.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <functional>
#include <string>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace solvers {

using Row_matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using Col_matrix = Eigen::SparseMatrix<double>;

struct Amg_settings
{
  double strength_threshold = 0.08; // theta of algebraic_multigrid.h
  long coarsest_size = 2000;        // factorise directly below this many unknowns
  int max_levels = 30;
  int smoothing_sweeps = 1;         // Gauss-Seidel sweeps before and after the coarse correction
  // Bound on the operator complexity (nonzeros of all levels over those of the finest). The
  // meshes' systems give 1.2 (uniform) to 1.4 (cotangent); a strength threshold that does not
  // suit the matrix (theta >= 0.12 on cotangent matrices) gives 3 to 9, and a setup of minutes
  // at 1M faces, whose Galerkin products fill in: the setup stops as soon as the hierarchy
  // would pass the bound, and the caller solves directly.
  double max_operator_complexity = 2.5;
  // Power iterations estimating the spectral radius rho of D^-1 A for the prolongation smoother
  // (omega = 4 / (3 rho)); 0 uses the Gershgorin bound alone. Why: the bound overestimates rho
  // (2.0 against 1.46 on the uniform matrix of the 1M-face disk, 6.5 against 1.8 on a coarse
  // level of the cotangent one), which under-smooths the prolongation; with the estimate the
  // 1M-face disks need 15, 16 and 18 iterations instead of 18, 20 and 22 (uniform, harmonic,
  // mean value, at the tolerance 1e-13), for 5 products with each level's matrix in the setup
  // (about half an iteration's price). 5, 7, 10 and 20 iterations give the same counts but
  // harmonic's (16, 16, 17, 17).
  int spectral_radius_iterations = 5;
};

struct Iterative_settings
{
  // Relative residual to reach. 1e-12 keeps the convex-combination UVs within 5e-12 of the
  // direct solution on the 1M-face disks (uniform 4.0e-12, the direct solution's own rounding
  // there, mean value 4.1e-12, harmonic 9e-13; 1e-11 gives up to 6e-11, 1e-10 1e-9), two
  // hundred times below the 1e-9 to which the tests and benchmark compare them with CGAL's,
  // for one iteration fewer than 1e-13. The systems' condition numbers grow like the number of
  // unknowns: the error is measured (doc/pages/parameterization.md), not assumed.
  double tolerance = 1e-12;
  int max_iterations = 300; // per right-hand side; a V-cycle application counts as one
  Amg_settings amg;
  // Called with the fraction of the solve done (an estimate from the residual's decrease).
  std::function<void(double)> progress;
};

// What one solve did.
struct Solve_outcome
{
  bool ok = false;             // X holds finite values solving the system
  std::string solver;          // "SimplicialLDLT", "SparseLU", "AMG-CG", "AMG-BiCGSTAB", or a
                               // direct solver name followed by why the iteration was abandoned
  int iterations = 0;          // the largest iteration count over the columns (iterative path)
  double relative_residual = 0;// the largest over the columns (iterative path)
  bool fell_back = false;      // the iterative path was abandoned for the direct one
};

} // namespace solvers
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_SOLVER_TYPES_H
