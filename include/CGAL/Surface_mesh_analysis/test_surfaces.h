// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_TEST_SURFACES_H
#define CGAL_SURFACE_MESH_ANALYSIS_TEST_SURFACES_H

/// \file test_surfaces.h
/// Generators of triangle meshes with known topology and geometry: sphere, torus, closed surface
/// of any genus, disk, cylinder, sphere with k holes, torus with k holes, cone. They are the
/// known answers of the package's tests (\ref developer_tests) and a quick source of inputs for users.
///
/// Every generator
/// - is a function template on a model of `MutableFaceGraph` (for example `CGAL::Surface_mesh`
///   or `CGAL::Polyhedron_3`), clears the mesh it is given (a `Surface_mesh` keeps its property
///   maps) and fills it; the points are written through the `vertex_point_map` of the named
///   parameters (default: the mesh's internal one) and converted from doubles to its value type;
/// - builds the connectivity combinatorially, so the topology (Euler characteristic, genus,
///   number of boundary cycles, one connected component, manifold, consistently oriented) is
///   exact by construction, never the result of merging nearby points;
/// - makes good triangles: no degenerate face, and a smallest angle of at least 20° on every
///   surface except cones narrower than 10° and fat tori at low resolution (see `make_cone()`,
///   `make_torus()`); each function states its bound, and the tests check it;
/// - is deterministic (no randomness): the same arguments give the same mesh;
/// - checks its arguments and throws `Invalid_input` of kind `Error_kind::bad_parameter`, with a
///   message saying which argument is wrong and why, when a size is not a finite positive number,
///   an angle is out of range, a count is too small or too large for the resolution, or the mesh
///   would have more than ten million faces;
/// - runs in time linear in the number of faces (up to a logarithmic factor for the surfaces
///   meshed by planar Delaunay refinement): from 0.03 s (surfaces of revolution) to 0.2 s
///   (sphere with holes) for 50 000 faces.
///
/// The `resolution` of each generator is a number of edges along a characteristic curve of the
/// shape, or of rings (see each function); doubling it quadruples the number of faces.
///
/// Closed surfaces are oriented with their normals pointing outwards; the orientation of the
/// others is stated.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/compiled/test_surface_soups.h>
#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/body_with_tubes.h>
#include <CGAL/Surface_mesh_analysis/internal/test_surfaces/punched_holes.h>
#include <CGAL/Surface_mesh_analysis/internal/triangle_soup.h>

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Surface_mesh_analysis {

/// \name Closed surfaces
/// @{

/// Fills `tm` with the geodesic sphere ("icosphere") of centre the origin and radius `radius`:
/// each face of the regular icosahedron is cut into resolution² triangles by lines parallel to
/// its sides, and every vertex is pushed radially onto the sphere, so all vertices are exactly
/// (up to rounding) at distance `radius` from the origin.
///
/// With n = `resolution`: 10 n² + 2 vertices, 30 n² edges, 20 n² faces; χ = 2, genus 0, no
/// boundary. Smallest angle: above 45° (measured 54° for n = 1 … 100: the central projection of
/// the equilateral grid of a face stretches it little, by at most the ratio 0.79 of the
/// icosahedron's in- and circumradius).
///
/// \ingroup PkgSmaTopology
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \smaTParamNP
/// \param tm the output mesh, cleared first
/// \param resolution n ≥ 1, the number of edges along each edge of the icosahedron
/// \param radius finite, positive
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointOut
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) when n < 1, 20 n² exceeds ten million, or `radius`
///         is not a finite positive number
/// \note O(n²) time and memory.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void make_sphere(TriangleMesh& tm, int resolution = 8, double radius = 1,
                 const NamedParameters& np = parameters::default_values())
{
  internal::fill_mesh(internal::compiled::checked_sphere_soup(resolution, radius), tm, np);
}

/// Fills `tm` with the torus of revolution around the z axis whose tube, of radius `r`, is
/// centred on the circle of radius `R` in the plane z = 0: the points
/// ((R + r cos v) cos u, (R + r cos v) sin u, r sin v). Its area is 4π² R r, its volume 2π² R r².
///
/// The mesh is made of n = `resolution` circles of latitude (v = 2πk/n), circle v with
/// max(3, round(n (R + r cos v) cos 30° / r)) vertices, all on the torus, each band between two
/// circles triangulated by the shorter diagonals; about 1.73 n² R / r faces. χ = 0, genus 1, no
/// boundary. Smallest angle: above 35° when R ≥ 1.8 r (measured: 35.7° to 40° for n = 3 … 60,
/// R / r up to 100); fatter tori have few vertices on their inner circles at low resolution
/// (12° for R = 1.2 r, n = 4; above 30° from n = 11 on).
///
/// \ingroup PkgSmaTopology
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \smaTParamNP
/// \param tm the output mesh, cleared first
/// \param resolution n ≥ 3, the number of edges around the tube
/// \param R major radius, finite, positive, larger than `r`
/// \param r minor (tube) radius, finite, positive
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointOut
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) when n < 3, the face count would exceed ten million,
///         a radius is not finite and positive, or r ≥ R (not a ring torus)
/// \note O(n² R / r) time and memory.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void make_torus(TriangleMesh& tm, int resolution = 16, double R = 1, double r = 0.4,
                const NamedParameters& np = parameters::default_values())
{
  internal::fill_mesh(internal::compiled::checked_torus_soup(resolution, R, r), tm, np);
}

/// Fills `tm` with a closed orientable surface of genus `genus` ≥ 1: the boundary of a plate with
/// `genus` round holes in a row, with rounded edges. Precisely, the set of points at distance
/// t = 0.3 from the planar domain D in the plane z = 0 made of the points at distance at most
/// 0.9 from the segment [(0, 0), (1.5 (g − 1), 0)], minus the g open disks of radius 0.6 centred
/// at (1.5 i, 0), i = 0 … g − 1. It consists of two flat copies of D at z = ±0.3 and of half
/// tubes of radius 0.3 around the g + 1 boundary curves of D; it is tangent-continuous (it looks
/// like g tori fused in a row) and its area is 2 area(D) + 0.3 π (length of ∂D) + 0.18 (2π − 2π g)
/// (Pappus). The topology is exact by construction: χ = 2 − 2g, genus g, no boundary.
///
/// D is meshed by Delaunay refinement and used for both flat faces; the half tubes are rings of
/// evenly spaced vertices on the offset curves of ∂D. Edges are about
/// (0.6 + 0.6 π) / n = 2.49 / n long for n = `resolution`, so that about n edges go around a
/// handle; about 4 g n² faces. Smallest angle: above 20° (the refinement guarantees 20.7° on
/// the flat faces; the tube bands, close to equilateral, measure above 23°).
///
/// \ingroup PkgSmaTopology
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \smaTParamNP
/// \param tm the output mesh, cleared first
/// \param genus g ≥ 1, any value (the plate grows with g); use `make_sphere()` for genus 0
/// \param resolution n ≥ 6
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointOut
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) when g < 1, n < 6, or the face count would exceed ten
///         million
/// \note O(g n² log n) time, O(g n²) memory.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void make_genus_surface(TriangleMesh& tm, int genus, int resolution = 16,
                        const NamedParameters& np = parameters::default_values())
{
  internal::fill_mesh(internal::compiled::checked_genus_surface_soup(genus, resolution), tm, np);
}

/// @}

/// \name Surfaces with boundary
/// @{

/// Fills `tm` with the flat disk of centre the origin and radius `radius` in the plane z = 0,
/// normals pointing to +z: the hexagonal rings of a triangular grid mapped onto concentric
/// circles. Ring k (k = 1 … n) is the circle of radius k `radius` / n with 6k evenly spaced
/// vertices; the boundary is ring n, a regular 6n-gon inscribed in the circle.
///
/// With n = `resolution`: 3 n (n + 1) + 1 vertices, 6 n² faces; χ = 1, genus 0, one boundary.
/// Smallest angle: above 40°.
///
/// \ingroup PkgSmaTopology
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \smaTParamNP
/// \param tm the output mesh, cleared first
/// \param resolution n ≥ 1, the number of rings
/// \param radius finite, positive
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointOut
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) when n < 1, 6 n² exceeds ten million, or `radius` is
///         not a finite positive number
/// \note O(n²) time and memory.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void make_disk(TriangleMesh& tm, int resolution = 8, double radius = 1,
               const NamedParameters& np = parameters::default_values())
{
  internal::fill_mesh(internal::compiled::checked_disk_soup(resolution, radius), tm, np);
}

/// Fills `tm` with the open tube of radius `radius` around the z axis between the planes z = 0
/// and z = `height`, normals pointing away from the axis: m + 1 circles evenly spaced in z, each
/// with n = `resolution` evenly spaced vertices and turned by half a step against the previous
/// one, m = max(1, round(`height` / (e cos 30°))) for e = 2 `radius` sin(π/n) the side of the
/// circles' polygons, so that the triangles are close to equilateral. Its two boundaries are the
/// end circles, regular n-gons of length n e → 2π `radius`.
///
/// n (m + 1) vertices, 2 n m faces; χ = 0, genus 0, two boundaries. Smallest angle: above 40°
/// when `height` ≥ e (a single squashed band otherwise).
///
/// \ingroup PkgSmaTopology
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \smaTParamNP
/// \param tm the output mesh, cleared first
/// \param resolution n ≥ 3, the number of edges around the tube
/// \param radius, height finite, positive
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointOut
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) when n < 3, the face count would exceed ten million,
///         or `radius` or `height` is not a finite positive number
/// \note O(n² height / radius) time and memory.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void make_cylinder(TriangleMesh& tm, int resolution = 16, double radius = 1, double height = 2,
                   const NamedParameters& np = parameters::default_values())
{
  internal::fill_mesh(internal::compiled::checked_cylinder_soup(resolution, radius, height), tm, np);
}

/// Fills `tm` with the sphere of centre the origin and radius `radius` minus k = `holes` round
/// open caps, normals pointing outwards: genus 0 with k boundaries (χ = 2 − k); k = 3 is the
/// "pair of pants". The caps' centres are spread over the sphere by a deterministic Coulomb
/// repulsion (two are antipodal, three on a great circle, four on a regular tetrahedron, ...),
/// the first one at the north pole (0, 0, `radius`); all caps have the angular radius
/// β = min(π/4, 0.3 δ), δ the smallest angle between two centres, so the holes are at least
/// 0.4 δ apart. Every vertex is on the sphere; the boundary vertices are on the caps' circles,
/// except those the refinement inserts on the boundary, images of midpoints of planar chords,
/// which are slightly inside the surface (by at most the sagitta of an edge).
///
/// The surface is the image by inverse stereographic projection (conformal, circles to circles)
/// of a planar disk with k − 1 round holes, meshed by Delaunay refinement of the planar domain
/// with the triangles' sizes and angles measured on the sphere, so that edges are about
/// π `radius` / (3n) long, as those of `make_sphere(tm, n)`, n = `resolution`; about
/// 28 n² (1 − k (1 − cos β) / 2) faces. Smallest angle: above 20° by construction (the
/// refinement does not stop while a triangle on the sphere has a smaller one).
///
/// \ingroup PkgSmaTopology
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \smaTParamNP
/// \param tm the output mesh, cleared first
/// \param holes k, from 1 to 500
/// \param resolution n ≥ 1, and large enough that each hole's boundary has at least 8 edges
/// \param radius finite, positive
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointOut
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) when k < 1 or k > 500, n < 1, the holes would have
///         fewer than 8 edges (the message gives the smallest resolution that works), the face
///         count would exceed ten million, or `radius` is not a finite positive number
/// \note O(n² log n + k²) time, O(n² + k) memory.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void make_sphere_with_holes(TriangleMesh& tm, int holes, int resolution = 8, double radius = 1,
                            const NamedParameters& np = parameters::default_values())
{
  internal::fill_mesh(internal::compiled::checked_sphere_with_holes_soup(holes, resolution, radius), tm, np);
}

/// Fills `tm` with the torus of `make_torus(tm, resolution, R, r)` minus k = `holes` round open
/// holes centred on its outer equator at the angles 2πj/k (j = 0 … k − 1) around the z axis:
/// genus 1 with k boundaries (χ = −k), normals pointing out of the solid torus. Every vertex is
/// on the torus. The k holes are congruent (the mesh is symmetric under the reflections through
/// the planes containing the z axis at angles πj/k and through the plane z = 0).
///
/// In the conformal coordinates (u, w) of the torus (u the angle around the axis,
/// dw = r dv / (R + r cos v)), the holes are the disks of radius ρ = 0.3 min(π/k, W/2),
/// W = 2πr / sqrt(R² − r²) the period of w; a quarter of one period cell is meshed by Delaunay
/// refinement with the triangles' sizes and angles measured on the torus, so that edges are
/// about 2π r / n long, n = `resolution`, and unfolded by the symmetries; about 2.4 n² R / r
/// faces. Smallest angle: above 20° by construction (the refinement does not stop while a
/// triangle on the torus has a smaller one).
///
/// \ingroup PkgSmaTopology
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \smaTParamNP
/// \param tm the output mesh, cleared first
/// \param holes k ≥ 1, limited by the resolution
/// \param resolution n ≥ 3, and large enough that each hole's boundary, of length about
///        2π ρ (R + r), has at least 8 edges (for R = 1, r = 0.4: k ≤ 0.41 n)
/// \param R, r as in `make_torus()`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointOut
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) when k < 1, n < 3, the holes would have fewer than 8
///         edges (the message gives the smallest resolution that works), the face count would
///         exceed ten million, a radius is not finite and positive, or r ≥ R
/// \note O(n² log n) time, O(n²) memory, for a given ratio R / r.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void make_torus_with_holes(TriangleMesh& tm, int holes, int resolution = 24, double R = 1,
                           double r = 0.4, const NamedParameters& np = parameters::default_values())
{
  internal::fill_mesh(internal::compiled::checked_torus_with_holes_soup(holes, resolution, R, r), tm, np);
}

/// Fills `tm` with the surface of `make_genus_surface(tm, genus, resolution)` with k = `holes`
/// holes punched into its top face (z = 0.3): genus g with k boundaries, χ = 2 − 2g − k. Each
/// hole removes a vertex of the top face and its neighbours, with their triangles; the k
/// vertices are chosen far apart (farthest-point sampling in edge hops), so a hole is about
/// four edges across and its boundary has about twelve edges. The topology is checked by
/// counting (one manifold surface, k boundary cycles, the Euler characteristic), not assumed.
///
/// \ingroup PkgSmaTopology
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \smaTParamNP
/// \param tm the output mesh, cleared first
/// \param genus g ≥ 1
/// \param holes k ≥ 1, limited by the resolution
/// \param resolution n ≥ 6, as in `make_genus_surface()`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointOut
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) as `make_genus_surface()`, when k < 1, or when the
///         holes do not fit apart at that resolution (the message says so)
/// \note O(g n² log n) time, O(g n²) memory.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void make_genus_surface_with_holes(TriangleMesh& tm, int genus, int holes, int resolution = 16,
                                   const NamedParameters& np = parameters::default_values())
{
  internal::Triangle_soup soup = internal::compiled::checked_genus_surface_soup(genus, resolution);
  internal::test_surfaces::punch_holes("make_genus_surface_with_holes", soup, genus, holes, resolution);
  internal::fill_mesh(soup, tm, np);
}

/// Fills `tm` with the open circular cone of apex (0, 0, L cos α), axis the z axis, half-apex
/// angle α = `half_apex_angle` (the angle between the axis and a generator), slant length
/// L = `slant_length` and rim the circle of radius L sin α in the plane z = 0; normals point
/// away from the axis. Topologically a disk: χ = 1, genus 0, one boundary. Its area is
/// π L² sin α, and the cone is intrinsically flat except at the apex, where the total angle is
/// 2π sin α (the angle of the flat sector it unrolls to): a circle at distance ρ from the apex
/// along the surface has length 2π ρ sin α, and the Gaussian curvature concentrated at the apex
/// is 2π (1 − sin α).
///
/// The apex is one vertex, surrounded by a fan of triangles and then by n = `resolution` rings:
/// ring k, at distance k L / n from the apex along the surface, is a circle of
/// max(3, round(6 k sin α)) evenly spaced vertices (as α → π/2, the disk of `make_disk()`);
/// about 6 n² sin α faces; the boundary is ring n. The vertices of the first ring lie on a
/// slightly wider cone, chosen so that the angles of the apex fan sum to exactly 2π sin α: the
/// mesh then has the smooth cone's apex angle (instead of a pyramid's, smaller by
/// O(1/(fan size)²)); all other vertices are on the cone. Smallest angle: above 20° when
/// α ≥ 10° (measured: 20.1° at 10°, above 38° from 30° on); a narrower cone has a fan of three
/// triangles with apex angles (2π/3) sin α, and the smallest angle is about that (at least
/// 1.9 sin α radians): no triangulation of so narrow an apex does much better.
///
/// \ingroup PkgSmaTopology
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \smaTParamNP
/// \param tm the output mesh, cleared first
/// \param half_apex_angle α in (0, π/2), in radians
/// \param resolution n ≥ 2, the number of rings
/// \param slant_length L, finite, positive
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointOut
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) when α is not in the open interval (0, π/2), n < 2, the
///         face count would exceed ten million, or L is not a finite positive number
/// \note O(n² sin α) time and memory.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void make_cone(TriangleMesh& tm, double half_apex_angle, int resolution = 8, double slant_length = 1,
               const NamedParameters& np = parameters::default_values())
{
  internal::fill_mesh(internal::compiled::checked_cone_soup(half_apex_angle, resolution, slant_length), tm, np);
}

/// @}

/// \name Bodies with tubes (known answers of Plumber)
/// These two are header-only (not in the compiled library): they mesh the body with the planar
/// Delaunay refinement of `make_sphere_with_holes()`, and zip the tubes' rings to its holes.
/// @{

/// Fills `tm` with a body with k = `arm_radii.size()` arms: the unit sphere minus k round holes,
/// the hole of arm j of radius r_j = `arm_radii[j]` (angular radius asin r_j) centred on the j-th
/// of the directions of `make_sphere_with_holes()` (the first the north pole), each continued
/// along its direction by a cylinder of radius r_j and length `arm_length` ending in a
/// hemispherical tip. With `end_radius_factor` f ≠ 1 the last 40 % of each arm has radius f r_j
/// (a conical transition of length r_j in between): an arm whose section changes.
/// Outward normals; closed, genus 0 (χ = 2), one component. The body has edges of about
/// π/(3n), n = `resolution`, and angles above 20°; the arms' rings have as many vertices as
/// their length asks for, one ring every 0.87 edge (the bands between rings are nearly
/// equilateral; the tip's last band is a fan). The arms meet the body at a crease (the sphere's
/// tangent plane and the cylinder make an angle of 90° − asin r_j).
///
/// \ingroup PkgSmaTopology
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \smaTParamNP
/// \param tm the output mesh, cleared first
/// \param arm_radii 1 to 12 radii in (0, 0.5]; two holes must not come closer than 0.2 times
///        the angle between their directions
/// \param arm_length the length of the cylindrical part, finite, positive
/// \param resolution n ≥ 4
/// \param end_radius_factor f > 0 with f r_j ≤ 0.75
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointOut
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) when an argument is out of range, the holes would
///         meet, or the face count would exceed ten million
/// \note O(n² log n (1 + k · arm_length)) time.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void make_body_with_arms(TriangleMesh& tm, const std::vector<double>& arm_radii, double arm_length = 1.5,
                         int resolution = 12, double end_radius_factor = 1,
                         const NamedParameters& np = parameters::default_values())
{
  internal::fill_mesh(internal::test_surfaces::body_with_arms_soup(arm_radii, arm_length, resolution, end_radius_factor),
                      tm, np);
}

/// Fills `tm` with a pot: the unit sphere with two round holes of radius r = `handle_radius`
/// centred at the north pole and at (1, 0, 0) directions (90° apart), joined by a handle, the
/// tube of radius r around the circular arc that leaves each hole along its normal (arc radius
/// cos(asin r), 270° of it). Outward normals; closed, genus 1 (χ = 0), one component: one
/// H-junction tube on the body. Edges and angles as `make_body_with_arms()`.
///
/// \ingroup PkgSmaTopology
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \smaTParamNP
/// \param tm the output mesh, cleared first
/// \param resolution n ≥ 4
/// \param handle_radius r in (0, 0.3]
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPointOut
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input (`bad_parameter`) when an argument is out of range
/// \note O(n² log n) time.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void make_pot(TriangleMesh& tm, int resolution = 12, double handle_radius = 0.15,
              const NamedParameters& np = parameters::default_values())
{
  internal::fill_mesh(internal::test_surfaces::pot_soup(resolution, handle_radius), tm, np);
}

/// @}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_TEST_SURFACES_H
