// sma dual IN OUT [--exact]: the barycentric dual of a triangle mesh (Section 1.2 of the thesis).

#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "mesh_output.h"

#include <CGAL/Surface_mesh_analysis/IO/read_polygon_soup.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/duality.h>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Gmpq.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>

#include <iostream>

namespace sma {
namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
using nlohmann::json;

/// OFF with exact rational coordinates "n/d" (read back by `sma reconstruct --exact`).
void write_rational_off(const std::string& path, const Rational_mesh& m)
{
  SMA::IO::Output_file file(path);
  std::ostream& out = file.stream();
  out << "OFF\n" << m.number_of_vertices() << " " << m.number_of_faces() << " 0\n";
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    out << p.x() << " " << p.y() << " " << p.z() << "\n";
  }
  for (auto f : m.faces()) {
    out << m.degree(f);
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      out << " " << std::size_t(v);
    out << "\n";
  }
  file.commit();
}

template <class PolygonMesh>
json dual_json(const PolygonMesh& dual, std::size_t border_vertices)
{
  const auto stats = SMA::dual_statistics(dual);
  return {{"vertices", dual.number_of_vertices()},
          {"edges", dual.number_of_edges()},
          {"faces", dual.number_of_faces()},
          {"euler_characteristic", SMA::euler_characteristic(dual)},
          {"primal_border_vertices_without_dual_face", border_vertices},
          {"face_classes_table_1_1",
           {{"k=1", stats.face_classes[0]}, {"2<=k<6", stats.face_classes[1]},
            {"k=6", stats.face_classes[2]}, {"7<=k<10", stats.face_classes[3]},
            {"k>=10", stats.face_classes[4]}}},
          {"face_degrees", stats.face_degrees},
          {"vertex_degrees", stats.vertex_degrees}};
}

} // namespace

int run_dual(const Arguments& args)
{
  namespace po = boost::program_options;
  po::options_description options("options");
  In_out_files files{"triangle mesh (OFF, OBJ, PLY, STL)", "dual polygon mesh to write (OFF, OBJ, PLY)"};
  files.polygon_output = true;
  bool exact = false;
  options.add_options()(
      "exact", po::bool_switch(&exact),
      "compute the barycenters with exact rationals and write them as n/d in OFF (lossless; "
      "read back by sma reconstruct --exact)");
  if (!files.parse("dual", "IN OUT [--exact]\n\nWrites the barycentric dual of IN: one vertex per "
                                    "face at its barycenter, one face per interior vertex\n(border "
                                    "vertices have none). Prints a JSON summary with the face classes "
                                    "of Table 1.1.",
                   args, options))
    return success;
  Mesh mesh;
  read_input_mesh(files.input, mesh);
  const auto primal = SMA::topology_summary(mesh);
  std::size_t border_vertices = 0;
  for (auto v : mesh.vertices())
    border_vertices += bool(CGAL::is_border(v, mesh));
  json report = {{"input", files.input},
                 {"output", files.output},
                 {"exact", exact},
                 {"primal",
                  {{"vertices", mesh.number_of_vertices()},
                   {"edges", mesh.number_of_edges()},
                   {"faces", mesh.number_of_faces()},
                   {"euler_characteristic", primal.euler_characteristic}}}};
  if (exact) {
    if (SMA::IO::lower_case_extension(files.output) != "off")
      throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                               "--exact writes rational coordinates, which only OFF can hold: '" +
                                   files.output + "' is not .off");
    Rational_mesh exact_mesh, dual;
    copy_mesh(mesh, exact_mesh, CGAL::Cartesian_converter<Kernel, Rational_kernel>());
    SMA::dual_mesh(exact_mesh, dual);
    write_rational_off(files.output, dual);
    report["dual"] = dual_json(dual, border_vertices);
  } else {
    Mesh dual;
    SMA::dual_mesh(mesh, dual);
    write_mesh(files.output, dual);
    report["dual"] = dual_json(dual, border_vertices);
  }
  print_json(report);
  return success;
}

} // namespace sma
