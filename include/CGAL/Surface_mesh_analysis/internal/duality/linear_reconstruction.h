// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_LINEAR_RECONSTRUCTION_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_LINEAR_RECONSTRUCTION_H

// The linear reconstruction of a triangle mesh from its face barycenters, Section 1.3.2 of the
// thesis (seed lines 338-389) and Theorem 6:
//   - choose an edge (v, w) of interior vertices whose valences n1, n2 are odd; by (1.2) at v and
//     at w, x_v + 2 x_w = 3 alpha and x_w + 2 x_v = 3 beta, whose solution is
//       x_w = 2 alpha - beta,  x_v = 2 beta - alpha                                       (1.4)
//     with alpha = sum_{i=1..n1} (-1)^{i+1} b_i and beta = sum_{i=1..n2} (-1)^{i+1} b'_i;
//   - grow from a face of (v, w) across edges: a face with two known vertices x_v, x_w and
//     barycenter b gets its third vertex x_u = 3 b - x_v - x_w                            (1.3)
//     so that exactly n_F steps visit every face once.
//
// Beyond the thesis. The footnote makes an odd valence by splitting a face, which needs the
// primal positions and therefore cannot be applied to a given dual. When a connected component
// has no edge of interior odd-valence vertices, we start instead from an arbitrary edge with
// symbolic end points S and T: every vertex found by (1.3) is P + a S + c T with integer a, c,
// and every face whose three vertices are already known when it is reached gives a linear
// equation (a0+a1+a2) S + (c0+c1+c2) T = 3 b - (P0+P1+P2). The first two independent equations
// fix S and T as soon as they come (see `grow_symbolic_component()`: the coefficients, 64-bit,
// or big integers where 64 bits overflow, grow only after the first equation); when there are
// none, the barycenters do not determine the mesh (the kernel of N_FV of (1.5) is not trivial;
// every vertex of even valence makes it 3-colourable and gives a 2-dimensional family), and we
// say so. With (1.4) the same bookkeeping has a = c = 0 everywhere, and the
// faces reached with three known vertices are the consistency checks of the input.
//
// The computation is in the traits' number type: with exact rationals it is exact.

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>
#include <CGAL/Surface_mesh_analysis/internal/duality/one_ring_identities.h>
#include <CGAL/Surface_mesh_analysis/internal/topology_impl.h>

#include <CGAL/Algebraic_structure_traits.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/number_utils.h>

#include <boost/multiprecision/cpp_int.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace duality {

/// How the two first vertices of a connected component were found.
enum class Start_method {
  odd_valence_edge, ///< (1.4) of the thesis on an edge of interior odd-valence vertices
  symbolic          ///< two symbolic end points fixed by two independent face equations
};

struct Component_start
{
  Start_method method = Start_method::odd_valence_edge;
  std::size_t v = 0, w = 0;             // vertex indices of the start edge
  std::size_t valence_v = 0, valence_w = 0;
  std::size_t faces = 0;                // faces of the component
  // symbolic start only: faces solved before S and T were fixed, the bit length of the largest
  // coefficient until then, and whether 64 bits overflowed (then big integers were used)
  std::size_t symbolic_faces = 0;
  std::size_t coefficient_bits = 0;
  bool big_integers = false;
};

struct Linear_reconstruction_stats
{
  std::vector<Component_start> starts;  // one per connected component
  std::size_t steps = 0;                // faces visited: n_F
  std::size_t checked_faces = 0;        // faces reached with three known vertices
  double max_face_residual = 0;         // max over faces of |3 b - (x_u + x_v + x_w)|
};

template <class FT>
constexpr bool is_exact_number_type()
{
  return std::is_same<typename CGAL::Algebraic_structure_traits<FT>::Is_exact, CGAL::Tag_true>::value;
}

/// The connectivity the propagation needs, as a flat array indexed by face index, read in one
/// pass over the faces: the propagation then touches 24 contiguous bytes per face instead of
/// following halfedge handles of the mesh. Corner k of face f is target(h_k) with
/// h_0 = halfedge(f), h_{k+1} = next(h_k); edge k of f is h_k, from corner k+2 (mod 3) to corner
/// k, and `across[k]` is the face on its other side (`none` on the border).
struct Flat_triangles
{
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  struct Face
  {
    std::uint32_t corner[3];
    std::uint32_t across[3];
  };
  std::vector<Face> faces;

  /// Index of the corner of face f at vertex v (v is a corner of f).
  int corner_of(std::uint32_t f, std::uint32_t v) const
  {
    const auto& c = faces[f].corner;
    return c[0] == v ? 0 : c[1] == v ? 1 : 2;
  }

  /// The fan of faces around corner k of face f, walked across the edges: its number of faces
  /// and whether it is open (a border vertex). Valences are needed only at the candidates of a
  /// start edge, so they are computed on demand rather than stored for every vertex.
  struct Fan { std::size_t faces = 0; bool border = false; };
  Fan fan(std::uint32_t f, int k) const
  {
    const std::uint32_t v = faces[f].corner[k];
    Fan fan;
    std::uint32_t g = f;
    int m = k;
    do { // forward: across the edge from v to the next corner
      ++fan.faces;
      g = faces[g].across[(m + 1) % 3];
      if (g == none) {
        fan.border = true;
        break;
      }
      m = corner_of(g, v);
    } while (g != f && fan.faces <= faces.size());
    for (g = f, m = k; fan.border;) { // backward from f: across the edge ending at v
      g = faces[g].across[m];
      if (g == none)
        break;
      m = corner_of(g, v);
      ++fan.faces;
    }
    return fan;
  }
  /// number of edges at the vertex: its faces, plus one for a (manifold) border vertex
  std::size_t valence(std::uint32_t f, int k) const
  {
    const Fan r = fan(f, k);
    return r.faces + std::size_t(r.border);
  }
  bool odd_interior(std::uint32_t f, int k) const
  {
    const Fan r = fan(f, k);
    return !r.border && r.faces % 2 == 1;
  }
};

/// Throws unless the vertex and face indices of `tm` fit in the 32 bits of the propagation's
/// arrays (`Flat_triangles::none` excluded).
template <class TriangleMesh>
void check_indices_fit(const TriangleMesh& tm, const char* caller)
{
  const std::size_t nv = num_vertices(tm), nf = num_faces(tm);
  if ((std::max)(nv, nf) >= std::size_t(Flat_triangles::none))
    throw_input_error(Error_kind::bad_parameter, caller, ": the mesh has ", nf, " faces and ", nv,
                      " vertices; fewer than 2^32 - 1 of each are supported");
}

/// One flag per element (vertex or face), packed in 64-bit words. Unlike an array of bytes,
/// whose char lvalues may alias any object, writing a flag does not force the compiler to reload
/// the positions and the mesh's arrays in the hot loop of the propagation; and it is 8 times
/// smaller, so that the flags of a million faces stay in the cache.
class Flags
{
  std::vector<std::uint64_t> words_;

public:
  explicit Flags(std::size_t n) : words_((n + 63) / 64, 0) {}
  bool operator[](std::size_t i) const { return (words_[i >> 6] >> (i & 63)) & 1; }
  void set(std::size_t i) { words_[i >> 6] |= std::uint64_t(1) << (i & 63); }
  void reset(std::size_t i) { words_[i >> 6] &= ~(std::uint64_t(1) << (i & 63)); }
};

/// Visits breadth-first, from face `start`, the faces reachable across edges that are not
/// `visited`: marks them, appends them to `queue` and calls `visit(f)` for each in the order of
/// the queue (`start` first). Returns their number.
template <class Visit>
std::size_t visit_breadth_first(const Flat_triangles& flat, std::uint32_t start, Flags& visited,
                                std::vector<std::uint32_t>& queue, const Visit& visit)
{
  std::size_t head = queue.size();
  const std::size_t first = head;
  visited.set(start);
  queue.push_back(start);
  while (head < queue.size()) {
    const std::uint32_t f = queue[head++];
    visit(f);
    for (const std::uint32_t g : flat.faces[f].across)
      if (g != Flat_triangles::none && !visited[g]) {
        visited.set(g);
        queue.push_back(g);
      }
  }
  return queue.size() - first;
}

/// The bounding box of the barycenters, to which the tolerance is relative; `add()` throws on a
/// non-finite barycenter.
struct Bounding_box
{
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};

  template <class Point>
  void add(const Point& b, std::size_t face_index, const char* caller)
  {
    for (int k = 0; k < 3; ++k) {
      const double x = CGAL::to_double(b[k]);
      if (!std::isfinite(x))
        throw_input_error(Error_kind::non_finite_coordinates, caller, ": the barycenter of face ",
                          face_index, " has a non-finite coordinate");
      lo[k] = (std::min)(lo[k], x);
      hi[k] = (std::max)(hi[k], x);
    }
  }
  double diagonal() const { return diagonal_of(lo, hi); }

  /// The length of the diagonal of the box [lo, hi]. `distance_bound(a, b)` evaluates the same
  /// expression on the box [min(a, b), max(a, b)], contained in any box holding a and b: as every
  /// operation is monotone in any rounding mode, it is at most the diagonal of such a box in
  /// floating point too, not only in exact arithmetic.
  static double diagonal_of(const double* lo, const double* hi)
  {
    return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                     (hi[2] - lo[2]) * (hi[2] - lo[2]));
  }
  template <class Point>
  static double distance_bound(const Point& a, const Point& b)
  {
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      const double x = CGAL::to_double(a[k]), y = CGAL::to_double(b[k]);
      lo[k] = (std::min)(x, y);
      hi[k] = (std::max)(x, y);
    }
    return diagonal_of(lo, hi);
  }
};

/// The running sum of the barycenters' coordinates, by which the sweep rejects a non-finite
/// barycenter without a branch per coordinate: it is infinite or NaN after the sweep when one of
/// them was (or, rarely, when the sum overflowed), and only then does a second pass look for the
/// culprit. A dependency chain of one addition per face.
struct Coordinate_sum
{
  double value = 0;
  template <class Point>
  void add(const Point& b)
  {
    value += (CGAL::to_double(b[0]) + CGAL::to_double(b[1])) + CGAL::to_double(b[2]);
  }
  bool may_have_non_finite() const { return !std::isfinite(value); }
};

/// The diagonal of the bounding box of the barycenters, in one pass over the faces; throws at
/// the first non-finite barycenter.
template <class TriangleMesh, class Barycenter, class FaceIndexMap>
double barycenter_box_diagonal(const TriangleMesh& tm, const Barycenter& barycenter, const FaceIndexMap& fim,
                               const char* caller)
{
  Bounding_box box;
  for (auto f : faces(tm))
    box.add(barycenter(f), get(fim, f), caller);
  return box.diagonal();
}

/// Reads face f of `tm` into `flat` and `face_of` (sized for all faces); returns its index.
template <class TriangleMesh, class FaceIndexMap, class VertexIndexMap>
std::size_t read_flat_face(const TriangleMesh& tm, typename boost::graph_traits<TriangleMesh>::face_descriptor f,
                           const FaceIndexMap& fim, const VertexIndexMap& vim, Flat_triangles& flat,
                           std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& face_of)
{
  const std::size_t i = get(fim, f);
  face_of[i] = f;
  auto& face_i = flat.faces[i];
  auto h = halfedge(f, tm);
  for (int k = 0; k < 3; ++k, h = next(h, tm)) {
    face_i.corner[k] = std::uint32_t(get(vim, target(h, tm)));
    const auto o = opposite(h, tm);
    face_i.across[k] = is_border(o, tm) ? Flat_triangles::none : std::uint32_t(get(fim, face(o, tm)));
  }
  return i;
}

/// Reads the connectivity of `tm` into `flat` and the face descriptors by index into `face_of`,
/// in one pass over the faces, which also checks the barycenters; returns the diagonal of their
/// bounding box. Throws on a non-finite barycenter. The caller has checked that the indices fit
/// in 32 bits.
template <class TriangleMesh, class Barycenter, class FaceIndexMap, class VertexIndexMap>
double read_flat_triangles(const TriangleMesh& tm, const Barycenter& barycenter, const FaceIndexMap& fim,
                           const VertexIndexMap& vim, Flat_triangles& flat,
                           std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& face_of,
                           const char* caller)
{
  flat.faces.resize(num_faces(tm));
  face_of.resize(num_faces(tm));
  Bounding_box box;
  for (auto f : faces(tm))
    box.add(barycenter(f), read_flat_face(tm, f, fim, vim, flat, face_of), caller);
  return box.diagonal();
}

/// Calls `visit(g)` for the faces g around corner k of face f, f first, then the face across
/// the edge after corner k, and so on around the (interior) vertex.
template <class Visit>
void for_each_face_around_corner(const Flat_triangles& flat, std::uint32_t f, int k, const Visit& visit)
{
  const std::uint32_t v = flat.faces[f].corner[k];
  std::uint32_t g = f;
  int m = k;
  do {
    visit(g);
    g = flat.faces[g].across[(m + 1) % 3];
    m = flat.corner_of(g, v);
  } while (g != f);
}

/// sum_i (-1)^{i+1} b_i over the faces around corner k of face f, the first being f and the
/// second the face across the edge after corner k (the order of CGAL's halfedges_around_target
/// from edge k, as `alternating_barycenter_sum()`); the vertex is interior. Sets `valence`.
template <class Vector, class B>
Vector alternating_sum_around_corner(const Flat_triangles& flat, const B& b, std::uint32_t f, int k,
                                     std::size_t& valence)
{
  Vector sum = CGAL::NULL_VECTOR;
  bool plus = true;
  valence = 0;
  for_each_face_around_corner(flat, f, k, [&](std::uint32_t g) {
    sum = plus ? sum + b(g) : sum - b(g);
    plus = !plus;
    ++valence;
  });
  return sum;
}

/// Builds the reason from its pieces and throws `Invalid_input` of `kind` with the advice `api_hint`
/// (which names C++ API, and which `sma` does not print).
template <class... Pieces>
[[noreturn]] void throw_input_error_with_hint(Error_kind kind, const std::string& api_hint, const Pieces&... pieces)
{
  std::ostringstream reason;
  reason.precision(17);
  (reason << ... << pieces);
  throw Invalid_input(kind, reason.str(), api_hint);
}

/// Throws the error of a face residual beyond the tolerance (exact: not 0). The advice that names
/// C++ API goes to the hint, which `sma` does not print.
[[noreturn]] inline void throw_residual_error(const char* caller, std::size_t face_index, double residual,
                                              bool exact)
{
  throw_input_error_with_hint(
      Error_kind::bad_parameter,
      std::string(exact ? "" : "use an exact constructions kernel, or raise relative_tolerance; ") +
          "for smoothed or rounded barycenters use least_squares_reconstruction",
      caller, ": the points are not the barycenters of ", "a triangle mesh with this connectivity: at face ",
      face_index, ", |3 b - (x_u + x_v + x_w)| = ", residual, " after reconstruction",
      exact ? " (exact arithmetic: it must be 0)" : "", ", i.e. relations (1.1)/(1.2) of ",
      "Proposition 3 fail around its vertices",
      exact ? "" : ", or the rounding errors of the doubles were amplified along the propagation");
}

/// The validation of a reconstruction with doubles, after the propagation: throws at the first
/// face whose residual is NaN, or at the face of largest residual when it exceeds
/// `relative_tolerance` times the diagonal of the barycenters' box. `diagonal` is that diagonal
/// when `diagonal_is_exact`, else a lower bound of it; `box_diagonal()` computes it exactly,
/// called only when the bound does not already accept.
template <class BoxDiagonal>
void check_largest_residual(double max_residual, std::size_t worst_face, bool nan_seen, std::size_t nan_face,
                            double diagonal, bool diagonal_is_exact, double relative_tolerance,
                            const BoxDiagonal& box_diagonal, const char* caller)
{
  if (nan_seen)
    throw_residual_error(caller, nan_face, std::numeric_limits<double>::quiet_NaN(), false);
  auto within_tolerance = [&] { return max_residual <= relative_tolerance * diagonal; };
  if (!within_tolerance() && !diagonal_is_exact)
    diagonal = box_diagonal();
  if (!within_tolerance())
    throw_residual_error(caller, worst_face, max_residual, false);
}

/// What every step of the propagation reads and updates, gathered so that the sweep's hot loop
/// can work on a copy held in registers (see `linear_reconstruction()`): the positions and their
/// flags through plain pointers, the counters and the largest residual as values.
template <class Vector>
struct Propagation_state
{
  Vector* P = nullptr;             // positions, by vertex index
  std::uint32_t* known = nullptr;  // 1 once the position is known
  std::size_t steps = 0;           // faces solved
  std::size_t checked_faces = 0;   // faces reached with three known vertices
  // with doubles: the largest squared residual and its face, and the first face whose residual
  // is NaN (which no comparison would catch)
  double max_squared_residual = 0;
  std::size_t worst_face = 0, nan_face = 0;
  bool nan_seen = false;
};

/// The big integers of the symbolic start once 64 bits overflow: Boost's header-only cpp_int,
/// so that the header does not depend on which big-integer library CGAL was configured with (the
/// case is rare and its cost is the component's propagation, not the integers' speed).
using Big_integer = boost::multiprecision::cpp_int;

/// The coefficients (a, c) of a vertex P + a S + c T of the symbolic start (see the top of this
/// file), in 64 bits (overflow detected, see `add_coefficients()`) or as `Big_integer`s.
template <class Coefficient>
struct Symbolic_coefficients
{
  Coefficient a = 0, c = 0;
  bool is_zero() const { return a == 0 && c == 0; }
};

/// s = x + y; false when the sum overflows 64 bits or is INT64_MIN (whose negation, the next
/// step of (1.3), would overflow). Big integers never overflow.
inline bool add_coefficients(std::int64_t x, std::int64_t y, std::int64_t& s)
{
  return !__builtin_add_overflow(x, y, &s) && s != (std::numeric_limits<std::int64_t>::min)();
}
inline bool add_coefficients(const Big_integer& x, const Big_integer& y, Big_integer& s)
{
  s = x + y;
  return true;
}

/// a1 c2 != a2 c1, decided exactly (in 128 bits for 64-bit coefficients).
inline bool independent(std::int64_t a1, std::int64_t c1, std::int64_t a2, std::int64_t c2)
{
  return __int128(a1) * c2 != __int128(a2) * c1;
}
inline bool independent(const Big_integer& a1, const Big_integer& c1, const Big_integer& a2, const Big_integer& c2)
{
  return a1 * c2 != a2 * c1;
}

/// The number of bits of |x|.
inline std::size_t bit_length(std::int64_t x)
{
  const std::uint64_t m = x < 0 ? std::uint64_t(0) - std::uint64_t(x) : std::uint64_t(x);
  return m == 0 ? 0 : std::size_t(64 - __builtin_clzll(m));
}
inline std::size_t bit_length(const Big_integer& x)
{
  return x == 0 ? 0 : std::size_t(boost::multiprecision::msb(boost::multiprecision::abs(x))) + 1;
}

/// x in the number type FT (exactly when FT is exact, and for |x| < 2^53 in doubles).
template <class FT>
FT to_number(std::int64_t x)
{
  return FT(x);
}
/// A big integer by 32-bit digits (Horner), which needs nothing of FT but FT(double) and its
/// ring operations: exact with an exact FT.
template <class FT>
FT to_number(const Big_integer& x)
{
  std::vector<std::uint32_t> digits; // most significant first
  const Big_integer magnitude = boost::multiprecision::abs(x);
  boost::multiprecision::export_bits(magnitude, std::back_inserter(digits), 32);
  const FT base(4294967296.0);
  FT r(0);
  for (const std::uint32_t d : digits)
    r = r * base + FT(double(d));
  return x < 0 ? FT(-r) : r;
}

/// What the symbolic start found on one component.
struct Symbolic_outcome
{
  enum Status {
    fixed,          ///< two independent equations fixed S and T
    overflow,       ///< a 64-bit coefficient overflowed (run again with big integers)
    underdetermined ///< fewer than two independent equations on the whole component
  };
  Status status = fixed;
  int dimension = 0;                // of the family of solutions, when underdetermined
  std::size_t face = 0;             // the face of the overflow, or of the second equation
  std::size_t faces = 0;            // faces of the component
  std::size_t symbolic_faces = 0;   // faces solved before S and T were fixed
  std::size_t coefficient_bits = 0; // bit length of the largest coefficient until then
};

/// The symbolic start on the component of face `start` (no vertex of it known yet), grown
/// breadth-first over `flat`: corners 0 and 2 of `start` are S and T, every vertex found by (1.3)
/// is P + a S + c T, and a face reached with its three vertices known whose coefficients do not
/// cancel gives an equation A S + C T = R. As soon as an equation independent of the first one
/// comes, the two fix S and T (plus `noise`); the points known so far get P + a S + c T, the
/// equations met so far become residual checks, and the rest of the component is grown by the
/// plain (1.3) step `solve(f)`. Faces whose coefficients cancel are checked by
/// `check_residual(R, f)` at once.
///
/// Why not hold S and T symbolic to the end: the coefficients keep the three values (1, 0),
/// (0, 1), (-1, -1) as long as every face passed on is a face solved by (1.3) (its coefficients
/// sum to 0, so the vertex across an edge gets the value of the vertex left behind); only from
/// a face whose coefficients do not cancel, an equation, do they grow, by at most a factor 2 per
/// face of the breadth-first order. Fixing S and T at the second independent equation stops
/// this early: on the Loop-subdivided meshes of the tests the coefficients stay below 2^63, and
/// the points are not sums of huge terms that cancel (which with doubles lose every digit).
///
/// Bound: the coefficients of the corners of a face at breadth-first depth d (the start face at
/// depth 0) are at most 2^(d+1) in absolute value (induction: the known corners of a face are
/// those of the face it was reached from, and |a_u| <= |a_p| + |a_q|), those of an equation at
/// most 3 2^(d+1): at most d + 3 bits, and d is less than the n faces of the component. The
/// symbolic phase lasts until the second independent equation; with exact numbers the points P
/// of that phase have about as many bits more than the barycenters.
template <class FT, class Coefficient, class Vector, class B, class Solve, class CheckResidual>
Symbolic_outcome grow_symbolic_component(const Flat_triangles& flat, const B& b, std::uint32_t start,
                                         Propagation_state<Vector>& st, Flags& visited,
                                         std::vector<std::uint32_t>& queue,
                                         std::vector<Symbolic_coefficients<Coefficient>>& sym, const Vector& noise,
                                         const Solve& solve, const CheckResidual& check_residual)
{
  using Coefficients = Symbolic_coefficients<Coefficient>;
  struct Equation { Coefficient A, C; Vector R; std::uint32_t face; };
  std::vector<Equation> equations;
  Symbolic_outcome out;
  bool is_fixed = false, overflowed = false;
  const std::size_t begin = queue.size();
  {
    const std::uint32_t* c = flat.faces[start].corner;
    sym[c[0]] = {1, 0};
    sym[c[2]] = {0, 1};
    st.P[c[0]] = st.P[c[2]] = Vector(CGAL::NULL_VECTOR);
    st.known[c[0]] = st.known[c[2]] = 1;
  }
  auto note_bits = [&](const Coefficients& k) {
    out.coefficient_bits = (std::max)(out.coefficient_bits, (std::max)(bit_length(k.a), bit_length(k.c)));
  };
  // S and T from equations e and g; then the points known so far, and the equations met so far
  auto fix = [&](const Equation& e, const Equation& g) {
    const FT A1 = to_number<FT>(e.A), C1 = to_number<FT>(e.C), A2 = to_number<FT>(g.A), C2 = to_number<FT>(g.C);
    const FT det = A1 * C2 - A2 * C1;
    const Vector S = (e.R * C2 - g.R * C1) / det + noise;
    const Vector T = (g.R * A1 - e.R * A2) / det + noise;
    for (std::size_t q = begin; q < queue.size(); ++q)
      for (const std::uint32_t u : flat.faces[queue[q]].corner) {
        Coefficients& k = sym[u];
        if (!k.is_zero()) { // reset: an unknown vertex has 0, for the next component
          st.P[u] = st.P[u] + S * to_number<FT>(k.a) + T * to_number<FT>(k.c);
          k = Coefficients();
        }
      }
    for (const Equation& eq : equations)
      check_residual(eq.R - S * to_number<FT>(eq.A) - T * to_number<FT>(eq.C), eq.face);
    equations.clear();
    is_fixed = true;
  };
  // a face whose three corners are known: an equation, or a residual check
  auto closing_face = [&](std::uint32_t f, const Vector& b3, const std::uint32_t* c) {
    Coefficients K, s;
    if (!add_coefficients(sym[c[0]].a, sym[c[1]].a, s.a) || !add_coefficients(s.a, sym[c[2]].a, K.a) ||
        !add_coefficients(sym[c[0]].c, sym[c[1]].c, s.c) || !add_coefficients(s.c, sym[c[2]].c, K.c))
      return false;
    const Vector R = b3 - st.P[c[0]] - st.P[c[1]] - st.P[c[2]];
    if (K.is_zero()) {
      check_residual(R, f);
      return true;
    }
    note_bits(K);
    equations.push_back({K.a, K.c, R, f});
    const Equation& e = equations.front();
    if (equations.size() > 1 && independent(e.A, e.C, K.a, K.c)) {
      out.face = f;
      fix(e, equations.back());
    }
    return true;
  };
  // (1.3) at face f: corner u is unknown, p and q (the next corners) are known
  auto new_vertex = [&](const Vector& b3, const std::uint32_t* c, int u) {
    const std::uint32_t iu = c[u], p = c[(u + 1) % 3], q = c[(u + 2) % 3];
    Coefficients K;
    if (!add_coefficients(sym[p].a, sym[q].a, K.a) || !add_coefficients(sym[p].c, sym[q].c, K.c))
      return false;
    st.P[iu] = b3 - st.P[p] - st.P[q];
    st.known[iu] = 1;
    sym[iu] = {-K.a, -K.c};
    note_bits(K);
    return true;
  };
  auto step = [&](std::uint32_t f) {
    if (overflowed)
      return;
    if (is_fixed) {
      solve(f);
      return;
    }
    const std::uint32_t* c = flat.faces[f].corner;
    const Vector b3 = b(f) * 3;
    const bool k0 = st.known[c[0]] != 0, k1 = st.known[c[1]] != 0, k2 = st.known[c[2]] != 0;
    // reached across an edge of a solved face (or the start face): two corners at least are known
    const bool ok = k0 && k1 && k2 ? closing_face(f, b3, c) : new_vertex(b3, c, k0 && k1 ? 2 : k1 && k2 ? 0 : 1);
    if (!ok) {
      overflowed = true;
      out.face = f;
      return;
    }
    ++st.steps;
    ++out.symbolic_faces;
  };
  out.faces = visit_breadth_first(flat, start, visited, queue, step);
  if (overflowed) {
    out.status = Symbolic_outcome::overflow;
  } else if (!is_fixed) {
    out.status = Symbolic_outcome::underdetermined;
    out.dimension = equations.empty() ? 2 : 1;
  }
  return out;
}

/// Undoes the growth of a component from position `begin` of `queue`: its faces are no longer
/// visited, its vertices no longer known and their coefficients 0.
template <class Coefficient>
void forget_component(const Flat_triangles& flat, std::size_t begin, Flags& visited, std::vector<std::uint32_t>& queue,
                      std::uint32_t* known, std::vector<Symbolic_coefficients<Coefficient>>& sym)
{
  for (std::size_t q = begin; q < queue.size(); ++q) {
    visited.reset(queue[q]);
    for (const std::uint32_t u : flat.faces[queue[q]].corner) {
      known[u] = 0;
      sym[u] = Symbolic_coefficients<Coefficient>();
    }
  }
  queue.resize(begin);
}

/// Reconstructs the vertex positions of `tm` from `barycenter(f)` and writes them with
/// `set_point(v, Vector)` (position vector from the origin).
/// `relative_tolerance` is relative to the diagonal of the bounding box of the barycenters
/// (ignored with an exact number type: there the residual must be 0); `validate` false skips the
/// consistency check (noise studies); `start_noise` is added to the three coordinates of the two
/// start vertices of every component (Section 1.3.3).
///
/// Propagation order and cost. The first component with an edge of odd interior vertices (for
/// a connected mesh, the mesh) is solved during one sweep over `faces(tm)`: each face is solved
/// as soon as the sweep finds two of its vertices known, and a face already passed that becomes
/// solvable (it shares an edge with a face just solved) is solved at once, through a stack. A
/// mesh's face order is usually spatially coherent, so the sweep reads the mesh and the points
/// almost sequentially, like one pass over the faces; any order is correct, and the stack keeps
/// every face solved exactly once. The residual check against the tolerance is decided after the
/// sweep, before any point is written: it reports the face of largest residual. The tolerance is
/// relative to the diagonal of the barycenters' bounding box, which the sweep does not compute
/// (its minima and maxima were 15% of the time of a 10K-face sweep): the distance between the
/// barycenters of the first and the last face swept is a lower bound of it (see
/// `Bounding_box::distance_bound()`), and the largest residual is compared with the tolerance
/// relative to that first; only when it exceeds it is the box computed, in a second pass, for
/// the exact decision. Either way the decision is the one against the box. Faces left (other
/// components, symbolic starts) are then read into a flat array (`read_flat_triangles`) and grown
/// breadth-first over it. With exact arithmetic the order does not matter; in doubles it decides
/// how the rounding errors propagate. The points are written in one pass over the vertices.
///
/// What one face of the sweep costs (it is memory-bound; measured in benchmark/bench_duality):
/// its corners (halfedge, next, target), its barycenter, three known flags, and (1.3) or the
/// residual; neighbours are looked at only while some passed face waits (`pending`), the case
/// (which corner is new) is a predicted branch, the flags are 32-bit (char stores would make the
/// compiler reload everything), and a non-finite barycenter is looked for only when the running
/// sum of the coordinates is not finite. None of this changes the order of the faces or of the
/// operations (3 b - x_p - x_q, p and q the corners after u): not a bit of the result.
template <class GeomTraits, class TriangleMesh, class Barycenter, class FaceIndexMap, class VertexIndexMap>
class Linear_reconstructor
{
  using Vector = typename GeomTraits::Vector_3;
  using FT = typename GeomTraits::FT;
  static constexpr bool exact = is_exact_number_type<FT>();
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using State = Propagation_state<Vector>;

public:
  Linear_reconstructor(const TriangleMesh& tm, const Barycenter& barycenter, const FaceIndexMap& fim,
                       const VertexIndexMap& vim, double relative_tolerance, bool validate, double start_noise,
                       const char* caller)
    : tm_(tm), barycenter_(barycenter), fim_(fim), vim_(vim), relative_tolerance_(relative_tolerance),
      validate_(validate), noise_(start_noise, start_noise, start_noise), caller_(caller),
      nv_((check_indices_fit(tm, caller), num_vertices(tm))), nf_(std::uint32_t(num_faces(tm))),
      // Not set to 0 first (the default constructor of a vector of doubles leaves it as it is):
      // only known positions are read, and a vertex in no face (the public calls reject them) gets 0.
      P_(nv_), known_(nv_, 0), visited_(nf_)
  {
    state_.P = P_.data();
    state_.known = known_.data();
  }

  // The whole reconstruction: the starts and propagations of every component, the validation,
  // then the points written by `set_point(v, Vector)`.
  template <class SetPoint>
  Linear_reconstruction_stats run(const SetPoint& set_point)
  {
    start_first_component();
    if (state_.steps < nf_) {
      diagonal_ = read_flat_triangles(tm_, barycenter_, fim_, vim_, flat_, face_of_, caller_);
      diagonal_is_exact_ = true;
    }
    start_odd_edge_components();
    start_symbolic_components();
    validate_residuals();
    for (auto v : vertices(tm_)) {
      const std::size_t i = get(vim_, v);
      set_point(v, known_[i] ? P_[i] : Vector(CGAL::NULL_VECTOR));
    }
    return stats_;
  }

private:
  // the barycenter of flat face f, as a vector
  Vector b(std::uint32_t f) const { return barycenter_(face_of_[f]) - CGAL::ORIGIN; }

  // With doubles the tolerance needs the diagonal, known after the sweep: the largest residual
  // (and a NaN, which no comparison would catch) is kept and judged at the end. The squared
  // residuals are compared, so that no square root is taken per face: sqrt is monotone and
  // correctly rounded, hence sqrt of the largest square is the largest residual, bit for bit.
  void check_residual(State& st, const Vector& R, std::size_t face_index)
  {
    ++st.checked_faces;
    if constexpr (exact) {
      if (R != CGAL::NULL_VECTOR) {
        const double r = std::sqrt(CGAL::to_double(R.squared_length()));
        stats_.max_face_residual = (std::max)(stats_.max_face_residual, r);
        if (validate_)
          throw_residual_error(caller_, face_index, r, exact);
      }
    } else {
      const double r2 = CGAL::to_double(R.squared_length());
      if (!(r2 <= st.max_squared_residual)) { // larger, or NaN: one predicted branch for both
        if (r2 > st.max_squared_residual) {
          st.max_squared_residual = r2;
          st.worst_face = face_index;
        } else if (!st.nan_seen) {
          st.nan_seen = true;
          st.nan_face = face_index;
        }
      }
    }
  }

  // (1.3) at a face: its corner u is unknown, p and q (the next corners) are known.
  static void new_vertex(State& st, const Vector& b3, std::uint32_t u, std::uint32_t p, std::uint32_t q)
  {
    st.P[u] = b3 - st.P[p] - st.P[q];
    st.known[u] = 1;
  }

  // One step at face f of corners c[0..2] and barycenter bf: (1.3) gives the unknown corner when
  // two are known, or the face is closing (a consistency check) when the three are; false
  // (nothing done) when fewer than two are known. One branch per case, rather than a corner index
  // computed from the flags: the sequence of cases follows the mesh and is predicted, so that the
  // loads of the next faces need not wait for the flags written by this one (a measured 15% per face).
  bool solve(State& st, std::uint32_t f, const std::uint32_t* c, const Vector& bf)
  {
    const bool k0 = st.known[c[0]] != 0, k1 = st.known[c[1]] != 0, k2 = st.known[c[2]] != 0;
    if (k0 && k1) {
      if (k2)
        check_residual(st, bf * 3 - st.P[c[0]] - st.P[c[1]] - st.P[c[2]], f);
      else
        new_vertex(st, bf * 3, c[2], c[0], c[1]);
    } else if (k1 && k2) {
      new_vertex(st, bf * 3, c[0], c[1], c[2]);
    } else if (k2 && k0) {
      new_vertex(st, bf * 3, c[1], c[2], c[0]);
    } else {
      return false;
    }
    ++st.steps;
    return true;
  }

  // one face reached across an edge of a solved face: two known vertices
  void solve_reached(std::uint32_t f) { solve(state_, f, flat_.faces[f].corner, b(f)); }

  // Grows breadth-first from face `start` (whose vertices include the two known start vertices)
  // over the faces reachable across edges, appending them to `queue_`; returns their number.
  std::size_t grow_breadth_first(std::uint32_t start)
  {
    return visit_breadth_first(flat_, start, visited_, queue_, [this](std::uint32_t f) { solve_reached(f); });
  }

  // the corners of face f by vertex index; returned by value, so that they stay in registers
  std::array<std::uint32_t, 3> corners(face_descriptor f) const
  {
    const auto h0 = halfedge(f, tm_), h1 = next(h0, tm_);
    return std::array<std::uint32_t, 3>{{std::uint32_t(get(vim_, target(h0, tm_))),
                                         std::uint32_t(get(vim_, target(h1, tm_))),
                                         std::uint32_t(get(vim_, target(next(h1, tm_), tm_)))}};
  }

  // The sweep described above, from the known start vertices of the first (1.4) component; it
  // also checks the barycenters and bounds the diagonal of their box. Returns the faces solved.
  // `deferred` marks the faces passed with fewer than two known vertices and not solved yet,
  // `pending` counts them: while it is 0 (on a mesh whose face order is coherent, almost always),
  // no face has to look at its neighbours. After the sweep, the faces visited are the others.
  std::size_t sweep()
  {
    Flags deferred(nf_);
    std::size_t pending = 0;
    std::vector<face_descriptor> stack;
    Coordinate_sum sum;
    auto collect_deferred_neighbours = [&](face_descriptor f) {
      if (pending == 0)
        return;
      for (auto h : CGAL::halfedges_around_face(halfedge(f, tm_), tm_)) {
        const auto o = opposite(h, tm_);
        if (is_border(o, tm_))
          continue;
        const auto g = face(o, tm_);
        if (deferred[get(fim_, g)]) // not solved: solving clears the mark
          stack.push_back(g);
      }
    };
    // One face of the sweep outside the hot loop: solved, then the faces it makes solvable; or
    // deferred, when fewer than two of its vertices are known.
    auto slow_step = [&](face_descriptor f) {
      const std::uint32_t i = std::uint32_t(get(fim_, f));
      const auto bf = barycenter_(f);
      sum.add(bf);
      if (!solve(state_, i, corners(f).data(), bf - CGAL::ORIGIN)) {
        deferred.set(i);
        ++pending;
        return;
      }
      collect_deferred_neighbours(f);
      while (!stack.empty()) {
        const face_descriptor g = stack.back();
        stack.pop_back();
        const std::uint32_t j = std::uint32_t(get(fim_, g));
        if (!deferred[j]) // pushed more than once, solved already
          continue;
        deferred.reset(j);
        --pending;
        // across an edge of a solved face: two known vertices
        solve(state_, j, corners(g).data(), barycenter_(g) - CGAL::ORIGIN);
        collect_deferred_neighbours(g);
      }
    };
    const auto face_range = faces(tm_);
    const auto end = face_range.end();
    face_descriptor last = *face_range.begin();
    for (auto it = face_range.begin(); it != end;) {
      // The hot loop, while no passed face waits (on a coherent face order, almost always): it
      // calls nothing out of line and works on copies of the state and the sum, so that the
      // compiler keeps them and the arrays' addresses in registers (with a call or a store to
      // the captured state in the loop, it reloaded them at every face). It stops at the first
      // face it cannot solve, which the slow steps defer.
      State st = state_;
      Coordinate_sum hot_sum = sum;
      for (; it != end; ++it) {
        const auto f = *it;
        const auto bf = barycenter_(f);
        const auto c = corners(f);
        if (!solve(st, std::uint32_t(get(fim_, f)), c.data(), bf - CGAL::ORIGIN))
          break;
        hot_sum.add(bf);
        last = f;
      }
      state_ = st;
      sum = hot_sum;
      if (it == end)
        break;
      do {
        last = *it;
        slow_step(*it++);
      } while (pending != 0 && it != end);
    }
    if (pending != 0) // faces of other components are left
      for (std::uint32_t j = 0; j < nf_; ++j)
        if (!deferred[j])
          visited_.set(j);
    if (sum.may_have_non_finite()) { // throws at the first culprit, if any; else the sum overflowed
      diagonal_ = barycenter_box_diagonal(tm_, barycenter_, fim_, caller_);
      diagonal_is_exact_ = true;
    } else {
      diagonal_ = Bounding_box::distance_bound(barycenter_(*face_range.begin()), barycenter_(last));
    }
    return state_.steps;
  }

  // (1.4) on an edge from w to v of odd interior vertices, alpha and beta being the alternating
  // sums around v (valence n1) and w (valence n2)
  Component_start start_on_odd_edge(std::uint32_t iv, std::uint32_t iw, const Vector& alpha, std::size_t n1,
                                    const Vector& beta, std::size_t n2)
  {
    P_[iw] = alpha * 2 - beta + noise_;
    P_[iv] = beta * 2 - alpha + noise_;
    known_[iv] = known_[iw] = 1;
    Component_start s;
    s.method = Start_method::odd_valence_edge;
    s.v = iv; s.w = iw; s.valence_v = n1; s.valence_w = n2;
    return s;
  }

  // The first start by (1.4), found on the mesh (valences by walking the rings), then the sweep.
  void start_first_component()
  {
    auto odd_interior = [&](auto v) { return !CGAL::is_border(v, tm_) && degree(v, tm_) % 2 == 1; };
    for (auto f : faces(tm_)) {
      for (auto h : CGAL::halfedges_around_face(halfedge(f, tm_), tm_)) {
        if (!odd_interior(target(h, tm_)) || !odd_interior(source(h, tm_)))
          continue;
        const std::uint32_t iv = std::uint32_t(get(vim_, target(h, tm_)));
        const std::uint32_t iw = std::uint32_t(get(vim_, source(h, tm_)));
        std::size_t n1 = 0, n2 = 0;
        const Vector alpha = alternating_barycenter_sum<Vector>(h, tm_, barycenter_, n1);
        const Vector beta = alternating_barycenter_sum<Vector>(opposite(h, tm_), tm_, barycenter_, n2);
        Component_start s = start_on_odd_edge(iv, iw, alpha, n1, beta, n2);
        s.faces = sweep();
        stats_.starts.push_back(s);
        return;
      }
    }
  }

  // The thesis's start, (1.4), on each component left that has an edge of odd interior vertices.
  void start_odd_edge_components()
  {
    const auto bf = [this](std::uint32_t f) { return b(f); };
    for (std::uint32_t fi = 0; fi < nf_ && state_.steps < nf_; ++fi) { // stops when all are solved
      if (visited_[fi])
        continue;
      for (int k = 0; k < 3; ++k) {
        const int kw = (k + 2) % 3;
        if (!flat_.odd_interior(fi, k) || !flat_.odd_interior(fi, kw))
          continue;
        // edge k runs from w to v; around w the ring starts from the face across it
        const std::uint32_t iv = flat_.faces[fi].corner[k], iw = flat_.faces[fi].corner[kw];
        std::size_t n1 = 0, n2 = 0;
        const Vector alpha = alternating_sum_around_corner<Vector>(flat_, bf, fi, k, n1);
        const std::uint32_t g = flat_.faces[fi].across[k];
        const Vector beta = alternating_sum_around_corner<Vector>(flat_, bf, g, flat_.corner_of(g, iw), n2);
        Component_start s = start_on_odd_edge(iv, iw, alpha, n1, beta, n2);
        s.faces = grow_breadth_first(fi);
        stats_.starts.push_back(s);
        break;
      }
    }
  }

  // The symbolic start on the components left: 64-bit coefficients first; where they overflow,
  // the component is grown again with big integers.
  void start_symbolic_components()
  {
    const auto bf = [this](std::uint32_t f) { return b(f); };
    const auto reached = [this](std::uint32_t f) { solve_reached(f); };
    const auto check_symbolic = [this](const Vector& R, std::size_t face_index) {
      check_residual(state_, R, face_index);
    };
    for (std::uint32_t fi = 0; fi < nf_ && state_.steps < nf_; ++fi) { // stops when all are solved
      if (visited_[fi])
        continue;
      sym_.resize(nv_);
      const std::size_t begin = queue_.size();
      const State before = state_;
      const double residual_before = stats_.max_face_residual;
      Symbolic_outcome r = grow_symbolic_component<FT>(flat_, bf, fi, state_, visited_, queue_, sym_, noise_,
                                                       reached, check_symbolic);
      const bool big = r.status == Symbolic_outcome::overflow;
      if (big) {
        forget_component(flat_, begin, visited_, queue_, known_.data(), sym_);
        state_ = before;
        stats_.max_face_residual = residual_before;
        big_sym_.resize(nv_);
        r = grow_symbolic_component<FT>(flat_, bf, fi, state_, visited_, queue_, big_sym_, noise_, reached,
                                        check_symbolic);
      }
      Component_start s;
      s.method = Start_method::symbolic;
      s.v = flat_.faces[fi].corner[0]; s.w = flat_.faces[fi].corner[2];
      s.valence_v = flat_.valence(fi, 0); s.valence_w = flat_.valence(fi, 2);
      s.faces = r.faces;
      s.symbolic_faces = r.symbolic_faces;
      s.coefficient_bits = r.coefficient_bits;
      s.big_integers = big;
      stats_.starts.push_back(s);
      check_symbolic_outcome(r, fi);
    }
  }

  // Throws when the symbolic start of the component of face `fi` left a family of solutions, or
  // needed coefficients too large for doubles.
  void check_symbolic_outcome(const Symbolic_outcome& r, std::uint32_t fi) const
  {
    if (r.status == Symbolic_outcome::underdetermined)
      throw_input_error(Error_kind::wrong_topology, caller_, ": the barycenters do not determine ",
                        "the mesh: the component of face ", fi, " has no edge of two interior ",
                        "vertices of odd valence, and its face equations N_FV M = B leave a ",
                        r.dimension, "-dimensional family of solutions",
                        r.dimension == 2 ? " (every interior vertex has even valence: the mesh is 3-colourable "
                                           "and adding (s, t, -s-t) to the three colour classes keeps "
                                           "every barycenter)"
                                         : " (a pattern of values summing to 0 on every face exists)",
                        "; Proposition 3 needs two adjacent interior vertices of odd valence");
    // With doubles a coefficient beyond 2^53 is not even representable, and the points are sums
    // of terms that large which cancel: no digit of the result would be right.
    if (!exact && r.coefficient_bits > std::size_t(std::numeric_limits<double>::digits))
      throw_input_error_with_hint(
          Error_kind::wrong_topology,
          "use an exact constructions kernel (CGAL::Exact_predicates_exact_constructions_kernel), with "
          "which the same barycenters give the points exactly",
          caller_, ": the component of face ", fi, " has no edge of two interior vertices of odd ",
          "valence, and the symbolic start, whose two unknown vertices are fixed by the first two ",
          "independent face equations (at face ", r.face, ", after ", r.symbolic_faces, " faces), needs ",
          "integer coefficients of ", r.coefficient_bits, " bits until then: with doubles the rounding errors ",
          "are amplified about 2^", r.coefficient_bits, " times, so the reconstruction would be meaningless");
  }

  // The statistics, and with doubles the decision on the largest residual against the tolerance.
  void validate_residuals()
  {
    stats_.steps = state_.steps;
    stats_.checked_faces = state_.checked_faces;
    if constexpr (!exact)
      stats_.max_face_residual = std::sqrt(state_.max_squared_residual);
    if (validate_ && !exact)
      check_largest_residual(stats_.max_face_residual, state_.worst_face, state_.nan_seen, state_.nan_face,
                             diagonal_, diagonal_is_exact_, relative_tolerance_,
                             [&] { return barycenter_box_diagonal(tm_, barycenter_, fim_, caller_); }, caller_);
  }

  const TriangleMesh& tm_;
  const Barycenter& barycenter_;
  const FaceIndexMap& fim_;
  const VertexIndexMap& vim_;
  const double relative_tolerance_;
  const bool validate_;
  const Vector noise_;
  const char* const caller_;
  const std::size_t nv_;
  const std::uint32_t nf_;
  Flat_triangles flat_; // read only when faces are left after the sweep
  std::vector<face_descriptor> face_of_;
  // the diagonal of the barycenters' box, or a lower bound of it (see above)
  double diagonal_ = 0;
  bool diagonal_is_exact_ = false;
  std::vector<Vector> P_;
  // of the symbolic start, allocated for the first symbolic component only (64-bit, then big
  // integers for a component where 64 bits overflow)
  std::vector<Symbolic_coefficients<std::int64_t>> sym_;
  std::vector<Symbolic_coefficients<Big_integer>> big_sym_;
  // uint32 rather than char flags: a char store may alias any object, so that the compiler would
  // reload the positions and the mesh's arrays after each one in the hot loop
  std::vector<std::uint32_t> known_;
  State state_;
  Flags visited_;
  std::vector<std::uint32_t> queue_; // faces of the components grown breadth-first
  Linear_reconstruction_stats stats_;
};

/// The reconstruction described above (see `Linear_reconstructor`), writing the points with
/// `set_point(v, Vector)`.
template <class GeomTraits, class TriangleMesh, class Barycenter, class FaceIndexMap,
          class VertexIndexMap, class SetPoint>
Linear_reconstruction_stats
linear_reconstruction(const TriangleMesh& tm, const Barycenter& barycenter,
                      const FaceIndexMap& fim, const VertexIndexMap& vim, const SetPoint& set_point,
                      double relative_tolerance, bool validate, double start_noise, const char* caller)
{
  return Linear_reconstructor<GeomTraits, TriangleMesh, Barycenter, FaceIndexMap, VertexIndexMap>(
             tm, barycenter, fim, vim, relative_tolerance, validate, start_noise, caller)
      .run(set_point);
}

} // namespace duality
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_DUALITY_LINEAR_RECONSTRUCTION_H
