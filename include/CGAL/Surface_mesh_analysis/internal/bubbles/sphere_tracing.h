// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_SPHERE_TRACING_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_SPHERE_TRACING_H

// The sphere–mesh intersection of the thesis, Section 2.4 ("Algorithm and implementation
// details", the traversal with the queue Q and the function `intersection`) and Section 2.3.1
// (γ(p, R) = boundary of the component of M ∩ B(p, R) containing p), rewritten so that every
// combinatorial decision is an exact predicate of the kernel (doc/pages/developer.md: Exactness) and all radii of a
// center are handled in one traversal:
//
// 1. index of a vertex v = the smallest i with |v − c|² < R_i² (compare_squared_distance, exact),
//    n when v is in no ball; index of an edge = the smallest i with d²(c, edge) < R_i² (exact
//    point–segment comparison): its ends' smaller index unless the center projects strictly
//    inside the edge, then a binary search of segment tests below that bound.
// 2. entry index of a face = the smallest i with the face in U(c, R_i): the faces of U(c, R_i) are
//    those reachable from the start faces through edges of index ≤ i, so the entry index is a
//    bottleneck (minimax) path value, computed by a Dijkstra whose queue is a bucket queue with
//    one bucket per radius index (a breadth-first search inside each bucket): O(1) per face, and
//    no floating-point key is ever compared.
// 3. a face of entry index e whose vertices have the largest index m is crossed by the spheres
//    e … m − 1 (for i ≥ m it is inside the ball); its arcs for those radii are made when it is
//    popped (step 4), while its data are in cache, and appended to each radius's arc list.
// 4. the arcs of a crossed face: its crossing points are listed around it (an edge with ends
//    in/out has one, out/in one, out/out crossed two), each point being an exit (in → out along
//    the face's boundary) or an entry; each exit is joined to the next entry by an arc of the
//    circle in the face's plane (T ∩ B is convex, so its boundary alternates boundary pieces and
//    arcs in cyclic order). A crossing point is named by its edge and its rank along the edge, so
//    the two faces of an edge name it the same way, and the arcs of each radius are chained into
//    curves without comparing coordinates. Curves that reach a border edge end there.
//
// The ball is open: a vertex exactly on a sphere is outside, an edge at distance exactly R is not
// crossed; this is the combinatorics of the sphere of radius R − ε for every small ε > 0, hence
// consistent (every crossing point has exactly one arc in each face of its edge).
//
// Geometry (positions of crossing points, arc lengths, centroids, normals) is computed in double
// from the kernel's coordinates and never feeds back into a decision.

// Implementation (the per-center cost is what the benchmark measures against a bare BFS):
// - the mesh is copied once into flat arrays of 32-bit indices (`Flat_mesh`: corners 3f + k,
//   their vertices and opposite corners, coordinates), shared read-only by the tracers of all
//   threads; an edge is named by the smaller of its two corners, so no edge table is read;
// - a tracer owns mesh-sized scratch arrays allocated once: one 32-bit word per vertex, edge and
//   face, holding its radius index (or entry index) for the current center, invalidated per
//   center by a growing base instead of clearing (see `start_center_words()`); no per-center
//   allocation of mesh-sized containers. A vertex's word sits next to a copy of its coordinates
//   (`Vertex_record`), so that one cache line serves the traversal's two reads of a vertex;
// - a crossed face's arcs are made when the traversal pops it, with the face's corners, vertex
//   indices, coordinates and normal at hand (computing them later would read them again from
//   memory); each radius's arcs are then chained through a small open-addressing table from
//   crossing point to arcs, sized to that radius's arcs so that it stays in cache;
// - a face subset (option) is applied when the flat copy is made: an edge between an allowed
//   face and another one has no opposite corner, so it is a border for the traversal and the
//   curves alike;
// - the inside test of a vertex, |v − c|² < R_i², is decided exactly: with a double kernel by a
//   certified floating-point filter (below) and the kernel's predicate when the filter cannot
//   decide; the radius index of a vertex is guessed from the double distance (a binary search
//   over the R_i² without data-dependent branches, four fixed steps up to 15 radii) and
//   certified by the filter's margin against its two neighbours, the kernel deciding only when
//   d² is within rounding of one of them;
// - the loops over a face's three corners are unrolled; a face inside the ball of its entry index (most faces)
//   takes a short path (its neighbours get the same key, no arcs), the crossed faces' path is
//   kept out of line so that the short one is inlined in the loop;
// - the traversal waits on memory more than on arithmetic, so the data of the faces about to be
//   popped are prefetched in two stages (see `prefetch_distance`);
// - an edge's index is the smaller of its ends' unless the center projects strictly inside the
//   edge (two exact angle signs, filtered in double like the inside test), the only case where
//   the segment test is needed.

#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh_analysis/internal/prefetch.h>
#include <CGAL/Surface_mesh_analysis/internal/point_array.h>
#include <CGAL/Surface_mesh_analysis/internal/vector_3_helpers.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

// The loops over a face's three corners run once per face visited, the hottest code of the
// traversal; GCC does not unroll them by itself (see the implementation notes above).
#if defined(__clang__)
#define CGAL_SMA_UNROLL_3 _Pragma("unroll 3")
#elif defined(__GNUC__) && __GNUC__ >= 8
#define CGAL_SMA_UNROLL_3 _Pragma("GCC unroll 3")
#else
#define CGAL_SMA_UNROLL_3
#endif

// A rare path of a hot loop, kept out of line so that the loop's common path is inlined.
#if defined(__GNUC__) || defined(__clang__)
#define CGAL_SMA_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define CGAL_SMA_NOINLINE __declspec(noinline)
#else
#define CGAL_SMA_NOINLINE
#endif

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace bubbles {

CGAL_SMA_USE_VECTOR_3_HELPERS;

constexpr double two_pi = 6.283185307179586476925286766559;

/// Indices of the flat mesh (vertices, corners, edges, faces, crossing points): 32 bits.
using Index = std::uint32_t;
constexpr Index no_index = Index(-1);

/// Whether a mesh with `vertices` vertices and `faces` faces fits 32-bit `Index`es: the largest
/// index is that of a crossing point, 2 per edge, at most 6 per face.
inline bool fits_flat_indices(std::size_t vertices, std::size_t faces)
{
  const std::size_t limit = std::size_t(no_index) / 8;
  return vertices < limit && faces < limit;
}

/// The unit normal of the triangle (a, b, c), zero if it is degenerate.
inline Vec3 triangle_normal(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return normalized(cross(b - a, c - a));
}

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
  std::vector<Index> corner_vertex;         // 3f + k → source vertex index
  std::vector<Index> corner_opposite;       // 3f + k → opposite corner, no_index at a border
  std::vector<char> allowed;                // by face index: in the face subset
  std::vector<face_descriptor> faces;       // by face index

  static Index next_corner(Index c) { return c % 3 == 2 ? c - 2 : c + 1; }
  /// An edge is named by the smaller of its two corners (its only corner at a border), so the
  /// two faces of an edge name it alike without an edge table.
  static Index edge_corner(Index c, Index opposite) { return opposite < c ? opposite : c; }
};

/// Copies `tm` into a `Flat_mesh`; `subset`, when not empty, is the face subset by face index.
/// \pre `fits_flat_indices(num_vertices(tm), num_faces(tm))` (checked by the caller)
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
    m->coords[get(vim, v)] = to_array(p);
  }
  m->faces.resize(nf);
  m->allowed.assign(nf, 1);
  m->corner_vertex.resize(3 * nf);
  m->corner_opposite.assign(3 * nf, no_index);
  for (face_descriptor f : faces(tm)) {
    const std::size_t fi = get(fim, f);
    m->faces[fi] = f;
    if (!subset.empty())
      m->allowed[fi] = subset[fi] ? 1 : 0;
    halfedge_descriptor h = halfedge(f, tm);
    for (std::size_t k = 0; k < 3; ++k, h = next(h, tm))
      m->corner_vertex[3 * fi + k] = Index(get(vim, source(h, tm)));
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
          m->corner_opposite[3 * fi + k] = Index(3 * gi + j);
    }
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
    vertices_.resize(m_->coords.size());
    for (std::size_t v = 0; v < vertices_.size(); ++v)
      vertices_[v] = {m_->coords[v], 0};
    edge_.assign(m_->corner_vertex.size(), 0); // by edge corner
    face_.assign(m_->faces.size(), 0);
  }

  bool chord_angle = false;  // R·θ lengths instead of exact arcs
  bool keep_points = false;  // fill Traced_curve::points
  bool keep_region = false;  // fill Traced_radius::region
  std::size_t faces_visited = 0; // faces reached by the last run (inside the largest ball)
  std::size_t faces_crossed = 0; // (face, radius) pairs traced by the last run: Σ_i C_i

  const Mesh_data& mesh() const { return *m_; }

  /// Traces the curves of all `radii` (positive, increasing) around `center`; `start` are the
  /// face indices declared to contain the center (faces outside the subset are ignored).
  std::vector<Traced_radius<face_descriptor>> run(const Point_3& center, const std::vector<std::size_t>& start,
                                                  const std::vector<double>& radii)
  {
    set_center(center, radii);
    std::vector<Traced_radius<face_descriptor>> result(n_);
    grow(start, result);
    for (Index i = 0; i < n_; ++i)
      trace(arcs_[i], result[i].curves);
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
    c_ = to_array(center);
    n_ = Index(radii.size());
    radii_ = radii;
    r2_.clear();
    r2d_.clear();
    for (double r : radii) {
      const FT fr(r);
      r2_.push_back(fr * fr);
      r2d_.push_back(CGAL::to_double(r2_.back()));
    }
    r2_padded_.fill(std::numeric_limits<double>::infinity());
    std::copy_n(r2d_.begin(), (std::min)(std::size_t(n_), r2_padded_.size()), r2_padded_.begin());
    start_center_words();
  }

private:
  struct Crossing
  {
    Index id;   // 2 × edge corner + rank
    bool exit;
    Index corner;
    Index s, t; // the edge's ends, smaller vertex index first (its canonical direction)
    int rank;
  };

  // A face being visited: its corners' vertices, their radius indices and opposite corners.
  struct Face_corners
  {
    Index f;
    Index vertex[3], index[3], across[3];
  };

  // The per-center state of a vertex, an edge or a face is one 32-bit word (4 bytes: the
  // traversal streams through them). The current center owns the n + 1 values from `base_`: a
  // word below `base_` was written for an earlier center (not met yet), `base_ + v` holds the
  // value v ∈ [0, n] (a radius index, n for none; for a face, its entry index so far, and n once
  // it is done). Bases only grow, so no word needs clearing, except all of them when the next
  // base would overflow (after about 2³² / (n + 1) centers).
  void start_center_words()
  {
    const Index span = n_ + 1;
    if (next_base_ > no_index - span) {
      for (Vertex_record& r : vertices_)
        r.word = 0;
      std::fill(edge_.begin(), edge_.end(), 0);
      std::fill(face_.begin(), face_.end(), 0);
      next_base_ = 1;
    }
    base_ = next_base_;
    next_base_ += span;
  }

  // The radius-index word `w` of the current center: computed by `classify` when not met yet.
  template <class Classify>
  Index cached(Index& w, const Classify& classify)
  {
    if (w < base_)
      w = base_ + classify();
    return w - base_;
  }

  // --- exact classification -------------------------------------------------------------------

  // With a double kernel, |v − c|² is computed in double: each difference has a relative error
  // ≤ u (u = 2⁻⁵³), each square ≤ 3u, and a sum of 3 non-negative terms ≤ 5u + O(u²) in all,
  // so |fl(d²) − d²| < 10⁻¹⁵ fl(d²) away from underflow and overflow; R_i² is the kernel's
  // double. A comparison outside that margin is decided; inside it the kernel decides.
  static constexpr bool double_kernel = std::is_same<FT, double>::value;
  static bool filter_applies(double d2) { return double_kernel && d2 > 1e-280 && d2 < 1e280; }

  bool ball_contains(std::size_t v, double d2, std::size_t i) const
  {
    if (filter_applies(d2)) {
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
  static Index first_index(Index lo, Index hi, const Pred& pred)
  {
    while (lo < hi) {
      const Index mid = lo + (hi - lo) / 2;
      if (pred(mid))
        hi = mid;
      else
        lo = mid + 1;
    }
    return lo;
  }

  // Index of a vertex: the smallest i with v strictly inside ball i, n_ if none.
  Index vertex_index(Index v)
  {
    return cached(vertices_[v].word, [&] { return classify_vertex(v); });
  }

  // The number of R_i² (in double, non-decreasing) that are ≤ d2, without data-dependent branches
  // (a vertex's index is unpredictable). Up to 15 radii, a binary search over `r2_padded_` (the
  // R_i² then +∞ up to 16 entries) unrolled into four fixed steps; otherwise a loop of the same
  // search. A d2 that is +∞ or NaN may get a wrong count, which `classify_vertex` then corrects.
  Index radii_at_most(double d2) const
  {
    if (n_ < padded_radii) {
      const double* const r2 = r2_padded_.data();
      Index g = 0;
      g += Index(r2[g + 7] <= d2) * 8;
      g += Index(r2[g + 3] <= d2) * 4;
      g += Index(r2[g + 1] <= d2) * 2;
      g += Index(r2[g] <= d2);
      return (std::min)(g, n_);
    }
    const double* const r2 = r2d_.data();
    const double* first = r2; // every R² before `first` is ≤ d2; the count is in [first, first + length]
    for (Index length = n_; length > 1;) {
      const Index half = length / 2;
      first = first[half] <= d2 ? first + half : first;
      length -= half;
    }
    return Index(first - r2) + Index(*first <= d2);
  }

  Index classify_vertex(Index v) const
  {
    const Vec3 d = position(v) - c_;
    const double d2 = dot(d, d);
    // The double guess g (the number of R_i² ≤ d²) is right unless d² is within rounding of
    // R_g² or R_{g−1}²: the filter's margin certifies it, else the kernel verifies it.
    const Index g = radii_at_most(d2);
    if (filter_applies(d2)) {
      const double margin = 1e-15 * d2;
      if ((g == n_ || d2 + margin < r2d_[g]) && (g == 0 || d2 - margin > r2d_[g - 1]))
        return g;
    }
    auto in = [&](Index i) { return ball_contains(v, d2, i); };
    const bool right = (g == n_ || in(g)) && (g == 0 || !in(g - 1));
    return right ? g : first_index(0, n_, in);
  }

  // Index of the edge of edge corner `ec` and ends a, b: the smallest i with the closed segment
  // meeting the open ball i, n_ if none.
  Index edge_index(Index ec, Index a, Index b)
  {
    return cached(edge_[ec], [&] { return classify_edge(a, b); });
  }

  Index classify_edge(Index a, Index b)
  {
    // The smaller index of the ends: an upper bound.
    Index r = (std::min)(vertex_index(a), vertex_index(b));
    // An end inside ball r makes the edge meet ball r. A smaller ball can only be met by the
    // interior, which needs the center to project strictly inside the edge; otherwise the
    // closest point of the edge is an end.
    if (r > 0 && projects_inside(a, b)) {
      const Segment_3 s(m_->points[a], m_->points[b]);
      auto meets = [&](Index i) { return edge_meets_ball(s, i); };
      if (meets(r - 1))
        r = first_index(0, r - 1, meets);
    }
    return r;
  }

  bool projects_inside(Index a, Index b) const
  {
    return angle_is_acute(a, b) && angle_is_acute(b, a);
  }

  // Whether the angle at vertex a between the center and vertex b is acute: the sign of
  // (c − a)·(b − a), exactly. With a double kernel, a filter first: each difference has a
  // relative error ≤ u, each product ≤ 3u, the sum of three ≤ 5u + O(u²) of Σ|products|, so a
  // computed value beyond 10⁻¹⁵ Σ|products| has the exact sign (products that underflow err by
  // less than 10⁻³⁰⁰, below the 10⁻²⁸⁰ the filter requires). Otherwise the kernel decides.
  bool angle_is_acute(Index a, Index b) const
  {
    if (double_kernel) {
      const Vec3 u = c_ - position(a), w = position(b) - position(a);
      const double p0 = u[0] * w[0], p1 = u[1] * w[1], p2 = u[2] * w[2];
      const double size = std::abs(p0) + std::abs(p1) + std::abs(p2);
      const double value = p0 + p1 + p2;
      if (size > 1e-280 && size < 1e280) {
        const double margin = 1e-15 * size;
        if (value > margin)
          return true;
        if (value < -margin)
          return false;
      }
    }
    return gt_.angle_3_object()(center_, m_->points[a], m_->points[b]) == CGAL::ACUTE;
  }

  // Faces: the word holds the entry index found so far (pending), or n when done.
  bool face_done(Index w) const { return w == base_ + n_; }

  // Lowers the entry index of a face that is not done to `key` (a face first met gets it):
  // whether it changed.
  bool lower_entry(Index& w, Index key) const
  {
    if (w >= base_ && w <= base_ + key)
      return false;
    w = base_ + key;
    return true;
  }

  // Steps 2 and 3: the bottleneck Dijkstra with a bucket queue over the radius indices (a face
  // met again with a smaller key is pushed again, its stale entry skipped; within a bucket the
  // order is a breadth-first search); each face popped at its entry index k is crossed by the
  // spheres k … m − 1 (m: its last vertex's index), and its arcs for them are made right away,
  // while its corners, vertices and coordinates are in cache (step 4 then only chains them).
  void grow(const std::vector<std::size_t>& start, std::vector<Traced_radius<face_descriptor>>& result)
  {
    buckets_.resize(n_);
    arcs_.resize(n_);
    for (Index i = 0; i < n_; ++i) {
      buckets_[i].clear();
      arcs_[i].clear();
    }
    faces_visited = faces_crossed = 0;
    for (std::size_t f : start)
      if (m_->allowed[f] && lower_entry(face_[f], 0))
        buckets_[0].push_back(Index(f));
    for (Index k = 0; k < n_; ++k) {
      std::vector<Index>& bucket = buckets_[k];
      for (std::size_t j = 0; j < bucket.size(); ++j) {
        if (j + prefetch_distance < bucket.size())
          prefetch_vertices(bucket[j + prefetch_distance]);
        const Index f = bucket[j];
        Index& w = face_[f];
        if (w != base_ + k) // done, or pushed again with a smaller key
          continue;
        w = base_ + n_;
        ++faces_visited;
        visit_face(f, k, result);
      }
    }
  }

  // Prefetching, in two stages: a face's corners when it is pushed (it is popped a front's
  // length later, and they are then in cache), and its vertex records `prefetch_distance` pops
  // before its own (reading its corners, which the first stage brought in). The traversal waits
  // on these loads more than on its arithmetic (perf: the samples sit at the loads of corners,
  // vertex words and face words); prefetching at pop time alone would miss on the corners.
  static constexpr std::size_t prefetch_distance = 8;
  void prefetch_corners(Index f) const
  {
    prefetch_for_reading(&m_->corner_opposite[3 * f]);
    prefetch_for_reading(&m_->corner_vertex[3 * f]);
  }
  void prefetch_vertices(Index f) const
  {
    CGAL_SMA_UNROLL_3
    for (Index j = 0; j < 3; ++j)
      prefetch_for_reading(&vertices_[m_->corner_vertex[3 * f + j]]);
  }

  void visit_face(Index f, Index k, std::vector<Traced_radius<face_descriptor>>& result)
  {
    // The opposite corners are read first: their loads overlap with the vertices' classification.
    Face_corners fc;
    fc.f = f;
    CGAL_SMA_UNROLL_3
    for (Index j = 0; j < 3; ++j) {
      fc.across[j] = m_->corner_opposite[3 * f + j];
      fc.vertex[j] = m_->corner_vertex[3 * f + j];
    }
    CGAL_SMA_UNROLL_3
    for (Index j = 0; j < 3; ++j)
      fc.index[j] = vertex_index(fc.vertex[j]);
    const Index m = (std::min)(n_, (std::max)(fc.index[0], (std::max)(fc.index[1], fc.index[2])));
    if (m <= k) {
      // The face is inside ball k (most faces are): so are its edges, and every neighbour gets
      // the key k, with no bound to compare and no arc to make.
      CGAL_SMA_UNROLL_3
      for (Index j = 0; j < 3; ++j)
        if (fc.across[j] != no_index)
          enter(fc.across[j] / 3, k);
    } else {
      visit_crossed_face(fc, k, m);
    }
    if (keep_region)
      for (Index i = k; i < n_; ++i)
        result[i].region.push_back(m_->faces[f]);
  }

  // The rest of `visit_face()` for a face popped at key k and crossed by the spheres k … m − 1:
  // out of line, so that the common path stays small enough to be inlined in the loop.
  CGAL_SMA_NOINLINE void visit_crossed_face(const Face_corners& fc, Index k, Index m)
  {
    CGAL_SMA_UNROLL_3
    for (Index j = 0; j < 3; ++j)
      if (fc.across[j] != no_index)
        relax(fc, j, k);
    const Face_frame frame = face_frame(fc);
    for (Index i = k; i < m; ++i)
      add_arcs_of_face(frame, i);
    faces_crossed += m - k;
  }

  // The face across corner j of face `fc.f`, popped at key k, gets the key max(k, index of the
  // edge); the edge's exact index is needed only when its ends' smaller index (an upper bound of
  // the edge's) is above k.
  void relax(const Face_corners& fc, Index j, Index k)
  {
    const Index o = fc.across[j], next = j == 2 ? 0 : j + 1;
    Index& w = face_[o / 3];
    if (face_done(w))
      return;
    const Index bound = (std::min)(fc.index[j], fc.index[next]);
    const Index key = bound <= k ? k
                                 : (std::max)(k, edge_index(Mesh_data::edge_corner(3 * fc.f + j, o), fc.vertex[j],
                                                            fc.vertex[next]));
    if (key < n_ && lower_entry(w, key))
      push(o / 3, key);
  }

  // `relax()` for a neighbour `g` that gets the key k < n: pushed unless done or already at a key
  // ≤ k (the tests of `face_done()` and `lower_entry()` in one: fewer instructions on the
  // traversal's common path).
  void enter(Index g, Index k)
  {
    Index& w = face_[g];
    if (w < base_ || (w > base_ + k && w != base_ + n_)) {
      w = base_ + k;
      push(g, k);
    }
  }

  // Face g enters bucket `key`; its corners are fetched for its pop (see `prefetch_corners()`).
  void push(Index g, Index key)
  {
    buckets_[key].push_back(g);
    prefetch_corners(g);
  }

  // --- geometry ---------------------------------------------------------------------------------

  // Position of crossing point of rank k (0 or 1) along the canonical direction of the edge from
  // vertex index `from` to `to` (from < to), for radius i; computed from the canonical direction
  // only, so both faces get the same bits.
  Vec3 crossing_point(Index from, Index to, int k, std::size_t i) const
  {
    const Vec3& s = position(from);
    const Vec3& t = position(to);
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

  struct Arc
  {
    Index from = 0, to = 0;      // crossing-point ids (edge id * 2 + rank)
    Vec3 x{0, 0, 0}, y{0, 0, 0}; // their positions
    bool full_circle = false;
    Arc_geometry geometry;       // made with the arc (see grow())
  };

  // What the arcs of a face share: its corners and its unit normal and first vertex.
  struct Face_frame
  {
    Face_corners corners;
    Vec3 normal, p0;
  };

  Face_frame face_frame(const Face_corners& fc) const
  {
    const Vec3& a = position(fc.vertex[0]);
    return {fc, triangle_normal(a, position(fc.vertex[1]), position(fc.vertex[2])), a};
  }

  // `edge_dir`: when both ends are on one edge (a both-out crossed edge), that edge's direction
  // in the face's orientation, else null.
  Arc_geometry arc_geometry(const Arc& a, const Vec3* edge_dir, const Face_frame& frame, double radius) const
  {
    Arc_geometry g;
    const Vec3& p0 = frame.p0;
    g.n = frame.normal;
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
    if (edge_dir)
      minor_arc = dot(g.n, cross(-1. * *edge_dir, g.q - a.x)) >= 0;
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

  // The crossing points around face `fc.f` for radius i, in the face's order (see step 4).
  void list_crossings(const Face_corners& fc, Index i)
  {
    around_count_ = 0;
    for (Index j = 0; j < 3; ++j) {
      const Index c = 3 * fc.f + j, next = j == 2 ? 0 : j + 1;
      const Index a = fc.vertex[j], b = fc.vertex[next];
      const Index ec = Mesh_data::edge_corner(c, fc.across[j]);
      const bool a_in = fc.index[j] <= i;
      const bool b_in = fc.index[next] <= i;
      const bool forward = a < b; // the corner runs along the edge's canonical direction
      const Index s = forward ? a : b, t = forward ? b : a;
      const Index slot = 2 * ec;
      // Single-crossing edges use rank 0 for the id (slot); their geometry picks the root by
      // which end is inside, encoded in `rank` along the canonical direction.
      if (a_in && !b_in) {
        around_[around_count_++] = {slot, true, c, s, t, forward ? 1 : 0};
      } else if (!a_in && b_in) {
        around_[around_count_++] = {slot, false, c, s, t, forward ? 0 : 1};
      } else if (!a_in && !b_in && edge_index(ec, a, b) <= i) {
        // entry first, exit second along the corner; ranks along the canonical direction.
        around_[around_count_++] = {slot + (forward ? 0 : 1), false, c, s, t, forward ? 0 : 1};
        around_[around_count_++] = {slot + (forward ? 1 : 0), true, c, s, t, forward ? 1 : 0};
      }
    }
  }

  // Appends the arcs of face `frame.corners.f` for radius i, with their geometry, to arcs_[i].
  void add_arcs_of_face(const Face_frame& frame, Index i)
  {
    std::vector<Arc>& arcs = arcs_[i];
    list_crossings(frame.corners, i);
    if (around_count_ == 0) {
      // Every vertex outside and no edge met: the ball pokes into the face's interior only,
      // which happens for a start face only (the center's own face): one full circle.
      Arc& a = arcs.emplace_back();
      a.full_circle = true;
      a.geometry = arc_geometry(a, nullptr, frame, radii_[i]);
      return;
    }
    const std::size_t count = around_count_;
    for (std::size_t j = 0; j < count; ++j) {
      if (!around_[j].exit)
        continue;
      const Crossing& x = around_[j];
      const Crossing& y = around_[(j + 1) % count];
      Arc& a = arcs.emplace_back();
      a.from = x.id;
      a.to = y.id;
      a.x = crossing_point(x.s, x.t, x.rank, i);
      a.y = crossing_point(y.s, y.t, y.rank, i);
      Vec3 edge_dir{0, 0, 0};
      if (x.corner == y.corner)
        edge_dir = position(m_->corner_vertex[Mesh_data::next_corner(x.corner)]) -
                   position(m_->corner_vertex[x.corner]);
      a.geometry = arc_geometry(a, x.corner == y.corner ? &edge_dir : nullptr, frame, radii_[i]);
    }
  }

  // --- chaining ---------------------------------------------------------------------------------

  // The arcs of one radius meet at crossing points, each the start of at most one arc and the
  // end of at most one: a small open-addressing table from point id to those two arcs, sized to
  // the radius's arcs (at most half full) so that it stays in cache, unlike a table by edge.
  struct Point_link
  {
    Index id = no_index, start = no_index, end = no_index;
  };

  Point_link& link_slot(Index id)
  {
    Index h = Index(id * 2654435769u) >> link_shift_; // Fibonacci hashing
    while (links_[h].id != id && links_[h].id != no_index)
      h = (h + 1) & Index(links_.size() - 1);
    links_[h].id = id;
    return links_[h];
  }

  const Point_link* find_link(Index id) const
  {
    Index h = Index(id * 2654435769u) >> link_shift_;
    while (links_[h].id != id) {
      if (links_[h].id == no_index)
        return nullptr;
      h = (h + 1) & Index(links_.size() - 1);
    }
    return &links_[h];
  }

  void link_arcs(const std::vector<Arc>& arcs)
  {
    std::size_t capacity = 16;
    link_shift_ = 28;
    while (capacity < 4 * arcs.size()) { // 2 points per arc at most: at most half full
      capacity *= 2;
      --link_shift_;
    }
    links_.assign(capacity, Point_link());
    for (std::size_t k = 0; k < arcs.size(); ++k)
      if (!arcs[k].full_circle) {
        link_slot(arcs[k].from).start = Index(k);
        link_slot(arcs[k].to).end = Index(k);
      }
  }

  // The arcs starting / ending at a crossing point of the current radius (no_index if none).
  Index arc_starting_at(Index id) const
  {
    const Point_link* l = find_link(id);
    return l ? l->start : no_index;
  }
  Index arc_ending_at(Index id) const
  {
    const Point_link* l = find_link(id);
    return l ? l->end : no_index;
  }

  void trace(const std::vector<Arc>& arcs, std::vector<Traced_curve>& out)
  {
    link_arcs(arcs);
    // Chain arcs into curves.
    used_.assign(arcs.size(), 0);
    for (std::size_t s = 0; s < arcs.size(); ++s) {
      if (used_[s])
        continue;
      chain_.clear();
      bool closed = true;
      if (arcs[s].full_circle) {
        chain_.push_back(s);
      } else {
        // Walk backwards to the first arc of an open curve (or around a closed one).
        std::size_t first = s;
        for (std::size_t guard = 0; guard <= arcs.size(); ++guard) {
          const Index before = arc_ending_at(arcs[first].from);
          if (before == no_index) {
            closed = false;
            break;
          }
          if (before == s)
            break;
          first = before;
        }
        std::size_t cur = first;
        for (std::size_t guard = 0; guard <= arcs.size(); ++guard) {
          chain_.push_back(cur);
          used_[cur] = 1;
          const Index after = arc_starting_at(arcs[cur].to);
          if (after == no_index || after == first)
            break;
          cur = after;
        }
      }
      used_[s] = 1;
      out.push_back(curve_from_arcs(arcs, closed));
    }
  }

  Traced_curve curve_from_arcs(const std::vector<Arc>& arcs, bool closed) const
  {
    Traced_curve c;
    c.closed = closed;
    c.arcs = chain_.size();
    double exact_total = 0;
    Vec3 weighted{0, 0, 0}, normal_sum{0, 0, 0};
    for (std::size_t k : chain_) {
      const Arc_geometry& g = arcs[k].geometry;
      exact_total += g.exact_length;
      c.length += chord_angle ? g.chord_angle_length : g.exact_length;
      weighted = weighted + g.exact_length * g.centroid;
      normal_sum = normal_sum + g.n;
      if (keep_points && !arcs[k].full_circle)
        c.points.push_back(arcs[k].x);
    }
    if (keep_points && !closed && !chain_.empty())
      c.points.push_back(arcs[chain_.back()].y);
    if (exact_total > 0) {
      c.centroid = (1 / exact_total) * weighted;
    } else {
      Vec3 sum{0, 0, 0};
      for (std::size_t k : chain_)
        sum = sum + 0.5 * (arcs[k].x + arcs[k].y);
      c.centroid = (1. / double(chain_.size())) * sum;
    }
    c.average_normal = normalized(normal_sum);
    // Vector area ½ ∮ (x − b) × dx; an arc ccw of angle φ about n on the circle (q, r) from x to
    // y contributes ½ ((q − b) × (y − x) + r² φ n). An open curve is closed by its chord.
    Vec3 area{0, 0, 0};
    for (std::size_t j = 0; j < chain_.size(); ++j) {
      const Arc& a = arcs[chain_[j]];
      const Arc_geometry& g = a.geometry;
      area = area + 0.5 * (cross(g.q - c.centroid, a.y - a.x) + (g.r * g.r * g.phi) * g.n);
    }
    if (!closed) {
      const Vec3& end = arcs[chain_.back()].y;
      const Vec3& begin = arcs[chain_.front()].x;
      area = area + 0.5 * cross(end - c.centroid, begin - end);
    }
    c.plane_normal = normalized(area);
    return c;
  }

  std::shared_ptr<const Mesh_data> m_;
  GeomTraits gt_;

  Point_3 center_;
  Vec3 c_{0, 0, 0};
  Index n_ = 0;
  std::vector<double> radii_, r2d_;
  std::vector<FT> r2_;
  static constexpr Index padded_radii = 16;
  std::array<double, padded_radii> r2_padded_; // see radii_at_most()
  // Scratch, valid for the current center only (the words: from base_ on).
  Index base_ = 0, next_base_ = 1;
  // A vertex's coordinates (a copy of the flat mesh's) and its per-center word side by side: the
  // traversal reads both for every vertex it meets, and one cache line then serves both.
  struct Vertex_record
  {
    Vec3 p;
    Index word;
  };
  const Vec3& position(Index v) const { return vertices_[v].p; }

  std::vector<Vertex_record> vertices_;
  std::vector<Index> edge_, face_; // per-center words (see start_center_words())
  std::vector<std::vector<Index>> buckets_;
  std::vector<std::vector<Arc>> arcs_;      // by radius, in the order of the traversal
  std::vector<Point_link> links_;           // of the radius being chained
  int link_shift_ = 28;
  std::array<Crossing, 6> around_; // at most two crossings per edge
  std::size_t around_count_ = 0;
  std::vector<char> used_;
  std::vector<std::size_t> chain_;
};

} // namespace bubbles
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#undef CGAL_SMA_UNROLL_3
#undef CGAL_SMA_NOINLINE

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_BUBBLES_SPHERE_TRACING_H
