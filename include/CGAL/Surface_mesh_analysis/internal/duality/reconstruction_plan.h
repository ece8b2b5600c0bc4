// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_RECONSTRUCTION_PLAN_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_RECONSTRUCTION_PLAN_H

// The linear reconstruction of linear_reconstruction.h in two parts. What depends only on the
// connectivity is computed once, as a plan: the start edge of every connected component (the
// same as the one-shot algorithm's: the first face, in index order, with an edge of two interior
// odd-valence vertices), the faces around its two vertices for the alternating sums of (1.4),
// and the propagation (1.3) — replayed with flags only, in the one-shot algorithm's order: the
// sweep over the faces for the first component, breadth-first from the start face for the
// others — as a list of steps "x_u = 3 b_f - x_p - x_q" and a list of the faces reached with
// their three vertices known (the consistency checks). What depends on the barycenters is then a
// loop over the steps and one over the checks: no flags, no branch on which corner is known, no
// halfedge read. Same steps, same corners, same order of the terms: the points are those of the
// one-shot algorithm bit for bit.
//
// A component without such an edge needs the symbolic start, whose two unknowns are fixed from
// the barycenters: the plan is then incomplete and the caller runs the one-shot algorithm.

#include <CGAL/Surface_mesh_analysis/internal/duality/linear_reconstruction.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace duality {

struct Reconstruction_plan
{
  struct Start
  {
    std::uint32_t v = 0, w = 0;       // the start edge, from w to v
    std::size_t fan_v = 0, fan_w = 0; // where the faces around v, then around w, begin in fan_faces
    std::size_t fan_end = 0;          // and where those around w end
    std::size_t faces = 0;            // faces of the component
  };
  struct Step { std::uint32_t face, u, p, q; };    // x_u = 3 b_face - x_p - x_q
  struct Check { std::uint32_t face, c0, c1, c2; }; // |3 b_face - x_c0 - x_c1 - x_c2| is a residual

  std::vector<Start> starts;
  std::vector<std::uint32_t> fan_faces;
  std::vector<Step> steps;   // in the order of the propagation
  std::vector<Check> checks; // in the order of the propagation
  std::size_t vertices = 0, faces = 0;

  /// every face is in a component with a start
  bool complete() const { return steps.size() + checks.size() == faces; }
};

/// The plan of the mesh whose connectivity is `flat` (a manifold triangle mesh) with `nv`
/// vertices.
inline Reconstruction_plan make_reconstruction_plan(const Flat_triangles& flat, std::size_t nv)
{
  using Plan = Reconstruction_plan;
  constexpr std::uint32_t none = Flat_triangles::none;
  Plan plan;
  plan.vertices = nv;
  plan.faces = flat.faces.size();
  const std::uint32_t nf = std::uint32_t(plan.faces);
  std::vector<std::uint32_t> known(nv, 0);
  Flags visited(nf);
  std::vector<std::uint32_t> queue;

  // the step at face f, reached across an edge of a face whose vertices are known (or the start
  // face): two of its corners are known; the corners after the unknown one are p and q, as in
  // `linear_reconstruction()`
  auto plan_face = [&](std::uint32_t f) {
    const std::uint32_t* c = flat.faces[f].corner;
    const bool k0 = known[c[0]] != 0, k1 = known[c[1]] != 0, k2 = known[c[2]] != 0;
    int u = -1;
    if (k0 && k1)
      u = k2 ? -1 : 2;
    else
      u = k1 && k2 ? 0 : 1;
    if (u < 0) {
      plan.checks.push_back({f, c[0], c[1], c[2]});
      return;
    }
    plan.steps.push_back({f, c[u], c[(u + 1) % 3], c[(u + 2) % 3]});
    known[c[u]] = 1;
  };
  auto add_fan = [&](std::uint32_t f, int k) {
    for_each_face_around_corner(flat, f, k, [&](std::uint32_t g) { plan.fan_faces.push_back(g); });
  };
  // (1.4) on edge k of face fi, from w to v; around w the ring starts from the face across it
  auto add_start = [&](std::uint32_t fi, int k) {
    Plan::Start s;
    s.v = flat.faces[fi].corner[k];
    s.w = flat.faces[fi].corner[(k + 2) % 3];
    s.fan_v = plan.fan_faces.size();
    add_fan(fi, k);
    s.fan_w = plan.fan_faces.size();
    const std::uint32_t g = flat.faces[fi].across[k];
    add_fan(g, flat.corner_of(g, s.w));
    s.fan_end = plan.fan_faces.size();
    known[s.v] = known[s.w] = 1;
    plan.starts.push_back(s);
  };
  // the edge of face fi of two interior odd-valence vertices, if any
  auto odd_edge = [&](std::uint32_t fi) {
    for (int k = 0; k < 3; ++k)
      if (flat.odd_interior(fi, k) && flat.odd_interior(fi, (k + 2) % 3))
        return k;
    return -1;
  };
  auto solvable = [&](std::uint32_t f) {
    const std::uint32_t* c = flat.faces[f].corner;
    return int(known[c[0]] != 0) + int(known[c[1]] != 0) + int(known[c[2]] != 0) >= 2;
  };

  // The first component, in the order of the sweep of `linear_reconstruction()`: the faces in
  // index order, each solved when two of its vertices are known, else deferred until a face
  // across one of its edges is solved. This order reads the barycenters and the positions almost
  // sequentially (a breadth-first order scatters them: 5 times slower at 1M faces), and the
  // points are those of the one-shot call bit for bit.
  std::uint32_t first_start = 0;
  int k_start = -1;
  for (; first_start < nf && k_start < 0; ++first_start)
    k_start = odd_edge(first_start);
  if (k_start >= 0) {
    add_start(first_start - 1, k_start);
    Flags deferred(nf);
    std::size_t pending = 0;
    std::vector<std::uint32_t> stack;
    auto push_deferred_neighbours = [&](std::uint32_t g) {
      if (pending != 0)
        for (const std::uint32_t h : flat.faces[g].across)
          if (h != none && deferred[h])
            stack.push_back(h);
    };
    for (std::uint32_t f = 0; f < nf; ++f) {
      if (!solvable(f)) {
        deferred.set(f);
        ++pending;
        continue;
      }
      plan_face(f);
      push_deferred_neighbours(f);
      while (!stack.empty()) {
        const std::uint32_t g = stack.back();
        stack.pop_back();
        if (!deferred[g]) // pushed more than once, solved already
          continue;
        deferred.reset(g);
        --pending;
        plan_face(g);
        push_deferred_neighbours(g);
      }
    }
    plan.starts.back().faces = nf - pending; // the faces left deferred are those of other components
    for (std::uint32_t f = 0; f < nf; ++f)
      if (!deferred[f])
        visited.set(f);
  }

  // the other components breadth-first from their start face, as `linear_reconstruction()`
  for (std::uint32_t fi = 0; fi < nf; ++fi) {
    if (visited[fi])
      continue;
    const int k = odd_edge(fi);
    if (k < 0)
      continue;
    add_start(fi, k);
    plan.starts.back().faces = visit_breadth_first(flat, fi, visited, queue, plan_face);
  }
  return plan;
}

/// Runs a complete `plan` on the barycenters `b(f)` (a Vector, by face index), writing the
/// positions into `P` (by vertex index). `validate`, `relative_tolerance` and `start_noise` as in
/// `linear_reconstruction()`; `box_diagonal()` computes the diagonal of the barycenters' box (and
/// throws at a non-finite barycenter), called only when the cheap bound does not decide.
template <class GeomTraits, class B, class BoxDiagonal>
Linear_reconstruction_stats run_reconstruction_plan(const Reconstruction_plan& plan, const B& b,
                                                    std::vector<typename GeomTraits::Vector_3>& P,
                                                    double relative_tolerance, bool validate, double start_noise,
                                                    const BoxDiagonal& box_diagonal, const char* caller)
{
  using Vector = typename GeomTraits::Vector_3;
  constexpr bool exact = is_exact_number_type<typename GeomTraits::FT>();
  Linear_reconstruction_stats stats;
  P.resize(plan.vertices);
  const Vector noise(start_noise, start_noise, start_noise);
  for (const auto& s : plan.starts) {
    auto alternating_sum = [&](std::size_t begin, std::size_t end) {
      Vector sum = CGAL::NULL_VECTOR;
      for (std::size_t i = begin; i < end; ++i)
        sum = (i - begin) % 2 == 0 ? sum + b(plan.fan_faces[i]) : sum - b(plan.fan_faces[i]);
      return sum;
    };
    const Vector alpha = alternating_sum(s.fan_v, s.fan_w), beta = alternating_sum(s.fan_w, s.fan_end);
    P[s.w] = alpha * 2 - beta + noise; // (1.4)
    P[s.v] = beta * 2 - alpha + noise;
    stats.starts.push_back({Start_method::odd_valence_edge, s.v, s.w, s.fan_w - s.fan_v, s.fan_end - s.fan_w,
                            s.faces});
  }

  Vector* const X = P.data();
  Coordinate_sum sum;
  for (const auto& step : plan.steps) { // (1.3)
    const Vector bf = b(step.face);
    sum.add(bf);
    X[step.u] = bf * 3 - X[step.p] - X[step.q];
  }
  double max_squared_residual = 0, max_exact_residual = 0;
  std::size_t worst_face = 0, nan_face = 0;
  bool nan_seen = false;
  for (const auto& check : plan.checks) {
    const Vector bf = b(check.face);
    sum.add(bf);
    const Vector R = bf * 3 - X[check.c0] - X[check.c1] - X[check.c2];
    if constexpr (exact) {
      if (R != CGAL::NULL_VECTOR) {
        const double r = std::sqrt(CGAL::to_double(R.squared_length()));
        max_exact_residual = (std::max)(max_exact_residual, r);
        if (validate)
          throw_residual_error(caller, check.face, r, true);
      }
    } else {
      const double r2 = CGAL::to_double(R.squared_length());
      if (!(r2 <= max_squared_residual)) { // larger, or NaN
        if (r2 > max_squared_residual) {
          max_squared_residual = r2;
          worst_face = check.face;
        } else if (!nan_seen) {
          nan_seen = true;
          nan_face = check.face;
        }
      }
    }
  }
  stats.steps = plan.steps.size() + plan.checks.size();
  stats.checked_faces = plan.checks.size();
  stats.max_face_residual = exact ? max_exact_residual : std::sqrt(max_squared_residual);

  // the barycenters' box: a lower bound of its diagonal from two barycenters, unless a coordinate
  // may be non-finite (then the box is computed, which throws at the culprit)
  double diagonal = 0;
  bool diagonal_is_exact = false;
  if (sum.may_have_non_finite()) {
    diagonal = box_diagonal();
    diagonal_is_exact = true;
  } else {
    diagonal = Bounding_box::distance_bound(b(0), b(std::uint32_t(plan.faces - 1)));
  }
  if (validate && !exact)
    check_largest_residual(stats.max_face_residual, worst_face, nan_seen, nan_face, diagonal, diagonal_is_exact,
                           relative_tolerance, box_diagonal, caller);
  return stats;
}

} // namespace duality
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_RECONSTRUCTION_PLAN_H
