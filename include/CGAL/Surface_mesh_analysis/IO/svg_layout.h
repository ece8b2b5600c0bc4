// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_IO_SVG_LAYOUT_H
#define CGAL_SURFACE_MESH_ANALYSIS_IO_SVG_LAYOUT_H

/// \file svg_layout.h
/// SVG pictures of UV layouts: the faces of a parameterized mesh in the plane, optionally
/// coloured by a per-face value (for example the L2 stretch of distortion.h), the boundary in
/// black and extra segments (a cut) in red.

#include <CGAL/Surface_mesh_analysis/IO/output_file.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/render/scale_labels.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace IO {

/// Options of `write_svg_layout()`.
struct Svg_layout_options
{
  double size = 800;         ///< width and height of the picture, in pixels
  double margin = 10;        ///< blank border, in pixels
  bool draw_edges = true;    ///< draw every edge thinly (a wireframe)
  double edge_width = 0.4;   ///< wireframe line width
  double boundary_width = 1.5; ///< width of the boundary and of the highlighted segments
  /// Range of the colour scale of the face values; NaN: the 2nd and 98th percentiles of the
  /// finite values (a few extreme faces would otherwise flatten the scale).
  double value_min = std::numeric_limits<double>::quiet_NaN();
  /// Upper end of the colour scale of the face values; NaN: the 98th percentile (see `value_min`).
  double value_max = std::numeric_limits<double>::quiet_NaN();
  std::string title;         ///< drawn in the top-left corner when not empty
  /// When the faces are coloured by value: draw a colour scale below the layout (the picture
  /// grows by `color_scale_height`), a bar of the colours from the low end of the range (left) to
  /// the high end (right) with the two values at its ends and the one in its middle, and
  /// `value_name` above it. False: the bare layout, `size` × `size`.
  bool color_scale = true;
  /// The name of the quantity the faces are coloured by (for example "L2 stretch"), the title
  /// of the colour scale; empty: "value".
  std::string value_name;
  /// Height in pixels of the band of the colour scale under the layout.
  double color_scale_height = 56;
  /// The colour of each highlighted segment (an SVG colour such as "#1f77b4"); used when it has
  /// one entry per segment, otherwise every highlighted segment is red.
  std::vector<std::string> highlighted_colors;
};

/// A 2D segment to highlight (for example an edge of a cut), in UV coordinates.
using Svg_segment = std::array<std::array<double, 2>, 2>;

namespace internal {

/// Blue (0) - white (0.5) - red (1), as "#rrggbb".
inline std::string diverging_colour(double t)
{
  t = std::isfinite(t) ? (std::min)(1., (std::max)(0., t)) : 1.;
  double r, g, b;
  if (t < 0.5) {
    const double s = t / 0.5;
    r = 0.23 + s * (0.97 - 0.23), g = 0.30 + s * (0.97 - 0.30), b = 0.75 + s * (0.97 - 0.75);
  } else {
    const double s = (t - 0.5) / 0.5;
    r = 0.97 + s * (0.71 - 0.97), g = 0.97 + s * (0.02 - 0.97), b = 0.97 + s * (0.15 - 0.97);
  }
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", int(255 * r), int(255 * g), int(255 * b));
  return buffer;
}

/// `text` with the five characters XML reserves escaped, to be written as text or an attribute.
inline std::string xml_escaped(const std::string& text)
{
  std::string out;
  for (char c : text)
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  return out;
}

/// The colour scale of `write_svg_layout()`: 64 rectangles of `diverging_colour()` from
/// `vmin` to `vmax` in a band of height `band` below the square layout of side `size`.
inline void write_svg_color_scale(std::ostream& out, const std::vector<double>& face_values, double vmin,
                                  double vmax, const std::string& name, double size, double margin, double band)
{
  bool below = false, above = false;
  for (double v : face_values) {
    below = below || v < vmin;
    above = above || v > vmax;
  }
  const double x0 = margin, length = (std::min)(size - 2 * margin, 320.0), top = size + 0.3 * band;
  const double height = 0.22 * band;
  constexpr int steps = 64;
  char buffer[160];
  out << "<g class=\"color-scale\" font-family=\"sans-serif\" font-size=\"12\">\n";
  out << "<text x=\"" << x0 << "\" y=\"" << top - 5 << "\">" << xml_escaped(name.empty() ? "value" : name)
      << "</text>\n";
  for (int k = 0; k < steps; ++k) {
    std::snprintf(buffer, sizeof buffer, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"%s\"/>\n",
                  x0 + length * k / steps, top, length / steps + 0.01, height,
                  diverging_colour((k + 0.5) / steps).c_str());
    out << buffer;
  }
  std::snprintf(buffer, sizeof buffer,
                "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" stroke=\"#333333\" "
                "stroke-width=\"0.6\"/>\n",
                x0, top, length, height);
  out << buffer;
  const double label_y = top + height + 14;
  // "≤ " and "≥ " when some face values lie beyond an end (their faces have the end's colour).
  const auto values = Surface_mesh_analysis::internal::render::scale_labels(vmin, vmax);
  const std::array<std::pair<std::string, const char*>, 3> labels = {
      {{(below ? "\u2264 " : "") + values[0], "start"},
       {values[1], "middle"},
       {(above ? "\u2265 " : "") + values[2], "end"}}};
  for (std::size_t i = 0; i < labels.size(); ++i)
    out << "<text class=\"color-scale-" << (i == 0 ? "min" : i == 1 ? "mid" : "max") << "\" x=\""
        << x0 + length * double(i) / 2 << "\" y=\"" << label_y << "\" text-anchor=\"" << labels[i].second << "\">"
        << labels[i].first << "</text>\n";
  out << "</g>\n";
}

} // namespace internal

/// Writes the UV layout of `tm` to `out` as SVG. `face_values`, when not empty, holds one value
/// per face in the order of `faces(tm)` and colours the faces (blue = low, red = high), with a
/// colour scale below the layout unless `options.color_scale` is false; the border edges of `tm`
/// are drawn in black and `highlighted` segments in red (or in `options.highlighted_colors`).
/// Texts (the title, the value name) are escaped, so the file is well-formed XML whatever they
/// hold.
///
/// \ingroup PkgSmaIO
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexUVMap readable property map, vertex -> `Point_2`
/// \param out the stream written to
/// \param tm the mesh whose faces are drawn, of vertices `uv`
/// \param uv the UV of every vertex
/// \param face_values one value per face in the order of `faces(tm)`, colouring the faces, or
///        empty (faces not coloured)
/// \param highlighted the segments drawn in red (or in `options.highlighted_colors`), in UV
/// \param options the size, widths, colour range, title and colour scale of the picture
/// \pre the UVs are finite (non-finite UVs are written as 0)
/// \complexity O(n)
/// \throws nothing (stream errors are the stream's)
template <class TriangleMesh, class VertexUVMap>
void write_svg_layout(std::ostream& out, const TriangleMesh& tm, VertexUVMap uv,
                      const std::vector<double>& face_values = {},
                      const std::vector<Svg_segment>& highlighted = {},
                      const Svg_layout_options& options = Svg_layout_options())
{
  auto to_d = [](const auto& x) {
    const double d = CGAL::to_double(x);
    return std::isfinite(d) ? d : 0.;
  };
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
  for (auto v : vertices(tm)) {
    const auto p = get(uv, v);
    xmin = (std::min)(xmin, to_d(p.x()));
    xmax = (std::max)(xmax, to_d(p.x()));
    ymin = (std::min)(ymin, to_d(p.y()));
    ymax = (std::max)(ymax, to_d(p.y()));
  }
  if (!(xmax >= xmin))
    xmin = ymin = 0, xmax = ymax = 1;
  const double extent = (std::max)((std::max)(xmax - xmin, ymax - ymin), 1e-300);
  const double scale = (options.size - 2 * options.margin) / extent;
  auto X = [&](double x) { return options.margin + (x - xmin) * scale; };
  auto Y = [&](double y) { return options.size - options.margin - (y - ymin) * scale; }; // y up

  double vmin = options.value_min, vmax = options.value_max;
  if (!face_values.empty() && (std::isnan(vmin) || std::isnan(vmax))) {
    std::vector<double> finite;
    for (double v : face_values)
      if (std::isfinite(v))
        finite.push_back(v);
    std::sort(finite.begin(), finite.end());
    const auto percentile = [&](double q) {
      return finite[std::size_t(q * double(finite.size() - 1))];
    };
    if (std::isnan(vmin))
      vmin = finite.empty() ? 0 : percentile(0.02);
    if (std::isnan(vmax))
      vmax = finite.empty() ? 1 : percentile(0.98);
  }
  const double range = vmax > vmin ? vmax - vmin : 1;

  // Sizes and widths as given ("0.4", not the 17 digits of an Output_file's stream); the
  // coordinates are pixels of the picture, written with two decimals below.
  const auto caller_precision = out.precision(6);
  const bool with_scale = options.color_scale && !face_values.empty();
  const double height = options.size + (with_scale ? options.color_scale_height : 0);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << options.size << "\" height=\""
      << height << "\" viewBox=\"0 0 " << options.size << " " << height << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<g stroke-linejoin=\"round\">\n";
  char buffer[160];
  std::size_t index = 0;
  for (auto f : faces(tm)) {
    std::string points;
    for (auto v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
      const auto p = get(uv, v);
      std::snprintf(buffer, sizeof buffer, "%.2f,%.2f ", X(to_d(p.x())), Y(to_d(p.y())));
      points += buffer;
    }
    const std::string fill =
        face_values.empty() ? std::string("#dde6f0")
                            : internal::diverging_colour((face_values[index] - vmin) / range);
    out << "<polygon points=\"" << points << "\" fill=\"" << fill << "\"";
    if (options.draw_edges)
      out << " stroke=\"#555555\" stroke-width=\"" << options.edge_width << "\"";
    out << "/>\n";
    ++index;
  }
  out << "</g>\n<g stroke=\"black\" stroke-width=\"" << options.boundary_width
      << "\" stroke-linecap=\"round\">\n";
  for (auto h : halfedges(tm))
    if (is_border(h, tm)) {
      const auto a = get(uv, source(h, tm)), b = get(uv, target(h, tm));
      std::snprintf(buffer, sizeof buffer, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n",
                    X(to_d(a.x())), Y(to_d(a.y())), X(to_d(b.x())), Y(to_d(b.y())));
      out << buffer;
    }
  out << "</g>\n<g stroke=\"#d01010\" stroke-width=\"" << options.boundary_width * 1.5
      << "\" stroke-linecap=\"round\">\n";
  const bool coloured = options.highlighted_colors.size() == highlighted.size();
  for (std::size_t i = 0; i < highlighted.size(); ++i) {
    const Svg_segment& s = highlighted[i];
    std::snprintf(buffer, sizeof buffer, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"",
                  X(s[0][0]), Y(s[0][1]), X(s[1][0]), Y(s[1][1]));
    out << buffer;
    if (coloured)
      out << " stroke=\"" << internal::xml_escaped(options.highlighted_colors[i]) << "\"";
    out << "/>\n";
  }
  out << "</g>\n";
  if (!options.title.empty())
    out << "<text x=\"" << options.margin + 4 << "\" y=\"" << options.margin + 16
        << "\" font-family=\"sans-serif\" font-size=\"14\">" << internal::xml_escaped(options.title) << "</text>\n";
  if (with_scale)
    internal::write_svg_color_scale(out, face_values, vmin, vmin + range, options.value_name, options.size,
                                    options.margin, options.color_scale_height);
  out << "</svg>\n";
  out.precision(caller_precision);
}

/// Writes the layout to the file `path` (see the stream overload) through an `Output_file`: a
/// failure leaves no partial file.
/// \ingroup PkgSmaIO
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexUVMap readable property map, vertex -> `Point_2`
/// \param path the SVG file written
/// \param tm the mesh whose faces are drawn, of vertices `uv`
/// \param uv the UV of every vertex
/// \param face_values one value per face in the order of `faces(tm)`, colouring the faces, or
///        empty (faces not coloured)
/// \param highlighted the segments drawn in red (or in `options.highlighted_colors`), in UV
/// \param options the size, widths, colour range, title and colour scale of the picture
/// \throws Invalid_input (`unreadable_file`) when the file cannot be created or written (the
///         message names the path and the system's reason)
template <class TriangleMesh, class VertexUVMap>
void write_svg_layout(const std::string& path, const TriangleMesh& tm, VertexUVMap uv,
                      const std::vector<double>& face_values = {},
                      const std::vector<Svg_segment>& highlighted = {},
                      const Svg_layout_options& options = Svg_layout_options())
{
  Output_file file(path);
  write_svg_layout(file.stream(), tm, uv, face_values, highlighted, options);
  file.commit();
}

} // namespace IO
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_IO_SVG_LAYOUT_H
