// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DOMAIN_FIELD_DOMAIN_CONTOURS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DOMAIN_FIELD_DOMAIN_CONTOURS_H

// The iso-contours ψ⁻¹(α) = φ(C_α(M)) on the parameter domain (Section 5.3), traced on the
// domain's triangles: which sides cross α is decided by comparing the stored doubles with α
// (a vertex at α counts as above, the rule of isocontours.h), the crossing point of a side is
// computed once from its lower end, and the segments are chained through the domain's sides, so
// a contour stops at a seam and goes on from the seam's other copy elsewhere in the domain.

#include <CGAL/Surface_mesh_analysis/internal/domain_field/domain_links.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace domain_field {

/// One chain of crossing points of a level.
struct Uv_polyline
{
  std::vector<std::array<double, 2>> points;
  bool closed = false;
};

/// The contour of `alpha` on the domain `d` with UVs `uv` and values `value` per copy.
inline std::vector<Uv_polyline> domain_contour(const Domain_mesh& d, const std::vector<std::array<double, 2>>& uv,
                                               const std::vector<double>& value, double alpha)
{
  const std::size_t S = d.slot_copy.size();
  const auto below = [&](std::size_t t, std::size_t j) { return value[d.copy_at(t, j)] < alpha; };
  // a side and the side across it are one domain edge: its key is the smaller slot
  const auto key = [&](std::size_t s) { return d.across[s] == none ? s : (std::min)(s, d.across[s]); };
  std::vector<std::array<std::size_t, 2>> partner(S, {{none, none}});
  std::vector<std::array<double, 2>> point(S);
  const auto add_partner = [&](std::size_t k, std::size_t other) {
    partner[k][partner[k][0] == none ? 0 : 1] = other;
  };
  for (std::size_t t = 0; 3 * t < S; ++t) {
    std::array<std::size_t, 2> crossed{{none, none}};
    std::size_t count = 0;
    for (std::size_t j = 0; j < 3; ++j) {
      if (below(t, j + 2) == below(t, j)) // side j joins corners j - 1 and j
        continue;
      const std::size_t k = key(3 * t + j);
      const std::size_t a = d.copy_at(t, j + 2), b = d.copy_at(t, j);
      const std::size_t lo = value[a] < alpha ? a : b, hi = lo == a ? b : a;
      const double s = (alpha - value[lo]) / (value[hi] - value[lo]); // value[hi] >= alpha > value[lo]
      point[k] = {{uv[lo][0] + s * (uv[hi][0] - uv[lo][0]), uv[lo][1] + s * (uv[hi][1] - uv[lo][1])}};
      crossed[count++] = k;
    }
    if (count == 2) {
      add_partner(crossed[0], crossed[1]);
      add_partner(crossed[1], crossed[0]);
    }
  }
  std::vector<char> used(S, 0);
  std::vector<Uv_polyline> lines;
  const auto push_point = [](Uv_polyline& line, const std::array<double, 2>& p) {
    if (line.points.empty() || line.points.back() != p) // a contour through a vertex at α
      line.points.push_back(p);
  };
  const auto trace = [&](std::size_t k0, bool closed) {
    Uv_polyline line;
    line.closed = closed;
    std::size_t previous = none, k = k0;
    while (k != none && !used[k]) {
      used[k] = 1;
      push_point(line, point[k]);
      const std::size_t next = partner[k][0] != previous ? partner[k][0] : partner[k][1];
      previous = k;
      k = next;
    }
    if (closed && line.points.size() > 1 && line.points.front() == line.points.back())
      line.points.pop_back();
    if (line.points.size() >= 2)
      lines.push_back(std::move(line));
  };
  // arcs from the domain's border first (their ends have one partner), then the cycles
  for (std::size_t k = 0; k < S; ++k)
    if (!used[k] && partner[k][0] != none && partner[k][1] == none)
      trace(k, false);
  for (std::size_t k = 0; k < S; ++k)
    if (!used[k] && partner[k][0] != none)
      trace(k, true);
  return lines;
}

} // namespace domain_field
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DOMAIN_FIELD_DOMAIN_CONTOURS_H
