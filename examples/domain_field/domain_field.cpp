// The 2.5D analysis of a scalar field (thesis Sections 3.2 and 5.3): a harmonic field on a surface
// of any genus seen through its global parameterization as psi = f o phi^-1 on the domain.
//   example_domain_field [mesh.off] [picture.svg]
// prints the critical points found on the domain (seams glued) and on the surface, checks the
// Morse relation, and writes the contour picture of the domain.

#include <CGAL/Surface_mesh_analysis/IO/domain_field_svg.h>
#include <CGAL/Surface_mesh_analysis/IO/read_mesh.h>
#include <CGAL/Surface_mesh_analysis/domain_field.h>
#include <CGAL/Surface_mesh_analysis/scalar_fields.h>
#include <CGAL/Surface_mesh_analysis/test_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <string>

namespace SMA = CGAL::Surface_mesh_analysis;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

void print(const char* where, const SMA::Critical_point_counts& c)
{
  std::cout << where << ": " << c.minima << " minima, " << c.maxima << " maxima, " << c.saddles
            << " saddles (multiplicity " << c.saddle_multiplicity << ")\n";
}

int main(int argc, char** argv)
{
  Mesh mesh;
  if (argc > 1)
    SMA::IO::read_surface_mesh(argv[1], mesh);
  else
    SMA::make_genus_surface(mesh, 2);
  const std::string picture = argc > 2 ? argv[2] : "domain_field.svg";
  try {
    auto f = mesh.add_property_map<Mesh::Vertex_index, double>("v:f", 0).first;
    SMA::harmonic_field_between_far_vertices(mesh, f);
    SMA::Domain_field_options options;
    options.level_count = 12;
    const auto analysis = SMA::analyze_field_on_domain(mesh, f, options);
    std::cout << "genus " << analysis.genus << ", chi " << analysis.euler_characteristic << ", "
              << analysis.domain.seam_edges.size() / 2 << " seam edges, " << analysis.domain.uv.size()
              << " vertex copies on the domain\n";
    print("on the domain (seams glued)", analysis.domain_counts);
    print("  of which on the seams", analysis.seam_counts);
    print("on the surface", analysis.surface_counts);
    print("on the domain alone (seams not glued)", analysis.unglued_counts);
    std::cout << "Morse relation: " << (analysis.morse_relation_holds ? "holds" : "FAILS") << "\n";
    SMA::IO::write_domain_field_svg(picture, analysis);
    const bool ok = analysis.morse_relation_holds && analysis.mismatched_vertices == 0 &&
                    analysis.domain_counts.same_counts(analysis.surface_counts);
    return ok ? 0 : 1;
  } catch (const SMA::Invalid_input& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
