// sma domain-field IN: a scalar field seen through the global parameterization as a function on
// the parameter domain (thesis Sections 3.2, 4.9.3). Slot: the command is being built.

#include "command.h"

#include <iostream>

namespace sma {

int run_domain_field(const Arguments&)
{
  std::cerr << "sma domain-field: not available yet\n";
  return 2;
}

} // namespace sma
