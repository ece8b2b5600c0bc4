// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_SHAPE_GRAPH_H
#define CGAL_SURFACE_MESH_ANALYSIS_SHAPE_GRAPH_H

/// \file shape_graph.h
/// The shape graph of a Plumber segmentation (thesis Section 2.8, "Shape graph", and Section
/// 4.7.2): one node per segment (tube, cap or body) labelled with its measures, one arc per
/// curve along which two segments are glued, each arc of a tube classified as an H-junction (the
/// tube's two ends lie on the same node: a handle) or a T-junction.
///
/// Decisions where the thesis is silent:
/// - arcs are contact curves: two segments glued along k disjoint curves give k arcs. A handle
///   tube whose two ends are on the same body thus gives two parallel arcs tube–body, both marked
///   `h_junction`, and the graph has a cycle through the tube ("the arc is a loop" of the thesis,
///   read on the graph whose nodes include the tube); `Shape_graph::cycle_count()` counts them;
/// - a body's number of holes is the number of its boundary loops glued to other segments (the
///   places where tubes were cut off), its genus is reported beside it;
/// - a body's volume is the signed volume enclosed by its faces closed by a fan from the
///   centroid of each of its boundary loops (the divergence theorem); positive when the faces
///   are oriented outwards;
/// - a cap's curvature extrema are its tip (its vertex farthest from the centroid of its basis)
///   and its inner vertex of largest angle defect (discrete Gaussian curvature). A count of local
///   maxima was rejected: on symmetric meshes rounding noise decides it.
///
/// Every decision is combinatorial (which segment a face belongs to, which edges two segments
/// share) or a comparison of stored doubles with ties broken by vertex index: no epsilon.

#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/internal/point_array.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/shape_graph/segment_boundaries.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>
#include <CGAL/Surface_mesh_analysis/plumber.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <ostream>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// A short stable name of a segment kind.
/// \ingroup PkgSmaApplications
/// \param kind the kind
/// \returns "tube", "cap" or "body"
inline const char* to_string(Plumber_segment_kind kind)
{
  switch (kind) {
    case Plumber_segment_kind::tube: return "tube";
    case Plumber_segment_kind::cap: return "cap";
    case Plumber_segment_kind::body: return "body";
  }
  return "unknown";
}

/// Which two kinds of node an arc joins (Section 2.8: tube–body, tube–tube, cap–tube; the others
/// do not arise from Plumber but may from a segmentation made otherwise).
enum class Shape_graph_arc_kind {
  tube_body, ///< a tube glued to a body
  tube_tube, ///< two tubes of different scales (or split in strict mode) glued end to end
  cap_tube,  ///< a cap ending its tube
  cap_body,  ///< a cap glued directly to a body
  cap_cap,   ///< two caps
  body_body  ///< two bodies
};

/// A short stable name of an arc kind.
/// \ingroup PkgSmaApplications
/// \param kind the kind
/// \returns "tube-body", "tube-tube", "cap-tube", "cap-body", "cap-cap" or "body-body"
inline const char* to_string(Shape_graph_arc_kind kind)
{
  switch (kind) {
    case Shape_graph_arc_kind::tube_body: return "tube-body";
    case Shape_graph_arc_kind::tube_tube: return "tube-tube";
    case Shape_graph_arc_kind::cap_tube: return "cap-tube";
    case Shape_graph_arc_kind::cap_body: return "cap-body";
    case Shape_graph_arc_kind::cap_cap: return "cap-cap";
    case Shape_graph_arc_kind::body_body: return "body-body";
  }
  return "unknown";
}

/// How a tube meets the node at the other end of an arc (Section 2.8).
enum class Shape_graph_junction {
  none,       ///< no end of the arc is a tube
  t_junction, ///< the node touches the tube on one of its boundary loops only
  h_junction  ///< the node touches the tube on two (or more) of its boundary loops: a handle
};

/// A short stable name of a junction.
/// \ingroup PkgSmaApplications
/// \param junction the junction
/// \returns "none", "T" or "H"
inline const char* to_string(Shape_graph_junction junction)
{
  switch (junction) {
    case Shape_graph_junction::none: return "none";
    case Shape_graph_junction::t_junction: return "T";
    case Shape_graph_junction::h_junction: return "H";
  }
  return "unknown";
}

/// A boundary loop of a segment: a closed curve of mesh edges with the segment on one side.
/// \tparam GeomTraits the kernel of the points
template <class GeomTraits>
struct Shape_graph_loop
{
  /// The loop's vertices in order, the segment on the left when seen from outside along the
  /// faces' orientation (the last point joins the first).
  std::vector<typename GeomTraits::Point_3> points;
  /// Sum of the lengths of its edges.
  double length = 0;
  /// The segments on the other side of its edges, sorted, without repetition (mesh border edges
  /// have none).
  std::vector<std::size_t> neighbours;
  /// True when some of its edges lie on the border of the mesh.
  bool on_mesh_border = false;
};

/// A node of the shape graph: one segment and its labels (Section 2.8). The fields of the
/// "tube", "cap" and "body" groups are set for that kind only (0, `npos` or empty otherwise).
/// \tparam GeomTraits the kernel of the points
template <class GeomTraits>
struct Shape_graph_node
{
  /// The point type.
  using Point_3 = typename GeomTraits::Point_3;
  /// "No index".
  static constexpr std::size_t npos = Plumber_segment<GeomTraits>::npos;

  /// Tube, cap or body.
  Plumber_segment_kind kind = Plumber_segment_kind::body;
  /// The segment's index in `Plumber_result::segments` (equal to the node's index).
  std::size_t segment = 0;
  /// Number of faces of the segment.
  std::size_t faces = 0;
  /// Total area of its faces.
  double area = 0;
  /// Area-weighted centroid of its faces.
  Point_3 barycenter = Point_3(0, 0, 0);
  /// Its boundary loops, in the order of the `loop` fields of the arcs.
  std::vector<Shape_graph_loop<GeomTraits>> loops;

  /// Tube, cap: the index of the radius it was found at (`Plumber_segment::scale`).
  std::size_t scale = npos;
  /// Tube, cap: the sphere's radius it was found at (`Plumber_segment::radius`).
  double radius = 0;
  /// Tube, cap: the length of its skeleton polyline (0 for fewer than two skeleton points).
  double axis_length = 0;

  /// Tube: the thesis' "medium radius", the mean of `Plumber_segment::skeleton_radius` (the mean
  /// distance from each loop's points to its barycenter); `radius` when that list is empty.
  double mean_radius = 0;

  /// Body: its number of holes, the boundary loops glued to other segments.
  std::size_t holes = 0;
  /// Body: the genus (2 − χ − b)/2 of its face set, b its boundary loops (all of them).
  long genus = 0;
  /// Body: the signed volume enclosed by its faces closed by a fan from the centroid of each
  /// boundary loop (positive for faces oriented outwards).
  double volume = 0;

  /// Cap: the tube it ends (`Plumber_segment::tube`), `npos` if none.
  std::size_t tube = npos;
  /// Cap: the basis section's length, the total length of its loops glued to its tube (to any
  /// other segment when `tube` is `npos`).
  double basis_length = 0;
  /// Cap: the area of the basis section, the norm of the vector area of those loops.
  double basis_area = 0;
  /// Cap: the centroid of the vertices of its basis loops.
  Point_3 basis_center = Point_3(0, 0, 0);
  /// Cap: its vertex farthest from `basis_center` (ties: smallest vertex index).
  Point_3 tip = Point_3(0, 0, 0);
  /// Cap: its distance from `basis_center`.
  double tip_distance = 0;
  /// Cap: its curvature extremum, the inner vertex (all faces around it in the cap) of largest
  /// angle defect 2π − Σ angles, the discrete Gaussian curvature (ties: smallest vertex index);
  /// `tip` when the cap has no inner vertex.
  Point_3 curvature_extremum = Point_3(0, 0, 0);
  /// Cap: the angle defect at `curvature_extremum` (0 when the cap has no inner vertex).
  double angle_defect = 0;
};

/// An arc of the shape graph: one curve along which two segments are glued.
/// \tparam GeomTraits the kernel of the points
template <class GeomTraits>
struct Shape_graph_arc
{
  /// The node (= segment) with the smaller index.
  std::size_t source = 0;
  /// The node with the larger index.
  std::size_t target = 0;
  /// Which kinds of node it joins.
  Shape_graph_arc_kind kind = Shape_graph_arc_kind::tube_body;
  /// T or H for an arc with a tube end; `none` otherwise. A tube–tube arc is H when one of the
  /// tubes has two boundary loops on the other.
  Shape_graph_junction junction = Shape_graph_junction::none;
  /// The boundary loop of `source` (index into its `loops`) the curve lies on.
  std::size_t source_loop = 0;
  /// The boundary loop of `target` the curve lies on.
  std::size_t target_loop = 0;
  /// The curve's vertices in the order of `source`'s loop.
  std::vector<typename GeomTraits::Point_3> curve;
  /// True when the curve is the whole loop of `source` (the last point joins the first).
  bool closed = false;
  /// Length of the curve.
  double length = 0;
};

/// The shape graph: nodes indexed like the segments, arcs ordered by (source, loop, position).
/// \tparam GeomTraits the kernel of the points
template <class GeomTraits>
struct Shape_graph
{
  /// A node.
  using Node = Shape_graph_node<GeomTraits>;
  /// An arc.
  using Arc = Shape_graph_arc<GeomTraits>;
  /// The graph as a Boost.Graph, nodes and arcs as bundled properties.
  using Adjacency_list = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, Node, Arc>;

  std::vector<Node> nodes; ///< one per segment, node i for segment i
  std::vector<Arc> arcs;   ///< one per contact curve between two segments

  /// \param kind a segment kind
  /// \returns the number of nodes of that kind
  std::size_t count(Plumber_segment_kind kind) const
  {
    return std::size_t(std::count_if(nodes.begin(), nodes.end(), [&](const Node& n) { return n.kind == kind; }));
  }
  /// \param kind an arc kind
  /// \returns the number of arcs of that kind
  std::size_t count(Shape_graph_arc_kind kind) const
  {
    return std::size_t(std::count_if(arcs.begin(), arcs.end(), [&](const Arc& a) { return a.kind == kind; }));
  }
  /// \param junction a junction
  /// \returns the number of arcs with this junction
  std::size_t count(Shape_graph_junction junction) const
  {
    return std::size_t(
        std::count_if(arcs.begin(), arcs.end(), [&](const Arc& a) { return a.junction == junction; }));
  }
  /// \returns the number of connected components of the graph
  std::size_t components() const
  {
    std::vector<std::size_t> parent(nodes.size());
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    const auto find = [&](std::size_t x) {
      while (parent[x] != x)
        x = parent[x] = parent[parent[x]];
      return x;
    };
    std::size_t c = nodes.size();
    for (const auto& a : arcs) {
      const std::size_t x = find(a.source), y = find(a.target);
      if (x != y) {
        parent[x] = y;
        --c;
      }
    }
    return c;
  }
  /// \returns the number of independent cycles, arcs − nodes + components: one per handle
  /// closed through the graph
  long cycle_count() const { return long(arcs.size()) - long(nodes.size()) + long(components()); }
  /// \returns the graph as a `boost::adjacency_list` (vertex i = node i, edge k = arc k, bundled copies)
  Adjacency_list to_adjacency_list() const
  {
    Adjacency_list g;
    for (const auto& n : nodes)
      boost::add_vertex(n, g);
    for (const auto& a : arcs)
      boost::add_edge(a.source, a.target, a, g);
    return g;
  }
};

namespace internal {
namespace shape_graph {

using Vec = std::array<double, 3>;

inline Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec cross(const Vec& a, const Vec& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec& a) { return std::hypot(a[0], a[1], a[2]); }

template <class Point>
Vec to_vec(const Point& p)
{
  return internal::to_array(p);
}

template <class GT>
typename GT::Point_3 to_point(const Vec& v)
{
  return typename GT::Point_3(v[0], v[1], v[2]);
}

/// Length of the polyline through `points`.
template <class Point>
double polyline_length(const std::vector<Point>& points)
{
  double length = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    length += edge_length(points[i - 1], points[i]);
  return length;
}

/// Throws `bad_parameter` unless `segmentation` describes the faces of a mesh with `face_count`
/// faces: one segment id per face, in range, every segment with a face, its `faces` list empty
/// or equal to the faces that name it, a cap's `tube` a tube, finite skeletons.
template <class GT>
void check_segmentation(const Plumber_result<GT>& segmentation, std::size_t face_count, const std::string& caller)
{
  const auto& segments = segmentation.segments;
  const auto& of = segmentation.face_segment;
  const std::size_t npos = Plumber_segment<GT>::npos;
  if (of.size() != face_count)
    throw_input_error(Error_kind::bad_parameter, caller, ": face_segment has ", of.size(),
                      " entries but the mesh has ", face_count, " faces");
  std::vector<std::size_t> size(segments.size(), 0);
  for (std::size_t f = 0; f < of.size(); ++f) {
    if (of[f] >= segments.size())
      throw_input_error(Error_kind::bad_parameter, caller, ": face ", f, " is in segment ", of[f],
                        " but there are only ", segments.size(), " segments");
    ++size[of[f]];
  }
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const auto& seg = segments[s];
    if (size[s] == 0)
      throw_input_error(Error_kind::bad_parameter, caller, ": segment ", s, " has no face");
    if (!seg.faces.empty()) {
      bool same = seg.faces.size() == size[s];
      for (std::size_t f : seg.faces)
        same = same && f < of.size() && of[f] == s;
      if (!same)
        throw_input_error(Error_kind::bad_parameter, caller, ": the faces listed by segment ", s,
                          " are not those that face_segment puts in it");
    }
    if (seg.kind == Plumber_segment_kind::cap && seg.tube != npos &&
        (seg.tube >= segments.size() || segments[seg.tube].kind != Plumber_segment_kind::tube))
      throw_input_error(Error_kind::bad_parameter, caller, ": cap ", s, " ends segment ", seg.tube,
                        ", which is not a tube");
    if (!seg.skeleton_radius.empty() && seg.skeleton_radius.size() != seg.skeleton.size())
      throw_input_error(Error_kind::bad_parameter, caller, ": segment ", s, " has ", seg.skeleton.size(),
                        " skeleton points but ", seg.skeleton_radius.size(), " skeleton radii");
    for (const auto& p : seg.skeleton)
      if (!std::isfinite(norm(to_vec(p))))
        throw_input_error(Error_kind::bad_parameter, caller, ": segment ", s, " has a non-finite skeleton point");
    for (double r : seg.skeleton_radius)
      if (!std::isfinite(r))
        throw_input_error(Error_kind::bad_parameter, caller, ": segment ", s, " has a non-finite skeleton radius");
  }
}

/// What the measures need of the mesh: positions and faces by index, the segment of each face.
template <class TriangleMesh, class VIM, class FIM, class VPM>
struct Indexed_mesh
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  const TriangleMesh& tm;
  VIM vim;
  FIM fim;
  VPM vpm;
  const std::vector<std::size_t>& face_segment;

  std::size_t segment(face_descriptor f) const { return face_segment[get(fim, f)]; }
  Vec position(vertex_descriptor v) const { return to_vec(get(vpm, v)); }
  std::array<Vec, 3> triangle(face_descriptor f) const
  {
    const auto h = halfedge(f, tm);
    return {position(source(h, tm)), position(target(h, tm)), position(target(next(h, tm), tm))};
  }
};

/// The loop as a `Shape_graph_loop` (points, length, neighbours).
template <class GT, class IM, class TM>
Shape_graph_loop<GT> make_loop(const IM& m, const Segment_loop<TM>& loop)
{
  Shape_graph_loop<GT> out;
  for (std::size_t i = 0; i < loop.halfedges.size(); ++i) {
    const auto h = loop.halfedges[i];
    out.points.push_back(to_point<GT>(m.position(source(h, m.tm))));
    out.length += norm(sub(m.position(target(h, m.tm)), m.position(source(h, m.tm))));
    if (loop.across[i] == no_segment)
      out.on_mesh_border = true;
    else
      out.neighbours.push_back(loop.across[i]);
  }
  std::sort(out.neighbours.begin(), out.neighbours.end());
  out.neighbours.erase(std::unique(out.neighbours.begin(), out.neighbours.end()), out.neighbours.end());
  return out;
}

/// Area, area-weighted centroid of the faces of each segment.
template <class GT, class IM>
void set_areas(const IM& m, std::vector<Shape_graph_node<GT>>& nodes)
{
  std::vector<Vec> weighted(nodes.size(), Vec{0, 0, 0});
  for (auto f : faces(m.tm)) {
    const auto t = m.triangle(f);
    const double a = 0.5 * norm(cross(sub(t[1], t[0]), sub(t[2], t[0])));
    auto& node = nodes[m.segment(f)];
    ++node.faces;
    node.area += a;
    for (int d = 0; d < 3; ++d)
      weighted[node.segment][std::size_t(d)] += a * (t[0][std::size_t(d)] + t[1][std::size_t(d)] + t[2][std::size_t(d)]) / 3;
  }
  for (auto& node : nodes)
    if (node.area > 0)
      node.barycenter = to_point<GT>({weighted[node.segment][0] / node.area, weighted[node.segment][1] / node.area,
                                      weighted[node.segment][2] / node.area});
}

/// Genus and signed closed volume of each body (divergence theorem about its centroid).
template <class GT, class IM>
void set_body_measures(const IM& m, std::vector<Shape_graph_node<GT>>& nodes)
{
  using TM = std::remove_const_t<std::remove_reference_t<decltype(m.tm)>>;
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  using edge_descriptor = typename boost::graph_traits<TM>::edge_descriptor;
  std::vector<std::unordered_map<vertex_descriptor, bool, boost::hash<vertex_descriptor>>> verts(nodes.size());
  std::vector<std::unordered_map<edge_descriptor, bool, boost::hash<edge_descriptor>>> edges_of(nodes.size());
  for (auto f : faces(m.tm)) {
    const std::size_t s = m.segment(f);
    if (nodes[s].kind != Plumber_segment_kind::body)
      continue;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, m.tm), m.tm)) {
      verts[s][target(h, m.tm)] = true;
      edges_of[s][edge(h, m.tm)] = true;
    }
    const Vec o = to_vec(nodes[s].barycenter);
    const auto t = m.triangle(f);
    nodes[s].volume += dot(sub(t[0], o), cross(sub(t[1], o), sub(t[2], o))) / 6;
  }
  for (auto& node : nodes) {
    if (node.kind != Plumber_segment_kind::body)
      continue;
    const long chi = long(verts[node.segment].size()) - long(edges_of[node.segment].size()) + long(node.faces);
    node.genus = (2 - chi - long(node.loops.size())) / 2;
    const Vec o = to_vec(node.barycenter);
    for (const auto& loop : node.loops) {
      Vec c{0, 0, 0};
      for (const auto& p : loop.points)
        for (int d = 0; d < 3; ++d)
          c[std::size_t(d)] += to_vec(p)[std::size_t(d)] / double(loop.points.size());
      // the closing fan runs along each edge against the loop's direction
      for (std::size_t i = 0; i < loop.points.size(); ++i) {
        const Vec a = to_vec(loop.points[i]), b = to_vec(loop.points[(i + 1) % loop.points.size()]);
        node.volume += dot(sub(b, o), cross(sub(a, o), sub(c, o))) / 6;
      }
      node.holes += loop.neighbours.empty() ? 0 : 1;
    }
  }
}

/// 2π minus the angles at `v` of its faces.
template <class IM, class V>
double angle_defect(const IM& m, V v)
{
  double sum = 0;
  for (auto h : CGAL::halfedges_around_target(halfedge(v, m.tm), m.tm)) {
    if (is_border(h, m.tm))
      continue;
    const Vec p = m.position(v), a = m.position(source(h, m.tm)), b = m.position(target(next(h, m.tm), m.tm));
    const Vec u = sub(a, p), w = sub(b, p);
    sum += std::atan2(norm(cross(u, w)), dot(u, w));
  }
  return 2 * 3.14159265358979323846 - sum;
}

/// Basis, tip and curvature maxima of each cap.
template <class GT, class IM>
void set_cap_measures(const IM& m, std::vector<Shape_graph_node<GT>>& nodes)
{
  using TM = std::remove_const_t<std::remove_reference_t<decltype(m.tm)>>;
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  const std::size_t npos = Shape_graph_node<GT>::npos;
  for (auto& node : nodes) {
    if (node.kind != Plumber_segment_kind::cap)
      continue;
    Vec c{0, 0, 0};
    std::size_t count = 0;
    Vec area{0, 0, 0};
    for (const auto& loop : node.loops) {
      const bool basis = node.tube == npos ? !loop.neighbours.empty()
                                           : std::binary_search(loop.neighbours.begin(), loop.neighbours.end(), node.tube);
      if (!basis)
        continue;
      node.basis_length += loop.length;
      for (std::size_t i = 0; i < loop.points.size(); ++i) {
        const Vec a = to_vec(loop.points[i]), b = to_vec(loop.points[(i + 1) % loop.points.size()]);
        const Vec x = cross(a, b);
        for (int d = 0; d < 3; ++d) {
          area[std::size_t(d)] += x[std::size_t(d)] / 2;
          c[std::size_t(d)] += a[std::size_t(d)];
        }
        ++count;
      }
    }
    node.basis_area = norm(area);
    if (count > 0)
      node.basis_center = to_point<GT>({c[0] / double(count), c[1] / double(count), c[2] / double(count)});
  }
  // tip and curvature extremum: over the vertices of each cap's faces, in index order
  std::vector<std::vector<vertex_descriptor>> cap_vertices(nodes.size());
  for (auto f : faces(m.tm)) {
    const std::size_t s = m.segment(f);
    if (nodes[s].kind == Plumber_segment_kind::cap)
      for (auto h : CGAL::halfedges_around_face(halfedge(f, m.tm), m.tm))
        cap_vertices[s].push_back(target(h, m.tm));
  }
  const auto inner = [&](vertex_descriptor v, std::size_t s) {
    for (auto h : CGAL::halfedges_around_target(halfedge(v, m.tm), m.tm))
      if (is_border(h, m.tm) || m.segment(face(h, m.tm)) != s)
        return false;
    return true;
  };
  for (auto& node : nodes) {
    auto& vs = cap_vertices[node.segment];
    if (vs.empty())
      continue;
    const auto by_index = [&](vertex_descriptor a, vertex_descriptor b) { return get(m.vim, a) < get(m.vim, b); };
    std::sort(vs.begin(), vs.end(), by_index);
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    const Vec c = to_vec(node.basis_center);
    node.tip = to_point<GT>(m.position(vs.front()));
    for (auto v : vs) {
      const double d = norm(sub(m.position(v), c));
      if (d > node.tip_distance) { // strict: the first of equals (smallest index) is kept
        node.tip_distance = d;
        node.tip = to_point<GT>(m.position(v));
      }
    }
    node.curvature_extremum = node.tip;
    bool found = false;
    for (auto v : vs) {
      if (!inner(v, node.segment))
        continue;
      const double k = angle_defect(m, v);
      if (!found || k > node.angle_defect) {
        found = true;
        node.angle_defect = k;
        node.curvature_extremum = to_point<GT>(m.position(v));
      }
    }
  }
}

/// Two arcs join the same pair of nodes on different loops of the tube `t`.
template <class GT>
bool touches_twice(const std::vector<Shape_graph_arc<GT>>& arcs, const Shape_graph_arc<GT>& a, std::size_t t)
{
  const std::size_t other = a.source == t ? a.target : a.source;
  const std::size_t loop = a.source == t ? a.source_loop : a.target_loop;
  for (const auto& b : arcs) {
    const bool same_pair = (b.source == t && b.target == other) || (b.target == t && b.source == other);
    if (same_pair && (b.source == t ? b.source_loop : b.target_loop) != loop)
      return true;
  }
  return false;
}

inline Shape_graph_arc_kind arc_kind(Plumber_segment_kind a, Plumber_segment_kind b)
{
  using K = Plumber_segment_kind;
  const auto has = [&](K x, K y) { return (a == x && b == y) || (a == y && b == x); };
  if (has(K::tube, K::body)) return Shape_graph_arc_kind::tube_body;
  if (has(K::tube, K::tube)) return Shape_graph_arc_kind::tube_tube;
  if (has(K::cap, K::tube)) return Shape_graph_arc_kind::cap_tube;
  if (has(K::cap, K::body)) return Shape_graph_arc_kind::cap_body;
  if (has(K::cap, K::cap)) return Shape_graph_arc_kind::cap_cap;
  return Shape_graph_arc_kind::body_body;
}

/// Writes `x` as JSON: 17 significant digits (reads back bit for bit), `null` if not finite.
/// An index, or null for `none`.
inline void write_json_index(std::ostream& out, std::size_t index, std::size_t none)
{
  if (index == none)
    out << "null";
  else
    out << index;
}

inline void write_json_number(std::ostream& out, double x)
{
  if (std::isfinite(x))
    out << x;
  else
    out << "null";
}

template <class Point>
void write_json_point(std::ostream& out, const Point& p)
{
  const Vec v = to_vec(p);
  out << '[';
  write_json_number(out, v[0]);
  out << ',';
  write_json_number(out, v[1]);
  out << ',';
  write_json_number(out, v[2]);
  out << ']';
}

template <class Point>
void write_json_points(std::ostream& out, const std::vector<Point>& points)
{
  out << '[';
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i)
      out << ',';
    write_json_point(out, points[i]);
  }
  out << ']';
}

/// Restores a stream's precision and flags on destruction.
struct Stream_state
{
  std::ostream& out;
  std::streamsize precision;
  std::ios_base::fmtflags flags;
  explicit Stream_state(std::ostream& o) : out(o), precision(o.precision()), flags(o.flags()) {}
  ~Stream_state()
  {
    out.precision(precision);
    out.flags(flags);
  }
};

template <class GT>
void write_json_node(std::ostream& out, const Shape_graph_node<GT>& n)
{
  const std::size_t npos = Shape_graph_node<GT>::npos;
  out << "{\"index\":" << n.segment << ",\"kind\":\"" << to_string(n.kind) << "\",\"faces\":" << n.faces
      << ",\"area\":";
  write_json_number(out, n.area);
  out << ",\"barycenter\":";
  write_json_point(out, n.barycenter);
  out << ",\"loops\":[";
  for (std::size_t i = 0; i < n.loops.size(); ++i) {
    out << (i ? "," : "") << "{\"length\":";
    write_json_number(out, n.loops[i].length);
    out << ",\"neighbours\":[";
    for (std::size_t k = 0; k < n.loops[i].neighbours.size(); ++k)
      out << (k ? "," : "") << n.loops[i].neighbours[k];
    out << "],\"on_mesh_border\":" << (n.loops[i].on_mesh_border ? "true" : "false") << '}';
  }
  out << ']';
  if (n.kind != Plumber_segment_kind::body) {
    out << ",\"scale\":";
    write_json_index(out, n.scale, npos);
    out << ",\"radius\":";
    write_json_number(out, n.radius);
    out << ",\"axis_length\":";
    write_json_number(out, n.axis_length);
  }
  if (n.kind == Plumber_segment_kind::tube) {
    out << ",\"mean_radius\":";
    write_json_number(out, n.mean_radius);
  } else if (n.kind == Plumber_segment_kind::body) {
    out << ",\"holes\":" << n.holes << ",\"genus\":" << n.genus << ",\"volume\":";
    write_json_number(out, n.volume);
  } else {
    out << ",\"tube\":";
    write_json_index(out, n.tube, npos);
    out << ",\"basis_length\":";
    write_json_number(out, n.basis_length);
    out << ",\"basis_area\":";
    write_json_number(out, n.basis_area);
    out << ",\"basis_center\":";
    write_json_point(out, n.basis_center);
    out << ",\"tip\":";
    write_json_point(out, n.tip);
    out << ",\"tip_distance\":";
    write_json_number(out, n.tip_distance);
    out << ",\"curvature_extremum\":";
    write_json_point(out, n.curvature_extremum);
    out << ",\"angle_defect\":";
    write_json_number(out, n.angle_defect);
  }
  out << '}';
}

template <class GT>
void write_json_arc(std::ostream& out, const Shape_graph_arc<GT>& a)
{
  out << "{\"source\":" << a.source << ",\"target\":" << a.target << ",\"kind\":\"" << to_string(a.kind)
      << "\",\"junction\":\"" << to_string(a.junction) << "\",\"source_loop\":" << a.source_loop
      << ",\"target_loop\":" << a.target_loop << ",\"closed\":" << (a.closed ? "true" : "false") << ",\"length\":";
  write_json_number(out, a.length);
  out << ",\"curve\":";
  write_json_points(out, a.curve);
  out << '}';
}

/// The point drawn for a node: a tube's skeleton point at half its length, a cap's tip, a
/// body's centroid.
template <class GT>
Vec node_anchor(const Shape_graph_node<GT>& node, const Plumber_segment<GT>& segment)
{
  if (node.kind == Plumber_segment_kind::cap && node.faces > 0)
    return to_vec(node.tip);
  if (node.kind == Plumber_segment_kind::tube && !segment.skeleton.empty()) {
    const double half = polyline_length(segment.skeleton) / 2;
    double walked = 0;
    for (std::size_t i = 1; i < segment.skeleton.size(); ++i) {
      const Vec a = to_vec(segment.skeleton[i - 1]), b = to_vec(segment.skeleton[i]);
      const double l = norm(sub(b, a));
      if (walked + l >= half && l > 0) {
        const double t = (half - walked) / l;
        return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
      }
      walked += l;
    }
    return to_vec(segment.skeleton.front());
  }
  return to_vec(node.barycenter);
}

/// The colour of a segment of a kind: blue tubes, orange caps, light grey bodies, alternating
/// in lightness so that neighbouring segments of one kind stay apart.
inline IO::Rgb kind_color(Plumber_segment_kind kind, std::size_t segment)
{
  const IO::Rgb base = kind == Plumber_segment_kind::tube  ? IO::Rgb{78, 121, 167}
                       : kind == Plumber_segment_kind::cap ? IO::Rgb{242, 142, 43}
                                                           : IO::Rgb{205, 200, 190};
  return render::mix(base, IO::Rgb{255, 255, 255}, 0.18 * double(segment % 3));
}

} // namespace shape_graph
} // namespace internal

/// \name The shape graph
/// @{

/// The shape graph of `segmentation` on `tm` (thesis Section 2.8): one node per segment with the
/// labels of its kind (tube: radius, mean radius, axis length; body: holes, genus, volume; cap:
/// basis section, axis length, tip, curvature extremum), one arc per maximal curve of edges along
/// which two segments are glued, each arc with a tube end marked H (the other node touches the
/// tube on two of its boundary loops) or T. The segmentation need not come from
/// `plumber_segmentation()`: any assignment of faces to tubes, caps and bodies works, and the
/// mesh may have borders (border edges glue nothing). Neither `tm` nor `segmentation` is modified.
///
/// \ingroup PkgSmaApplications
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \tparam GeomTraits the kernel of the segmentation's points
/// \smaTParamNP
/// \param tm the mesh the segmentation is of
/// \param segmentation the segment of every face (indexed by the `face_index_map`) and the segments
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{an index of the vertices of `tm`\, which breaks the ties of the tip and curvature maxima}
///     \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{the face index `segmentation.face_segment` refers to}
///     \cgalParamType{a model of `ReadablePropertyMap` from `face_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the graph: nodes indexed like `segmentation.segments`
/// \throws Invalid_input the kinds of `check_surface_mesh()`; `bad_parameter` when
///         `face_segment` does not have one entry per face, names a segment out of range, leaves
///         a segment without a face, disagrees with a segment's `faces`, when a cap's `tube` is
///         not a tube, or a skeleton has non-finite points or a radius count differing from its
///         point count
/// \note O(n + Σ_t V_t) for n halfedges, plus O(a²) for a arcs (the H/T classification)
template <class TriangleMesh, class GeomTraits, class NamedParameters = parameters::Default_named_parameters>
Shape_graph<GeomTraits> shape_graph(const TriangleMesh& tm, const Plumber_result<GeomTraits>& segmentation,
                                    const NamedParameters& np = parameters::default_values())
{
  namespace sg = internal::shape_graph;
  const std::string caller = "shape_graph";
  internal::check_surface_mesh(tm, caller, Surface_requirements(), np);
  sg::check_segmentation(segmentation, std::size_t(num_faces(tm)), caller);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  auto vpm = internal::vertex_point_map(tm, np);
  const sg::Indexed_mesh<TriangleMesh, decltype(vim), decltype(fim), decltype(vpm)> m{
      tm, vim, fim, vpm, segmentation.face_segment};

  Shape_graph<GeomTraits> g;
  g.nodes.resize(segmentation.segments.size());
  for (std::size_t s = 0; s < g.nodes.size(); ++s) {
    const auto& seg = segmentation.segments[s];
    auto& node = g.nodes[s];
    node.kind = seg.kind;
    node.segment = s;
    if (seg.kind == Plumber_segment_kind::body)
      continue;
    node.scale = seg.scale;
    node.radius = seg.radius;
    node.axis_length = sg::polyline_length(seg.skeleton);
    if (seg.kind == Plumber_segment_kind::cap)
      node.tube = seg.tube;
    else
      node.mean_radius = seg.skeleton_radius.empty()
                             ? seg.radius
                             : std::accumulate(seg.skeleton_radius.begin(), seg.skeleton_radius.end(), 0.0) /
                                   double(seg.skeleton_radius.size());
  }
  sg::set_areas(m, g.nodes);

  // loops, numbered per segment
  const auto loops = sg::segment_loops(tm, [&](auto f) { return m.segment(f); });
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  std::unordered_map<halfedge_descriptor, std::size_t, boost::hash<halfedge_descriptor>> loop_of;
  std::vector<std::size_t> local(loops.size());
  for (std::size_t l = 0; l < loops.size(); ++l) {
    auto& node = g.nodes[loops[l].segment];
    local[l] = node.loops.size();
    node.loops.push_back(sg::make_loop<GeomTraits>(m, loops[l]));
    for (auto h : loops[l].halfedges)
      loop_of[h] = l;
  }
  sg::set_body_measures(m, g.nodes);
  sg::set_cap_measures(m, g.nodes);

  // arcs: the runs of the segment with the smaller index
  for (const auto& run : sg::loop_runs(loops)) {
    const auto& loop = loops[run.loop];
    if (run.across == sg::no_segment || run.across < loop.segment)
      continue;
    Shape_graph_arc<GeomTraits> arc;
    arc.source = loop.segment;
    arc.target = run.across;
    arc.kind = sg::arc_kind(g.nodes[arc.source].kind, g.nodes[arc.target].kind);
    arc.source_loop = local[run.loop];
    const std::size_t n = loop.halfedges.size();
    arc.target_loop = local[loop_of.at(opposite(loop.halfedges[run.first], tm))];
    arc.closed = run.whole_loop;
    for (std::size_t k = 0; k < run.count; ++k) {
      const auto h = loop.halfedges[(run.first + k) % n];
      arc.curve.push_back(sg::to_point<GeomTraits>(m.position(source(h, tm))));
      arc.length += sg::norm(sg::sub(m.position(target(h, tm)), m.position(source(h, tm))));
    }
    if (!arc.closed)
      arc.curve.push_back(
          sg::to_point<GeomTraits>(m.position(target(loop.halfedges[(run.first + run.count - 1) % n], tm))));
    g.arcs.push_back(std::move(arc));
  }
  for (auto& a : g.arcs) {
    const bool tube_source = g.nodes[a.source].kind == Plumber_segment_kind::tube;
    const bool tube_target = g.nodes[a.target].kind == Plumber_segment_kind::tube;
    if (!tube_source && !tube_target)
      continue;
    const bool h = (tube_source && sg::touches_twice(g.arcs, a, a.source)) ||
                   (tube_target && sg::touches_twice(g.arcs, a, a.target));
    a.junction = h ? Shape_graph_junction::h_junction : Shape_graph_junction::t_junction;
  }
  return g;
}

/// @}

/// \name Writers
/// @{

/// Writes `graph` as one JSON object {"nodes": [...], "arcs": [...], "components", "cycles"}:
/// each node with "index", "kind" and the fields of `Shape_graph_node` set for its kind (loops
/// as {"length", "neighbours", "on_mesh_border"}), each arc with "source", "target", "kind",
/// "junction", "source_loop", "target_loop", "closed", "length", "curve" (points as [x, y, z]).
/// Doubles are written with `max_digits10` significant digits, so they read back bit for bit;
/// the stream's precision and flags are restored afterwards. No dependency beyond the standard
/// library.
/// \ingroup PkgSmaApplications
/// \tparam GeomTraits the kernel of the graph
/// \param out the output stream
/// \param graph the shape graph
/// \throws nothing itself; the stream's state tells whether writing succeeded
/// \note O(size of the graph)
template <class GeomTraits>
void write_shape_graph_json(std::ostream& out, const Shape_graph<GeomTraits>& graph)
{
  namespace sg = internal::shape_graph;
  const sg::Stream_state state(out);
  out.unsetf(std::ios_base::floatfield);
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "{\"nodes\":[";
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    out << (i ? ",\n" : "\n");
    sg::write_json_node(out, graph.nodes[i]);
  }
  out << "],\n\"arcs\":[";
  for (std::size_t i = 0; i < graph.arcs.size(); ++i) {
    out << (i ? ",\n" : "\n");
    sg::write_json_arc(out, graph.arcs[i]);
  }
  out << "],\n\"components\":" << graph.components() << ",\"cycles\":" << graph.cycle_count() << "}\n";
}

/// Writes `graph` in GraphViz's dot language: an undirected graph with one node "nI" per node
/// (ellipse for tubes, box for bodies, triangle for caps, labelled with its kind, index and
/// main measures) and one edge per arc (labelled "T" or "H" for the arcs of tubes).
/// \ingroup PkgSmaApplications
/// \tparam GeomTraits the kernel of the graph
/// \param out the output stream
/// \param graph the shape graph
/// \throws nothing itself; the stream's state tells whether writing succeeded
/// \note O(nodes + arcs)
template <class GeomTraits>
void write_shape_graph_dot(std::ostream& out, const Shape_graph<GeomTraits>& graph)
{
  const internal::shape_graph::Stream_state state(out);
  out.unsetf(std::ios_base::floatfield);
  out.precision(6);
  out << "graph shape_graph {\n";
  for (const auto& n : graph.nodes) {
    out << "  n" << n.segment << " [shape="
        << (n.kind == Plumber_segment_kind::tube ? "ellipse" : n.kind == Plumber_segment_kind::cap ? "triangle" : "box")
        << ", label=\"" << to_string(n.kind) << ' ' << n.segment;
    if (n.kind == Plumber_segment_kind::tube)
      out << "\\nmean radius " << n.mean_radius << "\\naxis " << n.axis_length;
    else if (n.kind == Plumber_segment_kind::cap)
      out << "\\nbasis " << n.basis_length << "\\naxis " << n.axis_length;
    else
      out << "\\nholes " << n.holes << "\\nvolume " << n.volume;
    out << "\"];\n";
  }
  for (const auto& a : graph.arcs) {
    out << "  n" << a.source << " -- n" << a.target;
    if (a.junction != Shape_graph_junction::none)
      out << " [label=\"" << to_string(a.junction) << "\"]";
    out << ";\n";
  }
  out << "}\n";
}

/// @}

/// \name Drawing
/// @{

/// A picture of the segmentation and its shape graph over `tm`: faces coloured by the kind of
/// their segment (tubes blue, caps orange, bodies light grey, alternating lightness between
/// segments of one kind), the skeleton polylines in dark blue, and the graph in black: a dot per
/// node (a tube's skeleton midpoint, a cap's tip, a body's centroid) and, for each arc, a line
/// from one node through the centroid of the contact curve to the other. The overlay is drawn
/// over everything (`polyline_depth_tolerance` infinite), since skeletons lie inside the
/// surface. The other options (size, camera, shading) are those of `options`; its colour
/// sources must be unset.
///
/// \ingroup PkgSmaApplications
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \tparam GeomTraits the kernel of the segmentation's points
/// \smaTParamNP
/// \param tm the mesh
/// \param segmentation the segmentation `graph` was computed from
/// \param graph `shape_graph(tm, segmentation, np)`
/// \param options image size, camera, shading (see `IO::Render_options`)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{an index of the vertices of `tm`\, which breaks the ties of the tip and curvature maxima}
///     \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{the face index `segmentation.face_segment` refers to}
///     \cgalParamType{a model of `ReadablePropertyMap` from `face_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the picture, `options.width` × `options.height`
/// \throws Invalid_input the kinds of `IO::render_mesh()`; `bad_parameter` when `graph` has not
///         one node per segment or the segmentation does not fit the mesh
/// \note O(faces + pixels)
template <class TriangleMesh, class GeomTraits, class NamedParameters = parameters::Default_named_parameters>
IO::Image render_shape_graph(const TriangleMesh& tm, const Plumber_result<GeomTraits>& segmentation,
                             const Shape_graph<GeomTraits>& graph,
                             IO::Render_options<TriangleMesh> options = IO::Render_options<TriangleMesh>(),
                             const NamedParameters& np = parameters::default_values())
{
  namespace sg = internal::shape_graph;
  sg::check_segmentation(segmentation, std::size_t(num_faces(tm)), "render_shape_graph");
  if (graph.nodes.size() != segmentation.segments.size())
    internal::throw_input_error(Error_kind::bad_parameter, "render_shape_graph: the graph has ", graph.nodes.size(),
                                " nodes but the segmentation ", segmentation.segments.size(), " segments");
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  options.face_color = [&](typename boost::graph_traits<TriangleMesh>::face_descriptor f) {
    const std::size_t s = segmentation.face_segment[get(fim, f)];
    return sg::kind_color(segmentation.segments[s].kind, s);
  };
  options.polyline_depth_tolerance = std::numeric_limits<double>::infinity();
  std::vector<sg::Vec> anchor;
  for (std::size_t s = 0; s < graph.nodes.size(); ++s) {
    anchor.push_back(sg::node_anchor(graph.nodes[s], segmentation.segments[s]));
    IO::Highlighted_polyline skeleton;
    for (const auto& p : segmentation.segments[s].skeleton)
      skeleton.points.push_back(sg::to_vec(p));
    skeleton.color = {20, 40, 110};
    skeleton.width = 3;
    if (skeleton.points.size() >= 2)
      options.polylines.push_back(std::move(skeleton));
  }
  for (const auto& a : graph.arcs) {
    sg::Vec c{0, 0, 0};
    for (const auto& p : a.curve)
      for (int d = 0; d < 3; ++d)
        c[std::size_t(d)] += sg::to_vec(p)[std::size_t(d)] / double(a.curve.size());
    IO::Highlighted_polyline line;
    // push_back, not an initializer list: GCC 12 misreads the latter's copy as a null memmove
    line.points.push_back(anchor[a.source]);
    line.points.push_back(c);
    line.points.push_back(anchor[a.target]);
    line.color = a.junction == Shape_graph_junction::h_junction ? IO::Rgb{200, 30, 30} : IO::Rgb{20, 20, 20};
    line.width = 2;
    options.polylines.push_back(std::move(line));
  }
  for (std::size_t s = 0; s < graph.nodes.size(); ++s) {
    IO::Highlighted_polyline dot;
    dot.points.push_back(anchor[s]);
    dot.color = internal::render::scaled(sg::kind_color(graph.nodes[s].kind, 0), 0.55);
    dot.width = 12;
    options.polylines.push_back(std::move(dot));
  }
  return IO::render_mesh(tm, options, np);
}

/// The face colour `render_shape_graph()` gives segment `segment` of kind `kind`: blue tubes,
/// orange caps, light grey bodies, alternating in lightness with the segment id so that
/// neighbouring segments of one kind stay apart; for colouring a segmentation elsewhere (a
/// mesh file) as in the picture and its `shape_graph_legend()`.
/// \ingroup PkgSmaApplications
/// \param kind the kind of the segment
/// \param segment the index of the segment in `Plumber_result::segments`
/// \returns the colour
/// \throws nothing
/// \note O(1)
inline IO::Rgb shape_graph_segment_color(Plumber_segment_kind kind, std::size_t segment)
{
  return internal::shape_graph::kind_color(kind, segment);
}

/// The legend of the face colours of `render_shape_graph()`: one line per kind of segment in
/// `graph` ("tube (n)", "cap (n)", "body (n)", with the colour of the kind; its segments
/// alternate in lightness around it), for the `legend` of the options passed to it.
/// \ingroup PkgSmaApplications
/// \tparam GeomTraits the kernel of the graph
/// \param graph the shape graph
/// \returns the legend
/// \throws nothing
/// \note O(nodes)
template <class GeomTraits>
IO::Legend shape_graph_legend(const Shape_graph<GeomTraits>& graph)
{
  IO::Legend legend;
  for (auto kind : {Plumber_segment_kind::tube, Plumber_segment_kind::cap, Plumber_segment_kind::body})
    if (const std::size_t n = graph.count(kind))
      legend.entries.push_back({internal::shape_graph::kind_color(kind, 0),
                                std::string(to_string(kind)) + " (" + std::to_string(n) + ")"});
  return legend;
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_SHAPE_GRAPH_H
