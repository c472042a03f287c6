// `graindamp modes SCENE [--count N] [--backend fem|fdtd] [--solver mumps|cholmod|petsc]
//                  [--sensors] [--set ...] [--output DIR]`:
// the lowest eigenmodes of the scene's plate on its corner springs.
#pragma once

#include <string>
#include <vector>

namespace graindamp
{
  struct ModesOptions
  {
    std::string              scene, output, backend; // backend "" = the scene's
    std::vector<std::string> overrides;
    int                      count   = 0;       // 0: those below the band, at least 20
    std::string              solver  = "mumps"; // the direct solver of shift-and-invert
    bool                     sensors = false;
  };

  // Writes modes.csv, modes.vtu, mode_shapes.csv, modes.png, modes.bin and summary.json
  // (and modes_at_sensors.csv) into the output folder; returns the exit status.
  int
  run_modes_command(const ModesOptions &options);
} // namespace graindamp
