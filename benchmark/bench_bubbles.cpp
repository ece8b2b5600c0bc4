// Blowing bubbles (thesis, Sections 2.3–2.4): classify_vertices() with 10 automatic radii on
// armadillo.off and bunny00.off, with one and two threads, against the cost floor measured in the
// same run: a bare loop that, for each center, only visits once every face inside its largest
// ball (a breadth-first search over faces from the center's faces through edges with an end
// strictly inside the ball, the same exact inside test, nothing else). ratio = ours / floor; the
// target is ≤ 2. Each case also prints the faces visited per center and the time per center.
//
// Timings: the floor and ours run alternately, `--repetitions` times each, and the medians are
// reported (the machine is shared: alternating exposes both to the same load), as wall-clock
// time (the table) and as processor time of all threads (std::clock, printed below each row:
// on a loaded machine it leaves out the time spent waiting for a core).
//
// Centers: every vertex by default. `--every K` takes the vertices of index 0, K, 2K, … as
// centers, for ours and the floor alike (a deterministic subset, printed with the results):
// with R_max = half the diagonal each center's largest ball holds most of the mesh, so the whole
// classification is quadratic in the mesh size and a subset keeps a run short.
//
// For context, the thesis's Table 2.2 classifies a 14,616-vertex pot in 8.47 s on a 1 GHz
// Athlon (another machine, mesh and radius range: an order of magnitude, not a peer).
//
// Usage: bench_bubbles [--smoke] [--repetitions N] [--every K] [--mesh NAME]...
//   (--smoke: pig.off, 4 radii; --mesh: the meshes of CGAL's data set to run, instead of
//   armadillo.off and bunny00.off)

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

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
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
using Centers = std::vector<Mesh::Vertex_index>;
using SMA::internal::bubbles::Index;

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
        queue_.push_back(Index(f));
      }
    const std::size_t largest = radii.size() - 1;
    for (std::size_t j = 0; j < queue_.size(); ++j) {
      const Index f = queue_[j];
      for (Index c = 3 * f; c < 3 * f + 3; ++c) {
        const Index o = m.corner_opposite[c];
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
  bool inside(Index v, std::size_t i)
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
  std::vector<Index> queue_;
};

std::size_t floor_of_centers(const Mesh& mesh, const Tracer& prototype, const Centers& centers,
                             const std::vector<double>& radii)
{
  tbb::enumerable_thread_specific<Floor> floors(prototype);
  tbb::enumerable_thread_specific<std::size_t> visited(0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, centers.size()),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      auto& floor = floors.local();
                      auto& count = visited.local();
                      for (std::size_t k = range.begin(); k != range.end(); ++k)
                        count += floor.visit(mesh, centers[k], radii);
                    });
  return visited.combine([](std::size_t a, std::size_t b) { return a + b; });
}

SMA::Bubble_classification ours(const Mesh& mesh, const Centers& centers, const std::vector<double>& radii,
                                int threads)
{
  const auto np = CGAL::parameters::default_values();
  if (threads == 1)
    return SMA::classify_centers<CGAL::Sequential_tag>(mesh, radii, centers, {}, np);
  return SMA::classify_centers<CGAL::Parallel_tag>(mesh, radii, centers, {}, np);
}

// Wall-clock and processor time of one run (the processor time of all threads: on a loaded
// machine it does not count the time the process waits for a core).
struct Times
{
  double wall_ms, cpu_ms;
};

template <class Run>
Times measure(Run&& run)
{
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  run();
  const double cpu_ms = 1000.0 * double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return {std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(), cpu_ms};
}

double median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t h = values.size() / 2;
  return values.size() % 2 ? values[h] : 0.5 * (values[h - 1] + values[h]);
}

// The vertices of index 0, every, 2·every, …
Centers every_kth_vertex(const Mesh& mesh, std::size_t every)
{
  Centers centers;
  for (std::size_t k = 0; k < mesh.number_of_vertices(); k += every)
    centers.push_back(Mesh::Vertex_index(static_cast<Mesh::size_type>(k)));
  return centers;
}

void run_case(const sma_bench::Table& table, const std::string& name, const Mesh& mesh, int radius_count,
              std::size_t every, int repetitions)
{
  const auto radii = SMA::automatic_radii(mesh, radius_count);
  const Tracer prototype = SMA::internal::bubbles::make_tracer(mesh, CGAL::parameters::default_values(),
                                                               std::vector<bool>(), "bench_bubbles");
  const Centers centers = every_kth_vertex(mesh, every);
  const double count = double(centers.size());
  std::printf("  %s: %zu centers (every %zu-th vertex of %zu), %d radii, %d alternating repetitions, medians\n",
              name.c_str(), centers.size(), every, std::size_t(mesh.number_of_vertices()), radius_count,
              repetitions);
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    std::vector<double> floor_ms, our_ms, floor_cpu, our_cpu;
    std::size_t floor_visited = 0, our_visited = 0, our_crossed = 0;
    for (int r = 0; r < repetitions; ++r) {
      const Times f = measure([&] { floor_visited = floor_of_centers(mesh, prototype, centers, radii); });
      const Times o = measure([&] {
        const auto c = ours(mesh, centers, radii, threads);
        our_visited = c.faces_visited;
        our_crossed = c.faces_crossed;
      });
      floor_ms.push_back(f.wall_ms);
      floor_cpu.push_back(f.cpu_ms);
      our_ms.push_back(o.wall_ms);
      our_cpu.push_back(o.cpu_ms);
    }
    const double floor_median = median(floor_ms), our_median = median(our_ms);
    const std::string label = name + " " + std::to_string(threads) + (threads == 1 ? " thread" : " threads");
    table.row(label, mesh.number_of_vertices(), our_median, floor_median);
    std::printf("  %s: %.0f faces visited per center (floor: %.0f), %.0f (face, radius) pairs traced per center,"
                " %.3f ms per center (floor: %.3f)\n",
                label.c_str(), double(our_visited) / count, double(floor_visited) / count, double(our_crossed) / count,
                our_median / count, floor_median / count);
    std::printf("  %s: processor time (all threads) %.0f ms, floor %.0f ms, ratio %.3f\n", label.c_str(),
                median(our_cpu), median(floor_cpu), median(our_cpu) / median(floor_cpu));
    std::fflush(stdout); // the full run takes minutes: show each case as it ends
  }
}

// This benchmark's own options, taken out of argv before the shared ones are parsed.
struct Own_options
{
  std::size_t every = 1;
  std::vector<std::string> meshes;
};

Own_options take_own_options(int& argc, char** argv)
{
  Own_options own;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--every" && i + 1 < argc) {
      const long k = std::atol(argv[++i]);
      if (k < 1) {
        std::fprintf(stderr, "%s: --every needs a positive integer\n", argv[0]);
        std::exit(2);
      }
      own.every = std::size_t(k);
    } else if (arg == "--mesh" && i + 1 < argc) {
      own.meshes.push_back(argv[++i]);
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  return own;
}

} // namespace

int main(int argc, char** argv)
{
  const Own_options own = take_own_options(argc, argv);
  const auto settings = sma_bench::parse_arguments(
      argc, argv,
      "classify_vertices() (10 automatic radii) against a bare BFS over the largest ball\n"
      "(own options: --every K: every K-th vertex as a center; --mesh NAME, repeatable)");
  sma_bench::Table table("bubbles: classify_vertices vs the floor (BFS of each center's largest ball)");
  std::vector<std::string> names = own.meshes;
  if (names.empty())
    names = settings.smoke ? std::vector<std::string>{"pig.off"}
                           : std::vector<std::string>{"armadillo.off", "bunny00.off"};
  for (const std::string& name : names) {
    const std::string path = sma_bench::mesh_path(name);
    if (!std::ifstream(path)) {
      std::printf("  %s: not found, skipped\n", path.c_str());
      continue;
    }
    Mesh mesh;
    SMA::IO::read_surface_mesh(path, mesh);
    run_case(table, name, mesh, settings.smoke ? 4 : 10, own.every, settings.repetitions);
  }
  return 0;
}
