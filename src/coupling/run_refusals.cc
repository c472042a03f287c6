#include "src/coupling/run_refusals.h"

#include "src/base/errors.h"
#include "src/base/text.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace graindamp
{
  namespace
  {
    // Hertz's contact time goes like r (rho / E)^(2/5): its logarithm for a species, at its
    // smallest radius.
    double
    log_contact_time(const SpeciesParameters &s)
    {
      return std::log(s.smallest_radius_m()) +
             0.4 * std::log(s.density_kg_m3 / s.youngs_modulus_Pa);
    }

    // The parameter of the species with the shortest contact that shortened it most against
    // the defaults (ParticleParameters): its smallest radius, Young's modulus or density.
    std::pair<std::string, double>
    parameter_shortening_the_contact(const ParticleParameters &p)
    {
      const std::vector<SpeciesParameters> all      = p.species();
      std::size_t                          shortest = 0;
      for (std::size_t a = 1; a < all.size(); ++a)
        if (log_contact_time(all[a]) < log_contact_time(all[shortest]))
          shortest = a;
      const SpeciesParameters &s = all[shortest];
      const std::string        section =
        shortest == 0 ? "Particles/" : "Particles/Species " + std::to_string(shortest + 1) + "/";
      const ParticleParameters defaults;
      const double             by_radius = std::log(defaults.radius_m / s.smallest_radius_m());
      const double by_modulus = 0.4 * std::log(s.youngs_modulus_Pa / defaults.youngs_modulus_Pa);
      const double by_density = 0.4 * std::log(defaults.density_kg_m3 / s.density_kg_m3);
      if (by_radius >= by_modulus && by_radius >= by_density)
        return {section +
                  (s.size.varies() ? "Size/" + s.size.smallest_radius_parameter() : "Radius"),
                s.smallest_radius_m()};
      if (by_modulus >= by_density)
        return {section + "Young's modulus", s.youngs_modulus_Pa};
      return {section + "Density", s.density_kg_m3};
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
