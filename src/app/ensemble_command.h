// `graindamp ensemble SCENE --members N [--set ...] [--peak-band LOW:HIGH]
//                    [--rms-window S] [--output DIR | --resume DIR]`:
// N runs of a scene that differ only in Particles/Seed, and its bare plate, in one folder
// (src/app/ensemble_group.h: member-01/, ..., bare-plate/, the H1 accelerance with its
// coherence and spread, the members' figures, the plot). Under `mpirun -np P` the runs are
// spread over the P ranks (src/app/member_runs.h) and rank 0 writes the ensemble's files:
// the same files whatever P. --resume DIR keeps the members DIR already holds, continues
// one stopped with a checkpoint, and runs the rest.
//
// Exit status: 0 if every run ended well; 3 if one blew up, 2 if one was refused (the
// others are kept and averaged, the failed ones named); 128 + the signal if stopped.
#pragma once

#include <string>
#include <vector>

namespace graindamp
{
  struct EnsembleOptions
  {
    std::string              scene, output, resume;
    std::vector<std::string> overrides;
    int                      members = 0;
    std::string              peak_band;           // "" = [20 Hz, the band]
    double                   rms_window_s = 0.05; // RMS acceleration over [0, this]
    bool                     bare_plate   = true; // --no-bare-plate: false
  };

  int
  run_ensemble_command(const EnsembleOptions &options);
} // namespace graindamp
