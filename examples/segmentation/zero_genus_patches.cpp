// A segmentation of a mesh (CGAL's elephant.off by default) into 0-genus patches, cones,
// cylinders and bodies (Section 4.6 of the thesis), by the extended Reeb graph of the height
// field, then the stop criterion of Section 4.6.3 on a partition of our own (the mesh cut by
// the plane z = 0 into two face sets), which makes every patch 0-genus.
//
//   example_zero_genus_patches [FILE]
//
// Exits with 2 on bad input, 1 if a closed mesh's patches do not add up to its Euler
// characteristic (χ = Σ (2 − b) over the patches).

#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/segmentation.h>
#include <CGAL/Surface_mesh_analysis/topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/config.h>

#include <iostream>
#include <string>

namespace SMA = CGAL::Surface_mesh_analysis;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

// Prints the counts and returns Σ (2 − b) over the patches.
long print(const char* title, const SMA::Zero_genus_segmentation<Kernel>& s)
{
  std::size_t count[3] = {0, 0, 0};
  long chi = 0;
  for (std::size_t p = 0; p < s.patch_kind.size(); ++p) {
    ++count[int(s.patch_kind[p])];
    chi += 2 - long(s.patch_boundaries[p]);
  }
  std::cout << title << ": " << s.patch_kind.size() << " patches: " << count[0] << " cones, " << count[1]
            << " cylinders, " << count[2] << " bodies, on " << s.mesh.number_of_faces() << " faces\n";
  return chi;
}

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/elephant.off");
  Mesh mesh;
  try {
    SMA::IO::read_surface_mesh(path, mesh);
    const auto topology = SMA::topology_summary(mesh);
    std::cout << path << ": genus " << topology.genus << ", " << topology.boundaries.size() << " boundaries\n";

    SMA::Segmentation_options options;
    options.field = SMA::Segmentation_field::height; // along z
    const auto reeb = SMA::segment_into_zero_genus_patches(mesh, options); // mesh is not modified
    const long chi_reeb = print("Reeb segmentation of the height", reeb);

    // our own partition: faces above / below z = 0; the stop criterion cuts what is not 0-genus
    auto side = mesh.add_property_map<Mesh::Face_index, int>("f:side", 0).first;
    for (auto f : mesh.faces())
      side[f] = mesh.point(mesh.target(mesh.halfedge(f))).z() > 0 ? 1 : 0;
    const auto made = SMA::make_zero_genus(mesh, side);
    const long chi_made = print("two halves made 0-genus", made);
    std::cout << "  (" << made.zero_genus_splits << " patches split by a restricted Reeb segmentation, "
              << made.pinch_repairs << " pinches repaired)\n";

    if (topology.is_closed() && (chi_reeb != topology.euler_characteristic || chi_made != topology.euler_characteristic)) {
      std::cerr << "the patches do not add up to the Euler characteristic\n";
      return 1;
    }
  } catch (const SMA::Invalid_input& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
