// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_RINGS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_RINGS_H

// Rings and the bands between them: the building block of every surface of revolution (disk,
// cone, cylinder, torus) and of the rounded edges of the genus-g surface.
//
// A ring is a closed polyline of soup vertices; neighbouring rings go round the same way and
// start at about the same place. Two neighbouring rings are joined by a band of triangles that
// advances along one ring or the other at each step, whatever their two vertex counts, so each
// ring may have as many vertices as its own length asks for and the triangles stay close to
// equilateral. Any sequence of advances gives an annulus: the topology never depends on the
// geometry, only the triangles' shapes do.

#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/triangle_soup.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace test_surfaces {

/// Height of an equilateral triangle of side 1: the spacing of circles that makes the bands
/// between them equilateral when their vertices are one unit apart.
constexpr double equilateral_height = 0.86602540378443864676;

/// Soup indices of a ring's vertices, in the ring's direction.
using Ring = std::vector<std::size_t>;

/// Triangulates the band between rings `a` and `b`, appending its triangles to `soup`. Each step
/// adds the triangle on the current edge (a_i, b_j) with the shorter of the two diagonals
/// (a_i+1, b_j) and (a_i, b_j+1) (the classic rule for joining two contours): whatever the
/// choices, the band is a valid annulus, so the choice only affects the shapes. The triangles
/// run along `b` in its direction and along `a` against it, so a band between rings `r0, r1`
/// followed by one between `r1, r2` is consistently oriented. A ring of one vertex is an apex
/// (pole): the band is then a fan around it.
inline void zip_rings(const Ring& a, const Ring& b, Triangle_soup& soup)
{
  const std::size_t na = a.size(), nb = b.size();
  const std::size_t steps_a = na == 1 ? 0 : na, steps_b = nb == 1 ? 0 : nb;
  auto point_a = [&](std::size_t i) -> const Vec3& { return soup.points[a[i % na]]; };
  auto point_b = [&](std::size_t j) -> const Vec3& { return soup.points[b[j % nb]]; };
  std::size_t i = 0, j = 0;
  while (i < steps_a || j < steps_b) {
    const bool advance_a =
        j == steps_b ||
        (i < steps_a && norm(point_a(i + 1) - point_b(j)) <= norm(point_a(i) - point_b(j + 1)));
    if (advance_a) {
      soup.add_triangle(a[i % na], b[j % nb], a[(i + 1) % na]);
      ++i;
    } else {
      soup.add_triangle(a[i % na], b[j % nb], b[(j + 1) % nb]);
      ++j;
    }
  }
}

/// Joins each ring to the next one; `closed`: the last one to the first one too.
inline void zip_ring_sequence(const std::vector<Ring>& rings, bool closed, Triangle_soup& soup)
{
  for (std::size_t k = 0; k + 1 < rings.size(); ++k)
    zip_rings(rings[k], rings[k + 1], soup);
  if (closed)
    zip_rings(rings.back(), rings.front(), soup);
}

/// A horizontal circle around the z axis: `count` vertices (1: a pole on the axis).
struct Circle
{
  double radius;
  double z;
  std::size_t count;
};

/// Vertices needed on a closed curve of `length` for edges of about `edge`; at least `minimum`.
inline std::size_t vertex_count(double length, double edge, std::size_t minimum = 3)
{
  return std::max<std::size_t>(minimum, static_cast<std::size_t>(std::lround(length / edge)));
}

/// Adds the circles as rings, vertex j of a circle of n vertices at angle 2π (j + offset) / n.
/// A circle with as many vertices as the previous one is shifted by half a step (offset 1/2)
/// against it, so that the band between them is made of isosceles triangles instead of
/// rectangles cut in two.
inline std::vector<Ring> add_circles(const std::vector<Circle>& circles, Triangle_soup& soup)
{
  std::vector<Ring> rings;
  double offset = 0;
  for (std::size_t k = 0; k < circles.size(); ++k) {
    const Circle& c = circles[k];
    offset = (k > 0 && c.count == circles[k - 1].count && offset == 0) ? 0.5 : 0.;
    Ring ring;
    for (std::size_t j = 0; j < c.count; ++j) {
      const double angle = 2 * pi * (j + offset) / c.count;
      const double radius = c.count == 1 ? 0. : c.radius;
      ring.push_back(soup.add_point({radius * std::cos(angle), radius * std::sin(angle), c.z}));
    }
    rings.push_back(ring);
  }
  return rings;
}

} // namespace test_surfaces
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_RINGS_H
