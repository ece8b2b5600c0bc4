// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_HARMONIC_FIELD_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_HARMONIC_FIELD_H

// Harmonic scalar fields with Dirichlet constraints, thesis Section 3.2.2 ("Harmonic fields on
// arbitrary triangle meshes", after [NGH04]), system (3.2) with the cotangent weights
// w_ij = cot(alpha_ij) + cot(beta_ij). The right-hand side of (3.2) as printed ("= f(x_i)") is a
// misprint: a harmonic field satisfies sum_j w_ij (f(x_j) - f(x_i)) = 0 at every free vertex.
//
// The cotangent Laplacian is the stiffness matrix of the P1 Dirichlet energy, symmetric positive
// semi-definite on any mesh (even with obtuse angles, where single weights are negative);
// restricted to the free vertices of a component holding a constraint it is positive definite,
// so it is factored by a sparse Cholesky (Eigen's SimplicialLDLT).

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace reeb {

/// Cotangent of the angle at `o` in the triangle (o, a, b), 0 for a flat triangle.
inline double cotangent_at(const double o[3], const double a[3], const double b[3])
{
  const double u[3] = {a[0] - o[0], a[1] - o[1], a[2] - o[2]};
  const double v[3] = {b[0] - o[0], b[1] - o[1], b[2] - o[2]};
  const double dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  const double c[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double cross = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  return cross > 0 ? dot / cross : 0.0;
}

/// Solves the Dirichlet problem. `triangles` are vertex index triples, `points` 3 doubles per
/// vertex, `fixed[i]` true for a constrained vertex whose value is `values[i]`. On return
/// `values` holds the field everywhere. Returns false when the factorisation fails (a free
/// component without constraint).
inline bool solve_harmonic(const std::vector<std::array<std::size_t, 3>>& triangles,
                           const std::vector<std::array<double, 3>>& points,
                           const std::vector<bool>& fixed, std::vector<double>& values)
{
  const std::size_t n = points.size();
  std::vector<std::size_t> unknown(n, std::size_t(-1));
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!fixed[i])
      unknown[i] = m++;
  if (m == 0)
    return true;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(m));
  const auto add = [&](std::size_t i, std::size_t j, double w) {
    // energy term w (f_i - f_j)^2 / 2 -> row i: w f_i - w f_j
    if (fixed[i])
      return;
    entries.emplace_back(Eigen::Index(unknown[i]), Eigen::Index(unknown[i]), w);
    if (fixed[j])
      rhs[Eigen::Index(unknown[i])] += w * values[j];
    else
      entries.emplace_back(Eigen::Index(unknown[i]), Eigen::Index(unknown[j]), -w);
  };
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const std::size_t o = t[k], a = t[(k + 1) % 3], b = t[(k + 2) % 3];
      const double w = 0.5 * cotangent_at(points[o].data(), points[a].data(), points[b].data());
      add(a, b, w);
      add(b, a, w);
    }
  const Eigen::Index size = Eigen::Index(m);
  Eigen::SparseMatrix<double> A(size, size);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success)
    return false;
  const Eigen::VectorXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success)
    return false;
  for (std::size_t i = 0; i < n; ++i)
    if (!fixed[i]) {
      values[i] = x[Eigen::Index(unknown[i])];
      if (!std::isfinite(values[i]))
        return false;
    }
  return true;
}

} // namespace reeb
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_HARMONIC_FIELD_H
