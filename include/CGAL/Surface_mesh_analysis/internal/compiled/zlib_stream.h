// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_ZLIB_STREAM_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_ZLIB_STREAM_H

// The PNG writer's compression, internal/render/deflate.h (see config.h).

#include <CGAL/Surface_mesh_analysis/internal/compiled/config.h>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace compiled {

// A complete zlib stream holding `data`, deflate-compressed or in stored blocks.
CGAL_SMA_COMPILED_FUNCTION std::vector<std::uint8_t>
zlib_stream(const std::vector<std::uint8_t>& data, bool compress);

} // namespace compiled
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#ifndef CGAL_SURFACE_MESH_ANALYSIS_COMPILED_LIBRARY
#include <CGAL/Surface_mesh_analysis/internal/compiled/zlib_stream_impl.h>
#endif

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_ZLIB_STREAM_H
