// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_IO_READ_MESH_H
#define CGAL_SURFACE_MESH_ANALYSIS_IO_READ_MESH_H

/// \file read_mesh.h
/// Reading a surface from OFF, OBJ, PLY or STL with every problem reported as `Invalid_input`.

#include <CGAL/Surface_mesh_analysis/IO/read_report.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/compiled/read_triangle_soup.h>
#include <CGAL/Surface_mesh_analysis/internal/triangle_soup.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <string>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace IO {

/// Reads the surface in `path` into `tm` (cleared first; a `Surface_mesh` keeps its property
/// maps), checks it, and triangulates its polygons. The file is read as a polygon soup with
/// CGAL's readers (`CGAL::IO::read_polygon_soup`), checked with `check_polygon_soup()` so that
/// problems a halfedge mesh cannot represent are named with the indices of the file, its
/// polygons triangulated exactly (ear clipping in a projection on a coordinate plane checked to be
/// a simple polygon, with CGAL's exact predicates; a non-planar polygon without such a projection
/// as a fan of triangles of positive area; see IO/internal/polygon_triangulation.h), made into a
/// mesh, and checked with `check_surface_mesh()`. Everything before the copy into `tm` is
/// independent of the mesh type, and compiled once in `CGAL::Surface_mesh_analysis_compiled`
/// when that library is linked: a translation unit that reads a mesh then does not instantiate
/// CGAL's readers itself.
///
/// \ingroup PkgSmaIO
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point map
/// \param path the file: OFF, OBJ, PLY or STL, by its extension
/// \param tm the output mesh, cleared first
/// \returns what was read and what was changed (polygons triangulated)
/// \throws Invalid_input of kind `unreadable_file` when the file is missing, empty, of an unknown
///         format, truncated or malformed; of the kind of the first problem of the soup or mesh
///         otherwise (empty, invalid polygon, non-finite, non-manifold, not orientable,
///         inconsistent orientation); `invalid_polygon` naming the polygon when a polygon cannot
///         be triangulated (a planar one whose sides cross or overlap, one of more than 10000
///         corners, one whose triangles would repeat an edge of another face). The message starts
///         with the path.
template <class TriangleMesh>
Read_report read_surface_mesh(const std::string& path, TriangleMesh& tm)
{
  Read_report report;
  namespace SMA_internal = Surface_mesh_analysis::internal;
  const SMA_internal::Triangle_soup soup = SMA_internal::compiled::read_triangle_soup(path, report);
  SMA_internal::fill_mesh(soup, tm, parameters::default_values());
  SMA_internal::check_surface_mesh(tm, path);
  return report;
}

} // namespace IO
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_IO_READ_MESH_H
