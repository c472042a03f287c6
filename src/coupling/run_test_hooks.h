// The run's test hooks, read once from the environment, each a plate step counted from the
// plan's start (settling included; -1 = never):
//   GRAINDAMP_TEST_BLOW_UP_AT_STEP   the plate's state is made non-finite after that step of
//                                    the run (PlateTools::make_state_non_finite);
//   GRAINDAMP_TEST_TERM_AT_STEP, GRAINDAMP_TEST_INT_AT_STEP  SIGTERM, SIGINT to itself at
//                                    that step's start, through the handler (the checkpoint
//                                    is of that step);
//   GRAINDAMP_TEST_KILL_AT_STEP      SIGKILL, after that step's checkpoint if it has one.
// (GRAINDAMP_TEST_KILL_IN_CHECKPOINT_AT_STEP is checkpoint.h's.)
#pragma once

#include "src/plate/plate_model.h"

namespace graindamp
{
  struct RunTestHooks
  {
    long blow_up_step = -1, kill_step = -1, term_step = -1, int_step = -1;

    static RunTestHooks
    from_environment();
    // At the start of `step`, before a checkpoint: the stop signals.
    void
    before_checkpoint(long step) const;
    // After the checkpoint of `step`, if any.
    void
    after_checkpoint(long step) const;
    // After step n of the run proper has advanced the plate.
    void
    after_run_step(long n, PlateModel &plate) const;
  };
} // namespace graindamp
