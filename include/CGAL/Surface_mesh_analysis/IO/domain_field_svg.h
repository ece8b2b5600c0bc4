// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_IO_DOMAIN_FIELD_SVG_H
#define CGAL_SURFACE_MESH_ANALYSIS_IO_DOMAIN_FIELD_SVG_H

/// \file domain_field_svg.h
/// The contour picture of the 2.5D analysis (domain_field.h): the parameter domain's triangles in
/// light grey, its seams in orange and the surface's boundary in black, ψ's iso-contours coloured
/// by level (viridis, with a colour scale), and the critical points as dots (minima blue, maxima
/// red, saddles green; one dot per copy of a vertex on a seam).

#include <CGAL/Surface_mesh_analysis/IO/output_file.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/domain_field.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <string>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace IO {

/// Options of `write_domain_field_svg()`.
struct Domain_field_svg_options
{
  double size = 800;          ///< width and height of the domain's square, in pixels
  double margin = 16;         ///< blank border, in pixels
  double contour_width = 1.6; ///< width of the contours, in pixels
  double point_radius = 5;    ///< radius of the critical points' dots, in pixels
  bool draw_edges = true;     ///< draw the domain's edges thinly
  std::string title;          ///< drawn above the legend when not empty
};

namespace internal {

inline std::string svg_colour(const Rgb& c)
{
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", int(c.r), int(c.g), int(c.b));
  return buffer;
}

/// `text` with the characters XML reserves escaped.
inline std::string svg_escape(const std::string& text)
{
  std::string out;
  for (char c : text)
    out += c == '<' ? std::string("&lt;") : c == '>' ? std::string("&gt;") : c == '&' ? std::string("&amp;")
                                                                        : std::string(1, c);
  return out;
}

/// The colour of a kind of critical point, as in `sma reeb`'s pictures.
inline Rgb critical_point_colour(Critical_point_kind kind)
{
  switch (kind) {
    case Critical_point_kind::minimum: return {40, 90, 220};
    case Critical_point_kind::maximum: return {220, 40, 40};
    case Critical_point_kind::saddle: return {30, 170, 60};
    default: return {120, 120, 120};
  }
}

/// A dot: a circle for an extremum, a diamond for a saddle.
inline void svg_marker(std::ostream& out, Critical_point_kind kind, double x, double y, double r,
                       const std::string& title)
{
  char buffer[200];
  const std::string fill = svg_colour(critical_point_colour(kind));
  if (kind == Critical_point_kind::saddle)
    std::snprintf(buffer, sizeof buffer, "<polygon points=\"%.2f,%.2f %.2f,%.2f %.2f,%.2f %.2f,%.2f\"",
                  x, y - 1.3 * r, x + 1.3 * r, y, x, y + 1.3 * r, x - 1.3 * r, y);
  else
    std::snprintf(buffer, sizeof buffer, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\"", x, y, r);
  out << buffer << " fill=\"" << fill << "\" stroke=\"black\" stroke-width=\"1\">";
  if (!title.empty())
    out << "<title>" << title << "</title>";
  out << (kind == Critical_point_kind::saddle ? "</polygon>\n" : "</circle>\n");
}

} // namespace internal

/// Writes the contour picture of `analysis` to `out` as SVG: the domain fitted in a square of
/// `options.size` pixels (u to the right, v up), a legend and colour scale to its right.
///
/// \ingroup PkgSmaIO
///
/// \tparam TriangleMesh the mesh type of the analysis
/// \param out the stream written to
/// \param analysis the result of `analyze_field_on_domain()`
/// \param options the size and content of the picture
/// \complexity O(n + K) for n domain triangles and K contour points
/// \throws nothing (stream errors are the stream's)
template <class TriangleMesh>
void write_domain_field_svg(std::ostream& out, const Domain_field_analysis<TriangleMesh>& analysis,
                            const Domain_field_svg_options& options = Domain_field_svg_options())
{
  const auto& d = analysis.domain;
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
  for (const auto& p : d.uv) {
    xmin = (std::min)(xmin, p[0]);
    xmax = (std::max)(xmax, p[0]);
    ymin = (std::min)(ymin, p[1]);
    ymax = (std::max)(ymax, p[1]);
  }
  if (!(xmax >= xmin))
    xmin = ymin = 0, xmax = ymax = 1;
  const double extent = (std::max)((std::max)(xmax - xmin, ymax - ymin), 1e-300);
  const double scale = (options.size - 2 * options.margin) / extent;
  const auto X = [&](double x) { return options.margin + (x - xmin) * scale; };
  const auto Y = [&](double y) { return options.size - options.margin - (y - ymin) * scale; };
  const double legend = 190, width = options.size + legend;
  char buffer[256];
  const auto line = [&](const std::array<double, 2>& a, const std::array<double, 2>& b) {
    std::snprintf(buffer, sizeof buffer, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n", X(a[0]),
                  Y(a[1]), X(b[0]), Y(b[1]));
    out << buffer;
  };
  const auto caller_precision = out.precision(6);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width
      << "\" height=\"" << options.size << "\" viewBox=\"0 0 " << width << " " << options.size << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // the domain's triangles
  out << "<g fill=\"#e4e4e4\" stroke-linejoin=\"round\"";
  if (options.draw_edges)
    out << " stroke=\"#c4c4c4\" stroke-width=\"0.4\"";
  out << ">\n";
  for (const auto& t : d.triangles) {
    std::snprintf(buffer, sizeof buffer, "<polygon points=\"%.2f,%.2f %.2f,%.2f %.2f,%.2f\"/>\n", X(d.uv[t[0]][0]),
                  Y(d.uv[t[0]][1]), X(d.uv[t[1]][0]), Y(d.uv[t[1]][1]), X(d.uv[t[2]][0]), Y(d.uv[t[2]][1]));
    out << buffer;
  }
  out << "</g>\n<g stroke=\"black\" stroke-width=\"1.5\" stroke-linecap=\"round\">\n";
  for (const auto& e : d.border_edges)
    line(d.uv[e[0]], d.uv[e[1]]);
  out << "</g>\n<g stroke=\"#f28e2b\" stroke-width=\"2.5\" stroke-linecap=\"round\">\n";
  for (const auto& e : d.seam_edges)
    line(d.uv[e[0]], d.uv[e[1]]);
  // the contours, coloured by level
  out << "</g>\n<g fill=\"none\" stroke-width=\"" << options.contour_width << "\" stroke-linejoin=\"round\">\n";
  for (const auto& c : analysis.contours) {
    const std::string colour = internal::svg_colour(scalar_color(c.value, analysis.min_value, analysis.max_value));
    for (const auto& p : c.polylines) {
      out << (p.closed ? "<polygon" : "<polyline") << " stroke=\"" << colour << "\" points=\"";
      for (const auto& q : p.points) {
        std::snprintf(buffer, sizeof buffer, "%.2f,%.2f ", X(q[0]), Y(q[1]));
        out << buffer;
      }
      out << "\"/>\n";
    }
  }
  out << "</g>\n<g>\n";
  for (const auto& p : analysis.critical_points) {
    std::snprintf(buffer, sizeof buffer, "%s at vertex %zu, f = %.17g", to_string(p.kind), p.index, p.value);
    for (std::size_t c : p.copies)
      internal::svg_marker(out, p.kind, X(d.uv[c][0]), Y(d.uv[c][1]), options.point_radius, buffer);
  }
  out << "</g>\n";

  // legend: the colour scale of the levels, the markers, the seams and the boundary
  const double x0 = options.size + 10, bar_top = options.margin + 40, bar_height = options.size / 2;
  out << "<defs><linearGradient id=\"domain_field_scale\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">\n";
  for (int k = 0; k <= 10; ++k)
    out << "<stop offset=\"" << double(k) / 10 << "\" stop-color=\"" << internal::svg_colour(viridis(double(k) / 10))
        << "\"/>\n";
  out << "</linearGradient></defs>\n<g font-family=\"sans-serif\" font-size=\"13\">\n";
  if (!options.title.empty())
    out << "<text x=\"" << x0 << "\" y=\"" << options.margin + 12 << "\">" << internal::svg_escape(options.title) << "</text>\n";
  out << "<text x=\"" << x0 << "\" y=\"" << bar_top - 8 << "\">levels of f</text>\n"
      << "<rect x=\"" << x0 << "\" y=\"" << bar_top << "\" width=\"22\" height=\"" << bar_height
      << "\" fill=\"url(#domain_field_scale)\" stroke=\"black\" stroke-width=\"0.5\"/>\n";
  std::snprintf(buffer, sizeof buffer, "<text x=\"%.2f\" y=\"%.2f\">%.4g</text>\n<text x=\"%.2f\" y=\"%.2f\">%.4g</text>\n",
                x0 + 28, bar_top + 10, analysis.max_value, x0 + 28, bar_top + bar_height, analysis.min_value);
  out << buffer;
  double y = bar_top + bar_height + 34;
  for (auto kind : {Critical_point_kind::minimum, Critical_point_kind::maximum, Critical_point_kind::saddle}) {
    internal::svg_marker(out, kind, x0 + 8, y - 4, options.point_radius, "");
    out << "<text x=\"" << x0 + 24 << "\" y=\"" << y << "\">" << to_string(kind) << "</text>\n";
    y += 22;
  }
  out << "<line x1=\"" << x0 << "\" y1=\"" << y - 4 << "\" x2=\"" << x0 + 18 << "\" y2=\"" << y - 4
      << "\" stroke=\"#f28e2b\" stroke-width=\"2.5\"/><text x=\"" << x0 + 24 << "\" y=\"" << y << "\">seam</text>\n";
  y += 22;
  out << "<line x1=\"" << x0 << "\" y1=\"" << y - 4 << "\" x2=\"" << x0 + 18 << "\" y2=\"" << y - 4
      << "\" stroke=\"black\" stroke-width=\"1.5\"/><text x=\"" << x0 + 24 << "\" y=\"" << y << "\">boundary</text>\n";
  out << "</g>\n</svg>\n";
  out.precision(caller_precision);
}

/// Writes the picture to the file `path` (see the stream overload) through an `Output_file`: a
/// failure leaves no partial file.
/// \ingroup PkgSmaIO
/// \tparam TriangleMesh the mesh type of the analysis
/// \param path the SVG file written
/// \param analysis the result of `analyze_field_on_domain()`
/// \param options the size and content of the picture
/// \throws Invalid_input (`unreadable_file`) when the file cannot be created or written
template <class TriangleMesh>
void write_domain_field_svg(const std::string& path, const Domain_field_analysis<TriangleMesh>& analysis,
                            const Domain_field_svg_options& options = Domain_field_svg_options())
{
  Output_file file(path);
  write_domain_field_svg(file.stream(), analysis, options);
  file.commit();
}

} // namespace IO
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_IO_DOMAIN_FIELD_SVG_H
