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
// the other side of the seam is one too. A seam is a cut inside a chart (the cut graph of a
// component, the links of an atlas chart) or the border between two charts of an atlas; the
// closure then crosses from chart to chart. Each base border edge then has a twin edge on the
// other side of the seam that is the same 3D polyline, which both sides sample identically.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <set>
#include <utility>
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

/// The parameterized surface as the remeshing reads it: the cut-open disks of a
/// `Surface_parameterization` or of an `Atlas`, with one UV per vertex.
struct Source
{
  std::vector<Uv> uv;                               ///< per disk vertex
  std::vector<Xyz> xyz;                             ///< per disk vertex
  /// disk vertex -> vertex of the glued mesh (the cut mesh or the atlas's mesh): the copies of a
  /// surface point on the borders of the disks have one surface vertex
  std::vector<std::size_t> surface_vertex;
  std::vector<std::array<std::size_t, 3>> triangles;///< disk faces, counterclockwise in UV
  std::array<double, 4> box{{0, 0, 1, 1}};           ///< UV bounding box of all charts
};

/// The source of disks (one component per chart, joined chart after chart) with their UVs and
/// their vertices in the glued mesh.
template <class Mesh, class Point_2>
Source make_source(const Mesh& disks, const std::vector<Point_2>& disk_uv, const std::vector<std::size_t>& disk_to_mesh)
{
  Source s;
  for (auto v : disks.vertices()) {
    const auto& x = disks.point(v);
    s.xyz.push_back({{CGAL::to_double(x.x()), CGAL::to_double(x.y()), CGAL::to_double(x.z())}});
    const auto& q = disk_uv[std::size_t(v)];
    s.uv.push_back(Uv(CGAL::to_double(q.x()), CGAL::to_double(q.y())));
    s.surface_vertex.push_back(disk_to_mesh[std::size_t(v)]);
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

/// The border loop of one chart, counterclockwise in UV, with what the seams identify: loop
/// edge i is glued to loop edge twin[i] of chart twin_chart[i] (the same chart for a cut inside
/// the chart, another one for a border between two charts of an atlas), or to nothing.
struct Chart_loop
{
  std::vector<std::size_t> vertex;     ///< disk vertex at loop position i; loop edge i goes to i + 1
  std::vector<double> arc;             ///< 3D length from position 0 to position i (size n + 1)
  std::vector<std::size_t> twin;       ///< the loop position of the other copy of loop edge i, or npos
  std::vector<std::size_t> twin_chart; ///< the chart of that copy, or npos
  std::size_t size() const { return vertex.size(); }
  std::size_t next(std::size_t i) const { return (i + 1) % size(); }
  std::size_t prev(std::size_t i) const { return (i + size() - 1) % size(); }
};

/// The border loops of the disks, one per chart in the order of the charts (the disks are
/// joined chart after chart, each with one border), counterclockwise in UV, with the twin of
/// every glued loop edge: loop edges a -> b and b -> a (vertices of the glued mesh) are the two
/// copies of one edge of the glued mesh (it has one edge per pair of vertices); an edge met
/// once is a boundary of the surface.
template <class Mesh>
std::vector<Chart_loop> chart_loops(const Mesh& disks, const Source& s)
{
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
    loop.twin.assign(loop.size(), npos);
    loop.twin_chart.assign(loop.size(), npos);
    loops.push_back(std::move(loop));
  }
  std::map<std::pair<std::size_t, std::size_t>, std::pair<std::size_t, std::size_t>> directed; // (a, b) -> (chart, i)
  for (std::size_t c = 0; c < loops.size(); ++c)
    for (std::size_t i = 0; i < loops[c].size(); ++i) {
      const std::size_t a = s.surface_vertex[loops[c].vertex[i]], b = s.surface_vertex[loops[c].vertex[loops[c].next(i)]];
      const auto reverse = directed.find({b, a});
      if (reverse == directed.end()) {
        directed.emplace(std::make_pair(a, b), std::make_pair(c, i));
        continue;
      }
      const auto [d, j] = reverse->second;
      if (loops[d].twin[j] != npos)
        continue; // cannot happen on a manifold glued mesh
      loops[c].twin[i] = j;
      loops[c].twin_chart[i] = d;
      loops[d].twin[j] = i;
      loops[d].twin_chart[j] = c;
    }
  return loops;
}

/// A loop position of a chart.
struct Loop_position
{
  std::size_t chart = npos, position = npos;
  bool operator==(const Loop_position& o) const { return chart == o.chart && position == o.position; }
};

/// True when vertex i of loop c (between its loop edges i - 1 and i) ends a side: a seam starts
/// or stops there, or the other side does not continue through it (another chart, or not the
/// next edge there).
inline bool is_side_end(const std::vector<Chart_loop>& loops, std::size_t c, std::size_t i)
{
  const Chart_loop& loop = loops[c];
  const std::size_t before = loop.twin[loop.prev(i)], after = loop.twin[i];
  if ((before == npos) != (after == npos))
    return true;
  if (before == npos)
    return false;
  const std::size_t d = loop.twin_chart[i];
  return loop.twin_chart[loop.prev(i)] != d || loops[d].next(after) != before;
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

/// The copy across the seam of vertex i of loop c (i inside a side): the start of the twin of
/// the loop edge that ends at i.
inline Loop_position twin_position(const std::vector<Chart_loop>& loops, std::size_t c, std::size_t i)
{
  const Chart_loop& loop = loops[c];
  return {loop.twin_chart[loop.prev(i)], loop.twin[loop.prev(i)]};
}

/// A border with more turning vertices is round (the circle): no corner is imposed, and its base
/// edges are split until each spans at most about 1 / round_sides of its length.
constexpr std::size_t round_sides = 8;

/// The base vertices of every chart as they are chosen: sets of loop positions.
using Chosen = std::vector<std::set<std::size_t>>;

/// Adds vertex i of loop c to `chosen`, with its copy across the seam (in the same chart or in
/// another one), so that a side and its twin are cut at the same points.
inline bool choose(const std::vector<Chart_loop>& loops, Chosen& chosen, std::size_t c, std::size_t i)
{
  bool added = chosen[c].insert(i).second;
  const Chart_loop& loop = loops[c];
  if (loop.twin[i] != npos && loop.twin[loop.prev(i)] != npos && !is_side_end(loops, c, i)) {
    const Loop_position t = twin_position(loops, c, i);
    added = chosen[t.chart].insert(t.position).second || added;
  }
  return added;
}

/// The corners of the convex domain among the border vertices (exact orientation): the square's
/// four, a polygon's; none on the circle, where every vertex turns (eight or more of them): its
/// base edges are split by arc length instead (see `base_positions()`).
inline std::vector<std::size_t> domain_corners(const Chart_loop& loop, const Source& s)
{
  std::vector<std::size_t> turning;
  for (std::size_t i = 0; i < loop.size(); ++i)
    if (CGAL::orientation(s.uv[loop.vertex[loop.prev(i)]], s.uv[loop.vertex[i]], s.uv[loop.vertex[loop.next(i)]]) !=
        CGAL::COLLINEAR)
      turning.push_back(i);
  return turning.size() <= round_sides ? turning : std::vector<std::size_t>();
}

/// 3D length of the border from loop position a to b (the whole loop when a == b).
inline double arc_between(const Chart_loop& loop, std::size_t a, std::size_t b)
{
  return b > a ? loop.arc[b] - loop.arc[a] : loop.arc.back() - loop.arc[a] + loop.arc[b];
}

/// The loop position strictly inside the base edge from a over `length` > 1 loop edges that is
/// nearest to its middle by 3D length (by position when it has no length).
inline std::size_t arc_middle(const Chart_loop& loop, std::size_t a, std::size_t length)
{
  const double half = 0.5 * arc_between(loop, a, (a + length) % loop.size());
  if (!(half > 0))
    return (a + length / 2) % loop.size();
  std::size_t best = 1;
  double best_gap = HUGE_VAL;
  for (std::size_t k = 1; k < length; ++k) {
    const double gap = std::abs(arc_between(loop, a, (a + k) % loop.size()) - half);
    if (gap < best_gap) {
      best = k;
      best_gap = gap;
    }
  }
  return (a + best) % loop.size();
}

/// Splits the base edges of chart c (consecutive chosen positions) for which
/// `needs_split(a, b, count)` holds at their middle loop vertex, until none does or no edge can be
/// split. Returns whether a base vertex was added (here or, through a seam, to another chart).
template <class Predicate>
bool split_base_edges(const std::vector<Chart_loop>& loops, Chosen& chosen, std::size_t c, Predicate needs_split)
{
  const Chart_loop& loop = loops[c];
  bool any = false;
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<std::size_t> v(chosen[c].begin(), chosen[c].end());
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
      choose(loops, chosen, c, arc_middle(loop, best, best_length));
      changed = any = true;
    }
  }
  return any;
}

/// The base vertices of every chart, as loop positions in increasing order. The rules only add
/// vertices, and a vertex added inside a side adds its copy across the seam, which may be in
/// another chart: they are applied to every chart until none adds a vertex.
inline std::vector<std::vector<std::size_t>> base_positions(const std::vector<Chart_loop>& loops, const Source& s)
{
  Chosen chosen(loops.size());
  for (std::size_t c = 0; c < loops.size(); ++c) {
    for (std::size_t i = 0; i < loops[c].size(); ++i)
      if (is_side_end(loops, c, i))
        chosen[c].insert(i);
    for (std::size_t i : domain_corners(loops[c], s))
      choose(loops, chosen, c, i);
  }
  for (std::size_t c = 0; c < loops.size(); ++c)
    if (chosen[c].empty())
      choose(loops, chosen, c, 0);
  std::vector<char> round(loops.size(), 0);
  for (std::size_t c = 0; c < loops.size(); ++c)
    round[c] = loops[c].size() > round_sides && domain_corners(loops[c], s).empty();
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t c = 0; c < loops.size(); ++c) {
      const Chart_loop& loop = loops[c];
      // a base edge whose two ends are one vertex of the surface (a loop of the cut) is split,
      // so that no two edges of the remesh join the same two vertices
      changed = split_base_edges(loops, chosen, c, [&](std::size_t a, std::size_t b, std::size_t) {
        return s.surface_vertex[loop.vertex[a]] == s.surface_vertex[loop.vertex[b]];
      }) || changed;
      // on the circle, base edges of at most 1/8 of the border: the fan stays close to the disk,
      // and the vertices a neighbouring chart imposes count (no extra corner next to them)
      if (round[c])
        changed = split_base_edges(loops, chosen, c, [&](std::size_t a, std::size_t b, std::size_t) {
          return arc_between(loop, a, b) * double(round_sides) > 1.25 * loop.arc.back(); // slack: rounding, discrete splits
        }) || changed;
      // six fan triangles at least, so that the centre of a disk is a regular vertex
      changed = split_base_edges(loops, chosen, c, [](std::size_t, std::size_t, std::size_t count) { return count < 6; }) ||
                changed;
    }
  }
  std::vector<std::vector<std::size_t>> out;
  for (const auto& set : chosen)
    out.emplace_back(set.begin(), set.end());
  return out;
}

/// Throws when a chart's border folds back onto itself at a vertex (a leaf of the cut graph,
/// the cut of a genus-0 closed surface): the fan cannot sample both sides of a fold coherently.
inline void check_no_fold(const Chart_loop& loop, std::size_t c, const char* caller)
{
  for (std::size_t i = 0; i < loop.size(); ++i)
    if (loop.twin[i] != npos && loop.twin_chart[i] == c && loop.twin[i] == loop.prev(i))
      internal::throw_input_error(Error_kind::wrong_topology, caller,
                                  ": the cut of the surface ends at a vertex (a closed surface of genus 0, "
                                  "whose cut is a path); remeshing one chart per component needs a cut without "
                                  "free ends (genus >= 1 or a surface with a boundary): remesh the charts of an "
                                  "atlas instead");
}

/// S^0 of every chart.
inline Base_domain base_domain(std::vector<Chart_loop> loops, const Source& s, const char* caller)
{
  Base_domain d;
  for (std::size_t c = 0; c < loops.size(); ++c)
    check_no_fold(loops[c], c, caller);
  const auto all_positions = base_positions(loops, s);
  for (std::size_t c = 0; c < loops.size(); ++c) {
    const Chart_loop& loop = loops[c];
    const std::vector<std::size_t>& positions = all_positions[c];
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
      d.twin_edge[g] = starting[loop.twin_chart[last_edge]][loop.twin[last_edge]];
  }
  return d;
}

} // namespace remeshing
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REMESHING_BASE_DOMAIN_H
