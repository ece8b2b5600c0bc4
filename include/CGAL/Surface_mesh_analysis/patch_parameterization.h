// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_PATCH_PARAMETERIZATION_H
#define CGAL_SURFACE_MESH_ANALYSIS_PATCH_PARAMETERIZATION_H

/// \file patch_parameterization.h
/// Parameterization of 0-genus patches with k boundaries (thesis, Section 4.7):
///  - `parameterize_with_free_boundaries()`: the extended convex-combination map of
///    Proposition 15, one boundary on a convex polygon, the others free; they come out convex;
///  - `parameterize_patch()`: Proposition 16, the patch is cut open into a disk by link paths
///    joining its boundaries one at a time (straight segments of the parameter domain inserted
///    exactly into the triangulation, or Dijkstra paths on the surface), re-parameterized after
///    every cut, and finally mapped onto a convex polygon.
///
/// The outputs are `CGAL::Surface_mesh` objects on the points of the input's kernel, whatever
/// the input mesh type. The refined mesh and the disk have the same faces (same indices), and
/// `Patch_parameterization::seam_edges` marks the cut on the refined mesh in the form
/// `CGAL::Seam_mesh` wants, so that any CGAL parameterizer (ARAP, LSCM, orbifold Tutte) can run
/// on the same cut.

#include <CGAL/Surface_mesh_analysis/Exception.h>
#include <CGAL/Surface_mesh_analysis/convex_combination_parameterization.h>
#include <CGAL/Surface_mesh_analysis/distortion.h>
#include <CGAL/Surface_mesh_analysis/named_parameters.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/cut_mesh.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/link_paths.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/segment_insertion.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// How consecutive link paths may meet (Section 4.7, "Joining boundary components ...").
enum class Link_mode {
  bifurcations,    ///< a link may start on a previous link path (shortest cut)
  no_bifurcations, ///< links start on original boundaries only
  source_point     ///< every link starts at the source vertex (`named_parameters::source_vertex()`)
};

/// How a link path is found.
enum class Link_method {
  straight_segment, ///< minimal straight segment of the parameter domain, inserted exactly
  dijkstra          ///< Dijkstra on the surface, weights lambda*length + (1-lambda)/(s1+s2)
};

/// Options of `parameterize_patch()`.
struct Patch_options
{
  /// Weights and border of every intermediate and of the final map. `Border_shape::given` is
  /// not available here.
  Convex_combination_options map;
  Link_mode mode = Link_mode::bifurcations;       ///< how links may meet
  Link_method method = Link_method::straight_segment; ///< how links are found
  double dijkstra_lambda = 1;                     ///< lambda of the Dijkstra weights, in [0, 1]
  /// Index (in `boundary_cycles(tm)`) of the outer boundary; the longest one by default. With
  /// `Link_mode::source_point` the boundary of the source vertex is the outer one.
  std::size_t outer_boundary = std::size_t(-1);
};

/// What `parameterize_with_free_boundaries()` did.
template <class TriangleMesh>
struct Free_boundary_report : Parameterization_report<TriangleMesh>
{
  std::size_t inner_boundaries = 0;        ///< boundaries left free
  std::size_t non_convex_inner_boundaries = 0; ///< of which have a reflex corner (exact): Prop. 15 says 0
};

/// One iteration of `parameterize_patch()`: the map before the cut, and the cut.
struct Patch_step
{
  std::size_t boundaries = 0;              ///< boundaries of the cut surface before this step
  double normalized_stretch_L2 = 0;        ///< of the map of this step (Figure 4.13)
  bool bijective = false;                  ///< exact certification of the map of this step
  std::size_t non_convex_inner_boundaries = 0; ///< exact; Proposition 15 says 0
  double link_length = 0;                  ///< 3D length of the link path added (0 at the last step)
  /// Length of the straight link in the domain of this step (the quantity the segment search
  /// minimises); 0 for a Dijkstra link and at the last step.
  double link_uv_length = 0;
  /// How the link of this step was found: `Patch_options::method`, or `Link_method::dijkstra`
  /// when a straight segment was asked for but could not be inserted (see `fallback_reason`).
  Link_method method = Link_method::straight_segment;
  /// Empty, or why the straight link of this step fell back to a Dijkstra path: the map of the
  /// step folds (straight segments need a bijection), no segment was found, or its insertion
  /// failed (the mesh is then rolled back before the Dijkstra search).
  std::string fallback_reason;
};

/// Result of `parameterize_patch()`.
template <class Kernel>
struct Patch_parameterization
{
  /// The type of the refined and of the cut meshes.
  using Mesh = CGAL::Surface_mesh<typename Kernel::Point_3>;
  /// Vertex of `Mesh`.
  using vertex_descriptor = typename Mesh::Vertex_index;
  /// Halfedge of `Mesh`.
  using halfedge_descriptor = typename Mesh::Halfedge_index;
  /// Edge of `Mesh`.
  using edge_descriptor = typename Mesh::Edge_index;

  /// One link path on the refined mesh.
  struct Link_path
  {
    std::vector<vertex_descriptor> vertices;     ///< from its start p to its end q
    std::vector<halfedge_descriptor> halfedges;  ///< consecutive halfedges of `refined`
    std::vector<typename Kernel::Point_3> polyline; ///< the 3D points of `vertices`
    double length = 0;                           ///< 3D length
  };

  Mesh refined;  ///< the input with the link segments inserted (not cut)
  Mesh disk;     ///< `refined` cut along the seams: genus 0, one boundary; same face indices
  std::vector<typename Kernel::Point_2> uv;   ///< UV of each disk vertex (by index)
  std::vector<vertex_descriptor> disk_to_refined; ///< disk vertex -> refined vertex
  std::vector<std::size_t> face_origin;       ///< refined (= disk) face -> input face index
  std::vector<edge_descriptor> seam_edges;    ///< the cut, edges of `refined`
  std::vector<Link_path> links;               ///< the link paths, in the order they were cut
  double cut_length = 0;                      ///< 3D length of the seam edges
  std::vector<Patch_step> steps;              ///< one per map computed (k of them)
  Distortion_summary distortion;              ///< of the final map of the disk
  bool bijective = false;                     ///< exact certification of the final map
  std::size_t inserted_vertices = 0;          ///< vertices created by the segment insertions and chord splits
  std::size_t fallback_links = 0;             ///< straight links replaced by Dijkstra paths (see `Patch_step`)
  /// Interior edges split at their midpoint because, with a polygonal border, they joined two
  /// outer border vertices that no corner placement keeps off one side (see `split_chords`).
  std::size_t split_chords = 0;
};

namespace internal {
namespace parameterization {

/// Checks of the entry of the patch functions: genus 0, connected, at least one boundary.
template <class TriangleMesh, class NamedParameters>
Topology_summary<TriangleMesh> check_patch(const TriangleMesh& tm, const char* caller,
                                           Weight_type weights, const NamedParameters& np)
{
  Surface_requirements requirements;
  requirements.allow_degenerate_faces = weights == Weight_type::uniform;
  requirements.require_connected = true;
  auto summary = internal::checked_topology_summary(tm, caller, requirements, np);
  if (summary.genus != 0 || summary.boundaries.empty())
    throw_hinted_error(Error_kind::wrong_topology,
                       "use parameterize_surface (global_parameterization.h)", caller,
                       " needs genus 0 and at least one boundary; the mesh has genus ",
                       summary.genus, " and ", summary.boundaries.size(), " boundaries");
  return summary;
}

/// Counts the inner loops with a reflex corner (border halfedges turn around the hole, so a
/// convex hole turns left or goes straight at every vertex).
template <class Mesh, class UvOf, class Loops>
std::size_t count_non_convex_loops(const Mesh& m, UvOf uv, const Loops& loops, std::size_t outer)
{
  std::size_t count = 0;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    if (l == outer)
      continue;
    const auto& hs = loops[l];
    for (std::size_t i = 0; i < hs.size(); ++i)
      if (CGAL::orientation(uv(m.source(hs[(i + hs.size() - 1) % hs.size()])), uv(m.source(hs[i])),
                            uv(m.target(hs[i]))) == CGAL::RIGHT_TURN) {
        ++count;
        break;
      }
  }
  return count;
}

/// Splits every edge of R under the D halfedges `chords` at its midpoint (3D and UV), which
/// leaves the surface unchanged and makes the midpoint an interior vertex. Returns the count.
template <class K>
std::size_t split_chords(Refined_mesh<K>& r, const Cut_mesh<K>& d,
                         const std::vector<typename Refined_mesh<K>::halfedge_descriptor>& chords)
{
  using Mesh = typename Refined_mesh<K>::Mesh;
  // By their R end vertices: an earlier split changes the faces, not the other chords' ends.
  std::vector<std::pair<typename Mesh::Vertex_index, typename Mesh::Vertex_index>> ends;
  for (auto h : chords)
    ends.push_back({d.to_refined[std::size_t(d.mesh.source(h))],
                    d.to_refined[std::size_t(d.mesh.target(h))]});
  for (const auto& [a, b] : ends) {
    const auto h = r.mesh.halfedge(a, b);
    if (h == Mesh::null_halfedge() || r.mesh.is_border(r.mesh.edge(h)))
      throw Internal_error("parameterize_patch: a border chord is not an interior edge");
    split_edge_at(r, h, typename K::FT(0.5));
  }
  return ends.size();
}

/// The link of one step as the minimal straight segment of the domain, inserted into R
/// (Proposition 16). Returns an empty string on success (`link` holds its vertices), or why no
/// straight link could be inserted; R and `link_vertices` are then as on entry.
template <class K, class Certification>
std::string straight_link(Refined_mesh<K>& r, const Cut_mesh<K>& d, const std::vector<Uv>& uv,
                          const std::vector<std::vector<typename Refined_mesh<K>::halfedge_descriptor>>& loops,
                          std::size_t douter, Link_mode mode,
                          typename Refined_mesh<K>::vertex_descriptor source_r,
                          const Certification& certification,
                          std::vector<std::vector<typename Refined_mesh<K>::vertex_descriptor>>& link_vertices,
                          std::vector<typename Refined_mesh<K>::vertex_descriptor>& link,
                          double& uv_length)
{
  using Rhalfedge = typename Refined_mesh<K>::halfedge_descriptor;
  using Rvertex = typename Refined_mesh<K>::vertex_descriptor;
  const auto& D = d.mesh;
  if (!certification.bijective) {
    std::ostringstream why;
    why << "the map of this step is not a bijection (" << certification.negative_faces << " flipped, "
        << certification.degenerate_faces << " degenerate faces)";
    return why.str();
  }
  std::vector<char> allowed(loops[douter].size(), 1);
  std::vector<Rhalfedge> sources;
  for (std::size_t i = 0; i < loops[douter].size(); ++i) {
    const Rhalfedge hr = refined_halfedge(r, d, D.opposite(loops[douter][i]));
    if (mode == Link_mode::no_bifurcations && r.is_link(r.mesh.edge(hr)))
      allowed[i] = 0;
    if (mode == Link_mode::source_point &&
        d.to_refined[std::size_t(D.source(loops[douter][i]))] == source_r)
      sources.push_back(loops[douter][i]);
  }
  const auto uv_array = [&](Rvertex v) { return uv[std::size_t(v)]; };
  const auto choice = minimal_segment(D, uv_array, loops, douter, allowed, sources);
  if (!choice.found)
    return "no segment of the domain joins the outer boundary to an inner one";

  // Insertion may fail midway (a walk that loses its way on a nearly degenerate map): work on
  // R and keep a copy to roll back to.
  Refined_mesh<K> saved = copy_refined_mesh(r);
  const auto saved_links = link_vertices;
  try {
    // The ends as vertices of R, splitting their edges if needed.
    auto end_vertex = [&](const Loop_point<Rhalfedge>& lp) {
      const Rhalfedge inner = D.opposite(lp.h); // non-border in D: target(h) -> source(h)
      const Rhalfedge hr = refined_halfedge(r, d, inner);
      if (lp.t == 0)
        return Walk_end<K>{r.mesh.target(hr), r.corner_uv[hr]};
      if (lp.t == 1)
        return Walk_end<K>{r.mesh.source(hr), r.corner_uv[r.mesh.prev(hr)]};
      const Rvertex x = r.mesh.source(hr), y = r.mesh.target(hr);
      const bool was_seam = r.seam[r.mesh.edge(hr)];
      const Rhalfedge xw = split_edge_at(r, hr, typename K::FT(1 - lp.t));
      const Rvertex w = r.mesh.target(xw);
      if (was_seam) // keep the recorded link paths through the split seam edge
        for (auto& path : link_vertices)
          for (std::size_t i = 0; i + 1 < path.size(); ++i)
            if ((path[i] == x && path[i + 1] == y) || (path[i] == y && path[i + 1] == x)) {
              path.insert(path.begin() + std::ptrdiff_t(i) + 1, w);
              break;
            }
      return Walk_end<K>{w, r.corner_uv[xw]};
    };
    // Resolve both ends on the current D before splitting either.
    const Rhalfedge q_inner = refined_halfedge(r, d, D.opposite(choice.q.h));
    const Walk_end<K> p_end = end_vertex(choice.p);
    // The q edge is an original border edge: its halfedge survives the p split.
    Walk_end<K> q_end;
    if (choice.q.t == 0)
      q_end = {r.mesh.target(q_inner), r.corner_uv[q_inner]};
    else if (choice.q.t == 1)
      q_end = {r.mesh.source(q_inner), r.corner_uv[r.mesh.prev(q_inner)]};
    else {
      const Rhalfedge xw = split_edge_at(r, q_inner, typename K::FT(1 - choice.q.t));
      q_end = {r.mesh.target(xw), r.corner_uv[xw]};
    }
    const auto path = insert_uv_segment(r, p_end, q_end);
    link.assign(1, p_end.v);
    for (auto h : path)
      link.push_back(r.mesh.target(h));
    uv_length = choice.length;
  } catch (const Internal_error& e) {
    r = std::move(saved);
    rebind_properties(r);
    link_vertices = saved_links;
    link.clear();
    return std::string("the segment could not be inserted (") + e.what() + ")";
  }
  return std::string();
}

/// The link of one step as a Dijkstra path on R (Section 4.7, "Minimizing the cut length and
/// the related parameterization distortion"), edge weights lambda * length + (1 - lambda) /
/// (s1 + s2) with the L2 stretch s of the current map. Returns its vertices.
template <class K>
std::vector<typename Refined_mesh<K>::vertex_descriptor>
dijkstra_step(const Refined_mesh<K>& r, const Cut_mesh<K>& d,
              const std::vector<std::vector<typename Refined_mesh<K>::halfedge_descriptor>>& loops,
              std::size_t douter, Link_mode mode,
              typename Refined_mesh<K>::vertex_descriptor source_r, double lambda,
              const Distortion_summary& distortion)
{
  using Rhalfedge = typename Refined_mesh<K>::halfedge_descriptor;
  using Rvertex = typename Refined_mesh<K>::vertex_descriptor;
  const auto& D = d.mesh;
  std::vector<Rvertex> sources; // vertices of D
  std::vector<char> is_source(D.number_of_vertices(), 0), on_hole(D.number_of_vertices(), 0);
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (Rhalfedge b : loops[l]) {
      const Rvertex v = D.source(b);
      if (l != douter) {
        on_hole[std::size_t(v)] = 1;
        continue;
      }
      const Rvertex vr = d.to_refined[std::size_t(v)];
      bool ok = true;
      if (mode == Link_mode::source_point)
        ok = vr == source_r;
      if (mode == Link_mode::no_bifurcations) {
        ok = false; // v must touch an edge of an original loop
        for (auto h : CGAL::halfedges_around_source(vr, r.mesh))
          ok |= r.bounds_loop(r.mesh.edge(h));
      }
      if (ok && !is_source[std::size_t(v)]) {
        is_source[std::size_t(v)] = 1;
        sources.push_back(v);
      }
    }
  std::vector<double> stretch(r.mesh.number_of_faces(), 1.);
  const double scale =
      distortion.area_3d > 0 ? std::sqrt(std::abs(distortion.area_uv) / distortion.area_3d) : 1.;
  if (lambda < 1)
    for (auto f : r.mesh.faces()) {
      const Rhalfedge h = r.mesh.halfedge(f);
      const Face_distortion fd = face_distortion(
          r.mesh.point(r.mesh.source(h)), r.mesh.point(r.mesh.target(h)),
          r.mesh.point(r.mesh.target(r.mesh.next(h))), r.corner_uv[r.mesh.prev(h)],
          r.corner_uv[h], r.corner_uv[r.mesh.next(h)]);
      stretch[std::size_t(f)] = std::isfinite(fd.stretch_L2) ? fd.stretch_L2 * scale : 1e300;
    }
  auto weight = [&](Rhalfedge h) { // a halfedge of D: its faces are those of R
    const double length = std::sqrt(CGAL::to_double(CGAL::squared_distance(D.point(D.source(h)), D.point(D.target(h)))));
    if (lambda == 1)
      return length;
    const double s = stretch[std::size_t(D.face(h))] + stretch[std::size_t(D.face(D.opposite(h)))];
    return lambda * length + (1 - lambda) / s;
  };
  auto link = dijkstra_link(D, sources, [&](Rvertex v) { return on_hole[std::size_t(v)] != 0; }, weight);
  for (auto& v : link)
    v = d.to_refined[std::size_t(v)];
  if (link.size() < 2)
    throw Internal_error("parameterize_patch: no Dijkstra link found");
  return link;
}

// The `source_vertex` named parameter with Link_mode::source_point, null_vertex() with the other
// modes; throws unless it is given and is a vertex of `tm`.
template <class TM, class NP>
typename boost::graph_traits<TM>::vertex_descriptor
source_vertex_parameter(const TM& tm, Link_mode mode, const NP& np, const char* caller)
{
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  if (mode != Link_mode::source_point)
    return boost::graph_traits<TM>::null_vertex();
  const auto given = parameters::get_parameter(np, internal::source_vertex);
  if constexpr (std::is_same<std::decay_t<decltype(given)>, internal_np::Param_not_found>::value) {
    throw_hinted_error(Error_kind::bad_parameter, "pass named_parameters::source_vertex(v)", caller,
                       ": the links start at a source vertex and none is given");
  } else {
    static_assert(std::is_convertible<std::decay_t<decltype(given)>, vertex_descriptor>::value,
                  "parameterize_patch: source_vertex must be a vertex_descriptor of the mesh");
    const vertex_descriptor s = given;
    for (auto v : vertices(tm))
      if (v == s)
        return s;
    throw_input_error(Error_kind::bad_parameter, caller, ": the source vertex is not a vertex of the patch");
  }
}


// The steps of parameterize_patch().

/// Checks the options that `check_patch()` does not see: the border shape and the Dijkstra lambda.
inline void check_patch_options(const Patch_options& options, const char* caller)
{
  if (options.map.border == Border_shape::given)
    throw_hinted_error(Error_kind::bad_parameter,
                       "Border_shape::given is not available for patches: use circle, square "
                       "or polygon", caller,
                       ": the border UVs cannot be given, the outer boundary of the cut "
                       "surface changes with every cut");
  if (!(options.dijkstra_lambda >= 0 && options.dijkstra_lambda <= 1))
    throw_input_error(Error_kind::bad_parameter, caller, ": dijkstra_lambda = ", options.dijkstra_lambda,
                      " is not in [0, 1]");
}

/// Copies the input into the refined mesh R (with its properties); returns the vertex of R of
/// each input vertex index.
template <class K, class TriangleMesh, class VertexPointMap, class VertexIndexMap, class FaceIndexMap>
std::vector<typename Refined_mesh<K>::vertex_descriptor>
copy_into_refined_mesh(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim, FaceIndexMap fim,
                       Refined_mesh<K>& r)
{
  r.init_properties();
  std::vector<typename Refined_mesh<K>::vertex_descriptor> to_r(num_vertices(tm));
  for (auto v : vertices(tm))
    to_r[get(vim, v)] = r.mesh.add_vertex(get(vpm, v));
  for (auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const auto nf = r.mesh.add_face(to_r[get(vim, source(h, tm))], to_r[get(vim, target(h, tm))],
                                    to_r[get(vim, target(next(h, tm), tm))]);
    r.origin[nf] = get(fim, f);
  }
  return to_r;
}

/// The index of the outer boundary of a patch: that of the source vertex (`Link_mode::source_point`),
/// `Patch_options::outer_boundary` when set, otherwise the longest boundary.
template <class TriangleMesh>
std::size_t choose_outer_boundary(const TriangleMesh& tm, const Topology_summary<TriangleMesh>& summary,
                                  const Patch_options& options,
                                  typename boost::graph_traits<TriangleMesh>::vertex_descriptor source_in,
                                  const char* caller)
{
  const auto& boundaries = summary.boundaries;
  if (options.mode == Link_mode::source_point) {
    std::size_t outer = boundaries.size();
    for (std::size_t l = 0; l < boundaries.size(); ++l)
      for (auto h : boundaries[l].halfedges)
        if (source(h, tm) == source_in)
          outer = l;
    if (outer == boundaries.size())
      throw_input_error(Error_kind::bad_parameter, caller, ": the source vertex is not on a boundary of the patch");
    return outer;
  }
  if (options.outer_boundary != std::size_t(-1)) {
    if (options.outer_boundary >= boundaries.size())
      throw_input_error(Error_kind::bad_parameter, caller, ": outer_boundary = ", options.outer_boundary,
                        " but the patch has ", boundaries.size(), " boundaries");
    return options.outer_boundary;
  }
  std::size_t outer = 0;
  for (std::size_t l = 1; l < boundaries.size(); ++l)
    if (boundaries[l].length > boundaries[outer].length)
      outer = l;
  return outer;
}

/// Marks the halfedges of R along the input boundary `loop` (on the side of their faces) as the
/// outer boundary.
template <class K, class TriangleMesh, class VertexIndexMap, class Loop>
void mark_outer_boundary(const TriangleMesh& tm, VertexIndexMap vim, const Loop& loop,
                         const std::vector<typename Refined_mesh<K>::vertex_descriptor>& to_r, Refined_mesh<K>& r)
{
  for (auto h : loop) {
    const auto hr = r.mesh.halfedge(to_r[get(vim, source(h, tm))], to_r[get(vim, target(h, tm))]);
    r.outer[r.mesh.opposite(hr)] = true;
  }
}

/// The cut surface D of one step: its border loops, the outer one, and the UVs with the outer
/// loop placed on the domain.
template <class K>
struct Cut_surface
{
  Cut_mesh<K> d;
  std::vector<std::vector<typename Refined_mesh<K>::halfedge_descriptor>> loops;
  std::size_t outer = 0;
  std::vector<Uv> uv;
};

/// Cuts R open along its seams into `c.d` and finds its loops; the outer loop is the one on a
/// link or on the outer boundary of R.
template <class K>
void cut_along_seams(const Refined_mesh<K>& r, Cut_surface<K>& c)
{
  c.d = cut_refined_mesh(r);
  const auto dsum = Surface_mesh_analysis::topology_summary(c.d.mesh);
  c.loops.clear();
  c.outer = dsum.boundaries.size();
  for (std::size_t l = 0; l < dsum.boundaries.size(); ++l) {
    c.loops.push_back(dsum.boundaries[l].halfedges);
    for (auto b : c.loops.back()) {
      const auto hr = refined_halfedge(r, c.d, c.d.mesh.opposite(b));
      if (r.is_link(r.mesh.edge(hr)) || r.outer[hr])
        c.outer = l;
    }
  }
  if (c.outer == dsum.boundaries.size() || dsum.genus != 0 || dsum.components.size() != 1)
    throw Internal_error("parameterize_patch: the cut surface lost its outer boundary");
}

/// The cut surface of R with its outer loop on the domain. On a polygon, interior edges joining
/// two outer border vertices that no corner placement keeps off one side are split at their
/// midpoints in R (the surface does not change; `split_count` counts them), and the cut surface
/// is rebuilt. With `leave_disk`, a cut surface with one loop is returned as cut, its border
/// not placed (its map is the caller's).
template <class K>
Cut_surface<K> cut_surface_on_domain(Refined_mesh<K>& r, const Convex_combination_options& map,
                                     const char* caller, std::size_t& split_count, bool leave_disk = false)
{
  using Rvertex = typename Refined_mesh<K>::vertex_descriptor;
  Cut_surface<K> c;
  for (int attempt = 0;; ++attempt) {
    cut_along_seams(r, c);
    if (leave_disk && c.loops.size() == 1)
      return c;
    c.uv.assign(c.d.mesh.number_of_vertices(), Uv{0., 0.});
    std::vector<typename Refined_mesh<K>::halfedge_descriptor> chords;
    if (place_border(c.d.mesh, get(CGAL::vertex_point, c.d.mesh), get(CGAL::vertex_index, c.d.mesh),
                     CGAL::Constant_property_map<Rvertex, typename K::Point_2>(typename K::Point_2(0, 0)),
                     c.loops[c.outer], map, c.uv, caller, &chords))
      return c;
    if (attempt > 0)
      throw Internal_error("parameterize_patch: border chords remain after their split");
    split_count += split_chords(r, c.d, chords);
  }
}

/// The map of one step (Proposition 15): the outer loop fixed, the rest solved; the UVs are
/// copied to the corners of R and returned by vertex of D.
template <class K>
std::vector<typename K::Point_2> map_cut_surface(Refined_mesh<K>& r, Cut_surface<K>& c,
                                                 const Convex_combination_options& map, const char* caller)
{
  const auto& D = c.d.mesh;
  std::vector<char> fixed(D.number_of_vertices(), 0);
  for (auto b : c.loops[c.outer])
    fixed[std::size_t(D.source(b))] = 1;
  solve_convex_combination(D, get(CGAL::vertex_point, D), get(CGAL::vertex_index, D), fixed, c.uv, map, caller);
  std::vector<typename K::Point_2> duv(c.uv.size());
  for (std::size_t i = 0; i < c.uv.size(); ++i)
    duv[i] = typename K::Point_2(c.uv[i][0], c.uv[i][1]);
  for (auto h : r.mesh.halfedges())
    if (!r.mesh.is_border(h))
      r.corner_uv[h] = duv[std::size_t(c.d.corner_vertex[std::size_t(h)])];
  return duv;
}

/// The quality of the map of one step: the record's boundaries, reflex inner loops, bijectivity
/// and stretch, with the certificate and the distortion the link search needs.
template <class K>
struct Step_quality
{
  Patch_step record;
  Bijectivity_report<typename Cut_mesh<K>::Mesh> certification;
  Distortion_summary distortion;
};

template <class K>
Step_quality<K> assess_step_map(const Cut_surface<K>& c, const std::vector<typename K::Point_2>& duv)
{
  const auto& D = c.d.mesh;
  auto duv_map = CGAL::make_property_map(duv);
  Step_quality<K> q;
  q.record.boundaries = c.loops.size();
  const auto uv_of = [&](typename Refined_mesh<K>::vertex_descriptor v) { return duv[std::size_t(v)]; };
  q.record.non_convex_inner_boundaries = count_non_convex_loops(D, uv_of, c.loops, c.outer);
  q.certification = Surface_mesh_analysis::certify_bijectivity(D, duv_map);
  q.record.bijective = q.certification.bijective;
  q.distortion = Surface_mesh_analysis::distortion_summary(D, duv_map);
  q.record.normalized_stretch_L2 = q.distortion.normalized_stretch_L2;
  return q;
}

/// The 3D length of the polyline through the vertices `vs` of `mesh`.
template <class Mesh>
double polyline_length(const Mesh& mesh, const std::vector<typename Mesh::Vertex_index>& vs)
{
  double length = 0;
  for (std::size_t i = 0; i + 1 < vs.size(); ++i)
    length += std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(vs[i]), mesh.point(vs[i + 1]))));
  return length;
}

/// The link of one step, inserted into R and marked as seam: a straight segment when asked for
/// and possible, a Dijkstra path otherwise (`q.record` says which and why; `fallback_links`
/// counts the fallbacks). Fills the record's link lengths and returns the link's vertices.
template <class K>
std::vector<typename Refined_mesh<K>::vertex_descriptor>
link_step(Refined_mesh<K>& r, const Cut_surface<K>& c, const Patch_options& options,
          typename Refined_mesh<K>::vertex_descriptor source_r, Step_quality<K>& q,
          std::vector<std::vector<typename Refined_mesh<K>::vertex_descriptor>>& link_vertices,
          std::size_t& fallback_links)
{
  std::vector<typename Refined_mesh<K>::vertex_descriptor> link;
  Patch_step& record = q.record;
  record.method = options.method;
  if (options.method == Link_method::straight_segment) {
    record.fallback_reason = straight_link(r, c.d, c.uv, c.loops, c.outer, options.mode, source_r, q.certification,
                                           link_vertices, link, record.link_uv_length);
    if (!record.fallback_reason.empty()) {
      record.method = Link_method::dijkstra;
      ++fallback_links;
    }
  }
  if (record.method == Link_method::dijkstra) {
    link = dijkstra_step(r, c.d, c.loops, c.outer, options.mode, source_r, options.dijkstra_lambda, q.distortion);
    for (std::size_t i = 0; i + 1 < link.size(); ++i)
      r.seam[r.mesh.edge(r.mesh.halfedge(link[i], link[i + 1]))] = true;
  }
  record.link_length = polyline_length(r.mesh, link);
  return link;
}

/// The outputs of parameterize_patch() from R and the links: inserted vertices, face origins,
/// seam edges and cut length, link paths; R's properties are removed and R moved into `result`.
template <class K>
void finish_patch_result(Refined_mesh<K>& r,
                         const std::vector<std::vector<typename Refined_mesh<K>::vertex_descriptor>>& link_vertices,
                         std::size_t initial_vertices, Patch_parameterization<K>& result)
{
  result.inserted_vertices = r.mesh.number_of_vertices() - initial_vertices;
  result.face_origin.resize(r.mesh.number_of_faces());
  for (auto f : r.mesh.faces())
    result.face_origin[std::size_t(f)] = r.origin[f];
  for (auto e : r.mesh.edges())
    if (r.seam[e]) {
      result.seam_edges.push_back(e);
      result.cut_length += std::sqrt(CGAL::to_double(
          CGAL::squared_distance(r.mesh.point(r.mesh.vertex(e, 0)), r.mesh.point(r.mesh.vertex(e, 1)))));
    }
  for (const auto& vs : link_vertices) {
    typename Patch_parameterization<K>::Link_path path;
    path.vertices = vs;
    for (std::size_t i = 0; i < vs.size(); ++i) {
      path.polyline.push_back(r.mesh.point(vs[i]));
      if (i + 1 < vs.size())
        path.halfedges.push_back(r.mesh.halfedge(vs[i], vs[i + 1]));
    }
    path.length = polyline_length(r.mesh, vs);
    result.links.push_back(path);
  }
  remove_refined_properties(r);
  result.refined = std::move(r.mesh);
}

/// The cut loop of Proposition 16 on R, whose outer loop is marked and whose `loops` loops
/// (boundaries and preset seams) bound a genus-0 surface: map the cut surface, join the outer
/// loop to the nearest other one by a link, cut, until one loop is left. With `map_disk` the
/// last map, onto the domain, fills the disk of `result`; without, the caller maps the disk.
/// Fills the steps and the fallback count of `result`; returns the links' vertices.
template <class K>
std::vector<std::vector<typename Refined_mesh<K>::vertex_descriptor>>
join_loops(Refined_mesh<K>& r, const Patch_options& options,
           typename Refined_mesh<K>::vertex_descriptor source_r, std::size_t loops, bool map_disk,
           internal::Progress_reporter& progress, Patch_parameterization<K>& result, const char* caller)
{
  std::vector<std::vector<typename Refined_mesh<K>::vertex_descriptor>> link_vertices;
  for (std::size_t step = 0;; ++step) {
    if (step > loops + 1)
      throw Internal_error("parameterize_patch: the cut does not reduce the boundaries");
    // Without map_disk the disk is the caller's to map: no border placed on it (no chord split).
    Cut_surface<K> c = cut_surface_on_domain(r, options.map, caller, result.split_chords, !map_disk);
    if (c.loops.size() == 1 && !map_disk)
      break;
    const std::vector<typename K::Point_2> duv = map_cut_surface(r, c, options.map, caller);
    Step_quality<K> q = assess_step_map(c, duv);
    if (c.loops.size() == 1) { // the last map: the disk
      result.steps.push_back(q.record);
      result.distortion = q.distortion;
      result.bijective = q.certification.bijective;
      result.uv = duv;
      result.disk_to_refined = c.d.to_refined;
      result.disk = c.d.mesh;
      break;
    }
    progress.advance();
    auto link = link_step(r, c, options, source_r, q, link_vertices, result.fallback_links);
    result.steps.push_back(q.record);
    link_vertices.push_back(std::move(link));
  }
  return link_vertices;
}

} // namespace parameterization
} // namespace internal

/// Parameterizes a genus-0 mesh with k >= 1 boundaries with respect to one of them
/// (Proposition 15): the vertices of `outer` are placed on the convex domain of `options`, all
/// other vertices, those of the other boundaries included, are convex combinations of their
/// neighbours. With positive weights the inner boundaries come out convex
/// (`report.non_convex_inner_boundaries`, decided exactly, is 0).
///
/// \ingroup PkgSmaParameterization
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexUVMap read-write property map, vertex -> `Point_2` of a CGAL kernel
/// \smaTParamNP
/// \param tm the mesh (not modified)
/// \param outer a border halfedge of the outer boundary; `null_halfedge()` for the longest one
/// \param uv_map receives the UV of every vertex
/// \param options as for `parameterize_disk()`; `Border_shape::given` reads the outer UVs
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
///   \smaParamCallbackExtra{as for `parameterize_disk()`}
/// \cgalNamedParamsEnd
///
/// \returns the report of the map, with the convexity of the inner boundaries
/// \pre `tm` connected, genus 0, at least one boundary; no zero-area face unless uniform weights
/// \complexity O(n) plus one sparse factorisation plus the certification
/// \throws Invalid_input `wrong_topology` (genus and boundaries found, and the function to use),
///         `bad_parameter` (`outer` is not a border halfedge, polygon problems), and the kinds of
///         `check_surface_mesh()`; `Operation_cancelled` when the callback returns false
template <class TriangleMesh, class VertexUVMap,
          class NamedParameters = parameters::Default_named_parameters>
Free_boundary_report<TriangleMesh> parameterize_with_free_boundaries(
    const TriangleMesh& tm, VertexUVMap uv_map,
    typename boost::graph_traits<TriangleMesh>::halfedge_descriptor outer,
    const Convex_combination_options& options = Convex_combination_options(),
    const NamedParameters& np = parameters::default_values())
{
  using Point_2 = typename boost::property_traits<VertexUVMap>::value_type;
  namespace P = internal::parameterization;
  const char* caller = "parameterize_with_free_boundaries";
  const auto summary = P::check_patch(tm, caller, options.weights, np);
  std::size_t outer_index = 0;
  if (outer == boost::graph_traits<TriangleMesh>::null_halfedge()) {
    for (std::size_t l = 1; l < summary.boundaries.size(); ++l)
      if (summary.boundaries[l].length > summary.boundaries[outer_index].length)
        outer_index = l;
  } else {
    outer_index = summary.boundaries.size();
    for (std::size_t l = 0; l < summary.boundaries.size(); ++l)
      for (auto h : summary.boundaries[l].halfedges)
        if (h == outer)
          outer_index = l;
    if (outer_index == summary.boundaries.size())
      internal::throw_input_error(Error_kind::bad_parameter, caller,
                                  ": the outer halfedge is not a border halfedge of the mesh");
  }
  auto vpm = internal::vertex_point_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const std::size_t n = num_vertices(tm);
  std::vector<P::Uv> uv(n, P::Uv{0., 0.});
  std::vector<char> fixed(n, 0);
  const auto& loop = summary.boundaries[outer_index].halfedges;
  P::place_border(tm, vpm, vim, uv_map, loop, options, uv, caller);
  for (auto h : loop)
    fixed[get(vim, source(h, tm))] = 1;
  Free_boundary_report<TriangleMesh> report;
  report.border_vertices = loop.size();
  report.inner_boundaries = summary.boundaries.size() - 1;
  internal::Progress_reporter progress(internal::progress_callback(np), P::progress_units, caller);
  P::Progress_stages stages(progress);
  P::copy_statistics(
      P::solve_convex_combination(tm, vpm, vim, fixed, uv, options, caller, &stages), report);
  for (auto v : vertices(tm)) {
    const auto& p = uv[get(vim, v)];
    put(uv_map, v, Point_2(p[0], p[1]));
  }
  std::vector<std::vector<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor>> loops;
  for (const auto& b : summary.boundaries)
    loops.push_back(b.halfedges);
  report.non_convex_inner_boundaries = P::count_non_convex_loops(
      tm, [&](auto v) { return get(uv_map, v); }, loops, outer_index);
  report.certification = P::certify_checked_mesh(tm, uv_map, summary.boundaries);
  progress.finish();
  return report;
}

/// Cuts a genus-0 patch with k >= 1 boundaries open into a disk and parameterizes it
/// (Proposition 16). At each step the current cut surface is mapped with its outer boundary on
/// the convex domain and the other boundaries free (Proposition 15); a link path joins the outer
/// boundary to the closest inner one, either as the minimal straight segment of the domain,
/// inserted into the triangulation in 2D and 3D with exact predicates (see
/// internal/parameterization/segment_insertion.h), or as a Dijkstra path; the surface is cut
/// along it; until one boundary remains, which is mapped onto the convex domain.
///
/// A straight link needs a bijective map of its step; when that map folds (harmonic or
/// conformal weights, or a nearly degenerate patch), when no segment is found or when its
/// insertion fails, that link is found by Dijkstra instead (same `mode`, same
/// `dijkstra_lambda`) and `Patch_step::fallback_reason` says why. On a polygonal border
/// (`Border_shape::square`, `polygon`) the corners are placed so that no interior edge has its
/// two ends on one side of the polygon (such an edge flattens the faces beyond it); where no
/// placement does that, as at the ends of the links, those edges are split at their midpoints
/// (`Patch_parameterization::split_chords`), which does not change the surface.
///
/// \ingroup PkgSmaParameterization
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm the mesh (not modified)
/// \param options the weights, the domain and the links
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel\, also that of the result}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type of `vertex_point_map`\, deduced by `CGAL::Kernel_traits`}
///   \cgalParamNEnd
///   \smaParamVertexIndex
///   \smaParamFaceIndex
///   \cgalParamNBegin{source_vertex}
///     \cgalParamDescription{the vertex every link starts from with `Link_mode::source_point`: a border vertex\, whose boundary becomes the outer one (given with `named_parameters::source_vertex()`)}
///     \cgalParamType{`boost::graph_traits<TriangleMesh>::%vertex_descriptor`}
///     \cgalParamDefault{none: needed with `Link_mode::source_point`\, not read with the other modes}
///   \cgalParamNEnd
///   \smaParamCallbackExtra{one step per map of the cut loop; the maps themselves do not report}
/// \cgalNamedParamsEnd
///
/// \pre `tm` connected, genus 0, k >= 1 boundaries; no zero-area face unless uniform weights
/// \returns the disk mesh cut open, the UV of its vertices, the steps and their links
/// \complexity k steps, each O(n) to rebuild the cut surface plus one sparse factorisation; the
///        segment search is O(|outer| |inner|) per step, the walk O(faces crossed), Dijkstra
///        O(n log n)
/// \throws Invalid_input `wrong_topology` (genus or boundaries), `bad_parameter` (source vertex
///         not given or not on a boundary of the patch, outer boundary index out of range, lambda outside
///         [0, 1], `Border_shape::given`, a cut border with fewer vertices than the polygon has
///         corners), and the kinds of `check_surface_mesh()` and `parameterize_disk()`; `Operation_cancelled`
///         when the callback returns false
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Patch_parameterization<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
parameterize_patch(const TriangleMesh& tm, const Patch_options& options = Patch_options(),
                   const NamedParameters& np = parameters::default_values())
{
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  namespace P = internal::parameterization;
  using Result = Patch_parameterization<K>;
  using Mesh = typename Result::Mesh;
  using Rvertex = typename Mesh::Vertex_index;
  const char* caller = "parameterize_patch";

  const auto summary = P::check_patch(tm, caller, options.map.weights, np);
  P::check_patch_options(options, caller);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);

  // The refined mesh R starts as a copy of the input, its outer boundary marked.
  P::Refined_mesh<K> r;
  const std::vector<Rvertex> to_r = P::copy_into_refined_mesh(
      tm, internal::vertex_point_map(tm, np), vim, CGAL::get_initialized_face_index_map(tm, np), r);
  const auto source_in = P::source_vertex_parameter(tm, options.mode, np, caller);
  const std::size_t outer = P::choose_outer_boundary(tm, summary, options, source_in, caller);
  P::mark_outer_boundary(tm, vim, summary.boundaries[outer].halfedges, to_r, r);
  const Rvertex source_r =
      source_in == boost::graph_traits<TriangleMesh>::null_vertex() ? Mesh::null_vertex() : to_r[get(vim, source_in)];

  Result result;
  const std::size_t initial_vertices = r.mesh.number_of_vertices();
  // One unit per map: k boundaries take k maps (k - 1 cuts); the last is reported by finish().
  internal::Progress_reporter progress(internal::progress_callback(np), summary.boundaries.size(), caller);
  const auto link_vertices = P::join_loops(r, options, source_r, summary.boundaries.size(), true, progress, result, caller);
  P::finish_patch_result(r, link_vertices, initial_vertices, result);
  progress.finish();
  return result;
}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_PATCH_PARAMETERIZATION_H
