// The command-line program: subcommands, options, and the exit status of each outcome.
#pragma once

namespace graindamp
{
  int
  run_command_line(int argc, char **argv);
} // namespace graindamp
