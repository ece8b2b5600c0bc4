// sma field FILE --kind KIND --out field.ply: a scalar field of Section 3.2.2 on a mesh, written
// as a PLY with the field (property "field") and its viridis colours; --gradient grad.ply: the
// field's per-face gradients (Section 3.2.2, `face_gradients()`), face properties gx gy gz. Also the field options
// and their computation shared with `sma contours` and `sma reeb`.

#include "command.h"
#include "input_mesh.h"
#include "json_output.h"
#include "option_values.h"
#include "output_files.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/scalar_fields.h>

#include <CGAL/IO/Color.h>
#include <CGAL/Surface_mesh/IO/PLY.h>

#include <algorithm>
#include <charconv>
#include <iostream>
#include <limits>
#include <sstream>

namespace sma {

namespace SMA = CGAL::Surface_mesh_analysis;

namespace {

std::array<double, 3> parse_vector(const std::string& text, const char* what)
{
  const std::vector<double> v = parse_number_list(text, what, 3);
  return {{v[0], v[1], v[2]}};
}

Mesh::Vertex_index vertex_at(const Mesh& mesh, long index)
{
  if (index < 0 || std::size_t(index) >= mesh.number_of_vertices())
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--source " + std::to_string(index) + " is not a vertex index (0 to " +
                                 std::to_string(mesh.number_of_vertices() - 1) + ")");
  return Mesh::Vertex_index(std::uint32_t(index));
}

// The shortest decimal text that reads back as `x` bit for bit (std::to_string keeps 6 decimals).
std::string round_trip_text(double x)
{
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, x).ptr;
  return std::string(text, end);
}

} // namespace

void add_field_options(boost::program_options::options_description& options, const std::string& name,
                       Field_request& request)
{
  namespace po = boost::program_options;
  options.add_options()
      (name.c_str(), po::value(&request.kind)->default_value("harmonic"),
       "harmonic | height | pca-height | barycenter | geodesic | integral-geodesic | rings")
      ("direction", po::value(&request.direction)->default_value("0,0,1"), "height: direction x,y,z")
      ("weighted", po::bool_switch(&request.weighted), "pca-height: weight the normals by face area")
      ("source", po::value(&request.source)->default_value(0),
       "geodesic, rings: index of the source vertex")
      ("method", po::value(&request.method)->default_value("heat"), "geodesic: heat | exact")
      ("samples", bounded_integer(&request.samples, 1, 4096, "samples")->default_value(32),
       "integral-geodesic: number of base samples, 1 to 4096");
}

std::vector<double> compute_field(const Mesh& mesh, const Field_request& request, std::string& note)
{
  auto values = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  const std::string& kind = request.kind;
  if (kind == "height") {
    const std::array<double, 3> d = parse_vector(request.direction, "direction");
    SMA::height_field(mesh, Kernel::Vector_3(d[0], d[1], d[2]), values);
  } else if (kind == "pca-height") {
    const auto d = SMA::pca_height_field(mesh, values, request.weighted);
    note = "direction " + round_trip_text(d.direction[0]) + "," + round_trip_text(d.direction[1]) + "," +
           round_trip_text(d.direction[2]);
  } else if (kind == "barycenter") {
    SMA::distance_field(mesh, SMA::vertex_barycenter(mesh), values);
  } else if (kind == "geodesic") {
    if (request.method != "heat" && request.method != "exact")
      throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                               "--method '" + request.method + "' is neither heat nor exact");
    SMA::geodesic_distance_field(mesh, {vertex_at(mesh, request.source)}, values,
                                 request.method == "exact" ? SMA::Geodesic_method::exact
                                                           : SMA::Geodesic_method::heat);
  } else if (kind == "integral-geodesic") {
    SMA::integral_geodesic_field(mesh, request.samples, values);
  } else if (kind == "harmonic") {
    const auto ends = SMA::harmonic_field_between_far_vertices(mesh, values);
    note = "minimum at vertex " + std::to_string(std::size_t(ends.first)) + ", maximum at vertex " +
           std::to_string(std::size_t(ends.second));
  } else if (kind == "rings") {
    SMA::topological_distance_field(mesh, {vertex_at(mesh, request.source)}, values);
  } else {
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "unknown field '" + kind + "' (harmonic, height, pca-height, barycenter, "
                             "geodesic, integral-geodesic, rings)");
  }
  std::vector<double> out(mesh.number_of_vertices());
  for (auto v : mesh.vertices())
    out[std::size_t(v)] = get(values, v);
  return out;
}

void write_colored_ply(const std::string& path, Mesh& mesh, const std::vector<double>& field)
{
  const double lo = *std::min_element(field.begin(), field.end());
  const double hi = *std::max_element(field.begin(), field.end());
  auto color = mesh.add_property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color").first;
  auto value = mesh.add_property_map<Mesh::Vertex_index, double>("v:field").first;
  for (auto v : mesh.vertices()) {
    const double f = std::size_t(v) < field.size() ? field[std::size_t(v)] : lo;
    const auto c = SMA::IO::scalar_color(f, lo, hi);
    color[v] = CGAL::IO::Color(c.r, c.g, c.b);
    value[v] = f;
  }
  SMA::IO::Output_file file(path);
  write_ascii_ply(file.stream(), mesh);
  mesh.remove_property_map(color);
  mesh.remove_property_map(value);
  file.commit();
}

// ASCII PLY of `mesh` with the field (vertex property "field") and its gradient on each face (face
// properties "gx", "gy", "gz", doubles written with 17 digits: they read back bit for bit).
void write_gradient_ply(std::ostream& out, Mesh& mesh, const std::vector<double>& field)
{
  auto value = mesh.add_property_map<Mesh::Vertex_index, double>("v:field").first;
  for (auto v : mesh.vertices())
    value[v] = field[std::size_t(v)];
  auto gradient = get(CGAL::dynamic_face_property_t<Kernel::Vector_3>(), mesh);
  auto rotated = get(CGAL::dynamic_face_property_t<Kernel::Vector_3>(), mesh);
  SMA::face_gradients(mesh, value, gradient, rotated);
  std::array<Mesh::Property_map<Mesh::Face_index, double>, 3> g;
  for (int d = 0; d < 3; ++d)
    g[std::size_t(d)] = mesh.add_property_map<Mesh::Face_index, double>(std::string("f:g") + "xyz"[d]).first;
  for (auto f : mesh.faces())
    for (int d = 0; d < 3; ++d)
      g[std::size_t(d)][f] = get(gradient, f)[d];
  write_ascii_ply(out, mesh);
  for (auto& map : g)
    mesh.remove_property_map(map);
  mesh.remove_property_map(value);
}

bool parse_field_command(const std::string& command, const std::string& usage, const Arguments& args,
                         boost::program_options::options_description& options,
                         const std::string& field_option, Field_request& request)
{
  add_field_options(options, field_option, request);
  boost::program_options::positional_options_description positional;
  positional.add("input", 1);
  boost::program_options::variables_map values;
  return parse_arguments(command, usage, args, options, positional, values);
}

std::vector<double> read_mesh_and_field(const std::string& input, const Field_request& request, Mesh& mesh,
                                        std::string& note)
{
  read_input_mesh(input, mesh);
  return compute_field(mesh, request, note);
}

Mesh::Property_map<Mesh::Vertex_index, double> store_field(Mesh& mesh, const std::vector<double>& values)
{
  auto f = mesh.add_property_map<Mesh::Vertex_index, double>("v:sma_field", 0).first;
  for (auto v : mesh.vertices())
    f[v] = values[std::size_t(v)];
  return f;
}

int run_field(const Arguments& args)
{
  namespace po = boost::program_options;
  po::options_description options("options");
  std::string input, output, gradient;
  Field_request request;
  options.add_options()("input", po::value(&input)->required(), "mesh file (OFF, OBJ, PLY, STL)")
      ("out,o", po::value(&output), "PLY file to write, with the field and its colours")
      ("gradient", po::value(&gradient),
       "PLY file to write, with the field and its gradient on each face (face properties gx gy gz)");
  if (!parse_field_command("field", "FILE --kind KIND [--out field.ply] [--gradient grad.ply]\n\n"
                                    "Computes a scalar field (thesis Section 3.2.2) and prints its range "
                                    "as JSON.",
                           args, options, "kind", request))
    return success;
  check_outputs({{"--out", output, "ply"}, {"--gradient", gradient, "ply"}}, {input});
  if (!output.empty() && !gradient.empty() && SMA::IO::same_file(output, gradient))
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                             "--out and --gradient are the same file '" + output + "'");
  Mesh mesh;
  std::string note;
  const auto field = read_mesh_and_field(input, request, mesh, note);
  if (!gradient.empty()) {
    SMA::IO::Output_file file(gradient);
    write_gradient_ply(file.stream(), mesh, field);
    file.close();
    if (!output.empty())
      write_colored_ply(output, mesh, field);
    file.commit();
  } else if (!output.empty())
    write_colored_ply(output, mesh, field);
  print_json({{"file", input},
              {"kind", request.kind},
              {"min", *std::min_element(field.begin(), field.end())},
              {"max", *std::max_element(field.begin(), field.end())},
              {"note", note},
              {"out", output},
              {"gradient", gradient}});
  return success;
}

} // namespace sma
