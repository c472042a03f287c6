// Warnings about a scene that runs, but not as its user may expect: a run far longer or
// larger than they might think, a plate outside the range of Kirchhoff's thin-plate model,
// contacts resolved by too few steps, a step set by the plate's stiffness damping, and,
// after the run, overlaps beyond the small overlaps that Hertz's law assumes and a bed that
// sank during the run. Each gives its figure; `graindamp run` prints them before it starts
// (the overlap when it ends), and summary.json repeats them.
#pragma once

#include "src/coupling/scene.h"
#include "src/coupling/time_step.h"

#include <string>
#include <vector>

namespace graindamp
{
  class DemModel;
  class PlateModel;
  struct RunResult;

  struct RunWarning
  {
    std::string topic;   // "long run", "thin plate", "contact resolution", ...
    std::string message; // what, the figure, why it matters and what would help
    double      figure = 0;
  };

  // What a run will cost, estimated before it starts.
  struct RunEstimate
  {
    long        plate_steps      = 0; // settling and run
    double      wall_s           = 0; // from the plate's step cost and the particles' count
    double      memory_B         = 0; // resident now, and the records the run will keep
    double      machine_memory_B = 0;
    std::string cause; // the step and what set it
  };

  // Above these the run is long or large enough to say so before it starts.
  constexpr double long_run_wall_s        = 600;
  constexpr double large_run_memory_share = 0.25;
  // The DEM's cost per DEM step, t = a N + b C for N particles and C contacts (pairs and
  // boundary contacts): a and b fitted to the run after settling of beds from a sparse
  // monolayer to several layers, each measured by validation/bench_dem (particle steps per
  // second and contacts per step; other beds through --set). The wall times predicted from
  // them are checked against measured runs by validation/bench_wall_prediction.py.
  constexpr double dem_cost_per_particle_step_s = 25e-9;
  constexpr double dem_cost_per_contact_step_s  = 29e-9;
  // What rolling resistance adds to b: the run of validation/scenes/shaken_bed.prm with and
  // without Particles/Rolling, settling included (twisting adds a tenth of it more).
  constexpr double dem_cost_per_resisted_contact_step_s = 10e-9;
  // What a bed of particles not all alike (species, sizes: each contact carries its kind and
  // bodies) adds to b: shaken_bed.prm with and without a one-radius size table.
  constexpr double dem_cost_per_mixed_contact_step_s = 7e-9;

  // The contacts of the bed the particles settle into, with L = particles / the floor's
  // capacity (its area at a 2-D packing of 0.85 over pi r^2):
  //   on the floor  the particles, at most 0.65 of the capacity (a covered floor does not
  //                 hold a full 2-D packing);
  //   pairs         0.5 L^2 per particle below one layer, 0.5 + 0.18 (L - 1) above;
  //   walls         0.55 per wall site (perimeter / 2r) and layer above the first;
  // the coefficients fitted to the contacts of settled beds (validation/bench_dem counts them).
  // A bed the plate throws about (a strong blow on a light plate) has fewer: the estimate
  // is then high.
  double
  predicted_settled_contacts(const Scene &scene, double particles);
  // The particles the plate is read and loaded at: those on the floor, as above.
  double
  predicted_points_on_plate(const Scene &scene, double particles);
  // The share of the DEM's step that runs in parallel in a bed whose pair contacts reach
  // the pair loops' threshold (dem_blocks::contacts.parallel_from): p = 2 (1 - 1/S) from
  // the speed-up S on two threads of the settled 10 000-sphere bed (validation/bench_threads).
  // Below the threshold the DEM runs on one thread.
  constexpr double dem_parallel_share = 0.75;
  // The DEM's wall time per DEM step (s) for `particles` of the scene, on the threads in
  // use (threads::count()).
  double
  dem_step_cost_s(const Scene &scene, double particles);
  // Fewer DEM steps than this per shortest contact are warned (the automatic step takes
  // steps_per_contact_time = 100).
  constexpr double fewest_steps_per_contact = 20;
  // Kirchhoff's model leaves out shear and rotary inertia: above this estimated error in the
  // frequency at the top of the band it is warned.
  constexpr double thin_plate_frequency_error = 0.05;
  // Or when the plate is this thick against its shorter side.
  constexpr double thin_plate_thickness_ratio = 0.1;
  // Stiffness damping that shrinks the explicit step more than this is warned (the step
  // falls like h^4 instead of h^2 once xi sqrt(lambda_b) >> 1: fine grids, thick plates).
  constexpr double damping_step_ratio = 2;
  // A coupling that holds a subcycling plate's step more than this far below what its
  // contacts and band need is warned (a heavy particle on a light plate, or a contact
  // dashpot stronger than the plate's impedance: time_step.h).
  constexpr double coupling_step_ratio = 2;
  // Overlaps above this share of the radius are warned after the run.
  constexpr double largest_overlap_share = 0.03;
  // A bed whose stored energy falls during the run by more than this share of the input
  // (the hammer's work) is warned after the run: it had not settled by t = 0, or the blows
  // packed it closer. The particles' dissipation then counts the energy of its fall, which
  // differs from arrangement to arrangement.
  constexpr double largest_bed_fall_share = 0.1;

  RunEstimate
  estimate_run(const Scene          &scene,
               const TimeStepChoice &step,
               const PlateModel     &plate,
               const DemModel       *dem,
               long                  settle_steps,
               long                  run_steps,
               double                record_bytes);

  // The warnings known before the run.
  std::vector<RunWarning>
  warnings_before_run(const Scene          &scene,
                      const TimeStepChoice &step,
                      const PlateModel     &plate,
                      const DemModel       *dem,
                      const RunEstimate    &estimate);

  // The warnings of the run's outcome, appended.
  void
  add_warnings_after_run(const RunResult &result, std::vector<RunWarning> &warnings);
} // namespace graindamp
