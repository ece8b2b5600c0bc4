// sma info FILE: the topology and geometry of a mesh file as JSON. With --lenient, a file that
// is not a valid surface is reported on (every problem, with file indices) instead of refused.

#include "command.h"
#include "json_output.h"

#include <CGAL/Surface_mesh_analysis/IO/read_polygon_soup.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/soup_diagnosis.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace sma {
namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
using nlohmann::json;

json components_json(const SMA::Topology_summary<Mesh>& summary)
{
  json components = json::array();
  for (const auto& c : summary.components)
    components.push_back({{"vertices", c.vertices},
                          {"edges", c.edges},
                          {"faces", c.faces},
                          {"boundaries", c.boundaries},
                          {"euler_characteristic", c.euler_characteristic},
                          {"genus", c.genus}});
  return components;
}

json boundaries_json(const SMA::Topology_summary<Mesh>& summary)
{
  json boundaries = json::array();
  for (const auto& b : summary.boundaries)
    boundaries.push_back({{"component", b.component},
                          {"edges", b.halfedges.size()},
                          {"length", b.length}});
  return boundaries;
}

json geometry_json(const Mesh& mesh)
{
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double diagonal = std::sqrt(std::pow(box.xmax() - box.xmin(), 2) +
                                    std::pow(box.ymax() - box.ymin(), 2) +
                                    std::pow(box.zmax() - box.zmin(), 2));
  const auto lengths = SMA::edge_length_statistics(mesh);
  return {{"bbox",
           {{"min", {box.xmin(), box.ymin(), box.zmin()}},
            {"max", {box.xmax(), box.ymax(), box.zmax()}},
            {"diagonal", diagonal}}},
          {"edge_length", {{"min", lengths.min}, {"mean", lengths.mean}, {"max", lengths.max}}}};
}

json degenerate_faces_json(const SMA::Topology_summary<Mesh>& summary)
{
  json first = json::array();
  for (std::size_t i = 0; i < summary.degenerate_faces.size() && i < 20; ++i)
    first.push_back(std::size_t(summary.degenerate_faces[i]));
  return {{"count", summary.degenerate_faces.size()}, {"first", first}};
}

// ------------------------------------------------------------------ --lenient

using Points = std::vector<Kernel::Point_3>;
using Polygons = std::vector<std::vector<std::size_t>>;

template <class Element>
json problem_json(const SMA::Soup_problem<Element>& problem)
{
  return {{"count", problem.count}, {"first", problem.first}};
}

// The classes found, by name; a clean soup gives an empty object.
json problems_json(const SMA::Soup_diagnosis& d)
{
  json problems = json::object();
  auto add = [&](const char* name, const auto& problem) {
    if (problem.count > 0)
      problems[name] = problem_json(problem);
  };
  add("short_polygons", d.short_polygons);
  add("repeated_vertices", d.repeated_vertices);
  add("out_of_range_indices", d.out_of_range_indices);
  add("non_finite_points", d.non_finite_points);
  add("isolated_points", d.isolated_points);
  add("degenerate_polygons", d.degenerate_polygons);
  add("duplicate_polygons", d.duplicate_polygons);
  add("non_manifold_edges", d.non_manifold_edges);
  add("non_manifold_vertices", d.non_manifold_vertices);
  add("inconsistently_oriented_edges", d.inconsistently_oriented_edges);
  add("non_orientable_components", d.non_orientable_components);
  return problems;
}

// The box of the finite points; null when there is none.
json finite_bbox_json(const Points& points)
{
  CGAL::Bbox_3 box;
  bool any = false;
  for (const auto& p : points)
    if (std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())) {
      box += p.bbox();
      any = true;
    }
  if (!any)
    return nullptr;
  const double diagonal = std::sqrt(std::pow(box.xmax() - box.xmin(), 2) +
                                    std::pow(box.ymax() - box.ymin(), 2) +
                                    std::pow(box.zmax() - box.zmin(), 2));
  return {{"min", {box.xmin(), box.ymin(), box.zmin()}},
          {"max", {box.xmax(), box.ymax(), box.zmax()}},
          {"diagonal", diagonal}};
}

// What can be said of a soup that is not a surface mesh: counts of the complex of its valid
// polygons, its components and their orientability.
json soup_info_json(const std::string& path, const std::string& format, const Points& points,
                    const SMA::Soup_diagnosis& d)
{
  json components = json::array();
  for (const auto& c : d.components)
    components.push_back(
        {{"faces", c.polygons}, {"first_face", c.first_polygon}, {"orientable", c.orientable}});
  return {{"file", path},
          {"format", format},
          {"vertices", d.used_points},
          {"edges", d.edges},
          {"faces", d.valid_polygons},
          {"components", components},
          {"euler_characteristic", d.euler_characteristic()},
          {"closed", d.valid_polygons > 0 && d.boundary_edges.count == 0},
          {"bbox", finite_bbox_json(points)},
          {"notes", json::array()}};
}

// The usual report when the file makes a valid mesh (the strict reader accepts it), or the
// soup's; then the diagnosis.
json lenient_info_json(const std::string& path)
{
  std::string format;
  Points points;
  Polygons polygons;
  // A file that cannot be parsed still throws, as without --lenient.
  format = SMA::IO::read_polygon_soup(path, points, polygons);
  const SMA::Soup_diagnosis d = SMA::diagnose_polygon_soup(points, polygons);
  json info;
  std::string refusal;
  try {
    SMA::check_polygon_soup(points, polygons); // cheap: spares a second read of a broken file
    Mesh mesh;
    const auto read = SMA::IO::read_surface_mesh(path, mesh);
    info = mesh_info_json(path, mesh, read);
  } catch (const SMA::Invalid_input& e) {
    refusal = e.reason();
  }
  if (info.is_null()) {
    info = soup_info_json(path, format, points, d);
    info["notes"].push_back("not a valid surface mesh (without --lenient, sma info refuses it: " +
                            refusal + "); counts are those of the valid polygons, in file indices");
  }
  info["points"] = d.points;
  info["polygons"] = d.polygons;
  info["manifold"] = d.is_manifold();
  const std::optional<bool> orientable = d.is_orientable();
  info["orientable"] = orientable ? json(*orientable) : json(nullptr);
  info["boundary_edges"] = problem_json(d.boundary_edges);
  info["problems"] = problems_json(d);
  return info;
}

} // namespace

json mesh_info_json(const std::string& path, const Mesh& mesh, const SMA::IO::Read_report& read)
{
  const auto summary = SMA::topology_summary(mesh);
  json info = {{"file", path},
               {"format", read.format},
               {"vertices", summary.vertices},
               {"edges", summary.edges},
               {"faces", summary.faces},
               {"components", components_json(summary)},
               {"boundaries", boundaries_json(summary)},
               {"euler_characteristic", summary.euler_characteristic},
               {"genus", summary.genus},
               {"closed", summary.is_closed()},
               {"manifold", summary.is_manifold()},
               // read_surface_mesh() rejects non-orientable input; what it returns is oriented.
               {"orientable", true},
               {"degenerate_faces", degenerate_faces_json(summary)},
               {"notes", read.notes}};
  info.update(geometry_json(mesh));
  return info;
}

int run_info(const Arguments& args)
{
  namespace po = boost::program_options;
  po::options_description options("options");
  std::string input;
  bool lenient = false;
  options.add_options()("input", po::value(&input)->required(), "mesh file (OFF, OBJ, PLY, STL)")(
      "lenient", po::bool_switch(&lenient),
      "report a file that is not a valid surface instead of refusing it (exit 0): \"manifold\", "
      "\"orientable\" (null when not manifold) and \"problems\", each class with its count and "
      "first file indices");
  po::positional_options_description positional;
  positional.add("input", 1);
  po::variables_map values;
  if (!parse_arguments("info", "FILE [--lenient]\n\nPrints vertices, edges, faces, components, boundaries "
                               "with lengths, Euler characteristic, genus, manifoldness,\n"
                               "orientability, bounding box, edge-length min/mean/max and "
                               "degenerate faces of FILE as JSON on stdout. A file that is not a\n"
                               "valid surface (non-manifold, non-orientable, invalid polygons) exits "
                               "with status 2,\nunless --lenient is given: every problem is then "
                               "reported, with the indices of the file.",
                       args, options, positional, values))
    return success;
  if (lenient) {
    print_json(lenient_info_json(input));
    return success;
  }
  Mesh mesh;
  const auto read = SMA::IO::read_surface_mesh(input, mesh);
  print_json(mesh_info_json(input, mesh, read));
  return success;
}

} // namespace sma
