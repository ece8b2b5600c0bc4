// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REMESHING_BASE_DOMAIN_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REMESHING_BASE_DOMAIN_H

// The base domain S^0 of the remeshing through a parameterization (thesis Section 5.2, "Remesh
// of conical primitives" and the coherent common boundaries of Section 5.2.1): one fan per chart,
// from a centre point to base vertices chosen on the chart's border polygon. The base vertices
// are the ends of the seam sides (so that a seam side and its twin are cut at the same points),
// the corners of the convex domain (so that each base border edge lies on one straight side),
// and are closed under the seam identification: if a border vertex is a base vertex, its copy on
// the other side of the seam is one too. Each base border edge then has a twin edge on the other
// side of the seam that is the same 3D polyline, which both sides sample identically.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <set>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace remeshing {

/// UV points and predicates: doubles, with CGAL's filtered exact orientation.
using Uv_kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Uv = Uv_kernel::Point_2;
using Xyz = std::array<double, 3>;
constexpr std::size_t npos = std::size_t(-1);

/// The parameterized surface as the remeshing reads it: the cut-open disks of
/// `Surface_parameterization` with one UV per vertex.
struct Source
{
  std::vector<Uv> uv;                               ///< per disk vertex
  std::vector<Xyz> xyz;                             ///< per disk vertex
  std::vector<std::size_t> cut_vertex;              ///< disk vertex -> vertex of the cut mesh
  std::vector<std::array<std::size_t, 3>> triangles;///< disk faces, counterclockwise in UV
  std::array<double, 4> box{{0, 0, 1, 1}};           ///< UV bounding box of all charts
};

template <class K>
Source make_source(const Surface_parameterization<K>& p)
{
  Source s;
  const auto& disks = p.disks;
  for (auto v : disks.vertices()) {
    const auto& x = disks.point(v);
    s.xyz.push_back({{CGAL::to_double(x.x()), CGAL::to_double(x.y()), CGAL::to_double(x.z())}});
    const auto& q = p.disk_uv[std::size_t(v)];
    s.uv.push_back(Uv(CGAL::to_double(q.x()), CGAL::to_double(q.y())));
    s.cut_vertex.push_back(p.disk_to_mesh[std::size_t(v)]);
  }
  s.box = {{HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
  for (const Uv& q : s.uv)
    s.box = {{(std::min)(s.box[0], q.x()), (std::min)(s.box[1], q.y()), (std::max)(s.box[2], q.x()),
              (std::max)(s.box[3], q.y())}};
  for (auto f : disks.faces()) {
    std::array<std::size_t, 3> t{};
    int k = 0;
    for (auto h : halfedges_around_face(disks.halfedge(f), disks))
      t[std::size_t(k++)] = std::size_t(disks.target(h));
    s.triangles.push_back(t);
  }
  return s;
}

inline double distance(const Xyz& a, const Xyz& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

/// The border loop of one chart, counterclockwise in UV, with what the seam identifies.
struct Chart_loop
{
  std::vector<std::size_t> vertex; ///< disk vertex at loop position i; loop edge i goes to i + 1
  std::vector<double> arc;         ///< 3D length from position 0 to position i (size n + 1)
  std::vector<std::size_t> twin;   ///< the loop position of the other copy of loop edge i, or npos
  std::size_t size() const { return vertex.size(); }
  std::size_t next(std::size_t i) const { return (i + 1) % size(); }
  std::size_t prev(std::size_t i) const { return (i + size() - 1) % size(); }
};

/// The border loops of the disks, one per chart, counterclockwise in UV, with the twin of every
/// seam edge (its other copy on the disk's border).
template <class K>
std::vector<Chart_loop> chart_loops(const Surface_parameterization<K>& p, const Source& s)
{
  const auto& disks = p.disks;
  const auto& cut = p.cut.mesh;
  std::vector<Chart_loop> loops;
  std::vector<char> seen(disks.number_of_halfedges(), 0);
  for (auto h0 : disks.halfedges()) {
    if (!disks.is_border(h0) || seen[std::size_t(h0)])
      continue;
    Chart_loop loop;
    for (auto h = h0; !seen[std::size_t(h)]; h = disks.next(h)) {
      seen[std::size_t(h)] = 1;
      loop.vertex.push_back(std::size_t(disks.source(h)));
    }
    double twice_area = 0; // the border halfedges turn clockwise around the faces: check, reverse
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Uv& a = s.uv[loop.vertex[i]];
      const Uv& b = s.uv[loop.vertex[loop.next(i)]];
      twice_area += a.x() * b.y() - a.y() * b.x();
    }
    if (twice_area < 0)
      std::reverse(loop.vertex.begin(), loop.vertex.end());
    loop.arc.push_back(0);
    for (std::size_t i = 0; i < loop.size(); ++i)
      loop.arc.push_back(loop.arc.back() + distance(s.xyz[loop.vertex[i]], s.xyz[loop.vertex[loop.next(i)]]));
    loops.push_back(std::move(loop));
  }
  // twins: the two copies of a cut edge of the cut mesh that is not a border edge there
  std::vector<std::array<std::size_t, 4>> copies(cut.number_of_edges(), {{npos, npos, npos, npos}});
  for (std::size_t c = 0; c < loops.size(); ++c) {
    Chart_loop& loop = loops[c];
    loop.twin.assign(loop.size(), npos);
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const auto a = typename Surface_parameterization<K>::Mesh::Vertex_index(
          typename Surface_parameterization<K>::Mesh::size_type(s.cut_vertex[loop.vertex[i]]));
      const auto b = typename Surface_parameterization<K>::Mesh::Vertex_index(
          typename Surface_parameterization<K>::Mesh::size_type(s.cut_vertex[loop.vertex[loop.next(i)]]));
      const auto h = cut.halfedge(a, b);
      if (h == cut.null_halfedge() || cut.is_border(cut.edge(h)))
        continue; // a border edge of the surface itself
      auto& slot = copies[std::size_t(cut.edge(h))];
      if (slot[0] == npos) {
        slot[0] = c;
        slot[1] = i;
      } else {
        slot[2] = c;
        slot[3] = i;
      }
    }
  }
  for (const auto& slot : copies)
    if (slot[2] != npos && slot[0] == slot[2]) { // charts are components: both copies in one loop
      loops[slot[0]].twin[slot[1]] = slot[3];
      loops[slot[0]].twin[slot[3]] = slot[1];
    }
  return loops;
}

/// True when loop vertex i (between loop edges i - 1 and i) ends a side of the polygonal
/// schema: a seam starts or stops there, or the other side does not continue through it.
inline bool is_side_end(const Chart_loop& loop, std::size_t i)
{
  const std::size_t before = loop.twin[loop.prev(i)], after = loop.twin[i];
  if ((before == npos) != (after == npos))
    return true;
  if (before == npos)
    return false;
  return loop.next(after) != before;
}

/// The domain S^0: a fan per chart.
struct Base_domain
{
  /// Base border vertex g: the chart it belongs to and its loop position. Fan face g is
  /// (centre of its chart, g, next[g]); base border edge g goes from g to next[g] and radial edge
  /// g from the centre to g.
  struct Border_vertex
  {
    std::size_t chart = 0, position = 0;
  };
  std::vector<Border_vertex> border;
  std::vector<std::size_t> next;       ///< next base border vertex of the same chart
  std::vector<std::size_t> twin_edge;  ///< base border edge on the other side of the seam, or npos
  std::vector<Uv> center;              ///< centre of each chart's fan
  std::vector<Chart_loop> loops;       ///< border loop of each chart

  std::size_t faces() const { return border.size(); }
  std::size_t vertices() const { return border.size() + center.size(); }
  const Chart_loop& loop_of(std::size_t g) const { return loops[border[g].chart]; }
  /// Loop edges along base edge g.
  std::size_t length(std::size_t g) const
  {
    const Chart_loop& loop = loop_of(g);
    const std::size_t a = border[g].position, b = border[next[g]].position;
    return b > a ? b - a : b + loop.size() - a;
  }
};

/// The loop position of the copy of loop vertex i across the seam (i inside a seam side).
inline std::size_t twin_position(const Chart_loop& loop, std::size_t i) { return loop.twin[loop.prev(i)]; }

/// Adds loop vertex i to `chosen`, with its copy across the seam.
inline void choose(const Chart_loop& loop, std::set<std::size_t>& chosen, std::size_t i)
{
  chosen.insert(i);
  if (loop.twin[i] != npos && loop.twin[loop.prev(i)] != npos && !is_side_end(loop, i))
    chosen.insert(twin_position(loop, i));
}

/// The corners of the convex domain among the border vertices (exact orientation): the square's
/// four; on the circle, where every vertex turns, eight spread evenly along the loop.
inline std::vector<std::size_t> domain_corners(const Chart_loop& loop, const Source& s)
{
  std::vector<std::size_t> turning;
  for (std::size_t i = 0; i < loop.size(); ++i)
    if (CGAL::orientation(s.uv[loop.vertex[loop.prev(i)]], s.uv[loop.vertex[i]], s.uv[loop.vertex[loop.next(i)]]) !=
        CGAL::COLLINEAR)
      turning.push_back(i);
  const std::size_t wanted = 8;
  if (turning.size() <= wanted)
    return turning;
  std::vector<std::size_t> spread;
  for (std::size_t k = 0; k < wanted; ++k)
    spread.push_back(turning[k * turning.size() / wanted]);
  return spread;
}

/// Splits the base edges (consecutive chosen positions) for which `needs_split(a, b, count)`
/// holds at their middle loop vertex, until none does or no edge can be split.
template <class Predicate>
void split_base_edges(const Chart_loop& loop, std::set<std::size_t>& chosen, Predicate needs_split)
{
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<std::size_t> v(chosen.begin(), chosen.end());
    std::size_t best = npos, best_length = 1;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const std::size_t a = v[k], b = v[(k + 1) % v.size()];
      const std::size_t length = v.size() == 1 ? loop.size() : (b > a ? b - a : b + loop.size() - a);
      if (length > best_length && needs_split(a, b, v.size()) && length > 1) {
        best = a;
        best_length = length;
      }
    }
    if (best != npos) {
      choose(loop, chosen, (best + best_length / 2) % loop.size());
      changed = true;
    }
  }
}

/// The base vertices of one chart, as loop positions in increasing order.
inline std::vector<std::size_t> base_positions(const Chart_loop& loop, const Source& s)
{
  std::set<std::size_t> chosen;
  for (std::size_t i = 0; i < loop.size(); ++i)
    if (is_side_end(loop, i))
      chosen.insert(i);
  for (std::size_t i : domain_corners(loop, s))
    choose(loop, chosen, i);
  if (chosen.empty())
    chosen.insert(0);
  // a base edge whose two ends are one vertex of the surface (a loop of the cut) is split, so
  // that no two edges of the remesh join the same two vertices
  split_base_edges(loop, chosen, [&](std::size_t a, std::size_t b, std::size_t) {
    return s.cut_vertex[loop.vertex[a]] == s.cut_vertex[loop.vertex[b]];
  });
  // six fan triangles at least, so that the centre of a disk is a regular vertex
  split_base_edges(loop, chosen, [](std::size_t, std::size_t, std::size_t count) { return count < 6; });
  return std::vector<std::size_t>(chosen.begin(), chosen.end());
}

/// Throws when a chart's border folds back onto itself at a vertex (a leaf of the cut graph,
/// the cut of a genus-0 closed surface): the fan cannot sample both sides of a fold coherently.
inline void check_no_fold(const Chart_loop& loop, const char* caller)
{
  for (std::size_t i = 0; i < loop.size(); ++i)
    if (loop.twin[i] != npos && loop.twin[i] == loop.prev(i))
      internal::throw_input_error(Error_kind::wrong_topology, caller,
                                  ": the cut of the surface ends at a vertex (a closed surface of genus 0, "
                                  "whose cut is a path); remeshing needs a cut without free ends: genus >= 1 "
                                  "or a surface with a boundary");
}

/// S^0 of every chart of the parameterization.
inline Base_domain base_domain(std::vector<Chart_loop> loops, const Source& s, const char* caller)
{
  Base_domain d;
  for (std::size_t c = 0; c < loops.size(); ++c) {
    const Chart_loop& loop = loops[c];
    check_no_fold(loop, caller);
    const std::vector<std::size_t> positions = base_positions(loop, s);
    const std::size_t first = d.border.size();
    double x = 0, y = 0;
    for (std::size_t k = 0; k < positions.size(); ++k) {
      d.border.push_back({c, positions[k]});
      d.next.push_back(first + (k + 1) % positions.size());
      x += s.uv[loop.vertex[positions[k]]].x();
      y += s.uv[loop.vertex[positions[k]]].y();
    }
    d.center.push_back(Uv(x / double(positions.size()), y / double(positions.size())));
  }
  d.loops = std::move(loops);
  // twin base edges: the base edge starting at the copy of the end of base edge g
  std::vector<std::vector<std::size_t>> starting(d.loops.size());
  for (std::size_t c = 0; c < d.loops.size(); ++c)
    starting[c].assign(d.loops[c].size(), npos);
  for (std::size_t g = 0; g < d.border.size(); ++g)
    starting[d.border[g].chart][d.border[g].position] = g;
  d.twin_edge.assign(d.border.size(), npos);
  for (std::size_t g = 0; g < d.border.size(); ++g) {
    const Chart_loop& loop = d.loop_of(g);
    const std::size_t last_edge = loop.prev(d.border[d.next[g]].position);
    if (loop.twin[last_edge] != npos)
      d.twin_edge[g] = starting[d.border[g].chart][loop.twin[last_edge]];
  }
  return d;
}

} // namespace remeshing
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REMESHING_BASE_DOMAIN_H
