// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_PROGRESS_H
#define CGAL_SURFACE_MESH_ANALYSIS_PROGRESS_H

/// \file progress.h
/// Progress reporting and cancellation for the long operations of the package.
///
/// A long operation takes its progress callback through CGAL's `callback` named parameter
/// (`CGAL::parameters::callback(f)`, as Point_set_processing does): a callable
/// `bool(double fraction)` that receives the fraction of the work done, in [0, 1] and never
/// decreasing, and returns `false` to cancel. A cancelled operation throws `Operation_cancelled`
/// and leaves its input untouched (outputs may be partially written, as documented by each
/// function). Without the parameter nothing is reported; the cost is one branch per step. A
/// function made of stages reports them in turn as parts of [0, 1]; the stages it runs
/// through other public functions of the package do not call the callback unless it says so.

#include <CGAL/Surface_mesh_analysis/Exception.h>

#include <CGAL/Named_function_parameters.h>

#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

namespace CGAL {
namespace Surface_mesh_analysis {

/// The callback of a long operation: receives the fraction done, returns `false` to cancel.
using Progress_callback = std::function<bool(double fraction)>;

/// Thrown by a long operation whose progress callback returned `false`.
class Operation_cancelled : public Exception
{
public:
  /// Builds the exception for the operation named `operation`.
  /// \param operation the name of the cancelled operation
  explicit Operation_cancelled(const std::string& operation)
    : Exception(operation + ": cancelled by the progress callback")
  {}
};

namespace internal {

// The `callback` named parameter of `np`; empty when it is not given.
template <class NamedParameters>
Progress_callback progress_callback(const NamedParameters& np)
{
  return parameters::choose_parameter<Progress_callback>(parameters::get_parameter(np, internal_np::callback));
}

// `callback` with its fractions mapped onto [begin, end] of the caller's; empty when it is.
inline Progress_callback rescaled(const Progress_callback& callback, double begin, double end)
{
  if (!callback)
    return Progress_callback();
  return [callback, begin, end](double f) { return callback(begin + (end - begin) * f); };
}

// `np` with an empty `callback` in front of the user's: for a stage that must not report.
template <class NamedParameters>
auto without_callback(const NamedParameters& np)
{
  return np.callback(Progress_callback());
}

// Counts units of work done (from any thread) and calls the user's callback each time another
// 1/steps of the total is reached, so the callback costs nothing measurable in inner loops.
// The callback itself runs under a mutex: users need not make it thread-safe.
class Progress_reporter
{
public:
  Progress_reporter(Progress_callback callback, std::size_t total_work,
                    std::string operation, std::size_t steps = 200)
      : callback_(std::move(callback)), total_(total_work == 0 ? 1 : total_work),
      stride_(total_ / steps == 0 ? 1 : total_ / steps), operation_(std::move(operation))
  {}

  // Records `units` more units of work done; throws Operation_cancelled on a `false` reply.
  void advance(std::size_t units = 1)
  {
    if (!callback_) return;
    const std::size_t before = done_.fetch_add(units, std::memory_order_relaxed);
    const std::size_t after = before + units;
    if (before / stride_ != after / stride_ || after >= total_) report(after);
  }

  // Reports completion (fraction 1); throws Operation_cancelled on a `false` reply.
  void finish() { if (callback_) report(total_); }

  // True once the callback has asked to stop: parallel loops poll it to stop early.
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

  // Throws Operation_cancelled if the callback has asked to stop (for loops that poll).
  void throw_if_cancelled() const
  {
    if (cancelled()) throw Operation_cancelled(operation_);
  }

private:
  void report(std::size_t done)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double fraction = done >= total_ ? 1.0 : double(done) / double(total_);
    if (fraction < last_fraction_) return;  // never report backwards
    last_fraction_ = fraction;
    if (!cancelled_ && !callback_(fraction)) cancelled_ = true;
    if (cancelled_) throw Operation_cancelled(operation_);
  }

  const Progress_callback callback_;
  const std::size_t total_;
  const std::size_t stride_;
  const std::string operation_;
  std::atomic<std::size_t> done_{0};
  std::atomic<bool> cancelled_{false};
  std::mutex mutex_;
  double last_fraction_ = 0.0;
};

} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_PROGRESS_H
