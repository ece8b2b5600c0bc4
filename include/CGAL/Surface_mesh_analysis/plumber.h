// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_PLUMBER_H
#define CGAL_SURFACE_MESH_ANALYSIS_PLUMBER_H

/// \file plumber.h
/// Plumber (thesis, Sections 2.7–2.8): tubular features (tubes ending in caps, handles) found by
/// rolling spheres of increasing radii, and the remaining bodies.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// What a segment of a Plumber segmentation is.
enum class Plumber_segment_kind {
  tube, ///< a tubular part swept by a sphere of one radius (a limb, a handle, a tunnel)
  cap,  ///< the end of a tube that terminates in a tip: the sphere found no further loop
  body  ///< a connected component of the faces that are neither tubes nor caps
};

/// One segment of a Plumber segmentation.
/// \tparam GeomTraits the kernel of the points
template <class GeomTraits>
struct Plumber_segment
{
  /// "No index" for `scale` of a body and `tube` of a segment that is not a cap.
  static constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();
  /// Tube, cap or body.
  Plumber_segment_kind kind = Plumber_segment_kind::body;
  /// For a tube or a cap: the index in `Plumber_result::radii` of the scale it was found at;
  /// `npos` for a body.
  std::size_t scale = npos;
  /// For a tube or a cap: `Plumber_result::radii[scale]`; 0 for a body.
  double radius = 0;
  /// For a cap: the segment index of the tube it ends; `npos` otherwise.
  std::size_t tube = npos;
  /// For a tube: its skeleton, the barycenters of its loops in order from one end to the other;
  /// for a cap: from the barycenter of its basis loop to its farthest vertex; empty for a body.
  std::vector<typename GeomTraits::Point_3> skeleton;
  /// The radius of each skeleton node: the mean distance from the loop's points to its
  /// barycenter (0 at a cap's tip).
  std::vector<double> skeleton_radius;
  /// The face indices (the `face_index_map`'s) of the segment, increasing.
  std::vector<std::size_t> faces;
};

/// A Plumber segmentation: every face in exactly one segment.
/// \tparam GeomTraits the kernel of the points
template <class GeomTraits>
struct Plumber_result
{
  /// The radii R_1 < … < R_n, fine to coarse, as given.
  std::vector<double> radii;
  /// The segment of each face index, in [0, `segments.size()`).
  std::vector<std::size_t> face_segment;
  /// The segments; tubes and caps first in the order they were found, then bodies.
  std::vector<Plumber_segment<GeomTraits>> segments;
};

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_PLUMBER_H
