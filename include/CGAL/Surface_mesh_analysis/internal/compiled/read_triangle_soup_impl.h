// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_READ_TRIANGLE_SOUP_IMPL_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_READ_TRIANGLE_SOUP_IMPL_H

// Definitions of read_triangle_soup.h: inline in header-only use, compiled once by
// src/library/read_triangle_soup.cpp otherwise.

#include <CGAL/Surface_mesh_analysis/IO/internal/file_checks.h>
#include <CGAL/Surface_mesh_analysis/IO/internal/off_diagnosis.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/compiled/read_triangle_soup.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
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

// The mesh in which the polygons of a soup are triangulated.
using Polygon_mesh = Surface_mesh<Epick::Point_3>;

// Splits face f into a fan from the first of its vertices none of whose diagonals is an edge of
// the mesh already (a diagonal that is would make that edge non-manifold). False when no vertex
// of f has that property.
inline bool fan_triangulate(Polygon_mesh& mesh, Polygon_mesh::Face_index f)
{
  std::vector<Polygon_mesh::Halfedge_index> around;
  for (auto h : halfedges_around_face(mesh.halfedge(f), mesh))
    around.push_back(h);
  const std::size_t n = around.size();
  for (std::size_t s = 0; s < n; ++s) {
    const auto apex = mesh.target(around[s]);
    bool free_diagonals = true;
    for (std::size_t k = 2; k + 1 < n && free_diagonals; ++k)
      free_diagonals = !halfedge(apex, mesh.target(around[(s + k) % n]), mesh).second;
    if (!free_diagonals)
      continue;
    // each split cuts the triangle (apex, v_{s+k-1}, v_{s+k}) off the face of around[s]
    for (std::size_t k = 2; k + 1 < n; ++k)
      Euler::split_face(around[s], around[(s + k) % n], mesh);
    return true;
  }
  return false;
}

// The polygons of a checked soup as triangles: CGAL's triangulate_faces on a Surface_mesh of the
// soup, whose removed elements are then collected so that the triangles' indices are contiguous.
// A polygon whose projection on its plane is not simple (a strongly non-planar one, such as the
// faces of a dual mesh) defeats the 2D constrained Delaunay triangulation; it is then
// triangulated as a hole is filled (minimal area in 3D), which needs no projection, and when
// that fails too (the filling would repeat an edge), by a fan.
// Whether the corners of face f, projected along the axis its (Newell) normal is closest to, are
// strictly convex in their order: then a fan is its triangulation, and CGAL's, which can fail on
// a projection of coincident points, is not needed.
inline bool is_strictly_convex(const Polygon_mesh& mesh, Polygon_mesh::Face_index f)
{
  std::vector<Epick::Point_3> p;
  for (auto v : vertices_around_face(mesh.halfedge(f), mesh))
    p.push_back(mesh.point(v));
  const std::size_t n = p.size();
  double normal[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % n];
    normal[0] += (a.y() - b.y()) * (a.z() + b.z());
    normal[1] += (a.z() - b.z()) * (a.x() + b.x());
    normal[2] += (a.x() - b.x()) * (a.y() + b.y());
  }
  int drop = 0;
  for (int axis = 1; axis < 3; ++axis)
    if (std::abs(normal[axis]) > std::abs(normal[drop]))
      drop = axis;
  auto projected = [&](std::size_t i) {
    const auto& q = p[i % n];
    return Epick::Point_2(drop == 0 ? q.y() : q.x(), drop == 2 ? q.y() : q.z());
  };
  CGAL::Orientation turn = CGAL::COLLINEAR;
  for (std::size_t i = 0; i < n; ++i) {
    const CGAL::Orientation o = CGAL::orientation(projected(i), projected(i + 1), projected(i + 2));
    if (o == CGAL::COLLINEAR || (turn != CGAL::COLLINEAR && o != turn))
      return false;
    turn = o;
  }
  // the turns agree: convex if the boundary winds once (the angles sum to 2 pi, not a multiple)
  double winding = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = projected(i), b = projected(i + 1), c = projected(i + 2);
    winding += std::atan2(CGAL::to_double((b.x() - a.x()) * (c.y() - b.y()) - (b.y() - a.y()) * (c.x() - b.x())),
                          CGAL::to_double((b.x() - a.x()) * (c.x() - b.x()) + (b.y() - a.y()) * (c.y() - b.y())));
  }
  return std::abs(winding) < 3 * CGAL_PI; // 2 pi for a convex polygon, 4 pi or more for a star
}

inline bool triangulate_polygons(Polygon_mesh& mesh)
{
  std::vector<Polygon_mesh::Face_index> convex;
  for (auto f : mesh.faces())
    if (mesh.degree(f) > 3 && is_strictly_convex(mesh, f))
      convex.push_back(f);
  for (auto f : convex)
    if (!fan_triangulate(mesh, f))
      return false;
  // CGAL's triangulation runs on a copy: when it fails, it can leave a face whose halfedges no
  // longer form a cycle, and the fans below need the polygons as they were.
  Silenced_cerr silence; // CGAL's warnings (in builds with its checks) are not the user's concern
  for (const bool cdt : {true, false}) {
    Polygon_mesh attempt = mesh;
    if (Polygon_mesh_processing::triangulate_faces(
            attempt, parameters::use_2d_constrained_delaunay_triangulation(cdt))) {
      mesh = std::move(attempt);
      return true;
    }
  }
  std::vector<Polygon_mesh::Face_index> polygons;
  for (auto f : mesh.faces())
    if (mesh.degree(f) > 3)
      polygons.push_back(f);
  for (auto f : polygons)
    if (!fan_triangulate(mesh, f))
      return false;
  return true;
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

inline Triangle_soup triangulated_soup(const std::string& path,
                                 const std::vector<Epick::Point_3>& points,
                                 const std::vector<std::vector<std::size_t>>& polygons)
{
  Polygon_mesh mesh;
  Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (!triangulate_polygons(mesh))
    throw Invalid_input(Error_kind::not_triangle_mesh,
                        path + ": a polygonal face could not be triangulated");
  mesh.collect_garbage();
  // What a fan or a hole filling made must still be a valid soup before it becomes a mesh.
  std::vector<Epick::Point_3> triangle_points(mesh.points().begin(), mesh.points().end());
  std::vector<std::vector<std::size_t>> triangles;
  for (auto f : mesh.faces()) {
    triangles.emplace_back();
    for (auto v : vertices_around_face(mesh.halfedge(f), mesh))
      triangles.back().push_back(std::size_t(v));
  }
  try {
    check_polygon_soup(triangle_points, triangles);
  } catch (const Invalid_input& e) {
    throw e.prefixed(path + ": after triangulating its polygons: ");
  }
  Triangle_soup soup;
  soup.points.reserve(mesh.number_of_vertices());
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    soup.add_point({p.x(), p.y(), p.z()});
  }
  soup.triangles.reserve(mesh.number_of_faces());
  for (auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    soup.add_triangle(mesh.source(h), mesh.target(h), mesh.target(mesh.next(h)));
  }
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
