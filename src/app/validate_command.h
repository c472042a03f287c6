// `graindamp validate [--quick | --full] [--only CASE...] [--output DIR] [--cases DIR]
//                     [--jobs N]`:
// the cross-method validation suite (validation/validate.py, run with the Python that has
// matplotlib), given this executable and the Rayleigh-Ritz reference to run.
#pragma once

#include <string>
#include <vector>

namespace graindamp
{
  // Returns the suite's exit status: 0 every tolerance holds, 1 one does not, 2 bad input.
  int
  run_validate_command(const std::vector<std::string> &arguments);
} // namespace graindamp
