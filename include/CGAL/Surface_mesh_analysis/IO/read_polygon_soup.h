// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_IO_READ_POLYGON_SOUP_H
#define CGAL_SURFACE_MESH_ANALYSIS_IO_READ_POLYGON_SOUP_H

/// \file read_polygon_soup.h
/// Reading a file as a polygon soup, as it is (for diagnosis or for meshes that are not
/// triangle meshes, such as barycentric duals), with every problem reported as `Invalid_input`;
/// the exact (rational) OFF variant that `sma dual --exact` writes; and the file checks the
/// readers share.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/compiled/read_triangle_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Kernel_traits.h>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace IO {

/// The extension of `path` in lower case, without the dot: `"off"` for `"a/b.OFF"`, `""` when
/// the file name has none (a dot in a directory name does not count). O(length of `path`).
/// \ingroup PkgSmaIO
/// \param path a path
/// \returns the extension
inline std::string lower_case_extension(const std::string& path)
{
  return Surface_mesh_analysis::internal::compiled::lower_case_extension(path);
}

/// Throws `Invalid_input` (`unreadable_file`) when `path` is a directory, cannot be opened
/// (the message gives the system's reason) or is empty; does nothing otherwise.
/// \ingroup PkgSmaIO
/// \param path the file to check
inline void check_readable(const std::string& path)
{
  Surface_mesh_analysis::internal::compiled::check_readable(path);
}

/// Reads `path` (OFF, OBJ, PLY or STL, by its extension) as a polygon soup with CGAL's readers,
/// as it is: no check of the polygons (see `check_polygon_soup()`), no triangulation. `points`
/// and `polygons` are cleared first.
///
/// \ingroup PkgSmaIO
/// \param path the file
/// \param points receives the points
/// \param polygons receives the polygons, as indices into `points`
/// \returns the format read: the lower-case extension
/// \throws Invalid_input (`unreadable_file`) naming the problem: missing, empty, a directory,
///         unknown format, truncated or malformed
inline std::string read_polygon_soup(const std::string& path, std::vector<Epick::Point_3>& points,
                                     std::vector<std::vector<std::size_t>>& polygons)
{
  points.clear();
  polygons.clear();
  std::string format;
  Surface_mesh_analysis::internal::compiled::read_polygon_soup(path, format, points, polygons);
  return format;
}

namespace internal {

[[noreturn]] inline void throw_unreadable(const std::string& path, const std::string& why)
{
  throw Invalid_input(Error_kind::unreadable_file, "cannot read '" + path + "': " + why);
}

// One coordinate of an exact OFF: "n/d", an integer, or a decimal (taken as the nearest double,
// exactly).
inline CGAL::Gmpq parse_rational(const std::string& token, const std::string& path)
{
  try {
    if (token.find_first_of(".eE") != std::string::npos) {
      std::size_t used = 0;
      const double x = std::stod(token, &used);
      if (used != token.size() || !std::isfinite(x))
        throw_unreadable(path, "bad coordinate '" + token + "'");
      return CGAL::Gmpq(x);
    }
    if (token.empty() || token.find_first_not_of("+-0123456789/") != std::string::npos || token.find('/') == 0)
      throw_unreadable(path, "bad coordinate '" + token + "'");
    return CGAL::Gmpq(token[0] == '+' ? token.substr(1) : token);
  } catch (const std::invalid_argument&) {
    throw_unreadable(path, "bad coordinate '" + token + "'");
  } catch (const std::out_of_range&) {
    throw_unreadable(path, "coordinate out of range '" + token + "'");
  }
}

} // namespace internal

/// Reads an OFF file whose coordinates may be exact rationals `n/d` (as `sma dual --exact`
/// writes them), integers, or decimals (each taken as the nearest double, exactly), into a
/// polygon soup of points of an exact kernel. Comments (`#` to the end of the line) are skipped,
/// and what follows the indices of a polygon on its line (colours) is ignored. `points` and
/// `polygons` are cleared first; the polygons are not checked (see `check_polygon_soup()`).
///
/// \tparam Point_3 the point type of a kernel whose number type is constructible from
///         `CGAL::Gmpq` (for example `CGAL::Simple_cartesian<CGAL::Gmpq>`, the kernel of
///         `sma reconstruct --exact`)
/// \ingroup PkgSmaIO
/// \param path the file
/// \param points receives the points
/// \param polygons receives the polygons, as indices into `points`
/// \throws Invalid_input (`unreadable_file`) when the file cannot be read, does not start with
///         `OFF`, has a bad header, is truncated, or has a coordinate or an index that is not a
///         number; the message names the file and the element
/// \note O(size of the file).
template <class Point_3>
void read_rational_off(const std::string& path, std::vector<Point_3>& points,
                       std::vector<std::vector<std::size_t>>& polygons)
{
  using FT = typename Kernel_traits<Point_3>::Kernel::FT;
  check_readable(path);
  points.clear();
  polygons.clear();
  std::ifstream in(path);
  std::stringstream text;
  std::string line;
  while (std::getline(in, line))
    text << line.substr(0, line.find('#')) << "\n";
  std::string token;
  if (!(text >> token) || token != "OFF")
    internal::throw_unreadable(path, "an exact OFF file must start with 'OFF'");
  long nv = -1, nf = -1, ne = -1;
  if (!(text >> nv >> nf >> ne) || nv < 0 || nf < 0)
    internal::throw_unreadable(path, "bad OFF header");
  for (long i = 0; i < nv; ++i) {
    std::string x, y, z;
    if (!(text >> x >> y >> z))
      internal::throw_unreadable(path, "truncated: " + std::to_string(i) + " of " + std::to_string(nv) + " points");
    points.emplace_back(FT(internal::parse_rational(x, path)), FT(internal::parse_rational(y, path)),
                        FT(internal::parse_rational(z, path)));
  }
  for (long i = 0; i < nf; ++i) {
    long k = 0;
    if (!(text >> k) || k < 0)
      internal::throw_unreadable(path, "truncated or bad polygon " + std::to_string(i));
    std::vector<std::size_t> polygon;
    for (long j = 0; j < k; ++j) {
      long index = 0;
      if (!(text >> index) || index < 0)
        internal::throw_unreadable(path, "truncated or bad polygon " + std::to_string(i));
      polygon.push_back(std::size_t(index));
    }
    polygons.push_back(polygon);
    std::getline(text, line); // colours, if any
  }
}

} // namespace IO
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_IO_READ_POLYGON_SOUP_H
