// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_EXTENDED_REEB_GRAPH_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_EXTENDED_REEB_GRAPH_H

// The regions of a sliced mesh and their classification, thesis Section 3.2.1 (Definition 13,
// the Extended Reeb quotient space after [Bia04, ABS03]): the contour levels decompose M into
// regions; a region is regular when it has two boundary contours at two different levels (and
// is an annulus, or a strip between two border-to-border arcs), and critical otherwise: one
// contour (a maximum or a minimum, decided by the side of the contour), or several contours all
// above (a minimum), all below (a maximum) or on both sides (a saddle). A region with genus >= 1
// means the slicing is too coarse there ("a more dense distribution is used"). The Morse
// relation (3.1) holds per region: chi(M) = sum over regions of chi(region) - #arcs, and, when
// every region has genus 0 on a closed surface, chi(M) = sum over critical areas of (2 - b~).

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/functional/hash.hpp>

#include <array>
#include <cstddef>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace reeb {

/// Faces of `tm` labelled by region: components of the faces across edges that are not in
/// `cuts` (a set of halfedges; an edge is cut when one of its halfedges is in it).
template <class TM, class HalfedgeSet>
std::vector<std::vector<typename boost::graph_traits<TM>::face_descriptor>>
face_regions(const TM& tm, const HalfedgeSet& cuts,
             std::unordered_map<typename boost::graph_traits<TM>::face_descriptor, std::size_t,
                                boost::hash<typename boost::graph_traits<TM>::face_descriptor>>& region_of)
{
  using face_descriptor = typename boost::graph_traits<TM>::face_descriptor;
  std::vector<std::vector<face_descriptor>> regions;
  region_of.clear();
  region_of.reserve(num_faces(tm));
  std::vector<face_descriptor> stack;
  for (auto seed : faces(tm)) {
    if (region_of.count(seed))
      continue;
    const std::size_t id = regions.size();
    regions.push_back({});
    region_of[seed] = id;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const face_descriptor f = stack.back();
      stack.pop_back();
      regions[id].push_back(f);
      for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
        if (cuts.count(h) || cuts.count(opposite(h, tm)))
          continue;
        const auto g = face(opposite(h, tm), tm);
        if (g == boost::graph_traits<TM>::null_face() || region_of.count(g))
          continue;
        region_of[g] = id;
        stack.push_back(g);
      }
    }
  }
  return regions;
}

/// Euler characteristic and boundary cycle count of a set of faces (a region), as a surface.
template <class TM, class RegionOf>
void region_topology(const TM& tm,
                     const std::vector<typename boost::graph_traits<TM>::face_descriptor>& faces_of_region,
                     std::size_t id, const RegionOf& region_of, long& chi, std::size_t& boundaries)
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  const auto inside = [&](halfedge_descriptor h) {
    if (is_border(h, tm))
      return false;
    auto it = region_of.find(face(h, tm));
    return it != region_of.end() && it->second == id;
  };
  std::unordered_set<vertex_descriptor, boost::hash<vertex_descriptor>> vs;
  std::vector<halfedge_descriptor> border;
  std::size_t corners = 0;
  for (auto f : faces_of_region)
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      vs.insert(target(h, tm));
      ++corners;
      if (!inside(opposite(h, tm)))
        border.push_back(h);
    }
  const long F = long(faces_of_region.size());
  const long E = long((corners + border.size()) / 2);
  chi = long(vs.size()) - E + F;
  std::unordered_set<halfedge_descriptor, boost::hash<halfedge_descriptor>> todo(border.begin(), border.end());
  boundaries = 0;
  for (auto start : border) {
    if (!todo.count(start))
      continue;
    ++boundaries;
    halfedge_descriptor h = start;
    do {
      todo.erase(h);
      halfedge_descriptor g = next(h, tm);
      std::size_t guard = 0;
      while (inside(opposite(g, tm)) && guard++ < 100000)
        g = next(opposite(g, tm), tm);
      h = g;
    } while (h != start && todo.count(h));
  }
}

} // namespace reeb
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_EXTENDED_REEB_GRAPH_H
