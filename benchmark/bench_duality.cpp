// Duality (Chapter 1): costs measured in one run on generated tori (SMA::make_torus) of about
// 10K, 100K and 1M faces.
//  1. dual Laplacian smoothing (1.7) against Taubin's smoothing on the primal, same mesh, same
//     lambda, mu, k = 10: the peer is our own Taubin (the filter the thesis compares with), built
//     on the same compressed-row kernel, so that the comparison is of the two filters, not of
//     two implementations. Three tables: the whole public call (setup included), the setup alone
//     (reading the points and building the operators; for the dual also B = N_FV M and, after
//     the filter, N_VF B), and the cost of one iteration (one lambda step and one mu step),
//     timed separately on the internal smoothers;
//  2. the linear reconstruction (1.3)-(1.4) against its cost floor, one pass over the faces that
//     computes their barycenters from the points (a plain loop, no input checks); the public
//     face_barycenters() (the same pass after check_surface_mesh()) is printed beside it;
//  3. the linear reconstruction against the least-squares baseline (1.5), the public
//     least_squares_reconstruction(): Eigen SimplicialLDLT (AMD ordering) on N_FV^T N_FV, the
//     assembly, factorisation and three solves timed, as ours is timed with its input checks
//     (up to 200K faces; the factorisation is super-linear).
// The ratio column is ours / peer. Time per face is printed for the flatness check.
//
// Usage: bench_duality [--smoke] [--repetitions N]

#include "bench_harness.h"

#include <CGAL/Surface_mesh_analysis/duality.h>
#include <CGAL/Surface_mesh_analysis/smoothing.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

// The floor of the reconstruction: one pass over the faces computing their barycenters.
std::vector<Kernel::Point_3> barycenters_one_pass(const Mesh& m)
{
  std::vector<Kernel::Point_3> b(m.number_of_faces());
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    const auto& p = m.point(m.source(h));
    const auto& q = m.point(m.target(h));
    const auto& r = m.point(m.target(m.next(h)));
    b[std::size_t(f)] = Kernel::Point_3((p.x() + q.x() + r.x()) / 3, (p.y() + q.y() + r.y()) / 3,
                                        (p.z() + q.z() + r.z()) / 3);
  }
  return b;
}

int main(int argc, char** argv)
{
  const auto settings = sma_bench::parse_arguments(
      argc, argv, "bench_duality: dual smoothing vs Taubin, linear reconstruction vs one pass and vs "
                  "least squares");
  const std::vector<int> resolutions = settings.smoke ? std::vector<int>{12}
                                                      : std::vector<int>{48, 152, 481};
  std::vector<Mesh> meshes;
  for (int n : resolutions) {
    Mesh m;
    SMA::make_torus(m, n, 1.0, 0.4);
    meshes.push_back(std::move(m));
  }
  SMA::Smoothing_options o; // thesis defaults, k = 10
  // The cost is measured; in doubles the propagation amplifies rounding errors on some meshes
  // beyond the default tolerance (see the doc page), so the check is off here.
  SMA::Reconstruction_options unchecked;
  unchecked.validate = false;
  namespace D = SMA::internal::duality;

  {
    const sma_bench::Table table("dual_laplacian_smoothing (ours) vs taubin_smoothing (peer), k = 10, "
                                 "whole call");
    for (const Mesh& m : meshes) {
      Mesh c = m, d = m; // smoothed again and again: the cost does not depend on the positions
      const auto ours = sma_bench::best_of(settings.repetitions, [&] {
        SMA::dual_laplacian_smoothing(c, o);
        return c.number_of_vertices();
      });
      const auto peer = sma_bench::best_of(settings.repetitions, [&] {
        SMA::taubin_smoothing(d, o);
        return d.number_of_vertices();
      });
      table.row("torus smoothing", m.number_of_faces(), ours.best_ms, peer.best_ms);
    }
  }
  {
    const sma_bench::Table setup("dual (ours) vs taubin (peer): setup (operators, N_FV M and N_VF B "
                                 "for the dual)");
    std::vector<double> ours_iter, peer_iter;
    for (const Mesh& m : meshes) {
      const auto vpm = get(CGAL::vertex_point, m);
      const auto vim = get(CGAL::vertex_index, m);
      const auto fim = get(CGAL::face_index, m);
      const auto ours = sma_bench::best_of(settings.repetitions, [&] {
        D::Dual_smoother s(m, vpm, fim, vim, false, true);
        return s.vertex_positions().size();
      });
      const auto peer = sma_bench::best_of(settings.repetitions, [&] {
        D::Primal_smoother s(m, vpm, vim, false, true);
        return s.points().size();
      });
      setup.row("torus smoothing setup", m.number_of_faces(), ours.best_ms, peer.best_ms);
      D::Dual_smoother ds(m, vpm, fim, vim, false, true);
      D::Primal_smoother ps(m, vpm, vim, false, true);
      const unsigned k = 10;
      ours_iter.push_back(sma_bench::best_of(settings.repetitions, [&] {
        ds.iterate(o.lambda, o.mu, k);
        return ds.barycenters().size();
      }).best_ms / k);
      peer_iter.push_back(sma_bench::best_of(settings.repetitions, [&] {
        ps.iterate(o.lambda, o.mu, k);
        return ps.points().size();
      }).best_ms / k);
    }
    const sma_bench::Table iteration("dual (ours) vs taubin (peer): one iteration (lambda and mu "
                                     "steps), best of 10-iteration runs / 10");
    for (std::size_t i = 0; i < meshes.size(); ++i)
      iteration.row("torus smoothing iteration", meshes[i].number_of_faces(), ours_iter[i], peer_iter[i]);
  }
  {
    const sma_bench::Table table("reconstruct_geometry_from_barycenters (ours) vs one pass computing "
                                 "the barycenters (floor)");
    for (const Mesh& m : meshes) {
      const auto b = SMA::face_barycenters(m);
      Mesh c = m;
      const auto ours = sma_bench::best_of(settings.repetitions, [&] {
        return SMA::reconstruct_geometry_from_barycenters(c, CGAL::make_property_map(b), unchecked).steps;
      });
      const auto floor = sma_bench::best_of(settings.repetitions, [&] {
        return barycenters_one_pass(m).size();
      });
      const auto checked_floor = sma_bench::best_of(settings.repetitions, [&] {
        return SMA::face_barycenters(m).size();
      });
      table.row("torus reconstruction", m.number_of_faces(), ours.best_ms, floor.best_ms);
      std::printf("  %.1f ns per face (floor %.1f); face_barycenters() with its checks %.3f ms; "
                  "max vertex error in doubles %.3g\n",
                  1e6 * ours.best_ms / double(m.number_of_faces()),
                  1e6 * floor.best_ms / double(m.number_of_faces()), checked_floor.best_ms,
                  SMA::mesh_deviation(m, c).max_vertex_distance);
    }
  }
  {
    const sma_bench::Table table("reconstruct_geometry_from_barycenters (ours) vs "
                                 "least_squares_reconstruction (1.5, peer)");
    for (const Mesh& m : meshes) {
      if (m.number_of_faces() > 200000)
        continue;
      const auto b = SMA::face_barycenters(m);
      Mesh c = m, d = m;
      const auto ours = sma_bench::best_of(settings.repetitions, [&] {
        return SMA::reconstruct_geometry_from_barycenters(c, CGAL::make_property_map(b), unchecked).steps;
      });
      const auto peer = sma_bench::best_of((std::min)(settings.repetitions, 3), [&] {
        return SMA::least_squares_reconstruction(d, CGAL::make_property_map(b)).max_face_residual;
      });
      table.row("torus reconstruction", m.number_of_faces(), ours.best_ms, peer.best_ms);
      std::printf("  least squares is %.0f times slower\n", peer.best_ms / ours.best_ms);
    }
  }
  return 0;
}
