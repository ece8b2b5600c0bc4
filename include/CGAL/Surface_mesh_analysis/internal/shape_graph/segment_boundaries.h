// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SHAPE_GRAPH_SEGMENT_BOUNDARIES_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SHAPE_GRAPH_SEGMENT_BOUNDARIES_H

// The boundary loops of the face sets of a segmentation, and their runs of edges glued to one
// neighbour (thesis Section 2.8, "Shape graph": the arcs code which segments are adjacent, and
// a tube's two boundaries tell an H-junction from a T-junction). Purely combinatorial: a face
// is in a segment or not, an edge is glued to a neighbour or lies on the mesh border.

#include <CGAL/Surface_mesh_analysis/Exception.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/functional/hash.hpp>

#include <cstddef>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace shape_graph {

/// "No segment": the other side of a mesh border edge.
constexpr std::size_t no_segment = std::size_t(-1);

/// A closed curve of halfedges bounding one segment's face set: each `halfedges[i]` has its face
/// in the segment and the face on the other side (`across[i]`) in another segment or none.
template <class TriangleMesh>
struct Segment_loop
{
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  std::size_t segment = 0;
  std::vector<halfedge_descriptor> halfedges; // target(halfedges[i]) == source(halfedges[i+1])
  std::vector<std::size_t> across;            // segment across each halfedge, or no_segment
};

/// A maximal run of consecutive halfedges of a loop with the same segment across.
struct Loop_run
{
  std::size_t loop = 0;   // index into the loops
  std::size_t first = 0;  // position of its first halfedge in the loop
  std::size_t count = 0;  // number of halfedges
  std::size_t across = no_segment;
  bool whole_loop = false; // the run is the whole loop (a closed curve)
};

/// The boundary loops of every segment, given the segment of each face (`segment_of(f)`).
/// Around a vertex where a segment's faces form several fans, each fan's border is followed on
/// its own: the next halfedge of a loop is found by turning around the common vertex through the
/// segment's faces, as the border of the mesh obtained by splitting the vertex would be.
/// O(halfedges).
template <class TriangleMesh, class SegmentOf>
std::vector<Segment_loop<TriangleMesh>> segment_loops(const TriangleMesh& tm, const SegmentOf& segment_of)
{
  using Traits = boost::graph_traits<TriangleMesh>;
  using halfedge_descriptor = typename Traits::halfedge_descriptor;
  const auto side = [&](halfedge_descriptor h) {
    return is_border(h, tm) ? no_segment : segment_of(face(h, tm));
  };
  const auto bounds = [&](halfedge_descriptor h) {
    return !is_border(h, tm) && side(opposite(h, tm)) != side(h);
  };
  std::unordered_map<halfedge_descriptor, bool, boost::hash<halfedge_descriptor>> done;
  std::vector<Segment_loop<TriangleMesh>> loops;
  const std::size_t limit = num_halfedges(tm) + 1;
  for (auto h0 : halfedges(tm)) {
    if (!bounds(h0) || done.count(h0))
      continue;
    Segment_loop<TriangleMesh> loop;
    loop.segment = side(h0);
    halfedge_descriptor h = h0;
    do {
      done[h] = true;
      loop.halfedges.push_back(h);
      loop.across.push_back(side(opposite(h, tm)));
      halfedge_descriptor g = next(h, tm);
      for (std::size_t turn = 0; !bounds(g); ++turn) { // turn around target(h) inside the segment
        if (turn > limit)
          throw Internal_error("shape_graph: internal error: a segment boundary does not close");
        g = next(opposite(g, tm), tm);
      }
      h = g;
      if (loop.halfedges.size() > limit)
        throw Internal_error("shape_graph: internal error: a segment boundary does not close");
    } while (h != h0);
    loops.push_back(std::move(loop));
  }
  return loops;
}

/// The runs of every loop, in loop order; a loop with one segment across is one `whole_loop` run.
template <class TriangleMesh>
std::vector<Loop_run> loop_runs(const std::vector<Segment_loop<TriangleMesh>>& loops)
{
  std::vector<Loop_run> runs;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& across = loops[l].across;
    const std::size_t n = across.size();
    std::size_t start = 0; // a position where a run begins: its predecessor has another neighbour
    while (start < n && across[(start + n - 1) % n] == across[start])
      ++start;
    if (start == n) {
      runs.push_back({l, 0, n, across[0], true});
      continue;
    }
    for (std::size_t k = 0; k < n;) {
      const std::size_t first = (start + k) % n;
      std::size_t count = 1;
      while (k + count < n && across[(start + k + count) % n] == across[first])
        ++count;
      runs.push_back({l, first, count, across[first], false});
      k += count;
    }
  }
  return runs;
}

} // namespace shape_graph
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SHAPE_GRAPH_SEGMENT_BOUNDARIES_H
