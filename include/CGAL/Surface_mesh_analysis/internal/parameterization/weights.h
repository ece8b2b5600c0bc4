// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_WEIGHTS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_WEIGHTS_H

// The edge weights of the convex-combination maps of the thesis, Section 4.5.2:
//  - uniform (Tutte) weights w_ij = 1 (the coefficients lambda_ij = 1/d_i of "constant weights");
//  - weighted least-squares weights w_ij = ||x_i - x_j||^-q (4.14)-(4.15);
//  - mean-value weights (4.17), w_ij = (tan(alpha_{i-1}/2) + tan(alpha_i/2)) / ||x_i - x_j||;
//  - harmonic (cotangent) weights (4.20), w_ij = cot(alpha_ij) + cot(beta_ij), possibly < 0;
//  - the intrinsic energies of Section 4.5.3 / (4.27): alpha * (Dirichlet weights) +
//    beta * (area or chi-energy weights mu_ij = (cot gamma_ij + cot delta_ij)/||x_i - x_j||^2).
// Floater's shape-preserving weights have their own file (shape_preserving_weights.h).
//
// Weights are numbers fed to a linear solver, not combinatorial decisions: they are computed in
// double precision from the points converted to double, whatever the kernel. The cotangents and
// inverse distances come from CGAL::Weights; CGAL 5.5 has no public 3D mean-value weight, so the
// half-angle tangent is computed here with the cancellation-free formula
// tan(a/2) = |u x v| / (|u||v| + u.v).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Weights/utils.h>
#include <CGAL/Weights/inverse_distance_weights.h>

#include <cmath>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace parameterization {

using Dpoint = CGAL::Epick::Point_3;
using Dvector = CGAL::Epick::Vector_3;

template <class Point>
Dpoint to_dpoint(const Point& p)
{
  return Dpoint(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

/// tan(a/2), a the angle at `apex` between `p` and `q` (0 when the angle is degenerate).
inline double tan_half_angle(const Dpoint& apex, const Dpoint& p, const Dpoint& q)
{
  const Dvector u = p - apex, v = q - apex;
  const double lu = std::sqrt(u.squared_length()), lv = std::sqrt(v.squared_length());
  const double s = std::sqrt(CGAL::cross_product(u, v).squared_length());
  const double d = lu * lv + u * v;
  if (!(d > 0))
    return 0; // angle pi: excluded by the non-degeneracy precondition
  return s / d;
}

/// Cotangent of the angle at `apex` in the triangle (p, apex, q), by CGAL::Weights.
inline double cotangent_at(const Dpoint& apex, const Dpoint& p, const Dpoint& q)
{
  return CGAL::Weights::cotangent(p, apex, q);
}

/// ||x_i - x_j||^-q, by CGAL::Weights for q = 1.
inline double inverse_distance_weight(const Dpoint& xi, const Dpoint& xj, double power)
{
  const double w1 = CGAL::Weights::inverse_distance_weight(xi, xj);
  return power == 1 ? w1 : std::pow(w1, power);
}

/// The geometry around the edge (i, j): `k` is the third vertex of the face on the left of the
/// halfedge i -> j and `l` that of the face on its right; either may be missing (border).
struct Edge_stencil
{
  Dpoint xi, xj, xk, xl;
  bool has_k = false, has_l = false;
};

/// Mean-value weight (4.17) of j seen from i: the angles are those at x_i.
inline double mean_value_weight(const Edge_stencil& s)
{
  double t = 0;
  if (s.has_k)
    t += tan_half_angle(s.xi, s.xj, s.xk);
  if (s.has_l)
    t += tan_half_angle(s.xi, s.xl, s.xj);
  return t / std::sqrt(CGAL::squared_distance(s.xi, s.xj));
}

/// Harmonic weight (4.20): cot of the angles opposite to the edge. Symmetric in i, j.
inline double harmonic_weight(const Edge_stencil& s)
{
  double w = 0;
  if (s.has_k)
    w += cotangent_at(s.xk, s.xi, s.xj);
  if (s.has_l)
    w += cotangent_at(s.xl, s.xi, s.xj);
  return w;
}

/// Area (chi-energy) weight mu_ij of Section 4.5.3 (Desbrun, Meyer, Alliez 2002): the angles
/// gamma_ij, delta_ij are those at x_j, divided by ||x_i - x_j||^2. Not symmetric.
inline double area_weight(const Edge_stencil& s)
{
  double w = 0;
  if (s.has_k)
    w += cotangent_at(s.xj, s.xi, s.xk);
  if (s.has_l)
    w += cotangent_at(s.xj, s.xl, s.xi);
  return w / CGAL::squared_distance(s.xi, s.xj);
}

} // namespace parameterization
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_WEIGHTS_H
