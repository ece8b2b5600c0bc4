// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SEGMENTATION_ZERO_GENUS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SEGMENTATION_ZERO_GENUS_H

// The machinery of segmentation.h, thesis Section 4.6:
//  - the state: a refined copy of the input with per-face patch and origin, and the field of the
//    options per vertex (interpolated on every split);
//  - `reeb_split()`: Section 4.6.1, the patches of the extended Reeb graph of a field restricted
//    to one patch: the levels come from `extended_reeb_graph()` run on a copy of the patch (so
//    that every region has genus 0), they are inserted exactly into the state's mesh
//    (`insert_isocontours()`, which reports the origin of each new face), the regions between
//    the contours are labelled, and the chains of regular regions are merged with a terminal
//    region into a cone, or alone into a cylinder; every merge is kept only when the merged
//    patch is 0-genus;
//  - `repair_pinches()`: a patch whose faces form two or more fans around a vertex v (its
//    boundary passes twice through v) is repaired by refining the star of v: every edge at v is
//    split at its midpoint, every face at v is cut into the small triangle at v and the rest, and
//    the small triangles all go to one patch, so that every patch meets v in one fan or not at
//    all; this creates no pinch at the new vertices and changes no other vertex's fans;
//  - `stop_criterion()`: Section 4.6.3, the Euler test on every patch; a patch of genus > 0 or
//    without boundary is split by `reeb_split()` of a field restricted to it.

#include <CGAL/Surface_mesh_analysis/Exception.h>
#include <CGAL/Surface_mesh_analysis/internal/segmentation/patch_topology.h>
#include <CGAL/Surface_mesh_analysis/isocontours.h>
#include <CGAL/Surface_mesh_analysis/reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/scalar_fields.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace segmentation {

/// The refined copy being segmented.
template <class K>
struct State
{
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
  using vertex_descriptor = typename Mesh::Vertex_index;
  using face_descriptor = typename Mesh::Face_index;
  using halfedge_descriptor = typename Mesh::Halfedge_index;

  Mesh mesh;
  typename Mesh::template Property_map<face_descriptor, std::size_t> patch, origin;
  typename Mesh::template Property_map<vertex_descriptor, double> field;
  std::size_t patch_count = 0;
  std::size_t zero_genus_splits = 0; ///< patches split by the stop criterion
  std::size_t pinch_repairs = 0;     ///< vertex stars refined by `repair_pinches()`
  std::size_t face_patches = 0;      ///< faces made patches of their own (last resort)
  int level_count = 16;              ///< first slicing of every Reeb split
  int max_refinement_rounds = 32;    ///< of every extended Reeb graph

  State()
  {
    patch = mesh.template add_property_map<face_descriptor, std::size_t>("f:sma_patch", npos).first;
    origin = mesh.template add_property_map<face_descriptor, std::size_t>("f:sma_origin", npos).first;
    field = mesh.template add_property_map<vertex_descriptor, double>("v:sma_field", 0.0).first;
  }
  State(const State&) = delete;
  State& operator=(const State&) = delete;

  std::size_t label(face_descriptor f) const { return patch[f]; }
  auto labels() const
  {
    return [this](face_descriptor f) { return patch[f]; };
  }
};

/// Copies `tm` into `s.mesh` with the origin of every face (its index in `fim`).
template <class K, class TM, class NP>
void copy_input(const TM& tm, State<K>& s, const NP& np)
{
  using face_descriptor = typename boost::graph_traits<TM>::face_descriptor;
  std::vector<std::pair<face_descriptor, typename State<K>::face_descriptor>> f2f;
  auto vpm = internal::vertex_point_map(tm, np);
  CGAL::copy_face_graph(tm, s.mesh, parameters::vertex_point_map(vpm).face_to_face_output_iterator(
                                        std::back_inserter(f2f)));
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  for (const auto& p : f2f)
    s.origin[p.second] = std::size_t(get(fim, p.first));
}

/// Renumbers the patches 0 … k−1 by first face, and splits every patch into its edge-connected
/// components.
template <class K>
void split_components(State<K>& s)
{
  std::vector<std::size_t> component;
  s.patch_count = patch_components(s.mesh, s.labels(), [](auto f) { return std::size_t(f); }, component);
  for (auto f : s.mesh.faces())
    s.patch[f] = component[std::size_t(f)];
}

/// A copy of the faces of patch `p` of `s.mesh` as a mesh of its own; `to_mesh` receives the
/// vertex of `s.mesh` of every vertex of the copy (by index).
template <class K>
typename State<K>::Mesh extract_patch(const State<K>& s, std::size_t p,
                                      std::vector<typename State<K>::vertex_descriptor>& to_mesh)
{
  using Mesh = typename State<K>::Mesh;
  using V = typename Mesh::Vertex_index;
  Mesh sub;
  std::vector<typename Mesh::Face_index> selected;
  for (auto f : s.mesh.faces())
    if (s.patch[f] == p)
      selected.push_back(f);
  CGAL::Face_filtered_graph<Mesh> filtered(s.mesh, selected);
  std::vector<std::pair<V, V>> v2v;
  CGAL::copy_face_graph(filtered, sub, parameters::vertex_to_vertex_output_iterator(std::back_inserter(v2v)));
  to_mesh.assign(sub.number_of_vertices(), V());
  for (const auto& q : v2v)
    to_mesh[std::size_t(q.second)] = q.first;
  return sub;
}

/// Which field splits a patch.
enum class Split_field {
  options,           ///< the field of the options (the state's `field`), restricted to the patch
  far_harmonic,      ///< harmonic between two far vertices of the patch
  boundary_harmonic  ///< harmonic, 0 on the patch's boundary, 1 at the vertex farthest from it
};

/// The values of `kind` on `sub` (by vertex index); false when the field cannot be made (no
/// interior vertex for `boundary_harmonic`, fewer than two vertices).
template <class K>
bool split_values(const State<K>& s, const typename State<K>::Mesh& sub,
                  const std::vector<typename State<K>::vertex_descriptor>& to_mesh, Split_field kind,
                  std::vector<double>& values)
{
  using Mesh = typename State<K>::Mesh;
  using V = typename Mesh::Vertex_index;
  values.assign(sub.number_of_vertices(), 0.0);
  if (kind == Split_field::options) {
    for (auto v : sub.vertices())
      values[std::size_t(v)] = s.field[to_mesh[std::size_t(v)]];
    return true;
  }
  auto f = get(CGAL::dynamic_vertex_property_t<double>(), sub);
  if (kind == Split_field::far_harmonic) {
    harmonic_field_between_far_vertices(sub, f);
  } else {
    // 0 on every border vertex, 1 at the vertex farthest in edges from the border: the contours
    // then stay inside the patch and never split its boundary, so no other patch is refined
    std::vector<std::size_t> ring(sub.number_of_vertices(), npos);
    std::deque<V> queue;
    std::vector<Harmonic_constraint<Mesh>> constraints;
    for (auto v : sub.vertices())
      if (sub.is_border(v)) {
        ring[std::size_t(v)] = 0;
        queue.push_back(v);
        constraints.push_back({v, 0.0});
      }
    V far = queue.empty() ? V() : queue.front();
    while (!queue.empty()) {
      const V v = queue.front();
      queue.pop_front();
      far = v;
      for (auto w : CGAL::vertices_around_target(v, sub))
        if (ring[std::size_t(w)] == npos) {
          ring[std::size_t(w)] = ring[std::size_t(v)] + 1;
          queue.push_back(w);
        }
    }
    if (constraints.empty() || ring[std::size_t(far)] == 0)
      return false; // no interior vertex
    constraints.push_back({far, 1.0});
    harmonic_field(sub, constraints, f);
  }
  for (auto v : sub.vertices())
    values[std::size_t(v)] = get(f, v);
  return true;
}

/// Patches of one region graph: regions 0 … R−1 with their counts, and the contour curves as
/// (region below, region above) pairs. Returns the group of each region (Section 4.6.1).
inline std::vector<std::size_t>
reeb_groups(const std::vector<Patch_counts>& region, const std::vector<std::pair<std::size_t, std::size_t>>& curve,
            const std::vector<char>& curve_closed)
{
  const std::size_t R = region.size();
  std::vector<std::vector<std::size_t>> below(R), above(R); // curves below / above each region
  for (std::size_t c = 0; c < curve.size(); ++c) {
    above[curve[c].first].push_back(c);
    below[curve[c].second].push_back(c);
  }
  // regular: one curve below, one above, genus 0, an annulus (closed curves) or a strip (arcs)
  std::vector<char> regular(R, 0);
  for (std::size_t r = 0; r < R; ++r)
    if (below[r].size() == 1 && above[r].size() == 1 && below[r][0] != above[r][0] && region[r].genus() == 0) {
      const bool closed = curve_closed[below[r][0]] != 0;
      regular[r] = closed == (curve_closed[above[r][0]] != 0) && region[r].boundaries == (closed ? 2u : 1u);
    }
  const auto degree = [&](std::size_t r) { return below[r].size() + above[r].size(); };
  std::vector<std::size_t> group(R, npos);
  std::size_t groups = 0;
  for (std::size_t r = 0; r < R; ++r)
    if (!regular[r])
      group[r] = groups++;
  // arcs: from each critical region upwards through the regular regions
  for (std::size_t lower = 0; lower < R; ++lower) {
    if (regular[lower])
      continue;
    for (std::size_t c : above[lower]) {
      std::vector<std::size_t> chain;
      std::size_t r = curve[c].second;
      while (regular[r] && chain.size() <= R) {
        chain.push_back(r);
        r = curve[above[r][0]].second;
      }
      const std::size_t upper = r;
      const bool lower_end = degree(lower) == 1, upper_end = degree(upper) == 1 && upper != lower;
      const std::size_t half = (lower_end && upper_end) ? chain.size() / 2 : chain.size();
      std::size_t chain_group = npos;
      for (std::size_t i = 0; i < chain.size(); ++i) {
        if (lower_end && i < half)
          group[chain[i]] = group[lower]; // a cone: the terminal region and its arc
        else if (upper_end)
          group[chain[i]] = group[upper];
        else {
          if (chain_group == npos)
            chain_group = groups++;
          group[chain[i]] = chain_group; // a cylinder: the arc between two inner nodes
        }
      }
    }
  }
  for (std::size_t r = 0; r < R; ++r)
    if (group[r] == npos) // regular regions not reached (cannot happen on a compact surface)
      group[r] = groups++;
  return group;
}

/// The Reeb split of patch `p` by the field `kind` restricted to it (see the file comment).
/// Returns false when nothing was cut (the field is constant, or gives one region).
template <class K, class NP>
bool reeb_split(State<K>& s, std::size_t p, Split_field kind, const NP&)
{
  using Mesh = typename State<K>::Mesh;
  using V = typename Mesh::Vertex_index;
  using F = typename Mesh::Face_index;
  using H = typename Mesh::Halfedge_index;
  std::vector<V> to_mesh;
  Mesh sub = extract_patch(s, p, to_mesh);
  std::vector<double> values;
  if (!split_values(s, sub, to_mesh, kind, values))
    return false;
  // the restricted field on the whole mesh: the patch's values, and outside the patch a
  // constant that is not crossed: its value on the patch's border when there is one (0 for the
  // boundary-harmonic field), else any (another component)
  auto g = s.mesh.template add_property_map<V, double>("v:sma_split", 0.0).first;
  double outside = 0;
  for (auto v : sub.vertices())
    if (sub.is_border(v)) {
      outside = values[std::size_t(v)];
      break;
    }
  for (auto v : s.mesh.vertices())
    g[v] = outside;
  for (auto v : sub.vertices())
    g[to_mesh[std::size_t(v)]] = values[std::size_t(v)];
  // the levels: those of the extended Reeb graph of the restricted field, on the copy (which it
  // refines)
  auto sub_field = sub.template add_property_map<V, double>("v:sma_split", 0.0).first;
  for (auto v : sub.vertices())
    sub_field[v] = values[std::size_t(v)];
  Extended_reeb_options er_options;
  er_options.level_count = s.level_count;
  er_options.max_refinement_rounds = s.max_refinement_rounds;
  const std::vector<double> levels = extended_reeb_graph(sub, sub_field, er_options).levels;
  if (levels.empty()) {
    s.mesh.remove_property_map(g);
    return false;
  }
  Isocontour_options<Mesh> iso;
  iso.on_new_vertex = interpolate_on_split<Mesh>(s.field);
  const auto inserted = insert_isocontours(s.mesh, g, levels, iso);
  s.mesh.remove_property_map(g);
  for (const auto& nf : inserted.new_faces) {
    s.patch[nf.first] = s.patch[nf.second];
    s.origin[nf.first] = s.origin[nf.second];
  }
  // regions of the patch between the curves
  std::vector<std::vector<H>> curves;
  std::vector<char> closed;
  std::vector<char> cut(s.mesh.number_of_edges(), 0);
  for (const auto& contour : inserted.contours)
    for (const auto& curve : contour.curves) {
      // the curves of the restricted field lie inside the patch (both sides in it)
      if (curve.halfedges.empty() || s.patch[s.mesh.face(curve.halfedges.front())] != p ||
          s.patch[s.mesh.face(s.mesh.opposite(curve.halfedges.front()))] != p)
        continue;
      curves.push_back(curve.halfedges);
      closed.push_back(curve.closed ? 1 : 0);
      for (H h : curve.halfedges)
        cut[std::size_t(s.mesh.edge(h))] = 1;
    }
  if (curves.empty())
    return false;
  reeb::Union_find uf(s.mesh.number_of_faces());
  for (auto e : s.mesh.edges()) {
    const H h = s.mesh.halfedge(e);
    if (cut[std::size_t(e)] || s.mesh.is_border(e))
      continue;
    const F a = s.mesh.face(h), b = s.mesh.face(s.mesh.opposite(h));
    if (s.patch[a] == p && s.patch[b] == p)
      uf.unite(std::size_t(a), std::size_t(b));
  }
  std::vector<std::size_t> region_of(s.mesh.number_of_faces(), npos), id(s.mesh.number_of_faces(), npos);
  std::size_t regions = 0;
  for (auto f : s.mesh.faces())
    if (s.patch[f] == p) {
      const std::size_t r = uf.find(std::size_t(f));
      if (id[r] == npos)
        id[r] = regions++;
      region_of[std::size_t(f)] = id[r];
    }
  if (regions < 2)
    return false;
  const auto region_label = [&](F f) { return region_of[std::size_t(f)]; };
  const auto counts = patch_counts(s.mesh, region_label, regions);
  std::vector<std::pair<std::size_t, std::size_t>> sides;
  for (const auto& c : curves)
    sides.push_back({region_of[std::size_t(s.mesh.face(c.front()))],
                     region_of[std::size_t(s.mesh.face(s.mesh.opposite(c.front())))]});
  std::vector<std::size_t> group = reeb_groups(counts, sides, closed);
  // keep a merge only when the merged patch is 0-genus with a boundary
  std::size_t groups = 0;
  for (std::size_t gi : group)
    groups = (std::max)(groups, gi + 1);
  const auto group_label = [&](F f) {
    const std::size_t r = region_of[std::size_t(f)];
    return r == npos ? npos : group[r];
  };
  const auto merged = patch_counts(s.mesh, group_label, groups);
  std::vector<char> undo(groups, 0);
  for (std::size_t gi = 0; gi < groups; ++gi)
    undo[gi] = !merged[gi].zero_genus_with_boundary();
  // new patch ids: group 0 keeps p; every undone group is split back into its regions
  std::vector<std::size_t> group_patch(groups, npos), region_patch(regions, npos);
  bool first = true;
  const auto fresh = [&]() {
    if (first) {
      first = false;
      return p;
    }
    return s.patch_count++;
  };
  for (std::size_t r = 0; r < regions; ++r) {
    const std::size_t gi = group[r];
    if (undo[gi])
      region_patch[r] = fresh();
    else {
      if (group_patch[gi] == npos)
        group_patch[gi] = fresh();
      region_patch[r] = group_patch[gi];
    }
  }
  for (auto f : s.mesh.faces())
    if (region_of[std::size_t(f)] != npos)
      s.patch[f] = region_patch[region_of[std::size_t(f)]];
  return true;
}

/// The point at parameter t of [a, b].
template <class K>
typename K::Point_3 point_on(const typename K::Point_3& a, const typename K::Point_3& b, double t)
{
  return a + (b - a) * typename K::FT(t);
}

/// Cuts the quadrilateral face of `h` by the diagonal whose triangles are proper (exact
/// test), the shorter one when both are; the two triangles get `patch` and `origin`.
template <class K>
void split_quadrilateral(State<K>& s, typename State<K>::halfedge_descriptor h, std::size_t patch,
                         std::size_t origin)
{
  auto& m = s.mesh;
  const typename State<K>::halfedge_descriptor hs[4] = {h, m.next(h), m.next(m.next(h)), m.prev(h)};
  const auto P = [&](int i) { return m.point(m.target(hs[i % 4])); };
  const bool proper0 = !CGAL::collinear(P(0), P(1), P(2)) && !CGAL::collinear(P(0), P(2), P(3));
  const bool proper1 = !CGAL::collinear(P(1), P(2), P(3)) && !CGAL::collinear(P(1), P(3), P(0));
  const bool use1 = proper0 != proper1
                        ? proper1
                        : CGAL::compare(CGAL::squared_distance(P(1), P(3)), CGAL::squared_distance(P(0), P(2))) ==
                              CGAL::SMALLER;
  // split_face(h1, h2) joins target(h1) and target(h2): diagonal 0 is P0-P2, diagonal 1 P1-P3
  const auto cut = use1 ? CGAL::Euler::split_face(hs[1], hs[3], m) : CGAL::Euler::split_face(hs[0], hs[2], m);
  for (auto f : {m.face(cut), m.face(m.opposite(cut))}) {
    s.patch[f] = patch;
    s.origin[f] = origin;
  }
}

/// True when a face around `v` has collinear points (exact).
template <class K>
bool has_flat_face(const State<K>& s, typename State<K>::vertex_descriptor v)
{
  const auto& m = s.mesh;
  for (auto h : CGAL::halfedges_around_target(v, m))
    if (!m.is_border(h) &&
        CGAL::collinear(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h)))))
      return true;
  return false;
}

/// Refines the star of `v` (see the file comment); the small triangles at v go to `star_patch`.
template <class K>
void refine_star(State<K>& s, typename State<K>::vertex_descriptor v, std::size_t star_patch)
{
  using H = typename State<K>::halfedge_descriptor;
  auto& m = s.mesh;
  std::vector<H> incoming;
  for (H h : CGAL::halfedges_around_target(v, m))
    incoming.push_back(h);
  struct Split { typename State<K>::vertex_descriptor mid, far; };
  std::vector<Split> splits;
  for (H h : incoming) { // h: w -> v; after the split hnew: w -> mid, h: mid -> v
    const auto w = m.source(h);
    const auto a = m.point(w), b = m.point(v);
    const double fa = s.field[w], fb = s.field[v];
    const H hnew = CGAL::Euler::split_edge(h, m);
    const auto mid = m.target(hnew);
    m.point(mid) = point_on<K>(a, b, 0.5);
    s.field[mid] = 0.5 * (fa + fb);
    splits.push_back({mid, w});
  }
  std::vector<H> corners; // halfedges mid -> v whose face is a face at v
  for (H h : CGAL::halfedges_around_target(v, m))
    if (!m.is_border(h))
      corners.push_back(h);
  for (H h_in : corners) {
    const auto f = m.face(h_in);
    const std::size_t patch = s.patch[f], origin = s.origin[f];
    const H h_out = m.next(h_in); // v -> mid'
    const H cut = CGAL::Euler::split_face(h_out, m.prev(h_in), m); // mid' -> mid: the small triangle
    s.patch[m.face(cut)] = star_patch;
    s.origin[m.face(cut)] = origin;
    split_quadrilateral(s, m.opposite(cut), patch, origin);
  }
  // a rounded midpoint may flatten a triangle: move it along its edge (exact test)
  for (const auto& sp : splits) {
    for (int k = 1; k <= 40 && has_flat_face(s, sp.mid); ++k)
      m.point(sp.mid) = point_on<K>(m.point(sp.far), m.point(v), 0.5 + std::ldexp(1.0, -k - 1) * ((k % 2) ? 1 : -1));
    if (has_flat_face(s, sp.mid))
      throw Internal_error("segmentation: internal error: a star refinement made a flat triangle");
  }
}

/// Refines the star of every vertex where a patch pinches (see the file comment). The star goes
/// to the patch with the most faces at v among those with one fan there, else with the most.
template <class K>
void repair_pinches(State<K>& s)
{
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  std::vector<typename State<K>::vertex_descriptor> pinches;
  for (auto v : s.mesh.vertices())
    if (is_pinch(s.mesh, v, s.labels()))
      pinches.push_back(v);
  for (auto v : pinches) {
    runs_around(s.mesh, v, s.labels(), runs);
    std::vector<std::size_t> faces_of(runs.size(), 0);
    for (auto h : CGAL::halfedges_around_target(v, s.mesh))
      if (!s.mesh.is_border(h))
        for (std::size_t i = 0; i < runs.size(); ++i)
          faces_of[i] += s.patch[s.mesh.face(h)] == runs[i].first;
    std::size_t best = npos;
    for (int pass = 0; pass < 2 && best == npos; ++pass)
      for (std::size_t i = 0; i < runs.size(); ++i)
        if ((pass == 1 || runs[i].second == 1) && (best == npos || faces_of[i] > faces_of[best]))
          best = i;
    refine_star(s, v, runs[best].first);
    ++s.pinch_repairs;
  }
}

/// The stop criterion of Section 4.6.3 on every patch of `s` (see the file comment): pinches
/// repaired, patches made edge-connected, then every patch of genus > 0 or without boundary
/// split by a Reeb segmentation restricted to it, closed patches by the field of the options
/// (else a harmonic field between far vertices), patches with boundary by the
/// boundary-harmonic field; up to `max_rounds` rounds, after which a patch still failing is cut
/// into its faces.
template <class K, class NP>
void stop_criterion(State<K>& s, const NP& np, int max_rounds = 8)
{
  for (int round = 0;; ++round) {
    repair_pinches(s);
    split_components(s);
    const auto counts = patch_counts(s.mesh, s.labels(), s.patch_count);
    std::vector<std::size_t> bad;
    for (std::size_t p = 0; p < counts.size(); ++p)
      if (!counts[p].zero_genus_with_boundary())
        bad.push_back(p);
    if (bad.empty())
      return;
    bool progress = false;
    for (std::size_t p : bad) {
      if (round < max_rounds) {
        const bool cut = counts[p].boundaries == 0
                             ? (reeb_split(s, p, Split_field::options, np) ||
                                reeb_split(s, p, Split_field::far_harmonic, np))
                             : reeb_split(s, p, Split_field::boundary_harmonic, np);
        if (cut) {
          ++s.zero_genus_splits;
          progress = true;
          continue;
        }
      }
      // last resort: every face its own patch (a triangle is a disk)
      bool kept = false;
      for (auto f : s.mesh.faces())
        if (s.patch[f] == p) {
          if (kept)
            s.patch[f] = s.patch_count++;
          kept = true;
          ++s.face_patches;
        }
      progress = true;
    }
    if (!progress)
      return;
  }
}

} // namespace segmentation
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SEGMENTATION_ZERO_GENUS_H
