// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_LEVEL_FUNCTION_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_LEVEL_FUNCTION_H

// The level function g of a patch whose iso-contours are the sections of its skeleton (thesis
// Section 5.1, "the skeletal line is achieved by joining the barycenters of the iso-curves with
// respect to f(x) := ||phi(x)||_2 (resp. pr_2(phi(x)))"):
//  - cone: phi = the convex-combination map of the disk onto the circle of centre (1/2, 1/2) and
//    radius 1/2 (parameterize_disk), g = |phi - c| / R, c the disk's centre or phi(p) of a
//    chosen vertex p, R the smallest |phi(v) - c| over the boundary vertices: the circles
//    S(c, r R), 0 < r < 1, lie inside the domain;
//  - cylinder: g = t of the unit square (annulus) map with t = 0 on the shorter boundary and
//    t = 1 on the longer one: every inner vertex is the convex combination of its neighbours
//    (the same weights as the disk map). The thesis cuts the cylinder and fixes t along the cut
//    sides l2, l4 of the square; t is continuous across the cut, so we solve it without the cut:
//    t is then the discrete harmonic-like function of the two boundaries, with no interior
//    extremum for positive weights (maximum principle), and does not depend on where a cut is.

#include <CGAL/Surface_mesh_analysis/convex_combination_parameterization.h>
#include <CGAL/Surface_mesh_analysis/internal/deformation/sections.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace deformation {

/// The patch as a mesh of its own: the triangles, the points as doubles, the boundary loops.
template <class K>
struct Patch_copy
{
  CGAL::Surface_mesh<typename K::Point_3> mesh;
  std::vector<std::size_t> to_input;         // copy vertex -> input vertex index
  std::vector<std::size_t> to_input_face;    // copy face -> input face index
  std::vector<Vec3> points;                  // copy vertex -> point
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::vector<std::size_t>> loops; // boundary loops (copy vertex indices)
  std::vector<double> loop_length;
};

/// The level function, and what the first node is made of.
struct Level_function
{
  std::vector<double> g;     // by copy vertex, in [0, 1] up to the clamp of the caller
  std::vector<std::size_t> first_loop, last_loop; // cylinder: the loops at g = 0 and g = 1
  Vec3 first_point{{0, 0, 0}}; // cone: phi^-1(c), the first node
  std::array<double, 2> center{{0.5, 0.5}}; // cone: c
  double radius = 1;          // cone: R
  bool bijective = true;      // the disk map (cone) is a certified bijection
};

template <class K>
std::vector<typename K::Point_2> disk_map(const Patch_copy<K>& patch, const Convex_combination_options& map,
                                          bool& bijective)
{
  std::vector<typename K::Point_2> uv(patch.mesh.number_of_vertices());
  Convex_combination_options options = map;
  options.border = Border_shape::circle;
  const auto report = parameterize_disk(patch.mesh, CGAL::make_property_map(uv), options);
  bijective = report.certification.bijective;
  return uv;
}

/// phi^-1(c): the point of the face whose UV triangle contains c (exact orientation tests; a
/// face of either orientation), by barycentric interpolation; false when no face contains c.
template <class K>
bool locate_center(const Patch_copy<K>& patch, const std::vector<typename K::Point_2>& uv,
                   const typename K::Point_2& c, Vec3& point)
{
  CGAL_SMA_USE_VECTOR_3_HELPERS;
  for (const auto& t : patch.triangles) {
    const auto o0 = CGAL::orientation(uv[t[1]], uv[t[2]], c), o1 = CGAL::orientation(uv[t[2]], uv[t[0]], c),
               o2 = CGAL::orientation(uv[t[0]], uv[t[1]], c);
    const bool inside = (o0 != CGAL::NEGATIVE && o1 != CGAL::NEGATIVE && o2 != CGAL::NEGATIVE) ||
                        (o0 != CGAL::POSITIVE && o1 != CGAL::POSITIVE && o2 != CGAL::POSITIVE);
    const double area = CGAL::to_double(CGAL::area(uv[t[0]], uv[t[1]], uv[t[2]]));
    if (!inside || area == 0)
      continue;
    const double w0 = CGAL::to_double(CGAL::area(c, uv[t[1]], uv[t[2]])) / area;
    const double w1 = CGAL::to_double(CGAL::area(uv[t[0]], c, uv[t[2]])) / area;
    const double w2 = 1 - w0 - w1;
    point = w0 * patch.points[t[0]] + w1 * patch.points[t[1]] + w2 * patch.points[t[2]];
    return true;
  }
  return false;
}

/// The cone's g; `center_vertex` is a copy vertex or -1 for the disk's centre.
template <class K>
Level_function cone_levels(const Patch_copy<K>& patch, const Convex_combination_options& map,
                           std::size_t center_vertex)
{
  Level_function f;
  const auto uv = disk_map(patch, map, f.bijective);
  typename K::Point_2 c(0.5, 0.5);
  if (center_vertex != std::size_t(-1)) {
    c = uv[center_vertex];
    f.first_point = patch.points[center_vertex];
  } else if (!locate_center(patch, uv, c, f.first_point)) {
    f.bijective = false;
    return f;
  }
  f.center = {{CGAL::to_double(c.x()), CGAL::to_double(c.y())}};
  const auto distance = [&](std::size_t v) {
    return std::hypot(CGAL::to_double(uv[v].x()) - f.center[0], CGAL::to_double(uv[v].y()) - f.center[1]);
  };
  f.radius = std::numeric_limits<double>::infinity();
  for (std::size_t v : patch.loops.front())
    f.radius = std::min(f.radius, distance(v));
  for (std::size_t v = 0; v < uv.size(); ++v)
    f.g.push_back(distance(v) / f.radius);
  return f;
}

/// The cylinder's g = t: 0 on the shorter boundary, 1 on the longer (the first loop on a tie).
template <class K>
Level_function cylinder_levels(const Patch_copy<K>& patch, const Convex_combination_options& map,
                               const char* caller)
{
  Level_function f;
  const std::size_t top = patch.loop_length[1] > patch.loop_length[0] ? 1 : 0;
  f.first_loop = patch.loops[1 - top];
  f.last_loop = patch.loops[top];
  const std::size_t n = patch.mesh.number_of_vertices();
  std::vector<parameterization::Uv> uv(n, parameterization::Uv{0., 0.});
  std::vector<char> fixed(n, 0);
  for (std::size_t v : f.last_loop)
    uv[v] = {1., 0.};
  for (std::size_t v : f.first_loop)
    fixed[v] = 1;
  for (std::size_t v : f.last_loop)
    fixed[v] = 1;
  parameterization::solve_convex_combination(patch.mesh, get(CGAL::vertex_point, patch.mesh),
                                             get(CGAL::vertex_index, patch.mesh), fixed, uv, map, caller);
  for (const auto& p : uv)
    f.g.push_back(std::isfinite(p[0]) ? std::clamp(p[0], 0.0, 1.0) : 0.0);
  return f;
}

} // namespace deformation
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_LEVEL_FUNCTION_H
