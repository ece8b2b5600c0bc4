// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_POLYGONAL_SCHEMA_H
#define CGAL_SURFACE_MESH_ANALYSIS_POLYGONAL_SCHEMA_H

/// \file polygonal_schema.h
/// Polygonal schema of a surface cut into a topological disk, and its reduction to the canonical
/// form (thesis, Section 4.8.2, equation (4.31), and Section 4.9.2).
///
/// A surface M of genus g with b boundaries, cut along a cut graph, is a disk whose boundary
/// cycle is a cyclic sequence of n edges; each edge is a copy of a cut edge (glued to the other
/// copy) or an edge of the original border of M (glued to nothing). `polygonal_schema()` groups
/// the cycle into sides and labels them; `canonical_schema()` rewrites the word by cut-and-paste
/// into the canonical form (4.31) of the same surface,
///
///     g1 b1 g1^-1 b1^-1 ... gg bg gg^-1 bg^-1  G1 A1 G1^-1 ... Gb Ab Gb^-1,
///
/// g commutator blocks (the handles) and b groups each made of a glued side Gi, a border arc Ai
/// (a whole boundary circle) and Gi^-1: 4g + 3b sides (thesis notation: gi = gamma_i,
/// bi = beta_i, Gi = Gamma_i, Ai = alpha_i).
///
/// Degenerate cases of (4.31), as returned by `canonical_schema()`:
///  - g = 0, b = 0 (the sphere): "a a^-1", 2 sides, as in the thesis;
///  - g = 0, b = 1 (the disk): the border arc alone, "B1", 1 side (in G1 A1 G1^-1, G1^-1 and G1
///    are cyclically consecutive: a fold, which the reduction cancels);
///  - g = 0, b >= 2: the groups of (4.31), "a B1 a^-1 b B2 b^-1 ...", 3b sides. For b = 2 these six
///    sides are not maximal in the sense of `polygonal_schema()`: G1^-1 G2 and G2^-1 G1 are
///    consecutive copies of each other, so the annulus's polygon has only 4 maximal sides
///    ("a B1 a^-1 B2"); for b >= 3 the 3b sides are maximal.
///
/// Text form (`Polygonal_schema::word()`): sides separated by one space; glued sides named
/// a, b, ..., z, a1, ..., z1, a2, ... in order of first occurrence, border arcs B1, B2, ... in
/// order, and "^-1" after a side that runs against its label (the second copy).
///
/// This header is pure combinatorics on words: it needs no mesh type and no CGAL header.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/schema/canonical_reduction.h>
#include <CGAL/Surface_mesh_analysis/internal/schema/gluing_topology.h>
#include <CGAL/Surface_mesh_analysis/internal/schema/maximal_sides.h>
#include <CGAL/Surface_mesh_analysis/internal/schema/schema_word.h>

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {

/// One side of a polygonal schema: a maximal run of consecutive edges of the disk's boundary
/// glued to one other run, or a maximal run of edges of the original border (a border arc).
struct Schema_side
{
  /// Identification class: the two sides glued together share it; a border arc has a label of
  /// its own. `polygonal_schema()` numbers labels 0, 1, ... in order of first occurrence.
  std::size_t label = 0;
  /// True when this side runs against its label's direction (the second copy met along the
  /// boundary in the schemas this header returns). Always false for a border arc.
  bool inverse = false;
  /// True for an arc of the original border of M (glued to nothing).
  bool border = false;
  /// Index in the input cycle of the side's first edge; its edges are first_edge, first_edge + 1,
  /// ... modulo the cycle's length. In a schema returned by `canonical_schema()`, the side's
  /// position in the word (each side is one edge of the canonical polygon).
  std::size_t first_edge = 0;
  /// Number of edges of the side (1 in a schema returned by `canonical_schema()`).
  std::size_t edge_count = 0;
};

/// A polygon whose sides are glued pairwise (or left free, border arcs), and the topology of the
/// surface the gluing gives.
struct Polygonal_schema
{
  /// The mark of a border edge in the `twin` argument of `polygonal_schema()`.
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  /// The sides in order along the disk's boundary.
  std::vector<Schema_side> sides;
  /// Euler characteristic V - E + 1 of the glued surface: V the corners of the polygon modulo the
  /// identifications, E the glued pairs plus the border arcs, one face.
  long euler_characteristic = 0;
  /// Genus (2 - chi - b) / 2 of the glued surface (orientable: every pair is glued in opposite
  /// directions).
  std::size_t genus = 0;
  /// Number of boundary circles: the cycles of border arcs chained end to start after gluing.
  std::size_t boundaries = 0;

  /// \returns the word of the schema, such as "a b a^-1 b^-1" or "a B1 a^-1 b B2 b^-1" (see the
  /// file's documentation for the names); empty for a schema without sides
  std::string word() const;
};

/// The operations `canonical_schema_reduction()` reports, in the order they are used.
enum class Schema_operation
{
  initial,            ///< the input word, before any operation
  merge_border_arcs,  ///< two consecutive border arcs become one
  cancel_fold,        ///< "x x^-1" removed (the tip of a cut path), when other sides remain
  insert_fold,        ///< "z z^-1" inserted, a new vertex off the border (inverse of cancel_fold)
  move_corner,        ///< "a b W1 b^-1 W2" -> "c W1 c^-1 a W2": one corner moves between vertices
  separate_pair,      ///< "a X b Y a^-1 Z b^-1 W" -> "a c a^-1 Z Y c^-1 X W"
  adjoin_pair,        ///< "a c a^-1 U c^-1 V" -> "c d V U c^-1 d^-1"
  make_commutator,    ///< "c d W c^-1 d^-1" -> "d e^-1 d^-1 e W", a handle block
  move_border_group,  ///< "x A x^-1 H" -> "H c^-1 A c", groups after handles
  relabel             ///< sides renamed in order of first occurrence
};

/// One operation of the reduction and the schema it produced.
struct Schema_reduction_step
{
  /// What was done.
  Schema_operation operation = Schema_operation::initial;
  /// The same in words, with the positions of the sides involved (in the previous word).
  std::string description;
  /// The word after the operation (sides as in `canonical_schema()`: position, one edge each),
  /// with the topology of its gluing computed from that word alone.
  Polygonal_schema schema;
};

namespace internal {
namespace schema {

// Conversions between the public schema and the internal word.
inline Word word_of(const Polygonal_schema& s)
{
  Word w;
  w.reserve(s.sides.size());
  for (const Schema_side& side : s.sides)
    w.push_back(Letter{side.label, side.inverse, side.border});
  return w;
}

inline void set_topology(Polygonal_schema& s, const Word& w)
{
  const Gluing_topology t = gluing_topology(w);
  s.euler_characteristic = t.euler_characteristic;
  s.genus = t.genus;
  s.boundaries = t.boundaries;
}

/// The schema of a word whose sides are single edges at their positions.
inline Polygonal_schema schema_of_word(const Word& w)
{
  Polygonal_schema s;
  s.sides.reserve(w.size());
  for (std::size_t k = 0; k < w.size(); ++k)
    s.sides.push_back(Schema_side{w[k].label, w[k].inverse, w[k].border, k, 1});
  set_topology(s, w);
  return s;
}

inline Schema_operation public_operation(Reduction_step_kind kind)
{
  switch (kind) {
    case Reduction_step_kind::initial:           return Schema_operation::initial;
    case Reduction_step_kind::merge_border_arcs: return Schema_operation::merge_border_arcs;
    case Reduction_step_kind::cancel_fold:       return Schema_operation::cancel_fold;
    case Reduction_step_kind::insert_fold:       return Schema_operation::insert_fold;
    case Reduction_step_kind::move_corner:       return Schema_operation::move_corner;
    case Reduction_step_kind::separate_pair:     return Schema_operation::separate_pair;
    case Reduction_step_kind::adjoin_pair:       return Schema_operation::adjoin_pair;
    case Reduction_step_kind::make_commutator:   return Schema_operation::make_commutator;
    case Reduction_step_kind::move_border_group: return Schema_operation::move_border_group;
    case Reduction_step_kind::relabel:           return Schema_operation::relabel;
  }
  return Schema_operation::initial;
}

} // namespace schema
} // namespace internal

inline std::string Polygonal_schema::word() const
{
  return internal::schema::word_text(internal::schema::word_of(*this));
}

/// \name Polygonal schema of a cut surface
/// @{

/// The polygonal schema of the disk whose boundary cycle has `twin.size()` edges (thesis,
/// Section 4.9.2): `twin[i]` is the index of the other copy of edge i in the cycle, or
/// `Polygonal_schema::npos` for an edge of the original border.
///
/// Convention: edge i runs from corner i to corner i + 1 of the cycle, and the two copies of a
/// cut edge are traversed in opposite directions (edge i glued to edge j identifies corner i with
/// corner j + 1 and corner i + 1 with corner j). That is what orientability of M means for the
/// boundary of the disk, so a gluing in the same direction cannot be expressed.
///
/// Sides are maximal runs: edges i and i + 1 are in one side when both are border edges, or when
/// both are glued and `twin[i + 1] == twin[i] - 1` (cyclically), except at a fold
/// (`twin[i] == i + 1`, the tip of a cut path: "a a^-1" is two sides). The sides are listed from
/// the one that starts at the smallest edge index; the last one may wrap past edge n - 1. Labels
/// are numbered in order of first occurrence; the first copy of a pair met is direct, the second
/// inverse. The topology fields are computed from the gluing of the sides.
///
/// Example (thesis, Section 4.9.2): the cut graph of a genus-0 surface with b = 3 boundaries linked
/// without bifurcations, gamma1 Gamma1 gamma2' Gamma2 gamma3 Gamma2^-1 gamma2'' Gamma1^-1, has
/// 4b - 4 = 8 sides, "B1 a B2 b B3 b^-1 B4 a^-1" (B2 and B4 are two arcs of one boundary). The
/// cut through a source point p on gamma1, gamma1 Gamma1 gamma2 Gamma1^-1 ... Gamma_{b-1} gamma_b
/// Gamma_{b-1}^-1, has 3b - 2 sides counted this way (the thesis says 3b, the count when p lies
/// inside the surface and each boundary has its own path: the canonical form for g = 0, b >= 3).
///
/// \ingroup PkgSmaCutGraph
/// \param twin the other copy of every edge of the cycle, or `Polygonal_schema::npos`
/// \returns the schema
///
/// Complexity: O(n).
/// \throws Invalid_input (`bad_parameter`) when `twin` is empty, names an edge that does not
///   exist, glues an edge to itself, or is not an involution (`twin[twin[i]] != i`).
inline Polygonal_schema polygonal_schema(const std::vector<std::size_t>& twin)
{
  namespace s = internal::schema;
  static_assert(Polygonal_schema::npos == s::no_position, "one border mark");
  s::check_edge_twins(twin);
  const std::vector<s::Edge_run> runs = s::maximal_runs(twin);
  const s::Word w = s::word_of_runs(twin, runs);
  Polygonal_schema schema;
  schema.sides.reserve(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r)
    schema.sides.push_back(
        Schema_side{w[r].label, w[r].inverse, w[r].border, runs[r].first_edge, runs[r].edge_count});
  s::set_topology(schema, w);
  return schema;
}

/// All the operations that take `schema` to its canonical form, each with the schema it produced:
/// the first step is the input (`Schema_operation::initial`), the last one the canonical schema
/// that `canonical_schema()` returns (`Schema_operation::relabel`). Every intermediate word glues
/// to the same surface (same χ, genus and boundaries); the topology of each is computed from its
/// own word, so comparing them checks the reduction.
///
/// The phases (see internal/schema/canonical_reduction.h):
///  1. merge consecutive border arcs, cancel folds "x x^-1";
///  2. reduce the vertices: all corners off the border go to one vertex v0, each boundary circle
///     becomes one corner holding one border arc, a group "G A G^-1" (moving corners by
///     cut-and-paste, cancelling the folds this leaves, inserting one fold first if every vertex
///     touches the border);
///  3. bring every pair interlocked with another into a commutator block (three cut-and-pastes);
///  4. move the groups after the blocks; name the sides in order.
///
/// Only the labels, directions and border flags of the input sides are read; `first_edge`,
/// `edge_count` and the topology fields are ignored.
///
/// \ingroup PkgSmaCutGraph
/// \param schema the schema to reduce
/// \returns the steps, from the input to the canonical schema
///
/// Complexity: O(s^3) for s sides, plus O(s) per step to record it.
/// \throws Invalid_input (`bad_parameter`) when `schema` has no side, a glued label does not occur
///   exactly twice in opposite directions, or a border label occurs twice, is inverted or is also
///   the label of a glued side.
inline std::vector<Schema_reduction_step> canonical_schema_reduction(const Polygonal_schema& schema)
{
  namespace s = internal::schema;
  const s::Word w = s::word_of(schema);
  s::check_word(w, "canonical_schema_reduction");
  std::vector<Schema_reduction_step> steps;
  auto record = [&steps](s::Reduction_step_kind kind, const std::string& description,
                         const s::Word& word) {
    steps.push_back(Schema_reduction_step{s::public_operation(kind), description,
                                          s::schema_of_word(word)});
  };
  s::reduce_to_canonical(w, record);
  return steps;
}

/// The canonical polygonal schema (4.31) of the surface `schema` glues to, reached by the
/// cut-and-paste operations described at `canonical_schema_reduction()`: g commutator blocks
/// then b groups "G A G^-1", 4g + 3b sides, with the degenerate forms of the sphere ("a a^-1")
/// and the disk ("B1") described at the top of this file. Sides are single edges at their
/// positions (`first_edge` is the position, `edge_count` is 1); labels are numbered in order.
///
/// Example: "a b c d e a^-1 b^-1 c^-1 d^-1 e^-1" (a 10-gon of genus 2 with two vertices) gives
/// "a b a^-1 b^-1 c d c^-1 d^-1".
///
/// \ingroup PkgSmaCutGraph
/// \param schema the schema
/// \returns the canonical schema
///
/// Complexity: O(s^3) for s sides.
/// \throws Invalid_input as `canonical_schema_reduction()`.
inline Polygonal_schema canonical_schema(const Polygonal_schema& schema)
{
  namespace s = internal::schema;
  const s::Word w = s::word_of(schema);
  s::check_word(w, "canonical_schema");
  auto ignore = [](s::Reduction_step_kind, const std::string&, const s::Word&) {};
  return s::schema_of_word(s::reduce_to_canonical(w, ignore));
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_POLYGONAL_SCHEMA_H
