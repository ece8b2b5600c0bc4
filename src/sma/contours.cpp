// sma contours FILE --field KIND --levels N --out refined.ply: inserts N iso-contours of a scalar
// field into the mesh (exactly, doc/pages/developer.md: Exactness) and writes the refined mesh; prints the contours.

#include "command.h"
#include "json_output.h"
#include "option_values.h"
#include "output_files.h"
#include "progress_bar.h"

#include <CGAL/Surface_mesh_analysis/isocontours.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sma {

namespace SMA = CGAL::Surface_mesh_analysis;

int run_contours(const Arguments& args)
{
  namespace po = boost::program_options;
  po::options_description options("options");
  std::string input, output, explicit_levels;
  bool values_given = false; // --values '' is an empty list, refused, not the absence of --values
  int count = 16;
  Field_request request;
  options.add_options()("input", po::value(&input)->required(), "mesh file (OFF, OBJ, PLY, STL)")
      ("out,o", po::value(&output), "PLY file to write: the refined mesh with the field's colours")
      ("levels", bounded_integer(&count, 1, max_levels, "levels")->default_value(16),
       "number of levels, uniformly spaced strictly between vertex values, 1 to 10000")
      ("values", po::value(&explicit_levels)->notifier([&](const std::string&) { values_given = true; }),
       "explicit levels a,b,c (instead of --levels)");
  if (!parse_field_command("contours", "FILE --field KIND --levels N [--out refined.ply]\n\nInserts "
                                       "iso-contours of the field as edges of the mesh and prints "
                                       "them as JSON.",
                           args, options, "field", request))
    return success;
  check_outputs({{"--out", output, "ply"}}, {input});
  Mesh mesh;
  std::string note;
  auto f = store_field(mesh, read_mesh_and_field(input, request, mesh, note));
  std::vector<double> levels;
  if (values_given) {
    levels = parse_number_list(explicit_levels, "values", 0, max_levels);
  } else {
    levels = SMA::levels_between_vertex_values(mesh, f, count);
  }
  const std::size_t faces_before = mesh.number_of_faces();
  const auto result = SMA::insert_isocontours(mesh, f, levels, SMA::Isocontour_options<Mesh>(),
                                              CGAL::parameters::callback(progress_bar("contours")));
  nlohmann::json contours = nlohmann::json::array();
  std::size_t new_vertices = 0;
  for (const auto& c : result.contours) {
    nlohmann::json curves = nlohmann::json::array();
    for (const auto& curve : c.curves) {
      double length = 0;
      for (auto h : curve.halfedges)
        length += std::sqrt(CGAL::to_double(
            CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)))));
      curves.push_back({{"edges", curve.halfedges.size()}, {"closed", curve.closed}, {"length", length}});
    }
    new_vertices += c.new_vertices.size();
    contours.push_back({{"value", c.value}, {"curves", curves}});
  }
  if (!output.empty()) {
    std::vector<double> field(mesh.number_of_vertices());
    for (auto v : mesh.vertices())
      field[std::size_t(v)] = f[v];
    write_colored_ply(output, mesh, field);
  }
  print_json({{"file", input},
              {"field", request.kind},
              {"note", note},
              {"levels", levels.size()},
              {"new_vertices", new_vertices},
              {"faces_before", faces_before},
              {"faces_after", mesh.number_of_faces()},
              {"moved_vertices", result.moved_vertices},
              {"contours", contours},
              {"out", output}});
  return success;
}

} // namespace sma
