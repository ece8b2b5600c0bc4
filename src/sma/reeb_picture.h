// The picture of a Reeb graph over its mesh, shared by `sma reeb --png` and `sma analyze`.

#ifndef SMA_REEB_PICTURE_H
#define SMA_REEB_PICTURE_H

#include "command.h"

#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/reeb_graph.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace sma {

namespace SMA = CGAL::Surface_mesh_analysis;

/// Blue minima, red maxima, green saddles, grey otherwise.
inline SMA::IO::Rgb reeb_kind_color(SMA::Reeb_node_kind kind)
{
  switch (kind) {
    case SMA::Reeb_node_kind::minimum: return {40, 90, 220};
    case SMA::Reeb_node_kind::maximum: return {220, 40, 40};
    case SMA::Reeb_node_kind::saddle: return {30, 170, 60};
    default: return {120, 120, 120};
  }
}

/// The contours of an extended Reeb graph as thin white polylines.
inline std::vector<SMA::IO::Highlighted_polyline> contour_polylines(const Mesh& mesh,
                                                                    const std::vector<SMA::Reeb_contour<Mesh>>& contours)
{
  std::vector<SMA::IO::Highlighted_polyline> lines;
  auto point = [&](Mesh::Vertex_index v) {
    const auto& p = mesh.point(v);
    return std::array<double, 3>{p.x(), p.y(), p.z()};
  };
  for (const auto& c : contours) {
    SMA::IO::Highlighted_polyline line;
    for (auto h : c.curve.halfedges)
      line.points.push_back(point(mesh.source(h)));
    if (!c.curve.closed)
      line.points.push_back(point(mesh.target(c.curve.halfedges.back())));
    line.closed = c.curve.closed;
    line.color = {250, 250, 250};
    line.width = 1.5;
    lines.push_back(std::move(line));
  }
  return lines;
}

/// `graph` drawn over `mesh` as `options` renders it (its colours): the `contours` hidden behind
/// the surface, the graph seen through it. Three renders with one camera, composited where the
/// graph changed a pixel.
inline SMA::IO::Image reeb_picture(const Mesh& mesh, SMA::IO::Render_options<Mesh> options,
                                   const std::vector<SMA::IO::Highlighted_polyline>& contours,
                                   const SMA::Reeb_graph<Mesh>& graph)
{
  const auto plain = SMA::IO::render_mesh(mesh, options);
  options.polylines = contours;
  options.polyline_depth_tolerance = 0.005;
  auto picture = SMA::IO::render_mesh(mesh, options);
  options.polylines.clear();
  for (const auto& arc : graph.arcs) {
    SMA::IO::Highlighted_polyline line;
    line.points = arc.polyline;
    line.color = {20, 20, 20};
    line.width = 3;
    options.polylines.push_back(line);
  }
  for (const auto& node : graph.nodes) {
    SMA::IO::Highlighted_polyline dot;
    dot.points = {node.position, node.position};
    dot.color = reeb_kind_color(node.kind);
    dot.width = 12;
    options.polylines.push_back(dot);
  }
  options.polyline_depth_tolerance = std::numeric_limits<double>::infinity();
  const auto with_graph = SMA::IO::render_mesh(mesh, options);
  for (std::size_t i = 0; i + 3 < picture.rgba.size(); i += 4) {
    const auto pixel = with_graph.rgba.begin() + long(i);
    if (!std::equal(pixel, pixel + 4, plain.rgba.begin() + long(i)))
      std::copy(pixel, pixel + 4, picture.rgba.begin() + long(i));
  }
  return picture;
}

} // namespace sma

#endif // SMA_REEB_PICTURE_H
