// sma reeb FILE --field KIND --levels N: the Reeb graph of a scalar field, by slicing (the
// extended Reeb graph of Section 3.2.1, default) or exactly from the vertex order (--graph pl);
// JSON (--json), the graph as OBJ polylines with typed, coloured nodes (--out, with a .mtl), an
// SVG drawing (--svg) and a picture of the mesh with contours and graph (--png).

#include "command.h"
#include "json_output.h"
#include "option_values.h"
#include "output_files.h"
#include "progress_bar.h"
#include "reeb_picture.h"

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/reeb_graph.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <utility>

namespace sma {

namespace SMA = CGAL::Surface_mesh_analysis;
using Graph = SMA::Reeb_graph<Mesh>;

namespace {

/// The material library written next to the OBJ `obj_path` (same name, extension .mtl).
std::string mtl_path(const std::string& obj_path)
{
  return obj_path.substr(0, obj_path.find_last_of('.')) + ".mtl";
}

nlohmann::json graph_json(const Graph& g)
{
  nlohmann::json nodes = nlohmann::json::array(), arcs = nlohmann::json::array();
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    const auto& n = g.nodes[i];
    nlohmann::json node = {{"id", i}, {"kind", SMA::to_string(n.kind)}, {"value", n.value},
                           {"position", n.position}, {"degree", g.degree(i)}};
    if (n.vertex != Mesh::null_vertex())
      node["vertex"] = std::size_t(n.vertex);
    if (n.region != Graph::none) {
      node["region"] = n.region;
      node["shape"] = SMA::to_string(n.shape); // degenerate / handle-like extremal areas
    }
    nodes.push_back(node);
  }
  for (const auto& a : g.arcs)
    arcs.push_back({{"lower", a.lower}, {"upper", a.upper}, {"polyline", a.polyline},
                    {"regions", a.regions}, {"contours", a.contours}, {"vertices", a.vertices.size()}});
  return {{"nodes", nodes},
          {"arcs", arcs},
          {"components", g.components},
          {"cycles", g.cycle_count()},
          {"minima", g.count(SMA::Reeb_node_kind::minimum)},
          {"maxima", g.count(SMA::Reeb_node_kind::maximum)},
          {"saddles", g.count(SMA::Reeb_node_kind::saddle)}};
}

/// OBJ: arcs as polylines (l), nodes as points (p) in one group and material per kind; the
/// materials in a .mtl next to it. Output_files write doubles with 17 digits (bit for bit).
void write_obj(Output_files& files, const std::string& path, const Graph& g)
{
  const std::string mtl = mtl_path(path);
  std::ostream& out = files.add(path); // first: a failure names the file the user asked for
  {
    std::ostream& m = files.add(mtl);
    for (auto kind : {SMA::Reeb_node_kind::minimum, SMA::Reeb_node_kind::maximum,
                      SMA::Reeb_node_kind::saddle, SMA::Reeb_node_kind::component}) {
      const auto c = reeb_kind_color(kind);
      m << "newmtl " << SMA::to_string(kind) << "\nKd " << c.r / 255.0 << " " << c.g / 255.0 << " "
        << c.b / 255.0 << "\n";
    }
    m << "newmtl arc\nKd 0.1 0.1 0.1\n";
  }
  out << "# Reeb graph: " << g.nodes.size() << " nodes, " << g.arcs.size() << " arcs\nmtllib "
      << mtl.substr(mtl.find_last_of('/') + 1) << "\n";
  for (const auto& n : g.nodes)
    out << "v " << n.position[0] << " " << n.position[1] << " " << n.position[2] << "\n";
  std::size_t next = g.nodes.size() + 1;
  for (std::size_t i = 0; i < g.nodes.size(); ++i)
    out << "g node_" << i << "\nusemtl " << SMA::to_string(g.nodes[i].kind) << "\np " << i + 1 << "\n";
  for (std::size_t a = 0; a < g.arcs.size(); ++a) {
    const auto& arc = g.arcs[a];
    for (std::size_t k = 1; k + 1 < arc.polyline.size(); ++k)
      out << "v " << arc.polyline[k][0] << " " << arc.polyline[k][1] << " " << arc.polyline[k][2] << "\n";
    out << "g arc_" << a << "\nusemtl arc\nl " << arc.lower + 1;
    for (std::size_t k = 1; k + 1 < arc.polyline.size(); ++k)
      out << " " << next++;
    out << " " << arc.upper + 1 << "\n";
  }
}

/// SVG: f upwards, the nodes' spread along their principal horizontal axis.
void write_svg(std::ostream& out, const Graph& g)
{
  std::array<double, 3> mean{{0, 0, 0}};
  for (const auto& n : g.nodes)
    for (int d = 0; d < 3; ++d)
      mean[std::size_t(d)] += n.position[std::size_t(d)] / double(std::max<std::size_t>(1, g.nodes.size()));
  // axis of largest spread
  std::size_t axis = 0;
  double best = -1;
  for (std::size_t d = 0; d < 3; ++d) {
    double s = 0;
    for (const auto& n : g.nodes)
      s += (n.position[d] - mean[d]) * (n.position[d] - mean[d]);
    if (s > best) {
      best = s;
      axis = d;
    }
  }
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  for (const auto& n : g.nodes) {
    xlo = std::min(xlo, n.position[axis]);
    xhi = std::max(xhi, n.position[axis]);
    ylo = std::min(ylo, n.value);
    yhi = std::max(yhi, n.value);
  }
  const double W = 600, H = 600, m = 40;
  const auto X = [&](double x) { return m + (xhi > xlo ? (x - xlo) / (xhi - xlo) : 0.5) * (W - 2 * m); };
  const auto Y = [&](double y) { return H - m - (yhi > ylo ? (y - ylo) / (yhi - ylo) : 0.5) * (H - 2 * m); };
  out.precision(6); // pixel positions are a picture, not data; the values in the titles are data
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" viewBox=\"0 0 " << W << " " << H << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (const auto& a : g.arcs) {
    out << "<polyline fill=\"none\" stroke=\"#333\" stroke-width=\"2\" points=\"";
    const double y0 = g.nodes[a.lower].value, y1 = g.nodes[a.upper].value;
    for (std::size_t k = 0; k < a.polyline.size(); ++k) {
      const double t = a.polyline.size() > 1 ? double(k) / double(a.polyline.size() - 1) : 0;
      out << X(a.polyline[k][axis]) << "," << Y(y0 + t * (y1 - y0)) << " ";
    }
    out << "\"/>\n";
  }
  for (const auto& n : g.nodes) {
    const auto c = reeb_kind_color(n.kind);
    out << "<circle cx=\"" << X(n.position[axis]) << "\" cy=\"" << Y(n.value) << "\" r=\"7\" fill=\"rgb("
        << int(c.r) << "," << int(c.g) << "," << int(c.b) << ")\" stroke=\"black\"><title>"
        << SMA::to_string(n.kind) << " f=" << std::setprecision(std::numeric_limits<double>::max_digits10)
        << n.value << std::setprecision(6) << "</title></circle>\n";
  }
  out << "</svg>\n";
}

} // namespace

int run_reeb(const Arguments& args)
{
  namespace po = boost::program_options;
  po::options_description options("options");
  std::string input, json_path, obj_path, svg_path, png_path, method;
  int count = 16;
  Field_request request;
  options.add_options()("input", po::value(&input)->required(), "mesh file (OFF, OBJ, PLY, STL)")
      ("levels", bounded_integer(&count, 1, max_levels, "levels")->default_value(16),
       "er: number of uniformly spaced levels, 1 to 10000")
      ("graph", po::value(&method)->default_value("er"),
       "er: extended Reeb graph by slicing (Section 3.2.1); pl: exact from the vertex order")
      ("json", po::value(&json_path), "write the graph as JSON to this file (default: stdout)")
      ("out,o", po::value(&obj_path), "write the graph as OBJ polylines (+ .mtl colours per kind)")
      ("svg", po::value(&svg_path), "write an SVG drawing of the graph (f upwards)")
      ("png", po::value(&png_path), "write a picture of the mesh, its contours and the graph");
  if (!parse_field_command("reeb", "FILE --field KIND [--levels N] [--json graph.json] [--out graph.obj]"
                                   " [--svg graph.svg] [--png picture.png]\n\nThe Reeb graph of a "
                                   "scalar field on the mesh.",
                           args, options, "field", request))
    return success;
  if (method != "er" && method != "pl")
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--graph '" + method + "' is neither er nor pl");
  check_outputs({{"--json", json_path, ""},
                 {"--out", obj_path, "obj"},
                 {"the material library of --out", obj_path.empty() ? "" : mtl_path(obj_path), ""},
                 {"--svg", svg_path, "svg"},
                 {"--png", png_path, "png"}},
                {input});
  Mesh mesh;
  std::string note;
  auto f = store_field(mesh, read_mesh_and_field(input, request, mesh, note));
  const auto topology = SMA::topology_summary(mesh);
  Graph graph;
  nlohmann::json report;
  std::vector<SMA::IO::Highlighted_polyline> curves;
  if (method == "pl") {
    graph = SMA::pl_reeb_graph(mesh, f);
    report = graph_json(graph);
  } else {
    SMA::Extended_reeb_options er_options;
    er_options.level_count = count;
    const auto er = SMA::extended_reeb_graph(mesh, f, er_options, CGAL::parameters::callback(progress_bar("reeb")));
    graph = er.graph;
    report = graph_json(graph);
    report["levels"] = er.levels;
    report["regions"] = er.regions.size();
    report["contours"] = er.contours.size();
    report["refinement_rounds"] = er.refinement_rounds;
    report["regions_with_genus"] = er.regions_with_genus;
    curves = contour_polylines(mesh, er.contours);
  }
  report["file"] = input;
  report["field"] = request.kind;
  report["method"] = method;
  report["note"] = note;
  report["genus"] = topology.genus;
  report["boundaries"] = topology.boundaries.size();
  Output_files files; // committed together: a failure leaves none of them
  if (!obj_path.empty())
    write_obj(files, obj_path, graph);
  if (!svg_path.empty())
    write_svg(files.add(svg_path), graph);
  if (!png_path.empty()) {
    SMA::IO::Render_options<Mesh> ro;
    double lo = 1e300, hi = -1e300;
    for (auto v : mesh.vertices()) {
      lo = std::min(lo, f[v]);
      hi = std::max(hi, f[v]);
    }
    ro.vertex_color = [&](Mesh::Vertex_index v) { return SMA::IO::scalar_color(f[v], lo, hi); };
    const auto picture = reeb_picture(mesh, ro, curves, graph);
    const auto png = SMA::IO::encode_png(picture);
    files.add_bytes(png_path, png);
  }
  if (!json_path.empty())
    files.add_json(json_path, report);
  files.commit();
  if (json_path.empty())
    print_json(report);
  else {
    print_json({{"cycles", graph.cycle_count()}, {"nodes", graph.nodes.size()}, {"arcs", graph.arcs.size()},
                {"json", json_path}});
  }
  return success;
}

} // namespace sma
