// How the commands read their input mesh: CGAL's readers through IO::read_surface_mesh(), and a
// size that double precision can square.

#ifndef SMA_INPUT_MESH_H
#define SMA_INPUT_MESH_H

#include "command.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <cmath>
#include <sstream>
#include <string>

namespace sma {

/// The range of bounding-box diagonals the commands accept: the geometry squares lengths (dot
/// and cross products, squared distances), which underflow or overflow outside it.
constexpr double smallest_diagonal = 1e-150, largest_diagonal = 1e150;

/// Reads the mesh file `path` into `mesh` (see IO::read_surface_mesh()) and refuses a mesh whose
/// bounding-box diagonal lies outside [1e-150, 1e150], where squared lengths are 0 or infinite in
/// double precision and every result would be wrong (`sma info` reads any size).
/// \throws Invalid_input as IO::read_surface_mesh(); `bad_parameter` for such a size
inline CGAL::Surface_mesh_analysis::IO::Read_report read_input_mesh(const std::string& path, Mesh& mesh)
{
  namespace SMA = CGAL::Surface_mesh_analysis;
  const SMA::IO::Read_report report = SMA::IO::read_surface_mesh(path, mesh);
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double diagonal = std::hypot(box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin());
  if (!(diagonal >= smallest_diagonal && diagonal <= largest_diagonal)) {
    std::ostringstream reason;
    reason << path << ": the mesh's bounding-box diagonal is " << diagonal
           << "; sma computes with squared lengths in double precision, which needs a diagonal from "
           << smallest_diagonal << " to " << largest_diagonal << ": rescale the mesh";
    throw SMA::Invalid_input(SMA::Error_kind::bad_parameter, reason.str());
  }
  return report;
}

} // namespace sma

#endif // SMA_INPUT_MESH_H
