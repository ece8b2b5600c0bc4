// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_TEST_SURFACE_SOUPS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_TEST_SURFACE_SOUPS_H

// The triangle soups of the generators of test_surfaces.h, their arguments checked (see
// config.h): each throws Invalid_input (bad_parameter) naming the generator and the argument.
// Everything but the final copy into the user's mesh is independent of the mesh type.

#include <CGAL/Surface_mesh_analysis/internal/compiled/config.h>
#include <CGAL/Surface_mesh_analysis/internal/triangle_soup.h>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace compiled {

CGAL_SMA_COMPILED_FUNCTION Triangle_soup checked_sphere_soup(int resolution, double radius);
CGAL_SMA_COMPILED_FUNCTION Triangle_soup checked_torus_soup(int resolution, double R, double r);
CGAL_SMA_COMPILED_FUNCTION Triangle_soup checked_genus_surface_soup(int genus, int resolution);
CGAL_SMA_COMPILED_FUNCTION Triangle_soup checked_disk_soup(int resolution, double radius);
CGAL_SMA_COMPILED_FUNCTION Triangle_soup
checked_cylinder_soup(int resolution, double radius, double height);
CGAL_SMA_COMPILED_FUNCTION Triangle_soup
checked_sphere_with_holes_soup(int holes, int resolution, double radius);
CGAL_SMA_COMPILED_FUNCTION Triangle_soup
checked_torus_with_holes_soup(int holes, int resolution, double R, double r);
CGAL_SMA_COMPILED_FUNCTION Triangle_soup
checked_cone_soup(double half_apex_angle, int resolution, double slant_length);

} // namespace compiled
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#ifndef CGAL_SURFACE_MESH_ANALYSIS_COMPILED_LIBRARY
#include <CGAL/Surface_mesh_analysis/internal/compiled/test_surface_soups_impl.h>
#endif

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_TEST_SURFACE_SOUPS_H
