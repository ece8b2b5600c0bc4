// The split of a body by nearest boundary (end of thesis Section 5.1): CGAL's cow is segmented
// by the Reeb graph of its height, a body patch (three or more boundaries) is split into
// Voronoi-like sub-patches, each face going to the boundary nearest to it on the surface, and
// the skeletons of the cone and cylinder sub-patches are joined at the body node into a
// skeleton tree. Prints the sub-patches; writes deformation_body_split.png (the sub-patches in
// colours, the tree in blue).
//
// usage: example_body_split [MESH [PATCH]]   (default: CGAL's cow, its body of most boundaries)
// Exits with status 1 when the patch is not a body.

#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/segmentation.h>
#include <CGAL/Surface_mesh_analysis/skeleton_deformation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

/// The mesh with the body's sub-patches in categorical colours and the skeleton tree over it.
SMA::IO::Image picture(const Mesh& mesh, const SMA::Body_split<K>& split, const SMA::Body_skeleton<K>& tree)
{
  SMA::IO::Render_options<Mesh> options;
  options.width = 800;
  options.height = 600;
  options.face_color = [&](Mesh::Face_index f) {
    const std::size_t k = split.face_sub_patch[std::size_t(f)];
    return k == SMA::no_sub_patch ? SMA::IO::Rgb{200, 200, 205} : SMA::IO::categorical_color(k);
  };
  const auto add_line = [&](const std::vector<K::Point_3>& points) {
    SMA::IO::Highlighted_polyline line;
    for (const auto& p : points)
      line.points.push_back({{p.x(), p.y(), p.z()}});
    line.width = 3;
    line.color = {30, 60, 220};
    options.polylines.push_back(line);
  };
  for (const auto& s : tree.sub_skeletons)
    if (!s.nodes.empty())
      add_line(s.nodes);
  for (const auto& j : tree.joins)
    add_line({j[0], j[1]});
  options.polyline_depth_tolerance = 1e300; // the tree is inside the body: draw it over the surface
  return SMA::IO::render_mesh(mesh, options);
}

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/cow.off");
  Mesh cow;
  SMA::IO::read_surface_mesh(path, cow);
  SMA::Segmentation_options segmentation;
  segmentation.field = SMA::Segmentation_field::height;
  segmentation.direction = {{0, 1, 0}};
  const auto s = SMA::segment_into_zero_genus_patches(cow, segmentation);
  std::size_t body = argc > 2 ? std::stoul(argv[2]) : 0;
  if (argc <= 2)
    for (std::size_t p = 0; p < s.patch_kind.size(); ++p)
      if (s.patch_boundaries[p] > s.patch_boundaries[body])
        body = p;
  if (body >= s.patch_kind.size() || s.patch_kind[body] != SMA::Patch_kind::body) {
    std::printf("patch %zu is not a body\n", body);
    return 1;
  }

  // Every face of the body goes to its nearest boundary; sub-bodies are split again.
  //! [split_body_patch]
  const auto split = SMA::split_body_patch(s.mesh, CGAL::make_property_map(s.face_patch), body);
  //! [split_body_patch]
  std::printf("body: patch %zu of %zu, %zu boundaries, %zu faces: %zu sub-patches in %zu splits (%zu pinch repairs)\n",
              body, s.patch_kind.size(), split.boundaries.size(), split.body_nodes.front().faces, split.kinds.size(),
              split.body_nodes.size(), split.pinch_repairs);
  for (std::size_t k = 0; k < split.kinds.size(); ++k)
    std::printf("  sub-patch %2zu  %-8s  %4zu faces  %zu boundaries  split level %zu%s\n", k,
                SMA::patch_kind_name(split.kinds[k]), split.sub_patch_faces[k], split.sub_patch_boundaries[k],
                split.body_nodes[split.sub_patch_node[k]].level,
                split.original_boundaries[k].empty() ? "" : "  (holds a boundary of the body)");

  // The skeleton tree: 8 nodes per sub-patch, joined at the nodes of the splits.
  //! [body_skeleton]
  SMA::Skeleton_options options;
  options.nodes = 8;
  const auto tree = SMA::compute_body_skeleton(s.mesh, split, options);
  //! [body_skeleton]
  std::printf("skeleton tree: %zu joins\n", tree.joins.size());
  SMA::IO::write_png("deformation_body_split.png", picture(s.mesh, split, tree));
  return 0;
}
