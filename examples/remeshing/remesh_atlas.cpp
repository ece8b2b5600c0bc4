// Remeshing the charts of an atlas, their shared borders sampled once (thesis Sections 4.7.2 and
// 5.2.1):
//   example_remesh_atlas [mesh.off] [r] [picture.png]
// segments the mesh into 0-genus patches, remeshes every chart regularly (S^r), prints the charts,
// the vertices on the chart borders and the topology of the result, writes remesh_atlas.off, and
// with a third argument a picture: faces coloured by chart, the chart borders in black.

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/remeshing.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

/// The edges of the remesh between faces of two charts, as black segments.
std::vector<SMA::IO::Highlighted_polyline> chart_borders(const SMA::Remeshing_result<K>& r)
{
  std::vector<SMA::IO::Highlighted_polyline> lines;
  for (auto e : r.mesh.edges()) {
    if (r.mesh.is_border(e))
      continue;
    const auto f0 = r.mesh.face(r.mesh.halfedge(e, 0)), f1 = r.mesh.face(r.mesh.halfedge(e, 1));
    if (r.face_chart[std::size_t(f0)] == r.face_chart[std::size_t(f1)])
      continue;
    SMA::IO::Highlighted_polyline line;
    for (int i = 0; i < 2; ++i) {
      const auto& p = r.mesh.point(r.mesh.vertex(e, i));
      line.points.push_back({{p.x(), p.y(), p.z()}});
    }
    line.color = {0, 0, 0};
    line.width = 3;
    lines.push_back(std::move(line));
  }
  return lines;
}

int main(int argc, char** argv)
{
  Mesh mesh;
  if (argc > 1)
    SMA::IO::read_surface_mesh(argv[1], mesh);
  else
    SMA::make_sphere(mesh, 6);
  const int r = argc > 2 ? std::atoi(argv[2]) : 3;
  SMA::Remeshing_options options;
  options.charts = SMA::Remeshing_charts::atlas; // the default for a closed surface of genus 0 anyway
  try {
    const auto remesh = SMA::regular_remesh(mesh, r, options);
    const SMA::Mesh_quality in = SMA::mesh_quality(mesh), out = SMA::mesh_quality(remesh.mesh);
    std::cout << remesh.atlas.charts.size() << " charts, " << out.vertices << " vertices, " << out.faces << " faces, "
              << remesh.chart_border_vertices << " on chart borders; " << out.boundaries << " boundaries (input "
              << in.boundaries << "), genus " << out.genus << " (input " << in.genus << "), "
              << out.regular_interior_vertices() << " interior vertices of valence 6\n";
    CGAL::IO::write_polygon_mesh("remesh_atlas.off", remesh.mesh, CGAL::parameters::stream_precision(17));
    if (argc > 3) {
      SMA::IO::Render_options<Mesh> picture;
      picture.width = 640;
      picture.height = 480;
      picture.wireframe = true;
      picture.face_color = [&](Mesh::Face_index f) {
        return SMA::IO::categorical_color(remesh.face_chart[std::size_t(f)]);
      };
      picture.polylines = chart_borders(remesh);
      SMA::IO::write_png(argv[3], SMA::IO::render_mesh(remesh.mesh, picture));
    }
    return out.boundaries == in.boundaries && out.genus == in.genus ? 0 : 1;
  } catch (const SMA::Invalid_input& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
