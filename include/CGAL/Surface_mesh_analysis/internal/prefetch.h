// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PREFETCH_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PREFETCH_H

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {

/// A hint that the cache line of `address` will soon be read (no effect on the results; a
/// no-op on compilers without the builtin). Used where a loop's access pattern defeats the
/// hardware prefetcher, each use measured where it is made.
inline void prefetch_for_reading(const void* address)
{
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(address);
#else
  (void)address;
#endif
}

} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PREFETCH_H
