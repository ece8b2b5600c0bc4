// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_IO_READ_REPORT_H
#define CGAL_SURFACE_MESH_ANALYSIS_IO_READ_REPORT_H

/// \file read_report.h
/// What `read_surface_mesh()` returns (read_mesh.h).

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace IO {

/// What `read_surface_mesh()` found and did.
struct Read_report
{
  std::string format;                   ///< the file's extension, lower case: off, obj, ply or stl
  std::size_t points = 0;               ///< points in the file
  std::size_t polygons = 0;             ///< polygons in the file
  std::size_t triangulated_polygons = 0;///< polygons with more than 3 vertices, triangulated
  std::vector<std::string> notes;       ///< sentences for the user about what was changed
};

} // namespace IO
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_IO_READ_REPORT_H
