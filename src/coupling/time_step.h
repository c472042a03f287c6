// The time steps of a run: the DEM's step dt and the plate's step Dt = m dt.
//
// The DEM step, automatic:  dt = t_c(v_max) / 100,
//   t_c(v)   = 2.868 (m*^2 / (R* E*^2 v))^{1/5}, the Hertz contact time of the stiffest
//              pair type (particle-particle or particle-boundary) at impact speed v;
//   v_max    = sqrt(2 g H) + 2 (2 pi f A) + 2 P / (8 sqrt(D rho h)),
//              the largest impact speed the scene can produce: a fall from the lid (or
//              from the highest initial particle) plus twice the shaker's peak speed plus
//              twice the plate's driving-point speed under the peak hammer force (the
//              mobility of an infinite plate is 1/(8 sqrt(D rho h))); at least 0.1 m/s.
// The plate step is limited by the plate's needs (PlateModel::time_step_needs): 0.9 of its
// stable step, the step it prefers for accuracy, and the band: at least
// `steps_per_band_period` steps per period of Simulation/Frequency band, so that the
// records resolve it. Then
//   - a plate that does not subcycle (an explicit plate) shares the DEM's step:
//         dt = Dt = min(dt_DEM, plate limit);
//   - a plate that subcycles takes the largest multiple of the DEM step within its limit:
//         dt = min(dt_DEM, plate limit),  m = max(1, floor(plate limit / dt)),  Dt = m dt;
//   - without particles the plate step is its limit (finite: the band bounds it).
// A user step (Simulation/Time step) replaces dt_DEM; it is refused above the plate's
// stable step (when the plate does not subcycle), above the coupling's stability limit (a
// subcycling plate with particles), or above the contact's explicit stability limit at
// v_max (ContactLaw::stable_time_step).
#pragma once

#include "src/coupling/scene.h"
#include "src/plate/plate_model.h"

#include <string>

namespace graindamp
{
  class DemModel;
  class PlateModel;

  // The automatic step resolves the shortest contact with this many steps: enough for a
  // requested restitution down to e = 0.1 to be met within 1 % (tests/test_restitution.cc).
  constexpr double steps_per_contact_time = 100;
  // The automatic step stays this far below the plate's stable step.
  constexpr double plate_step_fraction = 0.9;
  // The plate step resolves a period of the band with at least this many steps.
  constexpr double steps_per_band_period = 10;
  // With particles, a subcycling plate's step resolves the shortest contact with at least
  // this many steps: the surface the DEM sees inside a plate step is extrapolated, and the
  // coupling's error grows with the step: the coupling defect (relative to the input) grows
  // with the DEM steps per plate step, and 20 keeps it within 1e-3
  // (validation/fem_coupling_ratio.py measures it on the paper's scene on `fem`).
  constexpr double plate_steps_per_contact_time = 20;
  // And it resolves the contact's own oscillation on the plate: the contact spring,
  // k = m_p (pi / t_c)^2, between the particle and the plate's smallest point mass m_pt
  // rings at omega = (pi / t_c) sqrt(1 + m_p / m_pt), and the plate's step keeps
  // omega dt_plate at most this: the explicit coupling makes energy when the plate's step
  // does not resolve that oscillation, the sooner the heavier the particle against m_pt.
  // The extremes matrix (validation/extremes/, `graindamp validate --extremes`) runs user
  // steps just below and just above the limit.
  constexpr double coupling_radians_per_plate_step = 1;
  // And the contact's dashpot, which the plate takes explicitly, changes the velocity of the
  // plate's point under it by at most this gain per plate step: c min(Dt / m_pt, 1 / Z) <= 1
  // (time_step.cc).
  constexpr double coupling_dashpot_gain = 1;

  struct TimeStepChoice
  {
    double      time_step_s         = 0; // the DEM's step dt (the plate's too if substeps = 1)
    int         substeps            = 1; // DEM steps per plate step
    double      plate_step_s        = 0; // substeps * time_step_s
    double      impact_speed_m_s    = 0; // v_max
    double      contact_time_s      = 0; // t_c(v_max) of the stiffest pair
    double      dem_stable_step_s   = 0; // explicit limit of the stiffest contact
    double      plate_stable_step_s = 0;
    std::string plate_stable_reason; // what sets the plate's stable step, if worth saying
    double      plate_undamped_stable_step_s = 0; // the same without the plate's losses
    double      plate_preferred_step_s       = 0;
    std::string plate_preferred_reason;
    bool        plate_preferred_is_explicit = false;
    double      band_step_s                 = 0; // 1 / (steps_per_band_period band)
    double      contact_step_s  = 0; // t_c / plate_steps_per_contact_time (a subcycling plate)
    double      coupling_step_s = 0; // coupling_radians_per_plate_step / omega (the same)
    std::string coupling_reason;     // what sets coupling_step_s
    std::string limited_by;          // what set dt: "user", "contact", "plate stability", ...
    std::string plate_limited_by;    // what set the plate step
  };

  // What the choice of the steps asks of a plate: a built one's, or a forecast's
  // (src/plate/plate_forecast.h).
  struct PlateStepFacts
  {
    std::string   name;
    bool          deforms              = true;
    double        prescribed_speed_m_s = 0;
    TimeStepNeeds needs;

    static PlateStepFacts
    of(const PlateModel &plate, double frequency_band_Hz);
  };

  double
  largest_impact_speed(const Scene &scene, const PlateStepFacts &plate, double highest_particle_m);

  // t_c(v_max) of a particle on the deforming plate, from the scene alone, before the plate
  // and the DEM are built: the contacts' spectrum reaches 1 / t_c
  // (ModellingNeeds::contact_reach_Hz).
  double
  plate_contact_time_s(const Scene &scene);

  // The plate steps that cover `duration_s` at `step_s`.
  long
  plate_steps_for(double duration_s, double step_s);

  // Chooses (or checks the user's) steps. Throws InputError naming Simulation/Time step.
  TimeStepChoice
  choose_time_step(const Scene &scene, const DemModel *dem, const PlateModel &plate);
  TimeStepChoice
  choose_time_step(const Scene &scene, const DemModel *dem, const PlateStepFacts &plate);
} // namespace graindamp
