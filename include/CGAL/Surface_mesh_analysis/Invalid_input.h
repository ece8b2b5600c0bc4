// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INVALID_INPUT_H
#define CGAL_SURFACE_MESH_ANALYSIS_INVALID_INPUT_H

/// \file Invalid_input.h
/// The exception of an input that does not meet a function's preconditions, and the enum that
/// classifies it.

#include <CGAL/Surface_mesh_analysis/Exception.h>

#include <string>

namespace CGAL {
namespace Surface_mesh_analysis {

/// What was wrong with an input. `Invalid_input::kind()` returns one of these, so a caller can
/// react to a class of problem without parsing the message.
enum class Error_kind {
  not_triangle_mesh,       ///< a face has more or fewer than three vertices
  non_manifold_vertex,     ///< the faces around a vertex do not form one fan
  non_manifold_edge,       ///< an edge is shared by more than two faces
  not_orientable,          ///< no consistent orientation of the faces exists (a Moebius strip)
  inconsistent_orientation,///< two faces that share an edge traverse it in the same direction
  empty_mesh,              ///< no face
  non_finite_coordinates,  ///< a point has a NaN or infinite coordinate
  degenerate_face,         ///< a face has zero area (its three points are collinear)
  isolated_vertex,         ///< a vertex has no incident face
  invalid_polygon,         ///< a polygon of a soup repeats a vertex or names one that does not exist
  wrong_topology,          ///< the genus, boundary count or connectivity is not what the function needs
  bad_parameter,           ///< an argument is out of range or inconsistent
  unreadable_file          ///< a file is missing, unreadable, truncated or not in a known format
};

/// A short stable name of an `Error_kind`, such as `"non_manifold_edge"` (used in JSON reports).
/// \ingroup PkgSmaTopology
/// \param kind the kind
/// \returns the name
inline const char* to_string(Error_kind kind)
{
  switch (kind) {
    case Error_kind::not_triangle_mesh:        return "not_triangle_mesh";
    case Error_kind::non_manifold_vertex:      return "non_manifold_vertex";
    case Error_kind::non_manifold_edge:        return "non_manifold_edge";
    case Error_kind::not_orientable:           return "not_orientable";
    case Error_kind::inconsistent_orientation: return "inconsistent_orientation";
    case Error_kind::empty_mesh:               return "empty_mesh";
    case Error_kind::non_finite_coordinates:   return "non_finite_coordinates";
    case Error_kind::degenerate_face:          return "degenerate_face";
    case Error_kind::isolated_vertex:          return "isolated_vertex";
    case Error_kind::invalid_polygon:          return "invalid_polygon";
    case Error_kind::wrong_topology:           return "wrong_topology";
    case Error_kind::bad_parameter:            return "bad_parameter";
    case Error_kind::unreadable_file:          return "unreadable_file";
  }
  return "unknown";
}

/// The exception every public function of the package throws when its input does not meet its
/// preconditions. `what()` is a sentence a person understands: what was found, where (element
/// index), and what the function needed.
class Invalid_input : public Exception
{
public:
  /// Builds the exception from its kind and its message.
  /// \param kind the kind of the problem
  /// \param message what was wrong
  Invalid_input(Error_kind kind, const std::string& message)
    : Exception(message), kind_(kind), reason_(message)
  {}

  /// Builds the exception from its kind, the reason, and advice that names this package's C++
  /// API (another function or a parameter to use). `what()` is `reason + "; " + api_hint`; a
  /// program that does not expose the C++ API to its users (such as `sma`) shows `reason()`
  /// and its own advice instead.
  /// \param kind the kind of the problem
  /// \param reason what was wrong
  /// \param api_hint the advice, or an empty string
  Invalid_input(Error_kind kind, const std::string& reason, const std::string& api_hint)
    : Exception(api_hint.empty() ? reason : reason + "; " + api_hint),
      kind_(kind), reason_(reason), api_hint_(api_hint)
  {}

  /// \returns the class of the problem
  Error_kind kind() const noexcept { return kind_; }

  /// \returns what was wrong, without advice naming the C++ API
  const std::string& reason() const noexcept { return reason_; }

  /// \returns advice naming the C++ API, or an empty string
  const std::string& api_hint() const noexcept { return api_hint_; }

  /// The same problem with `prefix` (such as the caller's name or a file's path) before its
  /// reason, its kind and advice kept: what a function rethrows with its context.
  /// \param prefix the text put before the reason
  /// \returns the prefixed exception
  Invalid_input prefixed(const std::string& prefix) const
  {
    return Invalid_input(kind_, prefix + reason_, api_hint_);
  }

private:
  Error_kind kind_;
  std::string reason_;
  std::string api_hint_;
};

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INVALID_INPUT_H
