// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_ATLAS_H
#define CGAL_SURFACE_MESH_ANALYSIS_ATLAS_H

/// \file atlas.h
/// The graph-based atlas of a segmented surface (thesis Section 4.7.2): every 0-genus patch of
/// a segmentation (a cone, cylinder or body: one, two, or three and more boundaries) is
/// parameterized by the k-boundary machinery of `patch_parameterization.h` (Propositions 15 and
/// 16), the charts are scaled to their surface area and packed into [0, 1]^2 without overlap,
/// and adjacent charts are sampled identically along the curves they share. The result is one
/// mesh with the UV of every face corner (the convention of `CGAL::Seam_mesh`), the chart and
/// the input face of every face, the adjacency of the charts (the arcs of the shape graph), and
/// the exact certification of every chart on its final packed coordinates.

#include <CGAL/Surface_mesh_analysis/Exception.h>
#include <CGAL/Surface_mesh_analysis/distortion.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/internal/atlas/assembly.h>
#include <CGAL/Surface_mesh_analysis/internal/atlas/patches.h>
#include <CGAL/Surface_mesh_analysis/internal/atlas/shared_boundaries.h>
#include <CGAL/Surface_mesh_analysis/patch_parameterization.h>
#include <CGAL/Surface_mesh_analysis/progress.h>
#include <CGAL/Surface_mesh_analysis/segmentation.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// Options of `parameterize_atlas()`.
struct Atlas_options
{
  /// How each patch is parameterized (`parameterize_patch()`): weights, border, links. Its
  /// `outer_boundary` names a boundary of one patch and must be left unset, and
  /// `Link_mode::source_point` (whose source vertex is one patch's) is not available.
  Patch_options patch;
  /// Empty space left between packed charts, as a fraction of the largest chart's size, in
  /// (0, 1]: the charts' UV boxes are then disjoint, which makes the packed map injective.
  double chart_gap = 0.02;
};

/// The result of `parameterize_atlas()`.
///
/// \tparam Kernel the kernel of the points of the meshes and of the UVs
template <class Kernel>
struct Atlas
{
  /// The type of `mesh` and `disks`.
  using Mesh = CGAL::Surface_mesh<typename Kernel::Point_3>;
  /// Edge of `mesh`.
  using edge_descriptor = typename Mesh::Edge_index;

  /// One chart: a patch of the segmentation, cut open into a disk and mapped.
  struct Chart
  {
    Patch_kind kind = Patch_kind::cone; ///< by its number of boundaries: 1 cone, 2 cylinder, more body
    std::size_t boundaries = 0;         ///< boundary curves of the patch
    std::size_t input_faces = 0;        ///< faces of the input in the patch
    std::size_t faces = 0;              ///< faces of the chart (the patch refined by its cuts)
    std::size_t first_face = 0;         ///< index in `mesh` and `disks` of its first face; its faces are consecutive
    std::size_t border_vertices = 0;    ///< vertices on the border of its disk
    std::size_t links = 0;              ///< link paths cutting it open (boundaries - 1)
    double cut_length = 0;              ///< 3D length of the links
    std::size_t fallback_links = 0;     ///< straight links replaced by Dijkstra paths (see `Patch_step`)
    std::size_t inserted_vertices = 0;  ///< vertices added by its own cuts and chord splits
    /// Vertices added on its boundary where a neighbouring chart's link ends, so that both sides
    /// of a shared boundary carry the same points.
    std::size_t shared_boundary_vertices = 0;
    std::array<double, 4> uv_box{{0, 0, 0, 0}}; ///< its packed UV bounding box: min u, min v, max u, max v
    Distortion_summary distortion;      ///< distortion of its packed map
    bool bijective = false;             ///< exact certification of its packed UVs (`certify_bijectivity()`)
    std::size_t flipped_faces = 0;      ///< UV triangles turning clockwise (exact)
    std::size_t degenerate_faces = 0;   ///< UV triangles of zero area (exact)
  };

  /// Two charts sharing boundary edges: an arc of the shape graph of Section 4.7.2.
  struct Adjacency
  {
    std::size_t first = 0;  ///< the chart of smaller index
    std::size_t second = 0; ///< the other chart
    std::size_t edges = 0;  ///< edges of `mesh` they share
    double length = 0;      ///< 3D length of those edges
  };

  /// The input refined by the cuts of the charts, with the charts glued along their shared
  /// boundaries (one vertex per point); faces chart after chart.
  Mesh mesh;
  /// UV of every face corner: `corner_uv[h]` is the UV of `target(h)` seen from `face(h)`, by
  /// halfedge index of `mesh`; (0, 0) on border halfedges.
  std::vector<typename Kernel::Point_2> corner_uv;
  std::vector<std::size_t> face_chart;  ///< chart of every face of `mesh` (= its patch id)
  std::vector<std::size_t> face_origin; ///< input face (index of the `face_index_map`) of every face of `mesh`
  /// The edges of `mesh` across which the UVs jump: boundaries between charts and the links
  /// that cut the charts open.
  std::vector<edge_descriptor> seam_edges;
  /// The charts as separate disks (the faces of `mesh`, same indices), one UV per vertex.
  Mesh disks;
  std::vector<typename Kernel::Point_2> disk_uv; ///< UV per vertex of `disks`
  std::vector<std::size_t> disk_to_mesh;        ///< vertex of `disks` -> vertex of `mesh`
  std::vector<Chart> charts;                    ///< one per patch, by patch id
  std::vector<Adjacency> adjacency;             ///< pairs of adjacent charts, sorted
  Distortion_summary distortion;                ///< of the whole map
  /// Every chart bijective and the charts' UV boxes pairwise disjoint (exact comparisons of the
  /// stored coordinates): the packed map is injective.
  bool bijective = false;
};

namespace internal {
namespace atlas {

/// The kind of a 0-genus patch by its number of boundaries.
inline Patch_kind patch_kind_of(std::size_t boundaries)
{
  return boundaries <= 1 ? Patch_kind::cone : boundaries == 2 ? Patch_kind::cylinder : Patch_kind::body;
}

// `source_vertex_given`: the `source_vertex` named parameter is in the call's `np`.
inline void check_atlas_options(const Atlas_options& options, bool source_vertex_given, const char* caller)
{
  if (!(options.chart_gap > 0 && options.chart_gap <= 1))
    throw_input_error(Error_kind::bad_parameter, caller, ": chart_gap = ", options.chart_gap,
                      " is not in (0, 1]; a positive gap keeps the charts apart");
  if (options.patch.mode == Link_mode::source_point || source_vertex_given)
    parameterization::throw_hinted_error(
        Error_kind::bad_parameter, "use Link_mode::bifurcations or no_bifurcations", caller,
        ": Link_mode::source_point and the source_vertex named parameter name a vertex of one patch");
  if (options.patch.outer_boundary != std::size_t(-1))
    throw_input_error(Error_kind::bad_parameter, caller,
                      ": Patch_options::outer_boundary names a boundary of one patch; leave it unset");
}

/// The patch id of every face (by face index) and the number of patches; every id in [0, k)
/// must have a face.
template <class TriangleMesh, class FacePatchMap, class FIM>
std::vector<std::size_t> read_patch_ids(const TriangleMesh& tm, const FacePatchMap& face_patch, FIM fim,
                                        std::size_t& k, const char* caller)
{
  using Value = typename boost::property_traits<FacePatchMap>::value_type;
  std::vector<std::size_t> patch_of(num_faces(tm));
  k = 0;
  for (auto f : faces(tm)) {
    const Value value = get(face_patch, f);
    if constexpr (std::is_signed<Value>::value)
      if (value < 0)
        throw_input_error(Error_kind::bad_parameter, caller, ": face ", get(fim, f), " has patch id ",
                          value, "; patch ids are 0, 1, ..., k - 1");
    if (std::size_t(value) >= num_faces(tm))
      throw_input_error(Error_kind::bad_parameter, caller, ": face ", get(fim, f), " has patch id ",
                        value, ", more than the number of faces; patch ids are 0, 1, ..., k - 1");
    patch_of[get(fim, f)] = std::size_t(value);
    k = (std::max)(k, std::size_t(value) + 1);
  }
  std::vector<char> used(k, 0);
  for (std::size_t p : patch_of)
    used[p] = 1;
  for (std::size_t p = 0; p < k; ++p)
    if (!used[p])
      throw_input_error(Error_kind::bad_parameter, caller, ": no face has patch id ", p, " but patch ",
                        k - 1, " exists; patch ids are 0, 1, ..., k - 1, each with at least one face");
  return patch_of;
}

/// Refuses a patch that is not connected, not of genus 0, or has no boundary.
template <class Point>
Topology_summary<CGAL::Surface_mesh<Point>> check_patch_topology(const Patch_mesh<Point>& patch,
                                                                  std::size_t p, const char* caller)
{
  auto summary = topology_summary(patch.mesh);
  if (summary.components.size() != 1)
    throw_input_error(Error_kind::wrong_topology, caller, ": patch ", p, " is not connected: its faces form ",
                      summary.components.size(), " components (joined through edges); every patch "
                      "must be one connected 0-genus surface with at least one boundary");
  if (summary.genus != 0 || summary.boundaries.empty())
    parameterization::throw_hinted_error(
        Error_kind::wrong_topology, "segment with segment_into_zero_genus_patches (segmentation.h)", caller,
        ": patch ", p, " has genus ", summary.genus, " and ", summary.boundaries.size(),
        " boundaries; an atlas needs 0-genus patches with at least one boundary");
  return summary;
}

/// Builds the glued mesh, the corner UVs, the disks and the face maps of the result from the
/// packed and certified charts.
template <class K, class Point>
void assemble_atlas(const std::vector<Chart_work<K>>& works, const std::vector<cut_graph::Mapped_chart<K>>& mapped,
                    const std::vector<Patch_mesh<Point>>& patches, std::size_t input_vertices, Atlas<K>& atlas)
{
  using Mesh = typename Atlas<K>::Mesh;
  auto& mesh = atlas.mesh;
  const auto welded = weld_vertices(works, patches, input_vertices, mesh);
  std::vector<std::pair<std::size_t, typename K::Point_2>> corners; // (glued halfedge, UV)
  std::vector<typename Mesh::Halfedge_index> link_halfedges; // on the links of the charts
  for (std::size_t c = 0; c < works.size(); ++c) {
    const auto& r = works[c].r;
    atlas.charts[c].first_face = mesh.number_of_faces();
    for (auto f : r.mesh.faces()) {
      std::vector<typename Mesh::Vertex_index> vs;
      for (auto v : CGAL::vertices_around_face(r.mesh.halfedge(f), r.mesh))
        vs.push_back(welded[c][std::size_t(v)]);
      const auto g = mesh.add_face(vs);
      if (g == Mesh::null_face())
        throw Internal_error("parameterize_atlas: the charts could not be glued back");
      atlas.face_chart.push_back(c);
      atlas.face_origin.push_back(patches[c].face_origin[r.origin[f]]);
      for (auto h : CGAL::halfedges_around_face(r.mesh.halfedge(f), r.mesh)) {
        const auto gh = mesh.halfedge(welded[c][std::size_t(r.mesh.source(h))], welded[c][std::size_t(r.mesh.target(h))]);
        corners.push_back({std::size_t(gh), mapped[c].uv[std::size_t(mapped[c].disk.corner_vertex[std::size_t(h)])]});
        if (r.seam[r.mesh.edge(h)])
          link_halfedges.push_back(gh);
      }
    }
    atlas.disks.join(mapped[c].disk.mesh);
    for (std::size_t i = 0; i < mapped[c].uv.size(); ++i) {
      atlas.disk_uv.push_back(mapped[c].uv[i]);
      atlas.disk_to_mesh.push_back(std::size_t(welded[c][std::size_t(mapped[c].disk.to_refined[i])]));
    }
  }
  atlas.corner_uv.assign(mesh.number_of_halfedges(), typename K::Point_2(0, 0));
  for (const auto& corner : corners)
    atlas.corner_uv[corner.first] = corner.second;
  // Seams: the links inside the charts and the boundaries between charts (the shape graph).
  std::vector<char> seam(mesh.number_of_edges(), 0);
  for (auto h : link_halfedges)
    seam[std::size_t(mesh.edge(h))] = 1;
  std::map<std::pair<std::size_t, std::size_t>, typename Atlas<K>::Adjacency> arcs;
  for (auto e : mesh.edges()) {
    if (mesh.is_border(e))
      continue;
    const std::size_t a = atlas.face_chart[std::size_t(mesh.face(mesh.halfedge(e, 0)))];
    const std::size_t b = atlas.face_chart[std::size_t(mesh.face(mesh.halfedge(e, 1)))];
    if (a != b) {
      seam[std::size_t(e)] = 1;
      auto& arc = arcs[{(std::min)(a, b), (std::max)(a, b)}];
      arc.first = (std::min)(a, b);
      arc.second = (std::max)(a, b);
      ++arc.edges;
      arc.length += std::sqrt(CGAL::to_double(
          CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1)))));
    }
    if (seam[std::size_t(e)])
      atlas.seam_edges.push_back(e);
  }
  for (const auto& arc : arcs)
    atlas.adjacency.push_back(arc.second);
}

} // namespace atlas
} // namespace internal

/// \name Graph-based atlas
/// @{

/// Parameterizes every patch of a segmentation of `tm` into 0-genus patches and packs the charts
/// into [0, 1]^2 (thesis Section 4.7.2). Each patch (the faces with one patch id) is copied into
/// a mesh of its own and mapped by `parameterize_patch()` with `options.patch` (Propositions 15
/// and 16: its boundaries joined by link paths into one, mapped onto a convex domain). Where a
/// link of one chart ends inside an edge it shares with another chart, that point is inserted
/// into the other chart too, so that both sides of every shared boundary are the same sequence
/// of 3D points. The charts are scaled to their surface area and packed in rows by the packing
/// of `parameterize_surface()`, and each is certified by `certify_bijectivity()` (exact
/// orientation of every UV triangle, simple border) on its final packed coordinates; the charts'
/// UV boxes are compared exactly.
///
/// A patch that touches itself at a vertex only is parameterized as if that vertex were split
/// (as `topology_summary()` counts it); in `mesh` the vertex is one again.
///
/// \ingroup PkgSmaSegmentation
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam FacePatchMap a readable face property map of `tm` with integer values (the patch id)
/// \smaTParamNP
/// \param tm an orientable manifold triangle mesh (not modified), any genus, closed or not; no
///        zero-area face unless `options.patch.map.weights` is `Weight_type::uniform`
/// \param face_patch the patch of every face, in [0, k), every id used; every patch connected
///        (through edges), of genus 0, with at least one boundary (as
///        `segment_into_zero_genus_patches()` makes them)
/// \param options the map of each patch and the gap between packed charts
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
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{an index of the faces of `tm` in [0\, `num_faces(tm)`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from `face_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///     \cgalParamExtra{`Atlas::face_origin` holds these indices}
///   \cgalParamNEnd
///   \smaParamCallbackExtra{the fraction of the patches parameterized; the maps of the patches do not report}
/// \cgalNamedParamsEnd
///
/// \returns the glued refined mesh with its corner UVs, the charts, their adjacency and their
///          certification; `Atlas::bijective` is false (and the charts say which) when a map
///          folds, as harmonic or conformal weights may
/// \complexity O(n) to split the patches, then `parameterize_patch()` on each patch, O(n log n)
///             to glue the charts back, O(k^2) for the k charts' boxes
/// \throws Invalid_input the kinds of `check_surface_mesh()` on `tm`; `wrong_topology` naming the
///         first patch that is not connected or not of genus 0 with a boundary, with its genus
///         and boundary count; `bad_parameter` for a negative or unused patch id, `chart_gap`
///         outside (0, 1], `Link_mode::source_point` or `outer_boundary` set, or the
///         `source_vertex` named parameter given;
///         the kinds of `parameterize_patch()` on a patch (prefixed with the patch id);
///         `Operation_cancelled` when the callback returns false
template <class TriangleMesh, class FacePatchMap, class NamedParameters = parameters::Default_named_parameters>
Atlas<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
parameterize_atlas(const TriangleMesh& tm, FacePatchMap face_patch, const Atlas_options& options = Atlas_options(),
                   const NamedParameters& np = parameters::default_values())
{
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  namespace A = internal::atlas;
  namespace C = internal::cut_graph;
  const char* caller = "parameterize_atlas";
  A::check_atlas_options(
      options, !parameters::is_default_parameter<NamedParameters, internal::source_vertex_t>::value, caller);
  Surface_requirements requirements;
  requirements.allow_degenerate_faces = options.patch.map.weights == Weight_type::uniform;
  internal::checked_topology_summary(tm, caller, requirements, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  std::size_t k = 0;
  const auto patch_of = A::read_patch_ids(tm, face_patch, fim, k, caller);
  const auto patches = A::split_patches<typename K::Point_3>(tm, patch_of, k, internal::vertex_point_map(tm, np),
                                                             vim, fim);
  Atlas<K> atlas;
  atlas.charts.resize(k);
  std::vector<std::size_t> boundaries(k);
  for (std::size_t p = 0; p < k; ++p) // every patch checked before any is mapped
    boundaries[p] = A::check_patch_topology(patches[p], p, caller).boundaries.size();

  internal::Progress_reporter progress(internal::progress_callback(np), k, caller);
  const Patch_options& patch_options = options.patch;
  std::vector<A::Chart_work<K>> works(k); // filled in place, never moved (see fill_chart_work)
  for (std::size_t p = 0; p < k; ++p) {
    auto mapped = [&] {
      try {
        return parameterize_patch(patches[p].mesh, patch_options);
      } catch (const Invalid_input& e) {
        throw e.prefixed(std::string(caller) + ": patch " + std::to_string(p) + ": ");
      }
    }();
    auto& chart = atlas.charts[p];
    chart.kind = A::patch_kind_of(boundaries[p]);
    chart.boundaries = boundaries[p];
    chart.input_faces = patches[p].mesh.number_of_faces();
    chart.links = mapped.links.size();
    chart.cut_length = mapped.cut_length;
    chart.fallback_links = mapped.fallback_links;
    chart.inserted_vertices = mapped.inserted_vertices;
    A::fill_chart_work(works[p], std::move(mapped), patches[p].mesh.number_of_vertices());
    progress.advance();
  }
  A::conform_shared_boundaries(works, patches);

  std::vector<C::Mapped_chart<K>> mapped;
  for (const auto& w : works)
    mapped.push_back(A::mapped_chart(w));
  C::pack_charts(mapped, options.chart_gap);
  atlas.bijective = true;
  for (std::size_t p = 0; p < k; ++p) {
    C::certify_chart(mapped[p]);
    const auto& c = mapped[p].chart;
    auto& chart = atlas.charts[p];
    chart.faces = c.faces;
    chart.border_vertices = c.border_vertices;
    chart.shared_boundary_vertices = works[p].inserted_on_shared;
    chart.uv_box = c.uv_box;
    chart.distortion = c.distortion;
    chart.bijective = c.bijective;
    chart.flipped_faces = c.flipped_faces;
    chart.degenerate_faces = c.degenerate_faces;
    atlas.bijective = atlas.bijective && c.bijective;
    for (std::size_t q = 0; q < p; ++q)
      atlas.bijective = atlas.bijective && C::boxes_disjoint(atlas.charts[q].uv_box, c.uv_box);
  }
  A::assemble_atlas(works, mapped, patches, num_vertices(tm), atlas);
  atlas.distortion = distortion_summary(atlas.disks, CGAL::make_property_map(atlas.disk_uv));
  progress.finish();
  return atlas;
}

/// Writes an atlas as Wavefront OBJ: the vertices of `Atlas::mesh` (`v`), one texture
/// coordinate per vertex of `Atlas::disks` (`vt`), and the faces chart by chart, each chart in a
/// group `g chart_<id>` (`f v/vt`), so that a vertex on a seam has one texture coordinate per
/// side. Coordinates are written with 17 significant digits (they read back bit for bit).
///
/// \ingroup PkgSmaSegmentation
/// \tparam Kernel the kernel of the atlas
/// \param out the output stream
/// \param atlas the atlas
/// \complexity O(n)
/// \throws nothing (stream errors are the stream's)
template <class Kernel>
void write_atlas_obj(std::ostream& out, const Atlas<Kernel>& atlas)
{
  const auto precision = out.precision(std::numeric_limits<double>::max_digits10);
  out << "# graph-based atlas: " << atlas.charts.size() << " charts; v: positions of the glued mesh, "
      << "vt: texture coordinates of the charts' disks, g chart_<id>: the faces of each chart\n";
  for (auto v : atlas.mesh.vertices())
    out << "v " << CGAL::to_double(atlas.mesh.point(v).x()) << " " << CGAL::to_double(atlas.mesh.point(v).y())
        << " " << CGAL::to_double(atlas.mesh.point(v).z()) << "\n";
  for (const auto& p : atlas.disk_uv)
    out << "vt " << CGAL::to_double(p.x()) << " " << CGAL::to_double(p.y()) << "\n";
  const auto& disks = atlas.disks;
  std::size_t chart = std::size_t(-1);
  for (auto f : disks.faces()) {
    if (atlas.face_chart[std::size_t(f)] != chart) {
      chart = atlas.face_chart[std::size_t(f)];
      out << "g chart_" << chart << "\n";
    }
    out << "f";
    for (auto v : CGAL::vertices_around_face(disks.halfedge(f), disks))
      out << " " << atlas.disk_to_mesh[std::size_t(v)] + 1 << "/" << std::size_t(v) + 1;
    out << "\n";
  }
  out.precision(precision);
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_ATLAS_H
