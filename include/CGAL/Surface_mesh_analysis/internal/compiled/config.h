// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_CONFIG_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_CONFIG_H

// The heavy pieces that do not depend on the mesh type (sparse solvers, the reader's polygon
// soups, the test surfaces' soups, the PL Reeb sweep, PNG compression) are reached through the
// functions of internal/compiled/. Header-only use (the default) defines them inline, in every
// translation unit that calls them. A project that links the companion library
// CGAL::Surface_mesh_analysis_compiled gets CGAL_SURFACE_MESH_ANALYSIS_COMPILED_LIBRARY defined:
// its translation units then see declarations only, and the definitions are compiled once, in
// the library (src/library/). Each header of internal/compiled/ declares its functions with
// CGAL_SMA_COMPILED_FUNCTION and ends by including its *_impl.h unless the library provides it.

#ifdef CGAL_SURFACE_MESH_ANALYSIS_COMPILED_LIBRARY
#define CGAL_SMA_COMPILED_FUNCTION
#else
#define CGAL_SMA_COMPILED_FUNCTION inline
#endif

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_CONFIG_H
