// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_BORDER_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_BORDER_H

// Placement of the border vertices on a convex polygon, the first step of the construction of
// Section 4.5.1 ("choose u_{n+1}, ..., u_n to be the vertices of any k-sided convex polygon in an
// anticlockwise sequence").
//
// The border is walked along its border halfedges (the hole on their left, the mesh on their
// right), which in the plane is clockwise: the same convention as CGAL's
// Circular_border_parameterizer_3 (angle -2 pi s / L), so that the map keeps the orientation of
// the faces. Positions follow the cumulative 3D arc length s (or the vertex count, for uniform
// spacing). On a polygon, each corner is snapped to a border vertex close to it in arc length
// (CGAL's Square_border_parameterizer_3 snaps to the closest one), so that the border of the
// image is the polygon itself; the vertices between two corners are spread along that side.
// A polygon, unlike a circle, is only weakly convex: an interior edge whose two ends land on
// one side would be mapped onto that side and the faces beyond it would collapse (Floater 2003,
// "One-to-one piecewise linear mappings over triangulations": with no such "dividing edge" the
// convex-combination map onto a weakly convex polygon is a bijection). The corners are
// therefore chosen, as close as possible to their arc-length positions, so that every such
// chord has a corner strictly between its ends on both sides (`choose_corners`); when no
// choice exists the caller refuses, or splits the chords (parameterize_patch).

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>

#include <CGAL/Kernel_traits.h>

#include <array>
#include <cmath>
#include <algorithm>
#include <cstddef>
#include <deque>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace parameterization {

using Uv = std::array<double, 2>;

/// Normalised positions in [0, 1) of the n border vertices along the border.
inline std::vector<double> border_fractions(const std::vector<double>& edge_lengths, bool uniform)
{
  const std::size_t n = edge_lengths.size();
  std::vector<double> s(n, 0.);
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = uniform ? double(i) : total;
    total += uniform ? 1. : edge_lengths[i];
  }
  if (!(total > 0))
    for (std::size_t i = 0; i < n; ++i)
      s[i] = double(i), total = double(n);
  for (double& x : s)
    x /= total;
  return s;
}

/// Circle of centre `c` and radius `r`, walked clockwise from angle 0.
inline std::vector<Uv> place_on_circle(const std::vector<double>& s, Uv c, double r)
{
  const double two_pi = 2 * std::acos(-1.);
  std::vector<Uv> uv(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double angle = -two_pi * s[i];
    uv[i] = {c[0] + r * std::cos(angle), c[1] + r * std::sin(angle)};
  }
  return uv;
}

/// An interior edge of the mesh whose two ends are border vertices of the loop being placed,
/// given by the positions of its ends along the loop (`a < b`). On a polygon, such an edge with
/// both ends on one side would be mapped onto that side: the faces beyond it collapse (Floater
/// 2003, "dividing edge"), and the map is not a bijection.
using Border_chord = std::array<std::size_t, 2>;

/// Cyclic distance between two positions of [0, 1).
inline double cyclic_gap(double x, double y)
{
  const double d = std::abs(x - y);
  return (std::min)(d, 1 - d);
}

/// The border vertices (positions along the loop of the `s.size()` vertices) at which the `m =
/// tau.size()` corners of the polygon are placed, corner k near the fraction `tau[k]` of the
/// perimeter, so that no chord has its two ends on one side: every side [c_k, c_{k+1}] (cyclic)
/// holds no chord. Minimises the sum of the gaps |s[c_k] - tau[k]| by dynamic programming over
/// the loop; the sides valid from a vertex form an interval (their far end grows with the start),
/// so each layer is one sliding-window minimum: O(m n) for a given first corner. The first
/// corner is tried at vertex 0 (the border starts at polygon corner 0); when that is impossible,
/// at every vertex strictly inside the shortest arc a chord cuts off (a corner must lie there),
/// with every corner label. Returns the m vertex positions in loop order starting with the one
/// of corner `labels_start` (see `Corner_choice`), or `found == false` when no placement exists.
struct Corner_choice
{
  bool found = false;
  std::vector<std::size_t> vertex; ///< vertex[k]: the loop position of polygon corner k
};

namespace border_internal {

// Corners at loop positions, the first at `anchor` labelled `label0`, the others following in
// loop order with labels label0 + 1, ... (mod m). Returns the cost (infinite when impossible).
inline double corners_from(const std::vector<double>& s, const std::vector<double>& tau,
                           const std::vector<Border_chord>& chords, std::size_t anchor,
                           std::size_t label0, std::vector<std::size_t>& vertex)
{
  const std::size_t n = s.size(), m = tau.size();
  const double inf = std::numeric_limits<double>::infinity();
  // Chords in positions relative to the anchor (0 .. n-1; n is the anchor again).
  std::vector<std::size_t> min_end(n + 2, n + 1); // min_end[a]: smallest b of a chord (a', b), a' >= a
  auto add = [&](std::size_t a, std::size_t b) { min_end[a] = (std::min)(min_end[a], b); };
  for (const auto& c : chords) {
    std::size_t a = (c[0] + n - anchor) % n, b = (c[1] + n - anchor) % n;
    if (a > b)
      std::swap(a, b);
    add(a, b);
    if (a == 0) // the anchor seen from the last side, as position n
      add(b, n);
  }
  for (std::size_t a = n + 1; a-- > 0;)
    min_end[a] = (std::min)(min_end[a], min_end[a + 1]);
  // far[a]: the last position a side starting at a may end at.
  std::vector<std::size_t> far(n + 1);
  for (std::size_t a = 0; a <= n; ++a)
    far[a] = (std::min)(n, min_end[a] - 1);
  auto cost = [&](std::size_t t, std::size_t pos) {
    return cyclic_gap(s[(pos + anchor) % n], tau[(label0 + t) % m]);
  };
  std::vector<double> previous(n, inf), current(n, inf);
  std::vector<std::vector<std::size_t>> from(m, std::vector<std::size_t>(n, 0));
  previous[0] = cost(0, 0);
  for (std::size_t t = 1; t < m; ++t) {
    std::fill(current.begin(), current.end(), inf);
    std::deque<std::size_t> window; // positions a < b with far[a] >= b, increasing costs
    std::size_t low = 0;
    for (std::size_t b = 1; b < n; ++b) {
      const std::size_t a = b - 1;
      if (previous[a] < inf) {
        while (!window.empty() && previous[window.back()] >= previous[a])
          window.pop_back();
        window.push_back(a);
      }
      while (low < b && far[low] < b)
        ++low;
      while (!window.empty() && window.front() < low)
        window.pop_front();
      if (!window.empty()) {
        current[b] = previous[window.front()] + cost(t, b);
        from[t][b] = window.front();
      }
    }
    std::swap(previous, current);
  }
  double best = inf;
  std::size_t last = 0;
  for (std::size_t a = 0; a < n; ++a)
    if (previous[a] < best && far[a] >= n)
      best = previous[a], last = a;
  if (!(best < inf))
    return inf;
  vertex.assign(m, 0);
  for (std::size_t t = m; t-- > 0;) {
    vertex[(label0 + t) % m] = (last + anchor) % n;
    last = from[t][last];
  }
  return best;
}

} // namespace border_internal

inline Corner_choice choose_corners(const std::vector<double>& s, const std::vector<double>& tau,
                                    const std::vector<Border_chord>& chords)
{
  const std::size_t n = s.size(), m = tau.size();
  Corner_choice choice;
  if (n < m || m == 0)
    return choice;
  const double inf = std::numeric_limits<double>::infinity();
  if (border_internal::corners_from(s, tau, chords, 0, 0, choice.vertex) < inf) {
    choice.found = true;
    return choice;
  }
  // Some corner lies strictly inside the shortest arc a chord cuts off.
  std::size_t first = 0, size = n + 1;
  for (const auto& c : chords) {
    const std::size_t inside = c[1] - c[0] - 1, outside = n - (c[1] - c[0]) - 1;
    if (inside < size)
      first = c[0] + 1, size = inside;
    if (outside < size)
      first = c[1] + 1, size = outside;
  }
  double best = inf;
  std::vector<std::size_t> vertex;
  for (std::size_t i = 0; i < size; ++i)
    for (std::size_t label = 0; label < m; ++label) {
      const double c = border_internal::corners_from(s, tau, chords, (first + i) % n, label, vertex);
      if (c < best) {
        best = c;
        choice.vertex = vertex;
      }
    }
  choice.found = best < inf;
  return choice;
}

/// The perimeter fractions of the corners of the polygon `ccw` (given anticlockwise) walked
/// clockwise from ccw[0], and that corner sequence.
inline std::vector<double> corner_fractions(const std::vector<Uv>& ccw, std::vector<Uv>& clockwise)
{
  const std::size_t m = ccw.size();
  clockwise.assign(m, Uv{0., 0.});
  for (std::size_t k = 0; k < m; ++k)
    clockwise[k] = ccw[(m - k) % m];
  std::vector<double> tau(m, 0.);
  double total = 0;
  for (std::size_t k = 0; k < m; ++k) {
    tau[k] = total;
    const Uv& a = clockwise[k];
    const Uv& b = clockwise[(k + 1) % m];
    total += std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  for (double& t : tau)
    t /= total;
  return tau;
}

/// Places the border vertices on the polygon: vertex `corner_vertex[k]` on clockwise corner k,
/// the vertices between two corners spread along their side by their fractions `s`.
inline std::vector<Uv> place_on_polygon(const std::vector<double>& s,
                                        const std::vector<Uv>& clockwise,
                                        const std::vector<std::size_t>& corner_vertex)
{
  const std::size_t n = s.size(), m = clockwise.size();
  std::vector<Uv> uv(n);
  for (std::size_t k = 0; k < m; ++k) {
    const Uv& a = clockwise[k];
    const Uv& b = clockwise[(k + 1) % m];
    const std::size_t first = corner_vertex[k], end = corner_vertex[(k + 1) % m];
    auto along = [&](std::size_t i) { return std::fmod(s[i] - s[first] + 1., 1.); };
    const double side = (std::fmod(s[end] - s[first] + 1., 1.));
    for (std::size_t i = first; i != end; i = (i + 1) % n) {
      const double t = side > 0 ? along(i) / side : 0.;
      uv[i] = {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])};
    }
  }
  return uv;
}

/// Throws `bad_parameter` unless `polygon` is a strictly convex polygon (any orientation) with at
/// least three vertices; exact predicates of the kernel of Point_2. Returns true when it is given
/// anticlockwise.
template <class Point_2>
bool check_convex_polygon(const std::vector<Point_2>& polygon, const char* caller)
{
  const std::size_t m = polygon.size();
  if (m < 3)
    throw_input_error(Error_kind::bad_parameter, caller, ": the border polygon has ", m,
                      " vertices; a convex polygon needs at least 3");
  for (const auto& p : polygon)
    if (!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())))
      throw_input_error(Error_kind::bad_parameter, caller, ": the border polygon has a non-finite vertex");
  const CGAL::Orientation first =
      CGAL::orientation(polygon[m - 1], polygon[0], polygon[1]);
  std::size_t minima = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Point_2& a = polygon[(i + m - 1) % m];
    const Point_2& b = polygon[i];
    const Point_2& c = polygon[(i + 1) % m];
    const CGAL::Orientation o = CGAL::orientation(a, b, c);
    if (o == CGAL::COLLINEAR || o != first)
      throw_input_error(Error_kind::bad_parameter, caller, ": the border polygon is not strictly ",
                        "convex: its vertex ", i, " (", CGAL::to_double(b.x()), ", ",
                        CGAL::to_double(b.y()), ") is ",
                        o == CGAL::COLLINEAR ? "aligned with its neighbours" : "a reflex corner");
    // A convex polygon winds once: one local minimum in the lexicographic (y, x) order.
    if (CGAL::compare_yx(b, a) == CGAL::SMALLER && CGAL::compare_yx(b, c) == CGAL::SMALLER)
      ++minima;
  }
  if (minima != 1)
    throw_input_error(Error_kind::bad_parameter, caller, ": the border polygon turns ", minima,
                      " times around its interior; a convex polygon turns once");
  return first == CGAL::LEFT_TURN;
}

} // namespace parameterization
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_BORDER_H
