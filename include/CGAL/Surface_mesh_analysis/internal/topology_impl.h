// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TOPOLOGY_IMPL_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TOPOLOGY_IMPL_H

// Implementation of topology.h: one linear pass over faces, halfedges and edges computes
// components (faces joined through edges), vertex fans, boundary cycles, χ and genus.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh/Surface_mesh_fwd.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/internal/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {

/// Builds the message from its pieces and throws `Invalid_input` of `kind`.
template <class... Pieces>
[[noreturn]] void throw_input_error(Error_kind kind, const Pieces&... pieces)
{
  std::ostringstream message;
  message.precision(17);
  (message << ... << pieces);
  throw Invalid_input(kind, message.str());
}

/// |q - p| in double precision without the underflow or overflow of its square (std::hypot), so
/// that a mesh scaled by 1e-300 or 1e300 has the lengths it has.
template <class Point>
double edge_length(const Point& p, const Point& q)
{
  return std::hypot(CGAL::to_double(q.x() - p.x()), CGAL::to_double(q.y() - p.y()),
                    CGAL::to_double(q.z() - p.z()));
}

// The `vertex_point_map` of `np`, or the internal point map of `pm`, read-only.
template <class PolygonMesh, class NamedParameters>
auto vertex_point_map(const PolygonMesh& pm, const NamedParameters& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                      get_const_property_map(CGAL::vertex_point, pm));
}

// The `vertex_point_map` of `np`, or the internal point map of `pm`, writable (for the
// functions that move or create vertices).
template <class PolygonMesh, class NamedParameters>
auto writable_vertex_point_map(PolygonMesh& pm, const NamedParameters& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                      get_property_map(CGAL::vertex_point, pm));
}

template <class PolygonMesh, class NamedParameters>
auto geom_traits(const NamedParameters& np)
{
  using GT = typename GetGeomTraits<PolygonMesh, NamedParameters>::type;
  return parameters::choose_parameter<GT>(parameters::get_parameter(np, internal_np::geom_traits));
}

/// Number of vertices of the face `f` (CGAL's `degree()` is not defined for every model).
template <class PolygonMesh>
std::size_t face_degree(typename boost::graph_traits<PolygonMesh>::face_descriptor f,
                        const PolygonMesh& pm)
{
  std::size_t count = 0;
  for (auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm)) {
    (void)h;
    ++count;
  }
  return count;
}

/// Exact: the three points of the triangle `f` are collinear.
template <class TriangleMesh, class NamedParameters>
bool is_degenerate_triangle(typename boost::graph_traits<TriangleMesh>::face_descriptor f,
                            const TriangleMesh& tm, const NamedParameters& np)
{
  auto vpm = vertex_point_map(tm, np);
  auto gt = geom_traits<TriangleMesh>(np);
  auto h = halfedge(f, tm);
  return gt.collinear_3_object()(get(vpm, source(h, tm)), get(vpm, target(h, tm)),
                                 get(vpm, target(next(h, tm), tm)));
}

/// The fans of faces around each vertex. The halfedges pointing to a vertex form cycles of the
/// permutation h -> opposite(next(h)); in a cycle, each border halfedge ends a fan (the border's
/// next() links fans that touch only at the vertex). An interior vertex has one borderless cycle,
/// a manifold boundary vertex one cycle with one border halfedge; anything else is non-manifold.
template <class PolygonMesh>
struct Vertex_fans
{
  using halfedge_descriptor = typename boost::graph_traits<PolygonMesh>::halfedge_descriptor;
  /// One halfedge per fan, pointing to the fan's vertex, whose face is not null.
  std::vector<halfedge_descriptor> representatives;
};

template <class PolygonMesh>
Vertex_fans<PolygonMesh> vertex_fans(const PolygonMesh& pm)
{
  Vertex_fans<PolygonMesh> fans;
  auto him = CGAL::get_initialized_halfedge_index_map(pm);
  std::vector<bool> visited(num_halfedges(pm), false);
  for (auto h : halfedges(pm)) {
    if (visited[get(him, h)])
      continue;
    bool has_border = false;
    auto g = h;
    do {
      visited[get(him, g)] = true;
      auto after = opposite(next(g, pm), pm);
      if (is_border(g, pm)) {
        has_border = true;
        if (!is_border(after, pm)) // else a dangling edge: no face, no fan
          fans.representatives.push_back(after);
      }
      g = after;
    } while (g != h);
    if (!has_border)
      fans.representatives.push_back(h);
  }
  return fans;
}

/// Number of halfedges in use: num_halfedges() of a `CGAL::Surface_mesh` also counts the removed
/// ones (it bounds the indices), which a mesh edited with Euler operations keeps until
/// collect_garbage().
template <class Point>
std::size_t number_of_halfedges_in_use(const CGAL::Surface_mesh<Point>& sm)
{
  return sm.number_of_halfedges();
}

template <class PolygonMesh>
std::size_t number_of_halfedges_in_use(const PolygonMesh& pm)
{
  return CGAL::internal::exact_num_halfedges(pm);
}

/// The fast acceptance test of `check_manifold()`: true when every vertex has an incident face,
/// one cycle of incoming halfedges (h -> opposite(next(h))) with at most one border halfedge,
/// no edge has two border halfedges, and these cycles cover all halfedges (so that no vertex has
/// a second cycle). One walk around each vertex, no work arrays: on a valid mesh, which is the
/// common case, it costs about a third of `vertex_fans()` with its checks. False does not say
/// what is wrong: the full checks then find and name the culprit.
///
/// With `also_triangles`, it also accepts only triangle faces (the test of `check_triangle_mesh()`)
/// in the same walk, which reads each face's halfedges anyway: at each non-border halfedge h with
/// n = next(h), it asks n != h and next(n) == prev(h). Since next(prev(h)) == h in a halfedge
/// graph, next(next(h)) == prev(h) says next^3(h) == h: the face cycle has 1 or 3 halfedges, and
/// n != h excludes 1. The walks cover every halfedge in use, so every face is tested. Where the
/// walk reads next(n), the next step reads the record of n's opposite, stored next to it in a
/// `CGAL::Surface_mesh`: at 1M faces this costs about as much as the manifold walk alone, while
/// `check_triangle_mesh()` followed by `check_manifold()` reads all halfedges twice.
///
/// Two walks at a time. Each step of a walk loads the record of the halfedge the previous step
/// found, so that one walk is a chain of dependent loads that keeps the processor waiting; two
/// vertices' walks interleaved give it two independent chains. A walk that does not come back to
/// its first halfedge (a corrupt `next`) is stopped once more halfedges were seen than the mesh
/// has.
template <bool also_triangles = false, class PolygonMesh>
bool is_quickly_seen_manifold(const PolygonMesh& pm)
{
  using halfedge_descriptor = typename boost::graph_traits<PolygonMesh>::halfedge_descriptor;
  const halfedge_descriptor null = boost::graph_traits<PolygonMesh>::null_halfedge();
  const auto vertex_range = vertices(pm);
  auto next_vertex = vertex_range.begin();
  const auto vertices_end = vertex_range.end();
  const std::size_t halfedges_in_use = number_of_halfedges_in_use(pm);
  std::size_t halfedges_seen = 0;

  struct Walk
  {
    halfedge_descriptor h, first;
    int borders;
  };
  enum class Started { none_left, no_halfedge, walking };
  // the walk around the next vertex of `vertices(pm)`
  auto start = [&](Walk& w) {
    if (next_vertex == vertices_end)
      return Started::none_left;
    const halfedge_descriptor first = halfedge(*next_vertex++, pm);
    w = Walk{first, first, 0};
    return first == null ? Started::no_halfedge : Started::walking;
  };
  // one halfedge of the walk; false when the mesh is rejected
  auto step = [&](Walk& w) {
    const halfedge_descriptor h = w.h, n = next(h, pm);
    if (is_border(h, pm)) {
      if (++w.borders > 1 || is_border(opposite(h, pm), pm))
        return false;
    } else if (also_triangles && (n == h || next(n, pm) != prev(h, pm))) {
      return false;
    }
    ++halfedges_seen;
    w.h = opposite(n, pm);
    return true;
  };
  // walk `w` alone over the vertices left; `at_end` says that it has come back to its first
  // halfedge (a walk just started is at its first halfedge too, but has not walked)
  auto walk_alone = [&](Walk& w, bool at_end) {
    for (;;) {
      if (at_end) {
        const Started s = start(w);
        if (s != Started::walking)
          return s == Started::none_left && halfedges_seen == halfedges_in_use;
      }
      if (!step(w) || halfedges_seen > halfedges_in_use)
        return false;
      at_end = w.h == w.first;
    }
  };

  Walk a, b;
  switch (start(a)) {
  case Started::no_halfedge: return false;
  case Started::none_left: return halfedges_in_use == 0; // no vertex
  case Started::walking: break;
  }
  switch (start(b)) {
  case Started::no_halfedge: return false;
  case Started::none_left: return walk_alone(a, false);
  case Started::walking: break;
  }
  for (;;) {
    if (!step(a) || !step(b) || halfedges_seen > halfedges_in_use)
      return false;
    const bool a_at_end = a.h == a.first, b_at_end = b.h == b.first;
    if (a_at_end) {
      const Started s = start(a);
      if (s == Started::no_halfedge)
        return false;
      if (s == Started::none_left)
        return walk_alone(b, b_at_end);
    }
    if (b_at_end) {
      const Started s = start(b);
      if (s == Started::no_halfedge)
        return false;
      if (s == Started::none_left)
        return walk_alone(a, false); // a walks on (or has just started)
    }
  }
}

/// Vertices with more than one fan, in the order of `vertices(pm)`.
template <class PolygonMesh>
std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>
non_manifold_vertices(const PolygonMesh& pm, const Vertex_fans<PolygonMesh>& fans)
{
  auto vim = CGAL::get_initialized_vertex_index_map(pm);
  std::vector<int> fan_count(num_vertices(pm), 0);
  for (auto h : fans.representatives)
    ++fan_count[get(vim, target(h, pm))];
  std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor> result;
  for (auto v : vertices(pm))
    if (fan_count[get(vim, v)] > 1)
      result.push_back(v);
  return result;
}

/// Labels the faces by connected component (faces sharing an edge), numbering the components in
/// the order of their first face in `faces(pm)`. Returns the number of components.
template <class PolygonMesh, class FaceIndexMap>
std::size_t label_face_components(const PolygonMesh& pm, const FaceIndexMap& fim,
                                  std::vector<std::size_t>& component)
{
  constexpr std::size_t unset = std::numeric_limits<std::size_t>::max();
  component.assign(num_faces(pm), unset);
  std::size_t count = 0;
  std::vector<typename boost::graph_traits<PolygonMesh>::face_descriptor> stack;
  for (auto seed : faces(pm)) {
    if (component[get(fim, seed)] != unset)
      continue;
    component[get(fim, seed)] = count;
    stack.assign(1, seed);
    while (!stack.empty()) {
      auto f = stack.back();
      stack.pop_back();
      for (auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm)) {
        auto g = face(opposite(h, pm), pm);
        if (g != boost::graph_traits<PolygonMesh>::null_face() && component[get(fim, g)] == unset) {
          component[get(fim, g)] = count;
          stack.push_back(g);
        }
      }
    }
    ++count;
  }
  return count;
}

/// The face on either side of `h` that is not null (null only for a dangling edge).
template <class PolygonMesh>
typename boost::graph_traits<PolygonMesh>::face_descriptor
some_incident_face(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                   const PolygonMesh& pm)
{
  return is_border(h, pm) ? face(opposite(h, pm), pm) : face(h, pm);
}

template <class Summary, class PolygonMesh, class NamedParameters>
void collect_boundary_cycles(const PolygonMesh& pm, const NamedParameters& np,
                             const std::vector<std::size_t>& face_component, Summary& summary)
{
  auto vpm = vertex_point_map(pm, np);
  auto gt = geom_traits<PolygonMesh>(np);
  auto fim = CGAL::get_initialized_face_index_map(pm, np);
  auto him = CGAL::get_initialized_halfedge_index_map(pm);
  std::vector<bool> visited(num_halfedges(pm), false);
  for (auto h : halfedges(pm)) {
    if (!is_border(h, pm) || visited[get(him, h)] || is_border(opposite(h, pm), pm))
      continue;
    typename decltype(summary.boundaries)::value_type cycle;
    cycle.component = face_component[get(fim, face(opposite(h, pm), pm))];
    auto g = h;
    do {
      visited[get(him, g)] = true;
      cycle.halfedges.push_back(g);
      cycle.length += std::sqrt(CGAL::to_double(gt.compute_squared_distance_3_object()(
          get(vpm, source(g, pm)), get(vpm, target(g, pm)))));
      g = next(g, pm);
    } while (g != h);
    summary.boundaries.push_back(std::move(cycle));
  }
  std::stable_sort(summary.boundaries.begin(), summary.boundaries.end(),
                   [](const auto& a, const auto& b) { return a.component < b.component; });
}

/// The summary of `pm`. `seen_manifold` says that `is_quickly_seen_manifold(pm)` holds (the
/// caller has checked it): every vertex is then one fan with a face and every edge has a face, so
/// the vertices are counted per component from their halfedges directly, without the walk of
/// `vertex_fans()` and its arrays, and on a connected mesh the vertices and edges are simply
/// counted (the loops reading a face per vertex and per edge were half of the summary's time at
/// 1M faces).
template <class Summary, class PolygonMesh, class NamedParameters>
Summary compute_topology_summary(const PolygonMesh& pm, const NamedParameters& np,
                                 bool seen_manifold = false)
{
  Summary summary;
  summary.vertices = num_vertices(pm);
  summary.edges = num_edges(pm);
  summary.faces = num_faces(pm);

  auto fim = CGAL::get_initialized_face_index_map(pm, np);
  std::vector<std::size_t> face_component;
  summary.components.resize(label_face_components(pm, fim, face_component));

  for (auto f : faces(pm)) {
    ++summary.components[face_component[get(fim, f)]].faces;
    if (face_degree(f, pm) != 3)
      ++summary.non_triangle_faces;
    else if (is_degenerate_triangle(f, pm, np))
      summary.degenerate_faces.push_back(f);
  }
  const auto null_face = boost::graph_traits<PolygonMesh>::null_face();
  if (seen_manifold && summary.components.size() == 1) {
    // every vertex and every edge has a face, hence is in the one component: counted without
    // reading the faces around them
    summary.components[0].vertices = std::size_t(std::distance(vertices(pm).begin(), vertices(pm).end()));
    summary.components[0].edges = std::size_t(std::distance(edges(pm).begin(), edges(pm).end()));
  } else {
    if (seen_manifold) {
      for (auto v : vertices(pm))
        ++summary.components[face_component[get(fim, some_incident_face(halfedge(v, pm), pm))]].vertices;
    } else {
      for (auto v : vertices(pm))
        if (halfedge(v, pm) == boost::graph_traits<PolygonMesh>::null_halfedge())
          ++summary.isolated_vertices;
      const auto fans = vertex_fans(pm);
      for (auto h : fans.representatives) {
        auto f = some_incident_face(h, pm);
        if (f != null_face)
          ++summary.components[face_component[get(fim, f)]].vertices;
      }
      summary.non_manifold_vertices = non_manifold_vertices(pm, fans);
    }
    for (auto e : edges(pm)) {
      auto f = some_incident_face(halfedge(e, pm), pm);
      if (f != null_face)
        ++summary.components[face_component[get(fim, f)]].edges;
    }
  }

  collect_boundary_cycles(pm, np, face_component, summary);
  for (const auto& cycle : summary.boundaries)
    ++summary.components[cycle.component].boundaries;

  for (auto& c : summary.components) {
    c.euler_characteristic = long(c.vertices) - long(c.edges) + long(c.faces);
    c.genus = (2 - c.euler_characteristic - long(c.boundaries)) / 2;
    summary.euler_characteristic += c.euler_characteristic;
    summary.genus += c.genus;
  }
  return summary;
}

} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TOPOLOGY_IMPL_H
