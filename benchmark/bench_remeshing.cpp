// Remeshing through the parameterization (remeshing.h, thesis Section 5.2), one chart per component
// or the charts of an atlas (rows "atlas"), against CGAL 5.5's
// Polygon_mesh_processing::isotropic_remeshing on the same meshes at about the same vertex count
// (the peer's target edge length is chosen from the area and our vertex count, then corrected
// once by the square root of the count ratio). One row per case and measure: time (ours_ms,
// peer_ms), symmetric Hausdorff distance to the input / bounding-box diagonal (x 1000, from
// PMP::approximate_symmetric_Hausdorff_distance, fixed seeds), smallest angle (degrees) and the
// share of interior vertices of valence 6 (percent), each printed as ours, peer, ratio.

#include "bench_harness.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/remeshing.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

double diagonal(const Mesh& m)
{
  const auto b = PMP::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

double hausdorff(const Mesh& a, const Mesh& b)
{
  const std::size_t samples = 4 * (a.number_of_faces() + b.number_of_faces());
  return PMP::approximate_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
      a, b, CGAL::parameters::number_of_points_on_faces(samples).random_seed(1),
      CGAL::parameters::number_of_points_on_faces(samples).random_seed(2));
}

/// isotropic_remeshing of a copy of `m` with the edge length that gives about `vertices` vertices.
Mesh isotropic(const Mesh& m, double length)
{
  Mesh copy = m;
  PMP::isotropic_remeshing(faces(copy), length, copy, CGAL::parameters::number_of_iterations(3));
  return copy;
}

/// The edge length of an equilateral mesh of `vertices` vertices (about 2 faces per vertex) on `m`.
double edge_length_for(const Mesh& m, std::size_t vertices)
{
  const double area = CGAL::to_double(PMP::area(m));
  return std::sqrt(4 * area / (std::sqrt(3.0) * 2 * double(vertices)));
}

double regular_share(const SMA::Mesh_quality& q)
{
  std::size_t interior = 0;
  for (const auto& [valence, count] : q.interior_valences)
    interior += count;
  return interior > 0 ? 100.0 * double(q.regular_interior_vertices()) / double(interior) : 0;
}

struct Case
{
  std::string name;
  Mesh mesh;
  bool adaptive;
  double parameter; // r or epsilon / diagonal
  SMA::Remeshing_charts charts = SMA::Remeshing_charts::automatic;
};

void run_case(const Case& c, const sma_bench::Settings& settings, const sma_bench::Table& table)
{
  const double diag = diagonal(c.mesh);
  SMA::Remeshing_options options;
  options.charts = c.charts;
  const auto ours = sma_bench::best_of(settings.repetitions, [&] {
    return c.adaptive ? SMA::adaptive_remesh(c.mesh, c.parameter * diag, options)
                      : SMA::regular_remesh(c.mesh, int(c.parameter), options);
  });
  const std::size_t target = ours.result.mesh.number_of_vertices();
  double length = edge_length_for(c.mesh, target);
  length *= std::sqrt(double(isotropic(c.mesh, length).number_of_vertices()) / double(target));
  const auto peer = sma_bench::best_of(settings.repetitions, [&] { return isotropic(c.mesh, length); });
  const SMA::Mesh_quality q_ours = SMA::mesh_quality(ours.result.mesh), q_peer = SMA::mesh_quality(peer.result);
  const std::string name = c.name + (ours.result.charts == SMA::Remeshing_charts::atlas ? " atlas" : "") +
                           (c.adaptive ? " adaptive" : " r=" + std::to_string(int(c.parameter)));
  table.row(name + " time", target, ours.best_ms, peer.best_ms);
  table.row(name + " vertices", target, double(target), double(peer.result.number_of_vertices()));
  table.row(name + " hausdorff*1e3", target, 1e3 * hausdorff(c.mesh, ours.result.mesh) / diag,
            1e3 * hausdorff(c.mesh, peer.result) / diag);
  table.row(name + " min angle", target, q_ours.min_angle_degrees, q_peer.min_angle_degrees);
  table.row(name + " valence-6 %", target, regular_share(q_ours), regular_share(q_peer));
}

} // namespace

int main(int argc, char** argv)
{
  const auto settings = sma_bench::parse_arguments(
      argc, argv, "bench_remeshing: regular / adaptive remeshing (ours) vs PMP::isotropic_remeshing (peer)");
  sma_bench::Table table("bench_remeshing: remeshing through the parameterization (ours) vs "
                         "PMP::isotropic_remeshing, 3 iterations (peer); rows: time, Hausdorff/diag, min angle, valence 6");
  std::vector<Case> cases;
  const auto atlas = SMA::Remeshing_charts::atlas;
  if (settings.smoke) {
    Mesh disk, torus, sphere;
    SMA::make_disk(disk, 4);
    SMA::make_torus(torus, 8);
    SMA::make_sphere(sphere, 4);
    cases.push_back({"disk", disk, false, 2});
    cases.push_back({"torus", torus, true, 0.01});
    cases.push_back({"torus", torus, false, 2, atlas});
    cases.push_back({"sphere", sphere, true, 0.01}); // closed, genus 0: an atlas
  } else {
    for (const char* name : {"mushroom.off", "lion-head.off", "eight.off", "cow.off"}) {
      Mesh m;
      SMA::IO::read_surface_mesh(sma_bench::mesh_path(name), m);
      cases.push_back({name, m, false, 4}); // cow.off, closed and of genus 0: through an atlas
      cases.push_back({name, m, true, 0.001});
      if (std::string(name) != "cow.off") { // the atlas of the segmentation, its borders shared
        cases.push_back({name, m, false, 4, atlas});
        cases.push_back({name, m, true, 0.001, atlas});
      }
    }
  }
  for (const Case& c : cases)
    run_case(c, settings, table);
  return 0;
}
