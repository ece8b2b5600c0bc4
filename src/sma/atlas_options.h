// The options of the graph-based atlas that `sma atlas` and `sma remesh --atlas` share: how the
// mesh is segmented into 0-genus patches (--method, --radii) and how each patch is mapped
// (--weights come from the command, --border, --link).

#ifndef SMA_ATLAS_OPTIONS_H
#define SMA_ATLAS_OPTIONS_H

#include "command.h"
#include "option_values.h"

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/atlas.h>
#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>
#include <CGAL/Surface_mesh_analysis/segmentation.h>

#include <boost/program_options.hpp>

#include <string>

namespace sma {

/// The atlas options as given on the command line.
struct Atlas_request
{
  std::string method = "reeb", border = "circle", link = "bifurcations", radii;
};

/// Adds --method (required when `method_required`, else default reeb), --border, --link, --radii.
inline void add_atlas_options(boost::program_options::options_description& options, Atlas_request& r,
                              bool method_required)
{
  namespace po = boost::program_options;
  const char* method_help = "reeb | adaptive | plumber | persistence | curvature: how the mesh is segmented into "
                            "0-genus patches (thesis Section 4.6)";
  if (method_required)
    options.add_options()("method", po::value(&r.method)->required(), method_help);
  else
    options.add_options()("method", po::value(&r.method), (std::string(method_help) + " (default reeb)").c_str());
  options.add_options()("border", po::value(&r.border), "circle | square: the domain of each chart (default circle)")(
      "link", po::value(&r.link),
      "bifurcations | no-bifurcations | dijkstra: how the boundaries of a patch are joined (default bifurcations)")(
      "radii", po::value(&r.radii),
      "persistence, curvature: the radii of the bubbles, comma separated, increasing (default: 8 radii from "
      "the shortest edge to half the bounding-box diagonal)");
}

/// The segmentation of the request on `mesh` (radii only for the methods that blow bubbles).
inline CGAL::Surface_mesh_analysis::Segmentation_options atlas_segmentation_options(const Atlas_request& r,
                                                                                     const Mesh& mesh)
{
  namespace SMA = CGAL::Surface_mesh_analysis;
  SMA::Segmentation_options o;
  o.method = parse_choice<SMA::Segmentation_method>("method", r.method,
                                                    {{"reeb", SMA::Segmentation_method::reeb},
                                                     {"adaptive", SMA::Segmentation_method::adaptive},
                                                     {"plumber", SMA::Segmentation_method::plumber},
                                                     {"persistence", SMA::Segmentation_method::persistence},
                                                     {"curvature", SMA::Segmentation_method::curvature}});
  if (o.method == SMA::Segmentation_method::persistence || o.method == SMA::Segmentation_method::curvature)
    o.radii = r.radii.empty() ? SMA::automatic_radii(mesh, 8) : parse_number_list(r.radii, "radii", 0, max_scales);
  else if (!r.radii.empty())
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "--radii: only --method persistence and curvature blow bubbles");
  return o;
}

/// The map of each chart: `weights`, the request's border and links.
inline CGAL::Surface_mesh_analysis::Atlas_options atlas_chart_options(const Atlas_request& r,
                                                                       CGAL::Surface_mesh_analysis::Weight_type weights)
{
  namespace SMA = CGAL::Surface_mesh_analysis;
  SMA::Atlas_options o;
  o.patch.map.weights = weights;
  o.patch.map.border = parse_choice<SMA::Border_shape>(
      "border", r.border, {{"circle", SMA::Border_shape::circle}, {"square", SMA::Border_shape::square}});
  enum Link { bifurcations, no_bifurcations, dijkstra };
  const Link link = parse_choice<Link>(
      "link", r.link, {{"bifurcations", bifurcations}, {"no-bifurcations", no_bifurcations}, {"dijkstra", dijkstra}});
  o.patch.mode = link == no_bifurcations ? SMA::Link_mode::no_bifurcations : SMA::Link_mode::bifurcations;
  o.patch.method = link == dijkstra ? SMA::Link_method::dijkstra : SMA::Link_method::straight_segment;
  return o;
}

} // namespace sma

#endif // SMA_ATLAS_OPTIONS_H
