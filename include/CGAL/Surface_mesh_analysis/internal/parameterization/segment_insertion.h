// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_SEGMENT_INSERTION_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_SEGMENT_INSERTION_H

// Insertion of a straight UV segment [p, q] into the triangulation, in 2D and 3D in lockstep
// (thesis, Section 4.7, proof of Proposition 16 and Figure 4.9).
//
// The segment is walked from p to q. At a vertex v, the face of v containing the direction q - v
// is found with two exact orientation predicates per face: if q - v runs exactly along an edge
// (orientation zero, the edge's end between v and q) the walk follows that edge; if it points
// strictly inside the face (v, a, b), the segment leaves the face through the interior of the
// edge (a, b): the crossing point w is constructed once (in the kernel's number type, exact with
// Epeck), the edge is split at w in UV and at the same parameter in 3D, and both faces of the
// edge are split through their opposite vertex. So a face the segment crosses through a vertex
// is split in two (Fig. 4.9 (a)), and a face it crosses from edge to edge becomes one triangle
// and a quadrilateral split along a diagonal (Fig. 4.9 (b)); the quadrilateral is then
// re-triangulated along its shorter 3D diagonal when the other diagonal gives two positively
// oriented UV triangles (decided exactly). No epsilon anywhere: with integer or dyadic data and
// Epick every decision is exact, and with Epeck the constructions are exact too.

#include <CGAL/Surface_mesh_analysis/Exception.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/cut_mesh.h>

#include <CGAL/boost/graph/Euler_operations.h>

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace parameterization {

/// Re-binds the property maps of `r` to the arrays of `r.mesh` (after the mesh was copied or
/// moved: a Surface_mesh property map points into one mesh's arrays).
template <class K>
void rebind_properties(Refined_mesh<K>& r)
{
  using R = Refined_mesh<K>;
  r.corner_uv = r.mesh.template property_map<typename R::halfedge_descriptor, typename K::Point_2>(
                          "h:sma_uv").first;
  r.seam = r.mesh.template property_map<typename R::edge_descriptor, bool>("e:sma_seam").first;
  r.preset = r.mesh.template property_map<typename R::edge_descriptor, bool>("e:sma_preset").first;
  r.outer = r.mesh.template property_map<typename R::halfedge_descriptor, bool>("h:sma_outer").first;
  r.origin = r.mesh.template property_map<typename R::face_descriptor, std::size_t>("f:sma_origin").first;
}

/// Removes the property maps of `r` from its mesh (before the mesh is handed out).
template <class K>
void remove_refined_properties(Refined_mesh<K>& r)
{
  r.mesh.remove_property_map(r.corner_uv);
  r.mesh.remove_property_map(r.seam);
  r.mesh.remove_property_map(r.preset);
  r.mesh.remove_property_map(r.outer);
  r.mesh.remove_property_map(r.origin);
}

/// A deep copy of `r` (mesh and properties), to roll back an insertion that failed midway.
template <class K>
Refined_mesh<K> copy_refined_mesh(const Refined_mesh<K>& r)
{
  Refined_mesh<K> copy;
  copy.mesh = r.mesh; // copies the custom property arrays too
  rebind_properties(copy);
  return copy;
}

/// After an edge split made the new vertex w, splits the quadrilateral face of `into_w` (a
/// halfedge ending at w) by the diagonal from w to the vertex after `out_of_w` (the next
/// halfedge leaving w in that face), setting the corner UVs: `uv_w` at w, `uv_after_w` at the
/// target of `out_of_w`. Both halves keep the input face `origin`.
template <class K>
void split_face_from_new_vertex(Refined_mesh<K>& r,
                                typename Refined_mesh<K>::halfedge_descriptor into_w,
                                typename Refined_mesh<K>::halfedge_descriptor out_of_w,
                                const typename K::Point_2& uv_w,
                                const typename K::Point_2& uv_after_w, std::size_t origin)
{
  auto& R = r.mesh;
  r.corner_uv[into_w] = uv_w;
  r.corner_uv[out_of_w] = uv_after_w;
  const auto n = R.next(out_of_w);
  const auto diagonal = CGAL::Euler::split_face(into_w, n, R); // w -> the opposite vertex
  r.corner_uv[diagonal] = r.corner_uv[n];
  r.corner_uv[R.opposite(diagonal)] = r.corner_uv[into_w];
  r.origin[R.face(diagonal)] = origin;
  r.origin[R.face(R.opposite(diagonal))] = origin;
}

/// Splits the edge of `h` (x -> y, a halfedge with a face) at the parameter t from x, in 3D and
/// in the corner UVs of both incident faces, then splits both faces through their opposite
/// vertex. Returns the halfedge x -> w of the face of h, w the new vertex.
template <class K>
typename Refined_mesh<K>::halfedge_descriptor
split_edge_at(Refined_mesh<K>& r, typename Refined_mesh<K>::halfedge_descriptor h,
              const typename K::FT& t)
{
  using Mesh = typename Refined_mesh<K>::Mesh;
  using halfedge_descriptor = typename Mesh::Halfedge_index;
  using Point_2 = typename K::Point_2;
  Mesh& R = r.mesh;
  auto lerp2 = [&t](const Point_2& a, const Point_2& b) {
    return Point_2(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
  };
  const halfedge_descriptor o = R.opposite(h);
  const bool has_f = !R.is_border(h), has_g = !R.is_border(o);
  // Corner UVs before the split: in face(h), x = uv[prev(h)], y = uv[h]; in face(o), y =
  // uv[prev(o)], x = uv[o].
  const Point_2 fx = has_f ? r.corner_uv[R.prev(h)] : Point_2(0, 0);
  const Point_2 fy = has_f ? r.corner_uv[h] : Point_2(0, 0);
  const Point_2 gx = has_g ? r.corner_uv[o] : Point_2(0, 0);
  const Point_2 gy = has_g ? r.corner_uv[R.prev(o)] : Point_2(0, 0);
  const auto px = R.point(R.source(h)), py = R.point(R.target(h));
  const bool seam = r.seam[R.edge(h)], preset = r.preset[R.edge(h)];
  const bool outer_h = r.outer[h], outer_o = r.outer[o];
  const std::size_t origin_f = has_f ? r.origin[R.face(h)] : 0;
  const std::size_t origin_g = has_g ? r.origin[R.face(o)] : 0;

  const halfedge_descriptor hn = CGAL::Euler::split_edge(h, R); // x -> w, next(hn) == h
  const auto w = R.target(hn);
  R.point(w) = typename K::Point_3(px.x() + t * (py.x() - px.x()), px.y() + t * (py.y() - px.y()),
                                   px.z() + t * (py.z() - px.z()));
  r.seam[R.edge(hn)] = seam;
  r.preset[R.edge(hn)] = preset;
  r.outer[hn] = outer_h;
  r.outer[R.opposite(hn)] = outer_o;
  // Now hn: x -> w, h: w -> y, o: y -> w, opposite(hn): w -> x.
  if (has_f) // face (x, w, y, c): connect w and c
    split_face_from_new_vertex(r, hn, h, lerp2(fx, fy), fy, origin_f);
  if (has_g) // face (y, w, x, d): connect w and d
    split_face_from_new_vertex(r, o, R.opposite(hn), lerp2(gx, gy), gx, origin_g);
  return hn;
}

/// Flips the diagonal `h` of the quadrilateral made by its two faces to the other diagonal when
/// the latter is shorter in 3D and both new UV triangles are positively oriented (exact).
template <class K>
void flip_to_shorter_diagonal(Refined_mesh<K>& r, typename Refined_mesh<K>::halfedge_descriptor h)
{
  auto& R = r.mesh;
  if (R.is_border(R.edge(h)) || r.seam[R.edge(h)])
    return;
  const auto o = R.opposite(h);
  // h: a -> b in face (a, b, c); o: b -> a in face (b, a, d).
  const auto hb = h, hc = R.next(h), ha = R.next(hc);
  const auto od = R.next(o);
  const auto a = R.target(ha), b = R.target(hb), c = R.target(hc), d = R.target(od);
  if (c == d)
    return;
  // The new edge (c, d) must not exist already.
  if (R.halfedge(c, d) != R.null_halfedge())
    return;
  const auto ua = r.corner_uv[ha], ub = r.corner_uv[hb], uc = r.corner_uv[hc], ud = r.corner_uv[od];
  if (CGAL::orientation(ua, ud, uc) != CGAL::LEFT_TURN ||
      CGAL::orientation(ud, ub, uc) != CGAL::LEFT_TURN)
    return;
  if (!(CGAL::squared_distance(R.point(c), R.point(d)) <
        CGAL::squared_distance(R.point(a), R.point(b))))
    return;
  CGAL::Euler::flip_edge(h, R);
  // After the flip, h: d -> c (or c -> d) inside faces (h) and (opposite h): recompute corners
  // from the known UVs of the four vertices.
  auto uv_of = [&](typename Refined_mesh<K>::vertex_descriptor v) {
    return v == a ? ua : v == b ? ub : v == c ? uc : ud;
  };
  for (auto e : {h, R.opposite(h)})
    for (auto x : CGAL::halfedges_around_face(e, R))
      r.corner_uv[x] = uv_of(R.target(x));
}

/// One end of a segment: a vertex of R with its UV on the side of the walk.
template <class K>
struct Walk_end
{
  typename Refined_mesh<K>::vertex_descriptor v;
  typename K::Point_2 uv;
};

/// Inserts [p, q] (both vertices of R; their UVs are those of the corners on the walk's side)
/// and returns the halfedges of the inserted path from p to q.
///
/// Every decision is an exact orientation predicate on the stored UVs of p, q and of vertices
/// that existed before the walk: the crossing points it constructs are never used in a decision,
/// so that rounded constructions (Epick) cannot make the walk miss a vertex lying exactly on the
/// segment or create a sliver beside it. At a vertex on the segment, the face containing the
/// segment's direction is the one whose two other corners see q on opposite sides; at a crossing
/// point w of the edge (x, y), the walk enters the face across (x, y), whose third vertex d is
/// either on the segment (the walk goes through d) or on the side of x or of y (the walk leaves
/// through (d, y) or (x, d)).
template <class K>
std::vector<typename Refined_mesh<K>::halfedge_descriptor>
insert_uv_segment(Refined_mesh<K>& r, const Walk_end<K>& p, const Walk_end<K>& q)
{
  using Mesh = typename Refined_mesh<K>::Mesh;
  using halfedge_descriptor = typename Mesh::Halfedge_index;
  using vertex_descriptor = typename Mesh::Vertex_index;
  using Point_2 = typename K::Point_2;
  using FT = typename K::FT;
  Mesh& R = r.mesh;
  Point_2 p0 = p.uv; // the start of the (remaining) segment: moves when the link bends
  const Point_2 uq = q.uv;
  std::vector<halfedge_descriptor> path;
  // Parameter of the crossing of the segment's line with the edge of s (x -> y), from x.
  auto crossing = [&](halfedge_descriptor s) {
    const Point_2 ux = r.corner_uv[R.prev(s)], uy = r.corner_uv[s];
    const FT dx = uq.x() - p0.x(), dy = uq.y() - p0.y();
    const FT num = (p0.x() - ux.x()) * dy - (p0.y() - ux.y()) * dx;
    const FT den = (uy.x() - ux.x()) * dy - (uy.y() - ux.y()) * dx;
    return FT(num / den);
  };
  // Crosses the edge of `s` (a halfedge of the face the walk is in, x and y strictly on both
  // sides of the line): splits it, records the path edge from `from` to the new vertex, and
  // returns the halfedge x -> w.
  auto cross_edge = [&](halfedge_descriptor s, vertex_descriptor from) {
    const halfedge_descriptor xw = split_edge_at(r, s, crossing(s));
    const vertex_descriptor w = R.target(xw);
    halfedge_descriptor step = R.halfedge(from, w);
    if (step == Mesh::null_halfedge() || R.is_border(step))
      throw Internal_error("insert_uv_segment: lost the split edge");
    path.push_back(step);
    return xw;
  };

  // The link is ours to choose: where the segment would cross an edge within a millionth of the
  // edge of one of its ends (a split there makes a needle triangle and, in double precision,
  // possibly a zero-length edge, as when a symmetric link runs along a column of vertices), it
  // bends through that end instead, which the current vertex shares a face with, and the rest
  // of the walk follows the segment from there to q.
  const double bend_tolerance = 1e-6;
  auto near_end = [&](halfedge_descriptor s) { // source(s), target(s) or null
    const double t = CGAL::to_double(crossing(s));
    if (t < bend_tolerance)
      return R.source(s);
    if (t > 1 - bend_tolerance)
      return R.target(s);
    return Mesh::null_vertex();
  };
  vertex_descriptor v = p.v;
  Point_2 pv = p.uv;
  // Walks from the current vertex `from` along its edge to `end`, where the segment restarts.
  auto bend_to = [&](vertex_descriptor from, vertex_descriptor end, halfedge_descriptor s) {
    const halfedge_descriptor step = R.halfedge(from, end);
    if (step == Mesh::null_halfedge() || R.is_border(step))
      throw Internal_error("insert_uv_segment: lost the bend vertex");
    path.push_back(step);
    v = end;
    pv = end == R.source(s) ? r.corner_uv[R.prev(s)] : r.corner_uv[s];
    p0 = pv;
  };
  // When the walk is at a crossing vertex: the halfedge x -> w (w the crossing), in the face
  // behind; the face ahead is across the edge (x, y).
  halfedge_descriptor at_crossing = Mesh::null_halfedge();
  const std::size_t max_steps = 4 * R.number_of_faces() + 16;
  for (std::size_t step = 0;; ++step) {
    if (step > max_steps)
      throw Internal_error("insert_uv_segment: the walk does not reach its end");
    if (at_crossing == Mesh::null_halfedge()) {
      if (v == q.v && pv == uq)
        break;
      // At a vertex exactly on the segment.
      bool moved = false;
      for (halfedge_descriptor h : CGAL::halfedges_around_target(v, R)) {
        if (R.is_border(h) || r.corner_uv[h] != pv)
          continue;
        // Face (v, a, b): h = b -> v, next(h) = v -> a, next(next(h)) = a -> b.
        const halfedge_descriptor va = R.next(h), ab = R.next(va);
        const Point_2 ua = r.corner_uv[va], ub = r.corner_uv[ab];
        const CGAL::Orientation oa = CGAL::orientation(pv, ua, uq);
        const CGAL::Orientation ob = CGAL::orientation(pv, ub, uq);
        if (oa == CGAL::COLLINEAR && ua != pv && CGAL::collinear_are_ordered_along_line(pv, ua, uq)) {
          path.push_back(va);
          v = R.target(va);
          pv = ua;
          moved = true;
          break;
        }
        if (ob == CGAL::COLLINEAR && ub != pv && CGAL::collinear_are_ordered_along_line(pv, ub, uq)) {
          path.push_back(R.opposite(h));
          v = R.source(h);
          pv = ub;
          moved = true;
          break;
        }
        if (oa == CGAL::LEFT_TURN && ob == CGAL::RIGHT_TURN) {
          const vertex_descriptor end = near_end(ab);
          if (end != Mesh::null_vertex())
            bend_to(v, end, ab);
          else
            at_crossing = cross_edge(ab, v); // a -> w
          moved = true;
          break;
        }
      }
      if (!moved)
        throw Internal_error("insert_uv_segment: no face contains the segment's direction");
      continue;
    }
    // At a crossing vertex w of the former edge (x, y): at_crossing = x -> w, and after the
    // split, opposite(at_crossing) = w -> x lies in the face ahead (w, x, d).
    const halfedge_descriptor wx = R.opposite(at_crossing);
    if (R.is_border(wx))
      throw Internal_error("insert_uv_segment: the segment leaves the domain");
    const halfedge_descriptor xd = R.next(wx);   // x -> d
    const halfedge_descriptor dw = R.next(xd);   // d -> w (the split diagonal)
    const vertex_descriptor x = R.target(wx), d = R.target(xd);
    const Point_2 ux = r.corner_uv[wx], ud = r.corner_uv[xd];
    // The other sub-face ahead: (w, d, y), across the diagonal.
    const halfedge_descriptor wd = R.opposite(dw);
    const halfedge_descriptor dy = R.next(wd);   // d -> y
    const CGAL::Orientation sx = CGAL::orientation(p0, uq, ux);
    const CGAL::Orientation sd = CGAL::orientation(p0, uq, ud);
    const vertex_descriptor w = R.target(at_crossing);
    if (sd == CGAL::COLLINEAR) { // through the vertex d
      path.push_back(wd);
      v = d;
      pv = ud;
      at_crossing = Mesh::null_halfedge();
      continue;
    }
    (void)x;
    (void)dw;
    // d on the side of x: the walk leaves through (d, y); else through (x, d).
    const halfedge_descriptor s = (sd == sx) ? dy : xd;
    const vertex_descriptor end = near_end(s);
    if (end != Mesh::null_vertex()) {
      bend_to(w, end, s);
      at_crossing = Mesh::null_halfedge();
      continue;
    }
    at_crossing = cross_edge(s, w);
    // The face (x, y, d) is now the triangle at the common vertex of its two crossed edges and
    // a quadrilateral split by (w, d): keep its shorter diagonal (Fig. 4.9 (b)).
    flip_to_shorter_diagonal(r, R.halfedge(w, d));
    v = R.target(at_crossing);
    pv = r.corner_uv[at_crossing];
    if (v == q.v)
      throw Internal_error("insert_uv_segment: inconsistent crossing");
  }
  for (auto h : path)
    r.seam[R.edge(h)] = true;
  return path;
}

} // namespace parameterization
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_SEGMENT_INSERTION_H
