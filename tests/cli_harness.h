// Runs the graindamp program from a test: its exit status and what it printed.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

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

  // The columns of a CSV file with a header line, by name (empty if there is no file); a
  // cell that is not a number reads as NaN.
  inline std::map<std::string, std::vector<double>>
  read_csv_columns(const std::string &path)
  {
    std::ifstream                              in(path);
    std::string                                line, cell;
    std::vector<std::string>                   names;
    std::map<std::string, std::vector<double>> columns;
    if (!std::getline(in, line))
      return columns;
    for (std::stringstream header(line); std::getline(header, cell, ',');)
      names.push_back(cell);
    while (std::getline(in, line))
      {
        std::stringstream row(line);
        for (std::size_t k = 0; k < names.size() && std::getline(row, cell, ','); ++k)
          {
            char        *end   = nullptr;
            const double value = std::strtod(cell.c_str(), &end);
            columns[names[k]].push_back(end != cell.c_str() && *end == '\0' ? value : NAN);
          }
      }
    return columns;
  }
} // namespace graindamp::testing
