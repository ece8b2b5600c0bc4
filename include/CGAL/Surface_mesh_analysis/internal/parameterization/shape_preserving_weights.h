// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_SHAPE_PRESERVING_WEIGHTS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_SHAPE_PRESERVING_WEIGHTS_H

// Floater's shape-preserving weights (thesis, Section 4.5.2, Definition 20 and Proposition 10;
// M. S. Floater, "Parametrization and smooth approximation of surface triangulations", CAGD 1997).
//
// For a vertex x_0 with neighbours x_1..x_d in anticlockwise order:
//  1. local flattening ("geodesic polar map"): p_k = ||x_k - x_0|| (cos phi_k, sin phi_k), where
//     phi_k accumulates the angles theta_k at x_0 between consecutive neighbours, scaled so that
//     they sum to 2 pi; the flattening of a planar 1-ring is congruent to it;
//  2. for each l, the ray from p_l through the origin leaves the polygon through one edge
//     [p_r, p_{r+1}]; the origin lies in the "covering triangle" (p_l, p_r, p_{r+1}) and has
//     barycentric coordinates (4.9) there;
//  3. lambda = the average of these d coordinate vectors: positive, summing to one, and
//     reproducing the origin, hence (Proposition 10) the affine image of a planar triangulation.
//
// Extension of ours (the thesis only fixes the border): a vertex on a *free* boundary (an inner
// boundary in the k-boundary parameterization of Section 4.7) has an open fan; its d-1 angles are
// scaled to 2 pi - 2 pi / d, the missing wedge getting the average size 2 pi / d, and the polygon
// is closed across it. When a scaled gap reaches pi (a very flat cone tip or an open fan of one
// face) the origin is not strictly inside the flattened polygon and no covering triangle exists:
// the function returns false and the caller uses mean-value weights for that vertex.

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace parameterization {

/// `lengths[k]` = ||x_k - x_0||, `angles[k]` = angle at x_0 between x_k and x_{k+1} (d angles for
/// a closed fan, d-1 for an open one). Writes d coefficients to `lambda`; false on failure.
inline bool shape_preserving_coefficients(const std::vector<double>& lengths,
                                          const std::vector<double>& angles, bool closed,
                                          std::vector<double>& lambda)
{
  const std::size_t d = lengths.size();
  lambda.assign(d, 0.);
  if (d < 3)
    return false;
  const double two_pi = 2 * std::acos(-1.);
  const double pi = two_pi / 2;
  double total = 0;
  for (double a : angles)
    total += a;
  if (!(total > 0))
    return false;
  const double target = closed ? two_pi : two_pi - two_pi / double(d);
  const double scale = target / total;

  std::vector<double> phi(d + 1, 0.);
  for (std::size_t k = 0; k + 1 < d; ++k)
    phi[k + 1] = phi[k] + angles[k] * scale;
  phi[d] = two_pi;
  for (std::size_t k = 0; k < d; ++k)
    if (!(phi[k + 1] - phi[k] < pi))
      return false;

  std::vector<std::array<double, 2>> p(d);
  for (std::size_t k = 0; k < d; ++k)
    p[k] = {lengths[k] * std::cos(phi[k]), lengths[k] * std::sin(phi[k])};
  auto cross = [](const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return a[0] * b[1] - a[1] * b[0];
  };

  for (std::size_t l = 0; l < d; ++l) {
    double psi = phi[l] + pi;
    if (psi >= two_pi)
      psi -= two_pi;
    // phi is increasing: find r with phi[r] <= psi < phi[r+1].
    std::size_t r = 0;
    while (r + 1 < d && phi[r + 1] <= psi)
      ++r;
    const std::size_t s = (r + 1) % d;
    if (r == l || s == l)
      return false; // cannot happen when every gap is below pi
    const auto& a = p[l];
    const auto& b = p[r];
    const auto& c = p[s];
    const double area = cross({b[0] - a[0], b[1] - a[1]}, {c[0] - a[0], c[1] - a[1]});
    if (!(area > 0))
      return false;
    lambda[l] += cross(b, c) / area;
    lambda[r] += cross(c, a) / area;
    lambda[s] += cross(a, b) / area;
  }
  for (double& x : lambda) {
    x /= double(d);
    if (!(x >= 0))
      return false;
  }
  return true;
}

} // namespace parameterization
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_SHAPE_PRESERVING_WEIGHTS_H
