// sma generate SURFACE OUT: writes one of the package's test surfaces.

#include "command.h"

#include <iostream>

namespace sma {

int run_generate(const Arguments&)
{
  std::cerr << "sma generate: not available yet\n";
  return failure;
}

} // namespace sma
