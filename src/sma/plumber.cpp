// sma plumber — placeholder until the command is built.

#include "command.h"

namespace sma {

int run_plumber(const Arguments&)
{
  std::cerr << "sma plumber: not available yet\n";
  return failure;
}

} // namespace sma
