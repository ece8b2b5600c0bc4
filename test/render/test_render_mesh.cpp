#include <boost/test/unit_test.hpp>

#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/subdivision_method_3.h>

#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(render_mesh)

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Options = SMA::IO::Render_options<Mesh>;
using SMA::IO::Image;
using SMA::IO::Rgb;

namespace {

const double pi = 3.14159265358979323846;

/// The unit sphere: an icosahedron refined `levels` times by Loop subdivision, its vertices
/// pushed onto the sphere (level 4: 5120 faces, silhouette within 0.1 % of a circle).
template <class PolygonMesh = Mesh>
PolygonMesh unit_sphere(int levels = 4)
{
  PolygonMesh sphere;
  CGAL::make_icosahedron(sphere, Point(0, 0, 0), 1.0);
  CGAL::Subdivision_method_3::Loop_subdivision(sphere, CGAL::parameters::number_of_iterations(levels));
  auto vpm = get(CGAL::vertex_point, sphere);
  for (auto v : vertices(sphere)) {
    const auto p = get(vpm, v) - CGAL::ORIGIN;
    put(vpm, v, CGAL::ORIGIN + p / std::sqrt(p.squared_length()));
  }
  return sphere;
}

/// The cube [−1, 1]³ as 12 outward-oriented triangles.
Mesh cube()
{
  std::vector<Point> points;
  for (int i = 0; i < 8; ++i)
    points.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  std::vector<std::vector<std::size_t>> triangles;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      // The four corners with coordinate `axis` on `side`, in cyclic order.
      const int u = 1 << ((axis + 1) % 3), v = 1 << ((axis + 2) % 3), base = side << axis;
      const std::size_t quad[4] = {std::size_t(base), std::size_t(base + u), std::size_t(base + u + v),
                                   std::size_t(base + v)};
      for (const auto& t : {std::vector<std::size_t>{quad[0], quad[1], quad[2]},
                            std::vector<std::size_t>{quad[0], quad[2], quad[3]}}) {
        const auto n = CGAL::cross_product(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]);
        const bool outward = n * (points[t[0]] - CGAL::ORIGIN) > 0;
        triangles.push_back(outward ? t : std::vector<std::size_t>{t[0], t[2], t[1]});
      }
    }
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  return mesh;
}

Rgb rgb_at(const Image& image, int x, int y)
{
  const auto p = image.pixel(x, y);
  return {p[0], p[1], p[2]};
}

/// Covered area in pixels: the sum of alpha over the image (partial at the anti-aliased rim).
double covered_area(const Image& image)
{
  double area = 0;
  for (std::size_t i = 3; i < image.rgba.size(); i += 4)
    area += image.rgba[i] / 255.0;
  return area;
}

std::size_t count_pixels(const Image& image, Rgb color)
{
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      n += rgb_at(image, x, y) == color;
  return n;
}

/// A square 400 × 400 picture, transparent background, margin 0.1: a sphere of radius 1 seen
/// orthographically fills a disk of radius (1 − 2 · 0.1) · 400 / 2 = 160 pixels.
Options square_view()
{
  Options options;
  options.width = options.height = 400;
  options.camera.margin = 0.1;
  options.camera.azimuth_degrees = 0;
  options.camera.elevation_degrees = 0;
  options.transparent_background = true;
  return options;
}
constexpr double disk_radius = 160;

template <class F>
void check_bad_parameter(F&& change, const std::string& option_name)
{
  Options options;
  change(options);
  const Mesh sphere = unit_sphere(1);
  try {
    SMA::IO::render_mesh(sphere, options);
    BOOST_ERROR("no exception for " << option_name);
  } catch (const SMA::Invalid_input& e) {
    BOOST_TEST(SMA::to_string(e.kind()) == "bad_parameter");
    BOOST_TEST(std::string(e.what()).find(option_name) != std::string::npos, e.what());
  }
}

void check_mesh_error(const Mesh& mesh, SMA::Error_kind kind)
{
  try {
    SMA::IO::render_mesh(mesh);
    BOOST_ERROR("no exception");
  } catch (const SMA::Invalid_input& e) {
    BOOST_TEST(SMA::to_string(e.kind()) == SMA::to_string(kind));
    BOOST_TEST(std::string(e.what()).find("render_mesh: ") == 0u, e.what());
  }
}

/// Two triangles: the square [0, 1]² of the plane z = slope_x · x + slope_y · y; face (a, b, c)
/// below the diagonal x = y, face (a, c, d) above it.
Mesh unit_square(double slope_x = 0, double slope_y = 0)
{
  Mesh square;
  std::vector<Mesh::Vertex_index> v;
  for (auto xy : {std::array<double, 2>{{0, 0}}, {{1, 0}}, {{1, 1}}, {{0, 1}}})
    v.push_back(square.add_vertex(Point(xy[0], xy[1], slope_x * xy[0] + slope_y * xy[1])));
  square.add_face(v[0], v[1], v[2]);
  square.add_face(v[0], v[2], v[3]);
  return square;
}

/// Per-corner UVs: each corner gets the (x, y) of its vertex, plus `offset_above_diagonal` in
/// the face above the diagonal, so that the two faces disagree along their shared edge (a seam).
template <class UV>
auto corner_uvs_from_positions(Mesh& mesh, double offset_above_diagonal = 0)
{
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, UV>("h:uv").first;
  for (auto f : faces(mesh)) {
    double x_minus_y = 0;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
      x_minus_y += mesh.point(target(h, mesh)).x() - mesh.point(target(h, mesh)).y();
    const double offset = x_minus_y < 0 ? offset_above_diagonal : 0;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh)) {
      const Point& p = mesh.point(target(h, mesh));
      uv[h] = UV{p.x() + offset, p.y()};
    }
  }
  return uv;
}

/// The checkerboard's definition, written out: dark where ⌊u·n⌋ + ⌊v·n⌋ is even.
Rgb expected_checker(double u, double v, double n, Rgb dark, Rgb light)
{
  return (long(std::floor(u * n)) + long(std::floor(v * n))) % 2 == 0 ? dark : light;
}

/// Front view of the unit square with unshaded colours (ambient 1): with margin 0.1 the square
/// fills [40, 360]² of the 400 × 400 picture, so the point (x, y) is at pixel (40 + 320 x, 360 − 320 y).
Options square_front_view()
{
  Options options = square_view();
  options.ambient = 1;
  return options;
}

Rgb rgb_at_point(const Image& image, double x, double y)
{
  return rgb_at(image, int(40 + 320 * x), int(360 - 320 * y));
}

/// Where the documented camera at azimuth 0, elevation 0, up +y (the viewer on +z, +x to the
/// right) shows a point in perspective: from the centre c of the scene's bounding box, the eye is
/// at distance R / sin(fov / 2) toward +z (R half the box diagonal: the bounding sphere is seen
/// under the field of view); the projected scene is scaled and centred to fill the picture minus
/// the margin. Written from the documentation of `Camera`, not from the renderer.
class Documented_perspective
{
public:
  Documented_perspective(const std::vector<Point>& scene, const Options& options)
    : width_(options.width), height_(options.height)
  {
    CGAL::Bbox_3 box;
    for (const Point& p : scene)
      box += p.bbox();
    const double radius = 0.5 * std::sqrt(CGAL::square(box.xmax() - box.xmin()) +
                                          CGAL::square(box.ymax() - box.ymin()) +
                                          CGAL::square(box.zmax() - box.zmin()));
    eye_ = Point(0.5 * (box.xmin() + box.xmax()), 0.5 * (box.ymin() + box.ymax()),
                 0.5 * (box.zmin() + box.zmax()) +
                     radius / std::sin(0.5 * options.camera.field_of_view_degrees * pi / 180));
    double u_min = 1e300, u_max = -1e300, v_min = 1e300, v_max = -1e300;
    for (const Point& p : scene) {
      const auto q = on_image_plane(p);
      u_min = (std::min)(u_min, q[0]);
      u_max = (std::max)(u_max, q[0]);
      v_min = (std::min)(v_min, q[1]);
      v_max = (std::max)(v_max, q[1]);
    }
    const double usable = 1 - 2 * options.camera.margin;
    scale_ = (std::min)(usable * width_ / (u_max - u_min), usable * height_ / (v_max - v_min));
    u_center_ = 0.5 * (u_min + u_max);
    v_center_ = 0.5 * (v_min + v_max);
  }

  /// The pixel (column, row) that shows `p`.
  std::array<int, 2> pixel(const Point& p) const
  {
    const auto q = on_image_plane(p);
    return {{int(std::floor(0.5 * width_ + scale_ * (q[0] - u_center_))),
             int(std::floor(0.5 * height_ - scale_ * (q[1] - v_center_)))}};
  }

private:
  std::array<double, 2> on_image_plane(const Point& p) const
  {
    const double distance = eye_.z() - p.z();
    return {{(p.x() - eye_.x()) / distance, (p.y() - eye_.y()) / distance}};
  }

  double width_, height_;
  Point eye_;
  double scale_ = 1, u_center_ = 0, v_center_ = 0;
};

std::vector<Point> mesh_points(const Mesh& mesh)
{
  std::vector<Point> points;
  for (auto v : vertices(mesh))
    points.push_back(mesh.point(v));
  return points;
}

/// A texture showing the barycentric coordinates it is given as red, green and blue.
Options::Surface_texture barycentric_colors()
{
  return [](Mesh::Face_index, const std::array<double, 3>& b) {
    const auto channel = [](double t) { return std::uint8_t(std::lround(255 * t)); };
    return Rgb{channel(b[0]), channel(b[1]), channel(b[2])};
  };
}

/// The barycentric coordinates of (x, y) in the triangle (p0, p1, p2) of the plane z = 0.
std::array<double, 3> barycentrics_2(const std::array<Point, 3>& p, double x, double y)
{
  const auto area = [](double ax, double ay, double bx, double by, double cx, double cy) {
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  };
  const double total = area(p[0].x(), p[0].y(), p[1].x(), p[1].y(), p[2].x(), p[2].y());
  return {{area(x, y, p[1].x(), p[1].y(), p[2].x(), p[2].y()) / total,
           area(p[0].x(), p[0].y(), x, y, p[2].x(), p[2].y()) / total,
           area(p[0].x(), p[0].y(), p[1].x(), p[1].y(), x, y) / total}};
}

int channel_difference(Rgb a, Rgb b)
{
  return (std::max)({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

} // namespace

BOOST_AUTO_TEST_CASE(sphere_covers_a_disk_in_both_projections)
{
  const Mesh sphere = unit_sphere();
  for (auto projection : {SMA::IO::Projection::orthographic, SMA::IO::Projection::perspective}) {
    Options options = square_view();
    options.camera.projection = projection;
    options.camera.azimuth_degrees = 37; // a sphere looks the same from everywhere
    options.camera.elevation_degrees = -12;
    const Image image = SMA::IO::render_mesh(sphere, options);
    BOOST_TEST(image.width == 400);
    BOOST_TEST(image.height == 400);
    BOOST_TEST(covered_area(image) == pi * disk_radius * disk_radius, boost::test_tools::tolerance(0.01));
    // Centred: the first and last covered columns of the middle row are symmetric.
    int first = -1, last = -1;
    for (int x = 0; x < 400; ++x)
      if (image.pixel(x, 200)[3] > 127) {
        last = x;
        if (first < 0)
          first = x;
      }
    BOOST_TEST(std::abs((first + last + 1) - 400) <= 2);
    BOOST_TEST(std::abs((last + 1 - first) - 2 * disk_radius) <= 3);
  }
}

BOOST_AUTO_TEST_CASE(cube_seen_along_an_axis_covers_a_square)
{
  const Mesh box = cube();
  for (auto projection : {SMA::IO::Projection::orthographic, SMA::IO::Projection::perspective}) {
    Options options = square_view();
    options.width = 300;
    options.height = 200;
    options.camera.projection = projection;
    const Image image = SMA::IO::render_mesh(box, options);
    // The limiting side is the height: a square of side 0.8 · 200 = 160 centred at (150, 100),
    // fully covered inside, not at all outside.
    int wrong_pixels = 0;
    for (int y = 0; y < 200; ++y)
      for (int x = 0; x < 300; ++x) {
        const bool inside = x >= 70 && x < 230 && y >= 20 && y < 180;
        wrong_pixels += image.pixel(x, y)[3] != (inside ? 255 : 0);
      }
    BOOST_TEST(wrong_pixels == 0);
  }
}

BOOST_AUTO_TEST_CASE(faces_facing_the_light_are_brighter)
{
  const Mesh box = cube();
  Options options = square_view();
  options.shading = SMA::IO::Shading::flat;
  options.ambient = 0.3;
  options.surface_color = {200, 200, 200};
  const auto grey_at = [&](int x, int y) { return int(SMA::IO::render_mesh(box, options).pixel(x, y)[0]); };

  // Face-on, light from the viewer: full intensity; light at 60° from the normal: 0.3 + 0.7 / 2.
  options.light_direction = {{0, 0, 1}};
  BOOST_TEST(grey_at(200, 200) == 200);
  options.light_direction = {{0, std::sin(pi / 3), std::cos(pi / 3)}};
  BOOST_TEST(grey_at(200, 200) == 130);

  // Seen from azimuth 45°, the +x face is on the right, the +z face on the left. Light from the
  // right of the picture: the +x face gets 0.3 + 0.7 cos 45°, the +z face only the ambient part.
  options.camera.azimuth_degrees = 45;
  options.light_direction = {{1, 0, 0}};
  const Image image = SMA::IO::render_mesh(box, options);
  BOOST_TEST(int(image.pixel(260, 200)[0]) == int(std::lround(200 * (0.3 + 0.7 * std::sqrt(0.5)))));
  BOOST_TEST(int(image.pixel(140, 200)[0]) == 60);

  // Normals are turned toward the viewer: the cube with its faces reversed (as the inside of an
  // open surface is seen) looks the same.
  Mesh inside_out = box;
  CGAL::Polygon_mesh_processing::reverse_face_orientations(inside_out);
  BOOST_TEST((SMA::IO::render_mesh(inside_out, options).rgba == image.rgba));
}

BOOST_AUTO_TEST_CASE(smooth_shading_of_a_sphere_follows_its_normals)
{
  // With ambient 0, a white surface and the light at the viewer, a pixel shows 255 · n_z; on a
  // sphere n_z = sqrt(1 − ρ²) at relative distance ρ from the centre of the disk.
  const Mesh sphere = unit_sphere();
  Options options = square_view();
  options.ambient = 0;
  options.surface_color = {255, 255, 255};
  options.light_direction = {{0, 0, 1}};
  const Image image = SMA::IO::render_mesh(sphere, options);
  for (double rho : {0.0, 0.3, 0.5, 0.7, 0.85}) {
    const int x = int(200 + rho * disk_radius);
    const double expected = 255 * std::sqrt(1 - rho * rho);
    BOOST_TEST(std::abs(image.pixel(x, 200)[0] - expected) <= 4.0, "rho " << rho);
  }
}

BOOST_AUTO_TEST_CASE(polylines_show_on_the_surface_and_hide_behind_it)
{
  const Mesh sphere = unit_sphere();
  Options options = square_view();
  const Rgb red = {255, 0, 0}, green = {0, 255, 0};
  SMA::IO::Highlighted_polyline front, back;
  for (int k = 0; k < 64; ++k) {
    const double t = 2 * pi * k / 64;
    front.points.push_back({{0.6 * std::cos(t), 0.6 * std::sin(t), 0.8}});
    back.points.push_back({{0.6 * std::cos(t), 0.6 * std::sin(t), -0.8}});
  }
  front.closed = back.closed = true;
  front.color = red;
  back.color = green;
  options.polylines = {front, back};
  const Image image = SMA::IO::render_mesh(sphere, options);
  // The front circle: circumference 2π · 0.6 · 160 ≈ 603 pixels, 3 pixels wide, of which the
  // middle pixel at least is pure red.
  BOOST_TEST(count_pixels(image, red) > 600u);
  BOOST_TEST(count_pixels(image, green) == 0u);
  // A point of the circle, at (200 + 0.6 · 160, 200), is red.
  BOOST_TEST((rgb_at(image, 296, 200) == red));

  // Drawn over everything, the back circle shows too.
  options.polyline_depth_tolerance = std::numeric_limits<double>::infinity();
  BOOST_TEST(count_pixels(SMA::IO::render_mesh(sphere, options), green) > 0u);
}

BOOST_AUTO_TEST_CASE(face_and_vertex_colors)
{
  const Mesh sphere = unit_sphere();
  Options options = square_view();
  options.ambient = 1; // colours unshaded, so that they can be compared exactly
  const Rgb red = {255, 0, 0}, blue = {0, 0, 255};
  options.face_color = [&](Mesh::Face_index f) {
    return sphere.point(sphere.source(sphere.halfedge(f))).x() < 0 ? red : blue;
  };
  Image image = SMA::IO::render_mesh(sphere, options);
  BOOST_TEST((rgb_at(image, 100, 200) == red));
  BOOST_TEST((rgb_at(image, 300, 200) == blue));

  options.face_color = nullptr;
  options.vertex_color = [&](Mesh::Vertex_index v) { return SMA::IO::scalar_color(sphere.point(v).y(), -1, 1); };
  image = SMA::IO::render_mesh(sphere, options);
  for (double y : {-0.8, 0.0, 0.5}) {
    // Pixel row of height y on the front of the sphere; the colour interpolated there is the
    // map at (y + 1) / 2, up to the interpolation between vertices.
    const Rgb expected = SMA::IO::viridis((y + 1) / 2);
    const Rgb found = rgb_at(image, 200, int(200 - y * disk_radius));
    BOOST_TEST(std::abs(found.r - expected.r) + std::abs(found.g - expected.g) + std::abs(found.b - expected.b) <= 6,
               "y " << y);
  }
}

BOOST_AUTO_TEST_CASE(wireframe_draws_the_visible_edges)
{
  Mesh icosahedron;
  CGAL::make_icosahedron(icosahedron, Point(0, 0, 0), 1.0);
  Options options = square_view();
  options.ambient = 1;
  options.surface_color = {255, 255, 255};
  options.wireframe_color = {0, 0, 0};
  options.supersampling = 1;
  BOOST_TEST(count_pixels(SMA::IO::render_mesh(icosahedron, options), {0, 0, 0}) == 0u);
  options.wireframe = true;
  options.wireframe_width = 2;
  const Image image = SMA::IO::render_mesh(icosahedron, options);
  // Every visible edge is a line 2 pixels wide (1 on the silhouette); a front view of an
  // icosahedron shows 30 edge projections of total length a few thousand pixels.
  const std::size_t wire = count_pixels(image, {0, 0, 0});
  BOOST_TEST(wire > 2000u);
  BOOST_TEST(wire < 20000u);
}

BOOST_AUTO_TEST_CASE(vertex_point_map_is_read)
{
  // Stretching x by 2 in the point map makes the disk an ellipse of semi-axes 160 and 80.
  Mesh sphere = unit_sphere();
  auto stretched = sphere.add_property_map<Mesh::Vertex_index, Point>("v:stretched").first;
  for (auto v : vertices(sphere))
    stretched[v] = Point(2 * sphere.point(v).x(), sphere.point(v).y(), sphere.point(v).z());
  const Image image =
      SMA::IO::render_mesh(sphere, square_view(), CGAL::parameters::vertex_point_map(stretched));
  BOOST_TEST(covered_area(image) == pi * disk_radius * disk_radius / 2, boost::test_tools::tolerance(0.01));
}

BOOST_AUTO_TEST_CASE(any_face_list_graph)
{
  // The same sphere as a Polyhedron_3 (no internal indices) gives the same picture, up to the
  // order in which equally deep samples are drawn on shared edges.
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  SMA::IO::Render_options<Polyhedron> polyhedron_options;
  polyhedron_options.width = polyhedron_options.height = 200;
  Options mesh_options;
  mesh_options.width = mesh_options.height = 200;
  const Image a = SMA::IO::render_mesh(unit_sphere<Polyhedron>(3), polyhedron_options);
  const Image b = SMA::IO::render_mesh(unit_sphere<Mesh>(3), mesh_options);
  std::size_t different = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    different += std::abs(int(a.rgba[i]) - int(b.rgba[i])) > 2;
  BOOST_TEST(different < a.rgba.size() / 1000);
}

BOOST_AUTO_TEST_CASE(opaque_background_by_default)
{
  const Image image = SMA::IO::render_mesh(unit_sphere(2));
  BOOST_TEST(image.width == 640);
  BOOST_TEST(image.height == 480);
  std::size_t transparent_pixels = 0;
  for (std::size_t i = 3; i < image.rgba.size(); i += 4)
    transparent_pixels += image.rgba[i] != 255;
  BOOST_TEST(transparent_pixels == 0u);
  BOOST_TEST((rgb_at(image, 0, 0) == Rgb{255, 255, 255}));
  BOOST_TEST((rgb_at(image, 320, 240) != Rgb{255, 255, 255}));
}

BOOST_AUTO_TEST_CASE(boundary_polylines_follow_the_border)
{
  Mesh triangle;
  auto a = triangle.add_vertex(Point(0, 0, 0)), b = triangle.add_vertex(Point(1, 0, 0)),
       c = triangle.add_vertex(Point(0, 1, 0));
  triangle.add_face(a, b, c);
  const auto polylines = SMA::IO::boundary_polylines(triangle, 5.0);
  BOOST_TEST_REQUIRE(polylines.size() == 1u);
  BOOST_TEST(polylines[0].closed);
  BOOST_TEST(polylines[0].points.size() == 3u);
  BOOST_TEST(polylines[0].width == 5.0);
  BOOST_TEST((polylines[0].color == SMA::IO::categorical_color(0)));

  // Two consecutive border halfedges: an open path through three points.
  const auto cycle = SMA::topology_summary(triangle).boundaries.front().halfedges;
  const std::vector<Mesh::Halfedge_index> path(cycle.begin(), cycle.begin() + 2);
  const auto open = SMA::IO::polyline_along_halfedges(triangle, path, Rgb{1, 2, 3});
  BOOST_TEST(!open.closed);
  BOOST_TEST(open.points.size() == 3u);
  const auto q = triangle.point(triangle.target(path[1]));
  BOOST_TEST((open.points[2] == std::array<double, 3>{{q.x(), q.y(), q.z()}}));
}

BOOST_AUTO_TEST_CASE(color_maps)
{
  BOOST_TEST((SMA::IO::viridis(0) == Rgb{68, 1, 84}));
  BOOST_TEST((SMA::IO::viridis(0.5) == Rgb{33, 145, 140}));
  BOOST_TEST((SMA::IO::viridis(1) == Rgb{253, 231, 37}));
  BOOST_TEST((SMA::IO::viridis(-3) == SMA::IO::viridis(0)));
  BOOST_TEST((SMA::IO::viridis(7) == SMA::IO::viridis(1)));
  BOOST_TEST((SMA::IO::viridis(std::nan("")) == Rgb{128, 128, 128}));
  BOOST_TEST((SMA::IO::scalar_color(5, 0, 10) == SMA::IO::viridis(0.5)));
  BOOST_TEST((SMA::IO::scalar_color(5, 3, 3) == SMA::IO::viridis(0.5)));
  // Viridis is designed so that lightness increases along the map.
  double previous = -1;
  for (int k = 0; k <= 100; ++k) {
    const Rgb c = SMA::IO::viridis(k / 100.0);
    const double luminance = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    BOOST_TEST(luminance > previous);
    previous = luminance;
  }
  // The HSV conversion behind the labels beyond the palette, at the corners of the hue circle.
  namespace render = SMA::internal::render;
  BOOST_TEST((render::hsv_to_rgb(0, 1, 1) == Rgb{255, 0, 0}));
  BOOST_TEST((render::hsv_to_rgb(60, 1, 1) == Rgb{255, 255, 0}));
  BOOST_TEST((render::hsv_to_rgb(120, 1, 1) == Rgb{0, 255, 0}));
  BOOST_TEST((render::hsv_to_rgb(240, 1, 1) == Rgb{0, 0, 255}));
  BOOST_TEST((render::hsv_to_rgb(300, 1, 1) == Rgb{255, 0, 255}));
  BOOST_TEST((render::hsv_to_rgb(-60, 1, 1) == Rgb{255, 0, 255}));
  BOOST_TEST((render::hsv_to_rgb(77, 0, 0.5) == Rgb{128, 128, 128}));
  // Labels: all of the first 100 distinct, neighbours clearly so.
  std::set<std::array<int, 3>> seen;
  for (std::size_t label = 0; label < 100; ++label) {
    const Rgb c = SMA::IO::categorical_color(label), d = SMA::IO::categorical_color(label + 1);
    seen.insert({{c.r, c.g, c.b}});
    BOOST_TEST(std::abs(c.r - d.r) + std::abs(c.g - d.g) + std::abs(c.b - d.b) > 60, "label " << label);
  }
  BOOST_TEST(seen.size() == 100u);
}

BOOST_AUTO_TEST_CASE(bad_options_are_rejected)
{
  const double nan = std::nan("");
  check_bad_parameter([](Options& o) { o.width = 0; }, "width");
  check_bad_parameter([](Options& o) { o.height = -4; }, "height");
  check_bad_parameter([](Options& o) { o.width = 9000; }, "width");
  check_bad_parameter([](Options& o) { o.supersampling = 0; }, "supersampling");
  check_bad_parameter([](Options& o) { o.supersampling = 5; }, "supersampling");
  check_bad_parameter([](Options& o) { o.width = o.height = 8192; }, "supersampling^2");
  check_bad_parameter([=](Options& o) { o.camera.azimuth_degrees = nan; }, "camera.azimuth_degrees");
  check_bad_parameter([=](Options& o) { o.camera.elevation_degrees = nan; }, "camera.elevation_degrees");
  check_bad_parameter([](Options& o) { o.camera.elevation_degrees = 91; }, "camera.elevation_degrees");
  check_bad_parameter([](Options& o) { o.camera.field_of_view_degrees = 0; }, "camera.field_of_view_degrees");
  check_bad_parameter([](Options& o) { o.camera.field_of_view_degrees = 180; }, "camera.field_of_view_degrees");
  check_bad_parameter([](Options& o) { o.camera.margin = 0.5; }, "camera.margin");
  check_bad_parameter([](Options& o) { o.camera.up = {{0, 0, 0}}; }, "camera.up");
  check_bad_parameter([=](Options& o) { o.camera.up = {{0, nan, 1}}; }, "camera.up");
  check_bad_parameter([=](Options& o) { o.light_direction = {{nan, 0, 1}}; }, "light_direction");
  check_bad_parameter([](Options& o) { o.ambient = 1.5; }, "ambient");
  check_bad_parameter([](Options& o) { o.wireframe_width = -1; }, "wireframe_width");
  check_bad_parameter([=](Options& o) { o.polyline_depth_tolerance = nan; }, "polyline_depth_tolerance");
  check_bad_parameter([](Options& o) {
    o.face_color = [](Mesh::Face_index) { return Rgb(); };
    o.vertex_color = [](Mesh::Vertex_index) { return Rgb(); };
  }, "face_color and vertex_color");
  check_bad_parameter([](Options& o) { o.polylines.resize(2); o.polylines[1].width = 0; }, "polylines[1].width");
  check_bad_parameter([=](Options& o) {
    o.polylines.resize(1);
    o.polylines[0].points = {{{0, 0, 0}}, {{1, nan, 0}}};
  }, "polylines[0].points[1]");
}

BOOST_AUTO_TEST_CASE(bad_meshes_are_rejected)
{
  check_mesh_error(Mesh(), SMA::Error_kind::empty_mesh);

  Mesh quad;
  std::vector<Mesh::Vertex_index> v;
  for (auto p : {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0)})
    v.push_back(quad.add_vertex(p));
  quad.add_face(v[0], v[1], v[2], v[3]);
  check_mesh_error(quad, SMA::Error_kind::not_triangle_mesh);

  Mesh infinite = unit_sphere(0);
  infinite.point(*vertices(infinite).begin()) = Point(std::numeric_limits<double>::infinity(), 0, 0);
  check_mesh_error(infinite, SMA::Error_kind::non_finite_coordinates);
}

BOOST_AUTO_TEST_CASE(checkerboard_shows_the_uv_squares)
{
  // UVs = positions, 2 squares per unit: the four quadrants of the square alternate, dark at the
  // UV origin (lower left) and at the upper right.
  Mesh square = unit_square();
  const auto uv = corner_uvs_from_positions<std::array<double, 2>>(square);
  const Rgb dark = {20, 40, 60}, light = {200, 220, 240};
  Options options = square_front_view();
  options.surface_texture = SMA::IO::checkerboard_texture(square, uv, 2, dark, light);
  const Image image = SMA::IO::render_mesh(square, options);
  BOOST_TEST((rgb_at_point(image, 0.25, 0.25) == dark));
  BOOST_TEST((rgb_at_point(image, 0.75, 0.25) == light));
  BOOST_TEST((rgb_at_point(image, 0.25, 0.75) == light));
  BOOST_TEST((rgb_at_point(image, 0.75, 0.75) == dark));
  // A 10 × 10 grid of points, at least 16 pixels from the lines between squares.
  int wrong = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const double x = 0.05 + 0.1 * i, y = 0.05 + 0.1 * j;
      wrong += rgb_at_point(image, x, y) != expected_checker(x, y, 2, dark, light);
    }
  BOOST_TEST(wrong == 0);
  // Finer squares: 8 per unit, sampled at the centre of each square.
  options.surface_texture = SMA::IO::checkerboard_texture(square, uv, 8, dark, light);
  const Image fine = SMA::IO::render_mesh(square, options);
  wrong = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      wrong += rgb_at_point(fine, (i + 0.5) / 8, (j + 0.5) / 8) != ((i + j) % 2 == 0 ? dark : light);
  BOOST_TEST(wrong == 0);
}

BOOST_AUTO_TEST_CASE(checkerboard_follows_per_corner_uvs_across_a_seam)
{
  // The face above the diagonal has its UVs shifted by half a unit (one square at 2 squares per
  // unit): the shared corners have different UVs in the two faces, and each face shows its own
  // checkerboard, flipped from one side of the diagonal to the other.
  Mesh square = unit_square();
  const auto uv = corner_uvs_from_positions<Kernel::Point_2>(square, 0.5);
  const Rgb dark = {0, 0, 0}, light = {255, 255, 255};
  Options options = square_front_view();
  options.surface_texture = SMA::IO::checkerboard_texture(square, uv, 2, dark, light);
  const Image image = SMA::IO::render_mesh(square, options);
  // In the lower-left quadrant, the two sides of the diagonal differ.
  BOOST_TEST((rgb_at_point(image, 0.35, 0.1) == dark));
  BOOST_TEST((rgb_at_point(image, 0.1, 0.35) == light));
  // A 10 × 10 grid of points, at least 6 pixels from the diagonal and 10 from the square lines.
  int wrong = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const double x = 0.05 + 0.1 * i, y = 0.03 + 0.1 * j;
      const double u = x + (y > x ? 0.5 : 0);
      wrong += rgb_at_point(image, x, y) != expected_checker(u, y, 2, dark, light);
    }
  BOOST_TEST(wrong == 0);
}

BOOST_AUTO_TEST_CASE(non_finite_uvs_give_a_grey_face)
{
  Mesh square = unit_square();
  auto uv = corner_uvs_from_positions<std::array<double, 2>>(square);
  const Rgb dark = {0, 0, 100}, light = {0, 200, 0}, grey = {128, 128, 128};
  Options options = square_front_view();
  options.surface_texture = SMA::IO::checkerboard_texture(square, uv, 2, dark, light);
  const auto upper_face = *std::next(faces(square).begin());
  const auto corner = halfedge(upper_face, square);
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    uv[corner] = {{0.5, bad}};
    const Image image = SMA::IO::render_mesh(square, options);
    BOOST_TEST((rgb_at_point(image, 0.2, 0.6) == grey));
    BOOST_TEST((rgb_at_point(image, 0.4, 0.9) == grey));
    // The other face keeps its checkerboard.
    BOOST_TEST((rgb_at_point(image, 0.6, 0.2) == light));
    BOOST_TEST((rgb_at_point(image, 0.9, 0.8) == dark));
  }
  // Huge finite UVs overflow once scaled: grey where they do, squares elsewhere, never another
  // colour (and no undefined behaviour, which the sanitizer build checks). One sample per pixel,
  // so that no pixel averages squares.
  uv[corner] = {{1e308, -1e308}};
  options.supersampling = 1;
  options.surface_texture = SMA::IO::checkerboard_texture(square, uv, 1e10, dark, light);
  const Image image = SMA::IO::render_mesh(square, options);
  std::size_t other = 0;
  for (int y = 50; y < 350; ++y)
    for (int x = 50; x < 350; ++x) {
      const Rgb c = rgb_at(image, x, y);
      other += c != grey && c != dark && c != light;
    }
  BOOST_TEST(other == 0u);
  BOOST_TEST(count_pixels(image, grey) > 0u);
  BOOST_TEST(count_pixels(image, dark) + count_pixels(image, light) > 0u);
}

BOOST_AUTO_TEST_CASE(texture_barycentric_coordinates_follow_the_documented_corners)
{
  // b[k] is the weight of target(h_k), h0 = halfedge(f), h1 = next(h0), h2 = next(h1). A texture
  // painting b as (red, green, blue) shows the barycentric coordinates computed here directly.
  Mesh square = unit_square();
  Options options = square_front_view();
  options.surface_texture = barycentric_colors();
  const Image image = SMA::IO::render_mesh(square, options);
  int worst = 0;
  for (auto f : faces(square)) {
    const auto h0 = halfedge(f, square), h1 = next(h0, square), h2 = next(h1, square);
    const std::array<Point, 3> corner = {square.point(target(h0, square)), square.point(target(h1, square)),
                                         square.point(target(h2, square))};
    // Points near each corner and at the centroid; pixel centres, where the samples average to.
    for (const auto& w : {std::array<double, 3>{{0.8, 0.1, 0.1}}, {{0.1, 0.8, 0.1}}, {{0.1, 0.1, 0.8}},
                          {{1 / 3.0, 1 / 3.0, 1 / 3.0}}}) {
      const double x = w[0] * corner[0].x() + w[1] * corner[1].x() + w[2] * corner[2].x();
      const double y = w[0] * corner[0].y() + w[1] * corner[1].y() + w[2] * corner[2].y();
      const int px = int(40 + 320 * x), py = int(360 - 320 * y);
      const auto b = barycentrics_2(corner, (px + 0.5 - 40) / 320, (360 - (py + 0.5)) / 320);
      const Rgb expected = {std::uint8_t(std::lround(255 * b[0])), std::uint8_t(std::lround(255 * b[1])),
                            std::uint8_t(std::lround(255 * b[2]))};
      worst = (std::max)(worst, channel_difference(rgb_at(image, px, py), expected));
    }
  }
  BOOST_TEST(worst <= 1);
}

BOOST_AUTO_TEST_CASE(perspective_texturing_is_perspective_correct)
{
  // A square slanted away from the viewer (z = −0.6 x − 1.2 y) in a wide perspective: the far
  // side looks much shorter than the near one, and screen-space (affine) interpolation would be
  // visibly wrong.
  Mesh square = unit_square(-0.6, -1.2);
  Options options = square_front_view();
  options.camera.projection = SMA::IO::Projection::perspective;
  options.camera.field_of_view_degrees = 90;
  const Documented_perspective camera(mesh_points(square), options);

  // The centroid of each face in 3D is where its barycentric coordinates are (1/3, 1/3, 1/3).
  options.surface_texture = barycentric_colors();
  Image image = SMA::IO::render_mesh(square, options);
  for (auto f : faces(square)) {
    CGAL::Vector_3<Kernel> sum(0, 0, 0);
    for (auto h : CGAL::halfedges_around_face(halfedge(f, square), square))
      sum = sum + (square.point(target(h, square)) - CGAL::ORIGIN);
    const auto pixel = camera.pixel(CGAL::ORIGIN + sum / 3);
    BOOST_TEST(channel_difference(rgb_at(image, pixel[0], pixel[1]), Rgb{85, 85, 85}) <= 3);
  }

  // The checker lines stay straight: points of the square along lines of constant u (near both
  // sides of every column of squares) and of constant v show the colour of their square.
  Mesh::Property_map<Mesh::Halfedge_index, std::array<double, 2>> uv =
      corner_uvs_from_positions<std::array<double, 2>>(square);
  const Rgb dark = {0, 0, 0}, light = {255, 255, 255};
  options.surface_texture = SMA::IO::checkerboard_texture(square, uv, 4, dark, light);
  image = SMA::IO::render_mesh(square, options);
  int wrong = 0, checked = 0;
  for (int column = 0; column < 4; ++column)
    for (double u : {column / 4.0 + 0.02, column / 4.0 + 0.125, column / 4.0 + 0.23})
      for (int k = 0; k < 40; ++k) {
        const double v = 0.0125 + 0.025 * k;
        if (std::abs(v * 4 - std::lround(v * 4)) < 0.08)
          continue; // too close to a line of constant v
        const auto pixel = camera.pixel(Point(u, v, -0.6 * u - 1.2 * v));
        ++checked;
        wrong += rgb_at(image, pixel[0], pixel[1]) != expected_checker(u, v, 4, dark, light);
      }
  BOOST_TEST(checked > 300);
  BOOST_TEST(wrong == 0);
}

BOOST_AUTO_TEST_CASE(bad_texture_options_are_rejected)
{
  const auto texture = [](Mesh::Face_index, const std::array<double, 3>&) { return Rgb(); };
  check_bad_parameter([&](Options& o) {
    o.surface_texture = texture;
    o.face_color = [](Mesh::Face_index) { return Rgb(); };
  }, "face_color and surface_texture are both set");
  check_bad_parameter([&](Options& o) {
    o.surface_texture = texture;
    o.vertex_color = [](Mesh::Vertex_index) { return Rgb(); };
  }, "vertex_color and surface_texture are both set");
  check_bad_parameter([&](Options& o) {
    o.surface_texture = texture;
    o.face_color = [](Mesh::Face_index) { return Rgb(); };
    o.vertex_color = [](Mesh::Vertex_index) { return Rgb(); };
  }, "face_color, vertex_color and surface_texture are all set");

  Mesh square = unit_square();
  const auto uv = corner_uvs_from_positions<Kernel::Point_2>(square);
  for (double squares : {0.0, -2.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      SMA::IO::checkerboard_texture(square, uv, squares);
      BOOST_ERROR("no exception for squares_per_unit " << squares);
    } catch (const SMA::Invalid_input& e) {
      BOOST_TEST(SMA::to_string(e.kind()) == "bad_parameter");
      BOOST_TEST(std::string(e.what()).find("squares_per_unit") != std::string::npos, e.what());
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
