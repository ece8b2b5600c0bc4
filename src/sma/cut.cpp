// sma cut IN: a cut graph of the surface (thesis Sections 4.8-4.9) — the edges along which every
// connected component, cut open, becomes one disk; OBJ with the cut as polylines, JSON, and a
// picture of the cut on the surface.

#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "option_values.h"
#include "output_files.h"
#include "parameterization_output.h"

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/cut_graph.h>

#include <ostream>
#include <string>

namespace sma {
namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
using nlohmann::json;
using Cut = SMA::Cut_graph<Kernel>;

/// OBJ: the mesh, then each curve of the cut as an `l` polyline (17 digits: bit for bit).
void write_cut_obj(std::ostream& out, const Cut& cut)
{
  out << "# sma cut: the mesh, then the curves of its cut graph as polylines\n";
  for (auto v : cut.mesh.vertices())
    out << "v " << cut.mesh.point(v) << "\n";
  for (auto f : cut.mesh.faces()) {
    out << "f";
    for (auto v : CGAL::vertices_around_face(cut.mesh.halfedge(f), cut.mesh))
      out << " " << std::size_t(v) + 1;
    out << "\n";
  }
  for (const auto& curve : cut.curves) {
    out << "l";
    for (auto v : curve.vertices)
      out << " " << std::size_t(v) + 1;
    if (curve.closed)
      out << " " << std::size_t(curve.vertices.front()) + 1;
    out << "\n";
  }
}

json cut_json(const Cut& cut)
{
  json components = json::array();
  for (const auto& c : cut.components)
    components.push_back({{"genus", c.genus},
                          {"boundaries", c.boundaries},
                          {"method", SMA::to_string(c.method)},
                          {"shortened_branches", c.shortened_branches},
                          {"fallback_reason", c.fallback_reason},
                          {"meridians", c.meridians},
                          {"dijkstra_fallback_links", c.dijkstra_fallback_links},
                          {"length", c.length}});
  json curves = json::array();
  for (const auto& c : cut.curves)
    curves.push_back({{"kind", c.kind == SMA::Cut_curve_kind::meridian ? "meridian" : "branch"},
                      {"vertices", c.vertices.size()},
                      {"closed", c.closed},
                      {"length", c.length}});
  return {{"cut_edges", cut.cut_edges.size()},
          {"length", cut.length},
          {"vertices", cut.mesh.number_of_vertices()},
          {"faces", cut.mesh.number_of_faces()},
          {"components", components},
          {"curves", curves}};
}

SMA::IO::Image cut_picture(const Cut& cut)
{
  SMA::IO::Render_options<Mesh> options;
  options.width = 800;
  options.height = 600;
  options.polylines = cut_curve_polylines(cut.curves);
  return SMA::IO::render_mesh(cut.mesh, options);
}

} // namespace

int run_cut(const Arguments& args)
{
  namespace po = boost::program_options;
  po::options_description options("options");
  std::string input, method = "loops", meridian = "middle", link = "bifurcations", obj_path, json_path,
      png_path;
  bool shorten = false;
  int roots = 4;
  double lambda = 1;
  Field_request field;
  options.add_options()("input", po::value(&input)->required(), "mesh file (OFF, OBJ, PLY, STL)")(
      "cut", po::value(&method),
      "loops: greedy shortest system of loops; reeb: meridians of the Reeb graph of --field "
      "(Section 4.9.1), then links (default loops)")(
      "meridian", po::value(&meridian),
      "reeb: shortest (the shortest candidate contour of each arc) | middle (the middle of its "
      "range) (default middle)")(
      "link", po::value(&link),
      "reeb: how the boundaries left by the meridians are joined: bifurcations (a shortest-path "
      "tree) | no-bifurcations | source (shortest paths one at a time) | dijkstra | straight (one "
      "at a time on the map of each step: a shortest path weighted by --lambda, or a straight "
      "segment of the domain) (default bifurcations)")(
      "lambda", po::value(&lambda), "lambda of --link dijkstra, in [0, 1]: weight of the length against the "
      "stretch (default 1: length only)")(
      "roots", bounded_integer(&roots, 1, 64, "roots"), "roots of the shortest-path tree tried, 1 to 64 (default 4)")(
      "shorten", po::bool_switch(&shorten),
      "shorten the cut: each branch between two branching points or boundaries is replaced by "
      "a shorter path on the mesh's edges while the cut still opens the surface into one disk")(
      "out", po::value(&obj_path), "write the mesh and the cut curves (OBJ, `l` polylines)")(
      "json", po::value(&json_path), "write the report as JSON")(
      "png", po::value(&png_path), "write a picture of the cut on the surface");
  if (!parse_field_command("cut", "IN [--cut loops|reeb] [--out cut.obj] [--json cut.json] "
                                  "[--png cut.png] [options]\n\nComputes a cut graph of the surface "
                                  "in IN: the edges along which each connected component,\ncut open, "
                                  "becomes one disk (thesis Sections 4.8-4.9). Prints the report as JSON.",
                           args, options, "field", field))
    return success;
  check_outputs({{"--out", obj_path, "obj"}, {"--json", json_path, ""}, {"--png", png_path, "png"}}, {input});
  SMA::Cut_graph_options cut_options;
  if (method != "loops" && method != "reeb")
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--cut " + method + ": expected loops or reeb");
  if (meridian != "shortest" && meridian != "middle")
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--meridian " + meridian + ": expected shortest or middle");
  cut_options.method = method == "reeb" ? SMA::Cut_method::reeb_meridians : SMA::Cut_method::shortest_loops;
  cut_options.shortest_meridian = meridian == "shortest";
  cut_options.link = parse_choice<SMA::Boundary_link>("link", link,
                                                      {{"bifurcations", SMA::Boundary_link::tree},
                                                       {"no-bifurcations", SMA::Boundary_link::no_bifurcations},
                                                       {"source", SMA::Boundary_link::source_point},
                                                       {"dijkstra", SMA::Boundary_link::patch_links},
                                                       {"straight", SMA::Boundary_link::patch_links}});
  cut_options.patch_links.method = link == "dijkstra" ? SMA::Link_method::dijkstra : SMA::Link_method::straight_segment;
  check_unit_interval("lambda", lambda);
  cut_options.patch_links.dijkstra_lambda = lambda;
  cut_options.loop_roots = std::size_t(roots);
  cut_options.shorten = shorten;

  Mesh mesh;
  read_input_mesh(input, mesh);
  std::string note;
  // The default harmonic field is chosen per component by the library.
  if (cut_options.method == SMA::Cut_method::reeb_meridians && field.kind != "harmonic")
    cut_options.field = compute_field(mesh, field, note);
  const Cut cut = SMA::compute_cut_graph(mesh, cut_options);
  json report = cut_json(cut);
  report["input"] = input;
  report["method"] = method;
  if (!note.empty())
    report["field"] = note;
  Output_files files;
  if (!obj_path.empty())
    write_cut_obj(files.add(obj_path), cut);
  if (!json_path.empty())
    files.add_json(json_path, report);
  if (!png_path.empty()) {
    const auto png = SMA::IO::encode_png(cut_picture(cut));
    files.add_bytes(png_path, png);
  }
  files.commit();
  print_json(report);
  return success;
}

} // namespace sma
