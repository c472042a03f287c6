// Runs of one scene that differ in a few parameters (an ensemble's seeds, a sweep's
// values), spread over the ranks of an MPI run, gathered on rank 0.
//
// Each run (a member) is a task: a results folder and its --set values. Every rank plans
// the same list: a task whose folder holds a complete member (member.bin, written last) of
// the same scene is kept when resuming, one holding a checkpoint continues from it, and the
// rest run afresh; the tasks to run go to the ranks in turn (the k-th to rank k mod P).
// A rank runs its tasks one after the other on one thread, writes each one's results folder
// (the folder must be one that every rank sees, as on a cluster's shared file system) and
// its member.bin: the status, the scene's parameters, the spectra's record and the
// figures of the energy and the time. Rank 0 then gathers every member.bin's bytes through
// MPI. Since each run is deterministic and the gathered bytes are those it wrote, what rank
// 0 computes from them is the same whatever the number of ranks.
//
// A member that fails does not stop the others: a refusal (an InputError of its scene, as
// a random arrangement that does not fit for its seed) or a numerical blow-up is its
// status, with the message. A stop signal (SIGINT, SIGTERM) stops the member that runs,
// which saves its checkpoint, and the rank's remaining tasks, which are left undone.
#pragma once

#include "src/io/spectra.h"

#include <string>
#include <vector>

namespace graindamp
{
  struct MemberTask
  {
    std::string              folder;    // its results folder
    std::vector<std::string> overrides; // the --set values of its scene
  };

  struct MemberOutcome
  {
    // "ok", "blow-up", "coupling unstable", "refused", "failed" (another error),
    // "interrupted" or "not run"
    std::string     status = "not run";
    std::string     message;
    std::string     scene_text; // checkpoint::scene_text of its parameters ("" if refused early)
    DecimatedRecord record;     // the spectra's record (RunRecord::spectra)
    double          dissipated_particles_J = 0, balance_error = 0, wall_time_s = 0;
    int             stop_signal = 0;     // of an interrupted member
    bool            kept        = false; // read from an earlier run's member.bin

    bool
    ok() const
    {
      return status == "ok";
    }
  };

  // Runs `tasks` of `scene_file` over MPI_COMM_WORLD as the header says, their folders in
  // `folder` (made, or refused, by rank 0 for all); with `resume`, the complete members are
  // kept (InputError naming --resume if one was of another scene). Returns every task's
  // outcome on rank 0, in the tasks' order, and nothing elsewhere. A collective call.
  std::vector<MemberOutcome>
  run_members(const std::string             &scene_file,
              const std::vector<MemberTask> &tasks,
              bool                           resume,
              const std::string             &folder);

  // This process's rank and the number of ranks (MPI_COMM_WORLD).
  int
  this_rank();
  int
  rank_count();
  // `value` of rank 0, on every rank (collective calls).
  int
  broadcast_from_root(int value);
  std::string
  broadcast_text_from_root(std::string text);
} // namespace graindamp
