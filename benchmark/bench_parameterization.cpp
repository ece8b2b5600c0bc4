// Disk parameterization: ours (convex_combination_parameterization.h) against CGAL 5.5's
// Surface_mesh_parameterization on the same meshes and the same circular arc-length border
// (ours uses CGAL's border convention; the UVs are compared), three pairs:
//   Barycentric_mapping_parameterizer_3   vs  Weight_type::uniform
//   Mean_value_coordinates_parameterizer_3 vs Weight_type::mean_value
//   Discrete_conformal_map_parameterizer_3 vs Weight_type::harmonic
// Ours includes its entry checks and the exact bijectivity certification; CGAL's run includes
// its own border parameterization and solve. Rows: case, faces, ours_ms, cgal_ms, ratio.
// After each row, a comment line gives the largest UV difference and ours' time per face; at the
// end, a table of ours' time per face on the generated disks from 10K to 1M faces (the solver is
// chosen automatically: direct factorisation below Convex_combination_options::
// iterative_threshold_... free vertices, multigrid-preconditioned CG / BiCGSTAB above), and the
// ratio of the largest disk's time per face to the smallest's (flat would be 1).
// Those rows are measured minutes apart, under whatever load the machine had then; so the
// scaling is measured again at the end by interleaving the smallest and the largest disk
// (rounds of 5 runs at 10K faces and 1 at 1M, medians of wall-clock and CPU time over the
// rounds), which exposes both sizes to the same load.

#include "bench_harness.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/convex_combination_parameterization.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <array>
#include <cmath>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
namespace SMP = CGAL::Surface_mesh_parameterization;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Uv_map = Mesh::Property_map<Mesh::Vertex_index, K::Point_2>;

namespace {

// What a timed run returns (a struct with an initialised member: bench_harness.h's Timing keeps
// a default-constructed Result).
struct Outcome
{
  bool ok = false;
};

template <class Parameterizer>
Outcome run_cgal(Mesh& m, Mesh::Halfedge_index bhd, Uv_map uv)
{
  return {SMP::parameterize(m, Parameterizer(), bhd, uv) == SMP::OK};
}

// Ours' microseconds per face of the three families, and the solver used.
struct Per_face
{
  std::size_t faces = 0;
  std::array<double, 3> us{};
  std::array<std::string, 3> solver;
};

Per_face compare(const std::string& name, Mesh& m, const sma_bench::Settings& settings,
                 const sma_bench::Table& table)
{
  Per_face per_face;
  per_face.faces = m.number_of_faces();
  const auto bhd = SMA::topology_summary(m).boundaries.front().halfedges.front();
  Uv_map ours = m.add_property_map<Mesh::Vertex_index, K::Point_2>("v:ours").first;
  Uv_map theirs = m.add_property_map<Mesh::Vertex_index, K::Point_2>("v:cgal").first;
  const int reps = m.number_of_faces() > 500000 ? 1 : settings.repetitions;
  for (int family = 0; family < 3; ++family) {
    SMA::Convex_combination_options options;
    options.weights = family == 0   ? SMA::Weight_type::uniform
                      : family == 1 ? SMA::Weight_type::mean_value
                                    : SMA::Weight_type::harmonic;
    std::string solver;
    const auto t_ours = sma_bench::best_of(reps, [&] {
      const auto report = SMA::parameterize_disk(m, ours, options);
      solver = report.solver;
      return Outcome{report.certification.bijective};
    });
    const auto t_cgal = sma_bench::best_of(reps, [&] {
      if (family == 0)
        return run_cgal<SMP::Barycentric_mapping_parameterizer_3<Mesh>>(m, bhd, theirs);
      if (family == 1)
        return run_cgal<SMP::Mean_value_coordinates_parameterizer_3<Mesh>>(m, bhd, theirs);
      return run_cgal<SMP::Discrete_conformal_map_parameterizer_3<Mesh>>(m, bhd, theirs);
    });
    double worst = 0;
    for (auto v : m.vertices())
      worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(ours[v], theirs[v])));
    const char* peer = family == 0 ? "barycentric" : family == 1 ? "mean-value" : "conformal-map";
    table.row(name + " " + SMA::to_string(options.weights) + "/" + peer, m.number_of_faces(),
              t_ours.best_ms, t_cgal.best_ms);
    per_face.us[std::size_t(family)] = 1000 * t_ours.best_ms / double(m.number_of_faces());
    per_face.solver[std::size_t(family)] = solver;
    std::printf("#   max |uv_ours - uv_cgal| = %.2e, ours %.3f us/face (%s), certified %s, cgal %s\n",
                worst, per_face.us[std::size_t(family)], solver.c_str(),
                t_ours.result.ok ? "bijective" : "NOT bijective", t_cgal.result.ok ? "OK" : "failed");
  }
  return per_face;
}

void print_per_face(const std::vector<Per_face>& disks)
{
  std::printf("# ours' time per face on the generated disks (us/face, solver)\n");
  std::printf("# %10s %25s %25s %25s\n", "faces", "uniform", "mean-value", "harmonic");
  for (const auto& d : disks) {
    std::printf("# %10zu", d.faces);
    for (std::size_t f = 0; f < 3; ++f)
      std::printf(" %10.3f %-14s", d.us[f], d.solver[f].substr(0, 14).c_str());
    std::printf("\n");
  }
  if (disks.size() > 1) {
    std::printf("# largest / smallest disk, time per face:");
    for (std::size_t f = 0; f < 3; ++f)
      std::printf(" %.2f", disks.back().us[f] / disks.front().us[f]);
    // the largest disk is run once, right after CGAL's longest runs: the interleaved medians
    // printed last are the measure of the scaling
    std::printf(" (one run of the largest: see the interleaved medians below)\n");
  }
}

// Generated disk lifted onto the saddle z = 0.3 (x^2 - y^2): 6 n^2 faces.
Mesh saddle_disk(int n)
{
  Mesh m;
  SMA::make_disk(m, n, 1.);
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    m.point(v) = K::Point_3(p.x(), p.y(), 0.3 * (p.x() * p.x() - p.y() * p.y()));
  }
  return m;
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Ours' microseconds per face, wall-clock and CPU (std::clock: leaves out the time the process
// waits for a core), of each run of parameterize_disk.
struct Samples
{
  std::vector<double> wall, cpu;
  void run(Mesh& m, Uv_map uv, const SMA::Convex_combination_options& options)
  {
    const auto w0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    SMA::parameterize_disk(m, uv, options);
    const std::clock_t c1 = std::clock();
    const std::chrono::duration<double, std::micro> w = std::chrono::steady_clock::now() - w0;
    const double faces = double(m.number_of_faces());
    wall.push_back(w.count() / faces);
    cpu.push_back(1e6 * double(c1 - c0) / CLOCKS_PER_SEC / faces);
  }
};

// The interleaved scaling table (see the head of this file).
void print_interleaved_scaling(int small_rings, int large_rings, int rounds)
{
  Mesh small = saddle_disk(small_rings), large = saddle_disk(large_rings);
  Uv_map small_uv = small.add_property_map<Mesh::Vertex_index, K::Point_2>("v:uv").first;
  Uv_map large_uv = large.add_property_map<Mesh::Vertex_index, K::Point_2>("v:uv").first;
  std::printf("# interleaved: %d rounds of 5 runs on %zu faces and 1 on %zu faces, medians (us/face)\n",
              rounds, std::size_t(small.number_of_faces()), std::size_t(large.number_of_faces()));
  std::printf("# %-11s %19s %19s %19s\n", "weights", "small wall / cpu", "large wall / cpu",
              "large/small w / c");
  for (auto weights : {SMA::Weight_type::uniform, SMA::Weight_type::mean_value, SMA::Weight_type::harmonic}) {
    SMA::Convex_combination_options options;
    options.weights = weights;
    Samples s, l;
    for (int r = 0; r < rounds; ++r) {
      for (int k = 0; k < 5; ++k)
        s.run(small, small_uv, options);
      l.run(large, large_uv, options);
    }
    const double sw = median(s.wall), sc = median(s.cpu), lw = median(l.wall), lc = median(l.cpu);
    std::printf("# %-11s %9.3f / %7.3f %9.3f / %7.3f %9.2f / %7.2f\n", SMA::to_string(weights), sw,
                sc, lw, lc, lw / sw, lc / sc);
    std::fflush(stdout);
  }
}

} // namespace

int main(int argc, char** argv)
{
  const auto settings = sma_bench::parse_arguments(
      argc, argv, "Disk parameterization: ours vs CGAL's Surface_mesh_parameterization");
  sma_bench::Table table("bench_parameterization: ours vs CGAL 5.5 Surface_mesh_parameterization");
  for (const char* name : {"mannequin-devil.off", "lion-head.off"}) {
    if (settings.smoke && std::string(name) != "mannequin-devil.off")
      continue;
    Mesh m;
    SMA::IO::read_surface_mesh(sma_bench::mesh_path(name), m);
    compare(name, m, settings, table);
  }
  // Generated saddle disks, 10K to 1M faces.
  std::vector<int> rings =
      settings.smoke ? std::vector<int>{41} : std::vector<int>{41, 71, 129, 200, 408};
  std::vector<Per_face> disks;
  for (int n : rings) {
    Mesh m = saddle_disk(n);
    disks.push_back(compare("saddle disk n=" + std::to_string(n), m, settings, table));
  }
  print_per_face(disks);
  if (rings.size() > 1)
    print_interleaved_scaling(rings.front(), rings.back(), (std::max)(3, settings.repetitions));
  return 0;
}
