// SMA::topology_summary() — components, boundary cycles with their halfedges and lengths, χ,
// genus, non-manifold vertices and degenerate faces in one pass — against the same job done
// with CGAL's own functions: PMP::connected_components, PMP::extract_boundary_cycles (plus a
// walk of each cycle for its halfedges and length), PMP::non_manifold_vertices and a loop of
// PMP::is_degenerate_triangle_face, then per-component counts for χ and genus.
//
// PMP::is_non_manifold_vertex is linear in the mesh per call (its documentation says so and
// points to non_manifold_vertices() for the whole mesh), so a loop of it would be quadratic; the
// peer uses the linear function instead.
//
// Usage: bench_topology [--smoke] [--repetitions N]
// Exits with status 1 if ours and the peer disagree on any count.

#include "bench_harness.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using halfedge_descriptor = Mesh::Halfedge_index;

/// The counts both sides must agree on.
struct Counts
{
  std::size_t components = 0, boundaries = 0, boundary_halfedges = 0, non_manifold_vertices = 0,
              degenerate_faces = 0;
  long euler_characteristic = 0, genus = 0;

  bool operator==(const Counts& o) const
  {
    return components == o.components && boundaries == o.boundaries &&
           boundary_halfedges == o.boundary_halfedges && non_manifold_vertices == o.non_manifold_vertices &&
           degenerate_faces == o.degenerate_faces && euler_characteristic == o.euler_characteristic &&
           genus == o.genus;
  }
};

std::ostream& operator<<(std::ostream& out, const Counts& c)
{
  return out << c.components << " components, " << c.boundaries << " boundaries (" << c.boundary_halfedges
             << " halfedges), chi " << c.euler_characteristic << ", genus " << c.genus << ", "
             << c.non_manifold_vertices << " non-manifold vertices, " << c.degenerate_faces
             << " degenerate faces";
}

Counts counts_of(const SMA::Topology_summary<Mesh>& summary)
{
  Counts c;
  c.components = summary.components.size();
  c.boundaries = summary.boundaries.size();
  for (const auto& cycle : summary.boundaries)
    c.boundary_halfedges += cycle.halfedges.size();
  c.non_manifold_vertices = summary.non_manifold_vertices.size();
  c.degenerate_faces = summary.degenerate_faces.size();
  c.euler_characteristic = summary.euler_characteristic;
  c.genus = summary.genus;
  return c;
}

/// A boundary cycle as the peer builds it: its halfedges and length.
struct Peer_cycle
{
  std::vector<halfedge_descriptor> halfedges;
  double length = 0;
};

/// The peer's answer: what topology_summary() computes, with CGAL's functions.
struct Peer_summary
{
  std::vector<std::size_t> face_component;
  std::vector<Peer_cycle> cycles;
  std::vector<Mesh::Vertex_index> non_manifold_vertices;
  std::vector<Mesh::Face_index> degenerate_faces;
  Counts counts;
};

std::vector<Peer_cycle> peer_boundary_cycles(const Mesh& mesh)
{
  std::vector<halfedge_descriptor> starts;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(starts));
  std::vector<Peer_cycle> cycles(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i)
    for (auto h : CGAL::halfedges_around_face(starts[i], mesh)) {
      cycles[i].halfedges.push_back(h);
      cycles[i].length += std::sqrt(CGAL::squared_distance(mesh.point(source(h, mesh)), mesh.point(target(h, mesh))));
    }
  return cycles;
}

/// χ and genus per component, from the components of the faces (each vertex and edge counted
/// in the component of one of its faces: right for the manifold meshes of this benchmark).
void add_euler_characteristic_and_genus(const Mesh& mesh, Peer_summary& peer)
{
  struct Tally
  {
    long vertices = 0, edges = 0, faces = 0, boundaries = 0;
  };
  std::vector<Tally> tally(peer.counts.components);
  const auto component_of = [&](halfedge_descriptor h) {
    const auto f = is_border(h, mesh) ? face(opposite(h, mesh), mesh) : face(h, mesh);
    return peer.face_component[std::size_t(f)];
  };
  for (auto f : faces(mesh))
    ++tally[peer.face_component[std::size_t(f)]].faces;
  for (auto e : edges(mesh))
    ++tally[component_of(halfedge(e, mesh))].edges;
  for (auto v : vertices(mesh))
    if (halfedge(v, mesh) != Mesh::null_halfedge())
      ++tally[component_of(halfedge(v, mesh))].vertices;
  for (const auto& cycle : peer.cycles)
    ++tally[component_of(cycle.halfedges.front())].boundaries;
  for (const auto& t : tally) {
    const long chi = t.vertices - t.edges + t.faces;
    peer.counts.euler_characteristic += chi;
    peer.counts.genus += (2 - chi - t.boundaries) / 2;
  }
}

/// PMP::non_manifold_vertices reports one halfedge per fan of each non-manifold vertex.
std::vector<Mesh::Vertex_index> peer_non_manifold_vertices(const Mesh& mesh)
{
  std::vector<halfedge_descriptor> fans;
  PMP::non_manifold_vertices(mesh, std::back_inserter(fans));
  std::vector<Mesh::Vertex_index> result;
  for (auto h : fans)
    result.push_back(target(h, mesh));
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

Peer_summary peer_topology_summary(const Mesh& mesh)
{
  Peer_summary peer;
  peer.face_component.resize(num_faces(mesh));
  peer.counts.components = PMP::connected_components(mesh, CGAL::make_property_map(peer.face_component));
  peer.cycles = peer_boundary_cycles(mesh);
  peer.non_manifold_vertices = peer_non_manifold_vertices(mesh);
  for (auto f : faces(mesh))
    if (PMP::is_degenerate_triangle_face(f, mesh))
      peer.degenerate_faces.push_back(f);
  add_euler_characteristic_and_genus(mesh, peer);
  peer.counts.boundaries = peer.cycles.size();
  for (const auto& cycle : peer.cycles)
    peer.counts.boundary_halfedges += cycle.halfedges.size();
  peer.counts.non_manifold_vertices = peer.non_manifold_vertices.size();
  peer.counts.degenerate_faces = peer.degenerate_faces.size();
  return peer;
}

Mesh read_mesh(const std::string& name)
{
  Mesh mesh;
  SMA::IO::read_surface_mesh(sma_bench::mesh_path(name), mesh);
  return mesh;
}

/// A large closed mesh: armadillo refined twice by Loop subdivision (52 000 → 832 000 faces).
Mesh large_armadillo()
{
  Mesh mesh = read_mesh("armadillo.off");
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(2));
  return mesh;
}

/// Times both sides on `mesh`, prints the row; false if they disagree.
bool run_case(const std::string& name, const Mesh& mesh, const sma_bench::Settings& settings,
              const sma_bench::Table& table)
{
  const auto ours = sma_bench::best_of(settings.repetitions, [&] { return SMA::topology_summary(mesh); });
  const auto peer = sma_bench::best_of(settings.repetitions, [&] { return peer_topology_summary(mesh); });
  table.row(name, num_faces(mesh), ours.best_ms, peer.best_ms);
  const Counts ours_counts = counts_of(ours.result);
  if (ours_counts == peer.result.counts)
    return true;
  std::cerr << name << ": ours and the peer disagree:\n  ours: " << ours_counts
            << "\n  peer: " << peer.result.counts << '\n';
  return false;
}

/// Times check_manifold (the entry check of every public function; on a valid mesh, its fast
/// path) against PMP::non_manifold_vertices, which a user would call to make the same check.
void run_entry_check(const std::string& name, const Mesh& mesh, const sma_bench::Settings& settings,
                     const sma_bench::Table& table)
{
  const auto ours = sma_bench::best_of(settings.repetitions, [&] {
    SMA::check_manifold(mesh);
    return true;
  });
  const auto peer = sma_bench::best_of(settings.repetitions, [&] { return peer_non_manifold_vertices(mesh).empty(); });
  table.row(name, num_faces(mesh), ours.best_ms, peer.best_ms);
}

/// Times the one walk that accepts a manifold triangle mesh (what check_surface_mesh() runs
/// first) against check_triangle_mesh() followed by check_manifold(), which read the halfedges
/// twice. False if the walk rejects the (valid) mesh.
bool run_fused_entry_check(const std::string& name, const Mesh& mesh, const sma_bench::Settings& settings,
                           const sma_bench::Table& table)
{
  const auto fused = sma_bench::best_of(settings.repetitions, [&] {
    return SMA::internal::is_quickly_seen_manifold<true>(mesh);
  });
  const auto separate = sma_bench::best_of(settings.repetitions, [&] {
    SMA::check_triangle_mesh(mesh);
    SMA::check_manifold(mesh);
    return true;
  });
  table.row(name, num_faces(mesh), fused.best_ms, separate.best_ms);
  if (!fused.result)
    std::cerr << name << ": the walk rejects a valid manifold triangle mesh\n";
  return fused.result;
}

int main(int argc, char** argv)
{
  const auto settings = sma_bench::parse_arguments(
      argc, argv, "bench_topology: SMA::topology_summary against CGAL's PMP functions doing the same job");
  try {
    const sma_bench::Table table("topology_summary vs PMP (connected_components, extract_boundary_cycles, "
                                 "non_manifold_vertices, is_degenerate_triangle_face); size = faces");
    std::vector<std::string> files = {"cow.off"};
    if (!settings.smoke)
      files.insert(files.end(), {"armadillo.off", "bunny00.off"});
    bool agree = true;
    for (const auto& file : files)
      agree = run_case(file, read_mesh(file), settings, table) && agree;
    const Mesh large = settings.smoke ? Mesh() : large_armadillo();
    if (!settings.smoke)
      agree = run_case("armadillo.off, Loop x2", large, settings, table) && agree;

    const sma_bench::Table checks("check_manifold (valid mesh: fast path) vs PMP::non_manifold_vertices; size = faces");
    for (const auto& file : files)
      run_entry_check(file, read_mesh(file), settings, checks);
    if (!settings.smoke)
      run_entry_check("armadillo.off, Loop x2", large, settings, checks);

    const sma_bench::Table fused("triangles and manifold in one walk (check_surface_mesh) vs "
                                 "check_triangle_mesh + check_manifold; size = faces");
    for (const auto& file : files)
      agree = run_fused_entry_check(file, read_mesh(file), settings, fused) && agree;
    if (!settings.smoke)
      agree = run_fused_entry_check("armadillo.off, Loop x2", large, settings, fused) && agree;
    return agree ? 0 : 1;
  } catch (const SMA::Invalid_input& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
}
