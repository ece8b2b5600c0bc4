// sma segment FILE --method reeb|adaptive|persistence|curvature: a segmentation into 0-genus patches
// (thesis Section 4.6): cones, cylinders and bodies on a refined copy of the mesh. PLY of the
// refined mesh with each face's colour and patch id (--out), JSON with each patch's kind,
// boundaries, face count and area (--json, default stdout), and a picture (--png).

#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "option_values.h"
#include "output_files.h"
#include "progress_bar.h"
#include "radii_options.h"

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>
#include <CGAL/Surface_mesh_analysis/segmentation.h>

#include <CGAL/IO/Color.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace sma {

namespace SMA = CGAL::Surface_mesh_analysis;
namespace po = boost::program_options;
using nlohmann::json;
using Segmentation = SMA::Zero_genus_segmentation<Kernel>;

namespace {

struct Segment_request
{
  std::string input, method = "reeb", out, json_path, png, criterion = "L2";
  Radii_request radii;
  int levels = 16, scale = 0, max_refinements = 8;
  bool strict = false;
  double threshold = 0.75, epsilon = 0.5, adaptive_threshold = 2;
};

SMA::Segmentation_method method_of(const std::string& name)
{
  if (name == "reeb")
    return SMA::Segmentation_method::reeb;
  if (name == "adaptive")
    return SMA::Segmentation_method::adaptive;
  if (name == "plumber")
    return SMA::Segmentation_method::plumber;
  if (name == "persistence")
    return SMA::Segmentation_method::persistence;
  if (name == "curvature")
    return SMA::Segmentation_method::curvature;
  throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                           "--method '" + name + "' is none of reeb, adaptive, plumber, persistence, curvature");
}

json report_of(const Segmentation& s)
{
  std::vector<std::size_t> faces(s.patch_kind.size(), 0);
  std::vector<double> area(s.patch_kind.size(), 0.0);
  for (auto f : s.mesh.faces()) {
    const std::size_t p = s.face_patch[std::size_t(f)];
    ++faces[p];
    area[p] += CGAL::Polygon_mesh_processing::face_area(f, s.mesh);
  }
  json patches = json::array();
  std::size_t count[3] = {0, 0, 0};
  for (std::size_t p = 0; p < s.patch_kind.size(); ++p) {
    ++count[int(s.patch_kind[p])];
    patches.push_back({{"id", p}, {"kind", SMA::patch_kind_name(s.patch_kind[p])}, {"boundaries", s.patch_boundaries[p]},
                       {"faces", faces[p]}, {"area", area[p]}});
  }
  return {{"patches", patches.size()}, {"cones", count[0]}, {"cylinders", count[1]}, {"bodies", count[2]},
          {"vertices", s.mesh.number_of_vertices()}, {"faces", s.mesh.number_of_faces()},
          {"zero_genus_splits", s.zero_genus_splits}, {"pinch_repairs", s.pinch_repairs},
          {"face_patches", s.face_patches}, {"patch_list", patches}};
}

// ASCII PLY of the refined mesh: each face's colour and its patch id (property "patch").
void write_patches_ply(std::ostream& out, Segmentation& s)
{
  auto color = s.mesh.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
  auto patch = s.mesh.add_property_map<Mesh::Face_index, std::int32_t>("f:patch").first;
  for (auto f : s.mesh.faces()) {
    const auto c = SMA::IO::categorical_color(s.face_patch[std::size_t(f)]);
    color[f] = CGAL::IO::Color(c.r, c.g, c.b);
    patch[f] = std::int32_t(s.face_patch[std::size_t(f)]);
  }
  write_ascii_ply(out, s.mesh);
  s.mesh.remove_property_map(color);
  s.mesh.remove_property_map(patch);
}

/// The legend of the --png picture: one line per patch (its colour, id and kind), at most 16.
SMA::IO::Legend segment_picture_legend(const Segmentation& s)
{
  constexpr std::size_t shown = 16;
  const std::size_t n = s.patch_kind.size();
  SMA::IO::Legend legend;
  legend.title = std::to_string(n) + (n == 1 ? " patch" : " patches") +
                 (n > shown ? " (the first " + std::to_string(shown) + ")" : "");
  for (std::size_t p = 0; p < (std::min)(n, shown); ++p)
    legend.entries.push_back(
        {SMA::IO::categorical_color(p), std::to_string(p) + " " + SMA::patch_kind_name(s.patch_kind[p])});
  return legend;
}

/// `--method` names both the segmentation method and, among the field options of field.cpp, the
/// geodesic method (heat | exact): the two sets of values are disjoint, so a `--method` whose
/// value is not heat or exact is taken out of `args` here (and checked by `method_of()`), the
/// others are left to the field.
Arguments take_segmentation_method(const Arguments& args, std::string& method)
{
  const auto is_method = [](const std::string& v) { return v != "heat" && v != "exact"; };
  Arguments rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--method" && i + 1 < args.size() && is_method(args[i + 1])) {
      method = args[++i];
    } else if (args[i].rfind("--method=", 0) == 0 && is_method(args[i].substr(9))) {
      method = args[i].substr(9);
    } else
      rest.push_back(args[i]);
  }
  return rest;
}

} // namespace

int run_segment(const Arguments& all_args)
{
  po::options_description options("options");
  Segment_request r;
  Field_request field;
  const Arguments args = take_segmentation_method(all_args, r.method);
  options.add_options()("input", po::value(&r.input)->required(), "mesh file (OFF, OBJ, PLY, STL)")(
      "levels", bounded_integer(&r.levels, 1, max_levels, "levels")->default_value(16),
      "reeb: levels of the first slicing, 1 to 10000")(
      "strict", po::bool_switch(&r.strict), "plumber: strict mode")(
      "threshold", po::value(&r.threshold)->default_value(0.75), "persistence: fraction of the scales, in (0.5, 1]")(
      "scale", bounded_integer(&r.scale, 0, max_scales - 1, "scale")->default_value(0),
      "curvature: index of the radius of the curvature L = length/R")(
      "epsilon", po::value(&r.epsilon)->default_value(0.5), "curvature: largest difference of L along an edge, >= 0")(
      "criterion", po::value(&r.criterion)->default_value("L2"),
      "adaptive: L2 | Linf (stretch of each patch's map) | curvature (multi-scale, needs radii)")(
      "adaptive-threshold", po::value(&r.adaptive_threshold)->default_value(2),
      "adaptive: refine a patch whose measure exceeds it (>= 1 for a stretch, > 0 for the curvature)")(
      "max-refinements", bounded_integer(&r.max_refinements, 0, 1000, "max-refinements")->default_value(8),
      "adaptive: bound on the rounds of refinement, 0 to 1000")(
      "out,o", po::value(&r.out), "PLY of the refined mesh: face colours and property 'patch'")(
      "json", po::value(&r.json_path), "JSON report (default: standard output)")(
      "png", po::value(&r.png), "picture of the patches");
  add_radii_options(options, r.radii); // plumber, persistence, curvature, adaptive --criterion curvature
  if (!parse_field_command("segment",
                           "FILE [--method reeb|adaptive|plumber|persistence|curvature] [--field KIND] [--radii ... | --auto N] "
                           "[--criterion L2|Linf|curvature --adaptive-threshold T --max-refinements N] "
                           "[--out segments.ply] [--json report.json] [--png picture.png]\n\nSegments the mesh "
                           "into 0-genus patches: cones, cylinders and bodies (thesis Section 4.6).\n"
                           "--method reeb (default): the extended Reeb graph of --field; adaptive: reeb, then the\n"
                           "patches above the threshold cut at the averaged level of their boundaries; plumber, persistence,\n"
                           "curvature: the segmentations of blowing bubbles at the radii, made 0-genus. (--method heat|exact\n"
                           "is the method of the geodesic field.)",
                           args, options, "field", field))
    return success;
  const SMA::Segmentation_method method = method_of(r.method);
  check_outputs({{"--out", r.out, "ply"}, {"--json", r.json_path, ""}, {"--png", r.png, "png"}}, {r.input});
  Mesh mesh;
  read_input_mesh(r.input, mesh);
  SMA::Segmentation_options o;
  o.method = method;
  o.level_count = r.levels;
  std::string note;
  const bool uses_field = method == SMA::Segmentation_method::reeb || method == SMA::Segmentation_method::adaptive;
  if (method == SMA::Segmentation_method::adaptive) {
    if (r.criterion == "L2")
      o.adaptive_criterion = SMA::Adaptive_criterion::stretch_L2;
    else if (r.criterion == "Linf")
      o.adaptive_criterion = SMA::Adaptive_criterion::stretch_Linf;
    else if (r.criterion == "curvature")
      o.adaptive_criterion = SMA::Adaptive_criterion::curvature;
    else
      throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                               "--criterion '" + r.criterion + "' is none of L2, Linf, curvature");
    o.adaptive_threshold = r.adaptive_threshold;
    o.max_refinements = r.max_refinements;
  }
  if (uses_field) {
    o.field = SMA::Segmentation_field::values;
    o.values = compute_field(mesh, field, note);
  }
  const bool uses_radii = method == SMA::Segmentation_method::plumber || method == SMA::Segmentation_method::persistence ||
                          method == SMA::Segmentation_method::curvature ||
                          o.adaptive_criterion == SMA::Adaptive_criterion::curvature;
  if (uses_radii) {
    o.radii = radii_of(mesh, r.radii);
    o.plumber_strict = r.strict;
    o.persistence_threshold = r.threshold;
    o.curvature_scale = std::size_t(r.scale);
    o.curvature_epsilon = r.epsilon;
  }
  Segmentation s = SMA::segment_into_zero_genus_patches(mesh, o, CGAL::parameters::callback(progress_bar("segment")));
  json report = report_of(s);
  report["file"] = r.input;
  report["method"] = r.method;
  if (uses_field) {
    report["field"] = field.kind;
    report["note"] = note;
  }
  if (uses_radii)
    report["radii"] = o.radii;
  if (method == SMA::Segmentation_method::adaptive) {
    report["refinements"] = s.refinements;
    report["threshold_met"] = s.threshold_met;
  }
  Output_files files; // committed together: a failure leaves none of them
  if (!r.out.empty())
    write_patches_ply(files.add(r.out), s);
  if (!r.png.empty()) {
    SMA::IO::Render_options<Mesh> ro;
    ro.face_color = [&](Mesh::Face_index f) { return SMA::IO::categorical_color(s.face_patch[std::size_t(f)]); };
    ro.legend = segment_picture_legend(s);
    const auto png = SMA::IO::encode_png(SMA::IO::render_mesh(s.mesh, ro));
    files.add_bytes(r.png, png);
  }
  if (!r.json_path.empty())
    files.add_json(r.json_path, report);
  files.commit();
  if (r.json_path.empty())
    print_json(report);
  else
    print_json({{"patches", report["patches"]}, {"cones", report["cones"]}, {"cylinders", report["cylinders"]},
                {"bodies", report["bodies"]}, {"json", r.json_path}});
  return success;
}

} // namespace sma
