// A coupling that makes energy is a failed run.
//
// The energy balance of a coupled run closes by counting the coupling defect (coupler.h):
// the work the particles saw the plate do minus the work the plate received. The balance
// therefore cannot tell a run whose coupling is its largest source of energy. The defect is
// bounded by itself instead: measured against the energy that moved in the run,
//     fraction = |defect| / (input + the largest change of one stored part),
// (the input: the hammer's and a shaker's work; the largest part's change: gravity's energy
// going into the plate's strain as a heavy particle sinks, a bounce's kinetic energy, ...),
// a run above `coupling_unstable_fraction` ends with the status "coupling unstable", exit
// status 3 as a blow-up, its records kept, and a message that says what to change. The
// coupling's own error is of second order in the step and far below it on every scene the
// validation runs (its defect fractions are in its report).
#pragma once

#include "src/coupling/run_result.h"

#include <string>

namespace graindamp
{
  // "" if the run's coupling held (its defect fraction at most coupling_unstable_fraction,
  // beside the fraction in run_result.h); otherwise what it made or lost, and what to change.
  std::string
  coupling_failure(const EnergyBalance  &energy,
                   const std::string    &backend,
                   const TimeStepChoice &step);
} // namespace graindamp
