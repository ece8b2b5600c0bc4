// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_IO_INTERNAL_POLYGON_TRIANGULATION_H
#define CGAL_SURFACE_MESH_ANALYSIS_IO_INTERNAL_POLYGON_TRIANGULATION_H

// The triangulation of the polygons of a file, decided exactly. CGAL's
// Polygon_mesh_processing::triangulate_faces() projects a face on a plane and runs a 2D
// constrained Delaunay triangulation, whose assertions fire (or, without assertions, whose result
// is undefined) when the projection is not a simple polygon: a non-convex face whose projection
// folds, two corners projected on one point, a side that overlaps another. Here a polygon is
// triangulated by ear clipping in a projection on a coordinate plane that is checked first to be
// simple; projecting drops a coordinate, so the projected points are the file's doubles and every
// orientation below is CGAL's exact predicate:
//  - a polygon whose projection on one of the three coordinate planes is simple is cut into
//    triangles of positive area (their projections have positive area), oriented as the polygon,
//    whose sides are the polygon's sides and diagonals inside it;
//  - a polygon that is not planar and has no simple projection (a strongly curved face, such as
//    the faces of a dual mesh) is cut as a fan from the first corner whose triangles have positive
//    area in 3D (exact collinearity) and whose diagonals are no edge of the soup yet;
//  - anything else is refused with a reason that names the polygon: a planar polygon whose sides
//    cross or overlap, a polygon no fan of which has triangles of positive area, a polygon whose
//    only triangulation found repeats an edge another face has.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace IO {
namespace internal {

/// Polygons of more corners than this are refused: the simplicity check and the ear clipping
/// take a time quadratic in the number of corners.
constexpr std::size_t max_triangulated_polygon_corners = 10000;

/// The undirected edges of a soup, sorted, for "is this diagonal an edge already?" queries;
/// the diagonals of the polygons cut so far are added to them.
class Soup_edges
{
public:
  template <class PolygonRange>
  explicit Soup_edges(const PolygonRange& polygons)
  {
    for (const auto& polygon : polygons)
      for (std::size_t i = 0; i < polygon.size(); ++i)
        edges_.push_back(key(std::size_t(polygon[i]), std::size_t(polygon[(i + 1) % polygon.size()])));
    std::sort(edges_.begin(), edges_.end());
    edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
  }

  bool contains(std::size_t a, std::size_t b) const
  {
    const Key k = key(a, b);
    return std::binary_search(edges_.begin(), edges_.end(), k) || diagonals_.count(k) > 0;
  }

  void add(std::size_t a, std::size_t b) { diagonals_.insert(key(a, b)); }

private:
  using Key = std::pair<std::size_t, std::size_t>;
  static Key key(std::size_t a, std::size_t b) { return a < b ? Key(a, b) : Key(b, a); }
  std::vector<Key> edges_;
  std::set<Key> diagonals_;
};

/// The corner `i` of a polygon projected on the coordinate plane that drops `axis`; the two
/// coordinates kept are in cyclic order (y z, z x, x y), so that the projection of a polygon has
/// the orientation of the sign of its normal's `axis` component.
inline Epick::Point_2 projected_corner(const Epick::Point_3& p, int axis)
{
  switch (axis) {
    case 0: return Epick::Point_2(p.y(), p.z());
    case 1: return Epick::Point_2(p.z(), p.x());
    default: return Epick::Point_2(p.x(), p.y());
  }
}

/// Whether the closed polygon `q` is simple: no side of zero length, two consecutive sides that
/// meet only at their common corner, two other sides that do not meet. Exact. When it is not,
/// `first` and `second` are the indices of two sides (side i goes from corner i to corner i + 1)
/// that meet where they should not.
inline bool is_simple_polygon(const std::vector<Epick::Point_2>& q, std::size_t& first, std::size_t& second)
{
  const std::size_t n = q.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = q[i];
    const auto& b = q[(i + 1) % n];
    const auto& c = q[(i + 2) % n];
    if (a == b) {
      first = second = i;
      return false;
    }
    // consecutive sides ab and bc: they overlap when c is on the line ab and not beyond b
    if (CGAL::orientation(a, b, c) == CGAL::COLLINEAR && !CGAL::collinear_are_strictly_ordered_along_line(a, b, c)) {
      first = i;
      second = (i + 1) % n;
      return false;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Epick::Segment_2 s(q[i], q[(i + 1) % n]);
    // sides i and j with j not next to i (j >= i + 2, and not side n - 1 when i is 0)
    for (std::size_t j = i + 2; j < n && !(i == 0 && j == n - 1); ++j)
      if (CGAL::do_intersect(s, Epick::Segment_2(q[j], q[(j + 1) % n]))) {
        first = i;
        second = j;
        return false;
      }
  }
  return true;
}

/// Ear clipping of the simple polygon `q` (at least 3 corners), whose orientation is `turn`
/// (`CGAL::LEFT_TURN` when counterclockwise). Appends triangles of corner positions (indices into
/// `q`) in the polygon's orientation. An ear is a corner where the polygon turns strictly as a
/// whole does and whose closed triangle with its two neighbours holds no other remaining corner;
/// a simple polygon of four or more corners always has one (the leaves of the dual tree of any
/// triangulation of it with triangles of positive area), so this ends with n - 2 triangles of
/// positive area. Only an ear whose diagonal `is_free(a, b)` says is no edge yet is clipped;
/// false when every ear left has a diagonal that is an edge already.
template <class Is_free>
bool clip_ears(const std::vector<Epick::Point_2>& q, CGAL::Orientation turn, Is_free is_free,
               std::vector<std::array<std::size_t, 3>>& triangles)
{
  const std::size_t n = q.size();
  std::vector<std::size_t> next(n), prev(n);
  for (std::size_t i = 0; i < n; ++i) {
    next[i] = (i + 1) % n;
    prev[i] = (i + n - 1) % n;
  }
  const CGAL::Orientation against = CGAL::Orientation(-int(turn));
  auto is_ear = [&](std::size_t i) {
    const std::size_t a = prev[i], c = next[i];
    if (CGAL::orientation(q[a], q[i], q[c]) != turn)
      return false;
    for (std::size_t r = next[c]; r != a; r = next[r])
      if (CGAL::orientation(q[a], q[i], q[r]) != against && CGAL::orientation(q[i], q[c], q[r]) != against &&
          CGAL::orientation(q[c], q[a], q[r]) != against)
        return false;
    return true;
  };
  std::vector<char> ear(n);
  for (std::size_t i = 0; i < n; ++i)
    ear[i] = is_ear(i);
  std::size_t remaining = n, cursor = 0;
  // the first marked ear from the cursor whose diagonal is free, or n
  auto free_ear = [&]() {
    std::size_t i = cursor;
    for (std::size_t k = 0; k < remaining; ++k, i = next[i])
      if (ear[i] && is_free(prev[i], next[i]))
        return i;
    return n;
  };
  while (remaining > 3) {
    std::size_t chosen = free_ear();
    if (chosen == n) {
      // Clipping a tip updates its two neighbours only; a tip inside the triangle of another corner
      // hid that corner's ear, which a full update finds.
      std::size_t i = cursor;
      for (std::size_t k = 0; k < remaining; ++k, i = next[i])
        ear[i] = is_ear(i);
      chosen = free_ear();
    }
    if (chosen == n)
      return false; // a simple polygon has ears: all of them have a diagonal that is an edge already
    const std::size_t a = prev[chosen], c = next[chosen];
    triangles.push_back({a, chosen, c});
    next[a] = c;
    prev[c] = a;
    --remaining;
    ear[a] = is_ear(a);
    ear[c] = is_ear(c);
    cursor = c;
  }
  const std::size_t a = cursor, b = next[a], c = next[b];
  if (CGAL::orientation(q[a], q[b], q[c]) != turn)
    return false; // cannot happen for a simple polygon
  triangles.push_back({a, b, c});
  return true;
}

/// The orientation of the simple polygon `q`: its turn at the lexicographically smallest corner,
/// which is strictly convex.
inline CGAL::Orientation simple_polygon_orientation(const std::vector<Epick::Point_2>& q)
{
  const std::size_t n = q.size();
  const std::size_t m = std::size_t(std::min_element(q.begin(), q.end()) - q.begin());
  return CGAL::orientation(q[(m + n - 1) % n], q[m], q[(m + 1) % n]);
}

/// Triangulates polygon `index` of a soup (at least four corners, no two at the same point, not
/// all on one line, as the reader checked before) and appends its triangles, as indices into
/// `points`, to `triangles`; `edges` holds the soup's edges and gets the diagonals. Throws
/// Invalid_input (invalid_polygon) naming the polygon when it cannot be triangulated into
/// triangles of positive area without repeating an edge (see the top of this file).
template <class Polygon>
void triangulate_polygon(const std::vector<Epick::Point_3>& points, const Polygon& polygon, std::size_t index,
                         Soup_edges& edges, std::vector<std::array<std::size_t, 3>>& triangles)
{
  const std::size_t n = polygon.size();
  const std::string name = "polygon " + std::to_string(index);
  auto vertex = [&](std::size_t corner) { return std::size_t(polygon[corner % n]); };
  auto corner_point = [&](std::size_t corner) -> const Epick::Point_3& { return points[vertex(corner)]; };
  auto refuse = [&](const std::string& why) {
    throw Invalid_input(Error_kind::invalid_polygon, name + " cannot be triangulated: " + why);
  };
  if (n > max_triangulated_polygon_corners)
    refuse("it has " + std::to_string(n) + " corners; polygons of more than " +
           std::to_string(max_triangulated_polygon_corners) + " corners are not triangulated");
  auto is_free = [&](std::size_t a, std::size_t b) { return !edges.contains(vertex(a), vertex(b)); };
  auto side = [&](std::size_t s) {
    return "from vertex " + std::to_string(vertex(s)) + " to vertex " + std::to_string(vertex(s + 1));
  };

  // the axes, the one the (Newell) normal is closest to first: an order only, each is checked
  std::array<double, 3> normal = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = corner_point(i);
    const auto& b = corner_point(i + 1);
    normal[0] += (a.y() - b.y()) * (a.z() + b.z());
    normal[1] += (a.z() - b.z()) * (a.x() + b.x());
    normal[2] += (a.x() - b.x()) * (a.y() + b.y());
  }
  std::array<int, 3> axes = {0, 1, 2};
  std::stable_sort(axes.begin(), axes.end(),
                   [&](int a, int b) { return std::abs(normal[std::size_t(a)]) > std::abs(normal[std::size_t(b)]); });

  std::vector<Epick::Point_2> q(n);
  bool found_simple = false, taken_diagonal = false;
  std::vector<std::array<std::size_t, 3>> cut;
  for (std::size_t a = 0; a < 3 && !found_simple; ++a) {
    for (std::size_t i = 0; i < n; ++i)
      q[i] = projected_corner(corner_point(i), axes[a]);
    std::size_t s = 0, t = 0;
    if (!is_simple_polygon(q, s, t))
      continue;
    found_simple = true;
    cut.clear();
    if (!clip_ears(q, simple_polygon_orientation(q), is_free, cut)) {
      taken_diagonal = true;
      cut.clear();
    }
  }

  if (cut.empty()) {
    // Planar: the polygon itself is not simple, in its plane, or its only cut repeats an edge.
    std::size_t c = 2;
    while (c < n && CGAL::collinear(corner_point(0), corner_point(1), corner_point(c)))
      ++c;
    bool planar = true;
    for (std::size_t d = 0; d < n && planar && c < n; ++d)
      planar = CGAL::coplanar(corner_point(0), corner_point(1), corner_point(c), corner_point(d));
    if (planar && !found_simple) {
      // the sides that meet, in a projection that is one to one on the polygon's plane: one in
      // which the corners 0, 1 and c do not project on a line
      int axis = 0;
      while (axis < 2 && CGAL::collinear(projected_corner(corner_point(0), axis), projected_corner(corner_point(1), axis),
                                         projected_corner(corner_point(c), axis)))
        ++axis;
      for (std::size_t i = 0; i < n; ++i)
        q[i] = projected_corner(corner_point(i), axis);
      std::size_t s = 0, t = 0;
      is_simple_polygon(q, s, t);
      refuse("it is not simple: its side " + side(s) + " and its side " + side(t) +
             (t == (s + 1) % n ? " overlap" : " intersect"));
    }
    if (planar)
      refuse("each way of cutting it found repeats an edge that another face has already");
    // not planar: a fan in 3D
    for (std::size_t apex = 0; apex < n && cut.empty(); ++apex) {
      bool ok = true;
      for (std::size_t k = 1; k + 1 < n && ok; ++k)
        ok = !CGAL::collinear(corner_point(apex), corner_point(apex + k), corner_point(apex + k + 1)) &&
             (k == 1 || is_free(apex, apex + k));
      if (!ok)
        continue;
      for (std::size_t k = 1; k + 1 < n; ++k)
        cut.push_back({apex, (apex + k) % n, (apex + k + 1) % n});
    }
    if (cut.empty()) {
      if (taken_diagonal)
        refuse("each way of cutting it found repeats an edge that another face has already");
      refuse("it is not planar, its projections on the coordinate planes are not simple polygons, and no fan "
             "of its corners has triangles of positive area with diagonals that are not edges already");
    }
  }
  for (const auto& t : cut) {
    triangles.push_back({vertex(t[0]), vertex(t[1]), vertex(t[2])});
    for (std::size_t e = 0; e < 3; ++e) {
      const std::size_t u = t[e], w = t[(e + 1) % 3];
      if ((u + 1) % n != w && (w + 1) % n != u)
        edges.add(vertex(u), vertex(w));
    }
  }
}

} // namespace internal
} // namespace IO
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_IO_INTERNAL_POLYGON_TRIANGULATION_H
