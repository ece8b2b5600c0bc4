// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_DUAL_LAPLACIAN_SMOOTHING_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_DUAL_LAPLACIAN_SMOOTHING_H

// Dual Laplacian smoothing, Section 1.4.1 of the thesis (seed lines 550-590):
//   M_smooth^(k) = N_VF f^(k)_{lambda,mu}(L') B = N_VF f^(k)_{lambda,mu}(L') N_FV M       (1.7)
// with B = N_FV M the face barycenters (the dual vertices), L' = I - N_FF the Laplacian of the
// dual graph (N_FF row-stochastic over the at most three faces sharing an edge with a face:
// uniform or inverse-distance weights), and N_VF the normalised face-vertex matrix (each vertex
// becomes the average of the smoothed barycenters of its faces: the barycenter of its dual face).
// The thesis's reconstruction is not used: the smoothed barycenters violate (1.1)/(1.2).
// Every matrix has at most three non-zeros per row (N_VF: the valence), so an iteration costs
// O(n_F) and (1.7) O(k n_F + n_V). The three operators are built once per call as flat index
// arrays (see Dual_smoother) and applied by tight loops: no sparse-matrix assembly.

#include <CGAL/Surface_mesh_analysis/internal/duality/laplacian_smoothing.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace duality {

/// The operators of (1.7), built once from the connectivity (and, for inverse-distance weights,
/// the input barycenters): N_FV as the three vertex indices of each face, N_FF as a
/// `Stochastic_operator` over the faces across the non-border edges of each face, and N_VF as
/// compressed rows of the faces of each vertex. `iterate()` applies the filter to the
/// barycenters; `vertex_positions()` applies N_VF. Each is a loop over flat index arrays.
class Dual_smoother
{
public:
  template <class TriangleMesh, class VertexPointMap, class FaceIndexMap, class VertexIndexMap>
  Dual_smoother(const TriangleMesh& tm, const VertexPointMap& vpm, const FaceIndexMap& fim,
                const VertexIndexMap& vim, bool inverse_distance, bool fix_border)
    : input_(vertex_points(tm, vpm, vim))
  {
    const std::size_t nv = num_vertices(tm), nf = num_faces(tm);
    // N_FV and N_FF in one pass over the faces
    face_vertices_.resize(3 * nf);
    W_.offsets.assign(nf + 1, 0);
    std::vector<std::uint32_t> neighbours(3 * nf);
    std::vector<unsigned char> count(nf, 0);
    std::vector<char> border(fix_border ? nv : 0, 0);
    bool closed = true;
    for (auto f : faces(tm)) {
      const std::size_t i = get(fim, f);
      int j = 0;
      for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
        face_vertices_[3 * i + std::size_t(j++)] = std::uint32_t(get(vim, target(h, tm)));
        const auto o = opposite(h, tm);
        if (!is_border(o, tm)) {
          neighbours[3 * i + count[i]++] = std::uint32_t(get(fim, face(o, tm)));
        } else {
          closed = false;
          if (fix_border) // the two ends of a border edge are border vertices
            border[get(vim, source(h, tm))] = border[get(vim, target(h, tm))] = 1;
        }
      }
    }
    if (closed) {
      // every face has three neighbours: the rows are the triples as they are
      for (std::size_t i = 0; i < nf; ++i)
        W_.offsets[i + 1] = std::uint32_t(3 * (i + 1));
      W_.columns.swap(neighbours);
    } else {
      for (std::size_t i = 0; i < nf; ++i) {
        W_.offsets[i + 1] = W_.offsets[i] + count[i];
        for (unsigned char k = 0; k < count[i]; ++k)
          W_.columns.push_back(neighbours[3 * i + k]);
      }
    }
    W_.prepare();
    // N_VF: the faces of each vertex
    vf_offsets_.assign(nv + 1, 0);
    for (std::uint32_t v : face_vertices_)
      ++vf_offsets_[v + 1];
    for (std::size_t i = 0; i < nv; ++i)
      vf_offsets_[i + 1] += vf_offsets_[i];
    vf_faces_.resize(vf_offsets_[nv]);
    std::vector<std::uint32_t> fill(vf_offsets_.begin(), vf_offsets_.end() - 1);
    for (std::size_t i = 0; i < 3 * nf; ++i)
      vf_faces_[fill[face_vertices_[i]]++] = std::uint32_t(i / 3);
    for (std::size_t v = 0; v < border.size(); ++v)
      if (border[v])
        fixed_.push_back(std::uint32_t(v));
    // B = N_FV M
    barycenters_.resize(nf);
    const double third = 1.0 / 3.0;
    for (std::size_t i = 0; i < nf; ++i) {
      const auto& a = input_[face_vertices_[3 * i]];
      const auto& b = input_[face_vertices_[3 * i + 1]];
      const auto& c = input_[face_vertices_[3 * i + 2]];
      for (int k = 0; k < 3; ++k)
        barycenters_[i][k] = (a[k] + b[k] + c[k]) * third;
    }
    if (inverse_distance)
      W_.set_inverse_distance_weights(barycenters_);
  }

  /// The dual vertices B, by face index.
  const Point_array& barycenters() const { return barycenters_; }

  /// N_FF, the operator of the dual graph.
  const Stochastic_operator& face_operator() const { return W_; }

  /// k iterations of f_lambda(L') f_mu(L') on the barycenters.
  void iterate(double lambda, double mu, unsigned k) { W_.filter(lambda, mu, k, barycenters_, tmp_); }

  /// N_VF B: each vertex becomes the average of the barycenters of its faces (a vertex without a
  /// face, and a fixed border vertex, keeps its input position).
  Point_array vertex_positions() const
  {
    Point_array x(input_.size());
    for (std::size_t v = 0; v < x.size(); ++v) {
      const std::size_t b = vf_offsets_[v], e = vf_offsets_[v + 1];
      if (b == e) {
        x[v] = input_[v];
        continue;
      }
      double s[3] = {0, 0, 0};
      for (std::size_t k = b; k < e; ++k) {
        const auto& q = barycenters_[vf_faces_[k]];
        s[0] += q[0];
        s[1] += q[1];
        s[2] += q[2];
      }
      const double inv = 1.0 / double(e - b);
      for (int k = 0; k < 3; ++k)
        x[v][k] = s[k] * inv;
    }
    for (std::uint32_t v : fixed_)
      x[v] = input_[v];
    return x;
  }

private:
  Point_array input_, barycenters_, tmp_;
  std::vector<std::uint32_t> face_vertices_;          // N_FV: 3 per face
  Stochastic_operator W_;                             // N_FF
  std::vector<std::uint32_t> vf_offsets_, vf_faces_;  // N_VF
  std::vector<std::uint32_t> fixed_;                  // border vertices kept in place
};

/// (1.7) on the mesh's points; border vertices keep their input positions when `fix_border`.
template <class TriangleMesh, class VertexPointMap, class FaceIndexMap, class VertexIndexMap>
void dual_smoothing(const TriangleMesh& tm, const VertexPointMap& vpm, const FaceIndexMap& fim,
                    const VertexIndexMap& vim, double lambda, double mu, unsigned k,
                    bool inverse_distance, bool fix_border)
{
  smooth_and_write(Dual_smoother(tm, vpm, fim, vim, inverse_distance, fix_border), tm, vpm, vim, lambda,
                   mu, k);
}

} // namespace duality
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_DUAL_LAPLACIAN_SMOOTHING_H
