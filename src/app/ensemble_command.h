// `graindamp ensemble SCENE --members N [--set ...] [--peak-band LOW:HIGH]
//                    [--rms-window S] [--output DIR]`:
// N runs of a scene that differ only in Particles/Seed (1, 2, ..., N: the random
// arrangement, or the lattice's jitter), each written to DIR/member-01, ..., and the
// members' figures with their mean and spread in DIR/ensemble.json and ensemble.csv.
//
// The members are independent: they are listed first, run one by one, and gathered. An
// MPI run will give each rank its share of the list and gather on rank 0; the H1 average
// of the accelerances joins the figures then.
#pragma once

#include <string>
#include <vector>

namespace graindamp
{
  struct EnsembleOptions
  {
    std::string              scene, output;
    std::vector<std::string> overrides;
    int                      members = 0;
    std::string              peak_band;           // "" = [20 Hz, the band]
    double                   rms_window_s = 0.05; // RMS acceleration over [0, this]
  };

  int
  run_ensemble_command(const EnsembleOptions &options);
} // namespace graindamp
