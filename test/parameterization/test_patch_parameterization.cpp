// k-boundary patches (patch_parameterization.h): Proposition 15 (inner boundaries convex),
// Proposition 16 (cut into a disk), exact segment insertion on integer configurations with Epick
// and Epeck, Seam_mesh interoperability, and the error policy.

#include <boost/test/unit_test.hpp>

#include "param_test_meshes.h"
#include "test_data.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/patch_parameterization.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/helpers.h>

#include <map>
#include <string>

BOOST_AUTO_TEST_SUITE(patch_parameterization)

namespace SMA = CGAL::Surface_mesh_analysis;
namespace SMP = CGAL::Surface_mesh_parameterization;
namespace P = CGAL::Surface_mesh_analysis::internal::parameterization;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Epick::Point_3>;

namespace {

Mesh read_mesh(const std::string& name)
{
  Mesh m;
  SMA::IO::read_surface_mesh(sma_test::data_path(name), m);
  return m;
}

template <class F>
void expect_error(SMA::Error_kind kind, const std::string& fragment, F f)
{
  try {
    f();
    BOOST_ERROR("no Invalid_input thrown (expected " << SMA::to_string(kind) << ")");
  } catch (const SMA::Invalid_input& e) {
    BOOST_CHECK_MESSAGE(e.kind() == kind, "kind " << SMA::to_string(e.kind()) << ": " << e.what());
    BOOST_CHECK_MESSAGE(std::string(e.what()).find(fragment) != std::string::npos,
                        "message '" << e.what() << "' lacks '" << fragment << "'");
  }
}

// Invariants every result must satisfy, whatever the input.
template <class Result, class Input>
void check_patch_result(const Result& r, const Input& input, std::size_t k)
{
  // The disk: connected, genus 0, one boundary, chi = 1, and its map is certified bijective.
  const auto disk = SMA::topology_summary(r.disk);
  BOOST_TEST(disk.components.size() == 1u);
  BOOST_TEST(disk.boundaries.size() == 1u);
  BOOST_TEST(disk.genus == 0);
  BOOST_TEST(disk.euler_characteristic == 1);
  BOOST_TEST(r.bijective);
  BOOST_TEST(SMA::is_bijective(r.disk, CGAL::make_property_map(r.uv)));
  // The refined mesh keeps the topology of the input and has no degenerate face (exact).
  const auto refined = SMA::topology_summary(r.refined);
  BOOST_TEST(refined.genus == 0);
  BOOST_TEST(refined.boundaries.size() == k);
  BOOST_TEST(refined.degenerate_faces.empty());
  BOOST_TEST(CGAL::is_valid_polygon_mesh(r.refined));
  BOOST_TEST(r.disk.number_of_faces() == r.refined.number_of_faces());
  BOOST_TEST(r.links.size() == k - 1);
  BOOST_TEST(r.steps.size() == k);
  // Proposition 15 at every step: the free inner boundaries come out convex (exact).
  for (const auto& s : r.steps) {
    BOOST_TEST(s.non_convex_inner_boundaries == 0u);
    BOOST_TEST(s.bijective);
  }
  // The refined faces tile the input faces (3D in lockstep): areas per origin face add up.
  std::vector<double> area(num_faces(input), 0.);
  for (auto f : r.refined.faces()) {
    const auto h = r.refined.halfedge(f);
    area[r.face_origin[std::size_t(f)]] += std::sqrt(CGAL::to_double(CGAL::squared_area(
        r.refined.point(r.refined.source(h)), r.refined.point(r.refined.target(h)),
        r.refined.point(r.refined.target(r.refined.next(h))))));
  }
  double worst = 0;
  for (auto f : faces(input)) {
    const auto h = halfedge(f, input);
    const double a = std::sqrt(CGAL::to_double(CGAL::squared_area(
        input.point(source(h, input)), input.point(target(h, input)),
        input.point(target(next(h, input), input)))));
    worst = (std::max)(worst, std::abs(area[std::size_t(f)] - a) / a);
  }
  BOOST_TEST(worst < 1e-9);
  // The cut is the set of seam edges, and the links are paths of refined halfedges.
  double length = 0;
  for (const auto& link : r.links) {
    BOOST_TEST(link.halfedges.size() + 1 == link.vertices.size());
    for (auto h : link.halfedges)
      BOOST_TEST(h != Mesh::null_halfedge());
    length += link.length;
  }
  BOOST_TEST(r.cut_length == length, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(r.cut_length > 0);
}

} // namespace

BOOST_AUTO_TEST_CASE(inner_boundaries_come_out_convex)
{
  // Proposition 15 on the pants and on a sphere with 6 holes, for every positive family.
  for (int k : {3, 6}) {
    Mesh m;
    SMA::make_sphere_with_holes(m, k, 6);
    for (SMA::Weight_type w : {SMA::Weight_type::uniform, SMA::Weight_type::inverse_distance,
                               SMA::Weight_type::shape_preserving, SMA::Weight_type::mean_value}) {
      auto uv = m.add_property_map<Mesh::Vertex_index, Epick::Point_2>("v:uv").first;
      SMA::Convex_combination_options options;
      options.weights = w;
      const auto report = SMA::parameterize_with_free_boundaries(m, uv, Mesh::null_halfedge(), options);
      BOOST_TEST_CONTEXT("k = " << k << " " << SMA::to_string(w))
      {
        BOOST_TEST(report.inner_boundaries == std::size_t(k - 1));
        BOOST_TEST(report.non_convex_inner_boundaries == 0u);
        BOOST_TEST(report.certification.bijective);
        BOOST_TEST(report.fallback_vertices == 0u);
      }
      m.remove_property_map(uv);
    }
  }
}

BOOST_AUTO_TEST_CASE(pants_are_cut_into_a_disk_with_every_option)
{
  Mesh pants;
  SMA::make_sphere_with_holes(pants, 3, 6);
  std::size_t a_border_vertex = 0;
  for (auto v : vertices(pants))
    if (pants.is_border(v))
      a_border_vertex = std::size_t(v);
  std::map<std::string, double> lengths;
  for (int option = 0; option < 5; ++option) {
    SMA::Patch_options options;
    std::string name;
    switch (option) {
      case 0: name = "bifurcations"; options.mode = SMA::Link_mode::bifurcations; break;
      case 1: name = "no bifurcations"; options.mode = SMA::Link_mode::no_bifurcations; break;
      case 2:
        name = "source";
        options.mode = SMA::Link_mode::source_point;
        break;
      case 3: name = "dijkstra"; options.method = SMA::Link_method::dijkstra; break;
      default:
        name = "dijkstra stretch";
        options.method = SMA::Link_method::dijkstra;
        options.dijkstra_lambda = 0.5;
        break;
    }
    BOOST_TEST_CONTEXT(name)
    {
      const auto source = Mesh::Vertex_index(Mesh::size_type(a_border_vertex));
      const auto r = SMA::parameterize_patch(pants, options, SMA::named_parameters::source_vertex(source));
      check_patch_result(r, pants, 3);
      lengths[name] = r.cut_length;
      if (option == 2) // every link starts at the source vertex
        for (const auto& link : r.links)
          BOOST_TEST(link.polyline.front() == pants.point(Mesh::Vertex_index(
                                                  Mesh::size_type(a_border_vertex))));
      if (option >= 3)
        BOOST_TEST(r.inserted_vertices == 0u);
      else
        BOOST_TEST(r.inserted_vertices > 0u);
    }
  }
  // A cut of the pants joins three holes spread on a unit sphere: each link is at least the
  // geodesic gap between two caps (> 0.4), and the straight links are short.
  for (const auto& [name, length] : lengths)
    BOOST_TEST_CONTEXT(name) { BOOST_TEST((length > 0.8 && length < 10)); }
}

// Any FaceListGraph: on a Polyhedron_3 the source vertex is a Vertex_handle (no index map made
// by hand), every link starts at it, and the cut is the one of the same patch as a Surface_mesh.
BOOST_AUTO_TEST_CASE(source_vertex_of_a_polyhedron_is_a_handle)
{
  using Polyhedron = CGAL::Polyhedron_3<Epick>;
  Mesh pants;
  SMA::make_sphere_with_holes(pants, 3, 6);
  Polyhedron poly;
  std::vector<std::pair<Mesh::Vertex_index, Polyhedron::Vertex_handle>> v2v;
  CGAL::copy_face_graph(pants, poly, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(v2v)));
  BOOST_REQUIRE_EQUAL(v2v.size(), pants.number_of_vertices());
  std::size_t k = 0;
  while (!pants.is_border(v2v[k].first))
    ++k;
  SMA::Patch_options options;
  options.mode = SMA::Link_mode::source_point;
  const auto from_poly =
      SMA::parameterize_patch(poly, options, SMA::named_parameters::source_vertex(v2v[k].second));
  const auto from_mesh =
      SMA::parameterize_patch(pants, options, SMA::named_parameters::source_vertex(v2v[k].first));
  BOOST_TEST(from_poly.bijective);
  BOOST_TEST(from_poly.links.size() == 2u);
  for (const auto& link : from_poly.links)
    BOOST_TEST(link.polyline.front() == v2v[k].second->point());
  BOOST_TEST(from_poly.links.size() == from_mesh.links.size());
  BOOST_TEST(from_poly.cut_length == from_mesh.cut_length, boost::test_tools::tolerance(1e-9));
  // CGAL's named parameters chain after it, and the descriptor of another mesh is refused
  std::vector<double> seen;
  SMA::parameterize_patch(poly, options,
                          SMA::named_parameters::source_vertex(v2v[k].second).callback([&](double f) {
                            seen.push_back(f);
                            return true;
                          }));
  BOOST_TEST(seen.size() >= 2u);
  BOOST_TEST(seen.back() == 1.);
  Polyhedron other = poly;
  expect_error(SMA::Error_kind::bad_parameter, "not a vertex", [&] {
    SMA::parameterize_patch(poly, options, SMA::named_parameters::source_vertex(other.vertices_begin()));
  });
}

BOOST_AUTO_TEST_CASE(mech_holes_shark_with_four_boundaries)
{
  Mesh shark = read_mesh("mech-holes-shark.off");
  const auto r = SMA::parameterize_patch(shark);
  check_patch_result(r, shark, 4);
}

BOOST_AUTO_TEST_CASE(a_disk_needs_no_cut_and_a_cylinder_one)
{
  Mesh disk = read_mesh("mushroom.off");
  auto r = SMA::parameterize_patch(disk);
  BOOST_TEST(r.links.empty());
  BOOST_TEST(r.bijective);
  BOOST_TEST(r.cut_length == 0.);
  Mesh tube;
  sma_test::make_tube(tube, 16, 6, 2.);
  r = SMA::parameterize_patch(tube);
  check_patch_result(r, tube, 2);
  // The straight link of the symmetric tube runs from rim to rim: length >= the height 2.
  BOOST_TEST(r.cut_length >= 2 - 1e-9);
  BOOST_TEST(r.cut_length < 2.5);
}

BOOST_AUTO_TEST_CASE(seam_edges_drive_cgal_parameterizers_on_the_same_cut)
{
  Mesh pants;
  SMA::make_sphere_with_holes(pants, 3, 5);
  auto r = SMA::parameterize_patch(pants);
  Mesh& refined = r.refined;
  using SEM = Mesh::Property_map<Mesh::Edge_index, bool>;
  using SVM = Mesh::Property_map<Mesh::Vertex_index, bool>;
  SEM sem = refined.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  SVM svm = refined.add_property_map<Mesh::Vertex_index, bool>("v:seam", false).first;
  using Seam_mesh = CGAL::Seam_mesh<Mesh, SEM, SVM>;
  Seam_mesh seam_mesh(refined, sem, svm);
  for (auto e : r.seam_edges)
    seam_mesh.add_seam(refined.source(refined.halfedge(e)), refined.target(refined.halfedge(e)));
  // The seam mesh is the same disk as ours: same vertex count, one border.
  BOOST_TEST(num_vertices(seam_mesh) == r.disk.number_of_vertices());
  auto uvs = refined.add_property_map<Mesh::Halfedge_index, Epick::Point_2>("h:uv").first;
  typename boost::graph_traits<Seam_mesh>::halfedge_descriptor bhd;
  for (auto h : halfedges(seam_mesh))
    if (is_border(h, seam_mesh)) {
      bhd = h;
      break;
    }
  const auto status = SMP::parameterize(seam_mesh, SMP::Mean_value_coordinates_parameterizer_3<Seam_mesh>(),
                                        bhd, uvs);
  BOOST_TEST(status == SMP::OK);
}

// ---- Exact segment insertion on integer configurations (item 6), with Epick and Epeck.

template <class K>
struct Exact_case
{
  P::Refined_mesh<K> r;
  std::map<std::pair<long, long>, typename P::Refined_mesh<K>::vertex_descriptor> at;

  // An nx x ny integer grid with one square hole cell; UV = (x, y); the 3D surface is the graph
  // z = x + 2y (linear, so 3D lengths are a fixed multiple of UV lengths along each direction).
  Exact_case(int nx, int ny, std::pair<int, int> hole)
  {
    CGAL::Surface_mesh<typename K::Point_3> grid;
    sma_test::make_grid(grid, nx, ny, 1., 0, {hole});
    r.init_properties();
    std::vector<typename P::Refined_mesh<K>::vertex_descriptor> to(grid.number_of_vertices());
    for (auto v : grid.vertices()) {
      const auto& p = grid.point(v);
      to[std::size_t(v)] = r.mesh.add_vertex(typename K::Point_3(p.x(), p.y(), p.x() + 2 * p.y()));
      at[{long(CGAL::to_double(p.x())), long(CGAL::to_double(p.y()))}] = to[std::size_t(v)];
    }
    for (auto f : grid.faces()) {
      std::vector<typename P::Refined_mesh<K>::vertex_descriptor> vs;
      for (auto v : vertices_around_face(grid.halfedge(f), grid))
        vs.push_back(to[std::size_t(v)]);
      const auto nf = r.mesh.add_face(vs[0], vs[1], vs[2]);
      r.origin[nf] = std::size_t(f);
    }
    for (auto h : r.mesh.halfedges())
      if (!r.mesh.is_border(h)) {
        const auto& p = r.mesh.point(r.mesh.target(h));
        r.corner_uv[h] = typename K::Point_2(p.x(), p.y());
      }
  }

  P::Walk_end<K> vertex_end(long x, long y)
  {
    return {at.at({x, y}), typename K::Point_2(x, y)};
  }

  // Splits the border edge from (x0,y0) to (x1,y1) at t from (x0,y0).
  P::Walk_end<K> edge_end(long x0, long y0, long x1, long y1, typename K::FT t)
  {
    auto h = r.mesh.halfedge(at.at({x0, y0}), at.at({x1, y1}));
    if (r.mesh.is_border(h))
      h = r.mesh.halfedge(at.at({x1, y1}), at.at({x0, y0})), t = 1 - t;
    const auto xw = P::split_edge_at(r, h, t);
    return {r.mesh.target(xw), r.corner_uv[xw]};
  }

  // The invariants: valid mesh, no degenerate face in 3D or UV (exact), every UV face positive,
  // every new vertex on its segment (exact), the cut surface is a disk with chi = 1.
  void check(const std::vector<typename P::Refined_mesh<K>::halfedge_descriptor>& path,
             const typename K::Point_2& p, const typename K::Point_2& q, std::size_t expected_edges)
  {
    BOOST_TEST(CGAL::is_valid_polygon_mesh(r.mesh));
    const auto summary = SMA::topology_summary(r.mesh);
    BOOST_TEST(summary.degenerate_faces.empty());
    for (auto f : r.mesh.faces()) {
      const auto h = r.mesh.halfedge(f);
      BOOST_TEST(CGAL::orientation(r.corner_uv[r.mesh.prev(h)], r.corner_uv[h],
                                   r.corner_uv[r.mesh.next(h)]) == CGAL::LEFT_TURN);
    }
    BOOST_TEST(path.size() == expected_edges);
    for (auto h : path) {
      const auto& w = r.corner_uv[h];
      if (std::is_same<K, Epeck>::value) { // exact constructions: exactly on the segment
        BOOST_TEST(CGAL::collinear(p, w, q));
        BOOST_TEST(CGAL::collinear_are_ordered_along_line(p, w, q));
      } else { // rounded once: within an ulp of it
        const double area = CGAL::to_double(CGAL::area(p, w, q));
        BOOST_TEST(std::abs(area) < 1e-14);
      }
      // 3D in lockstep: the vertex lies on the graph z = x + 2y at its UV (exact with Epeck).
      const auto& x = r.mesh.point(r.mesh.target(h));
      if (std::is_same<K, Epeck>::value)
        BOOST_TEST((x.x() == w.x() && x.y() == w.y() && x.z() == w.x() + 2 * w.y()));
      else
        BOOST_TEST(CGAL::to_double(x.z()) ==
                   CGAL::to_double(w.x()) + 2 * CGAL::to_double(w.y()),
                   boost::test_tools::tolerance(1e-12));
    }
    const auto d = P::cut_refined_mesh(r);
    const auto ds = SMA::topology_summary(d.mesh);
    BOOST_TEST(ds.boundaries.size() == 1u);
    BOOST_TEST(ds.euler_characteristic == 1);
    BOOST_TEST(ds.genus == 0);
  }
};

template <class K>
void run_exact_cases()
{
  using Point_2 = typename K::Point_2;
  {
    // Along edges only: (0,0) -> (2,2) follows the diagonals (0,0)-(1,1)-(2,2) of the grid.
    Exact_case<K> c(6, 6, {2, 2});
    const auto path = P::insert_uv_segment(c.r, c.vertex_end(0, 0), c.vertex_end(2, 2));
    c.check(path, Point_2(0, 0), Point_2(2, 2), 2);
    BOOST_TEST(c.r.mesh.number_of_vertices() == 49u); // no vertex was created
  }
  {
    // Through a vertex inside faces: (0,0) -> (2,4) passes exactly through the vertex (1,2).
    Exact_case<K> c(6, 7, {2, 4});
    const auto path = P::insert_uv_segment(c.r, c.vertex_end(0, 0), c.vertex_end(2, 4));
    c.check(path, Point_2(0, 0), Point_2(2, 4), path.size());
    BOOST_TEST(path.size() >= 4u);
    bool through = false;
    for (auto h : path)
      through |= c.r.mesh.target(h) == c.at.at({1, 2});
    BOOST_TEST(through);
  }
  {
    // From the middle of a border edge (split at t = 1/2) to a hole vertex, crossing edges at
    // dyadic points: (0, 0.5) -> (2, 2).
    Exact_case<K> c(6, 6, {2, 2});
    const auto p = c.edge_end(0, 0, 0, 1, typename K::FT(0.5));
    const auto path = P::insert_uv_segment(c.r, p, c.vertex_end(2, 2));
    c.check(path, Point_2(0, 0.5), Point_2(2, 2), std::size_t(path.size()));
    BOOST_TEST(path.size() >= 3u);
  }
  {
    // Both ends at border vertices, the segment along a grid line: (0,3) -> (2,3) ends at the
    // hole's corner (2,3) after running along the horizontal edges.
    Exact_case<K> c(6, 6, {2, 2});
    const auto path = P::insert_uv_segment(c.r, c.vertex_end(0, 3), c.vertex_end(2, 3));
    c.check(path, Point_2(0, 3), Point_2(2, 3), 2);
  }
  {
    // Into the middle of a hole edge: (0, 0) -> (2, 2.5), the hole edge (2,2)-(2,3) split at 1/2.
    Exact_case<K> c(6, 6, {2, 2});
    const auto q = c.edge_end(2, 2, 2, 3, typename K::FT(0.5));
    const auto path = P::insert_uv_segment(c.r, c.vertex_end(0, 0), q);
    c.check(path, Point_2(0, 0), Point_2(2, 2.5), path.size());
  }
}

BOOST_AUTO_TEST_CASE(exact_segment_insertion_with_epick) { run_exact_cases<Epick>(); }

BOOST_AUTO_TEST_CASE(exact_segment_insertion_with_epeck) { run_exact_cases<Epeck>(); }

BOOST_AUTO_TEST_CASE(patch_parameterization_runs_with_epeck)
{
  // The whole pipeline compiles and runs with exact constructions.
  CGAL::Surface_mesh<Epeck::Point_3> tube;
  sma_test::make_tube(tube, 10, 3, 1.);
  const auto r = SMA::parameterize_patch(tube);
  BOOST_TEST(r.bijective);
  BOOST_TEST(SMA::topology_summary(r.disk).euler_characteristic == 1);
}

BOOST_AUTO_TEST_CASE(bad_patch_input_is_rejected)
{
  Mesh torus;
  SMA::make_torus_with_holes(torus, 2, 16);
  expect_error(SMA::Error_kind::wrong_topology, "genus 1 and 2 boundaries",
               [&] { SMA::parameterize_patch(torus); });
  Mesh sphere;
  SMA::make_sphere(sphere, 3);
  expect_error(SMA::Error_kind::wrong_topology, "0 boundaries",
               [&] { SMA::parameterize_patch(sphere); });
  Mesh pants;
  SMA::make_sphere_with_holes(pants, 3, 5);
  SMA::Patch_options options;
  options.mode = SMA::Link_mode::source_point;
  Mesh::Vertex_index interior;
  for (auto v : vertices(pants))
    if (!pants.is_border(v))
      interior = v;
  expect_error(SMA::Error_kind::bad_parameter, "not on a boundary", [&] {
    SMA::parameterize_patch(pants, options, SMA::named_parameters::source_vertex(interior));
  });
  expect_error(SMA::Error_kind::bad_parameter, "not a vertex", [&] {
    SMA::parameterize_patch(pants, options,
                            SMA::named_parameters::source_vertex(Mesh::Vertex_index(Mesh::size_type(num_vertices(pants) + 5))));
  });
  expect_error(SMA::Error_kind::bad_parameter, "none is given", [&] { SMA::parameterize_patch(pants, options); });
  options = SMA::Patch_options();
  options.method = SMA::Link_method::dijkstra;
  options.dijkstra_lambda = 1.5;
  expect_error(SMA::Error_kind::bad_parameter, "lambda",
               [&] { SMA::parameterize_patch(pants, options); });
  options = SMA::Patch_options();
  options.outer_boundary = 7;
  expect_error(SMA::Error_kind::bad_parameter, "outer_boundary",
               [&] { SMA::parameterize_patch(pants, options); });
}

// ---- Polygonal borders, link fallbacks, bifurcations.

namespace {

// UV faces of the disk that are not strictly anticlockwise, by the exact orientation predicate.
template <class Result>
std::size_t not_positive_disk_faces(const Result& r)
{
  std::size_t count = 0;
  for (auto f : r.disk.faces()) {
    const auto h = r.disk.halfedge(f);
    if (CGAL::orientation(r.uv[std::size_t(r.disk.source(h))], r.uv[std::size_t(r.disk.target(h))],
                          r.uv[std::size_t(r.disk.target(r.disk.next(h)))]) != CGAL::LEFT_TURN)
      ++count;
  }
  return count;
}

} // namespace

BOOST_AUTO_TEST_CASE(square_border_maps_of_cut_patches_are_bijective)
{
  // The ends of every link are border vertices on both copies of the cut: the faces there have
  // interior edges between border vertices, which the corners must keep off the sides (or which
  // are split); every face of the final map must then turn anticlockwise.
  Mesh cylinder;
  SMA::make_cylinder(cylinder, 16); // what `sma generate cylinder` makes
  Mesh shark = read_mesh("mech-holes-shark.off");
  for (const Mesh* m : {&cylinder, &shark}) {
    const std::size_t k = SMA::topology_summary(*m).boundaries.size();
    SMA::Patch_options options;
    options.map.border = SMA::Border_shape::square;
    const auto r = SMA::parameterize_patch(*m, options);
    BOOST_TEST_CONTEXT((m == &shark ? "shark" : "cylinder"))
    {
      check_patch_result(r, *m, k);
      BOOST_TEST(not_positive_disk_faces(r) == 0u);
      // Every border vertex of the disk lies on the boundary of the unit square (exactly: the
      // corners are exact and the sides axis-parallel).
      for (auto v : r.disk.vertices())
        if (r.disk.is_border(v)) {
          const auto& p = r.uv[std::size_t(v)];
          BOOST_TEST((p.x() == 0 || p.x() == 1 || p.y() == 0 || p.y() == 1));
        }
    }
  }
}

BOOST_AUTO_TEST_CASE(straight_links_fall_back_to_shortest_paths_on_lion)
{
  // lion.off has 5 boundaries. Whatever the weights, a link that cannot be a straight segment
  // is found by Dijkstra, and the report says which and why.
  Mesh lion = read_mesh("lion.off");
  BOOST_REQUIRE(SMA::topology_summary(lion).boundaries.size() == 5u);
  for (SMA::Weight_type w : {SMA::Weight_type::uniform, SMA::Weight_type::inverse_distance,
                             SMA::Weight_type::shape_preserving, SMA::Weight_type::mean_value,
                             SMA::Weight_type::harmonic, SMA::Weight_type::conformal}) {
    SMA::Patch_options options;
    options.map.weights = w;
    const auto r = SMA::parameterize_patch(lion, options);
    BOOST_TEST_CONTEXT(SMA::to_string(w))
    {
      const auto disk = SMA::topology_summary(r.disk);
      BOOST_TEST(disk.boundaries.size() == 1u);
      BOOST_TEST(disk.euler_characteristic == 1);
      BOOST_TEST(r.links.size() == 4u);
      BOOST_TEST(r.steps.size() == 5u);
      std::size_t fallbacks = 0;
      for (std::size_t i = 0; i + 1 < r.steps.size(); ++i) {
        const auto& s = r.steps[i];
        const bool fell_back = !s.fallback_reason.empty();
        fallbacks += fell_back;
        BOOST_TEST((s.method == SMA::Link_method::dijkstra) == fell_back);
        // A straight link needs a bijective map of its step: without one it must fall back.
        if (!s.bijective)
          BOOST_TEST(fell_back);
        BOOST_TEST(s.link_length > 0);
      }
      BOOST_TEST(fallbacks == r.fallback_links);
      BOOST_TEST(r.cut_length > 0);
      // The certification agrees with an independent count of the faces that do not turn left.
      BOOST_TEST(r.bijective == (not_positive_disk_faces(r) == 0));
      if (w != SMA::Weight_type::harmonic && w != SMA::Weight_type::conformal)
        BOOST_TEST(r.bijective);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
