// What the commands that cut and parameterize surfaces (param, cut, analyze) write alike: the
// distortion measures as JSON and the cut curves as polylines of a picture.

#ifndef SMA_PARAMETERIZATION_OUTPUT_H
#define SMA_PARAMETERIZATION_OUTPUT_H

#include "option_values.h"

#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/convex_combination_parameterization.h>
#include <CGAL/Surface_mesh_analysis/distortion.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace sma {

/// The weight family named by `--weights` (the names of `sma param --help`).
inline CGAL::Surface_mesh_analysis::Weight_type parse_weights(const std::string& name)
{
  using W = CGAL::Surface_mesh_analysis::Weight_type;
  return parse_choice<W>("weights", name,
                         {{"uniform", W::uniform},
                          {"inverse-distance", W::inverse_distance},
                          {"shape-preserving", W::shape_preserving},
                          {"mean-value", W::mean_value},
                          {"harmonic", W::harmonic},
                          {"conformal", W::conformal}});
}

/// The distortion measures of a parameterization (distortion.h) as JSON; an infinite value
/// (a degenerate face) is written as "inf".
inline nlohmann::json distortion_json(const CGAL::Surface_mesh_analysis::Distortion_summary& s)
{
  auto finite = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json("inf"); };
  return {{"faces", s.faces},
          {"flipped_faces", s.flipped_faces},
          {"degenerate_uv_faces", s.degenerate_uv_faces},
          {"degenerate_3d_faces", s.degenerate_3d_faces},
          {"area_3d", s.area_3d},
          {"area_uv", s.area_uv},
          {"stretch_L2", finite(s.stretch_L2)},
          {"stretch_Linf", finite(s.stretch_Linf)},
          {"normalized_stretch_L2", finite(s.normalized_stretch_L2)},
          {"normalized_stretch_Linf", finite(s.normalized_stretch_Linf)},
          {"mean_E1", finite(s.mean_E1)},
          {"mean_E2", finite(s.mean_E2)},
          {"mean_E3", finite(s.mean_E3)},
          {"mean_E4", finite(s.mean_E4)},
          {"max_E1", finite(s.max_E1)},
          {"area_distortion", finite(s.area_distortion)},
          {"mean_angle_distortion", s.mean_angle_distortion},
          {"max_angle_distortion", s.max_angle_distortion},
          {"dirichlet_energy", finite(s.dirichlet_energy)},
          {"conformal_energy", finite(s.conformal_energy)}};
}

/// The curves of a cut graph (`Cut_graph::curves`) as polylines of a picture, each in its own
/// categorical colour.
template <class CurveRange>
std::vector<CGAL::Surface_mesh_analysis::IO::Highlighted_polyline> cut_curve_polylines(const CurveRange& curves)
{
  namespace SMA = CGAL::Surface_mesh_analysis;
  std::vector<SMA::IO::Highlighted_polyline> lines;
  std::size_t i = 0;
  for (const auto& curve : curves) {
    SMA::IO::Highlighted_polyline line;
    for (const auto& p : curve.polyline)
      line.points.push_back({{p.x(), p.y(), p.z()}});
    line.closed = curve.closed;
    line.color = SMA::IO::categorical_color(2 + i++);
    lines.push_back(std::move(line));
  }
  return lines;
}

} // namespace sma

#endif // SMA_PARAMETERIZATION_OUTPUT_H
