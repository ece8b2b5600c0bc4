// sma plumber FILE (--radii R1,... | --auto N): Plumber's segmentation into tubes, caps and bodies
// (thesis Sections 2.7–2.8) and its shape graph (Section 2.8, "Shape graph"; Section 4.7.2), as a
// PLY coloured by kind with each face's segment id, a JSON report, a GraphViz graph and a picture.

#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "option_values.h"
#include "output_files.h"
#include "radii_options.h"
#include "progress_bar.h"

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>
#include <CGAL/Surface_mesh_analysis/plumber.h>
#include <CGAL/Surface_mesh_analysis/shape_graph.h>

#include <CGAL/IO/Color.h>
#include <CGAL/tags.h>

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace sma {
namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
namespace po = boost::program_options;
using nlohmann::json;

const char* const plumber_usage =
    "FILE (--radii R1,R2,... | --auto N | --fractions F1,...) [--strict] [--epsilon E] [--out segments.ply] "
    "[--json graph.json] [--dot graph.dot] [--png picture.png]\n\n"
    "Segments a closed surface into tubes, caps and bodies by rolling spheres of the given radii "
    "(Plumber, thesis Sections 2.7-2.8) and builds the shape graph of the segments. At least one "
    "output is needed; a summary is printed as JSON.";

struct Plumber_request
{
  std::string input, epsilon = "0", out, json_path, dot, png;
  Radii_request radii;
  int width = 800, height = 600;
  bool strict = false;
};

// ASCII PLY: each face's colour by the kind of its segment and its segment id ("segment").
void write_segments_ply(std::ostream& out, Mesh& mesh, const SMA::Plumber_result<Kernel>& result)
{
  auto color = mesh.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
  auto segment = mesh.add_property_map<Mesh::Face_index, std::int32_t>("f:segment").first;
  for (auto f : mesh.faces()) {
    const std::size_t s = result.face_segment[std::size_t(f)];
    const auto c = SMA::shape_graph_segment_color(result.segments[s].kind, s);
    color[f] = CGAL::IO::Color(c.r, c.g, c.b);
    segment[f] = std::int32_t(s);
  }
  write_ascii_ply(out, mesh);
  mesh.remove_property_map(color);
  mesh.remove_property_map(segment);
}

json segments_json(const SMA::Plumber_result<Kernel>& result)
{
  json segments = json::array();
  for (const auto& s : result.segments) {
    json skeleton = json::array();
    for (std::size_t i = 0; i < s.skeleton.size(); ++i)
      skeleton.push_back({s.skeleton[i].x(), s.skeleton[i].y(), s.skeleton[i].z(),
                          i < s.skeleton_radius.size() ? s.skeleton_radius[i] : 0.0});
    json entry = {{"kind", SMA::to_string(s.kind)}, {"faces", s.faces.size()}, {"skeleton", skeleton}};
    const auto npos = SMA::Plumber_segment<Kernel>::npos;
    entry["scale"] = s.scale == npos ? json(nullptr) : json(s.scale);
    entry["radius"] = s.radius;
    entry["tube"] = s.tube == npos ? json(nullptr) : json(s.tube);
    segments.push_back(entry);
  }
  return segments;
}

json graph_json(const SMA::Shape_graph<Kernel>& graph)
{
  std::ostringstream text;
  SMA::write_shape_graph_json(text, graph);
  return json::parse(text.str());
}

} // namespace

int run_plumber(const Arguments& args)
{
  po::options_description options("options");
  Plumber_request r;
  options.add_options()("input", po::value(&r.input)->required(), "mesh file (OFF, OBJ, PLY, STL), closed")(
      "strict", po::bool_switch(&r.strict), "strict mode: compare each loop with the first loops of its tube")(
      "epsilon", po::value(&r.epsilon), "radius offset of the limb test (R - E, R, R + E): >= 0, below the smallest radius and gap (default 0: automatic)")(
      "out,o", po::value(&r.out), "PLY file: faces coloured by kind, property 'segment' = segment id")(
      "json", po::value(&r.json_path), "JSON file: radii, segments with skeletons, shape graph")(
      "dot", po::value(&r.dot), "GraphViz file of the shape graph")(
      "png", po::value(&r.png), "picture of the segments, skeletons and graph")(
      "width", bounded_integer(&r.width, 16, 4096, "width")->default_value(r.width), "picture width, 16 to 4096")(
      "height", bounded_integer(&r.height, 16, 4096, "height")->default_value(r.height), "picture height, 16 to 4096");
  add_radii_options(options, r.radii);
  po::positional_options_description positional;
  positional.add("input", 1);
  po::variables_map values;
  if (!parse_arguments("plumber", plumber_usage, args, options, positional, values))
    return success;
  if (r.out.empty() && r.json_path.empty() && r.dot.empty() && r.png.empty())
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "give at least one of --out, --json, --dot, --png");
  check_outputs({{"--out", r.out, "ply"}, {"--json", r.json_path, "json"}, {"--dot", r.dot, "dot"},
                 {"--png", r.png, "png"}},
                {r.input});
  SMA::Plumber_options plumber_options;
  plumber_options.strict = r.strict;
  plumber_options.epsilon = parse_number(r.epsilon, "epsilon"); // its range: plumber_segmentation()

  Mesh mesh;
  read_input_mesh(r.input, mesh);
  const std::vector<double> radii = radii_of(mesh, r.radii);
  const auto result = SMA::plumber_segmentation<CGAL::Parallel_if_available_tag>(
      mesh, radii, plumber_options, CGAL::parameters::callback(progress_bar("plumber")));
  const auto graph = SMA::shape_graph(mesh, result);

  Output_files files;
  if (!r.out.empty())
    write_segments_ply(files.add(r.out), mesh, result);
  if (!r.json_path.empty()) {
    const json report = {{"file", r.input},       {"radii", result.radii},
                         {"strict", r.strict},    {"epsilon", plumber_options.epsilon},
                         {"segments", segments_json(result)}, {"shape_graph", graph_json(graph)}};
    files.add(r.json_path) << report.dump(1) << "\n";
  }
  if (!r.dot.empty())
    SMA::write_shape_graph_dot(files.add(r.dot), graph);
  if (!r.png.empty()) {
    SMA::IO::Render_options<Mesh> render;
    render.width = r.width;
    render.height = r.height;
    render.legend = SMA::shape_graph_legend(graph);
    const auto bytes = SMA::IO::encode_png(SMA::render_shape_graph(mesh, result, graph, render));
    files.add_bytes(r.png, bytes);
  }
  files.commit();
  print_json({{"file", r.input},
              {"radii", result.radii},
              {"segments", result.segments.size()},
              {"tubes", graph.count(SMA::Plumber_segment_kind::tube)},
              {"caps", graph.count(SMA::Plumber_segment_kind::cap)},
              {"bodies", graph.count(SMA::Plumber_segment_kind::body)},
              {"arcs", graph.arcs.size()},
              {"t_junctions", graph.count(SMA::Shape_graph_junction::t_junction)},
              {"h_junctions", graph.count(SMA::Shape_graph_junction::h_junction)},
              {"cycles", graph.cycle_count()},
              {"out", r.out},
              {"json", r.json_path},
              {"dot", r.dot},
              {"png", r.png}});
  return success;
}

} // namespace sma
