// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_POLYGON_SOUP_CHECKS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_POLYGON_SOUP_CHECKS_H

// Checks of a polygon soup (points + polygons as index lists) before it is made into a halfedge
// mesh: what a halfedge structure cannot represent (non-manifold edges, non-orientable
// surfaces) is found here, with element indices a person can look up in the file.

#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>


#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {

/// One use of an undirected edge {a < b} by a polygon, with the direction the polygon walks it.
struct Edge_use
{
  std::size_t a, b;         // a < b
  std::size_t polygon;
  std::size_t corner_of_a;  // global corner index of a in the polygon
  std::size_t corner_of_b;
  bool forward;             // the polygon walks a -> b
  bool operator<(const Edge_use& o) const
  {
    return a != o.a ? a < o.a : (b != o.b ? b < o.b : polygon < o.polygon);
  }
};

template <class PointRange, class PolygonRange>
void check_soup_polygons(const PointRange& points, const PolygonRange& polygons)
{
  if (polygons.empty())
    throw_input_error(Error_kind::empty_mesh, "empty mesh: it has no face");
  std::vector<std::size_t> sorted;
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    const auto& polygon = polygons[p];
    if (polygon.size() < 3)
      throw_input_error(Error_kind::invalid_polygon, "invalid polygon: face ", p, " has ",
                        polygon.size(), " vertices; a face needs at least 3");
    for (auto i : polygon)
      if (std::size_t(i) >= points.size())
        throw_input_error(Error_kind::invalid_polygon, "invalid polygon: face ", p,
                          " refers to vertex ", i, " but there are only ", points.size(),
                          " vertices");
    sorted.assign(polygon.begin(), polygon.end());
    std::sort(sorted.begin(), sorted.end());
    auto repeated = std::adjacent_find(sorted.begin(), sorted.end());
    if (repeated != sorted.end())
      throw_input_error(Error_kind::invalid_polygon, "invalid polygon: face ", p,
                        " visits vertex ", *repeated, " twice");
  }
}

template <class PointRange>
void check_soup_points_finite(const PointRange& points)
{
  for (std::size_t v = 0; v < points.size(); ++v)
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(CGAL::to_double(points[v][i])))
        throw_input_error(Error_kind::non_finite_coordinates, "non-finite coordinates: vertex ",
                          v, " has ", "xyz"[i], " = ", CGAL::to_double(points[v][i]));
}

/// All edge uses, sorted so that the uses of one edge are adjacent; only those of the polygons
/// p with `(*valid)[p]` when `valid` is given (corner indices still count every polygon).
template <class PolygonRange>
std::vector<Edge_use> sorted_edge_uses(const PolygonRange& polygons, const std::vector<bool>* valid = nullptr)
{
  std::vector<Edge_use> uses;
  std::size_t corner = 0;
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    const auto& polygon = polygons[p];
    const std::size_t n = polygon.size();
    for (std::size_t i = 0; (valid == nullptr || (*valid)[p]) && i < n; ++i) {
      const std::size_t s = polygon[i], t = polygon[(i + 1) % n];
      const std::size_t cs = corner + i, ct = corner + (i + 1) % n;
      if (s < t)
        uses.push_back({s, t, p, cs, ct, true});
      else
        uses.push_back({t, s, p, ct, cs, false});
    }
    corner += n;
  }
  std::sort(uses.begin(), uses.end());
  return uses;
}

inline void check_edge_multiplicity(const std::vector<Edge_use>& uses)
{
  for (std::size_t i = 0; i + 2 < uses.size(); ++i)
    if (uses[i].a == uses[i + 2].a && uses[i].b == uses[i + 2].b) {
      std::size_t count = 0;
      while (i + count < uses.size() && uses[i + count].a == uses[i].a &&
             uses[i + count].b == uses[i].b)
        ++count;
      throw_input_error(Error_kind::non_manifold_edge, "non-manifold edge: the edge (",
                        uses[i].a, ", ", uses[i].b, ") is shared by ", count, " faces (",
                        uses[i].polygon, ", ", uses[i + 1].polygon, ", ", uses[i + 2].polygon,
                        count > 3 ? ", ..." : "", "); a surface allows at most 2");
    }
}

/// For each polygon, its neighbours across shared edges and whether their colours must differ.
using Flip_adjacency = std::vector<std::vector<std::pair<std::size_t, bool>>>;

/// Two-colours the polygons ("flipped or not") by propagation from every polygon not yet coloured
/// (unless `skip(seed)`); `on_conflict(p, q)` is called when q already has the other colour than
/// the one p asks for. Returns the colours (-1 for skipped polygons).
template <class Skip, class OnConflict>
std::vector<int> propagate_flips(const Flip_adjacency& adjacent, Skip skip, OnConflict on_conflict)
{
  std::vector<int> flipped(adjacent.size(), -1);
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < adjacent.size(); ++seed) {
    if (flipped[seed] != -1 || skip(seed))
      continue;
    flipped[seed] = 0;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::size_t p = stack.back();
      stack.pop_back();
      for (auto [q, differ] : adjacent[p]) {
        const int wanted = differ ? 1 - flipped[p] : flipped[p];
        if (flipped[q] == -1) {
          flipped[q] = wanted;
          stack.push_back(q);
        } else if (flipped[q] != wanted) {
          on_conflict(p, q);
        }
      }
    }
  }
  return flipped;
}

/// Two-colours the polygons by "flipped or not" across shared edges: an edge walked in the same
/// direction by its two polygons asks for different colours. A contradiction means that no
/// orientation exists; a consistent colouring with some flipped polygon means that the
/// orientation is merely inconsistent.
template <class PolygonRange>
void check_soup_orientation(const PolygonRange& polygons, const std::vector<Edge_use>& uses)
{
  const std::size_t n = polygons.size();
  Flip_adjacency adjacent(n);
  const Edge_use* first_same_direction = nullptr;
  for (std::size_t i = 0; i + 1 < uses.size(); ++i) {
    const Edge_use& u = uses[i];
    const Edge_use& w = uses[i + 1];
    if (u.a != w.a || u.b != w.b)
      continue;
    const bool same_direction = (u.forward == w.forward);
    if (same_direction && first_same_direction == nullptr)
      first_same_direction = &u;
    adjacent[u.polygon].emplace_back(w.polygon, same_direction);
    adjacent[w.polygon].emplace_back(u.polygon, same_direction);
  }
  propagate_flips(adjacent, [](std::size_t) { return false; }, [](std::size_t p, std::size_t q) {
    throw_input_error(Error_kind::not_orientable, "not orientable: faces ", p, " and ", q,
                      " cannot both be oriented consistently with their neighbours ",
                      "(the surface is one-sided, like a Moebius strip)");
  });
  if (first_same_direction != nullptr) {
    const Edge_use& u = *first_same_direction;
    const Edge_use& w = *(first_same_direction + 1);
    throw_input_error(Error_kind::inconsistent_orientation, "inconsistent orientation: faces ",
                      u.polygon, " and ", w.polygon, " traverse the edge (", u.a, ", ", u.b,
                      ") in the same direction (orient the faces consistently, for example with ",
                      "CGAL::Polygon_mesh_processing::orient_polygon_soup)");
  }
}

/// A vertex is manifold when its corners form one fan: corners of polygons that share an edge
/// at the vertex are joined; more than one group of corners is a pinched (non-manifold) vertex.
template <class PolygonRange>
void check_soup_vertex_fans(std::size_t number_of_points, const PolygonRange& polygons,
                            const std::vector<Edge_use>& uses)
{
  std::vector<std::size_t> corner_vertex;
  for (const auto& polygon : polygons)
    for (auto v : polygon)
      corner_vertex.push_back(std::size_t(v));
  std::vector<std::size_t> parent(corner_vertex.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t c) {
    while (parent[c] != c)
      c = parent[c] = parent[parent[c]];
    return c;
  };
  for (std::size_t i = 0; i + 1 < uses.size(); ++i) {
    const Edge_use& u = uses[i];
    const Edge_use& w = uses[i + 1];
    if (u.a != w.a || u.b != w.b)
      continue;
    parent[find(u.corner_of_a)] = find(w.corner_of_a);
    parent[find(u.corner_of_b)] = find(w.corner_of_b);
  }
  std::vector<std::size_t> root_of_vertex(number_of_points, corner_vertex.size());
  for (std::size_t c = 0; c < corner_vertex.size(); ++c) {
    const std::size_t v = corner_vertex[c], root = find(c);
    if (root_of_vertex[v] == corner_vertex.size())
      root_of_vertex[v] = root;
    else if (root_of_vertex[v] != root)
      throw_input_error(Error_kind::non_manifold_vertex, "non-manifold vertex: the faces around ",
                        "vertex ", v, " form more than one fan (the surface is pinched there)");
  }
}

} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_POLYGON_SOUP_CHECKS_H
