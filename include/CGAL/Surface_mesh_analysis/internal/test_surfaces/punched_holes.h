// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_PUNCHED_HOLES_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_PUNCHED_HOLES_H
// Holes punched into a closed soup: the vertices within one edge of centres chosen far apart are
// removed with their triangles. Whether the result is what was asked (one connected manifold
// surface, one more boundary per hole, the same genus) is decided by counting, never by geometry.
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/triangle_soup.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace test_surfaces {

inline std::vector<std::vector<std::size_t>> vertex_neighbours(const Triangle_soup& soup)
{
  std::vector<std::vector<std::size_t>> around(soup.points.size());
  for (const auto& t : soup.triangles)
    for (int i = 0; i < 3; ++i) {
      around[t[i]].push_back(t[(i + 1) % 3]);
      around[t[(i + 1) % 3]].push_back(t[i]);
    }
  return around;
}

/// Edge hops from the nearest of `sources` to every vertex (max() when unreachable).
inline std::vector<std::size_t> hop_distances(const std::vector<std::vector<std::size_t>>& around,
                                              const std::vector<std::size_t>& sources)
{
  std::vector<std::size_t> d(around.size(), (std::numeric_limits<std::size_t>::max)());
  std::vector<std::size_t> frontier = sources;
  for (std::size_t s : sources)
    d[s] = 0;
  while (!frontier.empty()) {
    std::vector<std::size_t> next;
    for (std::size_t v : frontier)
      for (std::size_t w : around[v])
        if (d[w] == (std::numeric_limits<std::size_t>::max)()) {
          d[w] = d[v] + 1;
          next.push_back(w);
        }
    frontier = std::move(next);
  }
  return d;
}

/// `count` vertices among `candidates` far apart: farthest-point sampling in edge hops from the
/// first candidate, ties to the smaller index.
inline std::vector<std::size_t> far_apart(const std::vector<std::vector<std::size_t>>& around,
                                          const std::vector<std::size_t>& candidates, std::size_t count)
{
  std::vector<std::size_t> centres{candidates.front()};
  while (centres.size() < count) {
    const std::vector<std::size_t> d = hop_distances(around, centres);
    centres.push_back(*std::max_element(candidates.begin(), candidates.end(), [&](std::size_t a, std::size_t b) {
      return d[a] < d[b] || (d[a] == d[b] && a > b);
    }));
  }
  return centres;
}

/// Keeps the triangles none of whose corners is marked, and the points they use.
inline Triangle_soup without_vertices(const Triangle_soup& soup, const std::vector<char>& removed)
{
  Triangle_soup out;
  std::vector<std::size_t> index(soup.points.size(), (std::numeric_limits<std::size_t>::max)());
  for (const auto& t : soup.triangles) {
    if (removed[t[0]] || removed[t[1]] || removed[t[2]])
      continue;
    std::array<std::size_t, 3> kept;
    for (int i = 0; i < 3; ++i) {
      if (index[t[i]] == (std::numeric_limits<std::size_t>::max)())
        index[t[i]] = out.add_point(soup.points[t[i]]);
      kept[i] = index[t[i]];
    }
    out.add_triangle(kept[0], kept[1], kept[2]);
  }
  return out;
}

/// True when each vertex's triangles form one fan (so the soup is a manifold surface, given
/// that no edge has more than two triangles, as in any subset of a closed manifold soup).
inline bool every_vertex_is_one_fan(const Triangle_soup& soup)
{
  std::vector<std::map<std::size_t, std::size_t>> next(soup.points.size()); // around each vertex
  for (const auto& t : soup.triangles)
    for (int i = 0; i < 3; ++i)
      next[t[i]][t[(i + 1) % 3]] = t[(i + 2) % 3];
  for (const auto& fan : next) {
    if (fan.empty())
      return false;
    std::set<std::size_t> ends;
    for (const auto& step : fan)
      ends.insert(step.second);
    std::size_t start = fan.begin()->first; // a closed fan: any; an open one: its first side
    for (const auto& step : fan)
      if (!ends.count(step.first))
        start = step.first;
    std::size_t steps = 0; // triangles met walking from `start`, until the fan ends or closes
    for (auto it = fan.find(start); it != fan.end(); it = fan.find(it->second))
      if (++steps > fan.size() || it->second == start)
        break;
    if (steps != fan.size())
      return false;
  }
  return true;
}

/// Boundary cycles of a manifold soup: its edges used by one triangle, followed around.
inline std::size_t boundary_cycles(const Triangle_soup& soup)
{
  std::set<std::pair<std::size_t, std::size_t>> halfedges;
  for (const auto& t : soup.triangles)
    for (int i = 0; i < 3; ++i)
      halfedges.insert({t[i], t[(i + 1) % 3]});
  std::map<std::size_t, std::size_t> border_next; // one border edge leaves each border vertex
  for (const auto& h : halfedges)
    if (!halfedges.count({h.second, h.first}))
      border_next[h.second] = h.first;
  std::size_t cycles = 0;
  std::set<std::size_t> seen;
  for (const auto& start : border_next) {
    if (seen.count(start.first))
      continue;
    ++cycles;
    for (std::size_t v = start.first; seen.insert(v).second;)
      v = border_next[v];
  }
  return cycles;
}

/// χ = V − E + F of a soup whose every edge has one or two triangles.
inline long euler_characteristic(const Triangle_soup& soup)
{
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for (const auto& t : soup.triangles)
    for (int i = 0; i < 3; ++i)
      edges.insert(std::minmax(t[i], t[(i + 1) % 3]));
  return long(soup.points.size()) - long(edges.size()) + long(soup.triangles.size());
}

inline bool is_connected(const Triangle_soup& soup)
{
  const auto around = vertex_neighbours(soup);
  const std::vector<std::size_t> d = hop_distances(around, {0});
  return std::none_of(d.begin(), d.end(),
                      [](std::size_t x) { return x == (std::numeric_limits<std::size_t>::max)(); });
}

/// Punches `holes` holes into the closed connected soup of genus `genus`: each removes a vertex
/// of largest z (the candidates), chosen far apart, and its neighbours, with their triangles.
/// \throws Invalid_input (`bad_parameter`) when `holes` < 1, or the result would not be one
///         manifold surface of genus `genus` with `holes` boundaries (the holes would touch:
///         the message asks for a higher resolution)
inline void punch_holes(const char* caller, Triangle_soup& soup, int genus, int holes, int resolution)
{
  if (holes < 1)
    throw_input_error(Error_kind::bad_parameter, caller, ": the number of holes must be at least 1 (got ",
                      holes, ")");
  double top = -(std::numeric_limits<double>::max)();
  for (const auto& p : soup.points)
    top = (std::max)(top, p[2]);
  std::vector<std::size_t> candidates;
  for (std::size_t v = 0; v < soup.points.size(); ++v)
    if (soup.points[v][2] == top)
      candidates.push_back(v);
  const auto around = vertex_neighbours(soup);
  const auto centres_ok = std::size_t(holes) <= candidates.size();
  std::vector<char> removed(soup.points.size(), 0);
  if (centres_ok)
    for (std::size_t c : far_apart(around, candidates, std::size_t(holes))) {
      removed[c] = 1;
      for (std::size_t w : around[c])
        removed[w] = 1;
    }
  Triangle_soup punched = without_vertices(soup, removed);
  if (!centres_ok || punched.triangles.empty() || !every_vertex_is_one_fan(punched) || !is_connected(punched) ||
      boundary_cycles(punched) != std::size_t(holes) || euler_characteristic(punched) != 2 - 2 * long(genus) - holes)
    throw_input_error(Error_kind::bad_parameter, caller, ": ", holes, " holes do not fit apart on the genus-",
                      genus, " surface at resolution ", resolution, "; use a higher resolution or fewer holes");
  soup = std::move(punched);
}

} // namespace test_surfaces
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_PUNCHED_HOLES_H
