// Chapter 3 costs, in one run (doc/pages/developer.md: Tests):
// 1. inserting 64 iso-contours (insert_isocontours) on armadillo.off and on spheres from 10K to
//    1M faces; there is no peer in CGAL 5.5 (refine_mesh_at_isolevel came in 6.0), so the peer
//    is the cost floor of producing a mesh of that size: one copy of the input mesh. The row
//    "per vertex" reports nanoseconds per inserted contour vertex (ours) against nanoseconds
//    per input face of the copy (peer); linear scaling shows as a constant per-vertex time;
// 2. the exact PL Reeb graph (pl_reeb_graph, a link-cut-tree sweep, O(m log m)) against the
//    floor of its O(n log n) term, sorting the vertex values, for a height field (few critical
//    vertices) and a random field (about a third of the vertices critical);
// 3. the harmonic field (harmonic_field_between_far_vertices: one sparse Cholesky factor-and-
//    solve, or multigrid-preconditioned CG from 25K free vertices on) against CGAL's
//    Heat_method_3 (construction, which factors two matrices, and one distance estimate) on the
//    same mesh.
//
// Usage: bench_reeb [--smoke] [--repetitions N]

#include "bench_harness.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/internal/reeb/pl_reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/isocontours.h>
#include <CGAL/Surface_mesh_analysis/reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/scalar_fields.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

struct Case
{
  std::string name;
  Mesh mesh;
};

void height(Mesh& m)
{
  auto f = m.add_property_map<Mesh::Vertex_index, double>("v:f", 0).first;
  SMA::height_field(m, {0.2, 0.3, 1.0}, f);
}

} // namespace

int main(int argc, char** argv)
{
  const auto settings = sma_bench::parse_arguments(argc, argv, "Contour insertion, PL Reeb graph and harmonic field costs");
  std::vector<Case> cases;
  {
    const std::string path = sma_bench::mesh_path("armadillo.off");
    if (!settings.smoke && std::ifstream(path)) {
      Case c{"armadillo", {}};
      SMA::IO::read_surface_mesh(path, c.mesh);
      cases.push_back(std::move(c));
    }
  }
  const std::vector<int> resolutions = settings.smoke ? std::vector<int>{8, 16} : std::vector<int>{23, 71, 224};
  for (int n : resolutions) {
    Case c{"sphere", {}};
    SMA::make_sphere(c.mesh, n);
    cases.push_back(std::move(c));
  }
  for (auto& c : cases)
    height(c.mesh);

  sma_bench::Table contours("insert_isocontours, 64 levels: ours vs one copy of the mesh (floor)");
  for (auto& c : cases) {
    const std::size_t faces = c.mesh.number_of_faces();
    std::size_t inserted = 0;
    auto levels = SMA::levels_between_vertex_values(c.mesh, c.mesh.property_map<Mesh::Vertex_index, double>("v:f").first, 64);
    double ours = std::numeric_limits<double>::infinity();
    for (int k = 0; k < settings.repetitions; ++k) {
      Mesh m = c.mesh;
      auto f = m.property_map<Mesh::Vertex_index, double>("v:f").first;
      const auto start = std::chrono::steady_clock::now();
      const auto r = SMA::insert_isocontours(m, f, levels);
      const std::chrono::duration<double, std::milli> t = std::chrono::steady_clock::now() - start;
      ours = std::min(ours, t.count());
      inserted = 0;
      for (const auto& cc : r.contours)
        inserted += cc.new_vertices.size();
    }
    const auto copy = sma_bench::best_of(settings.repetitions, [&] {
      Mesh m = c.mesh;
      return m.number_of_faces();
    });
    contours.row(c.name + " total", faces, ours, copy.best_ms);
    contours.row(c.name + " ns/vertex|face", inserted, 1e6 * ours / double(inserted),
                 1e6 * copy.best_ms / double(faces));
  }

  // pl_reeb_graph of the field `name` on every case, against sorting its values
  const auto pl_rows = [&](const std::string& title, const std::string& name) {
    sma_bench::Table table(title);
    for (auto& c : cases) {
      auto f = c.mesh.property_map<Mesh::Vertex_index, double>(name).first;
      const auto ours = sma_bench::best_of(settings.repetitions, [&] { return SMA::pl_reeb_graph(c.mesh, f).arcs.size(); });
      const auto floor = sma_bench::best_of(settings.repetitions, [&] {
        std::vector<double> values;
        for (auto v : c.mesh.vertices())
          values.push_back(f[v]);
        std::sort(values.begin(), values.end());
        return values.size();
      });
      table.row(c.name, c.mesh.number_of_vertices(), ours.best_ms, floor.best_ms);
    }
  };
  pl_rows("pl_reeb_graph: ours vs sorting the vertex values (n log n floor)", "v:f");
  // a random field: about a third of the vertices are critical, the worst case of the former
  // slab algorithm (O(n k)); the link-cut sweep stays O(m log m)
  for (auto& c : cases) {
    auto r = c.mesh.add_property_map<Mesh::Vertex_index, double>("v:random", 0).first;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(0, 1);
    for (auto v : c.mesh.vertices())
      r[v] = uniform(random);
  }
  pl_rows("pl_reeb_graph, random field: ours vs sorting the vertex values (n log n floor)", "v:random");
  // the same inputs: the link-cut sweep against the slab algorithm, whose O(n log n + X) memory
  // and time for X (edge, critical level) crossings limit it to the meshes with X <= 2e7
  sma_bench::Table former("random field: the sweep vs the slab algorithm (X crossings), same input");
  for (auto& c : cases) {
    auto r = c.mesh.property_map<Mesh::Vertex_index, double>("v:random").first;
    std::vector<Mesh::Vertex_index> by_index;
    std::vector<double> value;
    const auto in = SMA::internal::reeb::pl_reeb_input(c.mesh, r, get(CGAL::vertex_index, c.mesh), by_index, value);
    if (SMA::internal::reeb::level_crossings(in) > 20000000)
      continue;
    const auto sweep = sma_bench::best_of(settings.repetitions, [&] { return SMA::internal::reeb::sweep_reeb_graph(in).arcs.size(); });
    const auto slab = sma_bench::best_of(settings.repetitions, [&] { return SMA::internal::reeb::slab_reeb_graph(in).arcs.size(); });
    former.row(c.name, c.mesh.number_of_vertices(), sweep.best_ms, slab.best_ms);
  }

  sma_bench::Table harmonic("harmonic field (cotangent; LDLT, AMG-CG from 25K vertices) vs CGAL Heat_method_3");
  for (auto& c : cases) {
    // The peer factors two matrices: at 1M faces that is a minute or more, so one run there.
    const int reps = c.mesh.number_of_faces() > 200000 ? 1 : settings.repetitions;
    auto g = c.mesh.add_property_map<Mesh::Vertex_index, double>("v:g", 0).first;
    const auto ours = sma_bench::best_of(reps, [&] {
      SMA::harmonic_field_between_far_vertices(c.mesh, g);
      return g[*c.mesh.vertices().begin()];
    });
    auto d = c.mesh.add_property_map<Mesh::Vertex_index, double>("v:d", 0).first;
    const auto peer = sma_bench::best_of(reps, [&] {
      CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh> heat(c.mesh);
      heat.add_source(*c.mesh.vertices().begin());
      heat.estimate_geodesic_distances(d);
      return d[*c.mesh.vertices().begin()];
    });
    harmonic.row(c.name, c.mesh.number_of_vertices(), ours.best_ms, peer.best_ms);
  }
  return 0;
}
