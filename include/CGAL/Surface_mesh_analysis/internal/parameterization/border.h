// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_BORDER_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_BORDER_H

// Placement of the border vertices on a convex polygon, the first step of the construction of
// Section 4.5.1 ("choose u_{n+1}, ..., u_n to be the vertices of any k-sided convex polygon in an
// anticlockwise sequence").
//
// The border is walked along its border halfedges (the hole on their left, the mesh on their
// right), which in the plane is clockwise: the same convention as CGAL's
// Circular_border_parameterizer_3 (angle -2 pi s / L), so that the map keeps the orientation of
// the faces. Positions follow the cumulative 3D arc length s (or the vertex count, for uniform
// spacing). On a polygon, each corner is snapped to the border vertex closest to it in arc
// length (CGAL's Square_border_parameterizer_3 does the same), so that the border of the image
// is the polygon itself; the vertices between two corners are spread along that side.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>

#include <CGAL/Kernel_traits.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace parameterization {

using Uv = std::array<double, 2>;

/// Normalised positions in [0, 1) of the n border vertices along the border.
inline std::vector<double> border_fractions(const std::vector<double>& edge_lengths, bool uniform)
{
  const std::size_t n = edge_lengths.size();
  std::vector<double> s(n, 0.);
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = uniform ? double(i) : total;
    total += uniform ? 1. : edge_lengths[i];
  }
  if (!(total > 0))
    for (std::size_t i = 0; i < n; ++i)
      s[i] = double(i), total = double(n);
  for (double& x : s)
    x /= total;
  return s;
}

/// Circle of centre `c` and radius `r`, walked clockwise from angle 0.
inline std::vector<Uv> place_on_circle(const std::vector<double>& s, Uv c, double r)
{
  const double two_pi = 2 * std::acos(-1.);
  std::vector<Uv> uv(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double angle = -two_pi * s[i];
    uv[i] = {c[0] + r * std::cos(angle), c[1] + r * std::sin(angle)};
  }
  return uv;
}

/// Polygon `corners` given anticlockwise, walked clockwise from corners[0].
inline std::vector<Uv> place_on_polygon(const std::vector<double>& s, const std::vector<Uv>& ccw)
{
  const std::size_t n = s.size(), m = ccw.size();
  // Clockwise corner sequence starting at ccw[0].
  std::vector<Uv> corners(m);
  for (std::size_t k = 0; k < m; ++k)
    corners[k] = ccw[(m - k) % m];
  std::vector<double> side(m), tau(m + 1, 0.);
  for (std::size_t k = 0; k < m; ++k) {
    const Uv& a = corners[k];
    const Uv& b = corners[(k + 1) % m];
    side[k] = std::hypot(b[0] - a[0], b[1] - a[1]);
    tau[k + 1] = tau[k] + side[k];
  }
  for (double& t : tau)
    t /= tau[m];
  // Snap corner k to border vertex index[k], increasing, leaving room for the others.
  std::vector<std::size_t> index(m + 1, 0);
  index[m] = n;
  for (std::size_t k = 1; k < m; ++k) {
    std::size_t best = index[k - 1] + 1;
    for (std::size_t i = best; i + (m - k) <= n; ++i) {
      if (std::abs(s[i] - tau[k]) < std::abs(s[best] - tau[k]))
        best = i;
      if (s[i] > tau[k])
        break;
    }
    index[k] = best;
  }
  std::vector<Uv> uv(n);
  for (std::size_t k = 0; k < m; ++k) {
    const Uv& a = corners[k];
    const Uv& b = corners[(k + 1) % m];
    const double s0 = s[index[k]];
    const double s1 = (k + 1 == m) ? 1. : s[index[k + 1]];
    for (std::size_t i = index[k]; i < index[k + 1]; ++i) {
      const double t = (s1 > s0) ? (s[i] - s0) / (s1 - s0) : 0.;
      uv[i] = {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])};
    }
  }
  return uv;
}

/// Throws `bad_parameter` unless `polygon` is a strictly convex polygon (any orientation) with at
/// least three vertices; exact predicates of the kernel of Point_2. Returns true when it is given
/// anticlockwise.
template <class Point_2>
bool check_convex_polygon(const std::vector<Point_2>& polygon, const char* caller)
{
  const std::size_t m = polygon.size();
  if (m < 3)
    throw_input_error(Error_kind::bad_parameter, caller, ": the border polygon has ", m,
                      " vertices; a convex polygon needs at least 3");
  for (const auto& p : polygon)
    if (!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())))
      throw_input_error(Error_kind::bad_parameter, caller, ": the border polygon has a non-finite vertex");
  const CGAL::Orientation first =
      CGAL::orientation(polygon[m - 1], polygon[0], polygon[1]);
  std::size_t minima = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Point_2& a = polygon[(i + m - 1) % m];
    const Point_2& b = polygon[i];
    const Point_2& c = polygon[(i + 1) % m];
    const CGAL::Orientation o = CGAL::orientation(a, b, c);
    if (o == CGAL::COLLINEAR || o != first)
      throw_input_error(Error_kind::bad_parameter, caller, ": the border polygon is not strictly ",
                        "convex: its vertex ", i, " (", CGAL::to_double(b.x()), ", ",
                        CGAL::to_double(b.y()), ") is ",
                        o == CGAL::COLLINEAR ? "aligned with its neighbours" : "a reflex corner");
    // A convex polygon winds once: one local minimum in the lexicographic (y, x) order.
    if (CGAL::compare_yx(b, a) == CGAL::SMALLER && CGAL::compare_yx(b, c) == CGAL::SMALLER)
      ++minima;
  }
  if (minima != 1)
    throw_input_error(Error_kind::bad_parameter, caller, ": the border polygon turns ", minima,
                      " times around its interior; a convex polygon turns once");
  return first == CGAL::LEFT_TURN;
}

} // namespace parameterization
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_BORDER_H
