// Plumber (thesis, Section 2.8, Table 2.2) on elephant.off and cow.off: the time of each stage and
// three comparisons in the same run, one thread.
// - classification: the vertex classification at R − ε, R, R + ε of every scale (all 3n radii in
//   one traversal per vertex) against the cost floor of bench_bubbles: a breadth-first search of
//   each vertex's largest ball with the same exact inside test, nothing else;
// - plumber total against its own classification (the thesis: the classification is the
//   "predominant cost"; target: total ≤ 3 × classification);
// - peers: CGAL 5.5's mean curvature flow skeleton (Surface_mesh_skeletonization) and SDF
//   segmentation (Surface_mesh_segmentation), their time and what they produce (skeleton vertices,
//   segments), against Plumber's total time and segments.
// Radii: fractions 0.02, 0.04, …, 0.12 of the bounding-box diagonal (the tests' choice).
//
// Usage: bench_plumber [--smoke] [--repetitions N]   (--smoke: pig.off, 2 radii, one repetition)

#include "bench_harness.h"

#include <CGAL/Surface_mesh_analysis/plumber.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/mesh_segmentation.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Tracer = SMA::internal::bubbles::Sphere_tracer<Kernel, Mesh::Face_index>;
using SMA::internal::bubbles::Index;

namespace {

// The cost floor of the classification (as bench_bubbles's): per vertex, a breadth-first search
// of the faces of its largest ball, with the tracer's exact inside test.
std::size_t classification_floor(const Mesh& mesh, const std::vector<double>& radii)
{
  Tracer tracer(SMA::internal::bubbles::make_tracer(mesh, CGAL::parameters::default_values(), std::vector<bool>(),
                                                    std::string()));
  const auto& m = tracer.mesh();
  std::vector<std::uint64_t> face_stamp(m.faces.size(), 0), vertex_stamp(m.coords.size(), 0);
  std::vector<char> vertex_inside(m.coords.size(), 0);
  std::vector<Index> queue;
  std::uint64_t stamp = 0;
  std::size_t visited = 0;
  const std::size_t largest = radii.size() - 1;
  for (auto v : mesh.vertices()) {
    ++stamp;
    tracer.set_center(mesh.point(v), radii);
    auto inside = [&](Index w) {
      if (vertex_stamp[w] != stamp) {
        vertex_stamp[w] = stamp;
        vertex_inside[w] = tracer.inside_ball(w, largest) ? 1 : 0;
      }
      return vertex_inside[w] != 0;
    };
    queue.clear();
    for (auto f : CGAL::faces_around_target(mesh.halfedge(v), mesh))
      if (f != Mesh::null_face()) {
        face_stamp[std::size_t(f)] = stamp;
        queue.push_back(Index(f));
      }
    for (std::size_t j = 0; j < queue.size(); ++j)
      for (Index c = 3 * queue[j]; c < 3 * queue[j] + 3; ++c) {
        const Index o = m.corner_opposite[c];
        if (o == SMA::internal::bubbles::no_index || face_stamp[o / 3] == stamp)
          continue;
        if (inside(m.corner_vertex[c]) || inside(m.corner_vertex[m.next_corner(c)])) {
          face_stamp[o / 3] = stamp;
          queue.push_back(o / 3);
        }
      }
    visited += queue.size();
  }
  return visited;
}

struct Plumber_run
{
  SMA::Plumber_result<Kernel> result;
  SMA::internal::plumber::Timings timings;
};

Plumber_run run_plumber(const Mesh& mesh, const std::vector<double>& radii)
{
  Plumber_run run;
  run.result = SMA::internal::plumber::plumber<CGAL::Sequential_tag>(mesh, radii, SMA::Plumber_options(),
                                                                     CGAL::parameters::default_values(), &run.timings);
  return run;
}

void run_case(const sma_bench::Table& table, const std::string& name, const Mesh& mesh,
              const std::vector<double>& fractions, int repetitions)
{
  const std::vector<double> radii = SMA::diagonal_fraction_radii(mesh, fractions);
  // The fastest of the repetitions, with the stage times of that same run.
  sma_bench::Timing<Plumber_run> plumber;
  for (int k = 0; k < repetitions; ++k) {
    auto once = sma_bench::best_of(1, [&] { return run_plumber(mesh, radii); });
    if (once.best_ms < plumber.best_ms)
      plumber = std::move(once);
  }
  const double total = plumber.best_ms, classification = plumber.result.timings.classification_ms;
  const auto& stages = plumber.result.timings.stages;

  // The floor at the classification's radii (the largest: R_n + ε).
  const double epsilon = SMA::internal::plumber::resolve_epsilon(mesh, radii, SMA::Plumber_options(),
                                                                 CGAL::parameters::default_values());
  const auto all = SMA::internal::plumber::classification_radii(radii, epsilon).all;
  const auto floor = sma_bench::best_of(repetitions, [&] { return classification_floor(mesh, all); });

  std::size_t tubes = 0, caps = 0, bodies = 0;
  for (const auto& s : plumber.result.result.segments)
    (s.kind == SMA::Plumber_segment_kind::tube ? tubes : s.kind == SMA::Plumber_segment_kind::cap ? caps : bodies)++;

  table.row(name + " classify/floor", mesh.number_of_vertices(), classification, floor.best_ms);
  table.row(name + " total/classify", mesh.number_of_vertices(), total, classification);
  std::printf("  %s: stages (ms) classification %.1f, limb regions %.1f, medial loops and spheres %.1f, tube growth "
              "%.1f; %zu regions, %zu candidates, %zu tubes, %zu spheres traced; %zu tubes, %zu caps, %zu bodies\n",
              name.c_str(), classification, stages.regions_ms, stages.medial_ms, stages.growth_ms, stages.regions,
              stages.candidates, stages.tubes, stages.spheres, tubes, caps, bodies);

  // Peers: the mean curvature flow skeleton and the SDF segmentation of CGAL 5.5.
  using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<Mesh>;
  const auto skeleton = sma_bench::best_of(repetitions, [&] {
    Skeletonization::Skeleton s;
    CGAL::extract_mean_curvature_flow_skeleton(mesh, s);
    return std::make_pair(boost::num_vertices(s), boost::num_edges(s));
  });
  table.row(name + " total/MCF skeleton", mesh.number_of_vertices(), total, skeleton.best_ms);
  std::printf("  %s: MCF skeleton %zu vertices, %zu edges\n", name.c_str(), std::size_t(skeleton.result.first),
              std::size_t(skeleton.result.second));
  Mesh copy = mesh; // for the segment map the peer writes
  auto segment_map = copy.add_property_map<Mesh::Face_index, std::size_t>("f:segment", 0).first;
  const auto sdf = sma_bench::best_of(repetitions, [&] { return CGAL::segmentation_via_sdf_values(copy, segment_map); });
  table.row(name + " total/SDF segmentation", mesh.number_of_vertices(), total, sdf.best_ms);
  std::printf("  %s: SDF segmentation %zu segments; Plumber %zu segments\n", name.c_str(), std::size_t(sdf.result),
              plumber.result.result.segments.size());
}

} // namespace

int main(int argc, char** argv)
{
  const auto settings = sma_bench::parse_arguments(
      argc, argv, "Plumber: stages, classification against its floor, total against the classification, peers");
  sma_bench::Table table("plumber: classification vs floor, total vs classification, vs CGAL's MCF skeleton and SDF");
  const std::vector<std::string> names =
      settings.smoke ? std::vector<std::string>{"pig.off"} : std::vector<std::string>{"elephant.off", "cow.off"};
  const std::vector<double> fractions =
      settings.smoke ? std::vector<double>{0.04, 0.08} : std::vector<double>{0.02, 0.04, 0.06, 0.08, 0.1, 0.12};
  for (const std::string& name : names) {
    Mesh mesh;
    if (!CGAL::IO::read_polygon_mesh(sma_bench::mesh_path(name), mesh)) {
      std::printf("%s: cannot read %s, skipped\n", name.c_str(), sma_bench::mesh_path(name).c_str());
      continue;
    }
    run_case(table, name, mesh, fractions, settings.repetitions);
  }
  return 0;
}
