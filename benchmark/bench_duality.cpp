// Duality (Chapter 1): costs measured in one run on generated tori (SMA::make_torus) of about
// 10K, 100K and 1M faces, with one edge flipped (its two new end points have valence 7, so that
// the thesis's start (1.4) applies) and coordinates rounded to multiples of 3 (integers below
// 2^22), so that the barycenters and every step of (1.3) are exact in doubles: the reconstruction
// passes its default validation and the benchmark times the default call.
// Ours and the peer are timed alternately, run by run (best of N each), so that a change of the
// machine's load affects both.
//  1. dual Laplacian smoothing (1.7) against Taubin's smoothing on the primal, same mesh, same
//     lambda, mu, k = 10: the peer is our own Taubin (the filter the thesis compares with), built
//     on the same kernel (Stochastic_operator: compressed rows, contiguous x, y, z per point, the
//     same in-cache sweep), so that the comparison is of the two filters, not of two
//     implementations. Three tables: the whole public call (setup included), the setup alone
//     (reading the points and building the operators; for the dual also B = N_FV M and, after
//     the filter, N_VF B), and the cost of one iteration (one lambda step and one mu step),
//     timed separately on the internal smoothers;
//  2. the linear reconstruction (1.3)-(1.4) against its cost floor, one pass over the faces of
//     the same Surface_mesh that reads each face's three vertices (halfedge, next, target) and
//     their points and writes one point (the barycenter) per face into a vector; rows: the core
//     (reading the mesh into flat arrays, propagation, writing the points; no entry check) with
//     and without the validation (the residual check of every face reached with three known
//     vertices, against the relative tolerance), the public call (entry checks: triangles,
//     manifold) with and without validation, and reconstruct_from_dual (which also builds the
//     connectivity of the primal with Euler::add_face and checks (1.1) on the even dual faces)
//     with and without validation;
//  3. the linear reconstruction (public call, default options) against the least-squares
//     baseline (1.5), the public least_squares_reconstruction(): Eigen SimplicialLDLT (AMD
//     ordering) on N_FV^T N_FV, the assembly, factorisation and three solves timed (up to 200K
//     faces; the factorisation is super-linear).
// The ratio column is ours / peer. Time per face is printed for the flatness check.
//
// Usage: bench_duality [--smoke] [--repetitions N]

#include "bench_harness.h"

#include <CGAL/Surface_mesh_analysis/duality.h>
#include <CGAL/Surface_mesh_analysis/smoothing.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace D = SMA::internal::duality;

// The floor of the reconstruction: one pass over the faces reading their three vertices and
// writing their barycenters.
std::vector<Kernel::Point_3> barycenters_one_pass(const Mesh& m)
{
  std::vector<Kernel::Point_3> b(m.number_of_faces());
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    const auto& p = m.point(m.target(h));
    const auto& q = m.point(m.target(m.next(h)));
    const auto& r = m.point(m.target(m.next(m.next(h))));
    b[std::size_t(f)] = Kernel::Point_3((p.x() + q.x() + r.x()) / 3, (p.y() + q.y() + r.y()) / 3,
                                        (p.z() + q.z() + r.z()) / 3);
  }
  return b;
}

// A torus of the given resolution whose doubles are exact for the reconstruction (see the top).
Mesh benchmark_torus(int resolution)
{
  Mesh m;
  SMA::make_torus(m, resolution, 1.0, 0.4);
  CGAL::Euler::flip_edge(m.halfedge(*m.edges().begin()), m);
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    auto grid = [](double x) { return 3 * std::round(x * (1 << 20)); };
    m.point(v) = Kernel::Point_3(grid(p.x()), grid(p.y()), grid(p.z()));
  }
  return m;
}

// Best wall-clock time of `ours` and of `peer`, run alternately `repetitions` times each.
template <class Ours, class Peer>
std::pair<double, double> best_of_alternating(int repetitions, Ours&& ours, Peer&& peer)
{
  double best[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  auto time = [](auto&& run) {
    const auto start = std::chrono::steady_clock::now();
    volatile auto kept = run(); // kept, so that the work cannot be dropped
    (void)kept;
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  for (int k = 0; k < repetitions; ++k) {
    best[0] = (std::min)(best[0], time(ours));
    best[1] = (std::min)(best[1], time(peer));
  }
  return {best[0], best[1]};
}

int main(int argc, char** argv)
{
  const auto settings = sma_bench::parse_arguments(
      argc, argv, "bench_duality: dual smoothing vs Taubin, linear reconstruction vs one pass and vs "
                  "least squares");
  const int reps = settings.repetitions;
  const std::vector<int> resolutions = settings.smoke ? std::vector<int>{12}
                                                      : std::vector<int>{48, 152, 481};
  std::vector<Mesh> meshes;
  for (int n : resolutions)
    meshes.push_back(benchmark_torus(n));
  SMA::Smoothing_options o; // thesis defaults, k = 10

  {
    const sma_bench::Table table("dual_laplacian_smoothing (ours) vs taubin_smoothing (peer), k = 10, "
                                 "whole call");
    for (const Mesh& m : meshes) {
      Mesh c = m, d = m; // smoothed again and again: the cost does not depend on the positions
      const auto t = best_of_alternating(
          reps, [&] { SMA::dual_laplacian_smoothing(c, o); return c.number_of_vertices(); },
          [&] { SMA::taubin_smoothing(d, o); return d.number_of_vertices(); });
      table.row("torus smoothing", m.number_of_faces(), t.first, t.second);
    }
  }
  {
    const sma_bench::Table setup("dual (ours) vs taubin (peer): setup (operators, N_FV M and N_VF B "
                                 "for the dual)");
    std::vector<std::pair<double, double>> iteration_ms;
    for (const Mesh& m : meshes) {
      const auto vpm = get(CGAL::vertex_point, m);
      const auto vim = get(CGAL::vertex_index, m);
      const auto fim = get(CGAL::face_index, m);
      const auto t = best_of_alternating(
          reps,
          [&] {
            D::Dual_smoother s(m, vpm, fim, vim, false, true);
            return s.vertex_positions().size();
          },
          [&] {
            D::Primal_smoother s(m, vpm, vim, false, true);
            return s.points().size();
          });
      setup.row("torus smoothing setup", m.number_of_faces(), t.first, t.second);
      D::Dual_smoother ds(m, vpm, fim, vim, false, true);
      D::Primal_smoother ps(m, vpm, vim, false, true);
      const unsigned k = 10;
      const auto it = best_of_alternating(
          reps, [&] { ds.iterate(o.lambda, o.mu, k); return ds.barycenters().size(); },
          [&] { ps.iterate(o.lambda, o.mu, k); return ps.points().size(); });
      iteration_ms.push_back({it.first / k, it.second / k});
    }
    const sma_bench::Table iteration("dual (ours) vs taubin (peer): one iteration (lambda and mu "
                                     "steps), best of 10-iteration runs / 10");
    for (std::size_t i = 0; i < meshes.size(); ++i)
      iteration.row("torus smoothing iteration", meshes[i].number_of_faces(), iteration_ms[i].first,
                    iteration_ms[i].second);
  }
  SMA::Reconstruction_options unvalidated;
  unvalidated.validate = false;
  {
    const sma_bench::Table table("linear reconstruction (ours) vs one pass over the faces reading "
                                 "their vertices, writing their barycenters (floor)");
    for (const Mesh& m : meshes) {
      const auto b = SMA::face_barycenters(m);
      const auto bmap = CGAL::make_property_map(b);
      Mesh c = m;
      const auto vim = get(CGAL::vertex_index, c);
      const auto fim = get(CGAL::face_index, c);
      const auto vpm = get(CGAL::vertex_point, c);
      auto barycenter = [&](auto f) { return get(bmap, f); };
      auto set_point = [&](auto v, const Kernel::Vector_3& x) { put(vpm, v, CGAL::ORIGIN + x); };
      auto floor = [&] { return barycenters_one_pass(m).size(); };
      auto core = [&](const SMA::Reconstruction_options& opt) {
        return [&, opt] {
          return D::run_linear_reconstruction<Kernel>(c, barycenter, fim, vim, set_point, opt, "bench")
              .steps;
        };
      };
      auto call = [&](const SMA::Reconstruction_options& opt) {
        return [&, opt] { return SMA::reconstruct_geometry_from_barycenters(c, bmap, opt).steps; };
      };
      const std::size_t nf = m.number_of_faces();
      auto row = [&](const char* name, const std::pair<double, double>& t) {
        table.row(name, nf, t.first, t.second);
        std::printf("  %.1f ns per face (floor %.1f)\n", 1e6 * t.first / double(nf),
                    1e6 * t.second / double(nf));
      };
      row("core, no validation", best_of_alternating(reps, core(unvalidated), floor));
      row("core, validated (default)", best_of_alternating(reps, core(SMA::Reconstruction_options()), floor));
      row("call, no validation", best_of_alternating(reps, call(unvalidated), floor));
      row("call, validated (default)", best_of_alternating(reps, call(SMA::Reconstruction_options()), floor));
      const auto checks = best_of_alternating(reps, [&] {
        D::check_connectivity(c, CGAL::parameters::default_values(), "bench");
        return 0;
      }, floor);
      std::printf("  entry checks alone (check_triangle_mesh, check_manifold) %.3f ms; max vertex "
                  "error %.3g\n", checks.first, SMA::mesh_deviation(m, c).max_vertex_distance);
      Mesh dual, primal;
      SMA::dual_mesh(m, dual);
      auto from_dual = [&](const SMA::Reconstruction_options& opt) {
        return [&, opt] { return SMA::reconstruct_from_dual(dual, primal, opt).report.steps; };
      };
      const int few = (std::min)(reps, 3);
      row("from dual, no validation", best_of_alternating(few, from_dual(unvalidated), floor));
      row("from dual, validated", best_of_alternating(few, from_dual(SMA::Reconstruction_options()), floor));
    }
  }
  {
    const sma_bench::Table table("reconstruct_geometry_from_barycenters, default options (ours) vs "
                                 "least_squares_reconstruction (1.5, peer)");
    for (const Mesh& m : meshes) {
      if (m.number_of_faces() > 200000)
        continue;
      const auto b = SMA::face_barycenters(m);
      Mesh c = m, d = m;
      const auto t = best_of_alternating(
          (std::min)(reps, 3),
          [&] { return SMA::reconstruct_geometry_from_barycenters(c, CGAL::make_property_map(b)).steps; },
          [&] { return SMA::least_squares_reconstruction(d, CGAL::make_property_map(b)).max_face_residual; });
      table.row("torus reconstruction", m.number_of_faces(), t.first, t.second);
      std::printf("  least squares is %.0f times slower\n", t.second / t.first);
    }
  }
  return 0;
}
