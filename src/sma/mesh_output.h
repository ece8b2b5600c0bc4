// What the commands that read a mesh and write one (dual, reconstruct, smooth) share: the two
// positional arguments IN OUT, writing the result, and copying a mesh into another kernel
// (the exact rationals of --exact).

#ifndef SMA_MESH_OUTPUT_H
#define SMA_MESH_OUTPUT_H

#include "command.h"

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/program_options.hpp>

#include <string>
#include <utility>
#include <vector>

namespace sma {

/// The kernel of `--exact` (dual, reconstruct): rational coordinates, written as n/d in OFF.
using Rational_kernel = CGAL::Simple_cartesian<CGAL::Gmpq>;
/// A Surface_mesh over `Rational_kernel`.
using Rational_mesh = CGAL::Surface_mesh<Rational_kernel::Point_3>;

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

  /// Adds the positional IN and OUT to `options` (after the command's own options) and parses
  /// `args`; false when --help was asked (see `parse_arguments()`).
  bool parse(const std::string& command, const std::string& usage, const Arguments& args,
             boost::program_options::options_description& options)
  {
    namespace po = boost::program_options;
    options.add_options()("input", po::value(&input)->required(), input_help.c_str())(
        "output", po::value(&output)->required(), output_help.c_str());
    po::positional_options_description positional;
    positional.add("input", 1).add("output", 1);
    po::variables_map values;
    return parse_arguments(command, usage, args, options, positional, values);
  }
};

/// Writes `mesh` to `path` (format from the extension, 17 significant digits: doubles survive
/// the round trip); an unwritable path is reported as `unreadable_file`, like an unreadable one.
template <class PolygonMesh>
void write_mesh(const std::string& path, const PolygonMesh& mesh)
{
  if (!CGAL::IO::write_polygon_mesh(path, mesh, CGAL::parameters::stream_precision(17)))
    throw CGAL::Surface_mesh_analysis::Invalid_input(
        CGAL::Surface_mesh_analysis::Error_kind::unreadable_file, "cannot write '" + path + "'");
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
