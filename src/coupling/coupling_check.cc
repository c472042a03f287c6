#include "src/coupling/coupling_check.h"

#include "src/base/text.h"

namespace graindamp
{
  std::string
  coupling_failure(const EnergyBalance  &energy,
                   const std::string    &backend,
                   const TimeStepChoice &step)
  {
    const double fraction = energy.coupling_defect_fraction();
    if (!(fraction > coupling_unstable_fraction))
      return "";
    // The defect is what the particles gave minus what the plate received: negative, the
    // coupling made energy.
    const double defect = energy.coupling_defect_J;
    return "the coupling between the particles and the " + backend + " plate " +
           (defect < 0 ? "made " : "lost ") + format_display(std::abs(defect)) + " J, " +
           format_display(100 * fraction) + " % of the " +
           format_display(energy.energy_that_moved_J()) +
           " J that moved in the run (the input and the largest change of a stored part), "
           "where a run holds it within " +
           format_display(100 * coupling_unstable_fraction) +
           " %: shorten Simulation/Time step (now " + format_display(step.time_step_s) + " s, " +
           std::to_string(step.substeps) +
           " DEM steps per plate step), give the contacts with the plate damping "
           "(Particles/Tsuji/Plate damping coefficient), or run it on Backend/Type = fdtd, "
           "whose explicit plate shares the DEM's step";
  }
} // namespace graindamp
