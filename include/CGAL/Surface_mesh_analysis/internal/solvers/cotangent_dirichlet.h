// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_COTANGENT_DIRICHLET_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_COTANGENT_DIRICHLET_H

// The Dirichlet problem of the cotangent Laplacian (thesis Section 3.2.2, system (3.2); see
// internal/reeb/harmonic_field.h for the derivation and the cotangent), solved by the sparse
// Cholesky factorisation below `iterative_threshold` unknowns and by multigrid-preconditioned
// conjugate gradients above it (krylov.h, with its fallback to the factorisation), so that the
// harmonic fields of million-face meshes cost about linear time.

#include <CGAL/Surface_mesh_analysis/internal/reeb/harmonic_field.h>
#include <CGAL/Surface_mesh_analysis/internal/solvers/krylov.h>
#include <CGAL/Surface_mesh_analysis/internal/solvers/row_assembly.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace solvers {

// Free vertices from which the harmonic fields are solved iteratively (measured with
// benchmark/bench_reeb, as for the parameterizations' symmetric systems).
constexpr std::size_t harmonic_iterative_threshold = 25000;

// Relative residual of the iterative harmonic fields: tighter than the parameterizations'
// default (Iterative_settings::tolerance), as scalar_fields.h documents, because the Reeb graphs
// compare the field's values at neighbouring vertices exactly.
constexpr double harmonic_iterative_tolerance = 1e-13;

// `triangles` are vertex index triples, `points` 3 doubles
// per vertex, `fixed[i]` true for a constrained vertex whose value is `values[i]`; on return
// `values` holds the field everywhere. Returns false when the system is singular (a free
// component without constraint) or the solution is not finite.
inline bool solve_cotangent_dirichlet(const std::vector<std::array<std::size_t, 3>>& triangles,
                                      const std::vector<std::array<double, 3>>& points,
                                      const std::vector<bool>& fixed, std::vector<double>& values,
                                      std::size_t iterative_threshold = harmonic_iterative_threshold)
{
  const std::size_t n = points.size();
  std::vector<long> unknown(n, -1);
  long m = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!fixed[i])
      unknown[i] = m++;
  if (m == 0)
    return true;
  // Assembled straight into compressed rows (row_assembly.h): a first pass over the triangles
  // counts the off-diagonal entries of every row, the second adds them in the same order.
  Row_assembly assembly{m};
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 1);
  const auto for_each_half_edge = [&](auto&& visit) {
    for (const auto& t : triangles)
      for (int k = 0; k < 3; ++k)
        visit(t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
  };
  for_each_half_edge([&](std::size_t, std::size_t a, std::size_t b) {
    if (!fixed[a] && !fixed[b]) {
      assembly.count(unknown[a]);
      assembly.count(unknown[b]);
    }
  });
  assembly.allocate();
  // Energy term w (f_i - f_j)^2 / 2 -> row i: w f_i - w f_j.
  const auto add = [&](std::size_t i, std::size_t j, double w) {
    if (fixed[i])
      return;
    assembly.add_to_diagonal(unknown[i], w);
    if (fixed[j])
      rhs(unknown[i], 0) += w * values[j];
    else
      assembly.add(unknown[i], int(unknown[j]), -w);
  };
  for_each_half_edge([&](std::size_t o, std::size_t a, std::size_t b) {
    const double w = 0.5 * reeb::cotangent_at(points[o].data(), points[a].data(), points[b].data());
    add(a, b, w);
    add(b, a, w);
  });
  Row_matrix A;
  assembly.finish(A);
  Eigen::MatrixXd x;
  Iterative_settings settings;
  settings.tolerance = harmonic_iterative_tolerance;
  const Solve_outcome out =
      solve(A, rhs, x, true, std::size_t(m) >= iterative_threshold, settings);
  if (!out.ok)
    return false;
  for (std::size_t i = 0; i < n; ++i)
    if (!fixed[i])
      values[i] = x(unknown[i], 0);
  return true;
}

} // namespace solvers
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_COTANGENT_DIRICHLET_H
