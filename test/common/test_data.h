// Helpers shared by the test suites: where CGAL's data set is, and small hand-made meshes.

#ifndef SMA_TEST_DATA_H
#define SMA_TEST_DATA_H

#include <cstdlib>
#include <fstream>
#include <string>

namespace sma_test {

/// Path of a mesh of CGAL's data set, e.g. data_path("cow.off") (or "meshes/cow.off"). CTest sets
/// CGAL_DATA_DIR to the data folder (CGAL's convention, as for CGAL::data_file_path());
/// SMA_DATA_DIR (compiled in) is the fallback when a test is run by hand.
inline std::string data_path(const std::string& relative)
{
  std::string name = relative;
  const std::string prefix = "meshes/";
  if (name.compare(0, prefix.size(), prefix) == 0)
    name = name.substr(prefix.size());
  if (const char* dir = std::getenv("CGAL_DATA_DIR"))
    return std::string(dir) + "/meshes/" + name;
  return std::string(SMA_DATA_DIR) + "/meshes/" + name;
}

/// Writes `text` to `path` (for small hand-made input files).
inline void write_text_file(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
}

} // namespace sma_test

#endif // SMA_TEST_DATA_H
