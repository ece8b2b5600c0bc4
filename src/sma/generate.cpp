// sma generate SURFACE --out FILE: writes one of the package's test surfaces (test_surfaces.h)
// and prints its `sma info` report.

#include "command.h"
#include "json_output.h"
#include "mesh_output.h"
#include "option_values.h"

#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <functional>
#include <map>

namespace sma {
namespace {

namespace SMA = CGAL::Surface_mesh_analysis;

struct Surface_request
{
  std::string surface;
  std::string output;
  int resolution = 0; // 0: the generator's default
  int genus = 2;
  int holes = 3;
  double half_apex_degrees = 30;
};

/// The generators by name; a resolution of 0 takes the generator's default.
const std::map<std::string, std::function<void(Mesh&, const Surface_request&)>>& generators()
{
  auto res = [](const Surface_request& r, int fallback) { return r.resolution > 0 ? r.resolution : fallback; };
  static const std::map<std::string, std::function<void(Mesh&, const Surface_request&)>> all = {
      {"sphere", [=](Mesh& m, const Surface_request& r) { SMA::make_sphere(m, res(r, 8)); }},
      {"torus", [=](Mesh& m, const Surface_request& r) { SMA::make_torus(m, res(r, 16)); }},
      {"genus", [=](Mesh& m, const Surface_request& r) { SMA::make_genus_surface(m, r.genus, res(r, 16)); }},
      {"disk", [=](Mesh& m, const Surface_request& r) { SMA::make_disk(m, res(r, 8)); }},
      {"cylinder", [=](Mesh& m, const Surface_request& r) { SMA::make_cylinder(m, res(r, 16)); }},
      {"sphere-holes", [=](Mesh& m, const Surface_request& r) { SMA::make_sphere_with_holes(m, r.holes, res(r, 8)); }},
      {"pants", [=](Mesh& m, const Surface_request& r) { SMA::make_sphere_with_holes(m, 3, res(r, 8)); }},
      {"genus-holes", [=](Mesh& m, const Surface_request& r) {
         SMA::make_genus_surface_with_holes(m, r.genus, r.holes, res(r, 16));
       }},
      {"torus-holes", [=](Mesh& m, const Surface_request& r) { SMA::make_torus_with_holes(m, r.holes, res(r, 24)); }},
      {"cone", [=](Mesh& m, const Surface_request& r) {
         SMA::make_cone(m, r.half_apex_degrees * CGAL_PI / 180, res(r, 8));
       }},
  };
  return all;
}

std::string surface_names()
{
  std::string names;
  for (const auto& entry : generators())
    names += (names.empty() ? "" : ", ") + entry.first;
  return names;
}

} // namespace

int run_generate(const Arguments& args)
{
  namespace po = boost::program_options;
  Surface_request r;
  po::options_description options("options");
  options.add_options()
      ("surface", po::value(&r.surface)->required(), ("one of: " + surface_names()).c_str())
      ("out,o", po::value(&r.output)->required(), "mesh file to write (.off, .obj, .ply, .stl)")
      ("resolution,n", bounded_integer(&r.resolution, 0, 100000, "resolution")->default_value(0),
       "subdivisions (0: the surface's default; larger is finer; at most 10 million faces)")
      ("genus,g", bounded_integer(&r.genus, 1, 1000, "genus")->default_value(r.genus), "genus, for 'genus' and 'genus-holes', 1 to 1000")
      ("holes,k", bounded_integer(&r.holes, 0, 100000, "holes")->default_value(r.holes),
       "number of holes, for 'sphere-holes', 'torus-holes' and 'genus-holes'")
      ("angle", po::value(&r.half_apex_degrees)->default_value(r.half_apex_degrees),
       "half apex angle of the cone in degrees, in (0, 90)");
  po::positional_options_description positional;
  positional.add("surface", 1);
  po::variables_map values;
  if (!parse_arguments("generate", "SURFACE --out FILE [options]\n\nWrites a good-quality test "
                                   "surface of known topology and prints its 'sma info' report.\n"
                                   "SURFACE is one of: " + surface_names(),
                       args, options, positional, values))
    return success;
  mesh_extension(r.output); // an unknown format is refused before the work
  const auto generator = generators().find(r.surface);
  if (generator == generators().end())
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "unknown surface '" + r.surface + "' (known: " + surface_names() + ")");
  Mesh mesh;
  generator->second(mesh, r);
  write_mesh(r.output, mesh);
  SMA::IO::Read_report report;
  report.format = "generated";
  print_json(mesh_info_json(r.output, mesh, report));
  return success;
}

} // namespace sma
