// sma bubbles FILE: morphological labels of Table 2.1 at several scales (thesis Sections 2.3–2.5)
// as a coloured PLY and a JSON report; sma query FILE "AND [...]": the matching vertices in red.

#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "option_values.h"
#include "output_files.h"
#include "progress_bar.h"
#include "radii_options.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>

#include <CGAL/IO/Color.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/tags.h>

#include <chrono>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace sma {
namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
namespace po = boost::program_options;
using nlohmann::json;

/// The radii and the arc-length measure of `sma bubbles` and `sma query`.
struct Bubble_request : Radii_request
{
  bool chord_angle = false;
};

void add_bubble_options(po::options_description& options, Bubble_request& r)
{
  add_radii_options(options, r);
  options.add_options()("chord-angle", po::bool_switch(&r.chord_angle),
                        "measure arcs by the thesis's R*theta (default: exact arcs)");
}

const char* const bubbles_usage =
    "FILE (--radii R1,R2,... | --auto N | --fractions F1,...) [--scale i] [--out labels.ply] "
    "[--json report.json]\n\nLabels every vertex at every radius by blowing bubbles (thesis "
    "Chapter 2, Table 2.1).";
const char* const query_usage =
    "FILE QUERY (--radii ... | --auto N | --fractions ...) [--out matched.ply]\n\n"
    "Vertices whose labels match QUERY (thesis Section 2.5, Table 2.1). A vector has one entry per "
    "radius, each '*' (no constraint), a label T P M D B L W J F S H or '.' (none), or labels in "
    "parentheses, any of which matches: \"AND [*,T,(M D)]\" needs every constrained radius to "
    "match, \"OR [T,*,M]\" one of them (so \"OR [T,*,*]\" equals \"AND [T,*,*]\"); a vector of '*' "
    "only matches every vertex. Vectors combine with AND and OR (AND first) and parentheses, e.g. "
    "\"(AND [T,*,M]) OR (AND [*,D,D])\"; case and blanks are free.";

struct Loaded_mesh
{
  Mesh mesh;
  std::vector<double> radii;
};

/// An output option, the variable its path is parsed into, and the extension of its format.
struct Output_option
{
  const char* option;
  const std::string* path;
  const char* extension;
};

// Parses the arguments of `command` (positional ones named by `positional_names`), refuses
// `outputs` that are the input, then reads the mesh `input` (set by the parsing) and its radii;
// nothing after --help.
std::optional<Loaded_mesh> load_mesh_and_radii(const std::string& command, const std::string& usage,
                                               const Arguments& args, po::options_description& options,
                                               const std::vector<const char*>& positional_names,
                                               const std::string& input, const Bubble_request& request,
                                               const std::vector<Output_option>& outputs)
{
  po::positional_options_description positional;
  for (const char* name : positional_names)
    positional.add(name, 1);
  po::variables_map values;
  if (!parse_arguments(command, usage, args, options, positional, values))
    return std::nullopt;
  for (const auto& output : outputs)
    check_outputs({{output.option, *output.path, output.extension}}, {input});
  Loaded_mesh loaded;
  read_input_mesh(input, loaded.mesh);
  loaded.radii = radii_of(loaded.mesh, request);
  return loaded;
}

SMA::Bubble_classification classify(const Mesh& mesh, const std::vector<double>& radii, const Bubble_request& r)
{
  SMA::Bubble_options options;
  options.arc_length = r.chord_angle ? SMA::Arc_length::chord_angle : SMA::Arc_length::exact_arc;
  return SMA::classify_vertices<CGAL::Parallel_if_available_tag>(mesh, radii, options,
                                                                 CGAL::parameters::callback(sma::progress_bar("bubbles")));
}

// ASCII PLY with the labels' colours (write_ascii_ply: doubles read back bit for bit).
void write_ply(std::ostream& out, Mesh& mesh, const std::vector<std::array<unsigned char, 3>>& colors)
{
  auto color = mesh.add_property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color").first;
  for (auto v : mesh.vertices())
    color[v] = CGAL::IO::Color(colors[std::size_t(v)][0], colors[std::size_t(v)][1], colors[std::size_t(v)][2]);
  write_ascii_ply(out, mesh);
  mesh.remove_property_map(color);
}

json legend()
{
  json l = json::array();
  for (int k = 0; k <= int(SMA::Bubble_label::none); ++k) {
    const auto label = static_cast<SMA::Bubble_label>(k);
    const auto c = SMA::label_color(label);
    l.push_back({{"letter", std::string(1, SMA::label_letter(label))},
                 {"name", SMA::label_name(label)},
                 {"color", {c[0], c[1], c[2]}}});
  }
  return l;
}

} // namespace

int run_bubbles(const Arguments& args)
{
  po::options_description options("options");
  std::string input, output, report;
  int scale = 0;
  Bubble_request request;
  options.add_options()("input", po::value(&input)->required(), "mesh file (OFF, OBJ, PLY, STL)")(
      "scale", bounded_integer(&scale, 0, max_scales - 1, "scale"), "index of the scale to colour (0-based, default 0)")(
      "out,o", po::value(&output), "PLY file to write, vertices coloured by the labels of Table 2.1")(
      "json", po::value(&report), "JSON report file (default: stdout)");
  add_bubble_options(options, request);
  auto loaded = load_mesh_and_radii("bubbles", bubbles_usage, args, options, {"input"}, input, request,
                                    {{"--out", &output, "ply"}, {"--json", &report, ""}});
  if (!loaded)
    return success;
  Mesh& mesh = loaded->mesh;
  const std::vector<double>& radii = loaded->radii;
  if (std::size_t(scale) >= radii.size())
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--scale " + std::to_string(scale) + " is out of range (" +
                                 std::to_string(radii.size()) + " radii)");
  const auto start = std::chrono::steady_clock::now();
  const auto c = classify(mesh, radii, request);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  json scales = json::array();
  for (std::size_t i = 0; i < radii.size(); ++i) {
    json counts = json::object();
    for (std::size_t v = 0; v < c.vertex_count; ++v)
      counts[std::string(1, SMA::label_letter(c.at(v, i).label))] =
          counts.value(std::string(1, SMA::label_letter(c.at(v, i).label)), 0) + 1;
    scales.push_back({{"radius", radii[i]}, {"labels", counts}});
  }
  Output_files files;
  if (!output.empty()) {
    std::vector<std::array<unsigned char, 3>> colors(mesh.number_of_vertices());
    for (auto v : mesh.vertices())
      colors[std::size_t(v)] = SMA::label_color(c.at(std::size_t(v), scale).label);
    write_ply(files.add(output), mesh, colors);
  }
  const json out = {{"file", input},
                    {"vertices", c.vertex_count},
                    {"radii", radii},
                    {"scale", scale},
                    {"scales", scales},
                    {"legend", legend()},
                    {"seconds", seconds},
                    {"faces_visited_per_center", double(c.faces_visited) / double(c.vertex_count)},
                    {"out", output}};
  if (!report.empty())
    files.add(report) << out.dump(2) << "\n";
  files.commit();
  if (report.empty())
    print_json(out);
  return success;
}

int run_query(const Arguments& args)
{
  po::options_description options("options");
  std::string input, text, output;
  Bubble_request request;
  options.add_options()("input", po::value(&input)->required(), "mesh file (OFF, OBJ, PLY, STL)")(
      "query", po::value(&text)->required(),
      "query, e.g. \"AND [*,T,(M D)]\" or \"(OR [T,*,*]) AND (AND [*,L,L])\" (one entry per radius)")(
      "out,o", po::value(&output), "PLY file to write, matching vertices in red");
  add_bubble_options(options, request);
  auto loaded = load_mesh_and_radii("query", query_usage, args, options, {"input", "query"}, input, request,
                                    {{"--out", &output, "ply"}});
  if (!loaded)
    return success;
  Mesh& mesh = loaded->mesh;
  const std::vector<double>& radii = loaded->radii;
  const auto query = SMA::parse_bubble_query(text, radii.size()); // before the long computation
  const auto c = classify(mesh, radii, request);
  const auto matched = SMA::query_vertices(mesh, query, c);
  if (!output.empty()) {
    std::vector<std::array<unsigned char, 3>> colors(mesh.number_of_vertices(), {200, 200, 200});
    for (Mesh::Vertex_index v : matched)
      colors[std::size_t(v)] = {230, 25, 25};
    Output_files files;
    write_ply(files.add(output), mesh, colors);
    files.commit();
  }
  print_json({{"file", input}, {"query", text}, {"radii", radii}, {"matched", matched.size()}, {"out", output}});
  return success;
}

} // namespace sma
