// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_CONVEX_COMBINATION_PARAMETERIZATION_H
#define CGAL_SURFACE_MESH_ANALYSIS_CONVEX_COMBINATION_PARAMETERIZATION_H

/// \file convex_combination_parameterization.h
/// Convex-combination parameterization of a topological disk onto a convex polygon (thesis,
/// Sections 4.5.1-4.5.2: Tutte, inverse distance, Floater's shape-preserving, mean value,
/// harmonic; Section 4.5.3: the intrinsic alpha E_D + beta E_A energies), and the exact
/// certification that a UV map is a bijection.
///
/// Conventions: UVs are written to (and, for `Border_shape::given`, read from) a vertex property
/// map whose value type is a `Point_2` of a CGAL kernel. The border is placed so that the map
/// keeps the orientation of the faces (anticlockwise faces stay anticlockwise in UV).

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/property_map_checks.h>
#include <CGAL/Surface_mesh_analysis/progress.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <array>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// The weight families of the convex-combination maps (Section 4.5.2).
enum class Weight_type {
  uniform,          ///< Tutte: w_ij = 1 (lambda_ij = 1/d_i); any mesh, even with zero-area faces
  inverse_distance, ///< weighted least squares: w_ij = ||x_i - x_j||^-q, q = `inverse_distance_power`
  shape_preserving, ///< Floater 1997: average barycentric coordinates on a local flattening; reproduces planar meshes
  mean_value,       ///< Floater 2003, (4.17); reproduces planar meshes
  harmonic,         ///< cotangent weights (4.20); may be negative, then the map may fold (reported)
  conformal         ///< alpha * (harmonic) + beta * (area/chi-energy mu_ij) weights, (4.27)
};

/// A short stable name of a weight family, as the CLI spells it.
/// \ingroup PkgSmaParameterization
/// \param w the weight family
/// \returns "shape-preserving", ...
inline const char* to_string(Weight_type w)
{
  switch (w) {
    case Weight_type::uniform:          return "uniform";
    case Weight_type::inverse_distance: return "inverse-distance";
    case Weight_type::shape_preserving: return "shape-preserving";
    case Weight_type::mean_value:       return "mean-value";
    case Weight_type::harmonic:         return "harmonic";
    case Weight_type::conformal:        return "conformal";
  }
  return "unknown";
}

/// The convex domain the border is mapped onto.
enum class Border_shape {
  circle,  ///< circle of centre (0.5, 0.5) and radius 0.5 (CGAL's convention)
  square,  ///< the unit square [0, 1]^2, corners snapped to border vertices
  polygon, ///< `Convex_combination_options::polygon`, strictly convex, corners snapped
  given    ///< the border vertices keep the UVs already in the map; they must form a convex polygon
};

/// How the border vertices are spread along the domain's border.
enum class Border_spacing {
  arc_length, ///< proportionally to the 3D lengths of the border edges
  uniform     ///< equally spaced
};

/// How the sparse linear system of a convex-combination map is solved.
enum class Linear_solver {
  /// direct below `Convex_combination_options::iterative_threshold_symmetric` (or
  /// `iterative_threshold_nonsymmetric`) free vertices, iterative from there on (the direct
  /// factorisation's fill grows like n^1.5 on a mesh)
  automatic,
  /// sparse Cholesky (`SimplicialLDLT`) for symmetric weights, sparse LU otherwise
  direct,
  /// algebraic-multigrid-preconditioned conjugate gradients (symmetric weights) or BiCGSTAB
  /// (the others), iterated to a relative residual of 1e-13; if that is not reached within the
  /// iteration cap the direct solver is used instead (`Parameterization_report::solver` says so)
  iterative
};

/// Options of `parameterize_disk()` (package-specific, beside CGAL's named parameters).
struct Convex_combination_options
{
  Weight_type weights = Weight_type::shape_preserving; ///< the weight family
  double inverse_distance_power = 1;                   ///< q of `Weight_type::inverse_distance`
  double conformal_alpha = 1;                          ///< alpha of `Weight_type::conformal` (Dirichlet)
  double conformal_beta = 1;                           ///< beta of `Weight_type::conformal` (area energy)
  Border_shape border = Border_shape::circle;          ///< the convex domain
  Border_spacing spacing = Border_spacing::arc_length; ///< border spacing
  /// Corners of the user polygon (`Border_shape::polygon`), in either orientation; the border
  /// starts at `polygon[0]`.
  std::vector<std::array<double, 2>> polygon;
  Linear_solver solver = Linear_solver::automatic; ///< how the linear system is solved
  /// With `Linear_solver::automatic`, the symmetric systems (uniform, inverse-distance, harmonic
  /// weights) with at least this many free vertices are solved iteratively; below it the sparse
  /// Cholesky factorisation is faster (measured, see doc/pages/parameterization.md).
  std::size_t iterative_threshold_symmetric = 25000;
  /// The same for the non-symmetric systems (shape-preserving, mean-value, conformal weights),
  /// whose LU factorisation costs more than a Cholesky one: the iteration wins earlier.
  std::size_t iterative_threshold_nonsymmetric = 2500;
};

/// The result of `certify_bijectivity()`. All decisions are exact predicates on the UVs.
template <class TriangleMesh>
struct Bijectivity_report
{
  /// Face of the mesh.
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  bool bijective = false;          ///< the map is a bijection of the mesh onto its image
  std::size_t positive_faces = 0;  ///< UV triangles turning anticlockwise
  std::size_t negative_faces = 0;  ///< UV triangles turning clockwise
  std::size_t degenerate_faces = 0;///< UV triangles with collinear corners
  bool non_finite = false;         ///< some UV coordinate is NaN or infinite
  bool boundary_self_intersection = false; ///< two boundary edges meet outside a shared vertex
  std::size_t outer_loops = 0;     ///< boundary loops that turn like an outer boundary (must be 1)
  /// Faces that are degenerate or turn against the majority ("flipped"), at most 100.
  std::vector<face_descriptor> bad_faces;
};

/// What `parameterize_disk()` did.
template <class TriangleMesh>
struct Parameterization_report
{
  std::size_t border_vertices = 0;   ///< vertices placed on the convex border
  std::size_t free_vertices = 0;     ///< unknowns of the linear system
  std::size_t negative_weights = 0;  ///< negative edge weights (harmonic, conformal): folds possible
  std::size_t fallback_vertices = 0; ///< shape-preserving vertices that used mean-value weights
  /// "SimplicialLDLT" or "SparseLU" (direct), "AMG-CG" or "AMG-BiCGSTAB" (iterative), or a
  /// direct solver's name followed by why the iteration was abandoned
  std::string solver;
  std::size_t solver_iterations = 0; ///< iterations of the iterative solver (0 when direct)
  Bijectivity_report<TriangleMesh> certification; ///< exact certification of the result
};

} // namespace Surface_mesh_analysis
} // namespace CGAL

#include <CGAL/Surface_mesh_analysis/internal/parameterization/bijectivity.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/border.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/convex_combination_solver.h>

namespace CGAL {
namespace Surface_mesh_analysis {

namespace internal {
namespace parameterization {

/// `certify_bijectivity()` of a mesh already checked, whose boundary loops are `loops`.
template <class TriangleMesh, class VertexUVMap>
Bijectivity_report<TriangleMesh>
certify_checked_mesh(const TriangleMesh& tm, VertexUVMap uv,
                     const std::vector<Boundary_cycle<TriangleMesh>>& loops)
{
  using Point_2 = typename boost::property_traits<VertexUVMap>::value_type;
  using K = typename CGAL::Kernel_traits<Point_2>::Kernel;
  Bijectivity_report<TriangleMesh> report;
  for (auto v : vertices(tm))
    if (!internal::parameterization::is_finite_point(get(uv, v))) {
      report.non_finite = true;
      return report;
    }
  std::vector<typename Bijectivity_report<TriangleMesh>::face_descriptor> negative, degenerate;
  for (auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const CGAL::Orientation o = CGAL::orientation(get(uv, source(h, tm)), get(uv, target(h, tm)),
                                                  get(uv, target(next(h, tm), tm)));
    if (o == CGAL::LEFT_TURN)
      ++report.positive_faces;
    else if (o == CGAL::RIGHT_TURN) {
      ++report.negative_faces;
      if (negative.size() < 100)
        negative.push_back(f);
    } else {
      ++report.degenerate_faces;
      if (degenerate.size() < 100)
        degenerate.push_back(f);
    }
  }
  const bool mirrored = report.negative_faces > report.positive_faces;
  report.bad_faces = degenerate;
  if (!mirrored)
    for (auto f : negative)
      if (report.bad_faces.size() < 100)
        report.bad_faces.push_back(f);
  if (mirrored) // report the anticlockwise minority instead
    for (auto f : faces(tm)) {
      if (report.bad_faces.size() >= 100)
        break;
      const auto h = halfedge(f, tm);
      if (CGAL::orientation(get(uv, source(h, tm)), get(uv, target(h, tm)),
                            get(uv, target(next(h, tm), tm))) == CGAL::LEFT_TURN)
        report.bad_faces.push_back(f);
    }

  // Boundary loops: simple, pairwise disjoint, one outer loop.
  struct Seg
  {
    Point_2 a, b;
    std::size_t loop, index, size;
    CGAL::Bbox_2 box;
  };
  std::vector<Seg> segs;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& hs = loops[l].halfedges;
    for (std::size_t i = 0; i < hs.size(); ++i) {
      Seg s{get(uv, source(hs[i], tm)), get(uv, target(hs[i], tm)), l, i, hs.size(), {}};
      s.box = s.a.bbox() + s.b.bbox();
      segs.push_back(s);
    }
    // Orientation of the loop at its lexicographically smallest vertex.
    std::size_t lowest = 0;
    for (std::size_t i = 1; i < hs.size(); ++i)
      if (CGAL::compare_xy(get(uv, source(hs[i], tm)), get(uv, source(hs[lowest], tm))) ==
          CGAL::SMALLER)
        lowest = i;
    const auto& p = get(uv, source(hs[(lowest + hs.size() - 1) % hs.size()], tm));
    const auto& q = get(uv, source(hs[lowest], tm));
    const auto& r = get(uv, target(hs[lowest], tm));
    const CGAL::Orientation o = CGAL::orientation(p, q, r);
    // Border halfedges leave the hole on their left: an outer loop turns clockwise in UV when
    // the faces turn anticlockwise.
    if (o == (mirrored ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN))
      ++report.outer_loops;
    else if (o == CGAL::COLLINEAR)
      report.boundary_self_intersection = true;
  }
  std::sort(segs.begin(), segs.end(),
            [](const Seg& s, const Seg& t) { return s.box.xmin() < t.box.xmin(); });
  for (std::size_t i = 0; i < segs.size() && !report.boundary_self_intersection; ++i) {
    const Seg& s = segs[i];
    if (s.a == s.b) {
      report.boundary_self_intersection = true;
      break;
    }
    for (std::size_t j = i + 1; j < segs.size() && segs[j].box.xmin() <= s.box.xmax(); ++j) {
      const Seg& t = segs[j];
      if (!CGAL::do_overlap(s.box, t.box))
        continue;
      const bool same = s.loop == t.loop;
      const bool s_then_t = same && (s.index + 1) % s.size == t.index;
      const bool t_then_s = same && (t.index + 1) % t.size == s.index;
      bool conflict;
      if (s_then_t)
        conflict = internal::parameterization::boundary_segments_conflict<K>(s.a, s.b, t.a, t.b,
                                                                             true, t_then_s);
      else if (t_then_s)
        conflict = internal::parameterization::boundary_segments_conflict<K>(t.a, t.b, s.a, s.b,
                                                                             true, false);
      else
        conflict = t.a == t.b || internal::parameterization::boundary_segments_conflict<K>(
                                     s.a, s.b, t.a, t.b, false, false);
      if (conflict) {
        report.boundary_self_intersection = true;
        break;
      }
    }
  }
  report.bijective = report.degenerate_faces == 0 &&
                     (mirrored ? report.positive_faces : report.negative_faces) == 0 &&
                     !report.boundary_self_intersection && report.outer_loops == 1;
  return report;
}

} // namespace parameterization
} // namespace internal

/// \name Bijectivity certification
/// @{

/// Certifies with exact predicates that the piecewise-linear map given by `uv` is a bijection of
/// `tm` onto its image: no UV triangle is degenerate, all turn the same way, the boundary loops do
/// not cross or touch themselves or each other, and exactly one loop is an outer loop (see
/// internal/parameterization/bijectivity.h for the argument). A closed mesh is never bijective.
///
/// \ingroup PkgSmaParameterization
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexUVMap readable property map, vertex -> `Point_2` of a CGAL kernel `K`; the
///         predicates are those of `K` (exact for `Epick` and `Epeck`)
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param uv the UV of every vertex
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the certificate: bijective or not, and the first reason why not
/// \pre `tm` is a triangle mesh
/// \complexity O(n + b log b + c), b boundary edges, c pairs of boundary edges whose bounding
///         boxes overlap (O(b) for a simple boundary)
/// \throws Invalid_input from `check_surface_mesh()` when `tm` is not a manifold triangle mesh
template <class TriangleMesh, class VertexUVMap,
          class NamedParameters = parameters::Default_named_parameters>
Bijectivity_report<TriangleMesh>
certify_bijectivity(const TriangleMesh& tm, VertexUVMap uv,
                    const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::is_kernel_point_2<internal::map_value_t<VertexUVMap>>::value,
                "certify_bijectivity: the UV map must be a vertex property map whose value type is the Point_2 of a "
                "CGAL kernel (e.g. Epick::Point_2), not std::array<double, 2> or a pair");
  internal::check_surface_mesh(tm, "certify_bijectivity", Surface_requirements(), np);
  return internal::parameterization::certify_checked_mesh(tm, uv, boundary_cycles(tm, np));
}

/// True when `certify_bijectivity(tm, uv, np).bijective`.
/// \ingroup PkgSmaParameterization
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexUVMap as for `certify_bijectivity()`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param uv the UV of every vertex
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns whether the map is a bijection
/// \throws Invalid_input as `certify_bijectivity()`
template <class TriangleMesh, class VertexUVMap,
          class NamedParameters = parameters::Default_named_parameters>
bool is_bijective(const TriangleMesh& tm, VertexUVMap uv,
                  const NamedParameters& np = parameters::default_values())
{
  return certify_bijectivity(tm, uv, np).bijective;
}

/// @}

namespace internal {
namespace parameterization {

/// Throws `Invalid_input(kind, reason, api_hint)`, the reason made of `pieces` (as
/// `throw_input_error`), the hint naming the C++ API to use instead.
template <class... Pieces>
[[noreturn]] void throw_hinted_error(Error_kind kind, const std::string& api_hint,
                                     const Pieces&... pieces)
{
  std::ostringstream reason;
  reason.precision(17);
  (reason << ... << pieces);
  throw Invalid_input(kind, reason.str(), api_hint);
}

/// The vertex message of the topology errors of the parameterization functions.
template <class Summary>
[[noreturn]] void throw_not_a_disk(const char* caller, const Summary& s)
{
  const long genus = s.genus;
  const std::size_t b = s.boundaries.size();
  const char* use = genus > 0 ? "use parameterize_surface (global_parameterization.h)"
                    : b == 0  ? "a closed sphere must be cut first: use parameterize_surface"
                                " (global_parameterization.h)"
                              : "use parameterize_patch (patch_parameterization.h)";
  throw_hinted_error(Error_kind::wrong_topology, use, caller,
                     " needs one boundary and genus 0; the mesh has genus ", genus, " and ", b,
                     b == 1 ? " boundary" : " boundaries");
}

/// The chords of a border loop: its interior edges whose two ends are vertices of the loop, as
/// positions along the loop (`Border_chord`, smaller first) and as halfedges of `tm`.
template <class TM, class VIM, class Halfedges>
std::vector<Border_chord>
loop_chords(const TM& tm, VIM vim, const Halfedges& loop,
            std::vector<typename boost::graph_traits<TM>::halfedge_descriptor>* halfedges = nullptr)
{
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> position(num_vertices(tm), none);
  for (std::size_t i = 0; i < loop.size(); ++i)
    position[get(vim, source(loop[i], tm))] = i;
  std::vector<Border_chord> chords;
  for (std::size_t i = 0; i < loop.size(); ++i)
    for (auto h : CGAL::halfedges_around_source(source(loop[i], tm), tm)) {
      const std::size_t j = position[get(vim, target(h, tm))];
      if (j == none || j <= i || is_border_edge(h, tm))
        continue;
      chords.push_back({i, j});
      if (halfedges)
        halfedges->push_back(h);
    }
  return chords;
}

/// Positions of the vertices of one border loop (border halfedges `loop`) on the domain of
/// `opt`; `uv` is indexed by `vim` and receives them. Reads the given UVs from `uv_map` for
/// `Border_shape::given`. On a polygon the corners are placed so that no interior edge has both
/// ends on one side (see border.h); when that is impossible, the function returns false and
/// fills `unplaceable` with those edges (halfedges of `tm`) if it is given, and throws
/// `bad_parameter` otherwise.
template <class TM, class VPM, class VIM, class UVMap, class Halfedges>
bool place_border(const TM& tm, VPM vpm, VIM vim, UVMap uv_map, const Halfedges& loop,
                  const Convex_combination_options& opt, std::vector<Uv>& uv, const char* caller,
                  std::vector<typename boost::graph_traits<TM>::halfedge_descriptor>* unplaceable =
                      nullptr)
{
  using Point_2 = typename boost::property_traits<UVMap>::value_type;
  const std::size_t n = loop.size();
  if (opt.border == Border_shape::given) {
    std::vector<Point_2> polygon;
    for (auto h : loop)
      polygon.push_back(get(uv_map, source(h, tm)));
    // The given border may have aligned vertices (CGAL's square border): weak convexity.
    bool left = false, right = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!is_finite_point(polygon[i]))
        throw_input_error(Error_kind::bad_parameter, caller, ": the given border UV of vertex ",
                          get(vim, source(loop[i], tm)), " is not finite");
      const CGAL::Orientation o =
          CGAL::orientation(polygon[(i + n - 1) % n], polygon[i], polygon[(i + 1) % n]);
      left |= o == CGAL::LEFT_TURN;
      right |= o == CGAL::RIGHT_TURN;
    }
    std::size_t minima = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (CGAL::compare_yx(polygon[i], polygon[(i + n - 1) % n]) == CGAL::SMALLER &&
          CGAL::compare_yx(polygon[i], polygon[(i + 1) % n]) != CGAL::LARGER)
        ++minima;
    if ((left && right) || (!left && !right) || minima != 1)
      throw_input_error(Error_kind::bad_parameter, caller,
                        ": the given border UVs do not form a convex polygon");
    for (std::size_t i = 0; i < n; ++i)
      uv[get(vim, source(loop[i], tm))] = {CGAL::to_double(polygon[i].x()),
                                           CGAL::to_double(polygon[i].y())};
    return true;
  }
  std::vector<double> lengths(n);
  for (std::size_t i = 0; i < n; ++i)
    lengths[i] = std::sqrt(CGAL::squared_distance(to_dpoint(get(vpm, source(loop[i], tm))),
                                                  to_dpoint(get(vpm, target(loop[i], tm)))));
  const auto s = border_fractions(lengths, opt.spacing == Border_spacing::uniform);
  std::vector<Uv> placed;
  if (opt.border == Border_shape::circle) {
    placed = place_on_circle(s, {0.5, 0.5}, 0.5);
  } else {
    std::vector<Uv> corners;
    if (opt.border == Border_shape::square) {
      corners = {{0., 0.}, {1., 0.}, {1., 1.}, {0., 1.}};
    } else {
      std::vector<CGAL::Epick::Point_2> polygon;
      for (const auto& c : opt.polygon)
        polygon.emplace_back(c[0], c[1]);
      const bool ccw = check_convex_polygon(polygon, caller);
      corners = opt.polygon;
      if (!ccw) // keep corners[0] first, reverse the others
        std::reverse(corners.begin() + 1, corners.end());
    }
    const char* shape = opt.border == Border_shape::square ? "square" : "polygon";
    if (n < corners.size())
      throw_hinted_error(Error_kind::bad_parameter, "use Border_shape::circle", caller,
                         ": the border has ", n, " vertices, fewer than the ", corners.size(),
                         " corners of the ", shape);
    std::vector<Uv> clockwise;
    const auto tau = corner_fractions(corners, clockwise);
    std::vector<typename boost::graph_traits<TM>::halfedge_descriptor> chord_halfedges;
    const auto chords = loop_chords(tm, vim, loop, &chord_halfedges);
    const Corner_choice choice = choose_corners(s, tau, chords);
    if (!choice.found) {
      if (unplaceable) {
        *unplaceable = chord_halfedges;
        return false;
      }
      const auto h = chord_halfedges.front();
      throw_hinted_error(
          Error_kind::bad_parameter,
          "use Border_shape::circle, or split these edges first (CGAL::Euler::split_edge)", caller,
          ": the border of ", n, " vertices cannot be mapped onto the ", shape,
          " without flattening faces: ", chords.size(),
          " interior edges join two border vertices (the first between vertices ",
          get(vim, source(h, tm)), " and ", get(vim, target(h, tm)), "), and every placement of the ",
          corners.size(), " corners puts both ends of one of them on one side");
    }
    placed = place_on_polygon(s, clockwise, choice.vertex);
  }
  for (std::size_t i = 0; i < n; ++i)
    uv[get(vim, source(loop[i], tm))] = placed[i];
  return true;
}

template <class Report>
void copy_statistics(const Solve_statistics& stats, Report& report)
{
  report.free_vertices = stats.free_vertices;
  report.negative_weights = stats.negative_weights;
  report.fallback_vertices = stats.fallback_vertices;
  report.solver = stats.solver;
  report.solver_iterations = stats.iterations;
}

} // namespace parameterization
} // namespace internal

/// \name Disk parameterization
/// @{

/// Parameterizes a topological disk (genus 0, one boundary) onto a convex polygon by a
/// convex-combination map (Section 4.5.1): the border vertices are placed on the polygon of
/// `options.border` with `options.spacing`, and every interior vertex is the combination of its
/// neighbours with the weights of `options.weights`; the result is certified exactly
/// (`report.certification`). With positive weights (every family but harmonic and conformal)
/// Theorem 10 guarantees a bijection; harmonic and conformal weights can be negative
/// (`report.negative_weights`) and then the map may fold, which the certification reports.
///
/// \ingroup PkgSmaParameterization
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexUVMap read-write property map, vertex -> `Point_2` of a CGAL kernel
/// \smaTParamNP
/// \param tm the mesh (not modified)
/// \param uv_map receives the UVs of every vertex; with `Border_shape::given` it holds the border
///        UVs on entry
/// \param options weights, border shape and spacing
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamFaceIndex
///   \smaParamCallbackExtra{the system is built at 0.2 and solved at 0.9 (an iterative solve reports its iterations in between); the certification follows}
/// \cgalNamedParamsEnd
///
/// \pre `tm` is a connected manifold triangle mesh of genus 0 with one boundary; every face has
///      non-zero area unless `options.weights` is `uniform` (zero-area faces make the geometric
///      weights undefined, so they are rejected rather than turned into NaN)
/// \returns the report: the solver used, the negative weights and the certification of the map
/// \complexity O(n) to build the system, plus the solve: below the
///      `options.iterative_threshold_...` free vertices one sparse factorisation (Cholesky for
///      symmetric weights, LU otherwise, about n^1.5 on a mesh), above it an algebraic-multigrid
///      preconditioned Krylov solve (about linear), plus the certification
/// \throws Operation_cancelled when the callback returns false
/// \throws Invalid_input `wrong_topology` (the message gives the genus and boundary count found
///      and the function to use instead), `degenerate_face`, `bad_parameter` (non-convex or too
///      small polygon, non-convex given border, singular conformal system), and the kinds of
///      `check_surface_mesh()`
template <class TriangleMesh, class VertexUVMap,
          class NamedParameters = parameters::Default_named_parameters>
Parameterization_report<TriangleMesh>
parameterize_disk(const TriangleMesh& tm, VertexUVMap uv_map,
                  const Convex_combination_options& options = Convex_combination_options(),
                  const NamedParameters& np = parameters::default_values())
{
  static_assert(internal::is_kernel_point_2<internal::map_value_t<VertexUVMap>>::value,
                "parameterize_disk: the UV map must be a vertex property map whose value type is the Point_2 of a "
                "CGAL kernel (e.g. Epick::Point_2), not std::array<double, 2> or a pair");
  using Point_2 = typename boost::property_traits<VertexUVMap>::value_type;
  namespace P = internal::parameterization;
  const char* caller = "parameterize_disk";
  Surface_requirements requirements;
  requirements.allow_degenerate_faces = options.weights == Weight_type::uniform;
  requirements.require_connected = true;
  internal::Progress_reporter progress(internal::progress_callback(np), P::progress_units, caller);
  const auto summary = internal::checked_topology_summary(tm, caller, requirements, np);
  if (!(options.inverse_distance_power >= 0) || !std::isfinite(options.inverse_distance_power))
    internal::throw_input_error(Error_kind::bad_parameter, caller,
                                ": the inverse-distance power must be finite and >= 0");
  if (summary.genus != 0 || summary.boundaries.size() != 1)
    P::throw_not_a_disk(caller, summary);

  auto vpm = internal::vertex_point_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const std::size_t n = num_vertices(tm);
  std::vector<P::Uv> uv(n, P::Uv{0., 0.});
  std::vector<char> fixed(n, 0);
  const auto& loop = summary.boundaries.front().halfedges;
  P::place_border(tm, vpm, vim, uv_map, loop, options, uv, caller);
  for (auto h : loop)
    fixed[get(vim, source(h, tm))] = 1;

  Parameterization_report<TriangleMesh> report;
  report.border_vertices = loop.size();
  P::Progress_stages stages(progress);
  stages.to(0.05);
  P::copy_statistics(
      P::solve_convex_combination(tm, vpm, vim, fixed, uv, options, caller, &stages), report);
  for (auto v : vertices(tm)) {
    const auto& p = uv[get(vim, v)];
    put(uv_map, v, Point_2(p[0], p[1]));
  }
  // the mesh is checked and its loops known: certify without doing either again
  report.certification = P::certify_checked_mesh(tm, uv_map, summary.boundaries);
  progress.finish();
  return report;
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_CONVEX_COMBINATION_PARAMETERIZATION_H
