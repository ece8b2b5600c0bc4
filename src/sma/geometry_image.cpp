// sma geometry-image IN --out gim.png [--size N] [--normals nim.png] [--mesh OUT] [--json F]:
// the surface cut open, mapped onto the square and resampled on an N x N grid (thesis Fig. 4.24d).

#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "mesh_output.h"
#include "option_values.h"
#include "output_files.h"
#include "parameterization_output.h"

#include <CGAL/Surface_mesh_analysis/geometry_image.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sma {
namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
using nlohmann::json;

/// The largest distance from a vertex of `input` to `rebuilt` (how far the image's remesh is
/// from the input's vertices, which a grid may miss), by an AABB tree.
double farthest_input_vertex(const Mesh& input, const Mesh& rebuilt)
{
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
  Tree tree(faces(rebuilt).first, faces(rebuilt).second, rebuilt);
  double farthest = 0;
  for (auto v : input.vertices())
    farthest = std::max(farthest, std::sqrt(tree.squared_distance(input.point(v))));
  return farthest;
}

} // namespace

int run_geometry_image(const Arguments& args)
{
  namespace po = boost::program_options;
  std::string input, output, normals, mesh_path, json_path, weights = "shape-preserving";
  int size = 64;
  po::options_description options("options");
  options.add_options()("input", po::value(&input)->required(), "mesh file (OFF, OBJ, PLY, STL): one connected "
                        "orientable surface")(
      "out,o", po::value(&output)->required(), "the geometry image: 16-bit RGB PNG of the positions")(
      "size,n", bounded_integer(&size, 2, 4096, "size")->default_value(size), "samples per side, 2 to 4096")(
      "normals", po::value(&normals), "also write the normal image (16-bit RGB PNG, n mapped from [-1, 1])")(
      "mesh", po::value(&mesh_path), "also write the mesh of the image (OFF, OBJ, PLY, STL): N x N vertices")(
      "weights", po::value(&weights), "convex-combination weights of the map (as sma param)")(
      "json", po::value(&json_path), "write the report (decoding offset and scale, domain, error) here");
  po::positional_options_description positional;
  positional.add("input", 1);
  po::variables_map values;
  if (!parse_arguments("geometry-image", "IN --out gim.png [--size N] [--normals nim.png] [--mesh OUT]\n\n"
                       "Cuts IN open into one disk, maps it onto the square (onto the disk, carried onto the\n"
                       "square by the elliptical grid mapping, when no square border fits) and samples it on an\n"
                       "N x N grid. Decode pixel c of the PNG as offset + scale * c / 65535 (offset and scale\n"
                       "per axis are in the JSON report).",
                       args, options, positional, values))
    return success;
  check_outputs({{"--out", output, "png"}, {"--normals", normals, "png"}, {"--mesh", mesh_path}, {"--json", json_path}},
                {input});
  if (!mesh_path.empty())
    mesh_extension(mesh_path); // an unknown format is refused before the work
  SMA::Geometry_image_options gim_options;
  gim_options.size = size;
  gim_options.parameterization.map.weights = parse_weights(weights);
  Mesh mesh;
  read_input_mesh(input, mesh);
  const auto gim = SMA::geometry_image(mesh, gim_options);
  const Mesh rebuilt = SMA::geometry_image_mesh(gim);
  const auto& chart = gim.parameterization.charts.front();
  json report = {{"input", input},
                 {"size", size},
                 {"domain", gim.domain == SMA::Geometry_image_domain::square ? "square" : "disk"},
                 {"square_failure", gim.square_failure},
                 {"offset", gim.offset},
                 {"scale", gim.scale},
                 {"nearest_triangle_samples", gim.nearest_triangle_samples},
                 {"bijective", gim.parameterization.bijective},
                 {"cut_length", gim.parameterization.cut.length},
                 {"distortion", distortion_json(chart.distortion)},
                 {"farthest_input_vertex_from_image", farthest_input_vertex(mesh, rebuilt)}};
  Output_files files; // committed together: a failure leaves none of them
  files.add_bytes(output, SMA::encode_geometry_image_png(gim));
  if (!normals.empty())
    files.add_bytes(normals, SMA::encode_geometry_image_png(gim, true));
  if (!mesh_path.empty())
    add_mesh_file(files, mesh_path, "--mesh", rebuilt);
  if (!json_path.empty())
    files.add_json(json_path, report);
  files.commit();
  print_json(report);
  return success;
}

} // namespace sma
