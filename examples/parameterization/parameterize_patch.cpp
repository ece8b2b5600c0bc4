// Parameterization tour: a disk mapped onto a circle with Floater's shape-preserving weights,
// then a genus-0 patch with several boundaries cut open into a disk (thesis, Section 4.7), with
// their distortion and SVG layouts.
//
// usage: example_parameterize_patch DISK.off PATCH.off
// Exits with status 1 when a map is not certified bijective.

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/svg_layout.h>
#include <CGAL/Surface_mesh_analysis/convex_combination_parameterization.h>
#include <CGAL/Surface_mesh_analysis/distortion.h>
#include <CGAL/Surface_mesh_analysis/patch_parameterization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

int main(int argc, char** argv)
{
  if (argc < 3) {
    std::cerr << "usage: " << argv[0] << " DISK.off PATCH.off\n";
    return 2;
  }
  // 1. A disk: shape-preserving weights onto the circle, certified exactly.
  Mesh disk;
  SMA::IO::read_surface_mesh(argv[1], disk);
  auto uv = disk.add_property_map<Mesh::Vertex_index, K::Point_2>("v:uv").first;
  SMA::Convex_combination_options options;
  options.weights = SMA::Weight_type::shape_preserving;
  const auto report = SMA::parameterize_disk(disk, uv, options);
  const auto d = SMA::distortion_summary(disk, uv);
  std::cout << "disk: " << report.free_vertices << " interior vertices solved by " << report.solver
            << ", bijective " << report.certification.bijective << ", normalised L2 stretch "
            << d.normalized_stretch_L2 << ", mean rho " << d.mean_E1 << "\n";
  SMA::IO::write_svg_layout("param_disk.svg", disk, uv);

  // 2. A patch with k boundaries: cut into a disk by straight link segments of the domain.
  Mesh patch;
  SMA::IO::read_surface_mesh(argv[2], patch);
  const auto r = SMA::parameterize_patch(patch);
  std::cout << "patch: " << r.steps.front().boundaries << " boundaries joined by " << r.links.size()
            << " links, cut length " << r.cut_length << ", " << r.inserted_vertices
            << " vertices inserted, bijective " << r.bijective << ", normalised L2 stretch "
            << r.distortion.normalized_stretch_L2 << "\n";
  for (std::size_t i = 0; i < r.steps.size(); ++i)
    std::cout << "  step " << i << ": " << r.steps[i].boundaries << " boundaries, stretch "
              << r.steps[i].normalized_stretch_L2 << ", non-convex inner boundaries "
              << r.steps[i].non_convex_inner_boundaries << "\n";
  SMA::IO::write_svg_layout("param_patch.svg", r.disk, CGAL::make_property_map(r.uv));

  // 3. Pictures: the refined patch with its links in red, and the disk's layout as a flat mesh
  // coloured by the normalised L2 stretch of each face.
  SMA::IO::Render_options<Mesh> view;
  view.width = view.height = 480;
  view.camera.azimuth_degrees = 30;
  view.camera.elevation_degrees = 20;
  for (const auto& link : r.links) {
    SMA::IO::Highlighted_polyline line;
    for (const auto& p : link.polyline)
      line.points.push_back({p.x(), p.y(), p.z()});
    view.polylines.push_back(line);
  }
  SMA::IO::write_png("param_patch_links.png", SMA::IO::render_mesh(r.refined, view));
  Mesh layout = r.disk;
  for (auto v : layout.vertices())
    layout.point(v) = K::Point_3(r.uv[std::size_t(v)].x(), r.uv[std::size_t(v)].y(), 0);
  const double scale = std::sqrt(r.distortion.area_uv / r.distortion.area_3d);
  std::vector<double> stretch;
  for (auto f : r.disk.faces()) {
    const auto h = r.disk.halfedge(f);
    const auto a = r.disk.source(h), b = r.disk.target(h), c = r.disk.target(r.disk.next(h));
    stretch.push_back(std::log(scale * SMA::face_distortion(r.disk.point(a), r.disk.point(b),
                                                            r.disk.point(c), r.uv[a], r.uv[b],
                                                            r.uv[c]).stretch_L2));
  }
  SMA::IO::Render_options<Mesh> flat;
  flat.width = flat.height = 480;
  flat.camera.azimuth_degrees = 0; // from +z, x to the right
  flat.camera.elevation_degrees = 0;
  flat.face_color = [&](Mesh::Face_index f) {
    return SMA::IO::scalar_color(stretch[std::size_t(f)], 0., 2.);
  };
  SMA::IO::write_png("param_patch_layout.png", SMA::IO::render_mesh(layout, flat));
  return report.certification.bijective && r.bijective ? 0 : 1;
}
