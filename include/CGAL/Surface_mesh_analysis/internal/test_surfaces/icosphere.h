// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_ICOSPHERE_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_ICOSPHERE_H

// The geodesic sphere of frequency n: each face of the regular icosahedron cut into n² triangles
// by the lines parallel to its sides, every vertex then pushed radially onto the sphere.
// Vertices on a shared icosahedron edge are identified by the edge and their position along it,
// so the mesh is closed by construction.

#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/triangle_soup.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace test_surfaces {

struct Icosahedron
{
  std::array<Vec3, 12> vertices;
  std::array<std::array<std::size_t, 3>, 20> faces; ///< counterclockwise seen from outside
};

inline Icosahedron regular_icosahedron()
{
  const double phi = (1 + std::sqrt(5.)) / 2;
  return {{{{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
            {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
            {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}}},
          {{{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
            {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
            {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
            {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}}}};
}

/// Builds the vertices of the subdivision, each once.
class Icosphere_vertices
{
public:
  Icosphere_vertices(const Icosahedron& ico, int frequency, double radius, Triangle_soup& soup)
    : ico_(ico), n_(frequency), radius_(radius), soup_(soup)
  {
    for (const Vec3& p : ico_.vertices)
      soup_.add_point(on_sphere(p));
  }

  /// The vertex of barycentric coordinates (n - i - j, i, j) / n in face `f`; a vertex inside
  /// the face is created at each call, so call once per (f, i, j).
  std::size_t vertex(std::size_t f, int i, int j)
  {
    const auto& c = ico_.faces[f];
    const int k = n_ - i - j;
    if (i == 0 && j == 0) return c[0];
    if (k == 0 && j == 0) return c[1];
    if (k == 0 && i == 0) return c[2];
    if (j == 0) return edge_vertex(c[0], c[1], i);
    if (k == 0) return edge_vertex(c[1], c[2], j);
    if (i == 0) return edge_vertex(c[2], c[0], k);
    return soup_.add_point(on_sphere(point(c[0], c[1], c[2], i, j)));
  }

private:
  Vec3 on_sphere(const Vec3& p) const { return radius_ * normalized(p); }

  Vec3 point(std::size_t a, std::size_t b, std::size_t c, int i, int j) const
  {
    const Vec3& pa = ico_.vertices[a];
    return pa + (double(i) / n_) * (ico_.vertices[b] - pa) + (double(j) / n_) * (ico_.vertices[c] - pa);
  }

  /// Vertex `step` of n along the edge from `a` to `b`, keyed by the edge oriented from its
  /// smaller end so that both faces of the edge get the same vertex.
  std::size_t edge_vertex(std::size_t a, std::size_t b, int step)
  {
    if (a > b) {
      std::swap(a, b);
      step = n_ - step;
    }
    const auto key = std::make_pair(std::make_pair(a, b), step);
    auto it = edge_vertices_.find(key);
    if (it != edge_vertices_.end())
      return it->second;
    const std::size_t v = soup_.add_point(on_sphere(point(a, b, b, step, 0)));
    edge_vertices_.emplace(key, v);
    return v;
  }

  const Icosahedron& ico_;
  int n_;
  double radius_;
  Triangle_soup& soup_;
  std::map<std::pair<std::pair<std::size_t, std::size_t>, int>, std::size_t> edge_vertices_;
};

inline Triangle_soup icosphere_soup(int frequency, double radius)
{
  const Icosahedron ico = regular_icosahedron();
  Triangle_soup soup;
  Icosphere_vertices vertices(ico, frequency, radius, soup);
  const int n = frequency;
  std::vector<std::size_t> grid((n + 1) * (n + 1));
  auto at = [&grid, n](int i, int j) { return grid[i * (n + 1) + j]; };
  for (std::size_t f = 0; f < ico.faces.size(); ++f) {
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
        grid[i * (n + 1) + j] = vertices.vertex(f, i, j);
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        // The triangle pointing like the face, then (if any) the one pointing the other way.
        soup.add_triangle(at(i, j), at(i + 1, j), at(i, j + 1));
        if (i + j + 1 < n)
          soup.add_triangle(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
  }
  return soup;
}

} // namespace test_surfaces
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_TEST_SURFACES_ICOSPHERE_H
