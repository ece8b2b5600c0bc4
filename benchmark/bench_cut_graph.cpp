// Cut graphs and the global parameterization (issue: cut graphs and global parameterization).
// 1. Cut length / bounding-box diagonal of our cut graphs on CGAL's meshes, against the lengths
//    libigl's combinatorial `cut_to_disk` gives on the same meshes (libigl is not in Debian;
//    its numbers were measured on this machine and are quoted, not rerun: column libigl_ref).
// 2. Time of the cut graph against the disk solve that follows it, time per face of the
//    whole parameterize_surface, and time of the shortening (Cut_graph_options::shorten), on
//    generated genus-3 surfaces from 10K to 1M faces.

#include "bench_harness.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

double diagonal(const Mesh& m)
{
  const auto b = CGAL::Polygon_mesh_processing::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

struct Length_case
{
  const char* mesh;
  double libigl; ///< libigl cut_to_disk length / diagonal, measured on this machine
};

struct Shortened
{
  double length;   ///< the shorter of the two shortened cut graphs
  double l2_loops; ///< L2 stretch of the map of the shortened loops cut
  double l2_reeb;  ///< of the shortened Reeb cut, stretch branches added after
};

/// The loops and Reeb cut graphs of `m` shortened, and the maps `parameterize_surface()` makes
/// with them (default options otherwise).
Shortened shortened_cuts(const Mesh& m)
{
  SMA::Global_parameterization_options options;
  options.cut.shorten = true;
  const double loops = SMA::compute_cut_graph(m, options.cut).length;
  const double l2_loops = SMA::parameterize_surface(m, options).distortion.normalized_stretch_L2;
  options.cut.method = SMA::Cut_method::reeb_meridians;
  const double reeb = SMA::compute_cut_graph(m, options.cut).length;
  const double l2_reeb = SMA::parameterize_surface(m, options).distortion.normalized_stretch_L2;
  return {(std::min)(loops, reeb), l2_loops, l2_reeb};
}

void print_cut_lengths(const sma_bench::Settings& settings)
{
  std::printf("\ncut length / bounding-box diagonal (best/ref = shortest of ours / libigl cut_to_disk);\n"
              "L2 = normalised L2 stretch of the map (default options: shape-preserving, Chart_domain::automatic);\n"
              "reeb0 = the Reeb cut without stretch branches, reeb = with them\n"
              "(Global_parameterization_options::stretch_branches); sch = every chart on its schema polygon;\n"
              "short = the shorter of the loops (4 roots) and Reeb cut graphs, each shortened\n"
              "(Cut_graph_options::shorten), L2_s_* = the map of each method with the shortened cut\n");
  std::printf("%-20s %7s %8s %8s %8s %8s %10s %8s %8s %9s %9s %9s %4s %6s %12s %11s %10s %9s\n", "mesh", "faces",
              "loops_r1", "loops_r4", "reeb0", "reeb", "libigl_ref", "best/ref", "short", "L2_loops", "L2_reeb0",
              "L2_reeb", "br", "target", "L2_loops_sch", "L2_reeb_sch", "L2_s_loops", "L2_s_reeb");
  const std::vector<Length_case> cases = {{"eight.off", 4.03}, {"knot1.off", 4.22},
                                          {"elephant.off", 2.90}, {"femur.off", 1.72},
                                          {"mech-holes-shark.off", 0}, {"cow.off", 0}};
  for (const auto& c : cases) {
    if (settings.smoke && std::string(c.mesh) != "eight.off")
      continue;
    Mesh m;
    SMA::IO::read_surface_mesh(sma_bench::mesh_path(c.mesh), m);
    SMA::Cut_graph_options one_root;
    one_root.loop_roots = 1;
    const double d = diagonal(m);
    const double r1 = SMA::compute_cut_graph(m, one_root).length / d;
    const auto loops = SMA::parameterize_surface(m);
    SMA::Global_parameterization_options reeb_options;
    reeb_options.cut.method = SMA::Cut_method::reeb_meridians;
    SMA::Global_parameterization_options plain_options = reeb_options;
    plain_options.stretch_branches = 0;
    const auto reeb0 = SMA::parameterize_surface(m, plain_options);
    const auto reeb = SMA::parameterize_surface(m, reeb_options);
    SMA::Global_parameterization_options schema_options;
    schema_options.domain = SMA::Chart_domain::schema_polygon;
    const double l2_loops_schema = SMA::parameterize_surface(m, schema_options).distortion.normalized_stretch_L2;
    reeb_options.domain = SMA::Chart_domain::schema_polygon;
    const double l2_reeb_schema = SMA::parameterize_surface(m, reeb_options).distortion.normalized_stretch_L2;
    const auto [shortest, l2_short_loops, l2_short_reeb] = shortened_cuts(m);
    const double r4 = loops.cut.length / d, rr0 = reeb0.cut.length / d, rr = reeb.cut.length / d;
    std::size_t branches = 0;
    for (const auto& component : reeb.cut.components)
      branches += component.stretch_branches;
    const double l2_loops = loops.distortion.normalized_stretch_L2, l2_reeb = reeb.distortion.normalized_stretch_L2;
    char ref[32] = "-", ratio[32] = "-";
    if (c.libigl > 0) {
      std::snprintf(ref, sizeof ref, "%.3f", c.libigl);
      std::snprintf(ratio, sizeof ratio, "%.3f", (std::min)(r4, rr0) / c.libigl);
    }
    std::printf("%-20s %7zu %8.3f %8.3f %8.3f %8.3f %10s %8s %8.3f %9.3g %9.3g %9.3g %4zu %6s %12.3g %11.3g %10.3g %9.3g\n",
                c.mesh, std::size_t(m.number_of_faces()), r1, r4, rr0, rr, ref, ratio, shortest / d, l2_loops,
                reeb0.distortion.normalized_stretch_L2, l2_reeb, branches, l2_reeb <= l2_loops ? "met" : "MISSED",
                l2_loops_schema, l2_reeb_schema, l2_short_loops, l2_short_reeb);
  }
  std::printf("target: L2_reeb <= L2_loops (the Reeb cut's map no more distorted than the loops cut's)\n");
}

/// The Reeb cut with its boundaries joined by each link method: the tree, and the patch links
/// (straight segments, Dijkstra with lambda 1 and 0.5), all with the default stretch branches.
void print_link_methods(const sma_bench::Settings& settings)
{
  std::printf("\nReeb cut, links joining the boundaries left by the meridians: cut length / diagonal, L2 of the map\n"
              "(default options), Dijkstra fallbacks of the straight links, time of compute_cut_graph (ms)\n");
  std::printf("%-20s %8s %8s %8s %8s %9s %9s %9s %9s %4s %8s %8s %8s %8s\n", "mesh", "tree", "straight", "dijk1",
              "dijk.5", "L2_tree", "L2_str", "L2_dijk1", "L2_dijk.5", "fb", "ms_tree", "ms_str", "ms_dijk1", "ms_dijk.5");
  for (const char* name : {"eight.off", "knot1.off", "elephant.off", "femur.off", "mech-holes-shark.off", "cow.off"}) {
    if (settings.smoke && std::string(name) != "eight.off")
      continue;
    Mesh m;
    SMA::IO::read_surface_mesh(sma_bench::mesh_path(name), m);
    const double d = diagonal(m);
    std::vector<SMA::Global_parameterization_options> variants(4);
    for (std::size_t i = 0; i < variants.size(); ++i) {
      auto& cut = variants[i].cut;
      cut.method = SMA::Cut_method::reeb_meridians;
      if (i == 0)
        continue;
      cut.link = SMA::Boundary_link::patch_links;
      cut.patch_links.method = i == 1 ? SMA::Link_method::straight_segment : SMA::Link_method::dijkstra;
      cut.patch_links.dijkstra_lambda = i == 3 ? 0.5 : 1;
    }
    double length[4], l2[4], ms[4];
    std::size_t fallbacks = 0;
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const auto p = SMA::parameterize_surface(m, variants[i]);
      length[i] = p.cut.length / d;
      l2[i] = p.distortion.normalized_stretch_L2;
      if (i == 1)
        for (const auto& c : p.cut.components)
          fallbacks += c.dijkstra_fallback_links;
      ms[i] = sma_bench::best_of(settings.repetitions, [&] { return SMA::compute_cut_graph(m, variants[i].cut).length; })
                  .best_ms;
    }
    std::printf("%-20s %8.3f %8.3f %8.3f %8.3f %9.3g %9.3g %9.3g %9.3g %4zu %8.1f %8.1f %8.1f %8.1f\n", name, length[0],
                length[1], length[2], length[3], l2[0], l2[1], l2[2], l2[3], fallbacks, ms[0], ms[1], ms[2], ms[3]);
  }
}

void print_scaling(const sma_bench::Settings& settings, const sma_bench::Table& table)
{
  const std::vector<int> resolutions = settings.smoke ? std::vector<int>{16} : std::vector<int>{30, 95, 300};
  std::printf("\n");
  std::vector<std::pair<std::size_t, double>> per_face;
  for (int n : resolutions) {
    Mesh m;
    SMA::make_genus_surface(m, 3, n);
    const auto cut = sma_bench::best_of(settings.repetitions, [&] { return SMA::compute_cut_graph(m).length; });
    const auto whole = sma_bench::best_of(settings.repetitions, [&] { return SMA::parameterize_surface(m).bijective; });
    // peer: what follows the cut (the disk map, packing, certification) = whole - cut
    table.row("genus-3 n=" + std::to_string(n) + " cut vs rest", m.number_of_faces(), cut.best_ms,
              whole.best_ms - cut.best_ms);
    SMA::Cut_graph_options shorten;
    shorten.shorten = true;
    const auto shortened = sma_bench::best_of(settings.repetitions, [&] { return SMA::compute_cut_graph(m, shorten); });
    // peer: the same cut graph without the shortening, so ours - peer is the shortening's time
    table.row("genus-3 n=" + std::to_string(n) + " shortened vs cut", m.number_of_faces(), shortened.best_ms,
              cut.best_ms);
    std::printf("  genus-3 n=%d: cut %.4g -> %.4g shortened, %zu branches replaced\n", n, cut.result,
                shortened.result.length, shortened.result.components.front().shortened_branches);
    per_face.push_back({m.number_of_faces(), whole.best_ms});
    if (!whole.result)
      std::printf("  (not certified bijective)\n");
  }
  std::printf("\nparameterize_surface time per face (microseconds), genus-3 surfaces\n");
  for (const auto& [faces, ms] : per_face)
    std::printf("%10zu faces %10.3f us/face\n", faces, 1000.0 * ms / double(faces));
  if (per_face.size() > 1) {
    const double first = per_face.front().second / double(per_face.front().first);
    const double last = per_face.back().second / double(per_face.back().first);
    std::printf("largest / smallest time per face: %.3f (target: within 2)\n", last / first);
  }
}

} // namespace

int main(int argc, char** argv)
{
  const auto settings = sma_bench::parse_arguments(
      argc, argv, "Cut graphs: cut length against libigl's cut_to_disk, time against the disk solve");
  sma_bench::Table table("bench_cut_graph: cut graph (ours) vs the map that follows it (peer)");
  print_scaling(settings, table);
  print_cut_lengths(settings);
  print_link_methods(settings);
  return 0;
}
