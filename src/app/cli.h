// The command-line program: subcommands, options, and the exit status of each outcome.
#pragma once

#include <string>

namespace graindamp
{
  int
  run_command_line(int argc, char **argv);

  // Creates `folder` and checks that it can be written, before anything runs; an input
  // error of `source` (--output, or Output/Directory) if not.
  void
  create_output_folder(const std::string &folder, const std::string &source = "--output");
} // namespace graindamp
