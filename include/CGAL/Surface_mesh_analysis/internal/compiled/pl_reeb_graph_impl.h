// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_PL_REEB_GRAPH_IMPL_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_PL_REEB_GRAPH_IMPL_H

// Definitions of pl_reeb_graph.h: inline in header-only use, compiled once by
// src/library/pl_reeb_graph.cpp otherwise.

#include <CGAL/Surface_mesh_analysis/internal/compiled/pl_reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/internal/reeb/pl_reeb_graph.h>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace compiled {

CGAL_SMA_COMPILED_FUNCTION reeb::Pl_reeb_output compute_pl_reeb_graph(const reeb::Pl_reeb_input& in)
{
  return reeb::compute_pl_reeb_graph(in);
}

} // namespace compiled
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_PL_REEB_GRAPH_IMPL_H
