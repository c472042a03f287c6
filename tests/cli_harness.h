// Runs the graindamp program from a test: its exit status and what it printed.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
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

  // A shell command's exit status and what it printed (stderr: say 2>&1).
  inline Outcome
  run_command(const std::string &command)
  {
    FILE                 *pipe = popen(command.c_str(), "r");
    std::string           output;
    std::array<char, 512> buffer;
    while (pipe && fgets(buffer.data(), buffer.size(), pipe))
      output += buffer.data();
    const int status = pipe ? pclose(pipe) : -1;
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
  }

  // `environment`: "NAME=value ..." set for this run only.
  inline Outcome
  run_graindamp(const std::string &arguments, const std::string &environment = "")
  {
    return run_command((environment.empty() ? "" : "env " + environment + " ") +
                       std::string(GRAINDAMP_EXECUTABLE) + " " + arguments + " 2>&1");
  }

  // The paper's scene made small for the tests of many runs (ensembles, sweeps, MPI): 12
  // particles, 0.02 s settling and 0.05 s run on a 10 mm fdtd grid, a 500 Hz band: a run in
  // about a second.
  inline const std::string small_coupled_fdtd =
    " --set Particles/Count=12 --set \"Simulation/Settling time=0.02\" --set \"Simulation/End "
    "time=0.05\" --set \"Backend/FDTD/Grid spacing=0.01\" --set \"Simulation/Frequency "
    "band=500\" --set Output/Plots=false --set \"Output/Particle interval=0\"";

  // A valid DEM-only scene on the rigid floor, `extra` lines appended, written to
  // FOLDER/NAME.prm; its path.
  inline std::string
  write_rigid_scene(const std::filesystem::path &folder,
                    const std::string           &name,
                    const std::string           &extra)
  {
    std::filesystem::create_directories(folder);
    const auto    path = folder / (name + ".prm");
    std::ofstream out(path);
    out << "subsection Backend\n  set Type = rigid\nend\n"
           "subsection Particles\n  set Count = 4\nend\n"
           "subsection Excitation\n  set Shape = none\nend\n"
           "subsection Simulation\n  set End time = 0.001\n  set Settling time = 0\nend\n"
           "subsection Output\n  set Plots = false\nend\n"
        << extra;
    return path.string();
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
