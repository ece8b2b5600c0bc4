// sma — Surface_mesh_analysis on the command line. `sma --help` lists the commands.

#include "command.h"

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <exception>
#include <iostream>

namespace sma {

const std::vector<Command>& commands()
{
  static const std::vector<Command> all = {
      {"analyze", "the whole analysis of a mesh as a report: DIR/index.html, report.json, pictures, OBJ, PLY", run_analyze},
      {"info", "print the topology and geometry of a mesh file as JSON", run_info},
      {"generate", "write a test surface (sphere, torus, genus-g, disk, cylinder, ...) to a file",
       run_generate},
      {"render", "write a shaded PNG picture of a mesh (boundaries, components, wireframe)", run_render},
      {"dual", "write the barycentric dual of a triangle mesh (one face per interior vertex)", run_dual},
      {"reconstruct", "rebuild a triangle mesh from its barycentric dual, exactly with --exact",
       run_reconstruct},
      {"smooth", "smooth a mesh: dual Laplacian (1.7), Taubin or Laplacian", run_smooth},
      {"param", "parameterize any orientable mesh (disk, patch, any genus, cut open) onto convex domains: OBJ, SVG, JSON",
       run_param},
      {"cut", "cut graph of any orientable surface: the edges that open each component into a disk",
       run_cut},
      {"field", "compute a scalar field (harmonic, height, geodesic, ...) and write it as coloured PLY",
       run_field},
      {"contours", "insert iso-contours of a scalar field exactly into the mesh", run_contours},
      {"reeb", "Reeb graph of a scalar field (extended by slicing, or exact PL) as JSON/OBJ/SVG/PNG",
       run_reeb},
      {"bubbles", "label vertices at several radii by blowing bubbles (Table 2.1): coloured PLY + JSON",
       run_bubbles},
      {"query", "vertices whose multi-scale labels match a query like \"AND [*,T,(M D)]\" (PLY in red)",
       run_query},
      {"plumber", "tubes, caps and bodies by rolling spheres (Plumber), with the shape graph: PLY, JSON, dot, PNG",
       run_plumber},
      {"segment", "segment a mesh into 0-genus patches (cones, cylinders, bodies): coloured PLY, JSON, PNG",
       run_segment},
      {"geometry-image", "resample a surface cut open and mapped onto the square on an N x N grid: 16-bit PNG",
       run_geometry_image},
      {"atlas", "parameterize every patch of a 0-genus segmentation and pack the charts: OBJ, SVG, PNG",
       run_atlas},
      {"deform", "deform a cone or cylinder patch by editing its skeleton (Section 5.1): OFF + JSON",
       run_deform},
      {"remesh", "remesh a surface through its parameterization, regular or adaptive (Section 5.2)",
       run_remesh},
      {"domain-field", "a scalar field seen on the parameter domain (2.5D): critical points, contour SVG, JSON",
       run_domain_field},
  };
  return all;
}

bool parse_arguments(const std::string& command, const std::string& usage, const Arguments& args,
                     boost::program_options::options_description& options,
                     const boost::program_options::positional_options_description& positional,
                     boost::program_options::variables_map& values)
{
  namespace po = boost::program_options;
  options.add_options()("help,h", "print this help and exit");
  po::store(po::command_line_parser(args).options(options).positional(positional).run(), values);
  if (values.count("help")) {
    std::cout << "usage: sma " << command << " " << usage << "\n\n" << options << "\n";
    return false;
  }
  po::notify(values);
  return true;
}

} // namespace sma

namespace {

void print_help(std::ostream& out)
{
  out << "sma — analysis and parameterization of triangulated surfaces\n\n"
               "usage: sma <command> [options]   (sma <command> --help for its options)\n\n"
               "commands:\n";
  for (const auto& c : sma::commands())
    out << "  " << c.name << std::string(c.name.size() < 12 ? 12 - c.name.size() : 1, ' ')
              << c.summary << "\n";
  out << "\nExit status: 0 success, 2 bad input or usage (one line on stderr says why), "
               "1 internal error.\nMesh files: OFF, OBJ, PLY, STL; polygons are triangulated.\n";
}

// A report lost on a full disk or a closed pipe is a failure like any other: one line, status 2.
int report_stdout_error(const sma::Stdout_error& e)
{
  std::cerr << "sma: cannot write to standard output: " << e.what() << "\n";
  return sma::bad_input;
}

int run_command(const sma::Command& command, const sma::Arguments& args)
{
  namespace SMA = CGAL::Surface_mesh_analysis;
  try {
    const int status = command.run(args);
    sma::flush_stdout(); // the help text, too, is lost on a full disk
    return status;
  } catch (const sma::Stdout_error& e) {
    return report_stdout_error(e);
  } catch (const SMA::Invalid_input& e) {
    std::cerr << "sma " << command.name << ": " << e.reason() << "\n"; // without C++ API advice
    return sma::bad_input;
  } catch (const boost::program_options::error& e) {
    std::cerr << "sma " << command.name << ": " << e.what() << " (see sma " << command.name
              << " --help)\n";
    return sma::bad_input;
  } catch (const std::exception& e) {
    std::cerr << "sma " << command.name << ": internal error: " << e.what() << "\n";
    return sma::failure;
  }
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 2) {
    std::cerr << "sma: no command given (see sma --help)\n";
    return sma::bad_input;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_help(std::cout);
    try {
      sma::flush_stdout();
    } catch (const sma::Stdout_error& e) {
      return report_stdout_error(e);
    }
    return sma::success;
  }
  for (const auto& command : sma::commands())
    if (command.name == name)
      return run_command(command, sma::Arguments(argv + 2, argv + argc));
  std::cerr << "sma: unknown command '" << name << "' (see sma --help)\n";
  return sma::bad_input;
}
