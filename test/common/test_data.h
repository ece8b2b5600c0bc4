// Helpers shared by the test suites: where CGAL's data set is, and small hand-made meshes.

#ifndef SMA_TEST_DATA_H
#define SMA_TEST_DATA_H

#include "data_dir.h"

#include <fstream>
#include <string>

namespace sma_test {

/// Path of a mesh of CGAL's data set, e.g. data_path("cow.off") (or "meshes/cow.off"), in the
/// folder of data_dir().
inline std::string data_path(const std::string& relative)
{
  std::string name = relative;
  const std::string prefix = "meshes/";
  if (name.compare(0, prefix.size(), prefix) == 0)
    name = name.substr(prefix.size());
  return data_dir() + "/meshes/" + name;
}

/// Writes `text` to `path` (for small hand-made input files).
inline void write_text_file(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
}

} // namespace sma_test

#endif // SMA_TEST_DATA_H
