// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_TEXT_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_TEXT_H

// Drawing on a finished IO::Image for the legends and colour scales of IO/render_mesh.h: boxes
// and text of the font of font.h, every write clipped to the image, so that a box or a text that
// does not fit is cut at the border and never written outside.

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/internal/render/color.h>
#include <CGAL/Surface_mesh_analysis/internal/render/font.h>

#include <algorithm>
#include <cstdint>
#include <string>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace render {

/// A rectangle of pixels [x, x + width) × [y, y + height), in coordinates that may lie outside
/// the image (64-bit, so that no layout arithmetic overflows).
struct Pixel_rect
{
  long long x = 0, y = 0, width = 0, height = 0;
};

/// The part of `r` inside a `width` × `height` image ({0, 0, 0, 0} when none is).
inline Pixel_rect clipped(const Pixel_rect& r, int width, int height)
{
  const long long x0 = (std::max)(r.x, 0LL), y0 = (std::max)(r.y, 0LL);
  const long long x1 = (std::min)(r.x + r.width, (long long)width);
  const long long y1 = (std::min)(r.y + r.height, (long long)height);
  if (x1 <= x0 || y1 <= y0)
    return {0, 0, 0, 0};
  return {x0, y0, x1 - x0, y1 - y0};
}

/// Sets pixel (x, y) to the opaque colour `c` if it lies in the image.
inline void put_pixel(IO::Image& image, long long x, long long y, IO::Rgb c)
{
  if (x >= 0 && y >= 0 && x < image.width && y < image.height)
    image.set_pixel(int(x), int(y), {c.r, c.g, c.b, 255});
}

/// Fills the part of `r` inside the image with `c` laid over the picture at `opacity` in [0, 1];
/// the result is opaque (a transparent pixel is first laid over `c`).
inline void fill_rect(IO::Image& image, const Pixel_rect& r, IO::Rgb c, double opacity = 1)
{
  const Pixel_rect in = clipped(r, image.width, image.height);
  for (long long y = in.y; y < in.y + in.height; ++y)
    for (long long x = in.x; x < in.x + in.width; ++x) {
      const auto p = image.pixel(int(x), int(y));
      const IO::Rgb below = mix(c, IO::Rgb{p[0], p[1], p[2]}, p[3] / 255.0);
      put_pixel(image, x, y, opacity >= 1 ? c : mix(below, c, opacity));
    }
}

/// A one-pixel outline just inside `r`, clipped to the image.
inline void outline_rect(IO::Image& image, const Pixel_rect& r, IO::Rgb c)
{
  fill_rect(image, {r.x, r.y, r.width, 1}, c);
  fill_rect(image, {r.x, r.y + r.height - 1, r.width, 1}, c);
  fill_rect(image, {r.x, r.y, 1, r.height}, c);
  fill_rect(image, {r.x + r.width - 1, r.y, 1, r.height}, c);
}

/// Width in pixels of `text` in the font at `scale`, in 64 bits (a long text cannot overflow it).
inline long long text_width(const std::string& text, int scale)
{
  const long long n = (long long)drawn_characters(text).size();
  return n == 0 ? 0 : (n * glyph_advance - 1) * scale;
}

/// Draws `text` with the top-left corner of its first cell at (x, y), each font pixel a
/// `scale` × `scale` square of colour `c`; only the set pixels are written, those inside the image.
inline void draw_text_at(IO::Image& image, long long x, long long y, const std::string& text, IO::Rgb c, int scale)
{
  const std::string drawn = drawn_characters(text);
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    const long long left = x + (long long)i * glyph_advance * scale;
    if (left >= image.width)
      break; // this glyph and the next ones lie beyond the right border
    if (left + glyph_columns * scale <= 0)
      continue;
    for (int row = 0; row < glyph_rows; ++row)
      for (int column = 0; column < glyph_columns; ++column)
        if (glyph_pixel((unsigned char)drawn[i], column, row))
          fill_rect(image, {left + column * scale, y + row * scale, scale, scale}, c);
  }
}

} // namespace render
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_TEXT_H
