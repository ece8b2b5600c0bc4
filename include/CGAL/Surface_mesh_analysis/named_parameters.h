// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_NAMED_PARAMETERS_H
#define CGAL_SURFACE_MESH_ANALYSIS_NAMED_PARAMETERS_H

/// \file named_parameters.h
/// The package's own named parameters, beside CGAL's (`CGAL::parameters::`).
///
/// `CGAL_add_named_parameter` cannot be used outside CGAL, so each parameter of the package is
/// a tag of its own and a function in `CGAL::Surface_mesh_analysis::named_parameters` that
/// returns a `CGAL::Named_function_parameters`, which `get_parameter()` reads like CGAL's.
/// CGAL's parameters chain after it (`named_parameters::source_vertex(v).geom_traits(k)`); to
/// put it after CGAL's, pass them as its second argument
/// (`named_parameters::source_vertex(v, CGAL::parameters::callback(f))`).

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {

// The tag of `named_parameters::source_vertex()`.
enum source_vertex_t { source_vertex };

} // namespace internal

/// The package's named parameters (see named_parameters.h).
namespace named_parameters {

/// The source vertex of `Link_mode::source_point` (`parameterize_patch()`): a vertex descriptor
/// of the input mesh (a `Vertex_handle` of a `Polyhedron_3`, a `Vertex_index` of a
/// `Surface_mesh`), so no index map is needed.
/// \ingroup PkgSmaParameterization
/// \tparam VertexDescriptor `boost::graph_traits<TriangleMesh>::vertex_descriptor`
/// \param v the vertex
/// \returns the named parameter, to chain CGAL's after
template <class VertexDescriptor>
CGAL::Named_function_parameters<VertexDescriptor, internal::source_vertex_t>
source_vertex(const VertexDescriptor& v)
{
  return CGAL::Named_function_parameters<VertexDescriptor, internal::source_vertex_t>(v);
}

/// `source_vertex(v)` followed by the named parameters `np`.
/// \ingroup PkgSmaParameterization
/// \tparam VertexDescriptor `boost::graph_traits<TriangleMesh>::vertex_descriptor`
/// \tparam T the first value type of `np`
/// \tparam Tag the first tag of `np`
/// \tparam Base the rest of `np`
/// \param v the vertex
/// \param np named parameters to keep
/// \returns `np` with the source vertex
template <class VertexDescriptor, class T, class Tag, class Base>
CGAL::Named_function_parameters<VertexDescriptor, internal::source_vertex_t, CGAL::Named_function_parameters<T, Tag, Base>>
source_vertex(const VertexDescriptor& v, const CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  return CGAL::Named_function_parameters<VertexDescriptor, internal::source_vertex_t,
                                         CGAL::Named_function_parameters<T, Tag, Base>>(v, np);
}

} // namespace named_parameters
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_NAMED_PARAMETERS_H
