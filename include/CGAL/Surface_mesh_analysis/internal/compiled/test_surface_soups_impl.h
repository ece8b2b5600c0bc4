// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_TEST_SURFACE_SOUPS_IMPL_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_TEST_SURFACE_SOUPS_IMPL_H

// Definitions of test_surface_soups.h: inline in header-only use, compiled once by
// src/library/test_surface_soups.cpp otherwise.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/compiled/test_surface_soups.h>
#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/genus_surface.h>
#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/icosphere.h>
#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/sphere_with_holes.h>
#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/surfaces_of_revolution.h>
#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/torus_with_holes.h>
#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/triangle_soup.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>

#include <cmath>
#include <limits>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace compiled {

CGAL_SMA_COMPILED_FUNCTION Triangle_soup checked_sphere_soup(int resolution, double radius)
{
  using namespace test_surfaces;
  const char* caller = "make_sphere";
  check_resolution(caller, resolution, 1);
  check_positive(caller, "radius", radius);
  check_face_budget(caller, resolution, 20. * resolution * resolution);
  return icosphere_soup(resolution, radius);
}

CGAL_SMA_COMPILED_FUNCTION Triangle_soup checked_torus_soup(int resolution, double R, double r)
{
  using namespace test_surfaces;
  const char* caller = "make_torus";
  check_torus_radii(caller, R, r);
  check_resolution(caller, resolution, 3);
  check_face_budget(caller, resolution,
                    faces_covering(4 * pi * pi * R * r, torus_edge(r, resolution) / equilateral_height));
  return torus_soup(R, r, resolution);
}

CGAL_SMA_COMPILED_FUNCTION Triangle_soup checked_genus_surface_soup(int genus, int resolution)
{
  using namespace test_surfaces;
  const char* caller = "make_genus_surface";
  if (genus < 1)
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": genus must be at least 1 (got ",
                                genus, "); use make_sphere for genus 0");
  check_resolution(caller, resolution, 6);
  const Plate plate{genus};
  check_face_budget(caller, resolution, faces_covering(plate.surface_area(), plate.edge(resolution)));
  return genus_surface_soup(plate, resolution);
}

CGAL_SMA_COMPILED_FUNCTION Triangle_soup checked_disk_soup(int resolution, double radius)
{
  using namespace test_surfaces;
  const char* caller = "make_disk";
  check_resolution(caller, resolution, 1);
  check_positive(caller, "radius", radius);
  check_face_budget(caller, resolution, 6. * resolution * resolution);
  return cone_soup(1, 0, radius, resolution);
}

CGAL_SMA_COMPILED_FUNCTION Triangle_soup
checked_cylinder_soup(int resolution, double radius, double height)
{
  using namespace test_surfaces;
  const char* caller = "make_cylinder";
  check_resolution(caller, resolution, 3);
  check_positive(caller, "radius", radius);
  check_positive(caller, "height", height);
  const double edge = 2 * pi * radius / resolution;
  check_face_budget(caller, resolution, 2. * resolution * (height / (equilateral_height * edge) + 1));
  return cylinder_soup(radius, height, resolution);
}

CGAL_SMA_COMPILED_FUNCTION Triangle_soup
checked_sphere_with_holes_soup(int holes, int resolution, double radius)
{
  using namespace test_surfaces;
  const char* caller = "make_sphere_with_holes";
  check_hole_count(caller, holes, 500);
  check_resolution(caller, resolution, 1);
  check_positive(caller, "radius", radius);
  check_face_budget(caller, resolution, faces_covering(4 * pi, sphere_edge(resolution)));
  const Cap_layout layout = cap_layout(holes);
  check_hole_size(caller, holes, resolution, 2 * pi * std::sin(layout.angular_radius),
                  sphere_edge(resolution) * resolution);
  return sphere_with_holes_soup(layout, resolution, radius);
}

CGAL_SMA_COMPILED_FUNCTION Triangle_soup
checked_torus_with_holes_soup(int holes, int resolution, double R, double r)
{
  using namespace test_surfaces;
  const char* caller = "make_torus_with_holes";
  check_hole_count(caller, holes, std::numeric_limits<int>::max());
  check_torus_radii(caller, R, r);
  check_resolution(caller, resolution, 3);
  const double edge = torus_edge(r, resolution);
  check_face_budget(caller, resolution, faces_covering(4 * pi * pi * R * r, edge));
  const Torus_cell cell{{R, r}, holes};
  check_hole_size(caller, holes, resolution, cell.hole_perimeter(), edge * resolution);
  return torus_with_holes_soup(cell, resolution);
}

CGAL_SMA_COMPILED_FUNCTION Triangle_soup
checked_cone_soup(double half_apex_angle, int resolution, double slant_length)
{
  using namespace test_surfaces;
  const char* caller = "make_cone";
  if (!(half_apex_angle > 0 && half_apex_angle < pi / 2))
    internal::throw_input_error(Error_kind::bad_parameter, caller,
                                ": half_apex_angle must be in the open interval (0, pi/2) radians (got ",
                                shown(half_apex_angle), ")");
  check_resolution(caller, resolution, 2);
  check_positive(caller, "slant_length", slant_length);
  check_face_budget(caller, resolution,
                    6. * resolution * resolution * std::sin(half_apex_angle) + 6. * resolution);
  return cone_soup(std::sin(half_apex_angle), std::cos(half_apex_angle), slant_length, resolution);
}

} // namespace compiled
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_TEST_SURFACE_SOUPS_IMPL_H
