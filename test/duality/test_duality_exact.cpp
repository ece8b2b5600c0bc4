// Exactness of duality.h: with exact constructions (Epeck, and Simple_cartesian over GMP
// rationals), the identities of Proposition 3 hold exactly and a mesh reconstructed from its dual
// is equal to the original, point by point (==), on CGAL's meshes and generated surfaces.

#include <boost/test/unit_test.hpp>

#include "duality_test_utils.h"

#include <CGAL/Surface_mesh_analysis/duality.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/subdivision_method_3.h>

BOOST_AUTO_TEST_SUITE(duality_exact)

namespace SMA = CGAL::Surface_mesh_analysis;
using namespace sma_test;

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Rational = CGAL::Simple_cartesian<CGAL::Gmpq>;

namespace {

template <class K>
void check_exact_round_trip(const Mesh& input, const std::string& name, int expect_thesis_start)
{
  using EMesh = CGAL::Surface_mesh<typename K::Point_3>;
  const EMesh tm = convert_mesh<K>(input);
  // Proposition 3, exactly
  std::size_t nonzero = 0;
  for (const auto& r : SMA::one_ring_residuals(tm))
    nonzero += r.residual != CGAL::NULL_VECTOR;
  BOOST_TEST(nonzero == 0u, name);

  EMesh dual, out;
  SMA::dual_mesh(tm, dual);
  const auto result = SMA::reconstruct_from_dual(dual, out);
  BOOST_TEST(result.report.exact);
  BOOST_TEST(result.report.steps == tm.number_of_faces());
  BOOST_TEST(result.report.max_face_residual == 0.0);
  BOOST_TEST(out.number_of_vertices() == tm.number_of_vertices());
  // expect_thesis_start: 1 the thesis's (1.4), 0 the symbolic start, -1 either
  if (expect_thesis_start >= 0)
    BOOST_TEST(int(result.report.starts.at(0).method ==
                   SMA::Reconstruction_report::Start_method::odd_valence_edge) == expect_thesis_start,
               name);
  std::size_t different = 0;
  for (auto v : tm.vertices())
    different += !(out.point(v) == tm.point(v));
  BOOST_TEST(different == 0u, name << ": " << different << " vertices differ");
}

/// `name` of CGAL's data set after `steps` steps of CGAL's Loop subdivision.
Mesh loop_subdivided(const std::string& name, int steps)
{
  Mesh m = read_data_mesh(name);
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(steps));
  return m;
}

/// The edges of `m` whose two end points are interior vertices of odd valence (the start edges
/// of the thesis's (1.4)), counted from the mesh's own degrees.
template <class M>
std::size_t odd_interior_edges(const M& m)
{
  auto odd = [&](auto v) { return !m.is_border(v) && m.degree(v) % 2 == 1; };
  std::size_t n = 0;
  for (auto e : m.edges())
    n += odd(m.vertex(e, 0)) && odd(m.vertex(e, 1));
  return n;
}

/// Splits the edge of halfedge h at its midpoint and joins the midpoint to the two opposite
/// vertices: their valences grow by 1, the others keep theirs.
void split_edge_in_four(Mesh& m, Mesh::Halfedge_index h)
{
  const auto mid = CGAL::midpoint(m.point(m.source(h)), m.point(m.target(h)));
  const auto oh = m.opposite(h);
  const auto to_mid = CGAL::Euler::split_edge(h, m); // followed by h in the face of h
  m.point(m.target(to_mid)) = mid;
  const auto from_mid = m.opposite(to_mid);
  CGAL::Euler::split_face(to_mid, m.next(h), m);
  CGAL::Euler::split_face(oh, m.next(from_mid), m);
}

/// The statistics of the internal reconstruction of tm from its own barycenters, after checking
/// that it gives every point back exactly.
template <class EMesh>
SMA::internal::duality::Linear_reconstruction_stats exact_stats(const EMesh& tm, const std::string& name)
{
  using Vector = typename CGAL::Kernel_traits<typename EMesh::Point>::Kernel::Vector_3;
  using K = typename CGAL::Kernel_traits<typename EMesh::Point>::Kernel;
  const auto b = SMA::face_barycenters(tm);
  std::vector<Vector> points(tm.number_of_vertices());
  const auto stats = SMA::internal::duality::linear_reconstruction<K>(
      tm, [&](typename EMesh::Face_index f) { return b[std::size_t(f)]; }, get(CGAL::face_index, tm),
      get(CGAL::vertex_index, tm), [&](typename EMesh::Vertex_index v, const Vector& x) { points[v] = x; }, 0,
      true, 0, "test");
  std::size_t different = 0;
  for (auto v : tm.vertices())
    different += !(CGAL::ORIGIN + points[v] == tm.point(v));
  BOOST_TEST(different == 0u, name << ": " << different << " vertices differ");
  const auto& s = stats.starts.at(0);
  BOOST_TEST_MESSAGE(name << ": " << tm.number_of_faces() << " faces, S and T fixed after " << s.symbolic_faces
                          << " faces, largest coefficient " << s.coefficient_bits << " bits"
                          << (s.big_integers ? " (big integers)" : ""));
  return stats;
}

/// A set of vertices with exactly one in every face, containing `seed`, grown face by face (a
/// face with two labelled vertices gets its third: in the set if neither is); empty if no such
/// set exists. The indicator minus 1/3 sums to 0 on every face: a kernel vector of N_FV.
std::vector<bool> one_per_face_class(const Mesh& m, Mesh::Vertex_index seed)
{
  std::vector<int> label(m.number_of_vertices(), -1); // 1 in the set, 0 not
  std::vector<bool> queued(m.number_of_faces(), false);
  std::vector<Mesh::Face_index> queue;
  const auto h0 = m.halfedge(seed);
  label[seed] = 1;
  label[m.source(h0)] = label[m.target(m.next(h0))] = 0;
  queue.push_back(m.face(h0));
  queued[m.face(h0)] = true;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto h = m.halfedge(queue[head]);
    const std::array<Mesh::Vertex_index, 3> c = {m.target(h), m.target(m.next(h)), m.source(h)};
    for (int k = 0; k < 3; ++k) { // the unlabelled corner, from the two others
      int& l = label[c[std::size_t(k)]];
      const int a = label[c[std::size_t((k + 1) % 3)]], b = label[c[std::size_t((k + 2) % 3)]];
      if (l < 0 && a >= 0 && b >= 0)
        l = a + b == 0 ? 1 : 0;
    }
    for (auto g : CGAL::faces_around_face(h, m))
      if (g != Mesh::null_face() && !queued[g]) {
        queued[g] = true;
        queue.push_back(g);
      }
  }
  for (auto f : m.faces()) {
    int in = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      in += label[v] == 1;
    if (in != 1)
      return {};
  }
  std::vector<bool> set(m.number_of_vertices());
  for (auto v : m.vertices())
    set[v] = label[v] == 1;
  return set;
}

/// The diagonal of the bounding box of the points of m.
double box_diagonal(const Mesh& m)
{
  const auto box = CGAL::bbox_3(m.points().begin(), m.points().end());
  return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                   CGAL::square(box.zmax() - box.zmin()));
}

} // namespace

BOOST_AUTO_TEST_CASE(epeck_cow_is_reconstructed_exactly)
{
  const Mesh cow = read_data_mesh("cow.off");
  BOOST_TEST(cow.number_of_faces() == 5804u);
  check_exact_round_trip<Epeck>(cow, "cow (Epeck)", 1);
}

BOOST_AUTO_TEST_CASE(rationals_reconstruct_real_and_generated_meshes_exactly)
{
  check_exact_round_trip<Rational>(read_data_mesh("cow.off"), "cow", 1);
  check_exact_round_trip<Rational>(read_data_mesh("armadillo.off"), "armadillo", 1);
  Mesh m;
  SMA::make_torus(m, 16, 1.0, 0.4);
  check_exact_round_trip<Rational>(m, "torus", -1);
}

BOOST_AUTO_TEST_CASE(rationals_symbolic_start_is_exact_too)
{
  Mesh sphere;
  SMA::make_sphere(sphere, 2, 1.0); // the 12 valence-5 vertices are isolated from each other
  check_exact_round_trip<Rational>(sphere, "icosphere n=2", 0);
  // With n = 3 the vertices of the icosahedron fall in one class of a partition where every face
  // has exactly one vertex of that class: (1, 1, -2) on the classes sums to 0 on every face, so
  // the barycenters do not determine the mesh. The exact algorithm says so, and the independent
  // least-squares solver finds N_FV^T N_FV singular.
  SMA::make_sphere(sphere, 3, 1.0);
  using EMesh = CGAL::Surface_mesh<Rational::Point_3>;
  const EMesh tm = convert_mesh<Rational>(sphere);
  EMesh dual, out;
  SMA::dual_mesh(tm, dual);
  check_throws_saying(SMA::Error_kind::wrong_topology, "1-dimensional",
                      [&] { SMA::reconstruct_from_dual(dual, out); });
  const auto b = SMA::face_barycenters(sphere);
  Mesh copy = sphere;
  try {
    SMA::least_squares_reconstruction(copy, CGAL::make_property_map(b));
    BOOST_FAIL("no exception");
  } catch (const SMA::Invalid_input& e) {
    BOOST_TEST(int(e.kind()) == int(SMA::Error_kind::wrong_topology), e.what());
  }
  Mesh genus;
  SMA::make_genus_surface(genus, 2, 12);
  check_exact_round_trip<Rational>(genus, "genus 2", -1);
}

BOOST_AUTO_TEST_CASE(exact_arithmetic_detects_the_smallest_inconsistency)
{
  using EMesh = CGAL::Surface_mesh<Rational::Point_3>;
  const EMesh tm = convert_mesh<Rational>(read_data_mesh("cow.off"));
  EMesh dual, out;
  SMA::dual_mesh(tm, dual);
  // move one barycenter by 2^-200: far below any double tolerance, but not zero
  CGAL::Gmpq tiny(1);
  for (int i = 0; i < 200; ++i)
    tiny /= 2;
  for (std::size_t i : {0u, 4000u}) {
    EMesh moved = dual;
    auto v = *std::next(moved.vertices().begin(), long(i));
    moved.point(v) = moved.point(v) + Rational::Vector_3(tiny, 0, 0);
    try {
      SMA::reconstruct_from_dual(moved, out);
      BOOST_FAIL("no exception");
    } catch (const SMA::Invalid_input& e) {
      BOOST_TEST(int(e.kind()) == int(SMA::Error_kind::bad_parameter), e.what());
    }
  }
}

// The propagation sweeps the faces in their order and goes back for the faces it passed; any
// order, and several components (the first grown by the sweep, the others breadth-first, one of
// them by the symbolic start), must give back every point exactly. Every face either finds a
// vertex by (1.3) or checks the three it has, and each component finds all its vertices but
// the two of its start: n_F - (n_V - 2 c) checks.
BOOST_AUTO_TEST_CASE(any_face_order_and_several_components_are_exact)
{
  Mesh icosphere, genus;
  SMA::make_sphere(icosphere, 2, 1.0); // no edge of odd vertices: symbolic start
  SMA::make_genus_surface(genus, 2, 8);
  for (unsigned seed : {1u, 2u}) {
    const Mesh input = shuffled_union({read_data_mesh("cow.off"), icosphere, genus}, seed);
    using EMesh = CGAL::Surface_mesh<Rational::Point_3>;
    const EMesh tm = convert_mesh<Rational>(input);
    const auto b = SMA::face_barycenters(tm);
    EMesh out = tm;
    for (auto v : out.vertices())
      out.point(v) = CGAL::ORIGIN; // the result must come from the barycenters
    const auto report = SMA::reconstruct_geometry_from_barycenters(out, CGAL::make_property_map(b));
    BOOST_TEST(report.starts.size() == 3u);
    std::size_t symbolic = 0, faces = 0;
    for (const auto& s : report.starts) {
      symbolic += s.method == SMA::Reconstruction_report::Start_method::symbolic;
      faces += s.faces;
    }
    BOOST_TEST(symbolic == 1u);
    BOOST_TEST(faces == tm.number_of_faces());
    BOOST_TEST(report.steps == tm.number_of_faces());
    BOOST_TEST(report.checked_faces == tm.number_of_faces() - (tm.number_of_vertices() - 2 * 3));
    BOOST_TEST(report.max_face_residual == 0.0);
    std::size_t different = 0;
    for (auto v : tm.vertices())
      different += !(out.point(v) == tm.point(v));
    BOOST_TEST(different == 0u, "seed " << seed << ": " << different << " vertices differ");
  }
}

// The plan with exact rationals: every point of the cow and of a three-component union (one of
// them by the symbolic start, through the one-shot algorithm) comes back exactly, for two sets of
// barycenters with one plan.
BOOST_AUTO_TEST_CASE(plan_reconstructs_exactly)
{
  using EMesh = CGAL::Surface_mesh<Rational::Point_3>;
  Mesh icosphere, genus;
  SMA::make_sphere(icosphere, 2, 1.0);
  SMA::make_genus_surface(genus, 2, 8);
  for (const Mesh& input : {read_data_mesh("cow.off"), shuffled_union({read_data_mesh("cow.off"), genus}, 3),
                            shuffled_union({read_data_mesh("cow.off"), icosphere, genus}, 1)}) {
    const EMesh tm = convert_mesh<Rational>(input);
    EMesh out = tm;
    const SMA::Linear_reconstruction_plan<EMesh> plan(out);
    EMesh scaled = tm;
    for (auto v : scaled.vertices())
      scaled.point(v) = CGAL::ORIGIN + (tm.point(v) - CGAL::ORIGIN) * Rational::FT(3, 7);
    for (const EMesh* expected : std::vector<const EMesh*>{&tm, &scaled}) {
      const auto b = SMA::face_barycenters(*expected);
      for (auto v : out.vertices())
        out.point(v) = CGAL::ORIGIN; // the result must come from the barycenters
      const auto report = plan(CGAL::make_property_map(b));
      BOOST_TEST(report.max_face_residual == 0.0);
      BOOST_TEST(report.steps == tm.number_of_faces());
      std::size_t different = 0;
      for (auto v : tm.vertices())
        different += !(out.point(v) == expected->point(v));
      BOOST_TEST(different == 0u, different << " vertices differ");
    }
  }
}

// Loop subdivision isolates the odd-valence vertices (every new vertex has valence 6), so that no
// edge joins two of them and the reconstruction needs the symbolic start. Its coefficients used
// to be carried to the end of the propagation and overflowed 64 bits ("the symbolic start ...
// overflows 64-bit coefficients") on knot1 and on the elephant after two steps; S and T are now
// fixed at the second independent face equation, and every point must come back exactly.
BOOST_AUTO_TEST_CASE(loop_subdivided_meshes_are_reconstructed_exactly)
{
  std::vector<std::pair<std::string, int>> cases = {{"elephant.off", 1}};
#ifdef NDEBUG // too slow for the sanitizer build
  cases.push_back({"knot1.off", 1});    // 25600 faces
  cases.push_back({"elephant.off", 2}); // 88928 faces
#endif
  for (const auto& c : cases) {
    const Mesh m = loop_subdivided(c.first, c.second);
    const std::string name = c.first + " after " + std::to_string(c.second) + " Loop step(s)";
    BOOST_TEST(m.number_of_faces() == read_data_mesh(c.first).number_of_faces() << (2 * c.second), name);
    BOOST_TEST_REQUIRE(odd_interior_edges(m) == 0u, name);
    try {
      check_exact_round_trip<Rational>(m, name, 0);
      // the 64-bit coefficients suffice: S and T are fixed before they grow
      const auto stats = exact_stats(convert_mesh<Rational>(m), name);
      BOOST_TEST(!stats.starts.at(0).big_integers, name);
    } catch (const SMA::Invalid_input& e) {
      BOOST_TEST(std::string(e.what()).find("overflows") == std::string::npos, e.what());
      BOOST_FAIL(name << ": " << e.what());
    }
  }
  check_exact_round_trip<Epeck>(loop_subdivided("eight.off", 1), "eight after 1 Loop step (Epeck)", 0);
}

// With doubles the start is no longer the problem: on a small Loop mesh the result is within a
// relative error bound; on a large one the rounding errors of the propagation (1.3) itself grow
// beyond the tolerance, as with the thesis's start on armadillo, and the residual check says so
// (not the old overflow).
BOOST_AUTO_TEST_CASE(loop_subdivided_meshes_with_doubles)
{
  const Mesh eight = loop_subdivided("eight.off", 1);
  BOOST_TEST_REQUIRE(odd_interior_edges(eight) == 0u);
  Mesh dual, out;
  SMA::dual_mesh(eight, dual);
  const auto r = SMA::reconstruct_from_dual(dual, out);
  BOOST_TEST(int(r.report.starts.at(0).method) == int(SMA::Reconstruction_report::Start_method::symbolic));
  const double error = SMA::mesh_deviation(eight, out).max_vertex_distance;
  BOOST_TEST(error <= 1e-9 * box_diagonal(eight), "max vertex error " << error);
  BOOST_TEST_MESSAGE("eight.off after 1 Loop step with doubles: max vertex error " << error << ", box diagonal "
                                                                                     << box_diagonal(eight));

  const Mesh knot = loop_subdivided("knot1.off", 1);
  SMA::dual_mesh(knot, dual);
  check_throws_saying(SMA::Error_kind::bad_parameter, "rounding errors of the doubles were amplified",
                      [&] { SMA::reconstruct_from_dual(dual, out); });
}

// A start that needs big integers. On the icosphere of resolution 27 (divisible by 3) every face
// has exactly one vertex of the class of the icosahedron's vertices, and the barycenters leave a
// 1-dimensional family: every face equation of the symbolic start is a multiple of the first, and
// the coefficients pass 2^63 (the old error). Splitting, far from the start, an edge with one end
// in that class breaks the pattern and gives a second independent equation there, after 64 bits
// have overflowed; splitting the edge of the face with no end in the class keeps the pattern. Of
// the three edges of a face, two have an end in the class (computed independently below): their
// splits must be reconstructed exactly, the third reported as undetermined.
BOOST_AUTO_TEST_CASE(symbolic_start_falls_back_to_big_integers)
{
  Mesh sphere;
  SMA::make_sphere(sphere, 27, 1.0);
  using EMesh = CGAL::Surface_mesh<Rational::Point_3>;
  {
    const EMesh tm = convert_mesh<Rational>(sphere);
    EMesh dual, out;
    SMA::dual_mesh(tm, dual);
    check_throws_saying(SMA::Error_kind::wrong_topology, "1-dimensional family",
                        [&] { SMA::reconstruct_from_dual(dual, out); });
  }
  // the face farthest from face 0 (where the propagation starts) among those 5 edges or more
  // (0.2; edges are about 0.04 long) away from the valence-5 vertices
  std::vector<Epick::Point_3> fives;
  for (auto v : sphere.vertices())
    if (sphere.degree(v) == 5)
      fives.push_back(sphere.point(v));
  BOOST_TEST_REQUIRE(fives.size() == 12u);
  const auto b = SMA::face_barycenters(sphere);
  Mesh::Face_index far;
  double farthest = -1;
  for (auto f : sphere.faces()) {
    bool near_five = false;
    for (auto v : CGAL::vertices_around_face(sphere.halfedge(f), sphere))
      for (const auto& p : fives)
        near_five = near_five || CGAL::squared_distance(p, sphere.point(v)) < 0.04;
    const double d = CGAL::to_double(CGAL::squared_distance(b[std::size_t(f)], b[0]));
    if (!near_five && d > farthest) {
      farthest = d;
      far = f;
    }
  }
  BOOST_TEST_REQUIRE(farthest > 3.0); // on the other side of the unit sphere
  // the class, found independently: it must exist and hold the 12 valence-5 vertices
  Mesh::Vertex_index five;
  for (auto v : sphere.vertices())
    if (sphere.degree(v) == 5)
      five = v;
  const std::vector<bool> in_class = one_per_face_class(sphere, five);
  BOOST_TEST_REQUIRE(!in_class.empty());
  std::size_t fives_in_class = 0;
  for (auto v : sphere.vertices())
    fives_in_class += sphere.degree(v) == 5 && in_class[v];
  BOOST_TEST_REQUIRE(fives_in_class == 12u);

  std::size_t exact = 0, undetermined = 0;
  auto h = sphere.halfedge(far);
  for (int k = 0; k < 3; ++k, h = sphere.next(h)) {
    const bool expect_exact = in_class[sphere.source(h)] || in_class[sphere.target(h)];
#ifndef NDEBUG
    if (!expect_exact || exact > 0)
      continue; // the sanitizer build is slower: one split, with an end in the class
#endif
    Mesh split = sphere;
    split_edge_in_four(split, h);
    BOOST_TEST_REQUIRE(split.number_of_faces() == sphere.number_of_faces() + 2);
    BOOST_TEST_REQUIRE(odd_interior_edges(split) == 0u);
    const EMesh tm = convert_mesh<Rational>(split);
    try {
      const auto stats = exact_stats(tm, "icosphere 27 split at edge " + std::to_string(k));
      ++exact;
      BOOST_TEST(expect_exact, "edge " << k);
      // the first run did overflow 64 bits
      BOOST_TEST(stats.starts.at(0).big_integers);
      BOOST_TEST(stats.starts.at(0).coefficient_bits > 63u);
      if (exact == 1) { // the same mesh with doubles: too ill-conditioned, and said so
        Mesh out = split;
        const auto bd = SMA::face_barycenters(split);
        try {
          SMA::reconstruct_geometry_from_barycenters(out, CGAL::make_property_map(bd));
          BOOST_FAIL("no exception with doubles");
        } catch (const SMA::Invalid_input& d) {
          BOOST_TEST(int(d.kind()) == int(SMA::Error_kind::wrong_topology), d.what());
          BOOST_TEST(d.reason().find("the reconstruction would be meaningless") != std::string::npos, d.what());
          // the advice names C++ API, kept out of the reason that sma prints
          BOOST_TEST(d.api_hint().find("Exact_predicates_exact_constructions_kernel") != std::string::npos);
          BOOST_TEST(d.reason().find("Exact_predicates") == std::string::npos, d.reason());
        }
      }
    } catch (const SMA::Invalid_input& e) {
      ++undetermined;
      BOOST_TEST(!expect_exact, "edge " << k << ": " << e.what());
      BOOST_TEST(std::string(e.what()).find("1-dimensional family") != std::string::npos, e.what());
    }
  }
#ifdef NDEBUG
  BOOST_TEST(exact == 2u); // one vertex of the face in the class: two edges have an end in it
  BOOST_TEST(undetermined == 1u);
#else
  BOOST_TEST(exact == 1u);
#endif
}

BOOST_AUTO_TEST_SUITE_END()
