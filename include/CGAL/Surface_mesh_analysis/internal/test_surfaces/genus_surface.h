// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_GENUS_SURFACE_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_GENUS_SURFACE_H

// The closed surface of genus g as the boundary of a rounded plate with g round holes: the set of
// points at distance t from a planar domain D (a stadium with g round holes in a row). It is
// made of the top and bottom copies of D at z = ±t and of a half tube of radius t around each
// of the g + 1 boundary curves of D; it is tangent-continuous everywhere, and its topology is
// exact by construction: χ = 2 χ(D) + (g + 1) χ(annulus) = 2 (1 - g).
//
// D is meshed once by Delaunay refinement (planar_mesher.h) and used for the top and, mirrored,
// the bottom. Each half tube is a sequence of rings (rings.h): the offset curves of a boundary
// curve at the angles φ of the tube's cross-section, from the top copy of the curve (the
// boundary vertices of the planar mesh, inserted ones included) to the bottom copy. The rings
// follow the curve's arc-length parameter, so a ring's vertices are spaced evenly on the ring
// itself even where the curve bends.

#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/planar_mesher.h>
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

/// The shape of the plate (documented in `make_genus_surface()`).
struct Plate
{
  int genus;
  double thickness_radius = 0.3; ///< t: half the thickness, the radius of the rounded edges
  double hole_radius = 0.6;      ///< ρ: radius of the holes of D
  double rim_radius = 0.9;       ///< distance from the holes' centres line to the outer boundary of D
  double hole_spacing = 1.5;     ///< distance between neighbouring hole centres

  /// Edge length for `resolution`: about that many edges around a handle's cross-section.
  double edge(int resolution) const
  {
    return (2 * (rim_radius - hole_radius) + 2 * pi * thickness_radius) / resolution;
  }
  double row_length() const { return (genus - 1) * hole_spacing; }
  double area_of_domain() const
  {
    return pi * rim_radius * rim_radius + 2 * rim_radius * row_length() - genus * pi * hole_radius * hole_radius;
  }
  double outer_length() const { return 2 * pi * rim_radius + 2 * row_length(); }
  /// Area of the surface: two copies of D, and the half tubes by Pappus' theorem: a half tube
  /// of radius t around a curve of length L and total turning θ has area π t L + 2 t² θ.
  double surface_area() const
  {
    const double t = thickness_radius;
    return 2 * area_of_domain() + pi * t * (outer_length() + genus * 2 * pi * hole_radius) +
           2 * t * t * (2 * pi - genus * 2 * pi);
  }
};

/// A piece of a plane curve: a segment (curvature 0) or a circular arc, from `start` with
/// tangent direction `heading`.
struct Curve_piece
{
  Vec2 start;
  double heading;
  double length;
  double curvature; ///< positive when turning left

  Vec2 point(double s) const
  {
    if (curvature == 0)
      return {start[0] + s * std::cos(heading), start[1] + s * std::sin(heading)};
    const double h = heading + curvature * s;
    return {start[0] + (std::sin(h) - std::sin(heading)) / curvature,
            start[1] - (std::cos(h) - std::cos(heading)) / curvature};
  }
  /// Unit normal to the right of the direction of travel.
  Vec2 right_normal(double s) const
  {
    const double h = heading + curvature * s;
    return {std::sin(h), -std::cos(h)};
  }
};

/// A closed curve made of pieces, travelled with the domain on its left.
using Closed_curve = std::vector<Curve_piece>;

/// The outer boundary of D, counterclockwise from (0, -rim): the points at distance `rim` from
/// the segment from (0, 0) to (row, 0).
inline Closed_curve stadium(double row, double rim)
{
  Closed_curve c;
  if (row > 0)
    c.push_back({{0, -rim}, 0, row, 0});
  c.push_back({{row, -rim}, 0, pi * rim, 1 / rim});
  if (row > 0)
    c.push_back({{row, rim}, pi, row, 0});
  c.push_back({{0, rim}, pi, pi * rim, 1 / rim});
  return c;
}

/// The boundary of a hole of D, clockwise from its rightmost point.
inline Closed_curve hole_boundary(const Vec2& centre, double radius)
{
  return {{{centre[0] + radius, centre[1]}, -pi / 2, 2 * pi * radius, -1 / radius}};
}

/// The curve pushed by `offset` to its right, sampled with points evenly spaced, about `edge`
/// apart, on the pushed curve, from the image of the curve's start. An arc of curvature κ pushed
/// by δ is (1 + κ δ) times longer.
inline Planar_loop sample_offset_curve(const Closed_curve& c, double offset, double edge)
{
  double pushed_length = 0;
  for (const Curve_piece& p : c)
    pushed_length += p.length * (1 + p.curvature * offset);
  const std::size_t count = vertex_count(pushed_length, edge, 8);
  Planar_loop loop;
  std::size_t piece = 0;
  double pushed_start = 0; // arc length of the pushed curve at the piece's start
  for (std::size_t j = 0; j < count; ++j) {
    const double target = pushed_length * j / count;
    while (piece + 1 < c.size() && target >= pushed_start + c[piece].length * (1 + c[piece].curvature * offset)) {
      pushed_start += c[piece].length * (1 + c[piece].curvature * offset);
      ++piece;
    }
    const Curve_piece& p = c[piece];
    const double s = (target - pushed_start) / (1 + p.curvature * offset);
    const Vec2 x = p.point(s), n = p.right_normal(s);
    loop.push_back({x[0] + offset * n[0], x[1] + offset * n[1]});
  }
  return loop;
}

/// Adds the points of `loop` at height z to the soup, as a ring.
inline Ring add_loop_at_height(const Planar_loop& loop, double z, Triangle_soup& soup)
{
  Ring ring;
  for (const Vec2& x : loop)
    ring.push_back(soup.add_point({x[0], x[1], z}));
  return ring;
}

inline Ring shifted(Ring ring, std::size_t by)
{
  for (std::size_t& v : ring)
    v += by;
  return ring;
}

inline Triangle_soup genus_surface_soup(const Plate& plate, int resolution)
{
  const double edge = plate.edge(resolution), t = plate.thickness_radius;
  std::vector<Closed_curve> curves{stadium(plate.row_length(), plate.rim_radius)};
  Planar_domain domain;
  for (int i = 0; i < plate.genus; ++i) {
    const Vec2 centre{i * plate.hole_spacing, 0};
    curves.push_back(hole_boundary(centre, plate.hole_radius));
    domain.hole_seeds.push_back(centre);
  }
  for (const Closed_curve& c : curves)
    domain.loops.push_back(sample_offset_curve(c, 0, edge));
  const auto map = [t](double x, double y) { return Vec3{x, y, t}; };
  const Planar_mesh top = mesh_planar_domain(domain, map, edge);

  Triangle_soup soup;
  for (const Vec2& x : top.points)
    soup.add_point({x[0], x[1], t});
  const std::size_t bottom = soup.points.size();
  for (const Vec2& x : top.points)
    soup.add_point({x[0], x[1], -t});
  for (const auto& f : top.triangles) {
    soup.add_triangle(f[0], f[1], f[2]);
    soup.add_triangle(bottom + f[0], bottom + f[2], bottom + f[1]); // mirrored: reversed
  }
  // The half tubes, each from its curve's top copy down to its bottom copy.
  const int bands = std::max(2, static_cast<int>(std::lround(pi * t / (equilateral_height * edge))));
  for (std::size_t l = 0; l < curves.size(); ++l) {
    std::vector<Ring> rings{top.loops[l]};
    for (int j = 1; j < bands; ++j) {
      const double phi = pi / 2 - pi * j / bands;
      rings.push_back(add_loop_at_height(sample_offset_curve(curves[l], t * std::cos(phi), edge),
                                         t * std::sin(phi), soup));
    }
    rings.push_back(shifted(top.loops[l], bottom));
    zip_ring_sequence(rings, false, soup);
  }
  return soup;
}

} // namespace test_surfaces
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_GENUS_SURFACE_H
