#include "src/coupling/coupled_simulation.h"

#include "src/base/errors.h"
#include "src/base/progress.h"
#include "src/base/stop_signals.h"
#include "src/base/stopwatch.h"
#include "src/base/text.h"
#include "src/coupling/coupling_check.h"
#include "src/coupling/run_refusals.h"
#include "src/dem/contact/pair_properties.h"
#include "src/dem/particle_arrangement.h"

#include <algorithm>
#include <cmath>
#include <csignal>

namespace graindamp
{
  namespace
  {
    constexpr long sanity_check_interval = 1024;

    // Thrown at a step's start after a stop signal's checkpoint: the run ends there.
    struct StopRequested
    {};
  } // namespace

  std::unique_ptr<DemModel>
  create_particles(const Scene &scene)
  {
    const bool from_file =
      scene.particles.arrangement != "lattice" && scene.particles.arrangement != "random";
    if (scene.particles.total_count() == 0 && !from_file)
      return nullptr;
    const ParticleStart start =
      start_particles(scene.particles, scene.plate, scene.container, scene.folder);
    const BoundaryMaterial boundary =
      BoundaryMaterial::isotropic(scene.plate.youngs_modulus_Pa, scene.plate.poissons_ratio);
    auto dem = std::make_unique<DemModel>(scene.particles,
                                          boundary,
                                          scene.container,
                                          scene.simulation.gravity_m_s2,
                                          start.positions,
                                          start.radii,
                                          start.species);
    if (!start.velocities.empty() || !start.spins.empty())
      dem->set_initial_motion(start.velocities, start.spins);
    return dem;
  }

  double
  EnergyBalance::balance_error() const
  {
    const double residual =
      input_J() - stored_change_J() - dissipated_J() - lost_J - coupling_defect_J;
    // Terms below the round-off of the stored energy itself carry no information.
    const double scale = std::max({std::abs(input_J()),
                                   std::abs(stored_change_J()),
                                   std::abs(dissipated_J()),
                                   std::abs(lost_J),
                                   std::abs(coupling_defect_J),
                                   std::abs(kinetic_start_J),
                                   std::abs(kinetic_end_J),
                                   largest_part_change_J,
                                   1e-12 * std::abs(stored_start_J),
                                   1e-300});
    return std::abs(residual) / scale;
  }

  CoupledSimulation::CoupledSimulation(const Scene &scene, const std::string &resumed_backend)
    : scene_(scene)
    , setup_start_(stopwatch::now())
    , backend_choice_(scene.backend_type() == "auto" ?
                        std::optional(choose_backend(scene, resumed_backend)) :
                        std::nullopt)
    , plate_(backend_choice_ ?
               scene.make_plate(backend_choice_->chosen, backend_choice_->chosen_settings) :
               scene.make_plate())
    , dem_(create_particles(scene))
  {
    refuse_free_plate_under_weight(scene, *plate_, dem_ != nullptr);
    step_ = choose_time_step(scene, dem_.get(), *plate_);
    refuse_an_endless_run(scene, step_, dem_ != nullptr);
    settle_steps_ =
      dem_ ? plate_steps_for(scene.simulation.settling_time_s, step_.plate_step_s) : 0;
    run_steps_          = plate_steps_for(scene.simulation.end_time_s, step_.plate_step_s);
    excitation_applied_ = scene.excitation.active() && plate_->deforms();
    estimate_ =
      estimate_run(scene,
                   step_,
                   *plate_,
                   dem_.get(),
                   settle_steps_,
                   run_steps_,
                   RunRecorder::record_bytes(scene, step_.plate_step_s, excitation_applied_));
    warnings_ = warnings_before_run(scene, step_, *plate_, dem_.get(), estimate_);
    excitation_status_ =
      !scene.excitation.active() ? "none" :
      excitation_applied_        ? "applied" :
                                   "ignored: the " + plate_->name() + " backend does not deform";
    coupler_ = std::make_unique<Coupler>(*plate_,
                                         dem_.get(),
                                         excitation_applied_ ? &scene_.excitation : nullptr,
                                         step_.time_step_s,
                                         step_.substeps);
    recorder_ =
      std::make_unique<RunRecorder>(scene_, *plate_, step_.plate_step_s, excitation_applied_);
    stopwatch::seconds_per_tick(); // calibrated now, not inside the timed run
    // Faster than this is a blow-up, not physics.
    speed_limit_m_s_ = 1000 * std::max(step_.impact_speed_m_s, 1.0);
    hooks_           = RunTestHooks::from_environment();
  }

  CoupledSimulation::~CoupledSimulation() = default;

  StoredEnergyParts
  CoupledSimulation::energy_now() const
  {
    const PlateEnergies plate = plate_->energies();
    StoredEnergyParts   now;
    now.plate_kinetic_J = plate.kinetic_J, now.plate_strain_J = plate.strain_J;
    if (dem_)
      {
        const DemEnergies particles  = dem_->energies();
        now.particle_kinetic_J       = particles.kinetic_J,
        now.particle_gravitational_J = particles.gravitational_J,
        now.particle_contact_J       = particles.contact_J;
      }
    return now;
  }

  void
  CoupledSimulation::check_sanity(const double t) const
  {
    if (!plate_->state_is_sane())
      throw BlowUpError("the " + plate_->name() +
                        " plate's state became non-finite or unbounded at t = " + format_number(t) +
                        " s");
    if (dem_ && !dem_->state_is_sane(speed_limit_m_s_))
      throw BlowUpError("a particle's state became non-finite or faster than " +
                        format_number(speed_limit_m_s_) + " m/s at t = " + format_number(t) + " s");
  }

  RunPlan
  CoupledSimulation::plan(const long settle_steps, const long run_steps) const
  {
    const double dt = step_.plate_step_s;
    RunPlan      p;
    p.time_step_s = dt;
    if (settle_steps > 0)
      p.phases.push_back(
        {"settling", -settle_steps * dt, settle_steps, scene_.simulation.settling_damping_1_s});
    p.phases.push_back({"run", 0.0, run_steps, 0.0});
    return p;
  }

  void
  CoupledSimulation::settle(const long from, const long steps, RunResult &result)
  {
    // The particles fall and come to rest on the plate, which carries their weight; extra
    // damping removes the kinetic energy of the drop. (Resumed, the plate's phase and the
    // particles' damping are the checkpoint's.)
    const double dt       = step_.plate_step_s;
    progress_.stage_start = std::chrono::steady_clock::now();
    if (from == 0)
      {
        plate_->enter_phase(0);
        dem_->set_settling_damping(scene_.simulation.settling_damping_1_s);
      }
    Progress progress(steps, from);
    for (long n = from; n < steps; ++n)
      {
        at_step_start(RunStage::settling, n, result);
        const double t = (n - steps) * dt;
        // The forces at t = 0, which the last window computes at its end, are the run's:
        // without the settling drag.
        if (n + 1 == steps)
          dem_->set_settling_damping(0);
        coupler_->advance(t);
        if (n % sanity_check_interval == 0)
          check_sanity(t);
        progress.update(n, "settling", t);
      }
    progress.finish();
    dem_->set_settling_damping(0);
    result.settle_wall_time_s = progress_.stage_wall_s();
    progress_.wall_before_s   = 0;
  }

  void
  CoupledSimulation::start_energy_accounts(RunResult &result)
  {
    // From t = 0 only the physical parameters act; the energy accounts start here.
    plate_->enter_phase(result.settle_steps > 0 ? 1 : 0);
    coupler_->reset_timings();
    if (dem_)
      {
        dem_->reset_energy_accounts();
        dem_->reset_statistics();
        progress_.dem_timings_at_start = dem_->timings();
        if (result.settle_steps == 0)
          {
            coupler_->compute_start_forces();
            dem_->start_energies_at_level();
          }
      }
    progress_.start_energy        = energy_now();
    result.energy.stored_start_J  = progress_.start_energy.stored_J();
    result.energy.kinetic_start_J = progress_.start_energy.kinetic_J();
  }

  // The run proper: every plate step, the snapshots due, the coupled step, the records.
  void
  CoupledSimulation::run(const long from,
                         const long steps,
                         const long particles_offset,
                         RunResult &result)
  {
    const double dt = step_.plate_step_s;
    snapshots_.open(scene_,
                    dem_.get(),
                    dt,
                    files_.particles_csv,
                    particles_offset,
                    files_.resume_from,
                    files_.vtk_folder);
    Progress progress(steps, from);
    progress_.stage_start = std::chrono::steady_clock::now();
    double t              = 0;
    for (long n = from; n < steps; ++n)
      {
        at_step_start(RunStage::running, n, result);
        t = n * dt;
        snapshots_.take(n, t, *plate_, dem_.get(), result.timings);
        const double force = coupler_->advance(t);
        hooks_.after_run_step(n, *plate_);
        record(force, n, result);
        if (n % sanity_check_interval == 0)
          check_sanity(t);
        progress.update(n, "running", t);
      }
    check_sanity(t);
    progress.finish();
    result.wall_time_s = progress_.stage_wall_s();
    snapshots_.close();
  }

  void
  CoupledSimulation::record(const double force, const long n, RunResult &result)
  {
    const auto record_start = stopwatch::now();
    recorder_->record(force, n, result.record);
    result.timings.output_s += stopwatch::seconds_since(record_start);
    ++result.steps;
  }

  RunResult
  CoupledSimulation::simulate(const std::string &particles_csv, const std::string &timeseries_csv)
  {
    return simulate(RunFiles{particles_csv, timeseries_csv, "", "", ""});
  }

  RunResult
  CoupledSimulation::simulate(const RunFiles &files)
  {
    files_                = files;
    const double interval = scene_.output.checkpoint_interval_s;
    checkpoints_ =
      std::make_unique<RunCheckpoints>(files.checkpoint_folder,
                                       !files.checkpoint_folder.empty() && interval > 0 ?
                                         std::max(1L, std::lround(interval / step_.plate_step_s)) :
                                         0L);
    RunResult result;
    result.time_step      = step_;
    result.facts          = facts();
    result.particles      = dem_ ? static_cast<long>(dem_->particles().size()) : 0;
    result.settle_steps   = settle_steps_;
    result.estimate       = estimate_;
    result.warnings       = warnings_;
    result.backend_choice = backend_choice_;
    recorder_->start(run_steps_, result.record);

    plate_->prepare(plan(result.settle_steps, run_steps_));
    result.setup_wall_time_s = stopwatch::seconds_since(setup_start_);
    const RunPosition at     = start_position(result);
    try
      {
        run_stages(at, result);
      }
    catch (const BlowUpError &e)
      {
        result.status  = "blow-up";
        result.message = e.what();
      }
    catch (const StopRequested &)
      {
        // The checkpoint holds the state; the records are continued from it, not finished.
        result.status  = "interrupted";
        result.message = std::string("stopped by ") +
                         (result.stop_signal == SIGINT ? "SIGINT" : "SIGTERM") + " at plate step " +
                         std::to_string(stopped_at_) + "; the state is in " +
                         result.checkpoints.last;
        recorder_->close();
        snapshots_.close(false);
        return result;
      }
    recorder_->finish(result.record);
    finish(result);
    if (result.status == "ok")
      if (std::string failure = coupling_failure(result.energy, plate_->name(), step_);
          !failure.empty())
        result.status = "coupling unstable", result.message = std::move(failure);
    add_warnings_after_run(result, result.warnings);
    return result;
  }

  // From the start (the settling, none without particles, then the energy accounts), or
  // from the checkpoint the run resumes; timeseries.csv opened for it.
  RunPosition
  CoupledSimulation::start_position(RunResult &result)
  {
    RunPosition at;
    if (!files_.resume_from.empty())
      {
        at = checkpoints_->load(files_.resume_from, parts(), progress_, result);
        if (!files_.timeseries_csv.empty() && at.timeseries_offset < 0)
          throw InputError("--resume",
                           files_.resume_from,
                           "a checkpoint of a run that wrote timeseries.csv");
      }
    recorder_->open_timeseries(files_.timeseries_csv,
                               at.timeseries_offset,
                               files_.resume_from,
                               result.record);
    return at;
  }

  void
  CoupledSimulation::run_stages(RunPosition at, RunResult &result)
  {
    if (at.stage == RunStage::settling)
      {
        if (result.settle_steps > 0)
          settle(at.step, result.settle_steps, result);
        start_energy_accounts(result);
        at.step = 0;
      }
    run(at.step, run_steps_, at.particles_offset, result);
  }

  RunParts
  CoupledSimulation::parts()
  {
    // The checkpoint records the plate's backend; under auto, the candidate chosen.
    const std::string plate_key =
      backend_choice_ ? candidate_key(backend_choice_->chosen, backend_choice_->chosen_settings) :
                        plate_->name();
    return {scene_,
            *plate_,
            plate_key,
            dem_.get(),
            *coupler_,
            *recorder_,
            snapshots_,
            settle_steps_,
            run_steps_};
  }

  void
  CoupledSimulation::at_step_start(const RunStage stage, const long n, RunResult &result)
  {
    const long step = stage == RunStage::settling ? n : settle_steps_ + n;
    hooks_.before_checkpoint(step);
    if (!checkpoints_->enabled())
      return;
    const int signal = stop_signal();
    if (checkpoints_->due(step) || signal != 0)
      checkpoints_->write(stage, n, step, parts(), progress_, result);
    if (signal != 0)
      {
        result.stop_signal = signal;
        stopped_at_        = step;
        throw StopRequested();
      }
    hooks_.after_checkpoint(step);
  }

  void
  CoupledSimulation::finish(RunResult &result)
  {
    const PlateEnergies plate_energy = plate_->energies();
    EnergyBalance      &energy       = result.energy;
    energy.excitation_work_J         = plate_energy.hammer_work_J;
    energy.supplied_J                = plate_energy.supplied_J;
    energy.dissipated_plate_J        = plate_energy.dissipated_J;
    const StoredEnergyParts end      = energy_now();
    energy.stored_end_J              = end.stored_J();
    energy.kinetic_end_J             = end.kinetic_J();
    energy.largest_part_change_J     = 0;
    const auto end_parts = end.as_array(), start_parts = progress_.start_energy.as_array();
    for (std::size_t i = 0; i < end_parts.size(); ++i)
      energy.largest_part_change_J =
        std::max(energy.largest_part_change_J, std::abs(end_parts[i] - start_parts[i]));
    energy.coupling_defect_J = coupler_->coupling_defect_J();
    const RunTimings output  = result.timings;
    result.timings           = coupler_->timings();
    result.timings.output_s  = output.output_s;
    if (dem_)
      {
        const DemEnergies e           = dem_->energies();
        energy.dissipated_particles_J = e.dissipated_J;
        energy.lost_J                 = e.lost_J;
        result.contacts               = dem_->statistics();
        result.particles_lost         = dem_->lost_particles();
        // The DEM's time includes reading the plate's surface: report that as coupling.
        result.timings.dem_parts  = dem_->timings() - progress_.dem_timings_at_start;
        result.timings.coupling_s = result.timings.dem_parts.coupling_s;
        result.timings.dem_s -= result.timings.coupling_s;
        result.timings.dem_parts.contacts_s -= result.timings.coupling_s;
        result.facts.neighbour_list_builds = dem_->neighbour_builds();
      }
  }

  RunFacts
  CoupledSimulation::facts() const
  {
    RunFacts f;
    f.backend            = plate_->name();
    f.excitation_status  = excitation_status_;
    f.excitation_applied = excitation_applied_;
    if (dem_)
      {
        f.has_particles          = true;
        f.particle_radius_m      = dem_->radius();
        f.damping_coefficient_pp = dem_->particle_law().damping_coefficient();
        f.damping_coefficient_pb = dem_->boundary_law().damping_coefficient();
        f.restitution_pp         = dem_->particle_law().restitution();
        f.restitution_pb         = dem_->boundary_law().restitution();
      }
    return f;
  }
} // namespace graindamp
