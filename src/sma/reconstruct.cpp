// sma reconstruct DUAL OUT [--exact] [--reference MESH]: the triangle mesh whose barycentric dual
// is DUAL, by the linear algorithm of Section 1.3.2 of the thesis.

#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "mesh_output.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/read_polygon_soup.h>
#include <CGAL/Surface_mesh_analysis/duality.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Gmpq.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace sma {
namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
using nlohmann::json;
using Polygons = std::vector<std::vector<std::size_t>>;

template <class PolygonMesh, class Point>
void soup_to_mesh(const std::vector<Point>& points, const Polygons& polygons, PolygonMesh& mesh,
                  const std::string& path)
{
  try {
    SMA::check_polygon_soup(points, polygons);
  } catch (const SMA::Invalid_input& e) {
    throw e.prefixed("'" + path + "': ");
  }
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
}

template <class Report>
json report_json(const Report& r)
{
  json starts = json::array();
  for (const auto& s : r.starts)
    starts.push_back({{"method", s.method == SMA::Reconstruction_report::Start_method::odd_valence_edge
                                     ? "odd_valence_edge (1.4)"
                                     : "symbolic"},
                      {"v", s.v},
                      {"w", s.w},
                      {"valence_v", s.valence_v},
                      {"valence_w", s.valence_w},
                      {"faces", s.faces}});
  return {{"steps", r.steps},
          {"checked_faces", r.checked_faces},
          {"max_face_residual", r.max_face_residual},
          {"exact", r.exact},
          {"components", starts}};
}

} // namespace

int run_reconstruct(const Arguments& args)
{
  namespace po = boost::program_options;
  po::options_description options("options");
  In_out_files files{"dual polygon mesh (OFF; OBJ, PLY without --exact)",
                     "triangle mesh to write (OFF, OBJ, PLY, STL)"};
  std::string reference;
  bool exact = false;
  options.add_options()(
      "exact", po::bool_switch(&exact),
      "read the coordinates as exact rationals (n/d as written by sma dual --exact) and "
      "reconstruct exactly")(
      "reference", po::value(&reference),
      "the original mesh (same vertex order): report the max vertex error of the reconstruction");
  if (!files.parse("reconstruct", "DUAL OUT [--exact] [--reference MESH]\n\nRebuilds the closed "
                                           "triangle mesh whose barycentric dual is DUAL (one vertex per "
                                           "dual face,\none triangle per dual vertex) by the linear "
                                           "algorithm (1.3)-(1.4), in n_F steps. Prints a JSON report.",
                   args, options))
    return success;
  refuse_overwriting_inputs({{"OUT", files.output}}, {reference});
  Mesh out;
  json report;
  if (exact) {
    std::vector<Rational_kernel::Point_3> points;
    Polygons polygons;
    SMA::IO::read_rational_off(files.input, points, polygons);
    Rational_mesh dual, primal;
    soup_to_mesh(points, polygons, dual, files.input);
    const auto result = SMA::reconstruct_from_dual(dual, primal);
    report = report_json(result.report);
    std::size_t inexact = 0;
    for (auto v : primal.vertices())
      for (int k = 0; k < 3; ++k)
        inexact += CGAL::Gmpq(CGAL::to_double(primal.point(v)[k])) != primal.point(v)[k];
    report["coordinates_not_representable_as_double"] = inexact;
    copy_mesh(primal, out, CGAL::Cartesian_converter<Rational_kernel, Kernel>());
  } else {
    std::vector<Kernel::Point_3> points;
    Polygons polygons;
    SMA::IO::read_polygon_soup(files.input, points, polygons);
    Mesh dual;
    soup_to_mesh(points, polygons, dual, files.input);
    report = report_json(SMA::reconstruct_from_dual(dual, out).report);
  }
  report["input"] = files.input;
  report["output"] = files.output;
  report["vertices"] = out.number_of_vertices();
  report["faces"] = out.number_of_faces();
  if (!reference.empty()) {
    Mesh original;
    read_input_mesh(reference, original);
    const auto d = SMA::mesh_deviation(original, out);
    report["max_vertex_error"] = d.max_vertex_distance;
    report["mean_vertex_error"] = d.mean_vertex_distance;
    report["max_normal_error"] = d.max_normal_distance;
  }
  write_mesh(files.output, out);
  print_json(report);
  return success;
}

} // namespace sma
