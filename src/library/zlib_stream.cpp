// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The companion library's copy of internal/compiled/zlib_stream.h.
#include <CGAL/Surface_mesh_analysis/internal/compiled/zlib_stream_impl.h>
