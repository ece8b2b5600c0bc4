// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_SEGMENTATION_H
#define CGAL_SURFACE_MESH_ANALYSIS_SEGMENTATION_H

/// \file segmentation.h
/// Segmentation of a surface into 0-genus patches (thesis, Section 4.6): cones (one boundary),
/// cylinders (two) and bodies (three or more), the input of the graph-based atlas (`atlas.h`).

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>
#include <CGAL/Surface_mesh_analysis/internal/segmentation/adaptive.h>
#include <CGAL/Surface_mesh_analysis/internal/segmentation/zero_genus.h>
#include <CGAL/Surface_mesh_analysis/plumber.h>
#include <CGAL/Surface_mesh_analysis/progress.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// The kind of a 0-genus patch, by its number of boundary curves.
enum class Patch_kind {
  cone,     ///< one boundary curve (a disk)
  cylinder, ///< two boundary curves (an annulus)
  body      ///< three or more boundary curves
};

/// The name of a patch kind as reports write it.
/// \ingroup PkgSmaSegmentation
/// \param kind the kind
/// \returns "cone", "cylinder" or "body"
inline const char* patch_kind_name(Patch_kind kind)
{
  switch (kind) {
    case Patch_kind::cone: return "cone";
    case Patch_kind::cylinder: return "cylinder";
    default: return "body";
  }
}

/// How `segment_into_zero_genus_patches()` segments.
enum class Segmentation_method {
  reeb,        ///< the extended Reeb graph of a scalar field (Section 4.6.1)
  adaptive,    ///< adaptive refinement by stretch or multi-scale curvature (Section 4.6.2)
  plumber,     ///< Plumber's tubes, caps and bodies, made 0-genus (Section 4.6.3)
  persistence, ///< the persistence voting of blowing bubbles, made 0-genus (Section 4.6.3)
  curvature    ///< the multi-scale curvature segmentation, made 0-genus (Section 4.6.3)
};

/// A segmentation into 0-genus patches of a refined copy of the input mesh (the patch boundaries
/// are closed curves of `mesh`: iso-contours inserted exactly, or edges of the input).
/// \tparam Kernel the kernel of the points of `mesh`
template <class Kernel>
struct Zero_genus_segmentation
{
  /// The mesh the patches are made of: the input, refined where curves were inserted.
  CGAL::Surface_mesh<typename Kernel::Point_3> mesh;
  /// The patch of each face index of `mesh`, in [0, `patch_kind.size()`).
  std::vector<std::size_t> face_patch;
  /// The input face (index of the input's `face_index_map`) each face index of `mesh` lies in.
  std::vector<std::size_t> face_origin;
  /// The kind of each patch.
  std::vector<Patch_kind> patch_kind;
  /// The number of boundary curves of each patch (≥ 1: a closed component is always cut).
  std::vector<std::size_t> patch_boundaries;
  /// The scalar field of the options at each vertex index of `mesh` (interpolated linearly at
  /// the vertices the refinement created); all zero for the methods that use no field.
  std::vector<double> field;
  /// Patches the 0-genus stop criterion split by a Reeb segmentation restricted to them.
  std::size_t zero_genus_splits = 0;
  /// Vertices where a patch pinched (its faces formed two or more fans), repaired by refining
  /// their star (see `make_zero_genus()`).
  std::size_t pinch_repairs = 0;
  /// Faces made patches of their own because no restricted Reeb segmentation could cut the
  /// patch they were in (a last resort; 0 in every case we have met).
  std::size_t face_patches = 0;
  /// `adaptive`: the contours inserted by the refinement (one per round).
  std::size_t refinements = 0;
  /// `adaptive`: true when every patch meets the threshold at the end; false when the bound on
  /// refinements was reached first, or a patch above the threshold could not be cut further.
  bool threshold_met = true;
};

/// The measure of a patch that the adaptive refinement (Section 4.6.2) compares with its
/// threshold.
enum class Adaptive_criterion {
  stretch_L2,   ///< normalized L2 stretch (4.23) of the patch's map (Proposition 15), ≥ 1
  stretch_Linf, ///< normalized Linf stretch (4.23) of that map, ≥ 1
  curvature     ///< multi-scale curvature: the largest mean over the radii of |L − 2π| / 2π at its vertices
};

/// The field of the Reeb segmentation (and of the split of closed patches by the stop
/// criterion), as `scalar_fields.h` computes it on the refined copy.
enum class Segmentation_field {
  harmonic,          ///< `harmonic_field_between_far_vertices()`, on each connected component
  height,            ///< `height_field()` along `Segmentation_options::direction`
  pca_height,        ///< `pca_height_field()`
  barycenter,        ///< `distance_field()` from `vertex_barycenter()`
  integral_geodesic, ///< `integral_geodesic_field()` with `Segmentation_options::samples`, per component
  values             ///< `Segmentation_options::values`, one per input vertex
};

/// Options of `segment_into_zero_genus_patches()` and `make_zero_genus()`.
struct Segmentation_options
{
  /// The method.
  Segmentation_method method = Segmentation_method::reeb;
  /// The field of `reeb` (and of the split of closed patches by the stop criterion).
  Segmentation_field field = Segmentation_field::harmonic;
  /// `height`: the direction (finite, non-zero).
  std::array<double, 3> direction{{0, 0, 1}};
  /// `integral_geodesic`: base samples, ≥ 1.
  int samples = 32;
  /// `values`: the field at each input vertex (by the `vertex_index_map`), finite.
  std::vector<double> values;
  /// Levels of the first slicing of every extended Reeb graph (`Extended_reeb_options`), ≥ 1.
  int level_count = 16;
  /// Refinement rounds of every extended Reeb graph, ≥ 0.
  int max_refinement_rounds = 32;
  /// `adaptive`: the measure of the patches.
  Adaptive_criterion adaptive_criterion = Adaptive_criterion::stretch_L2;
  /// `adaptive`: a patch whose measure exceeds it is refined; finite, ≥ 1 for a stretch, > 0
  /// for the curvature.
  double adaptive_threshold = 2;
  /// `adaptive`: the bound on the contours inserted (one per round, in the patch of largest
  /// measure that can be cut), ≥ 0.
  int max_refinements = 8;
  /// `plumber`, `persistence`, `curvature` and the `curvature` criterion of `adaptive`: the
  /// radii of the bubbles (finite, positive, increasing).
  std::vector<double> radii;
  /// `plumber`: Plumber's strict mode (`Plumber_options::strict`).
  bool plumber_strict = false;
  /// `persistence`: the fraction of the scales that must agree, in (0.5, 1].
  double persistence_threshold = 0.75;
  /// `curvature`: the scale (index in `radii`) of the multi-scale curvature L = length/R.
  std::size_t curvature_scale = 0;
  /// `curvature`: the largest difference of L joined along an edge, finite and ≥ 0.
  double curvature_epsilon = 0.5;
};


namespace internal {
namespace segmentation {

inline void check_options(const Segmentation_options& o, const std::string& caller)
{
  if (o.level_count < 1)
    throw_input_error(Error_kind::bad_parameter, caller, ": level_count is ", o.level_count,
                      "; at least one level is needed");
  if (o.max_refinement_rounds < 0)
    throw_input_error(Error_kind::bad_parameter, caller, ": max_refinement_rounds is ",
                      o.max_refinement_rounds, "; it must be at least 0");
  if (o.field == Segmentation_field::integral_geodesic && o.samples < 1)
    throw_input_error(Error_kind::bad_parameter, caller, ": samples is ", o.samples, "; at least 1 is needed");
  const bool bubbles = o.method == Segmentation_method::persistence || o.method == Segmentation_method::curvature ||
                       o.method == Segmentation_method::plumber ||
                       (o.method == Segmentation_method::adaptive && o.adaptive_criterion == Adaptive_criterion::curvature);
  if (o.method == Segmentation_method::adaptive) {
    const bool curvature = o.adaptive_criterion == Adaptive_criterion::curvature;
    const double t = o.adaptive_threshold;
    if (!std::isfinite(t) || !(curvature ? t > 0 : t >= 1))
      throw_input_error(Error_kind::bad_parameter, caller, ": adaptive_threshold ", t,
                        curvature ? " must be finite and positive" : " must be finite and at least 1 (a stretch)");
    if (o.max_refinements < 0)
      throw_input_error(Error_kind::bad_parameter, caller, ": max_refinements is ", o.max_refinements,
                        "; it must be at least 0");
  }
  if (bubbles) {
    if (o.radii.empty())
      throw_input_error(Error_kind::bad_parameter, caller, ": the bubble methods need radii");
    bubbles::check_radii(o.radii, caller.c_str());
  }
  if (o.method == Segmentation_method::persistence && !(o.persistence_threshold > 0.5 && o.persistence_threshold <= 1))
    throw_input_error(Error_kind::bad_parameter, caller, ": persistence_threshold ", o.persistence_threshold,
                      " must be in (0.5, 1]");
  if (o.method == Segmentation_method::curvature) {
    if (o.curvature_scale >= o.radii.size())
      throw_input_error(Error_kind::bad_parameter, caller, ": curvature_scale ", o.curvature_scale,
                        " is out of range (", o.radii.size(), " radii)");
    if (!(o.curvature_epsilon >= 0) || !std::isfinite(o.curvature_epsilon))
      throw_input_error(Error_kind::bad_parameter, caller, ": curvature_epsilon ", o.curvature_epsilon,
                        " must be finite and non-negative");
  }
}

/// The field of the options on `s.mesh` (`to_input[v]`: the input vertex index of copy vertex v).
template <class K>
void compute_field(State<K>& s, const Segmentation_options& o, const std::vector<std::size_t>& to_input,
                   const std::string& caller)
{
  using Mesh = typename State<K>::Mesh;
  auto& m = s.mesh;
  switch (o.field) {
    case Segmentation_field::values:
      if (o.values.size() != to_input.size())
        throw_input_error(Error_kind::bad_parameter, caller, ": the field has ", o.values.size(),
                          " values for ", to_input.size(), " vertices");
      for (auto v : m.vertices()) {
        const double x = o.values[to_input[std::size_t(v)]];
        if (!std::isfinite(x))
          throw_input_error(Error_kind::bad_parameter, caller, ": the field is ", x, " at vertex ",
                            to_input[std::size_t(v)], "; a finite value is needed");
        s.field[v] = x;
      }
      return;
    case Segmentation_field::height: {
      using Vector_3 = typename CGAL::Kernel_traits<typename Mesh::Point>::Kernel::Vector_3;
      height_field(m, Vector_3(o.direction[0], o.direction[1], o.direction[2]), s.field);
      return;
    }
    case Segmentation_field::pca_height: pca_height_field(m, s.field); return;
    case Segmentation_field::barycenter: distance_field(m, vertex_barycenter(m), s.field); return;
    default: break;
  }
  // per connected component: the harmonic and integral geodesic fields need a connected mesh
  for (auto f : m.faces())
    s.patch[f] = 0;
  split_components(s);
  for (std::size_t c = 0; c < s.patch_count; ++c) {
    std::vector<typename Mesh::Vertex_index> to_mesh;
    const Mesh sub = extract_patch(s, c, to_mesh);
    auto f = get(CGAL::dynamic_vertex_property_t<double>(), sub);
    if (o.field == Segmentation_field::harmonic)
      harmonic_field_between_far_vertices(sub, f);
    else
      integral_geodesic_field(sub, o.samples, f);
    for (auto v : sub.vertices())
      s.field[to_mesh[std::size_t(v)]] = get(f, v);
  }
}

/// The entry of both public functions: checks, the copy, the field.
template <class K, class TM, class NP>
void start(const TM& tm, const Segmentation_options& o, const NP& np, const std::string& caller, State<K>& s)
{
  Surface_requirements requirements;
  requirements.allow_degenerate_faces = false; // contours are inserted exactly: no flat face
  internal::check_surface_mesh(tm, caller, requirements, np);
  check_options(o, caller);
  s.level_count = o.level_count;
  s.max_refinement_rounds = o.max_refinement_rounds;
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<TM>::face_descriptor;
  std::vector<std::pair<vertex_descriptor, typename State<K>::vertex_descriptor>> v2v;
  std::vector<std::pair<face_descriptor, typename State<K>::face_descriptor>> f2f;
  auto vpm = internal::vertex_point_map(tm, np);
  CGAL::copy_face_graph(tm, s.mesh,
                        parameters::vertex_point_map(vpm)
                            .vertex_to_vertex_output_iterator(std::back_inserter(v2v))
                            .face_to_face_output_iterator(std::back_inserter(f2f)));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  for (const auto& p : f2f)
    s.origin[p.second] = std::size_t(get(fim, p.first));
  std::vector<std::size_t> to_input(s.mesh.number_of_vertices());
  for (const auto& p : v2v)
    to_input[std::size_t(p.second)] = std::size_t(get(vim, p.first));
  compute_field(s, o, to_input, caller);
}

/// Verifies the invariants (every face in one patch; every patch connected, pinch-free, 0-genus
/// with ≥ 1 boundary) and fills the result; a failure is a bug, reported as `Internal_error`.
template <class K>
Zero_genus_segmentation<K> finish(State<K>& s, const std::string& caller)
{
  split_components(s);
  for (auto v : s.mesh.vertices())
    if (is_pinch(s.mesh, v, s.labels()))
      throw Internal_error(caller + ": internal error: a patch pinches at vertex " + std::to_string(std::size_t(v)));
  const auto counts = patch_counts(s.mesh, s.labels(), s.patch_count);
  Zero_genus_segmentation<K> out;
  for (std::size_t p = 0; p < counts.size(); ++p) {
    if (!counts[p].zero_genus_with_boundary())
      throw Internal_error(caller + ": internal error: patch " + std::to_string(p) + " has chi " +
                             std::to_string(counts[p].euler()) + " and " + std::to_string(counts[p].boundaries) +
                             " boundaries");
    const std::size_t b = counts[p].boundaries;
    out.patch_boundaries.push_back(b);
    out.patch_kind.push_back(b == 1 ? Patch_kind::cone : b == 2 ? Patch_kind::cylinder : Patch_kind::body);
  }
  for (auto f : s.mesh.faces()) {
    out.face_patch.push_back(s.patch[f]);
    out.face_origin.push_back(s.origin[f]);
  }
  for (auto v : s.mesh.vertices())
    out.field.push_back(s.field[v]);
  out.zero_genus_splits = s.zero_genus_splits;
  out.pinch_repairs = s.pinch_repairs;
  out.face_patches = s.face_patches;
  s.mesh.remove_property_map(s.patch);
  s.mesh.remove_property_map(s.origin);
  s.mesh.remove_property_map(s.field);
  out.mesh = std::move(s.mesh);
  return out;
}

/// The adaptive refinement of Section 4.6.2 (internal/segmentation/adaptive.h) on a 0-genus
/// segmentation; `input_face_curvature` is the curvature of each input face (criterion
/// `curvature`). Returns the contours inserted; `met` tells whether every patch passed.
template <class K, class NP>
std::size_t adaptive_refinement(State<K>& s, const Segmentation_options& o,
                                const std::vector<double>& input_face_curvature, const NP& np, bool& met)
{
  std::size_t inserted = 0;
  met = false;
  for (int round = 0;; ++round) {
    std::vector<std::pair<double, std::size_t>> above; // (measure, patch), worst first
    std::vector<double> curvature(s.patch_count, 0.0);
    if (o.adaptive_criterion == Adaptive_criterion::curvature)
      for (auto f : s.mesh.faces())
        curvature[s.patch[f]] = (std::max)(curvature[s.patch[f]], input_face_curvature[s.origin[f]]);
    for (std::size_t p = 0; p < s.patch_count; ++p) {
      const double measure = o.adaptive_criterion == Adaptive_criterion::curvature
                                 ? curvature[p]
                                 : patch_stretch(s, p, o.adaptive_criterion == Adaptive_criterion::stretch_Linf);
      if (measure > o.adaptive_threshold)
        above.push_back({measure, p});
    }
    if (above.empty()) {
      met = true;
      return inserted;
    }
    if (round >= o.max_refinements)
      return inserted;
    // one contour per round, in the worst patch that can be cut: the number of contours is
    // bounded by max_refinements, whatever the criterion does on the pieces
    std::sort(above.begin(), above.end(), [](const auto& a, const auto& b) {
      return a.first > b.first || (a.first == b.first && a.second < b.second);
    });
    bool cut = false;
    for (const auto& a : above)
      if (refine_patch(s, a.second)) {
        cut = true;
        break;
      }
    if (!cut)
      return inserted;
    ++inserted;
    stop_criterion(s, np);
  }
}

/// The curvature of each input face for the `curvature` criterion: the largest, over its
/// vertices, of the mean over the radii of |L − 2π| / 2π (0 on a plane at small radii).
template <class TM, class NP>
std::vector<double> input_face_curvature(const TM& tm, const std::vector<double>& radii, const NP& np)
{
  const auto c = classify_vertices(tm, radii, Bubble_options(), internal::without_callback(np));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const double two_pi = 6.283185307179586;
  std::vector<double> out(num_faces(tm), 0.0);
  for (auto f : faces(tm))
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      double mean = 0;
      for (std::size_t i = 0; i < radii.size(); ++i)
        mean += std::abs(c.at(std::size_t(get(vim, target(h, tm))), i).length_ratio - two_pi) / two_pi /
                double(radii.size());
      out[std::size_t(get(fim, f))] = (std::max)(out[std::size_t(get(fim, f))], mean);
    }
  return out;
}

/// The face patches of vertex patches (`vertex_patch` by input vertex index): a face goes to the
/// patch of the majority of its three vertices; when the three differ, to that of its vertex
/// of smallest index. Then the patches are made edge-connected by the caller.
template <class K, class TM, class NP>
void faces_from_vertex_patches(const TM& tm, const std::vector<std::size_t>& vertex_patch, State<K>& s,
                               const NP& np)
{
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  std::vector<std::size_t> input_patch(num_faces(tm), 0);
  for (auto f : faces(tm)) {
    std::size_t idx[3], k = 0;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      idx[k++] = std::size_t(get(vim, target(h, tm)));
    const std::size_t a = vertex_patch[idx[0]], b = vertex_patch[idx[1]], c = vertex_patch[idx[2]];
    std::size_t label;
    if (a == b || a == c)
      label = a;
    else if (b == c)
      label = b;
    else
      label = vertex_patch[(std::min)({idx[0], idx[1], idx[2]})];
    input_patch[std::size_t(get(fim, f))] = label;
  }
  for (auto f : s.mesh.faces())
    s.patch[f] = input_patch[s.origin[f]];
}

} // namespace segmentation
} // namespace internal

/// \name Segmentation into 0-genus patches
/// @{

/// Makes a face partition of `tm` 0-genus (the stop criterion of Section 4.6.3): every patch
/// of `initial_patches` is split into its edge-connected components; where a patch's faces form
/// two or more fans around a vertex (its boundary pinches there), the star of the vertex is
/// refined (its edges split at their midpoints, its faces cut into a small triangle at the
/// vertex and the rest) and the small triangles go to one patch, so that every boundary is a
/// union of simple closed curves; then the Euler formula is evaluated on every patch, and a
/// patch of genus > 0, or closed (no boundary), is split by the Reeb segmentation of a field
/// restricted to it: a closed patch by the field of `options` (a harmonic field between two
/// far vertices of the patch when that field does not cut it), a patch with boundary by the
/// harmonic field that is 0 on its boundary and 1 at its vertex farthest from it (so that the
/// contours stay inside the patch and no other patch is refined), until every patch is 0-genus.
///
/// \ingroup PkgSmaSegmentation
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam FacePatchMap a readable face property map with integer values (any; equal values
///         mean the same patch)
/// \smaTParamNP
/// \param tm a triangle mesh: non-empty, manifold, finite, no zero-area face; not modified
/// \param initial_patches the partition to make 0-genus
/// \param options the field of the splits and the options of the extended Reeb graph
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel\, also that of the result}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type of `vertex_point_map`\, deduced by `CGAL::Kernel_traits`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{an index of the vertices of `tm` in [0\, `num_vertices(tm)`)\, that of `options.values`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{an index of the faces of `tm` in [0\, `num_faces(tm)`)\, that of `face_origin` in the result}
///     \cgalParamType{a model of `ReadablePropertyMap` from `face_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the segmentation of the refined copy; `face_origin` refers to `face_index_map`
/// \throws Invalid_input of the kinds of `check_surface_mesh()` (`not_triangle_mesh`,
///         `non_manifold_vertex`, `degenerate_face`, ...); `bad_parameter` for bad options.
///         (A non-orientable surface cannot be a halfedge mesh: readers refuse it with
///         `not_orientable`.) `Internal_error` would signal a bug (an invariant failed).
/// \note O(n) per round of the stop criterion plus one extended Reeb graph per split patch.
template <class TriangleMesh, class FacePatchMap, class NamedParameters = parameters::Default_named_parameters>
Zero_genus_segmentation<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
make_zero_genus(const TriangleMesh& tm, FacePatchMap initial_patches,
                const Segmentation_options& options = Segmentation_options(),
                const NamedParameters& np = parameters::default_values())
{
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  namespace S = internal::segmentation;
  const std::string caller = "make_zero_genus";
  S::State<K> s;
  Segmentation_options o = options;
  o.method = Segmentation_method::reeb; // radii etc. are not needed here
  S::start(tm, o, np, caller, s);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  std::map<long long, std::size_t> ids;
  std::vector<std::size_t> input_patch(num_faces(tm));
  for (auto f : faces(tm)) {
    const long long key = static_cast<long long>(get(initial_patches, f));
    input_patch[std::size_t(get(fim, f))] = ids.emplace(key, ids.size()).first->second;
  }
  for (auto f : s.mesh.faces())
    s.patch[f] = input_patch[s.origin[f]];
  S::stop_criterion(s, np);
  return S::finish(s, caller);
}

/// Segments `tm` into 0-genus patches (Section 4.6): cones (one boundary), cylinders (two) and
/// bodies (three or more), on a refined copy of `tm` (`Zero_genus_segmentation::mesh`).
///  - `reeb` (Section 4.6.1): the extended Reeb graph of the field of `options` on each
///    connected component (`extended_reeb_graph()` on a copy gives the levels; they are
///    inserted exactly into the refined copy): a cone is a terminal region with the regular
///    regions of its arc, a cylinder the regular regions of an arc between two inner nodes
///    (when both ends of an arc are terminal, its regular regions are shared half and half), a
///    body a critical region with three or more contours; a merge that would not be 0-genus is
///    not made;
///  - `persistence`, `curvature` (Section 4.6.3): the vertex patches of
///    `persistence_patches()` or `curvature_patches()` at `options.radii`, made face patches
///    (a face goes to the patch of the majority of its vertices; when its three vertices
///    differ, to that of its vertex of smallest index);
///  - `adaptive` (Section 4.6.2): the Reeb segmentation, then every patch whose measure
///    (`Adaptive_criterion`: the normalized L2 or Linf stretch of its map by
///    `parameterize_with_free_boundaries()`, or the multi-scale curvature of its vertices at
///    `options.radii`) exceeds `adaptive_threshold` is cut along the iso-contour of the averaged
///    value of the field on its boundaries, inserted exactly: one contour per round, in the
///    patch of largest measure that can be cut, for at most `max_refinements` rounds
///    (`refinements` and `threshold_met` of the result say how it ended);
///  - `plumber` (Section 4.6.3): the tubes, caps and bodies of `plumber_segmentation()` at
///    `options.radii` (strict mode with `options.plumber_strict`), each a patch.
///
/// In every case the result then goes through the stop criterion of `make_zero_genus()`, and
/// every patch is verified connected, pinch-free and 0-genus with at least one boundary.
///
/// \ingroup PkgSmaSegmentation
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \smaTParamNP
/// \param tm a triangle mesh: non-empty, manifold, finite, no zero-area face; not modified
/// \param options the method and its parameters
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel\, also that of the result}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type of `vertex_point_map`\, deduced by `CGAL::Kernel_traits`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{an index of the vertices of `tm` in [0\, `num_vertices(tm)`)\, that of `options.values`}
///     \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{an index of the faces of `tm` in [0\, `num_faces(tm)`)\, that of `face_origin` in the result}
///     \cgalParamType{a model of `ReadablePropertyMap` from `face_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
///   \smaParamCallbackExtra{four steps: the copy\, the method's patches\, the stop criterion\, the adaptive refinement; the functions called inside do not report}
/// \cgalNamedParamsEnd
///
/// \returns the segmentation of the refined copy; `face_origin` refers to `face_index_map`
/// \throws Invalid_input as `make_zero_genus()`; `bad_parameter` for bad options (level count,
///         radii, thresholds, field values) and the kinds of `plumber_segmentation()`; `Operation_cancelled` when
///         the callback returns false
/// \note Reeb: one extended Reeb graph per component, O(R (n log n + K)) for R refinement rounds
///       and K inserted vertices; bubbles: that of `classify_vertices()`, O(V²) worst case.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Zero_genus_segmentation<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
segment_into_zero_genus_patches(const TriangleMesh& tm, const Segmentation_options& options = Segmentation_options(),
                                const NamedParameters& np = parameters::default_values())
{
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  namespace S = internal::segmentation;
  const std::string caller = "segment_into_zero_genus_patches";
  S::State<K> s;
  S::start(tm, options, np, caller, s);
  internal::Progress_reporter reporter(internal::progress_callback(np), 4, caller);
  reporter.advance();
  const bool reeb = options.method == Segmentation_method::reeb || options.method == Segmentation_method::adaptive;
  if (reeb) {
    for (auto f : s.mesh.faces())
      s.patch[f] = 0;
    S::split_components(s);
    const std::size_t components = s.patch_count;
    for (std::size_t c = 0; c < components; ++c)
      S::reeb_split(s, c, S::Split_field::options, np);
  } else if (options.method == Segmentation_method::plumber) {
    Plumber_options po;
    po.strict = options.plumber_strict;
    const auto plumber = plumber_segmentation(tm, options.radii, po, internal::without_callback(np));
    for (auto f : s.mesh.faces())
      s.patch[f] = plumber.face_segment[s.origin[f]];
  } else {
    const auto classification = classify_vertices(tm, options.radii, Bubble_options(), internal::without_callback(np));
    const Bubble_patches patches =
        options.method == Segmentation_method::persistence
            ? persistence_patches(tm, classification, options.persistence_threshold, np)
            : curvature_patches(tm, classification, options.curvature_scale, options.curvature_epsilon, np);
    S::faces_from_vertex_patches(tm, patches.vertex_patch, s, np);
  }
  reporter.advance();
  S::stop_criterion(s, np);
  reporter.advance();
  std::size_t refinements = 0;
  bool met = true;
  if (options.method == Segmentation_method::adaptive)
    refinements = S::adaptive_refinement(
        s, options,
        options.adaptive_criterion == Adaptive_criterion::curvature ? S::input_face_curvature(tm, options.radii, np)
                                                                    : std::vector<double>(),
        np, met);
  auto out = S::finish(s, caller);
  out.refinements = refinements;
  out.threshold_met = met;
  reporter.finish();
  return out;
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_SEGMENTATION_H
