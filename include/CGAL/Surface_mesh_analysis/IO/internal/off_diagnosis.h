// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_IO_INTERNAL_OFF_DIAGNOSIS_H
#define CGAL_SURFACE_MESH_ANALYSIS_IO_INTERNAL_OFF_DIAGNOSIS_H

// When CGAL's OFF reader refuses a file it says only "false". This second, slower reading of an
// ASCII OFF file finds what is wrong (a truncated list, a NaN, an index out of range) so that the
// user is told where to look. It runs only after a failure.

#include <CGAL/Surface_mesh_analysis/IO/internal/file_checks.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace IO {
namespace internal {

/// Reads the non-empty, comment-free lines of a text file with their line numbers.
class Off_lines
{
public:
  explicit Off_lines(const std::string& path) : in_(path) {}

  /// The next meaningful line, or false at the end of the file.
  bool next(std::string& line)
  {
    while (std::getline(in_, line)) {
      ++number_;
      if (strip_comment(line))
        return true;
    }
    return false;
  }
  std::size_t number() const { return number_; }

private:
  std::ifstream in_;
  std::size_t number_ = 0;
};

/// Parses every whitespace-separated token of `line` as a double; false if one is not a number.
inline bool parse_numbers(const std::string& line, std::vector<double>& values)
{
  values.clear();
  std::istringstream tokens(line);
  std::string token;
  while (tokens >> token) {
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0')
      return false;
    values.push_back(value);
  }
  return true;
}

/// The reason why the ASCII OFF file `path` cannot be read, with its kind; an empty reason when
/// this reading finds nothing wrong (the caller then keeps its generic message).
struct Off_problem
{
  Error_kind kind = Error_kind::unreadable_file;
  std::string reason;
};

/// An index as read (a double), printed as an integer when it is one.
inline std::string index_text(double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

inline Off_problem diagnose_off(const std::string& path)
{
  Off_lines lines(path);
  std::string line;
  std::vector<double> values;
  auto problem = [&](Error_kind kind, const std::string& what) {
    return Off_problem{kind, what + " (line " + std::to_string(lines.number()) + ")"};
  };
  if (!lines.next(line))
    return {Error_kind::unreadable_file, "the file has no OFF header"};
  std::istringstream header(line);
  std::string keyword;
  header >> keyword;
  if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0)
    return problem(Error_kind::unreadable_file, "the file does not start with an OFF header");
  // The counts may follow the keyword on its line or stand on the next one.
  std::string rest;
  std::getline(header, rest);
  if (rest.find("BINARY") != std::string::npos)
    return {}; // binary OFF: nothing more specific to say than CGAL's failure
  if (rest.find_first_not_of(" \t\r") == std::string::npos && !lines.next(rest))
    return problem(Error_kind::unreadable_file, "the file ends before the vertex and face counts");
  if (!parse_numbers(rest, values) || values.size() < 2 || values[0] < 0 || values[1] < 0)
    return problem(Error_kind::unreadable_file, "the vertex and face counts are not numbers");
  const auto vertex_count = std::size_t(values[0]), face_count = std::size_t(values[1]);

  for (std::size_t v = 0; v < vertex_count; ++v) {
    if (!lines.next(line))
      return problem(Error_kind::unreadable_file,
                     "the file is truncated: it announces " + std::to_string(vertex_count) +
                         " vertices but ends after " + std::to_string(v));
    if (!parse_numbers(line, values) || values.size() < 3) {
      Off_problem bad = problem(Error_kind::unreadable_file,
                                "vertex " + std::to_string(v) +
                                    " does not have three numeric coordinates");
      if (!lines.next(line)) // a cut inside the last line: say so
        bad.reason = "the file is truncated inside vertex " + std::to_string(v);
      return bad;
    }
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(values[i]))
        return problem(Error_kind::non_finite_coordinates,
                       "non-finite coordinates: vertex " + std::to_string(v) + " has " +
                           "xyz"[i] + " = " + std::to_string(values[i]));
  }
  for (std::size_t f = 0; f < face_count; ++f) {
    if (!lines.next(line))
      return problem(Error_kind::unreadable_file,
                     "the file is truncated: it announces " + std::to_string(face_count) +
                         " faces but ends after " + std::to_string(f));
    if (!parse_numbers(line, values) || values.empty() || values[0] < 1 ||
        values.size() < std::size_t(values[0]) + 1)
      return problem(Error_kind::invalid_polygon,
                     "face " + std::to_string(f) + " is not a vertex count followed by indices");
    for (std::size_t i = 1; i <= std::size_t(values[0]); ++i)
      if (values[i] < 0 || values[i] >= double(vertex_count) || values[i] != std::floor(values[i]))
        return problem(Error_kind::invalid_polygon,
                       "invalid polygon: face " + std::to_string(f) + " refers to vertex " +
                           index_text(values[i]) + " but there are only " +
                           std::to_string(vertex_count) + " vertices");
  }
  return {};
}

} // namespace internal
} // namespace IO
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_IO_INTERNAL_OFF_DIAGNOSIS_H
