// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_READ_TRIANGLE_SOUP_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_READ_TRIANGLE_SOUP_H

// The part of IO::read_surface_mesh() that does not depend on the mesh type (see config.h):
// CGAL's readers, the soup's checks and the triangulation of its polygons.

#include <CGAL/Surface_mesh_analysis/IO/read_report.h>
#include <CGAL/Surface_mesh_analysis/internal/compiled/config.h>
#include <CGAL/Surface_mesh_analysis/internal/triangle_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace compiled {

// The extension of `path` in lower case ("" when there is none).
CGAL_SMA_COMPILED_FUNCTION std::string lower_case_extension(const std::string& path);

// Throws Invalid_input (unreadable_file) when `path` is a directory, cannot be opened or is empty.
CGAL_SMA_COMPILED_FUNCTION void check_readable(const std::string& path);

// Reads `path` as a polygon soup with CGAL's readers, as it is (no check, no triangulation);
// `format` gets its lower-case extension. Throws Invalid_input (unreadable_file) naming the
// problem: missing, empty, unknown format, truncated or malformed.
CGAL_SMA_COMPILED_FUNCTION void read_polygon_soup(const std::string& path, std::string& format,
                                                  std::vector<Epick::Point_3>& points,
                                                  std::vector<std::vector<std::size_t>>& polygons);

// Reads `path` (OFF, OBJ, PLY or STL, by its extension) as a polygon soup, checks it with
// check_polygon_soup() and returns it with its polygons triangulated; `report` gets the format,
// the counts and the notes. Throws Invalid_input as IO::read_surface_mesh() documents.
CGAL_SMA_COMPILED_FUNCTION Triangle_soup read_triangle_soup(const std::string& path,
                                                          IO::Read_report& report);

} // namespace compiled
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#ifndef CGAL_SURFACE_MESH_ANALYSIS_COMPILED_LIBRARY
#include <CGAL/Surface_mesh_analysis/internal/compiled/read_triangle_soup_impl.h>
#endif

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_READ_TRIANGLE_SOUP_H
