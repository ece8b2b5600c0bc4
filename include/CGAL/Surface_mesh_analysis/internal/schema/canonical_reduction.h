// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SCHEMA_CANONICAL_REDUCTION_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SCHEMA_CANONICAL_REDUCTION_H

// Reduction of a polygonal schema to the canonical form (4.31) of the thesis (Section 4.8.2),
//   g1 b1 g1^-1 b1^-1 ... gg bg gg^-1 bg^-1  G1 A1 G1^-1 ... Gb Ab Gb^-1,
// by cut-and-paste operations on the word, in the classical way (the reduction the thesis cites
// from [VY90]; the steps follow the proof of the classification theorem, e.g. Massey, "Algebraic
// Topology: An Introduction", Ch. 1, Sec. 7, extended to border arcs). Every operation replaces the
// polygon by one that glues to the same surface:
//  - merge: two consecutive border arcs are one arc;
//  - cancel: x x^-1 (a fold) is removed when other sides remain;
//  - insert a fold: the inverse of cancel, used once when every vertex touches the border, to get
//    a vertex v0 that does not;
//  - move a corner: "a b W1 b^-1 W2" -> "c W1 c^-1 a W2" (cut along c from the start of a to the
//    end of b, paste along b) takes one corner from the vertex P between a and b to the vertex Q
//    at the start of a; border arcs at P's corners stay at P's corner. Repeated, every vertex
//    but v0 loses its corners: a vertex off the border ends as a fold and is cancelled, a vertex
//    of boundary circle i ends as one corner holding all the circle's arcs, a group G Ai G^-1;
//  - make a handle: with all other corners at v0 every remaining pair a is interlocked with a pair
//    b, and three cut-and-pastes give "a X b Y a^-1 Z b^-1 W" -> "a c a^-1 Z Y c^-1 X W" ->
//    "c d X W Z Y c^-1 d^-1" -> "d e^-1 d^-1 e X W Z Y", a commutator block;
//  - move a group: "x A x^-1 H" -> "H c^-1 A c" (cut from the end of A to the end of the handle H,
//    paste along x) puts the handles before the groups.
// Border arcs are kept as letters of the word throughout: a cut-and-paste only cuts at corners,
// so an arc travels with its corner. Complexity O(s^3) for s sides; cut graphs give O(g + b) sides.

#include <CGAL/Surface_mesh_analysis/Exception.h>
#include <CGAL/Surface_mesh_analysis/internal/schema/gluing_topology.h>
#include <CGAL/Surface_mesh_analysis/internal/schema/schema_word.h>

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace schema {

/// The operations of the reduction, in the order they first appear.
enum class Reduction_step_kind
{
  initial, merge_border_arcs, cancel_fold, insert_fold, move_corner,
  separate_pair, adjoin_pair, make_commutator, move_border_group, relabel
};

/// The vertices of the closed surface obtained by collapsing each boundary circle to a point
/// (a "marked" vertex). Classes are named by a representative corner.
struct Vertex_census
{
  std::vector<std::size_t> class_of;  // class of corner k (the start of side k)
  std::vector<std::size_t> corners;   // per class: glued sides starting at it (its corners)
  std::vector<bool> marked;           // per class: a border arc sits at one of its corners

  // A vertex still to reduce: anything but a boundary vertex already shrunk to one corner.
  bool in_core(std::size_t c) const { return corners[c] > 0 && !(marked[c] && corners[c] == 1); }
};

inline Vertex_census vertex_census(const Word& w)
{
  const std::size_t n = w.size();
  Vertex_census census;
  census.class_of = vertex_of_corners(w, partner_positions(w), true);
  census.corners.assign(n, 0);
  census.marked.assign(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    if (w[k].border)
      census.marked[census.class_of[k]] = true;
    else
      ++census.corners[census.class_of[k]];
  }
  return census;
}

/// w[first, last) as a word (positions within the vector, no wrap).
inline Word slice(const Word& w, std::size_t first, std::size_t last)
{
  return Word(w.begin() + static_cast<std::ptrdiff_t>(first),
              w.begin() + static_cast<std::ptrdiff_t>(last));
}

/// Concatenation of words.
inline Word join(std::initializer_list<Word> parts)
{
  Word result;
  for (const Word& part : parts)
    result.insert(result.end(), part.begin(), part.end());
  return result;
}

/// The length of the unit that starts at side i: 4 for a commutator block "p q p^-1 q^-1", 3 for
/// a border group "x A x^-1", 0 when neither starts there.
inline std::size_t unit_length(const Word& w, const std::vector<std::size_t>& partner,
                               std::size_t i)
{
  const std::size_t n = w.size();
  if (w[i].border)
    return 0;
  if (n >= 3 && w[(i + 1) % n].border && partner[i] == (i + 2) % n)
    return 3;
  if (n >= 4 && !w[(i + 1) % n].border && partner[i] == (i + 2) % n &&
      partner[(i + 1) % n] == (i + 3) % n)
    return 4;
  return 0;
}

/// marks[k]: side k lies in a commutator block or a border group. Units cannot overlap (a letter
/// occurs once per direction), except the rotations of a word that is one block.
inline std::vector<bool> sides_in_units(const Word& w)
{
  const std::size_t n = w.size();
  const std::vector<std::size_t> partner = partner_positions(w);
  std::vector<bool> marks(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t length = unit_length(w, partner, i);
    bool free = length > 0;
    for (std::size_t k = 0; k < length; ++k)
      free = free && !marks[(i + k) % n];
    for (std::size_t k = 0; free && k < length; ++k)
      marks[(i + k) % n] = true;
  }
  return marks;
}

/// Runs the reduction; `record(kind, description, word)` is called after every operation.
template <class Recorder>
class Canonical_reduction
{
public:
  Canonical_reduction(Word w, Recorder& record)
    : w_(std::move(w)), record_(record)
  {
    // Labels 0, 1, ... so that new sides get fresh labels whatever the caller's labels were.
    std::unordered_map<std::size_t, std::size_t> compact;
    for (Letter& x : w_)
      x.label = compact.emplace(x.label, compact.size()).first->second;
    next_label_ = compact.size();
    // A guard against a bug, not a limit: gathering takes at most one step per corner and
    // vertex, (s + 2)^2, the handles 3 per pair, the groups one per (group, handle) pair.
    const std::size_t n = w_.size() + 2;
    budget_ = 2 * n * n + 64;
  }

  Word run()
  {
    record_(Reduction_step_kind::initial, "the input schema", w_);
    normalize();
    if (glued_sides() > 0 && !(w_.size() == 2)) {
      gather_vertices();
      form_handles();
      put_groups_after_handles();
      normalize(); // only the disk "x A x^-1" still has a fold
    }
    relabel();
    return w_;
  }

private:
  Word w_;
  Recorder& record_;
  std::size_t next_label_ = 0;
  std::size_t budget_ = 0;

  void note(Reduction_step_kind kind, const std::string& description)
  {
    if (budget_-- == 0)
      throw Internal_error("canonical_schema: the reduction does not terminate");
    record_(kind, description, w_);
  }

  std::size_t glued_sides() const
  {
    return static_cast<std::size_t>(
        std::count_if(w_.begin(), w_.end(), [](const Letter& x) { return !x.border; }));
  }

  Letter fresh_side() { return Letter{next_label_++, false, false}; }

  void rotate_to(std::size_t i)
  {
    std::rotate(w_.begin(), w_.begin() + static_cast<std::ptrdiff_t>(i), w_.end());
  }

  // ------------------------------------------------------------------ merge and cancel
  bool merge_one_border_pair()
  {
    const std::size_t n = w_.size();
    for (std::size_t i = 0; n > 1 && i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      if (w_[i].border && w_[j].border) {
        w_.erase(w_.begin() + static_cast<std::ptrdiff_t>(j));
        note(Reduction_step_kind::merge_border_arcs,
             "merge the border arcs at sides " + std::to_string(i) + " and " + std::to_string(j));
        return true;
      }
    }
    return false;
  }

  void merge_border_arcs()
  {
    while (merge_one_border_pair()) {}
  }

  // Removes the fold made of sides i and i + 1 (cyclically).
  void cancel_fold_at(std::size_t i)
  {
    rotate_to(i);
    w_.erase(w_.begin(), w_.begin() + 2);
    note(Reduction_step_kind::cancel_fold,
         "cancel the fold x x^-1 at sides " + std::to_string(i) + ", " +
             std::to_string((i + 1) % (w_.size() + 2)));
  }

  bool cancel_one_fold()
  {
    const std::size_t n = w_.size();
    for (std::size_t i = 0; n > 2 && i < n; ++i)
      if (are_partners(w_[i], w_[(i + 1) % n])) {
        cancel_fold_at(i);
        return true;
      }
    return false;
  }

  void normalize()
  {
    for (bool changed = true; changed;) {
      merge_border_arcs();
      changed = cancel_one_fold();
    }
  }

  // ------------------------------------------------------------------ one vertex v0
  void insert_fold_before_first_glued_side()
  {
    const auto first = std::find_if(w_.begin(), w_.end(), [](const Letter& x) { return !x.border; });
    const std::size_t k = static_cast<std::size_t>(first - w_.begin());
    const Letter z = fresh_side();
    w_.insert(first, {z, flipped(z)});
    note(Reduction_step_kind::insert_fold,
         "insert a fold z z^-1 before side " + std::to_string(k) + " (a vertex off the border)");
  }

  // "a [A] b W1 b^-1 W2" -> "c W1 c^-1 a [A] W2", a the side at position i.
  void move_corner(std::size_t i)
  {
    rotate_to(i);
    const std::size_t n = w_.size();
    std::size_t p = 1;
    while (p < n && w_[p].border)
      ++p;
    const std::vector<std::size_t> partner = partner_positions(w_);
    if (p == n || partner[0] == p || partner[p] < p)
      throw Internal_error("canonical_schema: no side to paste along at a vertex of two corners");
    const std::size_t q = partner[p];
    const Letter c = fresh_side();
    w_ = join({{c}, slice(w_, p + 1, q), {flipped(c)}, {w_[0]}, slice(w_, 1, p), slice(w_, q + 1, n)});
    note(Reduction_step_kind::move_corner,
         "cut along a new side from the start of side " + std::to_string(i) +
             " to the end of the next glued side, paste along that side: its end vertex loses a "
             "corner");
  }

  static std::size_t pick(const std::vector<std::size_t>& candidates,
                          const std::vector<std::size_t>& corners, bool largest)
  {
    std::size_t best = candidates.front();
    for (std::size_t c : candidates)
      if (largest ? corners[c] > corners[best] : corners[c] < corners[best])
        best = c;
    return best;
  }

  // Every vertex but one vertex v0 off the border is reduced: cancelled when off the border,
  // shrunk to one corner (a group G A G^-1) when on it. The vertex P in work is always the one
  // with fewest corners, so it stays in work until done (others only gain corners).
  void gather_vertices()
  {
    while (w_.size() > 2) {
      const Vertex_census census = vertex_census(w_);
      const std::size_t n = w_.size();
      std::vector<std::size_t> unmarked, core;
      for (std::size_t c = 0; c < n; ++c) {
        if (census.corners[c] > 0 && !census.marked[c])
          unmarked.push_back(c);
        if (census.in_core(c))
          core.push_back(c);
      }
      if (unmarked.empty()) {
        insert_fold_before_first_glued_side();
        continue;
      }
      const std::size_t v0 = pick(unmarked, census.corners, true);
      core.erase(std::remove(core.begin(), core.end(), v0), core.end());
      if (core.empty())
        return;
      const std::size_t P = pick(core, census.corners, false);
      if (census.corners[P] == 1)
        cancel_fold_ending_at(census, P);
      else
        move_corner(side_into(census, P, v0));
      merge_border_arcs();
    }
  }

  // P off the border with one corner: the corner is the tip of a fold.
  void cancel_fold_ending_at(const Vertex_census& census, std::size_t P)
  {
    const std::size_t n = w_.size();
    for (std::size_t k = 0; k < n; ++k)
      if (!w_[k].border && census.class_of[k] == P && are_partners(w_[(k + n - 1) % n], w_[k])) {
        cancel_fold_at((k + n - 1) % n);
        return;
      }
    throw Internal_error("canonical_schema: a vertex of one corner is not the tip of a fold");
  }

  // A glued side that ends at P and starts at another vertex still in work, v0 if possible.
  std::size_t side_into(const Vertex_census& census, std::size_t P, std::size_t v0) const
  {
    const std::size_t n = w_.size();
    std::size_t found = n;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t from = census.class_of[i], to = census.class_of[(i + 1) % n];
      if (w_[i].border || to != P || from == P || !census.in_core(from))
        continue;
      if (from == v0)
        return i;
      if (found == n)
        found = i;
    }
    if (found == n)
      throw Internal_error("canonical_schema: a vertex in work has no side from another one");
    return found;
  }

  // ------------------------------------------------------------------ handles
  void form_handles()
  {
    for (;;) {
      const std::vector<bool> in_unit = sides_in_units(w_);
      const auto free_side = std::find(in_unit.begin(), in_unit.end(), false);
      if (free_side == in_unit.end())
        return;
      const std::size_t i = static_cast<std::size_t>(free_side - in_unit.begin());
      if (w_[i].border)
        throw Internal_error("canonical_schema: a border arc outside a group after gathering");
      make_handle(i);
    }
  }

  // "a X b Y a^-1 Z b^-1 W" -> commutator block first, a the side at position i.
  void make_handle(std::size_t i)
  {
    rotate_to(i);
    const std::size_t n = w_.size();
    std::vector<std::size_t> partner = partner_positions(w_);
    const std::size_t k = partner[0];
    std::size_t j = 1;
    while (j < k && (w_[j].border || partner[j] < k))
      ++j;
    if (j == k)
      throw Internal_error("canonical_schema: a pair interlocked with no other one on one vertex");
    const std::size_t bj = partner[j];
    const Letter a = w_[0];
    const Word X = slice(w_, 1, j), Y = slice(w_, j + 1, k), Z = slice(w_, k + 1, bj),
               W = slice(w_, bj + 1, n);
    const Letter c = fresh_side();
    w_ = join({{a, c, flipped(a)}, Z, Y, {flipped(c)}, X, W});
    note(Reduction_step_kind::separate_pair,
         "cut along a new side c over X b Y, paste along b: a c a^-1 Z Y c^-1 X W");
    const Letter d = fresh_side();
    w_ = join({{c, d}, X, W, Z, Y, {flipped(c), flipped(d)}});
    note(Reduction_step_kind::adjoin_pair,
         "cut along a new side d from after c to after c^-1, paste along a: c d V U c^-1 d^-1");
    const Letter e = fresh_side();
    w_ = join({{d, flipped(e), flipped(d), e}, X, W, Z, Y});
    note(Reduction_step_kind::make_commutator,
         "cut along a new side e = c d, paste along c: the commutator d e^-1 d^-1 e");
  }

  // ------------------------------------------------------------------ groups after handles
  // Called when every side lies in a unit, so the units tile the word.
  void put_groups_after_handles()
  {
    const std::vector<std::size_t> partner = partner_positions(w_);
    std::size_t first_handle = 0;
    while (first_handle < w_.size() && unit_length(w_, partner, first_handle) != 4)
      ++first_handle;
    if (first_handle == w_.size())
      return;
    rotate_to(first_handle);
    // The frame stays fixed from here (a handle first): each move removes one inversion
    // "group before handle" of the linear order of the units.
    while (move_one_group()) {}
  }

  bool move_one_group()
  {
    const std::size_t n = w_.size();
    const std::vector<std::size_t> partner = partner_positions(w_);
    for (std::size_t pos = 0; pos < n;) {
      const std::size_t length = unit_length(w_, partner, pos);
      if (length == 0)
        throw Internal_error("canonical_schema: the units do not tile the word");
      const std::size_t next = pos + length;
      if (length == 3 && next < n && unit_length(w_, partner, next) == 4) {
        const Letter alpha = w_[pos + 1];
        const Letter c = fresh_side();
        w_ = join({slice(w_, 0, pos), slice(w_, next, next + 4), {flipped(c), alpha, c},
                   slice(w_, next + 4, n)});
        note(Reduction_step_kind::move_border_group,
             "cut from the end of the border arc at side " + std::to_string(pos + 1) +
                 " to the end of the next handle, paste along the group's first side: the "
                 "handle moves before the group");
        return true;
      }
      pos = next;
    }
    return false;
  }

  // ------------------------------------------------------------------ names
  void relabel()
  {
    std::unordered_map<std::size_t, Letter> renamed;
    std::size_t label = 0;
    for (Letter& x : w_) {
      auto it = renamed.find(x.label);
      if (it == renamed.end()) {
        it = renamed.emplace(x.label, Letter{label++, x.inverse, x.border}).first;
      }
      x = Letter{it->second.label, x.inverse != it->second.inverse, x.border};
    }
    note(Reduction_step_kind::relabel, "name the sides in order, first occurrences direct");
  }
};

/// The canonical word of `w`, calling `record(kind, description, word)` after each operation.
template <class Recorder>
Word reduce_to_canonical(const Word& w, Recorder& record)
{
  return Canonical_reduction<Recorder>(w, record).run();
}

} // namespace schema
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SCHEMA_CANONICAL_REDUCTION_H
