// Runs the graindamp program from a test: its exit status and what it printed.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace graindamp::testing
{
  struct Outcome
  {
    int         status;
    std::string output; // stdout and stderr
  };

  // `environment`: "NAME=value ..." set for this run only.
  inline Outcome
  run_graindamp(const std::string &arguments, const std::string &environment = "")
  {
    const std::string command = (environment.empty() ? "" : "env " + environment + " ") +
                                std::string(GRAINDAMP_EXECUTABLE) + " " + arguments + " 2>&1";
    FILE                 *pipe = popen(command.c_str(), "r");
    std::string           output;
    std::array<char, 512> buffer;
    while (pipe && fgets(buffer.data(), buffer.size(), pipe))
      output += buffer.data();
    const int status = pipe ? pclose(pipe) : -1;
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
  }

  inline std::string
  read_text(const std::string &path)
  {
    std::ifstream     in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
} // namespace graindamp::testing
