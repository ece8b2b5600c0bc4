// sma domain-field IN [--field KIND ...] [--levels N] [--svg OUT.svg] [--json OUT.json]: the
// 2.5D analysis of a scalar field (thesis Sections 3.2 and 5.3): the field seen through the
// global parameterization as ψ = f ∘ φ⁻¹ on the parameter domain, its critical points there
// (the seams glued) against those on the surface, the Morse relation, and a contour picture.

#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "option_values.h"
#include "output_files.h"

#include <CGAL/Surface_mesh_analysis/IO/domain_field_svg.h>
#include <CGAL/Surface_mesh_analysis/domain_field.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace sma {

namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
using Domain_field_result = SMA::Domain_field_analysis<Mesh>;

nlohmann::json domain_field_counts_json(const SMA::Critical_point_counts& c)
{
  return {{"minima", c.minima},
          {"maxima", c.maxima},
          {"saddles", c.saddles},
          {"saddle_multiplicity", c.saddle_multiplicity},
          {"doubled_index_sum", c.doubled_index_sum}};
}

nlohmann::json domain_field_report(const std::string& input, const Field_request& request, const std::string& note,
                                   const Domain_field_result& a)
{
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : a.critical_points) {
    nlohmann::json uv = nlohmann::json::array();
    for (std::size_t c : p.copies)
      uv.push_back(a.domain.uv[c]);
    points.push_back({{"kind", SMA::to_string(p.kind)},
                      {"multiplicity", p.multiplicity},
                      {"vertex", p.index},
                      {"value", p.value},
                      {"location", SMA::to_string(p.location)},
                      {"on_surface_border", p.on_surface_border},
                      {"uv", uv}});
  }
  nlohmann::json levels = nlohmann::json::array();
  for (const auto& c : a.contours) {
    std::size_t closed = 0;
    for (const auto& p : c.polylines)
      closed += p.closed ? 1 : 0;
    levels.push_back({{"value", c.value}, {"polylines", c.polylines.size()}, {"closed", closed}});
  }
  const auto& d = a.domain;
  return {{"input", input},
          {"field", request.kind},
          {"note", note},
          {"genus", a.genus},
          {"boundaries", a.boundaries},
          {"components", a.components},
          {"euler_characteristic", a.euler_characteristic},
          {"min", a.min_value},
          {"max", a.max_value},
          {"domain",
           {{"copies", d.uv.size()},
            {"triangles", d.triangles.size()},
            {"seam_edges", d.seam_edges.size() / 2},
            {"components", d.components},
            {"disks", d.disks},
            {"euler_characteristic", d.euler_characteristic},
            {"flipped_triangles", d.flipped_triangles},
            {"degenerate_triangles", d.degenerate_triangles},
            {"bijective", a.bijective}}},
          {"counts",
           {{"domain", domain_field_counts_json(a.domain_counts)},
            {"surface", domain_field_counts_json(a.surface_counts)},
            {"interior", domain_field_counts_json(a.interior_counts)},
            {"seams", domain_field_counts_json(a.seam_counts)},
            {"border", domain_field_counts_json(a.border_counts)},
            {"unglued", domain_field_counts_json(a.unglued_counts)}}},
          {"same_counts", a.domain_counts.same_counts(a.surface_counts) && a.mismatched_vertices == 0},
          {"morse_relation", a.morse_relation_holds},
          {"unglued_morse_relation", a.unglued_morse_relation_holds},
          {"critical_points", points},
          {"levels", levels}};
}

/// The library's message without the C++ function's name.
[[noreturn]] void domain_field_rethrow(const SMA::Invalid_input& e)
{
  std::string reason = e.reason();
  for (const std::string caller : {"analyze_field_on_domain: ", "parameterize_surface: "})
    if (reason.compare(0, caller.size(), caller) == 0)
      reason = reason.substr(caller.size());
  throw SMA::Invalid_input(e.kind(), reason);
}

} // namespace

int run_domain_field(const Arguments& args)
{
  namespace po = boost::program_options;
  po::options_description options("options");
  std::string input, svg, json_path, title;
  int levels = 16, size = 800;
  Field_request request;
  options.add_options()("input", po::value(&input)->required(), "mesh file (OFF, OBJ, PLY, STL): an orientable "
                        "surface, any genus, boundaries allowed")(
      "levels", bounded_integer(&levels, 0, 1000, "levels")->default_value(levels),
      "iso-contours drawn on the domain, 0 to 1000 (strictly between vertex values)")(
      "svg", po::value(&svg), "write the contour picture of the domain (SVG)")(
      "size", bounded_integer(&size, 100, 8000, "size")->default_value(size),
      "--svg: width of the domain's square in pixels, 100 to 8000")(
      "title", po::value(&title), "--svg: a title above the legend")(
      "json", po::value(&json_path), "write the report (also printed) to this file");
  if (!parse_field_command("domain-field",
                           "IN [--field KIND] [--levels N] [--svg OUT.svg] [--json OUT.json]\n\n"
                           "The 2.5D analysis of a scalar field (thesis Sections 3.2, 5.3): IN is cut open into a\n"
                           "disk and mapped onto the plane (as sma param), and the field f is seen there as\n"
                           "psi = f o phi^-1. Its critical points on the domain, with the seams glued back and ties\n"
                           "broken by the vertex index (as sma reeb --graph pl), are compared with those of f on\n"
                           "the surface, and checked against the Morse relation #min - #saddles + #max = chi\n"
                           "(saddles with multiplicity; points on the boundary count one half). The SVG shows the\n"
                           "domain, its seams, the contours of psi coloured by level and the critical points.",
                           args, options, "field", request))
    return success;
  check_outputs({{"--svg", svg, "svg"}, {"--json", json_path, "json"}}, {input});
  if (!svg.empty() && !json_path.empty() && SMA::IO::same_file(svg, json_path))
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--svg and --json are the same file '" + svg + "'");
  Mesh mesh;
  std::string note;
  const std::vector<double> field = read_mesh_and_field(input, request, mesh, note);
  const auto range = std::minmax_element(field.begin(), field.end());
  if (*range.first == *range.second)
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--field " + request.kind + " is constant on this mesh (" +
                                 std::to_string(*range.first) + " at every vertex): choose another field");
  SMA::Domain_field_options analysis_options;
  analysis_options.level_count = levels;
  Domain_field_result analysis;
  try {
    analysis = SMA::analyze_field_on_domain(mesh, field, analysis_options);
  } catch (const SMA::Invalid_input& e) {
    domain_field_rethrow(e);
  }
  const nlohmann::json report = domain_field_report(input, request, note, analysis);
  Output_files files; // committed together: a failure leaves none of them
  if (!svg.empty()) {
    SMA::IO::Domain_field_svg_options svg_options;
    svg_options.size = size;
    svg_options.title = title;
    SMA::IO::write_domain_field_svg(files.add(svg), analysis, svg_options);
  }
  if (!json_path.empty())
    files.add_json(json_path, report);
  files.commit();
  print_json(report);
  return success;
}

} // namespace sma
