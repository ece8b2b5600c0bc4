// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_SPHERE_TRACING_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_SPHERE_TRACING_H

// The sphere–mesh intersection of the thesis, Section 2.4 ("Algorithm and implementation
// details", the traversal with the queue Q and the function `intersection`) and Section 2.3.1
// (γ(p, R) = boundary of the component of M ∩ B(p, R) containing p), rewritten so that every
// combinatorial decision is an exact predicate of the kernel (DESIGN.md §4) and all radii of a
// center are handled in one traversal:
//
// 1. index of a vertex v = the smallest i with |v − c|² < R_i² (compare_squared_distance, exact),
//    n when v is in no ball; index of an edge = the smallest i with d²(c, edge) < R_i² (exact
//    point–segment comparison). Both by binary search over the radii: O(log n) predicates.
// 2. entry index of a face = the smallest i with the face in U(c, R_i): the faces of U(c, R_i) are
//    those reachable from the start faces through edges of index ≤ i, so the entry index is a
//    bottleneck (minimax) path value, computed by a Dijkstra with a bucket queue of n integer keys
//    (no floating-point key is ever compared).
// 3. a face of entry index e whose vertices have the largest index m is crossed by the spheres
//    e … m − 1 (for i ≥ m it is inside the ball); it is put in the crossed list of each of them.
// 4. for each radius, the crossed faces are traced: the crossing points of a face are listed
//    around it (an edge with ends in/out has one, out/in one, out/out crossed two), each point
//    being an exit (in → out along the face's boundary) or an entry; each exit is joined to the
//    next entry by an arc of the circle in the face's plane (T ∩ B is convex, so its boundary
//    alternates boundary pieces and arcs in cyclic order). A crossing point is named by its edge
//    and its rank along the edge, so the two faces of an edge name it the same way and arcs are
//    chained into curves without comparing coordinates. Curves that reach a border edge end there.
//
// The ball is open: a vertex exactly on a sphere is outside, an edge at distance exactly R is not
// crossed; this is the combinatorics of the sphere of radius R − ε for every small ε > 0, hence
// consistent (every crossing point has exactly one arc in each face of its edge).
//
// Geometry (positions of crossing points, arc lengths, centroids, normals) is computed in double
// from the kernel's coordinates and never feeds back into a decision.

// Implementation (the per-center cost is what the benchmark measures against a bare BFS):
// - the mesh is copied once into flat arrays (`Flat_mesh`: corners 3f + k, their vertices, edges
//   and opposite corners, coordinates, normals), shared read-only by the tracers of all threads;
// - a tracer owns mesh-sized scratch arrays allocated once and invalidated per center by stamps
//   (no per-center allocation of mesh-sized containers, no hashing);
// - a face subset (option) is applied when the flat copy is made: an edge between an allowed
//   face and another one has no opposite corner, so it is a border for the traversal and the
//   curves alike;
// - the inside test of a vertex, |v − c|² < R_i², is decided exactly: with a double kernel by a
//   certified floating-point filter (below) and the kernel's predicate when the filter cannot
//   decide; the radius index of a vertex is guessed from the double distance and then verified
//   by two such tests;
// - an edge's index is the smaller of its ends' unless the center projects strictly inside the
//   edge (two exact `angle_3` signs), the only case where the segment test is needed.

#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh_analysis/internal/vector_3_helpers.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace bubbles {

CGAL_SMA_USE_VECTOR_3_HELPERS;

constexpr double two_pi = 6.283185307179586476925286766559;
constexpr std::size_t no_index = std::size_t(-1);

/// One traced curve, in doubles (converted to the kernel's types by the public layer).
struct Traced_curve
{
  double length = 0;        // exact arc length or R·θ, as asked
  Vec3 centroid{0, 0, 0};   // centre of mass of the curve (exact arcs)
  Vec3 average_normal{0, 0, 0};
  Vec3 plane_normal{0, 0, 0};
  bool closed = true;
  std::size_t arcs = 0;
  std::vector<Vec3> points; // crossing points in curve order (when asked)
};

/// Result of one radius, in doubles.
template <class face_descriptor>
struct Traced_radius
{
  std::vector<Traced_curve> curves;
  std::vector<face_descriptor> region; // faces of U(c, R) (when asked)
};

/// The mesh as flat arrays. Corner 3f + k is the k-th halfedge of face index f counted from
/// `halfedge(f)`; its source is `corner_vertex[3f + k]`, its target the next corner's vertex.
template <class Point_3, class face_descriptor>
struct Flat_mesh
{
  std::vector<Point_3> points;              // by vertex index
  std::vector<Vec3> coords;                 // by vertex index, in double
  std::vector<std::size_t> corner_vertex;   // 3f + k → source vertex index
  std::vector<std::size_t> corner_edge;     // 3f + k → edge id
  std::vector<std::size_t> corner_opposite; // 3f + k → opposite corner, no_index at a border
  std::vector<std::size_t> edge_vertex;     // 2e, 2e + 1: ends, smaller vertex index first
  std::vector<Vec3> normals;                // by face index, unit (zero if degenerate)
  std::vector<char> allowed;                // by face index: in the face subset
  std::vector<face_descriptor> faces;       // by face index

  static std::size_t next_corner(std::size_t c) { return c % 3 == 2 ? c - 2 : c + 1; }
  std::size_t edge_count() const { return edge_vertex.size() / 2; }
};

/// Copies `tm` into a `Flat_mesh`; `subset`, when not empty, is the face subset by face index.
template <class Point_3, class TriangleMesh, class VertexPointMap, class VertexIndexMap, class FaceIndexMap>
std::shared_ptr<const Flat_mesh<Point_3, typename boost::graph_traits<TriangleMesh>::face_descriptor>>
make_flat_mesh(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim, FaceIndexMap fim,
               const std::vector<bool>& subset)
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  auto m = std::make_shared<Flat_mesh<Point_3, face_descriptor>>();
  const std::size_t nv = num_vertices(tm), nf = num_faces(tm);
  m->points.resize(nv);
  m->coords.resize(nv);
  for (auto v : vertices(tm)) {
    const Point_3& p = get(vpm, v);
    m->points[get(vim, v)] = p;
    m->coords[get(vim, v)] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }
  m->faces.resize(nf);
  m->allowed.assign(nf, 1);
  m->corner_vertex.resize(3 * nf);
  m->corner_opposite.assign(3 * nf, no_index);
  m->corner_edge.assign(3 * nf, no_index);
  m->normals.resize(nf);
  for (face_descriptor f : faces(tm)) {
    const std::size_t fi = get(fim, f);
    m->faces[fi] = f;
    if (!subset.empty())
      m->allowed[fi] = subset[fi] ? 1 : 0;
    halfedge_descriptor h = halfedge(f, tm);
    for (std::size_t k = 0; k < 3; ++k, h = next(h, tm))
      m->corner_vertex[3 * fi + k] = get(vim, source(h, tm));
    const Vec3& a = m->coords[m->corner_vertex[3 * fi]];
    const Vec3& b = m->coords[m->corner_vertex[3 * fi + 1]];
    const Vec3& c = m->coords[m->corner_vertex[3 * fi + 2]];
    m->normals[fi] = normalized(cross(b - a, c - a));
  }
  for (face_descriptor f : faces(tm)) {
    const std::size_t fi = get(fim, f);
    halfedge_descriptor h = halfedge(f, tm);
    for (std::size_t k = 0; k < 3; ++k, h = next(h, tm)) {
      const halfedge_descriptor o = opposite(h, tm);
      if (is_border(o, tm))
        continue;
      const std::size_t gi = get(fim, face(o, tm));
      if (!m->allowed[fi] || !m->allowed[gi])
        continue; // the subset's border behaves like the mesh's
      halfedge_descriptor g = halfedge(face(o, tm), tm);
      for (std::size_t j = 0; j < 3; ++j, g = next(g, tm))
        if (g == o)
          m->corner_opposite[3 * fi + k] = 3 * gi + j;
    }
  }
  // Edge ids: a corner and its opposite (processed first when smaller) share one.
  for (std::size_t c = 0; c < 3 * nf; ++c) {
    const std::size_t o = m->corner_opposite[c];
    if (o != no_index && o < c) {
      m->corner_edge[c] = m->corner_edge[o];
      continue;
    }
    m->corner_edge[c] = m->edge_count();
    const std::size_t a = m->corner_vertex[c], b = m->corner_vertex[Flat_mesh<Point_3, face_descriptor>::next_corner(c)];
    m->edge_vertex.push_back((std::min)(a, b));
    m->edge_vertex.push_back((std::max)(a, b));
  }
  return m;
}

/// The tracer: built once per mesh, `run()` once per center. One object per thread (it owns
/// scratch arrays); copies share the flat mesh, which is read-only.
template <class GeomTraits, class face_descriptor>
class Sphere_tracer
{
public:
  using Point_3 = typename GeomTraits::Point_3;
  using Segment_3 = typename GeomTraits::Segment_3;
  using FT = typename GeomTraits::FT;
  using Mesh_data = Flat_mesh<Point_3, face_descriptor>;

  Sphere_tracer(std::shared_ptr<const Mesh_data> mesh, const GeomTraits& gt) : m_(std::move(mesh)), gt_(gt)
  {
    const std::size_t nv = m_->coords.size(), nf = m_->faces.size(), ne = m_->edge_count();
    vertex_.assign(nv, Stamped());
    edge_stamp_.assign(ne, 0);
    edge_index_.assign(ne, 0);
    face_.assign(nf, Stamped());
    point_stamp_.assign(2 * ne, 0);
    point_start_.assign(2 * ne, no_index);
    point_end_.assign(2 * ne, no_index);
  }

  bool chord_angle = false;  // R·θ lengths instead of exact arcs
  bool keep_points = false;  // fill Traced_curve::points
  bool keep_region = false;  // fill Traced_radius::region
  std::size_t faces_visited = 0; // faces reached by the last run (inside the largest ball)

  const Mesh_data& mesh() const { return *m_; }

  /// Traces the curves of all `radii` (positive, increasing) around `center`; `start` are the
  /// face indices declared to contain the center (faces outside the subset are ignored).
  std::vector<Traced_radius<face_descriptor>> run(const Point_3& center, const std::vector<std::size_t>& start,
                                                  const std::vector<double>& radii)
  {
    set_center(center, radii);
    std::vector<Traced_radius<face_descriptor>> result(n_);
    grow(start, result);
    for (std::size_t i = 0; i < n_; ++i)
      trace(crossed_[i], i, result[i].curves);
    return result;
  }

  /// Whether vertex index `v` is strictly inside ball i of the current center, exactly (the
  /// inside test of the cost floor the benchmark compares with); call after `set_center()`.
  bool inside_ball(std::size_t v, std::size_t i) const
  {
    const Vec3 d = m_->coords[v] - c_;
    return ball_contains(v, dot(d, d), i);
  }

  /// Prepares the center and radii (called by `run()`; public for the benchmark's floor).
  void set_center(const Point_3& center, const std::vector<double>& radii)
  {
    center_ = center;
    c_ = {CGAL::to_double(center.x()), CGAL::to_double(center.y()), CGAL::to_double(center.z())};
    n_ = radii.size();
    radii_ = radii;
    r2_.clear();
    r2d_.clear();
    for (double r : radii) {
      const FT fr(r);
      r2_.push_back(fr * fr);
      r2d_.push_back(CGAL::to_double(r2_.back()));
    }
    ++stamp_;
  }

private:
  struct Arc
  {
    std::size_t from = 0, to = 0; // crossing-point ids (edge id * 2 + rank)
    Vec3 x{0, 0, 0}, y{0, 0, 0};  // their positions
    std::size_t f = 0;            // face index
    bool full_circle = false;
    bool same_edge = false;  // both ends on one edge (a both-out crossed edge)
    Vec3 edge_dir{0, 0, 0};  // then: that edge's direction in the face's orientation
  };

  // A value valid for the center of stamp `stamp` (one cache line for both).
  struct Stamped
  {
    std::uint64_t stamp = 0;
    std::size_t value = 0;
  };

  struct Crossing
  {
    std::size_t id;
    bool exit;
    std::size_t corner, edge;
    int rank;
  };

  // --- exact classification -------------------------------------------------------------------

  // With a double kernel, |v − c|² is computed in double: each difference has a relative error
  // ≤ u (u = 2⁻⁵³), each square ≤ 3u, and a sum of 3 non-negative terms ≤ 5u + O(u²) in all,
  // so |fl(d²) − d²| < 10⁻¹⁵ fl(d²) away from underflow and overflow; R_i² is the kernel's
  // double. A comparison outside that margin is decided; inside it the kernel decides.
  static constexpr bool double_kernel = std::is_same<FT, double>::value;

  bool ball_contains(std::size_t v, double d2, std::size_t i) const
  {
    if (double_kernel && d2 > 1e-280 && d2 < 1e280) {
      const double margin = 1e-15 * d2;
      if (d2 + margin < r2d_[i])
        return true;
      if (d2 - margin > r2d_[i])
        return false;
    }
    return gt_.compare_squared_distance_3_object()(center_, m_->points[v], r2_[i]) == CGAL::SMALLER;
  }

  bool edge_meets_ball(const Segment_3& s, std::size_t i) const
  {
    return gt_.compare_squared_distance_3_object()(center_, s, r2_[i]) == CGAL::SMALLER;
  }

  // Smallest i in [lo, hi) with pred(i), hi if none; pred is monotone (false … false true … true).
  template <class Pred>
  static std::size_t first_index(std::size_t lo, std::size_t hi, const Pred& pred)
  {
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (pred(mid))
        hi = mid;
      else
        lo = mid + 1;
    }
    return lo;
  }

  // Index of a vertex: the smallest i with v strictly inside ball i, n_ if none.
  std::size_t vertex_index(std::size_t v)
  {
    Stamped& slot = vertex_[v];
    if (slot.stamp == stamp_)
      return slot.value;
    slot.stamp = stamp_;
    const Vec3 d = m_->coords[v] - c_;
    const double d2 = dot(d, d);
    auto in = [&](std::size_t i) { return ball_contains(v, d2, i); };
    // The double guess is right unless d² is within rounding of some R_i²: verify it exactly.
    const std::size_t g = std::size_t(std::upper_bound(r2d_.begin(), r2d_.end(), d2) - r2d_.begin());
    const bool right = (g == n_ || in(g)) && (g == 0 || !in(g - 1));
    slot.value = right ? g : first_index(0, n_, in);
    return slot.value;
  }

  // The smaller index of the ends of edge e: an upper bound of its index.
  std::size_t edge_bound(std::size_t e)
  {
    return (std::min)(vertex_index(m_->edge_vertex[2 * e]), vertex_index(m_->edge_vertex[2 * e + 1]));
  }

  // Index of an edge: the smallest i with the closed segment meeting the open ball i, n_ if none.
  std::size_t edge_index(std::size_t e)
  {
    if (edge_stamp_[e] == stamp_)
      return edge_index_[e];
    edge_stamp_[e] = stamp_;
    const std::size_t a = m_->edge_vertex[2 * e], b = m_->edge_vertex[2 * e + 1];
    std::size_t r = edge_bound(e);
    // An end inside ball r makes the edge meet ball r. A smaller ball can only be met by the
    // interior, which needs the center to project strictly inside the edge; otherwise the
    // closest point of the edge is an end.
    if (r > 0 && projects_inside(a, b)) {
      const Segment_3 s(m_->points[a], m_->points[b]);
      auto meets = [&](std::size_t i) { return edge_meets_ball(s, i); };
      if (meets(r - 1))
        r = first_index(0, r - 1, meets);
    }
    edge_index_[e] = r;
    return r;
  }

  bool projects_inside(std::size_t a, std::size_t b) const
  {
    const auto angle = gt_.angle_3_object();
    const Point_3& pa = m_->points[a];
    const Point_3& pb = m_->points[b];
    return angle(center_, pa, pb) == CGAL::ACUTE && angle(center_, pb, pa) == CGAL::ACUTE;
  }

  // Faces: `value` is the entry index found so far; the stamp with its top bit set means done.
  bool set_entry(std::size_t fi, std::size_t key)
  {
    Stamped& slot = face_[fi];
    if (slot.stamp != stamp_ && slot.stamp != stamp_done()) {
      slot.stamp = stamp_;
      slot.value = key;
      return true;
    }
    if (slot.stamp == stamp_ && key < slot.value) {
      slot.value = key;
      return true;
    }
    return false;
  }
  std::uint64_t stamp_done() const { return stamp_ | (std::uint64_t(1) << 63); }
  bool face_done(std::size_t fi) const { return face_[fi].stamp == stamp_done(); }
  void mark_done(std::size_t fi) { face_[fi].stamp = stamp_done(); }

  // Steps 2 and 3: the bottleneck Dijkstra with a bucket queue over the radius indices; each face
  // popped at its entry index e is crossed by the spheres e … m − 1 (m: its last vertex's index).
  void grow(const std::vector<std::size_t>& start, std::vector<Traced_radius<face_descriptor>>& result)
  {
    buckets_.resize(n_);
    crossed_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      buckets_[i].clear();
      crossed_[i].clear();
    }
    faces_visited = 0;
    for (std::size_t f : start)
      if (m_->allowed[f] && set_entry(f, 0))
        buckets_[0].push_back(f);
    for (std::size_t k = 0; k < n_; ++k) {
      for (std::size_t j = 0; j < buckets_[k].size(); ++j) {
        const std::size_t f = buckets_[k][j];
        if (face_[f].value != k || face_done(f))
          continue;
        mark_done(f);
        ++faces_visited;
        const std::size_t index[3] = {vertex_index(m_->corner_vertex[3 * f]),
                                      vertex_index(m_->corner_vertex[3 * f + 1]),
                                      vertex_index(m_->corner_vertex[3 * f + 2])};
        const std::size_t m = (std::max)(index[0], (std::max)(index[1], index[2]));
        for (std::size_t j = 0; j < 3; ++j) {
          const std::size_t o = m_->corner_opposite[3 * f + j];
          if (o == no_index || face_done(o / 3))
            continue;
          // The key max(k, index of the edge) needs the edge's exact index only when its ends'
          // smaller index (an upper bound of the edge's) is above k.
          const std::size_t bound = (std::min)(index[j], index[j == 2 ? 0 : j + 1]);
          const std::size_t key = bound <= k ? k : (std::max)(k, edge_index(m_->corner_edge[3 * f + j]));
          if (key >= n_)
            continue;
          if (set_entry(o / 3, key))
            buckets_[key].push_back(o / 3);
        }
        for (std::size_t i = k; i < (std::min)(m, n_); ++i)
          crossed_[i].push_back(f);
        if (keep_region)
          for (std::size_t i = k; i < n_; ++i)
            result[i].region.push_back(m_->faces[f]);
      }
    }
  }

  // --- geometry ---------------------------------------------------------------------------------

  // Position of crossing point of rank k (0 or 1) along the canonical direction of edge e, for
  // radius i; computed from the canonical direction only, so both faces get the same bits.
  Vec3 crossing_point(std::size_t e, int k, std::size_t i) const
  {
    const Vec3& s = m_->coords[m_->edge_vertex[2 * e]];
    const Vec3& t = m_->coords[m_->edge_vertex[2 * e + 1]];
    const Vec3 d = t - s, w = s - c_;
    const double A = dot(d, d), B = 2 * dot(d, w), C = dot(w, w) - radii_[i] * radii_[i];
    const double disc = (std::max)(0., B * B - 4 * A * C);
    const double sq = std::sqrt(disc);
    // Stable roots of A t² + B t + C.
    const double q = -0.5 * (B + (B >= 0 ? sq : -sq));
    double t0, t1;
    if (q == 0) {
      t0 = t1 = (A > 0 ? -B / (2 * A) : 0);
    } else {
      t0 = q / A;
      t1 = C / q;
      if (t0 > t1)
        std::swap(t0, t1);
    }
    double u = (k == 0 ? t0 : t1);
    u = (std::min)(1., (std::max)(0., u));
    return s + u * d;
  }

  // Arc of face f from x to y (counterclockwise about the face normal), on the circle of the
  // sphere of radius `radius` in the face's plane.
  struct Arc_geometry
  {
    double exact_length = 0, chord_angle_length = 0;
    Vec3 centroid{0, 0, 0}; // centroid of the arc
    Vec3 q{0, 0, 0};        // circle centre
    double r = 0, phi = 0;  // circle radius, arc angle
    Vec3 n{0, 0, 0};        // face unit normal
  };

  Arc_geometry arc_geometry(const Arc& a, double radius) const
  {
    Arc_geometry g;
    const Vec3& p0 = m_->coords[m_->corner_vertex[3 * a.f]];
    g.n = m_->normals[a.f];
    const double dist = dot(c_ - p0, g.n);
    g.q = c_ - dist * g.n;
    g.r = std::sqrt((std::max)(0., radius * radius - dist * dist));
    if (a.full_circle) {
      g.phi = two_pi;
      g.centroid = g.q;
      g.exact_length = g.chord_angle_length = two_pi * g.r;
      return g;
    }
    const Vec3 u = a.x - g.q, w = a.y - g.q;
    const double cr = std::abs(dot(g.n, cross(u, w)));
    const double minor = std::atan2(cr, dot(u, w));
    // The counterclockwise arc from x to y is the minor one exactly when q is to the left of the
    // chord x → y. When both ends are on one edge, the chord runs against the edge's direction,
    // which is known exactly (robust even for a tiny chord: q is then about r from the edge's
    // line). Otherwise a chord shorter than rounding joins two points near a common vertex that
    // cut off a tiny corner: the minor arc. Elsewhere the test is only ambiguous when the chord
    // passes near q, where both arcs are about π.
    const Vec3 chord = a.y - a.x;
    const double scale = std::abs(a.x[0]) + std::abs(a.x[1]) + std::abs(a.x[2]) + std::abs(g.q[0]) +
                         std::abs(g.q[1]) + std::abs(g.q[2]);
    bool minor_arc;
    if (a.same_edge)
      minor_arc = dot(g.n, cross(-1. * a.edge_dir, g.q - a.x)) >= 0;
    else if (norm(chord) <= 1e-9 * g.r + 1e-13 * scale)
      minor_arc = true;
    else
      minor_arc = dot(g.n, cross(chord, g.q - a.x)) >= 0;
    g.phi = (minor_arc ? minor : two_pi - minor);
    g.exact_length = g.r * g.phi;
    if (chord_angle) {
      const Vec3 cx = a.x - c_, cy = a.y - c_;
      g.chord_angle_length = radius * std::atan2(norm(cross(cx, cy)), dot(cx, cy));
    }
    if (g.r > 0 && g.phi > 1e-12) {
      const Vec3 uu = (1 / g.r) * (a.x - g.q);
      const Vec3 vv = cross(g.n, uu);
      const double half = g.phi / 2;
      const Vec3 bis = std::cos(half) * uu + std::sin(half) * vv;
      g.centroid = g.q + (g.r * std::sin(half) / half) * bis;
    } else {
      g.centroid = 0.5 * (a.x + a.y);
    }
    return g;
  }

  // --- tracing ----------------------------------------------------------------------------------

  // The arcs starting / ending at a crossing point of the current radius (no_index if none).
  void touch_point(std::size_t id)
  {
    if (point_stamp_[id] != trace_stamp_) {
      point_stamp_[id] = trace_stamp_;
      point_start_[id] = point_end_[id] = no_index;
    }
  }
  std::size_t arc_starting_at(std::size_t id) const
  {
    return point_stamp_[id] == trace_stamp_ ? point_start_[id] : no_index;
  }
  std::size_t arc_ending_at(std::size_t id) const
  {
    return point_stamp_[id] == trace_stamp_ ? point_end_[id] : no_index;
  }

  // The crossing points around face f for radius i, in the face's order (see step 4).
  void list_crossings(std::size_t f, std::size_t i)
  {
    around_count_ = 0;
    for (std::size_t c = 3 * f; c < 3 * f + 3; ++c) {
      const std::size_t a = m_->corner_vertex[c], b = m_->corner_vertex[Mesh_data::next_corner(c)];
      const std::size_t e = m_->corner_edge[c];
      const bool a_in = vertex_index(a) <= i;
      const bool b_in = vertex_index(b) <= i;
      const bool forward = a < b; // the corner runs along the edge's canonical direction
      const std::size_t slot = 2 * e;
      // Single-crossing edges use rank 0 for the id (slot); their geometry picks the root by
      // which end is inside, encoded in `rank` along the canonical direction.
      if (a_in && !b_in) {
        around_[around_count_++] = {slot, true, c, e, forward ? 1 : 0};
      } else if (!a_in && b_in) {
        around_[around_count_++] = {slot, false, c, e, forward ? 0 : 1};
      } else if (!a_in && !b_in && edge_index(e) <= i) {
        // entry first, exit second along the corner; ranks along the canonical direction.
        around_[around_count_++] = {slot + (forward ? 0 : 1), false, c, e, forward ? 0 : 1};
        around_[around_count_++] = {slot + (forward ? 1 : 0), true, c, e, forward ? 1 : 0};
      }
    }
  }

  void add_arcs_of_face(std::size_t f, std::size_t i)
  {
    list_crossings(f, i);
    if (around_count_ == 0) {
      // Every vertex outside and no edge met: the ball pokes into the face's interior only,
      // which happens for a start face only (the center's own face): one full circle.
      Arc a;
      a.f = f;
      a.full_circle = true;
      arcs_.push_back(a);
      return;
    }
    const std::size_t count = around_count_;
    for (std::size_t j = 0; j < count; ++j) {
      if (!around_[j].exit)
        continue;
      const Crossing& x = around_[j];
      const Crossing& y = around_[(j + 1) % count];
      Arc a;
      a.f = f;
      a.from = x.id;
      a.to = y.id;
      if (x.corner == y.corner) {
        a.same_edge = true;
        a.edge_dir = m_->coords[m_->corner_vertex[Mesh_data::next_corner(x.corner)]] -
                     m_->coords[m_->corner_vertex[x.corner]];
      }
      a.x = crossing_point(x.edge, x.rank, i);
      a.y = crossing_point(y.edge, y.rank, i);
      touch_point(a.from);
      touch_point(a.to);
      point_start_[a.from] = arcs_.size();
      point_end_[a.to] = arcs_.size();
      arcs_.push_back(a);
    }
  }

  void trace(const std::vector<std::size_t>& crossed, std::size_t i, std::vector<Traced_curve>& out)
  {
    ++trace_stamp_;
    arcs_.clear();
    for (std::size_t f : crossed)
      add_arcs_of_face(f, i);

    // Chain arcs into curves.
    used_.assign(arcs_.size(), 0);
    for (std::size_t s = 0; s < arcs_.size(); ++s) {
      if (used_[s])
        continue;
      chain_.clear();
      bool closed = true;
      if (arcs_[s].full_circle) {
        chain_.push_back(s);
      } else {
        // Walk backwards to the first arc of an open curve (or around a closed one).
        std::size_t first = s;
        for (std::size_t guard = 0; guard <= arcs_.size(); ++guard) {
          const std::size_t before = arc_ending_at(arcs_[first].from);
          if (before == no_index) {
            closed = false;
            break;
          }
          if (before == s)
            break;
          first = before;
        }
        std::size_t cur = first;
        for (std::size_t guard = 0; guard <= arcs_.size(); ++guard) {
          chain_.push_back(cur);
          used_[cur] = 1;
          const std::size_t after = arc_starting_at(arcs_[cur].to);
          if (after == no_index || after == first)
            break;
          cur = after;
        }
      }
      used_[s] = 1;
      out.push_back(curve_from_arcs(closed, radii_[i]));
    }
  }

  Traced_curve curve_from_arcs(bool closed, double radius)
  {
    Traced_curve c;
    c.closed = closed;
    c.arcs = chain_.size();
    geo_.clear();
    double exact_total = 0;
    Vec3 weighted{0, 0, 0}, normal_sum{0, 0, 0};
    for (std::size_t k : chain_) {
      geo_.push_back(arc_geometry(arcs_[k], radius));
      const Arc_geometry& g = geo_.back();
      exact_total += g.exact_length;
      c.length += chord_angle ? g.chord_angle_length : g.exact_length;
      weighted = weighted + g.exact_length * g.centroid;
      normal_sum = normal_sum + g.n;
      if (keep_points && !arcs_[k].full_circle)
        c.points.push_back(arcs_[k].x);
    }
    if (keep_points && !closed && !chain_.empty())
      c.points.push_back(arcs_[chain_.back()].y);
    if (exact_total > 0) {
      c.centroid = (1 / exact_total) * weighted;
    } else {
      Vec3 sum{0, 0, 0};
      for (std::size_t k : chain_)
        sum = sum + 0.5 * (arcs_[k].x + arcs_[k].y);
      c.centroid = (1. / double(chain_.size())) * sum;
    }
    c.average_normal = normalized(normal_sum);
    // Vector area ½ ∮ (x − b) × dx; an arc ccw of angle φ about n on the circle (q, r) from x to
    // y contributes ½ ((q − b) × (y − x) + r² φ n). An open curve is closed by its chord.
    Vec3 area{0, 0, 0};
    for (std::size_t j = 0; j < chain_.size(); ++j) {
      const Arc& a = arcs_[chain_[j]];
      const Arc_geometry& g = geo_[j];
      area = area + 0.5 * (cross(g.q - c.centroid, a.y - a.x) + (g.r * g.r * g.phi) * g.n);
    }
    if (!closed) {
      const Vec3& end = arcs_[chain_.back()].y;
      const Vec3& begin = arcs_[chain_.front()].x;
      area = area + 0.5 * cross(end - c.centroid, begin - end);
    }
    c.plane_normal = normalized(area);
    return c;
  }

  std::shared_ptr<const Mesh_data> m_;
  GeomTraits gt_;

  Point_3 center_;
  Vec3 c_{0, 0, 0};
  std::size_t n_ = 0;
  std::vector<double> radii_, r2d_;
  std::vector<FT> r2_;
  // Scratch, valid for the current center (stamp_) or radius (trace_stamp_) only.
  std::uint64_t stamp_ = 0, trace_stamp_ = 0;
  std::vector<Stamped> vertex_, face_;
  std::vector<std::uint64_t> edge_stamp_, point_stamp_;
  std::vector<std::size_t> edge_index_, point_start_, point_end_;
  std::vector<std::vector<std::size_t>> buckets_, crossed_;
  std::array<Crossing, 6> around_; // at most two crossings per edge
  std::size_t around_count_ = 0;
  std::vector<Arc> arcs_;
  std::vector<char> used_;
  std::vector<std::size_t> chain_;
  std::vector<Arc_geometry> geo_;
};

} // namespace bubbles
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_SPHERE_TRACING_H
