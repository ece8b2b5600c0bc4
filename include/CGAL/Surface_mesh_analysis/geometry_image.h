// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_GEOMETRY_IMAGE_H
#define CGAL_SURFACE_MESH_ANALYSIS_GEOMETRY_IMAGE_H

/// \file geometry_image.h
/// Geometry images (thesis, Figure 4.24d; Gu, Gortler and Hoppe 2002): a surface cut open into
/// one disk by its cut graph, mapped onto the unit square by a convex-combination map
/// (`parameterize_surface()` with `Border_shape::square`), and resampled on a regular n × n
/// grid of the square. Each sample holds the 3D point of the surface whose UV it is (and the
/// interpolated normal), so the image is a regular remesh of the surface: `geometry_image_mesh()`
/// rebuilds it as a triangle mesh.
///
/// **Domain.** A square border needs its four corners placed so that no interior edge of the
/// disk joins two border vertices of one side (such an edge would be flattened). When the cut
/// disk has too many such edges, the disk is mapped onto the circle instead
/// (`Geometry_image_domain::disk`) and the grid of the square is carried onto the circle by the
/// elliptical grid mapping (x √(1 − y²/2), y √(1 − x²/2)), a smooth bijection that takes the
/// square's border onto the circle: the image is still a bijective sampling of the surface.
///
/// **Sampling.** Sample (i, j), i the column and j the row from the top, is the point
/// (2i / (n − 1) − 1, 1 − 2j / (n − 1)) of [−1, 1]², carried onto the chart. The UV triangle that contains it is
/// found by exact orientation tests (`Kernel::Orientation_2` on the sample and the corner UVs,
/// a sample on an edge or a vertex counts as inside), among the triangles of a bucket grid;
/// the point is then the barycentric combination of the triangle's corners, so every sample lies
/// on the input surface up to the rounding of that combination. Certified UVs (no flipped
/// triangle) cover the square without overlap, so exactly one triangle contains a sample up to
/// shared edges; a sample no triangle contains (rounding at the square's border, or the arcs
/// of the circle beyond the disk's border polygon) takes the nearest point of the nearest
/// triangle, so that every sample lies on the surface.
///
/// **Encoding.** `encode_geometry_image_png()` writes the positions as a 16-bit RGB PNG: channel
/// c of a sample is round(65535 · (p_c − offset_c) / scale_c), offset and scale the bounding box
/// of the samples (decode: p_c = offset_c + scale_c · code / 65535); normals as
/// round(65535 · (n_c + 1) / 2).

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/uv_locator.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// Options of `geometry_image()`.
struct Geometry_image_options
{
  /// The number n of samples along each side of the square, in [2, 4096].
  int size = 64;
  /// The cut graph and the convex-combination map; `map.border` is replaced by
  /// `Border_shape::square`.
  Global_parameterization_options parameterization;
};

/// The domain a geometry image's parameterization maps onto.
enum class Geometry_image_domain {
  square, ///< the unit square: the image's grid is the parameterization's square
  disk    ///< the disk, when no square border fits (see `Geometry_image::square_failure`); the
          ///< image's grid is carried onto it by the elliptical grid mapping
};

/// A geometry image: n × n samples of a surface through its parameterization onto the square.
/// \tparam Kernel the kernel of the input's points
template <class Kernel>
struct Geometry_image
{
  /// The number n of samples per side.
  int size = 0;
  /// The 3D point of each sample, row by row from the top (v = 1) and left to right (u = 0 to 1):
  /// sample (i, j) at `i + n · j`.
  std::vector<std::array<double, 3>> positions;
  /// The unit normal of each sample (the barycentric combination of the vertex normals of its
  /// triangle, normalised; the zero vector where it vanishes), in the order of `positions`.
  std::vector<std::array<double, 3>> normals;
  /// The bounding box of `positions`: its lowest corner (the decoding offset of the PNG)...
  std::array<double, 3> offset{{0, 0, 0}};
  /// ... and its extent per axis (the decoding scale; 1 on an axis of zero extent).
  std::array<double, 3> scale{{1, 1, 1}};
  /// The domain of the parameterization.
  Geometry_image_domain domain = Geometry_image_domain::square;
  /// Why the square was not used (`Geometry_image_domain::disk`); empty otherwise.
  std::string square_failure;
  /// Samples that no UV triangle contained exactly and that took the nearest point of the
  /// nearest triangle (rounding at the square's border, or the circle's arcs beyond the disk's
  /// border polygon).
  std::size_t nearest_triangle_samples = 0;
  /// The parameterization sampled (one chart, onto `domain`).
  Surface_parameterization<Kernel> parameterization;
};

namespace internal {
namespace geometry_image {

using parameterization::barycentric;
using parameterization::Uv_locator;

inline std::array<double, 3> normalized(const std::array<double, 3>& v)
{
  const double length = std::hypot(v[0], v[1], v[2]);
  if (!(length > 0) || !std::isfinite(length))
    return {{0, 0, 0}};
  return {{v[0] / length, v[1] / length, v[2] / length}};
}

/// t in [−1, 1] carried onto [lo, hi]: exactly lo and hi at the ends.
inline double from_unit(double lo, double hi, double t)
{
  return t <= -1 ? lo : t >= 1 ? hi : lo + (hi - lo) * (t + 1) / 2;
}

/// The elliptical grid mapping of the square [−1, 1]² onto the unit disk: smooth, bijective,
/// the square's border onto the circle.
inline std::array<double, 2> square_to_disk(double x, double y)
{
  return {{x * std::sqrt(std::max(0.0, 1 - y * y / 2)), y * std::sqrt(std::max(0.0, 1 - x * x / 2))}};
}

/// The sample coordinate k of n along [lo, hi], exactly lo and hi at the ends.
inline double sample_coordinate(double lo, double hi, int k, int n)
{
  return k == 0 ? lo : k == n - 1 ? hi : lo + (hi - lo) * double(k) / double(n - 1);
}

/// Samples the chart of `mesh` (UVs per corner) at the n × n grid of [−1, 1]², carried into
/// the chart by `to_chart(x, y)`.
template <class K, class Mesh, class ToChart>
void sample(Geometry_image<K>& gim, const Mesh& mesh, const std::vector<typename K::Point_2>& corner_uv,
            const std::array<double, 4>& box, ToChart to_chart)
{
  using Point_2 = typename K::Point_2;
  using Vector_3 = typename K::Vector_3;
  std::vector<std::array<Point_2, 3>> triangles;
  std::vector<std::array<typename Mesh::Vertex_index, 3>> corners;
  for (auto f : mesh.faces()) {
    std::array<Point_2, 3> uv;
    std::array<typename Mesh::Vertex_index, 3> v;
    int k = 0;
    for (auto h : halfedges_around_face(mesh.halfedge(f), mesh)) {
      uv[k] = corner_uv[std::size_t(h)];
      v[k++] = mesh.target(h);
    }
    triangles.push_back(uv);
    corners.push_back(v);
  }
  std::vector<Vector_3> vertex_normal(mesh.number_of_vertices(), Vector_3(0, 0, 0));
  Polygon_mesh_processing::compute_vertex_normals(mesh, CGAL::make_property_map(vertex_normal));
  const Uv_locator<K> locator(std::move(triangles), box);
  const int n = gim.size;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      Point_2 q = to_chart(sample_coordinate(-1, 1, i, n), sample_coordinate(1, -1, j, n));
      std::size_t t = locator.locate(q);
      if (t == locator.npos) {
        std::tie(t, q) = locator.nearest(q);
        ++gim.nearest_triangle_samples;
      }
      const auto w = barycentric(locator.triangle(t), q);
      std::array<double, 3> p{{0, 0, 0}}, normal{{0, 0, 0}};
      for (int k = 0; k < 3; ++k) {
        const auto& x = mesh.point(corners[t][k]);
        const auto& nv = vertex_normal[std::size_t(corners[t][k])];
        const double xyz[3] = {x.x(), x.y(), x.z()}, nxyz[3] = {nv.x(), nv.y(), nv.z()};
        for (int c = 0; c < 3; ++c) {
          p[c] += w[k] * xyz[c];
          normal[c] += w[k] * nxyz[c];
        }
      }
      gim.positions.push_back(p);
      gim.normals.push_back(normalized(normal));
    }
}

template <class K>
void set_decoding_box(Geometry_image<K>& gim)
{
  std::array<double, 3> hi{{-1e300, -1e300, -1e300}};
  gim.offset = {{1e300, 1e300, 1e300}};
  for (const auto& p : gim.positions)
    for (int c = 0; c < 3; ++c) {
      gim.offset[c] = std::min(gim.offset[c], p[c]);
      hi[c] = std::max(hi[c], p[c]);
    }
  for (int c = 0; c < 3; ++c)
    gim.scale[c] = hi[c] > gim.offset[c] ? hi[c] - gim.offset[c] : 1;
}

inline std::uint16_t quantize(double t)
{
  return std::uint16_t(std::lround(std::clamp(t, 0.0, 1.0) * 65535.0));
}

} // namespace geometry_image
} // namespace internal

/// The geometry image of `tm`: its cut graph opens it into one disk, mapped onto the unit
/// square by a convex-combination map, and sampled on an n × n grid (see the file's description).
///
/// \ingroup PkgSmaApplications
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm one connected orientable manifold triangle mesh, any genus, any number of
///        boundaries (not modified)
/// \param options the size n, the cut and the map
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the samples, their decoding box and the parameterization
/// \throws Invalid_input the kinds of `parameterize_surface()`; `wrong_topology` when `tm` has
///         several connected components (an image holds one chart); `bad_parameter` when
///         `options.size` is outside [2, 4096] or the map is not bijective (a flipped UV
///         triangle would fold the image)
/// \note Cost: the parameterization, then O(n² · k) for k triangles per bucket (about one on a
///       regular mesh).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
auto geometry_image(const TriangleMesh& tm, const Geometry_image_options& options = Geometry_image_options(),
                    const NamedParameters& np = parameters::default_values())
{
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  if (options.size < 2 || options.size > 4096)
    internal::throw_input_error(Error_kind::bad_parameter, "geometry_image: size ", options.size,
                                " must be in [2, 4096]");
  const auto components = topology_summary(tm, np).components.size();
  if (components != 1)
    internal::throw_input_error(Error_kind::wrong_topology, "geometry_image: the mesh has ", components,
                                " connected components; a geometry image holds one (split the mesh first)");
  Geometry_image<GT> gim;
  gim.size = options.size;
  gim.parameterization =
      internal::parameterize_on_square_else_circle(tm, options.parameterization, np, gim.square_failure);
  if (!gim.square_failure.empty())
    gim.domain = Geometry_image_domain::disk;
  const auto& r = gim.parameterization;
  if (!r.bijective)
    internal::throw_input_error(Error_kind::bad_parameter, "geometry_image: the map onto the ",
                                gim.domain == Geometry_image_domain::square ? "square" : "disk",
                                " is not bijective (", r.charts.front().flipped_faces, " flipped UV triangles); "
                                "choose other weights, such as Weight_type::tutte");
  const std::array<double, 4> box = r.charts.front().uv_box;
  namespace gi = internal::geometry_image;
  if (gim.domain == Geometry_image_domain::square)
    gi::sample(gim, r.cut.mesh, r.corner_uv, box, [&](double x, double y) {
      return typename GT::Point_2(gi::from_unit(box[0], box[2], x), gi::from_unit(box[1], box[3], y));
    });
  else
    gi::sample(gim, r.cut.mesh, r.corner_uv, box, [&](double x, double y) {
      const auto d = gi::square_to_disk(x, y);
      return typename GT::Point_2(gi::from_unit(box[0], box[2], d[0]), gi::from_unit(box[1], box[3], d[1]));
    });
  gi::set_decoding_box(gim);
  return gim;
}

/// The triangle mesh of a geometry image: one vertex per sample, two triangles per grid cell,
/// split along the cell's shorter 3D diagonal, oriented as the square (counter-clockwise in UV).
/// Samples are not merged: the vertices on the square's border that are copies of one cut point
/// stay apart, so the mesh is a disk.
/// \ingroup PkgSmaApplications
/// \tparam Kernel the kernel of the geometry image
/// \param gim the geometry image
/// \returns the mesh
/// \throws nothing
template <class Kernel>
CGAL::Surface_mesh<typename Kernel::Point_3> geometry_image_mesh(const Geometry_image<Kernel>& gim)
{
  using Mesh = CGAL::Surface_mesh<typename Kernel::Point_3>;
  Mesh mesh;
  const int n = gim.size;
  std::vector<typename Mesh::Vertex_index> vertex;
  for (const auto& p : gim.positions)
    vertex.push_back(mesh.add_vertex(typename Kernel::Point_3(p[0], p[1], p[2])));
  auto at = [&](int i, int j) { return vertex[std::size_t(i) + std::size_t(n) * std::size_t(j)]; };
  auto distance = [&](int i0, int j0, int i1, int j1) {
    const auto& a = gim.positions[std::size_t(i0 + n * j0)];
    const auto& b = gim.positions[std::size_t(i1 + n * j1)];
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  };
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      // row j is above row j + 1: counter-clockwise in UV is (i, j+1) → (i+1, j+1) → (i+1, j)
      const auto bl = at(i, j + 1), br = at(i + 1, j + 1), tr = at(i + 1, j), tl = at(i, j);
      if (distance(i, j + 1, i + 1, j) <= distance(i, j, i + 1, j + 1)) {
        mesh.add_face(bl, br, tr);
        mesh.add_face(bl, tr, tl);
      } else {
        mesh.add_face(bl, br, tl);
        mesh.add_face(br, tr, tl);
      }
    }
  return mesh;
}

/// The PNG of a geometry image: 16 bits per channel, RGB = the positions quantized in the
/// decoding box (`offset`, `scale`), or, with `normals`, the normals mapped from [−1, 1].
/// \ingroup PkgSmaApplications
/// \tparam Kernel the kernel of the geometry image
/// \param gim the geometry image
/// \param normals whether the normals are written instead of the positions
/// \returns the bytes of the PNG file
/// \throws nothing but `std::bad_alloc`
template <class Kernel>
std::vector<std::uint8_t> encode_geometry_image_png(const Geometry_image<Kernel>& gim, bool normals = false)
{
  std::vector<std::uint16_t> rgb;
  rgb.reserve(gim.positions.size() * 3);
  const auto& values = normals ? gim.normals : gim.positions;
  for (const auto& p : values)
    for (int c = 0; c < 3; ++c)
      rgb.push_back(internal::geometry_image::quantize(normals ? (p[c] + 1) / 2
                                                               : (p[c] - gim.offset[c]) / gim.scale[c]));
  return IO::encode_png16_rgb(gim.size, gim.size, rgb);
}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_GEOMETRY_IMAGE_H
