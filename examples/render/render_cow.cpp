// Renders CGAL's cow to cow.png: read a mesh, render it with the default options, write a PNG.
//
// Usage: example_render_cow [input mesh] [output.png]
// (default input: CGAL::data_file_path("meshes/cow.off"); default output: cow.png)

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <string>

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

/// Pixels whose colour is not the background's: zero means the mesh was not drawn.
std::size_t covered_pixels(const SMA::IO::Image& image, SMA::IO::Rgb background)
{
  std::size_t covered = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto p = image.pixel(x, y);
      covered += SMA::IO::Rgb{p[0], p[1], p[2]} != background;
    }
  return covered;
}

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/cow.off");
  const std::string output = argc > 2 ? argv[2] : "cow.png";
  try {
    Mesh mesh;
    SMA::IO::read_surface_mesh(input, mesh);

    SMA::IO::Render_options<Mesh> options; // 640 x 480, smooth shading, 2 x 2 anti-aliasing
    options.camera.azimuth_degrees = 35;
    options.camera.elevation_degrees = 15;
    const SMA::IO::Image image = SMA::IO::render_mesh(mesh, options);
    SMA::IO::write_png(output, image);

    const std::size_t covered = covered_pixels(image, options.background);
    std::cout << "wrote " << output << ": " << image.width << " x " << image.height << ", the mesh covers "
              << covered << " pixels\n";
    if (covered == 0) {
      std::cerr << "the picture is blank\n";
      return 1;
    }
  } catch (const SMA::Invalid_input& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
  return 0;
}
