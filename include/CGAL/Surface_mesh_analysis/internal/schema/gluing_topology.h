// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SCHEMA_GLUING_TOPOLOGY_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SCHEMA_GLUING_TOPOLOGY_H

// The surface obtained by gluing the sides of a polygon as its word says (thesis, Section 4.8.2:
// "by identifying the edges of the boundary of Omega we obtain the input surface"). Computed from
// the word alone, independently of any reduction, so that it can check one:
//  - vertices: the corners of the polygon modulo the identifications (side k runs from corner k
//    to corner k + 1; gluing k to its partner j, run backwards, identifies k ~ j + 1, k + 1 ~ j);
//  - edges: one per glued pair and one per border arc; one face;
//  - boundaries: the border arcs chained end to start around their vertices;
//  - genus = (2 - chi - b) / 2 (the surface is orientable since every pair is glued in opposite
//    directions).

#include <CGAL/Surface_mesh_analysis/Exception.h>
#include <CGAL/Surface_mesh_analysis/internal/schema/schema_word.h>

#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace schema {

/// Union-find on the corners of a polygon.
class Corner_classes
{
public:
  explicit Corner_classes(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }

  std::size_t find(std::size_t c)
  {
    while (parent_[c] != c)
      c = parent_[c] = parent_[parent_[c]];
    return c;
  }

  void unite(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

private:
  std::vector<std::size_t> parent_;
};

/// class_of[k]: a representative of the vertex of corner k (the start of side k) after gluing.
/// With `contract_border_arcs`, each border arc is also shrunk to a point (both its corners in
/// one class): the vertices of the closed surface obtained by collapsing every boundary circle.
inline std::vector<std::size_t> vertex_of_corners(const Word& w,
                                                  const std::vector<std::size_t>& partner,
                                                  bool contract_border_arcs)
{
  const std::size_t n = w.size();
  Corner_classes classes(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (partner[k] != no_position) {
      const std::size_t j = partner[k];
      classes.unite(k, (j + 1) % n);
      classes.unite((k + 1) % n, j);
    } else if (contract_border_arcs) {
      classes.unite(k, (k + 1) % n);
    }
  }
  std::vector<std::size_t> class_of(n);
  for (std::size_t k = 0; k < n; ++k)
    class_of[k] = classes.find(k);
  return class_of;
}

/// The border arc that follows border arc k on its boundary circle. Around the vertex at the end
/// of k, the corners are chained through glued sides (outgoing side j of a corner is glued to the
/// side that ends at the next corner around the vertex) until a corner whose outgoing side is a
/// border arc. The chain is a path because the glued polygon is a surface with boundary.
inline std::size_t next_border_arc(const Word& w, const std::vector<std::size_t>& partner,
                                   std::size_t k)
{
  const std::size_t n = w.size();
  std::size_t corner = (k + 1) % n;
  for (std::size_t steps = 0; steps <= n; ++steps) {
    if (w[corner].border)
      return corner;
    corner = (partner[corner] + 1) % n;
  }
  throw Internal_error("next_border_arc: the corners around a vertex form no path");
}

/// Counts and invariants of the glued surface.
struct Gluing_topology
{
  std::size_t vertices = 0;
  std::size_t edges = 0;
  long euler_characteristic = 0;
  std::size_t boundaries = 0;
  std::size_t genus = 0;
};

/// The topology of the surface the word glues to. The word must be valid (`check_word`).
inline Gluing_topology gluing_topology(const Word& w)
{
  const std::size_t n = w.size();
  const std::vector<std::size_t> partner = partner_positions(w);
  const std::vector<std::size_t> class_of = vertex_of_corners(w, partner, false);
  Gluing_topology t;
  for (std::size_t k = 0; k < n; ++k) {
    if (class_of[k] == k)
      ++t.vertices;
    if (w[k].border || partner[k] > k)
      ++t.edges;
  }
  // Each boundary circle is one cycle of next_border_arc; count a cycle at its first arc.
  std::vector<bool> on_counted_circle(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    if (!w[k].border || on_counted_circle[k])
      continue;
    ++t.boundaries;
    for (std::size_t a = k; !on_counted_circle[a]; a = next_border_arc(w, partner, a))
      on_counted_circle[a] = true;
  }
  t.euler_characteristic =
      static_cast<long>(t.vertices) - static_cast<long>(t.edges) + 1;
  const long twice_genus = 2 - t.euler_characteristic - static_cast<long>(t.boundaries);
  if (twice_genus < 0 || twice_genus % 2 != 0)
    throw Internal_error("gluing_topology: 2 - chi - b is not a non-negative even number");
  t.genus = static_cast<std::size_t>(twice_genus / 2);
  return t;
}

} // namespace schema
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SCHEMA_GLUING_TOPOLOGY_H
