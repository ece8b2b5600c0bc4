// JSON output shared by the sub-commands.

#ifndef SMA_JSON_OUTPUT_H
#define SMA_JSON_OUTPUT_H

#include "command.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <iostream>
#include <string>

namespace sma {

/// Prints `value` indented on stdout, and checks that it was written. nlohmann::json writes
/// doubles in their shortest form that reads back bit for bit.
inline void print_json(const nlohmann::json& value)
{
  errno = 0; // a failure below then reports this write's reason
  std::cout << value.dump(2) << "\n";
  flush_stdout();
}

/// The report of `sma info` for a mesh read from `path`.
nlohmann::json mesh_info_json(const std::string& path, const Mesh& mesh,
                              const CGAL::Surface_mesh_analysis::IO::Read_report& read);

} // namespace sma

#endif // SMA_JSON_OUTPUT_H
