// Exact iso-contour insertion (isocontours.h), doc/pages/developer.md: Exactness: every face on one side, f exactly α
// on new vertices, no degenerate face (exact collinearity), contours are consistent chains that
// never cross, and the refined mesh has the counts of an independent brute-force clipping of
// each input triangle. Adversarial fields: many vertices at α, plateaus, saddles at α, α at the
// minimum and the maximum. Run with Epick and with Epeck (exact constructions).

#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/isocontours.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(isocontours)

namespace SMA = CGAL::Surface_mesh_analysis;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

namespace {

template <class K>
using Mesh_of = CGAL::Surface_mesh<typename K::Point_3>;

/// (n+1)² integer grid points in z = 0, squares split along alternating diagonals: a disk.
template <class K>
Mesh_of<K> make_grid(int n)
{
  Mesh_of<K> m;
  std::vector<typename Mesh_of<K>::Vertex_index> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      v.push_back(m.add_vertex(typename K::Point_3(i, j, 0)));
  const auto at = [&](int i, int j) { return v[std::size_t(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if ((i + j) % 2 == 0) {
        m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      } else {
        m.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
        m.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  return m;
}

template <class K>
Mesh_of<K> convert(const CGAL::Surface_mesh<Epick::Point_3>& in)
{
  Mesh_of<K> out;
  for (auto v : in.vertices()) {
    const auto& p = in.point(v);
    out.add_vertex(typename K::Point_3(p.x(), p.y(), p.z()));
  }
  for (auto f : in.faces()) {
    std::vector<typename Mesh_of<K>::Vertex_index> vs;
    for (auto v : CGAL::vertices_around_face(in.halfedge(f), in))
      vs.push_back(typename Mesh_of<K>::Vertex_index(std::size_t(v)));
    out.add_face(vs);
  }
  return out;
}

/// Brute-force reference: clip each input triangle at α independently of the library.
struct Reference
{
  std::size_t vertices = 0, edges = 0, faces = 0, contour_edges = 0;
  double below_area = 0;
};

double triangle_area(const Epick::Point_3& a, const Epick::Point_3& b, const Epick::Point_3& c)
{
  return std::sqrt(CGAL::to_double(CGAL::squared_area(a, b, c)));
}

template <class M>
Epick::Point_3 to_epick(const M& m, typename M::Vertex_index v)
{
  const auto& p = m.point(v);
  return Epick::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

template <class M, class F>
Reference reference_insertion(const M& m, const F& f, double alpha)
{
  Reference ref;
  std::set<std::pair<std::size_t, std::size_t>> split;
  ref.vertices = m.number_of_vertices();
  ref.edges = m.number_of_edges();
  for (auto face : m.faces()) {
    std::vector<typename M::Vertex_index> vs;
    for (auto v : CGAL::vertices_around_face(m.halfedge(face), m))
      vs.push_back(v);
    // polygon with crossing points inserted
    std::vector<Epick::Point_3> poly;
    std::vector<int> side; // -1 below, 0 at alpha (a crossing point), +1 above
    std::size_t crossings = 0;
    for (int i = 0; i < 3; ++i) {
      auto a = vs[i], b = vs[(i + 1) % 3];
      const double fa = f[a], fb = f[b];
      poly.push_back(to_epick(m, a));
      side.push_back(fa < alpha ? -1 : (fa == alpha ? 0 : 1));
      const double lo = std::min(fa, fb), hi = std::max(fa, fb);
      if (lo < alpha && alpha < hi) {
        const double t = (alpha - fa) / (fb - fa);
        const auto pa = to_epick(m, a), pb = to_epick(m, b);
        poly.push_back(pa + t * (pb - pa));
        side.push_back(0);
        ++crossings;
        split.insert({std::min(std::size_t(a), std::size_t(b)), std::max(std::size_t(a), std::size_t(b))});
      }
    }
    const bool has_below = std::count(side.begin(), side.end(), -1) > 0;
    const bool has_above = std::count(side.begin(), side.end(), 1) > 0;
    std::size_t triangles = 1;
    if (crossings > 0) {
      // the polygon has 3 + crossings vertices, cut by one segment into two pieces
      triangles = 1 + crossings;
      ++ref.contour_edges;
      ref.edges += triangles - 1; // interior edges of the piece triangulation
    }
    ref.faces += triangles;
    // below area: fan over the below piece
    if (has_below) {
      std::vector<Epick::Point_3> piece;
      for (std::size_t i = 0; i < poly.size(); ++i)
        if (side[i] <= 0)
          piece.push_back(poly[i]);
      if (!has_above) {
        piece.clear();
        piece.assign(poly.begin(), poly.end());
      }
      for (std::size_t i = 1; i + 1 < piece.size(); ++i)
        ref.below_area += triangle_area(piece[0], piece[i], piece[i + 1]);
    }
  }
  ref.vertices += split.size();
  ref.edges += split.size();
  // input edges with both ends at alpha separating faces of different sides
  for (auto e : m.edges()) {
    auto h = m.halfedge(e);
    if (m.is_border(e) || f[m.source(h)] != alpha || f[m.target(h)] != alpha)
      continue;
    const double c1 = f[m.target(m.next(h))], c2 = f[m.target(m.next(m.opposite(h)))];
    if ((c1 < alpha) != (c2 < alpha))
      ++ref.contour_edges;
  }
  return ref;
}

/// Everything that must hold after inserting α into `m` (a copy of `before`).
template <class M, class F>
void check_contour(const M& before, const std::vector<double>& f_before, const M& m, const F& f,
                   double alpha, const SMA::Isocontour<M>& contour, const std::string& name,
                   bool check_reference = true)
{
  BOOST_TEST_CONTEXT(name << ", alpha = " << alpha)
  {
    BOOST_TEST(CGAL::is_valid_polygon_mesh(m));
    BOOST_TEST(CGAL::is_triangle_mesh(m));
    // no degenerate face, exactly (this also excludes zero-length edges)
    std::size_t degenerate = 0;
    for (auto face : m.faces()) {
      auto h = m.halfedge(face);
      degenerate += CGAL::collinear(m.point(m.source(h)), m.point(m.target(h)),
                                    m.point(m.target(m.next(h))));
    }
    BOOST_TEST(degenerate == 0u);
    // same topology
    const auto t0 = SMA::topology_summary(before), t1 = SMA::topology_summary(m);
    BOOST_TEST(t1.euler_characteristic == t0.euler_characteristic);
    BOOST_TEST(t1.genus == t0.genus);
    BOOST_TEST(t1.boundaries.size() == t0.boundaries.size());
    BOOST_TEST(t1.components.size() == t0.components.size());
    BOOST_TEST(t1.is_manifold());
    // old vertices keep their value, new ones are exactly at alpha
    for (auto v : before.vertices())
      BOOST_TEST(f[v] == f_before[std::size_t(v)]);
    std::size_t new_at_alpha = 0;
    for (auto v : m.vertices())
      if (std::size_t(v) >= before.number_of_vertices())
        new_at_alpha += (f[v] == alpha);
    BOOST_TEST(new_at_alpha == m.number_of_vertices() - before.number_of_vertices());
    BOOST_TEST(contour.new_vertices.size() == m.number_of_vertices() - before.number_of_vertices());
    // every face on one side
    BOOST_TEST(SMA::is_isocontour_inserted(m, f, alpha));

    // contour edges by brute force: interior edges between a below and an above face
    std::size_t contour_edges = 0;
    for (auto e : m.edges()) {
      if (m.is_border(e))
        continue;
      auto h = m.halfedge(e);
      const bool b1 = SMA::is_below_isovalue(m.face(h), m, f, alpha);
      const bool b2 = SMA::is_below_isovalue(m.face(m.opposite(h)), m, f, alpha);
      contour_edges += (b1 != b2);
    }
    // curves: consistent chains, each contour edge exactly once
    std::set<typename M::Halfedge_index> used;
    std::size_t in_curves = 0;
    std::map<typename M::Vertex_index, std::vector<std::pair<typename M::Halfedge_index,
                                                             typename M::Halfedge_index>>> passes;
    for (const auto& c : contour.curves) {
      BOOST_TEST(!c.halfedges.empty());
      for (std::size_t i = 0; i < c.halfedges.size(); ++i) {
        auto h = c.halfedges[i];
        BOOST_TEST(used.insert(h).second);
        BOOST_TEST(!used.count(m.opposite(h)));
        BOOST_TEST(f[m.source(h)] == alpha);
        BOOST_TEST(SMA::is_below_isovalue(m.face(h), m, f, alpha));
        BOOST_TEST(!SMA::is_below_isovalue(m.face(m.opposite(h)), m, f, alpha));
        ++in_curves;
        const bool last = i + 1 == c.halfedges.size();
        if (!last || c.closed) {
          auto n = c.halfedges[last ? 0 : i + 1];
          BOOST_TEST(m.target(h) == m.source(n));
          passes[m.target(h)].push_back({h, n});
        }
      }
      if (!c.closed) {
        BOOST_TEST(m.is_border(m.source(c.halfedges.front())));
        BOOST_TEST(m.is_border(m.target(c.halfedges.back())));
      }
    }
    BOOST_TEST(in_curves == contour_edges);
    // no crossing: at a vertex, each pass (in, out) is consecutive among the contour
    // halfedges around the vertex (nothing of the contour between them on the below side)
    for (const auto& [v, list] : passes) {
      if (list.size() < 2)
        continue;
      for (const auto& [in, out] : list) {
        // turn from `in` through below faces to `out` without meeting another contour edge
        auto g = m.next(in);
        std::size_t guard = 0;
        while (g != out && guard++ < 1000) {
          BOOST_TEST(!used.count(g));
          BOOST_TEST(!used.count(m.opposite(g)));
          g = m.next(m.opposite(g));
        }
        BOOST_TEST(g == out);
      }
    }
    // the same contour is found again by tracing the refined mesh
    const auto again = SMA::isocontour_curves(m, f, alpha);
    BOOST_TEST(again.curves.size() == contour.curves.size());

    if (check_reference) {
      const Reference ref = reference_insertion(before, f_before, alpha);
      BOOST_TEST(m.number_of_vertices() == ref.vertices);
      BOOST_TEST(m.number_of_edges() == ref.edges);
      BOOST_TEST(m.number_of_faces() == ref.faces);
      BOOST_TEST(contour_edges == ref.contour_edges);
      double below_area = 0;
      for (auto face : m.faces())
        if (SMA::is_below_isovalue(face, m, f, alpha)) {
          auto h = m.halfedge(face);
          below_area += triangle_area(to_epick(m, m.source(h)), to_epick(m, m.target(h)),
                                      to_epick(m, m.target(m.next(h))));
        }
      BOOST_TEST(std::abs(below_area - ref.below_area) <= 1e-9 * (1 + ref.below_area));
    }
  }
}

template <class M>
std::vector<double> values_of(const M& m, typename M::template Property_map<typename M::Vertex_index, double> f)
{
  std::vector<double> out(m.number_of_vertices());
  for (auto v : m.vertices())
    out[std::size_t(v)] = f[v];
  return out;
}

/// Inserts alpha into a copy of `input` with the field `values` and checks everything.
template <class K>
void run_case(const Mesh_of<K>& input, const std::vector<double>& values, double alpha,
              const std::string& name)
{
  using M = Mesh_of<K>;
  M m = input;
  auto f = m.template add_property_map<typename M::Vertex_index, double>("v:f", 0).first;
  for (auto v : m.vertices())
    f[v] = values[std::size_t(v)];
  std::vector<std::pair<typename M::Face_index, typename M::Face_index>> origins;
  auto inserted = SMA::insert_isocontours(m, f, std::vector<double>{alpha});
  origins = std::move(inserted.new_faces);
  const auto contour = std::move(inserted.contours.front());
  BOOST_TEST(contour.value == alpha);
  check_contour(input, values, m, f, alpha, contour, name);
  // every new face lists an input face; with exact constructions its points lie in its plane
  for (const auto& [face, origin] : origins) {
    BOOST_TEST(std::size_t(origin) < input.number_of_faces());
    BOOST_TEST(std::size_t(face) >= input.number_of_faces());
    if (std::is_same<K, Epeck>::value) {
      auto ho = input.halfedge(origin);
      const auto &a = input.point(input.source(ho)), &b = input.point(input.target(ho)),
                 &c = input.point(input.target(input.next(ho)));
      for (auto v : CGAL::vertices_around_face(m.halfedge(face), m))
        BOOST_TEST(CGAL::coplanar(a, b, c, m.point(v)));
    }
  }
}

template <class K>
void adversarial_cases()
{
  const std::string kname = std::is_same<K, Epeck>::value ? " (Epeck)" : " (Epick)";
  // 1. saddle exactly at alpha on the integer grid: f = (i - 4)(j - 4), alpha = 0 (two lines of
  //    zeros crossing at a vertex), and other values through vertices.
  {
    const auto grid = make_grid<K>(8);
    std::vector<double> f(grid.number_of_vertices());
    for (auto v : grid.vertices()) {
      const auto& p = grid.point(v);
      f[std::size_t(v)] = (CGAL::to_double(p.x()) - 4) * (CGAL::to_double(p.y()) - 4);
    }
    for (double alpha : {0.0, 1.0, -2.0, 0.5, -16.0, 16.0, -100.0, 100.0})
      run_case<K>(grid, f, alpha, "grid saddle" + kname);
  }
  // 2. plateaus: f = clamp(i + j - 5, 0, 4) on the grid; alpha on the plateau values
  {
    const auto grid = make_grid<K>(8);
    std::vector<double> f(grid.number_of_vertices());
    for (auto v : grid.vertices()) {
      const auto& p = grid.point(v);
      f[std::size_t(v)] =
          std::min(4.0, std::max(0.0, CGAL::to_double(p.x()) + CGAL::to_double(p.y()) - 5));
    }
    for (double alpha : {0.0, 4.0, 2.0, 2.5})
      run_case<K>(grid, f, alpha, "grid plateau" + kname);
  }
  // 3. values 0, 1, 2 scattered over a sphere and a torus: most vertices at alpha
  {
    CGAL::Surface_mesh<Epick::Point_3> s, t;
    SMA::make_sphere(s, 4);
    SMA::make_torus(t, 8);
    for (const auto* base : {&s, &t}) {
      const auto mesh = convert<K>(*base);
      std::vector<double> f(mesh.number_of_vertices());
      for (auto v : mesh.vertices())
        f[std::size_t(v)] = double((std::size_t(v) * 7919u) % 3u);
      for (double alpha : {0.0, 1.0, 2.0, 0.5})
        run_case<K>(mesh, f, alpha, (base == &s ? "sphere mod 3" : "torus mod 3") + kname);
    }
  }
  // 4. a rounded height (many plateaus) on a sphere with holes, α at min, max and in between
  {
    CGAL::Surface_mesh<Epick::Point_3> base;
    SMA::make_sphere_with_holes(base, 3, 6);
    const auto mesh = convert<K>(base);
    std::vector<double> f(mesh.number_of_vertices());
    double lo = 1e300, hi = -1e300;
    for (auto v : mesh.vertices()) {
      f[std::size_t(v)] = std::round(4 * CGAL::to_double(mesh.point(v).z())) / 4;
      lo = std::min(lo, f[std::size_t(v)]);
      hi = std::max(hi, f[std::size_t(v)]);
    }
    for (double alpha : {lo, hi, 0.0, 0.25, 0.1, -0.3})
      run_case<K>(mesh, f, alpha, "holed sphere rounded z" + kname);
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(adversarial_fields_epick) { adversarial_cases<Epick>(); }

BOOST_AUTO_TEST_CASE(adversarial_fields_epeck) { adversarial_cases<Epeck>(); }

BOOST_AUTO_TEST_CASE(many_levels_on_a_torus)
{
  using M = Mesh_of<Epick>;
  M m;
  SMA::make_torus(m, 12);
  const M input = m;
  auto f = m.add_property_map<M::Vertex_index, double>("v:f", 0).first;
  auto g = m.add_property_map<M::Vertex_index, double>("v:g", 0).first; // interpolated: x
  for (auto v : m.vertices()) {
    f[v] = m.point(v).z() + 0.3 * m.point(v).x();
    g[v] = m.point(v).x();
  }
  const auto before = values_of(m, f);
  std::vector<double> levels;
  for (int k = -9; k <= 9; ++k)
    levels.push_back(0.06 * k);
  for (double value : before) // a level through a vertex
    if (std::find(levels.begin(), levels.end(), value) == levels.end()) {
      levels.push_back(value);
      break;
    }
  SMA::Isocontour_options<M> options;
  options.on_new_vertex = SMA::interpolate_on_split<M>(g);
  const auto result = SMA::insert_isocontours(m, f, levels, options);
  BOOST_TEST(result.contours.size() == levels.size());
  BOOST_TEST(CGAL::is_valid_polygon_mesh(m));
  BOOST_TEST(SMA::genus(m) == 1);
  for (std::size_t i = 0; i < levels.size(); ++i) {
    BOOST_TEST(result.contours[i].value == levels[i]);
    BOOST_TEST(SMA::is_isocontour_inserted(m, f, levels[i]));
    // the curves returned at insertion are still those of the final mesh
    const auto again = SMA::isocontour_curves(m, f, levels[i]);
    std::size_t n1 = 0, n2 = 0;
    for (const auto& c : result.contours[i].curves)
      n1 += c.halfedges.size();
    for (const auto& c : again.curves)
      n2 += c.halfedges.size();
    BOOST_TEST(n1 == n2);
    BOOST_TEST(again.curves.size() == result.contours[i].curves.size());
    for (const auto& c : result.contours[i].curves)
      BOOST_TEST(c.closed);
  }
  // the interpolated property is linear along the edges: g == x on every vertex
  double worst = 0;
  for (auto v : m.vertices())
    worst = std::max(worst, std::abs(g[v] - m.point(v).x()));
  BOOST_TEST(worst < 1e-12);
  for (auto face : m.faces()) {
    auto h = m.halfedge(face);
    BOOST_TEST(!CGAL::collinear(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h)))));
  }
  // new faces map to input faces
  for (const auto& [face, origin] : result.new_faces)
    BOOST_TEST(std::size_t(origin) < input.number_of_faces());
  // a level of a torus tilted: a generic level is 1 or 2 closed curves
  for (const auto& c : result.contours)
    BOOST_TEST(c.curves.size() <= 2u);
}

BOOST_AUTO_TEST_CASE(bad_input)
{
  using M = Mesh_of<Epick>;
  M m;
  SMA::make_sphere(m, 2);
  auto f = m.add_property_map<M::Vertex_index, double>("v:f", 0).first;
  for (auto v : m.vertices())
    f[v] = m.point(v).z();
  const auto kind_of = [&](auto&& call) {
    try {
      call();
    } catch (const SMA::Invalid_input& e) {
      return e.kind();
    }
    return SMA::Error_kind::unreadable_file; // "nothing thrown"
  };
  const std::size_t nv = m.number_of_vertices();
  BOOST_TEST((kind_of([&] { SMA::insert_isocontour(m, f, std::nan("")); }) == SMA::Error_kind::bad_parameter));
  BOOST_TEST((kind_of([&] { SMA::insert_isocontours(m, f, {0.1, 0.1}); }) == SMA::Error_kind::bad_parameter));
  f[*m.vertices().begin()] = std::numeric_limits<double>::infinity();
  BOOST_TEST((kind_of([&] { SMA::insert_isocontour(m, f, 0.0); }) == SMA::Error_kind::bad_parameter));
  f[*m.vertices().begin()] = std::nan("");
  BOOST_TEST((kind_of([&] { SMA::insert_isocontour(m, f, 0.0); }) == SMA::Error_kind::bad_parameter));
  BOOST_TEST(m.number_of_vertices() == nv); // untouched
  f[*m.vertices().begin()] = m.point(*m.vertices().begin()).z();
  // out of range: nothing inserted, empty contour
  const auto none = SMA::insert_isocontour(m, f, 5.0);
  BOOST_TEST(none.curves.empty());
  BOOST_TEST(m.number_of_vertices() == nv);
  const auto low = SMA::insert_isocontour(m, f, -5.0);
  BOOST_TEST(low.curves.empty());
  BOOST_TEST(m.number_of_faces() == 80u);
  // wrong size vector field
  BOOST_TEST((kind_of([&] { SMA::check_scalar_field(m, std::vector<double>(3, 0.0)); }) ==
              SMA::Error_kind::bad_parameter));
  // a quad: not a triangle mesh
  M q;
  auto a = q.add_vertex({0, 0, 0}), b = q.add_vertex({1, 0, 0}), c = q.add_vertex({1, 1, 0}),
       d = q.add_vertex({0, 1, 0});
  q.add_face(a, b, c, d);
  auto fq = q.add_property_map<M::Vertex_index, double>("v:f", 0).first;
  BOOST_TEST((kind_of([&] { SMA::insert_isocontour(q, fq, 0.5); }) == SMA::Error_kind::not_triangle_mesh));
  // two triangles sharing only a vertex: non-manifold
  M nm;
  auto o = nm.add_vertex({0, 0, 0});
  auto p1 = nm.add_vertex({1, 0, 0}), p2 = nm.add_vertex({0, 1, 0});
  auto p3 = nm.add_vertex({-1, 0, 0}), p4 = nm.add_vertex({0, -1, 0});
  nm.add_face(o, p1, p2);
  nm.add_face(o, p3, p4);
  auto fn = nm.add_property_map<M::Vertex_index, double>("v:f", 0).first;
  BOOST_TEST((kind_of([&] { SMA::insert_isocontour(nm, fn, 0.5); }) == SMA::Error_kind::non_manifold_vertex));
  // degenerate input face
  M dg;
  auto x0 = dg.add_vertex({0, 0, 0}), x1 = dg.add_vertex({1, 0, 0}), x2 = dg.add_vertex({2, 0, 0});
  dg.add_face(x0, x1, x2);
  auto fd = dg.add_property_map<M::Vertex_index, double>("v:f", 0).first;
  BOOST_TEST((kind_of([&] { SMA::insert_isocontour(dg, fd, 0.5); }) == SMA::Error_kind::degenerate_face));
  // levels chosen between vertex values never touch a vertex
  const auto levels = SMA::levels_between_vertex_values(m, f, 7);
  BOOST_TEST(levels.size() == 7u);
  for (double l : levels)
    for (auto v : m.vertices())
      BOOST_TEST(f[v] != l);
}

BOOST_AUTO_TEST_SUITE_END()
