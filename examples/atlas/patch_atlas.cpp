// The graph-based atlas of a segmented surface (thesis Section 4.7.2), from a segmentation of
// your own: the mesh is sliced by exact iso-contours of its height into bands, every connected
// band is a patch (a 0-genus patch with one or more boundaries on a genus-0 surface), and
// parameterize_atlas() maps and packs them. Prints one line per chart, writes atlas.obj (one
// group per chart), atlas.png (the mesh textured with a checkerboard through the charts, seams
// in red) and atlas_layout.png (the packed charts, coloured by chart).
//
// usage: example_patch_atlas [MESH [BANDS]]   (default: CGAL's cow, 3 bands; the documentation uses 5)
// Exits with status 1 when a patch is not of genus 0 or a chart is not certified bijective.

#include <CGAL/Surface_mesh_analysis/IO/output_file.h>
#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/atlas.h>
#include <CGAL/Surface_mesh_analysis/isocontours.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

/// Slices `mesh` (modified) by `bands - 1` levels of its y coordinate and returns the patch of
/// every face: the edge-connected components of the faces between two consecutive levels.
Mesh::Property_map<Mesh::Face_index, std::size_t> slice_into_bands(Mesh& mesh, int bands)
{
  auto height = mesh.add_property_map<Mesh::Vertex_index, double>("v:height", 0).first;
  double lo = 1e300, hi = -1e300;
  for (auto v : mesh.vertices()) {
    height[v] = mesh.point(v).y();
    lo = std::min(lo, height[v]);
    hi = std::max(hi, height[v]);
  }
  std::vector<double> levels;
  for (int i = 1; i < bands; ++i) // off the vertex values: 0.0137 of a band from the even split
    levels.push_back(lo + (i + 0.0137) * (hi - lo) / bands);
  SMA::insert_isocontours(mesh, height, levels);
  auto band = [&](Mesh::Face_index f) { // every vertex of a face lies in one band
    double mean = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      mean += height[v] / 3;
    return std::lower_bound(levels.begin(), levels.end(), mean) - levels.begin();
  };
  auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", std::size_t(-1)).first;
  std::size_t patches = 0;
  for (auto seed : mesh.faces()) {
    if (patch[seed] != std::size_t(-1))
      continue;
    std::vector<Mesh::Face_index> stack{seed};
    patch[seed] = patches;
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        const auto g = mesh.face(mesh.opposite(h));
        if (g != Mesh::null_face() && patch[g] == std::size_t(-1) && band(g) == band(f)) {
          patch[g] = patches;
          stack.push_back(g);
        }
      }
    }
    ++patches;
  }
  return patch;
}

/// The packed charts as a flat mesh (z = 0), coloured by chart, seen from above.
SMA::IO::Image layout_picture(const SMA::Atlas<K>& atlas)
{
  Mesh flat = atlas.disks;
  for (auto v : flat.vertices())
    flat.point(v) = K::Point_3(atlas.disk_uv[std::size_t(v)].x(), atlas.disk_uv[std::size_t(v)].y(), 0);
  SMA::IO::Render_options<Mesh> options;
  options.width = options.height = 600;
  options.camera.azimuth_degrees = 0;
  options.camera.elevation_degrees = 0;
  options.shading = SMA::IO::Shading::flat;
  options.ambient = 1;
  options.wireframe = true;
  options.wireframe_width = 0.3;
  options.face_color = [&](Mesh::Face_index f) { return SMA::IO::categorical_color(atlas.face_chart[std::size_t(f)]); };
  return SMA::IO::render_mesh(flat, options);
}

/// The mesh textured with a checkerboard through the corner UVs of the charts, seams in red.
SMA::IO::Image textured_picture(const SMA::Atlas<K>& atlas)
{
  SMA::IO::Render_options<Mesh> options;
  options.width = 800;
  options.height = 600;
  options.camera.azimuth_degrees = 40;
  options.surface_texture = SMA::IO::checkerboard_texture(atlas.mesh, CGAL::make_property_map(atlas.corner_uv), 48);
  for (auto e : atlas.seam_edges) {
    SMA::IO::Highlighted_polyline line;
    for (int i = 0; i < 2; ++i) {
      const auto& p = atlas.mesh.point(atlas.mesh.vertex(e, i));
      line.points.push_back({{p.x(), p.y(), p.z()}});
    }
    line.width = 2;
    options.polylines.push_back(line);
  }
  return SMA::IO::render_mesh(atlas.mesh, options);
}

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/cow.off");
  const int bands = argc > 2 ? std::stoi(argv[2]) : 3;
  Mesh mesh;
  SMA::IO::read_surface_mesh(path, mesh);
  const auto patch = slice_into_bands(mesh, bands);
  SMA::Atlas<K> atlas;
  try {
    //! [parameterize_atlas]
    SMA::Atlas_options options; // options.patch: the weights, border and links of every chart
    options.patch.map.weights = SMA::Weight_type::shape_preserving;
    atlas = SMA::parameterize_atlas(mesh, patch, options);
    //! [parameterize_atlas]
  } catch (const SMA::Invalid_input& e) { // a band of genus > 0: the mesh needs a real segmentation
    std::printf("%s\n", e.what());
    return 1;
  }
  std::printf("| chart | kind | boundaries | faces | links | normalised L2 stretch | certified |\n|---|---|---|---|---|---|---|\n");
  for (std::size_t k = 0; k < atlas.charts.size(); ++k) {
    const auto& c = atlas.charts[k];
    std::printf("| %zu | %s | %zu | %zu | %zu | %.3f | %s |\n", k,
                c.kind == SMA::Patch_kind::cone ? "cone" : c.kind == SMA::Patch_kind::cylinder ? "cylinder" : "body",
                c.boundaries, c.faces, c.links, c.distortion.normalized_stretch_L2, c.bijective ? "yes" : "no");
  }
  std::printf("%zu charts, %zu faces, %zu shared boundaries; the whole map %s\n", atlas.charts.size(),
              std::size_t(atlas.mesh.number_of_faces()), atlas.adjacency.size(), atlas.bijective ? "is injective" : "FOLDS");
  //! [write_atlas_obj]
  SMA::IO::Output_file obj("atlas.obj"); // complete or absent, never partial
  SMA::write_atlas_obj(obj.stream(), atlas); // v, vt per corner side, g chart_<id>
  obj.commit();
  //! [write_atlas_obj]
  SMA::IO::write_png("atlas.png", textured_picture(atlas));
  SMA::IO::write_png("atlas_layout.png", layout_picture(atlas));
  return atlas.bijective ? 0 : 1;
}
