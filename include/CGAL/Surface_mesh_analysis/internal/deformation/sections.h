// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_SECTIONS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_SECTIONS_H

// The sections sigma_j of a patch and their barycenters b_j (thesis Section 5.1): sigma_j is the
// iso-contour {g = j / (n - 1)} of the patch's level function g (g = |phi - c| / R for a cone,
// g = t for a cylinder), extended linearly over the triangles. The contour is that of the
// simulation of simplicity (doc/pages/developer.md: Exactness): a vertex with g == alpha counts as above
// alpha, so a face is crossed exactly when min g < alpha <= max g, and no epsilon decides
// anything. b_j is the length-weighted barycenter of the contour's segments; the envelope radii
// of the thesis's self-intersection test (end of Section 5.1.2) are the smallest and largest
// distances from b_j to the contour.

#include <CGAL/Surface_mesh_analysis/internal/vector_3_helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace deformation {

using vector_3::Vec3;

/// The level of section j of n: j / (n - 1), always computed by this expression so that every
/// comparison with it sees the same double.
inline double section_level(std::size_t j, std::size_t n) { return double(j) / double(n - 1); }

/// The length-weighted barycenter of a set of segments, then their distance range from it.
struct Section
{
  double length = 0;
  Vec3 weighted{{0, 0, 0}};   // sum of length * midpoint
  Vec3 endpoint_sum{{0, 0, 0}}; // sum of the end points (for a contour of zero length)
  std::size_t segments = 0;
  Vec3 center{{0, 0, 0}};
  double min_radius = std::numeric_limits<double>::infinity();
  double max_radius = 0;
  bool found = false;           // the contour is not empty (center is its barycenter)

  void add(const Vec3& a, const Vec3& b)
  {
    CGAL_SMA_USE_VECTOR_3_HELPERS;
    const double l = norm(b - a);
    length += l;
    weighted = weighted + (0.5 * l) * (a + b);
    endpoint_sum = endpoint_sum + (a + b);
    ++segments;
  }
  void finish_center()
  {
    CGAL_SMA_USE_VECTOR_3_HELPERS;
    found = segments > 0;
    if (length > 0)
      center = (1 / length) * weighted;
    else if (segments > 0)
      center = (1 / double(2 * segments)) * endpoint_sum;
  }
  void add_radius(const Vec3& a, const Vec3& b)
  {
    CGAL_SMA_USE_VECTOR_3_HELPERS;
    max_radius = std::max({max_radius, norm(a - center), norm(b - center)});
    const Vec3 ab = b - a;
    const double ll = dot(ab, ab);
    const double s = ll > 0 ? std::clamp(dot(center - a, ab) / ll, 0.0, 1.0) : 0.0;
    min_radius = std::min(min_radius, norm(a + s * ab - center));
  }
  void finish_radii()
  {
    if (!found || !(min_radius <= max_radius))
      min_radius = max_radius = 0;
  }
};

/// The point where the level alpha crosses the edge from `lo` (g_lo < alpha) to `hi`
/// (g_hi >= alpha): computed from the ordered pair, so both faces of the edge get the same point.
inline Vec3 crossing_point(const Vec3& lo, double g_lo, const Vec3& hi, double g_hi, double alpha)
{
  CGAL_SMA_USE_VECTOR_3_HELPERS;
  const double t = (alpha - g_lo) / (g_hi - g_lo); // g_hi > g_lo here
  return lo + t * (hi - lo);
}

/// The segment of the contour {g = alpha} in the triangle (p, g), which is crossed
/// (min g < alpha <= max g): the two edges joining a vertex below to a vertex above.
inline std::array<Vec3, 2> face_segment(const std::array<Vec3, 3>& p, const std::array<double, 3>& g,
                                        double alpha)
{
  std::array<Vec3, 2> s;
  int k = 0;
  for (int i = 0; i < 3 && k < 2; ++i) {
    const int j = (i + 1) % 3;
    const bool ai = g[i] >= alpha, aj = g[j] >= alpha;
    if (ai == aj)
      continue;
    s[k++] = ai ? crossing_point(p[j], g[j], p[i], g[i], alpha) : crossing_point(p[i], g[i], p[j], g[j], alpha);
  }
  return s;
}

/// The range [first, last] of the inner sections 1 .. n - 2 whose level crosses a face with
/// values in [lo, hi] (lo < alpha <= hi); empty when first > last. The estimate by division is
/// corrected by exact comparisons with `section_level()`.
inline std::pair<std::size_t, std::size_t> crossed_sections(double lo, double hi, std::size_t n)
{
  if (n < 3)
    return {1, 0};
  const double m = double(n - 1);
  std::size_t first = std::size_t(std::clamp(std::floor(lo * m), 0.0, m));
  while (first > 1 && section_level(first - 1, n) > lo)
    --first;
  while (first < n - 1 && !(section_level(first, n) > lo))
    ++first;
  first = std::max<std::size_t>(first, 1);
  std::size_t last = std::size_t(std::clamp(std::floor(hi * m), 0.0, m));
  while (last + 1 < n - 1 && section_level(last + 1, n) <= hi)
    ++last;
  while (last > 0 && !(section_level(last, n) <= hi))
    --last;
  last = std::min(last, n - 2);
  return {first, last};
}

/// Visits every (inner section j, segment) of the triangles of `faces` (each three vertex
/// indices into `points` and `g`).
template <class Visitor>
void for_each_section_segment(const std::vector<std::array<std::size_t, 3>>& faces, const std::vector<Vec3>& points,
                              const std::vector<double>& g, std::size_t n, Visitor visit)
{
  for (const auto& f : faces) {
    const std::array<Vec3, 3> p{{points[f[0]], points[f[1]], points[f[2]]}};
    const std::array<double, 3> v{{g[f[0]], g[f[1]], g[f[2]]}};
    const auto [first, last] =
        crossed_sections(std::min({v[0], v[1], v[2]}), std::max({v[0], v[1], v[2]}), n);
    for (std::size_t j = first; j <= last && j < n; ++j) {
      const auto s = face_segment(p, v, section_level(j, n));
      visit(j, s[0], s[1]);
    }
  }
}

/// The inner sections 1 .. n - 2 of a patch (entries 0 and n - 1 are left empty for the caller).
inline std::vector<Section> inner_sections(const std::vector<std::array<std::size_t, 3>>& faces,
                                           const std::vector<Vec3>& points, const std::vector<double>& g,
                                           std::size_t n)
{
  std::vector<Section> sections(n);
  for_each_section_segment(faces, points, g, n,
                           [&](std::size_t j, const Vec3& a, const Vec3& b) { sections[j].add(a, b); });
  for (auto& s : sections)
    s.finish_center();
  for_each_section_segment(faces, points, g, n,
                           [&](std::size_t j, const Vec3& a, const Vec3& b) { sections[j].add_radius(a, b); });
  for (auto& s : sections)
    s.finish_radii();
  return sections;
}

/// A closed polyline (a boundary loop) as a section.
inline Section loop_section(const std::vector<Vec3>& loop)
{
  Section s;
  for (std::size_t i = 0; i < loop.size(); ++i)
    s.add(loop[i], loop[(i + 1) % loop.size()]);
  s.finish_center();
  for (std::size_t i = 0; i < loop.size(); ++i)
    s.add_radius(loop[i], loop[(i + 1) % loop.size()]);
  s.finish_radii();
  return s;
}

/// Sections whose contour is empty (a level no face crosses, as a circle smaller than the
/// triangle around the cone's centre) get the centre and radii interpolated linearly, by level,
/// between the nearest found sections; the two end sections are always found. Returns how many.
inline std::size_t interpolate_missing_sections(std::vector<Section>& sections)
{
  CGAL_SMA_USE_VECTOR_3_HELPERS;
  std::size_t missing = 0, before = 0;
  for (std::size_t j = 1; j < sections.size(); ++j) {
    if (!sections[j].found)
      continue;
    for (std::size_t k = before + 1; k < j; ++k) {
      const double w = double(k - before) / double(j - before);
      Section& s = sections[k];
      s.center = (1 - w) * sections[before].center + w * sections[j].center;
      s.min_radius = (1 - w) * sections[before].min_radius + w * sections[j].min_radius;
      s.max_radius = (1 - w) * sections[before].max_radius + w * sections[j].max_radius;
      ++missing;
    }
    before = j;
  }
  return missing;
}

} // namespace deformation
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_SECTIONS_H
