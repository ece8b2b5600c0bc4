// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_IO_RENDER_MESH_H
#define CGAL_SURFACE_MESH_ANALYSIS_IO_RENDER_MESH_H

/// \file render_mesh.h
/// Pictures of meshes without a GUI: a small software rasterizer (z-buffer, Lambert and ambient
/// shading, per-face or per-vertex colours or a texture through per-corner UVs, wireframe,
/// highlighted polylines, 2×2 anti-aliasing), colour maps for scalar fields and labels, and a
/// checkerboard texture to judge a UV map. The result is an `Image`, written with
/// `write_png()`.

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/render/color.h>
#include <CGAL/Surface_mesh_analysis/internal/render/rasterizer.h>
#include <CGAL/Surface_mesh_analysis/internal/render/scale_labels.h>
#include <CGAL/Surface_mesh_analysis/internal/render/text.h>
#include <CGAL/Surface_mesh_analysis/internal/render/view.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace IO {

/// \name Colour maps
/// @{

/// The perceptually uniform "viridis" colour map of matplotlib (dark blue → green → yellow),
/// interpolated linearly between 11 samples of the original table.
/// \ingroup PkgSmaIO
/// \param t position in the map; values outside [0, 1] are clamped, NaN gives mid grey
/// \returns the colour at `t`
inline Rgb viridis(double t)
{
  static const std::array<Rgb, 11> samples = {{{68, 1, 84},    {72, 36, 117},  {65, 68, 135},
                                               {53, 95, 141},  {42, 120, 142}, {33, 145, 140},
                                               {34, 168, 132}, {68, 191, 112}, {122, 209, 81},
                                               {189, 223, 38}, {253, 231, 37}}};
  if (std::isnan(t))
    return {128, 128, 128};
  t = (std::max)(0.0, (std::min)(1.0, t)) * double(samples.size() - 1);
  const std::size_t i = (std::min)(std::size_t(t), samples.size() - 2);
  return Surface_mesh_analysis::internal::render::mix(samples[i], samples[i + 1], t - double(i));
}

/// `viridis()` of `value` rescaled from [`min_value`, `max_value`] to [0, 1]; the middle of the
/// map when the range is empty (`min_value == max_value`).
/// \ingroup PkgSmaIO
/// \param value the value to colour
/// \param min_value the value coloured as `viridis(0)`
/// \param max_value the value coloured as `viridis(1)`
/// \returns `viridis((value - min_value) / (max_value - min_value))`, or `viridis(0.5)` unless
///          `max_value > min_value`
inline Rgb scalar_color(double value, double min_value, double max_value)
{
  if (!(max_value > min_value))
    return viridis(0.5);
  return viridis((value - min_value) / (max_value - min_value));
}

/// A colour for label `label` (segment, component, boundary...): the ten colours of Tableau's
/// categorical palette, then hues spread by the golden angle, so that neighbouring labels always
/// get distinct colours.
/// \ingroup PkgSmaIO
/// \param label the label, any value
/// \returns the colour of `label`, always the same for one label
inline Rgb categorical_color(std::size_t label)
{
  static const std::array<Rgb, 10> palette = {{{78, 121, 167}, {242, 142, 43}, {225, 87, 89},
                                               {118, 183, 178}, {89, 161, 79}, {237, 201, 72},
                                               {176, 122, 161}, {255, 157, 167}, {156, 117, 95},
                                               {186, 176, 172}}};
  if (label < palette.size())
    return palette[label];
  // Beyond the palette: the golden angle keeps successive hues far apart.
  return Surface_mesh_analysis::internal::render::hsv_to_rgb(double(label) * 137.50776405, 0.65, 0.85);
}

/// @}

/// How 3D points are projected onto the image.
enum class Projection {
  orthographic, ///< parallel projection: sizes do not depend on depth
  perspective   ///< central projection from a viewpoint outside the scene's bounding sphere
};

/// Which normals light the surface.
enum class Shading {
  flat,  ///< one normal per face: facets visible
  smooth ///< area-weighted vertex normals interpolated across faces
};

/// Where the viewer is. The camera always looks at the centre of the bounding box of the scene
/// (the mesh's vertices that have a face, and the highlighted polylines), and the projected
/// scene is scaled and centred to fill the image minus `margin`.
///
/// With `up` = (0, 1, 0), azimuth 0 and elevation 0, the viewer is on the +z side looking toward
/// −z, with +x to the right. In general, the viewer at azimuth 0 and elevation 0 is on the side
/// of the axis following the dominant axis of `up` (x → y → z → x), made orthogonal to `up`.
struct Camera
{
  /// Rotation of the viewpoint around `up`, in degrees, counter-clockwise seen from the tip of
  /// `up`. Any finite value.
  double azimuth_degrees = 30;
  /// Height of the viewpoint above the plane orthogonal to `up`, in degrees, in [−90, 90].
  double elevation_degrees = 20;
  /// Orthographic or perspective projection.
  Projection projection = Projection::orthographic;
  /// Perspective only: the angle, in degrees in (0, 180), under which the viewer sees the scene's
  /// bounding sphere. Larger angles bring the viewpoint closer and exaggerate perspective.
  double field_of_view_degrees = 30;
  /// The direction that points up in the picture (a finite non-zero vector).
  std::array<double, 3> up = {{0, 1, 0}};
  /// Empty border on each side, as a fraction of the image size, in [0, 0.5).
  double margin = 0.05;
};

/// A curve drawn over the surface: a sequence of 3D points joined by segments of constant width
/// in the picture, hidden where the surface is in front of it.
struct Highlighted_polyline
{
  /// The vertices of the curve (finite coordinates).
  std::vector<std::array<double, 3>> points;
  /// True: a segment also joins the last point to the first.
  bool closed = false;
  /// Colour of the curve.
  Rgb color = {220, 30, 30};
  /// Width in pixels of the final image (> 0).
  double width = 3;
};

/// \name Legends and colour scales
/// @{

/// A corner of a picture, where a legend or a colour scale is drawn.
enum class Corner {
  top_left,    ///< the upper-left corner
  top_right,   ///< the upper-right corner
  bottom_left, ///< the lower-left corner
  bottom_right ///< the lower-right corner
};

/// One line of a `Legend`: a square swatch of a colour, then a text.
struct Legend_entry
{
  /// The colour the entry explains (a label's, a segment kind's...).
  Rgb color;
  /// What the colour means. Printable ASCII (32 to 126) is drawn with the renderer's own font;
  /// any other character (a control character, a UTF-8 sequence) is drawn as a hollow box.
  std::string text;
};

/// A legend drawn over a picture (see `Render_options::legend` and `draw_legend()`): an optional
/// title line, then one line per entry, in a light box with a grey border in a corner.
///
/// Layout, with s the text scale (`text_scale`, or the one chosen from the picture): the font's glyphs are 5 × 7 pixels of s × s (descenders two
/// more rows), one line every 11·s pixels; the box has a padding of 3·s and lies 4·s from the two
/// sides of its corner; each swatch is a 7·s square (its outer pixel ring darkened to show a white
/// swatch on the white box) at the left of its line, the text 3·s to its right. Whatever does not
/// fit in the image is clipped.
struct Legend
{
  /// The lines with a swatch, from the top.
  std::vector<Legend_entry> entries;
  /// A first line without swatch (for example "labels at R = 0.01"); empty: none.
  std::string title;
  /// Where the box goes.
  Corner corner = Corner::top_left;
  /// Size s of a pixel of the font, in pixels of the picture, in [0, 8]; 0 (the default):
  /// chosen from the picture, the smaller of its sides divided by 240, from 1 to 8 (2 for the
  /// 640 × 480 default, 1 below 480).
  int text_scale = 0;

  /// True when there is nothing to draw: no entry and no title.
  /// \returns whether `entries` and `title` are both empty
  bool empty() const { return entries.empty() && title.empty(); }
};

/// A colour scale drawn over a picture (see `Render_options::color_scale` and
/// `draw_color_scale()`): an optional title, a horizontal bar of the colour map from
/// `min_value` (left) to `max_value` (right) framed in dark grey, and the values at its two ends
/// and its middle below it, in a light box in a corner.
///
/// Layout, with s the text scale (font and box as for `Legend`): the bar is 8·s pixels high and
/// L pixels long, L at least 80·s and enough for the three labels; column i of the bar, for i in
/// [0, L), has the colour `color_map(i / (L − 1))`, so its first column is the colour of
/// `min_value` and its last that of `max_value`. The three values are written with the decimals
/// that show the range with 3 significant digits, trailing zeros removed (1, 2, 3 for a scale
/// from 1 to 3), or in scientific notation beyond 10⁷.
struct Color_scale
{
  /// The colour map, called with t in [0, 1] (t = 0 at `min_value`): for example `viridis` for
  /// the colours of `scalar_color()`. Empty (the default): no colour scale is drawn.
  std::function<Rgb(double)> color_map;
  /// The value at the left end of the bar (t = 0), finite.
  double min_value = 0;
  /// The value at the right end of the bar (t = 1), finite.
  double max_value = 1;
  /// The name of the quantity, drawn above the bar (for example "L2 stretch"); empty: none.
  std::string title;
  /// Where the box goes; when the legend of the same picture is in the same corner, the scale is
  /// drawn next to it, away from the corner.
  Corner corner = Corner::bottom_right;
  /// Size s of a pixel of the font, in pixels of the picture, in [0, 8]; 0 (the default):
  /// chosen from the picture as for `Legend::text_scale`.
  int text_scale = 0;

  /// True when there is nothing to draw: no colour map.
  /// \returns whether `color_map` is empty
  bool empty() const { return !color_map; }
};

/// A rectangle of pixels of an image: columns [x, x + width), rows [y, y + height).
struct Pixel_box
{
  int x = 0;      ///< first column
  int y = 0;      ///< first row
  int width = 0;  ///< number of columns (0: nothing)
  int height = 0; ///< number of rows (0: nothing)

  /// True when pixel (`px`, `py`) lies in the box.
  /// \param px the column of the pixel
  /// \param py the row of the pixel
  /// \returns whether `x` <= `px` < `x + width` and `y` <= `py` < `y + height`
  bool contains(int px, int py) const { return px >= x && px < x + width && py >= y && py < y + height; }
};

/// @}

/// Everything `render_mesh()` needs besides the mesh. The defaults give a 640 × 480 smooth-shaded
/// light-grey picture on white, seen from the front-right and slightly above.
///
/// \tparam TriangleMesh the mesh type, for the descriptors of the colour functions
template <class TriangleMesh>
struct Render_options
{
  /// Face of the mesh.
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// Vertex of the mesh.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

  int width = 640;  ///< image width in pixels, in [1, 8192]
  int height = 480; ///< image height in pixels, in [1, 8192]
  /// Samples per pixel along each axis (1 to 4): 2 gives 2 × 2 supersampling anti-aliasing.
  /// `width * height * supersampling²` is at most 2²⁷.
  int supersampling = 2;
  /// The viewpoint and projection.
  Camera camera;
  /// Face normals or interpolated vertex normals.
  Shading shading = Shading::smooth;

  /// The colour of a point of a face: `texture(f, b)` is the colour of the point of face `f`
  /// whose barycentric coordinates are `b` (see `surface_texture`).
  using Surface_texture = std::function<Rgb(face_descriptor, const std::array<double, 3>&)>;

  /// Colour of the surface when none of `face_color`, `vertex_color` and `surface_texture` is set.
  Rgb surface_color = {200, 200, 205};
  /// Optional: the colour of each face (labels, segments); flat over the face.
  std::function<Rgb(face_descriptor)> face_color;
  /// Optional: the colour of each vertex (scalar fields), interpolated across faces.
  std::function<Rgb(vertex_descriptor)> vertex_color;
  /// Optional: a texture, evaluated at every sample of the picture (so anti-aliased like the
  /// rest), then shaded like the other colours. The barycentric coordinates `b` of a point of face
  /// `f` refer to the corners at the targets of h0 = `halfedge(f)`, h1 = `next(h0)` and
  /// h2 = `next(h1)`: the point is b[0]·target(h0) + b[1]·target(h1) + b[2]·target(h2), with
  /// b[k] ≥ 0 and b[0] + b[1] + b[2] = 1 (up to rounding). A per-corner UV map in the manner of
  /// `CGAL::Seam_mesh` (halfedge h → UV of the corner (face(h), target(h))) thus gives the UV of
  /// the point as b[0]·uv[h0] + b[1]·uv[h1] + b[2]·uv[h2]; `checkerboard_texture()` does so.
  /// Perspective views interpolate `b` perspective-correctly. Set at most one of `face_color`,
  /// `vertex_color` and `surface_texture`.
  Surface_texture surface_texture;

  /// Direction toward the light in the camera's frame: x to the right of the picture, y up,
  /// z toward the viewer. A finite non-zero vector; the default lights from the upper left.
  std::array<double, 3> light_direction = {{-0.35, 0.45, 1.0}};
  /// Share of the light that does not depend on orientation, in [0, 1]: a surface point of
  /// colour c with unit normal n is drawn as c · (ambient + (1 − ambient) · max(0, n · l)). The
  /// normal is turned toward the viewer first, so back faces (inside of open meshes) are lit too.
  double ambient = 0.3;

  /// Draw the edges of the visible faces.
  bool wireframe = false;
  /// Colour of the wireframe.
  Rgb wireframe_color = {40, 40, 40};
  /// Width of the wireframe lines in pixels (≥ 0).
  double wireframe_width = 1;

  /// Curves drawn over the surface (boundaries, cuts, contours), after it.
  std::vector<Highlighted_polyline> polylines;
  /// How far behind the surface, as a fraction of the scene's bounding-box diagonal, a polyline
  /// still shows (≥ 0): curves lying on the surface then show along their whole width, curves
  /// behind another part of the surface do not. Infinity draws them over everything.
  double polyline_depth_tolerance = 0.01;

  /// Colour of the pixels the scene does not cover.
  Rgb background = {255, 255, 255};
  /// True: uncovered pixels get alpha 0 (and the partially covered pixels of the silhouette a
  /// partial alpha), so the picture can be laid over anything.
  bool transparent_background = false;

  /// A legend drawn over the finished picture (an opaque box); empty (the default): none, and
  /// the picture is exactly the one without legend.
  Legend legend;
  /// A colour scale drawn over the finished picture (an opaque box); empty (the default, no
  /// colour map): none.
  Color_scale color_scale;
};

} // namespace IO

namespace internal {
namespace render {

[[noreturn]] inline void throw_bad_render_option(const std::string& what)
{
  throw Invalid_input(Error_kind::bad_parameter, "render_mesh: " + what);
}

inline std::string describe(double value)
{
  std::ostringstream out;
  out << value;
  return out.str();
}

/// Which ends of an interval belong to it.
enum class Interval { closed, open_low, open_high, open };

/// Throws `bad_parameter` unless `value` (not NaN) is in the interval from `low` to `high`.
inline void check_in_range(double value, double low, double high, Interval ends, const std::string& name)
{
  const bool open_low = ends == Interval::open_low || ends == Interval::open;
  const bool open_high = ends == Interval::open_high || ends == Interval::open;
  const bool below = open_low ? !(value > low) : !(value >= low);
  const bool above = open_high ? !(value < high) : !(value <= high);
  if (below || above)
    throw_bad_render_option(name + " is " + describe(value) + "; it must be in " +
                            (open_low ? "(" : "[") + describe(low) + ", " + describe(high) +
                            (open_high ? ")" : "]"));
}

inline void check_direction(const std::array<double, 3>& v, const char* name)
{
  const bool finite = std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
  if (!finite || (v[0] == 0 && v[1] == 0 && v[2] == 0))
    throw_bad_render_option(std::string(name) + " is (" + describe(v[0]) + ", " + describe(v[1]) +
                            ", " + describe(v[2]) + "); it must be a finite non-zero vector");
}

inline void check_camera(const IO::Camera& camera)
{
  if (!std::isfinite(camera.azimuth_degrees))
    throw_bad_render_option("camera.azimuth_degrees is " + describe(camera.azimuth_degrees) +
                            "; it must be finite");
  check_in_range(camera.elevation_degrees, -90, 90, Interval::closed, "camera.elevation_degrees");
  check_in_range(camera.field_of_view_degrees, 0, 180, Interval::open, "camera.field_of_view_degrees");
  check_in_range(camera.margin, 0, 0.5, Interval::open_high, "camera.margin");
  check_direction(camera.up, "camera.up");
}

inline void check_polyline(const IO::Highlighted_polyline& polyline, std::size_t index)
{
  const std::string name = "polylines[" + std::to_string(index) + "]";
  check_in_range(polyline.width, 0, std::numeric_limits<double>::infinity(), Interval::open, name + ".width");
  for (std::size_t i = 0; i < polyline.points.size(); ++i) {
    const auto& p = polyline.points[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw_bad_render_option(name + ".points[" + std::to_string(i) + "] has a non-finite coordinate");
  }
}

/// Throws `bad_parameter` when more than one of the per-face, per-vertex and texture colour
/// sources is set: which one should win is not for the renderer to guess.
template <class TriangleMesh>
void check_one_color_source(const IO::Render_options<TriangleMesh>& options)
{
  std::vector<std::string> set;
  if (options.face_color)
    set.push_back("face_color");
  if (options.vertex_color)
    set.push_back("vertex_color");
  if (options.surface_texture)
    set.push_back("surface_texture");
  if (set.size() < 2)
    return;
  std::string names = set[0];
  for (std::size_t k = 1; k < set.size(); ++k)
    names += (k + 1 == set.size() ? " and " : ", ") + set[k];
  throw_bad_render_option(names + (set.size() == 2 ? " are both set" : " are all set") +
                          "; set at most one of face_color, vertex_color and surface_texture");
}

/// Throws `bad_parameter` (the message starts with `prefix`, e.g. "draw_legend: ") unless
/// `text_scale` is in [`lowest`, 8] (0 is "automatic" for legends and colour scales).
inline void check_text_scale(int text_scale, const std::string& prefix, int lowest = 0)
{
  if (text_scale < lowest || text_scale > 8)
    throw Invalid_input(Error_kind::bad_parameter, prefix + "text_scale is " + std::to_string(text_scale) +
                                                       "; it must be in [" + std::to_string(lowest) + ", 8]");
}

/// The text scale of a legend or colour scale on `image`: `requested`, or for 0 the smaller side
/// of the image divided by 240, in [1, 8].
inline int text_scale_for(int requested, const IO::Image& image)
{
  return requested > 0 ? requested : (std::max)(1, (std::min)(8, (std::min)(image.width, image.height) / 240));
}

inline void check_legend(const IO::Legend& legend, const std::string& prefix)
{
  check_text_scale(legend.text_scale, prefix);
}

inline void check_color_scale(const IO::Color_scale& scale, const std::string& prefix)
{
  check_text_scale(scale.text_scale, prefix);
  for (const auto& [value, name] : {std::make_pair(scale.min_value, "min_value"),
                                    std::make_pair(scale.max_value, "max_value")})
    if (!std::isfinite(value))
      throw Invalid_input(Error_kind::bad_parameter,
                          prefix + name + " is " + describe(value) + "; it must be finite");
}

template <class TriangleMesh>
void check_render_options(const IO::Render_options<TriangleMesh>& options)
{
  constexpr int max_side = 8192;
  constexpr double max_samples = double(1 << 27);
  check_in_range(options.width, 1, max_side, Interval::closed, "width");
  check_in_range(options.height, 1, max_side, Interval::closed, "height");
  check_in_range(options.supersampling, 1, 4, Interval::closed, "supersampling");
  const double samples = double(options.width) * options.height * options.supersampling * options.supersampling;
  if (samples > max_samples)
    throw_bad_render_option("width * height * supersampling^2 is " + describe(samples) +
                            "; at most 2^27 samples fit in memory comfortably");
  check_camera(options.camera);
  check_direction(options.light_direction, "light_direction");
  check_in_range(options.ambient, 0, 1, Interval::closed, "ambient");
  check_in_range(options.wireframe_width, 0, std::numeric_limits<double>::infinity(), Interval::open_high,
                 "wireframe_width");
  if (std::isnan(options.polyline_depth_tolerance) || options.polyline_depth_tolerance < 0)
    throw_bad_render_option("polyline_depth_tolerance is " + describe(options.polyline_depth_tolerance) +
                            "; it must be >= 0");
  check_one_color_source(options);
  for (std::size_t i = 0; i < options.polylines.size(); ++i)
    check_polyline(options.polylines[i], i);
  check_legend(options.legend, "render_mesh: legend.");
  check_color_scale(options.color_scale, "render_mesh: color_scale.");
}

/// The mesh in the renderer's terms: double positions and, for smooth shading, normals,
/// indexed by the vertex index map.
template <class TriangleMesh, class NamedParameters>
struct Mesh_geometry
{
  Mesh_geometry(const TriangleMesh& tm, const NamedParameters& np)
    : vim(CGAL::get_initialized_vertex_index_map(tm, np))
  {
    auto vpm = Surface_mesh_analysis::internal::vertex_point_map(tm, np);
    positions.resize(num_vertices(tm));
    for (auto v : vertices(tm)) {
      const auto& p = get(vpm, v);
      positions[get(vim, v)] = {CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2])};
    }
  }

  std::size_t index(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v) const { return get(vim, v); }

  typename CGAL::GetInitializedVertexIndexMap<TriangleMesh, NamedParameters>::const_type vim;
  std::vector<Vec3> positions;
};

template <class TriangleMesh>
std::array<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, 3>
triangle_vertices(typename boost::graph_traits<TriangleMesh>::face_descriptor f, const TriangleMesh& tm)
{
  const auto h = halfedge(f, tm);
  return {source(h, tm), target(h, tm), target(next(h, tm), tm)};
}

/// Cross product of two edges of the face: its direction is the face normal (counter-clockwise
/// orientation), its length twice the face area, hence area weighting when summed.
template <class TriangleMesh, class Geometry>
Vec3 area_weighted_normal(typename boost::graph_traits<TriangleMesh>::face_descriptor f,
                          const TriangleMesh& tm, const Geometry& geometry)
{
  const auto v = triangle_vertices(f, tm);
  const Vec3& p0 = geometry.positions[geometry.index(v[0])];
  return cross(geometry.positions[geometry.index(v[1])] - p0, geometry.positions[geometry.index(v[2])] - p0);
}

template <class TriangleMesh, class Geometry>
std::vector<Vec3> vertex_normals(const TriangleMesh& tm, const Geometry& geometry)
{
  std::vector<Vec3> normals(geometry.positions.size());
  for (auto f : faces(tm)) {
    const auto n = area_weighted_normal(f, tm, geometry);
    for (auto v : triangle_vertices(f, tm))
      normals[geometry.index(v)] = normals[geometry.index(v)] + n;
  }
  for (auto& n : normals)
    n = normalized(n);
  return normals;
}

/// The points the camera frames: vertices that belong to a face, and the polylines.
template <class TriangleMesh, class Geometry>
std::vector<Vec3> scene_points(const TriangleMesh& tm, const Geometry& geometry,
                               const std::vector<IO::Highlighted_polyline>& polylines)
{
  std::vector<Vec3> points;
  for (auto v : vertices(tm))
    if (halfedge(v, tm) != boost::graph_traits<TriangleMesh>::null_halfedge())
      points.push_back(geometry.positions[geometry.index(v)]);
  for (const auto& polyline : polylines)
    for (const auto& p : polyline.points)
      points.push_back(p);
  return points;
}

/// `Fragment::weights` follow `triangle_vertices()` (source(h), target(h), target(next(h))); the
/// texture convention starts at target(h) (`Render_options::surface_texture`), as per-corner UVs
/// stored on halfedges do.
inline std::array<double, 3> texture_barycentrics(const std::array<double, 3>& weights)
{
  return {weights[1], weights[2], weights[0]};
}

/// Draws every face of `tm` into `buffer` with Lambert + ambient shading.
template <class TriangleMesh, class Geometry>
void draw_faces(const TriangleMesh& tm, const Geometry& geometry,
                const IO::Render_options<TriangleMesh>& options, const View& view, Sample_buffer& buffer)
{
  std::vector<Screen_point> screen(geometry.positions.size());
  for (std::size_t i = 0; i < screen.size(); ++i)
    screen[i] = view.project(geometry.positions[i]);
  const std::vector<Vec3> smooth_normals =
      options.shading == IO::Shading::smooth ? vertex_normals(tm, geometry) : std::vector<Vec3>();
  const auto& frame = view.frame();
  const auto& l = options.light_direction;
  const Vec3 light = normalized(l[0] * frame.right + l[1] * frame.up + l[2] * frame.toward_viewer);
  const double wire_half_width = 0.5 * options.wireframe_width * options.supersampling;

  for (auto f : faces(tm)) {
    const auto v = triangle_vertices(f, tm);
    const std::array<std::size_t, 3> i = {geometry.index(v[0]), geometry.index(v[1]), geometry.index(v[2])};
    const Vec3 face_normal = normalized(area_weighted_normal(f, tm, geometry));
    // Turn normals toward the viewer: the inside of an open mesh is lit like the outside.
    const double facing = dot(face_normal, view.toward_viewer(geometry.positions[i[0]])) < 0 ? -1 : 1;
    std::array<IO::Rgb, 3> corner_colors;
    if (options.vertex_color)
      corner_colors = {options.vertex_color(v[0]), options.vertex_color(v[1]), options.vertex_color(v[2])};
    else
      corner_colors.fill(options.face_color ? options.face_color(f) : options.surface_color);

    const auto shade = [&](const Fragment& fragment) {
      if (options.wireframe &&
          *std::min_element(fragment.edge_distances.begin(), fragment.edge_distances.end()) < wire_half_width)
        return options.wireframe_color;
      Vec3 n = face_normal;
      if (options.shading == IO::Shading::smooth) {
        const auto& w = fragment.weights;
        const Vec3 blended = normalized(w[0] * smooth_normals[i[0]] + w[1] * smooth_normals[i[1]] +
                                        w[2] * smooth_normals[i[2]]);
        if (dot(blended, blended) > 0)
          n = blended;
      }
      const double diffuse = (std::max)(0.0, facing * dot(n, light));
      const IO::Rgb base = options.surface_texture ? options.surface_texture(f, texture_barycentrics(fragment.weights))
                           : options.vertex_color  ? interpolated(corner_colors, fragment.weights)
                                                   : corner_colors[0];
      return scaled(base, options.ambient + (1 - options.ambient) * diffuse);
    };
    rasterize_triangle(buffer, {screen[i[0]], screen[i[1]], screen[i[2]]}, shade);
  }
}

inline void draw_polylines(const std::vector<IO::Highlighted_polyline>& polylines, double depth_tolerance,
                           int supersampling, const View& view, Sample_buffer& buffer)
{
  for (const auto& polyline : polylines) {
    const auto& points = polyline.points;
    const double radius = 0.5 * polyline.width * supersampling;
    const std::size_t segments = points.size() < 2 ? points.size() : points.size() - (polyline.closed ? 0 : 1);
    for (std::size_t k = 0; k < segments; ++k)
      rasterize_segment(buffer, view.project(points[k]),
                        view.project(points[(k + 1) % points.size()]), radius, depth_tolerance,
                        polyline.color);
  }
}

/// The light box behind a legend or a colour scale: white over the picture at 90 %, a grey rim.
inline void draw_panel(IO::Image& image, const Pixel_rect& box)
{
  fill_rect(image, box, IO::Rgb{255, 255, 255}, 0.9);
  outline_rect(image, box, IO::Rgb{150, 150, 150});
}

inline IO::Rgb text_color() { return {25, 25, 25}; }

/// The box of size `width` × `height` in `corner` of the image, 4·s from its sides, moved away
/// from the corner by `offset` rows (to stack two boxes in one corner).
inline Pixel_rect place_in_corner(IO::Corner corner, long long width, long long height, const IO::Image& image,
                                  int scale, long long offset)
{
  const long long inset = 4LL * scale;
  const bool right = corner == IO::Corner::top_right || corner == IO::Corner::bottom_right;
  const bool bottom = corner == IO::Corner::bottom_left || corner == IO::Corner::bottom_right;
  const long long x = right ? image.width - inset - width : inset;
  const long long y = bottom ? image.height - inset - height - offset : inset + offset;
  return {x, y, width, height};
}

/// Height of `lines` lines of text: 11·s between lines, the last one 9·s high (with descenders).
inline long long lines_height(std::size_t lines, int s)
{
  return lines == 0 ? 0 : (long long)(lines - 1) * line_advance * s + glyph_rows * s;
}

inline Pixel_rect legend_rect(const IO::Legend& legend, const IO::Image& image, long long offset)
{
  const int s = text_scale_for(legend.text_scale, image);
  const long long swatch_and_gap = (cap_height + 3) * s;
  long long content = text_width(legend.title, s);
  for (const auto& e : legend.entries)
    content = (std::max)(content, swatch_and_gap + text_width(e.text, s));
  const std::size_t lines = legend.entries.size() + (legend.title.empty() ? 0 : 1);
  const long long pad = 3LL * s;
  return place_in_corner(legend.corner, content + 2 * pad, lines_height(lines, s) + 2 * pad, image, s, offset);
}

/// Draws `legend` (non-empty) `offset` rows away from its corner; returns its unclipped box.
inline Pixel_rect draw_legend_at(IO::Image& image, const IO::Legend& legend, long long offset)
{
  const int s = text_scale_for(legend.text_scale, image);
  const Pixel_rect box = legend_rect(legend, image, offset);
  draw_panel(image, box);
  const long long x = box.x + 3LL * s;
  long long y = box.y + 3LL * s;
  if (!legend.title.empty()) {
    draw_text_at(image, x, y, legend.title, text_color(), s);
    y += line_advance * s;
  }
  for (const auto& e : legend.entries) {
    const Pixel_rect swatch{x, y, cap_height * s, cap_height * s};
    fill_rect(image, swatch, e.color);
    outline_rect(image, swatch, scaled(e.color, 0.6));
    draw_text_at(image, x + (cap_height + 3) * s, y, e.text, text_color(), s);
    y += line_advance * s;
  }
  return box;
}

/// The geometry of a colour scale: its box, its bar (inside the one-pixel frame) and labels.
struct Color_scale_layout
{
  Pixel_rect box, bar;
  std::array<std::string, 3> labels; // min, middle, max
};

inline Color_scale_layout color_scale_layout(const IO::Color_scale& scale, const IO::Image& image, long long offset)
{
  const int s = text_scale_for(scale.text_scale, image);
  Color_scale_layout layout;
  layout.labels = scale_labels(scale.min_value, scale.max_value);
  long long labels = 4LL * glyph_advance * s; // two gaps of two cells between the three labels
  for (const auto& l : layout.labels)
    labels += text_width(l, s);
  const long long bar_length = (std::max)(80LL * s, labels);
  const long long pad = 3LL * s, title = scale.title.empty() ? 0 : (long long)line_advance * s;
  const long long width = (std::max)(bar_length + 2, text_width(scale.title, s)) + 2 * pad;
  const long long height = title + (8LL * s + 2) + 3LL * s + glyph_rows * s + 2 * pad;
  layout.box = place_in_corner(scale.corner, width, height, image, s, offset);
  layout.bar = {layout.box.x + pad + 1, layout.box.y + pad + title + 1, bar_length, 8LL * s};
  return layout;
}

/// Draws `scale` (non-empty) `offset` rows away from its corner; returns its unclipped box.
inline Pixel_rect draw_color_scale_at(IO::Image& image, const IO::Color_scale& scale, long long offset)
{
  const int s = text_scale_for(scale.text_scale, image);
  const Color_scale_layout layout = color_scale_layout(scale, image, offset);
  const Pixel_rect& bar = layout.bar;
  draw_panel(image, layout.box);
  if (!scale.title.empty())
    draw_text_at(image, bar.x - 1, layout.box.y + 3LL * s, scale.title, text_color(), s);
  outline_rect(image, {bar.x - 1, bar.y - 1, bar.width + 2, bar.height + 2}, IO::Rgb{60, 60, 60});
  const Pixel_rect visible = clipped(bar, image.width, image.height);
  for (long long x = visible.x; x < visible.x + visible.width; ++x) {
    const double t = bar.width > 1 ? double(x - bar.x) / double(bar.width - 1) : 0.5;
    fill_rect(image, {x, bar.y, 1, bar.height}, scale.color_map(t));
  }
  const long long y = bar.y + bar.height + 1 + 3LL * s;
  const auto& l = layout.labels;
  draw_text_at(image, bar.x, y, l[0], text_color(), s);
  draw_text_at(image, bar.x + (bar.width - text_width(l[1], s)) / 2, y, l[1], text_color(), s);
  draw_text_at(image, bar.x + bar.width - text_width(l[2], s), y, l[2], text_color(), s);
  return layout.box;
}

/// Draws the legend and the colour scale of a picture: the scale beside the legend when both
/// are in one corner.
inline void draw_annotations(IO::Image& image, const IO::Legend& legend, const IO::Color_scale& scale)
{
  long long offset = 0;
  if (!legend.empty()) {
    const Pixel_rect box = draw_legend_at(image, legend, 0);
    if (scale.corner == legend.corner)
      offset = box.height + 2LL * text_scale_for(scale.text_scale, image);
  }
  if (!scale.empty())
    draw_color_scale_at(image, scale, offset);
}

inline IO::Pixel_box to_pixel_box(const Pixel_rect& r, const IO::Image& image)
{
  const Pixel_rect c = clipped(r, image.width, image.height);
  return {int(c.x), int(c.y), int(c.width), int(c.height)};
}

} // namespace render
} // namespace internal

namespace IO {

/// \name Legends and colour scales
/// @{

/// Draws `legend` over `image` (see `Legend` for the layout): for pictures composed by the
/// caller; `render_mesh()` does it itself for `Render_options::legend`. Pixels outside the box
/// are untouched, pixels inside it become opaque; whatever does not fit in the image is clipped.
///
/// \ingroup PkgSmaIO
/// \param image the picture, modified
/// \param legend the legend; an empty one draws nothing
/// \returns the part of the image the box covers (empty when the legend is)
/// \throws Invalid_input of kind `bad_parameter` when `legend.text_scale` is not in [0, 8]
inline Pixel_box draw_legend(Image& image, const Legend& legend)
{
  namespace render = Surface_mesh_analysis::internal::render;
  render::check_legend(legend, "draw_legend: ");
  if (legend.empty())
    return {};
  return render::to_pixel_box(render::draw_legend_at(image, legend, 0), image);
}

/// Draws `scale` over `image` (see `Color_scale` for the layout): for pictures composed by the
/// caller; `render_mesh()` does it itself for `Render_options::color_scale`. Pixels outside the
/// box are untouched, pixels inside it become opaque; whatever does not fit is clipped.
///
/// \ingroup PkgSmaIO
/// \param image the picture, modified
/// \param scale the colour scale; one without colour map draws nothing
/// \returns the part of the image the box covers (empty when nothing is drawn)
/// \throws Invalid_input of kind `bad_parameter` when `scale.text_scale` is not in [0, 8] or a
///         value is not finite
inline Pixel_box draw_color_scale(Image& image, const Color_scale& scale)
{
  namespace render = Surface_mesh_analysis::internal::render;
  render::check_color_scale(scale, "draw_color_scale: ");
  if (scale.empty())
    return {};
  return render::to_pixel_box(render::draw_color_scale_at(image, scale, 0), image);
}

/// Draws `text` over `image` in the renderer's font, the top-left corner of its first glyph at
/// (`x`, `y`), each pixel of the font a `scale` × `scale` square of colour `color` (opaque);
/// only the glyphs' pixels are written, and only those inside the image. Printable ASCII is
/// drawn as such, any other character as a hollow box; glyphs are 5 × 7 font pixels (two more
/// rows for descenders), 6 apart.
///
/// \ingroup PkgSmaIO
/// \param image the picture, modified
/// \param x the column of the left side of the first glyph
/// \param y the row of the top of the glyphs
/// \param text the text
/// \param color the colour of the glyphs' pixels
/// \param scale the size of a pixel of the font, in pixels of the picture, in [1, 8]
/// \returns the width of the text in pixels, (6·n − 1)·`scale` for n characters
/// \throws Invalid_input of kind `bad_parameter` when `scale` is not in [1, 8]
inline long long draw_text(Image& image, int x, int y, const std::string& text, Rgb color, int scale = 2)
{
  namespace render = Surface_mesh_analysis::internal::render;
  render::check_text_scale(scale, "draw_text: ", 1);
  render::draw_text_at(image, x, y, text, color, scale);
  return render::text_width(text, scale);
}

/// @}

/// Renders `tm` into an image: the camera of `options.camera` fitted to the scene, a z-buffer,
/// Lambert + ambient shading with face or smooth vertex normals, optional per-face or per-vertex
/// colours or a texture (`Render_options::surface_texture`), wireframe and highlighted
/// polylines, and `options.supersampling`² samples per pixel averaged for anti-aliasing, then
/// the legend and the colour scale of `options` if they are not empty. The mesh is not modified.
///
/// \ingroup PkgSmaIO
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \smaTParamNP
/// \param tm the mesh; any topology (open, non-manifold or disconnected meshes are drawn as they are)
/// \param options image size, camera, colours, overlays (see `Render_options`)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the picture, `options.width` × `options.height`, opaque unless
///          `options.transparent_background`
///
/// \complexity O(n + p) for n faces covering p samples, plus the samples the polylines cover
/// \throws Invalid_input of kind `bad_parameter` when an option is out of its documented range
///         (the message names the option and its value) or when more than one of `face_color`,
///         `vertex_color` and `surface_texture` is set, of kind `empty_mesh` when `tm` has no
///         face, of kind `not_triangle_mesh` when a face is not a triangle, of kind
///         `non_finite_coordinates` when a point is NaN or infinite
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Image render_mesh(const TriangleMesh& tm,
                  const Render_options<TriangleMesh>& options = Render_options<TriangleMesh>(),
                  const NamedParameters& np = parameters::default_values())
{
  namespace render = Surface_mesh_analysis::internal::render;
  render::check_render_options(options);
  try {
    check_not_empty(tm);
    check_triangle_mesh(tm, np);
    check_finite_coordinates(tm, np);
  } catch (const Invalid_input& e) {
    throw e.prefixed("render_mesh: ");
  }

  const render::Mesh_geometry<TriangleMesh, NamedParameters> geometry(tm, np);
  const auto points = render::scene_points(tm, geometry, options.polylines);
  render::Bounds bounds;
  for (const auto& p : points)
    bounds.add(p);

  const Camera& camera = options.camera;
  render::View view(render::camera_frame(camera.up, camera.azimuth_degrees,
                                         camera.elevation_degrees),
                    bounds, camera.projection == Projection::perspective, camera.field_of_view_degrees);
  const int s = options.supersampling;
  view.fit(points, double(options.width * s), double(options.height * s), camera.margin);

  render::Sample_buffer buffer(options.width, options.height, s, options.background);
  render::draw_faces(tm, geometry, options, view, buffer);
  render::draw_polylines(options.polylines, options.polyline_depth_tolerance * 2 * bounds.radius(), s,
                         view, buffer);
  Image image = buffer.resolve(options.transparent_background);
  render::draw_annotations(image, options.legend, options.color_scale);
  return image;
}

/// \name Textures
/// @{

/// A checkerboard drawn through the per-corner UVs `corner_uv`, for
/// `Render_options::surface_texture`: the way to judge a UV map by eye. Squares of equal size
/// in UV show stretch where they look unequal on the surface, shear where they stop looking
/// square, flipped or folded faces where the pattern breaks, and seams where it jumps.
///
/// The square [i, i + 1) × [j, j + 1) / `squares_per_unit` of the UV plane is `dark` when i + j
/// is even, `light` otherwise (so the one at the UV origin is dark). The UV of the point of face
/// f with barycentric coordinates b is b[0]·uv[h0] + b[1]·uv[h1] + b[2]·uv[h2] with
/// h0 = `halfedge(f)`, h1 = `next(h0)`, h2 = `next(h1)`: `corner_uv[h]` is the UV of the corner
/// (face(h), target(h)), as `CGAL::Seam_mesh` stores UVs, so a vertex on a seam can have one UV
/// per face around it. A face with a NaN or infinite corner UV is drawn mid grey (128, 128, 128,
/// before shading). For a map vertex → UV (as `parameterize_disk()` writes), fill the corner map
/// with `corner_uv[h] = vertex_uv[target(h, tm)]` for every halfedge h of a face.
///
/// \ingroup PkgSmaIO
///
/// \tparam TriangleMesh a model of `HalfedgeGraph` and `FaceGraph`
/// \tparam HalfedgeUVMap a readable property map, halfedge → `Point_2` of a CGAL kernel or
///         `std::array<double, 2>` (anything whose `[0]` and `[1]` convert by `CGAL::to_double()`)
/// \param tm the mesh; the returned function keeps a reference to it
/// \param corner_uv the UV of each corner, read for the halfedges of faces only; the returned
///        function keeps a copy of the map (as cheap as the map's own copies: the values it refers
///        to must outlive the function)
/// \param squares_per_unit squares per unit of u and of v, finite and > 0 (the default, 16, gives
///        16 × 16 squares over the unit square that CGAL's parameterizations map onto)
/// \param dark the colour of the squares with i + j even
/// \param light the colour of the others
/// \returns a texture for `Render_options::surface_texture`, costing three UV reads per sample
/// \throws Invalid_input of kind `bad_parameter` when `squares_per_unit` is not finite and > 0
template <class TriangleMesh, class HalfedgeUVMap>
typename Render_options<TriangleMesh>::Surface_texture
checkerboard_texture(const TriangleMesh& tm, HalfedgeUVMap corner_uv, double squares_per_unit = 16,
                     Rgb dark = {70, 75, 90}, Rgb light = {235, 235, 235})
{
  if (!(squares_per_unit > 0) || !std::isfinite(squares_per_unit))
    throw Invalid_input(Error_kind::bad_parameter,
                        "checkerboard_texture: squares_per_unit is " +
                            Surface_mesh_analysis::internal::render::describe(squares_per_unit) +
                            "; it must be finite and > 0");
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  const TriangleMesh* mesh = &tm;
  return [mesh, corner_uv, squares_per_unit, dark, light](face_descriptor f, const std::array<double, 3>& b) {
    const auto uv_of = [&](typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) {
      const auto& p = get(corner_uv, h);
      return std::array<double, 2>{{CGAL::to_double(p[0]), CGAL::to_double(p[1])}};
    };
    const auto h0 = halfedge(f, *mesh), h1 = next(h0, *mesh), h2 = next(h1, *mesh);
    return Surface_mesh_analysis::internal::render::checker_color_in_triangle(
        {{uv_of(h0), uv_of(h1), uv_of(h2)}}, b, squares_per_unit, dark, light);
  };
}

/// @}

/// The polyline through the halfedges `halfedges` of `tm` (for example the `halfedges` of a
/// `Boundary_cycle`, or a cut): the source of each halfedge, then the target of the last one unless
/// the sequence is a cycle, in which case the polyline is `closed`.
///
/// \ingroup PkgSmaIO
///
/// \tparam TriangleMesh a model of `HalfedgeGraph`
/// \tparam HalfedgeRange a range of `halfedge_descriptor`, each following the previous one
/// \smaTParamNP
/// \param tm the mesh of the halfedges
/// \param halfedges the halfedges, in order (`target` of one is the `source` of the next)
/// \param color the colour of the polyline (its width is the default of `Highlighted_polyline`)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
/// \cgalNamedParamsEnd
///
/// \returns the polyline of the points of the halfedges' vertices, `closed` when the last
///          halfedge ends where the first one starts (no point for an empty range)
/// \throws nothing
template <class TriangleMesh, class HalfedgeRange, class NamedParameters = parameters::Default_named_parameters>
Highlighted_polyline polyline_along_halfedges(const TriangleMesh& tm, const HalfedgeRange& halfedges, Rgb color,
                                              const NamedParameters& np = parameters::default_values())
{
  auto vpm = Surface_mesh_analysis::internal::vertex_point_map(tm, np);
  const auto point = [&](typename boost::graph_traits<TriangleMesh>::vertex_descriptor v) {
    const auto& p = get(vpm, v);
    return std::array<double, 3>{{CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2])}};
  };
  Highlighted_polyline polyline;
  polyline.color = color;
  for (auto h : halfedges)
    polyline.points.push_back(point(source(h, tm)));
  if (!polyline.points.empty()) {
    const auto first = *std::begin(halfedges);
    auto last = first;
    for (auto h : halfedges)
      last = h;
    polyline.closed = target(last, tm) == source(first, tm);
    if (!polyline.closed)
      polyline.points.push_back(point(target(last, tm)));
  }
  return polyline;
}

/// One closed polyline per boundary cycle of `tm` (in the order of `topology_summary()`), the
/// i-th coloured `categorical_color(i)`, of width `width` pixels: ready for
/// `Render_options::polylines`.
///
/// \ingroup PkgSmaIO
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the mesh
/// \param width width of the polylines in pixels
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the polylines of the boundary cycles of `tm`, closed (none for a closed mesh)
/// \throws nothing
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
std::vector<Highlighted_polyline> boundary_polylines(const TriangleMesh& tm, double width = 3,
                                                     const NamedParameters& np = parameters::default_values())
{
  std::vector<Highlighted_polyline> polylines;
  for (const auto& cycle : topology_summary(tm, np).boundaries) {
    polylines.push_back(polyline_along_halfedges(tm, cycle.halfedges, categorical_color(polylines.size()), np));
    polylines.back().width = width;
  }
  return polylines;
}

} // namespace IO
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_IO_RENDER_MESH_H
