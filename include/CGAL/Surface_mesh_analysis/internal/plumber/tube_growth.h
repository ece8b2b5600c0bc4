// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PLUMBER_TUBE_GROWTH_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PLUMBER_TUBE_GROWTH_H

// Plumber (thesis, Section 2.8): limb regions, medial loops, tube growth, bodies, on the flat
// mesh of the sphere tracer (internal/bubbles/sphere_tracing.h).
//
// - "Identification of tube candidates from limb vertices": limb triangles (three limb vertices,
//   not yet in a tube) grown into edge-connected regions, in face-index order of their seeds.
// - "Medial loop generation": the region's boundary loops (cycles of region-boundary edges, a
//   pinched vertex splitting them); the two longest, L and R; a breadth-first search from each
//   (edge-path distance in hops, an exact integer) over the region's edges; a vertex is on L's
//   side when d_L ≤ d_R. The medial loop is the set of "medial edges" joining the two sides, cut
//   at their midpoints (the thesis's construction); the mesh is not modified.
// - "Loop expansion": each sphere of radius R is traced twice from the same start faces, on the
//   faces in no tube (tracer A: the new loops; "backward" loops, on marked faces, are not seen)
//   and on the faces in no other tube (tracer B: the whole section); the face subsets are the
//   tracers' flat meshes, updated in place as faces are marked (see `Tube_grower::cut`); each
//   step's decision is in `grow_direction`.
// - "Multi-scale analysis": marks persist from scale to scale; bodies are the connected
//   components of the faces left.
//
// Every inside / crossing decision is the tracer's exact predicate; lengths and centroids are
// doubles that only choose among loops and place the next sphere.

#include <CGAL/Surface_mesh_analysis/internal/bubbles/sphere_tracing.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace plumber {

CGAL_SMA_USE_VECTOR_3_HELPERS;
using bubbles::Index;
using bubbles::no_index;

constexpr std::size_t none = (std::numeric_limits<std::size_t>::max)();

/// Options of the growth (the public options, resolved).
struct Growth_settings
{
  bool strict = false;
  double growth_factor = 2;
  double strict_factor = 1.2;
};

/// One skeleton node: a loop's barycenter and mean radius.
struct Node
{
  Vec3 center{0, 0, 0};
  double radius = 0;
};

/// A segment as the engine builds it (converted to `Plumber_segment` by the public layer).
struct Raw_segment
{
  int kind = 2;             // 0 tube, 1 cap, 2 body (the order of Plumber_segment_kind)
  std::size_t scale = none;
  std::size_t tube = none;  // for a cap: its tube's segment index
  std::vector<Node> skeleton;
};

/// Time spent in each stage and the work done (the benchmark reads them).
struct Statistics
{
  double regions_ms = 0, medial_ms = 0, growth_ms = 0;
  std::size_t regions = 0, candidates = 0, tubes = 0, spheres = 0;
};

/// Why a direction of growth stopped (for the tests and the benchmark).
enum class Stop { no_start, too_long, bifurcation, not_tubular, meets_other, cap, closure, guard };

template <class GeomTraits, class face_descriptor, class FaceIndexMap>
class Tube_grower
{
public:
  using Point_3 = typename GeomTraits::Point_3;
  using FT = typename GeomTraits::FT;
  using Flat = bubbles::Flat_mesh<Point_3, face_descriptor>;
  using Tracer = bubbles::Sphere_tracer<GeomTraits, face_descriptor>;

  Tube_grower(std::shared_ptr<Flat> flat, const GeomTraits& gt, FaceIndexMap fim, Growth_settings settings)
    : flat_(flat), flat_b_(std::make_shared<Flat>(*flat)), original_opposite_(flat->corner_opposite),
      tracer_(flat, gt), tracer_b_(flat_b_, gt), fim_(fim), settings_(settings)
  {
    const std::size_t nf = flat_->faces.size(), nv = flat_->coords.size();
    face_segment.assign(nf, none);
    face_stamp_.assign(nf, 0);
    in_set_.assign(nf, 0);
    local_.assign(nv, no_index);
    tracer_.keep_points = true;
    tracer_.keep_region = true;
  }

  std::vector<std::size_t> face_segment; // by face index: the segment, `none` while unmarked
  std::vector<Raw_segment> segments;
  Statistics stats;

  /// One scale: every limb region of the not yet marked faces (limb: by vertex index).
  template <class Clock>
  void run_scale(std::size_t scale, double R, const std::vector<char>& limb, Clock clock)
  {
    scale_ = scale;
    R_ = R;
    const std::size_t nf = flat_->faces.size();
    std::vector<char> assigned(nf, 0);
    for (std::size_t f = 0; f < nf; ++f) {
      if (assigned[f] || !is_limb_face(Index(f), limb))
        continue;
      auto t0 = clock();
      std::vector<Index> region = grow_region(Index(f), limb, assigned);
      ++stats.regions;
      stats.regions_ms += clock() - t0;
      try_region(region, clock);
    }
  }

  /// The bodies: connected components of the faces left.
  void make_bodies()
  {
    const std::size_t nf = flat_->faces.size();
    for (std::size_t f = 0; f < nf; ++f) {
      if (face_segment[f] != none)
        continue;
      const std::size_t id = segments.size();
      segments.push_back(Raw_segment());
      std::vector<Index> stack{Index(f)};
      face_segment[f] = id;
      while (!stack.empty()) {
        const Index g = stack.back();
        stack.pop_back();
        for (Index k = 0; k < 3; ++k) {
          const Index o = original_opposite_[3 * g + k];
          if (o != no_index && face_segment[o / 3] == none) {
            face_segment[o / 3] = id;
            stack.push_back(o / 3);
          }
        }
      }
    }
  }

  std::vector<Stop> stops; // every direction's reason to stop, in order

private:
  // --- small helpers ----------------------------------------------------------------------------

  Index vertex_of(Index corner) const { return flat_->corner_vertex[corner]; }
  const Vec3& position(Index v) const { return flat_->coords[v]; }
  bool marked(Index f) const { return face_segment[f] != none; }

  bool is_limb_face(Index f, const std::vector<char>& limb) const
  {
    if (marked(f))
      return false;
    for (Index k = 0; k < 3; ++k)
      if (!limb[vertex_of(3 * f + k)])
        return false;
    return true;
  }

  // A new stamp for the "in this set" words (faces or vertices), cleared on overflow.
  static unsigned next_stamp(unsigned& counter, std::vector<unsigned>& words)
  {
    if (++counter == 0) {
      std::fill(words.begin(), words.end(), 0u);
      counter = 1;
    }
    return counter;
  }

  // Faces leave a tracer's subset for good: the flat mesh is shared with the tracer, which only
  // reads it during `run()`, so cutting a marked face's edges here makes every later sphere treat
  // them as a border, as a face subset built from scratch would (without the O(V + F) copy).
  void cut(Flat& flat, Index f)
  {
    flat.allowed[f] = 0;
    for (Index k = 0; k < 3; ++k) {
      const Index c = 3 * f + k, o = original_opposite_[c];
      flat.corner_opposite[c] = no_index;
      if (o != no_index)
        flat.corner_opposite[o] = no_index;
    }
  }

  void mark_all(const std::vector<Index>& faces, std::size_t segment)
  {
    for (Index f : faces) {
      face_segment[f] = segment;
      cut(*flat_, f);
    }
  }

  // --- limb regions -------------------------------------------------------------------------------

  // The limb triangles edge-connected to `seed` (breadth-first search, thesis: "Computational
  // complexity").
  std::vector<Index> grow_region(Index seed, const std::vector<char>& limb, std::vector<char>& assigned)
  {
    std::vector<Index> region{seed};
    assigned[seed] = 1;
    for (std::size_t i = 0; i < region.size(); ++i)
      for (Index k = 0; k < 3; ++k) {
        const Index o = original_opposite_[3 * region[i] + k];
        if (o == no_index)
          continue;
        const Index g = o / 3;
        if (!assigned[g] && is_limb_face(g, limb)) {
          assigned[g] = 1;
          region.push_back(g);
        }
      }
    return region;
  }

  struct Loop
  {
    std::vector<Index> vertices;
    double length = 0;
  };

  void enter_set(const std::vector<Index>& faces)
  {
    for (Index f : faces)
      in_set_[f] = 1;
  }
  void leave_set(const std::vector<Index>& faces)
  {
    for (Index f : faces)
      in_set_[f] = 0;
  }
  bool boundary_corner(Index c) const
  {
    const Index o = original_opposite_[c];
    return o == no_index || !in_set_[o / 3];
  }

  // The boundary loops of the face set in `in_set_`: from a boundary corner, the next one is found
  // by turning around its target inside the set, which separates loops meeting at a vertex.
  std::vector<Loop> boundary_loops(const std::vector<Index>& faces) const
  {
    std::vector<Loop> loops;
    // Boundary corners are few (about the square root of the faces): a sorted list suffices.
    std::vector<Index> corners;
    for (Index f : faces)
      for (Index k = 0; k < 3; ++k)
        if (boundary_corner(3 * f + k))
          corners.push_back(3 * f + k);
    std::sort(corners.begin(), corners.end());
    std::vector<char> done(corners.size(), 0);
    auto index_of = [&](Index c) {
      return std::size_t(std::lower_bound(corners.begin(), corners.end(), c) - corners.begin());
    };
    for (std::size_t s = 0; s < corners.size(); ++s) {
      if (done[s])
        continue;
      Loop loop;
      std::vector<double> lengths;
      Index c = corners[s];
      for (std::size_t guard = 0; guard <= corners.size(); ++guard) {
        const std::size_t i = index_of(c);
        if (done[i])
          break;
        done[i] = 1;
        const Index a = vertex_of(c), b = vertex_of(Flat::next_corner(c));
        loop.vertices.push_back(a);
        lengths.push_back(norm(position(b) - position(a)));
        // Turn around b inside the set until a boundary corner leaves b.
        Index g = Flat::next_corner(c);
        for (std::size_t turn = 0; turn <= faces.size() && !boundary_corner(g); ++turn)
          g = Flat::next_corner(original_opposite_[g]);
        c = g;
      }
      // Summed in increasing order: the same double whatever the loop's starting corner.
      std::sort(lengths.begin(), lengths.end());
      for (double l : lengths)
        loop.length += l;
      loops.push_back(std::move(loop));
    }
    return loops;
  }

  // Lexicographic order of vertex positions (a tie-break independent of the indices).
  bool position_less(Index a, Index b) const { return position(a) < position(b); }

  Index smallest_vertex(const std::vector<Index>& vertices) const
  {
    Index best = vertices.front();
    for (Index v : vertices)
      if (position_less(v, best))
        best = v;
    return best;
  }

  // Longer first; equal lengths by their smallest vertex position.
  bool loop_before(const Loop& a, const Loop& b) const
  {
    if (a.length != b.length)
      return a.length > b.length;
    return position_less(smallest_vertex(a.vertices), smallest_vertex(b.vertices));
  }

  // Hop distances from `sources` over the edges of the set's faces into `dist` (`stamp` marks
  // the vertices reached).
  void bfs(const std::vector<Index>& sources, const std::vector<std::vector<Index>>& adjacency,
           const std::vector<Index>& local, std::vector<std::size_t>& dist)
  {
    std::vector<Index> queue;
    std::vector<char> seen(adjacency.size(), 0);
    for (Index v : sources) {
      const Index i = local[v];
      if (!seen[i]) {
        seen[i] = 1;
        dist[i] = 0;
        queue.push_back(i);
      }
    }
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (Index j : adjacency[queue[q]])
        if (!seen[j]) {
          seen[j] = 1;
          dist[j] = dist[queue[q]] + 1;
          queue.push_back(j);
        }
  }

  struct Medial_loop
  {
    Node node;
    std::vector<Index> faces; // the faces holding a medial edge
    bool found = false;
  };

  // Two-front propagation from L and R; the medial edges join the two sides.
  Medial_loop medial_loop(const std::vector<Index>& faces, const Loop& L, const Loop& Rl)
  {
    // Local numbering of the set's vertices and its edge adjacency.
    std::vector<Index> vertices;
    for (Index f : faces)
      for (Index k = 0; k < 3; ++k)
        vertices.push_back(vertex_of(3 * f + k));
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    for (std::size_t i = 0; i < vertices.size(); ++i)
      local_[vertices[i]] = Index(i);
    std::vector<std::vector<Index>> adjacency(vertices.size());
    for (Index f : faces)
      for (Index k = 0; k < 3; ++k) {
        const Index c = 3 * f + k, a = local_[vertex_of(c)], b = local_[vertex_of(Flat::next_corner(c))];
        adjacency[a].push_back(b);
        adjacency[b].push_back(a);
      }
    const std::size_t infinity = (std::numeric_limits<std::size_t>::max)();
    std::vector<std::size_t> dl(vertices.size(), infinity), dr(vertices.size(), infinity);
    bfs(L.vertices, adjacency, local_, dl);
    bfs(Rl.vertices, adjacency, local_, dr);
    auto on_l = [&](Index v) { return dl[local_[v]] <= dr[local_[v]]; };

    Medial_loop m;
    Vec3 weighted{0, 0, 0};
    double total = 0;
    std::vector<Vec3> midpoints;
    for (Index f : faces) {
      Vec3 mid[3];
      int count = 0;
      for (Index k = 0; k < 3; ++k) {
        const Index c = 3 * f + k;
        const Index a = vertex_of(c), b = vertex_of(Flat::next_corner(c));
        if (on_l(a) != on_l(b)) {
          mid[count++] = 0.5 * (position(a) + position(b));
          // Each medial edge once: from the face of its smaller corner, or its only face in the set.
          const Index o = original_opposite_[c];
          if (o == no_index || !in_set_[o / 3] || c < o)
            midpoints.push_back(mid[count - 1]);
        }
      }
      if (count == 2) {
        const double l = norm(mid[1] - mid[0]);
        weighted = weighted + l * (0.5 * (mid[0] + mid[1]));
        total += l;
        m.faces.push_back(f);
      }
    }
    for (Index v : vertices)
      local_[v] = no_index;
    if (midpoints.empty())
      return m;
    if (total > 0) {
      m.node.center = (1 / total) * weighted;
    } else {
      Vec3 sum{0, 0, 0};
      for (const Vec3& p : midpoints)
        sum = sum + p;
      m.node.center = (1. / double(midpoints.size())) * sum;
    }
    double r = 0;
    for (const Vec3& p : midpoints)
      r += norm(p - m.node.center);
    m.node.radius = r / double(midpoints.size());
    m.found = !m.faces.empty();
    return m;
  }

  // --- spheres ------------------------------------------------------------------------------------

  struct Sphere
  {
    std::vector<bubbles::Traced_curve> closed, open; // on the faces in no tube
    std::vector<Index> region;
    std::size_t section_closed = 0, section_open = 0; // on the faces in no other tube
  };

  Point_3 to_point(const Vec3& p) const { return Point_3(p[0], p[1], p[2]); }

  // The faces among `candidates` (not marked, deduplicated) with a vertex strictly inside the
  // ball of the tracer's current center: they meet the open ball, as the tracer's start faces must.
  std::vector<std::size_t> start_faces(const std::vector<Index>& candidates)
  {
    std::vector<std::size_t> start;
    for (Index f : candidates) {
      if (marked(f))
        continue;
      for (Index k = 0; k < 3; ++k)
        if (tracer_.inside_ball(vertex_of(3 * f + k), 0)) {
          start.push_back(f);
          break;
        }
    }
    return start;
  }

  // Traces the sphere S(center, R) on the unmarked faces from the candidate start faces.
  bool trace(const Vec3& center, const std::vector<Index>& candidates, Sphere& sphere, bool section = false)
  {
    const std::vector<double> radius{R_};
    tracer_.set_center(to_point(center), radius);
    const std::vector<std::size_t> start = start_faces(candidates);
    if (start.empty())
      return false;
    ++stats.spheres;
    auto traced = tracer_.run(to_point(center), start, radius);
    for (auto& c : traced[0].curves)
      (c.closed ? sphere.closed : sphere.open).push_back(std::move(c));
    for (const face_descriptor& f : traced[0].region)
      sphere.region.push_back(Index(get(fim_, f)));
    if (section) {
      const auto whole = tracer_b_.run(to_point(center), start, radius);
      for (const auto& c : whole[0].curves)
        ++(c.closed ? sphere.section_closed : sphere.section_open);
    }
    return true;
  }

  static Node node_of(const std::vector<const bubbles::Traced_curve*>& curves)
  {
    Node n;
    double total = 0;
    Vec3 weighted{0, 0, 0};
    for (const auto* c : curves) {
      total += c->length;
      weighted = weighted + c->length * c->centroid;
    }
    n.center = total > 0 ? (1 / total) * weighted : curves.front()->centroid;
    double r = 0;
    std::size_t count = 0;
    for (const auto* c : curves)
      for (const Vec3& p : c->points) {
        r += norm(p - n.center);
        ++count;
      }
    n.radius = count > 0 ? r / double(count) : 0;
    return n;
  }

  // The unmarked neighbours (across edges) of `faces`, deduplicated.
  std::vector<Index> neighbours(const std::vector<Index>& faces)
  {
    const unsigned stamp = next_stamp(stamp_counter_, face_stamp_);
    std::vector<Index> out;
    for (Index f : faces)
      for (Index k = 0; k < 3; ++k) {
        const Index o = original_opposite_[3 * f + k];
        if (o == no_index)
          continue;
        const Index g = o / 3;
        if (!marked(g) && face_stamp_[g] != stamp) {
          face_stamp_[g] = stamp;
          out.push_back(g);
        }
      }
    return out;
  }

  // --- one candidate --------------------------------------------------------------------------------

  template <class Clock>
  void try_region(const std::vector<Index>& region, Clock clock)
  {
    auto t0 = clock();
    enter_set(region);
    std::vector<Loop> loops = boundary_loops(region);
    leave_set(region);
    if (loops.empty()) {
      // A whole closed component is limb (a thin torus): the band U(p, R) around its smallest
      // vertex p stands for the region (an extension of the thesis, which needs boundaries).
      std::vector<Index> band = band_around(region);
      stats.medial_ms += clock() - t0;
      if (!band.empty())
        try_candidate(band, clock);
      return;
    }
    stats.medial_ms += clock() - t0;
    try_candidate(region, clock);
  }

  std::vector<Index> band_around(const std::vector<Index>& region)
  {
    std::vector<Index> vertices;
    for (Index f : region)
      vertices.push_back(vertex_of(3 * f));
    const Index p = smallest_vertex(vertices);
    std::vector<Index> incident;
    for (Index f : region)
      for (Index k = 0; k < 3; ++k)
        if (vertex_of(3 * f + k) == p)
          incident.push_back(f);
    Sphere s;
    if (!trace(position(p), incident, s) || s.closed.size() + s.open.size() < 2)
      return {};
    return s.region;
  }

  template <class Clock>
  void try_candidate(const std::vector<Index>& faces, Clock clock)
  {
    auto t0 = clock();
    enter_set(faces);
    std::vector<Loop> loops = boundary_loops(faces);
    if (loops.size() < 2) {
      leave_set(faces);
      stats.medial_ms += clock() - t0;
      return;
    }
    std::sort(loops.begin(), loops.end(), [&](const Loop& a, const Loop& b) { return loop_before(a, b); });
    ++stats.candidates;
    Medial_loop m = medial_loop(faces, loops[0], loops[1]);
    leave_set(faces);
    Sphere medial;
    const bool traced = m.found && trace(m.node.center, m.faces, medial);
    stats.medial_ms += clock() - t0;
    // "If M ∩ S(p, R) has not two boundary components, the candidate is discarded." A curve
    // ending on another tube's faces counts: the section runs partly on that tube.
    if (!traced || medial.closed.size() + medial.open.size() != 2)
      return;

    auto t1 = clock();
    const std::size_t tube = segments.size();
    segments.push_back(Raw_segment());
    segments[tube].kind = 0;
    segments[tube].scale = scale_;
    ++stats.tubes;
    mark_all(medial.region, tube);
    std::vector<bubbles::Traced_curve> ends = medial.closed;
    ends.insert(ends.end(), medial.open.begin(), medial.open.end());
    reference_ = 0.5 * (ends[0].length + ends[1].length);
    std::vector<Node> plus = grow_direction(tube, ends[0], medial.region);
    std::vector<Node> minus = grow_direction(tube, ends[1], medial.region);
    // The tube and its caps leave the section tracer's subset too (they are another tube's
    // faces for the tubes to come).
    for (std::size_t f = 0; f < face_segment.size(); ++f)
      if (face_segment[f] != none && face_segment[f] >= tube)
        cut(*flat_b_, Index(f));
    std::vector<Node>& skeleton = segments[tube].skeleton;
    skeleton.assign(minus.rbegin(), minus.rend());
    skeleton.push_back(m.node);
    skeleton.insert(skeleton.end(), plus.begin(), plus.end());
    stats.growth_ms += clock() - t1;
  }

  // Rolls the sphere from the loop `first` of the medial sphere (thesis, "Loop expansion"): the
  // skeleton nodes of this direction, from the medial sphere outwards. Each sphere is traced
  // twice from the same start faces: on the faces in no tube (A: the new loops, "backward" ones
  // unseen) and on the faces in no other tube (B: the whole section of this tube, backward loop
  // included), so that a sphere that is not around a tube (B has fewer than two curves while A
  // has one: the sphere has rolled onto a body) stops the growth as the thesis's "two loops"
  // condition asks.
  std::vector<Node> grow_direction(std::size_t tube, const bubbles::Traced_curve& first,
                                   const std::vector<Index>& medial_region)
  {
    std::vector<Node> nodes{node_of({&first})};
    Vec3 center = nodes.back().center;
    double previous = first.length;
    std::vector<Index> last_region = medial_region;
    const std::size_t guard = flat_->faces.size() + 1;
    for (std::size_t step = 1; step <= guard; ++step) {
      Sphere s;
      if (!trace(center, neighbours(last_region), s, true)) {
        stops.push_back(Stop::no_start);
        return nodes;
      }
      const double limit = settings_.strict ? settings_.strict_factor * reference_ : settings_.growth_factor * previous;
      bool too_long = false;
      for (const auto* list : {&s.closed, &s.open})
        for (const auto& c : *list)
          too_long = too_long || c.length > limit;
      const std::size_t new_curves = s.closed.size() + s.open.size();
      const bool section_closed = s.section_closed == 2 && s.section_open == 0;
      if (too_long) {
        stops.push_back(Stop::too_long);
        return nodes;
      }
      if (s.closed.size() >= 2) {
        stops.push_back(Stop::bifurcation); // the last faces stay unmarked
        return nodes;
      }
      if (new_curves == 0) {
        // The ball holds what is left on this side: a cap when only the backward loop is left
        // in the section; when the section still has two loops, the forward one lies on this
        // tube's own faces (a tube closing on itself, as a torus): the faces join the tube.
        if (s.section_closed + s.section_open <= 1) {
          make_cap(tube, s.region, nodes.back());
          stops.push_back(Stop::cap);
        } else {
          mark_all(s.region, tube);
          stops.push_back(Stop::closure);
        }
        return nodes;
      }
      if (s.section_closed + s.section_open < 2) {
        stops.push_back(Stop::not_tubular); // one loop in all: the sphere is on a body
        return nodes;
      }
      if (!s.open.empty()) {
        // The new loops end on marked faces (or the border): when the whole section is two
        // closed loops, those faces are this tube's own (closing on itself) and it goes on;
        // otherwise the tube has met another one or the border, and ends there.
        mark_all(s.region, tube);
        std::vector<const bubbles::Traced_curve*> all;
        for (const auto* list : {&s.closed, &s.open})
          for (const auto& c : *list)
            all.push_back(&c);
        nodes.push_back(node_of(all));
        if (!section_closed) {
          stops.push_back(Stop::meets_other);
          return nodes;
        }
        center = nodes.back().center;
        last_region = s.region;
        continue;
      }
      // One closed loop: a new cross-section.
      mark_all(s.region, tube);
      nodes.push_back(node_of({&s.closed[0]}));
      center = nodes.back().center;
      previous = s.closed[0].length;
      last_region = s.region;
    }
    stops.push_back(Stop::guard);
    return nodes;
  }

  void make_cap(std::size_t tube, const std::vector<Index>& region, const Node& basis)
  {
    const std::size_t id = segments.size();
    segments.push_back(Raw_segment());
    segments[id].kind = 1;
    segments[id].scale = scale_;
    segments[id].tube = tube;
    mark_all(region, id);
    // Skeleton: from the basis loop's barycenter to the cap's farthest vertex.
    Vec3 tip = basis.center;
    double best = -1;
    for (Index f : region)
      for (Index k = 0; k < 3; ++k) {
        const Vec3& p = position(vertex_of(3 * f + k));
        const double d = norm(p - basis.center);
        if (d > best || (d == best && p < tip)) {
          best = d;
          tip = p;
        }
      }
    segments[id].skeleton = {basis, Node{tip, 0}};
  }

  std::shared_ptr<Flat> flat_;   // subset: the faces in no tube (tracer A)
  std::shared_ptr<Flat> flat_b_; // subset: the faces in no finished tube (tracer B)
  std::vector<Index> original_opposite_;
  Tracer tracer_, tracer_b_;
  FaceIndexMap fim_;
  Growth_settings settings_;
  std::size_t scale_ = 0;
  double R_ = 0;
  double reference_ = 0; // strict mode: the medial sphere's mean loop length
  std::vector<unsigned> face_stamp_;
  unsigned stamp_counter_ = 0;
  std::vector<char> in_set_;
  std::vector<Index> local_; // by vertex index: its number in the current set, or no_index
};

} // namespace plumber
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PLUMBER_TUBE_GROWTH_H
