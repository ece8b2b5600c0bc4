// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_DISTORTION_H
#define CGAL_SURFACE_MESH_ANALYSIS_DISTORTION_H

/// \file distortion.h
/// Distortion of a piecewise-linear parameterization (thesis, Section 4.5.3): per-face singular
/// values sigma1 >= sigma2 of the Jacobian of the map surface -> plane (4.21), the proper
/// deformation functionals E1..E4 of Proposition 14, Sander et al.'s L2 and Linf stretch (4.23),
/// area and angle distortion, the Dirichlet and conformal energies (4.25)-(4.27); per-face values
/// through a property map and global summaries.
///
/// Stretch follows Sander, Snyder, Gortler, Hoppe 2001 (the reference of (4.23)): it is the
/// stretch of the map from the plane to the surface, whose singular values are 1/sigma2 >=
/// 1/sigma1, so L2(T) = sqrt((1/sigma1^2 + 1/sigma2^2) / 2) and Linf(T) = 1/sigma2; (4.23) as
/// printed in the thesis drops the squares. The normalised values multiply by
/// sqrt(area_uv / area_3d), making them scale invariant: 1 exactly for an isometry up to scale.
///
/// Zero-area policy (never NaN): a face of zero 3D area has no Jacobian; its entries are
/// +infinity (sigma1, rho, E1..E4, stretch) and 0 (sigma2), it is counted in
/// `degenerate_3d_faces` and left out of every summary. A UV face of zero area has sigma2 = 0:
/// its rho, E's and stretch are +infinity and so is the global Linf / L2 stretch.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/topology.h>
#include <CGAL/Surface_mesh_analysis/internal/parameterization/weights.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace CGAL {
namespace Surface_mesh_analysis {

/// Distortion of one face.
struct Face_distortion
{
  double sigma1 = 1;           ///< larger singular value of the Jacobian surface -> UV
  double sigma2 = 1;           ///< smaller singular value
  double rho = 1;              ///< E1 = kappa_2(F) = sigma1 / sigma2 (Prop. 14)
  double E2 = 2;               ///< kappa_Frob(F) = rho + 1/rho
  double E3 = 1;               ///< kappa_2(F^T F) = rho^2
  double E4 = 2;               ///< kappa_Frob(F^T F) = rho^2 + 1/rho^2
  double stretch_L2 = 1;       ///< Sander's L2 stretch of the face
  double stretch_Linf = 1;     ///< Sander's Linf stretch of the face
  double area_ratio = 1;       ///< sigma1 * sigma2 = |area_uv| / area_3d (4.26)
  double angle_distortion = 0; ///< max over the corners of |angle_3d - angle_uv| (radians)
  double dirichlet = 1;        ///< (sigma1^2 + sigma2^2) / 2, the density of E_D (4.25)
  double conformal = 0;        ///< (sigma1 - sigma2)^2 / 2, the density of E_C
  double area_3d = 0;          ///< area of the face on the surface
  double area_uv = 0;          ///< signed area of the face in UV
  bool flipped = false;        ///< the UV face turns clockwise (exact orientation)
  bool degenerate_uv = false;  ///< the UV corners are collinear (exact orientation)
  bool degenerate_3d = false;  ///< zero 3D area (see the zero-area policy)
};

/// Global distortion of a parameterization. Means are weighted by the 3D area.
struct Distortion_summary
{
  std::size_t faces = 0;               ///< faces measured
  std::size_t flipped_faces = 0;       ///< UV faces turning clockwise (exact)
  std::size_t degenerate_uv_faces = 0; ///< UV faces of zero area (exact)
  std::size_t degenerate_3d_faces = 0; ///< faces of zero 3D area, left out of the summary
  double area_3d = 0;                  ///< total surface area
  double area_uv = 0;                  ///< total signed UV area
  double stretch_L2 = 0;               ///< sqrt(sum A L2^2 / sum A), (4.23)
  double stretch_Linf = 0;             ///< max Linf, (4.23)
  double normalized_stretch_L2 = 0;    ///< stretch_L2 * sqrt(area_uv / area_3d) (>= 1)
  double normalized_stretch_Linf = 0;  ///< stretch_Linf * sqrt(area_uv / area_3d)
  double mean_E1 = 0; ///< area-weighted mean of E1
  double mean_E2 = 0; ///< area-weighted mean of E2
  double mean_E3 = 0; ///< area-weighted mean of E3
  double mean_E4 = 0; ///< area-weighted mean of E4
  double max_E1 = 0;                   ///< worst rho
  /// Area-weighted mean of max(r, 1/r), r = area_ratio / (area_uv / area_3d): 1 when every face
  /// keeps its share of the area.
  double area_distortion = 0;
  double mean_angle_distortion = 0;    ///< area-weighted mean of the faces' angle distortion
  double max_angle_distortion = 0;     ///< worst corner angle change (radians)
  double dirichlet_energy = 0;         ///< E_D = sum A (sigma1^2 + sigma2^2)/2
  double conformal_energy = 0;         ///< E_C = sum A (sigma1 - sigma2)^2/2 (= E_D - area_uv without folds)
};

namespace internal {
namespace parameterization {

/// A writable face map that forgets what it is given.
template <class Key>
struct Discarding_face_map
{
  using key_type = Key;
  using value_type = Face_distortion;
  using reference = Face_distortion;
  using category = boost::writable_property_map_tag;
  friend void put(const Discarding_face_map&, const Key&, const Face_distortion&) {}
};

inline double corner_angle(double ax, double ay, double bx, double by)
{
  return std::atan2(std::abs(ax * by - ay * bx), ax * bx + ay * by);
}

inline double corner_angle_3(const Dvector& a, const Dvector& b)
{
  return std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b);
}

} // namespace parameterization
} // namespace internal

/// Distortion of the linear map taking the triangle (p0, p1, p2) to (q0, q1, q2). `flipped` is
/// decided by the exact orientation of (q0, q1, q2) in the kernel of `Point_2`.
/// \ingroup PkgSmaParameterization
/// \tparam Point_3 a 3D point type of a CGAL kernel
/// \tparam Point_2 a 2D point type of a CGAL kernel
/// \param p0, p1, p2 the 3D triangle
/// \param q0, q1, q2 its image in the plane
/// \returns the distortion of the map
/// \throws nothing; see the zero-area policy of this file
template <class Point_3, class Point_2>
Face_distortion face_distortion(const Point_3& p0, const Point_3& p1, const Point_3& p2,
                                const Point_2& q0, const Point_2& q1, const Point_2& q2)
{
  namespace P = internal::parameterization;
  const double inf = std::numeric_limits<double>::infinity();
  Face_distortion d;
  const P::Dpoint x0 = P::to_dpoint(p0), x1 = P::to_dpoint(p1), x2 = P::to_dpoint(p2);
  const double u0 = CGAL::to_double(q0.x()), v0 = CGAL::to_double(q0.y());
  const double u1 = CGAL::to_double(q1.x()), v1 = CGAL::to_double(q1.y());
  const double u2 = CGAL::to_double(q2.x()), v2 = CGAL::to_double(q2.y());
  const P::Dvector e1 = x1 - x0, e2 = x2 - x0;
  const P::Dvector n = CGAL::cross_product(e1, e2);
  d.area_3d = 0.5 * std::sqrt(n.squared_length());
  d.area_uv = 0.5 * ((u1 - u0) * (v2 - v0) - (u2 - u0) * (v1 - v0));
  const CGAL::Orientation uv_orientation = CGAL::orientation(q0, q1, q2);
  d.flipped = uv_orientation == CGAL::RIGHT_TURN;
  d.degenerate_uv = uv_orientation == CGAL::COLLINEAR;
  const double l1 = std::sqrt(e1.squared_length());
  if (!(d.area_3d > 0) || !(l1 > 0)) {
    d.degenerate_3d = true;
    d.sigma1 = d.rho = d.E2 = d.E3 = d.E4 = d.stretch_L2 = d.stretch_Linf = inf;
    d.sigma2 = 0;
    d.area_ratio = d.dirichlet = d.conformal = inf;
    d.angle_distortion = std::acos(-1.);
    return d;
  }
  // Local orthonormal frame of the triangle: P0 = (0,0), P1 = (l1, 0), P2 = (a, b), b > 0.
  const double a = (e1 * e2) / l1;
  const double b = 2 * d.area_3d / l1;
  // J [P1 P2] = [q1 - q0, q2 - q0]  =>  J = Q P^-1 with P = [[l1, a], [0, b]].
  const double j11 = (u1 - u0) / l1, j21 = (v1 - v0) / l1;
  const double j12 = ((u2 - u0) - j11 * a) / b, j22 = ((v2 - v0) - j21 * a) / b;
  // Closed-form SVD of a 2x2 matrix.
  const double E = (j11 + j22) / 2, F = (j11 - j22) / 2, G = (j21 + j12) / 2, H = (j21 - j12) / 2;
  const double Q = std::hypot(E, H), R = std::hypot(F, G);
  d.sigma1 = Q + R;
  d.sigma2 = std::abs(Q - R);
  d.rho = d.sigma2 > 0 ? d.sigma1 / d.sigma2 : inf;
  d.E2 = d.rho + 1 / d.rho;
  d.E3 = d.rho * d.rho;
  d.E4 = d.E3 + 1 / d.E3;
  d.stretch_Linf = d.sigma2 > 0 ? 1 / d.sigma2 : inf;
  d.stretch_L2 = d.sigma2 > 0
                     ? std::sqrt((1 / (d.sigma1 * d.sigma1) + 1 / (d.sigma2 * d.sigma2)) / 2)
                     : inf;
  d.area_ratio = d.sigma1 * d.sigma2;
  d.dirichlet = (d.sigma1 * d.sigma1 + d.sigma2 * d.sigma2) / 2;
  d.conformal = (d.sigma1 - d.sigma2) * (d.sigma1 - d.sigma2) / 2;
  const double angles_3d[3] = {P::corner_angle_3(x1 - x0, x2 - x0), P::corner_angle_3(x2 - x1, x0 - x1),
                               P::corner_angle_3(x0 - x2, x1 - x2)};
  const double angles_uv[3] = {P::corner_angle(u1 - u0, v1 - v0, u2 - u0, v2 - v0),
                               P::corner_angle(u2 - u1, v2 - v1, u0 - u1, v0 - v1),
                               P::corner_angle(u0 - u2, v0 - v2, u1 - u2, v1 - v2)};
  d.angle_distortion = 0;
  for (int i = 0; i < 3; ++i)
    d.angle_distortion = (std::max)(d.angle_distortion, std::abs(angles_3d[i] - angles_uv[i]));
  return d;
}

/// Measures the distortion of the parameterization `uv` of `tm`, writes each face's
/// `Face_distortion` to `face_map` and returns the global summary.
///
/// \ingroup PkgSmaParameterization
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexUVMap readable property map, vertex -> `Point_2` of a CGAL kernel
/// \tparam FaceDistortionMap writable property map, face -> `Face_distortion`
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param uv the UV of every vertex
/// \param face_map receives the distortion of every face
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the global summary
/// \pre `tm` is a triangle mesh; the UVs are finite (NaN UVs are a caller error: the summary
///      would hold NaN)
/// \complexity O(n)
/// \throws Invalid_input from `check_surface_mesh()` (empty, not a triangle mesh, non-finite
///         points, non-manifold); zero-area faces are handled by the policy above
template <class TriangleMesh, class VertexUVMap, class FaceDistortionMap,
          class NamedParameters = parameters::Default_named_parameters>
Distortion_summary measure_distortion(const TriangleMesh& tm, VertexUVMap uv,
                                      FaceDistortionMap face_map,
                                      const NamedParameters& np = parameters::default_values())
{
  internal::check_surface_mesh(tm, "measure_distortion", Surface_requirements(), np);
  auto vpm = internal::vertex_point_map(tm, np);
  Distortion_summary s;
  std::vector<Face_distortion> all;
  all.reserve(num_faces(tm));
  for (auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const auto a = source(h, tm), b = target(h, tm), c = target(next(h, tm), tm);
    Face_distortion d = face_distortion(get(vpm, a), get(vpm, b), get(vpm, c), get(uv, a),
                                        get(uv, b), get(uv, c));
    put(face_map, f, d);
    all.push_back(d);
  }
  double sum_l2 = 0, sum_area_dist = 0, sum_angle = 0;
  for (const Face_distortion& d : all) {
    ++s.faces;
    if (d.flipped)
      ++s.flipped_faces;
    if (d.degenerate_3d) {
      ++s.degenerate_3d_faces;
      continue;
    }
    if (d.degenerate_uv)
      ++s.degenerate_uv_faces;
    s.area_3d += d.area_3d;
    s.area_uv += d.area_uv;
    sum_l2 += d.area_3d * d.stretch_L2 * d.stretch_L2;
    s.stretch_Linf = (std::max)(s.stretch_Linf, d.stretch_Linf);
    s.mean_E1 += d.area_3d * d.rho;
    s.mean_E2 += d.area_3d * d.E2;
    s.mean_E3 += d.area_3d * d.E3;
    s.mean_E4 += d.area_3d * d.E4;
    s.max_E1 = (std::max)(s.max_E1, d.rho);
    sum_angle += d.area_3d * d.angle_distortion;
    s.max_angle_distortion = (std::max)(s.max_angle_distortion, d.angle_distortion);
    s.dirichlet_energy += d.area_3d * d.dirichlet;
    s.conformal_energy += d.area_3d * d.conformal;
  }
  if (s.area_3d > 0) {
    const double scale = std::abs(s.area_uv) / s.area_3d;
    for (const Face_distortion& d : all)
      if (!d.degenerate_3d) {
        const double r = scale > 0 ? d.area_ratio / scale : 0;
        sum_area_dist += d.area_3d * (r > 0 ? (std::max)(r, 1 / r)
                                            : std::numeric_limits<double>::infinity());
      }
    s.stretch_L2 = std::sqrt(sum_l2 / s.area_3d);
    s.normalized_stretch_L2 = s.stretch_L2 * std::sqrt(scale);
    s.normalized_stretch_Linf = s.stretch_Linf * std::sqrt(scale);
    s.mean_E1 /= s.area_3d;
    s.mean_E2 /= s.area_3d;
    s.mean_E3 /= s.area_3d;
    s.mean_E4 /= s.area_3d;
    s.area_distortion = sum_area_dist / s.area_3d;
    s.mean_angle_distortion = sum_angle / s.area_3d;
  }
  return s;
}

/// The global summary of `measure_distortion()` without the per-face values.
/// \ingroup PkgSmaParameterization
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexUVMap readable property map, vertex -> `Point_2` of a CGAL kernel
/// \smaTParamNP
/// \param tm the triangle mesh
/// \param uv the UV of every vertex
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \smaParamVertexPoint
///   \smaParamVertexIndex
///   \smaParamFaceIndex
/// \cgalNamedParamsEnd
///
/// \returns the global summary
/// \throws Invalid_input as `measure_distortion()`
template <class TriangleMesh, class VertexUVMap,
          class NamedParameters = parameters::Default_named_parameters>
Distortion_summary distortion_summary(const TriangleMesh& tm, VertexUVMap uv,
                                      const NamedParameters& np = parameters::default_values())
{
  using Sink = internal::parameterization::Discarding_face_map<
      typename boost::graph_traits<TriangleMesh>::face_descriptor>;
  return measure_distortion(tm, uv, Sink(), np);
}

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_DISTORTION_H
