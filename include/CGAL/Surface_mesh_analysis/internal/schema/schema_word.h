// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SCHEMA_SCHEMA_WORD_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SCHEMA_SCHEMA_WORD_H

// The word of a polygonal schema (thesis, Sections 4.8.2 and 4.9.2): the cyclic sequence of the
// sides of the polygon, each a letter that is glued to the one other letter of its label (in the
// opposite direction) or, for an arc of the original border, glued to nothing. Plain data and
// the names the public `Polygonal_schema::word()` prints.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace schema {

/// "No such position": the partner of a border letter.
constexpr std::size_t no_position = std::numeric_limits<std::size_t>::max();

/// One side of a polygon: `label`, or `label^-1` when `inverse`; a border arc when `border`.
struct Letter
{
  std::size_t label = 0;
  bool inverse = false;
  bool border = false;
};

/// A cyclic word: the polygon's sides in order; side k runs from corner k to corner k + 1.
using Word = std::vector<Letter>;

/// Builds the message from its pieces and throws `Invalid_input` of kind `bad_parameter`.
template <class... Pieces>
[[noreturn]] void throw_schema_error(const Pieces&... pieces)
{
  std::ostringstream message;
  (message << ... << pieces);
  throw Invalid_input(Error_kind::bad_parameter, message.str());
}

/// The same side read backwards (the other copy of a glued side).
inline Letter flipped(Letter x)
{
  x.inverse = !x.inverse;
  return x;
}

/// True when y is the other copy of the glued side x.
inline bool are_partners(const Letter& x, const Letter& y)
{
  return !x.border && !y.border && x.label == y.label && x.inverse != y.inverse;
}

/// partner[k]: position of the other copy of side k, `no_position` for a border arc. The word
/// must be valid (see `check_word`).
inline std::vector<std::size_t> partner_positions(const Word& w)
{
  std::vector<std::size_t> partner(w.size(), no_position);
  std::unordered_map<std::size_t, std::size_t> first_seen;
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (w[k].border)
      continue;
    auto [it, inserted] = first_seen.emplace(w[k].label, k);
    if (!inserted) {
      partner[k] = it->second;
      partner[it->second] = k;
    }
  }
  return partner;
}

/// Throws `Invalid_input` unless every glued label occurs exactly twice, once in each
/// direction, and every border label exactly once and not inverted. `caller` starts the message.
inline void check_word(const Word& w, const char* caller)
{
  if (w.empty())
    throw_schema_error(caller, ": the schema has no side; a polygon has at least one");
  struct Uses { std::size_t count = 0, first = 0; bool border = false, inverse = false; };
  std::unordered_map<std::size_t, Uses> uses;
  for (std::size_t k = 0; k < w.size(); ++k) {
    auto [it, inserted] = uses.emplace(w[k].label, Uses{});
    Uses& u = it->second;
    if (inserted) {
      u.first = k;
      u.border = w[k].border;
      u.inverse = w[k].inverse;
    } else if (u.border || w[k].border) {
      throw_schema_error(caller, ": label ", w[k].label, " of side ", k,
                         " is also the label of the border arc at side ", u.first,
                         "; a border arc is glued to nothing and has a label of its own");
    } else if (u.inverse == w[k].inverse) {
      throw_schema_error(caller, ": sides ", u.first, " and ", k, " of label ", w[k].label,
                         " run in the same direction; the two copies of a glued side must run in "
                         "opposite directions (one of them inverse), as on an orientable surface");
    }
    if (++u.count > (u.border ? 1u : 2u))
      throw_schema_error(caller, ": label ", w[k].label, " occurs more than ",
                         u.border ? "once (a border arc)" : "twice", " (again at side ", k, ")");
    if (w[k].border && w[k].inverse)
      throw_schema_error(caller, ": the border arc at side ", k,
                         " is marked inverse; a border arc is glued to nothing, so has no direction "
                         "to invert");
  }
  for (const auto& [label, u] : uses)
    if (!u.border && u.count != 2)
      throw_schema_error(caller, ": glued label ", label, " occurs once (at side ", u.first,
                         "); a glued side needs its copy");
}

/// The name of the r-th glued label: a, b, ..., z, then a1, ..., z1, a2, ...
inline std::string glued_name(std::size_t r)
{
  std::string name(1, static_cast<char>('a' + r % 26));
  if (r >= 26)
    name += std::to_string(r / 26);
  return name;
}

/// The word as text: glued labels named in order of first occurrence (see `glued_name`),
/// border arcs B1, B2, ... in order, "^-1" after an inverted side, one space between sides.
inline std::string word_text(const Word& w)
{
  std::unordered_map<std::size_t, std::string> names;
  std::size_t glued = 0, border = 0;
  std::string text;
  for (const Letter& x : w) {
    auto it = names.find(x.label);
    if (it == names.end())
      it = names.emplace(x.label, x.border ? "B" + std::to_string(++border)
                                           : glued_name(glued++)).first;
    if (!text.empty())
      text += ' ';
    text += it->second;
    if (x.inverse)
      text += "^-1";
  }
  return text;
}

} // namespace schema
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SCHEMA_SCHEMA_WORD_H
