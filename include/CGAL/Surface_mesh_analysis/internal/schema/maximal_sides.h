// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SCHEMA_MAXIMAL_SIDES_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SCHEMA_MAXIMAL_SIDES_H

// The sides of the polygonal schema of a cut surface (thesis, Sections 4.8.2 and 4.9.2): the
// boundary cycle of the cut disk, given edge by edge with the copy each edge is glued to, grouped
// into maximal runs. Edges i and i + 1 belong to one side when
//  - both are border edges (one arc of the original border), or
//  - both are glued and their copies are consecutive backwards, twin[i + 1] == twin[i] - 1
//    (cyclically), unless twin[i] == i + 1: there the cut path ends and the boundary folds back
//    onto itself ("a a^-1" is two sides, not one).
// The run of the copies is then a side too (the rule is symmetric under i -> twin[i]), so sides
// are glued side to side.

#include <CGAL/Surface_mesh_analysis/internal/schema/schema_word.h>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace schema {

/// Throws `Invalid_input` unless `twin` is a fixed-point-free involution on the glued edges.
inline void check_edge_twins(const std::vector<std::size_t>& twin)
{
  const std::size_t n = twin.size();
  if (n == 0)
    throw_schema_error("polygonal_schema: the boundary cycle has no edge; the boundary of a cut "
                       "surface has at least one");
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = twin[i];
    if (j == no_position)
      continue;
    if (j >= n)
      throw_schema_error("polygonal_schema: twin[", i, "] = ", j, " is not an edge of the cycle "
                         "(it has ", n, " edges) nor the border mark");
    if (j == i)
      throw_schema_error("polygonal_schema: edge ", i, " is glued to itself; a cut edge has two "
                         "copies on the boundary of the disk");
    if (twin[j] != i)
      throw_schema_error("polygonal_schema: twin is not an involution: twin[", i, "] = ", j,
                         " but twin[", j, "] = ",
                         twin[j] == no_position ? std::string("border") : std::to_string(twin[j]),
                         "; the two copies of a cut edge must name each other");
  }
}

/// One maximal run of the boundary cycle.
struct Edge_run
{
  std::size_t first_edge = 0;
  std::size_t edge_count = 0;
};

/// True when edges i and i + 1 (cyclically) lie in the same side.
inline bool continues_side(const std::vector<std::size_t>& twin, std::size_t i)
{
  const std::size_t n = twin.size();
  const std::size_t next = (i + 1) % n;
  const bool border_i = twin[i] == no_position, border_next = twin[next] == no_position;
  if (border_i || border_next)
    return border_i && border_next;
  const bool copies_consecutive = twin[next] == (twin[i] + n - 1) % n;
  const bool fold = twin[i] == next;
  return copies_consecutive && !fold;
}

/// The maximal runs in order along the cycle, starting with the run that starts at the smallest
/// index; the last run may wrap past edge n - 1. A cycle without a break (all border edges) is
/// one run starting at edge 0.
inline std::vector<Edge_run> maximal_runs(const std::vector<std::size_t>& twin)
{
  const std::size_t n = twin.size();
  std::size_t start = n;
  for (std::size_t i = 0; i < n && start == n; ++i)
    if (!continues_side(twin, (i + n - 1) % n))
      start = i;
  if (start == n)
    return {Edge_run{0, n}};
  std::vector<Edge_run> runs;
  for (std::size_t offset = 0; offset < n; ++offset) {
    const std::size_t e = (start + offset) % n;
    if (offset == 0 || !continues_side(twin, (e + n - 1) % n))
      runs.push_back(Edge_run{e, 0});
    ++runs.back().edge_count;
  }
  return runs;
}

/// The word of the runs: a border run is a border letter of its own label; the first run of a
/// glued pair met along the cycle gets a new label, its copy the same label inverted. Labels are
/// 0, 1, ... in order of first occurrence.
inline Word word_of_runs(const std::vector<std::size_t>& twin, const std::vector<Edge_run>& runs)
{
  const std::size_t n = twin.size();
  std::vector<std::size_t> run_of_edge(n);
  for (std::size_t r = 0; r < runs.size(); ++r)
    for (std::size_t k = 0; k < runs[r].edge_count; ++k)
      run_of_edge[(runs[r].first_edge + k) % n] = r;

  Word w(runs.size());
  std::vector<bool> labelled(runs.size(), false);
  std::size_t next_label = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (labelled[r])
      continue;
    labelled[r] = true;
    const std::size_t copy = twin[runs[r].first_edge];
    w[r] = Letter{next_label++, false, copy == no_position};
    if (copy != no_position) {
      const std::size_t partner = run_of_edge[copy];
      w[partner] = Letter{w[r].label, true, false};
      labelled[partner] = true;
    }
  }
  return w;
}

} // namespace schema
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SCHEMA_MAXIMAL_SIDES_H
