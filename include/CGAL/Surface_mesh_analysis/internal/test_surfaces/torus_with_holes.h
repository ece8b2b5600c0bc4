// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_TORUS_WITH_HOLES_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_TORUS_WITH_HOLES_H

// The torus of revolution with k round holes centred on its outer equator at u = 2πj/k.
//
// In the coordinates (u, w), u the angle around the axis and w = ∫ r / (R + r cos v) dv for v
// the angle around the tube, the torus metric is (R + r cos v)² (du² + dw²): the map is
// conformal from the flat torus [0, 2π) × [-W/2, W/2), W = 2πr / sqrt(R² - r²). The surface with
// its holes is symmetric under the reflections u -> 2πj/k ± (u - 2πj/k), u -> π(2j+1)/k ± ...,
// and w -> -w, w -> W - w, so it is 4k copies of one quarter cell
//     Q = [0, π/k] × [0, W/2] minus the quarter disk of radius ρ around (0, 0).
// We mesh Q once (planar Delaunay refinement with sizes and angles measured on the torus,
// planar_mesher.h), and unfold it by the reflections. The copies agree on their common sides
// by construction, vertices on a mirror line are shared, and no tolerance is involved: a vertex
// is on a mirror line when its coordinate equals the line's exactly (the refinement inserts
// midpoints of constrained segments, which keep the coordinate the segment's ends share).

#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/planar_mesher.h>
#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/triangle_soup.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace test_surfaces {

/// The conformal coordinates (u, w) of the torus of radii R > r > 0.
struct Conformal_torus
{
  double R, r;

  double root() const { return std::sqrt(R * R - r * r); }
  /// W: w runs over [-W/2, W/2] as v runs over [-π, π].
  double period() const { return 2 * pi * r / root(); }
  double v_of_w(double w) const
  {
    return 2 * std::atan(std::sqrt((R + r) / (R - r)) * std::tan(w * root() / (2 * r)));
  }
  double w_of_v(double v) const
  {
    return 2 * r / root() * std::atan(std::sqrt((R - r) / (R + r)) * std::tan(v / 2));
  }
  Vec3 point(double u, double w) const
  {
    const double v = v_of_w(w), rho = R + r * std::cos(v);
    return {rho * std::cos(u), rho * std::sin(u), r * std::sin(v)};
  }
};

/// The quarter cell and the hole it holds a quarter of.
struct Torus_cell
{
  Conformal_torus torus;
  int holes;
  double u_max() const { return pi / holes; }
  double w_max() const { return torus.period() / 2; }
  /// Radius of the holes in (u, w): 0.3 of the half-cell, so that holes are 0.4 of a cell
  /// apart and stay away from the inner equator; a circle in (u, w) is round on the torus up
  /// to the variation of the conformal factor across it, which is of second order at v = 0.
  double hole_radius() const { return 0.3 * std::min(u_max(), w_max()); }
  /// Length on the torus of a hole's boundary (to first order).
  double hole_perimeter() const { return 2 * pi * hole_radius() * (torus.R + torus.r); }
};

/// The boundary of Q, counterclockwise from (ρ, 0), sampled for edges of about `edge` on the
/// torus; the points on the sides of Q have exactly the side's coordinate.
inline Planar_loop quarter_cell_boundary(const Torus_cell& cell, double edge)
{
  const Conformal_torus& t = cell.torus;
  const double u_max = cell.u_max(), w_max = cell.w_max(), rho = cell.hole_radius();
  Planar_loop loop;
  auto add = [&loop](double u, double w) { loop.push_back({u, w}); };
  // Along w = 0 (the outer equator), then u = u_max, then w = w_max (the inner equator), then
  // u = 0, the meridians sampled uniformly in v (that is, by arc length on the torus).
  const std::size_t n1 = vertex_count((u_max - rho) * (t.R + t.r), edge, 1);
  for (std::size_t j = 0; j < n1; ++j)
    add(rho + (u_max - rho) * j / n1, 0);
  const std::size_t n2 = vertex_count(pi * t.r, edge, 1);
  for (std::size_t j = 0; j < n2; ++j)
    add(u_max, j == 0 ? 0. : t.w_of_v(pi * j / n2));
  const std::size_t n3 = vertex_count(u_max * (t.R - t.r), edge, 1);
  for (std::size_t j = 0; j < n3; ++j)
    add(j == 0 ? u_max : u_max * (1 - double(j) / n3), w_max);
  const double v_rho = t.v_of_w(rho);
  const std::size_t n4 = vertex_count((pi - v_rho) * t.r, edge, 1);
  for (std::size_t j = 0; j < n4; ++j)
    add(0, j == 0 ? w_max : t.w_of_v(pi - (pi - v_rho) * j / n4));
  // The quarter of the hole's boundary, clockwise around (0, 0) from (0, ρ).
  const std::size_t n5 = vertex_count(rho * pi / 2 * (t.R + t.r), edge, 2);
  for (std::size_t j = 0; j < n5; ++j) {
    const double a = pi / 2 * (1 - double(j) / n5);
    if (j == 0)
      add(0, rho);
    else
      add(rho * std::cos(a), rho * std::sin(a));
  }
  return loop;
}

/// Builds the 4k images of the quarter-cell mesh `q`. Image (a, b), a in [0, 2k), b in {0, 1}:
/// u -> aπ/k + u for even a, (a+1)π/k - u for odd a; w -> w for b = 0, -w for b = 1.
class Quarter_cell_unfolding
{
public:
  Quarter_cell_unfolding(const Torus_cell& cell, const Planar_mesh& q, Triangle_soup& soup)
    : cell_(cell), q_(q), soup_(soup), sectors_(2 * cell.holes),
      ids_(q.points.size() * sectors_ * 2, std::numeric_limits<std::size_t>::max())
  {}

  void unfold()
  {
    for (int a = 0; a < sectors_; ++a)
      for (int b = 0; b < 2; ++b) {
        const bool reflected = (a % 2 == 1) != (b == 1); // an odd number of reflections
        for (const auto& t : q_.triangles) {
          const std::size_t i = vertex(t[0], a, b), j = vertex(t[1], a, b), k = vertex(t[2], a, b);
          if (reflected)
            soup_.add_triangle(i, k, j);
          else
            soup_.add_triangle(i, j, k);
        }
      }
  }

private:
  /// The soup vertex of image (a, b) of quarter-cell vertex `i`, shared with the neighbouring
  /// image across a mirror line the vertex lies on.
  std::size_t vertex(std::size_t i, int a, int b)
  {
    const Vec2& x = q_.points[i];
    const bool boundary = q_.on_boundary[i];
    if (boundary && x[0] == 0 && a % 2 == 1)
      a = (a + 1) % sectors_; // on u = aπ/k, shared with the even image that starts there
    if (boundary && x[0] == cell_.u_max() && a % 2 == 1)
      a = a - 1;              // on u = aπ/k, shared with the even image that ends there
    if (boundary && (x[1] == 0 || x[1] == cell_.w_max()))
      b = 0;                  // on w = 0 or w = ±W/2
    std::size_t& id = ids_[(i * sectors_ + a) * 2 + b];
    if (id == std::numeric_limits<std::size_t>::max()) {
      const double u = a % 2 == 0 ? a * cell_.u_max() + x[0] : (a + 1) * cell_.u_max() - x[0];
      const double w = b == 0 ? x[1] : -x[1];
      id = soup_.add_point(cell_.torus.point(u, w));
    }
    return id;
  }

  const Torus_cell& cell_;
  const Planar_mesh& q_;
  Triangle_soup& soup_;
  int sectors_;
  std::vector<std::size_t> ids_;
};

/// Edge length of `make_torus(tm, resolution, R, r)`: the spacing of its circles of latitude.
inline double torus_edge(double r, int resolution) { return 2 * pi * r / resolution; }

inline Triangle_soup torus_with_holes_soup(const Torus_cell& cell, int resolution)
{
  const double edge = torus_edge(cell.torus.r, resolution);
  Planar_domain domain;
  domain.loops.push_back(quarter_cell_boundary(cell, edge));
  const Conformal_torus& t = cell.torus;
  const auto map = [&t](double u, double w) { return t.point(u, w); };
  const Planar_mesh q = mesh_planar_domain(domain, map, edge);
  Triangle_soup soup;
  Quarter_cell_unfolding(cell, q, soup).unfold();
  return soup;
}

} // namespace test_surfaces
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_TORUS_WITH_HOLES_H
