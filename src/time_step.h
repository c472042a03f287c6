// The common time step of DEM and plate.
//
// Automatic step:  dt = min( t_c(v_max) / 100,  0.9 dt_plate )
//   t_c(v)   = 2.868 (m*^2 / (R* E*^2 v))^{1/5}, the Hertz contact time of the stiffest
//              pair type (particle-particle or particle-boundary) at impact speed v;
//   v_max    = sqrt(2 g H) + 2 (2 pi f A) + 2 P / (8 sqrt(D rho h)),
//              the largest impact speed the scene can produce: a fall from the lid (or
//              from the highest initial particle) plus twice the shaker's peak speed plus
//              twice the plate's driving-point speed under the peak hammer force (the
//              mobility of an infinite plate is 1/(8 sqrt(D rho h))); at least 0.1 m/s;
//   dt_plate = the plate backend's stable step (from its own operator).
// A user step is refused above the plate's stable step or above the contact's explicit
// stability limit at v_max (ContactLaw::stable_time_step).
#pragma once

#include "src/scene.h"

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

  struct TimeStepChoice
  {
    double time_step_s = 0;
    double impact_speed_m_s = 0;      // v_max
    double contact_time_s = 0;        // t_c(v_max) of the stiffest pair
    double dem_stable_step_s = 0;     // explicit limit of the stiffest contact
    double plate_stable_step_s = 0;
    std::string limited_by;           // "user", "contact", "plate"
  };

  double largest_impact_speed(const Scene &scene, const PlateModel &plate, double highest_particle_m);

  // Chooses (or checks the user's) step. Throws InputError naming Simulation/Time step.
  TimeStepChoice choose_time_step(const Scene &scene, const DemModel *dem, const PlateModel &plate);
} // namespace graindamp
