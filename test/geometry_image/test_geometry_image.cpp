#include <boost/test/unit_test.hpp>

#include "png_decoder.h"
#include "test_data.h"

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/geometry_image.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/bounding_box.h>

#include <algorithm>
#include <cmath>

BOOST_AUTO_TEST_SUITE(geometry_image)

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;

namespace {

double diagonal(const Mesh& m)
{
  const auto box = CGAL::bounding_box(m.points().begin(), m.points().end());
  return std::sqrt(CGAL::squared_distance(box.min(), box.max()));
}

/// The largest distance from a sample of the image to the surface `m` (an AABB tree, not the
/// parameterization).
double farthest_sample_from(const Mesh& m, const SMA::Geometry_image<K>& gim)
{
  Tree tree(faces(m).first, faces(m).second, m);
  double farthest = 0;
  for (const auto& p : gim.positions)
    farthest = std::max(farthest, std::sqrt(tree.squared_distance(K::Point_3(p[0], p[1], p[2]))));
  return farthest;
}

/// The largest distance from a vertex of `m` to the mesh rebuilt from the image.
double farthest_vertex_from_image(const Mesh& m, const SMA::Geometry_image<K>& gim)
{
  const Mesh rebuilt = SMA::geometry_image_mesh(gim);
  Tree tree(faces(rebuilt).first, faces(rebuilt).second, rebuilt);
  double farthest = 0;
  for (auto v : m.vertices())
    farthest = std::max(farthest, std::sqrt(tree.squared_distance(m.point(v))));
  return farthest;
}

SMA::Geometry_image<K> image_of(const Mesh& m, int size)
{
  SMA::Geometry_image_options options;
  options.size = size;
  return SMA::geometry_image(m, options);
}

void check_samples(const Mesh& m, const SMA::Geometry_image<K>& gim)
{
  const std::size_t n = std::size_t(gim.size);
  BOOST_REQUIRE_EQUAL(gim.positions.size(), n * n);
  BOOST_REQUIRE_EQUAL(gim.normals.size(), n * n);
  // every sample is a barycentric combination of a triangle of the surface: on it, to rounding
  BOOST_CHECK_LT(farthest_sample_from(m, gim), 1e-12 * diagonal(m));
  for (const auto& normal : gim.normals)
    BOOST_CHECK_CLOSE(std::hypot(normal[0], normal[1], normal[2]), 1.0, 1e-9);
  // only samples on the square's border may miss every UV triangle by rounding
  BOOST_CHECK_LE(gim.nearest_triangle_samples, 4 * (n - 1));
  BOOST_CHECK(gim.parameterization.bijective);
}

} // namespace

BOOST_AUTO_TEST_CASE(sphere_samples_lie_on_the_surface_and_converge_as_the_grid_grows)
{
  Mesh sphere;
  SMA::make_sphere(sphere, 8);
  double previous = std::numeric_limits<double>::infinity();
  for (int n : {9, 17, 33, 65}) {
    const auto gim = image_of(sphere, n);
    check_samples(sphere, gim);
    BOOST_CHECK(gim.domain == SMA::Geometry_image_domain::square);
    const double error = farthest_vertex_from_image(sphere, gim);
    BOOST_TEST_MESSAGE("sphere, n = " << n << ": farthest input vertex from the image " << error);
    BOOST_CHECK_LT(error, previous);
    previous = error;
  }
  BOOST_CHECK_LT(previous, 0.1); // n = 65 on the unit sphere
}

// The square fails on eight.off and the circle is used: the progress of the two attempts
// reads as one, never going back.
BOOST_AUTO_TEST_CASE(progress_never_goes_back_when_the_square_falls_back_to_the_circle)
{
  Mesh eight;
  SMA::IO::read_surface_mesh(sma_test::data_path("eight.off"), eight);
  std::vector<double> fractions;
  SMA::Geometry_image_options options;
  options.size = 16;
  const auto gim = SMA::geometry_image(eight, options, CGAL::parameters::callback([&](double f) {
    fractions.push_back(f);
    return true;
  }));
  BOOST_CHECK(gim.domain == SMA::Geometry_image_domain::disk);
  BOOST_REQUIRE(!fractions.empty());
  BOOST_CHECK(std::is_sorted(fractions.begin(), fractions.end()));
  BOOST_CHECK_EQUAL(fractions.back(), 1.0);
}

BOOST_AUTO_TEST_CASE(genus_two_mesh_gives_a_grid_disk_on_its_surface)
{
  Mesh eight;
  SMA::IO::read_surface_mesh(sma_test::data_path("eight.off"), eight);
  const auto gim = image_of(eight, 48);
  check_samples(eight, gim);
  // its loops cut leaves 17 interior edges between cut vertices: no square border fits
  BOOST_CHECK(gim.domain == SMA::Geometry_image_domain::disk);
  BOOST_CHECK_NE(gim.square_failure.find("interior edges join two border vertices"), std::string::npos);
  const Mesh rebuilt = SMA::geometry_image_mesh(gim);
  BOOST_CHECK_EQUAL(rebuilt.number_of_vertices(), 48u * 48u);
  BOOST_CHECK_EQUAL(rebuilt.number_of_faces(), 2u * 47u * 47u);
  const auto topology = SMA::topology_summary(rebuilt);
  BOOST_CHECK_EQUAL(topology.genus, 0u);
  BOOST_CHECK_EQUAL(topology.boundaries.size(), 1u);
  BOOST_CHECK_EQUAL(topology.boundaries.front().halfedges.size(), 4u * 47u);
  // the image's decoding box is the samples' bounding box: inside the input's
  const auto box = CGAL::bounding_box(eight.points().begin(), eight.points().end());
  for (int c = 0; c < 3; ++c) {
    BOOST_CHECK_GE(gim.offset[c], box.min()[c] - 1e-12);
    BOOST_CHECK_LE(gim.offset[c] + gim.scale[c], box.max()[c] + 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(sixteen_bit_png_decodes_to_the_samples_within_half_a_step)
{
  Mesh eight;
  SMA::IO::read_surface_mesh(sma_test::data_path("eight.off"), eight);
  const auto gim = image_of(eight, 20);
  for (bool normals : {false, true}) {
    const auto png = sma_test::decode_png(SMA::encode_geometry_image_png(gim, normals));
    BOOST_REQUIRE_EQUAL(png.width, 20u);
    BOOST_REQUIRE_EQUAL(png.height, 20u);
    BOOST_REQUIRE_EQUAL(png.bit_depth, 16);
    BOOST_REQUIRE_EQUAL(png.rgb16.size(), 3u * 400u);
    const auto& values = normals ? gim.normals : gim.positions;
    for (std::size_t i = 0; i < values.size(); ++i)
      for (std::size_t c = 0; c < 3; ++c) {
        const double t = png.rgb16[3 * i + c] / 65535.0;
        const double decoded = normals ? 2 * t - 1 : gim.offset[c] + gim.scale[c] * t;
        const double step = normals ? 2.0 / 65535 : gim.scale[c] / 65535;
        BOOST_CHECK_LE(std::abs(decoded - values[i][c]), 0.5 * step * (1 + 1e-9));
      }
  }
}

BOOST_AUTO_TEST_CASE(bad_sizes_and_several_components_are_refused)
{
  Mesh sphere;
  SMA::make_sphere(sphere, 4);
  for (int size : {1, 0, -3, 4097})
    BOOST_CHECK_EXCEPTION(image_of(sphere, size), SMA::Invalid_input,
                          [](const SMA::Invalid_input& e) { return e.kind() == SMA::Error_kind::bad_parameter; });
  Mesh two = sphere, moved = sphere;
  for (auto v : moved.vertices())
    moved.point(v) = moved.point(v) + K::Vector_3(5, 0, 0);
  CGAL::copy_face_graph(moved, two);
  BOOST_CHECK_EXCEPTION(image_of(two, 8), SMA::Invalid_input, [](const SMA::Invalid_input& e) {
    return e.kind() == SMA::Error_kind::wrong_topology &&
           std::string(e.what()).find("2 connected components") != std::string::npos;
  });
}

BOOST_AUTO_TEST_SUITE_END()
