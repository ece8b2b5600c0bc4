// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_TRIANGLE_SOUP_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_TRIANGLE_SOUP_H

// Shared plumbing of the test-surface generators: every generator first builds a triangle soup
// in doubles (its connectivity decided combinatorially, never by merging close points), then
// copies it into the user's mesh with the point type of the user's vertex point map. The
// parameter checks every generator runs at entry live here too.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>
#include <CGAL/Surface_mesh_analysis/internal/vector_3_helpers.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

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

/// Points and consistently oriented triangles (indices into `points`).
struct Triangle_soup
{
  std::vector<Vec3> points;
  std::vector<std::array<std::size_t, 3>> triangles;

  std::size_t add_point(const Vec3& p)
  {
    points.push_back(p);
    return points.size() - 1;
  }
  void add_triangle(std::size_t a, std::size_t b, std::size_t c) { triangles.push_back({a, b, c}); }
};

/// Empties `tm`. `CGAL::clear()` calls `Surface_mesh::clear()`, which also removes the property
/// maps the user added, among them possibly the vertex point map we are about to write through:
/// for a mesh that can, we keep the property maps.
template <class TriangleMesh>
auto clear_keeping_property_maps(TriangleMesh& tm, int) -> decltype(tm.clear_without_removing_property_maps())
{
  tm.clear_without_removing_property_maps();
}

template <class TriangleMesh>
void clear_keeping_property_maps(TriangleMesh& tm, long)
{
  CGAL::clear(tm);
}

/// Clears `tm` and fills it with `soup`, converting the points to the value type of the vertex
/// point map of `np` (default: the mesh's internal one).
template <class TriangleMesh, class NamedParameters>
void fill_mesh(const Triangle_soup& soup, TriangleMesh& tm, const NamedParameters& np)
{
  using Vertex_point_map = typename GetVertexPointMap<TriangleMesh, NamedParameters>::type;
  using Point = typename boost::property_traits<Vertex_point_map>::value_type;
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for (const Vec3& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  clear_keeping_property_maps(tm, 0);
  Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.triangles, tm,
                                                        parameters::default_values(), np);
}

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
