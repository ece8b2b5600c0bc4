// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_BODY_SPLIT_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_BODY_SPLIT_H

// The split of a body primitive (genus 0, k >= 3 boundaries) into Voronoi-like sub-patches by
// nearest boundary (end of thesis Section 5.1: "a vertex p is associated to the boundary beta_s
// such that ||p - pr_beta_s(p)|| = min_j ||p - pr_beta_j(p)||"; a sub-patch with two boundaries
// is a cylinder, a body is split again unless its area is below epsilon a(R)). The thesis
// measures the distance in the k-boundary domain; we measure it on the surface, by a
// multi-source Dijkstra on the dual graph (face centroids, one source per boundary), so the
// split does not depend on a parameterization and its borders are mesh edges:
//  - a face adjacent to boundary j starts at the distance from its centroid to the midpoint of
//    its edge on j; a step to a neighbouring face costs the distance between the centroids;
//  - the key of a face is the lexicographic minimum of (distance, rank of the boundary) over all
//    paths, rank = the order of the boundaries by their lexicographically smallest point (exact
//    comparison of the input points); Dijkstra computes this minimum whatever the order of the
//    faces, and every quantity is computed symmetrically (centroids from sorted corners), so the
//    split does not depend on the numbering of the vertices and faces;
//  - a region whose faces form two fans around a vertex (a pinch, which would make the
//    sub-patch non-manifold) loses the smaller fan to the neighbouring region of smaller key;
//    pinches are repaired in the order of their points, in rounds, until none is left.
// Each region grown from a boundary is a tree of the dual graph, hence edge-connected; the
// sub-patches' topology is then counted exactly (boundary cycles and Euler characteristic).

#include <CGAL/Surface_mesh_analysis/internal/deformation/sections.h>
#include <CGAL/Surface_mesh_analysis/internal/segmentation/patch_topology.h>
#include <CGAL/Surface_mesh_analysis/internal/vector_3_helpers.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace deformation {

using vector_3::Vec3;
constexpr std::size_t no_region = segmentation::npos;

/// One boundary cycle of a region: its halfedges (face inside, opposite outside), in order.
struct Region_loop
{
  std::vector<std::size_t> halfedges; // copy halfedge indices
  std::vector<std::size_t> vertices;  // their sources
  std::size_t smallest = 0;           // the vertex of smallest point (the loop's rank key)
};

/// The mesh a split works on (the body as a mesh of its own) and per-face geometry.
template <class Mesh>
struct Split_mesh
{
  using H = typename Mesh::Halfedge_index;
  using F = typename Mesh::Face_index;
  const Mesh& mesh;
  const std::vector<Vec3>& points;
  std::vector<Vec3> centroid;
  std::vector<double> area;

  Split_mesh(const Mesh& m, const std::vector<Vec3>& p) : mesh(m), points(p)
  {
    CGAL_SMA_USE_VECTOR_3_HELPERS;
    for (auto f : m.faces()) {
      std::array<Vec3, 3> c;
      int k = 0;
      for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
        c[k++] = points[std::size_t(v)];
      area.push_back(0.5 * norm(cross(c[1] - c[0], c[2] - c[0])));
      std::sort(c.begin(), c.end()); // the same sum whatever the first corner
      centroid.push_back((1.0 / 3) * ((c[0] + c[1]) + c[2]));
    }
  }
  static H half(std::size_t h) { return H(static_cast<typename Mesh::size_type>(h)); }
  static F face(std::size_t f) { return F(static_cast<typename Mesh::size_type>(f)); }
  std::size_t face_of(std::size_t h) const { return mesh.is_border(half(h)) ? no_region : std::size_t(mesh.face(half(h))); }
  std::size_t opposite(std::size_t h) const { return h ^ 1; } // Surface_mesh pairs halfedges
};

/// The side of halfedge h: the region of its face, or no_region (border, or a face of no region).
inline std::size_t side_of(std::size_t face, const std::vector<std::size_t>& region)
{
  return face == no_region ? no_region : region[face];
}

/// Lexicographic comparison of two points (exact: the doubles as stored).
inline bool point_less(const Vec3& a, const Vec3& b) { return a < b; }

/// The boundary cycles of region r, ordered by their smallest point.
template <class Mesh>
std::vector<Region_loop> region_loops(const Split_mesh<Mesh>& s, const std::vector<std::size_t>& region,
                                      std::size_t r)
{
  const Mesh& m = s.mesh;
  const auto side = [&](std::size_t h) { return side_of(s.face_of(h), region); };
  std::vector<char> seen(m.number_of_halfedges(), 0);
  std::vector<Region_loop> loops;
  for (auto hh : m.halfedges()) {
    const std::size_t start = std::size_t(hh);
    if (seen[start] || side(start) != r || side(s.opposite(start)) == r)
      continue;
    Region_loop loop;
    std::size_t h = start;
    do {
      seen[h] = 1;
      loop.halfedges.push_back(h);
      loop.vertices.push_back(std::size_t(m.source(s.half(h))));
      std::size_t g = std::size_t(m.next(s.half(h)));
      while (side(s.opposite(g)) == r)
        g = std::size_t(m.next(s.half(s.opposite(g))));
      h = g;
    } while (!seen[h]);
    loop.smallest = *std::min_element(loop.vertices.begin(), loop.vertices.end(), [&](std::size_t a, std::size_t b) {
      return point_less(s.points[a], s.points[b]);
    });
    loops.push_back(std::move(loop));
  }
  std::sort(loops.begin(), loops.end(), [&](const Region_loop& a, const Region_loop& b) {
    return point_less(s.points[a.smallest], s.points[b.smallest]);
  });
  return loops;
}

/// The key of a face in the nearest-boundary Dijkstra: (distance, rank of its boundary).
struct Split_key
{
  double distance = std::numeric_limits<double>::infinity();
  std::size_t rank = no_region;
  bool operator<(const Split_key& o) const { return std::tie(distance, rank) < std::tie(o.distance, o.rank); }
};

/// The nearest boundary (its rank in `loops`) of every face of region r; the keys in `key`.
template <class Mesh>
std::vector<std::size_t> nearest_boundary(const Split_mesh<Mesh>& s, const std::vector<std::size_t>& region,
                                          std::size_t r, const std::vector<Region_loop>& loops,
                                          std::vector<Split_key>& key)
{
  CGAL_SMA_USE_VECTOR_3_HELPERS;
  const Mesh& m = s.mesh;
  key.assign(m.number_of_faces(), Split_key());
  using Item = std::pair<Split_key, std::size_t>;
  const auto greater = [](const Item& a, const Item& b) { return b.first < a.first || (!(a.first < b.first) && b.second < a.second); };
  std::priority_queue<Item, std::vector<Item>, decltype(greater)> queue(greater);
  const auto offer = [&](std::size_t f, Split_key k) {
    if (k < key[f]) {
      key[f] = k;
      queue.push({k, f});
    }
  };
  for (std::size_t j = 0; j < loops.size(); ++j)
    for (std::size_t h : loops[j].halfedges) {
      const auto hh = s.half(h);
      const Vec3 mid = 0.5 * (s.points[std::size_t(m.source(hh))] + s.points[std::size_t(m.target(hh))]);
      const std::size_t f = s.face_of(h);
      offer(f, Split_key{norm(s.centroid[f] - mid), j});
    }
  while (!queue.empty()) {
    const auto [k, f] = queue.top();
    queue.pop();
    if (key[f] < k)
      continue; // stale
    for (auto h : CGAL::halfedges_around_face(m.halfedge(s.face(f)), m)) {
      const std::size_t g = s.face_of(s.opposite(std::size_t(h)));
      if (g != no_region && region[g] == r)
        offer(g, Split_key{k.distance + norm(s.centroid[g] - s.centroid[f]), k.rank});
    }
  }
  std::vector<std::size_t> label(m.number_of_faces(), no_region);
  for (std::size_t f = 0; f < label.size(); ++f)
    if (region[f] == r)
      label[f] = key[f].rank;
  return label;
}

/// The faces around vertex v in cyclic order (no_region for the border).
template <class Mesh>
std::vector<std::size_t> faces_around(const Split_mesh<Mesh>& s, std::size_t v)
{
  std::vector<std::size_t> around;
  const auto vv = typename Mesh::Vertex_index(typename Mesh::size_type(v));
  for (auto h : CGAL::halfedges_around_target(s.mesh.halfedge(vv), s.mesh))
    around.push_back(s.face_of(std::size_t(h)));
  return around;
}

/// The smallest gap between two fans of `pinched` around a vertex (faces of other labels, none
/// along its own boundary, no border) joins `pinched`; false when there is none.
inline bool fill_gap(const std::vector<std::size_t>& around, std::size_t pinched, std::vector<std::size_t>& label,
                     const std::vector<std::size_t>& anchor, const std::vector<Vec3>& centroid)
{
  const std::size_t n = around.size();
  const auto lab = [&](std::size_t i) { return around[i % n] == no_region ? no_region : label[around[i % n]]; };
  std::size_t best_first = 0, best_size = 0;
  Vec3 best_least{{0, 0, 0}};
  for (std::size_t i = 0; i < n; ++i) {
    if (lab(i) == pinched || lab(i + n - 1) != pinched)
      continue; // not the start of a gap
    std::size_t size = 0;
    bool free = true;
    // a gap that starts at the border is not free: its least centroid is never used
    Vec3 least = around[i] == no_region ? Vec3{{0, 0, 0}} : centroid[around[i]];
    for (; lab(i + size) != pinched && size < n; ++size) {
      free = free && lab(i + size) != no_region && anchor[around[(i + size) % n]] != lab(i + size);
      if (free)
        least = std::min(least, centroid[around[(i + size) % n]]);
    }
    // the smallest gap; between equal ones, that of the smallest centroid (not the first met)
    if (free && (best_size == 0 || size < best_size || (size == best_size && least < best_least))) {
      best_first = i;
      best_size = size;
      best_least = least;
    }
  }
  for (std::size_t j = 0; j < best_size; ++j)
    label[around[(best_first + j) % n]] = pinched;
  return best_size > 0;
}

/// One pinch of `label` at v repaired (see the file comment); false when v has none or none of
/// its fans can be given to a neighbour.
template <class Mesh>
bool repair_pinch(const Split_mesh<Mesh>& s, std::size_t v, std::vector<std::size_t>& label,
                  const std::vector<Split_key>& key, const std::vector<std::size_t>& anchor)
{
  const auto around = faces_around(s, v);
  const std::size_t n = around.size();
  const auto lab = [&](std::size_t i) { return around[i % n] == no_region ? no_region : label[around[i % n]]; };
  struct Run { std::size_t label, first, size; Split_key farthest; bool anchored; Vec3 least; };
  std::vector<Run> runs; // maximal runs of one label, starting after a change of label
  for (std::size_t i = 0; i < n; ++i) {
    if (lab(i) == no_region || lab(i) == lab(i + n - 1))
      continue;
    Run run{lab(i), i, 0, Split_key{-1, 0}, false, s.centroid[around[i]]};
    for (std::size_t j = i; lab(j) == run.label && run.size < n; ++j, ++run.size) {
      run.farthest = std::max(run.farthest, key[around[j % n]]);
      run.anchored = run.anchored || anchor[around[j % n]] == run.label;
      run.least = std::min(run.least, s.centroid[around[j % n]]);
    }
    runs.push_back(run);
  }
  // the pinched label of smallest rank; its run of fewest faces (then the farthest from it)
  std::size_t pinched = no_region;
  for (const auto& a : runs)
    for (const auto& b : runs)
      if (&a != &b && a.label == b.label && a.label < pinched)
        pinched = a.label;
  if (pinched == no_region)
    return false;
  // the run to give away: preferably not along the label's own boundary, then the smallest,
  // then the farthest from the boundary, then that of the smallest centroid (never the first
  // met: the order around v depends on the numbering)
  const Run* worst = nullptr;
  const auto worse = [](const Run& a, const Run& b) {
    return std::make_tuple(!a.anchored, b.size, a.farthest, b.least) > std::make_tuple(!b.anchored, a.size, b.farthest, a.least);
  };
  for (const auto& run : runs)
    if (run.label == pinched && (!worst || worse(run, *worst)))
      worst = &run;
  // every fan along the label's boundary: fill a gap between two of them instead
  if (worst->anchored && fill_gap(around, pinched, label, anchor, s.centroid))
    return true;
  // it goes to the neighbour in the fan (the face next to either end) of smaller key
  const std::size_t before = around[(worst->first + n - 1) % n], after = around[(worst->first + worst->size) % n];
  std::size_t target = no_region;
  for (std::size_t f : {before, after})
    if (f != no_region && label[f] != no_region && (target == no_region || key[f] < key[target]))
      target = f;
  if (target == no_region)
    return false;
  for (std::size_t j = 0; j < worst->size; ++j)
    label[around[(worst->first + j) % n]] = label[target];
  return true;
}

/// The edge-connected components of the faces of each label (faces of no_region are outside):
/// `component[f]`, and the faces of each component.
template <class Mesh>
std::vector<std::vector<std::size_t>> label_components(const Split_mesh<Mesh>& s, const std::vector<std::size_t>& label)
{
  std::vector<std::vector<std::size_t>> components;
  std::vector<char> seen(label.size(), 0);
  for (std::size_t start = 0; start < label.size(); ++start) {
    if (label[start] == no_region || seen[start])
      continue;
    components.emplace_back(1, start);
    seen[start] = 1;
    for (std::size_t i = 0; i < components.back().size(); ++i) {
      const std::size_t f = components.back()[i];
      for (auto h : CGAL::halfedges_around_face(s.mesh.halfedge(s.face(f)), s.mesh)) {
        const std::size_t g = s.face_of(s.opposite(std::size_t(h)));
        if (g != no_region && !seen[g] && label[g] == label[f]) {
          seen[g] = 1;
          components.back().push_back(g);
        }
      }
    }
  }
  return components;
}

/// Every component of a label but the one with the most faces along the label's boundary
/// (then the nearest face) goes to the neighbouring label it shares the most edges with (then
/// the smaller label); returns how many.
template <class Mesh>
std::size_t merge_stray_components(const Split_mesh<Mesh>& s, std::vector<std::size_t>& label,
                                   const std::vector<Split_key>& key, const std::vector<std::size_t>& anchor)
{
  const auto components = label_components(s, label);
  std::vector<const std::vector<std::size_t>*> main_of; // by label
  // by label: the anchored faces, the nearest key and the smallest centroid of its main component
  std::vector<std::tuple<std::size_t, Split_key, Vec3>> best;
  for (const auto& c : components) {
    const std::size_t l = label[c.front()];
    if (l >= main_of.size()) {
      main_of.resize(l + 1, nullptr);
      best.resize(l + 1, {0, Split_key(), Vec3{{0, 0, 0}}});
    }
    std::tuple<std::size_t, Split_key, Vec3> mine{0, Split_key(), s.centroid[c.front()]};
    for (std::size_t f : c) {
      std::get<0>(mine) += anchor[f] == l ? 1 : 0;
      std::get<1>(mine) = std::min(std::get<1>(mine), key[f]);
      std::get<2>(mine) = std::min(std::get<2>(mine), s.centroid[f]);
    }
    const bool better = !main_of[l] || std::get<0>(mine) > std::get<0>(best[l]) ||
                        (std::get<0>(mine) == std::get<0>(best[l]) &&
                         std::tie(std::get<1>(mine), std::get<2>(mine)) < std::tie(std::get<1>(best[l]), std::get<2>(best[l])));
    if (better) {
      best[l] = mine;
      main_of[l] = &c;
    }
  }
  // the targets are chosen on the labels as they are, then applied (independent of the order)
  std::vector<std::pair<const std::vector<std::size_t>*, std::size_t>> moves;
  for (const auto& c : components) {
    const std::size_t l = label[c.front()];
    if (main_of[l] == &c)
      continue;
    std::vector<std::pair<std::size_t, std::size_t>> shared; // (label, edges)
    for (std::size_t f : c)
      for (auto h : CGAL::halfedges_around_face(s.mesh.halfedge(s.face(f)), s.mesh)) {
        const std::size_t g = s.face_of(s.opposite(std::size_t(h)));
        if (g == no_region || label[g] == no_region || label[g] == l)
          continue;
        auto it = std::find_if(shared.begin(), shared.end(), [&](const auto& p) { return p.first == label[g]; });
        if (it == shared.end())
          shared.push_back({label[g], 1});
        else
          ++it->second;
      }
    if (shared.empty())
      continue;
    const auto target = *std::min_element(shared.begin(), shared.end(), [](const auto& a, const auto& b) {
      return a.second > b.second || (a.second == b.second && a.first < b.first);
    });
    moves.push_back({&c, target.first});
  }
  for (const auto& [c, target] : moves)
    for (std::size_t f : *c)
      label[f] = target;
  return moves.size();
}

/// Repairs every pinch of `label` (faces of no_region are outside), vertices in the order of
/// their points, then gives the stray components of each label to a neighbour, in rounds until
/// neither is left; returns the repairs, or throws through `fail` when they do not settle.
template <class Mesh>
std::size_t repair_pinches(const Split_mesh<Mesh>& s, std::vector<std::size_t>& label,
                           const std::vector<Split_key>& key, const std::vector<std::size_t>& anchor,
                           const std::function<void(const std::string&)>& fail)
{
  std::vector<std::size_t> order(s.mesh.number_of_vertices());
  for (std::size_t v = 0; v < order.size(); ++v)
    order[v] = v;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return point_less(s.points[a], s.points[b]); });
  const auto label_of = [&](typename Mesh::Face_index f) { return label[std::size_t(f)]; };
  std::size_t repairs = 0;
  for (std::size_t round = 0; round < 64; ++round) {
    bool clean = true;
    for (std::size_t v : order) {
      const auto vv = typename Mesh::Vertex_index(typename Mesh::size_type(v));
      if (s.mesh.is_isolated(vv) || !segmentation::is_pinch(s.mesh, vv, label_of))
        continue;
      clean = false;
      if (!repair_pinch(s, v, label, key, anchor))
        fail("the regions pinch at a vertex no neighbouring region can take a fan of");
      ++repairs;
    }
    const std::size_t merged = merge_stray_components(s, label, key, anchor);
    if (clean && merged == 0)
      return repairs;
    repairs += merged;
  }
  fail("the regions still pinch after 64 rounds of repairs");
  return repairs;
}

/// The counts of region r: faces, vertices, edges, and its area.
template <class Mesh>
segmentation::Patch_counts region_counts(const Split_mesh<Mesh>& s, const std::vector<std::size_t>& region,
                                         std::size_t r, double& area)
{
  segmentation::Patch_counts c;
  std::vector<char> seen(s.mesh.number_of_vertices(), 0);
  area = 0;
  for (auto f : s.mesh.faces()) {
    if (region[std::size_t(f)] != r)
      continue;
    ++c.faces;
    area += s.area[std::size_t(f)];
    for (auto v : CGAL::vertices_around_face(s.mesh.halfedge(f), s.mesh))
      if (!seen[std::size_t(v)]) {
        seen[std::size_t(v)] = 1;
        ++c.vertices;
      }
  }
  for (auto e : s.mesh.edges()) {
    const std::size_t h = std::size_t(s.mesh.halfedge(e));
    if (side_of(s.face_of(h), region) == r || side_of(s.face_of(s.opposite(h)), region) == r)
      ++c.edges;
  }
  return c;
}

/// Whether region r is edge-connected.
template <class Mesh>
bool region_connected(const Split_mesh<Mesh>& s, const std::vector<std::size_t>& region, std::size_t r)
{
  std::vector<std::size_t> stack;
  std::vector<char> seen(region.size(), 0);
  std::size_t total = 0, reached = 0;
  for (std::size_t f = 0; f < region.size(); ++f)
    if (region[f] == r) {
      ++total;
      if (stack.empty() && reached == 0) {
        stack.push_back(f);
        seen[f] = 1;
        reached = 1;
      }
    }
  while (!stack.empty()) {
    const std::size_t f = stack.back();
    stack.pop_back();
    for (auto h : CGAL::halfedges_around_face(s.mesh.halfedge(s.face(f)), s.mesh)) {
      const std::size_t g = s.face_of(s.opposite(std::size_t(h)));
      if (g != no_region && region[g] == r && !seen[g]) {
        seen[g] = 1;
        ++reached;
        stack.push_back(g);
      }
    }
  }
  return reached == total;
}


/// The split of a body, on the body as a mesh of its own (copy indices).
struct Split_result
{
  struct Sub_patch
  {
    std::size_t faces = 0, boundaries = 0, level = 0, node = 0;
    long euler = 0;
    double area = 0;
    std::vector<std::size_t> original; // the body's boundaries (ranks) among its boundary cycles
  };
  struct Curve
  {
    std::vector<std::size_t> vertices;
    std::size_t sub = 0, node = 0; // the sub-patch it bounds (no_region: a body split further)
    Vec3 barycenter{{0, 0, 0}};
    double length = 0;
  };
  struct Node
  {
    Vec3 point{{0, 0, 0}};
    std::size_t parent = no_region, level = 1, region_faces = 0;
  };
  std::vector<std::size_t> face_sub;  // by copy face
  std::vector<Sub_patch> subs;
  std::vector<Curve> curves;
  std::vector<Node> nodes;
  std::vector<std::vector<std::size_t>> original_loops; // copy vertices, in rank order
  std::size_t pinch_repairs = 0;
  double area = 0;
};

/// The recursive split of Section 5.1 (see the file comment) on a body `s` (all its faces in
/// region 0, its boundary cycles those of the copy).
template <class Mesh>
class Body_splitter
{
public:
  using Fail = std::function<void(const std::string&)>;
  Body_splitter(const Split_mesh<Mesh>& s, double small_fraction, std::size_t max_levels, Fail fail)
    : s_(s), region_(s.mesh.number_of_faces(), 0), small_(small_fraction), max_levels_(max_levels), fail_(std::move(fail))
  {}

  Split_result run()
  {
    for (const auto& loop : region_loops(s_, region_, 0))
      out_.original_loops.push_back(loop.vertices);
    original_of_vertex_.assign(s_.mesh.number_of_vertices(), no_region);
    for (std::size_t j = 0; j < out_.original_loops.size(); ++j)
      for (std::size_t v : out_.original_loops[j])
        original_of_vertex_[v] = j;
    for (double a : s_.area)
      out_.area += a;
    split(0, 1, no_region);
    out_.face_sub.assign(region_.size(), no_region);
    for (std::size_t f = 0; f < region_.size(); ++f)
      out_.face_sub[f] = final_of_region_[region_[f]];
    for (auto& curve : out_.curves)
      curve.sub = final_of_region_[curve.sub];
    return std::move(out_);
  }

private:
  const Split_mesh<Mesh>& s_;
  std::vector<std::size_t> region_;
  std::size_t regions_ = 1;
  std::vector<std::size_t> final_of_region_ = std::vector<std::size_t>(1, no_region);
  std::vector<std::size_t> original_of_vertex_;
  double small_;
  std::size_t max_levels_;
  Fail fail_;
  Split_result out_;

  /// Whether `loop` is a boundary of the body (every edge on the copy's border).
  bool on_body_border(const Region_loop& loop) const
  {
    for (std::size_t h : loop.halfedges)
      if (s_.face_of(s_.opposite(h)) != no_region)
        return false;
    return true;
  }

  void split(std::size_t r, std::size_t level, std::size_t parent)
  {
    const auto loops = region_loops(s_, region_, r);
    std::vector<Split_key> key;
    std::vector<std::size_t> label = nearest_boundary(s_, region_, r, loops, key);
    std::vector<std::size_t> anchor(label.size(), no_region); // the boundary a face is along
    for (std::size_t j = loops.size(); j-- > 0;)
      for (std::size_t h : loops[j].halfedges)
        anchor[s_.face_of(h)] = j;
    out_.pinch_repairs += repair_pinches(s_, label, key, anchor, fail_);
    // one new region per boundary that kept faces, in rank order
    std::vector<std::size_t> child(loops.size(), no_region), children;
    for (std::size_t f = 0; f < label.size(); ++f)
      if (label[f] != no_region && child[label[f]] == no_region)
        child[label[f]] = 0;
    for (auto& c : child)
      if (c == 0) {
        c = regions_++;
        children.push_back(c);
        final_of_region_.push_back(no_region);
      }
    if (children.size() < 2)
      fail_("the faces nearest to each boundary form one region only");
    for (std::size_t f = 0; f < label.size(); ++f)
      if (label[f] != no_region)
        region_[f] = child[label[f]];
    const std::size_t node = out_.nodes.size();
    out_.nodes.push_back(Split_result::Node{{{0, 0, 0}}, parent, level, 0});
    std::vector<Split_result::Sub_patch> info;
    std::vector<std::vector<Region_loop>> child_loops;
    for (std::size_t c : children) {
      info.push_back(describe(c, level, node));
      child_loops.push_back(region_loops(s_, region_, c));
      out_.nodes[node].region_faces += info.back().faces;
    }
    add_curves(children, child_loops, node);
    for (std::size_t i = 0; i < children.size(); ++i) {
      const auto& sub = info[i];
      if (sub.boundaries >= 3 && !(sub.area < small_ * out_.area)) {
        if (level >= max_levels_)
          fail_("a sub-patch is still a body after " + std::to_string(max_levels_) + " levels of splits");
        split(children[i], level + 1, node);
        continue;
      }
      final_of_region_[children[i]] = out_.subs.size();
      out_.subs.push_back(sub);
    }
  }

  /// The counts of a new region, checked to be a connected 0-genus surface with boundary.
  Split_result::Sub_patch describe(std::size_t c, std::size_t level, std::size_t node)
  {
    Split_result::Sub_patch sub;
    const auto counts = region_counts(s_, region_, c, sub.area);
    const auto loops = region_loops(s_, region_, c);
    sub.faces = std::size_t(counts.faces);
    sub.boundaries = loops.size();
    sub.euler = counts.euler();
    sub.level = level;
    sub.node = node;
    if (!region_connected(s_, region_, c))
      fail_("the faces nearest to one boundary are not edge-connected");
    if (sub.euler != 2 - long(sub.boundaries))
      fail_("a region has Euler characteristic " + std::to_string(sub.euler) + " with " +
            std::to_string(sub.boundaries) + " boundaries, not genus 0");
    for (const auto& loop : loops)
      if (on_body_border(loop))
        sub.original.push_back(original_of_vertex_[loop.vertices.front()]);
    std::sort(sub.original.begin(), sub.original.end());
    return sub;
  }

  /// The boundary cycles of the children that run along a sibling: the split curves of `node`,
  /// whose barycenters' centroid is the node.
  void add_curves(const std::vector<std::size_t>& children, const std::vector<std::vector<Region_loop>>& loops,
                  std::size_t node)
  {
    CGAL_SMA_USE_VECTOR_3_HELPERS;
    Vec3 sum{{0, 0, 0}};
    std::size_t count = 0;
    for (std::size_t i = 0; i < children.size(); ++i)
      for (const auto& loop : loops[i]) {
        const bool along_sibling = std::any_of(loop.halfedges.begin(), loop.halfedges.end(), [&](std::size_t h) {
          const std::size_t g = s_.face_of(s_.opposite(h));
          return g != no_region && std::find(children.begin(), children.end(), region_[g]) != children.end();
        });
        if (!along_sibling)
          continue;
        Split_result::Curve curve;
        curve.vertices = loop.vertices;
        curve.sub = children[i];
        curve.node = node;
        std::vector<Vec3> points;
        for (std::size_t v : loop.vertices)
          points.push_back(s_.points[v]);
        const Section section = loop_section(points);
        curve.barycenter = section.center;
        curve.length = section.length;
        sum = sum + curve.barycenter;
        ++count;
        out_.curves.push_back(std::move(curve));
      }
    out_.nodes[node].point = (1.0 / double(count)) * sum;
  }
};

} // namespace deformation
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DEFORMATION_BODY_SPLIT_H
