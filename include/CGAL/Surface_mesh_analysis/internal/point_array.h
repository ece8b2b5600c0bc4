// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_POINT_ARRAY_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_POINT_ARRAY_H

// The conversion of a kernel point or vector (any number type) to three doubles, for the parts
// of the package that compute in plain doubles (statistics, pictures, linear systems).

#include <CGAL/number_utils.h>

#include <array>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {

// (x, y, z) of `p` rounded to doubles; `P` has x(), y(), z() (Point_3, Vector_3 of any kernel).
template <class P>
std::array<double, 3> to_array(const P& p)
{
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_POINT_ARRAY_H
