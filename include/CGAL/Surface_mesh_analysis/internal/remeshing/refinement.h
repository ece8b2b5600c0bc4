// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REMESHING_REFINEMENT_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REMESHING_REFINEMENT_H

// The subdivisions S^0, S^1, ..., S^r of the base domain and their lifting (thesis Section 5.2):
// the 1-to-4 operator of Section 5.2.1, the red-green refinement [BSW83] of the triangles whose
// error E(t) (the largest distance from the surface points phi^-1(p_i), p_i in t, to the plane of
// phi^-1(t)) exceeds epsilon, and the lifting phi^-1(p) = alpha v_i + beta v_j + gamma v_k of
// every domain vertex p by exact point location in the UV triangulation.
//
// Every domain vertex is a point of an integer barycentric lattice of its fan triangle (weights
// of the centre, base vertex g, base vertex next[g], summing to 2^30), so that midpoints are
// exact and a vertex shared by several triangles (an edge of the fan, a seam side and its twin,
// the copies of a cut vertex) has one canonical key, hence one vertex: the result is conforming
// and the seams are stitched by construction, not by comparing coordinates.
//
// Geometry of a lattice point: its border coordinate s = c / (b + c) is carried to the border by
// 3D arc length along the base edge (so that a seam side and its twin give the same 3D points),
// and the point is the combination (a / 2^30) centre + (1 - a / 2^30) border(s). Rows a = const
// are parallel to the base edge and ordered along it, so no domain triangle folds when the base
// edge lies on one straight side of the domain.

#include <CGAL/Surface_mesh_analysis/internal/remeshing/base_domain.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/uv_locator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace remeshing {

using Coord = std::int64_t;
constexpr int lattice_bits = 30;
constexpr Coord lattice = Coord(1) << lattice_bits;

/// A point of fan triangle g: weights (a, b, c) of (centre, base vertex g, base vertex next[g]).
struct Lattice
{
  Coord a = lattice, b = 0, c = 0;
};

inline Lattice midpoint(const Lattice& p, const Lattice& q)
{
  return {(p.a + q.a) / 2, (p.b + q.b) / 2, (p.c + q.c) / 2};
}

/// The canonical name of a domain vertex: 0 chart centre (id chart), 1 base border vertex (id
/// its vertex of the glued mesh: the copies of a cut vertex, and the corners that several charts
/// share, are one vertex), 2 point of a base
/// border edge (id the edge of the seam pair with the smaller index, x its position from the
/// edge's start), 3 point of a radial edge (id g, x its centre weight), 4 inside fan triangle g.
struct Key
{
  int kind = 0;
  std::size_t id = 0;
  Coord x = 0, y = 0;
  bool operator==(const Key& k) const { return kind == k.kind && id == k.id && x == k.x && y == k.y; }
};

struct Key_hash
{
  std::size_t operator()(const Key& k) const
  {
    std::size_t h = std::hash<std::size_t>()(k.id) * 31 + std::size_t(k.kind);
    h = h * 1000003u ^ std::hash<Coord>()(k.x);
    return h * 1000003u ^ std::hash<Coord>()(k.y);
  }
};

/// A triangle of the red hierarchy: its fan triangle, its corners counterclockwise, its level.
struct Red_triangle
{
  std::size_t face = 0;
  std::array<Lattice, 3> corner;
  int level = 0;
};

/// A triangle of the conforming remesh: output vertices, their UVs on its chart, its red leaf.
struct Remesh_face
{
  std::array<std::size_t, 3> vertex{};
  std::array<Uv, 3> uv;
  std::size_t leaf = 0;
};

/// The disk vertices in a bucket grid of their UVs, to find those inside a domain triangle.
class Uv_point_grid
{
public:
  explicit Uv_point_grid(const Source& s) : s_(s)
  {
    cells_ = std::max<std::size_t>(1, std::size_t(std::sqrt(double(s.uv.size()) / 2)));
    bucket_.assign(cells_ * cells_, {});
    for (std::size_t i = 0; i < s.uv.size(); ++i)
      bucket_[cell(s.uv[i].x(), 0) + cells_ * cell(s.uv[i].y(), 1)].push_back(i);
  }

  /// Calls `f(i)` for every disk vertex i whose UV is in the closed triangle `t` (exact).
  template <class F>
  void for_each_in(const std::array<Uv, 3>& t, F f) const
  {
    double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
    for (const Uv& p : t)
      for (int a = 0; a < 2; ++a) {
        lo[a] = (std::min)(lo[a], p[a]);
        hi[a] = (std::max)(hi[a], p[a]);
      }
    for (std::size_t y = cell(lo[1], 1); y <= cell(hi[1], 1); ++y)
      for (std::size_t x = cell(lo[0], 0); x <= cell(hi[0], 0); ++x)
        for (std::size_t i : bucket_[x + cells_ * y])
          if (parameterization::Uv_locator<Uv_kernel>::contains(t, s_.uv[i]))
            f(i);
  }

private:
  std::size_t cell(double x, int axis) const
  {
    const double lo = s_.box[std::size_t(axis)], hi = s_.box[std::size_t(axis + 2)];
    const double t = hi > lo ? (x - lo) / (hi - lo) : 0;
    return std::size_t(std::clamp(t * double(cells_), 0.0, double(cells_ - 1)));
  }

  const Source& s_;
  std::size_t cells_ = 1;
  std::vector<std::vector<std::size_t>> bucket_;
};

/// A point of a loop edge: disk vertices i, j and the interpolation factor t from i.
struct Border_point
{
  std::size_t i = 0, j = 0;
  double t = 0;
};

/// The red-green hierarchy over the base domain, its vertices and their lifted points.
class Refinement
{
public:
  Refinement(const Source& s, Base_domain d)
    : s_(s), d_(std::move(d)), locator_(uv_triangles(s), s.box), grid_(s)
  {
    for (std::size_t g = 0; g < d_.faces(); ++g)
      edge_arc_.push_back(base_edge_arc(g));
    for (std::size_t g = 0; g < d_.faces(); ++g) {
      Red_triangle t;
      t.face = g;
      t.corner = {{Lattice{lattice, 0, 0}, Lattice{0, lattice, 0}, Lattice{0, 0, lattice}}};
      add_leaf(t);
    }
  }

  const Base_domain& domain() const { return d_; }
  const std::vector<Red_triangle>& leaves() const { return leaves_; }
  const std::vector<Xyz>& points() const { return points_; }
  /// Vertices whose UV no triangle contained exactly (rounding): lifted from the nearest one.
  std::size_t nearest_located() const { return nearest_located_; }

  /// Vertices on the borders between two charts: the samples the two charts share (one vertex
  /// each, placed once).
  std::size_t chart_border_vertices() const
  {
    std::vector<char> shared(d_.faces(), 0);
    std::unordered_set<std::size_t> corners;
    for (std::size_t g = 0; g < d_.faces(); ++g) {
      const std::size_t t = d_.twin_edge[g];
      if (t != npos && d_.border[t].chart != d_.border[g].chart) {
        shared[g] = 1;
        corners.insert(cut_vertex(g));
        corners.insert(cut_vertex(d_.next[g]));
      }
    }
    std::size_t count = 0;
    for (const auto& entry : index_)
      if ((entry.first.kind == 2 && shared[entry.first.id]) || (entry.first.kind == 1 && corners.count(entry.first.id)))
        ++count;
    return count;
  }

  /// 1-to-4 split of leaf i (red): leaf i becomes its first child, the others are appended.
  void refine(std::size_t i)
  {
    const Red_triangle t = leaves_[i];
    const auto& c = t.corner;
    const Lattice m01 = midpoint(c[0], c[1]), m12 = midpoint(c[1], c[2]), m20 = midpoint(c[2], c[0]);
    const std::array<std::array<Lattice, 3>, 4> children{{{{c[0], m01, m20}}, {{m01, c[1], m12}},
                                                          {{m20, m12, c[2]}}, {{m01, m12, m20}}}};
    for (std::size_t k = 0; k < 4; ++k) {
      Red_triangle child{t.face, children[k], t.level + 1};
      if (k == 0)
        leaves_[i] = child;
      else
        leaves_.push_back(child);
      for (const Lattice& p : child.corner)
        vertex(child.face, p);
    }
  }

  /// Red-refines every leaf that has two split edges, or an edge split more than once, until
  /// every leaf has at most one hanging vertex (then split green by `faces()`): no T-vertex.
  void make_conforming()
  {
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t i = 0; i < leaves_.size(); ++i)
        if (needs_red(leaves_[i])) {
          refine(i);
          changed = true;
        }
    }
  }

  /// The triangles of the conforming remesh: each leaf, or the two green halves of a leaf with
  /// one hanging vertex.
  std::vector<Remesh_face> faces() const
  {
    std::vector<Remesh_face> out;
    for (std::size_t i = 0; i < leaves_.size(); ++i) {
      const Red_triangle& t = leaves_[i];
      int split = -1;
      for (int k = 0; k < 3 && t.level < lattice_bits; ++k)
        if (has(t.face, midpoint(t.corner[std::size_t(k)], t.corner[std::size_t((k + 1) % 3)])))
          split = k;
      if (split < 0) {
        out.push_back(face(t.face, t.corner, i));
        continue;
      }
      const auto& a = t.corner[std::size_t(split)];
      const auto& b = t.corner[std::size_t((split + 1) % 3)];
      const auto& c = t.corner[std::size_t((split + 2) % 3)];
      const Lattice m = midpoint(a, b);
      out.push_back(face(t.face, {{a, m, c}}, i));
      out.push_back(face(t.face, {{m, b, c}}, i));
    }
    return out;
  }

  /// E(t) of the thesis: the largest distance from a surface vertex whose UV lies in the domain
  /// triangle of `f` (exact location) to the plane of the lifted triangle; 0 when none.
  double error(const Remesh_face& f) const
  {
    const Xyz& p = points_[f.vertex[0]];
    const Xyz& q = points_[f.vertex[1]];
    const Xyz& r = points_[f.vertex[2]];
    const Xyz u{{q[0] - p[0], q[1] - p[1], q[2] - p[2]}}, v{{r[0] - p[0], r[1] - p[1], r[2] - p[2]}};
    const Xyz n{{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]}};
    const double length = std::hypot(n[0], n[1], n[2]);
    double e = 0;
    grid_.for_each_in(f.uv, [&](std::size_t i) {
      const Xyz& x = s_.xyz[i];
      // a degenerate lifted triangle has no plane: the distance to its first corner instead
      const double d = length > 0 ? std::abs(n[0] * (x[0] - p[0]) + n[1] * (x[1] - p[1]) + n[2] * (x[2] - p[2])) / length
                                  : distance(x, p);
      e = (std::max)(e, d);
    });
    return e;
  }

  /// The UV of lattice point p of fan triangle g on its own chart.
  Uv uv(std::size_t g, const Lattice& p) const
  {
    const Uv& centre = d_.center[d_.border[g].chart];
    if (p.b + p.c == 0)
      return centre;
    const Border_point bp = border_point(g, double(p.c) / double(p.b + p.c));
    const Uv b = lerp(s_.uv[bp.i], s_.uv[bp.j], bp.t);
    const double w = double(p.a) / double(lattice);
    return Uv(b.x() + w * (centre.x() - b.x()), b.y() + w * (centre.y() - b.y()));
  }

private:
  static std::vector<std::array<Uv, 3>> uv_triangles(const Source& s)
  {
    std::vector<std::array<Uv, 3>> t;
    for (const auto& f : s.triangles)
      t.push_back({{s.uv[f[0]], s.uv[f[1]], s.uv[f[2]]}});
    return t;
  }

  static Uv lerp(const Uv& a, const Uv& b, double t)
  {
    return t == 0 ? a : Uv(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
  }

  static Xyz lerp(const Xyz& a, const Xyz& b, double t)
  {
    return t == 0 ? a : Xyz{{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])}};
  }

  /// Cumulative 3D length along base edge g, one entry per loop vertex on it (loop-edge counts
  /// when the edge has no length, so that the sampling stays defined).
  std::vector<double> base_edge_arc(std::size_t g) const
  {
    const Chart_loop& loop = d_.loop_of(g);
    const std::size_t start = d_.border[g].position, n = d_.length(g);
    std::vector<double> arc(1, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = (start + k) % loop.size();
      arc.push_back(arc.back() + (loop.arc[i + 1] - loop.arc[i]));
    }
    if (!(arc.back() > 0))
      for (std::size_t k = 0; k <= n; ++k)
        arc[k] = double(k);
    return arc;
  }

  /// The point at 3D arc-length fraction s of base edge g.
  Border_point border_point(std::size_t g, double s) const
  {
    const Chart_loop& loop = d_.loop_of(g);
    const std::size_t start = d_.border[g].position;
    const std::vector<double>& arc = edge_arc_[g];
    const std::size_t n = arc.size() - 1;
    if (s <= 0)
      return {loop.vertex[start], loop.vertex[start], 0};
    if (s >= 1)
      return {loop.vertex[(start + n) % loop.size()], loop.vertex[(start + n) % loop.size()], 0};
    const double target = s * arc.back();
    std::size_t k = std::size_t(std::upper_bound(arc.begin(), arc.end(), target) - arc.begin());
    k = std::clamp<std::size_t>(k, 1, n) - 1;
    const double span = arc[k + 1] - arc[k];
    const double t = span > 0 ? std::clamp((target - arc[k]) / span, 0.0, 1.0) : 0.0;
    return {loop.vertex[(start + k) % loop.size()], loop.vertex[(start + k + 1) % loop.size()], t};
  }

  std::size_t cut_vertex(std::size_t g) const
  {
    return s_.surface_vertex[d_.loop_of(g).vertex[d_.border[g].position]];
  }

  Key key(std::size_t g, const Lattice& p) const
  {
    if (p.a == lattice)
      return {0, d_.border[g].chart, 0, 0};
    if (p.b == lattice)
      return {1, cut_vertex(g), 0, 0};
    if (p.c == lattice)
      return {1, cut_vertex(d_.next[g]), 0, 0};
    if (p.a == 0) {
      const std::size_t twin = d_.twin_edge[g];
      return twin != npos && twin < g ? Key{2, twin, lattice - p.c, 0} : Key{2, g, p.c, 0};
    }
    if (p.c == 0)
      return {3, g, p.a, 0};
    if (p.b == 0)
      return {3, d_.next[g], p.a, 0};
    return {4, g, p.a, p.b};
  }

  bool has(std::size_t g, const Lattice& p) const { return index_.count(key(g, p)) != 0; }

  /// The output vertex of lattice point p of fan triangle g, created and lifted the first time.
  std::size_t vertex(std::size_t g, const Lattice& p)
  {
    const Key k = key(g, p);
    const auto found = index_.find(k);
    if (found != index_.end())
      return found->second;
    index_.emplace(k, points_.size());
    points_.push_back(lift(k, g, p));
    return points_.size() - 1;
  }

  std::size_t vertex_index(std::size_t g, const Lattice& p) const { return index_.at(key(g, p)); }

  Xyz lift(const Key& k, std::size_t g, const Lattice& p)
  {
    if (k.kind == 1)
      return s_.xyz[d_.loop_of(g).vertex[d_.border[p.b == lattice ? g : d_.next[g]].position]];
    if (k.kind == 2) { // on the canonical side of the seam: both sides get this very point
      const Border_point bp = border_point(k.id, double(k.x) / double(lattice));
      return lerp(s_.xyz[bp.i], s_.xyz[bp.j], bp.t);
    }
    return locate(uv(g, p));
  }

  /// phi^-1(q): the barycentric combination of the corners of the UV triangle containing q
  /// (exact orientation tests), or of the nearest one when rounding put q outside all of them.
  Xyz locate(Uv q)
  {
    std::size_t t = locator_.locate(q);
    if (t == locator_.npos) {
      std::tie(t, q) = locator_.nearest(q);
      ++nearest_located_;
    }
    const auto w = parameterization::barycentric(locator_.triangle(t), q);
    Xyz x{{0, 0, 0}};
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t c = 0; c < 3; ++c)
        x[c] += w[k] * s_.xyz[s_.triangles[t][k]][c];
    return x;
  }

  void add_leaf(const Red_triangle& t)
  {
    leaves_.push_back(t);
    for (const Lattice& p : t.corner)
      vertex(t.face, p);
  }

  bool needs_red(const Red_triangle& t) const
  {
    if (t.level + 1 >= lattice_bits)
      return false;
    int split = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const Lattice& a = t.corner[k];
      const Lattice& b = t.corner[(k + 1) % 3];
      const Lattice m = midpoint(a, b);
      if (!has(t.face, m))
        continue;
      ++split;
      if (has(t.face, midpoint(a, m)) || has(t.face, midpoint(m, b)))
        return true; // the neighbour is two levels finer: a green split would leave a T-vertex
    }
    return split >= 2;
  }

  Remesh_face face(std::size_t g, const std::array<Lattice, 3>& c, std::size_t leaf) const
  {
    Remesh_face f;
    for (std::size_t k = 0; k < 3; ++k) {
      f.vertex[k] = vertex_index(g, c[k]);
      f.uv[k] = uv(g, c[k]);
    }
    f.leaf = leaf;
    return f;
  }

  const Source& s_;
  Base_domain d_;
  parameterization::Uv_locator<Uv_kernel> locator_;
  Uv_point_grid grid_;
  std::vector<std::vector<double>> edge_arc_;
  std::vector<Red_triangle> leaves_;
  std::vector<Xyz> points_;
  std::unordered_map<Key, std::size_t, Key_hash> index_;
  std::size_t nearest_located_ = 0;
};

} // namespace remeshing
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_REMESHING_REFINEMENT_H
