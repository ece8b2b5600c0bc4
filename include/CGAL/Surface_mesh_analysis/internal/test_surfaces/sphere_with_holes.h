// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_SPHERE_WITH_HOLES_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_SPHERE_WITH_HOLES_H

// The unit sphere minus k round caps. The caps' centres are spread by repulsion, the first one
// at the north pole. Stereographic projection from the north pole maps the sphere minus the
// first cap onto a disk, and the other caps onto disks inside it (it maps circles to circles),
// so the surface is the image of a planar disk with k - 1 round holes, which we mesh with the
// sizes and angles of the triangles measured on the sphere (planar_mesher.h). Stereographic
// projection is conformal, so planar quality and surface quality agree for small triangles.

#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/planar_mesher.h>
#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/triangle_soup.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace test_surfaces {

/// `count` unit vectors spread over the sphere: a Fibonacci spiral relaxed by a fixed number of
/// steps of Coulomb repulsion (deterministic; 2 points end antipodal, 3 on a great circle, 4 on a
/// tetrahedron, ...), then rotated to put the first one at the north pole (0, 0, 1).
inline std::vector<Vec3> spread_unit_vectors(int count)
{
  const double golden_angle = pi * (3 - std::sqrt(5.));
  std::vector<Vec3> p;
  for (int i = 0; i < count; ++i) {
    const double z = 1 - (2 * i + 1.) / count, rho = std::sqrt(1 - z * z);
    p.push_back({rho * std::cos(golden_angle * i), rho * std::sin(golden_angle * i), z});
  }
  const double spacing = std::sqrt(4 * pi / count);
  const int steps = 400;
  for (int step = 0; step < steps && count > 1; ++step) {
    std::vector<Vec3> force(count, Vec3{0, 0, 0});
    double largest = 0;
    for (int i = 0; i < count; ++i) {
      for (int j = 0; j < count; ++j)
        if (j != i) {
          const Vec3 d = p[i] - p[j];
          const double l = norm(d);
          force[i] = force[i] + (1 / (l * l * l)) * d;
        }
      force[i] = force[i] - dot(force[i], p[i]) * p[i]; // tangential part
      largest = std::max(largest, norm(force[i]));
    }
    if (largest == 0) // in equilibrium already
      break;
    // The largest move shrinks from a fifth of the spacing to nothing: it settles.
    const double move = 0.2 * spacing * (1 - double(step) / steps) / largest;
    for (int i = 0; i < count; ++i)
      p[i] = normalized(p[i] + move * force[i]);
  }
  const Vec3 e3 = p[0];
  const Vec3 e1 = normalized(std::abs(e3[0]) < 0.9 ? cross(e3, Vec3{1, 0, 0}) : cross(e3, Vec3{0, 1, 0}));
  const Vec3 e2 = cross(e3, e1);
  for (Vec3& q : p)
    q = {dot(q, e1), dot(q, e2), dot(q, e3)};
  p[0] = {0, 0, 1};
  return p;
}

inline double smallest_angle_between(const std::vector<Vec3>& directions)
{
  double smallest = pi;
  for (std::size_t i = 0; i < directions.size(); ++i)
    for (std::size_t j = i + 1; j < directions.size(); ++j)
      smallest = std::min(smallest, std::acos(std::clamp(dot(directions[i], directions[j]), -1., 1.)));
  return smallest;
}

/// Where the k caps are and how big: angular radius min(π/4, 0.3 × the smallest angle between
/// two centres), so that two holes are at least 0.4 of their centres' distance apart.
struct Cap_layout
{
  std::vector<Vec3> centres;
  double angular_radius;
};

inline Cap_layout cap_layout(int holes)
{
  Cap_layout layout{spread_unit_vectors(holes), pi / 4};
  if (holes > 1)
    layout.angular_radius = std::min(pi / 4, 0.3 * smallest_angle_between(layout.centres));
  return layout;
}

/// Edge length on the unit sphere for `resolution` (that of `icosphere_soup(resolution, 1)`).
inline double sphere_edge(int resolution) { return pi / (3 * resolution); }

inline Vec2 stereographic(const Vec3& p) { return {p[0] / (1 - p[2]), p[1] / (1 - p[2])}; }

inline Vec3 inverse_stereographic(const Vec2& x)
{
  const double r2 = x[0] * x[0] + x[1] * x[1], d = 1 + r2;
  return {2 * x[0] / d, 2 * x[1] / d, (r2 - 1) / d};
}

/// The image under stereographic projection of the boundary of the cap of centre `c` (not the
/// north pole) and angular radius `beta`, sampled uniformly on the sphere.
inline Planar_loop projected_cap_boundary(const Vec3& c, double beta, std::size_t count)
{
  const Vec3 e1 = normalized(std::abs(c[2]) < 0.9 ? cross(c, Vec3{0, 0, 1}) : cross(c, Vec3{1, 0, 0}));
  const Vec3 e2 = cross(c, e1);
  Planar_loop loop;
  for (std::size_t j = 0; j < count; ++j) {
    const double psi = 2 * pi * j / count;
    loop.push_back(stereographic(std::cos(beta) * c + (std::sin(beta) * std::cos(psi)) * e1 +
                                        (std::sin(beta) * std::sin(psi)) * e2));
  }
  return loop;
}

inline Triangle_soup sphere_with_holes_soup(const Cap_layout& layout, int resolution, double radius)
{
  const double edge = sphere_edge(resolution);
  const double beta = layout.angular_radius;
  const std::size_t rim = vertex_count(2 * pi * std::sin(beta), edge);
  Planar_domain domain;
  // The first cap is centred on the projection pole: its boundary maps to the circle of radius
  // cot(β/2) centred at the origin.
  domain.loops.push_back(circle_loop({0, 0}, std::sin(beta) / (1 - std::cos(beta)), rim));
  for (std::size_t i = 1; i < layout.centres.size(); ++i) {
    domain.loops.push_back(projected_cap_boundary(layout.centres[i], beta, rim));
    domain.hole_seeds.push_back(stereographic(layout.centres[i]));
  }
  const auto map = [](double x, double y) { return inverse_stereographic({x, y}); };
  const Planar_mesh planar = mesh_planar_domain(domain, map, edge);

  Triangle_soup soup;
  for (const Vec2& x : planar.points)
    soup.add_point(radius * inverse_stereographic(x));
  // The projection reverses orientation (the plane's upward normal becomes the inward normal).
  for (const auto& t : planar.triangles)
    soup.add_triangle(t[0], t[2], t[1]);
  return soup;
}

} // namespace test_surfaces
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_SPHERE_WITH_HOLES_H
