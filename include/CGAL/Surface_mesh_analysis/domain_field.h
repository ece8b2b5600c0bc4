// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_DOMAIN_FIELD_H
#define CGAL_SURFACE_MESH_ANALYSIS_DOMAIN_FIELD_H

/// \file domain_field.h
/// The 2.5D analysis of a scalar field (thesis Sections 3.2 and 5.3, Figure 5.11): a field f on a
/// surface M of any genus, seen through the global parameterization φ: M → Ω as the function
/// ψ = f ∘ φ⁻¹ on the parameter domain, whose graph Σ = {(u, ψ(u))} is an elevation model. The
/// critical points of f are the minima, maxima and saddles of Σ, and the iso-contours on the
/// domain are ψ⁻¹(α) = φ(C_α(M)).
///
/// **The domain.** The surface cut open along its seams: every vertex has one *copy* per wedge
/// of faces between two seam edges around it (a vertex off the seams has one copy, a vertex on a
/// seam two or more, the tip of a seam slit one), each copy with its UV. ψ is the piecewise-linear
/// function with value f(v) at every copy of v.
///
/// **Critical points on the domain.** The domain alone has a border (the two sides of every seam
/// and the surface's own boundary), where a PL function has critical points that f does not have.
/// So the link of a copy is only part of its vertex's link: the links of the copies of a vertex are
/// glued along the seams (the end of one copy's fan continues, across the seam edge, at the start
/// of the next copy's fan) into the link of the vertex on M, a cycle, or a path for a vertex of the
/// surface's boundary. A vertex is then classified by the rule of the PL Reeb graph
/// (`pl_reeb_graph()`, internal/reeb/pl_reeb_graph.h, Section 3.2.1): vertices are ordered by
/// (f(v), vertex index) (simulation of simplicity: ties of f, a constant region, are broken by the
/// index, as in the Reeb graph), and a vertex is regular when its link alternates twice between
/// lower and upper neighbours (once along the path of a boundary vertex), a minimum or a maximum
/// without alternation, a saddle otherwise. Every decision compares stored doubles, exactly.
///
/// **Morse relation.** A saddle with 2k alternations has multiplicity k − 1 (a monkey saddle 2).
/// On a closed surface \#minima − \#saddles + \#maxima = χ(M), saddles with multiplicity. On the
/// surface's boundary a point counts one half, a saddle with a alternations having multiplicity
/// a − 1: the relation is that of the surface doubled across its boundary (χ = 2 χ(M)), each point
/// of the boundary once, each other twice; `Critical_point_counts::doubled_index_sum` is that sum.
///
/// Also computed for comparison: the critical points of f on the surface, from the surface's own
/// links (the input of `pl_reeb_graph()`), and those of ψ on the domain without the seams glued
/// (every copy on its own, the domain as a surface with a border), which obey the relation of the
/// domain (χ = 1 per disk) and show the extra critical points a cut creates.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/global_parameterization.h>
#include <CGAL/Surface_mesh_analysis/internal/domain_field/domain_contours.h>
#include <CGAL/Surface_mesh_analysis/internal/domain_field/domain_links.h>
#include <CGAL/Surface_mesh_analysis/isocontours.h>
#include <CGAL/Surface_mesh_analysis/reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// What a vertex is for a piecewise-linear field (the PL Reeb graph's link rule).
enum class Critical_point_kind {
  regular, ///< its link alternates twice between lower and upper neighbours (once on a boundary)
  minimum, ///< every neighbour is above it
  maximum, ///< every neighbour is below it
  saddle   ///< more alternations: level sets merge or split there
};

/// A short stable name: "regular", "minimum", "maximum", "saddle".
/// \ingroup PkgSmaApplications
/// \param kind the kind of critical point
/// \returns its name, a static string ("unknown" for a value outside the enumeration)
inline const char* to_string(Critical_point_kind kind)
{
  switch (kind) {
    case Critical_point_kind::regular: return "regular";
    case Critical_point_kind::minimum: return "minimum";
    case Critical_point_kind::maximum: return "maximum";
    case Critical_point_kind::saddle: return "saddle";
  }
  return "unknown";
}

/// Where a vertex lies on the parameter domain.
enum class Domain_location {
  interior, ///< inside the domain: one copy, off the seams and the surface's boundary
  seam,     ///< on a seam (an end of a seam edge): its copies lie on the domain's border
  border    ///< on the surface's own boundary, off the seams
};

/// A short stable name: "interior", "seam", "border".
/// \ingroup PkgSmaApplications
/// \param location the location on the domain
/// \returns its name, a static string ("unknown" for a value outside the enumeration)
inline const char* to_string(Domain_location location)
{
  switch (location) {
    case Domain_location::interior: return "interior";
    case Domain_location::seam: return "seam";
    case Domain_location::border: return "border";
  }
  return "unknown";
}

/// Counts of critical points.
struct Critical_point_counts
{
  std::size_t minima = 0;              ///< minima
  std::size_t maxima = 0;              ///< maxima
  std::size_t saddles = 0;             ///< saddle vertices
  std::size_t saddle_multiplicity = 0; ///< saddles counted with their multiplicity
  /// Σ w (\#minima + \#maxima − saddle multiplicities), w = 2 for a point inside the surface and 1
  /// for a point on its boundary: 2χ when the Morse relation holds (see the file comment).
  long doubled_index_sum = 0;

  /// Same minima, maxima, saddles and saddle multiplicity.
  /// \param other the counts to compare with
  /// \returns whether `minima`, `maxima`, `saddles` and `saddle_multiplicity` are equal in both
  ///          (`doubled_index_sum` is not compared)
  bool same_counts(const Critical_point_counts& other) const
  {
    return minima == other.minima && maxima == other.maxima && saddles == other.saddles &&
           saddle_multiplicity == other.saddle_multiplicity;
  }
};

/// Options of `analyze_field_on_domain()`.
struct Domain_field_options
{
  /// The global parameterization, for the overload that computes it (`parameterize_surface()`);
  /// `cut.method` must be `Cut_method::shortest_loops` (the default), whose cut creates no vertex.
  Global_parameterization_options parameterization;
  /// Number of iso-contours traced on the domain, at levels spread uniformly over the range of
  /// the field strictly between vertex values (`levels_between_vertex_values()`), in [0, 10000];
  /// ignored when `levels` is not empty.
  int level_count = 16;
  /// Explicit levels (finite, distinct, any order; a level may equal a vertex value).
  std::vector<double> levels;
};

/// What `analyze_field_on_domain()` returns: the domain, ψ's critical points on it, the counts on
/// the domain and on the surface, and ψ's iso-contours.
///
/// \tparam TriangleMesh the mesh type of the input
template <class TriangleMesh>
struct Domain_field_analysis
{
  /// Vertex of the input.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// A point of the domain (u, v).
  using Uv = std::array<double, 2>;

  /// The surface cut open along its seams, as a triangle soup of vertex copies.
  struct Domain
  {
    std::vector<Uv> uv;                     ///< UV of every copy
    std::vector<double> value;              ///< ψ at every copy: f of its vertex
    std::vector<vertex_descriptor> vertex;  ///< the surface vertex of every copy
    /// One triangle per face of the input, in the order of `faces(tm)`: the copies of its
    /// corners, `target(h)` for h = halfedge(f), next(h), next(next(h)).
    std::vector<std::array<std::size_t, 3>> triangles;
    /// Domain edges (two copies) on a seam: each seam edge of the surface twice, once per side.
    std::vector<std::array<std::size_t, 2>> seam_edges;
    /// Domain edges on the surface's own boundary.
    std::vector<std::array<std::size_t, 2>> border_edges;
    std::size_t components = 0;        ///< connected components of the domain
    std::size_t disks = 0;             ///< components that are topological disks
    long euler_characteristic = 0;     ///< χ of the domain (copies − edges + triangles)
    std::size_t flipped_triangles = 0; ///< UV triangles turning clockwise (exact orientation)
    std::size_t degenerate_triangles = 0; ///< UV triangles of zero area (exact orientation)
  };

  /// A critical point of ψ on the domain, i.e. of f on the surface.
  struct Critical_point
  {
    Critical_point_kind kind = Critical_point_kind::regular; ///< minimum, maximum or saddle
    /// 1 for an extremum; for a saddle k − 1 with 2k alternations (a − 1 with a alternations on
    /// the surface's boundary).
    std::size_t multiplicity = 1;
    vertex_descriptor vertex;            ///< the surface vertex
    std::size_t index = 0;               ///< its index (`vertex_index_map`)
    double value = 0;                    ///< f there
    int link_alternations = 0;           ///< lower/upper alternations of its glued link
    Domain_location location = Domain_location::interior; ///< inside, on a seam, on the boundary
    bool on_surface_border = false;      ///< on the surface's boundary (on a seam or not)
    std::vector<std::size_t> copies;     ///< its copies (indices into `Domain::uv`)
  };

  /// One polyline of an iso-contour on the domain, in UV.
  struct Contour_polyline
  {
    std::vector<Uv> points; ///< the crossing points of the domain's edges, in order
    /// A closed curve inside the domain; otherwise an arc between two points of the domain's
    /// border (a seam, where the contour goes on from the seam's other side, or the boundary).
    bool closed = false;
  };

  /// The iso-contour ψ = value on the domain.
  struct Contour
  {
    double value = 0;                        ///< the level α
    std::vector<Contour_polyline> polylines; ///< its polylines
  };

  Domain domain;             ///< the cut-open domain
  bool parameterized = false; ///< the UVs were computed by `parameterize_surface()`
  /// From `parameterize_surface()`: its certification (every chart bijective, boxes disjoint);
  /// for given UVs: no flipped or degenerate UV triangle (overlaps are not looked for).
  bool bijective = false;
  long euler_characteristic = 0; ///< χ of the surface
  long genus = 0;                ///< genus of the surface (sum over components)
  std::size_t boundaries = 0;    ///< boundary cycles of the surface
  std::size_t components = 0;    ///< connected components of the surface
  double min_value = 0;          ///< smallest value of f
  double max_value = 0;          ///< largest value of f

  /// ψ's critical points on the domain with the seams glued, by increasing (f, index).
  std::vector<Critical_point> critical_points;
  /// Counts of `critical_points`.
  Critical_point_counts domain_counts;
  /// The counts of the critical points inside the domain (`Domain_location::interior`) ...
  Critical_point_counts interior_counts;
  /// ... on the seams (`Domain_location::seam`) ...
  Critical_point_counts seam_counts;
  /// ... and on the surface's boundary off the seams (`Domain_location::border`).
  Critical_point_counts border_counts;
  /// The critical points of f computed on the surface from its own links, for comparison.
  Critical_point_counts surface_counts;
  /// Vertices classified differently on the domain and on the surface (0).
  std::size_t mismatched_vertices = 0;
  /// The critical points of ψ on the domain without the seams glued: every copy classified from
  /// its own link in the domain, a border copy by the boundary rule.
  Critical_point_counts unglued_counts;
  /// `domain_counts.doubled_index_sum == 2 χ(M)`.
  bool morse_relation_holds = false;
  /// `unglued_counts.doubled_index_sum == 2 χ(domain)`.
  bool unglued_morse_relation_holds = false;

  /// ψ's iso-contours on the domain, by increasing level.
  std::vector<Contour> contours;
};

namespace internal {
namespace domain_field {

/// The field as values by vertex index: a `std::vector<double>` (checked for size) ...
template <class TM, class NP>
std::vector<double> field_by_index(const TM& tm, const std::vector<double>& values, const std::string& caller,
                                   const NP& np)
{
  check_scalar_field(tm, values, caller, np);
  return values;
}

/// ... or a readable vertex property map.
template <class TM, class VertexScalarMap, class NP>
std::vector<double> field_by_index(const TM& tm, const VertexScalarMap& field, const std::string& caller,
                                   const NP& np)
{
  check_scalar_field(tm, field, caller, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  std::vector<double> values(num_vertices(tm));
  for (auto v : vertices(tm))
    values[get(vim, v)] = double(get(field, v));
  return values;
}

/// The levels of `options` for the field `values` on `tm`, sorted.
template <class TM, class VIM>
std::vector<double> contour_levels(const TM& tm, const std::vector<double>& values, const VIM& vim,
                                   const Domain_field_options& options, const std::string& caller)
{
  std::vector<double> levels = options.levels;
  if (levels.empty()) {
    if (options.level_count < 0 || options.level_count > 10000)
      throw_input_error(Error_kind::bad_parameter, caller, ": level_count is ", options.level_count,
                        "; it must be in [0, 10000]");
    levels = levels_between_vertex_values(tm, boost::make_iterator_property_map(values.cbegin(), vim),
                                          options.level_count);
  }
  for (double level : levels)
    if (!std::isfinite(level))
      throw_input_error(Error_kind::bad_parameter, caller, ": the level ", level, " is not finite");
  std::sort(levels.begin(), levels.end());
  for (std::size_t i = 1; i < levels.size(); ++i)
    if (levels[i] == levels[i - 1])
      throw_input_error(Error_kind::bad_parameter, caller, ": the level ", levels[i],
                        " is given twice; levels must be distinct");
  return levels;
}

/// Components, disks and χ of the domain.
template <class Domain>
void domain_topology(const Domain_mesh& d, Domain& out)
{
  const std::size_t S = d.slot_copy.size(), T = S / 3;
  reeb::Union_find uf(T);
  for (std::size_t s = 0; s < S; ++s)
    if (d.across[s] != none)
      uf.unite(s / 3, d.across[s] / 3);
  std::vector<std::size_t> component(T), id(T, none);
  for (std::size_t t = 0; t < T; ++t) {
    const std::size_t r = uf.find(t);
    if (id[r] == none)
      id[r] = out.components++;
    component[t] = id[r];
  }
  std::vector<long> chi(out.components, 0);
  std::vector<char> bordered(out.components, 0);
  for (std::size_t t = 0; t < T; ++t)
    ++chi[component[t]];
  for (std::size_t s = 0; s < S; ++s) {
    const bool border = d.across[s] == none;
    if (border || s < d.across[s])
      --chi[component[s / 3]]; // one domain edge
    bordered[component[s / 3]] |= char(border);
  }
  for (std::size_t c = 0; c < d.copy_slot.size(); ++c)
    ++chi[component[d.copy_slot[c] / 3]];
  for (std::size_t k = 0; k < out.components; ++k) {
    out.euler_characteristic += chi[k];
    out.disks += (chi[k] == 1 && bordered[k]) ? 1 : 0;
  }
}

inline void add_to_counts(Critical_point_counts& counts, const Link_class& c, bool border)
{
  const long weight = border ? 1 : 2;
  if (c.kind == 1 || c.kind == 2) {
    ++(c.kind == 1 ? counts.minima : counts.maxima);
    counts.doubled_index_sum += weight;
  } else if (c.kind == 3) {
    ++counts.saddles;
    counts.saddle_multiplicity += c.multiplicity;
    counts.doubled_index_sum -= weight * long(c.multiplicity);
  }
}

inline Critical_point_kind kind_of(const Link_class& c)
{
  return c.kind == 1 ? Critical_point_kind::minimum
         : c.kind == 2 ? Critical_point_kind::maximum
         : c.kind == 3 ? Critical_point_kind::saddle
                       : Critical_point_kind::regular;
}

/// The domain of `tm` cut along `seam_edges`, with the copies' UVs from `uv_map` (checked:
/// finite, and equal at the corners of one copy) and the orientation of every UV triangle.
template <class TM, class UVMap, class SeamEdgeMap, class VIM, class HIM, class Result>
Domain_mesh build_domain(const TM& tm, const UVMap& uv_map, const SeamEdgeMap& seam_edges, const VIM& vim,
                         const HIM& him, Result& result, const std::string& caller)
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  using Point_2 = typename boost::property_traits<UVMap>::value_type;
  std::vector<halfedge_descriptor> slot_halfedge;
  std::vector<std::size_t> slot_of(num_halfedges(tm), none), slot_vertex;
  for (auto f : faces(tm))
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      slot_of[get(him, h)] = slot_halfedge.size();
      slot_halfedge.push_back(h);
      slot_vertex.push_back(get(vim, target(h, tm)));
    }
  const std::size_t S = slot_halfedge.size();
  std::vector<std::size_t> opposite_slot(S, none);
  std::vector<char> seam(S, 0);
  for (std::size_t s = 0; s < S; ++s) {
    const halfedge_descriptor o = opposite(slot_halfedge[s], tm);
    if (is_border(o, tm))
      continue;
    opposite_slot[s] = slot_of[get(him, o)];
    seam[s] = get(seam_edges, edge(o, tm)) ? 1 : 0;
  }
  Domain_mesh d;
  connect_domain(d, opposite_slot, seam, slot_vertex);

  auto& domain = result.domain;
  const std::size_t C = d.copy_vertex.size();
  std::vector<Point_2> point(C);
  std::vector<char> seen(C, 0);
  domain.uv.resize(C);
  for (std::size_t s = 0; s < S; ++s) {
    const std::size_t c = d.slot_copy[s];
    const Point_2 p = get(uv_map, slot_halfedge[s]);
    const double u = CGAL::to_double(p.x()), v = CGAL::to_double(p.y());
    if (!std::isfinite(u) || !std::isfinite(v))
      throw_input_error(Error_kind::bad_parameter, caller, ": the UV of vertex ", slot_vertex[s],
                        " in face ", s / 3, " is (", u, ", ", v, "); finite UVs are needed");
    if (!seen[c]) {
      seen[c] = 1;
      point[c] = p;
      domain.uv[c] = {{u, v}};
    } else if (!(point[c] == p)) {
      throw_input_error(Error_kind::bad_parameter, caller, ": vertex ", slot_vertex[s],
                        " has two UVs in faces that no seam edge separates (face ", s / 3, " and face ",
                        d.copy_slot[c] / 3, "); the UVs must be per corner, equal between the seams");
    }
  }
  for (std::size_t t = 0; 3 * t < S; ++t) {
    const auto o = CGAL::orientation(point[d.copy_at(t, 0)], point[d.copy_at(t, 1)], point[d.copy_at(t, 2)]);
    domain.flipped_triangles += o == CGAL::NEGATIVE ? 1 : 0;
    domain.degenerate_triangles += o == CGAL::COLLINEAR ? 1 : 0;
    domain.triangles.push_back({{d.copy_at(t, 0), d.copy_at(t, 1), d.copy_at(t, 2)}});
  }
  for (std::size_t s = 0; s < S; ++s) {
    const std::array<std::size_t, 2> e{{d.copy_at(s / 3, s % 3 + 2), d.slot_copy[s]}};
    if (d.seam_twin[s] != none)
      domain.seam_edges.push_back(e);
    else if (d.across[s] == none)
      domain.border_edges.push_back(e);
  }
  domain_topology(d, domain);
  return d;
}

/// The analysis on the domain `d` of the field `values` (by vertex index): see the file comment.
template <class TM, class VIM, class Result>
void classify_on_domain(const TM& tm, const std::vector<double>& values, const VIM& vim,
                        const Domain_mesh& d, Result& result)
{
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  const std::size_t n = values.size(), C = d.copy_vertex.size();
  std::vector<vertex_descriptor> by_index(n);
  for (auto v : vertices(tm))
    by_index[get(vim, v)] = v;
  auto& domain = result.domain;
  domain.value.resize(C);
  domain.vertex.resize(C);
  std::vector<std::vector<std::size_t>> copies_of(n);
  for (std::size_t c = 0; c < C; ++c) {
    domain.value[c] = values[d.copy_vertex[c]];
    domain.vertex[c] = by_index[d.copy_vertex[c]];
    copies_of[d.copy_vertex[c]].push_back(c);
  }
  std::vector<char> on_seam(n, 0);
  for (std::size_t s = 0; s < d.seam_twin.size(); ++s)
    if (d.seam_twin[s] != none)
      on_seam[d.copy_vertex[d.slot_copy[s]]] = 1;

  // the domain with the seams glued: one vertex per surface vertex, ranked by (f, index)
  std::vector<Partial_link> partial(C);
  for (std::size_t c = 0; c < C; ++c)
    partial[c] = partial_link(d, c);
  reeb::Pl_reeb_input glued;
  glued.rank = ranks(n, [&](std::size_t a, std::size_t b) {
    return values[a] < values[b] || (values[a] == values[b] && a < b);
  });
  glued.link.resize(n);
  glued.border.assign(n, false);
  for (std::size_t v = 0; v < n; ++v) {
    bool border = false;
    glued.link[v] = glued_link(d, copies_of[v], partial, border);
    glued.border[v] = border;
  }
  // the surface's own links (the input of pl_reeb_graph()), for comparison
  std::vector<vertex_descriptor> surface_vertices;
  std::vector<double> surface_values;
  const reeb::Pl_reeb_input surface = reeb::pl_reeb_input(
      tm, boost::make_iterator_property_map(values.cbegin(), vim), vim, surface_vertices, surface_values);

  using Point = typename Result::Critical_point;
  std::vector<std::size_t> order(n);
  for (std::size_t v = 0; v < n; ++v)
    order[glued.rank[v]] = v;
  for (std::size_t v : order) {
    const Link_class c = classify(v, glued), s = classify(v, surface);
    add_to_counts(result.surface_counts, s, surface.border[v]);
    result.mismatched_vertices +=
        (c.kind != s.kind || c.multiplicity != s.multiplicity || glued.border[v] != surface.border[v]) ? 1 : 0;
    if (c.kind == 0)
      continue;
    Point p;
    p.kind = kind_of(c);
    p.multiplicity = c.multiplicity;
    p.vertex = by_index[v];
    p.index = v;
    p.value = values[v];
    p.link_alternations = c.alternations;
    p.on_surface_border = glued.border[v];
    p.location = on_seam[v] ? Domain_location::seam
                 : glued.border[v] ? Domain_location::border
                                   : Domain_location::interior;
    p.copies = copies_of[v];
    add_to_counts(result.domain_counts, c, glued.border[v]);
    add_to_counts(p.location == Domain_location::seam     ? result.seam_counts
                  : p.location == Domain_location::border ? result.border_counts
                                                          : result.interior_counts,
                  c, glued.border[v]);
    result.critical_points.push_back(std::move(p));
  }

  // the domain on its own: every copy with its partial link, ranked by (f, index, copy)
  reeb::Pl_reeb_input unglued;
  unglued.rank = ranks(C, [&](std::size_t a, std::size_t b) {
    const std::size_t va = d.copy_vertex[a], vb = d.copy_vertex[b];
    return values[va] < values[vb] || (values[va] == values[vb] && (va < vb || (va == vb && a < b)));
  });
  unglued.border.resize(C);
  unglued.link.resize(C);
  for (std::size_t c = 0; c < C; ++c) {
    unglued.link[c] = partial[c].copies;
    unglued.border[c] = !partial[c].closed;
  }
  for (std::size_t c = 0; c < C; ++c)
    add_to_counts(result.unglued_counts, classify(c, unglued), unglued.border[c]);
}

/// The iso-contours of `levels` on the domain.
template <class Result>
void trace_contours(const Domain_mesh& d, const std::vector<double>& levels, Result& result)
{
  for (double level : levels) {
    typename Result::Contour contour;
    contour.value = level;
    for (auto& line : domain_contour(d, result.domain.uv, result.domain.value, level)) {
      typename Result::Contour_polyline polyline;
      polyline.points = std::move(line.points);
      polyline.closed = line.closed;
      contour.polylines.push_back(std::move(polyline));
    }
    result.contours.push_back(std::move(contour));
  }
}

} // namespace domain_field
} // namespace internal

/// \name 2.5D analysis of a scalar field
/// @{

/// The 2.5D analysis of `field` through a parameterization given as the UV of every face corner
/// (`uv_map[h]` is the UV of `target(h)` seen from `face(h)`) and its seam edges (the convention
/// of `CGAL::Seam_mesh`, as written by `parameterize_surface(tm, uv_map, seam_edges,
/// seam_vertices, ...)`): the domain cut open along the seams, ψ's critical points on it with the
/// seams glued (see the file comment for the rule), the counts on the surface computed from its
/// own links, the Morse relation, and ψ's iso-contours on the domain. The mesh is not modified.
///
/// \ingroup PkgSmaApplications
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam ScalarField a readable vertex property map with `double` values, or a
///         `std::vector<double>` with one value per vertex, by `vertex_index_map`
/// \tparam HalfedgeUVMap readable halfedge property map, value type a kernel's `Point_2`
/// \tparam SeamEdgeMap readable edge property map, value convertible to `bool` (true on a seam;
///         a border edge is never a seam)
/// \smaTParamNP
/// \param tm a manifold triangle mesh with finite coordinates, any genus, boundaries allowed
/// \param field f, finite at every vertex and not constant
/// \param uv_map the UV of every corner: finite, and equal at the corners of a vertex that no
///        seam edge separates
/// \param seam_edges the cut
/// \param options the levels of the contours (`parameterization` is not used)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamHalfedgeIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the domain, the critical points and counts, the contours
/// \complexity O(n log n) for n faces, plus O(n) per contour level
/// \throws Invalid_input the kinds of `check_surface_mesh()`; `bad_parameter` for a field that is
///         not finite, constant, or (a vector) not of one value per vertex, non-finite UVs, two
///         UVs at one vertex between seams, a `level_count` outside [0, 10000], or a level that is
///         not finite or given twice
template <class TriangleMesh, class ScalarField, class HalfedgeUVMap, class SeamEdgeMap,
          class NamedParameters = parameters::Default_named_parameters>
Domain_field_analysis<TriangleMesh>
analyze_field_on_domain(const TriangleMesh& tm, const ScalarField& field, const HalfedgeUVMap& uv_map,
                        const SeamEdgeMap& seam_edges, const Domain_field_options& options = Domain_field_options(),
                        const NamedParameters& np = parameters::default_values())
{
  namespace D = internal::domain_field;
  const std::string caller = "analyze_field_on_domain";
  internal::check_surface_mesh(tm, caller, Surface_requirements(), np);
  const std::vector<double> values = D::field_by_index(tm, field, caller, np);
  const auto range = std::minmax_element(values.begin(), values.end());
  if (*range.first == *range.second)
    internal::throw_input_error(Error_kind::bad_parameter, caller, ": the field is constant (", *range.first,
                                " at every vertex); its critical points would only be the order of the "
                                "vertex indices: a non-constant field is needed");
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
  const std::vector<double> levels = D::contour_levels(tm, values, vim, options, caller);

  Domain_field_analysis<TriangleMesh> result;
  result.min_value = *range.first;
  result.max_value = *range.second;
  const auto topology = topology_summary(tm, np);
  result.euler_characteristic = topology.euler_characteristic;
  result.genus = topology.genus;
  result.boundaries = topology.boundaries.size();
  result.components = topology.components.size();
  const D::Domain_mesh d = D::build_domain(tm, uv_map, seam_edges, vim, him, result, caller);
  result.bijective = result.domain.flipped_triangles == 0 && result.domain.degenerate_triangles == 0;
  D::classify_on_domain(tm, values, vim, d, result);
  result.morse_relation_holds = result.domain_counts.doubled_index_sum == 2 * result.euler_characteristic;
  result.unglued_morse_relation_holds =
      result.unglued_counts.doubled_index_sum == 2 * result.domain.euler_characteristic;
  D::trace_contours(d, levels, result);
  return result;
}

/// The 2.5D analysis of `field` through the global parameterization of `tm` computed by
/// `parameterize_surface()` with `options.parameterization` (its seams and per-corner UVs, see
/// the overload above). The mesh is not modified.
///
/// \ingroup PkgSmaApplications
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam ScalarField a readable vertex property map with `double` values, or a
///         `std::vector<double>` with one value per vertex, by `vertex_index_map`
/// \smaTParamNP
/// \param tm an orientable manifold triangle mesh, any genus, boundaries allowed
/// \param field f, finite at every vertex and not constant
/// \param options the parameterization (`cut.method` must be `Cut_method::shortest_loops`) and
///        the levels of the contours
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamGeomTraits
///   \smaParamVertexIndex
///   \smaParamHalfedgeIndex
///   \cgalParamNBegin{edge_index_map}
///     \cgalParamDescription{an index of the edges of `tm` in [0\, `num_edges(tm)`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from `edge_descriptor` to `std::size_t`}
///     \cgalParamDefault{the mesh's internal index when it has one (`Surface_mesh`)\, otherwise one is built (`Polyhedron_3`)}
///   \cgalParamNEnd
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns as the overload above, with `parameterized` true and `bijective` the certification of
///          the parameterization
/// \complexity that of `parameterize_surface()`, then as the overload above
/// \throws Invalid_input as the overload above and `parameterize_surface()`; `bad_parameter` when
///         `options.parameterization.cut.method` is not `Cut_method::shortest_loops`
template <class TriangleMesh, class ScalarField, class NamedParameters = parameters::Default_named_parameters>
Domain_field_analysis<TriangleMesh>
analyze_field_on_domain(const TriangleMesh& tm, const ScalarField& field,
                        const Domain_field_options& options = Domain_field_options(),
                        const NamedParameters& np = parameters::default_values())
{
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  const std::string caller = "analyze_field_on_domain";
  if (options.parameterization.cut.method != Cut_method::shortest_loops)
    internal::throw_input_error(Error_kind::bad_parameter, caller,
                                ": the cut must be Cut_method::shortest_loops; the Reeb meridians insert "
                                "vertices, where the field has no value");
  internal::check_surface_mesh(tm, caller, Surface_requirements(), np);
  internal::domain_field::field_by_index(tm, field, caller, np); // refuse a bad field before the solve
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
  auto eim = CGAL::get_initialized_edge_index_map(tm, np);
  std::vector<typename K::Point_2> uv(num_halfedges(tm), typename K::Point_2(0, 0));
  std::vector<char> seam_edges(num_edges(tm), 0), seam_vertices(num_vertices(tm), 0);
  const auto uv_map = boost::make_iterator_property_map(uv.begin(), him);
  const auto seam_map = boost::make_iterator_property_map(seam_edges.begin(), eim);
  const auto parameterization = parameterize_surface(
      tm, uv_map, seam_map, boost::make_iterator_property_map(seam_vertices.begin(), vim),
      options.parameterization, np);
  auto result = analyze_field_on_domain(tm, field, uv_map, seam_map, options, np);
  result.parameterized = true;
  result.bijective = parameterization.bijective;
  return result;
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_DOMAIN_FIELD_H
