// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_GLOBAL_PARAMETERIZATION_SCHEMA_BORDER_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_GLOBAL_PARAMETERIZATION_SCHEMA_BORDER_H

// The schema polygon of a chart (Section 4.9.2 maps the cut disk onto its polygonal schema): a
// convex polygon with one corner per corner of the schema, its sides in proportion to the 3D
// lengths of the schema's sides (or their vertex counts, for uniform spacing), inscribed in a
// circle. Two glued copies of a side get the same UV length, so the map has the same scale on
// both sides of the cut; on a torus cut into a b a^-1 b^-1 it is the rectangle of its two
// loops, where the circle squeezes each corner (of 3D angle about pi/2) into a straight angle.
// Corners are snapped to the schema's corner vertices unless an interior edge would then have
// both ends on one side (the dividing edges of Floater 2003, see parameterization/border.h): the
// dynamic programming of border.h then moves them as little as it can.

#include <CGAL/Surface_mesh_analysis/convex_combination_parameterization.h>
#include <CGAL/Surface_mesh_analysis/polygonal_schema.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace global_parameterization {

using parameterization::Uv;

/// The corners of a convex polygon inscribed in a circle whose sides, walked clockwise from
/// corner 0, have the lengths `side` (all positive, at least three, the longest shorter than the
/// sum of the others): corner k + 1 follows corner k at central angle 2 asin(side[k] / 2R), the
/// radius R found by bisection so that the angles close the circle. When the centre lies outside
/// the polygon (a side longer than the polygon's "diameter"), that side's angle is 2 pi minus
/// its chord angle.
inline std::vector<Uv> cyclic_polygon(const std::vector<double>& side)
{
  const double pi = std::acos(-1.);
  const std::size_t m = side.size();
  const std::size_t longest = std::size_t(std::max_element(side.begin(), side.end()) - side.begin());
  const auto chord_angle = [&](double length, double r) {
    return 2 * std::asin((std::min)(1., length / (2 * r)));
  };
  // Sum of the central angles of the sides but the longest (and of the longest with
  // `with_longest`); the polygon closes when all sum to 2 pi (centre inside) or when the others
  // sum to the longest's (centre outside).
  const auto angles = [&](double r, bool with_longest) {
    double sum = 0;
    for (std::size_t k = 0; k < m; ++k)
      if (k != longest)
        sum += chord_angle(side[k], r);
    return with_longest ? sum + chord_angle(side[longest], r) : sum;
  };
  const bool inside = angles(side[longest] / 2, true) >= 2 * pi;
  // Radius too small: the angles overshoot 2 pi (centre inside), or the others' angles fall
  // short of the longest side's (centre outside). Both tests flip once as r grows.
  const auto too_small = [&](double r) {
    return inside ? angles(r, true) > 2 * pi : angles(r, false) < chord_angle(side[longest], r);
  };
  double low = side[longest] / 2, high = 2 * low;
  while (too_small(high) && high < 1e12 * low)
    high *= 2;
  for (int i = 0; i < 200 && high > low * (1 + 1e-15); ++i) {
    const double mid = 0.5 * (low + high);
    (too_small(mid) ? low : high) = mid;
  }
  const double r = 0.5 * (low + high);
  std::vector<Uv> corners(m);
  double angle = 0;
  for (std::size_t k = 0; k < m; ++k) {
    corners[k] = {r * std::cos(angle), r * std::sin(angle)};
    double step = chord_angle(side[k], r);
    if (!inside && k == longest)
      step = 2 * pi - step;
    angle -= step; // clockwise
  }
  return corners;
}

/// Where the border vertices of a chart go on its schema polygon: `loop` the disk's border
/// halfedges (the cycle the schema was read from), `schema` its sides. Empty when the schema
/// has fewer than three sides (a sphere's a a^-1, a disk's single border arc: no polygon) or
/// no corner placement avoids the dividing edges.
template <class TM, class VIM, class Halfedges>
std::vector<Uv> schema_polygon_border(const TM& tm, VIM vim, const Halfedges& loop,
                                      const Polygonal_schema& schema, const Convex_combination_options& options)
{
  namespace P = parameterization;
  const std::size_t n = loop.size(), m = schema.sides.size();
  if (m < 3 || n < m)
    return {};
  std::vector<double> lengths(n);
  for (std::size_t i = 0; i < n; ++i)
    lengths[i] = std::sqrt(CGAL::squared_distance(P::to_dpoint(tm.point(source(loop[i], tm))),
                                                  P::to_dpoint(tm.point(target(loop[i], tm)))));
  const std::vector<double> s = P::border_fractions(lengths, options.spacing == Border_spacing::uniform);
  // Side lengths as fractions of the border; the longest is kept below 0.45 of the perimeter so
  // that the polygon is well inside its circle (a side of half the perimeter would be flat).
  std::vector<double> side(m);
  std::vector<std::size_t> first(m);
  for (std::size_t k = 0; k < m; ++k) {
    first[k] = schema.sides[k].first_edge % n;
    const std::size_t end = schema.sides[(k + 1) % m].first_edge % n;
    side[k] = std::fmod(s[end] - s[first[k]] + 1., 1.);
    if (!(side[k] > 0))
      return {};
  }
  const std::size_t longest = std::size_t(std::max_element(side.begin(), side.end()) - side.begin());
  const double others = 1. - side[longest];
  if (side[longest] > 0.45)
    side[longest] = others * 0.45 / 0.55;
  const std::vector<Uv> clockwise = cyclic_polygon(side);
  // The corners stay at the schema's corners (tau: their border fractions) when they can.
  std::vector<double> tau(m);
  for (std::size_t k = 0; k < m; ++k)
    tau[k] = s[first[k]];
  const auto chords = P::loop_chords(tm, vim, loop);
  P::Corner_choice choice;
  if (P::border_internal::corners_from(s, tau, chords, first[0], 0, choice.vertex) <
      std::numeric_limits<double>::infinity())
    choice.found = true;
  else
    choice = P::choose_corners(s, tau, chords);
  if (!choice.found)
    return {};
  return P::place_on_polygon(s, clockwise, choice.vertex);
}

/// Maps the disk `dm` (its border the cycle `schema` was read from) onto its schema polygon
/// with the weights and solver of `options`: `uv` receives one UV per vertex and `solver` the
/// solver used. False (and nothing written) when there is no schema polygon (see
/// `schema_polygon_border()`) or its map is not certified bijective by the exact orientation
/// test: the caller then maps onto `options.border`.
template <class K, class Mesh>
bool map_onto_schema_polygon(const Mesh& dm, const Polygonal_schema& schema,
                             const Convex_combination_options& options,
                             std::vector<typename K::Point_2>& uv, std::string& solver,
                             const Progress_callback& callback = Progress_callback())
{
  namespace P = parameterization;
  const char* caller = "parameterize_surface";
  Surface_requirements requirements; // those of parameterize_disk()
  requirements.allow_degenerate_faces = options.weights == Weight_type::uniform;
  requirements.require_connected = true;
  const auto loop = internal::checked_topology_summary(dm, caller, requirements, parameters::default_values()).boundaries.front().halfedges;
  const auto vim = get(CGAL::vertex_index, dm);
  const std::vector<Uv> border = schema_polygon_border(dm, vim, loop, schema, options);
  if (border.empty())
    return false;
  const std::size_t n = dm.number_of_vertices();
  std::vector<Uv> placed(n, Uv{0., 0.});
  std::vector<char> fixed(n, 0);
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const std::size_t v = std::size_t(source(loop[i], dm));
    fixed[v] = 1;
    placed[v] = border[i];
  }
  internal::Progress_reporter progress(callback, P::progress_units, caller);
  P::Progress_stages stages(progress);
  stages.to(0.05);
  const P::Solve_statistics stats =
      P::solve_convex_combination(dm, dm.points(), vim, fixed, placed, options, caller, &stages);
  progress.finish();
  std::vector<typename K::Point_2> result;
  result.reserve(n);
  for (const Uv& p : placed)
    result.emplace_back(p[0], p[1]);
  if (!certify_bijectivity(dm, CGAL::make_property_map(result)).bijective)
    return false;
  uv = std::move(result);
  solver = stats.solver;
  return true;
}

} // namespace global_parameterization
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_GLOBAL_PARAMETERIZATION_SCHEMA_BORDER_H
