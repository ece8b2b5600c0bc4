// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TRIANGLE_SOUP_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TRIANGLE_SOUP_H

// A triangle soup in doubles and its copy into the user's mesh: what the test-surface
// generators and the reader produce before the mesh type comes in.

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {

/// Points and consistently oriented triangles (indices into `points`).
struct Triangle_soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;

  std::size_t add_point(const std::array<double, 3>& p)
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
  for (const auto& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  clear_keeping_property_maps(tm, 0);
  Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.triangles, tm,
                                                        parameters::default_values(), np);
}

} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TRIANGLE_SOUP_H
