// Blowing bubbles (thesis, Sections 2.3–2.4): classify_vertices() with 10 automatic radii on
// armadillo.off and bunny00.off, with one and two threads, against the cost floor measured in the
// same run: a bare loop that, for each center, only visits once every face inside its largest
// ball (a breadth-first search over faces from the center's faces through edges with an end
// strictly inside the ball, the same exact inside test, nothing else). ratio = ours / floor; the
// target is ≤ 2. Each case also prints the faces visited per center and the time per center.
//
// For context, the thesis's Table 2.2 classifies a 14,616-vertex pot in 8.47 s on a 1 GHz
// Athlon (another machine, mesh and radius range: an order of magnitude, not a peer).
//
// Usage: bench_bubbles [--smoke] [--repetitions N]   (--smoke: pig.off, 4 radii)

#include "bench_harness.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/tags.h>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Tracer = decltype(SMA::internal::bubbles::make_tracer(std::declval<const Mesh&>(), CGAL::parameters::default_values(),
                                                            std::vector<bool>(), std::string()));

// The floor for one thread: flat arrays and visited stamps, as the tracer's own traversal.
class Floor
{
public:
  Floor(const Tracer& tracer)
    : tracer_(tracer), face_stamp_(tracer.mesh().faces.size(), 0),
      vertex_stamp_(tracer.mesh().coords.size(), 0), vertex_inside_(tracer.mesh().coords.size(), 0)
  {}

  // Faces of the region of the largest ball around vertex index v (start: its faces).
  std::size_t visit(const Mesh& mesh, Mesh::Vertex_index v, const std::vector<double>& radii)
  {
    const auto& m = tracer_.mesh();
    ++stamp_;
    tracer_.set_center(mesh.point(v), radii);
    queue_.clear();
    for (auto f : CGAL::faces_around_target(mesh.halfedge(v), mesh))
      if (f != Mesh::null_face()) {
        face_stamp_[std::size_t(f)] = stamp_;
        queue_.push_back(std::size_t(f));
      }
    const std::size_t largest = radii.size() - 1;
    for (std::size_t j = 0; j < queue_.size(); ++j) {
      const std::size_t f = queue_[j];
      for (std::size_t c = 3 * f; c < 3 * f + 3; ++c) {
        const std::size_t o = m.corner_opposite[c];
        if (o == SMA::internal::bubbles::no_index || face_stamp_[o / 3] == stamp_)
          continue;
        if (inside(m.corner_vertex[c], largest) || inside(m.corner_vertex[m.next_corner(c)], largest)) {
          face_stamp_[o / 3] = stamp_;
          queue_.push_back(o / 3);
        }
      }
    }
    return queue_.size();
  }

private:
  bool inside(std::size_t v, std::size_t i)
  {
    if (vertex_stamp_[v] != stamp_) {
      vertex_stamp_[v] = stamp_;
      vertex_inside_[v] = tracer_.inside_ball(v, i) ? 1 : 0;
    }
    return vertex_inside_[v] != 0;
  }

  Tracer tracer_; // for its exact inside test only
  std::uint64_t stamp_ = 0;
  std::vector<std::uint64_t> face_stamp_, vertex_stamp_;
  std::vector<char> vertex_inside_;
  std::vector<std::size_t> queue_;
};

std::size_t floor_all_centers(const Mesh& mesh, const Tracer& prototype, const std::vector<double>& radii)
{
  tbb::enumerable_thread_specific<Floor> floors(prototype);
  tbb::enumerable_thread_specific<std::size_t> visited(0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.number_of_vertices()),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      auto& floor = floors.local();
                      auto& count = visited.local();
                      for (std::size_t k = range.begin(); k != range.end(); ++k)
                        count += floor.visit(mesh, Mesh::Vertex_index(static_cast<Mesh::size_type>(k)), radii);
                    });
  return visited.combine([](std::size_t a, std::size_t b) { return a + b; });
}

template <class Tag>
SMA::Bubble_classification ours(const Mesh& mesh, const std::vector<double>& radii)
{
  return SMA::classify_vertices<Tag>(mesh, radii);
}

void run_case(const sma_bench::Table& table, const std::string& name, const Mesh& mesh, int radius_count,
              int repetitions)
{
  const auto radii = SMA::automatic_radii(mesh, radius_count);
  const Tracer prototype = SMA::internal::bubbles::make_tracer(mesh, CGAL::parameters::default_values(),
                                                               std::vector<bool>(), "bench_bubbles");
  const double centers = double(mesh.number_of_vertices());
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    const auto floor = sma_bench::best_of(repetitions, [&] { return floor_all_centers(mesh, prototype, radii); });
    const auto mine = threads == 1
                          ? sma_bench::best_of(repetitions, [&] { return ours<CGAL::Sequential_tag>(mesh, radii); })
                          : sma_bench::best_of(repetitions, [&] { return ours<CGAL::Parallel_tag>(mesh, radii); });
    const std::string label = name + " " + std::to_string(threads) + (threads == 1 ? " thread" : " threads");
    table.row(label, mesh.number_of_vertices(), mine.best_ms, floor.best_ms);
    std::printf("  %s: %.0f faces visited per center (floor: %.0f), %.3f ms per center (floor: %.3f)\n",
                label.c_str(), double(mine.result.faces_visited) / centers, double(floor.result) / centers,
                mine.best_ms / centers, floor.best_ms / centers);
    std::fflush(stdout); // the full run takes minutes: show each case as it ends
  }
}

} // namespace

int main(int argc, char** argv)
{
  const auto settings = sma_bench::parse_arguments(
      argc, argv, "classify_vertices() (10 automatic radii) against a bare BFS over the largest ball");
  sma_bench::Table table("bubbles: classify_vertices vs the floor (BFS of each center's largest ball)");
  const std::vector<std::string> names =
      settings.smoke ? std::vector<std::string>{"pig.off"} : std::vector<std::string>{"armadillo.off", "bunny00.off"};
  for (const std::string& name : names) {
    const std::string path = sma_bench::mesh_path(name);
    if (!std::ifstream(path)) {
      std::printf("  %s: not found, skipped\n", path.c_str());
      continue;
    }
    Mesh mesh;
    SMA::IO::read_surface_mesh(path, mesh);
    run_case(table, name, mesh, settings.smoke ? 4 : 10, settings.repetitions);
  }
  return 0;
}
