// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_BODY_WITH_TUBES_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_BODY_WITH_TUBES_H

// A unit sphere (the body) with round holes of chosen sizes, each continued by a tube: arms that
// end in a rounded tip, or a handle joining two holes (the known answers of Plumber, thesis
// Section 2.8). The body is meshed as the sphere with holes of sphere_with_holes.h (the first
// hole at the north pole, stereographic projection, planar Delaunay refinement), with hole j of
// angular radius asin(r_j) so that its rim is the circle of radius r_j on which the tube starts;
// the tubes are rings zipped to the holes' refined rims (rings.h): the topology is exact by
// construction, whatever the geometry.

#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/rings.h>
#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/sphere_with_holes.h>
#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/triangle_soup.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace test_surfaces {

/// A cross-section of a tube: the circle of centre `centre` and radius `radius` in the plane of
/// the unit vectors u, v (u × v is the tube's direction); radius 0 is the tip (one vertex).
struct Section
{
  Vec3 centre, u, v;
  double radius;
};

/// The unit sphere minus the caps of centres `centres` (the first one the north pole) and
/// angular radii `betas`, outward normals; `rims[j]`: the refined rim of hole j, counterclockwise
/// about its centre. A template so that nothing of the mesher is instantiated unless used (the
/// header comes with test_surfaces.h into every test).
template <class = void>
Triangle_soup holed_sphere_soup(const std::vector<Vec3>& centres, const std::vector<double>& betas,
                                       double edge, std::vector<Ring>& rims)
{
  Planar_domain domain;
  domain.loops.push_back(
      circle_loop({0, 0}, std::sin(betas[0]) / (1 - std::cos(betas[0])), vertex_count(2 * pi * std::sin(betas[0]), edge, 8)));
  for (std::size_t i = 1; i < centres.size(); ++i) {
    domain.loops.push_back(projected_cap_boundary(centres[i], betas[i], vertex_count(2 * pi * std::sin(betas[i]), edge, 8)));
    domain.hole_seeds.push_back(stereographic(centres[i]));
  }
  const auto map = [](double x, double y) { return inverse_stereographic({x, y}); };
  const Planar_mesh planar = mesh_planar_domain(domain, map, edge);
  Triangle_soup soup;
  for (const Vec2& x : planar.points)
    soup.add_point(inverse_stereographic(x));
  for (const auto& t : planar.triangles)
    soup.add_triangle(t[0], t[2], t[1]);
  rims = planar.loops;
  return soup;
}

/// The ring of `section`, `count` vertices from the angle `phase` (+ half a step if `shifted`).
inline Ring section_ring(const Section& s, std::size_t count, double phase, bool shifted, Triangle_soup& soup)
{
  Ring ring;
  if (s.radius == 0 || count == 1) {
    ring.push_back(soup.add_point(s.centre));
    return ring;
  }
  for (std::size_t j = 0; j < count; ++j) {
    const double a = phase + 2 * pi * (j + (shifted ? 0.5 : 0.)) / count;
    ring.push_back(soup.add_point(s.centre + (s.radius * std::cos(a)) * s.u + (s.radius * std::sin(a)) * s.v));
  }
  return ring;
}

/// `ring` turned so that it starts at its vertex nearest to `p`.
inline Ring starting_near(const Ring& ring, const Vec3& p, const Triangle_soup& soup)
{
  std::size_t best = 0;
  for (std::size_t i = 1; i < ring.size(); ++i)
    if (norm(soup.points[ring[i]] - p) < norm(soup.points[ring[best]] - p))
      best = i;
  Ring out(ring.begin() + long(best), ring.end());
  out.insert(out.end(), ring.begin(), ring.begin() + long(best));
  return out;
}

/// Zips the tube of `sections` (in the tube's direction) to `start` (a rim counterclockwise about
/// the direction), ending at `end` (a rim, clockwise about the direction at the end) or, when
/// `end` is null, at the last section's tip.
inline void attach_tube(const Ring& start, const std::vector<Section>& sections, const Ring* end, double edge,
                        Triangle_soup& soup)
{
  const Section& s0 = sections.front();
  const Vec3 d = soup.points[start.front()] - s0.centre;
  const double phase = std::atan2(dot(d, s0.v), dot(d, s0.u));
  std::vector<Ring> rings{start};
  std::size_t previous_count = 0;
  bool shifted = false;
  for (const Section& s : sections) {
    const std::size_t count = s.radius == 0 ? 1 : vertex_count(2 * pi * s.radius, edge);
    shifted = (count == previous_count) && !shifted;
    rings.push_back(section_ring(s, count, phase, shifted, soup));
    previous_count = count;
  }
  if (end) {
    Ring reversed(end->rbegin(), end->rend());
    rings.push_back(starting_near(reversed, soup.points[rings.back().front()], soup));
  }
  // Outward normals: each band is zipped from the ring further along the tube.
  for (std::size_t k = 0; k + 1 < rings.size(); ++k)
    zip_rings(rings[k + 1], rings[k], soup);
}

/// An orthonormal pair (u, v) with u × v = d (d a unit vector).
inline void frame_of(const Vec3& d, Vec3& u, Vec3& v)
{
  u = normalized(std::abs(d[2]) < 0.9 ? cross(d, Vec3{0, 0, 1}) : cross(d, Vec3{1, 0, 0}));
  v = cross(d, u);
}

/// The sections of a straight arm along d from the rim at distance `base` from the origin:
/// radius r over the first (1 − f) of `length`, then (over a transition of length r) `end_radius`
/// up to `length`, then a hemispherical tip of radius `end_radius`.
inline std::vector<Section> arm_sections(const Vec3& d, double base, double r, double length, double end_radius,
                                         double end_fraction, double edge)
{
  Vec3 u, v;
  frame_of(d, u, v);
  std::vector<Section> out;
  const double spacing = equilateral_height * edge;
  const double change = length * (1 - end_fraction);
  auto radius_at = [&](double t) {
    if (t <= change)
      return r;
    if (t >= change + r)
      return end_radius;
    return r + (end_radius - r) * (t - change) / r;
  };
  const std::size_t m = std::max<std::size_t>(1, std::size_t(std::lround(length / spacing)));
  for (std::size_t i = 1; i <= m; ++i) {
    const double t = length * double(i) / double(m);
    out.push_back({(base + t) * d, u, v, radius_at(t)});
  }
  const std::size_t q = std::max<std::size_t>(2, std::size_t(std::lround(0.5 * pi * end_radius / spacing)));
  for (std::size_t i = 1; i <= q; ++i) {
    const double phi = 0.5 * pi * double(i) / double(q);
    out.push_back({(base + length + end_radius * std::sin(phi)) * d, u, v, i == q ? 0. : end_radius * std::cos(phi)});
  }
  return out;
}

inline void check_arms(const char* caller, const std::vector<double>& radii, double length, double end_factor,
                       int resolution)
{
  check_resolution(caller, resolution, 4);
  if (radii.empty() || radii.size() > 12)
    throw_input_error(Error_kind::bad_parameter, caller, ": ", radii.size(), " arms given; 1 to 12 are supported");
  for (double r : radii)
    if (!std::isfinite(r) || !(r > 0) || !(r <= 0.5))
      throw_input_error(Error_kind::bad_parameter, caller, ": an arm radius is ", shown(r),
                        "; it must be in (0, 0.5] (the body has radius 1)");
  check_positive(caller, "arm_length", length);
  if (!std::isfinite(end_factor) || !(end_factor > 0) || !(end_factor * *std::max_element(radii.begin(), radii.end()) <= 0.75))
    throw_input_error(Error_kind::bad_parameter, caller, ": end_radius_factor is ", shown(end_factor),
                      "; it must be positive, with end radii at most 0.75");
}

inline Triangle_soup body_with_arms_soup(const std::vector<double>& radii, double length, int resolution,
                                         double end_factor)
{
  const char* caller = "make_body_with_arms";
  check_arms(caller, radii, length, end_factor, resolution);
  const std::vector<Vec3> centres = spread_unit_vectors(int(radii.size()));
  std::vector<double> betas;
  for (double r : radii)
    betas.push_back(std::asin(r));
  for (std::size_t i = 0; i < centres.size(); ++i)
    for (std::size_t j = i + 1; j < centres.size(); ++j)
      if (!(betas[i] + betas[j] < 0.8 * std::acos(std::clamp(dot(centres[i], centres[j]), -1., 1.))))
        throw_input_error(Error_kind::bad_parameter, caller, ": arms ", i, " and ", j,
                          " are too thick for their number: their holes in the body would meet");
  const double edge = sphere_edge(resolution);
  check_face_budget(caller, resolution, 40. * resolution * resolution * (1 + double(radii.size()) * length));
  std::vector<Ring> rims;
  Triangle_soup soup = holed_sphere_soup(centres, betas, edge, rims);
  for (std::size_t j = 0; j < radii.size(); ++j)
    attach_tube(rims[j],
                arm_sections(centres[j], std::cos(betas[j]), radii[j], length, end_factor * radii[j], 0.4, edge),
                nullptr, edge, soup);
  return soup;
}

/// The pot: the body with two holes of radius r whose centres are 2α = 90° apart, joined by a
/// handle of radius r whose axis is the circular arc leaving each hole along its normal.
inline Triangle_soup pot_soup(int resolution, double r)
{
  const char* caller = "make_pot";
  check_resolution(caller, resolution, 4);
  if (!std::isfinite(r) || !(r > 0) || !(r <= 0.3))
    throw_input_error(Error_kind::bad_parameter, caller, ": handle_radius is ", shown(r), "; it must be in (0, 0.3]");
  const double alpha = pi / 4, beta = std::asin(r), s = std::cos(beta);
  const Vec3 da{0, 0, 1}, db{std::sin(2 * alpha), 0, std::cos(2 * alpha)};
  const double edge = sphere_edge(resolution);
  std::vector<Ring> rims;
  Triangle_soup soup = holed_sphere_soup({da, db}, {beta, beta}, edge, rims);
  // The axis: the arc of centre O, radius t, tangent to da at s da and to db at s db.
  const Vec3 m{std::sin(alpha), 0, std::cos(alpha)};
  const Vec3 O = (s / std::cos(alpha)) * m;
  const double t = s * std::tan(alpha);
  const Vec3 a0 = (1 / t) * (s * da - O);
  const Vec3 n = cross(da, a0);
  const Vec3 pb = s * db - O;
  double total = std::atan2(dot(pb, da), dot(pb, a0));
  if (total <= 0)
    total += 2 * pi;
  const std::size_t count = std::max<std::size_t>(2, std::size_t(std::lround(t * total / (equilateral_height * edge))));
  std::vector<Section> sections;
  for (std::size_t i = 1; i < count; ++i) {
    const double phi = total * double(i) / double(count);
    const Vec3 u = std::cos(phi) * a0 + std::sin(phi) * da;
    sections.push_back({O + t * u, u, n, r});
  }
  attach_tube(rims[0], sections, &rims[1], edge, soup);
  return soup;
}

} // namespace test_surfaces
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_BODY_WITH_TUBES_H
