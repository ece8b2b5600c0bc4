// sma smooth IN OUT --method dual|taubin|laplacian: Laplacian, Taubin and dual Laplacian
// smoothing (Section 1.4 of the thesis).

#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "mesh_output.h"
#include "option_values.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/smoothing.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/helpers.h>

#include <chrono>
#include <cmath>
#include <iostream>

namespace sma {

int run_smooth(const Arguments& args)
{
  namespace po = boost::program_options;
  namespace SMA = CGAL::Surface_mesh_analysis;
  using nlohmann::json;
  po::options_description options("options");
  In_out_files files{"triangle mesh (OFF, OBJ, PLY, STL)", "smoothed mesh to write"};
  std::string method = "dual", weights = "uniform";
  SMA::Smoothing_options o;
  int iterations = 10;
  bool free_border = false;
  options.add_options()("method", po::value(&method)->default_value("dual"), "dual | taubin | laplacian")(
      "lambda", po::value(&o.lambda)->default_value(0.6), "shrinking step, in (0, 1]")(
      "mu", po::value(&o.mu)->default_value(-0.5640), "inflating step, in [-1, 0) (dual, taubin)")(
      "iterations", bounded_integer(&iterations, 1, 100000, "iterations")->default_value(10), "k, 1 to 100000")(
      "weights", po::value(&weights)->default_value("uniform"), "uniform | inverse-distance")(
      "free-border", po::bool_switch(&free_border), "smooth the border vertices too (default: fixed)");
  if (!files.parse("smooth", "IN OUT [--method dual|taubin|laplacian] [--lambda L] [--mu M] "
                                      "[--iterations K]\n\nSmooths IN (defaults of the thesis: dual "
                                      "Laplacian smoothing (1.7), lambda 0.6, mu -0.564, k 10)\nand "
                                      "writes OUT; prints a JSON summary.",
                   args, options))
    return success;
  if (method != "dual" && method != "taubin" && method != "laplacian")
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "unknown --method '" + method + "' (dual, taubin or laplacian)");
  if (weights == "uniform")
    o.weights = SMA::Smoothing_weights::uniform;
  else if (weights == "inverse-distance")
    o.weights = SMA::Smoothing_weights::inverse_distance;
  else
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "unknown --weights '" + weights + "' (uniform or inverse-distance)");
  o.fix_border = !free_border;
  o.iterations = unsigned(iterations);
  Mesh mesh;
  read_input_mesh(files.input, mesh);
  const Mesh before = mesh;
  const bool closed = CGAL::is_closed(mesh);
  const auto start = std::chrono::steady_clock::now();
  if (method == "dual")
    SMA::dual_laplacian_smoothing(mesh, o);
  else if (method == "taubin")
    SMA::taubin_smoothing(mesh, o);
  else
    SMA::laplacian_smoothing(mesh, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double max_move = 0, mean_move = 0;
  for (auto v : mesh.vertices()) {
    const double d = std::sqrt(CGAL::squared_distance(mesh.point(v), before.point(v)));
    max_move = (std::max)(max_move, d);
    mean_move += d;
  }
  mean_move /= double(mesh.number_of_vertices());
  json report = {{"input", files.input},
                 {"output", files.output},
                 {"method", method},
                 {"lambda", o.lambda},
                 {"mu", method == "laplacian" ? json(nullptr) : json(o.mu)},
                 {"iterations", o.iterations},
                 {"weights", weights},
                 {"border", free_border ? "free" : "fixed"},
                 {"vertices", mesh.number_of_vertices()},
                 {"faces", mesh.number_of_faces()},
                 {"seconds", seconds},
                 {"max_displacement", max_move},
                 {"mean_displacement", mean_move}};
  if (closed) {
    const double v0 = CGAL::Polygon_mesh_processing::volume(before);
    const double v1 = CGAL::Polygon_mesh_processing::volume(mesh);
    report["volume_before"] = v0;
    report["volume_after"] = v1;
    report["relative_volume_change"] = v0 != 0 ? (v1 - v0) / v0 : 0.0;
  }
  write_mesh(files.output, mesh);
  print_json(report);
  return success;
}

} // namespace sma
