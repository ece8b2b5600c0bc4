// The iterative solvers of internal/solvers/ (algebraic-multigrid preconditioned CG and
// BiCGSTAB) against the direct factorisations, on systems built here independently of the
// parameterization code, and the parameterizations they give; the fallback when the iteration
// does not converge; the progress callbacks of parameterize_disk and parameterize_patch; the
// iterative solve of the harmonic fields (scalar_fields.h).

#include <boost/test/unit_test.hpp>

#include "param_test_meshes.h"
#include "data_mesh.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/convex_combination_parameterization.h>
#include <CGAL/Surface_mesh_analysis/internal/solvers/cotangent_dirichlet.h>
#include <CGAL/Surface_mesh_analysis/internal/solvers/krylov.h>
#include <CGAL/Surface_mesh_analysis/internal/solvers/row_assembly.h>
#include <CGAL/Surface_mesh_analysis/patch_parameterization.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

BOOST_AUTO_TEST_SUITE(sparse_solvers)

namespace SMA = CGAL::Surface_mesh_analysis;
namespace SOL = CGAL::Surface_mesh_analysis::internal::solvers;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using vertex_descriptor = Mesh::Vertex_index;
using Uv_map = Mesh::Property_map<vertex_descriptor, K::Point_2>;

namespace {

Mesh read(const std::string& name) { return sma_test::read_data_mesh<Mesh>(name); }

Mesh saddle_disk(int rings)
{
  Mesh m;
  SMA::make_disk(m, rings, 1.);
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    m.point(v) = K::Point_3(p.x(), p.y(), 0.3 * (p.x() * p.x() - p.y() * p.y()));
  }
  return m;
}

// The Dirichlet problem of a mesh with its border vertices fixed at their (x, y): unknowns are
// the interior vertices, row i is sum_j w_ij (u_i - u_j) = 0 with
// - symmetric: w_ij = 1 / |x_i - x_j| (an SPD stiffness matrix), or the cotangent weights;
// - otherwise: the same weights normalised by row (sum 1), a non-symmetric M-matrix like the
//   mean-value rows.
struct Dirichlet_system
{
  SOL::Col_matrix A;
  Eigen::MatrixXd B;
};

// Weight of the edge of halfedge h in the systems below.
using Edge_weight = double (*)(const Mesh&, Mesh::Halfedge_index);

double inverse_length(const Mesh& m, Mesh::Halfedge_index h)
{
  return 1 / std::sqrt(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h))));
}

// cot of the angle at the third corner of the face of h (0 on the border).
double opposite_cotangent(const Mesh& m, Mesh::Halfedge_index h)
{
  if (m.is_border(h))
    return 0;
  const auto& k = m.point(m.target(m.next(h)));
  const K::Vector_3 a = m.point(m.source(h)) - k, b = m.point(m.target(h)) - k;
  return a * b / std::sqrt(CGAL::cross_product(a, b).squared_length());
}

// The cotangent weight, symmetric bit for bit (the same two terms added in either order).
double cotangent(const Mesh& m, Mesh::Halfedge_index h)
{
  return opposite_cotangent(m, h) + opposite_cotangent(m, m.opposite(h));
}

Dirichlet_system dirichlet_system(const Mesh& m, bool symmetric, Edge_weight weight = inverse_length)
{
  std::vector<long> unknown(m.number_of_vertices(), -1);
  long count = 0;
  for (auto v : m.vertices())
    if (!m.is_border(v, false))
      unknown[std::size_t(v)] = count++;
  Dirichlet_system s;
  s.B = Eigen::MatrixXd::Zero(count, 2);
  std::vector<Eigen::Triplet<double>> triplets;
  for (auto v : m.vertices()) {
    const long r = unknown[std::size_t(v)];
    if (r < 0)
      continue;
    double total = 0;
    std::vector<std::pair<vertex_descriptor, double>> row;
    for (auto h : CGAL::halfedges_around_target(m.halfedge(v), m)) {
      const vertex_descriptor u = m.source(h);
      const double w = weight(m, h);
      row.emplace_back(u, w);
      total += w;
    }
    const double scale = symmetric ? 1 : 1 / total;
    for (const auto& [u, w] : row) {
      triplets.emplace_back(r, r, w * scale);
      const long c = unknown[std::size_t(u)];
      if (c >= 0) {
        triplets.emplace_back(r, c, -w * scale);
      } else {
        s.B(r, 0) += w * scale * m.point(u).x();
        s.B(r, 1) += w * scale * m.point(u).y();
      }
    }
  }
  s.A.resize(count, count);
  s.A.setFromTriplets(triplets.begin(), triplets.end());
  s.A.makeCompressed();
  return s;
}

double relative_difference(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y)
{
  return (x - y).norm() / y.norm();
}

// The iterative path gave up, saying `reason`, and the direct solver answered: `solution` equals
// the direct one.
void check_direct_fallback(const SOL::Solve_outcome& out, bool symmetric, const std::string& reason,
                           const Eigen::MatrixXd& solution, const Eigen::MatrixXd& direct)
{
  BOOST_TEST(out.ok);
  BOOST_TEST(out.fell_back);
  BOOST_TEST(out.solver.find(symmetric ? "SimplicialLDLT" : "SparseLU") == 0);
  BOOST_TEST(out.solver.find(reason) != std::string::npos);
  BOOST_TEST(relative_difference(solution, direct) < 1e-14);
}

double max_uv_difference(const Mesh& m, Uv_map a, Uv_map b)
{
  double worst = 0;
  for (auto v : m.vertices())
    worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(a[v], b[v])));
  return worst;
}

} // namespace

BOOST_AUTO_TEST_CASE(amg_cg_and_bicgstab_equal_the_direct_solutions)
{
  std::vector<std::pair<std::string, Mesh>> meshes;
  meshes.emplace_back("mannequin-devil.off", read("mannequin-devil.off"));
  meshes.emplace_back("lion-head.off", read("lion-head.off"));
  meshes.emplace_back("saddle disk 60", saddle_disk(60));
  for (const auto& [name, m] : meshes)
    for (bool symmetric : {true, false}) {
      BOOST_TEST_CONTEXT(name << (symmetric ? " symmetric" : " non-symmetric"))
      {
        const Dirichlet_system s = dirichlet_system(m, symmetric);
        BOOST_TEST_REQUIRE(s.A.rows() > 2000); // several levels, not just the coarse solve
        Eigen::MatrixXd direct, iterative;
        const auto d = SOL::direct_solve(s.A, s.B, direct, symmetric);
        BOOST_TEST_REQUIRE(d.ok);
        const auto it = SOL::solve(s.A, s.B, iterative, symmetric, true);
        BOOST_TEST(it.ok);
        BOOST_TEST(!it.fell_back);
        BOOST_TEST(it.solver == (symmetric ? "AMG-CG" : "AMG-BiCGSTAB"));
        BOOST_TEST(it.iterations < 60); // multigrid, not plain Krylov (thousands of iterations)
        BOOST_TEST(relative_difference(iterative, direct) < 1e-10);
        // The residual the solver claims, recomputed here.
        for (long c = 0; c < 2; ++c)
          BOOST_TEST((s.B.col(c) - s.A * iterative.col(c)).norm() / s.B.col(c).norm() <=
                     SOL::Iterative_settings().tolerance);
        // Deterministic: a second solve gives the same bits.
        Eigen::MatrixXd again;
        SOL::solve(s.A, s.B, again, symmetric, true);
        BOOST_TEST((again.array() == iterative.array()).all());
      }
    }
}

// Row_assembly replaces setFromTriplets in the assemblies: same pattern and same values, bit for
// bit, with duplicates (summed in the order they came), explicit zeros, entries in scattered row
// order and rows without off-diagonal entries.
BOOST_AUTO_TEST_CASE(row_assembly_gives_the_matrix_of_set_from_triplets)
{
  const long n = 50;
  struct Entry
  {
    long row;
    int col;
    double value;
  };
  std::vector<Entry> entries;
  std::vector<double> diagonal;
  unsigned state = 12345; // a fixed linear congruential sequence: the same entries every run
  const auto next = [&state] { return state = state * 1103515245u + 12345u; };
  for (int k = 0; k < 600; ++k) {
    const long row = long(next() % 40); // rows 40..49 get no off-diagonal entry
    const int col = int(next() % n);
    const double value = k % 17 == 0 ? 0. : (double(next() % 2000) - 1000.) / 7.;
    if (col != row)
      entries.push_back({row, col, value});
  }
  SOL::Row_assembly assembly{n};
  std::vector<Eigen::Triplet<double>> triplets;
  for (const auto& e : entries)
    assembly.count(e.row);
  assembly.allocate();
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const auto& e = entries[k];
    const double d = 1. / double(k + 3); // diagonal terms interleaved with the others
    assembly.add_to_diagonal(e.row, d);
    triplets.emplace_back(e.row, e.row, d);
    assembly.add(e.row, e.col, e.value);
    triplets.emplace_back(e.row, e.col, e.value);
  }
  for (long r = 40; r < n; ++r)
    triplets.emplace_back(r, r, 0.); // setFromTriplets needs them to store the zero diagonal
  SOL::Row_matrix assembled;
  assembly.finish(assembled);
  SOL::Row_matrix reference(n, n);
  reference.setFromTriplets(triplets.begin(), triplets.end());
  reference.makeCompressed();
  BOOST_TEST_REQUIRE(assembled.nonZeros() == reference.nonZeros());
  for (long r = 0; r <= n; ++r)
    BOOST_TEST(assembled.outerIndexPtr()[r] == reference.outerIndexPtr()[r]);
  for (long p = 0; p < reference.nonZeros(); ++p) {
    BOOST_TEST(assembled.innerIndexPtr()[p] == reference.innerIndexPtr()[p]);
    BOOST_TEST(assembled.valuePtr()[p] == reference.valuePtr()[p]); // exactly
  }
}

BOOST_AUTO_TEST_CASE(a_solve_that_does_not_converge_falls_back_to_the_direct_solver)
{
  const Mesh m = saddle_disk(40);
  for (bool symmetric : {true, false}) {
    const Dirichlet_system s = dirichlet_system(m, symmetric);
    Eigen::MatrixXd direct, capped;
    SOL::direct_solve(s.A, s.B, direct, symmetric);
    SOL::Iterative_settings settings;
    settings.max_iterations = 1;
    const auto out = SOL::solve(s.A, s.B, capped, symmetric, true, settings);
    check_direct_fallback(out, symmetric, "did not converge", capped, direct);
  }
  // A matrix with a zero diagonal entry has no smoother: no hierarchy, the direct solver answers.
  SOL::Col_matrix A(2, 2);
  A.insert(0, 1) = 1;
  A.insert(1, 0) = 1;
  A.insert(1, 1) = 1;
  Eigen::MatrixXd B(2, 1), X;
  B << 1, 3;
  SOL::Iterative_settings settings;
  settings.amg.coarsest_size = 1; // force a multigrid level on this 2 x 2 system
  const auto out = SOL::solve(A, B, X, false, true, settings);
  BOOST_TEST(out.ok);
  BOOST_TEST(out.fell_back);
  BOOST_TEST(std::abs(X(0, 0) - 2) < 1e-14); // x1 = 1, x0 + x1 = 3
  BOOST_TEST(std::abs(X(1, 0) - 1) < 1e-14);
}

// A strength threshold that does not suit the cotangent matrix (theta = 0.2 here; theta >= 0.12
// on million-face disks) makes the Galerkin products fill in: unguarded, the
// operator complexity reaches 5 to 25 and the setup takes seconds to minutes. The setup stops
// as soon as the hierarchy would pass the bound of the settings, and the direct solver answers.
BOOST_AUTO_TEST_CASE(a_hierarchy_heavier_than_the_bound_falls_back_to_the_direct_solver)
{
  const Mesh m = saddle_disk(60);
  for (bool symmetric : {true, false}) {
    BOOST_TEST_CONTEXT((symmetric ? "symmetric" : "non-symmetric"))
    {
      const Dirichlet_system s = dirichlet_system(m, symmetric, cotangent);
      const SOL::Row_matrix rows = s.A;
      SOL::Amg_settings bad;
      bad.strength_threshold = 0.2;
      SOL::Amg_settings unguarded = bad;
      unguarded.max_operator_complexity = 1e9;
      const SOL::Amg_preconditioner heavy(SOL::view_of(rows), symmetric, unguarded);
      BOOST_TEST_REQUIRE(heavy.ok());
      BOOST_TEST(heavy.complexity() > bad.max_operator_complexity); // the case the guard is for
      const SOL::Amg_preconditioner guarded(SOL::view_of(rows), symmetric, bad);
      BOOST_TEST(!guarded.ok());
      BOOST_TEST(std::string(SOL::to_string(guarded.failure())) == "operator complexity above the bound");
      // The default threshold builds a light hierarchy of the same matrix.
      const SOL::Amg_preconditioner light(SOL::view_of(rows), symmetric);
      BOOST_TEST(light.ok());
      BOOST_TEST(light.complexity() < 1.5);

      Eigen::MatrixXd direct, guarded_solution;
      SOL::direct_solve(s.A, s.B, direct, symmetric);
      SOL::Iterative_settings settings;
      settings.amg = bad;
      const auto out = SOL::solve(s.A, s.B, guarded_solution, symmetric, true, settings);
      check_direct_fallback(out, symmetric, "operator complexity above the bound", guarded_solution,
                            direct);
    }
  }
}

// The prolongation smoother's omega = 4 / (3 rho) takes rho from power iterations: on a
// symmetric cotangent matrix the estimate is at most the true spectral radius of D^-1 A
// (computed here by a dense eigensolver), within 15% of it, while the Gershgorin bound is above
// it; and the hierarchy it gives
// needs fewer iterations than the bound's, reaching the same solution.
BOOST_AUTO_TEST_CASE(the_spectral_radius_estimate_is_below_the_bound_and_saves_iterations)
{
  {
    const Dirichlet_system s = dirichlet_system(saddle_disk(12), true, cotangent);
    const SOL::Row_matrix rows = s.A;
    const long n = rows.rows();
    Eigen::VectorXd inv_diag(n);
    for (long i = 0; i < n; ++i)
      inv_diag[i] = 1 / rows.coeff(i, i);
    // D^-1 A is similar to D^-1/2 A D^-1/2, symmetric: its largest eigenvalue is rho.
    const Eigen::MatrixXd scaled = inv_diag.cwiseSqrt().asDiagonal() * Eigen::MatrixXd(rows) *
                                   inv_diag.cwiseSqrt().asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scaled);
    const double rho = eigen.eigenvalues().cwiseAbs().maxCoeff();
    const double estimate = SOL::estimated_spectral_radius(SOL::view_of(rows), inv_diag, 10);
    BOOST_TEST(estimate <= rho * (1 + 1e-12));
    BOOST_TEST(estimate >= 0.85 * rho);
    double gershgorin = 0;
    for (long i = 0; i < n; ++i)
      gershgorin = (std::max)(gershgorin, rows.row(i).cwiseAbs().sum() * inv_diag[i]);
    BOOST_TEST(rho < gershgorin); // what the estimate is for
    BOOST_TEST(SOL::estimated_spectral_radius(SOL::view_of(rows), inv_diag, 0) == 0);
  }
  const Mesh m = saddle_disk(100);
  for (bool symmetric : {true, false}) {
    BOOST_TEST_CONTEXT((symmetric ? "symmetric" : "non-symmetric"))
    {
      const Dirichlet_system s = dirichlet_system(m, symmetric, cotangent);
      SOL::Iterative_settings bound_only;
      bound_only.amg.spectral_radius_iterations = 0;
      Eigen::MatrixXd with_estimate, with_bound;
      const auto e = SOL::solve(s.A, s.B, with_estimate, symmetric, true);
      const auto b = SOL::solve(s.A, s.B, with_bound, symmetric, true, bound_only);
      BOOST_TEST_REQUIRE((e.ok && b.ok && !e.fell_back && !b.fell_back));
      BOOST_TEST(e.iterations < b.iterations);
      BOOST_TEST(relative_difference(with_estimate, with_bound) < 1e-10);
    }
  }
}

// The V-cycle runs in single precision: a system whose entries are beyond its range (1e300
// here) gets no hierarchy (the conversion is not attempted), and the direct solver answers.
BOOST_AUTO_TEST_CASE(a_system_beyond_single_precision_is_solved_directly)
{
  const Mesh m = saddle_disk(40);
  for (bool symmetric : {true, false}) {
    Dirichlet_system s = dirichlet_system(m, symmetric);
    s.A *= 1e300;
    s.B *= 1e300;
    Eigen::MatrixXd direct, solution;
    SOL::direct_solve(s.A, s.B, direct, symmetric);
    const auto out = SOL::solve(s.A, s.B, solution, symmetric, true);
    check_direct_fallback(out, symmetric, "beyond single precision", solution, direct);
  }
}

BOOST_AUTO_TEST_CASE(forced_iterative_parameterizations_equal_the_direct_ones)
{
  std::vector<std::pair<std::string, Mesh>> meshes;
  meshes.emplace_back("mannequin-devil.off", read("mannequin-devil.off"));
  meshes.emplace_back("lion-head.off", read("lion-head.off"));
  meshes.emplace_back("saddle disk 60", saddle_disk(60));
  for (auto& [name, m] : meshes) {
    Uv_map direct = m.add_property_map<vertex_descriptor, K::Point_2>("v:direct").first;
    Uv_map iterative = m.add_property_map<vertex_descriptor, K::Point_2>("v:iterative").first;
    for (auto w : {SMA::Weight_type::uniform, SMA::Weight_type::inverse_distance,
                   SMA::Weight_type::shape_preserving, SMA::Weight_type::mean_value,
                   SMA::Weight_type::harmonic}) {
      BOOST_TEST_CONTEXT(name << " " << SMA::to_string(w))
      {
        SMA::Convex_combination_options options;
        options.weights = w;
        options.solver = SMA::Linear_solver::direct;
        const auto rd = SMA::parameterize_disk(m, direct, options);
        options.solver = SMA::Linear_solver::iterative;
        const auto ri = SMA::parameterize_disk(m, iterative, options);
        BOOST_TEST(ri.solver.find("AMG-") == 0);
        BOOST_TEST(ri.solver_iterations > 0);
        BOOST_TEST(rd.solver_iterations == 0);
        BOOST_TEST(max_uv_difference(m, iterative, direct) < 1e-9);
        BOOST_TEST(ri.certification.bijective == rd.certification.bijective);
        if (w != SMA::Weight_type::harmonic) // positive weights: Theorem 10
          BOOST_TEST(SMA::is_bijective(m, iterative));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(automatic_choice_follows_the_threshold)
{
  Mesh m = saddle_disk(20); // about 1100 free vertices: below both default thresholds
  Uv_map uv = m.add_property_map<vertex_descriptor, K::Point_2>("v:uv").first;
  SMA::Convex_combination_options options;
  options.weights = SMA::Weight_type::mean_value;
  BOOST_TEST(SMA::parameterize_disk(m, uv, options).solver == "SparseLU");
  options.iterative_threshold_nonsymmetric = 100;
  BOOST_TEST(SMA::parameterize_disk(m, uv, options).solver == "AMG-BiCGSTAB");
  options.weights = SMA::Weight_type::uniform;
  BOOST_TEST(SMA::parameterize_disk(m, uv, options).solver == "SimplicialLDLT");
  options.iterative_threshold_symmetric = 100;
  BOOST_TEST(SMA::parameterize_disk(m, uv, options).solver == "AMG-CG");
}

// Fractions seen by a callback: increasing, in [0, 1], ending at 1.
void check_fractions(const std::vector<double>& seen)
{
  BOOST_TEST_REQUIRE(!seen.empty());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    BOOST_TEST(seen[i] >= 0.);
    BOOST_TEST(seen[i] <= 1.);
    if (i > 0)
      BOOST_TEST(seen[i] > seen[i - 1]);
  }
  BOOST_TEST(seen.back() == 1.);
}

BOOST_AUTO_TEST_CASE(progress_of_parameterize_disk_and_cancellation)
{
  Mesh m = saddle_disk(40);
  Uv_map uv = m.add_property_map<vertex_descriptor, K::Point_2>("v:uv").first;
  for (auto solver : {SMA::Linear_solver::direct, SMA::Linear_solver::iterative}) {
    SMA::Convex_combination_options options;
    options.solver = solver;
    std::vector<double> seen;
    SMA::parameterize_disk(m, uv, options, CGAL::parameters::callback([&](double f) {
                             seen.push_back(f);
                             return true;
                           }));
    check_fractions(seen);
    if (solver == SMA::Linear_solver::iterative)
      BOOST_TEST(seen.size() > 5); // the iterations report too
    int calls = 0;
    const auto cancel_third = CGAL::parameters::callback([&](double) { return ++calls < 3; });
    BOOST_CHECK_THROW(SMA::parameterize_disk(m, uv, options, cancel_third), SMA::Operation_cancelled);
    BOOST_TEST(calls == 3);
  }
}

BOOST_AUTO_TEST_CASE(progress_of_parameterize_patch_and_cancellation)
{
  // A square grid with three square holes: four boundaries, three cuts.
  Mesh m;
  sma_test::make_grid(m, 12, 12, 1., 0., {{2, 2}, {6, 6}, {9, 3}});
  std::vector<double> seen;
  const auto result = SMA::parameterize_patch(m, SMA::Patch_options(), CGAL::parameters::callback([&](double f) {
                                                seen.push_back(f);
                                                return true;
                                              }));
  BOOST_TEST(result.bijective);
  check_fractions(seen);
  BOOST_TEST(seen.size() >= 4); // one report per cut and the end
  BOOST_CHECK_THROW(SMA::parameterize_patch(m, SMA::Patch_options(), CGAL::parameters::callback([](double) { return false; })),
                    SMA::Operation_cancelled);
}

BOOST_AUTO_TEST_CASE(iterative_harmonic_field_equals_the_factorised_one)
{
  // The Dirichlet problem of harmonic_field(): a sphere with its two poles fixed at 0 and 1.
  Mesh m;
  SMA::make_sphere(m, 40);
  std::vector<std::array<std::size_t, 3>> triangles;
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    triangles.push_back({std::size_t(m.source(h)), std::size_t(m.target(h)),
                         std::size_t(m.target(m.next(h)))});
  }
  std::vector<std::array<double, 3>> points;
  std::size_t lowest = 0, highest = 0;
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    points.push_back({p.x(), p.y(), p.z()});
    if (p.z() < points[lowest][2])
      lowest = std::size_t(v);
    if (p.z() > points[highest][2])
      highest = std::size_t(v);
  }
  std::vector<bool> fixed(points.size(), false);
  std::vector<double> direct(points.size(), 0.);
  fixed[lowest] = fixed[highest] = true;
  direct[highest] = 1;
  std::vector<double> iterative = direct;
  BOOST_TEST_REQUIRE(SOL::solve_cotangent_dirichlet(triangles, points, fixed, direct, std::size_t(-1)));
  BOOST_TEST_REQUIRE(SOL::solve_cotangent_dirichlet(triangles, points, fixed, iterative, 0));
  double worst = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    worst = (std::max)(worst, std::abs(iterative[i] - direct[i]));
    // Maximum principle: the values stay between the constraints.
    BOOST_TEST(direct[i] >= -1e-12);
    BOOST_TEST(direct[i] <= 1 + 1e-12);
  }
  BOOST_TEST(worst < 1e-10);
}

BOOST_AUTO_TEST_SUITE_END()
