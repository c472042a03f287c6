#include "src/coupling/run_refusals.h"

#include "src/base/errors.h"
#include "src/base/text.h"

#include <cmath>
#include <string>
#include <utility>

namespace graindamp
{
  namespace
  {
    // The particle parameter that shortened the contact most, against the defaults
    // (ParticleParameters): Hertz's t_c goes like r (rho / E)^(2/5).
    std::pair<std::string, double>
    parameter_shortening_the_contact(const ParticleParameters &p)
    {
      const ParticleParameters defaults;
      const double             by_radius = std::log(defaults.radius_m / p.radius_m);
      const double by_modulus = 0.4 * std::log(p.youngs_modulus_Pa / defaults.youngs_modulus_Pa);
      const double by_density = 0.4 * std::log(defaults.density_kg_m3 / p.density_kg_m3);
      if (by_radius >= by_modulus && by_radius >= by_density)
        return {"Particles/Radius", p.radius_m};
      if (by_modulus >= by_density)
        return {"Particles/Young's modulus", p.youngs_modulus_Pa};
      return {"Particles/Density", p.density_kg_m3};
    }
  } // namespace

  void
  refuse_free_plate_under_weight(const Scene &scene, const PlateModel &plate, const bool particles)
  {
    if (particles && plate.deforms() && !(scene.plate.corner_stiffness_N_m > 0) &&
        scene.simulation.gravity_m_s2 != 0)
      throw InputError(
        "Plate/Corner spring stiffness",
        format_number(scene.plate.corner_stiffness_N_m),
        "a stiffness above 0 N/m when particles rest on the plate under gravity: a free plate "
        "has no equilibrium under their weight, plate and particles would fall together and "
        "the particles would press on nothing. Give the plate its supports (the paper's "
        "rubber: 500 N/m at each corner), or set Simulation/Gravity = 0, or Particles/Count "
        "= 0 for the bare free plate");
  }

  void
  refuse_an_endless_run(const Scene &scene, const TimeStepChoice &step, const bool particles)
  {
    const double dt = step.plate_step_s;
    const double steps =
      ((particles ? scene.simulation.settling_time_s : 0) + scene.simulation.end_time_s) / dt;
    if (std::isfinite(dt) && dt > 0 && steps <= most_plate_steps)
      return;
    const bool by_contact = particles && step.limited_by.rfind("contact", 0) == 0;
    const auto [parameter, value] =
      by_contact ?
        parameter_shortening_the_contact(scene.particles) :
        std::pair<std::string, double>{"Simulation/End time", scene.simulation.end_time_s};
    throw InputError(parameter,
                     format_number(value),
                     "a run of at most " + format_display(most_plate_steps) +
                       " plate steps: at the step of " + format_display(dt) + " s (set by " +
                       step.limited_by + ") the run takes " + format_display(steps) + " steps" +
                       (by_contact ? ". Larger, softer or denser particles (Particles/Radius, "
                                     "Young's modulus, Density) lengthen the contact and the "
                                     "step" :
                                     ". A shorter end time, or a coarser plate, would do"));
  }
} // namespace graindamp
