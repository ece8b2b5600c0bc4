// Reproduces the experiments of Chapter 1 of the thesis on CGAL's cow.off (2904 vertices, 5804
// triangles, the input of Figure 1.7):
//  - Figure 1.7: dual Laplacian smoothing (1.7) against Taubin's lambda|mu smoothing, lambda = 0.6,
//    mu = -0.5640, k = 10: sorted d_v and d_n between the two results, volume change, timing;
//  - Figure 1.5: the reconstruction of Section 1.3.2 with noise e = 5e-6 (a) on the two start
//    vertices, (b) on one dual vertex: sorted, un-normalised d_v and d_n against the exact mesh
//    (three reconstructions of one connectivity by one Linear_reconstruction_plan);
//  - the least-squares reconstruction (1.5) against the linear one: time and error;
//  - pictures of the cow with Gaussian noise along the normals (sigma = 0.3 x the mean edge
//    length, fixed seed), then smoothed by the dual Laplacian and by Taubin (thesis defaults).
// Writes duality_fig_1_7.svg, duality_fig_1_5.svg and duality_cow_{noisy,dual,taubin}.png in the
// output folder (default: the current one) and prints tables.
//
// Usage: example_duality_figures [cow.off] [output folder]

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/duality.h>
#include <CGAL/Surface_mesh_analysis/smoothing.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

struct Curve
{
  std::string label, colour;
  std::vector<double> values; // sorted increasingly
};

/// A plot of sorted error curves, log-scaled y axis, x from 0 to 1 (fraction of the elements).
void write_svg(const std::string& path, const std::string& title, const std::vector<Curve>& curves)
{
  const double W = 640, H = 400, L = 70, R = 20, T = 40, B = 50;
  double lo = HUGE_VAL, hi = 0;
  for (const auto& c : curves)
    for (double v : c.values)
      if (v > 0) {
        lo = (std::min)(lo, v);
        hi = (std::max)(hi, v);
      }
  if (!(hi > 0)) { lo = 1e-17; hi = 1; }
  const double l0 = std::floor(std::log10(lo)), l1 = std::ceil(std::log10(hi)) + (lo == hi);
  std::ofstream out(path);
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='" << W / 2 << "' y='20' text-anchor='middle' font-size='14'>" << title << "</text>\n";
  auto X = [&](double t) { return L + t * (W - L - R); };
  auto Y = [&](double v) {
    const double l = v > 0 ? std::log10(v) : l0;
    return T + (1 - (l - l0) / (l1 - l0)) * (H - T - B);
  };
  out << "<rect x='" << L << "' y='" << T << "' width='" << W - L - R << "' height='" << H - T - B
      << "' fill='none' stroke='black'/>\n";
  for (double l = l0; l <= l1; ++l)
    out << "<text x='" << L - 5 << "' y='" << Y(std::pow(10, l)) + 4 << "' text-anchor='end'>1e"
        << int(l) << "</text>\n<line x1='" << L << "' x2='" << W - R << "' y1='" << Y(std::pow(10, l))
        << "' y2='" << Y(std::pow(10, l)) << "' stroke='#ddd'/>\n";
  out << "<text x='" << W / 2 << "' y='" << H - 15 << "' text-anchor='middle'>elements, sorted by "
      "increasing error (fraction)</text>\n";
  int k = 0;
  for (const auto& c : curves) {
    out << "<polyline fill='none' stroke='" << c.colour << "' stroke-width='1.5' points='";
    const std::size_t n = c.values.size(), step = (std::max<std::size_t>)(1, n / 600);
    for (std::size_t i = 0; i < n; i += step)
      out << X(double(i) / double(n > 1 ? n - 1 : 1)) << "," << Y(c.values[i]) << " ";
    if (n)
      out << X(1) << "," << Y(c.values.back());
    out << "'/>\n<text x='" << L + 10 << "' y='" << T + 18 + 16 * k << "' fill='" << c.colour << "'>"
        << c.label << "</text>\n";
    ++k;
  }
  out << "</svg>\n";
}

std::vector<double> sorted(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v;
}

template <class F>
double milliseconds(F&& f, int repetitions = 5)
{
  double best = HUGE_VAL;
  for (int i = 0; i < repetitions; ++i) {
    const auto start = std::chrono::steady_clock::now();
    f();
    best = (std::min)(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/cow.off");
  const std::string folder = argc > 2 ? std::string(argv[2]) + "/" : std::string();
  Mesh cow;
  SMA::IO::read_surface_mesh(input, cow);
  std::printf("input %s: %zu vertices, %zu triangles\n\n", input.c_str(), std::size_t(cow.number_of_vertices()),
              std::size_t(cow.number_of_faces()));

  // ------------------------------------------------------------------ Figure 1.7
  SMA::Smoothing_options o; // lambda 0.6, mu -0.5640, k 10
  Mesh dual = cow, taubin = cow;
  // the time of each call alone (the copy of the input is not timed), dual and Taubin in turn so
  // that a change of the machine's load affects both, median of 11
  std::vector<double> dual_ms, taubin_ms;
  for (int i = 0; i < 11; ++i) {
    dual = cow;
    dual_ms.push_back(milliseconds([&] { SMA::dual_laplacian_smoothing(dual, o); }, 1));
    taubin = cow;
    taubin_ms.push_back(milliseconds([&] { SMA::taubin_smoothing(taubin, o); }, 1));
  }
  const double t_dual = sorted(dual_ms)[dual_ms.size() / 2];
  const double t_taubin = sorted(taubin_ms)[taubin_ms.size() / 2];
  const double v0 = CGAL::Polygon_mesh_processing::volume(cow);
  const double vd = CGAL::Polygon_mesh_processing::volume(dual);
  const double vt = CGAL::Polygon_mesh_processing::volume(taubin);
  const auto dt = SMA::mesh_deviation(dual, taubin);
  const auto d_in = SMA::mesh_deviation(cow, dual), t_in = SMA::mesh_deviation(cow, taubin);
  std::printf("Figure 1.7: lambda %.4f, mu %.4f, k %u\n", o.lambda, o.mu, o.iterations);
  std::printf("%-26s %12s %12s %12s %12s %10s\n", "", "max d_v", "mean d_v", "max d_n", "mean d_n", "time ms");
  std::printf("%-26s %12.4e %12.4e %12.4e %12.4e %10.3f\n", "dual vs input", d_in.max_vertex_distance,
              d_in.mean_vertex_distance, d_in.max_normal_distance, d_in.mean_normal_distance, t_dual);
  std::printf("%-26s %12.4e %12.4e %12.4e %12.4e %10.3f\n", "Taubin vs input", t_in.max_vertex_distance,
              t_in.mean_vertex_distance, t_in.max_normal_distance, t_in.mean_normal_distance, t_taubin);
  std::printf("%-26s %12.4e %12.4e %12.4e %12.4e\n", "dual vs Taubin (1.7 e,f)", dt.max_vertex_distance,
              dt.mean_vertex_distance, dt.max_normal_distance, dt.mean_normal_distance);
  std::printf("volume: input %.6g, dual %.6g (%+.3f%%), Taubin %.6g (%+.3f%%)\n\n", v0, vd,
              100 * (vd - v0) / v0, vt, 100 * (vt - v0) / v0);
  write_svg(folder + "duality_fig_1_7.svg", "Fig. 1.7 (e, f): dual smoothing vs Taubin, cow, k = 10",
            {{"d_v (vertices)", "#c00", sorted(dt.vertex_distances)},
             {"d_n (face normals)", "#00c", sorted(dt.normal_distances)}});

  // ------------------------------------------------------------------ Figure 1.5
  // Three reconstructions of the same connectivity: one plan (entry checks, start edge, order of
  // the steps, computed once) and three calls, each writing the points of `reconstructed`.
  const auto b = SMA::face_barycenters(cow);
  Mesh reconstructed = cow;
  const SMA::Linear_reconstruction_plan<Mesh> plan(reconstructed);
  const auto report = plan(CGAL::make_property_map(b));
  const Mesh exact = reconstructed;
  SMA::Reconstruction_options noise;
  noise.start_noise = 5e-6;
  plan(CGAL::make_property_map(b), noise);
  const Mesh noisy_start = reconstructed;
  auto b_noisy = b;
  // a dual vertex the reconstruction uses: a face around the start vertex v (about half of the
  // faces are only checked, and noise on them changes nothing)
  const Mesh::Face_index noisy_face = cow.face(cow.halfedge(Mesh::Vertex_index(report.starts[0].v)));
  b_noisy[std::size_t(noisy_face)] = b_noisy[std::size_t(noisy_face)] + Kernel::Vector_3(5e-6, 5e-6, 5e-6);
  SMA::Reconstruction_options no_check;
  no_check.validate = false;
  plan(CGAL::make_property_map(b_noisy), no_check);
  const Mesh noisy_dual = reconstructed;
  const auto da = SMA::mesh_deviation(exact, noisy_start), db = SMA::mesh_deviation(exact, noisy_dual);
  std::printf("Figure 1.5: reconstruction with noise e = 5e-6 (bbox of the cow ~1.2)\n");
  std::printf("%-30s %12s %12s %12s %12s\n", "", "max d_v", "mean d_v", "max d_n", "mean d_n");
  std::printf("%-30s %12.4e %12.4e %12.4e %12.4e\n", "(a) noise on x_v, x_w", da.max_vertex_distance,
              da.mean_vertex_distance, da.max_normal_distance, da.mean_normal_distance);
  std::printf("%-30s %12.4e %12.4e %12.4e %12.4e\n\n", "(b) noise on one dual vertex", db.max_vertex_distance,
              db.mean_vertex_distance, db.max_normal_distance, db.mean_normal_distance);
  write_svg(folder + "duality_fig_1_5.svg", "Fig. 1.5: reconstruction of the cow with noise e = 5e-6",
            {{"(a) d_v, noisy start vertices", "#c00", sorted(da.vertex_distances)},
             {"(a) d_n", "#f80", sorted(da.normal_distances)},
             {"(b) d_v, one noisy dual vertex", "#00c", sorted(db.vertex_distances)},
             {"(b) d_n", "#0a0", sorted(db.normal_distances)}});

  // ------------------------------------------------------------------ (1.5) against (1.3)-(1.4)
  Mesh linear = cow, squares = cow;
  const double t_linear = milliseconds([&] {
    SMA::reconstruct_geometry_from_barycenters(linear, CGAL::make_property_map(b));
  });
  const double t_squares = milliseconds([&] {
    SMA::least_squares_reconstruction(squares, CGAL::make_property_map(b));
  }, 2);
  const double t_planned = milliseconds([&] { plan(CGAL::make_property_map(b)); });
  const auto el = SMA::mesh_deviation(cow, linear), es = SMA::mesh_deviation(cow, squares);
  const auto ep = SMA::mesh_deviation(cow, reconstructed);
  std::printf("reconstruction     time ms   max vertex error\n");
  std::printf("linear (1.3)-(1.4) %8.3f   %.3e\n", t_linear, el.max_vertex_distance);
  std::printf("  same, planned    %8.3f   %.3e   (the plan's call, made once above)\n", t_planned,
              ep.max_vertex_distance);
  std::printf("least squares (1.5)%8.3f   %.3e   (%.0fx slower)\n", t_squares, es.max_vertex_distance,
              t_squares / t_linear);
  // ------------------------------------------------------------------ pictures: noisy cow, smoothed
  double h = 0;
  for (auto e : cow.edges())
    h += std::sqrt(CGAL::squared_distance(cow.point(cow.source(cow.halfedge(e))),
                                          cow.point(cow.target(cow.halfedge(e)))));
  h /= double(cow.number_of_edges());
  Mesh noisy = cow;
  std::mt19937 random(2026);
  std::normal_distribution<double> gauss(0, 0.3 * h);
  for (auto v : cow.vertices())
    noisy.point(v) = cow.point(v) + CGAL::Polygon_mesh_processing::compute_vertex_normal(v, cow) * gauss(random);
  Mesh noisy_dual_smoothed = noisy, noisy_taubin_smoothed = noisy;
  SMA::dual_laplacian_smoothing(noisy_dual_smoothed, o);
  SMA::taubin_smoothing(noisy_taubin_smoothed, o);
  SMA::IO::Render_options<Mesh> view;
  view.width = 480;
  view.height = 360;
  view.camera.azimuth_degrees = 35;
  view.camera.elevation_degrees = 15;
  SMA::IO::write_png(folder + "duality_cow_noisy.png", SMA::IO::render_mesh(noisy, view));
  SMA::IO::write_png(folder + "duality_cow_dual.png", SMA::IO::render_mesh(noisy_dual_smoothed, view));
  SMA::IO::write_png(folder + "duality_cow_taubin.png", SMA::IO::render_mesh(noisy_taubin_smoothed, view));
  // mean distance of the vertices to the clean surface (smoothing also slides vertices along it,
  // so vertex-to-vertex distances would not say whether the surface got closer)
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
  Tree tree(faces(cow).first, faces(cow).second, cow);
  tree.accelerate_distance_queries();
  auto mean_distance = [&](const Mesh& m) {
    double sum = 0;
    for (auto v : m.vertices())
      sum += std::sqrt(tree.squared_distance(m.point(v)));
    return sum / double(m.number_of_vertices());
  };
  const double noise_before = mean_distance(noisy);
  const double noise_dual = mean_distance(noisy_dual_smoothed);
  const double noise_taubin = mean_distance(noisy_taubin_smoothed);
  std::printf("noisy cow (sigma %.3g): mean distance to the clean cow %.4g, after dual %.4g, "
              "after Taubin %.4g\n", 0.3 * h, noise_before, noise_dual, noise_taubin);

  // the example checks what the doc page claims
  const bool ok = el.max_vertex_distance < 1e-9 && es.max_vertex_distance < 1e-6 &&
                  std::abs(vd - v0) < 0.1 * v0 && std::abs(vt - v0) < 0.1 * v0 &&
                  da.max_vertex_distance >= 5e-6 * std::sqrt(3.0) * 0.999 &&
                  noise_dual < noise_before && noise_taubin < noise_before;
  return ok ? 0 : 1;
}
