// Renders the pictures of the documentation (doc/images/*.png) from CGAL's data set:
//   eight.png             eight.off, a closed surface of genus 2, smooth shading
//   mech-holes-shark.png  mech-holes-shark.off, genus 0, its 4 boundary cycles highlighted
//   knot2.png             knot2.off, two linked tori, one colour per connected component
//   bunny-height.png      bunny00.off, a scalar field (height) through the viridis colour map
//   elephant-wireframe.png elephant.off, flat shading with the wireframe overlaid
//   mushroom-checkerboard.png mushroom.off, a disk, parameterized onto the unit circle
//                         (shape-preserving weights) and textured with a checkerboard
//   rendering_legend.png  mech-holes-shark.png with a legend of its boundary cycles
//   rendering_legend_scale.png bunny-height.png with the colour scale of the height
//
// Usage: example_render_doc_images MESH_DIR [OUTPUT_DIR]
// Regenerate the committed pictures with
//   build/examples/render/example_render_doc_images data/meshes doc/images
//
// Exits with status 1 if a mesh does not have the topology the picture is meant to show, or if
// a picture is blank; 2 if a mesh cannot be read.

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/convex_combination_parameterization.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Options = SMA::IO::Render_options<Mesh>;

/// One picture: which mesh, from where, and what to add to the default look.
struct Shot
{
  std::string mesh_file;
  std::string image_file;
  double azimuth, elevation;
  std::array<double, 3> up;
  /// Sets colours and overlays; returns false if the mesh is not what the picture should show.
  std::function<bool(const Mesh&, Options&)> decorate;
};

bool has_genus(const Mesh& mesh, long genus, std::size_t boundaries)
{
  const auto summary = SMA::topology_summary(mesh);
  if (summary.genus == genus && summary.boundaries.size() == boundaries)
    return true;
  std::cerr << "expected genus " << genus << " and " << boundaries << " boundaries, found genus "
            << summary.genus << " and " << summary.boundaries.size() << " boundaries\n";
  return false;
}

bool shade_only(const Mesh& mesh, Options&) { return has_genus(mesh, 2, 0); }

bool highlight_boundaries(const Mesh& mesh, Options& options)
{
  options.polylines = SMA::IO::boundary_polylines(mesh, 4.0);
  return has_genus(mesh, 0, 4);
}

bool color_components(const Mesh& mesh, Options& options)
{
  // The map lives as long as the options' colour function that reads it.
  auto component = std::make_shared<std::vector<std::size_t>>(num_faces(mesh));
  const std::size_t count = CGAL::Polygon_mesh_processing::connected_components(
      mesh, CGAL::make_property_map(*component));
  options.face_color = [component](Mesh::Face_index f) {
    return SMA::IO::categorical_color((*component)[std::size_t(f)]);
  };
  if (count != 2)
    std::cerr << "expected 2 components, found " << count << '\n';
  return count == 2 && has_genus(mesh, 2, 0);
}

/// The lowest and highest y of the vertices.
std::pair<double, double> height_range(const Mesh& mesh)
{
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (auto v : vertices(mesh)) {
    low = (std::min)(low, mesh.point(v).y());
    high = (std::max)(high, mesh.point(v).y());
  }
  return {low, high};
}

bool color_by_height(const Mesh& mesh, Options& options)
{
  const auto [low, high] = height_range(mesh);
  options.vertex_color = [&mesh, low = low, high = high](Mesh::Vertex_index v) {
    return SMA::IO::scalar_color(mesh.point(v).y(), low, high);
  };
  options.ambient = 0.45; // the colours carry the information; keep the shading gentle
  return has_genus(mesh, 0, 0);
}

bool height_with_color_scale(const Mesh& mesh, Options& options)
{
  const auto [low, high] = height_range(mesh);
  options.color_scale.color_map = SMA::IO::viridis; // the map of scalar_color()
  options.color_scale.min_value = low;
  options.color_scale.max_value = high;
  options.color_scale.title = "height (y)";
  return color_by_height(mesh, options);
}

bool boundaries_with_legend(const Mesh& mesh, Options& options)
{
  if (!highlight_boundaries(mesh, options))
    return false;
  //! [legend]
  const auto boundaries = SMA::topology_summary(mesh).boundaries;
  options.legend.title = "boundary cycles";
  options.legend.corner = SMA::IO::Corner::top_right;
  for (std::size_t i = 0; i < boundaries.size(); ++i) {
    const std::string edges = std::to_string(boundaries[i].halfedges.size());
    options.legend.entries.push_back({options.polylines[i].color, "cycle " + std::to_string(i) + ": " + edges + " edges"});
  }
  //! [legend]
  return true;
}

bool show_wireframe(const Mesh& mesh, Options& options)
{
  options.shading = SMA::IO::Shading::flat;
  options.wireframe = true;
  return has_genus(mesh, 3, 0);
}

bool show_checkerboard(const Mesh& mesh, Options& options)
{
  if (!has_genus(mesh, 0, 1))
    return false;
  // parameterize_disk writes one UV per vertex; the texture reads one per corner (halfedge), as
  // a Seam_mesh stores them. The maps live as long as the texture that reads them.
  auto vertex_uv = std::make_shared<std::vector<Kernel::Point_2>>(num_vertices(mesh));
  auto corner_uv = std::make_shared<std::vector<Kernel::Point_2>>(num_halfedges(mesh));
  const auto report = SMA::parameterize_disk(mesh, CGAL::make_property_map(*vertex_uv));
  for (auto h : halfedges(mesh))
    if (!is_border(h, mesh))
      (*corner_uv)[std::size_t(h)] = (*vertex_uv)[std::size_t(target(h, mesh))];
  const auto checkerboard = SMA::IO::checkerboard_texture(mesh, CGAL::make_property_map(*corner_uv), 20);
  options.surface_texture = [checkerboard, corner_uv](Mesh::Face_index f, const std::array<double, 3>& b) {
    return checkerboard(f, b);
  };
  options.polylines = SMA::IO::boundary_polylines(mesh, 3.0);
  if (!report.certification.bijective)
    std::cerr << "the parameterization of the mushroom is not bijective\n";
  return report.certification.bijective;
}

bool is_blank(const SMA::IO::Image& image, SMA::IO::Rgb background)
{
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto p = image.pixel(x, y);
      if (SMA::IO::Rgb{p[0], p[1], p[2]} != background)
        return false;
    }
  return true;
}

/// Renders one shot; false (with the reason on stderr) if it is not what it should be.
bool render_shot(const Shot& shot, const std::string& mesh_dir, const std::string& output_dir)
{
  Mesh mesh;
  SMA::IO::read_surface_mesh(mesh_dir + "/" + shot.mesh_file, mesh);
  Options options;
  options.camera.azimuth_degrees = shot.azimuth;
  options.camera.elevation_degrees = shot.elevation;
  options.camera.up = shot.up;
  if (!shot.decorate(mesh, options)) {
    std::cerr << shot.mesh_file << ": not the mesh the picture is meant to show\n";
    return false;
  }
  const SMA::IO::Image image = SMA::IO::render_mesh(mesh, options);
  const std::string path = output_dir + "/" + shot.image_file;
  SMA::IO::write_png(path, image);
  std::cout << "wrote " << path << '\n';
  if (is_blank(image, options.background)) {
    std::cerr << path << " is blank\n";
    return false;
  }
  return true;
}

int main(int argc, char** argv)
{
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " MESH_DIR [OUTPUT_DIR]\n";
    return 2;
  }
  const std::string mesh_dir = argv[1];
  const std::string output_dir = argc > 2 ? argv[2] : ".";
  const std::array<double, 3> y_up = {{0, 1, 0}}, z_up = {{0, 0, 1}};
  const std::vector<Shot> shots = {
      {"eight.off", "eight.png", -70, 25, z_up, shade_only},
      {"mech-holes-shark.off", "mech-holes-shark.png", 230, 20, y_up, highlight_boundaries},
      {"knot2.off", "knot2.png", 10, 20, y_up, color_components},
      {"bunny00.off", "bunny-height.png", 20, 10, y_up, color_by_height},
      {"elephant.off", "elephant-wireframe.png", 30, 10, y_up, show_wireframe},
      {"mushroom.off", "mushroom-checkerboard.png", 210, 25, y_up, show_checkerboard},
      {"mech-holes-shark.off", "rendering_legend.png", 230, 20, y_up, boundaries_with_legend},
      {"bunny00.off", "rendering_legend_scale.png", 20, 10, y_up, height_with_color_scale},
  };
  bool all_good = true;
  try {
    for (const Shot& shot : shots)
      all_good = render_shot(shot, mesh_dir, output_dir) && all_good;
  } catch (const SMA::Invalid_input& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
  return all_good ? 0 : 1;
}
