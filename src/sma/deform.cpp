// sma deform: placeholder until the command is built (issue 20).

#include "command.h"

namespace sma {

int run_deform(const Arguments&)
{
  std::cerr << "sma deform: not built yet\n";
  return failure;
}

} // namespace sma
