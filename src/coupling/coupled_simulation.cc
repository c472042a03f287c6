#include "src/coupling/coupled_simulation.h"

#include "src/base/binary_io.h"
#include "src/base/errors.h"
#include "src/base/progress.h"
#include "src/base/stop_signals.h"
#include "src/base/stopwatch.h"
#include "src/base/text.h"
#include "src/coupling/checkpoint.h"
#include "src/coupling/coupling_check.h"
#include "src/dem/contact/pair_properties.h"
#include "src/dem/particle_arrangement.h"
#include "src/io/record_rows.h"
#include "src/plate/plate_registry.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <tuple>

namespace graindamp
{
  namespace
  {
    using Clock = std::chrono::steady_clock;
    double
    seconds_since(const Clock::time_point start)
    {
      return std::chrono::duration<double>(Clock::now() - start).count();
    }

    constexpr long sanity_check_interval = 1024;

    // Thrown at a step's start after a stop signal's checkpoint: the run ends there.
    struct StopRequested
    {};

    long
    environment_step(const char *name)
    {
      const char *value = std::getenv(name);
      return value ? std::atol(value) : -1;
    }

    // Cuts `path` back to `bytes` (a checkpoint's length of it), refusing a file that is
    // shorter: not the one the checkpoint was written with.
    void
    truncate_to(const std::string &path, const long bytes, const std::string &checkpoint)
    {
      std::error_code   error;
      const std::size_t size = std::filesystem::file_size(path, error);
      if (error || size < static_cast<std::size_t>(bytes))
        throw InputError("--resume",
                         checkpoint,
                         "a checkpoint whose results folder holds what it wrote: " + path +
                           " is shorter than the " + std::to_string(bytes) +
                           " bytes the checkpoint recorded");
      std::filesystem::resize_file(path, static_cast<std::size_t>(bytes));
    }

    // A free plate (no corner springs) under particles and gravity has no equilibrium: their
    // weight, unopposed, drives plate and particles down together (w = -1.6 mm and falling at
    // 2.7 cm/s after 0.05 s of the paper's scene). Modelled consistently, the whole system
    // falls freely, and in its frame the particles weigh nothing and rest on nothing: the
    // damping that the scene asks about (particles pressed on the plate by their weight)
    // would not be there. A measured free plate hangs on soft supports, so the scene must say
    // what holds it up: refused, with what would work.
    void
    refuse_free_plate_under_weight(const Scene      &scene,
                                   const PlateModel &plate,
                                   const bool        particles)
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

    // A run of more plate steps than this is refused: 1e12 steps of the cheapest backend
    // (a few ns each) are hours, of the paper's scene (about 150 ns) half a year. Such a step
    // comes from a parameter at an absurd value (particles of E = 1e30 Pa step at 8e-15 s),
    // and counting its steps would overflow.
    constexpr double most_plate_steps = 1e12;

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
  } // namespace

  std::unique_ptr<DemModel>
  create_particles(const Scene &scene)
  {
    const bool from_file =
      scene.particles.arrangement != "lattice" && scene.particles.arrangement != "random";
    if (scene.particles.count == 0 && !from_file)
      return nullptr;
    const std::vector<Vec3> positions =
      arrange_particles(scene.particles, scene.plate, scene.container, scene.folder);
    const BoundaryMaterial boundary =
      BoundaryMaterial::isotropic(scene.plate.youngs_modulus_Pa, scene.plate.poissons_ratio);
    return std::make_unique<DemModel>(
      scene.particles, boundary, scene.container, scene.simulation.gravity_m_s2, positions);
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
    , plate_(backend_choice_ ? scene.make_plate(backend_choice_->chosen) : scene.make_plate())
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
      estimate_run(scene, step_, *plate_, dem_.get(), settle_steps_, run_steps_, record_bytes());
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
    std::vector<SurfacePoint> sensors;
    for (const auto &sensor : scene.sensors)
      sensors.push_back(sensor.position);
    plate_->locate(sensors, sensor_points_);
    stopwatch::seconds_per_tick(); // calibrated now, not inside the timed run
    // Faster than this is a blow-up, not physics.
    speed_limit_m_s_ = 1000 * std::max(step_.impact_speed_m_s, 1.0);
    blow_up_step_    = environment_step("GRAINDAMP_TEST_BLOW_UP_AT_STEP");
    kill_step_       = environment_step("GRAINDAMP_TEST_KILL_AT_STEP");
    term_step_       = environment_step("GRAINDAMP_TEST_TERM_AT_STEP");
    int_step_        = environment_step("GRAINDAMP_TEST_INT_AT_STEP");
  }

  CoupledSimulation::~CoupledSimulation() = default;

  CoupledSimulation::EnergyNow
  CoupledSimulation::energy_now() const
  {
    const PlateEnergies plate = plate_->energies();
    EnergyNow           now;
    now.parts[0] = plate.kinetic_J, now.parts[1] = plate.strain_J;
    if (dem_)
      {
        const DemEnergies particles = dem_->energies();
        now.parts[2] = particles.kinetic_J, now.parts[3] = particles.gravitational_J,
        now.parts[4] = particles.contact_J;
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
    const double dt = step_.plate_step_s;
    phase_start_    = Clock::now();
    if (from == 0)
      {
        plate_->enter_phase(0);
        dem_->set_settling_damping(scene_.simulation.settling_damping_1_s);
      }
    Progress progress(steps, from);
    for (long n = from; n < steps; ++n)
      {
        at_step_start(settling, n, result);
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
    result.settle_wall_time_s = wall_before_s_ + seconds_since(phase_start_);
    wall_before_s_            = 0;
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
        dem_timings_at_start_ = dem_->timings();
      }
    start_energy_                 = energy_now();
    result.energy.stored_start_J  = start_energy_.stored_J();
    result.energy.kinetic_start_J = start_energy_.kinetic_J();
  }

  void
  CoupledSimulation::start_records(const long run_steps, RunRecord &r)
  {
    const double      dt      = step_.plate_step_s;
    const std::size_t sensors = scene_.sensors.size();
    r.plate_step_s            = dt;
    r.stride                  = timeseries_stride();
    timeseries_filter_ =
      std::make_unique<DecimatingFilter>(DecimatingFilter::timeseries(r.stride, dt),
                                         1 + 3 * sensors);
    timeseries_input_.assign(1 + 3 * sensors, 0.0);
    r.timeseries_filter = timeseries_filter_->figures();
    r.samples.assign(sensors, {});
    r.spectra.plate_step_s = dt;
    r.spectra.acceleration_m_s2.assign(sensors, {});
    // The spectra's record serves the accelerance, A / F: none without a force on the plate.
    if (!excitation_applied_)
      return;
    // The spectra reach the band (the ensemble's figures in time) and the output's
    // highest frequency.
    const double top =
      std::max(scene_.simulation.frequency_band_Hz, scene_.maximum_output_frequency_Hz());
    spectra_filter_ =
      std::make_unique<DecimatingFilter>(DecimatingFilter::spectra(top, dt), 1 + sensors);
    spectra_input_.assign(1 + sensors, 0.0);
    r.spectra_filter = spectra_filter_->figures();
    r.spectra_kept   = true;
    r.spectra.stride = r.spectra_filter.specification.stride;
    const std::size_t samples =
      run_steps / r.spectra.stride + 2 * r.spectra_filter.taps / r.spectra.stride + 2;
    r.spectra.force_N.reserve(samples);
    for (auto &a : r.spectra.acceleration_m_s2)
      a.reserve(samples);
  }

  void
  CoupledSimulation::open_timeseries(const long offset, RunRecord &r)
  {
    const std::string &path = files_.timeseries_csv;
    if (path.empty())
      return;
    if (offset >= 0)
      {
        truncate_to(path, offset, files_.resume_from);
        timeseries_out_.open(path, std::ios::app);
      }
    else
      timeseries_out_.open(path);
    if (!timeseries_out_)
      throw std::runtime_error("cannot write " + path);
    if (offset < 0)
      write_timeseries_header(timeseries_out_, sensor_names(scene_.sensors));
    r.timeseries_csv = path;
  }

  void
  CoupledSimulation::record(const double force, const long step, RunRecord &r)
  {
    plate_->response(sensor_points_, sensor_samples_);
    const std::size_t sensors = sensor_samples_.size();
    if (step == 0)
      {
        // At rest outside the record: the force, v and a at 0, w where the plate settled
        // (under the particles' weight; 0 for the bare plate, w's zero).
        std::vector<double> rest(1 + 3 * sensors, 0.0);
        for (std::size_t k = 0; k < sensors; ++k)
          rest[1 + 3 * k] = sensor_samples_[k].displacement_m;
        timeseries_filter_->set_rest_values(rest);
      }
    timeseries_input_[0] = force;
    for (std::size_t k = 0; k < sensors; ++k)
      {
        const ResponseSample &x      = sensor_samples_[k];
        timeseries_input_[1 + 3 * k] = x.displacement_m;
        timeseries_input_[2 + 3 * k] = x.velocity_m_s;
        timeseries_input_[3 + 3 * k] = x.acceleration_m_s2;
      }
    ++r.steps;
    if (spectra_filter_)
      {
        spectra_input_[0] = force;
        for (std::size_t k = 0; k < sensors; ++k)
          spectra_input_[1 + k] = sensor_samples_[k].acceleration_m_s2;
        if (spectra_filter_->push(spectra_input_.data()))
          keep_spectra_sample(r);
      }
    if (timeseries_filter_->push(timeseries_input_.data()))
      keep_timeseries_row(r);
  }

  void
  CoupledSimulation::keep_spectra_sample(RunRecord &r)
  {
    const std::vector<double> &y = spectra_filter_->output();
    if (r.spectra.force_N.empty())
      r.spectra.first_sample = spectra_filter_->output_index();
    r.spectra.force_N.push_back(y[0]);
    for (std::size_t k = 0; k < r.spectra.acceleration_m_s2.size(); ++k)
      r.spectra.acceleration_m_s2[k].push_back(y[1 + k]);
  }

  void
  CoupledSimulation::keep_timeseries_row(RunRecord &r)
  {
    const std::vector<double> &y = timeseries_filter_->output();
    const long                 m = timeseries_filter_->output_index();
    if (r.rows++ == 0)
      r.first_row = m;
    const double t = static_cast<double>(m * r.stride) * r.plate_step_s;
    if (timeseries_out_.is_open())
      {
        write_timeseries_row(timeseries_out_, t, y);
        return;
      }
    r.sample_time_s.push_back(t);
    r.sample_force_N.push_back(y[0]);
    for (std::size_t k = 0; k < r.samples.size(); ++k)
      r.samples[k].push_back({y[1 + 3 * k], y[2 + 3 * k], y[3 + 3 * k]});
  }

  void
  CoupledSimulation::finish_records(RunRecord &r)
  {
    if (!timeseries_filter_)
      return;
    while (spectra_filter_ && spectra_filter_->drain())
      keep_spectra_sample(r);
    while (timeseries_filter_->drain())
      keep_timeseries_row(r);
    r.spectra.full_rate_steps = r.steps;
    if (timeseries_out_.is_open())
      {
        timeseries_out_.close();
        if (!timeseries_out_)
          throw std::runtime_error("cannot write " + r.timeseries_csv);
      }
  }

  void
  CoupledSimulation::run(const long from, const long steps, RunResult &result)
  {
    const double       dt   = step_.plate_step_s;
    const std::string &path = files_.particles_csv;
    if (dem_ && scene_.output.particle_interval_s > 0 && !path.empty())
      {
        if (particles_offset_ >= 0)
          {
            truncate_to(path, particles_offset_, files_.resume_from);
            particles_out_.open(path, std::ios::app);
          }
        else
          {
            particles_out_.open(path);
            particles_out_
              << "time_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s\n";
          }
        if (!particles_out_)
          throw std::runtime_error("cannot write " + path);
        particle_stride_ = std::max(1L, std::lround(scene_.output.particle_interval_s / dt));
      }
    if (scene_.output.vtk_interval_s > 0 && !files_.vtk_folder.empty())
      vtk_ =
        std::make_unique<VtkSeries>(files_.vtk_folder,
                                    std::max(1L, std::lround(scene_.output.vtk_interval_s / dt)),
                                    dt,
                                    scene_.plate,
                                    scene_.container,
                                    dem_ != nullptr);
    Progress progress(steps, from);
    phase_start_ = Clock::now();
    double t     = 0;
    for (long n = from; n < steps; ++n)
      {
        at_step_start(running, n, result);
        t = n * dt;
        if (particle_stride_ > 0 && n % particle_stride_ == 0)
          {
            const auto out_start = stopwatch::now();
            write_particle_rows(particles_out_, t, dem_->particles());
            result.timings.output_s += stopwatch::seconds_since(out_start);
          }
        if (vtk_ && n % vtk_->stride() == 0)
          {
            const auto out_start = stopwatch::now();
            vtk_->write_frame(n,
                              *plate_,
                              dem_ ? &dem_->particles() : nullptr,
                              dem_ ? dem_->radius() : 0.0);
            result.timings.output_s += stopwatch::seconds_since(out_start);
          }
        const double force = coupler_->advance(t);
        if (n == blow_up_step_)
          tools_of(*plate_).make_state_non_finite(*plate_);
        const auto record_start = stopwatch::now();
        record(force, n, result.record);
        result.timings.output_s += stopwatch::seconds_since(record_start);
        ++result.steps;
        if (n % sanity_check_interval == 0)
          check_sanity(t);
        progress.update(n, "running", t);
      }
    check_sanity(t);
    progress.finish();
    result.wall_time_s = wall_before_s_ + seconds_since(phase_start_);
    if (particles_out_.is_open())
      {
        particles_out_.close();
        if (!particles_out_)
          throw std::runtime_error("cannot write " + path);
      }
  }

  RunResult
  CoupledSimulation::simulate(const std::string &particles_csv, const std::string &timeseries_csv)
  {
    return simulate(RunFiles{particles_csv, timeseries_csv, "", "", ""});
  }

  RunResult
  CoupledSimulation::simulate(const RunFiles &files)
  {
    files_ = files;
    if (!files.checkpoint_folder.empty() && scene_.output.checkpoint_interval_s > 0)
      checkpoint_stride_ =
        std::max(1L, std::lround(scene_.output.checkpoint_interval_s / step_.plate_step_s));
    RunResult result;
    result.time_step      = step_;
    result.facts          = facts();
    result.particles      = dem_ ? static_cast<long>(dem_->particles().size()) : 0;
    result.settle_steps   = settle_steps_;
    const long run_steps  = run_steps_;
    result.estimate       = estimate_;
    result.warnings       = warnings_;
    result.backend_choice = backend_choice_;
    start_records(run_steps, result.record);

    plate_->prepare(plan(result.settle_steps, run_steps));
    result.setup_wall_time_s = stopwatch::seconds_since(setup_start_);
    // From the start: the settling (none without particles), then the energy accounts.
    Position at{settling, 0, -1};
    if (!files.resume_from.empty())
      at = load_checkpoint(files.resume_from, result);
    open_timeseries(at.timeseries_offset, result.record);
    try
      {
        if (at.phase == settling)
          {
            if (result.settle_steps > 0)
              settle(at.step, result.settle_steps, result);
            start_energy_accounts(result);
            at.step = 0;
          }
        run(at.step, run_steps, result);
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
        timeseries_out_.close();
        particles_out_.close();
        return result;
      }
    finish_records(result.record);
    finish(result);
    if (result.status == "ok")
      if (std::string failure = coupling_failure(result.energy, plate_->name(), step_);
          !failure.empty())
        result.status = "coupling unstable", result.message = std::move(failure);
    add_warnings_after_run(result, result.warnings);
    return result;
  }

  void
  CoupledSimulation::at_step_start(const Phase phase, const long n, RunResult &result)
  {
    const long step = phase == settling ? n : settle_steps_ + n;
    if (step == term_step_)
      std::raise(SIGTERM);
    if (step == int_step_)
      std::raise(SIGINT);
    if (files_.checkpoint_folder.empty())
      return;
    const int  signal = stop_signal();
    const bool due =
      checkpoint_stride_ > 0 && step > 0 && step % checkpoint_stride_ == 0 && step != resumed_at_;
    if (due || signal != 0)
      write_checkpoint(phase, n, result);
    if (signal != 0)
      {
        result.stop_signal = signal;
        stopped_at_        = step;
        throw StopRequested();
      }
    if (step == kill_step_)
      std::raise(SIGKILL);
  }

  void
  CoupledSimulation::save_record(std::ostream &out, const RunRecord &r) const
  {
    binary::write_tag(out, "records");
    for (const long v : {r.steps, r.stride, r.first_row, r.rows, r.spectra.first_sample})
      binary::write(out, v);
    binary::write_vector(out, r.spectra.force_N);
    for (const std::vector<double> &a : r.spectra.acceleration_m_s2)
      binary::write_vector(out, a);
    binary::write_vector(out, r.sample_time_s);
    binary::write_vector(out, r.sample_force_N);
    for (const std::vector<ResponseSample> &x : r.samples)
      binary::write_vector(out, x);
    if (spectra_filter_)
      spectra_filter_->save_state(out);
    timeseries_filter_->save_state(out);
  }

  void
  CoupledSimulation::load_record(std::istream &in, RunRecord &r)
  {
    binary::expect_tag(in, "records");
    r.steps = binary::read<long>(in);
    if (binary::read<long>(in) != r.stride)
      throw std::runtime_error("records of another sample interval");
    r.first_row            = binary::read<long>(in);
    r.rows                 = binary::read<long>(in);
    r.spectra.first_sample = binary::read<long>(in);
    binary::read_vector(in, r.spectra.force_N);
    for (std::vector<double> &a : r.spectra.acceleration_m_s2)
      binary::read_vector(in, a);
    binary::read_vector(in, r.sample_time_s);
    binary::read_vector(in, r.sample_force_N);
    for (std::vector<ResponseSample> &x : r.samples)
      binary::read_vector(in, x);
    if (spectra_filter_)
      spectra_filter_->load_state(in);
    timeseries_filter_->load_state(in);
  }

  void
  CoupledSimulation::write_checkpoint(const Phase phase, const long n, RunResult &result)
  {
    const auto start = Clock::now();
    const long step  = phase == settling ? n : settle_steps_ + n;
    // The CSV files as long as the checkpoint says, and on the disk before it is.
    long timeseries_bytes = -1, particles_bytes = -1;
    for (auto [out, path, bytes] :
         {std::tuple{&timeseries_out_, &files_.timeseries_csv, &timeseries_bytes},
          std::tuple{&particles_out_, &files_.particles_csv, &particles_bytes}})
      if (out->is_open())
        {
          out->flush();
          *bytes = static_cast<long>(out->tellp());
          if (!*out)
            throw std::runtime_error("cannot write " + *path);
          checkpoint::sync_file(*path);
        }
    std::ostringstream out(std::ios::binary);
    checkpoint::write_header(out,
                             {checkpoint::checkpoint_format,
                              checkpoint::build_version(),
                              checkpoint::scene_text(*scene_.parameters),
                              step,
                              plate_->name()});
    binary::write_tag(out, "run");
    binary::write<int>(out, phase);
    for (const long v :
         {n, settle_steps_, run_steps_, result.steps, timeseries_bytes, particles_bytes})
      binary::write(out, v);
    // The wall time of the phase so far (only for summary.json's figures).
    binary::write(out, result.settle_wall_time_s);
    binary::write(out, wall_before_s_ + seconds_since(phase_start_));
    binary::write(out, result.timings.output_s);
    binary::write(out, start_energy_.parts);
    binary::write(out, result.energy.stored_start_J);
    binary::write(out, result.energy.kinetic_start_J);
    binary::write(out, dem_timings_at_start_);
    save_record(out, result.record);
    coupler_->save_state(out);
    plate_->save_state(out);
    if (dem_)
      dem_->save_state(out);
    binary::write_tag(out, "end");
    const std::string bytes = out.str();
    CheckpointFacts  &facts = result.checkpoints;
    facts.last              = checkpoint::write(files_.checkpoint_folder, step, bytes);
    facts.last_bytes        = static_cast<double>(bytes.size());
    facts.write_s += seconds_since(start);
    ++facts.written;
  }

  CoupledSimulation::Position
  CoupledSimulation::load_checkpoint(const std::string &file, RunResult &result)
  {
    const checkpoint::Header header = checkpoint::resume_header(file, *scene_.parameters);
    if (header.plate_backend != plate_->name())
      throw InputError("--resume",
                       file,
                       "a checkpoint of a plate on " + plate_->name() +
                         ", the backend this run builds; it holds one on " + header.plate_backend);
    std::ifstream in(file, std::ios::binary);
    Position      at{settling, 0, -1};
    try
      {
        checkpoint::read_header(in);
        binary::expect_tag(in, "run");
        const int phase = binary::read<int>(in);
        at.phase        = phase == running ? running : settling;
        at.step         = binary::read<long>(in);
        if (binary::read<long>(in) != settle_steps_ || binary::read<long>(in) != run_steps_)
          throw std::runtime_error("another number of steps");
        result.steps                  = binary::read<long>(in);
        at.timeseries_offset          = binary::read<long>(in);
        particles_offset_             = binary::read<long>(in);
        result.settle_wall_time_s     = binary::read<double>(in);
        wall_before_s_                = binary::read<double>(in);
        result.timings.output_s       = binary::read<double>(in);
        start_energy_.parts           = binary::read<decltype(start_energy_.parts)>(in);
        result.energy.stored_start_J  = binary::read<double>(in);
        result.energy.kinetic_start_J = binary::read<double>(in);
        dem_timings_at_start_         = binary::read<DemTimings>(in);
        load_record(in, result.record);
        coupler_->load_state(in);
        // The phase's damping (and a factorised matrix) first; then the state, which
        // overwrites what entering the phase derives from it.
        plate_->enter_phase(at.phase == running && settle_steps_ > 0 ? 1 : 0);
        plate_->load_state(in);
        if (dem_)
          dem_->load_state(in);
        binary::expect_tag(in, "end");
      }
    catch (const std::runtime_error &e)
      {
        throw InputError("--resume",
                         file,
                         std::string("a complete checkpoint; reading it: ") + e.what());
      }
    if (!files_.timeseries_csv.empty() && at.timeseries_offset < 0)
      throw InputError("--resume", file, "a checkpoint of a run that wrote timeseries.csv");
    resumed_at_                          = header.step;
    result.checkpoints.resumed_from_step = header.step;
    return at;
  }

  double
  CoupledSimulation::record_bytes() const
  {
    // The spectra's record: the force and each sensor's acceleration at 8 times the top
    // frequency (DecimatingFilter::spectra), kept with an excitation only; timeseries.csv
    // is written as the run goes. And the records' filters, whose length grows with their
    // stride (a plate step far below the sample interval).
    const double      dt      = step_.plate_step_s;
    const std::size_t sensors = scene_.sensors.size();
    const double      filters =
      DecimatingFilter::memory_bytes(DecimatingFilter::timeseries(timeseries_stride(), dt),
                                     1 + 3 * sensors);
    if (!excitation_applied_)
      return filters;
    const double top =
      std::max(scene_.simulation.frequency_band_Hz, scene_.maximum_output_frequency_Hz());
    return filters +
           DecimatingFilter::memory_bytes(DecimatingFilter::spectra(top, dt), 1 + sensors) +
           8.0 * (1 + static_cast<double>(sensors)) * (scene_.simulation.end_time_s * 8 * top + 2);
  }

  long
  CoupledSimulation::timeseries_stride() const
  {
    const double interval = scene_.output.sample_interval_s;
    return interval > 0 ? std::max(1L, std::lround(interval / step_.plate_step_s)) : 1L;
  }

  void
  CoupledSimulation::finish(RunResult &result)
  {
    const PlateEnergies plate_energy = plate_->energies();
    EnergyBalance      &energy       = result.energy;
    energy.excitation_work_J         = plate_energy.hammer_work_J;
    energy.supplied_J                = plate_energy.supplied_J;
    energy.dissipated_plate_J        = plate_energy.dissipated_J;
    const EnergyNow end              = energy_now();
    energy.stored_end_J              = end.stored_J();
    energy.kinetic_end_J             = end.kinetic_J();
    energy.largest_part_change_J     = 0;
    for (std::size_t i = 0; i < end.parts.size(); ++i)
      energy.largest_part_change_J =
        std::max(energy.largest_part_change_J, std::abs(end.parts[i] - start_energy_.parts[i]));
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
        result.timings.dem_parts  = dem_->timings() - dem_timings_at_start_;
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
