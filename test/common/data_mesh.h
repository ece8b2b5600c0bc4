// A mesh of CGAL's data set read by the package's reader (its checks and polygon triangulation).

#ifndef SMA_TEST_DATA_MESH_H
#define SMA_TEST_DATA_MESH_H

#include "test_data.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>

#include <string>

namespace sma_test {

/// The mesh `name` of CGAL's data set (see data_path()); throws the reader's Invalid_input.
template <class Mesh>
Mesh read_data_mesh(const std::string& name)
{
  Mesh m;
  CGAL::Surface_mesh_analysis::IO::read_surface_mesh(data_path(name), m);
  return m;
}

} // namespace sma_test

#endif // SMA_TEST_DATA_MESH_H
