// sma segment — placeholder until the command is built.

#include "command.h"

namespace sma {

int run_segment(const Arguments&)
{
  std::cerr << "sma segment: not available yet\n";
  return failure;
}

} // namespace sma
