#include "src/coupling/run_warnings.h"

#include "src/base/text.h"
#include "src/base/threads.h"
#include "src/coupling/run_result.h"
#include "src/dem/dem.h"
#include "src/dem/dem_blocks.h"
#include "src/plate/accuracy_models.h"
#include "src/plate/plate_model.h"
#include "src/plate/plate_registry.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace graindamp
{
  namespace
  {
    // Resident memory of this process now (B), 0 where /proc is not there.
    double
    resident_bytes()
    {
      std::ifstream statm("/proc/self/statm");
      double        pages = 0, resident = 0;
      if (!(statm >> pages >> resident))
        return 0;
      return resident * static_cast<double>(sysconf(_SC_PAGE_SIZE));
    }

    std::string
    duration_in_words(const double s)
    {
      if (s < 120)
        return format_display(std::round(s)) + " s";
      if (s < 7200)
        return format_display(std::round(s / 60)) + " min";
      return format_display(std::round(s / 360) / 10) + " h";
    }

    void
    warn_long_or_large(const RunEstimate &e, std::vector<RunWarning> &warnings)
    {
      if (e.wall_s > long_run_wall_s)
        warnings.push_back({"long run",
                            "this run will take about " + duration_in_words(e.wall_s) + " (" +
                              format_display(e.plate_steps) + " plate steps; " + e.cause +
                              "); graindamp check SCENE gives the estimate without running",
                            e.wall_s});
      if (e.machine_memory_B > 0 && e.memory_B > large_run_memory_share * e.machine_memory_B)
        warnings.push_back({"large run",
                            "this run will need about " + format_estimate(e.memory_B / 1e9) +
                              " GB, more than a quarter of this machine's " +
                              format_estimate(e.machine_memory_B / 1e9) + " GB (" + e.cause + ")",
                            e.memory_B});
    }

    void
    warn_thick_plate(const Scene &scene, std::vector<RunWarning> &warnings)
    {
      const PlateDescription &p          = scene.plate;
      const double            ratio      = p.thickness_m / std::min(p.length_x_m, p.length_y_m);
      const double            band       = scene.simulation.frequency_band_Hz;
      const double            band_error = accuracy::kirchhoff_model_error(p, band);
      if (ratio > thin_plate_thickness_ratio || band_error > thin_plate_frequency_error)
        warnings.push_back(
          {"thin plate",
           "the plate is thick for Kirchhoff's thin-plate model: h / L = " +
             format_estimate(ratio) + ", and at the band's " + format_display(band) +
             " Hz its frequencies are about " + format_estimate(100 * band_error) +
             " % too high (the free edges' boundary layer and the shear and rotary inertia, "
             "against three-dimensional elasticity); Backend/FEM/Theory = mindlin models both",
           band_error});
    }

    void
    warn_contact_resolution(const TimeStepChoice &c, std::vector<RunWarning> &warnings)
    {
      const double steps = c.contact_time_s / c.time_step_s;
      if (std::isfinite(steps) && steps < fewest_steps_per_contact)
        warnings.push_back({"contact resolution",
                            "the shortest contact (" + format_display(c.contact_time_s) +
                              " s) spans only " + format_estimate(steps) +
                              " steps: its force and restitution are resolved poorly (the "
                              "automatic step gives " +
                              format_display(steps_per_contact_time) + ")",
                            steps});
    }

    // A heavy particle on a light plate's point (its contact rings fast on the point's mass)
    // or a contact dashpot stronger than the plate's impedance: at the step that resolves the
    // contacts, the explicit coupling would make energy (time_step.h); the plate step is held
    // below it, and the run costs that much more.
    void
    warn_coupling_holds_step(const TimeStepChoice &c, std::vector<RunWarning> &warnings)
    {
      const double ratio = std::min(c.contact_step_s, c.band_step_s) / c.coupling_step_s;
      if (std::isfinite(ratio) && ratio > coupling_step_ratio)
        warnings.push_back({"coupling",
                            "the coupling holds the plate step to " +
                              format_display(c.coupling_step_s) + " s, " + format_estimate(ratio) +
                              " times below the step the contacts need, for " + c.coupling_reason +
                              ": a longer one would make energy ('coupling unstable'); "
                              "fdtd's explicit plate shares the DEM's step",
                            ratio});
    }

    void
    warn_damping_sets_step(const TimeStepChoice &c, std::vector<RunWarning> &warnings)
    {
      const double ratio = c.plate_undamped_stable_step_s / c.plate_stable_step_s;
      if (c.limited_by.find("stiffness damping") != std::string::npos && ratio > damping_step_ratio)
        warnings.push_back(
          {"stiffness damping",
           "the plate's step is set by " + c.limited_by + ": the run takes " +
             format_estimate(ratio) +
             " times the steps it would without it (explicit stiffness damping shrinks the "
             "step like h^4 on fine grids and thick plates; a semi-implicit one would cost "
             "more, doc/theory.md 'fdtd: Kirchhoff finite differences')",
           ratio});
    }
  } // namespace


  namespace
  {
    // The particles a layer on the floor holds: its area at a 2-D packing of 0.85 over
    // pi r^2.
    double
    floor_capacity(const Scene &scene)
    {
      const ContainerGeometry &c    = scene.container;
      const double             r    = scene.particles.representative_radius_m();
      const double             wide = c.present ? c.x_max_m - c.x_min_m : scene.plate.length_x_m;
      const double             deep = c.present ? c.y_max_m - c.y_min_m : scene.plate.length_y_m;
      return 0.85 * wide * deep / (M_PI * r * r);
    }
  } // namespace

  double
  predicted_points_on_plate(const Scene &scene, const double particles)
  {
    return std::min(particles, 0.65 * floor_capacity(scene));
  }

  double
  predicted_settled_contacts(const Scene &scene, const double particles)
  {
    if (particles <= 0)
      return 0;
    const ContainerGeometry &c      = scene.container;
    const double             r      = scene.particles.representative_radius_m();
    const double             layers = particles / floor_capacity(scene);
    const double             pairs =
      particles * (layers <= 1 ? 0.5 * layers * layers : 0.5 + 0.18 * (layers - 1));
    const double sites =
      c.present ? 2 * (c.x_max_m - c.x_min_m + c.y_max_m - c.y_min_m) / (2 * r) : 0;
    return predicted_points_on_plate(scene, particles) + pairs +
           0.55 * sites * std::max(0.0, layers - 1);
  }

  double
  dem_step_cost_s(const Scene &scene, const double particles)
  {
    const double per_contact_s =
      dem_cost_per_contact_step_s +
      (scene.particles.resists_rotation() ? dem_cost_per_resisted_contact_step_s : 0.0) +
      (scene.particles.mixed() ? dem_cost_per_mixed_contact_step_s : 0.0);
    const double contacts = predicted_settled_contacts(scene, particles);
    const bool   parallel = contacts >= static_cast<double>(dem_blocks::contacts.parallel_from);
    const double one_s    = dem_cost_per_particle_step_s * particles + per_contact_s * contacts;
    return one_s * threads::time_factor(parallel ? dem_parallel_share : 0.0);
  }

  RunEstimate
  estimate_run(const Scene          &scene,
               const TimeStepChoice &step,
               const PlateModel     &plate,
               const DemModel       *dem,
               const long            settle_steps,
               const long            run_steps,
               const double          record_bytes)
  {
    RunEstimate e;
    e.plate_steps               = settle_steps + run_steps;
    const std::size_t particles = dem ? dem->particles().size() : 0;
    const double      dem_s     = dem_step_cost_s(scene, static_cast<double>(particles));
    const auto        points =
      static_cast<std::size_t>(predicted_points_on_plate(scene, static_cast<double>(particles)));
    e.wall_s =
      e.plate_steps * (tools_of(plate).step_cost_estimate_s(plate, points) + step.substeps * dem_s);
    e.memory_B =
      resident_bytes() + record_bytes + tools_of(plate).memory_estimate_B(plate, particles);
    e.machine_memory_B = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGE_SIZE);
    e.cause = "step " + format_display(step.time_step_s) + " s, set by " + step.limited_by;
    if (step.substeps > 1)
      e.cause += "; the plate's " + format_display(step.plate_step_s) + " s, set by " +
                 step.plate_limited_by;
    return e;
  }

  std::vector<RunWarning>
  warnings_before_run(const Scene          &scene,
                      const TimeStepChoice &step,
                      const PlateModel     &plate,
                      const DemModel       *dem,
                      const RunEstimate    &estimate)
  {
    std::vector<RunWarning> warnings;
    warn_long_or_large(estimate, warnings);
    if (plate.deforms() && plate.traits().thin_plate_model) // (rigid: no bending to model)
      warn_thick_plate(scene, warnings);
    if (dem)
      warn_contact_resolution(step, warnings), warn_coupling_holds_step(step, warnings);
    warn_damping_sets_step(step, warnings);
    return warnings;
  }

  void
  add_warnings_after_run(const RunResult &result, std::vector<RunWarning> &warnings)
  {
    if (!result.facts.has_particles)
      return;
    const double share = result.contacts.max_overlap_m / result.facts.particle_radius_m;
    if (share > largest_overlap_share)
      warnings.push_back({"overlap",
                          "the largest overlap was " + format_estimate(100 * share) +
                            " % of the radius: Hertz's law assumes overlaps of a few per cent "
                            "at most (stiffer particles, Particles/Young's modulus, or a "
                            "smaller force would keep them small)",
                          share});
    const EnergyBalance &e    = result.energy;
    const double         fall = -e.stored_change_J();
    if (e.input_J() > 0 && fall > largest_bed_fall_share * e.input_J())
      warnings.push_back(
        {"bed settling",
         "the bed sank during the run: its stored energy fell by " + format_estimate(fall) +
           " J, " + format_estimate(fall / e.input_J()) +
           " times the energy put in by the hammer or a shaken floor (it had not settled by "
           "t = 0, a longer Simulation/Settling time would let it, or the blows or the shaking "
           "packed it closer); the particles' dissipation counts "
           "that energy, and it differs from arrangement to arrangement (graindamp ensemble "
           "gives the spread)",
         fall / e.input_J()});
  }
} // namespace graindamp
