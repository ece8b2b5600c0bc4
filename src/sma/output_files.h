// How the commands write their files (doc/pages/developer.md: Outputs): each through an
// IO::Output_file (temporary file, checked, renamed), all the files of a command committed
// together, and never over an input.

#ifndef SMA_OUTPUT_FILES_H
#define SMA_OUTPUT_FILES_H

#include "command.h"

#include <CGAL/Surface_mesh_analysis/IO/read_polygon_soup.h>
#include <CGAL/Surface_mesh_analysis/IO/output_file.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <CGAL/Surface_mesh/IO/PLY.h>

#include <cstdint>
#include <limits>
#include <list>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace sma {

/// An output as the user gave it: the option ("--out", "OUT"), the path ("" when not given),
/// and the one extension its format has ("" when the command chooses the format by extension).
struct Output_path
{
  Output_path(std::string option_name, std::string file_path, std::string format_extension = std::string())
    : option(std::move(option_name)), path(std::move(file_path)), extension(std::move(format_extension))
  {
  }

  std::string option, path, extension;
};

/// Refuses (`Invalid_input`, `bad_parameter`) an output that is the same file as one of
/// `inputs`, before anything is read or written.
inline void refuse_overwriting_inputs(const std::vector<Output_path>& outputs,
                                      const std::vector<std::string>& inputs)
{
  namespace SMA = CGAL::Surface_mesh_analysis;
  for (const Output_path& output : outputs)
    for (const std::string& input : inputs)
      if (!output.path.empty() && !input.empty() && SMA::IO::same_file(output.path, input))
        throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                                 output.option + " '" + output.path + "' is the input file '" + input +
                                     "': writing it would destroy the input, choose another path");
}

/// Refuses (`Invalid_input`, `bad_parameter`) an output that is one of `inputs` or whose
/// extension names another format than the one it is written in (a PLY written into "x.off"
/// would be read as OFF), before anything is read or written. A path without an extension
/// (/dev/stdout, a pipe) is accepted.
inline void check_outputs(const std::vector<Output_path>& outputs, const std::vector<std::string>& inputs)
{
  namespace SMA = CGAL::Surface_mesh_analysis;
  refuse_overwriting_inputs(outputs, inputs);
  for (const Output_path& output : outputs) {
    if (output.path.empty() || output.extension.empty())
      continue;
    const std::string extension = SMA::IO::lower_case_extension(output.path);
    if (!extension.empty() && extension != output.extension)
      throw SMA::Invalid_input(SMA::Error_kind::bad_parameter,
                               output.option + " '" + output.path + "': this file is written as " +
                                   output.extension + ", so its name must end in ." + output.extension +
                                   " (not ." + extension + ")");
  }
}

/// Writes `mesh` with its vertex properties (colours, values) to `out` as ASCII PLY, with 17
/// significant digits so that doubles read back bit for bit. A failure of CGAL's writer fails
/// `out`, which the IO::Output_file's `close()` / `commit()` then reports.
inline void write_ascii_ply(std::ostream& out, const Mesh& mesh)
{
  CGAL::IO::set_mode(out, CGAL::IO::ASCII);
  const int digits = std::numeric_limits<double>::max_digits10;
  if (!CGAL::IO::write_PLY(out, mesh, CGAL::parameters::stream_precision(digits)))
    out.setstate(std::ios::failbit);
}

/// The files one command writes, renamed onto their paths together by `commit()` once all of
/// them are written: a failure in any (an exception before `commit()`) leaves none of them.
class Output_files
{
public:
  /// A new file that will become `path` at `commit()`; write its contents to the stream.
  /// \throws Invalid_input when it cannot be created (see IO::Output_file)
  std::ostream& add(const std::string& path) { return files_.emplace_back(path).stream(); }

  /// A new file holding `bytes` (an encoded PNG), written at `commit()`.
  void add_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes)
  {
    add(path).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  }

  /// A new file holding `report` as indented JSON (doubles round-trip), written at `commit()`.
  template <class Json>
  void add_json(const std::string& path, const Json& report)
  {
    add(path) << report.dump(2) << "\n";
  }

  /// Closes and checks every file, then renames them onto their paths: a write that fails
  /// (a full disk) leaves none of them.
  void commit()
  {
    for (auto& file : files_)
      file.close();
    for (auto& file : files_)
      file.commit();
  }

private:
  std::list<CGAL::Surface_mesh_analysis::IO::Output_file> files_; // a list: the files never move
};

} // namespace sma

#endif // SMA_OUTPUT_FILES_H
