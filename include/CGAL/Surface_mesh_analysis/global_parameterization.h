// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_GLOBAL_PARAMETERIZATION_H
#define CGAL_SURFACE_MESH_ANALYSIS_GLOBAL_PARAMETERIZATION_H

/// \file global_parameterization.h
/// Global parameterization of orientable surfaces of any genus with any number of boundaries,
/// in one or several connected components (thesis Sections 4.8 and 4.9.2): each component is
/// cut open into a disk along a cut graph (`cut_graph.h`), the disk is mapped onto a convex
/// domain by a convex-combination map (`parameterize_disk()`), the charts are scaled to the
/// area of their surface and packed side by side into [0, 1]^2. UVs are per face corner (a
/// halfedge -> Point_2 map, the convention of `CGAL::Seam_mesh`): a vertex on the cut has one UV
/// per side. Every UV triangle is certified by the exact orientation predicate on the final
/// (packed) coordinates.

#include <CGAL/Surface_mesh_analysis/convex_combination_parameterization.h>
#include <CGAL/Surface_mesh_analysis/internal/property_map_checks.h>
#include <CGAL/Surface_mesh_analysis/cut_graph.h>
#include <CGAL/Surface_mesh_analysis/distortion.h>
#include <CGAL/Surface_mesh_analysis/internal/global_parameterization/schema_border.h>
#include <CGAL/Surface_mesh_analysis/polygonal_schema.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// The convex domain each chart (a component cut open into a disk) is mapped onto.
enum class Chart_domain {
  /// `Convex_combination_options::border` of `Global_parameterization_options::map` (the
  /// circle by default).
  border_shape,
  /// The chart's schema polygon (Section 4.9.2): a convex polygon inscribed in a circle, one
  /// corner per corner of the chart's polygonal schema (snapped to those border vertices unless
  /// an interior edge would have both ends on one side), its sides in proportion to the 3D
  /// lengths of the schema's sides (to their vertex counts with uniform spacing; the longest
  /// kept under 0.45 of the perimeter), so that the two copies of a cut side have one length in
  /// UV. A torus cut into a b a^-1 b^-1 is mapped onto the rectangle of its two loops. A schema
  /// of fewer than three sides (a sphere's a a^-1), or a map that the exact test does not
  /// certify, falls back to `border_shape` (`Surface_parameterization::Chart::schema_polygon`
  /// says which was used).
  schema_polygon,
  /// `schema_polygon` for the components of genus 0 and 1, `border_shape` for the others. On a
  /// torus the angles of the schema polygon (a b a^-1 b^-1: four corners, one vertex of 3D angle
  /// 2 pi) can match the surface's; for genus g >= 2 its corners carry an angle excess of
  /// 2 pi (2g - 2) in any case. Measured in doc/pages/global_parameterization.md.
  automatic
};

/// Options of `parameterize_surface()`.
struct Global_parameterization_options
{
  Cut_graph_options cut;          ///< how each component is cut open
  /// The map of each disk: weights, convex domain, border spacing, solver.
  /// `Border_shape::given` is not available here. `map.border` is the domain of the charts with
  /// `Chart_domain::border_shape`, and the fallback of the schema polygon.
  Convex_combination_options map;
  /// The domain of each chart: its schema polygon, `map.border`, or (the default) the schema
  /// polygon for genus 0 and 1 and `map.border` above.
  Chart_domain domain = Chart_domain::automatic;
  /// Empty space left between packed charts, as a fraction of the largest chart's size, in
  /// [0, 1].
  double chart_gap = 0.02;
  /// `Cut_method::reeb_meridians`: at most this many branches added to each component's cut to
  /// lower the stretch of its map (after Gu, Gortler and Hoppe's geometry images, 2002): the
  /// face that contributes most to the L² stretch gets the shortest path from one of its vertices
  /// to the cut, the disk is mapped again, and the branch is kept only if the normalised L²
  /// stretch falls; the rounds stop at the first that does not. Each branch is a slit from the
  /// disk's border, so the cut stays a cut graph (checked exactly); a branch whose map has more
  /// flipped or flat UV triangles, or cannot be made (no corner placement of a square border), is
  /// not taken. 0: the cut as computed. Only with the links that may branch (`Boundary_link::tree`,
  /// `patch_links` with `Link_mode::bifurcations`; the other links promise the schemas of
  /// Section 4.9.2, which a branch would change); the loops, the shortest-cut
  /// baseline, are left as they are. Cost: up to 3 disk solves per round.
  /// Numbers and the cause in doc/pages/global_parameterization.md ("Stretch branches").
  std::size_t stretch_branches = 8;
};

/// The result of `parameterize_surface()`.
///
/// \tparam Kernel the kernel of the points of the meshes and of the UVs
template <class Kernel>
struct Surface_parameterization
{
  /// The mesh type of `cut.mesh`.
  using Mesh = typename Cut_graph<Kernel>::Mesh;
  /// Halfedge of `cut.mesh`.
  using halfedge_descriptor = typename Mesh::Halfedge_index;

  /// One chart: a connected component cut open and mapped.
  struct Chart
  {
    std::size_t faces = 0;              ///< faces of the chart
    std::size_t border_vertices = 0;    ///< vertices on the boundary of its disk
    std::array<double, 4> uv_box{{0, 0, 0, 0}}; ///< its UV bounding box: min u, min v, max u, max v
    Distortion_summary distortion;      ///< distortion of its (packed) map
    std::string solver;                 ///< the linear solver used
    /// Mapped onto its schema polygon (`Chart_domain::schema_polygon`); false: onto
    /// `Convex_combination_options::border`.
    bool schema_polygon = false;
    bool bijective = false;             ///< exact certification of its packed UVs
    std::size_t flipped_faces = 0;      ///< UV triangles turning clockwise (exact)
    std::size_t degenerate_faces = 0;   ///< UV triangles of zero area (exact)
    /// The polygonal schema of the cut: the disk's boundary as sides and their identifications
    /// (Section 4.9.2); its glued topology is that of the component.
    Polygonal_schema schema;
    std::size_t canonical_sides = 0;    ///< sides of the canonical schema (4.31) of the component
  };

  /// The cut graph; its `mesh` is the parameterized mesh (the input, with the meridians
  /// inserted when `Cut_method::reeb_meridians` placed some).
  Cut_graph<Kernel> cut;
  /// UV of every face corner: `corner_uv[h]` is the UV of `target(h)` seen from `face(h)`, by
  /// halfedge index of `cut.mesh`; (0, 0) on border halfedges.
  std::vector<typename Kernel::Point_2> corner_uv;
  /// One chart per component, in the order of `cut.components`.
  std::vector<Chart> charts;
  /// The union of the cut-open disks, one component per chart, with `disk_uv` per vertex: the
  /// same map as `corner_uv`, as a mesh with one UV per vertex (what an OBJ writer or a CGAL
  /// parameterizer of a disk wants).
  Mesh disks;
  std::vector<typename Kernel::Point_2> disk_uv;  ///< UV per vertex of `disks`
  std::vector<std::size_t> disk_to_mesh;         ///< vertex of `disks` -> vertex of `cut.mesh`
  Distortion_summary distortion;                 ///< of the whole map
  /// Every chart bijective and the charts' boxes disjoint: the map is injective.
  bool bijective = false;
};

namespace internal {
namespace cut_graph {

template <class K>
struct Mapped_chart
{
  parameterization::Cut_mesh<K> disk;
  std::vector<typename K::Point_2> uv; ///< per disk vertex
  typename Surface_parameterization<K>::Chart chart;
};

/// Maps the disk of one component onto its schema polygon (see `Chart_domain`) or, otherwise
/// or when that fails, with `parameterize_disk()` onto `options.map.border` (the disk moves
/// into the chart); the solve reports to `callback`.
template <class K>
Mapped_chart<K> map_component(Component_cut<K>& c, const Global_parameterization_options& options,
                              const Progress_callback& callback = Progress_callback())
{
  Mapped_chart<K> m;
  m.disk = std::move(c.disk);
  m.chart.faces = m.disk.mesh.number_of_faces();
  m.chart.schema = chart_schema(c, m);
  m.chart.canonical_sides = canonical_schema(m.chart.schema).sides.size();
  const bool schema_domain = options.domain == Chart_domain::schema_polygon ||
                             (options.domain == Chart_domain::automatic && c.record.genus <= 1);
  m.chart.schema_polygon = schema_domain && global_parameterization::map_onto_schema_polygon<K>(
                               m.disk.mesh, m.chart.schema, options.map, m.uv, m.chart.solver, callback);
  if (m.chart.schema_polygon) {
    for (auto v : m.disk.mesh.vertices())
      m.chart.border_vertices += m.disk.mesh.is_border(v) ? 1 : 0;
    return m;
  }
  m.uv.assign(m.disk.mesh.number_of_vertices(), typename K::Point_2(0, 0));
  auto uv_map = CGAL::make_property_map(m.uv);
  const auto report = parameterize_disk(m.disk.mesh, uv_map, options.map, parameters::callback(callback));
  m.chart.border_vertices = report.border_vertices;
  m.chart.solver = report.solver;
  return m;
}

/// The normalised L² stretch of a mapped chart and the disk vertices off its border whose faces
/// contribute most to it (largest sum of area × stretch² over the faces around them), at most
/// `count` of them, the worst first (an infinite stretch, a flat UV triangle, ranks first).
template <class K>
std::pair<double, std::vector<std::size_t>> chart_stretch(const Mapped_chart<K>& m, std::size_t count,
                                                          std::size_t& flipped)
{
  const auto& dm = m.disk.mesh;
  std::vector<Face_distortion> per_face(dm.number_of_faces());
  const Distortion_summary s =
      measure_distortion(dm, CGAL::make_property_map(m.uv), CGAL::make_property_map(per_face));
  flipped = s.flipped_faces + s.degenerate_uv_faces;
  std::vector<double> star(dm.number_of_vertices(), 0.);
  for (auto f : dm.faces()) {
    const Face_distortion& d = per_face[std::size_t(f)];
    if (d.degenerate_3d)
      continue;
    const double value = d.area_3d * d.stretch_L2 * d.stretch_L2;
    for (auto v : CGAL::vertices_around_face(dm.halfedge(f), dm))
      star[std::size_t(v)] += value;
  }
  std::vector<std::size_t> inner;
  for (auto v : dm.vertices())
    if (!dm.is_border(v))
      inner.push_back(std::size_t(v));
  count = (std::min)(count, inner.size());
  std::partial_sort(inner.begin(), inner.begin() + std::ptrdiff_t(count), inner.end(),
                    [&](std::size_t a, std::size_t b) { return star[a] > star[b] || (star[a] == star[b] && a < b); });
  inner.resize(count);
  const double stretch = std::isfinite(s.normalized_stretch_L2) ? s.normalized_stretch_L2
                                                                : std::numeric_limits<double>::max();
  return {stretch, inner};
}

/// Maps the disk of one component; for the Reeb method, then adds up to
/// `options.stretch_branches` branches to its cut while each lowers the L² stretch (see
/// `Global_parameterization_options::stretch_branches`). `c` gets the final cut. The first map
/// reports to `callback`, the branch trials do not.
template <class K>
Mapped_chart<K> map_component_with_branches(Component_cut<K>& c, const Global_parameterization_options& options,
                                            const Progress_callback& callback = Progress_callback())
{
  constexpr std::size_t tries = 3; // branch ends tried per round
  const std::vector<char> first_cut = c.cut;
  Mapped_chart<K> best = map_component(c, options, callback);
  const bool branching_links = options.cut.link == Boundary_link::tree ||
                               (options.cut.link == Boundary_link::patch_links &&
                                options.cut.patch_links.mode == Link_mode::bifurcations);
  if (c.record.method != Cut_method::reeb_meridians || options.stretch_branches == 0 ||
      !branching_links) // the other links promise a schema without branches
    return best;
  std::size_t best_flipped = 0;
  auto [best_stretch, worst] = chart_stretch(best, tries, best_flipped);
  const std::vector<double> length = edge_lengths(c.mesh);
  std::vector<char> best_cut = c.cut;
  for (std::size_t round = 0; round < options.stretch_branches; ++round) {
    std::optional<Mapped_chart<K>> chosen;
    std::vector<char> chosen_cut;
    double chosen_stretch = best_stretch;
    std::vector<std::size_t> chosen_worst;
    std::size_t chosen_flipped = best_flipped;
    std::vector<typename CGAL::Surface_mesh<typename K::Point_3>::Vertex_index> ends;
    for (std::size_t v : worst)
      ends.push_back(best.disk.to_refined[v]);
    for (const auto target : ends) {
      std::vector<char> cut = best_cut;
      if (!add_shortest_branch(c.mesh, length, cut, target) || cut == best_cut)
        continue;
      c.cut = cut;
      c.disk = cut_along<K>(c.mesh, c.cut);
      if (!is_one_disk(c.disk))
        continue; // cannot happen (a slit from the border); never returned
      std::optional<Mapped_chart<K>> trial;
      try {
        trial = map_component(c, options);
      } catch (const Invalid_input&) {
        continue; // e.g. no corner placement of a square border: the branch is not taken
      }
      std::size_t flipped = 0;
      auto [stretch, trial_worst] = chart_stretch(*trial, tries, flipped);
      if (stretch < chosen_stretch && flipped <= best_flipped) {
        chosen = std::move(trial);
        chosen_cut = std::move(cut);
        chosen_flipped = flipped;
        chosen_stretch = stretch;
        chosen_worst = std::move(trial_worst);
      }
    }
    if (!chosen)
      break;
    best = std::move(*chosen);
    best_cut = std::move(chosen_cut);
    best_stretch = chosen_stretch;
    worst = std::move(chosen_worst);
    best_flipped = chosen_flipped;
    ++c.record.stretch_branches;
  }
  c.cut = best_cut;
  if (c.cut != first_cut) {
    c.record.length = 0;
    for (std::size_t e = 0; e < c.cut.size(); ++e)
      if (c.cut[e])
        c.record.length += length[e];
  }
  return best; // its schema was computed with its own cut, best_cut
}

/// The schema of a chart: the disk's boundary cycle, each edge glued to the other copy of its
/// cut edge, or a border edge of the component.
template <class K>
Polygonal_schema chart_schema(const Component_cut<K>& c, const Mapped_chart<K>& m)
{
  const auto boundaries = topology_summary(m.disk.mesh).boundaries;
  const auto& cycle = boundaries.front().halfedges;
  std::vector<std::size_t> twin(cycle.size(), Polygonal_schema::npos);
  std::vector<std::size_t> first_copy(c.mesh.number_of_edges(), npos);
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    const auto a = m.disk.to_refined[std::size_t(m.disk.mesh.source(cycle[i]))];
    const auto b = m.disk.to_refined[std::size_t(m.disk.mesh.target(cycle[i]))];
    const std::size_t e = std::size_t(c.mesh.edge(c.mesh.halfedge(a, b)));
    if (!c.cut[e])
      continue;
    if (first_copy[e] == npos) {
      first_copy[e] = i;
    } else {
      twin[i] = first_copy[e];
      twin[first_copy[e]] = i;
    }
  }
  return polygonal_schema(twin);
}

/// Scales every chart to the area of its surface and packs the charts in rows (tallest first),
/// then scales the whole into [0, 1]^2. Scale factors are powers of two, so that only the
/// translations round.
template <class K>
void pack_charts(std::vector<Mapped_chart<K>>& charts, double gap)
{
  struct Box { double x0, y0, x1, y1; };
  std::vector<Box> boxes;
  for (auto& m : charts) {
    double area_uv = 0, area_3d = 0;
    for (auto f : m.disk.mesh.faces()) {
      const auto h = m.disk.mesh.halfedge(f);
      const auto a = m.disk.mesh.source(h), b = m.disk.mesh.target(h), c = m.disk.mesh.target(m.disk.mesh.next(h));
      area_uv += std::abs(CGAL::to_double(CGAL::area(m.uv[std::size_t(a)], m.uv[std::size_t(b)], m.uv[std::size_t(c)])));
      area_3d += std::sqrt(CGAL::to_double(CGAL::squared_area(m.disk.mesh.point(a), m.disk.mesh.point(b), m.disk.mesh.point(c))));
    }
    const double s = area_uv > 0 && area_3d > 0 ? std::exp2(std::round(0.5 * std::log2(area_3d / area_uv))) : 1.;
    Box box{HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (auto& p : m.uv) {
      p = typename K::Point_2(p.x() * s, p.y() * s);
      box = {(std::min)(box.x0, CGAL::to_double(p.x())), (std::min)(box.y0, CGAL::to_double(p.y())),
             (std::max)(box.x1, CGAL::to_double(p.x())), (std::max)(box.y1, CGAL::to_double(p.y()))};
    }
    boxes.push_back(box);
  }
  // Rows of charts, tallest first, rows about as wide as the square root of the total area.
  std::vector<std::size_t> order(charts.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return boxes[a].y1 - boxes[a].y0 > boxes[b].y1 - boxes[b].y0;
  });
  double total = 0, largest = 0;
  for (const Box& b : boxes) {
    total += (b.x1 - b.x0) * (b.y1 - b.y0);
    largest = (std::max)({largest, b.x1 - b.x0, b.y1 - b.y0});
  }
  const double spacing = gap * largest, row_width = (std::max)(std::sqrt(total), largest);
  std::vector<std::array<double, 2>> offset(charts.size());
  double x = 0, y = 0, row_height = 0, width = 0;
  for (std::size_t k : order) {
    const double w = boxes[k].x1 - boxes[k].x0, h = boxes[k].y1 - boxes[k].y0;
    if (x > 0 && x + w > row_width) {
      x = 0;
      y += row_height + spacing;
      row_height = 0;
    }
    offset[k] = {x - boxes[k].x0, y - boxes[k].y0};
    x += w + spacing;
    width = (std::max)(width, x - spacing);
    row_height = (std::max)(row_height, h);
  }
  const double extent = (std::max)(width, y + row_height);
  const double s = extent > 0 ? std::exp2(-std::ceil(std::log2(extent))) : 1.;
  for (std::size_t k = 0; k < charts.size(); ++k)
    for (auto& p : charts[k].uv)
      p = typename K::Point_2((CGAL::to_double(p.x()) + offset[k][0]) * s,
                              (CGAL::to_double(p.y()) + offset[k][1]) * s);
}

/// Certifies and measures a packed chart.
template <class K>
void certify_chart(Mapped_chart<K>& m)
{
  auto uv_map = CGAL::make_property_map(m.uv);
  const auto certification = certify_bijectivity(m.disk.mesh, uv_map);
  m.chart.bijective = certification.bijective;
  m.chart.flipped_faces = certification.negative_faces;
  m.chart.degenerate_faces = certification.degenerate_faces;
  m.chart.distortion = distortion_summary(m.disk.mesh, uv_map);
  m.chart.uv_box = {HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const auto& p : m.uv)
    m.chart.uv_box = {(std::min)(m.chart.uv_box[0], CGAL::to_double(p.x())),
                      (std::min)(m.chart.uv_box[1], CGAL::to_double(p.y())),
                      (std::max)(m.chart.uv_box[2], CGAL::to_double(p.x())),
                      (std::max)(m.chart.uv_box[3], CGAL::to_double(p.y()))};
}

inline bool boxes_disjoint(const std::array<double, 4>& a, const std::array<double, 4>& b)
{
  return a[2] < b[0] || b[2] < a[0] || a[3] < b[1] || b[3] < a[1];
}

} // namespace cut_graph
} // namespace internal

/// \name Global parameterization
/// @{

/// Parameterizes every connected component of `tm`, of any genus and with any number of
/// boundaries: cut into a disk (`compute_cut_graph()` with `options.cut`), convex-combination
/// map of the disk (`parameterize_disk()` with `options.map`), charts packed into [0, 1]^2.
///
/// \ingroup PkgSmaCutGraph
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm an orientable manifold triangle mesh (not modified); no zero-area face unless
///        `options.map.weights` is `Weight_type::uniform`
/// \param options cut, map and packing options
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
///   \smaParamCallbackExtra{component k of K spans [k/K\, (k+1)/K]\, reported by the solve of its map (`parameterize_disk()`); the stretch branches do not report}
/// \cgalNamedParamsEnd
///
/// \returns the cut graph, the UV of every corner, the charts and their certification
/// \complexity the cut graph, then one sparse solve per component (see `parameterize_disk()`)
/// \throws Invalid_input the kinds of `compute_cut_graph()` and `parameterize_disk()`;
///         `bad_parameter` for `Border_shape::given` or `chart_gap` outside [0, 1];
///         `Operation_cancelled` when the callback returns false
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Surface_parameterization<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
parameterize_surface(const TriangleMesh& tm,
                     const Global_parameterization_options& options = Global_parameterization_options(),
                     const NamedParameters& np = parameters::default_values())
{
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Vertex = typename Surface_parameterization<K>::Mesh::Vertex_index;
  using Size = typename Surface_parameterization<K>::Mesh::size_type;
  namespace C = internal::cut_graph;
  const char* caller = "parameterize_surface";
  if (options.map.border == Border_shape::given)
    internal::throw_input_error(Error_kind::bad_parameter, caller,
                                ": Border_shape::given is not available for a global parameterization");
  if (!(options.chart_gap >= 0 && options.chart_gap <= 1))
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": chart_gap = ",
                                options.chart_gap, " is not in [0, 1]");
  Surface_requirements requirements;
  requirements.allow_degenerate_faces = options.map.weights == Weight_type::uniform;
  internal::checked_topology_summary(tm, caller, requirements, np);
  C::check_cut_options(options.cut, num_vertices(tm), caller);
  const auto parts = C::split_components<typename K::Point_3>(
      tm, internal::vertex_point_map(tm, np), CGAL::get_initialized_vertex_index_map(tm, np),
      CGAL::get_initialized_face_index_map(tm, np));

  Surface_parameterization<K> result;
  std::vector<C::Component_cut<K>> cuts;
  std::vector<C::Mapped_chart<K>> charts;
  const Progress_callback callback = internal::progress_callback(np);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    cuts.push_back(C::cut_component<K>(parts[k], options.cut, k));
    const double count = double(parts.size());
    charts.push_back(C::map_component_with_branches(cuts.back(), options,
                                                    internal::rescaled(callback, k / count, (k + 1) / count)));
    C::append_cut(result.cut, cuts.back(), parts[k]);
  }
  C::pack_charts(charts, options.chart_gap);

  auto& mesh = result.cut.mesh;
  result.corner_uv.assign(mesh.number_of_halfedges(), typename K::Point_2(0, 0));
  std::size_t vertex_offset = 0;
  result.bijective = true;
  for (std::size_t k = 0; k < charts.size(); ++k) {
    auto& m = charts[k];
    C::certify_chart(m);
    const auto& cm = cuts[k].mesh;
    const auto shifted = [&](Vertex v) { return Vertex(Size(std::size_t(v) + vertex_offset)); };
    for (auto h : cm.halfedges())
      if (!cm.is_border(h))
        result.corner_uv[std::size_t(mesh.halfedge(shifted(cm.source(h)), shifted(cm.target(h))))] =
            m.uv[std::size_t(m.disk.corner_vertex[std::size_t(h)])];
    result.disks.join(m.disk.mesh);
    for (std::size_t i = 0; i < m.uv.size(); ++i) {
      result.disk_uv.push_back(m.uv[i]);
      result.disk_to_mesh.push_back(std::size_t(m.disk.to_refined[i]) + vertex_offset);
    }
    vertex_offset += cm.number_of_vertices();
    result.bijective = result.bijective && m.chart.bijective;
    for (std::size_t j = 0; j < k; ++j)
      result.bijective = result.bijective && C::boxes_disjoint(charts[j].chart.uv_box, m.chart.uv_box);
    result.charts.push_back(m.chart);
  }
  result.distortion = distortion_summary(result.disks, CGAL::make_property_map(result.disk_uv));
  return result;
}


/// `parameterize_surface()` written onto the user's own mesh, in the maps `CGAL::Seam_mesh`
/// takes: the UV of every face corner of `tm` in `uv_map` (`uv_map[h]` is the UV of
/// `target(h)` seen from `face(h)`), the cut edges in `seam_edges`, their vertices in
/// `seam_vertices`. Only the cuts that create no vertex can be written onto `tm`:
/// `options.cut.method` must be `Cut_method::shortest_loops`.
///
/// \ingroup PkgSmaCutGraph
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam HalfedgeUVMap writable halfedge property map of `tm`, value type the kernel's `Point_2`
/// \tparam SeamEdgeMap writable edge property map of `tm`, value type `bool` (set to true on the cut)
/// \tparam SeamVertexMap writable vertex property map of `tm`, value type `bool`
/// \smaTParamNP
/// \param tm an orientable manifold triangle mesh (not modified)
/// \param uv_map receives the UV of every face corner
/// \param seam_edges receives true on the cut edges
/// \param seam_vertices receives true on the vertices of the cut
/// \param options as for `parameterize_surface()`, with `Cut_method::shortest_loops`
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
///   \smaParamCallbackExtra{as for `parameterize_surface()`}
/// \cgalNamedParamsEnd
///
/// \returns the result of `parameterize_surface(tm, options, np)`, whose mesh has the vertices of
///          `tm` (see `Cut_graph::vertex_origin`)
/// \throws Invalid_input as `parameterize_surface()`; `bad_parameter` for the Reeb method
template <class TriangleMesh, class HalfedgeUVMap, class SeamEdgeMap, class SeamVertexMap,
          class NamedParameters = parameters::Default_named_parameters>
Surface_parameterization<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
parameterize_surface(const TriangleMesh& tm, HalfedgeUVMap uv_map, SeamEdgeMap seam_edges,
                     SeamVertexMap seam_vertices,
                     const Global_parameterization_options& options = Global_parameterization_options(),
                     const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::is_kernel_point_2<internal::map_value_t<HalfedgeUVMap>>::value,
                "parameterize_surface: the UV map must be a halfedge property map whose value type is the "
                "Point_2 of a CGAL kernel (e.g. Epick::Point_2), not std::array<double, 2> or a pair");
  static_assert(std::is_convertible<bool, internal::map_value_t<SeamEdgeMap>>::value,
                "parameterize_surface: the seam edge map must be a writable edge property map of bool");
  static_assert(std::is_convertible<bool, internal::map_value_t<SeamVertexMap>>::value,
                "parameterize_surface: the seam vertex map must be a writable vertex property map of bool");
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Mesh = typename Surface_parameterization<K>::Mesh;
  if (options.cut.method != Cut_method::shortest_loops)
    internal::throw_input_error(Error_kind::bad_parameter, "parameterize_surface: the Reeb meridians "
                                "insert vertices, so their UVs cannot be written onto the input mesh; "
                                "use parameterize_surface(tm, options) and its cut.mesh");
  auto result = parameterize_surface(tm, options, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const Mesh& m = result.cut.mesh;
  std::vector<typename Mesh::Vertex_index> in_result(num_vertices(tm), Mesh::null_vertex());
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> in_input(m.number_of_vertices());
  for (auto v : m.vertices())
    in_result[result.cut.vertex_origin[std::size_t(v)]] = v;
  for (auto v : vertices(tm))
    if (in_result[get(vim, v)] != Mesh::null_vertex())
      in_input[std::size_t(in_result[get(vim, v)])] = v;
  for (auto f : faces(tm))
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const auto mh = m.halfedge(in_result[get(vim, source(h, tm))], in_result[get(vim, target(h, tm))]);
      put(uv_map, h, result.corner_uv[std::size_t(mh)]);
    }
  for (auto e : result.cut.cut_edges) {
    const auto a = in_input[std::size_t(m.vertex(e, 0))], b = in_input[std::size_t(m.vertex(e, 1))];
    put(seam_edges, edge(halfedge(a, b, tm).first, tm), true);
    put(seam_vertices, a, true);
    put(seam_vertices, b, true);
  }
  return result;
}

/// What `parameterize_in_convex_hull()` did. Every count is an exact predicate on the output.
struct Convex_hull_embedding_report
{
  std::size_t hull_vertices = 0;      ///< mesh vertices that are vertices of the convex hull (fixed)
  std::size_t free_vertices = 0;      ///< vertices placed by the convex-combination map
  std::size_t hull_faces = 0;         ///< triangles of the convex hull
  std::size_t outside_hull = 0;       ///< output points strictly outside the hull (Prop. 17: 0)
  std::size_t degenerate_faces = 0;   ///< output triangles with collinear corners
};

namespace internal {
namespace parameterization {

/// Output points strictly outside the convex hull `hull` (outward oriented): for some facet,
/// orientation(facet, q) is positive.
template <class Point, class Hull>
std::size_t count_outside(const std::vector<Point>& points, const Hull& hull)
{
  std::size_t outside = 0;
  for (const Point& q : points)
    for (auto f : hull.faces()) {
      const auto h = hull.halfedge(f);
      if (CGAL::orientation(hull.point(hull.source(h)), hull.point(hull.target(h)),
                            hull.point(hull.target(hull.next(h))), q) == CGAL::POSITIVE) {
        ++outside;
        break;
      }
    }
  return outside;
}

} // namespace parameterization
} // namespace internal

/// Proposition 17, the 3D parameterization (Section 4.8.1, Figures 4.16–4.18): a surface of
/// any genus is embedded onto a domain inside its convex hull by a convex-combination map
/// whose fixed "border" is the set of mesh vertices that are vertices of the hull: each of them
/// keeps its position, every other vertex becomes the combination of its neighbours with the
/// weights of `options.weights`. With positive weights, every output point lies in the hull
/// (the proof of Prop. 17); the mesh is its own image exactly when it is convex.
///
/// \ingroup PkgSmaCutGraph
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexPointMap writable vertex property map whose value type is the kernel's `Point_3`
/// \smaTParamNP
/// \param tm a manifold triangle mesh, any genus, boundaries allowed, every component with at
///        least one hull vertex (not modified); no zero-area face unless uniform weights
/// \param output receives the embedded position of every vertex
/// \param options the weights (`border`, `spacing`, `polygon` are not used)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the counts, with the exact checks of the output: points outside the hull,
///          degenerate triangles
/// \complexity the convex hull (O(n log n)), two sparse solves, and O(n h) for the inside test
///             over the h hull facets
/// \throws Invalid_input the kinds of `check_surface_mesh()`; `bad_parameter` when a component
///         has no hull vertex (nothing fixes it), and the kinds of the solve of
///         `parameterize_disk()`
template <class TriangleMesh, class VertexPointMap,
          class NamedParameters = parameters::Default_named_parameters>
Convex_hull_embedding_report
parameterize_in_convex_hull(const TriangleMesh& tm, VertexPointMap output,
                            const Convex_combination_options& options = Convex_combination_options(),
                            const NamedParameters& np = parameters::default_values())
{
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Point = typename K::Point_3;
  namespace P = internal::parameterization;
  const char* caller = "parameterize_in_convex_hull";
  Surface_requirements requirements;
  requirements.allow_degenerate_faces = options.weights == Weight_type::uniform;
  internal::checked_topology_summary(tm, caller, requirements, np);
  auto vpm = internal::vertex_point_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const std::size_t n = num_vertices(tm);
  std::vector<Point> points(n);
  for (auto v : vertices(tm))
    points[get(vim, v)] = Point(get(vpm, v));
  CGAL::Surface_mesh<Point> hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  std::vector<char> fixed(n, 0);
  {
    std::vector<Point> corners(hull.points().begin(), hull.points().end());
    std::sort(corners.begin(), corners.end());
    for (std::size_t i = 0; i < n; ++i)
      fixed[i] = std::binary_search(corners.begin(), corners.end(), points[i]) ? 1 : 0;
  }
  Convex_hull_embedding_report report;
  report.hull_faces = hull.number_of_faces();
  for (char f : fixed)
    report.hull_vertices += f ? 1 : 0;
  report.free_vertices = n - report.hull_vertices;
  {
    auto fim = CGAL::get_initialized_face_index_map(tm, np);
    std::vector<std::size_t> component(num_faces(tm));
    std::vector<char> anchored(internal::label_face_components(tm, fim, component), 0);
    for (auto f : faces(tm))
      for (auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
        anchored[component[get(fim, f)]] |= fixed[get(vim, v)];
    for (std::size_t k = 0; k < anchored.size(); ++k)
      if (!anchored[k])
        internal::throw_input_error(Error_kind::bad_parameter, caller, ": connected component ", k,
                                    " has no vertex on the convex hull of the mesh, so nothing fixes it");
  }
  // the solves: (x, y), then (z, 0)
  std::vector<P::Uv> xy(n, P::Uv{0., 0.}), z0(n, P::Uv{0., 0.});
  for (std::size_t i = 0; i < n; ++i) {
    xy[i] = P::Uv{CGAL::to_double(points[i].x()), CGAL::to_double(points[i].y())};
    z0[i] = P::Uv{CGAL::to_double(points[i].z()), 0.};
  }
  P::solve_convex_combination(tm, vpm, vim, fixed, xy, options, caller);
  P::solve_convex_combination(tm, vpm, vim, fixed, z0, options, caller);
  std::vector<Point> embedded(n);
  for (auto v : vertices(tm)) {
    const std::size_t i = get(vim, v);
    embedded[i] = fixed[i] ? points[i] : Point(xy[i][0], xy[i][1], z0[i][0]);
    put(output, v, embedded[i]);
  }
  report.outside_hull = P::count_outside(embedded, hull);
  for (auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    if (CGAL::collinear(embedded[get(vim, source(h, tm))], embedded[get(vim, target(h, tm))],
                        embedded[get(vim, target(next(h, tm), tm))]))
      ++report.degenerate_faces;
  }
  return report;
}

/// @}

namespace internal {

/// `parameterize_surface()` onto the square and, when no square border fits (its refusal is a
/// `bad_parameter`, kept in `square_failure`), onto the circle; other refusals are thrown. The
/// circle's progress continues from where the square's stopped, so it never goes back.
template <class TriangleMesh, class NamedParameters>
auto parameterize_on_square_else_circle(const TriangleMesh& tm, Global_parameterization_options options,
                                        const NamedParameters& np, std::string& square_failure)
{
  const Progress_callback callback = progress_callback(np);
  double reached = 0;
  const Progress_callback tracked = callback ? Progress_callback([&](double f) {
    reached = f;
    return callback(f);
  })
                                             : Progress_callback();
  options.map.border = Border_shape::square;
  try {
    return parameterize_surface(tm, options, np.callback(tracked));
  } catch (const Invalid_input& e) {
    if (e.kind() != Error_kind::bad_parameter)
      throw; // the mesh itself is refused: the circle would be too
    square_failure = e.reason();
  }
  options.map.border = Border_shape::circle;
  return parameterize_surface(tm, options, np.callback(rescaled(callback, reached, 1)));
}

} // namespace internal

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_GLOBAL_PARAMETERIZATION_H
