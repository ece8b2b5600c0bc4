// What the commands that read a mesh and write one (dual, reconstruct, smooth) share: the two
// positional arguments IN OUT, writing the result, and copying a mesh into another kernel
// (the exact rationals of --exact).

#ifndef SMA_MESH_OUTPUT_H
#define SMA_MESH_OUTPUT_H

#include "command.h"
#include "output_files.h"

#include <CGAL/Surface_mesh_analysis/IO/read_polygon_soup.h>
#include <CGAL/Surface_mesh_analysis/IO/output_file.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/program_options.hpp>

#include <ios>
#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace sma {

/// The kernel of `--exact` (dual, reconstruct): rational coordinates, written as n/d in OFF.
using Rational_kernel = CGAL::Simple_cartesian<CGAL::Gmpq>;
/// A Surface_mesh over `Rational_kernel`.
using Rational_mesh = CGAL::Surface_mesh<Rational_kernel::Point_3>;

/// The lower-case extension of the mesh file `path` to write.
/// \throws Invalid_input (`bad_parameter`) when it is not one `write_mesh()` can write
inline std::string mesh_extension(const std::string& path)
{
  namespace SMA = CGAL::Surface_mesh_analysis;
  const std::string extension = SMA::IO::lower_case_extension(path);
  for (const char* known : {"off", "obj", "ply", "stl", "ts"})
    if (extension == known)
      return extension;
  throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                           "cannot write '" + path + "': " +
                               (extension.empty() ? std::string("no file extension")
                                                  : "unknown mesh file extension '." + extension + "'") +
                               " (use .off, .obj, .ply, .stl or .ts)");
}

/// Whether the mesh format of `extension` holds only triangles (STL, GOCAD TS).
inline bool holds_only_triangles(const std::string& extension)
{
  return extension == "stl" || extension == "ts";
}

/// Refuses (`Invalid_input`, `bad_parameter`) to write a mesh with polygons to `path` when its
/// format holds only triangles: splitting the polygons would change the mesh the user asked for.
inline void refuse_polygons_in_triangle_format(const std::string& path)
{
  namespace SMA = CGAL::Surface_mesh_analysis;
  const std::string extension = mesh_extension(path);
  if (holds_only_triangles(extension))
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "cannot write '" + path + "': ." + extension +
                                 " holds only triangles and this mesh has polygonal faces (use .off, .obj or .ply)");
}

/// The files of a command `NAME IN OUT [options]`: what each must be (for the help), and their
/// names once `parse()` has read them.
struct In_out_files
{
  In_out_files(std::string in_help, std::string out_help)
    : input_help(std::move(in_help)), output_help(std::move(out_help))
  {
  }

  std::string input_help, output_help;
  std::string input, output;
  bool polygon_output = false; ///< OUT has polygonal faces: a triangle-only format is refused

  /// Adds the positional IN and OUT to `options` (after the command's own options) and parses
  /// `args`; false when --help was asked (see `parse_arguments()`). Refuses an OUT that is IN or
  /// whose format `write_mesh()` does not know.
  bool parse(const std::string& command, const std::string& usage, const Arguments& args,
             boost::program_options::options_description& options)
  {
    namespace po = boost::program_options;
    options.add_options()("input", po::value(&input)->required(), input_help.c_str())(
        "output", po::value(&output)->required(), output_help.c_str());
    po::positional_options_description positional;
    positional.add("input", 1).add("output", 1);
    po::variables_map values;
    if (!parse_arguments(command, usage, args, options, positional, values))
      return false;
    refuse_overwriting_inputs({{"OUT", output}}, {input});
    mesh_extension(output); // an unknown format is refused before the work, not after
    if (polygon_output)
      refuse_polygons_in_triangle_format(output);
    return true;
  }
};

/// Writes `mesh` to `out` as `extension` (off, obj, ply, stl or ts, the choice of
/// CGAL::IO::write_polygon_mesh: PLY and STL binary, the others ASCII with 17 significant
/// digits so that doubles read back bit for bit); `name` is the GOCAD header's name. False when
/// CGAL's writer failed.
template <class PolygonMesh>
bool write_mesh_as(const std::string& extension, std::ostream& out, const std::string& name,
                   const PolygonMesh& mesh)
{
  const auto np = CGAL::parameters::stream_precision(std::numeric_limits<double>::max_digits10);
  CGAL::IO::set_mode(out, extension == "ply" || extension == "stl" ? CGAL::IO::BINARY : CGAL::IO::ASCII);
  if (extension == "off")
    return CGAL::IO::write_OFF(out, mesh, np);
  if (extension == "obj")
    return CGAL::IO::write_OBJ(out, mesh, np);
  if (extension == "ply")
    return CGAL::IO::write_PLY(out, mesh, np);
  if (extension == "stl")
    return CGAL::IO::write_STL(out, mesh, np);
  return CGAL::IO::write_GOCAD(out, name.c_str(), mesh, np);
}

/// Adds `path`, holding `mesh` in the format of its extension (see `write_mesh_as()`), to
/// `files`; `what` names the file in the message (an option, "OUT").
/// \throws Invalid_input (`unreadable_file`) when CGAL's writer fails
template <class PolygonMesh>
void add_mesh_file(Output_files& files, const std::string& path, const std::string& what, const PolygonMesh& mesh)
{
  if (!write_mesh_as(mesh_extension(path), files.add(path), path, mesh))
    throw CGAL::Surface_mesh_analysis::Invalid_input(CGAL::Surface_mesh_analysis::Error_kind::unreadable_file,
                                                     what + " '" + path + "': the mesh writer failed");
}

/// Writes `mesh` to `path` through an IO::Output_file, in the format of its extension (see
/// `write_mesh_as()`). An unknown extension is refused before anything is written.
/// \throws Invalid_input: `bad_parameter` for an unknown extension, `unreadable_file` when the
///         file cannot be written (the message gives the system's reason)
template <class PolygonMesh>
void write_mesh(const std::string& path, const PolygonMesh& mesh)
{
  const std::string extension = mesh_extension(path);
  if (!CGAL::is_triangle_mesh(mesh))
    refuse_polygons_in_triangle_format(path);
  CGAL::Surface_mesh_analysis::IO::Output_file file(path);
  if (!write_mesh_as(extension, file.stream(), path, mesh))
    file.stream().setstate(std::ios::failbit); // commit() then reports it, with the system's reason if any
  file.commit();
}

/// Fills `out` (empty) with the vertices of `in` converted by `convert` and its faces, in the
/// same order (vertex i of `out` is vertex i of `in`); both are CGAL::Surface_mesh.
template <class OutMesh, class InMesh, class Convert>
void copy_mesh(const InMesh& in, OutMesh& out, const Convert& convert)
{
  for (auto v : in.vertices())
    out.add_vertex(convert(in.point(v)));
  std::vector<typename OutMesh::Vertex_index> corners;
  for (auto f : in.faces()) {
    corners.clear();
    for (auto v : CGAL::vertices_around_face(in.halfedge(f), in))
      corners.push_back(typename OutMesh::Vertex_index(std::size_t(v)));
    out.add_face(corners);
  }
}

} // namespace sma

#endif // SMA_MESH_OUTPUT_H
