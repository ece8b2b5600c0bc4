// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_CONVEX_COMBINATION_SOLVER_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_CONVEX_COMBINATION_SOLVER_H

// The linear system of the convex-combination maps, thesis Section 4.5.1, (4.11)-(4.13):
// every free vertex i satisfies sum_j w_ij (u_i - u_j) = 0, the fixed ones keep their position.
// Also the extended maps of Proposition 15 (Section 4.7), where the vertices of the inner
// boundaries are free too: nothing changes but the set of fixed vertices.
//
// Solver choice by structure: with symmetric edge weights (uniform, inverse distance, harmonic)
// the matrix restricted to the free vertices is the stiffness matrix of a weighted Dirichlet
// energy, symmetric positive definite (4.14), (4.18)-(4.19): sparse Cholesky (SimplicialLDLT).
// The other families (mean value, shape preserving, conformal) give non-symmetric rows, solved
// by a sparse LU with COLAMD ordering. Both solve the two coordinates with one factorisation, and
// only the free vertices are unknowns (no identity rows for fixed vertices).
// Large systems (Convex_combination_options::iterative_threshold_...) are solved instead by
// conjugate gradients or BiCGSTAB preconditioned by algebraic multigrid (internal/solvers/),
// whose cost grows linearly where the factorisations' fill grows like n^1.5; the iteration falls
// back to the factorisation when it does not converge.
// This header is included by convex_combination_parameterization.h after its public types.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/shape_preserving_weights.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/weights.h>
#include <CGAL/Surface_mesh_analysis/internal/compiled/sparse_solvers.h>
#include <CGAL/Surface_mesh_analysis/internal/solvers/row_assembly.h>
#include <CGAL/Surface_mesh_analysis/progress.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace parameterization {

/// What the solver did (copied into the public report).
struct Solve_statistics
{
  std::size_t free_vertices = 0;
  std::size_t negative_weights = 0;   ///< edge weights below zero (harmonic, conformal)
  std::size_t fallback_vertices = 0;  ///< shape-preserving vertices that used mean value
  bool symmetric = false;
  std::string solver;
  std::size_t iterations = 0;         ///< of the iterative solver
};

/// Units of work of the progress reporters of the parameterization functions.
constexpr std::size_t progress_units = 1000;

/// Reports fractions of one operation (out of `progress_units`) to a Progress_reporter, which
/// counts increments: this keeps the running total.
class Progress_stages
{
public:
  explicit Progress_stages(Progress_reporter& reporter) : reporter_(reporter) {}
  // Advances to `fraction` of the operation (never backwards).
  void to(double fraction)
  {
    const auto target = std::size_t(fraction * double(progress_units));
    if (target > done_ && target <= progress_units) {
      reporter_.advance(target - done_);
      done_ = target;
    }
  }

private:
  Progress_reporter& reporter_;
  std::size_t done_ = 0;
};

inline bool is_symmetric_family(Weight_type w)
{
  return w == Weight_type::uniform || w == Weight_type::inverse_distance ||
         w == Weight_type::harmonic;
}

template <class TM, class VPM>
Edge_stencil edge_stencil(typename boost::graph_traits<TM>::halfedge_descriptor h, const TM& tm,
                          VPM vpm)
{
  Edge_stencil s;
  s.xi = to_dpoint(get(vpm, source(h, tm)));
  s.xj = to_dpoint(get(vpm, target(h, tm)));
  if (!is_border(h, tm)) {
    s.has_k = true;
    s.xk = to_dpoint(get(vpm, target(next(h, tm), tm)));
  }
  const auto o = opposite(h, tm);
  if (!is_border(o, tm)) {
    s.has_l = true;
    s.xl = to_dpoint(get(vpm, target(next(o, tm), tm)));
  }
  return s;
}

template <class TM, class VPM>
double symmetric_weight(typename boost::graph_traits<TM>::halfedge_descriptor h, const TM& tm,
                        VPM vpm, const Convex_combination_options& opt)
{
  switch (opt.weights) {
    case Weight_type::uniform: return 1.;
    case Weight_type::inverse_distance:
      return inverse_distance_weight(to_dpoint(get(vpm, source(h, tm))),
                                     to_dpoint(get(vpm, target(h, tm))), opt.inverse_distance_power);
    default: return harmonic_weight(edge_stencil(h, tm, vpm));
  }
}

/// Outgoing halfedges of `v` in anticlockwise order; for a border vertex the first one has the
/// hole on its right and the last one has the hole on its left (open fan).
template <class TM>
std::vector<typename boost::graph_traits<TM>::halfedge_descriptor>
outgoing_ccw(typename boost::graph_traits<TM>::vertex_descriptor v, const TM& tm, bool& closed)
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  std::vector<halfedge_descriptor> out;
  halfedge_descriptor start = opposite(halfedge(v, tm), tm); // source(start) == v
  closed = true;
  for (auto h : CGAL::halfedges_around_source(v, tm))
    if (is_border(opposite(h, tm), tm)) {
      start = h;
      closed = false;
      break;
    }
  halfedge_descriptor h = start;
  do {
    out.push_back(h);
    if (is_border(h, tm))
      break;
    h = opposite(prev(h, tm), tm);
  } while (h != start);
  return out;
}

/// Coefficients lambda_ij (summing to one) of a free vertex for the non-symmetric families.
template <class TM, class VPM>
void vertex_coefficients(typename boost::graph_traits<TM>::vertex_descriptor v, const TM& tm,
                         VPM vpm, const Convex_combination_options& opt,
                         std::vector<typename boost::graph_traits<TM>::vertex_descriptor>& nbrs,
                         std::vector<double>& lambda, Solve_statistics& stats)
{
  bool closed = true;
  const auto out = outgoing_ccw(v, tm, closed);
  nbrs.clear();
  lambda.clear();
  for (auto h : out)
    nbrs.push_back(target(h, tm));
  bool done = false;
  if (opt.weights == Weight_type::shape_preserving) {
    const Dpoint x0 = to_dpoint(get(vpm, v));
    std::vector<double> lengths, angles;
    for (std::size_t k = 0; k < out.size(); ++k) {
      const Dpoint xk = to_dpoint(get(vpm, nbrs[k]));
      lengths.push_back(std::sqrt(CGAL::squared_distance(x0, xk)));
      if (!is_border(out[k], tm)) {
        const Dpoint xn = to_dpoint(get(vpm, target(next(out[k], tm), tm)));
        const Dvector a = xk - x0, b = xn - x0;
        angles.push_back(std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b));
      }
    }
    done = shape_preserving_coefficients(lengths, angles, closed, lambda);
    if (!done)
      ++stats.fallback_vertices;
  }
  if (!done) {
    lambda.assign(out.size(), 0.);
    for (std::size_t k = 0; k < out.size(); ++k) {
      const Edge_stencil s = edge_stencil(out[k], tm, vpm);
      double w;
      if (opt.weights == Weight_type::conformal) {
        w = opt.conformal_alpha * harmonic_weight(s) + opt.conformal_beta * area_weight(s);
        if (w < 0)
          ++stats.negative_weights;
      } else {
        w = mean_value_weight(s);
      }
      lambda[k] = w;
    }
  }
}

/// Solves for the free vertices. `uv` holds the fixed positions on entry (indexed by `vim`) and
/// every position on exit. Throws `Invalid_input` (bad_parameter) when the system is singular.
template <class TM, class VPM, class VIM>
Solve_statistics solve_convex_combination(const TM& tm, VPM vpm, VIM vim,
                                          const std::vector<char>& fixed, std::vector<Uv>& uv,
                                          const Convex_combination_options& opt,
                                          const char* caller, Progress_stages* stages = nullptr)
{
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  Solve_statistics stats;
  const std::size_t n = fixed.size();
  std::vector<long> unknown(n, -1);
  std::vector<vertex_descriptor> free_vertices;
  for (auto v : vertices(tm)) {
    const std::size_t i = get(vim, v);
    if (!fixed[i]) {
      unknown[i] = long(free_vertices.size());
      free_vertices.push_back(v);
    }
  }
  const std::size_t m = free_vertices.size();
  stats.free_vertices = m;
  stats.symmetric = is_symmetric_family(opt.weights);
  if (m == 0)
    return stats;

  // Row of free vertex i: w (u_i - u_j), assembled straight into compressed rows: a first pass
  // counts the off-diagonal entries of every row, the second adds them (see row_assembly.h).
  solvers::Row_assembly assembly{long(m)};
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(long(m), 2);
  auto count = [&](std::size_t i, std::size_t j) {
    if (unknown[j] >= 0)
      assembly.count(unknown[i]);
  };
  auto add = [&](std::size_t i, std::size_t j, double w) {
    const long r = unknown[i];
    assembly.add_to_diagonal(r, w);
    if (unknown[j] >= 0) {
      assembly.add(r, int(unknown[j]), -w);
    } else {
      rhs(r, 0) += w * uv[j][0];
      rhs(r, 1) += w * uv[j][1];
    }
  };

  if (stats.symmetric) {
    // Both passes visit the edges with a free end, in the same order.
    const auto for_each_free_edge = [&](auto&& visit) {
      for (auto e : edges(tm)) {
        const auto h = halfedge(e, tm);
        const std::size_t i = get(vim, source(h, tm)), j = get(vim, target(h, tm));
        if (!(fixed[i] && fixed[j]))
          visit(h, i, j);
      }
    };
    for_each_free_edge([&](auto, std::size_t i, std::size_t j) {
      if (!fixed[i])
        count(i, j);
      if (!fixed[j])
        count(j, i);
    });
    assembly.allocate();
    for_each_free_edge([&](auto h, std::size_t i, std::size_t j) {
      const double w = symmetric_weight(h, tm, vpm, opt);
      if (w < 0)
        ++stats.negative_weights;
      if (!fixed[i])
        add(i, j, w);
      if (!fixed[j])
        add(j, i, w);
    });
  } else {
    for (auto v : free_vertices)
      for (auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm))
        count(get(vim, v), get(vim, source(h, tm)));
    assembly.allocate();
    std::vector<vertex_descriptor> nbrs;
    std::vector<double> lambda;
    for (auto v : free_vertices) {
      vertex_coefficients(v, tm, vpm, opt, nbrs, lambda, stats);
      double sum = 0;
      for (double l : lambda)
        sum += l;
      if (!(std::abs(sum) > 0))
        sum = 1;
      const std::size_t i = get(vim, v);
      for (std::size_t k = 0; k < nbrs.size(); ++k)
        add(i, get(vim, nbrs[k]), lambda[k] / sum);
    }
  }

  solvers::Row_matrix A;
  assembly.finish(A);
  // Progress: the system is built at 20%, solved at 90% (the certification follows).
  if (stages)
    stages->to(0.2);
  const std::size_t threshold = stats.symmetric ? opt.iterative_threshold_symmetric
                                                : opt.iterative_threshold_nonsymmetric;
  const bool iterative = opt.solver == Linear_solver::iterative ||
                         (opt.solver == Linear_solver::automatic && m >= threshold);
  solvers::Iterative_settings settings;
  if (stages)
    settings.progress = [stages](double f) { stages->to(0.2 + 0.7 * f); };
  Eigen::MatrixXd x;
  const solvers::Solve_outcome outcome =
      compiled::solve_sparse_system(A, rhs, x, stats.symmetric, iterative, settings);
  stats.solver = outcome.solver;
  stats.iterations = std::size_t(outcome.iterations);
  if (stages)
    stages->to(0.9);
  const bool ok = outcome.ok;
  if (!ok)
    throw_input_error(Error_kind::bad_parameter, caller, ": the linear system of the ",
                      to_string(opt.weights), " weights is singular for this mesh",
                      opt.weights == Weight_type::conformal ? " and these alpha, beta" : "");
  for (std::size_t r = 0; r < m; ++r)
    uv[get(vim, free_vertices[r])] = {x(long(r), 0), x(long(r), 1)};
  return stats;
}

} // namespace parameterization
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PARAMETERIZATION_CONVEX_COMBINATION_SOLVER_H
