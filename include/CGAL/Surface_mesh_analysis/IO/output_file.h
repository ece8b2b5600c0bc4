// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_IO_OUTPUT_FILE_H
#define CGAL_SURFACE_MESH_ANALYSIS_IO_OUTPUT_FILE_H

/// \file output_file.h
/// Writing a file so that a failure never leaves a partial one behind (\ref developer_outputs):
/// `Output_file` writes to a temporary file in the directory of the target and renames it onto
/// the target only once everything was written and closed without error. `same_file()` and
/// `check_output_is_not_input()` refuse an output that would overwrite an input.
///
/// POSIX only (open(2), write(2), rename(2)), like the rest of the package's tools.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <ostream>
#include <streambuf>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace IO {
namespace internal {

/// A stream buffer on a POSIX file descriptor that keeps the errno of its first failure: a
/// `std::ofstream` forgets it, and the reason must still be known when the failure is reported.
class File_buffer : public std::streambuf
{
public:
  File_buffer() : buffer_(std::size_t(1) << 16) { reset_put_area(); }
  File_buffer(const File_buffer&) = delete;
  File_buffer& operator=(const File_buffer&) = delete;
  ~File_buffer() override { abandon(); }

  /// Opens `path` with the open(2) `flags` (new files get 0666 minus the umask); false, with
  /// `error()` set, on failure.
  bool open(const std::string& path, int flags)
  {
    error_ = 0;
    do
      fd_ = ::open(path.c_str(), flags | O_CLOEXEC, 0666);
    while (fd_ < 0 && errno == EINTR);
    if (fd_ < 0)
      error_ = errno;
    return fd_ >= 0;
  }

  /// The descriptor, -1 when closed.
  int descriptor() const { return fd_; }

  /// Writes what is buffered and closes the descriptor; false when a write or the close failed
  /// (some file systems, NFS for one, report a failed write only at close).
  bool close()
  {
    if (fd_ < 0)
      return error_ == 0;
    drain();
    const int fd = std::exchange(fd_, -1);
    if (::close(fd) != 0 && error_ == 0)
      error_ = errno;
    return error_ == 0;
  }

  /// Closes the descriptor without writing what is buffered (the data is being discarded).
  void abandon() noexcept
  {
    if (fd_ >= 0)
      ::close(std::exchange(fd_, -1));
    reset_put_area();
  }

  /// The errno of the first failure (0: none).
  int error() const { return error_; }

protected:
  int_type overflow(int_type c) override
  {
    if (!drain())
      return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }

  int sync() override { return drain() ? 0 : -1; }

private:
  // write(2) may write less than asked: loop until the buffer is out or an error is known.
  bool drain()
  {
    const char* next = pbase();
    while (error_ == 0 && next < pptr()) {
      const ssize_t written = ::write(fd_, next, std::size_t(pptr() - next));
      if (written > 0)
        next += written;
      else if (written == 0)
        error_ = EIO;
      else if (errno != EINTR)
        error_ = errno;
    }
    reset_put_area();
    return error_ == 0;
  }

  void reset_put_area() { setp(buffer_.data(), buffer_.data() + buffer_.size()); }

  std::vector<char> buffer_;
  int fd_ = -1;
  int error_ = 0;
};

/// A number distinct for each temporary file of the process.
inline unsigned long next_temporary_number()
{
  static std::atomic<unsigned long> next{0};
  return next++;
}

} // namespace internal

/// A file being written: `stream()` writes to a temporary file in the directory of the target
/// (named ".<name>.tmp-<pid>-<n>"), and `commit()` flushes it, checks every write and the close,
/// and renames it onto the target (`close()` does the checks alone, so that several files can
/// all be checked before any is renamed). If anything fails, or the object is destroyed without
/// `commit()` (an exception thrown while writing), the temporary file is removed: the target is
/// then either untouched or, for a new path, absent.
///
/// \code
/// CGAL::Surface_mesh_analysis::IO::Output_file file("mesh.off");
/// CGAL::IO::write_OFF(file.stream(), mesh);
/// file.commit(); // throws Invalid_input on a full disk; "mesh.off" is then as it was
/// \endcode
///
/// A target that exists and is not a regular file (a character device such as `/dev/full` or
/// `/dev/null`, a FIFO, a terminal, `/dev/stdout` on a pipe) is written directly: renaming over
/// it would replace the device node. A failed write is then reported the same way. A symbolic
/// link to a regular file is followed: the file it points to is replaced, the link kept.
///
/// The stream writes doubles with `std::numeric_limits<double>::max_digits10` (17) significant
/// digits by default, so that they read back bit for bit.
///
/// Every failure throws `Invalid_input` of kind `unreadable_file` (the kind of any file that
/// cannot be used) with the message "cannot write '<path>': <the system's reason>", for example
/// "No such file or directory", "Permission denied", "No space left on device".
class Output_file
{
public:
  /// Opens the temporary file of `path` (or `path` itself when it is not a regular file).
  /// \param path the file to write
  /// \throws Invalid_input (`unreadable_file`) when it cannot be created: missing directory, no
  ///         permission (also when `path` exists and is not writable), `path` a directory.
  explicit Output_file(const std::string& path) : path_(path), stream_(&buffer_)
  {
    stream_.precision(std::numeric_limits<double>::max_digits10);
    struct stat status;
    const bool exists = ::stat(path.c_str(), &status) == 0;
    if (exists && !S_ISREG(status.st_mode))
      open_directly();
    else
      open_temporary(exists ? &status : nullptr);
  }

  Output_file(const Output_file&) = delete;
  Output_file& operator=(const Output_file&) = delete;

  /// Removes the temporary file unless `commit()` succeeded.
  ~Output_file() { discard(); }

  /// \returns the stream to write the contents to
  std::ostream& stream() { return stream_; }

  /// \returns the path given to the constructor
  const std::string& path() const { return path_; }

  /// Flushes the stream, closes the file and checks that every write and the close succeeded:
  /// the contents are then complete but not yet in place. Several files written together are
  /// all closed before any is committed, so that a failure in one leaves none of them. Calling
  /// it again does nothing.
  /// \throws Invalid_input (`unreadable_file`) with the system's reason; the temporary file is
  ///         removed and the target left as it was
  void close()
  {
    if (failed_)
      fail(failure_);
    if (closed_)
      return;
    stream_.flush();
    if (!stream_ || !buffer_.close())
      fail(buffer_.error());
    closed_ = true;
  }

  /// Closes the file (see `close()`) and renames the temporary file onto the target. Calling it
  /// again does nothing.
  /// \throws Invalid_input (`unreadable_file`) with the system's reason; the temporary file is
  ///         removed and the target left as it was
  void commit()
  {
    if (committed_)
      return;
    close();
    if (!temporary_.empty() && std::rename(temporary_.c_str(), target_.c_str()) != 0)
      fail(errno);
    temporary_.clear();
    committed_ = true;
  }

private:
  void open_directly()
  {
    target_ = path_;
    if (!buffer_.open(path_, O_WRONLY | O_TRUNC | O_NOCTTY))
      fail(buffer_.error());
  }

  // `existing`: the status of the target when it is a regular file, whose permissions the new
  // file keeps, and which must be writable (a rename could replace a read-only file).
  void open_temporary(const struct stat* existing)
  {
    namespace fs = std::filesystem;
    std::error_code error;
    const fs::path resolved = existing ? fs::canonical(path_, error) : fs::path();
    target_ = existing && !error ? resolved.string() : path_;
    if (existing && ::access(target_.c_str(), W_OK) != 0)
      fail(errno);
    const fs::path target(target_);
    // The name is cut so that a long target name does not make the temporary's too long.
    const std::string stem = "." + target.filename().string().substr(0, 200) + ".tmp-" +
                             std::to_string(long(::getpid())) + "-";
    for (int attempt = 0; attempt < 100; ++attempt) {
      temporary_ = (target.parent_path() / (stem + std::to_string(internal::next_temporary_number()))).string();
      if (buffer_.open(temporary_, O_WRONLY | O_CREAT | O_EXCL)) {
        if (existing)
          (void)::fchmod(buffer_.descriptor(), existing->st_mode & 07777);
        return;
      }
      if (buffer_.error() != EEXIST) // a stale file of a process with the same id: next number
        break;
    }
    temporary_.clear();
    fail(buffer_.error());
  }

  // Throws, and from then on every close() or commit() throws the same.
  [[noreturn]] void fail(int error)
  {
    failed_ = true;
    failure_ = error;
    discard();
    const std::string reason = error != 0 ? std::strerror(error) : "the writer failed";
    throw Invalid_input(Error_kind::unreadable_file, "cannot write '" + path_ + "': " + reason);
  }

  void discard() noexcept
  {
    buffer_.abandon();
    if (!temporary_.empty())
      ::unlink(temporary_.c_str());
    temporary_.clear();
  }

  std::string path_;      // as given, for the messages
  std::string target_;    // what the temporary file is renamed onto (symbolic links resolved)
  std::string temporary_; // empty when writing directly or once renamed
  internal::File_buffer buffer_;
  std::ostream stream_;
  bool closed_ = false;
  bool committed_ = false;
  bool failed_ = false;
  int failure_ = 0; // the errno of the failure, 0 when the writer failed without one
};

/// True when the paths `a` and `b` name the same file: `std::filesystem::equivalent()` when both
/// exist (hard links, symbolic links, "./x" and "x"), otherwise their `weakly_canonical()` forms
/// are compared. Never throws.
/// \ingroup PkgSmaIO
/// \param a, b two paths
/// \returns true when they name the same file
inline bool same_file(const std::string& a, const std::string& b)
{
  namespace fs = std::filesystem;
  std::error_code error_a, error_b;
  if (fs::exists(a, error_a) && fs::exists(b, error_b)) {
    std::error_code error;
    return fs::equivalent(a, b, error);
  }
  const fs::path canonical_a = fs::weakly_canonical(a, error_a);
  const fs::path canonical_b = fs::weakly_canonical(b, error_b);
  if (error_a || error_b)
    return fs::path(a).lexically_normal() == fs::path(b).lexically_normal();
  return canonical_a == canonical_b;
}

/// Refuses to write `output` when it is the file `input` (which writing would destroy).
/// \ingroup PkgSmaIO
/// \param output the path to write
/// \param input the path read
/// \throws Invalid_input of kind `bad_parameter` naming both paths when `same_file(output, input)`
inline void check_output_is_not_input(const std::string& output, const std::string& input)
{
  if (same_file(output, input))
    throw Invalid_input(Error_kind::bad_parameter, "the output '" + output + "' is the input file '" +
                                                       input + "': writing it would destroy the input");
}

} // namespace IO
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_IO_OUTPUT_FILE_H
