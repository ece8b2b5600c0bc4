// A text progress bar on standard error for the long sub-commands. It draws only when standard
// error is a terminal, so logs, pipes and the CLI tests see nothing of it.

#ifndef SMA_PROGRESS_BAR_H
#define SMA_PROGRESS_BAR_H

#include <CGAL/Surface_mesh_analysis/progress.h>

#include <unistd.h>

#include <cstdio>
#include <string>

namespace sma {

/// A `Progress_callback` that draws "label [#####     ]  50%" on stderr (when it is a terminal)
/// and never cancels. The bar ends with a newline when the fraction reaches 1.
inline CGAL::Surface_mesh_analysis::Progress_callback progress_bar(const std::string& label)
{
  if (!isatty(fileno(stderr))) return {};
  return [label, last_percent = -1](double fraction) mutable {
    const int percent = int(fraction * 100.0);
    if (percent == last_percent) return true;
    last_percent = percent;
    const int width = 40, filled = percent * width / 100;
    std::fprintf(stderr, "\r%s [%s%s] %3d%%", label.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), percent);
    if (percent >= 100) std::fputc('\n', stderr);
    std::fflush(stderr);
    return true;
  };
}

} // namespace sma

#endif // SMA_PROGRESS_BAR_H
