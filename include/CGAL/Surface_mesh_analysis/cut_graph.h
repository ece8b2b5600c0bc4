// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_CUT_GRAPH_H
#define CGAL_SURFACE_MESH_ANALYSIS_CUT_GRAPH_H

/// \file cut_graph.h
/// Cut graphs (thesis Sections 4.8.2 and 4.9): a set of edges along which a connected orientable
/// surface of genus g with b boundaries, cut open, becomes one topological disk. Two methods:
///  - `Cut_method::reeb_meridians` (Section 4.9.1): the g handles are cut along meridians, iso-
///    contours of a scalar field on the arcs of its Reeb graph, inserted exactly into the mesh
///    and accepted only when the cut keeps the surface connected and lowers its genus by one;
///    the 2g + b boundaries of the genus-0 surface are then joined by shortest link paths;
///  - `Cut_method::shortest_loops`: the greedy shortest system of loops (Erickson and
///    Whittlesey 2005) by tree-cotree on the surface with every boundary capped, pruned; the
///    edges are edges of the input, so no vertex is created.
/// Every result is checked exactly (combinatorially) before it is returned: the surface cut
/// along the cut graph is one disk. The Reeb method falls back to the loops when it cannot place
/// g meridians, and says so (`Cut_graph::fallback_reason`). Either cut may then be shortened
/// on the edges of the mesh (`Cut_graph_options::shorten`), branch by branch, keeping it a cut
/// graph (internal/cut_graph/shortening.h).

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/cut_graph/components.h>
#include <CGAL/Surface_mesh_analysis/internal/cut_graph/reeb_meridians.h>
#include <CGAL/Surface_mesh_analysis/internal/cut_graph/shortening.h>
#include <CGAL/Surface_mesh_analysis/internal/cut_graph/shortest_loops.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/cut_mesh.h>
#include <CGAL/Surface_mesh_analysis/patch_parameterization.h>
#include <CGAL/Surface_mesh_analysis/scalar_fields.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// How the handles of the surface are cut.
enum class Cut_method {
  reeb_meridians, ///< meridians of the Reeb graph's arcs (Section 4.9.1), then link paths
  shortest_loops  ///< greedy shortest system of loops, tree-cotree (Erickson-Whittlesey 2005)
};

/// A short stable name of a cut method, as the CLI spells it.
/// \ingroup PkgSmaCutGraph
/// \param m the method
/// \returns "reeb" or "loops"
inline const char* to_string(Cut_method m)
{
  return m == Cut_method::reeb_meridians ? "reeb" : "loops";
}

/// How the boundaries of the genus-0 surface left by the meridians are joined into one
/// (Section 4.7, "Joining boundary components", and the schemas of Section 4.9.2).
enum class Boundary_link {
  tree,            ///< the pruned shortest-path tree of the capped surface: links may branch anywhere
  no_bifurcations, ///< shortest paths, one at a time, each from a boundary already joined (never from a link) to the nearest other boundary
  source_point,    ///< shortest paths, one at a time, all from one vertex of the longest boundary
  /// As `parameterize_patch()` joins them (Section 4.7), with `Cut_graph_options::patch_links`:
  /// at each step the surface cut so far is mapped with the longest boundary (then the joined
  /// ones) on the domain and the others free, and a link joins it to the nearest boundary: the
  /// minimal straight segment of that map, inserted exactly (new vertices), or a Dijkstra path
  /// weighted by length and stretch (λ). The meridians are one boundary on each side. Links
  /// that fail (with `Link_mode::source_point`, Dijkstra paths from one vertex can find every
  /// edge there used) leave the component to the tree, with the reason in `fallback_reason`.
  patch_links
};

/// Options of `compute_cut_graph()` and of the global parameterization.
struct Cut_graph_options
{
  /// The method; the loops are the fallback of the meridians.
  Cut_method method = Cut_method::shortest_loops;
  /// `Cut_method::reeb_meridians`: a field per vertex (by vertex index of the input); empty:
  /// the harmonic field between two far-apart vertices of each component
  /// (`harmonic_field_between_far_vertices()`).
  std::vector<double> field;
  /// `Cut_method::reeb_meridians`: the meridian of an arc is its shortest candidate contour
  /// (true) or the contour at the middle of its value range (false, the default: its map is the
  /// less stretched on eight.off, knot1.off and femur.off, for a cut at most 2 % longer).
  bool shortest_meridian = false;
  /// `Cut_method::reeb_meridians`: how the 2g + b boundaries are joined. (The loops join them
  /// by their own tree.)
  Boundary_link link = Boundary_link::tree;
  /// `Cut_method::reeb_meridians` with `Boundary_link::tree`: the cut also reaches the field's
  /// two poles (its lowest and highest vertices: for the default harmonic field, two far ends of
  /// the shape), each by the shortest path to the links or a boundary. A convex border then
  /// opens the shape at both far ends instead of compressing them into the middle of the disk
  /// (elephant.off without stretch branches: L² stretch 637 → 35, cut 2.21 → 2.56 diagonals;
  /// eight.off and knot1.off: more stretched). Off by default.
  bool link_poles = false;
  /// `Boundary_link::patch_links`: the link mode (bifurcations, none, source point: the first
  /// vertex of the longest boundary), the link method (straight segment or Dijkstra, and its
  /// lambda) and the weights and border of the maps of the steps. `outer_boundary` is not read.
  Patch_options patch_links;
  /// `Cut_method::shortest_loops`: roots of the shortest-path tree tried (the shortest cut is
  /// kept), in [1, 64]; on a bordered surface the roots are the boundaries.
  std::size_t loop_roots = 4;
  /// Both methods: the cut is then shortened on the edges of the mesh, keeping it a cut graph
  /// (no vertex created): each branch between two branching points or boundaries is replaced
  /// by the shortest path joining the two boundaries of the annulus the surface becomes when
  /// the branch is uncut, when that path is strictly shorter, in passes until none is (at most
  /// 8). Meridians partly replaced become branches; dangling branches (`link_poles`) are kept.
  /// The shortened cut may branch where `Boundary_link::no_bifurcations` or `source_point`
  /// did not. Off by default.
  bool shorten = false;
};

/// What a curve of a cut graph is.
enum class Cut_curve_kind {
  meridian, ///< a closed meridian of a handle (reeb_meridians)
  branch    ///< a path of the cut graph between two of its branching points or boundaries
};

/// A cut graph of a mesh, computed by `compute_cut_graph()`.
///
/// \tparam Kernel the kernel of the points of `mesh`
template <class Kernel>
struct Cut_graph
{
  /// The mesh type of `mesh`.
  using Mesh = CGAL::Surface_mesh<typename Kernel::Point_3>;
  /// Vertex of `mesh`.
  using vertex_descriptor = typename Mesh::Vertex_index;
  /// Edge of `mesh`.
  using edge_descriptor = typename Mesh::Edge_index;
  /// Face of `mesh`.
  using face_descriptor = typename Mesh::Face_index;
  /// Index meaning "none" in the origin maps.
  static constexpr std::size_t npos = std::size_t(-1);

  /// One curve of the cut graph.
  struct Curve
  {
    Cut_curve_kind kind = Cut_curve_kind::branch; ///< meridian or branch
    std::vector<vertex_descriptor> vertices; ///< its vertices in order (closed: first not repeated)
    std::vector<typename Kernel::Point_3> polyline; ///< their points
    bool closed = false;                     ///< a closed curve (a meridian, a loop)
    double length = 0;                       ///< 3D length
  };

  /// One connected component of the input and its cut.
  struct Component
  {
    std::size_t genus = 0;       ///< genus of the component
    std::size_t boundaries = 0;  ///< its boundary cycles
    Cut_method method = Cut_method::shortest_loops; ///< the method that produced its cut
    std::string fallback_reason; ///< non-empty when the requested method failed: why
    std::size_t meridians = 0;   ///< meridians cut (reeb_meridians), whole after any shortening
    /// Branches added by `parameterize_surface()` to lower the stretch of the map
    /// (`Global_parameterization_options::stretch_branches`); 0 from `compute_cut_graph()`.
    std::size_t stretch_branches = 0;
    /// `Boundary_link::patch_links` with straight segments: the links that could not be straight
    /// and were found by Dijkstra (`Patch_step::fallback_reason` says when this happens).
    std::size_t dijkstra_fallback_links = 0;
    double length = 0;           ///< 3D length of its cut edges
    /// Branches of the cut replaced by shorter paths (`Cut_graph_options::shorten`); 0 without it.
    std::size_t shortened_branches = 0;
  };

  /// The input with the meridians inserted (a copy of the input for `shortest_loops`), not cut;
  /// its components follow one another, each with its vertices in input order.
  Mesh mesh;
  std::vector<std::size_t> vertex_origin; ///< mesh vertex -> input vertex index, `npos` if created
  std::vector<std::size_t> face_origin;   ///< mesh face -> input face index
  std::vector<std::size_t> face_component;///< mesh face -> index in `components`
  std::vector<edge_descriptor> cut_edges; ///< the cut graph: edges of `mesh` (border edges excluded)
  /// For each cut edge, the faces on its two sides (the two copies of the edge after cutting).
  std::vector<std::array<face_descriptor, 2>> cut_sides;
  std::vector<Curve> curves;              ///< meridians and branches, covering `cut_edges` once
  std::vector<Component> components;     ///< per connected component
  double length = 0;                      ///< total 3D length of `cut_edges`
};

namespace internal {
namespace cut_graph {

template <class Mesh>
std::vector<double> edge_lengths(const Mesh& m)
{
  std::vector<double> length(m.number_of_edges());
  for (auto e : m.edges())
    length[std::size_t(e)] = std::sqrt(CGAL::to_double(
        CGAL::squared_distance(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1)))));
  return length;
}

/// True when the cut surface `d` is one topological disk (exact: counts and connectivity).
template <class K>
bool is_one_disk(const parameterization::Cut_mesh<K>& d)
{
  return is_sphere_with_holes(topology_summary(d.mesh), 1);
}

/// Splits the cut edges of one component into curves: maximal paths whose inner vertices have
/// cut degree 2 and lie on no boundary (`cut_branches()`); a cycle without such a vertex is one
/// closed curve.
template <class K>
void add_branches(const CGAL::Surface_mesh<typename K::Point_3>& m, const std::vector<char>& cut,
                  std::vector<typename Cut_graph<K>::Curve>& curves, std::size_t vertex_offset)
{
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
  using Curve = typename Cut_graph<K>::Curve;
  const auto add_curve = [&](const std::vector<typename Mesh::Halfedge_index>& path) {
    Curve c;
    c.vertices.push_back(m.source(path.front()));
    for (auto h : path) {
      c.length += std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h)))));
      if (m.target(h) == c.vertices.front())
        c.closed = true;
      else
        c.vertices.push_back(m.target(h));
    }
    for (auto v : c.vertices)
      c.polyline.push_back(m.point(v));
    for (auto& v : c.vertices)
      v = typename Mesh::Vertex_index(typename Mesh::size_type(std::size_t(v) + vertex_offset));
    curves.push_back(std::move(c));
  };
  std::vector<char> left = cut; // the cycles without a node are what the branches leave
  for (const auto& path : cut_branches(m, cut)) {
    add_curve(path);
    for (auto h : path)
      left[std::size_t(m.edge(h))] = 0;
  }
  for (auto e : m.edges()) {
    if (!left[std::size_t(e)])
      continue;
    std::vector<typename Mesh::Halfedge_index> cycle;
    for (auto h = m.halfedge(e); left[std::size_t(m.edge(h))];) {
      left[std::size_t(m.edge(h))] = 0;
      cycle.push_back(h);
      for (auto g : CGAL::halfedges_around_source(m.target(h), m))
        if (left[std::size_t(m.edge(g))]) {
          h = g;
          break;
        }
    }
    add_curve(cycle);
  }
}

/// The cut of one connected component, on its own mesh.
template <class K>
struct Component_cut
{
  CGAL::Surface_mesh<typename K::Point_3> mesh; ///< the component, refined by the meridians
  std::vector<std::size_t> vertex_origin;       ///< mesh vertex -> component vertex, npos if created
  std::vector<std::size_t> face_origin;         ///< mesh face -> component face
  std::vector<char> cut;                        ///< per edge of `mesh`
  parameterization::Cut_mesh<K> disk;           ///< `mesh` cut along `cut`: one disk
  std::vector<typename Cut_graph<K>::Curve> meridians; ///< closed meridians, on `mesh`
  typename Cut_graph<K>::Component record;
};

/// The shortest-loop cut of a connected mesh, verified.
template <class K>
Component_cut<K> loop_cut_component(const CGAL::Surface_mesh<typename K::Point_3>& m,
                                    const Cut_graph_options& options, std::size_t index)
{
  Component_cut<K> c;
  c.mesh = m;
  c.vertex_origin.resize(m.number_of_vertices());
  std::iota(c.vertex_origin.begin(), c.vertex_origin.end(), std::size_t(0));
  c.face_origin.resize(m.number_of_faces());
  std::iota(c.face_origin.begin(), c.face_origin.end(), std::size_t(0));
  const Loop_cut loops = shortest_loop_cut(m, edge_lengths(m), options.loop_roots);
  c.cut = loops.cut_edge;
  c.record.method = Cut_method::shortest_loops;
  c.record.length = loops.length;
  c.disk = cut_along<K>(c.mesh, c.cut);
  if (!is_one_disk(c.disk))
    throw_input_error(Error_kind::wrong_topology, "compute_cut_graph: the shortest-loop cut of ",
                      "component ", index, " does not open it into one disk (",
                      "a non-manifold configuration the entry checks missed)");
  return c;
}

/// The field of the Reeb method on one component: the user's values, or the harmonic field
/// between two far-apart vertices.
template <class K>
std::vector<double> component_field(const Component_mesh<typename K::Point_3>& part,
                                    const Cut_graph_options& options)
{
  std::vector<double> field(part.mesh.number_of_vertices(), 0.);
  if (!options.field.empty()) {
    for (std::size_t v = 0; v < field.size(); ++v)
      field[v] = options.field[part.vertex_origin[v]];
    return field;
  }
  harmonic_field_between_far_vertices(part.mesh, CGAL::make_property_map(field));
  return field;
}

/// The vertex of `m` where `field` is smallest (or largest), the smallest index among ties.
inline std::size_t extreme_vertex(const std::vector<double>& field, bool largest)
{
  std::size_t best = 0;
  for (std::size_t v = 1; v < field.size(); ++v)
    if (largest ? field[v] > field[best] : field[v] < field[best])
      best = v;
  return best;
}

/// The cut of `m` (genus 0 after the meridians) joining its boundaries: the pruned shortest-path
/// tree of the capped surface; on a closed sphere, the shortest path between the field's poles.
template <class K>
std::vector<char> link_cut(const CGAL::Surface_mesh<typename K::Point_3>& m, const std::vector<double>& field,
                           const Cut_graph_options& options)
{
  if (!topology_summary(m).is_closed())
    return shortest_loop_cut(m, edge_lengths(m), options.loop_roots).cut_edge;
  const Capped_graph g = capped_graph(m, edge_lengths(m));
  const Shortest_path_tree t = shortest_path_tree(g, extreme_vertex(field, false));
  std::vector<char> cut(m.number_of_edges(), 0);
  for (std::size_t e : tree_path(g, t, extreme_vertex(field, true)))
    cut[e] = 1;
  return cut;
}

/// Adds to `cut` the shortest path from vertex `target` of `m` to the nearest vertex on a cut edge
/// or on the border (nothing when `target` is on one): the path's inner vertices are on neither,
/// so the surface cut along it stays a disk when it was one. False when no such vertex is
/// reachable.
template <class Mesh>
bool add_shortest_branch(const Mesh& m, const std::vector<double>& length, std::vector<char>& cut,
                         typename Mesh::Vertex_index target)
{
  std::vector<char> on_cut(m.number_of_vertices(), 0);
  for (auto e : m.edges())
    if (cut[std::size_t(e)] || m.is_border(e))
      for (int i = 0; i < 2; ++i)
        on_cut[std::size_t(m.vertex(e, i))] = 1;
  if (on_cut[std::size_t(target)])
    return true;
  std::vector<double> distance(m.number_of_vertices(), std::numeric_limits<double>::infinity());
  std::vector<typename Mesh::Halfedge_index> reached_by(m.number_of_vertices(), Mesh::null_halfedge());
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  distance[std::size_t(target)] = 0;
  queue.push({0., std::size_t(target)});
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > distance[i])
      continue;
    const typename Mesh::Vertex_index v{typename Mesh::size_type(i)};
    if (on_cut[i]) { // the first cut vertex popped: every earlier vertex of its path is off the cut
      for (auto x = v; x != target;) {
        const auto h = reached_by[std::size_t(x)];
        cut[std::size_t(m.edge(h))] = 1;
        x = m.source(h);
      }
      return true;
    }
    for (auto h : CGAL::halfedges_around_source(v, m)) {
      const std::size_t w = std::size_t(m.target(h));
      const double dw = d + length[std::size_t(m.edge(h))];
      if (dw < distance[w]) {
        distance[w] = dw;
        reached_by[w] = h;
        queue.push({dw, w});
      }
    }
  }
  return false;
}

/// Links joining the k boundaries of the genus-0 surface `m` one at a time by shortest paths
/// (`Boundary_link::no_bifurcations` or `source_point`): each path runs through vertices on no
/// boundary and no earlier link, from the allowed sources to the nearest vertex of a boundary not
/// yet joined. Empty when some boundary cannot be reached that way.
template <class K>
std::vector<char> chained_links(const CGAL::Surface_mesh<typename K::Point_3>& m, Boundary_link mode)
{
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
  using Vertex = typename Mesh::Vertex_index;
  const auto boundaries = topology_summary(m).boundaries;
  std::vector<char> cut(m.number_of_edges(), 0);
  if (boundaries.size() < 2)
    return cut;
  const std::vector<double> length = edge_lengths(m);
  std::vector<std::size_t> boundary_of(m.number_of_vertices(), npos);
  std::size_t outer = 0;
  for (std::size_t b = 0; b < boundaries.size(); ++b) {
    for (auto h : boundaries[b].halfedges)
      boundary_of[std::size_t(m.source(h))] = b;
    if (boundaries[b].length > boundaries[outer].length)
      outer = b;
  }
  std::vector<char> joined(boundaries.size(), 0), on_link(m.number_of_vertices(), 0);
  joined[outer] = 1;
  const Vertex source = m.source(boundaries[outer].halfedges.front());
  for (std::size_t step = 1; step < boundaries.size(); ++step) {
    // Dijkstra from the sources; only free vertices are passed through.
    std::vector<double> distance(m.number_of_vertices(), std::numeric_limits<double>::infinity());
    std::vector<typename Mesh::Halfedge_index> reached_by(m.number_of_vertices(), Mesh::null_halfedge());
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    for (auto v : m.vertices()) {
      const std::size_t b = boundary_of[std::size_t(v)];
      const bool is_source = mode == Boundary_link::source_point ? v == source
                                                                 : b != npos && joined[b] && !on_link[std::size_t(v)];
      if (is_source) {
        distance[std::size_t(v)] = 0;
        queue.push({0., std::size_t(v)});
      }
    }
    Vertex target = Mesh::null_vertex();
    while (!queue.empty()) {
      const auto [d, i] = queue.top();
      queue.pop();
      const Vertex v{typename Mesh::size_type(i)};
      if (d > distance[i])
        continue;
      const std::size_t b = boundary_of[i];
      if (b != npos && !joined[b]) {
        target = v;
        break;
      }
      const bool starts_here = reached_by[i] == Mesh::null_halfedge();
      if (!starts_here && (b != npos || on_link[i]))
        continue; // a joined boundary or a link: not passed through
      for (auto h : CGAL::halfedges_around_source(v, m)) {
        const std::size_t w = std::size_t(m.target(h));
        const double dw = d + length[std::size_t(m.edge(h))];
        if (dw < distance[w] && !(starts_here && boundary_of[w] == b && b != npos && joined[b])) {
          distance[w] = dw;
          reached_by[w] = h;
          queue.push({dw, w});
        }
      }
    }
    if (target == Mesh::null_vertex())
      return {};
    joined[boundary_of[std::size_t(target)]] = 1;
    for (Vertex v = target; reached_by[std::size_t(v)] != Mesh::null_halfedge();) {
      const auto h = reached_by[std::size_t(v)];
      cut[std::size_t(m.edge(h))] = 1;
      on_link[std::size_t(v)] = 1;
      v = m.source(h);
      on_link[std::size_t(v)] = v != source || mode != Boundary_link::source_point;
    }
  }
  return cut;
}

/// The record of a Reeb-meridian cut: method, meridians, length.
template <class K>
Component_cut<K> finished_meridian_cut(Component_cut<K> c, std::size_t meridians)
{
  c.record.method = Cut_method::reeb_meridians;
  c.record.meridians = meridians;
  const std::vector<double> length = edge_lengths(c.mesh);
  for (std::size_t e = 0; e < c.cut.size(); ++e)
    if (c.cut[e])
      c.record.length += length[e];
  return c;
}

/// The closed curves made by the preset seams of `r` (disjoint simple cycles: the meridians).
template <class K>
std::vector<typename Cut_graph<K>::Curve> preset_cycles(const parameterization::Refined_mesh<K>& r)
{
  const auto& m = r.mesh;
  std::vector<typename Cut_graph<K>::Curve> cycles;
  std::vector<char> traced(m.number_of_edges(), 0);
  for (auto e : m.edges()) {
    if (!r.preset[e] || traced[std::size_t(e)])
      continue;
    typename Cut_graph<K>::Curve curve;
    curve.kind = Cut_curve_kind::meridian;
    curve.closed = true;
    for (auto h = m.halfedge(e); !traced[std::size_t(m.edge(h))];) {
      traced[std::size_t(m.edge(h))] = 1;
      curve.vertices.push_back(m.source(h));
      curve.polyline.push_back(m.point(m.source(h)));
      curve.length += std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h)))));
      for (auto g : CGAL::halfedges_around_source(m.target(h), m))
        if (r.preset[m.edge(g)] && m.edge(g) != m.edge(h)) {
          h = g;
          break;
        }
    }
    cycles.push_back(std::move(curve));
  }
  return cycles;
}

/// The refined mesh R of the patch links: the component with its meridians as preset seams and
/// the longest loop of the genus-0 surface they bound marked outer. Returns the number of loops
/// (0 for a closed sphere).
template <class K>
std::size_t prepare_patch_links(const CGAL::Surface_mesh<typename K::Point_3>& m, const std::vector<char>& meridian_edges,
                         parameterization::Refined_mesh<K>& r, typename parameterization::Refined_mesh<K>::vertex_descriptor& source)
{
  const auto to_r = parameterization::copy_into_refined_mesh(m, get(CGAL::vertex_point, m), get(CGAL::vertex_index, m),
                                                             get(CGAL::face_index, m), r);
  for (auto e : m.edges())
    if (meridian_edges[std::size_t(e)]) {
      const auto er = r.mesh.edge(r.mesh.halfedge(to_r[std::size_t(m.vertex(e, 0))], to_r[std::size_t(m.vertex(e, 1))]));
      r.seam[er] = r.preset[er] = true;
    }
  const auto d = parameterization::cut_refined_mesh(r);
  const auto loops = topology_summary(d.mesh).boundaries;
  if (loops.empty())
    return 0;
  std::size_t outer = 0;
  for (std::size_t l = 1; l < loops.size(); ++l)
    if (loops[l].length > loops[outer].length)
      outer = l;
  for (auto b : loops[outer].halfedges)
    r.outer[parameterization::refined_halfedge(r, d, d.mesh.opposite(b))] = true;
  source = d.to_refined[std::size_t(d.mesh.source(loops[outer].halfedges.front()))];
  return loops.size();
}

/// The Reeb cut whose 2g + b boundaries are joined as `parameterize_patch()` joins them
/// (`Boundary_link::patch_links`), into `c`. False, with the reason in `failure` when there is
/// one, when the component is to be joined by the tree instead: a closed sphere (nothing to
/// join), or links that failed.
template <class K>
bool patch_link_cut(const Meridian_cuts<K>& cuts, const std::vector<char>& meridian_edges,
                    const Patch_options& options, Component_cut<K>& c, std::string& failure)
{
  const char* caller = "compute_cut_graph";
  parameterization::Refined_mesh<K> r;
  typename parameterization::Refined_mesh<K>::vertex_descriptor source;
  const std::size_t loops = prepare_patch_links(cuts.mesh, meridian_edges, r, source);
  if (loops == 0)
    return false;
  Patch_parameterization<K> steps;
  try {
    internal::Progress_reporter silent(Progress_callback(), 1, caller);
    parameterization::join_loops(r, options, source, loops, false, silent, steps, caller);
  } catch (const Internal_error& e) {
    failure = std::string("the patch links failed (") + e.what() + "); joined by a tree";
    return false;
  }
  Component_cut<K> result;
  result.cut.assign(r.mesh.number_of_edges(), 0);
  for (auto e : r.mesh.edges())
    result.cut[std::size_t(e)] = r.seam[e];
  for (auto v : r.mesh.vertices())
    result.vertex_origin.push_back(std::size_t(v) < cuts.vertex_origin.size() ? cuts.vertex_origin[std::size_t(v)] : npos);
  for (auto f : r.mesh.faces())
    result.face_origin.push_back(cuts.face_origin[r.origin[f]]);
  result.meridians = preset_cycles(r);
  result.record.dijkstra_fallback_links = steps.fallback_links;
  parameterization::remove_refined_properties(r);
  result.mesh = std::move(r.mesh);
  result.disk = cut_along<K>(result.mesh, result.cut);
  if (!is_one_disk(result.disk)) {
    failure = "the patch links did not open the component into one disk; joined by a tree";
    return false;
  }
  c = std::move(result);
  return true;
}

/// The Reeb-meridian cut of one component (Section 4.9.1), or an empty `mesh` and the reason
/// when it cannot be placed.
template <class K>
Component_cut<K> meridian_cut_component(const Component_mesh<typename K::Point_3>& part,
                                        const Cut_graph_options& options, std::size_t genus,
                                        std::string& failure)
{
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
  Component_cut<K> c;
  const std::vector<double> field = component_field<K>(part, options);
  if (std::all_of(field.begin(), field.end(), [&](double x) { return x == field.front(); }))
    throw_input_error(Error_kind::bad_parameter, "compute_cut_graph: the field is constant (",
                      field.front(), ") on a connected component; the Reeb meridians need a field "
                      "that varies");
  Meridian_cuts<K> cuts;
  if (genus > 0) {
    cuts = cut_handles_along_meridians<K>(part.mesh, field,
                                          options.shortest_meridian ? Meridian_level::shortest_contour
                                                                    : Meridian_level::middle_node,
                                          genus);
  } else {
    cuts.mesh = part.mesh;
    cuts.field = field;
    cuts.vertex_origin.resize(field.size());
    std::iota(cuts.vertex_origin.begin(), cuts.vertex_origin.end(), std::size_t(0));
    cuts.face_origin.resize(part.mesh.number_of_faces());
    std::iota(cuts.face_origin.begin(), cuts.face_origin.end(), std::size_t(0));
  }
  if (cuts.meridians.size() < genus) {
    failure = "the Reeb graph gave " + std::to_string(cuts.meridians.size()) + " of the " +
              std::to_string(genus) + " meridians";
    return c;
  }
  const Mesh& r = cuts.mesh;
  std::vector<char> meridian_edges(r.number_of_edges(), 0);
  for (const auto& meridian : cuts.meridians) {
    typename Cut_graph<K>::Curve curve;
    curve.kind = Cut_curve_kind::meridian;
    curve.closed = true;
    curve.length = meridian.length;
    for (auto h : meridian.halfedges) {
      meridian_edges[std::size_t(r.edge(h))] = 1;
      curve.vertices.push_back(r.source(h));
      curve.polyline.push_back(r.point(r.source(h)));
    }
    c.meridians.push_back(std::move(curve));
  }
  // Join the 2g + b boundaries of the genus-0 surface, then bring the links back onto r.
  const auto opened = cut_along<K>(r, meridian_edges);
  std::vector<double> opened_field(opened.mesh.number_of_vertices());
  for (std::size_t v = 0; v < opened_field.size(); ++v)
    opened_field[v] = cuts.field[std::size_t(opened.to_refined[v])];
  if (options.link == Boundary_link::patch_links &&
      patch_link_cut<K>(cuts, meridian_edges, options.patch_links, c, failure))
    return finished_meridian_cut(std::move(c), cuts.meridians.size());
  std::vector<char> links;
  if (options.link == Boundary_link::no_bifurcations || options.link == Boundary_link::source_point) {
    links = chained_links<K>(opened.mesh, options.link);
    if (links.empty())
      failure = "the links could not join every boundary without crossing; joined by a tree";
  }
  if (links.empty()) {
    links = link_cut<K>(opened.mesh, opened_field, options);
    if (options.link_poles) {
      const std::vector<double> opened_length = edge_lengths(opened.mesh);
      for (bool highest : {false, true}) {
        const typename Mesh::Vertex_index pole{typename Mesh::size_type(extreme_vertex(opened_field, highest))};
        add_shortest_branch(opened.mesh, opened_length, links, pole);
      }
    }
  }
  c.cut = meridian_edges;
  for (auto e : opened.mesh.edges())
    if (links[std::size_t(e)]) {
      const auto h = opened.mesh.halfedge(e);
      c.cut[std::size_t(r.edge(r.halfedge(opened.to_refined[std::size_t(opened.mesh.source(h))],
                                          opened.to_refined[std::size_t(opened.mesh.target(h))])))] = 1;
    }
  c.disk = cut_along<K>(r, c.cut);
  if (!is_one_disk(c.disk)) {
    failure = "the meridians and links did not open the component into one disk";
    return Component_cut<K>();
  }
  c.mesh = std::move(cuts.mesh);
  c.vertex_origin = std::move(cuts.vertex_origin);
  c.face_origin = std::move(cuts.face_origin);
  const std::size_t meridians = c.meridians.size();
  return finished_meridian_cut(std::move(c), meridians);
}

/// Shortens the cut of `c` (`Cut_graph_options::shorten`) and updates its disk, length and
/// meridians: a meridian with an edge no longer cut is dropped (its edges left become branches).
template <class K>
void shorten_component(Component_cut<K>& c, std::size_t index)
{
  const std::vector<double> length = edge_lengths(c.mesh);
  c.record.shortened_branches = shorten_cut<K>(c.mesh, length, c.cut);
  if (c.record.shortened_branches == 0)
    return;
  c.disk = cut_along<K>(c.mesh, c.cut);
  if (!is_one_disk(c.disk)) // shorten_cut checks every cut it keeps
    throw Internal_error("compute_cut_graph: the shortened cut of component " + std::to_string(index) +
                         " does not open it into one disk");
  c.record.length = 0;
  for (std::size_t e = 0; e < c.cut.size(); ++e)
    if (c.cut[e])
      c.record.length += length[e];
  const auto still_cut = [&](const typename Cut_graph<K>::Curve& curve) {
    for (std::size_t i = 0; i < curve.vertices.size(); ++i)
      if (!c.cut[std::size_t(c.mesh.edge(
              c.mesh.halfedge(curve.vertices[i], curve.vertices[(i + 1) % curve.vertices.size()])))])
        return false;
    return true;
  };
  c.meridians.erase(std::remove_if(c.meridians.begin(), c.meridians.end(),
                                   [&](const auto& curve) { return !still_cut(curve); }),
                    c.meridians.end());
  c.record.meridians = c.meridians.size();
}

/// The cut of one component by the requested method, with its topology recorded; the Reeb
/// method falls back to the loops, with the reason.
template <class K>
Component_cut<K> cut_component(const Component_mesh<typename K::Point_3>& part,
                               const Cut_graph_options& options, std::size_t index)
{
  const auto summary = topology_summary(part.mesh);
  const std::size_t genus = std::size_t(summary.genus);
  Component_cut<K> c;
  std::string failure;
  if (options.method == Cut_method::reeb_meridians)
    c = meridian_cut_component<K>(part, options, genus, failure);
  if (c.mesh.is_empty())
    c = loop_cut_component<K>(part.mesh, options, index);
  if (options.shorten)
    shorten_component(c, index);
  c.record.fallback_reason = failure;
  c.record.genus = genus;
  c.record.boundaries = summary.boundaries.size();
  return c;
}

/// Checks the options of `compute_cut_graph()` against the mesh.
inline void check_cut_options(const Cut_graph_options& options, std::size_t vertices, const char* caller)
{
  if (options.loop_roots < 1 || options.loop_roots > 64)
    throw_input_error(Error_kind::bad_parameter, caller, ": loop_roots = ", options.loop_roots,
                      " is not in [1, 64]");
  if (options.link == Boundary_link::patch_links)
    parameterization::check_patch_options(options.patch_links, caller);
  if (options.method != Cut_method::reeb_meridians || options.field.empty())
    return;
  if (options.field.size() != vertices)
    throw_input_error(Error_kind::bad_parameter, caller, ": the field has ", options.field.size(),
                      " values for ", vertices, " vertices");
  for (std::size_t i = 0; i < vertices; ++i)
    if (!std::isfinite(options.field[i]))
      throw_input_error(Error_kind::bad_parameter, caller, ": the field is ", options.field[i],
                        " at vertex ", i, "; a finite value is needed");
}

/// Appends the cut of one component to the result.
template <class K>
void append_cut(Cut_graph<K>& result, const Component_cut<K>& c, const Component_mesh<typename K::Point_3>& part)
{
  using Mesh = typename Cut_graph<K>::Mesh;
  const std::size_t offset = result.mesh.number_of_vertices();
  result.mesh.join(c.mesh);
  for (std::size_t v : c.vertex_origin)
    result.vertex_origin.push_back(v == npos ? npos : part.vertex_origin[v]);
  for (std::size_t f : c.face_origin) {
    result.face_origin.push_back(part.face_origin[f]);
    result.face_component.push_back(result.components.size());
  }
  const auto shifted = [&](typename Mesh::Vertex_index v) {
    return typename Mesh::Vertex_index(typename Mesh::size_type(std::size_t(v) + offset));
  };
  for (auto e : c.mesh.edges())
    if (c.cut[std::size_t(e)]) {
      const auto h = c.mesh.halfedge(e);
      const auto whole = result.mesh.halfedge(shifted(c.mesh.source(h)), shifted(c.mesh.target(h)));
      result.cut_edges.push_back(result.mesh.edge(whole));
      result.cut_sides.push_back({result.mesh.face(whole), result.mesh.face(result.mesh.opposite(whole))});
    }
  for (auto curve : c.meridians) {
    for (auto& v : curve.vertices)
      v = shifted(v);
    result.curves.push_back(curve);
  }
  std::vector<char> branches = c.cut;
  for (const auto& curve : c.meridians)
    for (std::size_t i = 0; i < curve.vertices.size(); ++i)
      branches[std::size_t(c.mesh.edge(c.mesh.halfedge(
          curve.vertices[i], curve.vertices[(i + 1) % curve.vertices.size()])))] = 0;
  add_branches<K>(c.mesh, branches, result.curves, offset);
  result.length += c.record.length;
  result.components.push_back(c.record);
}

} // namespace cut_graph
} // namespace internal

/// \name Cut graphs
/// @{

/// Computes a cut graph of every connected component of `tm`: cut along `Cut_graph::cut_edges`
/// (and its own border), each component becomes one topological disk. See the file's
/// description for the methods.
///
/// \ingroup PkgSmaCutGraph
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm an orientable manifold triangle mesh, closed or not, of any genus (not modified)
/// \param options the method and its parameters
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel\, also that of the result}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type of `vertex_point_map`\, deduced by `CGAL::Kernel_traits`}
///   \cgalParamNEnd
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the cut graph
/// \complexity `shortest_loops`: O(r n log n) for r = `options.loop_roots` roots
/// \throws Invalid_input the kinds of `check_surface_mesh()`; `bad_parameter` for options out of
///         range or a field that is not finite, of the wrong size or constant on a component
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Cut_graph<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
compute_cut_graph(const TriangleMesh& tm, const Cut_graph_options& options = Cut_graph_options(),
                  const NamedParameters& np = parameters::default_values())
{
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  namespace C = internal::cut_graph;
  const char* caller = "compute_cut_graph";
  internal::checked_topology_summary(tm, caller, Surface_requirements(), np);
  C::check_cut_options(options, num_vertices(tm), caller);
  const auto parts = C::split_components<typename K::Point_3>(
      tm, internal::vertex_point_map(tm, np), CGAL::get_initialized_vertex_index_map(tm, np),
      CGAL::get_initialized_face_index_map(tm, np));
  Cut_graph<K> result;
  for (std::size_t k = 0; k < parts.size(); ++k)
    C::append_cut(result, C::cut_component<K>(parts[k], options, k), parts[k]);
  return result;
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_CUT_GRAPH_H
