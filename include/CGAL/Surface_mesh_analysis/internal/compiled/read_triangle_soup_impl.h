// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_READ_TRIANGLE_SOUP_IMPL_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_READ_TRIANGLE_SOUP_IMPL_H

// Definitions of read_triangle_soup.h: inline in header-only use, compiled once by
// src/library/read_triangle_soup.cpp otherwise.

#include <CGAL/Surface_mesh_analysis/IO/internal/file_checks.h>
#include <CGAL/Surface_mesh_analysis/IO/internal/off_diagnosis.h>
#include <CGAL/Surface_mesh_analysis/IO/internal/polygon_triangulation.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/compiled/read_triangle_soup.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/IO/polygon_soup_io.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace compiled {

CGAL_SMA_COMPILED_FUNCTION std::string lower_case_extension(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return std::string();
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

CGAL_SMA_COMPILED_FUNCTION void check_readable(const std::string& path)
{
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored))
    throw Invalid_input(Error_kind::unreadable_file,
                        "cannot read '" + path + "': it is a directory, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Invalid_input(Error_kind::unreadable_file,
                        "cannot open '" + path + "': " + std::strerror(errno));
  if (in.peek() == std::ifstream::traits_type::eof())
    throw Invalid_input(Error_kind::unreadable_file, "cannot read '" + path + "': the file is empty");
}

inline std::string checked_format(const std::string& path)
{
  const std::string ext = lower_case_extension(path);
  if (ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
    throw Invalid_input(Error_kind::unreadable_file,
                        "cannot read '" + path + "': unknown format '" + ext +
                            "' (known: .off, .obj, .ply, .stl)");
  return ext;
}

/// Some of CGAL's readers print to std::cerr even when not verbose; our error is the one the user
/// should see, so std::cerr is silenced while they run.
class Silenced_cerr
{
public:
  Silenced_cerr() : saved_(std::cerr.rdbuf(nullptr)) {}
  ~Silenced_cerr() { std::cerr.rdbuf(saved_); }
  Silenced_cerr(const Silenced_cerr&) = delete;
  Silenced_cerr& operator=(const Silenced_cerr&) = delete;

private:
  std::streambuf* saved_;
};

/// A binary STL file is an 80-byte header, a 32-bit triangle count n and 50 bytes per triangle;
/// CGAL's reader accepts a file whose size disagrees (it then reads nothing or part), so the size
/// is checked here. Returns the reason, or an empty string for an ASCII or consistent file.
inline std::string binary_stl_size_problem(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  char start[5] = {};
  in.read(start, 5);
  if (in && std::string(start, 5) == "solid")
    return std::string(); // ASCII STL
  in.clear();
  in.seekg(0, std::ios::end);
  const auto size = static_cast<unsigned long long>(in.tellg());
  if (size < 84)
    return "the file is too short (" + std::to_string(size) +
           " bytes) for a binary STL and is not ASCII STL";
  unsigned char count_bytes[4] = {};
  in.seekg(80);
  in.read(reinterpret_cast<char*>(count_bytes), 4);
  const unsigned long long count = count_bytes[0] | (count_bytes[1] << 8) | (count_bytes[2] << 16) |
                                   (static_cast<unsigned long long>(count_bytes[3]) << 24);
  if (size != 84 + 50 * count)
    return "the binary STL announces " + std::to_string(count) + " triangles, which need " +
           std::to_string(84 + 50 * count) + " bytes, but the file has " + std::to_string(size) +
           " (truncated or malformed)";
  return std::string();
}

// Why CGAL's reader refused the text file `path` when this can be said more precisely than
// "truncated or malformed"; the kind and reason are left as they are otherwise.
inline void diagnose_refused_file(const std::string& path, const std::string& format, Error_kind& kind,
                                  std::string& reason)
{
  if (format == "off") {
    const IO::internal::Off_problem problem = IO::internal::diagnose_off(path);
    if (!problem.reason.empty()) {
      reason = problem.reason;
      kind = problem.kind;
    }
    return;
  }
  if (const std::size_t line = IO::internal::first_non_finite_token_line(path)) {
    reason = "non-finite coordinates: line " + std::to_string(line) + " has a NaN or infinite number";
    kind = Error_kind::non_finite_coordinates;
  }
}

inline void read_soup(const std::string& path, const std::string& format,
                      std::vector<Epick::Point_3>& points,
                      std::vector<std::vector<std::size_t>>& polygons)
{
  Error_kind problem_kind = Error_kind::unreadable_file;
  std::string problem = IO::internal::file_problem_before_reading(path, format, problem_kind);
  if (problem.empty() && format == "stl")
    problem = binary_stl_size_problem(path);
  if (!problem.empty())
    throw Invalid_input(problem_kind, "cannot read '" + path + "' as " + format + ": " + problem);
  bool parsed = false;
  try {
    Silenced_cerr silence;
    parsed = CGAL::IO::read_polygon_soup(path, points, polygons);
  } catch (const std::exception&) {
    parsed = false; // a standard library message ("vector::_M_default_append") says nothing to a user
  }
  if (parsed)
    return;
  Error_kind kind = Error_kind::unreadable_file;
  std::string reason = "the file is truncated or malformed";
  if (IO::internal::is_text_mesh_file(path, format))
    diagnose_refused_file(path, format, kind, reason);
  throw Invalid_input(kind, "cannot read '" + path + "' as " + format + ": " + reason);
}

// Refuses a polygon of more than three corners that no triangulation can make of triangles of
// positive area: two corners at the same point, or all corners on one line (exact predicates).
inline void check_polygon_is_not_degenerate(const std::string& path, const std::vector<Epick::Point_3>& points,
                                            const std::vector<std::size_t>& polygon, std::size_t index)
{
  std::vector<std::size_t> sorted = polygon;
  std::sort(sorted.begin(), sorted.end(), [&](std::size_t a, std::size_t b) { return points[a] < points[b]; });
  for (std::size_t i = 0; i + 1 < sorted.size(); ++i)
    if (points[sorted[i]] == points[sorted[i + 1]])
      throw Invalid_input(Error_kind::degenerate_face,
                          path + ": degenerate polygon: polygon " + std::to_string(index) + " has two corners at the "
                                 "same point (vertices " + std::to_string(sorted[i]) + " and " +
                              std::to_string(sorted[i + 1]) + ")");
  const auto& a = points[polygon[0]];
  const auto& b = points[polygon[1]];
  for (std::size_t k = 2; k < polygon.size(); ++k)
    if (!CGAL::collinear(a, b, points[polygon[k]]))
      return;
  throw Invalid_input(Error_kind::degenerate_face, path + ": degenerate polygon: the " +
                                                       std::to_string(polygon.size()) + " corners of polygon " +
                                                       std::to_string(index) + " lie on one line");
}

// The polygons of a checked soup as triangles, cut exactly by IO::internal::triangulate_polygon()
// (ear clipping in a projection checked to be simple; polygon_triangulation.h), or refused with
// a reason that names the polygon. CGAL's triangulate_faces() is not used: its constrained
// Delaunay triangulation asserts on faces whose projection is not simple.
inline Triangle_soup triangulated_soup(const std::string& path,
                                 const std::vector<Epick::Point_3>& points,
                                 const std::vector<std::vector<std::size_t>>& polygons)
{
  std::vector<std::array<std::size_t, 3>> triangles;
  IO::internal::Soup_edges edges(polygons);
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    const auto& polygon = polygons[p];
    if (polygon.size() == 3) {
      triangles.push_back({polygon[0], polygon[1], polygon[2]});
      continue;
    }
    try {
      IO::internal::triangulate_polygon(points, polygon, p, edges, triangles);
    } catch (const Invalid_input& e) {
      throw e.prefixed(path + ": ");
    }
  }
  // The diagonals can still join two faces badly (a diagonal of two polygons, a pinched vertex).
  try {
    check_polygon_soup(points, triangles);
  } catch (const Invalid_input& e) {
    throw e.prefixed(path + ": after triangulating its polygons: ");
  }
  Triangle_soup soup;
  soup.points.reserve(points.size());
  for (const auto& p : points)
    soup.add_point({p.x(), p.y(), p.z()});
  soup.triangles = std::move(triangles);
  return soup;
}

CGAL_SMA_COMPILED_FUNCTION void read_polygon_soup(const std::string& path, std::string& format,
                                                  std::vector<Epick::Point_3>& points,
                                                  std::vector<std::vector<std::size_t>>& polygons)
{
  check_readable(path);
  format = checked_format(path);
  read_soup(path, format, points, polygons);
}

CGAL_SMA_COMPILED_FUNCTION Triangle_soup read_triangle_soup(const std::string& path,
                                                          IO::Read_report& report)
{
  std::vector<Epick::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  read_polygon_soup(path, report.format, points, polygons);
  report.points = points.size();
  report.polygons = polygons.size();
  try {
    check_polygon_soup(points, polygons);
  } catch (const Invalid_input& e) {
    throw e.prefixed(path + ": ");
  }
  for (std::size_t p = 0; p < polygons.size(); ++p)
    if (polygons[p].size() > 3) {
      check_polygon_is_not_degenerate(path, points, polygons[p], p);
      ++report.triangulated_polygons;
    }
  if (report.triangulated_polygons > 0) {
    report.notes.push_back("triangulated " + std::to_string(report.triangulated_polygons) +
                           " polygonal faces into triangles");
    return triangulated_soup(path, points, polygons);
  }
  Triangle_soup soup;
  soup.points.reserve(points.size());
  for (const auto& p : points)
    soup.add_point({p.x(), p.y(), p.z()});
  soup.triangles.reserve(polygons.size());
  for (const auto& polygon : polygons)
    soup.add_triangle(polygon[0], polygon[1], polygon[2]);
  return soup;
}

} // namespace compiled
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_READ_TRIANGLE_SOUP_IMPL_H
