// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_UV_LOCATOR_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_UV_LOCATOR_H
// Point location in the UV triangles of a chart (exact), and barycentric lifting: shared by the
// geometry images and the remeshing, which both sample a surface through its parameterization.
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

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
namespace parameterization {

/// UV triangles of a chart in a bucket grid over their bounding boxes.
template <class K>
class Uv_locator
{
public:
  using Point_2 = typename K::Point_2;

  Uv_locator(std::vector<std::array<Point_2, 3>> triangles, const std::array<double, 4>& box)
    : triangles_(std::move(triangles)), box_(box)
  {
    cells_ = std::max<std::size_t>(1, std::size_t(std::sqrt(double(triangles_.size()))));
    bucket_.assign(cells_ * cells_, {});
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
      std::array<double, 4> b{{1e300, 1e300, -1e300, -1e300}};
      for (const Point_2& p : triangles_[t])
        b = {{std::min(b[0], p.x()), std::min(b[1], p.y()), std::max(b[2], p.x()), std::max(b[3], p.y())}};
      for (std::size_t y = cell(b[1], 1); y <= cell(b[3], 1); ++y)
        for (std::size_t x = cell(b[0], 0); x <= cell(b[2], 0); ++x)
          bucket_[x + cells_ * y].push_back(t);
    }
  }

  /// The triangle whose closed UV triangle holds `q` (exact), or `npos`.
  std::size_t locate(const Point_2& q) const
  {
    for (std::size_t t : bucket_[cell(q.x(), 0) + cells_ * cell(q.y(), 1)])
      if (contains(triangles_[t], q))
        return t;
    return npos;
  }

  /// The triangle nearest to `q` and the point of it nearest to `q` (double), searched in rings
  /// of cells around `q`'s cell until a ring beyond the first non-empty one.
  std::pair<std::size_t, Point_2> nearest(const Point_2& q) const
  {
    const long cx = long(cell(q.x(), 0)), cy = long(cell(q.y(), 1)), cells = long(cells_);
    std::size_t best = npos;
    Point_2 best_point = q;
    double best_d = std::numeric_limits<double>::infinity();
    for (long ring = 0, found_at = -1; ring < cells && (found_at < 0 || ring <= found_at + 1); ++ring) {
      for (long y = std::max(0L, cy - ring); y <= std::min(cells - 1, cy + ring); ++y)
        for (long x = std::max(0L, cx - ring); x <= std::min(cells - 1, cx + ring); ++x) {
          if (std::max(std::abs(x - cx), std::abs(y - cy)) != ring)
            continue; // inner rings are done
          for (std::size_t t : bucket_[std::size_t(x + cells * y)]) {
            const Point_2 c = closest_point(triangles_[t], q);
            const double d = std::hypot(c.x() - q.x(), c.y() - q.y());
            if (d < best_d)
              best_d = d, best = t, best_point = c;
          }
        }
      if (best != npos && found_at < 0)
        found_at = ring;
    }
    return {best, best_point};
  }

  const std::array<Point_2, 3>& triangle(std::size_t t) const { return triangles_[t]; }

  static constexpr std::size_t npos = std::size_t(-1);

  /// Whether the closed triangle `t` holds `q` (exact orientations).
  static bool contains(const std::array<Point_2, 3>& t, const Point_2& q)
  {
    for (int k = 0; k < 3; ++k)
      if (CGAL::orientation(t[k], t[(k + 1) % 3], q) == CGAL::RIGHT_TURN)
        return false;
    return true;
  }

private:
  /// The point of triangle `t` nearest to `q`, in double: `q` itself when inside, else the
  /// nearest point of the nearest edge.
  static Point_2 closest_point(const std::array<Point_2, 3>& t, const Point_2& q)
  {
    if (contains(t, q))
      return q;
    Point_2 best = t[0];
    double best_d = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      const Point_2& a = t[k];
      const Point_2& b = t[(k + 1) % 3];
      const double ex = b.x() - a.x(), ey = b.y() - a.y(), length2 = ex * ex + ey * ey;
      const double s = length2 > 0 ? std::clamp(((q.x() - a.x()) * ex + (q.y() - a.y()) * ey) / length2, 0.0, 1.0) : 0;
      const Point_2 c(a.x() + s * ex, a.y() + s * ey);
      const double d = std::hypot(c.x() - q.x(), c.y() - q.y());
      if (d < best_d)
        best_d = d, best = c;
    }
    return best;
  }

  std::size_t cell(double x, int axis) const
  {
    const double lo = box_[axis], hi = box_[axis + 2];
    const double t = hi > lo ? (x - lo) / (hi - lo) : 0;
    return std::size_t(std::clamp(t * double(cells_), 0.0, double(cells_ - 1)));
  }

  std::vector<std::array<Point_2, 3>> triangles_;
  std::array<double, 4> box_;
  std::size_t cells_ = 1;
  std::vector<std::vector<std::size_t>> bucket_;
};

/// Barycentric coordinates of `q` in the UV triangle `t` (double; non-degenerate by certification).
template <class Point_2>
std::array<double, 3> barycentric(const std::array<Point_2, 3>& t, const Point_2& q)
{
  auto area = [](const Point_2& a, const Point_2& b, const Point_2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  };
  const double total = area(t[0], t[1], t[2]);
  return {{area(q, t[1], t[2]) / total, area(t[0], q, t[2]) / total, area(t[0], t[1], q) / total}};
}

} // namespace parameterization
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_UV_LOCATOR_H
