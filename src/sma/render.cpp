// sma render FILE --out PICTURE.png: a shaded picture of a mesh, optionally with its boundary
// cycles, its wireframe, or its connected components in distinct colours.

#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "output_files.h"

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>


namespace sma {
namespace {

namespace SMA = CGAL::Surface_mesh_analysis;

struct Render_request
{
  std::string input;
  std::string output;
  SMA::IO::Render_options<Mesh> options;
  bool boundaries = false;
  bool components = false;
  bool flat = false;
};

void add_render_options(boost::program_options::options_description& options, Render_request& r)
{
  namespace po = boost::program_options;
  auto& camera = r.options.camera;
  options.add_options()
      ("input", po::value(&r.input)->required(), "mesh file (OFF, OBJ, PLY, STL)")
      ("out,o", po::value(&r.output)->required(), "PNG file to write")
      ("width", po::value(&r.options.width)->default_value(r.options.width), "image width in pixels")
      ("height", po::value(&r.options.height)->default_value(r.options.height), "image height in pixels")
      ("azimuth", po::value(&camera.azimuth_degrees)->default_value(camera.azimuth_degrees),
       "rotation of the viewpoint around the up axis (degrees)")
      ("elevation", po::value(&camera.elevation_degrees)->default_value(camera.elevation_degrees),
       "height of the viewpoint above the horizontal plane (degrees, -90..90)")
      ("boundaries", po::bool_switch(&r.boundaries), "draw each boundary cycle in its own colour")
      ("components", po::bool_switch(&r.components), "colour each connected component differently")
      ("wireframe", po::bool_switch(&r.options.wireframe), "draw the edges")
      ("flat", po::bool_switch(&r.flat), "flat shading (one normal per face)");
}

} // namespace

int run_render(const Arguments& args)
{
  namespace po = boost::program_options;
  Render_request request;
  po::options_description options("options");
  add_render_options(options, request);
  po::positional_options_description positional;
  positional.add("input", 1);
  po::variables_map values;
  if (!parse_arguments("render", "FILE --out PICTURE.png [options]\n\nRenders a shaded picture "
                                 "of the mesh in FILE (no display needed).",
                       args, options, positional, values))
    return success;
  check_outputs({{"--out", request.output, "png"}}, {request.input});

  Mesh mesh;
  read_input_mesh(request.input, mesh);
  if (request.flat)
    request.options.shading = SMA::IO::Shading::flat;
  if (request.boundaries)
    request.options.polylines = SMA::IO::boundary_polylines(mesh);
  auto component = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:component", 0).first;
  if (request.components) {
    CGAL::Polygon_mesh_processing::connected_components(mesh, component);
    request.options.face_color = [component](Mesh::Face_index f) {
      return SMA::IO::categorical_color(component[f]);
    };
  }
  SMA::IO::write_png(request.output, SMA::IO::render_mesh(mesh, request.options));
  print_json({{"picture", request.output},
              {"width", request.options.width},
              {"height", request.options.height}});
  return success;
}

} // namespace sma
