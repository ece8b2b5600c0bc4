// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Shared pieces of the libFuzzer targets (doc/pages/developer.md,
// "Fuzzing"). The reader takes a path, so every input is written to one scratch file per
// process and extension, under $TMPDIR (or /tmp), and read back with IO::read_surface_mesh().
//
// The contract being fuzzed: every problem of an input is an Invalid_input. Anything else — a
// crash, a sanitizer report, another exception (libFuzzer reports it as a deadly signal after
// std::terminate), a hang, an allocation beyond -rss_limit_mb — is a bug. A violated invariant
// (fuzz_check) aborts too.

#ifndef SMA_TEST_FUZZ_FUZZ_COMMON_H
#define SMA_TEST_FUZZ_FUZZ_COMMON_H

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

namespace sma_fuzz {

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

/// The scratch file of this process for `extension` ("off", "obj", ...), removed at exit.
inline const std::string& scratch_path(const std::string& extension)
{
  struct Scratch
  {
    std::string path;
    explicit Scratch(const std::string& ext)
    {
      const char* dir = std::getenv("TMPDIR");
      path = std::string(dir && *dir ? dir : "/tmp") + "/sma_fuzz_" + std::to_string(::getpid()) +
             "." + ext;
    }
    ~Scratch() { std::remove(path.c_str()); }
  };
  static Scratch scratch(extension);
  return scratch.path;
}

/// Writes the input to the scratch file of `extension` and returns its path.
inline const std::string& write_input(const std::uint8_t* data, std::size_t size,
                                      const std::string& extension)
{
  const std::string& path = scratch_path(extension);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write the scratch file %s\n", path.c_str());
    std::abort();
  }
  return path;
}

/// Aborts (a libFuzzer crash) with `what` when `condition` is false: an invariant the library
/// promises was broken.
inline void fuzz_check(bool condition, const char* what)
{
  if (!condition) {
    std::fprintf(stderr, "fuzz: invariant violated: %s\n", what);
    std::abort();
  }
}

/// Reads the input as a file of `extension` into `mesh`. True when it was accepted; false when
/// the reader threw Invalid_input (the only exception it may throw). An accepted mesh must pass
/// the entry checks again (read_surface_mesh promises a checked mesh).
inline bool read_input(const std::uint8_t* data, std::size_t size, const std::string& extension,
                       Mesh& mesh)
{
  const std::string& path = write_input(data, size, extension);
  try {
    SMA::IO::read_surface_mesh(path, mesh);
  } catch (const SMA::Invalid_input&) {
    return false;
  }
  fuzz_check(!faces(mesh).empty(), "an accepted mesh has a face");
  try {
    SMA::check_surface_mesh(mesh);
  } catch (const SMA::Invalid_input& e) {
    std::fprintf(stderr, "fuzz: accepted mesh fails check_surface_mesh: %s\n", e.what());
    std::abort();
  }
  return true;
}

} // namespace sma_fuzz

/// One reader target: the input bytes as a file of `EXT`.
#define SMA_FUZZ_READER_TARGET(EXT)                                                          \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)         \
  {                                                                                          \
    sma_fuzz::Mesh mesh;                                                                     \
    sma_fuzz::read_input(data, size, EXT, mesh);                                             \
    return 0;                                                                                \
  }

#endif // SMA_TEST_FUZZ_FUZZ_COMMON_H
