// Exactness of duality.h: with exact constructions (Epeck, and Simple_cartesian over GMP
// rationals), the identities of Proposition 3 hold exactly and a mesh reconstructed from its dual
// is equal to the original, point by point (==), on CGAL's meshes and generated surfaces.

#define BOOST_TEST_MODULE duality_exact
#include <boost/test/unit_test.hpp>

#include "duality_test_utils.h"

#include <CGAL/Surface_mesh_analysis/duality.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>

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
