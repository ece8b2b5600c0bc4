// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

// libFuzzer target: the input is read as an OFF file (the same read as fuzz_read_off); when it
// is accepted and small (at most max_faces faces), one cheap algorithm per capability runs on
// it. Each may throw Invalid_input (for example wrong_topology) or Operation_cancelled (the
// progress callbacks below cancel some runs on purpose), and nothing else. Results are checked
// against invariants that hold for every input the functions accept: counts and χ of the
// entry check, χ of the dual, Reeb loops = genus, topology unchanged by iso-contour insertion,
// finite UVs and a disk after the patch cuts, χ of a cut graph = 1 − 2g. A violated invariant
// aborts (fuzz_common.h).

#include "fuzz_common.h"

#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>
#include <CGAL/Surface_mesh_analysis/convex_combination_parameterization.h>
#include <CGAL/Surface_mesh_analysis/cut_graph.h>
#include <CGAL/Surface_mesh_analysis/duality.h>
#include <CGAL/Surface_mesh_analysis/isocontours.h>
#include <CGAL/Surface_mesh_analysis/patch_parameterization.h>
#include <CGAL/Surface_mesh_analysis/progress.h>
#include <CGAL/Surface_mesh_analysis/reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/scalar_fields.h>
#include <CGAL/Surface_mesh_analysis/sphere_intersection.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <vector>

namespace {

using namespace sma_fuzz;
using vertex_descriptor = Mesh::Vertex_index;
using Field = Mesh::Property_map<vertex_descriptor, double>;
using Uv_map = Mesh::Property_map<vertex_descriptor, Kernel::Point_2>;
using Summary = SMA::Topology_summary<Mesh>;

// Bounds the work of one input: every algorithm below is at most O(n^1.5) on such a mesh.
constexpr std::size_t max_faces = 2000;
// classify_vertices is O(V^2) with large radii: only on the smallest meshes.
constexpr std::size_t max_bubble_vertices = 200;
// parameterize_patch does one factorisation per boundary.
constexpr std::size_t max_patch_boundaries = 8;

// Runs `f`; Invalid_input and Operation_cancelled are the documented outcomes of a rejected or
// cancelled input. True when `f` returned normally.
template <class F>
bool attempt(F&& f)
{
  try {
    f();
    return true;
  } catch (const SMA::Invalid_input&) {
  } catch (const SMA::Operation_cancelled&) {
  }
  return false;
}

// A progress callback that cancels at its `cancel_at`-th call, or never when cancel_at is 0.
SMA::Progress_callback cancelling_after(std::size_t cancel_at)
{
  if (cancel_at == 0)
    return SMA::Progress_callback();
  auto calls = std::make_shared<std::size_t>(0);
  return [calls, cancel_at](double fraction) {
    fuzz_check(fraction >= 0 && fraction <= 1, "a progress fraction is in [0, 1]");
    return ++*calls < cancel_at;
  };
}

void check_summary(const Mesh& tm, const Summary& s)
{
  fuzz_check(s.vertices == num_vertices(tm) && s.edges == num_edges(tm) && s.faces == num_faces(tm),
             "topology_summary counts the elements");
  fuzz_check(s.euler_characteristic == long(s.vertices) - long(s.edges) + long(s.faces),
             "χ = V − E + F on a mesh without isolated vertices");
  fuzz_check(s.is_triangle_mesh() && s.is_manifold() && s.isolated_vertices == 0,
             "an accepted mesh is a manifold triangle mesh");
}

void run_duality(const Mesh& tm, const Summary& s)
{
  Mesh dual;
  if (!attempt([&] { SMA::dual_mesh(tm, dual); }))
    return;
  std::size_t interior = 0;
  for (auto v : vertices(tm))
    interior += !is_border(v, tm);
  fuzz_check(num_faces(dual) == interior, "one dual face per interior vertex");
  fuzz_check(num_vertices(dual) == num_faces(tm), "one dual vertex per face");
  if (!s.is_closed())
    return;
  fuzz_check(SMA::euler_characteristic(dual) == s.euler_characteristic, "χ(dual) = χ when closed");
  Mesh primal;
  if (attempt([&] { SMA::reconstruct_from_dual(dual, primal); }))
    fuzz_check(num_vertices(primal) == num_vertices(tm) && num_faces(primal) == num_faces(tm),
               "the reconstruction from the dual has the connectivity of the mesh");
}

// The harmonic field between far vertices, or a height field when the mesh is not connected or
// the Laplace system is singular. False when neither could be computed.
bool compute_field(const Mesh& tm, Field field)
{
  if (attempt([&] { SMA::harmonic_field_between_far_vertices(tm, field); }))
    return true;
  return attempt([&] { SMA::height_field(tm, {1.0, 0.3, 0.1}, field); });
}

void run_reeb_graph(const Mesh& tm, const Summary& s, Field field)
{
  SMA::Reeb_graph<Mesh> graph;
  if (!attempt([&] { graph = SMA::pl_reeb_graph(tm, field); }))
    return;
  fuzz_check(graph.components == s.components.size(), "one Reeb component per mesh component");
  if (s.is_closed())
    fuzz_check(graph.cycle_count() == s.genus, "Reeb loops = genus on a closed surface");
}

void run_isocontours(const Mesh& tm, const Summary& s, std::size_t vertex_pick)
{
  Mesh work = tm;
  Field field = work.property_map<vertex_descriptor, double>("v:fuzz_field").first;
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  std::vector<double> values;
  for (auto v : vertices(work)) {
    lo = (std::min)(lo, field[v]);
    hi = (std::max)(hi, field[v]);
    values.push_back(field[v]);
  }
  // Two levels inside the range, one at a vertex value (a contour through a vertex).
  std::set<double> distinct{lo + 0.25 * (hi - lo), lo + 0.5 * (hi - lo),
                            values[vertex_pick % values.size()]};
  const std::vector<double> levels(distinct.begin(), distinct.end());
  if (!attempt([&] { SMA::insert_isocontours(work, field, levels); }))
    return;
  const Summary after = SMA::topology_summary(work);
  fuzz_check(after.euler_characteristic == s.euler_characteristic && after.genus == s.genus &&
                 after.boundaries.size() == s.boundaries.size() &&
                 after.components.size() == s.components.size(),
             "inserting iso-contours keeps the topology");
  fuzz_check(num_faces(work) >= num_faces(tm), "inserting iso-contours only splits faces");
  for (double level : levels)
    fuzz_check(SMA::is_isocontour_inserted(work, field, level), "every level is inserted");
  try {
    SMA::check_surface_mesh(work);
  } catch (const SMA::Invalid_input& e) {
    std::fprintf(stderr, "fuzz: after insert_isocontours: %s\n", e.what());
    fuzz_check(false, "the mesh stays a valid surface after iso-contour insertion");
  }
}

void run_bubbles(const Mesh& tm)
{
  std::vector<double> radii;
  if (!attempt([&] { radii = SMA::diagonal_fraction_radii(tm, {0.1, 0.3}); }))
    return;
  std::size_t k = 0;
  for (auto v : vertices(tm)) {
    if (k++ % 7 != 0 || k > 50)
      continue;
    std::vector<SMA::Sphere_intersection<Mesh, Kernel>> result;
    if (attempt([&] { result = SMA::sphere_intersections(tm, v, radii); }))
      fuzz_check(result.size() == radii.size(), "one intersection per radius");
  }
  if (num_vertices(tm) > max_bubble_vertices)
    return;
  SMA::Bubble_classification c;
  if (attempt([&] { c = SMA::classify_vertices(tm, radii); }))
    fuzz_check(c.vertex_count == num_vertices(tm) && c.measures.size() == c.vertex_count * radii.size(),
               "one bubble measure per vertex and radius");
}

bool finite_uv(const Kernel::Point_2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

void run_parameterization(Mesh& tm, const Summary& s, std::size_t cancel_at)
{
  if (s.components.size() != 1 || s.genus != 0 || s.is_closed())
    return;
  if (s.boundaries.size() == 1) {
    Uv_map uv = tm.add_property_map<vertex_descriptor, Kernel::Point_2>("v:fuzz_uv").first;
    const auto callback = CGAL::parameters::callback(cancelling_after(cancel_at));
    if (attempt([&] { SMA::parameterize_disk(tm, uv, SMA::Convex_combination_options(), callback); }))
      for (auto v : vertices(tm))
        fuzz_check(finite_uv(uv[v]), "parameterize_disk gives finite UVs");
    tm.remove_property_map(uv);
    return;
  }
  if (s.boundaries.size() > max_patch_boundaries)
    return;
  const auto callback = CGAL::parameters::callback(cancelling_after(cancel_at));
  SMA::Patch_parameterization<Kernel> r;
  if (!attempt([&] { r = SMA::parameterize_patch(tm, SMA::Patch_options(), callback); }))
    return;
  const Summary disk = SMA::topology_summary(r.disk);
  fuzz_check(disk.components.size() == 1 && disk.genus == 0 && disk.boundaries.size() == 1,
             "parameterize_patch cuts the patch into a disk");
  fuzz_check(r.uv.size() == num_vertices(r.disk), "one UV per disk vertex");
  for (const auto& p : r.uv)
    fuzz_check(finite_uv(p), "parameterize_patch gives finite UVs");
}

void run_cut_graph(const Mesh& tm, const Summary& s)
{
  SMA::Cut_graph_options options;
  options.loop_roots = 2;
  SMA::Cut_graph<Kernel> cut;
  if (!attempt([&] { cut = SMA::compute_cut_graph(tm, options); }))
    return;
  fuzz_check(cut.components.size() == s.components.size(), "one cut per component");
  if (s.components.size() != 1 || !s.is_closed() || s.genus == 0)
    return;
  // Cutting a closed genus-g surface along a graph G gives one disk iff G is connected and
  // χ(G) = 1 − 2g.
  std::set<Mesh::Edge_index> edges(cut.cut_edges.begin(), cut.cut_edges.end());
  std::set<vertex_descriptor> ends;
  for (auto e : edges) {
    ends.insert(source(halfedge(e, cut.mesh), cut.mesh));
    ends.insert(target(halfedge(e, cut.mesh), cut.mesh));
  }
  fuzz_check(long(ends.size()) - long(edges.size()) == 1 - 2 * s.genus,
             "the cut graph of a closed genus-g surface has χ = 1 − 2g");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Mesh tm;
  if (!read_input(data, size, "off", tm) || num_faces(tm) > max_faces)
    return 0;
  const Summary s = SMA::topology_summary(tm);
  check_summary(tm, s);
  run_duality(tm, s);
  Field field = tm.add_property_map<vertex_descriptor, double>("v:fuzz_field", 0.0).first;
  if (compute_field(tm, field)) {
    run_reeb_graph(tm, s, field);
    run_isocontours(tm, s, size);
  }
  tm.remove_property_map(field);
  run_bubbles(tm);
  // One input in three has its parameterization cancelled by the progress callback.
  run_parameterization(tm, s, size % 3 == 0 ? 1 + size % 5 : 0);
  run_cut_graph(tm, s);
  return 0;
}
