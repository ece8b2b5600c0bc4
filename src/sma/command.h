// The sub-commands of `sma`: each is a name, a one-line summary and a function that runs it on
// its own arguments (argv after the sub-command name).

#ifndef SMA_COMMAND_H
#define SMA_COMMAND_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <boost/program_options.hpp>

#include <cerrno>
#include <cstring>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sma {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Arguments = std::vector<std::string>;

/// Exit statuses: 0 success, 1 internal failure, 2 bad input or bad usage.
enum Exit_status { success = 0, failure = 1, bad_input = 2 };

struct Command
{
  std::string name;
  std::string summary;
  std::function<int(const Arguments&)> run;
};

/// Standard output could not be written (a full disk, a closed pipe); `what()` is the system's
/// reason. main() reports it as "sma: cannot write to standard output: <reason>", exit status 2.
struct Stdout_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Flushes std::cout and throws `Stdout_error` when it or an earlier write to it failed.
inline void flush_stdout()
{
  std::cout.flush();
  if (!std::cout)
    throw Stdout_error(std::strerror(errno != 0 ? errno : EIO));
}

/// Every sub-command, in the order `sma --help` lists them.
const std::vector<Command>& commands();

/// Parses `args` against `options` (and `positional` names, in order), prints the help of the
/// command and returns false when --help was asked; throws boost::program_options::error on bad
/// usage (turned into exit status 2 by main).
bool parse_arguments(const std::string& command, const std::string& usage,
                     const Arguments& args, boost::program_options::options_description& options,
                     const boost::program_options::positional_options_description& positional,
                     boost::program_options::variables_map& values);

// The commands, one file each.
int run_info(const Arguments& args);
int run_generate(const Arguments& args);
int run_render(const Arguments& args);
int run_dual(const Arguments& args);
int run_reconstruct(const Arguments& args);
int run_smooth(const Arguments& args);
int run_param(const Arguments& args);
int run_cut(const Arguments& args);
int run_field(const Arguments& args);
int run_contours(const Arguments& args);
int run_reeb(const Arguments& args);
int run_plumber(const Arguments& args);
int run_segment(const Arguments& args);
int run_atlas(const Arguments& args);
int run_geometry_image(const Arguments& args);
int run_deform(const Arguments& args);
int run_remesh(const Arguments& args);
int run_domain_field(const Arguments& args);
int run_bubbles(const Arguments& args);
int run_query(const Arguments& args);
int run_analyze(const Arguments& args);

/// The scalar field options shared by `field`, `contours` and `reeb` (field.cpp).
struct Field_request
{
  std::string kind = "harmonic", direction = "0,0,1", method = "heat";
  bool weighted = false;
  long source = 0;
  int samples = 32;
};
void add_field_options(boost::program_options::options_description& options, const std::string& name,
                       Field_request& request);
/// The field of `request` on `mesh`, one value per vertex index; `note` says what was chosen.
std::vector<double> compute_field(const Mesh& mesh, const Field_request& request, std::string& note);
/// Adds the field options (under --`field_option`) and the positional FILE (`options` declares
/// "input") and parses `args`; false when --help was asked (see `parse_arguments()`).
bool parse_field_command(const std::string& command, const std::string& usage, const Arguments& args,
                         boost::program_options::options_description& options,
                         const std::string& field_option, Field_request& request);
/// Reads the mesh file `input` into `mesh` and computes the field of `request` on it.
std::vector<double> read_mesh_and_field(const std::string& input, const Field_request& request, Mesh& mesh,
                                        std::string& note);
/// The vertex property "v:sma_field" of `mesh`, filled with `values` (one per vertex index).
Mesh::Property_map<Mesh::Vertex_index, double> store_field(Mesh& mesh, const std::vector<double>& values);
/// Writes `mesh` as PLY with the vertex property "field" and its viridis colours.
void write_colored_ply(const std::string& path, Mesh& mesh, const std::vector<double>& field);

} // namespace sma

#endif // SMA_COMMAND_H
