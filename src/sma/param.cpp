// sma param IN OUT.obj: convex-combination parameterization of any orientable surface: a disk
// directly, a genus-0 patch with several boundaries cut open by link paths (Section 4.7), any
// other surface (closed, any genus, several components) cut open along a cut graph and packed
// (Sections 4.8-4.9); OBJ with per-corner texture coordinates, SVG layout, JSON statistics.

#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "option_values.h"
#include "output_files.h"
#include "parameterization_output.h"
#include "progress_bar.h"

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/svg_layout.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/convex_combination_parameterization.h>
#include <CGAL/Surface_mesh_analysis/distortion.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/patch_parameterization.h>
#include <CGAL/Surface_mesh_analysis/polygonal_schema.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace sma {
namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
using nlohmann::json;
using Point_2 = Kernel::Point_2;

/// The library's advice names C++ API (`api_hint()`); the CLI gives the matching options.
std::string cli_advice(const std::string& api_hint)
{
  std::string advice;
  auto add = [&](const std::string& a) { advice += (advice.empty() ? "" : " or ") + a; };
  if (api_hint.find("Link_method::dijkstra") != std::string::npos)
    add("--link dijkstra");
  if (api_hint.find("Border_shape::circle") != std::string::npos ||
      api_hint.find("use circle") != std::string::npos)
    add("--border circle");
  if (api_hint.find("positive weights") != std::string::npos)
    add("--weights mean-value");
  if (api_hint.find("parameterize_surface") != std::string::npos)
    add("--cut loops");
  if (api_hint.find("source_vertex") != std::string::npos)
    add("--source");
  return advice;
}

/// Runs a library call, turning its C++ advice into advice on sma's options.
template <class F>
auto with_cli_advice(F f) -> decltype(f())
{
  try {
    return f();
  } catch (const SMA::Invalid_input& e) {
    const std::string advice = cli_advice(e.api_hint());
    if (advice.empty())
      throw;
    throw SMA::Invalid_input(e.kind(), e.reason() + ": use " + advice);
  }
}

/// Per-face normalised L2 stretch (the colour of the SVG faces).
template <class UvMap>
std::vector<double> face_stretch(const Mesh& mesh, UvMap uv, const SMA::Distortion_summary& s)
{
  std::vector<double> values;
  const double scale = s.area_3d > 0 ? std::sqrt(std::abs(s.area_uv) / s.area_3d) : 1;
  for (auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    const auto d = SMA::face_distortion(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                                        mesh.point(mesh.target(mesh.next(h))),
                                        get(uv, mesh.source(h)), get(uv, mesh.target(h)),
                                        get(uv, mesh.target(mesh.next(h))));
    values.push_back(d.stretch_L2 * scale);
  }
  return values;
}

/// OBJ: positions and texture coordinates with the stream's 17 digits (bit for bit).
void write_obj(std::ostream& out, const Mesh& positions, const Mesh& faces_mesh,
               const std::vector<Point_2>& uv, const std::vector<Mesh::Vertex_index>& position_of)
{
  out << "# sma param: positions of the refined mesh, one texture coordinate per vertex of the "
         "cut surface\n";
  for (auto v : positions.vertices())
    out << "v " << positions.point(v) << "\n";
  for (const auto& p : uv)
    out << "vt " << p.x() << " " << p.y() << "\n";
  for (auto f : faces_mesh.faces()) {
    out << "f";
    for (auto v : CGAL::vertices_around_face(faces_mesh.halfedge(f), faces_mesh))
      out << " " << std::size_t(position_of[std::size_t(v)]) + 1 << "/" << std::size_t(v) + 1;
    out << "\n";
  }
}

/// The cut in the layout, one colour per side of the polygonal schema: the two copies of a side
/// (glued to each other) share a colour, so the picture shows which sides the seams identify.
struct Cut_sides
{
  std::vector<SMA::IO::Svg_segment> segments;
  std::vector<std::string> colors;
};

/// A colour per schema label, hues spread by the golden angle.
std::string side_color(std::size_t label)
{
  const double hue = std::fmod(0.07 + 0.618033988749895 * double(label), 1.0) * 6;
  const int sector = int(hue);
  const double f = hue - sector, v = 0.85, p = v * 0.2, q = v * (1 - 0.8 * f), t = v * (1 - 0.8 * (1 - f));
  const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", int(255 * rgb[sector % 6][0]), int(255 * rgb[sector % 6][1]),
                int(255 * rgb[sector % 6][2]));
  return text;
}

/// Each boundary cycle of `disk` (one per chart) as a polygonal schema: an edge whose 3D edge of
/// `positions` is a seam is glued to the other copy of that edge.
Cut_sides seam_sides(const Mesh& positions, const Mesh& disk, const std::vector<Point_2>& uv,
                     const std::vector<Mesh::Vertex_index>& position_of, const std::vector<char>& seam)
{
  Cut_sides cut;
  std::size_t labels = 0;
  for (const auto& boundary : SMA::topology_summary(disk).boundaries) {
    const auto& cycle = boundary.halfedges;
    std::vector<std::size_t> twin(cycle.size(), SMA::Polygonal_schema::npos);
    std::map<std::size_t, std::size_t> first_copy; // seam edge of `positions` -> cycle position
    for (std::size_t i = 0; i < cycle.size(); ++i) {
      const auto hr = positions.halfedge(position_of[std::size_t(disk.source(cycle[i]))],
                                         position_of[std::size_t(disk.target(cycle[i]))]);
      if (hr == Mesh::null_halfedge() || !seam[std::size_t(positions.edge(hr))])
        continue;
      const auto [copy, first] = first_copy.emplace(std::size_t(positions.edge(hr)), i);
      if (!first) {
        twin[i] = copy->second;
        twin[copy->second] = i;
      }
    }
    const auto schema = SMA::polygonal_schema(twin);
    for (const auto& side : schema.sides) {
      if (side.border)
        continue;
      for (std::size_t k = 0; k < side.edge_count; ++k) {
        const auto h = cycle[(side.first_edge + k) % cycle.size()];
        const auto& a = uv[std::size_t(disk.source(h))];
        const auto& b = uv[std::size_t(disk.target(h))];
        cut.segments.push_back({{{a.x(), a.y()}, {b.x(), b.y()}}});
        cut.colors.push_back(side_color(labels + side.label));
      }
    }
    labels += schema.sides.size();
  }
  return cut;
}

/// The charts of a global parameterization: topology, cut, certification, distortion.
json charts_json(const SMA::Surface_parameterization<Kernel>& r)
{
  json charts = json::array();
  for (std::size_t k = 0; k < r.charts.size(); ++k) {
    const auto& c = r.charts[k];
    const auto& component = r.cut.components[k];
    charts.push_back({{"genus", component.genus},
                      {"meridians", component.meridians},
                      {"fallback_reason", component.fallback_reason},
                      {"boundaries", component.boundaries},
                      {"cut", SMA::to_string(component.method)},
                      {"cut_length", component.length},
                      {"shortened_branches", component.shortened_branches},
                      {"stretch_branches", component.stretch_branches},
                      {"dijkstra_fallback_links", component.dijkstra_fallback_links},
                      {"faces", c.faces},
                      {"border_vertices", c.border_vertices},
                      {"solver", c.solver},
                      {"schema_polygon", c.schema_polygon},
                      {"bijective", c.bijective},
                      {"uv_box", c.uv_box},
                      {"schema", c.schema.word()},
                      {"schema_sides", c.schema.sides.size()},
                      {"canonical_schema_sides", c.canonical_sides},
                      {"normalized_stretch_L2", c.distortion.normalized_stretch_L2}});
  }
  return charts;
}

/// The mesh textured with a checkerboard through its corner UVs, the cut drawn over it.
SMA::IO::Image checkerboard_picture(const SMA::Surface_parameterization<Kernel>& r)
{
  SMA::IO::Render_options<Mesh> options;
  options.width = 800;
  options.height = 600;
  options.surface_texture = SMA::IO::checkerboard_texture(r.cut.mesh, CGAL::make_property_map(r.corner_uv), 24);
  options.polylines = cut_curve_polylines(r.cut.curves);
  return SMA::IO::render_mesh(r.cut.mesh, options);
}

/// The options of `sma param`.
struct Param_request
{
  std::string input, output, weights = "shape-preserving", border = "automatic", spacing = "arc-length", svg, json_path,
      png, link = "bifurcations", solver = "automatic", cut_method, meridian = "middle";
  double power = 1, alpha = 1, beta = 1, lambda = 1;
  long source = -1;
  long stretch_branches = 8;
  // The field of --cut reeb: the options of `sma cut`, but its geodesic source is --field-source
  // (--source is the source vertex of --link source here).
  Field_request field;
  bool field_given = false;
  bool shorten = false;
};

const char* const param_usage =
    "IN OUT.obj [options]\n\nParameterizes an orientable mesh: a disk "
    "onto a convex border; a genus-0 patch with several boundaries is "
    "first cut\ninto a disk by link paths (thesis Section 4.7); any "
    "other surface (closed, of any genus, with any\nnumber of "
    "boundaries and components) is cut along a cut graph into one disk "
    "per component,\nand the charts are packed into the unit square "
    "(Sections 4.8-4.9). Prints the statistics as JSON.\n\nEvery map is "
    "certified with exact predicates; a map that is not a bijection "
    "(possible with harmonic\nor conformal weights) writes no file and "
    "exits with status 2. A straight link that cannot be\ninserted "
    "is replaced by a shortest path on the surface, with a note on "
    "stderr and its\nreason in the JSON (\"fallback_reason\").";

void add_param_options(boost::program_options::options_description& options, Param_request& r)
{
  namespace po = boost::program_options;
  options.add_options()("input", po::value(&r.input)->required(), "mesh file (OFF, OBJ, PLY, STL)")(
      "output", po::value(&r.output)->required(), "OBJ file with texture coordinates")(
      "weights", po::value(&r.weights),
      "uniform | inverse-distance | shape-preserving | mean-value | harmonic | conformal "
      "(default shape-preserving)")(
      "border", po::value(&r.border),
      "circle | square | schema | automatic: the convex domain; schema (surfaces cut along a cut "
      "graph): each chart's polygonal schema as a convex polygon, sides in proportion to their 3D "
      "lengths, circle if it cannot be certified; automatic (default): schema for charts of "
      "genus 0 and 1, circle for the others and for disks and patches")(
      "spacing", po::value(&r.spacing), "arc-length | uniform (default arc-length)")(
      "power", po::value(&r.power), "q of the inverse-distance weights (default 1)")(
      "alpha", po::value(&r.alpha), "alpha of the conformal weights (Dirichlet, default 1)")(
      "beta", po::value(&r.beta), "beta of the conformal weights (area energy, default 1)")(
      "link", po::value(&r.link),
      "several boundaries: bifurcations | no-bifurcations | source | dijkstra | straight (default "
      "bifurcations: straight segments of the domain that may start on earlier links; straight "
      "is the same); with --cut reeb, how the boundaries left by the meridians are joined: "
      "bifurcations (a shortest-path tree), no-bifurcations, source (shortest paths one at a "
      "time), dijkstra or straight (one at a time on the map of each step, as for a patch)")("source", po::value(&r.source), "source vertex index of --link source")(
      "lambda", po::value(&r.lambda), "lambda of --link dijkstra, in [0, 1]: weight of the length against the stretch (default "
      "1: length only)")(
      "solver", po::value(&r.solver),
      "automatic | direct | iterative: sparse factorisation or multigrid-preconditioned "
      "CG/BiCGSTAB (default automatic: iterative for large meshes)")(
      "cut", po::value(&r.cut_method),
      "loops | reeb: how a surface that is not a genus-0 patch is cut into disks: greedy shortest "
      "loops, or meridians of the Reeb graph of the harmonic field then links (Section 4.9.1); "
      "default loops. A genus-0 patch is cut by --link unless --cut is given")(
      "meridian", po::value(&r.meridian), "--cut reeb: shortest | middle meridian of each arc (default middle)")(
      "field", po::value(&r.field.kind),
      "--cut reeb: the field whose Reeb graph places the meridians: harmonic | height | pca-height | "
      "barycenter | geodesic | integral-geodesic | rings (default harmonic, between two far-apart "
      "vertices of each component)")(
      "direction", po::value(&r.field.direction), "--field height: direction x,y,z (default 0,0,1)")(
      "weighted", po::bool_switch(&r.field.weighted), "--field pca-height: weight the normals by face area")(
      "field-source", po::value(&r.field.source), "--field geodesic, rings: index of the source vertex (default 0)")(
      "method", po::value(&r.field.method), "--field geodesic: heat | exact (default heat)")(
      "samples", bounded_integer(&r.field.samples, 1, 4096, "samples"),
      "--field integral-geodesic: number of base samples, 1 to 4096 (default 32)")(
      "stretch-branches", bounded_integer(&r.stretch_branches, 0L, 64L, "stretch-branches"),
      "--cut reeb: at most N branches added to the cut, each kept only if it lowers the L2 "
      "stretch of the map, 0 to 64 (default 8)")(
      "shorten", po::bool_switch(&r.shorten),
      "surfaces cut along a cut graph: shorten the cut first, each branch replaced by a shorter "
      "path on the mesh's edges while the cut still opens the surface into one disk")(
      "svg", po::value(&r.svg), "write the UV layout, faces coloured by L2 stretch, cut in red")(
      "json", po::value(&r.json_path), "write the distortion statistics and the time taken (\"seconds\") as JSON")(
      "png", po::value(&r.png),
      "surfaces cut along a cut graph: write a picture of the mesh textured with a checkerboard "
      "through its UVs, the cut drawn");
}

/// The domain of the charts of a cut surface (--border).
SMA::Chart_domain param_chart_domain(const Param_request& r)
{
  return parse_choice<SMA::Chart_domain>(
      "border", r.border,
      {{"circle", SMA::Chart_domain::border_shape}, {"square", SMA::Chart_domain::border_shape},
       {"schema", SMA::Chart_domain::schema_polygon}, {"automatic", SMA::Chart_domain::automatic}});
}

/// The map options of --weights, --border, --spacing, --power, --alpha, --beta and --solver.
SMA::Convex_combination_options param_map_options(const Param_request& r)
{
  SMA::Convex_combination_options map;
  map.weights = parse_weights(r.weights);
  param_chart_domain(r); // checks --border
  map.border = r.border == "square" ? SMA::Border_shape::square : SMA::Border_shape::circle;
  map.spacing = parse_choice<SMA::Border_spacing>(
      "spacing", r.spacing,
      {{"arc-length", SMA::Border_spacing::arc_length}, {"uniform", SMA::Border_spacing::uniform}});
  map.inverse_distance_power = r.power;
  map.conformal_alpha = r.alpha;
  map.conformal_beta = r.beta;
  map.solver = parse_choice<SMA::Linear_solver>("solver", r.solver,
                                                {{"automatic", SMA::Linear_solver::automatic},
                                                 {"direct", SMA::Linear_solver::direct},
                                                 {"iterative", SMA::Linear_solver::iterative}});
  return map;
}

/// The choices of --link.
enum class Param_link { bifurcations, no_bifurcations, source, dijkstra, straight };

Param_link param_link_choice(const std::string& link)
{
  return parse_choice<Param_link>("link", link,
                                  {{"bifurcations", Param_link::bifurcations},
                                   {"no-bifurcations", Param_link::no_bifurcations},
                                   {"source", Param_link::source},
                                   {"dijkstra", Param_link::dijkstra},
                                   {"straight", Param_link::straight}});
}

/// What each kind of surface hands to the outputs: the positions, the disk(s) and their UVs, the
/// cut in the layout, the certification and the --png picture.
struct Param_layout
{
  Mesh positions, disk;
  std::vector<Point_2> uv;
  std::vector<Mesh::Vertex_index> position_of;
  Cut_sides cut;
  bool bijective = false;
  SMA::IO::Image picture;
};

/// The cut of `layout` in its layout, the seam being the edges `seam_edges` of its positions.
template <class EdgeRange>
Cut_sides param_cut_sides(const Param_layout& layout, const EdgeRange& seam_edges)
{
  std::vector<char> seam(layout.positions.number_of_edges(), 0);
  for (auto e : seam_edges)
    seam[std::size_t(e)] = 1;
  return seam_sides(layout.positions, layout.disk, layout.uv, layout.position_of, seam);
}

/// The global parameterization options of --cut, --meridian, --stretch-branches, --field and
/// --link; the field, when given, is computed here.
SMA::Global_parameterization_options param_global_options(const Mesh& mesh, const Param_request& r,
                                                          const SMA::Convex_combination_options& map,
                                                          Param_link link, json& report)
{
  SMA::Global_parameterization_options global;
  global.map = map;
  global.domain = param_chart_domain(r);
  global.cut.method = parse_choice<SMA::Cut_method>("cut", r.cut_method.empty() ? "loops" : r.cut_method,
                                                    {{"loops", SMA::Cut_method::shortest_loops},
                                                     {"reeb", SMA::Cut_method::reeb_meridians}});
  global.cut.shortest_meridian = parse_choice<bool>("meridian", r.meridian, {{"shortest", true}, {"middle", false}});
  global.stretch_branches = std::size_t(r.stretch_branches);
  global.cut.shorten = r.shorten;
  if (r.field_given) {
    std::string note;
    // The field's own check would name --source, which is another option here.
    if ((r.field.kind == "geodesic" || r.field.kind == "rings") &&
        (r.field.source < 0 || r.field.source >= long(mesh.number_of_vertices())))
      throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                               "--field-source " + std::to_string(r.field.source) + " is not a vertex index (0 to " +
                                   std::to_string(long(mesh.number_of_vertices()) - 1) + ")");
    // The default harmonic field is chosen per component by the library.
    if (r.field.kind != "harmonic")
      global.cut.field = compute_field(mesh, r.field, note);
    report["field"] = r.field.kind;
    if (!note.empty())
      report["field_note"] = note;
  }
  const bool step_links = link == Param_link::dijkstra || link == Param_link::straight;
  if (step_links && global.cut.method == SMA::Cut_method::shortest_loops)
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--link " + r.link + " joins the boundaries left by the meridians of --cut reeb; "
                             "--cut loops (the default) joins them by its own tree");
  global.cut.link = link == Param_link::no_bifurcations ? SMA::Boundary_link::no_bifurcations
                    : link == Param_link::source        ? SMA::Boundary_link::source_point
                    : step_links                        ? SMA::Boundary_link::patch_links
                                                        : SMA::Boundary_link::tree;
  global.cut.patch_links.map = map;
  global.cut.patch_links.method = link == Param_link::dijkstra ? SMA::Link_method::dijkstra
                                                               : SMA::Link_method::straight_segment;
  global.cut.patch_links.dijkstra_lambda = r.lambda;
  return global;
}

/// Any surface but a genus-0 patch: cut along a cut graph into one disk per component, packed.
Param_layout param_surface(const Mesh& mesh, const Param_request& r, const SMA::Convex_combination_options& map,
                           Param_link link, json& report)
{
  const auto global = param_global_options(mesh, r, map, link, report);
  const auto result = with_cli_advice([&] { // the bar follows the solve of each chart in turn
    return SMA::parameterize_surface(mesh, global, CGAL::parameters::callback(sma::progress_bar("param")));
  });
  Param_layout layout;
  layout.bijective = result.bijective;
  layout.positions = result.cut.mesh;
  layout.disk = result.disks;
  layout.uv = result.disk_uv;
  for (std::size_t i : result.disk_to_mesh)
    layout.position_of.push_back(Mesh::Vertex_index(Mesh::size_type(i)));
  layout.cut = param_cut_sides(layout, result.cut.cut_edges);
  report["cut"] = SMA::to_string(global.cut.method);
  report["cut_length"] = result.cut.length;
  report["charts"] = charts_json(result);
  if (!r.png.empty())
    layout.picture = checkerboard_picture(result);
  return layout;
}

/// A disk: mapped directly onto the convex border.
Param_layout param_disk(Mesh& mesh, const SMA::Convex_combination_options& map, json& report)
{
  auto uv_map = mesh.add_property_map<Mesh::Vertex_index, Point_2>("v:uv").first;
  const auto result = with_cli_advice([&] {
    return SMA::parameterize_disk(mesh, uv_map, map, CGAL::parameters::callback(sma::progress_bar("param")));
  });
  Param_layout layout;
  layout.bijective = result.certification.bijective;
  report["solver"] = result.solver;
  report["solver_iterations"] = result.solver_iterations;
  report["negative_weights"] = result.negative_weights;
  report["shape_preserving_fallback_vertices"] = result.fallback_vertices;
  layout.positions = mesh;
  layout.disk = mesh;
  for (auto v : mesh.vertices()) {
    layout.uv.push_back(get(uv_map, v));
    layout.position_of.push_back(v);
  }
  return layout;
}

/// The steps of a patch cut open by link paths, for the JSON report.
json param_steps_json(const SMA::Patch_parameterization<Kernel>& result)
{
  json steps = json::array();
  for (const auto& s : result.steps)
    steps.push_back({{"boundaries", s.boundaries},
                     {"normalized_stretch_L2", s.normalized_stretch_L2},
                     {"bijective", s.bijective},
                     {"non_convex_inner_boundaries", s.non_convex_inner_boundaries},
                     {"link_length", s.link_length},
                     {"link_method", s.boundaries > 1 ? (s.method == SMA::Link_method::dijkstra ? "dijkstra" : "straight")
                                                      : ""},
                     {"fallback_reason", s.fallback_reason}});
  return steps;
}

/// A genus-0 patch with several boundaries: cut open into a disk by link paths (--link).
Param_layout param_patch(const Mesh& mesh, const Param_request& r, const SMA::Convex_combination_options& map,
                         Param_link link, json& report)
{
  SMA::Patch_options patch;
  patch.map = map;
  patch.mode = link == Param_link::no_bifurcations ? SMA::Link_mode::no_bifurcations
               : link == Param_link::source        ? SMA::Link_mode::source_point
                                                   : SMA::Link_mode::bifurcations;
  patch.method = link == Param_link::dijkstra ? SMA::Link_method::dijkstra : SMA::Link_method::straight_segment;
  patch.dijkstra_lambda = r.lambda;
  if (r.source < -1 || r.source >= long(mesh.number_of_vertices()))
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--source " + std::to_string(r.source) + " is not a vertex index (0 to " +
                                 std::to_string(mesh.number_of_vertices() - 1) + ")");
  const auto bar = CGAL::parameters::callback(sma::progress_bar("param"));
  const auto result = with_cli_advice([&] {
    return r.source >= 0 ? SMA::parameterize_patch(mesh, patch, SMA::named_parameters::source_vertex(
                                                                    Mesh::Vertex_index(Mesh::size_type(r.source)), bar))
                         : SMA::parameterize_patch(mesh, patch, bar);
  });
  Param_layout layout;
  layout.bijective = result.bijective;
  layout.positions = result.refined;
  layout.disk = result.disk;
  layout.uv = result.uv;
  layout.position_of = result.disk_to_refined;
  layout.cut = param_cut_sides(layout, result.seam_edges);
  // A straight link that could not be inserted was replaced by a Dijkstra path: say so.
  for (std::size_t i = 0; i < result.steps.size(); ++i)
    if (!result.steps[i].fallback_reason.empty())
      std::cerr << "sma param: note: link " << i + 1 << " is a shortest path on the surface, not a "
                << "straight segment: " << result.steps[i].fallback_reason << "\n";
  report["link"] = r.link;
  report["cut_length"] = result.cut_length;
  report["links"] = result.links.size();
  report["inserted_vertices"] = result.inserted_vertices;
  report["fallback_links"] = result.fallback_links;
  report["split_chords"] = result.split_chords;
  report["steps"] = param_steps_json(result);
  return layout;
}

/// A folded map is no parameterization: no file, exit status 2, with the options that help.
void check_param_bijective(const Param_layout& layout, const SMA::Distortion_summary& distortion,
                           const SMA::Convex_combination_options& map)
{
  if (layout.bijective)
    return;
  throw SMA::Invalid_input(
      SMA::Error_kind::bad_parameter,
      "the " + std::string(SMA::to_string(map.weights)) + " map is not a bijection (" +
          std::to_string(distortion.flipped_faces) + " flipped and " + std::to_string(distortion.degenerate_uv_faces) +
          " degenerate faces of " + std::to_string(distortion.faces) + "); no file written" +
          (map.weights == SMA::Weight_type::harmonic || map.weights == SMA::Weight_type::conformal
               ? ": use positive weights (--weights mean-value or shape-preserving)"
           : map.border != SMA::Border_shape::circle ? ": use --border circle"
                                                     : ""));
}

/// The OBJ and the --svg, --json and --png files, committed together: a failure leaves none.
void write_param_outputs(const Param_request& r, const Param_layout& layout, const SMA::Distortion_summary& distortion,
                         SMA::Weight_type weights, const json& report)
{
  Output_files files;
  write_obj(files.add(r.output), layout.positions, layout.disk, layout.uv, layout.position_of);
  if (!r.svg.empty()) {
    auto uv_pm = CGAL::make_property_map(layout.uv);
    SMA::IO::Svg_layout_options svg_options;
    svg_options.draw_edges = layout.disk.number_of_faces() < 50000;
    svg_options.title = std::string(SMA::to_string(weights)) + ", faces coloured by L2 stretch" +
                        (layout.cut.segments.empty() ? "" : ", glued sides of the cut in one colour");
    svg_options.highlighted_colors = layout.cut.colors;
    svg_options.value_name = "normalised L2 stretch";
    svg_options.boundary_width = layout.cut.segments.empty() ? svg_options.boundary_width : 2.5;
    SMA::IO::write_svg_layout(files.add(r.svg), layout.disk, uv_pm, face_stretch(layout.disk, uv_pm, distortion),
                              layout.cut.segments, svg_options);
  }
  if (!r.json_path.empty())
    files.add_json(r.json_path, report);
  if (!r.png.empty()) {
    const auto bytes = SMA::IO::encode_png(layout.picture);
    files.add_bytes(r.png, bytes);
  }
  files.commit();
}

} // namespace

int run_param(const Arguments& args)
{
  namespace po = boost::program_options;
  po::options_description options("options");
  Param_request r;
  add_param_options(options, r);
  po::positional_options_description positional;
  positional.add("input", 1).add("output", 1);
  po::variables_map values;
  if (!parse_arguments("param", param_usage, args, options, positional, values))
    return success;
  r.field_given = values.count("field") > 0;
  if (r.field_given && r.cut_method != "reeb")
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--field places the meridians of --cut reeb; add --cut reeb");
  check_outputs({{"OUT", r.output, "obj"}, {"--svg", r.svg, "svg"}, {"--json", r.json_path}, {"--png", r.png, "png"}},
                {r.input});
  const SMA::Convex_combination_options map = param_map_options(r);
  const Param_link link = param_link_choice(r.link);
  check_unit_interval("lambda", r.lambda);

  Mesh mesh;
  read_input_mesh(r.input, mesh);
  const auto topology = SMA::topology_summary(mesh);
  const auto start = std::chrono::steady_clock::now();
  json report = {{"input", r.input},
                 {"output", r.output},
                 {"weights", SMA::to_string(map.weights)},
                 {"border", r.border},
                 {"genus", topology.genus},
                 {"boundaries", topology.boundaries.size()}};
  const bool patch = topology.genus == 0 && topology.components.size() == 1 && !topology.boundaries.empty() &&
                     r.cut_method.empty();
  if (patch && param_chart_domain(r) == SMA::Chart_domain::schema_polygon)
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--border schema maps the charts of a surface cut along a cut graph; add "
                             "--cut loops, or use --border circle or square");
  if (patch && !r.png.empty())
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--png: pictures are drawn for surfaces cut along a cut graph; add --cut loops");
  const Param_layout layout = !patch                          ? param_surface(mesh, r, map, link, report)
                              : topology.boundaries.size() == 1 ? param_disk(mesh, map, report)
                                                                : param_patch(mesh, r, map, link, report);
  const SMA::Distortion_summary distortion = SMA::distortion_summary(layout.disk, CGAL::make_property_map(layout.uv));
  check_param_bijective(layout, distortion, map);
  report["bijective"] = layout.bijective;
  report["vertices"] = layout.disk.number_of_vertices();
  report["faces"] = layout.disk.number_of_faces();
  report["distortion"] = distortion_json(distortion);
  report["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_param_outputs(r, layout, distortion, map.weights, report);
  print_json(report);
  return success;
}

} // namespace sma
