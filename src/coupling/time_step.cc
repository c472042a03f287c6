#include "src/coupling/time_step.h"

#include "src/base/errors.h"
#include "src/base/text.h"
#include "src/dem/contact/contact_law.h"
#include "src/dem/contact/pair_properties.h"
#include "src/dem/dem.h"
#include "src/dem/particle_arrangement.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace graindamp
{
  namespace
  {
    constexpr double infinity = std::numeric_limits<double>::infinity();

    // The contact time and stability limit of the stiffest pair type at v_max.
    void
    contact_limits(const Scene          &scene,
                   const DemModel       &dem,
                   const PlateStepFacts &plate,
                   TimeStepChoice       &c)
    {
      double highest = -infinity;
      for (const double z : dem.particles().z)
        highest = std::max(highest, z + dem.radius());
      c.impact_speed_m_s = largest_impact_speed(scene, plate, highest);
      for (const ContactLaw *law : {&dem.particle_law(), &dem.boundary_law()})
        {
          c.contact_time_s = std::min(c.contact_time_s, law->contact_time(c.impact_speed_m_s));
          c.dem_stable_step_s =
            std::min(c.dem_stable_step_s, law->stable_time_step(c.impact_speed_m_s));
        }
    }

    // The contact's dashpot on a subcycling plate. The plate takes over its step the force
    // the DEM computed from the surface's velocity at the step's start, F = c (v_p - v_s);
    // the velocity of the plate's point under it answers by c Dt / m_pt on the plate's
    // smallest point mass m_pt, but by at most c / Z, Z = 8 sqrt(D rho h) the impedance of
    // the plate (an infinite plate's point moves at F / Z under a force held longer than
    // its mesh's period). A gain above one is an explicit dashpot that overshoots: the
    // surface's velocity alternates and grows from step to step, and the contact, which
    // cannot pull, chatters on the energy the coupling makes. So a dashpot stronger than the
    // plate's impedance (a heavy, damped particle on a thin plate; a contact that kills its
    // rebound) holds the plate step to m_pt / c. c is the boundary law's at the largest
    // overlap of an impact at v_max.
    void
    dashpot_limit(const Scene         &scene,
                  const DemModel      &dem,
                  const TimeStepNeeds &needs,
                  TimeStepChoice      &c)
    {
      // (GRAINDAMP_TEST_NO_DASHPOT_LIMIT: the tests' way to a coupling that makes energy.)
      if (std::getenv("GRAINDAMP_TEST_NO_DASHPOT_LIMIT"))
        return;
      const double dashpot = dem.boundary_law().peak_dashpot_N_s_m(c.impact_speed_m_s);
      const double impedance =
        8 * std::sqrt(scene.plate.flexural_rigidity_N_m() * scene.plate.mass_per_area_kg_m2());
      if (!(dashpot > coupling_dashpot_gain * impedance))
        return;
      const double step = coupling_dashpot_gain * needs.point_mass_kg / dashpot;
      if (step < c.coupling_step_s)
        c.coupling_step_s = step,
        c.coupling_reason = "the contact's dashpot (" + format_display(dashpot) +
                            " N s/m) on the plate's point mass, above its impedance " +
                            format_display(impedance) + " N s/m";
    }

    // The plate's own limit: 0.9 of its stable step, its preferred step, the band, and
    // for a subcycling plate with particles the contacts' resolution and the coupling's
    // stability.
    double
    plate_limit(const TimeStepChoice &c, std::string &limited_by)
    {
      const double stable = plate_step_fraction * c.plate_stable_step_s;
      if (c.plate_preferred_is_explicit)
        {
          limited_by = c.plate_preferred_reason;
          return std::min(stable, c.plate_preferred_step_s);
        }
      double limit = c.band_step_s;
      limited_by   = "band";
      if (c.contact_step_s < limit)
        limit      = c.contact_step_s,
        limited_by = "contact resolution: t_c / " + format_display(plate_steps_per_contact_time);
      if (c.coupling_step_s < limit)
        limit = c.coupling_step_s, limited_by = "coupling stability: " + c.coupling_reason;
      if (c.plate_preferred_step_s < limit)
        limit      = c.plate_preferred_step_s,
        limited_by = "plate accuracy: " + c.plate_preferred_reason;
      if (stable < limit)
        limit = stable, limited_by = "plate stability";
      if (limited_by == "plate stability" && !c.plate_stable_reason.empty())
        limited_by += ": " + c.plate_stable_reason;
      return limit;
    }

    void
    check_user_step(const double          user,
                    const TimeStepChoice &c,
                    const PlateStepFacts &plate,
                    const bool            subcycles)
    {
      if (user > c.coupling_step_s)
        throw InputError("Simulation/Time step",
                         format_number(user),
                         "0 (automatic) or at most " + format_limit(c.coupling_step_s) +
                           " s, the coupling's stability limit on the " + plate.name + " plate (" +
                           c.coupling_reason + ")");
      if (!subcycles && user > c.plate_stable_step_s)
        throw InputError("Simulation/Time step",
                         format_number(user),
                         "0 (automatic) or at most " + format_limit(c.plate_stable_step_s) +
                           " s, the stable step of the " + plate.name + " plate");
      if (user > c.dem_stable_step_s)
        throw InputError("Simulation/Time step",
                         format_number(user),
                         "0 (automatic) or at most " + format_limit(c.dem_stable_step_s) +
                           " s, the stability limit of the stiffest contact at the largest "
                           "impact speed of the scene (" +
                           format_display(c.impact_speed_m_s) + " m/s)");
    }
  } // namespace

  long
  plate_steps_for(const double duration_s, const double step_s)
  {
    return static_cast<long>(std::ceil(duration_s / step_s - 1e-9));
  }

  PlateStepFacts
  PlateStepFacts::of(const PlateModel &plate, const double frequency_band_Hz)
  {
    return {plate.name(),
            plate.deforms(),
            plate.prescribed_speed_m_s(),
            plate.time_step_needs(frequency_band_Hz)};
  }

  double
  largest_impact_speed(const Scene          &scene,
                       const PlateStepFacts &plate,
                       const double          highest_particle_m)
  {
    const double surface = 0.5 * scene.plate.thickness_m;
    const double fall    = scene.container.present ? scene.container.height_m :
                                                     std::max(0.0, highest_particle_m - surface);
    const double shaker  = plate.prescribed_speed_m_s;
    const double drive =
      scene.excitation.active() && plate.deforms ?
        std::abs(scene.excitation.peak_force_N()) /
          (8 * std::sqrt(scene.plate.flexural_rigidity_N_m() * scene.plate.mass_per_area_kg_m2())) :
        0;
    const double v = std::sqrt(2 * scene.simulation.gravity_m_s2 * fall) + 2 * shaker + 2 * drive;
    return std::max(v, 0.1);
  }

  double
  plate_contact_time_s(const Scene &scene)
  {
    const ContactLaw law(boundary_contact_kinds(
      scene.particles,
      BoundaryMaterial::isotropic(scene.plate.youngs_modulus_Pa, scene.plate.poissons_ratio)));
    double           highest = 0; // only a bed without a container falls from its arrangement's top
    if (!scene.container.present)
      {
        const ParticleStart start =
          start_particles(scene.particles, scene.plate, scene.container, scene.folder);
        for (std::size_t k = 0; k < start.positions.size(); ++k)
          highest = std::max(highest, start.positions[k].z + start.radii[k]);
      }
    return law.contact_time(largest_impact_speed(scene, PlateStepFacts{}, highest));
  }

  TimeStepChoice
  choose_time_step(const Scene &scene, const DemModel *dem, const PlateModel &plate)
  {
    return choose_time_step(scene,
                            dem,
                            PlateStepFacts::of(plate, scene.simulation.frequency_band_Hz));
  }

  TimeStepChoice
  choose_time_step(const Scene &scene, const DemModel *dem, const PlateStepFacts &plate)
  {
    TimeStepChoice       c;
    const TimeStepNeeds &needs     = plate.needs;
    c.plate_stable_step_s          = needs.stable_s;
    c.plate_stable_reason          = needs.stable_reason;
    c.plate_undamped_stable_step_s = needs.undamped_stable_s;
    c.plate_preferred_step_s       = needs.preferred_s;
    c.plate_preferred_reason       = needs.preferred_reason;
    c.plate_preferred_is_explicit  = needs.preferred_is_explicit;
    c.band_step_s    = 1 / (steps_per_band_period * scene.simulation.frequency_band_Hz);
    c.contact_time_s = c.dem_stable_step_s = infinity;
    if (dem)
      contact_limits(scene, *dem, plate, c);
    const bool extrapolated = needs.subcycles && needs.extrapolates_surface && dem;
    c.contact_step_s = extrapolated ? c.contact_time_s / plate_steps_per_contact_time : infinity;
    c.coupling_step_s =
      extrapolated ?
        (needs.coupling_radians_per_step > 0 ? needs.coupling_radians_per_step :
                                               coupling_radians_per_plate_step) /
          (M_PI / c.contact_time_s * std::sqrt(1 + dem->mass() / needs.point_mass_kg)) :
        infinity;
    c.coupling_reason = "the contact's oscillation on the plate's point mass";
    if (extrapolated)
      dashpot_limit(scene, *dem, needs, c);
    if (extrapolated && needs.extrapolation_step_s < c.coupling_step_s)
      c.coupling_step_s = needs.extrapolation_step_s,
      c.coupling_reason = needs.extrapolation_reason;
    const double limit = plate_limit(c, c.plate_limited_by);
    // A backend's own step (Backend/.../Time step) replaces the plate's limits, but not the
    // coupling's stability with particles.
    if (needs.preferred_is_explicit && needs.preferred_s > c.coupling_step_s)
      throw InputError(needs.preferred_reason,
                       format_number(needs.preferred_s),
                       "0 (automatic) or at most " + format_limit(c.coupling_step_s) +
                         " s with particles, the coupling's stability limit on the " + plate.name +
                         " plate (" + c.coupling_reason + ")");

    const double user = scene.simulation.time_step_s;
    if (user > 0)
      {
        check_user_step(user, c, plate, needs.subcycles);
        c.time_step_s = user;
        c.limited_by  = "user";
      }
    else if (dem)
      {
        c.time_step_s = c.contact_time_s / steps_per_contact_time;
        c.limited_by  = "contact";
        // A plate that needs a shorter step than the DEM's (explicit, or a subcycling plate
        // whose coupling with a heavy particle on a light plate rings fast: a 1 mm plate on
        // `fem`) sets both.
        if (limit < c.time_step_s)
          c.time_step_s = limit, c.limited_by = c.plate_limited_by;
      }
    else
      c.time_step_s = limit, c.limited_by = c.plate_limited_by;

    // Subcycling: the largest multiple of the DEM step within the plate's limit.
    c.substeps     = dem && needs.subcycles ?
                       std::max(1, static_cast<int>(std::floor(limit / c.time_step_s * (1 + 1e-12)))) :
                       1;
    c.plate_step_s = c.substeps * c.time_step_s;
    if (c.substeps == 1 && !dem)
      c.plate_limited_by = c.limited_by;
    else if (c.substeps == 1)
      c.plate_limited_by = "the DEM step (" + c.limited_by + ")";
    return c;
  }
} // namespace graindamp
