// Helpers of the duality tests: meshes in any kernel, hand-made closed meshes, independent
// reference computations.

#ifndef SMA_TEST_DUALITY_TEST_UTILS_H
#define SMA_TEST_DUALITY_TEST_UTILS_H

#include "test_data.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <random>
#include <string>
#include <vector>

namespace sma_test {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Epick::Point_3>;

/// The mesh of CGAL's data set `name`, read with the package's reader.
inline Mesh read_data_mesh(const std::string& name)
{
  Mesh m;
  CGAL::Surface_mesh_analysis::IO::read_surface_mesh(data_path(name), m);
  return m;
}

/// Copies `in` (same vertex and face order) into a Surface_mesh over kernel K, converting the
/// points exactly from double.
template <class K>
CGAL::Surface_mesh<typename K::Point_3> convert_mesh(const Mesh& in)
{
  CGAL::Surface_mesh<typename K::Point_3> out;
  CGAL::Cartesian_converter<Epick, K> convert;
  for (auto v : in.vertices())
    out.add_vertex(convert(in.point(v)));
  for (auto f : in.faces()) {
    std::vector<typename CGAL::Surface_mesh<typename K::Point_3>::Vertex_index> vs;
    for (auto v : CGAL::vertices_around_face(in.halfedge(f), in))
      vs.push_back(typename CGAL::Surface_mesh<typename K::Point_3>::Vertex_index(std::size_t(v)));
    out.add_face(vs);
  }
  return out;
}

/// A Surface_mesh from points and triangles.
template <class Point>
CGAL::Surface_mesh<Point> mesh_from(const std::vector<Point>& points,
                                    const std::vector<std::array<int, 3>>& triangles)
{
  CGAL::Surface_mesh<Point> m;
  for (const auto& p : points)
    m.add_vertex(p);
  using V = typename CGAL::Surface_mesh<Point>::Vertex_index;
  for (const auto& t : triangles)
    m.add_face(V(t[0]), V(t[1]), V(t[2]));
  return m;
}

/// The regular octahedron: every vertex has valence 4 (3-colourable: its barycenters do not
/// determine it).
template <class Point>
CGAL::Surface_mesh<Point> octahedron()
{
  return mesh_from<Point>({Point(1, 0, 0), Point(-1, 0, 0), Point(0, 1, 0), Point(0, -1, 0),
                           Point(0, 0, 1), Point(0, 0, -1)},
                          {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                           {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

/// The triakis tetrahedron: a tetrahedron with a vertex added in each face. The 4 face vertices
/// have valence 3 (odd) but are never adjacent, the others valence 6; the function equal to −2
/// at the face vertices and 1 at the others sums to 0 on every face, so the barycenters leave a
/// one-dimensional family of solutions.
template <class Point>
CGAL::Surface_mesh<Point> triakis_tetrahedron()
{
  std::vector<Point> p = {Point(1, 1, 1), Point(1, -1, -1), Point(-1, 1, -1), Point(-1, -1, 1)};
  const std::vector<std::array<int, 3>> tet = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  std::vector<std::array<int, 3>> t;
  for (const auto& f : tet) {
    const int c = int(p.size());
    // centre pushed outwards a little so that faces are not coplanar
    p.push_back(Point((p[f[0]].x() + p[f[1]].x() + p[f[2]].x()) * 0.5,
                      (p[f[0]].y() + p[f[1]].y() + p[f[2]].y()) * 0.5,
                      (p[f[0]].z() + p[f[1]].z() + p[f[2]].z()) * 0.5));
    t.push_back({f[0], f[1], c});
    t.push_back({f[1], f[2], c});
    t.push_back({f[2], f[0], c});
  }
  return mesh_from<Point>(p, t);
}

/// Checks that `run()` throws Invalid_input of kind `kind` whose message contains `text`.
template <class Kind, class Run>
void check_throws_saying(Kind kind, const std::string& text, const Run& run)
{
  try {
    run();
    BOOST_FAIL("no exception");
  } catch (const CGAL::Surface_mesh_analysis::Invalid_input& e) {
    BOOST_TEST(int(e.kind()) == int(kind), e.what());
    BOOST_TEST(std::string(e.what()).find(text) != std::string::npos, e.what());
  }
}

/// The union of `parts` (disjoint copies, in one mesh) with its triangles in a shuffled order
/// (fixed seed): a face order that is not spatially coherent, and several components.
inline Mesh shuffled_union(const std::vector<Mesh>& parts, unsigned seed)
{
  std::vector<Epick::Point_3> points;
  std::vector<std::array<int, 3>> triangles;
  for (const Mesh& m : parts) {
    const int offset = int(points.size());
    for (auto v : m.vertices())
      points.push_back(m.point(v));
    for (auto f : m.faces()) {
      std::array<int, 3> t;
      int k = 0;
      for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
        t[std::size_t(k++)] = offset + int(std::size_t(v));
      triangles.push_back(t);
    }
  }
  std::mt19937 random(seed);
  std::shuffle(triangles.begin(), triangles.end(), random);
  return mesh_from(points, triangles);
}

} // namespace sma_test

#endif // SMA_TEST_DUALITY_TEST_UTILS_H
