// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_CUT_GRAPH_REEB_MERIDIANS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_CUT_GRAPH_REEB_MERIDIANS_H

// Locating and cutting the topological handles of a surface along meridian loops: thesis
// Section 4.9.1 ("Locating and cutting topological handles"), the first step of the cut graph of
// Section 4.9. The cycles of the Reeb graph of a field f identify the handles; an iso-contour on
// an arc of a cycle is a meridian. Starting from the branching nodes, the arcs are walked; a
// contour on an arc is accepted when cutting the surface along it (and along the meridians
// accepted before) keeps the surface connected and lowers its genus by exactly one; otherwise it
// is discarded (a separating contour, or a spurious cycle of the Reeb graph caused by a boundary).
//
// Which Reeb graph. We use the exact PL Reeb graph (`pl_reeb_graph()`), not the extended Reeb
// graph by slicing (`extended_reeb_graph()`):
// - the PL graph is exact and leaves the mesh alone, and each arc lists the regular vertices of
//   its level-set component, which gives (below) a combinatorial way to find the contour
//   component of an arc at any level, without geometry;
// - the extended graph's contours live in a mesh sliced at many levels, which does not report the
//   origin of its new faces, so its contours cannot be carried to the mesh we return (which must
//   hold the accepted meridians only); its arcs also depend on the slicing resolution.
//
// Which component belongs to the arc (the identification). Let arc A go from node lo to node up
// and α lie strictly between vertex values with f(lo) < α < f(up). If a regular vertex a of A
// has f(a) > α and an edge (x, a) with f(x) < α, the crossing point p of that edge lies on A's
// component of f⁻¹(α): the segment [p, a] lies in the slab α ≤ f ≤ f(a), whose component through
// a is mapped by the quotient onto the segment of A between α and a (A has no node in that range),
// so p and A's point at level α are the same level-set component. The same holds upside down.
// When no regular vertex of A has a neighbour across any tried level (an arc between two adjacent
// critical vertices), the contours through the star of the lower (upper) node just above (below)
// its value are tried one by one: one of them is A's. The acceptance test makes every accepted
// meridian valid whatever the identification says; the identification only keeps the number of
// candidates small. On a bordered surface the contours of one arc may be closed at some levels
// and open (border to border) at others, because the PL graph merges the border critical points
// of degree 2 into the arcs: open ones are refused and the next level of the arc is tried.
//
// Exactness (doc/pages/developer.md: Exactness). Every level is chosen strictly between two values the field takes at
// vertices of the current mesh (input vertices and the vertices of the meridians already
// inserted), so contours never touch a vertex, insertion creates no zero-length edge and no
// zero-area face, and meridians at different levels are disjoint. Sides are comparisons of
// doubles; the acceptance test is combinatorial: face components across non-cut edges, and the
// Euler characteristic and boundary cycles of the cut surface.
//
// Which arcs. A contour on a bridge of the Reeb graph (an arc on no cycle, e.g. one ending at a
// terminal node) separates the surface, and one on a non-bridge arc does not (removing a point of
// a non-bridge arc leaves the graph connected, and the quotient map has connected fibres). So the
// walk skips the bridges of the graph minus the arcs already cut, recomputed after each cut.
//
// Cost. One PL Reeb graph, O((n + m) log m). Per arc, a few contour walks, each linear in the
// length of the contour (an open contour, border to border, is refused there, without insertion);
// per inserted candidate a copy of the mesh, one contour insertion and the combinatorial test,
// O(n). On a closed surface every candidate identified by a regular vertex is accepted, so there
// are g insertions (measured: no refused candidate on the closed surfaces of the tests).

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/point_array.h>
#include <CGAL/Surface_mesh_analysis/isocontours.h>
#include <CGAL/Surface_mesh_analysis/reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace cut_graph {

/// Where on an arc of the Reeb graph the meridian is taken (thesis Section 4.9.1: "the one of
/// shorter length or associated to the node which is in the middle of R are possible choices").
enum class Meridian_level {
  shortest_contour, ///< the shortest of a few contours of the arc, spread over its value range
  middle_node       ///< the contour at the middle of the arc's value range
};

/// What `cut_handles_along_meridians()` returns.
template <class K>
struct Meridian_cuts
{
  /// The mesh type, input and output.
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
  /// One accepted meridian.
  struct Meridian
  {
    /// A closed simple cycle of halfedges of `mesh` (`target(halfedges[i]) ==
    /// source(halfedges[i+1])`, cyclically), each with the face below `level` on its left.
    std::vector<typename Mesh::Halfedge_index> halfedges;
    double level = 0;  ///< its iso-value α, strictly between the field's values at input vertices
    double length = 0; ///< its 3D length (sum of its edge lengths in `mesh`)
  };
  /// The input with the contour levels of the accepted meridians inserted (not cut). Every
  /// component of those levels is a chain of edges of `mesh`; only the meridians are listed.
  Mesh mesh;
  /// Mesh vertex index -> input vertex index; `std::size_t(-1)` for the inserted vertices.
  std::vector<std::size_t> vertex_origin;
  /// Mesh face index -> index of the input face it is part of.
  std::vector<std::size_t> face_origin;
  /// The field on the mesh vertices: the input's values, and α on the vertices inserted at α
  /// (the linear interpolation of the field there).
  std::vector<double> field;
  /// The accepted meridians: pairwise disjoint; cutting along all of them leaves the surface
  /// connected with its genus lowered by `meridians.size()`.
  std::vector<Meridian> meridians;
  /// Arcs of the Reeb graph taken from the walk (skipped as bridges, or tried).
  std::size_t arcs_examined = 0;
  /// Contours tried and refused: separating, open (border to border, on a spurious cycle of the
  /// Reeb graph caused by a boundary), or overlapping an accepted meridian.
  std::size_t candidates_rejected = 0;
};

namespace reeb_meridians {

/// Euler characteristic and boundary count of a mesh cut along a set of its edges, with the
/// number of its connected components.
struct Cut_topology
{
  std::size_t components = 0;       ///< face components across edges neither cut nor border
  long euler_characteristic = 0;    ///< V' − E' + F of the cut surface
  std::size_t boundaries = 0;       ///< boundary cycles of the cut surface
  /// Genus of the cut surface, summed over its components.
  long genus() const { return (2 * long(components) - euler_characteristic - long(boundaries)) / 2; }
};

/// The topology of `mesh` cut along the edges flagged in `cut` (indexed by edge index), decided
/// combinatorially: each vertex becomes one vertex per fan of faces between cut or border edges,
/// each cut edge two edges. O(n).
template <class Mesh>
Cut_topology cut_topology(const Mesh& mesh, const std::vector<char>& cut)
{
  using halfedge_descriptor = typename Mesh::Halfedge_index;
  using face_descriptor = typename Mesh::Face_index;
  const auto splits = [&](halfedge_descriptor h) {
    return mesh.is_border(mesh.edge(h)) || cut[std::size_t(mesh.edge(h))] != 0;
  };
  Cut_topology t;
  // components of the faces across the edges that do not split
  std::vector<char> seen(mesh.number_of_faces(), 0);
  std::vector<face_descriptor> stack;
  for (face_descriptor seed : mesh.faces()) {
    if (seen[std::size_t(seed)])
      continue;
    ++t.components;
    seen[std::size_t(seed)] = 1;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const face_descriptor f = stack.back();
      stack.pop_back();
      for (halfedge_descriptor h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        if (splits(h))
          continue;
        const face_descriptor g = mesh.face(mesh.opposite(h));
        if (!seen[std::size_t(g)]) {
          seen[std::size_t(g)] = 1;
          stack.push_back(g);
        }
      }
    }
  }
  // V': a vertex counts once per fan; a fan starts at each face corner whose incoming edge splits
  long vertices = 0;
  std::size_t cut_edges = 0;
  for (auto v : mesh.vertices()) {
    long fans = 0;
    for (halfedge_descriptor h : CGAL::halfedges_around_target(v, mesh))
      fans += (!mesh.is_border(h) && splits(h)) ? 1 : 0;
    vertices += (std::max)(fans, 1L);
  }
  for (auto e : mesh.edges())
    cut_edges += (cut[std::size_t(e)] != 0 && !mesh.is_border(e)) ? 1 : 0;
  t.euler_characteristic = vertices - long(mesh.number_of_edges() + cut_edges) + long(mesh.number_of_faces());
  // boundary cycles: the face-side halfedges along splitting edges, each followed by the next
  // one met turning around its target through the faces
  std::vector<char> visited(mesh.number_of_halfedges(), 0);
  for (halfedge_descriptor start : mesh.halfedges()) {
    if (mesh.is_border(start) || !splits(start) || visited[std::size_t(start)])
      continue;
    ++t.boundaries;
    halfedge_descriptor h = start;
    while (!visited[std::size_t(h)]) {
      visited[std::size_t(h)] = 1;
      halfedge_descriptor g = mesh.next(h);
      while (!splits(g))
        g = mesh.next(mesh.opposite(g));
      h = g;
    }
  }
  return t;
}

/// Arcs of a multigraph that lie on no cycle (bridges), ignoring the arcs flagged in `removed`;
/// Tarjan's low-link, iterative. O(nodes + arcs).
inline std::vector<char> bridges(std::size_t nodes,
                                 const std::vector<std::pair<std::size_t, std::size_t>>& arcs,
                                 const std::vector<char>& removed)
{
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> around(nodes); // (node, arc)
  for (std::size_t a = 0; a < arcs.size(); ++a)
    if (!removed[a]) {
      around[arcs[a].first].push_back({arcs[a].second, a});
      around[arcs[a].second].push_back({arcs[a].first, a});
    }
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> order(nodes, none), low(nodes, 0);
  std::vector<char> bridge(arcs.size(), 0);
  struct Frame { std::size_t node, parent_arc, next; };
  std::vector<Frame> stack;
  std::size_t time = 0;
  for (std::size_t root = 0; root < nodes; ++root) {
    if (order[root] != none)
      continue;
    order[root] = low[root] = time++;
    stack.push_back({root, none, 0});
    while (!stack.empty()) {
      Frame& fr = stack.back();
      if (fr.next < around[fr.node].size()) {
        const auto [w, a] = around[fr.node][fr.next++];
        if (a == fr.parent_arc)
          continue; // the arc we came by (a parallel arc has another index and counts)
        if (order[w] == none) {
          order[w] = low[w] = time++;
          stack.push_back({w, a, 0});
        } else
          low[fr.node] = (std::min)(low[fr.node], order[w]);
        continue;
      }
      const Frame done = fr;
      stack.pop_back();
      if (!stack.empty()) {
        const std::size_t parent = stack.back().node;
        low[parent] = (std::min)(low[parent], low[done.node]);
        if (low[done.node] > order[parent])
          bridge[done.parent_arc] = 1;
      }
    }
  }
  return bridge;
}

/// The arcs in the order of the walk of Section 4.9.1: breadth first from the branching nodes
/// (degree ≥ 3), each node's arcs in index order; arcs of parts without branching node last.
inline std::vector<std::size_t> walk_order(std::size_t nodes,
                                           const std::vector<std::pair<std::size_t, std::size_t>>& arcs)
{
  std::vector<std::vector<std::size_t>> around(nodes);
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    around[arcs[a].first].push_back(a);
    around[arcs[a].second].push_back(a);
  }
  std::vector<char> node_seen(nodes, 0), arc_listed(arcs.size(), 0);
  std::vector<std::size_t> order, queue;
  const auto visit_from = [&](std::size_t start) {
    if (node_seen[start])
      return;
    node_seen[start] = 1;
    queue.assign(1, start);
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (std::size_t a : around[queue[q]]) {
        if (!arc_listed[a]) {
          arc_listed[a] = 1;
          order.push_back(a);
        }
        const std::size_t w = arcs[a].first == queue[q] ? arcs[a].second : arcs[a].first;
        if (!node_seen[w]) {
          node_seen[w] = 1;
          queue.push_back(w);
        }
      }
  };
  for (std::size_t i = 0; i < nodes; ++i)
    if (around[i].size() >= 3)
      visit_from(i);
  for (std::size_t i = 0; i < nodes; ++i)
    visit_from(i);
  return order;
}

/// The sorted distinct values the field takes at the vertices of the current mesh, and the levels
/// strictly between two of them.
class Vertex_values
{
public:
  explicit Vertex_values(std::vector<double> values) : values_(std::move(values))
  {
    std::sort(values_.begin(), values_.end());
    values_.erase(std::unique(values_.begin(), values_.end()), values_.end());
  }

  /// Records the value of newly inserted vertices.
  void add(double value)
  {
    auto it = std::lower_bound(values_.begin(), values_.end(), value);
    if (it == values_.end() || *it != value)
      values_.insert(it, value);
  }

  const std::vector<double>& sorted() const { return values_; }

  /// The middle of the gap between values_[i] and values_[i+1], when a double lies strictly
  /// between them.
  std::optional<double> middle_of_gap(std::size_t i) const
  {
    if (i + 1 >= values_.size())
      return std::nullopt;
    const double lo = values_[i], hi = values_[i + 1];
    double mid = lo + (hi - lo) / 2;
    if (!std::isfinite(mid))
      mid = lo / 2 + hi / 2; // hi − lo overflowed
    if (lo < mid && mid < hi)
      return mid;
    return std::nullopt;
  }

  /// The widest gap among the `window` gaps on each side of the one containing `x`, inside
  /// [lo, hi] (both values of the field): its middle. Wider gaps keep the contour farther from
  /// the vertices. None when no gap there holds a double.
  std::optional<double> level_near(double x, double lo, double hi, std::size_t window = 4) const
  {
    const auto first = std::size_t(std::lower_bound(values_.begin(), values_.end(), lo) - values_.begin());
    const auto last = std::size_t(std::lower_bound(values_.begin(), values_.end(), hi) - values_.begin());
    if (first >= values_.size() || last >= values_.size() || first >= last)
      return std::nullopt;
    // gap g lies between values_[g] and values_[g + 1], first <= g < last
    std::size_t g = std::size_t(std::upper_bound(values_.begin(), values_.end(), x) - values_.begin());
    g = g == 0 ? 0 : g - 1;
    g = (std::min)((std::max)(g, first), last - 1);
    const std::size_t from = g >= first + window ? g - window : first;
    const std::size_t to = (std::min)(last - 1, g + window);
    std::optional<double> best;
    double best_width = -1;
    for (std::size_t i = from; i <= to; ++i) {
      const auto mid = middle_of_gap(i);
      const double width = values_[i + 1] - values_[i];
      if (mid && width > best_width) {
        best = mid;
        best_width = width;
      }
    }
    return best;
  }

  /// The middle of the gap just above the value `u` (a value of the field), if below `hi`.
  std::optional<double> level_just_above(double u, double hi) const
  {
    const auto i = std::size_t(std::lower_bound(values_.begin(), values_.end(), u) - values_.begin());
    if (i + 1 >= values_.size() || values_[i] != u || !(values_[i + 1] <= hi))
      return std::nullopt;
    return middle_of_gap(i);
  }

  /// The middle of the gap just below the value `u` (a value of the field), if above `lo`.
  std::optional<double> level_just_below(double u, double lo) const
  {
    const auto i = std::size_t(std::lower_bound(values_.begin(), values_.end(), u) - values_.begin());
    if (i == 0 || i >= values_.size() || values_[i] != u || !(values_[i - 1] >= lo))
      return std::nullopt;
    return middle_of_gap(i - 1);
  }

private:
  std::vector<double> values_;
};

/// A contour component followed through the faces from one of its crossed edges, before it is
/// inserted.
struct Contour_walk
{
  bool closed = false;      ///< it came back to its first edge (false: it reached the border)
  double length = 0;        ///< 3D length of the polyline (only meaningful when closed)
  std::vector<std::size_t> edges; ///< the edges it crosses, in order
};

/// Follows the component of the contour f = α through the edge of `h0`, which α crosses strictly
/// (no vertex of the mesh is at α). In a triangle crossed by α exactly two edges are crossed, so
/// the walk is determined; O(length of the component).
template <class Mesh, class FieldMap>
Contour_walk walk_contour(const Mesh& mesh, const FieldMap& field, double alpha,
                          typename Mesh::Halfedge_index h0)
{
  using halfedge_descriptor = typename Mesh::Halfedge_index;
  const auto crossed = [&](halfedge_descriptor h) {
    return (field[mesh.source(h)] < alpha) != (field[mesh.target(h)] < alpha);
  };
  const auto crossing_point = [&](halfedge_descriptor h) {
    auto lo = mesh.source(h), hi = mesh.target(h);
    if (field[hi] < field[lo])
      std::swap(lo, hi); // the same point from both halfedges
    const double t = (alpha - field[lo]) / (field[hi] - field[lo]);
    const auto& a = mesh.point(lo);
    const auto& b = mesh.point(hi);
    const std::array<double, 3> pa = to_array(a);
    const std::array<double, 3> pb = to_array(b);
    return std::array<double, 3>{{pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1]),
                                  pa[2] + t * (pb[2] - pa[2])}};
  };
  Contour_walk walk;
  halfedge_descriptor h = mesh.is_border(h0) ? mesh.opposite(h0) : h0;
  const std::size_t first_edge = std::size_t(mesh.edge(h));
  walk.edges.push_back(first_edge);
  for (std::size_t guard = 0; guard <= mesh.number_of_edges(); ++guard) {
    const halfedge_descriptor out = crossed(mesh.next(h)) ? mesh.next(h) : mesh.prev(h);
    const auto p = crossing_point(h), q = crossing_point(out);
    walk.length += std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                             (p[2] - q[2]) * (p[2] - q[2]));
    const halfedge_descriptor across = mesh.opposite(out);
    if (std::size_t(mesh.edge(out)) == first_edge) {
      walk.closed = true;
      return walk;
    }
    if (mesh.is_border(across))
      return walk; // a border-to-border arc
    walk.edges.push_back(std::size_t(mesh.edge(out)));
    h = across;
  }
  return walk; // not reached: a walk crosses each edge at most once
}

/// A contour to try: its level, one edge it crosses (named by its two end vertices, which survive
/// the insertion, while the edge is split) and its walk.
template <class Mesh>
struct Candidate
{
  double alpha = 0;
  typename Mesh::Vertex_index end_a, end_b; ///< the crossed edge's ends in the current mesh
  Contour_walk walk;
};

/// The state of the search: the current mesh (input + accepted levels), its field and origins.
template <class K>
class Meridian_search
{
public:
  using Result = Meridian_cuts<K>;
  using Mesh = typename Result::Mesh;
  using vertex_descriptor = typename Mesh::Vertex_index;
  using halfedge_descriptor = typename Mesh::Halfedge_index;
  using face_descriptor = typename Mesh::Face_index;
  using Field_map = typename Mesh::template Property_map<vertex_descriptor, double>;
  using Graph = Reeb_graph<Mesh>;

  /// Copies the connectivity and points of `input` (not its property maps, whose values on the
  /// inserted elements would mean nothing), with the origin of every vertex and face.
  Meridian_search(const Mesh& input, const std::vector<double>& field, Meridian_level choice,
                  std::size_t genus)
    : choice_(choice), genus_(genus), values_(field)
  {
    std::vector<std::pair<vertex_descriptor, vertex_descriptor>> v2v;
    std::vector<std::pair<face_descriptor, face_descriptor>> f2f;
    CGAL::copy_face_graph(input, mesh_,
                          parameters::vertex_to_vertex_output_iterator(std::back_inserter(v2v))
                              .face_to_face_output_iterator(std::back_inserter(f2f)));
    field_ = mesh_.template add_property_map<vertex_descriptor, double>(field_name(), 0.0).first;
    result_.vertex_origin.assign(mesh_.number_of_vertices(), std::size_t(-1));
    for (const auto& [from, to] : v2v) {
      field_[to] = field[std::size_t(from)];
      result_.vertex_origin[std::size_t(to)] = std::size_t(from);
    }
    result_.face_origin.assign(mesh_.number_of_faces(), std::size_t(-1));
    for (const auto& [from, to] : f2f)
      result_.face_origin[std::size_t(to)] = std::size_t(from);
    const Cut_topology t = cut_topology(mesh_, std::vector<char>(mesh_.number_of_edges(), 0));
    input_boundaries_ = t.boundaries;
    input_genus_ = t.genus();
  }

  /// Genus of the input, (2 − χ − b)/2 of the uncut mesh.
  long input_genus() const { return input_genus_; }

  /// The walk of Section 4.9.1 over the arcs of the PL Reeb graph, until `genus` meridians are
  /// accepted or the arcs are exhausted.
  Result run()
  {
    if (genus_ > 0) {
      const Graph graph = pl_reeb_graph(mesh_, field_);
      std::vector<std::pair<std::size_t, std::size_t>> ends;
      for (const auto& a : graph.arcs)
        ends.push_back({a.lower, a.upper});
      std::vector<char> cut_arcs(ends.size(), 0);
      std::vector<char> bridge = bridges(graph.nodes.size(), ends, cut_arcs);
      for (std::size_t a : walk_order(graph.nodes.size(), ends)) {
        if (result_.meridians.size() >= genus_)
          break;
        ++result_.arcs_examined;
        if (bridge[a])
          continue; // a contour on a bridge separates the surface: not a handle
        if (try_arc(graph, graph.arcs[a])) {
          cut_arcs[a] = 1;
          bridge = bridges(graph.nodes.size(), ends, cut_arcs);
        }
      }
    }
    return finish();
  }

private:
  /// The working field map of the current mesh (copied with it, removed at the end).
  static const char* field_name() { return "v:sma_meridian_field"; }

  /// The field at a vertex of the current mesh.
  double value(vertex_descriptor v) const { return field_[v]; }

  /// The contour component of α through the edge of `h` (which α crosses), walked.
  Candidate<Mesh> candidate_through(halfedge_descriptor h, double alpha) const
  {
    Candidate<Mesh> c;
    c.alpha = alpha;
    c.end_a = mesh_.target(h);
    c.end_b = mesh_.source(h);
    c.walk = walk_contour(mesh_, field_, alpha, h);
    return c;
  }

  /// A halfedge from a regular vertex of the arc to a neighbour on the other side of α: the
  /// regular vertices nearest to α in value are tried first (see the file comment).
  std::optional<Candidate<Mesh>> arc_crossing(const typename Graph::Arc& arc, double alpha) const
  {
    const auto& vs = arc.vertices; // sorted by (f, index)
    const auto above = std::size_t(std::lower_bound(vs.begin(), vs.end(), alpha,
                                                    [&](vertex_descriptor v, double x) { return value(v) < x; }) -
                                   vs.begin());
    // outwards from the gap at α: above, above - 1, above + 1, above - 2, ...
    for (std::size_t step = 0; step < 2 * vs.size() + 2; ++step) {
      const long i = (step % 2 == 0) ? long(above) + long(step / 2) : long(above) - 1 - long(step / 2);
      if (i < 0 || i >= long(vs.size()))
        continue;
      const vertex_descriptor a = vs[std::size_t(i)];
      const bool a_below = value(a) < alpha;
      for (halfedge_descriptor h : CGAL::halfedges_around_target(a, mesh_))
        if ((value(mesh_.source(h)) < alpha) != a_below)
          return candidate_through(h, alpha);
    }
    return std::nullopt;
  }

  /// The levels tried on an arc from f(lo) to f(up): the middle of the range first, then eight
  /// levels spread over it, nearest to the middle first (all moved strictly between values).
  std::vector<double> arc_levels(double lo, double up) const
  {
    std::vector<double> levels;
    const auto add = [&](std::optional<double> alpha) {
      if (alpha && lo < *alpha && *alpha < up &&
          std::find(levels.begin(), levels.end(), *alpha) == levels.end())
        levels.push_back(*alpha);
    };
    const double middle = lo / 2 + up / 2;
    add(values_.level_near(middle, lo, up));
    constexpr int samples = 8;
    for (int k : {3, 4, 2, 5, 1, 6, 0, 7})
      add(values_.level_near(lo + (up - lo) * ((k + 0.5) / samples), lo, up));
    return levels;
  }

  /// Levels next to the regular vertices of the arc, nearest to the middle first: each has a
  /// neighbour across such a level whenever it has a neighbour of smaller (larger) value.
  std::vector<Candidate<Mesh>> fallback_crossings(const typename Graph::Arc& arc, double lo, double up) const
  {
    std::vector<vertex_descriptor> vs = arc.vertices;
    const double middle = lo / 2 + up / 2;
    std::stable_sort(vs.begin(), vs.end(), [&](vertex_descriptor x, vertex_descriptor y) {
      return std::abs(value(x) - middle) < std::abs(value(y) - middle);
    });
    for (vertex_descriptor a : vs)
      for (const auto alpha : {values_.level_just_below(value(a), lo), values_.level_just_above(value(a), up)})
        if (alpha && lo < *alpha && *alpha < up)
          for (halfedge_descriptor h : CGAL::halfedges_around_target(a, mesh_))
            if ((value(mesh_.source(h)) < *alpha) != (value(a) < *alpha))
              return {candidate_through(h, *alpha)};
    return {};
  }

  /// The distinct contour components through the star of a node vertex at α (just above or
  /// below its value): one of them is the arc's.
  std::vector<Candidate<Mesh>> node_star_crossings(vertex_descriptor node, double alpha) const
  {
    std::vector<Candidate<Mesh>> found;
    std::vector<std::size_t> seen_edges;
    for (halfedge_descriptor h : CGAL::halfedges_around_target(node, mesh_)) {
      if ((value(mesh_.source(h)) < alpha) == (value(node) < alpha))
        continue;
      const std::size_t e = std::size_t(mesh_.edge(h));
      if (std::find(seen_edges.begin(), seen_edges.end(), e) != seen_edges.end())
        continue;
      Candidate<Mesh> c = candidate_through(h, alpha);
      seen_edges.insert(seen_edges.end(), c.walk.edges.begin(), c.walk.edges.end());
      found.push_back(std::move(c));
    }
    return found;
  }

  /// The closed candidates in the order they are tried: by length for `shortest_contour`, as
  /// given (nearest to the middle first) for `middle_node`. Open ones (border-to-border arcs,
  /// found where a boundary makes a cycle of the Reeb graph, or past a border critical point that
  /// the PL graph merged into the arc) are counted as refused and dropped.
  std::vector<Candidate<Mesh>> closed_in_order(std::vector<Candidate<Mesh>> found)
  {
    const auto open = std::stable_partition(found.begin(), found.end(),
                                            [](const Candidate<Mesh>& c) { return c.walk.closed; });
    result_.candidates_rejected += std::size_t(found.end() - open);
    found.erase(open, found.end());
    if (choice_ == Meridian_level::shortest_contour)
      std::stable_sort(found.begin(), found.end(), [](const Candidate<Mesh>& x, const Candidate<Mesh>& y) {
        return x.walk.length < y.walk.length;
      });
    return found;
  }

  /// The contours of the arc identified by its regular vertices (see the file comment): for
  /// `middle_node` the first closed one from the middle outwards, for `shortest_contour` all of
  /// them.
  std::vector<Candidate<Mesh>> identified_candidates(const typename Graph::Arc& arc, double lo, double up)
  {
    std::vector<Candidate<Mesh>> found;
    for (double alpha : arc_levels(lo, up))
      if (auto c = arc_crossing(arc, alpha)) {
        found.push_back(std::move(*c));
        if (choice_ == Meridian_level::middle_node && found.back().walk.closed)
          break;
      }
    if (found.empty())
      found = fallback_crossings(arc, lo, up);
    return closed_in_order(std::move(found));
  }

  /// The contours through the stars of the arc's end nodes, just above the lower one's value and
  /// just below the upper one's: the arc's contour is among them.
  std::vector<Candidate<Mesh>> node_star_candidates(const Graph& graph, const typename Graph::Arc& arc,
                                                    double lo, double up)
  {
    std::vector<Candidate<Mesh>> found;
    if (auto alpha = values_.level_just_above(lo, up))
      found = node_star_crossings(graph.nodes[arc.lower].vertex, *alpha);
    if (auto alpha = values_.level_just_below(up, lo)) {
      auto more = node_star_crossings(graph.nodes[arc.upper].vertex, *alpha);
      found.insert(found.end(), more.begin(), more.end());
    }
    return closed_in_order(std::move(found));
  }

  /// Tries the contours of one arc until one is accepted: those identified by its regular
  /// vertices, else those through the stars of its nodes. A closed contour on a non-bridge arc
  /// never separates, so the first closed candidate is accepted unless the identification was
  /// wrong; the others are the safety net. Contours already refused are not inserted again.
  bool try_arc(const Graph& graph, const typename Graph::Arc& arc)
  {
    const double lo = graph.nodes[arc.lower].value, up = graph.nodes[arc.upper].value;
    if (!(lo < up))
      return false; // the arc lies within a plateau: no level strictly inside
    std::vector<Candidate<Mesh>> candidates = identified_candidates(arc, lo, up);
    if (candidates.empty())
      candidates = node_star_candidates(graph, arc, lo, up);
    for (const auto& c : candidates) {
      // one component of a level crosses each edge at most once: (α, an edge) names it
      const std::pair<double, std::size_t> key(c.alpha, *std::min_element(c.walk.edges.begin(), c.walk.edges.end()));
      if (std::find(refused_.begin(), refused_.end(), key) != refused_.end())
        continue;
      if (try_candidate(c))
        return true;
      refused_.push_back(key);
    }
    return false;
  }

  /// Inserts the candidate's level into a copy of the current mesh, takes the curve through the
  /// split point of its crossed edge, and keeps the copy when cutting along that curve and the
  /// accepted meridians leaves one component of genus one less. O(n).
  bool try_candidate(const Candidate<Mesh>& c)
  {
    Mesh trial = mesh_;
    Field_map trial_field = trial.template property_map<vertex_descriptor, double>(field_name()).first;
    auto inserted = insert_isocontours(trial, trial_field, std::vector<double>{c.alpha});
    const std::vector<std::pair<face_descriptor, face_descriptor>> new_faces = std::move(inserted.new_faces);
    const Isocontour<Mesh> contour = std::move(inserted.contours.front());
    const auto curve = curve_through_crossing(trial, trial_field, contour, c);
    if (!curve || !is_simple_cycle(trial, *curve)) {
      ++result_.candidates_rejected;
      return false;
    }
    std::vector<char> cut(trial.number_of_edges(), 0);
    for (const auto& m : result_.meridians)
      for (halfedge_descriptor h : m.halfedges)
        cut[std::size_t(trial.edge(h))] = 1;
    for (halfedge_descriptor h : curve->halfedges) {
      if (cut[std::size_t(trial.edge(h))]) { // already a meridian: the same component again
        ++result_.candidates_rejected;
        return false;
      }
      cut[std::size_t(trial.edge(h))] = 1;
    }
    const Cut_topology t = cut_topology(trial, cut);
    const std::size_t k = result_.meridians.size() + 1;
    if (t.components != 1 || t.genus() != input_genus_ - long(k) ||
        t.boundaries != input_boundaries_ + 2 * k) {
      ++result_.candidates_rejected;
      return false;
    }
    accept(std::move(trial), *curve, c.alpha, new_faces);
    return true;
  }

  /// The curve of `contour` through the vertex inserted on the candidate's crossed edge: the
  /// vertex at α adjacent to both ends of that edge (any such vertex lies on that curve, in one
  /// of the two triangles of the edge).
  std::optional<Isocontour_curve<Mesh>> curve_through_crossing(const Mesh& trial, const Field_map& trial_field,
                                                               const Isocontour<Mesh>& contour,
                                                               const Candidate<Mesh>& c) const
  {
    vertex_descriptor split = Mesh::null_vertex();
    for (vertex_descriptor w : CGAL::vertices_around_target(c.end_a, trial)) {
      if (trial_field[w] != c.alpha)
        continue;
      for (vertex_descriptor u : CGAL::vertices_around_target(w, trial))
        if (u == c.end_b)
          split = w;
      if (split != Mesh::null_vertex())
        break;
    }
    if (split == Mesh::null_vertex())
      return std::nullopt;
    for (const auto& curve : contour.curves)
      for (halfedge_descriptor h : curve.halfedges)
        if (trial.source(h) == split)
          return curve;
    return std::nullopt;
  }

  /// A closed chain whose vertices are all distinct.
  static bool is_simple_cycle(const Mesh& m, const Isocontour_curve<Mesh>& curve)
  {
    if (!curve.closed || curve.halfedges.size() < 3)
      return false;
    std::vector<vertex_descriptor> vs;
    for (std::size_t i = 0; i < curve.halfedges.size(); ++i) {
      const halfedge_descriptor h = curve.halfedges[i];
      const halfedge_descriptor g = curve.halfedges[(i + 1) % curve.halfedges.size()];
      if (m.target(h) != m.source(g))
        return false;
      vs.push_back(m.source(h));
    }
    std::sort(vs.begin(), vs.end());
    return std::adjacent_find(vs.begin(), vs.end()) == vs.end();
  }

  /// Makes the trial mesh the current one: origins of its new faces, the new vertex value, the
  /// meridian and its length.
  void accept(Mesh&& trial, const Isocontour_curve<Mesh>& curve, double alpha,
              const std::vector<std::pair<face_descriptor, face_descriptor>>& new_faces)
  {
    mesh_ = std::move(trial);
    field_ = mesh_.template property_map<vertex_descriptor, double>(field_name()).first;
    result_.face_origin.resize(mesh_.number_of_faces(), 0);
    for (const auto& [f, origin] : new_faces)
      result_.face_origin[std::size_t(f)] = result_.face_origin[std::size_t(origin)];
    values_.add(alpha);
    typename Result::Meridian m;
    m.halfedges = curve.halfedges;
    m.level = alpha;
    for (halfedge_descriptor h : curve.halfedges)
      m.length += std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh_.point(mesh_.source(h)),
                                                                   mesh_.point(mesh_.target(h)))));
    result_.meridians.push_back(std::move(m));
  }

  /// The result: the final mesh without the working field map, its field and origins.
  Result finish()
  {
    result_.field.resize(mesh_.number_of_vertices());
    result_.vertex_origin.resize(mesh_.number_of_vertices(), std::size_t(-1)); // inserted vertices
    for (auto v : mesh_.vertices())
      result_.field[std::size_t(v)] = field_[v];
    mesh_.remove_property_map(field_);
    result_.mesh = std::move(mesh_);
    return std::move(result_);
  }

  Mesh mesh_;
  Field_map field_;
  Meridian_level choice_;
  std::size_t genus_;
  Vertex_values values_;
  Result result_;
  std::vector<std::pair<double, std::size_t>> refused_; // contours refused, by (α, smallest edge)
  std::size_t input_boundaries_ = 0;
  long input_genus_ = 0;
};

/// Throws `Invalid_input` unless the arguments of `cut_handles_along_meridians()` are usable.
template <class Mesh>
void check_meridian_input(const Mesh& mesh, const std::vector<double>& field, const char* caller)
{
  Surface_requirements requirements;
  requirements.allow_degenerate_faces = false; // contours are inserted exactly
  requirements.require_connected = true;
  internal::check_surface_mesh(mesh, caller, requirements);
  check_scalar_field(mesh, field, caller);
  const auto [lowest, highest] = std::minmax_element(field.begin(), field.end());
  if (!(*lowest < *highest))
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the scalar field is constant (",
                                *lowest, " at every vertex); its Reeb graph has no arc to cut");
}

} // namespace reeb_meridians

/// Cuts the handles of `mesh` along meridians: iso-contours of `field` on the arcs of the cycles
/// of its PL Reeb graph (thesis Section 4.9.1; see the file comment for the method and its
/// exactness). The meridians are inserted into a copy of the mesh (not cut open) and listed; the
/// walk stops when `genus` of them are accepted or the arcs are exhausted, in which case fewer
/// are returned (the caller then needs another cut method).
///
/// \tparam K a CGAL kernel (`Epick`, or `Epeck` for exact constructions)
/// \param mesh connected orientable manifold triangle mesh, closed or bordered, without zero-area
///        face and without removed elements
/// \param field one finite value per vertex index of `mesh`, not constant
/// \param choice where the meridian is taken on an arc
/// \param genus the genus of `mesh`
/// \returns the mesh with the meridians, its origins and field, the meridians and the counts of
///          the walk. Postcondition: cutting `result.mesh` along the meridians' edges gives one
///          connected surface of genus `genus − meridians.size()` with `b + 2 meridians.size()`
///          boundaries (b those of `mesh`).
/// \throws Invalid_input: the kinds of `check_surface_mesh()` (`degenerate_face` for a zero-area
///         face, `wrong_topology` for a mesh of several components); `bad_parameter` when
///         `field` does not have one finite value per vertex, is constant, or `genus` is not the
///         genus of the mesh.
/// \note O((n + m) log m) for the Reeb graph, plus O(n) per candidate; about g candidates on a
///       closed surface of genus g (see the file comment).
template <class K>
Meridian_cuts<K> cut_handles_along_meridians(const CGAL::Surface_mesh<typename K::Point_3>& mesh,
                                             const std::vector<double>& field, Meridian_level choice,
                                             std::size_t genus)
{
  const char* caller = "cut_handles_along_meridians";
  reeb_meridians::check_meridian_input(mesh, field, caller);
  reeb_meridians::Meridian_search<K> search(mesh, field, choice, genus);
  if (search.input_genus() != long(genus))
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": genus ", genus,
                                " was given, but the mesh has genus ", search.input_genus());
  return search.run();
}

} // namespace cut_graph
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_CUT_GRAPH_REEB_MERIDIANS_H
