// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_PL_REEB_GRAPH_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_PL_REEB_GRAPH_H

// The sweep of the PL Reeb graph, internal/reeb/pl_reeb_graph.h (see config.h).

#include <CGAL/Surface_mesh_analysis/internal/compiled/config.h>
#include <CGAL/Surface_mesh_analysis/internal/reeb/pl_reeb_types.h>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace compiled {

// `reeb::compute_pl_reeb_graph()`: the exact PL Reeb graph of the ranks and connectivity `in`.
CGAL_SMA_COMPILED_FUNCTION reeb::Pl_reeb_output
compute_pl_reeb_graph(const reeb::Pl_reeb_input& in);

} // namespace compiled
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#ifndef CGAL_SURFACE_MESH_ANALYSIS_COMPILED_LIBRARY
#include <CGAL/Surface_mesh_analysis/internal/compiled/pl_reeb_graph_impl.h>
#endif

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_COMPILED_PL_REEB_GRAPH_H
