// Plumber on a real mesh (thesis, Section 2.8): tubes ending in caps, and bodies, at radii given
// as fractions of the bounding-box diagonal; prints each tube (scale, faces, skeleton length and
// mean radius) and writes a picture: tubes in a colour per tube, caps dark, bodies light grey,
// skeletons as black polylines.
//
// Usage: example_plumber_segments [input mesh] [output PNG] [fractions, comma-separated]
//        [azimuth] [elevation] [up axis: x, y or z]
// (defaults: CGAL::data_file_path("meshes/elephant.off"), "plumber.png", "0.03,0.05,0.07,0.09",
// 30, 20, y). The pictures doc/images/plumber_*.png are made by this program.

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>
#include <CGAL/Surface_mesh_analysis/plumber.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

std::vector<double> parse_list(const std::string& text)
{
  std::vector<double> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    out.push_back(std::stod(item));
  return out;
}

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/elephant.off");
  const std::string output = argc > 2 ? argv[2] : "plumber.png";
  const std::string fractions = argc > 3 ? argv[3] : "0.03,0.05,0.07,0.09";
  const double azimuth = argc > 4 ? std::stod(argv[4]) : 30;
  const double elevation = argc > 5 ? std::stod(argv[5]) : 20;
  const char up = argc > 6 ? argv[6][0] : 'y';
  try {
    Mesh mesh;
    SMA::IO::read_surface_mesh(input, mesh);
    const std::vector<double> radii = SMA::diagonal_fraction_radii(mesh, parse_list(fractions));
    const auto result = SMA::plumber_segmentation<CGAL::Parallel_if_available_tag>(mesh, radii);

    std::size_t tubes = 0, caps = 0, bodies = 0;
    SMA::IO::Render_options<Mesh> options;
    for (std::size_t i = 0; i < result.segments.size(); ++i) {
      const auto& s = result.segments[i];
      if (s.kind == SMA::Plumber_segment_kind::body) {
        ++bodies;
        continue;
      }
      if (s.kind == SMA::Plumber_segment_kind::cap) {
        ++caps;
        continue;
      }
      ++tubes;
      double length = 0, radius = 0;
      SMA::IO::Highlighted_polyline line;
      for (std::size_t k = 0; k < s.skeleton.size(); ++k) {
        const auto& p = s.skeleton[k];
        line.points.push_back({p.x(), p.y(), p.z()});
        radius += s.skeleton_radius[k] / double(s.skeleton.size());
        if (k > 0)
          length += std::sqrt(CGAL::squared_distance(s.skeleton[k - 1], p));
      }
      line.width = 3;
      line.color = {10, 10, 10};
      options.polylines.push_back(line);
      std::cout << "tube " << i << ": scale " << s.scale << " (R = " << s.radius << "), " << s.faces.size()
                << " faces, skeleton of " << s.skeleton.size() << " nodes, length " << length << ", mean radius "
                << radius << "\n";
    }
    std::cout << tubes << " tubes, " << caps << " caps, " << bodies << " bodies\n";

    options.width = 800;
    options.height = 600;
    options.shading = SMA::IO::Shading::flat;
    options.camera.azimuth_degrees = azimuth;
    options.camera.elevation_degrees = elevation;
    options.camera.up = up == 'z' ? std::array<double, 3>{0, 0, 1}
                        : up == 'x' ? std::array<double, 3>{1, 0, 0}
                                    : std::array<double, 3>{0, 1, 0};
    options.polyline_depth_tolerance = 0.05;
    options.face_color = [&](Mesh::Face_index f) {
      const std::size_t id = result.face_segment[std::size_t(f)];
      const auto& s = result.segments[id];
      if (s.kind == SMA::Plumber_segment_kind::body)
        return SMA::IO::Rgb{215, 215, 220};
      if (s.kind == SMA::Plumber_segment_kind::cap)
        return SMA::IO::Rgb{60, 60, 70};
      // Saturated colours, one per tube (the categorical palette has pale ones).
      static const SMA::IO::Rgb palette[] = {{228, 26, 28},  {55, 126, 184}, {77, 175, 74},  {152, 78, 163},
                                             {255, 127, 0},  {200, 180, 30}, {166, 86, 40},  {247, 129, 191},
                                             {0, 160, 160},  {100, 100, 230}};
      return palette[id % 10];
    };
    SMA::IO::write_png(output, SMA::IO::render_mesh(mesh, options));
    std::cout << "wrote " << output << "\n";
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
