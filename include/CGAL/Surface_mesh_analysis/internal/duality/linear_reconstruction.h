// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_LINEAR_RECONSTRUCTION_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_LINEAR_RECONSTRUCTION_H

// The linear reconstruction of a triangle mesh from its face barycenters, Section 1.3.2 of the
// thesis (seed lines 338-389) and Theorem 6:
//   - choose an edge (v, w) of interior vertices whose valences n1, n2 are odd; by (1.2) at v and
//     at w, x_v + 2 x_w = 3 alpha and x_w + 2 x_v = 3 beta, whose solution is
//       x_w = 2 alpha - beta,  x_v = 2 beta - alpha                                       (1.4)
//     with alpha = sum_{i=1..n1} (-1)^{i+1} b_i and beta = sum_{i=1..n2} (-1)^{i+1} b'_i;
//   - grow from a face of (v, w) across edges: a face with two known vertices x_v, x_w and
//     barycenter b gets its third vertex x_u = 3 b - x_v - x_w                            (1.3)
//     so that exactly n_F steps visit every face once.
//
// Beyond the thesis. The footnote makes an odd valence by splitting a face, which needs the
// primal positions and therefore cannot be applied to a given dual. When a connected component
// has no edge of interior odd-valence vertices, we start instead from an arbitrary edge with
// symbolic end points S and T: every vertex found by (1.3) is P + a S + c T with integer a, c,
// and every face whose three vertices are already known when it is reached gives a linear
// equation (a0+a1+a2) S + (c0+c1+c2) T = 3 b - (P0+P1+P2). Two independent equations fix S and T;
// when there are none, the barycenters do not determine the mesh (the kernel of N_FV of (1.5) is
// not trivial; every vertex of even valence makes it 3-colourable and gives a 2-dimensional
// family), and we say so. With (1.4) the same bookkeeping has a = c = 0 everywhere, and the
// faces reached with three known vertices are the consistency checks of the input.
//
// The computation is in the traits' number type: with exact rationals it is exact.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/duality/one_ring_identities.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>

#include <CGAL/Algebraic_structure_traits.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace duality {

/// How the two first vertices of a connected component were found.
enum class Start_method {
  odd_valence_edge, ///< (1.4) of the thesis on an edge of interior odd-valence vertices
  symbolic          ///< two symbolic end points fixed by two independent face equations
};

struct Component_start
{
  Start_method method = Start_method::odd_valence_edge;
  std::size_t v = 0, w = 0;             // vertex indices of the start edge
  std::size_t valence_v = 0, valence_w = 0;
  std::size_t faces = 0;                // faces of the component
};

struct Linear_reconstruction_stats
{
  std::vector<Component_start> starts;  // one per connected component
  std::size_t steps = 0;                // faces visited: n_F
  std::size_t checked_faces = 0;        // faces reached with three known vertices
  double max_face_residual = 0;         // max over faces of |3 b - (x_u + x_v + x_w)|
};

template <class FT>
constexpr bool is_exact_number_type()
{
  return std::is_same<typename CGAL::Algebraic_structure_traits<FT>::Is_exact, CGAL::Tag_true>::value;
}

/// Reconstructs the vertex positions of `tm` from `barycenter(f)` and writes them with
/// `set_point(v, Vector)` (position vector from the origin).
/// `tolerance` is absolute (ignored with an exact number type: there the residual must be 0);
/// `validate` false skips the consistency check (noise studies); `start_noise` is added to the
/// three coordinates of the two start vertices of every component (Section 1.3.3).
template <class GeomTraits, class TriangleMesh, class Barycenter, class FaceIndexMap,
          class VertexIndexMap, class SetPoint>
Linear_reconstruction_stats
linear_reconstruction(const TriangleMesh& tm, const Barycenter& barycenter,
                      const FaceIndexMap& fim, const VertexIndexMap& vim, const SetPoint& set_point,
                      double tolerance, bool validate, double start_noise, const char* caller)
{
  using Traits = boost::graph_traits<TriangleMesh>;
  using halfedge_descriptor = typename Traits::halfedge_descriptor;
  using face_descriptor = typename Traits::face_descriptor;
  using Vector = typename GeomTraits::Vector_3;
  using FT = typename GeomTraits::FT;
  constexpr bool exact = is_exact_number_type<FT>();

  const std::size_t nv = num_vertices(tm), nf = num_faces(tm);
  std::vector<face_descriptor> face_of(nf);
  for (auto f : faces(tm))
    face_of[get(fim, f)] = f;

  // valences and border flags in one pass over the halfedges
  std::vector<std::size_t> valence(nv, 0);
  std::vector<char> border(nv, 0);
  for (auto h : halfedges(tm)) {
    const std::size_t t = get(vim, target(h, tm));
    ++valence[t];
    if (is_border(h, tm))
      border[t] = 1;
  }
  auto is_odd_interior = [&](std::size_t i) { return !border[i] && valence[i] % 2 == 1; };

  std::vector<Vector> P(nv, Vector(CGAL::NULL_VECTOR));
  std::vector<long> a(nv, 0), c(nv, 0);
  std::vector<char> known(nv, 0), visited(nf, 0);
  std::vector<face_descriptor> queue;
  queue.reserve(nf);
  Linear_reconstruction_stats stats;
  const Vector noise(start_noise, start_noise, start_noise);

  struct Equation { long A, C; Vector R; std::size_t face; };
  std::vector<Equation> equations; // of the symbolic start

  auto fail_residual = [&](std::size_t face_index, double residual) {
    throw_input_error(Error_kind::bad_parameter, caller, ": the points are not the barycenters of ",
                      "a triangle mesh with this connectivity: at face ", face_index,
                      ", |3 b - (x_u + x_v + x_w)| = ", residual, " after reconstruction",
                      exact ? " (exact arithmetic: it must be 0)" : "", ", i.e. relations (1.1)/(1.2) of ",
                      "Proposition 3 fail around its vertices",
                      exact ? "" : ", or the rounding errors of the doubles were amplified along the "
                                   "propagation (use an exact constructions kernel, or raise "
                                   "relative_tolerance)",
                      "; for smoothed or rounded barycenters use least_squares_reconstruction");
  };
  auto check_residual = [&](const Vector& R, std::size_t face_index) {
    ++stats.checked_faces;
    if (exact) {
      if (R != CGAL::NULL_VECTOR) {
        const double r = std::sqrt(CGAL::to_double(R.squared_length()));
        stats.max_face_residual = (std::max)(stats.max_face_residual, r);
        if (validate)
          fail_residual(face_index, r);
      }
    } else {
      const double r = std::sqrt(CGAL::to_double(R.squared_length()));
      stats.max_face_residual = (std::max)(stats.max_face_residual, r);
      if (validate && !(r <= tolerance))
        fail_residual(face_index, r);
    }
  };

  // Grows from `start` (a face whose vertices include the two known start vertices) over the
  // faces reachable across edges; returns the number of faces visited.
  auto propagate = [&](face_descriptor start) {
    std::size_t head = queue.size();
    const std::size_t first = head;
    visited[get(fim, start)] = 1;
    queue.push_back(start);
    while (head < queue.size()) {
      const face_descriptor f = queue[head++];
      const halfedge_descriptor h = halfedge(f, tm);
      const std::size_t idx[3] = {get(vim, source(h, tm)), get(vim, target(h, tm)),
                                  get(vim, target(next(h, tm), tm))};
      const Vector b3 = (barycenter(f) - CGAL::ORIGIN) * 3;
      const int unknown = !known[idx[0]] ? 0 : !known[idx[1]] ? 1 : !known[idx[2]] ? 2 : -1;
      if (unknown >= 0) {
        // (1.3): the two others are known, since f was reached across one of their edges
        const std::size_t u = idx[unknown], p = idx[(unknown + 1) % 3], q = idx[(unknown + 2) % 3];
        P[u] = b3 - P[p] - P[q];
        a[u] = -a[p] - a[q];
        c[u] = -c[p] - c[q];
        known[u] = 1;
      } else {
        const long A = a[idx[0]] + a[idx[1]] + a[idx[2]];
        const long C = c[idx[0]] + c[idx[1]] + c[idx[2]];
        const Vector R = b3 - P[idx[0]] - P[idx[1]] - P[idx[2]];
        if (A == 0 && C == 0)
          check_residual(R, get(fim, f));
        else
          equations.push_back({A, C, R, get(fim, f)});
      }
      ++stats.steps;
      for (auto g : CGAL::halfedges_around_face(h, tm)) {
        const auto o = opposite(g, tm);
        if (is_border(o, tm))
          continue;
        const std::size_t fo = get(fim, face(o, tm));
        if (!visited[fo]) {
          visited[fo] = 1;
          queue.push_back(face(o, tm));
        }
      }
    }
    return queue.size() - first;
  };

  // thesis's start, (1.4), on each component that has an edge of odd interior vertices
  for (std::size_t fi = 0; fi < nf; ++fi) {
    if (visited[fi])
      continue;
    const face_descriptor f = face_of[fi];
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const std::size_t iv = get(vim, target(h, tm)), iw = get(vim, source(h, tm));
      if (!is_odd_interior(iv) || !is_odd_interior(iw))
        continue;
      std::size_t n1 = 0, n2 = 0;
      const Vector alpha = alternating_barycenter_sum<Vector>(h, tm, barycenter, n1);
      const Vector beta = alternating_barycenter_sum<Vector>(opposite(h, tm), tm, barycenter, n2);
      P[iw] = alpha * 2 - beta + noise;
      P[iv] = beta * 2 - alpha + noise;
      known[iv] = known[iw] = 1;
      Component_start s;
      s.method = Start_method::odd_valence_edge;
      s.v = iv; s.w = iw; s.valence_v = n1; s.valence_w = n2;
      s.faces = propagate(f);
      stats.starts.push_back(s);
      break;
    }
  }

  // symbolic start on the components left
  for (std::size_t fi = 0; fi < nf; ++fi) {
    if (visited[fi])
      continue;
    const face_descriptor f = face_of[fi];
    const halfedge_descriptor h = halfedge(f, tm);
    const std::size_t iv = get(vim, target(h, tm)), iw = get(vim, source(h, tm));
    a[iv] = 1; c[iv] = 0; known[iv] = 1;
    a[iw] = 0; c[iw] = 1; known[iw] = 1;
    equations.clear();
    const std::size_t begin = queue.size();
    Component_start s;
    s.method = Start_method::symbolic;
    s.v = iv; s.w = iw; s.valence_v = valence[iv]; s.valence_w = valence[iw];
    s.faces = propagate(f);
    stats.starts.push_back(s);

    std::size_t first = equations.size(), second = equations.size();
    for (std::size_t i = 0; i < equations.size() && second == equations.size(); ++i) {
      if (first == equations.size())
        first = i;
      else if (equations[first].A * equations[i].C - equations[i].A * equations[first].C != 0)
        second = i;
    }
    if (second == equations.size()) {
      const int dimension = first == equations.size() ? 2 : 1;
      throw_input_error(Error_kind::wrong_topology, caller, ": the barycenters do not determine ",
                        "the mesh: the component of face ", fi, " has no edge of two interior ",
                        "vertices of odd valence, and its face equations N_FV M = B leave a ",
                        dimension, "-dimensional family of solutions",
                        dimension == 2 ? " (every interior vertex has even valence: the mesh is 3-colourable "
                                         "and adding (s, t, -s-t) to the three colour classes keeps "
                                         "every barycenter)"
                                       : " (a pattern of values summing to 0 on every face exists)",
                        "; Proposition 3 needs two adjacent interior vertices of odd valence");
    }
    const Equation& e1 = equations[first];
    const Equation& e2 = equations[second];
    const FT det = FT(e1.A * e2.C - e2.A * e1.C);
    const Vector S = (e1.R * FT(e2.C) - e2.R * FT(e1.C)) / det + noise;
    const Vector T = (e2.R * FT(e1.A) - e1.R * FT(e2.A)) / det + noise;
    for (std::size_t q = begin; q < queue.size(); ++q) {
      const halfedge_descriptor g = halfedge(queue[q], tm);
      for (auto k : CGAL::halfedges_around_face(g, tm)) {
        const std::size_t u = get(vim, target(k, tm));
        if (a[u] != 0 || c[u] != 0) {
          P[u] = P[u] + S * FT(a[u]) + T * FT(c[u]);
          a[u] = c[u] = 0;
        }
      }
    }
    for (const Equation& e : equations)
      check_residual(e.R - S * FT(e.A) - T * FT(e.C), e.face);
  }

  for (auto v : vertices(tm))
    set_point(v, P[get(vim, v)]);
  return stats;
}

} // namespace duality
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_LINEAR_RECONSTRUCTION_H
