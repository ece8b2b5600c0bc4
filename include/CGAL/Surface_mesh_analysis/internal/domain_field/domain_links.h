// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DOMAIN_FIELD_DOMAIN_LINKS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DOMAIN_FIELD_DOMAIN_LINKS_H

// The 2.5D analysis of Section 5.3 ("the critical points of f have a straightforward
// interpretation as maxima, minima and saddles of Σ", Σ the graph of ψ = f ∘ φ⁻¹ on the domain Ω):
// the cut-open domain as a triangle soup of vertex copies (one copy per wedge of faces between
// two seam edges around a vertex), the links of the copies in the domain, and the links of the
// surface's vertices glued back from their copies' partial links along the seams. Critical
// points are classified from these links by the PL Reeb graph's own rule
// (`reeb::link_alternations()`, ties by the order (f, vertex index)), Section 3.2.1.
//
// Slots: face t of the mesh (in `faces(tm)` order) with halfedges h0 = halfedge(f), h1, h2 has
// slot 3t + j for both its corner j (the target of h_j) and its side j (h_j, from corner j − 1
// to corner j). Around a corner, the triangles follow each other counterclockwise through
// side j (`ccw()`) and clockwise through side j + 1 (`cw()`).

#include <CGAL/Surface_mesh_analysis/internal/reeb/pl_reeb_graph.h>
#include <CGAL/Surface_mesh_analysis/internal/reeb/pl_reeb_types.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace domain_field {

constexpr std::size_t none = std::size_t(-1);

/// The cut-open domain, by slots (see the file comment).
struct Domain_mesh
{
  std::vector<std::size_t> slot_copy;   ///< corner slot -> copy
  std::vector<std::size_t> copy_vertex; ///< copy -> index of its surface vertex
  std::vector<std::size_t> copy_slot;   ///< copy -> one of its corner slots
  std::vector<std::size_t> across;      ///< side slot -> the side of the domain neighbour, or none
  std::vector<std::size_t> seam_twin;   ///< side slot -> the side across its seam edge, or none

  std::size_t copy_at(std::size_t t, std::size_t j) const { return slot_copy[3 * t + j % 3]; }
  /// The slot of the same copy in the next triangle counterclockwise, or none.
  std::size_t ccw(std::size_t s) const
  {
    const std::size_t a = across[s];
    return a == none ? none : 3 * (a / 3) + (a % 3 + 2) % 3;
  }
  /// The slot of the same copy in the next triangle clockwise, or none.
  std::size_t cw(std::size_t s) const { return across[3 * (s / 3) + (s % 3 + 1) % 3]; }
  /// The side through which the fan of the corner `s` leaves counterclockwise / clockwise.
  static std::size_t ccw_side(std::size_t s) { return s; }
  static std::size_t cw_side(std::size_t s) { return 3 * (s / 3) + (s % 3 + 1) % 3; }
  /// A side on the surface's own boundary: neither a domain neighbour nor a seam twin.
  bool on_surface_border(std::size_t side) const { return across[side] == none && seam_twin[side] == none; }
};

/// Fills `across`, `seam_twin` and the copies of `d` from `opposite_slot` (side slot -> the
/// slot of the opposite halfedge, none on a border) and `seam` (side slot -> its edge is a seam).
inline void connect_domain(Domain_mesh& d, const std::vector<std::size_t>& opposite_slot,
                           const std::vector<char>& seam, const std::vector<std::size_t>& slot_vertex)
{
  const std::size_t S = opposite_slot.size();
  d.across.assign(S, none);
  d.seam_twin.assign(S, none);
  reeb::Union_find corners(S);
  for (std::size_t s = 0; s < S; ++s) {
    const std::size_t o = opposite_slot[s];
    if (o == none)
      continue;
    if (seam[s]) {
      d.seam_twin[s] = o;
      continue;
    }
    d.across[s] = o;
    // side s goes from corner s-1 to corner s; side o the other way
    corners.unite(s, 3 * (o / 3) + (o % 3 + 2) % 3);
    corners.unite(3 * (s / 3) + (s % 3 + 2) % 3, o);
  }
  d.slot_copy.assign(S, none);
  std::vector<std::size_t> copy_of_root(S, none);
  for (std::size_t s = 0; s < S; ++s) {
    const std::size_t r = corners.find(s);
    if (copy_of_root[r] == none) {
      copy_of_root[r] = d.copy_vertex.size();
      d.copy_vertex.push_back(slot_vertex[s]);
      d.copy_slot.push_back(s);
    }
    d.slot_copy[s] = copy_of_root[r];
  }
}

/// The link of one copy in the domain: its neighbours counterclockwise (copies), whether it is a
/// cycle, and the first and last slots of its fan.
struct Partial_link
{
  std::vector<std::size_t> copies;
  bool closed = false;
  std::size_t first = none, last = none;
};

inline Partial_link partial_link(const Domain_mesh& d, std::size_t copy)
{
  Partial_link link;
  const std::size_t s0 = d.copy_slot[copy];
  std::size_t s = s0;
  for (std::size_t guard = 0; guard < d.slot_copy.size(); ++guard) {
    const std::size_t p = d.cw(s);
    if (p == none)
      break;
    if (p == s0) {
      link.closed = true;
      s = s0;
      break;
    }
    s = p;
  }
  link.first = s;
  link.copies.push_back(d.copy_at(s / 3, s % 3 + 1));
  for (std::size_t guard = 0; guard < d.slot_copy.size(); ++guard) {
    link.last = s;
    const std::size_t n = d.ccw(s);
    if (link.closed && n == link.first)
      break;
    if (!link.closed)
      link.copies.push_back(d.copy_at(s / 3, s % 3 + 2));
    if (n == none)
      break;
    if (link.closed)
      link.copies.push_back(d.copy_at(n / 3, n % 3 + 1));
    s = n;
  }
  return link;
}

/// The link of a surface vertex glued from the partial links of its copies `copies` along the
/// seams: the neighbours' surface indices in order (a cycle, or a path for a vertex of the
/// surface's boundary: `border`).
inline std::vector<std::size_t> glued_link(const Domain_mesh& d, const std::vector<std::size_t>& copies,
                                           const std::vector<Partial_link>& links, bool& border)
{
  // start at the copy whose fan begins on the surface's boundary, if any
  std::size_t start = copies.front();
  border = false;
  for (std::size_t c : copies)
    if (!links[c].closed && d.on_surface_border(Domain_mesh::cw_side(links[c].first))) {
      start = c;
      border = true;
    }
  std::vector<std::size_t> link;
  std::size_t c = start;
  for (std::size_t step = 0; step <= copies.size(); ++step) {
    const Partial_link& p = links[c];
    for (std::size_t i = link.empty() ? 0 : 1; i < p.copies.size(); ++i)
      link.push_back(d.copy_vertex[p.copies[i]]);
    if (p.closed)
      return link;
    const std::size_t twin = d.seam_twin[Domain_mesh::ccw_side(p.last)];
    if (twin == none)
      return link; // the other end of a boundary vertex's path
    c = d.slot_copy[3 * (twin / 3) + (twin % 3 + 2) % 3];
    if (c == start) {
      link.pop_back(); // the cycle closes on its first neighbour
      return link;
    }
  }
  throw std::logic_error("analyze_field_on_domain: internal error: the seams of a vertex do not close");
}

/// A vertex classified from its link.
struct Link_class
{
  int kind = 0;                 ///< 0 regular, 1 minimum, 2 maximum, 3 saddle
  std::size_t multiplicity = 0; ///< 1 for an extremum; for a saddle, see `classify()`
  int alternations = 0;         ///< `reeb::link_alternations()`
};

/// The PL Reeb graph's rule (`reeb::link_alternations()`): an interior vertex is regular with 2
/// alternations, a border vertex with 1; no alternation is a minimum (no lower neighbour) or a
/// maximum. A saddle has multiplicity k − 1 for 2k alternations inside, a − 1 for a alternations
/// on a border (the multiplicity on the surface doubled across its boundary, where the path of
/// the link and its mirror image make a cycle of 2a alternations).
inline Link_class classify(std::size_t v, const reeb::Pl_reeb_input& in)
{
  Link_class c;
  c.alternations = reeb::link_alternations(v, in);
  const bool border = in.border[v];
  if (c.alternations == (border ? 1 : 2))
    return c;
  if (c.alternations == 0) {
    const bool lower = !in.link[v].empty() && in.rank[in.link[v].front()] < in.rank[v];
    c.kind = lower ? 2 : 1;
    c.multiplicity = 1;
    return c;
  }
  c.kind = 3;
  c.multiplicity = std::size_t(border ? c.alternations - 1 : c.alternations / 2 - 1);
  return c;
}

/// The rank of each of `n` items in the strict total order `less` (0 … n − 1).
template <class Less>
std::vector<std::size_t> ranks(std::size_t n, Less less)
{
  std::vector<std::size_t> order(n), rank(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), less);
  for (std::size_t r = 0; r < n; ++r)
    rank[order[r]] = r;
  return rank;
}

} // namespace domain_field
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DOMAIN_FIELD_DOMAIN_LINKS_H
