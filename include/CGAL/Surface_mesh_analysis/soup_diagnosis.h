// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_SOUP_DIAGNOSIS_H
#define CGAL_SURFACE_MESH_ANALYSIS_SOUP_DIAGNOSIS_H

/// \file soup_diagnosis.h
/// Every problem of a polygon soup at once, instead of the first one as an exception: what
/// `check_polygon_soup()` would reject (invalid polygons, non-finite points, non-manifold edges
/// and vertices, one-sided or inconsistently oriented surfaces) and what a mesh merely should
/// not have (isolated points, degenerate or duplicate polygons), each class with its count and
/// the indices of its first elements in the soup, which are the indices of the file it was read
/// from. `sma info --lenient` prints it.

#include <CGAL/Surface_mesh_analysis/internal/polygon_soup_checks.h>

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// An edge of a soup as the indices of its two points, the smaller first.
using Soup_edge = std::array<std::size_t, 2>;

/// One class of problem of a soup: how many elements have it, and the first of them (at most
/// `Soup_diagnosis::max_listed`, in increasing order of index unless the class says otherwise).
template <class Element>
struct Soup_problem
{
  std::size_t count = 0;       ///< number of elements of the class
  std::vector<Element> first;  ///< the first elements found, in increasing order

  /// Counts `e` and lists it while fewer than `max_listed` are.
  /// \param e the element
  /// \param max_listed how many elements are listed at most
  void add(const Element& e, std::size_t max_listed)
  {
    ++count;
    if (first.size() < max_listed)
      first.push_back(e);
  }
};

/// One connected component of a soup: polygons joined through shared edges (whatever the number
/// of polygons on the edge), numbered in the order of their first polygon.
struct Soup_component
{
  std::size_t polygons = 0;        ///< valid polygons in the component
  std::size_t first_polygon = 0;   ///< the smallest polygon index of the component
  /// False when the orientations propagated across its manifold edges (those of exactly two
  /// polygons) contradict each other, as on a Moebius strip.
  bool orientable = true;
};

/// What `diagnose_polygon_soup()` found. Polygon and point indices are those of the soup.
///
/// A polygon is *valid* when it has at least three vertices, all in range, none repeated; only
/// valid polygons enter the edge, vertex, component and geometric analyses, so that every other
/// class is well defined.
struct Soup_diagnosis
{
  std::size_t max_listed = 10;     ///< how many elements each class lists at most
  std::size_t points = 0;          ///< points of the soup
  std::size_t polygons = 0;        ///< polygons of the soup
  std::size_t valid_polygons = 0;  ///< polygons that are valid (see above)
  std::size_t used_points = 0;     ///< points of at least one valid polygon
  std::size_t edges = 0;           ///< distinct edges of the valid polygons

  /// Polygons with fewer than three vertices.
  Soup_problem<std::size_t> short_polygons;
  /// Polygons that visit a point twice.
  Soup_problem<std::size_t> repeated_vertices;
  /// Polygons that name a point index that does not exist.
  Soup_problem<std::size_t> out_of_range_indices;
  /// Points with a NaN or infinite coordinate.
  Soup_problem<std::size_t> non_finite_points;
  /// Points that no polygon names.
  Soup_problem<std::size_t> isolated_points;
  /// Valid polygons with finite points whose corners all lie on one line (a triangle of three
  /// collinear points), decided by the exact predicate `collinear` of the points' kernel.
  Soup_problem<std::size_t> degenerate_polygons;
  /// Valid polygons with the same set of points as a polygon of smaller index.
  Soup_problem<std::size_t> duplicate_polygons;
  /// Edges of more than two valid polygons.
  Soup_problem<Soup_edge> non_manifold_edges;
  /// Points whose corners form more than one fan, corners being joined across manifold edges
  /// only: a pinch (bowtie) point, and the ends of a non-manifold edge.
  Soup_problem<std::size_t> non_manifold_vertices;
  /// Edges of exactly two polygons that traverse them in the same direction.
  Soup_problem<Soup_edge> inconsistently_oriented_edges;
  /// Components that are not orientable, each listed, in the order of the components, by the
  /// smallest polygon at which the propagated orientations contradicted each other.
  Soup_problem<std::size_t> non_orientable_components;
  /// Edges of exactly one valid polygon (not a problem: the border of an open surface).
  Soup_problem<Soup_edge> boundary_edges;

  /// The connected components, in the order of their first polygon.
  std::vector<Soup_component> components;

  /// \returns true when every polygon is valid and every edge and vertex is manifold; isolated
  /// points do not make a soup non-manifold
  bool is_manifold() const
  {
    return short_polygons.count == 0 && repeated_vertices.count == 0 &&
           out_of_range_indices.count == 0 && non_manifold_edges.count == 0 &&
           non_manifold_vertices.count == 0;
  }

  /// Whether every component is orientable; no value when the soup is not manifold, where
  /// orientability is not defined. An inconsistent orientation of an orientable surface
  /// (fixable by reorienting polygons) leaves it orientable.
  /// \returns whether every component is orientable, or no value
  std::optional<bool> is_orientable() const
  {
    if (!is_manifold())
      return std::nullopt;
    return non_orientable_components.count == 0;
  }

  /// χ = V − E + F of the complex of the valid polygons (V counts used points). It is a
  /// topological invariant of any polygon complex, manifold or not.
  /// \returns χ
  long euler_characteristic() const
  {
    return long(used_points) - long(edges) + long(valid_polygons);
  }
};

namespace internal {

inline std::size_t find_soup_root(std::vector<std::size_t>& parent, std::size_t i)
{
  while (parent[i] != i)
    i = parent[i] = parent[parent[i]];
  return i;
}

/// Classifies each polygon (short, out of range, repeated vertex) and marks the used points;
/// returns the validity of each polygon.
template <class PolygonRange>
std::vector<bool> diagnose_soup_polygons(const PolygonRange& polygons, Soup_diagnosis& d)
{
  std::vector<bool> valid(polygons.size(), false), referenced(d.points, false),
      used(d.points, false);
  std::vector<std::size_t> sorted;
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    const auto& polygon = polygons[p];
    bool in_range = true;
    for (auto i : polygon) {
      if (std::size_t(i) < d.points)
        referenced[std::size_t(i)] = true;
      else
        in_range = false;
    }
    sorted.assign(polygon.begin(), polygon.end());
    std::sort(sorted.begin(), sorted.end());
    const bool repeats = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
    if (polygon.size() < 3)
      d.short_polygons.add(p, d.max_listed);
    if (!in_range)
      d.out_of_range_indices.add(p, d.max_listed);
    if (repeats)
      d.repeated_vertices.add(p, d.max_listed);
    valid[p] = polygon.size() >= 3 && in_range && !repeats;
    if (!valid[p])
      continue;
    ++d.valid_polygons;
    for (auto i : polygon)
      used[std::size_t(i)] = true;
  }
  for (std::size_t v = 0; v < d.points; ++v) {
    if (!referenced[v])
      d.isolated_points.add(v, d.max_listed);
    d.used_points += used[v] ? 1 : 0;
  }
  return valid;
}

template <class Point>
bool is_finite_point(const Point& p)
{
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(CGAL::to_double(p[i])))
      return false;
  return true;
}

/// True when all the corners of `polygon` lie on one line (they may coincide), by the exact
/// predicate `collinear` of the points' kernel.
template <class PointRange, class Polygon>
bool is_degenerate_polygon(const PointRange& points, const Polygon& polygon)
{
  const auto& p = points[polygon[0]];
  std::size_t j = 1;
  while (j < polygon.size() && points[polygon[j]] == p)
    ++j;
  if (j == polygon.size())
    return true; // every corner at one point
  for (std::size_t k = j + 1; k < polygon.size(); ++k)
    if (!CGAL::collinear(p, points[polygon[j]], points[polygon[k]]))
      return false;
  return true;
}

template <class PointRange, class PolygonRange>
void diagnose_soup_geometry(const PointRange& points, const PolygonRange& polygons,
                            const std::vector<bool>& valid, Soup_diagnosis& d)
{
  std::vector<bool> finite(points.size());
  for (std::size_t v = 0; v < points.size(); ++v) {
    finite[v] = is_finite_point(points[v]);
    if (!finite[v])
      d.non_finite_points.add(v, d.max_listed);
  }
  // A predicate on a NaN has no answer: polygons with a non-finite point are not tested.
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    if (!valid[p])
      continue;
    const auto& polygon = polygons[p];
    if (std::all_of(polygon.begin(), polygon.end(), [&](auto i) { return finite[std::size_t(i)]; }) &&
        is_degenerate_polygon(points, polygon))
      d.degenerate_polygons.add(p, d.max_listed);
  }
}

/// Polygons with the point set of an earlier one: the sorted point lists, sorted.
template <class PolygonRange>
void diagnose_duplicate_polygons(const PolygonRange& polygons, const std::vector<bool>& valid,
                                 Soup_diagnosis& d)
{
  std::vector<std::pair<std::vector<std::size_t>, std::size_t>> keys;
  for (std::size_t p = 0; p < polygons.size(); ++p)
    if (valid[p]) {
      std::vector<std::size_t> key(polygons[p].begin(), polygons[p].end());
      std::sort(key.begin(), key.end());
      keys.emplace_back(std::move(key), p);
    }
  std::sort(keys.begin(), keys.end());
  std::vector<std::size_t> duplicates;
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first)
      duplicates.push_back(keys[i].second); // a later copy, since equal keys sort by index
  std::sort(duplicates.begin(), duplicates.end());
  for (auto p : duplicates)
    d.duplicate_polygons.add(p, d.max_listed);
}

/// The ranges [begin, end) of `uses` that are the uses of one edge.
inline std::vector<std::pair<std::size_t, std::size_t>> edge_runs(const std::vector<Edge_use>& uses)
{
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b)
      ++j;
    runs.emplace_back(i, j);
    i = j;
  }
  return runs;
}

/// Edge classes (boundary, non-manifold, same direction), in the order of their points.
inline void diagnose_soup_edges(const std::vector<Edge_use>& uses,
                                const std::vector<std::pair<std::size_t, std::size_t>>& runs,
                                Soup_diagnosis& d)
{
  d.edges = runs.size();
  for (auto [begin, end] : runs) {
    const Soup_edge edge = {uses[begin].a, uses[begin].b};
    if (end - begin == 1)
      d.boundary_edges.add(edge, d.max_listed);
    else if (end - begin > 2)
      d.non_manifold_edges.add(edge, d.max_listed);
    else if (uses[begin].forward == uses[begin + 1].forward)
      d.inconsistently_oriented_edges.add(edge, d.max_listed);
  }
}

/// Corners are joined across manifold edges; a point with corners in several groups is not
/// manifold (the fans of its polygons are not one).
template <class PolygonRange>
void diagnose_soup_vertices(const PolygonRange& polygons, const std::vector<bool>& valid,
                            const std::vector<Edge_use>& uses,
                            const std::vector<std::pair<std::size_t, std::size_t>>& runs,
                            Soup_diagnosis& d)
{
  std::vector<std::size_t> corner_point;
  for (std::size_t p = 0; p < polygons.size(); ++p)
    for (auto v : polygons[p])
      corner_point.push_back(valid[p] ? std::size_t(v) : d.points); // d.points: not a point
  std::vector<std::size_t> parent(corner_point.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  for (auto [begin, end] : runs)
    if (end - begin == 2) {
      const Edge_use& u = uses[begin];
      const Edge_use& w = uses[begin + 1];
      parent[find_soup_root(parent, u.corner_of_a)] = find_soup_root(parent, w.corner_of_a);
      parent[find_soup_root(parent, u.corner_of_b)] = find_soup_root(parent, w.corner_of_b);
    }
  const std::size_t none = corner_point.size();
  std::vector<std::size_t> root_of_point(d.points, none);
  std::vector<bool> pinched(d.points, false);
  for (std::size_t c = 0; c < corner_point.size(); ++c) {
    const std::size_t v = corner_point[c];
    if (v == d.points)
      continue;
    const std::size_t root = find_soup_root(parent, c);
    if (root_of_point[v] == none)
      root_of_point[v] = root;
    else if (root_of_point[v] != root)
      pinched[v] = true;
  }
  for (std::size_t v = 0; v < d.points; ++v)
    if (pinched[v])
      d.non_manifold_vertices.add(v, d.max_listed);
}

/// Components (polygons joined through any shared edge) and their orientability: a search over
/// the manifold edges gives each polygon a flip bit, an edge traversed in the same direction by
/// its two polygons asking for different bits; a contradiction makes the component one-sided.
template <class PolygonRange>
void diagnose_soup_components(const PolygonRange& polygons, const std::vector<bool>& valid,
                              const std::vector<Edge_use>& uses,
                              const std::vector<std::pair<std::size_t, std::size_t>>& runs,
                              Soup_diagnosis& d)
{
  const std::size_t n = polygons.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  Flip_adjacency adjacent(n); // (neighbour, must differ)
  for (auto [begin, end] : runs) {
    for (std::size_t i = begin + 1; i < end; ++i)
      parent[find_soup_root(parent, uses[i].polygon)] = find_soup_root(parent, uses[begin].polygon);
    if (end - begin != 2)
      continue;
    const Edge_use& u = uses[begin];
    const Edge_use& w = uses[begin + 1];
    const bool differ = u.forward == w.forward;
    adjacent[u.polygon].emplace_back(w.polygon, differ);
    adjacent[w.polygon].emplace_back(u.polygon, differ);
  }
  std::vector<std::size_t> component_of_root(n, n);
  for (std::size_t p = 0; p < n; ++p) {
    if (!valid[p])
      continue;
    std::size_t& c = component_of_root[find_soup_root(parent, p)];
    if (c == n) {
      c = d.components.size();
      d.components.push_back({0, p, true});
    }
    ++d.components[c].polygons;
  }
  std::vector<std::size_t> contradiction(d.components.size(), n); // first polygon where found
  auto invalid = [&](std::size_t seed) { return !valid[seed]; };
  propagate_flips(adjacent, invalid, [&](std::size_t, std::size_t q) {
    std::size_t& first = contradiction[component_of_root[find_soup_root(parent, q)]];
    first = std::min(first, q);
  });
  for (std::size_t c = 0; c < d.components.size(); ++c)
    if (contradiction[c] != n) {
      d.components[c].orientable = false;
      d.non_orientable_components.add(contradiction[c], d.max_listed);
    }
}

} // namespace internal

/// Diagnoses the polygon soup (`points`, `polygons`) without stopping at its first problem:
/// every class of `Soup_diagnosis` is counted, with its first `max_listed` elements by index,
/// and the soup's components and their orientability are found. Use it to report on a file
/// that `check_polygon_soup()` or `IO::read_surface_mesh()` refuse, and to find what to repair.
///
/// Every decision is combinatorial or taken by an exact predicate (`collinear` of the points'
/// kernel, exact with `Epick`); edges are keyed by their sorted pair of point indices.
///
/// \tparam PointRange a random-access range of `Point_3` of a CGAL kernel
/// \tparam PolygonRange a random-access range of random-access ranges of point indices
///         (such as `std::vector<std::vector<std::size_t>>`)
/// \ingroup PkgSmaIO
/// \param points the points of the soup
/// \param polygons the polygons, as indices into `points`
/// \param max_listed how many elements each class lists at most (its count is always complete)
/// \returns the diagnosis; it never throws on bad data (only `std::bad_alloc` can escape)
///
/// Complexity: O(c log c) for c corners of the polygons, plus O(p) for p points.
template <class PointRange, class PolygonRange>
Soup_diagnosis diagnose_polygon_soup(const PointRange& points, const PolygonRange& polygons,
                                     std::size_t max_listed = 10)
{
  Soup_diagnosis d;
  d.max_listed = max_listed;
  d.points = points.size();
  d.polygons = polygons.size();
  const std::vector<bool> valid = internal::diagnose_soup_polygons(polygons, d);
  internal::diagnose_soup_geometry(points, polygons, valid, d);
  internal::diagnose_duplicate_polygons(polygons, valid, d);
  const std::vector<internal::Edge_use> uses = internal::sorted_edge_uses(polygons, &valid);
  const auto runs = internal::edge_runs(uses);
  internal::diagnose_soup_edges(uses, runs, d);
  internal::diagnose_soup_vertices(polygons, valid, uses, runs, d);
  internal::diagnose_soup_components(polygons, valid, uses, runs, d);
  return d;
}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_SOUP_DIAGNOSIS_H
