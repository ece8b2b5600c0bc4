// Duality (Chapter 1): costs measured in one run on generated tori (CGAL-free generator of the
// package) of 10K to 1M faces.
//  1. dual Laplacian smoothing (1.7) against Taubin's smoothing on the primal, same mesh, same
//     lambda, mu, k: the peer is our own Taubin (the filter the thesis compares with);
//  2. the linear reconstruction (1.3)-(1.4) against its cost floor, one pass over the faces that
//     computes their barycenters (face_barycenters());
//  3. the linear reconstruction against the least-squares baseline (1.5), Eigen SimplicialLDLT
//     (up to 100K faces; the factorisation is super-linear).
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

int main(int argc, char** argv)
{
  const auto settings = sma_bench::parse_arguments(
      argc, argv, "bench_duality: dual smoothing vs Taubin, linear reconstruction vs one pass and vs "
                  "least squares");
  const std::vector<int> resolutions = settings.smoke ? std::vector<int>{12}
                                                      : std::vector<int>{42, 132, 416};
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

  {
    const sma_bench::Table table("dual_laplacian_smoothing (ours) vs taubin_smoothing (peer), k = 10");
    for (const Mesh& m : meshes) {
      const auto ours = sma_bench::best_of(settings.repetitions, [&] {
        Mesh c = m;
        SMA::dual_laplacian_smoothing(c, o);
        return c.number_of_vertices();
      });
      const auto peer = sma_bench::best_of(settings.repetitions, [&] {
        Mesh c = m;
        SMA::taubin_smoothing(c, o);
        return c.number_of_vertices();
      });
      table.row("torus smoothing", m.number_of_faces(), ours.best_ms, peer.best_ms);
    }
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
        return SMA::face_barycenters(m).size();
      });
      table.row("torus reconstruction", m.number_of_faces(), ours.best_ms, floor.best_ms);
      std::printf("  %.1f ns per face; max vertex error in doubles %.3g\n",
                  1e6 * ours.best_ms / double(m.number_of_faces()),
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
      const auto peer = sma_bench::best_of((std::min)(settings.repetitions, 2), [&] {
        return SMA::least_squares_reconstruction(d, CGAL::make_property_map(b)).max_face_residual;
      });
      table.row("torus reconstruction", m.number_of_faces(), ours.best_ms, peer.best_ms);
    }
  }
  return 0;
}
