// The little the benchmarks share (doc/pages/developer.md: Tests): command-line settings, a best-of-N
// steady_clock timer, the path of CGAL's meshes, and the table every benchmark prints, one row
// per case: case, size, ours_ms, peer_ms, ratio (= ours / peer: below 1, ours is faster).
// Nothing here judges a time: benchmarks report, they never fail on speed.

#ifndef SMA_BENCH_HARNESS_H
#define SMA_BENCH_HARNESS_H

#include "data_dir.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>
#include <utility>

namespace sma_bench {

struct Settings
{
  bool smoke = false;  ///< --smoke: tiny inputs, one repetition (what CI runs)
  int repetitions = 5; ///< --repetitions N: each timing is the best of N runs
};

/// Reads --smoke, --repetitions N and --help; prints the usage and exits on anything else.
inline Settings parse_arguments(int argc, char** argv, const std::string& description)
{
  Settings settings;
  const auto usage = [&](int status) {
    (status == 0 ? std::cout : std::cerr)
        << description << "\n\nusage: " << argv[0] << " [--smoke] [--repetitions N]\n"
        << "  --smoke          small inputs and one repetition (a quick check that it runs)\n"
        << "  --repetitions N  report the best of N runs of each case (default 5)\n";
    std::exit(status);
  };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--smoke") {
      settings.smoke = true;
    } else if (arg == "--repetitions" && i + 1 < argc) {
      settings.repetitions = std::atoi(argv[++i]);
      if (settings.repetitions < 1)
        usage(2);
    } else if (arg == "--help" || arg == "-h") {
      usage(0);
    } else {
      std::cerr << argv[0] << ": unknown argument '" << arg << "'\n";
      usage(2);
    }
  }
  if (settings.smoke)
    settings.repetitions = 1;
  return settings;
}

/// The file `name` of CGAL's meshes, in the folder of sma_test::data_dir().
inline std::string mesh_path(const std::string& name) { return sma_test::data_dir() + "/meshes/" + name; }

/// The best time of a computation and what its last run returned (kept, so that the compiler
/// cannot drop the work, and so that ours and the peer's answers can be compared).
template <class Result>
struct Timing
{
  double best_ms = std::numeric_limits<double>::infinity();
  Result result{};
};

/// Runs `run` `repetitions` times and keeps the fastest wall-clock time (steady_clock): the
/// least disturbed by the other processes of the machine.
template <class Run>
auto best_of(int repetitions, Run&& run) -> Timing<decltype(run())>
{
  Timing<decltype(run())> timing;
  for (int k = 0; k < repetitions; ++k) {
    const auto start = std::chrono::steady_clock::now();
    auto result = run();
    const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
    timing.best_ms = (std::min)(timing.best_ms, elapsed.count());
    timing.result = std::move(result);
  }
  return timing;
}

/// Prints the header once, then one aligned row per case.
class Table
{
public:
  explicit Table(std::string title) { std::printf("%s\n", title.c_str()); print_header(); }

  void row(const std::string& case_name, std::size_t size, double ours_ms, double peer_ms) const
  {
    std::printf("%-28s %10zu %12.3f %12.3f %8.3f\n", case_name.c_str(), size, ours_ms, peer_ms,
                ours_ms / peer_ms);
    std::fflush(stdout);
  }

private:
  static void print_header()
  {
    std::printf("%-28s %10s %12s %12s %8s\n", "case", "size", "ours_ms", "peer_ms", "ratio");
  }
};

} // namespace sma_bench

#endif // SMA_BENCH_HARNESS_H
