// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_NODE_EDITS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_NODE_EDITS_H

// Edits of the skeleton Sigma and of the section distances D of the coding R = Sigma + D N
// (thesis Section 5.1.2, equation (5.2)). Every node j carries a state: its position P_j, a
// rotation Q_j and a section scale s_j, initially (b_j, I, 1). A vertex p coded on the segment
// (k, k + 1) at fraction w, anchor b = (1 - w) b_k + w b_{k+1}, offset o = p - b, decodes to
//     p' = p + delta,  delta = sum over its two nodes of weight_j (dP_j + E_j o),
// with dP_j = P_j - b_j and E_j = s_j Q_j - I. Without an edit dP_j and E_j are exactly zero,
// so delta is exactly zero and p' == p bit for bit; with an edit, p' = b' + M o with
// b' = (1 - w) P_k + w P_{k+1} and M = (1 - w) s_k Q_k + w s_{k+1} Q_{k+1}: the vertex keeps its
// offset from the skeleton, rotated and scaled with its nodes.

#include <CGAL/Surface_mesh_analysis/internal/vector_3_helpers.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace deformation {

using vector_3::Vec3;

using Mat3 = std::array<Vec3, 3>; // rows

inline Mat3 identity_matrix() { return {{{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}}}; }

inline Vec3 multiply(const Mat3& m, const Vec3& v)
{
  CGAL_SMA_USE_VECTOR_3_HELPERS;
  return {{dot(m[0], v), dot(m[1], v), dot(m[2], v)}};
}

inline Mat3 multiply(const Mat3& a, const Mat3& b)
{
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return c;
}

/// The rotation by `angle` (radians, right-handed) about the unit vector `u` (Rodrigues):
/// cos(a) I + sin(a) [u]x + (1 - cos(a)) u uT. An angle of 0 gives I exactly.
inline Mat3 rotation_matrix(const Vec3& u, double angle)
{
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  return {{{{c + t * u[0] * u[0], t * u[0] * u[1] - s * u[2], t * u[0] * u[2] + s * u[1]}},
           {{t * u[1] * u[0] + s * u[2], c + t * u[1] * u[1], t * u[1] * u[2] - s * u[0]}},
           {{t * u[2] * u[0] - s * u[1], t * u[2] * u[1] + s * u[0], c + t * u[2] * u[2]}}}};
}

/// The state of every node (see the comment at the top).
struct Node_states
{
  std::vector<Vec3> original;  // b_j
  std::vector<Vec3> position;  // P_j
  std::vector<Mat3> rotation;  // Q_j
  std::vector<double> scale;   // s_j

  explicit Node_states(const std::vector<Vec3>& nodes)
    : original(nodes), position(nodes), rotation(nodes.size(), identity_matrix()), scale(nodes.size(), 1.0)
  {}

  /// P_j += v for j in [first, last].
  void translate(std::size_t first, std::size_t last, const Vec3& v)
  {
    CGAL_SMA_USE_VECTOR_3_HELPERS;
    for (std::size_t j = first; j <= last; ++j)
      position[j] = position[j] + v;
  }

  /// Nodes [first, last] turned rigidly about the axis through `pivot`.
  void rotate(std::size_t first, std::size_t last, const Vec3 pivot, const Vec3& axis, double angle)
  {
    CGAL_SMA_USE_VECTOR_3_HELPERS;
    const Mat3 r = rotation_matrix(axis, angle);
    for (std::size_t j = first; j <= last; ++j) {
      position[j] = pivot + multiply(r, position[j] - pivot);
      rotation[j] = multiply(r, rotation[j]);
    }
  }

  /// The polyline of nodes [first, last] curved into an arc about the hinge h (`first` or
  /// `last`): walking away from h, the segment reaching the node at k steps from h turns by
  /// angle k / (last - first) about the axis, hinged at the node before it (h stays); the nodes
  /// beyond the range on that side follow rigidly (they turn by `angle`), so the patch does not
  /// tear there.
  void bend(std::size_t first, std::size_t last, bool hinge_at_last, const Vec3& axis, double angle)
  {
    CGAL_SMA_USE_VECTOR_3_HELPERS;
    const std::vector<Vec3> before = position;
    const double span = double(last - first);
    const std::size_t n = position.size();
    const std::size_t steps = hinge_at_last ? last : n - 1 - first; // nodes after the hinge
    const std::size_t h = hinge_at_last ? last : first;
    for (std::size_t k = 1; k <= steps; ++k) {
      const std::size_t j = hinge_at_last ? h - k : h + k, prev = hinge_at_last ? j + 1 : j - 1;
      const double a = double(k) < span ? angle * double(k) / span : angle;
      const Mat3 r = rotation_matrix(axis, a);
      position[j] = position[prev] + multiply(r, before[j] - before[prev]);
      rotation[j] = multiply(r, rotation[j]);
    }
  }

  /// s_j *= factor for j in [first, last]: the section distances D are scaled.
  void scale_sections(std::size_t first, std::size_t last, double factor)
  {
    for (std::size_t j = first; j <= last; ++j)
      scale[j] *= factor;
  }

  /// E_j = s_j Q_j - I (exactly zero for a node no edit touched).
  Mat3 linear_part(std::size_t j) const
  {
    Mat3 e = rotation[j];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        e[r][c] = scale[j] * e[r][c] - (r == c ? 1.0 : 0.0);
    return e;
  }

  /// The displacement of a vertex of offset `o` coded at fraction w of the segment (k, k + 1).
  Vec3 delta(std::size_t k, double w, const Vec3& o) const
  {
    CGAL_SMA_USE_VECTOR_3_HELPERS;
    const Vec3 dk = (position[k] - original[k]) + multiply(linear_part(k), o);
    const Vec3 dl = (position[k + 1] - original[k + 1]) + multiply(linear_part(k + 1), o);
    return (1 - w) * dk + w * dl;
  }
};

} // namespace deformation
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_NODE_EDITS_H
