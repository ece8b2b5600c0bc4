// sma remesh: placeholder until the command is built (issue 20).

#include "command.h"

namespace sma {

int run_remesh(const Arguments&)
{
  std::cerr << "sma remesh: not built yet\n";
  return failure;
}

} // namespace sma
