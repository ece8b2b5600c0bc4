// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_PLANAR_MESHER_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_PLANAR_MESHER_H

// Quality triangulation of a surface that is the image of a planar domain under a smooth map
// (conformal, in our uses: stereographic projection, the torus' conformal coordinates, the
// identity), by CGAL's Delaunay refinement (Mesh_2) in the plane, with a refinement criterion
// that also looks at the images of the triangles:
//   - a triangle whose planar smallest angle is below 20.7° (sin² < 0.125) is refined, as in
//     Mesh_2's default; with this bound refinement terminates when no two input segments meet at
//     less than 60° (Shewchuk 2002), which holds for our domains (smooth curves, right angles);
//   - a triangle whose image (the triangle of the three mapped points) has an edge longer than the
//     target edge, or an angle below 20.5°, is refined too. Where the map is smooth, the image of a
//     small triangle has the planar angles up to O(size): the second test only refines triangles
//     above a size bounded away from zero, so it cannot prevent termination either.
// So when refinement ends, every triangle of the surface has all its angles above 20°, and its
// edges at most the target length.

#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/rings.h>
#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/triangle_soup.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace test_surfaces {

/// sin² of the smallest planar angle Delaunay refinement is asked for (20.7°), see above.
constexpr double planar_sine_bound = 0.125;
/// sin² of the smallest angle of the mapped triangles (20.5°: 20° with a margin for rounding).
constexpr double surface_sine_bound = 0.12264520988861398;

/// A closed polyline bounding the domain.
using Planar_loop = std::vector<Vec2>;

struct Planar_domain
{
  std::vector<Planar_loop> loops;
  std::vector<Vec2> hole_seeds; ///< one point inside each bounded region that is not meshed
};

struct Planar_mesh
{
  std::vector<Vec2> points;
  std::vector<std::array<std::size_t, 3>> triangles; ///< counterclockwise
  std::vector<bool> on_boundary;                      ///< per point
  std::vector<Ring> loops; ///< each input loop with the vertices inserted on it, in input order
};

namespace planar {

using K = Exact_predicates_inexact_constructions_kernel;
using Vb = Triangulation_vertex_base_with_info_2<std::size_t, K, Delaunay_mesh_vertex_base_2<K>>;
using Fb = Delaunay_mesh_face_base_2<K>;
using CDT = Constrained_Delaunay_triangulation_2<K, Triangulation_data_structure_2<Vb, Fb>>;
using Vertex_handle = CDT::Vertex_handle;
using Point_2 = K::Point_2;

/// sin² of the smallest angle of a triangle, from its squared edge lengths sorted increasingly
/// and its squared double area.
inline double smallest_angle_sine2(const std::array<double, 3>& sorted_squared_lengths,
                                   double squared_double_area)
{
  return squared_double_area / (sorted_squared_lengths[2] * sorted_squared_lengths[1]);
}

/// The criteria described at the top of this file. `map(x, y)` gives the surface point of the
/// plane point (x, y). Quality: the size is the squared ratio of the longest mapped edge to the
/// target (above 1: imperatively bad), the "sine" the smaller of the planar and mapped sin² over
/// their bounds (below 1: bad), so that Mesh_2's queue handles the worst triangles first.
template <class Map>
class Mapped_criteria : public Delaunay_mesh_size_criteria_2<CDT>
{
  using Base = Delaunay_mesh_size_criteria_2<CDT>;

public:
  using Quality = Base::Quality;

  Mapped_criteria(const Map& map, double edge) : Base(1., 1.), map_(&map), edge_(edge) {}

  class Is_bad : public Base::Is_bad
  {
  public:
    Is_bad(const Map* map, double edge, const Geom_traits& traits)
      : Base::Is_bad(1., 1., traits), map_(map), edge_(edge)
    {}

    using Base::Is_bad::operator();

    Mesh_2::Face_badness operator()(const CDT::Face_handle& f, Quality& q) const
    {
      const Point_2& a = f->vertex(0)->point();
      const Point_2& b = f->vertex(1)->point();
      const Point_2& c = f->vertex(2)->point();
      const Vec3 pa = (*map_)(a.x(), a.y()), pb = (*map_)(b.x(), b.y()), pc = (*map_)(c.x(), c.y());
      std::array<double, 3> surface = {dot(pb - pc, pb - pc), dot(pc - pa, pc - pa), dot(pa - pb, pa - pb)};
      std::sort(surface.begin(), surface.end());
      q.second = surface[2] / (edge_ * edge_);
      if (q.size() > 1) {
        q.first = 1;
        return Mesh_2::IMPERATIVELY_BAD;
      }
      std::array<double, 3> plane = {CGAL::squared_distance(b, c), CGAL::squared_distance(c, a),
                                     CGAL::squared_distance(a, b)};
      std::sort(plane.begin(), plane.end());
      const double twice_area = 2 * CGAL::area(a, b, c);
      const Vec3 normal = cross(pb - pa, pc - pa);
      q.first = std::min(smallest_angle_sine2(plane, twice_area * twice_area) / planar_sine_bound,
                         smallest_angle_sine2(surface, dot(normal, normal)) / surface_sine_bound);
      return q.sine() < 1 ? Mesh_2::BAD : Mesh_2::NOT_BAD;
    }

  private:
    const Map* map_;
    double edge_;
  };

  Is_bad is_bad_object() const { return Is_bad(map_, edge_, this->traits); }

private:
  const Map* map_;
  double edge_;
};

inline Vertex_handle other_end(const CDT::Edge& e, Vertex_handle v)
{
  Vertex_handle a = e.first->vertex(CDT::cw(e.second));
  return a == v ? e.first->vertex(CDT::ccw(e.second)) : a;
}

/// The neighbour of `v` along a constraint that is not `previous`, or, when `previous` is
/// null, the one in the direction closest to that of `toward`.
inline Vertex_handle next_on_constraint(const CDT& cdt, Vertex_handle v, Vertex_handle previous,
                                        const Point_2& toward)
{
  std::vector<CDT::Edge> edges;
  cdt.incident_constraints(v, std::back_inserter(edges));
  Vertex_handle best;
  double best_cosine = -std::numeric_limits<double>::infinity();
  const auto direction = toward - v->point();
  for (const CDT::Edge& e : edges) {
    Vertex_handle w = other_end(e, v);
    if (previous != Vertex_handle()) {
      if (w != previous)
        return w;
      continue;
    }
    const auto d = w->point() - v->point();
    const double cosine = (d * direction) / std::sqrt(d.squared_length());
    if (cosine > best_cosine) {
      best_cosine = cosine;
      best = w;
    }
  }
  return best;
}

/// The vertices of an input loop after refinement (the input ones and those inserted on its
/// segments), in input order.
inline Ring refined_loop(const CDT& cdt, const std::vector<Vertex_handle>& input)
{
  Ring ring;
  const std::size_t m = input.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Vertex_handle start = input[i], end = input[(i + 1) % m];
    Vertex_handle previous, v = start;
    while (v != end) {
      ring.push_back(v->info());
      Vertex_handle next = next_on_constraint(cdt, v, previous, end->point());
      previous = v;
      v = next;
    }
  }
  return ring;
}

} // namespace planar

/// Refinement to a longest-edge bound L leaves edges of mean length about 0.7 L: the bound is
/// this times the wanted mean edge, which is also the spacing of the boundary vertices.
constexpr double longest_to_mean_edge = 1.4;

/// Meshes `domain` so that its image by `map` (a smooth function (x, y) -> Vec3, injective on
/// the domain) has edges of mean length about `edge` (at most 1.4 `edge`) and angles of at least
/// 20.5°, and the planar mesh angles of at least 20.7°. Deterministic.
template <class Map>
Planar_mesh mesh_planar_domain(const Planar_domain& domain, const Map& map, double edge)
{
  using namespace planar;
  CDT cdt;
  std::vector<std::vector<Vertex_handle>> inputs;
  for (const Planar_loop& loop : domain.loops) {
    std::vector<Vertex_handle> handles;
    for (const Vec2& p : loop)
      handles.push_back(cdt.insert(Point_2(p[0], p[1])));
    for (std::size_t i = 0; i < handles.size(); ++i)
      cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
    inputs.push_back(handles);
  }
  std::vector<Point_2> seeds;
  for (const Vec2& s : domain.hole_seeds)
    seeds.emplace_back(s[0], s[1]);

  Mapped_criteria<Map> criteria(map, longest_to_mean_edge * edge);
  Delaunay_mesher_2<CDT, Mapped_criteria<Map>> mesher(cdt, criteria);
  mesher.set_seeds(seeds.begin(), seeds.end(), false);
  mesher.refine_mesh();

  Planar_mesh mesh;
  constexpr std::size_t unset = std::numeric_limits<std::size_t>::max();
  for (auto v : cdt.finite_vertex_handles())
    v->info() = unset;
  auto index_of = [&](Vertex_handle v) {
    if (v->info() == unset) {
      v->info() = mesh.points.size();
      mesh.points.push_back({v->point().x(), v->point().y()});
      mesh.on_boundary.push_back(cdt.are_there_incident_constraints(v));
    }
    return v->info();
  };
  for (auto f : cdt.finite_face_handles())
    if (f->is_in_domain())
      mesh.triangles.push_back({index_of(f->vertex(0)), index_of(f->vertex(1)), index_of(f->vertex(2))});
  for (std::size_t l = 0; l < domain.loops.size(); ++l)
    mesh.loops.push_back(refined_loop(cdt, inputs[l]));
  return mesh;
}

/// `count` evenly spaced points of the circle of centre `c` and radius `rho`.
inline Planar_loop circle_loop(const Vec2& c, double rho, std::size_t count)
{
  Planar_loop loop;
  for (std::size_t j = 0; j < count; ++j) {
    const double angle = 2 * pi * j / count;
    loop.push_back({c[0] + rho * std::cos(angle), c[1] + rho * std::sin(angle)});
  }
  return loop;
}

} // namespace test_surfaces
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_PLANAR_MESHER_H
