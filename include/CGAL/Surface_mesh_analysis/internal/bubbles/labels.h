// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_LABELS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_LABELS_H

// The morphological label of a vertex at one scale: thesis Section 2.3.1 (classification by the
// number of components of γ(p, R)), 2.3.2 (curvature L = length(γ)/R against T_s = √2 π and
// T_b = 2π), 2.3.3 (relative length l2/l1 against T_c = 1/2), 2.3.4 (status: concave/convex from
// ⟨N, b − p⟩, full/empty from the average-plane normals of the components) and Table 2.1.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace bubbles {

// What the label rule needs of one curve, in doubles.
struct Curve_summary
{
  double length;
  double status; // 1 component: ⟨N, b − p⟩; several: ⟨n, (p − b)/|p − b|⟩
};

// Label codes in the order of Table 2.1 (matches the public enum).
enum Code { tip, pit, mount, dip, blend, limb, well, joint, funnel, split, hollow, none };

struct Label_result
{
  Code code = none;
  double length_ratio = 0;   // total length / R
  double length_quotient = 0; // l2 / l1 of the two longest curves (0 with fewer than two)
  bool convex_or_full = true;
};

inline Label_result label(const std::vector<Curve_summary>& curves, double R, double Ts, double Tb,
                          double Tc)
{
  Label_result r;
  if (curves.empty())
    return r;
  double total = 0;
  std::vector<double> lengths;
  double status = 0;
  for (const Curve_summary& c : curves) {
    total += c.length;
    lengths.push_back(c.length);
    status += c.status;
  }
  r.length_ratio = total / R;
  std::sort(lengths.begin(), lengths.end(), [](double a, double b) { return a > b; });
  if (lengths.size() >= 2)
    r.length_quotient = lengths[0] > 0 ? lengths[1] / lengths[0] : 1;
  if (curves.size() == 1) {
    // concave when p lies below the curve (⟨N, b − p⟩ > 0); ties count as convex.
    r.convex_or_full = !(status > 0);
    const bool convex = r.convex_or_full;
    if (r.length_ratio <= Ts)
      r.code = convex ? tip : pit;
    else if (r.length_ratio <= Tb)
      r.code = convex ? mount : dip;
    else
      r.code = blend;
    return r;
  }
  // full when the average-plane normals point towards p (summed over the components); ties: full.
  r.convex_or_full = !(status < 0);
  const bool full = r.convex_or_full;
  if (curves.size() == 2)
    r.code = r.length_quotient >= Tc ? (full ? limb : well) : (full ? joint : funnel);
  else
    r.code = full ? split : hollow;
  return r;
}

} // namespace bubbles
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_LABELS_H
