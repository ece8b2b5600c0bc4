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
// so internal/solvers/cotangent_dirichlet.h, which assembles and solves it, may use a sparse
// Cholesky factorisation or conjugate gradients.

#include <cmath>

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

} // namespace reeb
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_HARMONIC_FIELD_H
