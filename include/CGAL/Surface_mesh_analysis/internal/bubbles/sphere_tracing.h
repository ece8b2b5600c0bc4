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

#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace bubbles {

using Vec3 = std::array<double, 3>;

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(const Vec3& a)
{
  const double l = norm(a);
  return l > 0 ? (1 / l) * a : Vec3{0, 0, 0};
}

constexpr double two_pi = 6.283185307179586476925286766559;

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

/// The tracer: built once per mesh, `run()` once per center (not thread-safe per object; use one
/// per thread — the mesh data it reads is shared and read-only).
template <class TriangleMesh, class VertexPointMap, class GeomTraits, class VertexIndexMap,
          class FaceIndexMap>
class Sphere_tracer
{
public:
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using edge_descriptor = typename boost::graph_traits<TriangleMesh>::edge_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using Point_3 = typename GeomTraits::Point_3;
  using Segment_3 = typename GeomTraits::Segment_3;
  using FT = typename GeomTraits::FT;

  Sphere_tracer(const TriangleMesh& tm, VertexPointMap vpm, const GeomTraits& gt, VertexIndexMap vim,
                FaceIndexMap fim)
    : tm_(tm), vpm_(vpm), gt_(gt), vim_(vim), fim_(fim)
  {
    const std::size_t nv = num_vertices(tm), nf = num_faces(tm);
    coords_.resize(nv);
    for (vertex_descriptor v : vertices(tm)) {
      const Point_3& p = get(vpm_, v);
      coords_[get(vim_, v)] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    }
    normals_.resize(nf);
    for (face_descriptor f : faces(tm)) {
      const halfedge_descriptor h = halfedge(f, tm);
      const Vec3& a = coords_[get(vim_, source(h, tm))];
      const Vec3& b = coords_[get(vim_, target(h, tm))];
      const Vec3& c = coords_[get(vim_, target(next(h, tm), tm))];
      normals_[get(fim_, f)] = normalized(cross(b - a, c - a));
    }
    vertex_stamp_.assign(nv, 0);
    vertex_index_.assign(nv, 0);
    face_stamp_.assign(nf, 0);
    face_entry_.assign(nf, 0);
  }

  bool chord_angle = false;  // R·θ lengths instead of exact arcs
  bool keep_points = false;  // fill Traced_curve::points
  bool keep_region = false;  // fill Traced_radius::region
  std::size_t faces_visited = 0; // faces reached by the last run (inside the largest ball)

  /// Traces the curves of all `radii` (positive, increasing) around `center`; `start` are the
  /// faces declared to contain the center (the faces of a vertex, or the face of a point).
  std::vector<Traced_radius<face_descriptor>> run(const Point_3& center,
                                                  const std::vector<face_descriptor>& start,
                                                  const std::vector<double>& radii)
  {
    center_ = center;
    c_ = {CGAL::to_double(center.x()), CGAL::to_double(center.y()), CGAL::to_double(center.z())};
    n_ = radii.size();
    radii_ = radii;
    r2_.clear();
    for (double r : radii) {
      const FT fr(r);
      r2_.push_back(fr * fr);
    }
    ++stamp_;
    edge_index_.clear();

    // Step 2: bottleneck Dijkstra with a bucket queue over the radius indices.
    std::vector<std::vector<face_descriptor>> buckets(n_);
    std::vector<face_descriptor> reached;
    for (face_descriptor f : start)
      if (set_entry(f, 0))
        buckets[0].push_back(f);
    for (std::size_t k = 0; k < n_; ++k) {
      for (std::size_t j = 0; j < buckets[k].size(); ++j) {
        const face_descriptor f = buckets[k][j];
        const std::size_t fi = get(fim_, f);
        if (face_entry_[fi] != k || face_done(fi))
          continue;
        mark_done(fi);
        reached.push_back(f);
        for (halfedge_descriptor h : halfedges_around_face(halfedge(f, tm_), tm_)) {
          const halfedge_descriptor o = opposite(h, tm_);
          if (is_border(o, tm_))
            continue;
          const std::size_t ei = edge_index(h);
          if (ei >= n_)
            continue;
          const face_descriptor g = face(o, tm_);
          const std::size_t key = (std::max)(k, ei);
          if (set_entry(g, key))
            buckets[key].push_back(g);
        }
      }
    }
    faces_visited = reached.size();

    // Step 3: crossed faces per radius.
    std::vector<std::vector<face_descriptor>> crossed(n_);
    std::vector<Traced_radius<face_descriptor>> result(n_);
    for (face_descriptor f : reached) {
      const std::size_t e = face_entry_[get(fim_, f)];
      std::size_t m = 0;
      for (vertex_descriptor v : vertices_around_face(halfedge(f, tm_), tm_))
        m = (std::max)(m, vertex_index(v));
      for (std::size_t i = e; i < (std::min)(m, n_); ++i)
        crossed[i].push_back(f);
      if (keep_region)
        for (std::size_t i = e; i < n_; ++i)
          result[i].region.push_back(f);
    }

    // Step 4: tracing, radius by radius.
    for (std::size_t i = 0; i < n_; ++i)
      trace(crossed[i], i, result[i].curves);
    return result;
  }

private:
  struct Point_id_hash
  {
    std::size_t operator()(std::uint64_t k) const { return std::hash<std::uint64_t>()(k); }
  };

  struct Arc
  {
    std::uint64_t from = 0, to = 0; // crossing-point ids (edge slot * 2 + rank)
    Vec3 x{0, 0, 0}, y{0, 0, 0};    // their positions
    face_descriptor f;
    bool full_circle = false;
    bool same_edge = false;  // both ends on one edge (a both-out crossed edge)
    Vec3 edge_dir{0, 0, 0};  // then: that edge's direction in the face's orientation
  };

  // --- exact classification -------------------------------------------------------------------

  bool inside(const Point_3& p, std::size_t i) const
  {
    return gt_.compare_squared_distance_3_object()(center_, p, r2_[i]) == CGAL::SMALLER;
  }

  bool edge_meets_ball(const Segment_3& s, std::size_t i) const
  {
    return gt_.compare_squared_distance_3_object()(center_, s, r2_[i]) == CGAL::SMALLER;
  }

  // Smallest i with pred(i), n_ if none; pred is monotone (false … false true … true).
  template <class Pred>
  std::size_t first_index(const Pred& pred) const
  {
    if (n_ == 0 || !pred(n_ - 1))
      return n_;
    std::size_t lo = 0, hi = n_ - 1;
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (pred(mid))
        hi = mid;
      else
        lo = mid + 1;
    }
    return lo;
  }

  std::size_t vertex_index(vertex_descriptor v)
  {
    const std::size_t vi = get(vim_, v);
    if (vertex_stamp_[vi] != stamp_) {
      vertex_stamp_[vi] = stamp_;
      const Point_3& p = get(vpm_, v);
      vertex_index_[vi] = first_index([&](std::size_t i) { return inside(p, i); });
    }
    return vertex_index_[vi];
  }

  // The canonical direction of an edge runs from its end of smaller vertex index to the other
  // (generic: `halfedge(edge(h))` is not canonical for every graph, e.g. `Surface_mesh`).
  bool is_canonical(halfedge_descriptor h) const
  {
    return get(vim_, source(h, tm_)) < get(vim_, target(h, tm_));
  }
  halfedge_descriptor canonical(halfedge_descriptor h) const
  {
    return is_canonical(h) ? h : opposite(h, tm_);
  }

  // A name of the edge of h shared by its two faces.
  std::uint64_t edge_slot(halfedge_descriptor h) const
  {
    const halfedge_descriptor hc = canonical(h);
    return static_cast<std::uint64_t>(get(vim_, source(hc, tm_))) * coords_.size() +
           static_cast<std::uint64_t>(get(vim_, target(hc, tm_)));
  }

  std::size_t edge_index(halfedge_descriptor h)
  {
    const std::uint64_t key = edge_slot(h);
    auto it = edge_index_.find(key);
    if (it != edge_index_.end())
      return it->second;
    const std::size_t a = vertex_index(source(h, tm_)), b = vertex_index(target(h, tm_));
    std::size_t r = (std::min)(a, b);
    // An end inside ball r makes the edge meet ball r; a smaller index needs the segment test.
    if (r > 0) {
      const Segment_3 s(get(vpm_, source(h, tm_)), get(vpm_, target(h, tm_)));
      const std::size_t limit = r;
      std::size_t lo = 0, hi = limit; // answer in [0, limit]; limit means "not before r"
      if (limit == n_ && !edge_meets_ball(s, n_ - 1)) {
        lo = hi = n_;
      } else {
        while (lo < hi) {
          const std::size_t mid = (lo + hi) / 2;
          if (edge_meets_ball(s, mid))
            hi = mid;
          else
            lo = mid + 1;
        }
      }
      r = lo;
    }
    edge_index_.emplace(key, r);
    return r;
  }

  bool set_entry(face_descriptor f, std::size_t key)
  {
    const std::size_t fi = get(fim_, f);
    if (face_stamp_[fi] != stamp_ && face_stamp_[fi] != stamp_done()) {
      face_stamp_[fi] = stamp_;
      face_entry_[fi] = key;
      return true;
    }
    if (face_stamp_[fi] == stamp_ && key < face_entry_[fi]) {
      face_entry_[fi] = key;
      return true;
    }
    return false;
  }
  // "done" is encoded as the stamp with the top bit set, so no second array is needed.
  std::uint64_t stamp_done() const { return stamp_ | (std::uint64_t(1) << 63); }
  bool face_done(std::size_t fi) const { return face_stamp_[fi] == stamp_done(); }
  void mark_done(std::size_t fi) { face_stamp_[fi] = stamp_done(); }

  // --- geometry ---------------------------------------------------------------------------------

  // Position of crossing point of rank k (0 or 1) along the canonical halfedge of the edge of h,
  // for radius i; computed from the canonical direction only, so both faces get the same bits.
  Vec3 crossing_point(halfedge_descriptor h, int k, std::size_t i) const
  {
    const halfedge_descriptor hc = canonical(h);
    const Vec3& s = coords_[get(vim_, source(hc, tm_))];
    const Vec3& e = coords_[get(vim_, target(hc, tm_))];
    const Vec3 d = e - s, w = s - c_;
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
    double t = (k == 0 ? t0 : t1);
    t = (std::min)(1., (std::max)(0., t));
    return s + t * d;
  }

  // Arc of face f from x to y (counterclockwise about the face normal), on the circle of the
  // sphere of radius `radius` in the face's plane. Returns length, and accumulates geometry.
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
    const halfedge_descriptor h = halfedge(a.f, tm_);
    const Vec3& p0 = coords_[get(vim_, source(h, tm_))];
    g.n = normals_[get(fim_, a.f)];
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
    const Vec3 cx = a.x - c_, cy = a.y - c_;
    g.chord_angle_length = radius * std::atan2(norm(cross(cx, cy)), dot(cx, cy));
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

  void trace(const std::vector<face_descriptor>& crossed, std::size_t i, std::vector<Traced_curve>& out)
  {
    std::vector<Arc> arcs;
    std::unordered_map<std::uint64_t, std::size_t, Point_id_hash> starting_at, ending_at;
    struct Crossing
    {
      std::uint64_t id;
      bool exit;
      halfedge_descriptor h;
      int rank;
    };
    std::vector<Crossing> around;
    for (face_descriptor f : crossed) {
      around.clear();
      for (halfedge_descriptor h : halfedges_around_face(halfedge(f, tm_), tm_)) {
        const bool a_in = vertex_index(source(h, tm_)) <= i;
        const bool b_in = vertex_index(target(h, tm_)) <= i;
        const bool forward = is_canonical(h);
        const std::uint64_t slot = edge_slot(h) * 2;
        if (a_in && !b_in) {
          around.push_back({slot, true, h, forward ? 1 : 0});
        } else if (!a_in && b_in) {
          around.push_back({slot, false, h, forward ? 0 : 1});
        } else if (!a_in && !b_in && edge_index(h) <= i) {
          // entry first, exit second along h; ranks along the canonical halfedge.
          around.push_back({slot + (forward ? 0 : 1), false, h, forward ? 0 : 1});
          around.push_back({slot + (forward ? 1 : 0), true, h, forward ? 1 : 0});
        }
      }
      if (around.empty()) {
        // Every vertex outside and no edge met: the ball pokes into the face's interior only,
        // which happens for a start face only (the center's own face): one full circle.
        Arc a;
        a.f = f;
        a.full_circle = true;
        arcs.push_back(a);
        continue;
      }
      const std::size_t m = around.size();
      for (std::size_t j = 0; j < m; ++j) {
        if (!around[j].exit)
          continue;
        const Crossing& x = around[j];
        const Crossing& y = around[(j + 1) % m];
        Arc a;
        a.f = f;
        // Single-crossing edges use rank 0 for the id (slot); their geometry picks the root by
        // which end is inside, encoded in `rank` along the canonical halfedge.
        a.from = x.id;
        a.to = y.id;
        if (x.h == y.h) {
          a.same_edge = true;
          a.edge_dir = coords_[get(vim_, target(x.h, tm_))] - coords_[get(vim_, source(x.h, tm_))];
        }
        a.x = crossing_point(x.h, x.rank, i);
        a.y = crossing_point(y.h, y.rank, i);
        starting_at[a.from] = arcs.size();
        ending_at[a.to] = arcs.size();
        arcs.push_back(a);
      }
    }

    // Chain arcs into curves.
    std::vector<char> used(arcs.size(), 0);
    for (std::size_t s = 0; s < arcs.size(); ++s) {
      if (used[s])
        continue;
      std::vector<std::size_t> chain;
      bool closed = true;
      if (arcs[s].full_circle) {
        chain.push_back(s);
      } else {
        // Walk backwards to the first arc of an open curve (or around a closed one).
        std::size_t first = s;
        for (std::size_t guard = 0; guard <= arcs.size(); ++guard) {
          auto it = ending_at.find(arcs[first].from);
          if (it == ending_at.end()) {
            closed = false;
            break;
          }
          if (it->second == s)
            break;
          first = it->second;
        }
        std::size_t cur = first;
        for (std::size_t guard = 0; guard <= arcs.size(); ++guard) {
          chain.push_back(cur);
          used[cur] = 1;
          auto it = starting_at.find(arcs[cur].to);
          if (it == starting_at.end() || it->second == first)
            break;
          cur = it->second;
        }
      }
      used[s] = 1;
      out.push_back(curve_from_arcs(arcs, chain, closed, radii_[i]));
    }
  }

  Traced_curve curve_from_arcs(const std::vector<Arc>& arcs, const std::vector<std::size_t>& chain,
                               bool closed, double radius) const
  {
    Traced_curve c;
    c.closed = closed;
    c.arcs = chain.size();
    std::vector<Arc_geometry> geo;
    geo.reserve(chain.size());
    double exact_total = 0;
    Vec3 weighted{0, 0, 0}, normal_sum{0, 0, 0};
    for (std::size_t k : chain) {
      geo.push_back(arc_geometry(arcs[k], radius));
      const Arc_geometry& g = geo.back();
      exact_total += g.exact_length;
      c.length += chord_angle ? g.chord_angle_length : g.exact_length;
      weighted = weighted + g.exact_length * g.centroid;
      normal_sum = normal_sum + g.n;
      if (keep_points && !arcs[k].full_circle)
        c.points.push_back(arcs[k].x);
    }
    if (keep_points && !closed && !chain.empty())
      c.points.push_back(arcs[chain.back()].y);
    if (exact_total > 0) {
      c.centroid = (1 / exact_total) * weighted;
    } else {
      Vec3 sum{0, 0, 0};
      for (std::size_t k : chain)
        sum = sum + 0.5 * (arcs[k].x + arcs[k].y);
      c.centroid = (1. / double(chain.size())) * sum;
    }
    c.average_normal = normalized(normal_sum);
    // Vector area ½ ∮ (x − b) × dx; an arc ccw of angle φ about n on the circle (q, r) from x to
    // y contributes ½ ((q − b) × (y − x) + r² φ n). An open curve is closed by its chord.
    Vec3 area{0, 0, 0};
    for (std::size_t j = 0; j < chain.size(); ++j) {
      const Arc& a = arcs[chain[j]];
      const Arc_geometry& g = geo[j];
      area = area + 0.5 * (cross(g.q - c.centroid, a.y - a.x) + (g.r * g.r * g.phi) * g.n);
    }
    if (!closed) {
      const Vec3& end = arcs[chain.back()].y;
      const Vec3& begin = arcs[chain.front()].x;
      area = area + 0.5 * cross(end - c.centroid, begin - end);
    }
    c.plane_normal = normalized(area);
    return c;
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  GeomTraits gt_;
  VertexIndexMap vim_;
  FaceIndexMap fim_;
  std::vector<Vec3> coords_, normals_;

  Point_3 center_;
  Vec3 c_{0, 0, 0};
  std::size_t n_ = 0;
  std::vector<double> radii_;
  std::vector<FT> r2_;
  std::uint64_t stamp_ = 0;
  std::vector<std::uint64_t> vertex_stamp_;
  std::vector<std::size_t> vertex_index_;
  std::vector<std::uint64_t> face_stamp_;
  std::vector<std::size_t> face_entry_;
  std::unordered_map<std::uint64_t, std::size_t, Point_id_hash> edge_index_;
};

} // namespace bubbles
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_SPHERE_TRACING_H
