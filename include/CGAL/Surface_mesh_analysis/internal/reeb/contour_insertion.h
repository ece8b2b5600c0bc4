// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_CONTOUR_INSERTION_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_CONTOUR_INSERTION_H

// Insertion of iso-contours of a piecewise-linear field as constraints of the triangulation:
// thesis Section 3.2.1 ("a slicing strategy that traces the iso-contours of f on M while
// inserting them in the mesh as constraints", after [Bia04]), with the exactness policy of
// doc/pages/developer.md: Exactness (simulation of simplicity: a vertex with f(v) == alpha counts as above alpha).
//
// CGAL 5.5 has no iso-contour insertion (refine_mesh_at_isolevel first shipped in CGAL 6.0), so
// it is written here with the Euler operations split_edge and split_face.
//
// Levels are processed in increasing order. Each edge is kept in the bucket of the next level
// that crosses it strictly (f(low) < alpha < f(high)); after a split at alpha the part above
// alpha (the old halfedge, see Euler::split_edge) is rescheduled, the part below is crossed by no
// later level. New edges made by face splits are scheduled the same way. The work is therefore
// O(n log L + K) for n edges, L levels and K inserted vertices, plus O(n log n) for sorting.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <boost/functional/hash.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace reeb {

/// True when the face `f` lies below alpha: one of its vertices has f(v) < alpha. After the
/// insertion of alpha, every face has all its vertices on one side (<= or >=), so this is the
/// side of the whole face; a face whose three vertices are at alpha is above (SoS).
template <class TM, class Field>
bool face_is_below(typename boost::graph_traits<TM>::face_descriptor f, const TM& tm,
                   const Field& field, double alpha)
{
  for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    if (double(get(field, target(h, tm))) < alpha)
      return true;
  return false;
}

/// A halfedge of the contour of alpha: both ends at alpha, an interior edge, the face on its
/// left below alpha and the face on its right above.
template <class TM, class Field>
bool is_contour_halfedge(typename boost::graph_traits<TM>::halfedge_descriptor h, const TM& tm,
                         const Field& field, double alpha)
{
  if (is_border(h, tm) || is_border(opposite(h, tm), tm))
    return false;
  if (double(get(field, source(h, tm))) != alpha || double(get(field, target(h, tm))) != alpha)
    return false;
  return face_is_below(face(h, tm), tm, field, alpha) &&
         !face_is_below(face(opposite(h, tm), tm), tm, field, alpha);
}

/// The ordered curves of the contour of alpha through the vertices `candidates` (every vertex
/// with f == alpha that may carry a contour edge). Each curve is a chain of contour halfedges
/// (below face on the left); at a vertex the successor of an incoming halfedge is the first
/// outgoing contour halfedge met when turning through the faces below alpha, so curves touch
/// at a vertex but never cross. Arcs (start and end on the border) come first, then cycles.
template <class TM, class Field, class Curve>
std::vector<Curve> trace_contour(
    const TM& tm, const Field& field, double alpha,
    const std::vector<typename boost::graph_traits<TM>::vertex_descriptor>& candidates)
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  const halfedge_descriptor null_h = boost::graph_traits<TM>::null_halfedge();

  // Every contour halfedge has its source at alpha, hence among the candidates.
  std::vector<halfedge_descriptor> contour;
  std::unordered_set<halfedge_descriptor, boost::hash<halfedge_descriptor>> unused;
  for (auto v : candidates) {
    if (double(get(field, v)) != alpha || halfedge(v, tm) == null_h)
      continue;
    for (auto h : CGAL::halfedges_around_target(v, tm)) {
      const halfedge_descriptor out = opposite(h, tm);
      if (is_contour_halfedge(out, tm, field, alpha) && unused.insert(out).second)
        contour.push_back(out);
    }
  }

  const auto successor = [&](halfedge_descriptor in) {
    halfedge_descriptor g = next(in, tm);
    for (std::size_t guard = 0; guard < 1000000; ++guard) {
      if (is_contour_halfedge(g, tm, field, alpha))
        return g;
      const halfedge_descriptor og = opposite(g, tm);
      if (is_border(og, tm))
        return null_h;
      g = next(og, tm);
    }
    return null_h;
  };
  const auto has_predecessor = [&](halfedge_descriptor out) {
    halfedge_descriptor g = prev(out, tm);
    for (std::size_t guard = 0; guard < 1000000; ++guard) {
      if (is_contour_halfedge(g, tm, field, alpha))
        return true;
      const halfedge_descriptor og = opposite(g, tm);
      if (is_border(og, tm))
        return false;
      g = prev(og, tm);
    }
    return false;
  };

  std::vector<Curve> curves;
  const auto follow = [&](halfedge_descriptor start, bool open) {
    Curve curve;
    curve.closed = !open;
    halfedge_descriptor h = start;
    while (h != null_h && unused.erase(h)) {
      curve.halfedges.push_back(h);
      h = successor(h);
    }
    curves.push_back(std::move(curve));
  };
  for (auto h : contour)
    if (unused.count(h) && !has_predecessor(h))
      follow(h, true);
  for (auto h : contour)
    if (unused.count(h))
      follow(h, false);
  return curves;
}

/// The insertion of several levels into a triangle mesh (see the file comment).
template <class TM, class Field, class VPM, class GT, class Result>
class Contour_inserter
{
  using Traits = boost::graph_traits<TM>;
  using vertex_descriptor = typename Traits::vertex_descriptor;
  using halfedge_descriptor = typename Traits::halfedge_descriptor;
  using face_descriptor = typename Traits::face_descriptor;
  using Point = typename boost::property_traits<VPM>::value_type;
  using FT = typename GT::FT;
  using Curve = typename Result::Curve;

public:
  using Vertex_callback = std::function<void(vertex_descriptor, vertex_descriptor,
                                             vertex_descriptor, double)>;

  Contour_inserter(TM& tm, Field field, VPM vpm, const GT& gt, Vertex_callback on_new_vertex)
    : tm_(tm), field_(field), vpm_(vpm), gt_(gt), on_new_vertex_(std::move(on_new_vertex))
  {}

  /// Inserts `levels` (finite, distinct) and fills `result` (contours in the order of `levels`).
  void run(const std::vector<double>& levels, Result& result,
           const std::function<bool(double)>& progress)
  {
    std::vector<std::size_t> order(levels.size());
    for (std::size_t i = 0; i < order.size(); ++i)
      order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return levels[a] < levels[b]; });
    sorted_.resize(levels.size());
    for (std::size_t i = 0; i < order.size(); ++i)
      sorted_[i] = levels[order[i]];

    buckets_.assign(sorted_.size(), {});
    on_level_.assign(sorted_.size(), {});
    for (auto e : edges(tm_))
      schedule(halfedge(e, tm_), 0);
    for (auto v : vertices(tm_)) {
      const double value = get(field_, v);
      auto it = std::lower_bound(sorted_.begin(), sorted_.end(), value);
      if (it != sorted_.end() && *it == value)
        on_level_[std::size_t(it - sorted_.begin())].push_back(v);
    }

    result.contours.assign(levels.size(), {});
    for (std::size_t j = 0; j < sorted_.size(); ++j) {
      auto& contour = result.contours[order[j]];
      contour.value = sorted_[j];
      insert_level(j, contour, result);
      if (progress && !progress(double(j + 1) / double(sorted_.size())))
        break;
    }
  }

private:
  double value(vertex_descriptor v) const { return get(field_, v); }

  /// Puts the edge of `h` in the bucket of the first level >= `first` that crosses it strictly.
  void schedule(halfedge_descriptor h, std::size_t first)
  {
    double lo = value(source(h, tm_)), hi = value(target(h, tm_));
    if (lo == hi)
      return;
    if (hi < lo) {
      h = opposite(h, tm_);
      std::swap(lo, hi);
    }
    std::size_t j = std::size_t(std::upper_bound(sorted_.begin(), sorted_.end(), lo) - sorted_.begin());
    j = (std::max)(j, first);
    if (j < sorted_.size() && sorted_[j] < hi)
      buckets_[j].push_back(h);
  }

  /// The point at parameter t of the segment [a, b], computed from the nearer end.
  Point point_at(const Point& a, const Point& b, const FT& t) const
  {
    auto construct_vector = gt_.construct_vector_3_object();
    auto scaled = gt_.construct_scaled_vector_3_object();
    auto translated = gt_.construct_translated_point_3_object();
    if (t <= FT(0.5))
      return translated(a, scaled(construct_vector(a, b), t));
    return translated(b, scaled(construct_vector(b, a), FT(1) - t));
  }

  bool has_degenerate_incident_face(vertex_descriptor v) const
  {
    auto collinear = gt_.collinear_3_object();
    for (auto h : CGAL::halfedges_around_target(v, tm_)) {
      if (is_border(h, tm_))
        continue;
      if (collinear(get(vpm_, source(h, tm_)), get(vpm_, target(h, tm_)),
                    get(vpm_, target(next(h, tm_), tm_))))
        return true;
    }
    return false;
  }

  struct Split_vertex
  {
    vertex_descriptor v;
    Point a, b;
    FT t;
  };

  void insert_level(std::size_t j, typename Result::Contour& contour, Result& result)
  {
    const double alpha = sorted_[j];
    std::vector<halfedge_descriptor> bucket;
    bucket.swap(buckets_[j]);
    std::vector<face_descriptor> touched;
    std::vector<Split_vertex> created;
    created.reserve(bucket.size());

    // 1. Split every edge crossed strictly: f(low) < alpha < f(high).
    for (halfedge_descriptor h : bucket) {
      const vertex_descriptor lo = source(h, tm_), hi = target(h, tm_);
      const double flo = value(lo), fhi = value(hi);
      if (!(flo < alpha && alpha < fhi))
        continue; // cannot happen (the invariant of the buckets), kept as a guard
      const FT t = (FT(alpha) - FT(flo)) / (FT(fhi) - FT(flo));
      const Point a = get(vpm_, lo), b = get(vpm_, hi);
      const halfedge_descriptor hnew = CGAL::Euler::split_edge(h, tm_); // lo -> p, then h: p -> hi
      const vertex_descriptor p = target(hnew, tm_);
      put(vpm_, p, point_at(a, b, t));
      put(field_, p, alpha);
      if (on_new_vertex_)
        on_new_vertex_(p, lo, hi, CGAL::to_double(t));
      created.push_back({p, a, b, t});
      contour.new_vertices.push_back(p);
      if (!is_border(h, tm_))
        touched.push_back(face(h, tm_));
      if (!is_border(opposite(h, tm_), tm_))
        touched.push_back(face(opposite(h, tm_), tm_));
      schedule(h, j + 1);
    }

    // 2. Split every face that received a new vertex along the contour, then triangulate.
    for (face_descriptor f : touched)
      split_polygon(f, alpha, j, result);

    // 3. With inexact constructions a rounded point may make a triangle flat (or coincide with
    //    an end of its edge): move it along its edge, by the smallest step found, towards the
    //    middle until its triangles are proper (exact collinearity test). Never happens with
    //    exact constructions; the field value stays alpha.
    for (const auto& s : created) {
      if (!has_degenerate_incident_face(s.v))
        continue;
      for (int k = 1; k <= 60; ++k) {
        const FT step = FT(std::ldexp(1.0, k - 60));
        const FT t = s.t + (FT(0.5) - s.t) * step;
        put(vpm_, s.v, point_at(s.a, s.b, t));
        if (!has_degenerate_incident_face(s.v))
          break;
      }
      ++result.moved_vertices;
    }

    // 4. Trace the contour through the vertices at alpha.
    std::vector<vertex_descriptor> candidates = on_level_[j];
    for (const auto& s : created)
      candidates.push_back(s.v);
    contour.curves = trace_contour<TM, Field, Curve>(tm_, field_, alpha, candidates);
  }

  enum Side { below, at, above };
  Side side(vertex_descriptor v, double alpha) const
  {
    const double fv = value(v);
    return fv < alpha ? below : (fv == alpha ? at : above);
  }

  /// `f` is a triangle whose edges were split at alpha: a polygon whose vertices below alpha
  /// form one run. Connects the two vertices at alpha that bound that run, then triangulates
  /// the quadrilaterals that may remain on either side.
  void split_polygon(face_descriptor f, double alpha, std::size_t j, Result& result)
  {
    std::vector<halfedge_descriptor> hs; // hs[i] points to the i-th vertex of the polygon
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm_), tm_))
      hs.push_back(h);
    const std::size_t n = hs.size();
    if (n == 3)
      return; // already processed through its other split edge
    std::size_t first_below = n, strictly_above = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Side s = side(target(hs[i], tm_), alpha);
      if (s == above)
        ++strictly_above;
      if (s == below && side(target(hs[(i + n - 1) % n], tm_), alpha) != below)
        first_below = i;
    }
    if (first_below == n || strictly_above == 0)
      return;
    std::size_t last_below = first_below;
    while (side(target(hs[(last_below + 1) % n], tm_), alpha) == below)
      last_below = (last_below + 1) % n;
    const halfedge_descriptor ha = hs[(first_below + n - 1) % n]; // to the vertex at alpha before
    const halfedge_descriptor hb = hs[(last_below + 1) % n];      // to the vertex at alpha after
    if (next(ha, tm_) == hb || next(hb, tm_) == ha)
      return; // the contour follows an existing edge
    const face_descriptor origin = origin_of(f);
    // split_face(hb, ha): the old face keeps target(ha) ... target(hb) (the run below),
    // the new face the rest (above).
    const halfedge_descriptor cut = CGAL::Euler::split_face(hb, ha, tm_);
    const face_descriptor other = face(opposite(cut, tm_), tm_);
    record_new_face(other, origin, result);
    triangulate(face(cut, tm_), origin, j, result);
    triangulate(other, origin, j, result);
  }

  face_descriptor origin_of(face_descriptor f) const
  {
    auto it = origin_.find(f);
    return it == origin_.end() ? f : it->second;
  }

  void record_new_face(face_descriptor f, face_descriptor origin, Result& result)
  {
    origin_[f] = origin;
    result.new_faces.emplace_back(f, origin);
  }

  /// Splits a quadrilateral face by the diagonal whose two triangles are proper (exact test),
  /// preferring the shorter one; a triangle is left alone.
  void triangulate(face_descriptor f, face_descriptor origin, std::size_t j, Result& result)
  {
    std::vector<halfedge_descriptor> hs;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm_), tm_))
      hs.push_back(h);
    if (hs.size() == 3)
      return;
    CGAL_assertion(hs.size() == 4);
    auto collinear = gt_.collinear_3_object();
    auto compare = gt_.compare_squared_distance_3_object();
    const auto P = [&](std::size_t i) { return get(vpm_, target(hs[i % 4], tm_)); };
    // diagonal 0: P0-P2 (triangles 0,1,2 and 0,2,3); diagonal 1: P1-P3.
    const bool proper0 = !collinear(P(0), P(1), P(2)) && !collinear(P(0), P(2), P(3));
    const bool proper1 = !collinear(P(1), P(2), P(3)) && !collinear(P(1), P(3), P(0));
    bool use1;
    if (proper0 != proper1)
      use1 = proper1;
    else
      use1 = compare(P(1), P(3), P(0), P(2)) == CGAL::SMALLER;
    const halfedge_descriptor cut =
        use1 ? CGAL::Euler::split_face(hs[1], hs[3], tm_) : CGAL::Euler::split_face(hs[0], hs[2], tm_);
    record_new_face(face(opposite(cut, tm_), tm_), origin, result);
    schedule(cut, j + 1);
  }

  TM& tm_;
  Field field_;
  VPM vpm_;
  GT gt_;
  Vertex_callback on_new_vertex_;
  std::vector<double> sorted_;
  std::vector<std::vector<halfedge_descriptor>> buckets_;
  std::vector<std::vector<vertex_descriptor>> on_level_;
  std::unordered_map<face_descriptor, face_descriptor, boost::hash<face_descriptor>> origin_;
};

} // namespace reeb
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REEB_CONTOUR_INSERTION_H
