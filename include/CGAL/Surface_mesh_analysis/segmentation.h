// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_SEGMENTATION_H
#define CGAL_SURFACE_MESH_ANALYSIS_SEGMENTATION_H

/// \file segmentation.h
/// Segmentation of a surface into 0-genus patches (thesis, Section 4.6): cones (one boundary),
/// cylinders (two) and bodies (three or more), the input of the graph-based atlas (`atlas.h`).

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// The kind of a 0-genus patch, by its number of boundary curves.
enum class Patch_kind {
  cone,     ///< one boundary curve (a disk)
  cylinder, ///< two boundary curves (an annulus)
  body      ///< three or more boundary curves
};

/// How `segment_into_zero_genus_patches()` segments.
enum class Segmentation_method {
  reeb,        ///< the extended Reeb graph of a scalar field (Section 4.6.1)
  adaptive,    ///< adaptive refinement by stretch or multi-scale curvature (Section 4.6.2)
  plumber,     ///< Plumber's tubes, caps and bodies, made 0-genus (Section 4.6.3)
  persistence, ///< the persistence voting of blowing bubbles, made 0-genus (Section 4.6.3)
  curvature    ///< the multi-scale curvature segmentation, made 0-genus (Section 4.6.3)
};

/// A segmentation into 0-genus patches of a refined copy of the input mesh (the patch boundaries
/// are closed curves of `mesh`: iso-contours inserted exactly, or edges of the input).
/// \tparam Kernel the kernel of the points of `mesh`
template <class Kernel>
struct Zero_genus_segmentation
{
  /// The mesh the patches are made of: the input, refined where curves were inserted.
  CGAL::Surface_mesh<typename Kernel::Point_3> mesh;
  /// The patch of each face index of `mesh`, in [0, `patch_kind.size()`).
  std::vector<std::size_t> face_patch;
  /// The input face (index of the input's `face_index_map`) each face index of `mesh` lies in.
  std::vector<std::size_t> face_origin;
  /// The kind of each patch.
  std::vector<Patch_kind> patch_kind;
  /// The number of boundary curves of each patch (≥ 1: a closed component is always cut).
  std::vector<std::size_t> patch_boundaries;
};

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_SEGMENTATION_H
