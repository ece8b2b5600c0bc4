// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_TRIANGLE_SOUP_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_TRIANGLE_SOUP_H

// Shared plumbing of the test-surface generators: every generator first builds a triangle soup
// in doubles (internal/triangle_soup.h; its connectivity decided combinatorially, never by
// merging close points), then copies it into the user's mesh with the point type of the user's
// vertex point map. The parameter checks every generator runs at entry live here too.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>
#include <CGAL/Surface_mesh_analysis/internal/triangle_soup.h>
#include <CGAL/Surface_mesh_analysis/internal/vector_3_helpers.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace test_surfaces {

constexpr double pi = 3.14159265358979323846;

using Vec2 = std::array<double, 2>;
CGAL_SMA_USE_VECTOR_3_HELPERS;

// ------------------------------------------------------------------ parameter checks

/// `value` with 6 significant digits: messages show "0.4", not "0.40000000000000002".
inline std::string shown(double value)
{
  std::ostringstream out;
  out << value;
  return out.str();
}

/// More faces than this is taken as a mistake (a resolution meant for another generator, a
/// negative number converted to a huge one) rather than a request: it would need gigabytes.
constexpr double max_faces = 1e7;

inline void check_resolution(const char* caller, int resolution, int minimum)
{
  if (resolution < minimum)
    throw_input_error(Error_kind::bad_parameter, caller, ": resolution must be at least ", minimum,
                      " (got ", resolution, ")");
}

/// `value` must be a finite positive number (NaN fails too).
inline void check_positive(const char* caller, const char* name, double value)
{
  if (!(value > 0) || !std::isfinite(value))
    throw_input_error(Error_kind::bad_parameter, caller, ": ", name,
                      " must be a finite positive number (got ", shown(value), ")");
}

inline void check_face_budget(const char* caller, int resolution, double estimated_faces)
{
  if (!(estimated_faces <= max_faces))
    throw_input_error(Error_kind::bad_parameter, caller, ": resolution ", resolution,
                      " would make about ", shown(estimated_faces), " faces, more than the limit of ",
                      shown(max_faces), "; use a smaller resolution");
}

/// A ring torus needs 0 < r < R.
inline void check_torus_radii(const char* caller, double R, double r)
{
  check_positive(caller, "R", R);
  check_positive(caller, "r", r);
  if (!(r < R))
    throw_input_error(Error_kind::bad_parameter, caller, ": the tube radius r must be smaller than ",
                      "the major radius R (got R = ", shown(R), ", r = ", shown(r), ")");
}

inline void check_hole_count(const char* caller, int holes, int maximum)
{
  if (holes < 1)
    throw_input_error(Error_kind::bad_parameter, caller, ": the number of holes must be at least 1 (got ",
                      holes, ")");
  if (holes > maximum)
    throw_input_error(Error_kind::bad_parameter, caller, ": at most ", maximum, " holes are supported (got ",
                      holes, ")");
}

/// Fewest edges on a hole's boundary: an octagon is the coarsest polygon we still call round.
constexpr int min_hole_edges = 8;

/// Each hole boundary, of length `hole_perimeter`, must get `min_hole_edges` edges of the length
/// `edge_times_resolution / resolution` the generator uses.
inline void check_hole_size(const char* caller, int holes, int resolution, double hole_perimeter,
                            double edge_times_resolution)
{
  const double edges = hole_perimeter * resolution / edge_times_resolution;
  if (edges < min_hole_edges)
    throw_input_error(Error_kind::bad_parameter, caller, ": with ", holes, " holes at resolution ",
                      resolution, " each hole boundary would have about ", shown(std::floor(edges)),
                      " edges; at least ", min_hole_edges, " are needed: use resolution ",
                      shown(std::ceil(min_hole_edges * edge_times_resolution / hole_perimeter)),
                      " or more, or fewer holes");
}

/// Faces of about equilateral triangles of edge `edge` covering `area`.
inline double faces_covering(double area, double edge) { return area / (std::sqrt(3.) / 4 * edge * edge); }

} // namespace test_surfaces
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_TRIANGLE_SOUP_H
