// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The companion library's copy of internal/compiled/test_surface_soups.h.
#include <CGAL/Surface_mesh_analysis/internal/compiled/test_surface_soups_impl.h>
