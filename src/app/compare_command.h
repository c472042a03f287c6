// `graindamp compare RESULT_DIR OTHER [--sensor NAME] [--curve NAME] [--band [LOW:]HIGH]
//                    [--no-plots] [--output DIR]`:
// one accelerance of a results folder against another results folder, a CSV table or a
// measurement's UFF58 file, by the figures of src/io/spectral_metrics.h.
#pragma once

#include <string>

namespace graindamp
{
  struct CompareOptions
  {
    std::string reference, other, output;
    std::string sensor, curve; // "" = the first (the sensor's namesake in OTHER)
    std::string band;          // "" = RESULT_DIR's Simulation/Frequency band
    bool        plots = true;
  };

  // Writes comparison.json, comparison.csv and comparison.png into the output folder
  // (default RESULT_DIR/comparison) and prints the figures; returns the exit status.
  int
  run_compare_command(const CompareOptions &options);
} // namespace graindamp
