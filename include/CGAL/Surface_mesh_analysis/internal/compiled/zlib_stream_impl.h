// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_ZLIB_STREAM_IMPL_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_ZLIB_STREAM_IMPL_H

// Definitions of zlib_stream.h: inline in header-only use, compiled once by
// src/library/zlib_stream.cpp otherwise.

#include <CGAL/Surface_mesh_analysis/internal/compiled/zlib_stream.h>
#include <CGAL/Surface_mesh_analysis/internal/render/deflate.h>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace compiled {

CGAL_SMA_COMPILED_FUNCTION std::vector<std::uint8_t>
zlib_stream(const std::vector<std::uint8_t>& data, bool compress)
{
  return render::zlib_stream(data, compress);
}

} // namespace compiled
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_ZLIB_STREAM_IMPL_H
