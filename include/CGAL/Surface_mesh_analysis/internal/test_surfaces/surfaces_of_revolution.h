// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_SURFACES_OF_REVOLUTION_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_SURFACES_OF_REVOLUTION_H

// Cone (and the disk, a cone of half-apex angle π/2), cylinder and torus as sequences of
// horizontal circles joined by bands (rings.h). Each circle gets as many vertices as its length
// asks for, the circles are spaced so that the band triangles are about equilateral.

#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/rings.h>
#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/triangle_soup.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace test_surfaces {

/// A cone of apex (0, 0, slant cos α) and rim the circle of radius slant sin α in the plane
/// z = 0, with `rings` circles at slant distances slant k / rings from the apex, circle k with
/// max(3, round(6 k sin α)) vertices (for the disk, the 6k vertices of the hexagonal rings).
///
/// The vertices of the first circle lie on a slightly wider cone (half-angle α1 ≥ α) chosen so
/// that the angles of the apex fan add up to exactly 2π sin α, the total angle at the apex of
/// the smooth cone: the mesh is then intrinsically a cone of the right angle near its apex,
/// instead of a pyramid whose angle is too small by O(1/n²) for n fan triangles. Every other
/// vertex is on the cone. `sin_a` and `cos_a` are passed separately so that the disk is exactly
/// planar.
inline Triangle_soup cone_soup(double sin_a, double cos_a, double slant, int rings)
{
  const double edge = pi / 3 * slant / rings;
  std::vector<Circle> circles{{0., slant * cos_a, 1}};
  for (int k = 1; k <= rings; ++k) {
    const double s = slant * k / rings;
    const std::size_t count = vertex_count(2 * pi * s * sin_a, edge);
    if (k == 1) {
      // Each fan triangle's apex angle γ has sin(γ/2) = sin α1 sin(π/count); we want
      // count γ = 2π sin α.
      const double sin_a1 = std::min(1., std::sin(pi * sin_a / count) / std::sin(pi / count));
      const double cos_a1 = std::sqrt(1 - sin_a1 * sin_a1);
      circles.push_back({s * sin_a1, slant * cos_a - s * cos_a1, count});
    } else {
      circles.push_back({s * sin_a, (slant - s) * cos_a, count});
    }
  }
  Triangle_soup soup;
  zip_ring_sequence(add_circles(circles, soup), false, soup);
  return soup;
}

/// The open tube of radius `radius` around the z axis between z = 0 and z = height, with
/// `around` vertices per circle and circles spaced so that the triangles are about equilateral:
/// the number of bands is the ratio of the height to the equilateral spacing, rounded, so the
/// spacing is at most 3/2 and at least 3/4 of it once the height exceeds one edge.
inline Triangle_soup cylinder_soup(double radius, double height, int around)
{
  const double edge = 2 * radius * std::sin(pi / around); // the side of the circles' polygons
  const int bands = std::max(1, static_cast<int>(std::lround(height / (equilateral_height * edge))));
  std::vector<Circle> circles;
  // From the top down, so that the normals point away from the axis.
  for (int k = bands; k >= 0; --k)
    circles.push_back({radius, height * k / bands, static_cast<std::size_t>(around)});
  Triangle_soup soup;
  zip_ring_sequence(add_circles(circles, soup), false, soup);
  return soup;
}

/// The torus of revolution around the z axis, tube centred on the circle of radius R in the
/// plane z = 0, tube radius r: `around_tube` circles of latitude (angle v around the tube),
/// circle v with about 2π (R + r cos v) / e vertices for e the spacing of the circles divided
/// by the equilateral height.
inline Triangle_soup torus_soup(double R, double r, int around_tube)
{
  const double spacing = 2 * pi * r / around_tube;
  const double edge = spacing / equilateral_height;
  std::vector<Circle> circles;
  // v decreasing, so that the normals point out of the solid torus.
  for (int k = 0; k < around_tube; ++k) {
    const double v = -2 * pi * k / around_tube;
    const double radius = R + r * std::cos(v);
    circles.push_back({radius, r * std::sin(v), vertex_count(2 * pi * radius, edge)});
  }
  Triangle_soup soup;
  zip_ring_sequence(add_circles(circles, soup), true, soup);
  return soup;
}

} // namespace test_surfaces
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_SURFACES_OF_REVOLUTION_H
