// sma atlas — placeholder until the command is built.

#include "command.h"

namespace sma {

int run_atlas(const Arguments&)
{
  std::cerr << "sma atlas: not available yet\n";
  return failure;
}

} // namespace sma
