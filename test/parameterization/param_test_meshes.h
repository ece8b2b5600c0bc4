// Small meshes with known geometry for the parameterization tests: planar grids (optionally
// jittered, optionally with square holes cut out of them, optionally lifted to a surface), whose
// coordinates are integers or exact binary fractions when wanted.

#ifndef SMA_TEST_PARAM_TEST_MESHES_H
#define SMA_TEST_PARAM_TEST_MESHES_H

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace sma_test {

/// Grid of nx * ny cells over [0, nx*h] x [0, ny*h] (two triangles per cell, diagonal chosen by
/// `alternate`), interior vertices jittered by up to `jitter` * h, cells listed in `holes` left
/// out, and z = lift(x, y). Vertices not used by any face are not created.
template <class Mesh>
void make_grid(Mesh& mesh, int nx, int ny, double h = 1, double jitter = 0,
               const std::set<std::pair<int, int>>& holes = {},
               std::function<double(double, double)> lift = nullptr, unsigned seed = 1,
               bool alternate = true)
{
  using Point = typename boost::property_traits<
      typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jit(-jitter * h, jitter * h);
  std::vector<std::vector<char>> used(nx + 1, std::vector<char>(ny + 1, 0));
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      if (!holes.count({i, j}))
        used[i][j] = used[i + 1][j] = used[i][j + 1] = used[i + 1][j + 1] = 1;
  std::vector<std::vector<vertex_descriptor>> v(nx + 1, std::vector<vertex_descriptor>(ny + 1));
  auto on_hole = [&](int i, int j) {
    for (int di = -1; di <= 0; ++di)
      for (int dj = -1; dj <= 0; ++dj) {
        const int ci = i + di, cj = j + dj;
        if (ci < 0 || cj < 0 || ci >= nx || cj >= ny || holes.count({ci, cj}))
          return true;
      }
    return false;
  };
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      if (!used[i][j])
        continue;
      double x = i * h, y = j * h;
      const double dx = jit(rng), dy = jit(rng);
      if (jitter > 0 && !on_hole(i, j))
        x += dx, y += dy;
      v[i][j] = add_vertex(Point(x, y, lift ? lift(x, y) : 0.), mesh);
    }
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      if (holes.count({i, j}))
        continue;
      auto a = v[i][j], b = v[i + 1][j], c = v[i + 1][j + 1], d = v[i][j + 1];
      if (!alternate || (i + j) % 2 == 0) {
        CGAL::Euler::add_face(std::vector<vertex_descriptor>{a, b, c}, mesh);
        CGAL::Euler::add_face(std::vector<vertex_descriptor>{a, c, d}, mesh);
      } else {
        CGAL::Euler::add_face(std::vector<vertex_descriptor>{a, b, d}, mesh);
        CGAL::Euler::add_face(std::vector<vertex_descriptor>{b, c, d}, mesh);
      }
    }
}

/// Open cylinder of radius 1 and height `height`: `around` x `rows` quads split in two.
template <class Mesh>
void make_tube(Mesh& mesh, int around, int rows, double height)
{
  using Point = typename boost::property_traits<
      typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  const double two_pi = 2 * std::acos(-1.);
  std::vector<std::vector<vertex_descriptor>> v(rows + 1, std::vector<vertex_descriptor>(around));
  for (int r = 0; r <= rows; ++r)
    for (int a = 0; a < around; ++a)
      v[r][a] = add_vertex(Point(std::cos(two_pi * a / around), std::sin(two_pi * a / around),
                                 height * r / rows),
                           mesh);
  for (int r = 0; r < rows; ++r)
    for (int a = 0; a < around; ++a) {
      const int b = (a + 1) % around;
      CGAL::Euler::add_face(std::vector<vertex_descriptor>{v[r][a], v[r][b], v[r + 1][b]}, mesh);
      CGAL::Euler::add_face(std::vector<vertex_descriptor>{v[r][a], v[r + 1][b], v[r + 1][a]}, mesh);
    }
}

} // namespace sma_test

#endif // SMA_TEST_PARAM_TEST_MESHES_H
