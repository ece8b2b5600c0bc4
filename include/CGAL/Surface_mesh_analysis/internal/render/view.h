// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_VIEW_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_VIEW_H

// The camera of IO/render_mesh.h: a frame built from azimuth / elevation around an up vector,
// an orthographic or perspective projection, and the 2D fit of the projected scene into the
// image. Plain doubles: the picture needs no exactness, and this keeps the renderer independent
// of the mesh's kernel.

#include <CGAL/Surface_mesh_analysis/internal/vector_3_helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace render {

CGAL_SMA_USE_VECTOR_3_HELPERS;

/// Axis-aligned bounds of a point set.
struct Bounds
{
  Vec3 min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity()};
  Vec3 max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity()};

  void add(const Vec3& p)
  {
    min = {(std::min)(min[0], p[0]), (std::min)(min[1], p[1]), (std::min)(min[2], p[2])};
    max = {(std::max)(max[0], p[0]), (std::max)(max[1], p[1]), (std::max)(max[2], p[2])};
  }
  Vec3 center() const { return 0.5 * (min + max); }
  /// Half the diagonal; 1 for a single point so that the camera still has a scale.
  double radius() const
  {
    const double r = 0.5 * norm(max - min);
    return r > 0 ? r : 1.0;
  }
};

/// An orthonormal camera frame: `right` and `up` span the image plane, `toward_viewer`
/// points from the scene to the camera.
struct Camera_frame
{
  Vec3 right{}, up{}, toward_viewer{};
};

/// Azimuth rotates the viewpoint around `up` (counter-clockwise seen from the tip of `up`),
/// elevation raises it toward `up`. At azimuth 0 and elevation 0 the viewer looks from `front`,
/// the coordinate axis following the dominant axis of `up` (x → y → z → x) made orthogonal to
/// `up`: with up = +y the viewer is on +z and sees +x to the right.
/// \pre `up` is a non-zero finite vector
inline Camera_frame camera_frame(Vec3 up, double azimuth_degrees, double elevation_degrees)
{
  const double pi = 3.14159265358979323846;
  up = normalized(up);
  const std::array<double, 3> a = {std::abs(up[0]), std::abs(up[1]), std::abs(up[2])};
  const int dominant = int(std::max_element(a.begin(), a.end()) - a.begin());
  const Vec3 axis = dominant == 0 ? Vec3{0, 1, 0} : dominant == 1 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
  const Vec3 front = normalized(axis - dot(axis, up) * up);
  const Vec3 side = cross(up, front);
  const double az = azimuth_degrees * pi / 180, el = elevation_degrees * pi / 180;
  Camera_frame frame;
  frame.toward_viewer = std::cos(el) * (std::cos(az) * front + std::sin(az) * side) + std::sin(el) * up;
  // Written from the azimuth alone, `right` stays defined when looking straight down `up`.
  frame.right = -std::sin(az) * front + std::cos(az) * side;
  frame.up = cross(frame.toward_viewer, frame.right);
  return frame;
}

/// A point in the sample raster: x to the right, y downwards, both in samples, and its depth
/// (distance from the viewer along the view direction, up to a constant for orthographic views).
struct Screen_point
{
  double x = 0, y = 0, depth = 0;
  /// The weight of perspective-correct interpolation: 1 / depth for a perspective view, 1 otherwise.
  double w = 1;
};

/// Projects scene points to the sample raster. The projected scene (every point given to
/// `fit`) is scaled uniformly and centred so that it fills the raster minus the margin.
class View
{
public:
  View(const Camera_frame& frame, const Bounds& scene, bool perspective, double field_of_view_degrees)
    : frame_(frame), center_(scene.center()), perspective_(perspective)
  {
    const double pi = 3.14159265358979323846;
    // The viewpoint is outside the scene's bounding sphere, so every depth is positive and no
    // clipping is needed.
    if (perspective_)
      eye_ = center_ + (scene.radius() / std::sin(0.5 * field_of_view_degrees * pi / 180)) * frame_.toward_viewer;
  }

  /// Chooses the scale and offset so that the projections of `points` fill a `width` × `height`
  /// raster minus `margin` (a fraction of its size) on every side.
  void fit(const std::vector<Vec3>& points, double width, double height, double margin)
  {
    double u_min = std::numeric_limits<double>::infinity(), u_max = -u_min;
    double v_min = u_min, v_max = -u_min;
    for (const Vec3& p : points) {
      const auto uv = plane_coordinates(p);
      u_min = (std::min)(u_min, uv[0]);
      u_max = (std::max)(u_max, uv[0]);
      v_min = (std::min)(v_min, uv[1]);
      v_max = (std::max)(v_max, uv[1]);
    }
    const double usable = 1 - 2 * margin;
    double scale = std::numeric_limits<double>::infinity();
    if (u_max > u_min)
      scale = (std::min)(scale, usable * width / (u_max - u_min));
    if (v_max > v_min)
      scale = (std::min)(scale, usable * height / (v_max - v_min));
    scale_ = std::isfinite(scale) ? scale : 1.0;
    u_center_ = points.empty() ? 0 : 0.5 * (u_min + u_max);
    v_center_ = points.empty() ? 0 : 0.5 * (v_min + v_max);
    half_width_ = 0.5 * width;
    half_height_ = 0.5 * height;
  }

  Screen_point project(const Vec3& p) const
  {
    const auto uv = plane_coordinates(p);
    Screen_point s;
    s.x = half_width_ + scale_ * (uv[0] - u_center_);
    s.y = half_height_ - scale_ * (uv[1] - v_center_);
    s.depth = depth(p);
    s.w = perspective_ ? 1 / s.depth : 1;
    return s;
  }

  /// Unit vector from `p` toward the viewer.
  Vec3 toward_viewer(const Vec3& p) const
  {
    return perspective_ ? normalized(eye_ - p) : frame_.toward_viewer;
  }

  const Camera_frame& frame() const { return frame_; }

private:
  double depth(const Vec3& p) const
  {
    return perspective_ ? dot(eye_ - p, frame_.toward_viewer) : -dot(p - center_, frame_.toward_viewer);
  }

  std::array<double, 2> plane_coordinates(const Vec3& p) const
  {
    if (!perspective_)
      return {dot(p - center_, frame_.right), dot(p - center_, frame_.up)};
    const Vec3 q = p - eye_;
    const double d = depth(p);
    return {dot(q, frame_.right) / d, dot(q, frame_.up) / d};
  }

  Camera_frame frame_;
  Vec3 center_{}, eye_{};
  bool perspective_;
  double scale_ = 1, u_center_ = 0, v_center_ = 0, half_width_ = 0, half_height_ = 0;
};

} // namespace render
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_VIEW_H
