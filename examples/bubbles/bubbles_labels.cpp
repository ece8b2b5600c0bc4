// Blowing bubbles on a real mesh (thesis Chapter 2): the labels of Table 2.1 of every vertex at
// n automatic radii, a count per label and scale, one picture per scale with a legend of the
// labels present, and a query.
//
// Usage: example_bubbles_labels [input mesh] [number of radii] [output prefix]
// (defaults: CGAL::data_file_path("meshes/elephant.off"), 5, "bubbles_"); writes
// <prefix><scale>.png. The pictures doc/images/bubbles_elephant_*.png are made by this program.

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/blowing_bubbles.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

SMA::IO::Rgb rgb(SMA::Bubble_label label)
{
  const auto c = SMA::label_color(label);
  return {c[0], c[1], c[2]};
}

/// The legend of the picture at scale `i`: one line per label present, "letter name (count)".
SMA::IO::Legend labels_legend(const SMA::Bubble_classification& c, std::size_t i, double radius)
{
  std::map<SMA::Bubble_label, std::size_t> count; // in the order of Table 2.1
  for (std::size_t v = 0; v < c.vertex_count; ++v)
    ++count[c.at(v, i).label];
  SMA::IO::Legend legend;
  std::ostringstream title;
  title << "R = " << std::setprecision(3) << radius;
  legend.title = title.str();
  for (const auto& [label, k] : count)
    legend.entries.push_back(
        {rgb(label), std::string(1, SMA::label_letter(label)) + " " + SMA::label_name(label) + " (" + std::to_string(k) + ")"});
  return legend;
}

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/elephant.off");
  const int n = argc > 2 ? std::stoi(argv[2]) : 5;
  const std::string prefix = argc > 3 ? argv[3] : "bubbles_";
  try {
    Mesh mesh;
    SMA::IO::read_surface_mesh(input, mesh);

    // R_min = shortest edge, R_max = half the bounding-box diagonal, n samples (Section 2.3.1).
    const std::vector<double> radii = SMA::automatic_radii(mesh, n);
    const SMA::Bubble_classification c =
        SMA::classify_vertices<CGAL::Parallel_if_available_tag>(mesh, radii);

    for (std::size_t i = 0; i < radii.size(); ++i) {
      std::map<char, std::size_t> count;
      for (std::size_t v = 0; v < c.vertex_count; ++v)
        ++count[SMA::label_letter(c.at(v, i).label)];
      std::cout << "R = " << radii[i] << ":";
      for (const auto& [letter, k] : count)
        std::cout << " " << letter << " " << k;
      std::cout << "\n";

      SMA::IO::Render_options<Mesh> options;
      options.shading = SMA::IO::Shading::flat;
      options.vertex_color = [&](Mesh::Vertex_index v) { return rgb(c.at(std::size_t(v), i).label); };
      options.legend = labels_legend(c, i, radii[i]);
      SMA::IO::write_png(prefix + std::to_string(i) + ".png", SMA::IO::render_mesh(mesh, options));
    }

    // Tubular parts at the two middle scales: limb or joint (Section 2.5).
    std::string text = "OR [";
    for (std::size_t i = 0; i < radii.size(); ++i)
      text += std::string(i ? "," : "") + ((i == 1 || i == 2) ? "(L J)" : "*");
    text += "]";
    const auto matched = SMA::query_vertices(mesh, SMA::parse_bubble_query(text, radii.size()), c);
    std::cout << text << ": " << matched.size() << " vertices\n";
    std::cout << "faces visited per center: " << double(c.faces_visited) / double(c.vertex_count) << "\n";
  } catch (const SMA::Invalid_input& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
