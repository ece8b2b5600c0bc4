// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_ENVELOPE_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_ENVELOPE_H

// The envelope test of the thesis (end of Section 5.1.2): each section sigma_j is approximated
// by its minimum and maximum envelope, the spheres of centre b_j and radii min / max |p - b_j|
// over p in sigma_j, so that testing self-intersections "is reduced to check the Euclidean
// distance among points of Sigma". Two sections collide after the edit when their minimum
// envelopes overlap, |P_i - P_j| < s_i rmin_i + s_j rmin_j, while their maximum envelopes were
// apart before it, |b_i - b_j| >= rmax_i + rmax_j: neighbouring sections, whose envelopes always
// overlap, are not compared, and a patch that is not edited never collides with itself.

#include <CGAL/Surface_mesh_analysis/internal/vector_3_helpers.h>

#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace deformation {

using vector_3::Vec3;

struct Envelope_result
{
  std::size_t checked_pairs = 0;  // pairs whose maximum envelopes were apart before the edit
  std::size_t colliding_pairs = 0;
  std::size_t first = 0, second = 0; // the pair of smallest clearance
  double clearance = 0;            // smallest |P_i - P_j| - (s_i rmin_i + s_j rmin_j) of the checked pairs
};

inline Envelope_result envelope_test(const std::vector<Vec3>& before, const std::vector<Vec3>& after,
                                     const std::vector<double>& min_radius, const std::vector<double>& max_radius,
                                     const std::vector<double>& scale)
{
  CGAL_SMA_USE_VECTOR_3_HELPERS;
  Envelope_result r;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < before.size(); ++i)
    for (std::size_t j = i + 1; j < before.size(); ++j) {
      if (norm(before[i] - before[j]) < max_radius[i] + max_radius[j])
        continue;
      ++r.checked_pairs;
      const double c = norm(after[i] - after[j]) - (scale[i] * min_radius[i] + scale[j] * min_radius[j]);
      if (c < 0)
        ++r.colliding_pairs;
      if (c < best) {
        best = c;
        r.first = i;
        r.second = j;
      }
    }
  r.clearance = r.checked_pairs > 0 ? best : 0;
  return r;
}

} // namespace deformation
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_ENVELOPE_H
