// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_COLOR_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_COLOR_H

// Colour arithmetic of IO/render_mesh.h, on the 8-bit RGB colours of IO/png.h.

#include <CGAL/Surface_mesh_analysis/IO/png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace render {

inline std::uint8_t to_channel(double value_0_255)
{
  return std::uint8_t(std::lround((std::max)(0.0, (std::min)(255.0, value_0_255))));
}

/// HSV to RGB: hue in degrees (any value, taken modulo 360), saturation and value in [0, 1].
inline IO::Rgb hsv_to_rgb(double hue_degrees, double saturation, double value)
{
  const double hue = std::fmod(std::fmod(hue_degrees, 360.0) + 360.0, 360.0) / 60.0;
  const double chroma = value * saturation;
  const double second = chroma * (1 - std::abs(std::fmod(hue, 2.0) - 1));
  // The (r, g, b) order of (chroma, second, 0) in each sixth of the hue circle.
  static const std::array<std::array<int, 3>, 6> order = {
      {{{0, 1, 2}}, {{1, 0, 2}}, {{2, 0, 1}}, {{2, 1, 0}}, {{1, 2, 0}}, {{0, 2, 1}}}};
  const std::array<double, 3> parts = {chroma, second, 0};
  const auto& o = order[std::size_t((std::min)(5, int(hue)))];
  const double lift = value - chroma;
  return {to_channel(255 * (parts[std::size_t(o[0])] + lift)), to_channel(255 * (parts[std::size_t(o[1])] + lift)),
          to_channel(255 * (parts[std::size_t(o[2])] + lift))};
}

/// `a` and `b` mixed: `a` at f = 0, `b` at f = 1.
inline IO::Rgb mix(IO::Rgb a, IO::Rgb b, double f)
{
  return {to_channel(a.r + f * (b.r - a.r)), to_channel(a.g + f * (b.g - a.g)), to_channel(a.b + f * (b.b - a.b))};
}

/// `c` with every channel multiplied by `intensity` (≥ 0), saturating at 255.
inline IO::Rgb scaled(IO::Rgb c, double intensity)
{
  return {to_channel(c.r * intensity), to_channel(c.g * intensity), to_channel(c.b * intensity)};
}

/// The colours of a triangle's corners blended with barycentric weights `w`.
inline IO::Rgb interpolated(const std::array<IO::Rgb, 3>& c, const std::array<double, 3>& w)
{
  return {to_channel(w[0] * c[0].r + w[1] * c[1].r + w[2] * c[2].r),
          to_channel(w[0] * c[0].g + w[1] * c[1].g + w[2] * c[2].g),
          to_channel(w[0] * c[0].b + w[1] * c[1].b + w[2] * c[2].b)};
}

/// What a texture shows where it has nothing sensible to show (non-finite UVs): mid grey.
inline IO::Rgb undefined_texture_color() { return {128, 128, 128}; }

/// The checkerboard of `squares_per_unit` squares per unit at (u, v): the square
/// [i, i + 1) × [j, j + 1) / squares_per_unit is `dark` when i + j is even, `light` otherwise;
/// `undefined_texture_color()` where u or v times `squares_per_unit` is not finite.
inline IO::Rgb checker_color(double u, double v, double squares_per_unit, IO::Rgb dark, IO::Rgb light)
{
  const double i = std::floor(u * squares_per_unit), j = std::floor(v * squares_per_unit);
  if (!std::isfinite(i) || !std::isfinite(j))
    return undefined_texture_color();
  // Parities in doubles, not through a conversion to an integer, which overflows (UB) for huge
  // UVs: t − 2⌊t/2⌋ is exact for every integral double t (and cheaper than fmod).
  const auto parity = [](double t) { return t - 2 * std::floor(0.5 * t); };
  return parity(i) == parity(j) ? dark : light;
}

/// The checkerboard at the point of barycentric coordinates `b` in the triangle whose corners have
/// the UVs `uv`. A corner with a non-finite UV makes the whole face `undefined_texture_color()`:
/// interpolating it would give NaN, or an arbitrary square, over part of the face only.
inline IO::Rgb checker_color_in_triangle(const std::array<std::array<double, 2>, 3>& uv,
                                         const std::array<double, 3>& b, double squares_per_unit, IO::Rgb dark,
                                         IO::Rgb light)
{
  for (const auto& corner : uv)
    if (!std::isfinite(corner[0]) || !std::isfinite(corner[1]))
      return undefined_texture_color();
  return checker_color(b[0] * uv[0][0] + b[1] * uv[1][0] + b[2] * uv[2][0],
                       b[0] * uv[0][1] + b[1] * uv[1][1] + b[2] * uv[2][1], squares_per_unit, dark, light);
}

} // namespace render
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_COLOR_H
