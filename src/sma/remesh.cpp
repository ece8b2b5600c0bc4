// sma remesh IN OUT --regular R | --adaptive EPS [--atlas] [--json F]: the surface resampled
// through its parameterization (thesis Section 5.2), regularly (1-to-4 subdivision r times) or
// adaptively (red-green refinement until the plane-distance error is at most EPS), seams and chart
// borders stitched; the charts are the components, or the patches of a segmentation (--atlas, and
// by default for a closed surface of genus 0).

#include "atlas_options.h"
#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "mesh_output.h"
#include "option_values.h"
#include "output_files.h"
#include "parameterization_output.h"

#include <CGAL/Surface_mesh_analysis/remeshing.h>

#include <CGAL/Polygon_mesh_processing/distance.h>

#include <chrono>
#include <cmath>
#include <string>

namespace sma {
namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
using nlohmann::json;

/// The symmetric Hausdorff distance between the remesh and the input, estimated by sampling
/// both (CGAL's approximate_symmetric_Hausdorff_distance, fixed seed: reproducible).
double hausdorff_estimate(const Mesh& a, const Mesh& b)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  const std::size_t samples = std::max<std::size_t>(20000, 4 * (a.number_of_faces() + b.number_of_faces()));
  return PMP::approximate_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
      a, b, CGAL::parameters::number_of_points_on_faces(samples).random_seed(1),
      CGAL::parameters::number_of_points_on_faces(samples).random_seed(2));
}

json histogram_json(const std::map<std::size_t, std::size_t>& histogram)
{
  json h = json::object();
  for (const auto& [valence, count] : histogram)
    h[std::to_string(valence)] = count;
  return h;
}

/// Every edge has two faces except along the input's boundaries (as many boundary cycles, none
/// opened along a seam or a chart border), and the genus and components are the input's.
bool remesh_is_watertight(const SMA::Mesh_quality& in, const SMA::Mesh_quality& out, const Mesh& input,
                          const Mesh& remesh)
{
  const auto a = SMA::topology_summary(input), b = SMA::topology_summary(remesh);
  return out.boundaries == in.boundaries && out.genus == in.genus && a.components.size() == b.components.size() &&
         a.euler_characteristic == b.euler_characteristic;
}

json quality_json(const SMA::Mesh_quality& q)
{
  return {{"vertices", q.vertices},
          {"faces", q.faces},
          {"boundaries", q.boundaries},
          {"border_edges", q.border_edges},
          {"genus", q.genus},
          {"min_angle_degrees", q.min_angle_degrees},
          {"interior_valences", histogram_json(q.interior_valences)},
          {"border_valences", histogram_json(q.border_valences)}};
}

/// The library's messages without the C++ function's name; a bad parameter named by its option.
[[noreturn]] void rethrow_for_cli(const SMA::Invalid_input& e, const std::string& option)
{
  std::string reason = e.reason();
  for (const std::string caller : {"regular_remesh: ", "adaptive_remesh: ", "parameterize_atlas: "})
    if (reason.compare(0, caller.size(), caller) == 0)
      reason = reason.substr(caller.size()); // the option names the context instead
  if (reason.find("budget") != std::string::npos)
    reason += " (raise it with --max-faces)";
  if (e.kind() != SMA::Error_kind::bad_parameter)
    throw SMA::Invalid_input(e.kind(), reason);
  throw SMA::Invalid_input(e.kind(), option + ": " + reason);
}

} // namespace

int run_remesh(const Arguments& args)
{
  namespace po = boost::program_options;
  std::string input, output, json_path, adaptive_text, weights = "shape-preserving";
  Atlas_request atlas_request; // as sma atlas: --method, --border, --link, --radii
  bool atlas = false;
  int regular = 0, max_depth = 10;
  long max_faces = 4000000;
  po::options_description options("options");
  options.add_options()("input", po::value(&input)->required(), "mesh file (OFF, OBJ, PLY, STL): an orientable "
                        "surface, any genus and boundaries")(
      "output", po::value(&output)->required(), "the remesh (OFF, OBJ, PLY, STL), written atomically")(
      "regular", bounded_integer(&regular, 1, 12, "regular"),
      "regular remesh: the base domain subdivided 1-to-4 R times, R from 1 to 12 (faces grow as 4^R)")(
      "adaptive", po::value(&adaptive_text),
      "adaptive remesh: refine (red-green) until every input vertex is within EPS of the plane of the "
      "remesh triangle above it; EPS > 0, in the units of the mesh")(
      "max-depth", bounded_integer(&max_depth, 1, 16, "max-depth")->default_value(max_depth),
      "--adaptive: the deepest subdivision level, 1 to 16")(
      "max-faces", bounded_integer(&max_faces, 1L, 50000000L, "max-faces")->default_value(max_faces),
      "the largest remesh allowed, 1 to 50000000 faces (about 150 bytes each): --regular refuses a larger "
      "R, --adaptive stops refining (converged: false)")(
      "weights", po::value(&weights)->default_value(weights), "convex-combination weights of the map (as sma param)")(
      "atlas", po::bool_switch(&atlas),
      "remesh the charts of the graph-based atlas (as sma atlas: one chart per 0-genus patch of a segmentation), "
      "the borders between charts sampled once for both; the default for a closed surface of genus 0")(
      "json", po::value(&json_path), "write the report here too");
  add_atlas_options(options, atlas_request, false);
  po::positional_options_description positional;
  positional.add("input", 1).add("output", 1);
  po::variables_map values;
  if (!parse_arguments("remesh", "IN OUT --regular R | --adaptive EPS [--atlas [--method M ...]] [--json F]\n\n"
                       "Cuts IN open along a cut graph (none for a disk), maps each connected component onto the\n"
                       "unit square (the circle when no square border fits) by a convex-combination map, and\n"
                       "resamples it: a fan of base triangles per chart, subdivided R times (--regular) or\n"
                       "refined where the surface is farther than EPS from the remesh (--adaptive). With --atlas\n"
                       "(and for a closed surface of genus 0, which no cut graph opens into one disk), the charts\n"
                       "are the 0-genus patches of a segmentation, mapped as sma atlas maps them. The sides of\n"
                       "every cut and the borders between charts are sampled at the same points and stitched: a\n"
                       "closed surface stays closed and its genus is kept. The report gives counts, the estimated\n"
                       "Hausdorff distance to IN, the smallest angle, the valence histograms and whether the\n"
                       "remesh is watertight (the same boundaries, genus and components as IN).",
                       args, options, positional, values))
    return success;
  if ((regular != 0) == !adaptive_text.empty())
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "give exactly one of --regular R and --adaptive EPS");
  const double epsilon = adaptive_text.empty() ? 0 : parse_number(adaptive_text, "adaptive");
  if (!adaptive_text.empty() && !(epsilon > 0))
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--adaptive " + adaptive_text + ": the error bound must be a positive distance");
  for (const char* name : {"method", "border", "link", "radii"})
    if (!values[name].empty() && !atlas)
      throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                               std::string("--") + name + " chooses how the charts of --atlas are made: add --atlas");
  check_outputs({{"OUT", output}, {"--json", json_path}}, {input});
  mesh_extension(output); // an unknown format is refused before the work
  SMA::Remeshing_options remeshing;
  remeshing.max_depth = max_depth;
  remeshing.max_faces = std::size_t(max_faces);
  remeshing.parameterization.map.weights = parse_weights(weights);
  remeshing.atlas = atlas_chart_options(atlas_request, remeshing.parameterization.map.weights);
  if (atlas)
    remeshing.charts = SMA::Remeshing_charts::atlas;
  Mesh mesh;
  read_input_mesh(input, mesh);
  const auto start = std::chrono::steady_clock::now();
  remeshing.segmentation = atlas_segmentation_options(atlas_request, mesh);
  SMA::Remeshing_result<Kernel> result;
  try {
    result = regular != 0 ? SMA::regular_remesh(mesh, regular, remeshing)
                          : SMA::adaptive_remesh(mesh, epsilon, remeshing);
  } catch (const SMA::Invalid_input& e) {
    rethrow_for_cli(e, regular != 0 ? "--regular " + std::to_string(regular) : "--adaptive " + adaptive_text);
  }
  const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
  const SMA::Mesh_quality in = SMA::mesh_quality(mesh), out = SMA::mesh_quality(result.mesh);
  json report = {{"input", input},
                 {"output", output},
                 {"mode", regular != 0 ? "regular" : "adaptive"},
                 {"domain", result.domain == SMA::Remeshing_domain::square   ? "square"
                            : result.domain == SMA::Remeshing_domain::circle ? "circle"
                                                                              : "polygon"},
                 {"square_failure", result.square_failure},
                 {"chart_kind", result.charts == SMA::Remeshing_charts::atlas ? "atlas" : "components"},
                 {"charts", result.charts == SMA::Remeshing_charts::atlas ? result.atlas.charts.size()
                                                                          : result.parameterization.charts.size()},
                 {"border_samples", result.chart_border_vertices},
                 {"base_vertices", result.base_vertices},
                 {"base_faces", result.base_faces},
                 {"levels", result.levels},
                 {"max_plane_error", result.max_error},
                 {"converged", result.converged},
                 {"flipped_domain_triangles", result.flipped_domain_triangles},
                 {"nearest_located_vertices", result.nearest_located},
                 {"hausdorff_estimate", hausdorff_estimate(mesh, result.mesh)},
                 {"watertight", remesh_is_watertight(in, out, mesh, result.mesh)},
                 {"genus", out.genus},
                 {"input_mesh", quality_json(in)},
                 {"remesh", quality_json(out)},
                 {"time_ms", elapsed.count()}};
  if (!adaptive_text.empty())
    report["epsilon"] = epsilon;
  else
    report["r"] = regular;
  Output_files files; // committed together: a failure leaves none of them
  add_mesh_file(files, output, "OUT", result.mesh);
  if (!json_path.empty())
    files.add_json(json_path, report);
  files.commit();
  print_json(report);
  return success;
}

} // namespace sma
