#include "src/app/validate_command.h"

#include "src/base/errors.h"
#include "src/base/text.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace graindamp
{
  int
  run_validate_command(const std::vector<std::string> &arguments)
  {
    const std::string python = GRAINDAMP_PYTHON;
    const std::string script = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/validate.py";
    if (python.empty())
      throw InputError("validate",
                       "",
                       "a Python 3 with matplotlib found when graindamp was configured (none "
                       "was: install python3-matplotlib and re-run scripts/setup)");
    if (!std::filesystem::exists(GRAINDAMP_RITZ_EXECUTABLE))
      throw InputError("validate",
                       GRAINDAMP_RITZ_EXECUTABLE,
                       "the Rayleigh-Ritz reference built beside graindamp (build the "
                       "ritz_modes target)");
    std::string command = shell_quote(python) + " " + shell_quote(script) + " --graindamp " +
                          shell_quote(std::filesystem::read_symlink("/proc/self/exe").string()) +
                          " --ritz " + shell_quote(GRAINDAMP_RITZ_EXECUTABLE);
    for (const std::string &a : arguments)
      command += " " + shell_quote(a);
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  }
} // namespace graindamp
