// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_BIJECTIVITY_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_BIJECTIVITY_H

// Exact certification that a piecewise-linear map of a bordered mesh into the plane is a
// bijection onto its image (the property Theorem 10 of the thesis, Section 4.5.1, promises for
// convex-combination maps onto a convex border; Proposition 15 for k convex boundaries).
//
// Argument (degree theory): for a point y of the plane off the image of the edges, the number of
// triangles covering y, counted with the sign of their orientation, equals the winding number of
// the image of the oriented boundary around y. If every triangle is positively oriented, every
// boundary loop is a simple curve, and the loops are pairwise disjoint, the winding number is the
// number of loops, oriented with the domain on their left, that turn anticlockwise around y minus
// those that turn clockwise; it is 0 or 1 everywhere exactly when one loop (the outer one) turns
// anticlockwise and the others clockwise. Then every point is covered at most once: a bijection.
// Every test is an exact predicate of the kernel: `orientation` of the UV triangles, segment
// intersection of the boundary edges, and the orientation of each loop at its lexicographically
// smallest vertex.

#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace parameterization {

template <class Point_2>
bool is_finite_point(const Point_2& p)
{
  return std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y()));
}

/// Do the closed boundary segments (a, b) and (c, d) meet at a point other than a shared end
/// vertex? `shared` tells that b == c as vertices of the mesh (consecutive segments).
template <class K>
bool boundary_segments_conflict(const typename K::Point_2& a, const typename K::Point_2& b,
                                const typename K::Point_2& c, const typename K::Point_2& d,
                                bool shared_bc, bool shared_da)
{
  if (shared_bc && shared_da) // a loop of two edges: they only share their ends
    return a == b || CGAL::orientation(a, b, d) == CGAL::COLLINEAR;
  if (shared_bc) // (a,b) then (b,d): conflict when they fold back onto each other
    return CGAL::orientation(a, b, d) == CGAL::COLLINEAR &&
           !CGAL::collinear_are_strictly_ordered_along_line(a, b, d);
  if (shared_da) // (a,b) and (c,a)
    return CGAL::orientation(c, a, b) == CGAL::COLLINEAR &&
           !CGAL::collinear_are_strictly_ordered_along_line(c, a, b);
  return CGAL::do_intersect(typename K::Segment_2(a, b), typename K::Segment_2(c, d));
}

} // namespace parameterization
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_BIJECTIVITY_H
