// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_RASTERIZER_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_RASTERIZER_H

// The raster half of IO/render_mesh.h: a supersampled colour + depth buffer, triangles
// filled by edge functions with a caller-supplied shader, thick depth-tested segments, and the
// box filter that turns samples into pixels.

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/internal/render/view.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace render {

/// Colour and depth of every sample of a `samples_per_side`-times supersampled image.
class Sample_buffer
{
public:
  Sample_buffer(int width, int height, int samples_per_side, IO::Rgb background)
    : width_(width * samples_per_side), height_(height * samples_per_side),
      samples_per_side_(samples_per_side), background_(background),
      depth_(std::size_t(width_) * std::size_t(height_), std::numeric_limits<double>::infinity()),
      color_(depth_.size(), background), covered_(depth_.size(), 0)
  {}

  int width() const { return width_; }
  int height() const { return height_; }
  double depth(int x, int y) const { return depth_[index(x, y)]; }

  /// Keeps the nearer of the stored sample and one at `depth`; true when the new one is nearer.
  bool closer_than_stored(int x, int y, double depth)
  {
    double& stored = depth_[index(x, y)];
    if (!(depth < stored))
      return false;
    stored = depth;
    return true;
  }

  void paint(int x, int y, IO::Rgb color, double depth)
  {
    const std::size_t i = index(x, y);
    color_[i] = color;
    covered_[i] = 1;
    depth_[i] = (std::min)(depth_[i], depth);
  }

  /// Averages each block of samples into a pixel. With a transparent background, alpha is the
  /// covered fraction of the block and the colour is the mean of its covered samples; otherwise
  /// uncovered samples hold the background colour and every pixel is opaque.
  IO::Image resolve(bool transparent_background) const
  {
    const int s = samples_per_side_, block = s * s;
    IO::Image image(width_ / s, height_ / s);
    for (int py = 0; py < image.height; ++py)
      for (int px = 0; px < image.width; ++px) {
        std::array<int, 3> sum = {0, 0, 0};
        int covered = 0;
        for (int sy = 0; sy < s; ++sy)
          for (int sx = 0; sx < s; ++sx) {
            const std::size_t i = index(px * s + sx, py * s + sy);
            covered += covered_[i];
            if (transparent_background && !covered_[i])
              continue;
            sum[0] += color_[i].r;
            sum[1] += color_[i].g;
            sum[2] += color_[i].b;
          }
        if (!transparent_background)
          image.set_pixel(px, py, mean_color(sum, block, 255));
        else if (covered == 0)
          image.set_pixel(px, py, {background_.r, background_.g, background_.b, 0});
        else
          image.set_pixel(px, py, mean_color(sum, covered, std::uint8_t((255 * covered + block / 2) / block)));
      }
    return image;
  }

private:
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width_) + std::size_t(x); }

  static std::array<std::uint8_t, 4> mean_color(const std::array<int, 3>& sum, int count, std::uint8_t alpha)
  {
    const auto mean = [count](int channel_sum) { return std::uint8_t((channel_sum + count / 2) / count); };
    return {mean(sum[0]), mean(sum[1]), mean(sum[2]), alpha};
  }

  int width_, height_, samples_per_side_;
  IO::Rgb background_;
  std::vector<double> depth_;
  std::vector<IO::Rgb> color_;
  std::vector<std::uint8_t> covered_;
};

/// Twice the signed area of (a, b, c), computed so that swapping a and b negates it exactly:
/// the two triangles sharing an edge then agree on which side of it every sample is, and no
/// sample on a shared edge is lost to rounding.
inline double edge_function(const Screen_point& a, const Screen_point& b, double x, double y)
{
  const bool ordered = a.x < b.x || (a.x == b.x && a.y < b.y);
  const Screen_point& p = ordered ? a : b;
  const Screen_point& q = ordered ? b : a;
  const double value = (q.x - p.x) * (y - p.y) - (q.y - p.y) * (x - p.x);
  return ordered ? value : -value;
}

/// A box of samples [x_begin, x_end) × [y_begin, y_end), inside the raster.
struct Sample_range
{
  int x_begin, x_end, y_begin, y_end;
};

/// The samples whose centres may lie in the box [x_min, x_max] × [y_min, y_max].
inline Sample_range sample_range(double x_min, double x_max, double y_min, double y_max,
                                 const Sample_buffer& buffer)
{
  const auto clamp = [](double v, int hi) { return int((std::max)(0.0, (std::min)(v, double(hi)))); };
  return {clamp(std::floor(x_min), buffer.width()), clamp(std::ceil(x_max) + 1, buffer.width()),
          clamp(std::floor(y_min), buffer.height()), clamp(std::ceil(y_max) + 1, buffer.height())};
}

/// What a shader learns about a sample inside a triangle.
struct Fragment
{
  /// Perspective-correct barycentric coordinates of the sample in the triangle.
  std::array<double, 3> weights;
  /// Distance in samples from the sample to the line of the edge opposite each corner.
  std::array<double, 3> edge_distances;
};

/// Fills the samples whose centres lie in the triangle and are nearer than what the buffer
/// holds, with the colour `shade(const Fragment&)` returns.
template <class Shader>
void rasterize_triangle(Sample_buffer& buffer, const std::array<Screen_point, 3>& p, Shader&& shade)
{
  const double area = edge_function(p[0], p[1], p[2].x, p[2].y);
  if (!(std::abs(area) > 0))
    return; // seen edge-on, or degenerate: covers no sample
  const std::array<double, 3> opposite_edge_length = {
      std::hypot(p[2].x - p[1].x, p[2].y - p[1].y), std::hypot(p[0].x - p[2].x, p[0].y - p[2].y),
      std::hypot(p[1].x - p[0].x, p[1].y - p[0].y)};
  const auto range = sample_range((std::min)({p[0].x, p[1].x, p[2].x}), (std::max)({p[0].x, p[1].x, p[2].x}),
                                  (std::min)({p[0].y, p[1].y, p[2].y}), (std::max)({p[0].y, p[1].y, p[2].y}),
                                  buffer);
  for (int y = range.y_begin; y < range.y_end; ++y)
    for (int x = range.x_begin; x < range.x_end; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      const std::array<double, 3> lambda = {edge_function(p[1], p[2], cx, cy) / area,
                                            edge_function(p[2], p[0], cx, cy) / area,
                                            edge_function(p[0], p[1], cx, cy) / area};
      if (lambda[0] < 0 || lambda[1] < 0 || lambda[2] < 0)
        continue;
      // Screen-space barycentrics weighted by w = 1 / depth are the perspective-correct ones.
      Fragment fragment;
      const double sum = lambda[0] * p[0].w + lambda[1] * p[1].w + lambda[2] * p[2].w;
      double depth = 0;
      for (std::size_t i = 0; i < 3; ++i) {
        fragment.weights[i] = lambda[i] * p[i].w / sum;
        depth += fragment.weights[i] * p[i].depth;
      }
      if (!buffer.closer_than_stored(x, y, depth))
        continue;
      for (std::size_t i = 0; i < 3; ++i)
        fragment.edge_distances[i] = lambda[i] * std::abs(area) / opposite_edge_length[i];
      buffer.paint(x, y, shade(fragment), depth);
    }
}

/// Paints the samples within `radius` (in samples) of the segment [a, b] whose depth is at most
/// `depth_tolerance` behind what the buffer holds: a curve lying on the surface shows, one behind
/// another part of the surface does not. Round caps, so consecutive segments join smoothly.
inline void rasterize_segment(Sample_buffer& buffer, const Screen_point& a, const Screen_point& b,
                              double radius, double depth_tolerance, IO::Rgb color)
{
  const auto range = sample_range((std::min)(a.x, b.x) - radius, (std::max)(a.x, b.x) + radius,
                                  (std::min)(a.y, b.y) - radius, (std::max)(a.y, b.y) + radius, buffer);
  const double dx = b.x - a.x, dy = b.y - a.y, squared_length = dx * dx + dy * dy;
  for (int y = range.y_begin; y < range.y_end; ++y)
    for (int x = range.x_begin; x < range.x_end; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      double t = squared_length > 0 ? ((cx - a.x) * dx + (cy - a.y) * dy) / squared_length : 0;
      t = (std::max)(0.0, (std::min)(1.0, t));
      const double ex = a.x + t * dx - cx, ey = a.y + t * dy - cy;
      if (ex * ex + ey * ey > radius * radius)
        continue;
      // Depth is linear in screen space after weighting by w (perspective-correct).
      const double wa = (1 - t) * a.w, wb = t * b.w;
      const double depth = (wa * a.depth + wb * b.depth) / (wa + wb);
      if (depth <= buffer.depth(x, y) + depth_tolerance)
        buffer.paint(x, y, color, depth);
    }
}

} // namespace render
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_RASTERIZER_H
