// sma info FILE: the topology and geometry of a mesh file as JSON.

#include "command.h"
#include "json_output.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <cmath>
#include <iostream>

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
  options.add_options()("input", po::value(&input)->required(), "mesh file (OFF, OBJ, PLY, STL)");
  po::positional_options_description positional;
  positional.add("input", 1);
  po::variables_map values;
  if (!parse_arguments("info", "FILE\n\nPrints vertices, edges, faces, components, boundaries "
                               "with lengths, Euler characteristic, genus, manifoldness,\n"
                               "orientability, bounding box, edge-length min/mean/max and "
                               "degenerate faces of FILE as JSON on stdout.",
                       args, options, positional, values))
    return success;
  Mesh mesh;
  const auto read = SMA::IO::read_surface_mesh(input, mesh);
  print_json(mesh_info_json(input, mesh, read));
  return success;
}

} // namespace sma
