// sma atlas IN OUT.obj --method ...: the graph-based atlas (thesis Section 4.7.2): the mesh is
// segmented into 0-genus patches (segment_into_zero_genus_patches, Section 4.6), every patch is
// cut open and parameterized (Section 4.7), and the charts are packed into the unit square; OBJ
// with per-corner texture coordinates and one group per chart, SVG layout, PNG picture, JSON.

#include "atlas_options.h"
#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "option_values.h"
#include "output_files.h"
#include "parameterization_output.h"
#include "progress_bar.h"

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/svg_layout.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/atlas.h>
#include <CGAL/Surface_mesh_analysis/segmentation.h>

#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace sma {
namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
using nlohmann::json;

/// One object per chart: what the patch is, how it was cut, its certification and distortion.
json charts_json(const SMA::Atlas<Kernel>& atlas)
{
  json charts = json::array();
  for (std::size_t k = 0; k < atlas.charts.size(); ++k) {
    const auto& c = atlas.charts[k];
    charts.push_back({{"chart", k},
                      {"kind", SMA::patch_kind_name(c.kind)},
                      {"boundaries", c.boundaries},
                      {"input_faces", c.input_faces},
                      {"faces", c.faces},
                      {"links", c.links},
                      {"cut_length", c.cut_length},
                      {"fallback_links", c.fallback_links},
                      {"inserted_vertices", c.inserted_vertices},
                      {"shared_boundary_vertices", c.shared_boundary_vertices},
                      {"uv_box", c.uv_box},
                      {"certified", c.bijective},
                      {"flipped_faces", c.flipped_faces},
                      {"degenerate_faces", c.degenerate_faces},
                      {"distortion", distortion_json(c.distortion)}});
  }
  return charts;
}

/// The adjacency of the charts: the arcs of the shape graph.
json adjacency_json(const SMA::Atlas<Kernel>& atlas)
{
  json arcs = json::array();
  for (const auto& a : atlas.adjacency)
    arcs.push_back({{"charts", {a.first, a.second}}, {"edges", a.edges}, {"length", a.length}});
  return arcs;
}

/// The seams of the atlas as segments of a picture: chart boundaries and links.
std::vector<SMA::IO::Highlighted_polyline> seam_polylines(const SMA::Atlas<Kernel>& atlas)
{
  std::vector<SMA::IO::Highlighted_polyline> lines;
  for (auto e : atlas.seam_edges) {
    SMA::IO::Highlighted_polyline line;
    for (int i = 0; i < 2; ++i) {
      const auto& p = atlas.mesh.point(atlas.mesh.vertex(e, i));
      line.points.push_back({{p.x(), p.y(), p.z()}});
    }
    line.width = 2;
    lines.push_back(std::move(line));
  }
  return lines;
}

/// The links inside the charts, in the layout: border edges of a disk glued to another border
/// edge of the same chart.
std::vector<SMA::IO::Svg_segment> link_segments(const SMA::Atlas<Kernel>& atlas)
{
  std::vector<SMA::IO::Svg_segment> cut;
  const auto& d = atlas.disks;
  for (auto h : d.halfedges()) {
    if (!d.is_border(h))
      continue;
    const auto a = Mesh::Vertex_index(Mesh::size_type(atlas.disk_to_mesh[std::size_t(d.source(h))]));
    const auto b = Mesh::Vertex_index(Mesh::size_type(atlas.disk_to_mesh[std::size_t(d.target(h))]));
    const auto g = atlas.mesh.halfedge(a, b);
    if (g == Mesh::null_halfedge() || atlas.mesh.is_border(atlas.mesh.edge(g)))
      continue;
    const auto f0 = atlas.mesh.face(g), f1 = atlas.mesh.face(atlas.mesh.opposite(g));
    if (atlas.face_chart[std::size_t(f0)] != atlas.face_chart[std::size_t(f1)])
      continue; // a boundary between charts, drawn in black as every disk border
    const auto& pa = atlas.disk_uv[std::size_t(d.source(h))];
    const auto& pb = atlas.disk_uv[std::size_t(d.target(h))];
    cut.push_back({{{pa.x(), pa.y()}, {pb.x(), pb.y()}}});
  }
  return cut;
}

/// The faces of the layout coloured by chart: hues spread by the golden ratio.
std::vector<double> chart_values(const SMA::Atlas<Kernel>& atlas)
{
  std::vector<double> values;
  for (std::size_t c : atlas.face_chart)
    values.push_back(std::fmod(0.618033988749895 * double(c), 1.0));
  return values;
}

/// The legend of the picture: the charts by kind, and the colour of the seams.
SMA::IO::Legend atlas_picture_legend(const SMA::Atlas<Kernel>& atlas)
{
  std::map<SMA::Patch_kind, std::size_t> kinds;
  for (const auto& chart : atlas.charts)
    ++kinds[chart.kind];
  SMA::IO::Legend legend;
  legend.title = std::to_string(atlas.charts.size()) + (atlas.charts.size() == 1 ? " chart:" : " charts:");
  for (const auto& [kind, n] : kinds) {
    const std::string name = SMA::patch_kind_name(kind);
    legend.title += (legend.title.back() == ':' ? " " : ", ") + std::to_string(n) + " " +
                    (n == 1 ? name : kind == SMA::Patch_kind::body ? "bodies" : name + "s");
  }
  legend.entries.push_back({SMA::IO::Highlighted_polyline().color, "seams (chart boundaries, links)"});
  return legend;
}

/// The mesh textured with a checkerboard through the charts' corner UVs, the seams drawn.
SMA::IO::Image atlas_picture(const SMA::Atlas<Kernel>& atlas)
{
  SMA::IO::Render_options<Mesh> options;
  options.width = 800;
  options.height = 600;
  options.surface_texture = SMA::IO::checkerboard_texture(atlas.mesh, CGAL::make_property_map(atlas.corner_uv), 48);
  options.polylines = seam_polylines(atlas);
  options.legend = atlas_picture_legend(atlas);
  return SMA::IO::render_mesh(atlas.mesh, options);
}

} // namespace

int run_atlas(const Arguments& args)
{
  namespace po = boost::program_options;
  po::options_description options("options");
  std::string input, output, weights = "shape-preserving", svg, png, json_path;
  Atlas_request request; // --method, --border, --link, --radii (shared with sma remesh --atlas)
  options.add_options()("input", po::value(&input)->required(), "mesh file (OFF, OBJ, PLY, STL)")(
      "output", po::value(&output)->required(), "OBJ file: texture coordinates per corner, one group per chart")(
      "weights", po::value(&weights),
      "uniform | inverse-distance | shape-preserving | mean-value | harmonic | conformal (default "
      "shape-preserving)");
  add_atlas_options(options, request, true);
  options.add_options()(
      "svg", po::value(&svg), "write the UV layout of all charts, faces coloured by chart, links in red")(
      "png", po::value(&png), "write a picture of the mesh textured with a checkerboard through the charts")(
      "json", po::value(&json_path), "write the report (per chart: kind, boundaries, faces, distortion, certified)");
  po::positional_options_description positional;
  positional.add("input", 1).add("output", 1);
  po::variables_map values;
  if (!parse_arguments("atlas", "IN OUT.obj --method M [options]\n\nSegments the mesh into 0-genus patches "
                                "(cones, cylinders, bodies; thesis Section 4.6), cuts every patch\nopen "
                                "into a disk and maps it onto a convex domain (Section 4.7), and packs the "
                                "charts into\nthe unit square (the graph-based atlas, Section 4.7.2). "
                                "Adjacent charts carry the same points\nalong their shared boundary. Prints "
                                "the report as JSON.\n\nEvery chart is certified with exact predicates on its "
                                "packed coordinates; when a chart is not\na bijection (possible with harmonic "
                                "or conformal weights), no file is written and the exit\nstatus is 2.",
                       args, options, positional, values))
    return success;
  check_outputs({{"OUT", output, "obj"}, {"--svg", svg, "svg"}, {"--json", json_path}, {"--png", png, "png"}}, {input});

  const std::string &method = request.method, &border = request.border, &link = request.link;
  SMA::Atlas_options atlas_options = atlas_chart_options(request, parse_weights(weights));

  Mesh mesh;
  read_input_mesh(input, mesh);
  const auto start = std::chrono::steady_clock::now();
  SMA::Segmentation_options segmentation_options = atlas_segmentation_options(request, mesh);
  const auto segmentation = SMA::segment_into_zero_genus_patches(
      mesh, segmentation_options, CGAL::parameters::callback(progress_bar("atlas: segmentation")));
  const auto atlas = SMA::parameterize_atlas(segmentation.mesh, CGAL::make_property_map(segmentation.face_patch),
                                             atlas_options, CGAL::parameters::callback(progress_bar("atlas: charts")));
  if (!atlas.bijective) { // a folded chart is no parameterization: no file, exit status 2
    std::string folded;
    for (std::size_t k = 0; k < atlas.charts.size(); ++k)
      if (!atlas.charts[k].bijective)
        folded += (folded.empty() ? "" : ", ") + std::to_string(k);
    throw SMA::Invalid_input(
        SMA::Error_kind::bad_parameter,
        "the " + std::string(SMA::to_string(atlas_options.patch.map.weights)) + " map of chart" +
            (folded.find(',') == std::string::npos ? " " : "s ") + (folded.empty() ? "(box overlap)" : folded) +
            " is not a bijection; no file written" +
            (weights == "harmonic" || weights == "conformal" ? ": use positive weights (--weights mean-value or shape-preserving)"
             : border != "circle"                            ? ": use --border circle"
                                                             : ""));
  }
  json report = {{"input", input},
                 {"output", output},
                 {"method", method},
                 {"weights", SMA::to_string(atlas_options.patch.map.weights)},
                 {"border", border},
                 {"link", link},
                 {"input_faces", mesh.number_of_faces()},
                 {"vertices", atlas.mesh.number_of_vertices()},
                 {"faces", atlas.mesh.number_of_faces()},
                 {"patches", atlas.charts.size()},
                 {"bijective", atlas.bijective},
                 {"distortion", distortion_json(atlas.distortion)},
                 {"charts", charts_json(atlas)},
                 {"adjacency", adjacency_json(atlas)}};
  report["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  Output_files files; // committed together: a failure leaves none of them
  SMA::write_atlas_obj(files.add(output), atlas);
  if (!svg.empty()) {
    SMA::IO::Svg_layout_options svg_options;
    svg_options.draw_edges = atlas.disks.number_of_faces() < 50000;
    svg_options.value_min = 0;
    svg_options.value_max = 1;
    svg_options.color_scale = false; // the values only spread the charts' colours
    svg_options.title = std::to_string(atlas.charts.size()) + " charts, " + SMA::to_string(atlas_options.patch.map.weights);
    SMA::IO::write_svg_layout(files.add(svg), atlas.disks, CGAL::make_property_map(atlas.disk_uv), chart_values(atlas),
                              link_segments(atlas), svg_options);
  }
  if (!json_path.empty())
    files.add_json(json_path, report);
  if (!png.empty()) {
    const auto bytes = SMA::IO::encode_png(atlas_picture(atlas));
    files.add_bytes(png, bytes);
  }
  files.commit();
  print_json(report);
  return success;
}

} // namespace sma
