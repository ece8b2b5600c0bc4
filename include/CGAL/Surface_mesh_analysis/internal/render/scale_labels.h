// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_SCALE_LABELS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_SCALE_LABELS_H

// The value labels of the colour scales of IO/render_mesh.h and IO/svg_layout.h.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace render {

/// `value` with `decimals` decimals, trailing zeros (and a trailing point) removed, "-0" as "0".
inline std::string fixed_label(double value, int decimals)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string s = buffer;
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.')
      s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

/// The labels of the two ends of a scale from `low` to `high` and of its middle, all with the
/// decimals that show the range with 3 significant digits (1, 2, 3 rather than 1.00, 2.00, 3.00;
/// -0.493, 0, 0.494 rather than a middle of 0.000167); values beyond 10^7 or an empty range in
/// 3 significant digits ("1.23e+08").
inline std::array<std::string, 3> scale_labels(double low, double high)
{
  const double middle = low / 2 + high / 2, range = std::abs(high - low);
  const bool fixed = range > 0 && std::isfinite(range) && (std::max)(std::abs(low), std::abs(high)) < 1e7;
  if (fixed) {
    const int decimals = (std::min)(9, (std::max)(0, 2 - int(std::floor(std::log10(range)))));
    return {fixed_label(low, decimals), fixed_label(middle, decimals), fixed_label(high, decimals)};
  }
  std::array<std::string, 3> labels;
  const std::array<double, 3> values = {low, middle, high};
  for (std::size_t i = 0; i < 3; ++i) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", values[i] == 0 ? 0.0 : values[i]);
    labels[i] = buffer;
  }
  return labels;
}

} // namespace render
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_RENDER_SCALE_LABELS_H
