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
//     same sweeps of several steps over the points), so that the comparison is of the two
//     filters, not of two implementations. Tables: the whole public call (setup included), the
//     setup alone (reading the points and building the operators; for the dual also B = N_FV M
//     and, after the filter, N_VF B), and the cost of one iteration (one lambda step and one mu
//     step) of the filter alone, with the fused sweeps (the default) and with plain steps, the
//     four runs interleaved, median over the repetitions of 10-iteration runs / 10;
//  2. the linear reconstruction (1.3)-(1.4) against its cost floor: one pass over the faces of
//     the same Surface_mesh with the reconstruction's input and output and nothing else, that
//     reads each face's barycenter (its dual data) and its three corners (halfedge, next,
//     target) and writes the points of its three vertices into the mesh, with no arithmetic
//     linking one face to the next (the one pass of the former floor, which reads the three
//     points of each face and writes its barycenter, is printed beside it); rows: the core (the
//     propagation over the mesh, writing the points; no entry check) with and without the
//     validation (the residual check of every face reached with three known vertices, against
//     the relative tolerance), the public call (entry checks: triangles, manifold) with and
//     without validation, the call of a Linear_reconstruction_plan made once before (and, as
//     information, the making of a plan), all interleaved with the floor, medians (each sample a batch of
//     consecutive runs of at least 200K faces in all, so that the 10K-face runs are not timed one
//     by one with cold caches); then reconstruct_from_dual
//     (which also builds the connectivity of the primal with Euler::add_face and checks (1.1) on
//     the even dual faces) with and without validation; times are the thread's CPU time (the
//     machine is shared: time taken by other processes is not counted);
//  3. the linear reconstruction (public call, default options) against the least-squares
//     baseline (1.5), the public least_squares_reconstruction(): Eigen SimplicialLDLT (AMD
//     ordering) on N_FV^T N_FV, the assembly, factorisation and three solves timed (up to 200K
//     faces; the factorisation is super-linear), interleaved, medians of 5 runs (thread CPU
//     time; Eigen's factorisation is single-threaded).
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

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace D = SMA::internal::duality;

// The former floor of the reconstruction: one pass over the faces reading their three vertices
// and writing their barycenters (the inverse task; printed for comparison).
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

// The floor of the reconstruction (see the top): each face's barycenter read once, its three
// corners found, their points written.
void barycenter_to_corners_one_pass(Mesh& m, const std::vector<Kernel::Point_3>& b)
{
  for (auto f : m.faces()) {
    const Kernel::Point_3& p = b[std::size_t(f)];
    const auto h = m.halfedge(f), h1 = m.next(h);
    m.point(m.target(h)) = p;
    m.point(m.target(h1)) = p;
    m.point(m.target(m.next(h1))) = p;
  }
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

// The CPU time of the calling thread (user and system), as a chrono clock: on a loaded machine
// the time other processes take from us is not counted (their pollution of the caches is).
struct Thread_cpu_clock
{
  using duration = std::chrono::nanoseconds;
  using rep = duration::rep;
  using period = duration::period;
  using time_point = std::chrono::time_point<Thread_cpu_clock>;
  static constexpr bool is_steady = true;
  static time_point now()
  {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return time_point(duration(rep(t.tv_sec) * 1000000000 + rep(t.tv_nsec)));
  }
};

// Median times of `runs` on `Clock` (default: wall clock), run in turn (one sample of each per
// repetition), so that a change of the machine's load affects them all. A sample is `batch`
// consecutive runs (the time printed is per run): runs of a few tens of microseconds, timed one
// by one right after another run has taken over the caches, measure mostly the clock and the
// refill of the caches, for ours and the floor alike.
template <class Clock = std::chrono::steady_clock, class... Runs>
std::vector<double> medians_of_interleaved(int repetitions, int batch, Runs&&... runs)
{
  std::vector<std::vector<double>> times(sizeof...(Runs));
  for (int k = 0; k < repetitions; ++k) {
    std::size_t i = 0;
    auto time = [&](auto&& run) {
      const auto start = Clock::now();
      for (int r = 0; r < batch; ++r)
        run();
      times[i++].push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count() / batch);
    };
    (time(runs), ...);
  }
  std::vector<double> medians;
  for (auto& t : times) {
    std::sort(t.begin(), t.end());
    medians.push_back(t[t.size() / 2]);
  }
  return medians;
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
                                 "whole call, median");
    for (const Mesh& m : meshes) {
      Mesh c = m, d = m; // smoothed again and again: the cost does not depend on the positions
      const auto t = medians_of_interleaved(reps, 1, [&] { SMA::dual_laplacian_smoothing(c, o); },
                                            [&] { SMA::taubin_smoothing(d, o); });
      table.row("torus smoothing", m.number_of_faces(), t[0], t[1]);
    }
  }
  {
    const sma_bench::Table setup("dual (ours) vs taubin (peer): setup (operators, N_FV M and N_VF B "
                                 "for the dual), median");
    std::vector<std::pair<double, double>> iteration_ms, plain_ms;
    std::vector<std::pair<std::size_t, std::size_t>> plans; // steps per sweep
    for (const Mesh& m : meshes) {
      const auto vpm = get(CGAL::vertex_point, m);
      const auto vim = get(CGAL::vertex_index, m);
      const auto fim = get(CGAL::face_index, m);
      std::size_t kept = 0; // so that the work cannot be dropped
      const auto t = medians_of_interleaved(
          reps, 1, [&] { kept += D::Dual_smoother(m, vpm, fim, vim, false, true).vertex_positions().size(); },
          [&] { kept += D::Primal_smoother(m, vpm, vim, false, true).points().size(); });
      setup.row("torus smoothing setup", m.number_of_faces(), t[0], t[1]);
      if (kept == 0)
        std::printf("  (no points)\n");
      // the filters alone, on the operators the smoothers build: fused sweeps (as planned by
      // default) and plain steps (fusion disabled), on copies of the same points
      const D::Dual_smoother ds(m, vpm, fim, vim, false, true);
      std::vector<char> border;
      const D::Stochastic_operator dual_fused = ds.face_operator();
      const D::Stochastic_operator taubin_fused = D::vertex_operator(m, vim, true, border);
      D::Stochastic_operator dual_plain = dual_fused, taubin_plain = taubin_fused;
      for (D::Stochastic_operator* W : {&dual_plain, &taubin_plain}) {
        W->fusion_threshold_rows = std::numeric_limits<std::size_t>::max();
        W->prepare();
      }
      D::Point_array b = ds.barycenters(), p = D::vertex_points(m, vpm, vim), tmp;
      const unsigned k = 10;
      auto filter = [&](const D::Stochastic_operator& W, D::Point_array& x) {
        return [&] { W.filter(o.lambda, o.mu, k, x, tmp); };
      };
      const auto ms = medians_of_interleaved(reps, 1, filter(dual_fused, b), filter(taubin_fused, p),
                                             filter(dual_plain, b), filter(taubin_plain, p));
      iteration_ms.push_back({ms[0] / k, ms[1] / k});
      plain_ms.push_back({ms[2] / k, ms[3] / k});
      plans.push_back({dual_fused.fused_steps, taubin_fused.fused_steps});
    }
    const sma_bench::Table iteration("dual (ours) vs taubin (peer): one iteration (lambda and mu "
                                     "steps), fused sweeps (default), median of 10-iteration runs / 10");
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      iteration.row("torus smoothing iteration", meshes[i].number_of_faces(), iteration_ms[i].first,
                    iteration_ms[i].second);
      std::printf("  steps per sweep: dual %zu, taubin %zu (0: plain steps)\n", plans[i].first,
                  plans[i].second);
    }
    const sma_bench::Table plain("dual (ours) vs taubin (peer): one iteration, plain steps (no "
                                 "fusion), same runs");
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      plain.row("torus smoothing iteration, plain", meshes[i].number_of_faces(), plain_ms[i].first,
                plain_ms[i].second);
      std::printf("  fused / plain: dual %.3f, taubin %.3f\n", iteration_ms[i].first / plain_ms[i].first,
                  iteration_ms[i].second / plain_ms[i].second);
    }
  }
  SMA::Reconstruction_options unvalidated;
  unvalidated.validate = false;
  {
    const sma_bench::Table table("linear reconstruction (ours) vs one pass over the faces reading "
                                 "their barycenters, writing their vertices (floor), median thread "
                                 "CPU time");
    for (const Mesh& m : meshes) {
      const auto b = SMA::face_barycenters(m);
      const auto bmap = CGAL::make_property_map(b);
      Mesh c = m, floor_mesh = m;
      const auto vim = get(CGAL::vertex_index, c);
      const auto fim = get(CGAL::face_index, c);
      const auto vpm = get(CGAL::vertex_point, c);
      auto barycenter = [&](auto f) { return get(bmap, f); };
      auto set_point = [&](auto v, const Kernel::Vector_3& x) { put(vpm, v, CGAL::ORIGIN + x); };
      std::size_t kept = 0; // so that the work cannot be dropped
      auto core = [&](const SMA::Reconstruction_options& opt) {
        return [&, opt] {
          kept += D::run_linear_reconstruction<Kernel>(c, barycenter, fim, vim, set_point, opt, "bench").steps;
        };
      };
      auto call = [&](const SMA::Reconstruction_options& opt) {
        return [&, opt] { kept += SMA::reconstruct_geometry_from_barycenters(c, bmap, opt).steps; };
      };
      const std::size_t nf = m.number_of_faces();
      const int batch = int((std::max)(std::size_t(1), std::size_t(200000) / nf)); // samples of >= 200K faces
      Mesh planned = m;
      const SMA::Linear_reconstruction_plan<Mesh> plan(planned);
      const auto t = medians_of_interleaved<Thread_cpu_clock>(
          reps, batch, core(unvalidated), core(SMA::Reconstruction_options()), call(unvalidated),
          call(SMA::Reconstruction_options()), [&] { barycenter_to_corners_one_pass(floor_mesh, b); },
          [&] { kept += barycenters_one_pass(m).size(); },
          [&] { D::check_connectivity(c, CGAL::parameters::default_values(), "bench"); },
          [&] { kept += plan(bmap).steps; }, [&] { kept += SMA::Linear_reconstruction_plan<Mesh>(planned).is_planned(); });
      const double floor_ms = t[4];
      auto row = [&](const char* name, double ms) {
        table.row(name, nf, ms, floor_ms);
        std::printf("  %.1f ns per face (floor %.1f)\n", 1e6 * ms / double(nf), 1e6 * floor_ms / double(nf));
      };
      row("core, no validation", t[0]);
      row("core, validated (default)", t[1]);
      row("call, no validation", t[2]);
      row("call, validated (default)", t[3]);
      row("planned call, validated", t[7]);
      std::printf("  making the plan (entry checks, connectivity, steps): %.1f ns per face%s\n",
                  1e6 * t[8] / double(nf), plan.is_planned() ? "" : " (not planned!)");
      std::printf("  former floor (points read, barycenters written) %.1f ns per face; entry checks "
                  "alone (triangles and manifold in one walk) %.3f ms; max vertex error %.3g%s\n",
                  1e6 * t[5] / double(nf), t[6], SMA::mesh_deviation(m, c).max_vertex_distance,
                  kept == 0 ? " (nothing done)" : "");
      Mesh dual, primal;
      SMA::dual_mesh(m, dual);
      auto from_dual = [&](const SMA::Reconstruction_options& opt) {
        return [&, opt] { kept += SMA::reconstruct_from_dual(dual, primal, opt).report.steps; };
      };
      const auto d = medians_of_interleaved<Thread_cpu_clock>((std::min)(reps, 3), 1, from_dual(unvalidated),
                                            from_dual(SMA::Reconstruction_options()),
                                            [&] { barycenter_to_corners_one_pass(floor_mesh, b); });
      table.row("from dual, no validation", nf, d[0], d[2]);
      table.row("from dual, validated", nf, d[1], d[2]);
    }
  }
  {
    const sma_bench::Table table("reconstruct_geometry_from_barycenters, default options (ours) vs "
                                 "least_squares_reconstruction (1.5, peer), median thread CPU "
                                 "time of 5");
    for (const Mesh& m : meshes) {
      if (m.number_of_faces() > 200000)
        continue;
      const auto b = SMA::face_barycenters(m);
      Mesh c = m, d = m;
      double kept = 0;
      const auto t = medians_of_interleaved<Thread_cpu_clock>(
          settings.smoke ? 1 : 5, 1,
          [&] { kept += double(SMA::reconstruct_geometry_from_barycenters(c, CGAL::make_property_map(b)).steps); },
          [&] { kept += SMA::least_squares_reconstruction(d, CGAL::make_property_map(b)).max_face_residual; });
      table.row("torus reconstruction", m.number_of_faces(), t[0], t[1]);
      std::printf("  least squares is %.0f times slower%s\n", t[1] / t[0], kept < 0 ? " (?)" : "");
    }
  }
  return 0;
}
