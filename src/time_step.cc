#include "src/time_step.h"

#include "src/dem.h"
#include "src/errors.h"
#include "src/text.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graindamp
{
  double largest_impact_speed(const Scene &scene, const PlateModel &plate,
                              const double highest_particle_m)
  {
    const double surface = 0.5 * scene.plate.thickness_m;
    const double fall    = scene.container.present ? scene.container.height_m
                                                   : std::max(0.0, highest_particle_m - surface);
    const double shaker = plate.prescribed_speed_m_s();
    const double drive = scene.excitation.active() && plate.takes_loads()
                           ? std::abs(scene.excitation.peak_force_N()) /
                               (8 * std::sqrt(scene.plate.flexural_rigidity_N_m() *
                                              scene.plate.mass_per_area_kg_m2()))
                           : 0;
    const double v = std::sqrt(2 * scene.simulation.gravity_m_s2 * fall) + 2 * shaker + 2 * drive;
    return std::max(v, 0.1);
  }

  TimeStepChoice choose_time_step(const Scene &scene, const DemModel *dem, const PlateModel &plate)
  {
    TimeStepChoice c;
    c.plate_stable_step_s = plate.stable_time_step();
    c.contact_time_s      = std::numeric_limits<double>::infinity();
    c.dem_stable_step_s   = std::numeric_limits<double>::infinity();
    if (dem)
      {
        double highest = -std::numeric_limits<double>::infinity();
        for (const double z : dem->particles().z)
          highest = std::max(highest, z + dem->radius());
        c.impact_speed_m_s = largest_impact_speed(scene, plate, highest);
        for (const ContactLaw *law : {&dem->particle_law(), &dem->boundary_law()})
          {
            c.contact_time_s    = std::min(c.contact_time_s, law->contact_time(c.impact_speed_m_s));
            c.dem_stable_step_s = std::min(c.dem_stable_step_s, law->stable_time_step(c.impact_speed_m_s));
          }
      }

    const double user = scene.simulation.time_step_s;
    if (user > 0)
      {
        if (user > c.plate_stable_step_s)
          throw InputError("Simulation/Time step", format_number(user),
                           "0 (automatic) or at most " + format_limit(c.plate_stable_step_s) +
                             " s, the stable step of the " + plate.name() + " plate");
        if (user > c.dem_stable_step_s)
          throw InputError("Simulation/Time step", format_number(user),
                           "0 (automatic) or at most " + format_limit(c.dem_stable_step_s) +
                             " s, the stability limit of the stiffest contact at the largest "
                             "impact speed of the scene (" +
                             format_display(c.impact_speed_m_s) + " m/s)");
        c.time_step_s = user;
        c.limited_by  = "user";
        return c;
      }
    const double by_contact = c.contact_time_s / steps_per_contact_time;
    const double by_plate   = plate_step_fraction * c.plate_stable_step_s;
    if (!std::isfinite(by_contact) && !std::isfinite(by_plate))
      throw InputError("Simulation/Time step", "0",
                       "a positive step: this scene has neither particles nor a plate with a "
                       "stable-step limit, so the automatic step is undefined");
    c.time_step_s = std::min(by_contact, by_plate);
    c.limited_by  = by_contact <= by_plate ? "contact" : "plate";
    return c;
  }
} // namespace graindamp
