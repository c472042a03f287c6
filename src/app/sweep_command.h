// `graindamp sweep SCENE --over "Section/Name=v1,v2,..." [--members N] [--set ...]
//                 [--peak-band LOW:HIGH] [--rms-window S] [--output DIR | --resume DIR]`:
// the scene at each value of one parameter, each value an ensemble of N members (default
// 1) with its bare plate (src/app/ensemble_group.h), in DIR/<name>-<value>/. All the runs
// are spread over the ranks of an MPI run together. Rank 0 writes
//   sweep.csv   per value: its folder, the members averaged, the (1,1) peak's frequency and
//               level of the H1 accelerance and of the bare plate, and their differences
//   sweep.json  the same, with the parameter's name and the runs that failed
//   sweep.png   the values' accelerances overlaid on the bare plate (the paper's Fig. 6 for
//               Excitation/Peak force), and the (1,1) peak against the value
// Exit status as `graindamp ensemble`'s.
#pragma once

#include <string>
#include <vector>

namespace graindamp
{
  struct SweepOptions
  {
    std::string              scene, output, resume, over;
    std::vector<std::string> overrides;
    int                      members = 1;
    std::string              peak_band;
    double                   rms_window_s = 0.05;
    bool                     bare_plate   = true;
  };

  int
  run_sweep_command(const SweepOptions &options);
} // namespace graindamp
