// Smoothing quality on noisy data (item 7 of the duality issue), all rows measured in one run.
//
// Inputs: a generated sphere (make_sphere, radius 1) and torus (make_torus, R = 1, r = 0.4),
// whose clean surfaces are known analytically, and CGAL's cow.off, whose clean surface is the
// original mesh. Each gets Gaussian noise along its clean vertex normals, standard deviation
// 0.3 × the mean edge length (std::mt19937, fixed seed 2026). The same noisy mesh is smoothed by
//   ours:  dual_laplacian_smoothing, taubin_smoothing, laplacian_smoothing (thesis defaults
//          lambda = 0.6, mu = -0.5640, k = 10, uniform weights);
//   peers: OpenMesh's JacobiLaplaceSmootherT (uniform weights, Tangential_and_Normal, C0,
//          10 iterations; its step is 1/2) and CGAL's Polygon_mesh_processing::smooth_shape
//          (implicit mean-curvature flow with cotangent weights and volume rescaling; one step of
//          time 1.5 h^2, h the mean edge length: the diffusion time of 10 uniform Laplacian steps of
//          lambda = 0.6, since the uniform umbrella operator is about h^2/4 times the
//          Laplace-Beltrami operator on a regular mesh).
// Measured for each: mean and max over the vertices of the distance to the clean surface
// (analytic for the sphere and the torus; for the cow the distance to the clean mesh, CGAL's AABB
// tree), the mean angle in degrees between each face's normal and that face's normal on the clean
// mesh, the volume change relative to the clean volume, and the time of the smoothing call alone
// (median of N, all the methods run in turn repetition by repetition; for OpenMesh without the
// conversion of the mesh). Then rows case, size, ours, peer,
// ratio (ours / peer) of the mean distance and of the time, dual (ours) against each peer.
//
// Usage: bench_smoothing_quality [--smoke] [--repetitions N]

#include "bench_harness.h"

#include <CGAL/Surface_mesh_analysis/smoothing.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/smooth_shape.h>
#include <CGAL/Surface_mesh.h>

#ifdef SMA_HAVE_OPENMESH
// GCC 12 reports a false -Wmaybe-uninitialized inside OpenMesh's property vectors once they are
// inlined here; it is OpenMesh's code, not ours.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Smoother/JacobiLaplaceSmootherT.hh>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

double mean_edge_length(const Mesh& m)
{
  double sum = 0;
  for (auto e : m.edges())
    sum += std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e)))));
  return sum / double(m.number_of_edges());
}

Mesh add_normal_noise(const Mesh& clean, double sigma)
{
  Mesh noisy = clean;
  std::mt19937 random(2026);
  std::normal_distribution<double> noise(0, sigma);
  for (auto v : clean.vertices())
    noisy.point(v) = clean.point(v) + PMP::compute_vertex_normal(v, clean) * noise(random);
  return noisy;
}

struct Quality
{
  double mean_distance = 0, max_distance = 0, normal_degrees = 0, volume_change = 0, ms = 0;
};

// Compares `m` with the clean surface: `distance(p)` is the distance of p to it.
Quality measure(const Mesh& m, const Mesh& clean, const std::function<double(const Point&)>& distance)
{
  Quality q;
  for (auto v : m.vertices()) {
    const double d = distance(m.point(v));
    q.mean_distance += d;
    q.max_distance = (std::max)(q.max_distance, d);
  }
  q.mean_distance /= double(m.number_of_vertices());
  for (auto f : m.faces()) {
    const Vector a = PMP::compute_face_normal(f, m), b = PMP::compute_face_normal(f, clean);
    q.normal_degrees += std::acos((std::max)(-1.0, (std::min)(1.0, a * b))) * 180 / CGAL_PI;
  }
  q.normal_degrees /= double(m.number_of_faces());
  const double v0 = PMP::volume(clean);
  q.volume_change = (PMP::volume(m) - v0) / v0;
  return q;
}

#ifdef SMA_HAVE_OPENMESH
// double-precision points, as ours and CGAL's
struct OTraits : public OpenMesh::DefaultTraits
{
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using OMesh = OpenMesh::TriMesh_ArrayKernelT<OTraits>;

// Same vertices and faces, in the same order (Surface_mesh indices 0..n-1, no garbage).
OMesh to_openmesh(const Mesh& m)
{
  OMesh om;
  std::vector<OMesh::VertexHandle> vh;
  for (auto v : m.vertices()) {
    const Point& p = m.point(v);
    vh.push_back(om.add_vertex(OMesh::Point(p.x(), p.y(), p.z())));
  }
  for (auto f : m.faces()) {
    std::vector<OMesh::VertexHandle> face;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      face.push_back(vh[std::size_t(v)]);
    om.add_face(face);
  }
  return om;
}

void from_openmesh(const OMesh& om, Mesh& m)
{
  for (auto v : m.vertices()) {
    const auto& p = om.point(OMesh::VertexHandle(int(std::size_t(v))));
    m.point(v) = Point(p[0], p[1], p[2]);
  }
}
#endif

struct Row
{
  std::string method;
  Quality quality;
};

void print_quality(const std::string& name, std::size_t faces, double sigma, const Quality& noisy,
                   const std::vector<Row>& rows)
{
  std::printf("\n%s, %zu faces, noise sigma %.3g (0.3 x mean edge length)\n", name.c_str(), faces, sigma);
  std::printf("%-30s %12s %12s %12s %12s %10s\n", "method", "mean_dist", "max_dist", "normal_deg",
              "volume_chg", "time_ms");
  std::printf("%-30s %12.4g %12.4g %12.3f %+11.3f%% %10s\n", "noisy input", noisy.mean_distance,
              noisy.max_distance, noisy.normal_degrees, 100 * noisy.volume_change, "-");
  for (const Row& r : rows)
    std::printf("%-30s %12.4g %12.4g %12.3f %+11.3f%% %10.3f\n", r.method.c_str(), r.quality.mean_distance,
                r.quality.max_distance, r.quality.normal_degrees, 100 * r.quality.volume_change, r.quality.ms);
  std::fflush(stdout);
}

void run_case(const std::string& name, const Mesh& clean, const std::function<double(const Point&)>& distance,
              const sma_bench::Settings& settings, std::vector<std::pair<std::string, std::vector<Row>>>& all)
{
  const double h = mean_edge_length(clean);
  const double sigma = 0.3 * h;
  const Mesh noisy = add_normal_noise(clean, sigma);
  const SMA::Smoothing_options o; // thesis defaults: lambda 0.6, mu -0.5640, k 10
  auto milliseconds = [](const std::function<void()>& run) {
    const auto start = std::chrono::steady_clock::now();
    run();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  // each method smooths a fresh copy of the noisy mesh into its argument and returns the time
  // of the smoothing alone (not of the copy, nor of OpenMesh's conversions)
  std::vector<std::pair<std::string, std::function<double(Mesh&)>>> methods;
  auto ours = [&](const std::string& method, const std::function<void(Mesh&)>& smooth) {
    methods.emplace_back(method, [&, smooth](Mesh& out) {
      out = noisy;
      return milliseconds([&] { smooth(out); });
    });
  };
  ours("dual_laplacian (ours)", [&](Mesh& m) { SMA::dual_laplacian_smoothing(m, o); });
  ours("taubin (ours)", [&](Mesh& m) { SMA::taubin_smoothing(m, o); });
  ours("laplacian (ours)", [&](Mesh& m) { SMA::laplacian_smoothing(m, o); });
#ifdef SMA_HAVE_OPENMESH
  methods.emplace_back("OpenMesh JacobiLaplace (peer)", [&](Mesh& out) {
    OMesh om = to_openmesh(noisy);
    const double ms = milliseconds([&] {
      om.request_vertex_normals();
      om.request_face_normals();
      om.update_normals();
      OpenMesh::Smoother::JacobiLaplaceSmootherT<OMesh> smoother(om);
      smoother.initialize(smoother.Tangential_and_Normal, smoother.C0);
      smoother.smooth(o.iterations);
    });
    out = noisy;
    from_openmesh(om, out);
    return ms;
  });
#endif
  ours("CGAL smooth_shape (peer)", [&](Mesh& m) { PMP::smooth_shape(m, 1.5 * h * h); });
  // the methods run in turn, repetition by repetition, so that a change of the machine's load
  // affects them all; the median time of each is reported
  std::vector<Mesh> out(methods.size());
  std::vector<std::vector<double>> ms(methods.size());
  for (int k = 0; k < settings.repetitions; ++k)
    for (std::size_t i = 0; i < methods.size(); ++i)
      ms[i].push_back(methods[i].second(out[i]));
  std::vector<Row> rows;
  for (std::size_t i = 0; i < methods.size(); ++i) {
    std::sort(ms[i].begin(), ms[i].end());
    Row r{methods[i].first, measure(out[i], clean, distance)};
    r.quality.ms = ms[i][ms[i].size() / 2];
    rows.push_back(r);
  }
  print_quality(name, clean.number_of_faces(), sigma, measure(noisy, clean, distance), rows);
  all.emplace_back(name + " " + std::to_string(clean.number_of_faces()), rows);
}

} // namespace

int main(int argc, char** argv)
{
  const auto settings = sma_bench::parse_arguments(
      argc, argv, "bench_smoothing_quality: dual / Taubin / Laplacian smoothing (ours) against OpenMesh's "
                  "Jacobi Laplace smoother and CGAL's smooth_shape on noisy surfaces");
#ifndef SMA_HAVE_OPENMESH
  std::printf("note: OpenMesh was not found when this benchmark was configured; its rows are skipped\n");
#endif
  std::vector<std::pair<std::string, std::vector<Row>>> all;
  {
    Mesh sphere;
    SMA::make_sphere(sphere, settings.smoke ? 4 : 24, 1.0);
    run_case("sphere", sphere, [](const Point& p) { return std::abs(std::sqrt((p - CGAL::ORIGIN).squared_length()) - 1); },
             settings, all);
  }
  {
    Mesh torus;
    SMA::make_torus(torus, settings.smoke ? 12 : 64, 1.0, 0.4);
    run_case("torus", torus, [](const Point& p) {
      const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y()) - 1.0;
      return std::abs(std::sqrt(rho * rho + p.z() * p.z()) - 0.4);
    }, settings, all);
  }
  {
    Mesh cow;
    std::ifstream in(sma_bench::mesh_path("cow.off"));
    if (!(in >> cow) || cow.is_empty()) {
      std::printf("\nnote: %s not readable; the cow rows are skipped\n", sma_bench::mesh_path("cow.off").c_str());
    } else {
      using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
      using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
      Tree tree(faces(cow).first, faces(cow).second, cow);
      tree.accelerate_distance_queries();
      run_case("cow", cow, [&](const Point& p) { return std::sqrt(tree.squared_distance(p)); }, settings, all);
    }
  }

  // ratio rows: dual (ours) against each peer, for the mean distance and the time
  for (const std::string peer : {"OpenMesh JacobiLaplace (peer)", "CGAL smooth_shape (peer)"}) {
    for (const char* what : {"mean distance", "time"}) {
      bool header = false;
      for (const auto& c : all) {
        const Row* ours = nullptr;
        const Row* other = nullptr;
        for (const Row& r : c.second) {
          if (r.method == "dual_laplacian (ours)") ours = &r;
          if (r.method == peer) other = &r;
        }
        if (!ours || !other)
          continue;
        if (!header) {
          std::printf("\ndual_laplacian (ours) vs %s: %s (ratio = ours / peer)\n", peer.c_str(), what);
          std::printf("%-28s %10s %12s %12s %8s\n", "case", "size", "ours", "peer", "ratio");
          header = true;
        }
        const bool time = std::string(what) == "time";
        const double a = time ? ours->quality.ms : ours->quality.mean_distance;
        const double b = time ? other->quality.ms : other->quality.mean_distance;
        const auto space = c.first.find(' ');
        std::printf("%-28s %10s %12.4g %12.4g %8.3f\n", c.first.substr(0, space).c_str(),
                    c.first.substr(space + 1).c_str(), a, b, a / b);
      }
    }
  }
  return 0;
}
