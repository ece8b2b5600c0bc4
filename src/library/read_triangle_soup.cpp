// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The companion library's copy of internal/compiled/read_triangle_soup.h.
#include <CGAL/Surface_mesh_analysis/internal/compiled/read_triangle_soup_impl.h>
