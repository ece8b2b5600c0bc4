// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_VECTOR_3_HELPERS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_VECTOR_3_HELPERS_H

// The few operations on plain double 3-vectors that the geometry-only parts of the package
// need (the surface generators, the curve geometry of the sphere tracer): std::array keeps them
// independent of the kernel. They live in their own namespace; a user brings them in with
// using-declarations, so that they overload (rather than hide or be hidden by) the user's own
// helpers of the same names, e.g. 2D ones.

#include <array>
#include <cmath>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace vector_3 {

using Vec3 = std::array<double, 3>;

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
// `a` scaled to unit length; the zero vector stays zero (a degenerate face has no normal).
inline Vec3 normalized(const Vec3& a)
{
  const double l = norm(a);
  return l > 0 ? (1 / l) * a : Vec3{0, 0, 0};
}

} // namespace vector_3
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

// Brings the helpers into the current namespace (see above for why using-declarations).
#define CGAL_SMA_USE_VECTOR_3_HELPERS                                                               \
  using ::CGAL::Surface_mesh_analysis::internal::vector_3::Vec3;                                    \
  using ::CGAL::Surface_mesh_analysis::internal::vector_3::operator+;                               \
  using ::CGAL::Surface_mesh_analysis::internal::vector_3::operator-;                               \
  using ::CGAL::Surface_mesh_analysis::internal::vector_3::operator*;                               \
  using ::CGAL::Surface_mesh_analysis::internal::vector_3::dot;                                     \
  using ::CGAL::Surface_mesh_analysis::internal::vector_3::cross;                                   \
  using ::CGAL::Surface_mesh_analysis::internal::vector_3::norm;                                    \
  using ::CGAL::Surface_mesh_analysis::internal::vector_3::normalized

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_VECTOR_3_HELPERS_H
