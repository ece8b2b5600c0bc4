// Skeleton-driven deformation (thesis Section 5.1): CGAL's cow is segmented into 0-genus patches
// by the Reeb graph of its height (it stands along -y, so every leg is a cone: a terminal region
// of the hoof's minimum), the leg of the lowest vertex gets its parameterization-aligned
// skeleton (circles centred at the hoof), and the lower half of the leg is turned about its
// middle node. Prints the skeleton and both
// self-intersection verdicts; writes cow_leg.off (the deformed mesh) and the pictures
// deformation_before.png / deformation_after.png (the leg tinted, its skeleton in blue).
//
// usage: example_cow_leg [MESH [DEGREES]]   (default: CGAL's cow, 35 degrees)
// Exits with status 1 when the patch is not a cone or the deformation self-intersects.

#include <CGAL/Surface_mesh_analysis/IO/output_file.h>
#include <CGAL/Surface_mesh_analysis/IO/png.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/IO/render_mesh.h>
#include <CGAL/Surface_mesh_analysis/segmentation.h>
#include <CGAL/Surface_mesh_analysis/skeleton_deformation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <cstdio>
#include <string>
#include <vector>

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

/// The mesh with the patch tinted and a polyline through `nodes` drawn over it.
SMA::IO::Image picture(const Mesh& mesh, const std::vector<std::size_t>& face_patch, std::size_t patch,
                       const std::vector<K::Point_3>& nodes)
{
  SMA::IO::Render_options<Mesh> options;
  options.width = 800;
  options.height = 600;
  options.face_color = [&](Mesh::Face_index f) {
    return face_patch[std::size_t(f)] == patch ? SMA::IO::Rgb{235, 170, 90} : SMA::IO::Rgb{200, 200, 205};
  };
  SMA::IO::Highlighted_polyline line;
  for (const auto& p : nodes)
    line.points.push_back({{p.x(), p.y(), p.z()}});
  line.color = {30, 60, 220};
  options.polylines.push_back(line);
  options.polyline_depth_tolerance = 1e300; // the skeleton is inside the leg: draw it over the surface
  return SMA::IO::render_mesh(mesh, options);
}

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/cow.off");
  const double degrees = argc > 2 ? std::stod(argv[2]) : 35;
  Mesh cow;
  SMA::IO::read_surface_mesh(path, cow);

  // Segment by the height along y; the leg is the patch of a face at the lowest vertex.
  SMA::Segmentation_options segmentation;
  segmentation.field = SMA::Segmentation_field::height;
  segmentation.direction = {{0, 1, 0}};
  const auto s = SMA::segment_into_zero_genus_patches(cow, segmentation);
  auto lowest = *s.mesh.vertices().begin();
  for (auto v : s.mesh.vertices())
    if (s.mesh.point(v).y() < s.mesh.point(lowest).y())
      lowest = v;
  const std::size_t leg = s.face_patch[std::size_t(s.mesh.face(s.mesh.halfedge(lowest)))];
  if (s.patch_kind[leg] != SMA::Patch_kind::cone) {
    std::printf("the patch of the lowest vertex is not a cone\n");
    return 1;
  }

  // The skeleton: 12 nodes; the circles of the disk map are centred at the hoof's lowest vertex,
  // the critical point of the height (Section 5.1), which is node 0; node 11 is the barycenter
  // of the boundary (where the leg meets the rest of the cow).
  //! [patch_skeleton]
  SMA::Skeleton_options options; // nodes (2 to 100000), center_vertex (cones), map weights
  options.nodes = 12;
  options.center_vertex = std::size_t(lowest);
  const auto skeleton = SMA::compute_patch_skeleton(s.mesh, CGAL::make_property_map(s.face_patch), leg, options);
  //! [patch_skeleton]
  std::printf("leg: patch %zu of %zu, %zu faces, %zu vertices\n", leg, s.patch_kind.size(), skeleton.patch_faces,
              skeleton.codes.size());
  for (std::size_t j = 0; j < skeleton.nodes.size(); ++j)
    std::printf("  node %2zu  (%.4f, %.4f, %.4f)  envelope radii [%.4f, %.4f]\n", j, skeleton.nodes[j].x(),
                skeleton.nodes[j].y(), skeleton.nodes[j].z(), skeleton.min_radius[j], skeleton.max_radius[j]);

  // Turn nodes 0..6 about the z axis; the hinge (and default pivot) is node 6.
  //! [deform_patch]
  SMA::Skeleton_operation<K> turn; // translate, rotate, bend or scale a node range
  turn.kind = SMA::Skeleton_operation_kind::rotate;
  turn.first = 0;
  turn.last = 6;
  turn.vector = K::Vector_3(0, 0, 1);
  turn.angle = degrees * 3.14159265358979323846 / 180;
  const auto deformed = SMA::deform_patch(s.mesh, skeleton, SMA::Skeleton_edit<K>{turn});
  const auto exact = SMA::exact_self_intersection_test(s.mesh, deformed.points);
  //! [deform_patch]
  std::printf("%zu vertices moved (up to %.4f); envelope test: %s (clearance %.4f); exact test: %s\n",
              deformed.moved_vertices, deformed.max_displacement,
              deformed.envelope.self_intersects ? "self-intersects" : "no self-intersection", deformed.envelope.clearance,
              exact.self_intersects ? "self-intersects" : "no self-intersection");

  Mesh out = s.mesh;
  for (auto v : out.vertices())
    out.point(v) = deformed.points[std::size_t(v)];
  SMA::IO::Output_file off("cow_leg.off");
  off.stream().precision(17);
  CGAL::IO::write_OFF(off.stream(), out);
  off.commit();
  SMA::IO::write_png("deformation_before.png", picture(s.mesh, s.face_patch, leg, skeleton.nodes));
  SMA::IO::write_png("deformation_after.png", picture(out, s.face_patch, leg, deformed.nodes));
  return exact.self_intersects ? 1 : 0;
}
