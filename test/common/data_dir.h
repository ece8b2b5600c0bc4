// Where CGAL's data set is, for the tests and the benchmarks.

#ifndef SMA_TEST_DATA_DIR_H
#define SMA_TEST_DATA_DIR_H

#include <cstdlib>
#include <filesystem>
#include <string>

namespace sma_test {

/// The folder holding CGAL's data set (meshes/cow.off, ...): $CGAL_DATA_DIR (CGAL's convention,
/// as for CGAL::data_file_path(); CTest sets it), else the first `data` folder with meshes in it
/// found from the working directory upwards (a program run by hand from the source tree or a
/// build folder inside it). No path is compiled in, so that a build in another clone of the
/// repository compiles the same sources (ccache hits; doc/pages/developer.md).
inline std::string data_dir()
{
  if (const char* dir = std::getenv("CGAL_DATA_DIR"))
    return dir;
  std::error_code ignored;
  for (auto dir = std::filesystem::current_path(ignored); !dir.empty(); dir = dir.parent_path()) {
    if (std::filesystem::exists(dir / "data" / "meshes" / "cow.off", ignored))
      return (dir / "data").string();
    if (dir == dir.parent_path())
      break;
  }
  return "data";
}

} // namespace sma_test

#endif // SMA_TEST_DATA_DIR_H
