// A run's checkpoints (src/coupling/checkpoint.h holds the file's format): the whole state
// of a run written at the start of a plate step, and read back so that the run goes on from
// that step to the bits of the uninterrupted run. With a checkpoint folder, one is written
// at every step that is a multiple of Output/Checkpoint interval (steps counted from the
// plan's start, settling included), and at the next step after SIGINT or SIGTERM
// (src/base/stop_signals.h).
#pragma once

#include "src/coupling/coupler.h"
#include "src/coupling/run_recorder.h"
#include "src/coupling/run_result.h"
#include "src/coupling/run_snapshots.h"
#include "src/coupling/scene.h"
#include "src/coupling/stored_energy.h"
#include "src/dem/dem.h"
#include "src/plate/plate_model.h"

#include <chrono>
#include <string>

namespace graindamp
{
  // The two stages of a run's plan (their values are a checkpoint's).
  enum class RunStage : int
  {
    settling = 0,
    running  = 1
  };

  // The driver's own state beside the models': what a checkpoint holds of it.
  struct RunProgress
  {
    // The wall time of the stage in progress before the run resumed, and when it (re)started.
    double                                wall_before_s = 0;
    std::chrono::steady_clock::time_point stage_start;
    StoredEnergyParts                     start_energy; // at t = 0, the accounts' start
    DemTimings                            dem_timings_at_start;

    double
    stage_wall_s() const
    {
      return wall_before_s +
             std::chrono::duration<double>(std::chrono::steady_clock::now() - stage_start).count();
    }
  };

  // What a run is made of, as a checkpoint writes and reads it.
  struct RunParts
  {
    const Scene  &scene;
    PlateModel   &plate;
    std::string   plate_key; // the plate's backend, under auto the candidate chosen
    DemModel     *dem;
    Coupler      &coupler;
    RunRecorder  &recorder;
    RunSnapshots &snapshots;
    long          settle_steps, run_steps;
  };

  // Where a run goes on: the stage, its step, and the bytes of timeseries.csv and
  // particles.csv written before it (-1: new files).
  struct RunPosition
  {
    RunStage stage             = RunStage::settling;
    long     step              = 0;
    long     timeseries_offset = -1, particles_offset = -1;
  };

  class RunCheckpoints
  {
  public:
    // Into `folder` ("" = none, and the stop signals are not looked at) every
    // `interval_steps` plate steps (0 = only at a stop signal).
    RunCheckpoints(std::string folder, long interval_steps);

    bool
    enabled() const
    {
      return !folder_.empty();
    }
    // A checkpoint is due at `step` (not the one the run resumed at).
    bool
    due(long step) const;
    // The whole state at the start of step n of `stage` (`step` counted from the plan's
    // start).
    void
    write(RunStage     stage,
          long         n,
          long         step,
          RunParts     parts,
          RunProgress &progress,
          RunResult   &result);
    // Reads `file` into the parts; a checkpoint that cannot be read, or of another scene,
    // format, build or backend, is refused (InputError naming --resume).
    RunPosition
    load(const std::string &file, RunParts parts, RunProgress &progress, RunResult &result);

  private:
    std::string folder_;
    long        interval_steps_ = 0;
    long        resumed_at_     = -1; // the step the run resumed at (not saved again)
  };
} // namespace graindamp
