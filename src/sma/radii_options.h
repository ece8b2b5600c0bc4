// The radii options of the commands that blow bubbles (bubbles, query, plumber, segment, atlas):
// --radii (explicit), --auto N (the thesis's automatic radii) or --fractions (of the diagonal).

#ifndef SMA_RADII_OPTIONS_H
#define SMA_RADII_OPTIONS_H

#include "command.h"
#include "option_values.h"

#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <boost/program_options.hpp>

#include <string>
#include <vector>

namespace sma {

/// What the radii options asked for; exactly one of them must be given.
struct Radii_request
{
  std::string radii, fractions;
  int automatic = 0;
};

/// Adds --radii, --auto and --fractions to `options`.
inline void add_radii_options(boost::program_options::options_description& options, Radii_request& r)
{
  namespace po = boost::program_options;
  options.add_options()("radii", po::value(&r.radii), "explicit radii, comma separated, increasing")(
      "auto", bounded_integer(&r.automatic, 2, max_scales, "auto"),
      "N radii from the shortest edge to half the bounding-box diagonal (the thesis's default), 2 to 256")(
      "fractions", po::value(&r.fractions), "radii as fractions of the bounding-box diagonal, comma separated");
}

/// True when one of the radii options was given.
inline bool has_radii(const Radii_request& r)
{
  return !r.radii.empty() || r.automatic != 0 || !r.fractions.empty();
}

/// The radii `r` asks for on `mesh`.
/// \throws Invalid_input (`bad_parameter`) unless exactly one option is given and its radii are
///         finite, positive and increasing
inline std::vector<double> radii_of(const Mesh& mesh, const Radii_request& r)
{
  namespace SMA = CGAL::Surface_mesh_analysis;
  const int given = int(!r.radii.empty()) + int(r.automatic != 0) + int(!r.fractions.empty());
  if (given != 1)
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, "give exactly one of --radii, --auto N, --fractions");
  if (!r.radii.empty()) {
    const auto radii = parse_number_list(r.radii, "radii", 0, max_scales);
    try {
      SMA::check_radii(radii);
    } catch (const SMA::Invalid_input& e) {
      throw e.prefixed("--radii: ");
    }
    return radii;
  }
  if (r.automatic != 0)
    return SMA::automatic_radii(mesh, r.automatic);
  return SMA::diagonal_fraction_radii(mesh, parse_number_list(r.fractions, "fractions", 0, max_scales));
}

} // namespace sma

#endif // SMA_RADII_OPTIONS_H
