// Helpers shared by the tests of test/reeb: the mesh and field types, a field property map,
// the kind of an Invalid_input thrown by a call, and the check of a progress callback.

#ifndef SMA_TEST_REEB_TEST_UTILS_H
#define SMA_TEST_REEB_TEST_UTILS_H

#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/progress.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Field = Mesh::Property_map<Mesh::Vertex_index, double>;

namespace reeb_test {

/// A new vertex property map of doubles named `name` (0 everywhere).
inline Field field_of(Mesh& m, const char* name = "v:f")
{
  return m.add_property_map<Mesh::Vertex_index, double>(name, 0).first;
}

/// The kind of the Invalid_input that `call()` throws; `unreadable_file` when it throws none
/// (no test here expects that kind).
template <class Call>
SMA::Error_kind kind_of(Call&& call)
{
  try {
    call();
  } catch (const SMA::Invalid_input& e) {
    return e.kind();
  }
  return SMA::Error_kind::unreadable_file;
}

/// `run(callback)` runs a long operation with `callback` as its progress callback: with a
/// recording callback, the fractions increase and end at 1; with one that answers false,
/// the operation throws Operation_cancelled.
template <class Run>
void check_progress(Run&& run)
{
  std::vector<double> seen;
  run(SMA::Progress_callback([&](double x) {
    seen.push_back(x);
    return true;
  }));
  BOOST_TEST_REQUIRE(!seen.empty());
  for (std::size_t i = 1; i < seen.size(); ++i)
    BOOST_TEST(seen[i - 1] <= seen[i]);
  BOOST_TEST(seen.front() >= 0.0);
  BOOST_TEST(seen.back() == 1.0);
  bool cancelled = false;
  try {
    run(SMA::Progress_callback([](double) { return false; }));
  } catch (const SMA::Operation_cancelled&) {
    cancelled = true;
  }
  BOOST_TEST(cancelled);
}

} // namespace reeb_test

#endif // SMA_TEST_REEB_TEST_UTILS_H
