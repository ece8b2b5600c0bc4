// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_EXCEPTION_H
#define CGAL_SURFACE_MESH_ANALYSIS_EXCEPTION_H

/// \file Exception.h
/// The base of every exception the package throws, and the one that signals a bug.
///
/// A public function of the package throws only exceptions derived from `Exception`:
/// `Invalid_input` (the input does not meet the function's preconditions),
/// `Operation_cancelled` (the progress callback asked to stop) and `Internal_error` (an invariant
/// of the algorithm failed: a bug to report). Besides these, only what the standard library or
/// CGAL throw for lack of memory (`std::bad_alloc`) can escape.

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Surface_mesh_analysis {

/// The base class of the package's exceptions: `catch (const Exception&)` catches all of them.
class Exception : public std::runtime_error
{
public:
  /// Builds the exception with its message, returned by `what()`.
  /// \param message the message
  explicit Exception(const std::string& message) : std::runtime_error(message) {}
};

/// Thrown when an invariant of an algorithm fails: a bug of the package, never the consequence
/// of an input that passed the function's checks. The message names the function and the
/// invariant.
class Internal_error : public Exception
{
public:
  /// Builds the exception with the name of the failed invariant.
  /// \param message the name of the invariant
  explicit Internal_error(const std::string& message) : Exception(message) {}
};

} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_EXCEPTION_H
