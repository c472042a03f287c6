#include "src/coupling/coupled_simulation.h"

#include "src/base/errors.h"
#include "src/base/progress.h"
#include "src/base/stopwatch.h"
#include "src/base/text.h"
#include "src/dem/contact/pair_properties.h"
#include "src/dem/particle_arrangement.h"
#include "src/io/results_writer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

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

    long
    steps_for(const double duration, const double dt)
    {
      return static_cast<long>(std::ceil(duration / dt - 1e-9));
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

  CoupledSimulation::CoupledSimulation(const Scene &scene)
    : scene_(scene)
    , plate_(scene.make_plate())
    , dem_(create_particles(scene))
  {
    refuse_free_plate_under_weight(scene, *plate_, dem_ != nullptr);
    step_         = choose_time_step(scene, dem_.get(), *plate_);
    settle_steps_ = dem_ ? steps_for(scene.simulation.settling_time_s, step_.plate_step_s) : 0;
    run_steps_    = steps_for(scene.simulation.end_time_s, step_.plate_step_s);
    estimate_ = estimate_run(step_, *plate_, dem_.get(), settle_steps_, run_steps_, record_bytes());
    warnings_ = warnings_before_run(scene, step_, *plate_, dem_.get(), estimate_);
    excitation_applied_ = scene.excitation.active() && plate_->deforms();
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
    if (const char *hook = std::getenv("GRAINDAMP_TEST_BLOW_UP_AT_STEP"))
      blow_up_step_ = std::atol(hook);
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
  CoupledSimulation::settle(const long steps, RunResult &result)
  {
    // The particles fall and come to rest on the plate, which carries their weight; extra
    // damping removes the kinetic energy of the drop.
    const double dt    = step_.plate_step_s;
    const auto   start = Clock::now();
    plate_->enter_phase(0);
    dem_->set_settling_damping(scene_.simulation.settling_damping_1_s);
    Progress progress(steps);
    for (long n = 0; n < steps; ++n)
      {
        const double t = (n - steps) * dt;
        coupler_->advance(t);
        if (n % sanity_check_interval == 0)
          check_sanity(t);
        progress.update(n, "settling", t);
      }
    progress.finish();
    dem_->set_settling_damping(0);
    result.settle_wall_time_s = seconds_since(start);
  }

  void
  CoupledSimulation::start_energy_accounts(RunResult &result)
  {
    // From t = 0 only the physical parameters act; the energy accounts start here.
    plate_->enter_phase(result.settle_steps > 0 ? 1 : 0);
    coupler_->reset_timings();
    plate_->reset_energy_accounts();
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
  CoupledSimulation::start_records(const long         run_steps,
                                   const std::string &timeseries_csv,
                                   RunRecord         &r)
  {
    const double      dt      = step_.plate_step_s;
    const std::size_t sensors = scene_.sensors.size();
    r.plate_step_s            = dt;
    r.stride                  = scene_.output.sample_interval_s > 0 ?
                                  std::max(1L, std::lround(scene_.output.sample_interval_s / dt)) :
                                  1L;
    // The spectra reach the band (the ensemble's figures in time) and the output's
    // highest frequency.
    const double top =
      std::max(scene_.simulation.frequency_band_Hz, scene_.maximum_output_frequency_Hz());
    spectra_filter_ =
      std::make_unique<DecimatingFilter>(DecimatingFilter::spectra(top, dt), 1 + sensors);
    timeseries_filter_ =
      std::make_unique<DecimatingFilter>(DecimatingFilter::timeseries(r.stride, dt),
                                         1 + 3 * sensors);
    spectra_input_.assign(1 + sensors, 0.0);
    timeseries_input_.assign(1 + 3 * sensors, 0.0);
    r.spectra_filter       = spectra_filter_->figures();
    r.timeseries_filter    = timeseries_filter_->figures();
    r.spectra.plate_step_s = dt;
    r.spectra.stride       = r.spectra_filter.specification.stride;
    r.spectra.acceleration_m_s2.assign(sensors, {});
    const std::size_t samples =
      run_steps / r.spectra.stride + 2 * r.spectra_filter.taps / r.spectra.stride + 2;
    r.spectra.force_N.reserve(samples);
    for (auto &a : r.spectra.acceleration_m_s2)
      a.reserve(samples);
    r.samples.assign(sensors, {});
    if (!timeseries_csv.empty())
      {
        timeseries_out_.open(timeseries_csv);
        if (!timeseries_out_)
          throw std::runtime_error("cannot write " + timeseries_csv);
        write_timeseries_header(timeseries_out_, scene_.sensors);
        r.timeseries_csv = timeseries_csv;
      }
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
    spectra_input_[0] = timeseries_input_[0] = force;
    for (std::size_t k = 0; k < sensors; ++k)
      {
        const ResponseSample &x      = sensor_samples_[k];
        spectra_input_[1 + k]        = x.acceleration_m_s2;
        timeseries_input_[1 + 3 * k] = x.displacement_m;
        timeseries_input_[2 + 3 * k] = x.velocity_m_s;
        timeseries_input_[3 + 3 * k] = x.acceleration_m_s2;
      }
    ++r.steps;
    if (spectra_filter_->push(spectra_input_.data()))
      keep_spectra_sample(r);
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
    if (!spectra_filter_)
      return;
    while (spectra_filter_->drain())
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
  CoupledSimulation::run(const long steps, const std::string &particles_csv, RunResult &result)
  {
    const double  dt = step_.plate_step_s;
    std::ofstream particles;
    long          particle_stride = 0;
    if (dem_ && scene_.output.particle_interval_s > 0 && !particles_csv.empty())
      {
        particles.open(particles_csv);
        particles << "time_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s\n";
        particle_stride = std::max(1L, std::lround(scene_.output.particle_interval_s / dt));
      }
    Progress   progress(steps);
    const auto start = Clock::now();
    double     t     = 0;
    for (long n = 0; n < steps; ++n)
      {
        t = n * dt;
        if (particle_stride > 0 && n % particle_stride == 0)
          {
            const auto out_start = stopwatch::now();
            write_particle_rows(particles, t, dem_->particles());
            result.timings.output_s += stopwatch::seconds_since(out_start);
          }
        const double force = coupler_->advance(t);
        if (n == blow_up_step_)
          plate_->make_state_non_finite();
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
    result.wall_time_s = seconds_since(start);
  }

  RunResult
  CoupledSimulation::simulate(const std::string &particles_csv, const std::string &timeseries_csv)
  {
    RunResult result;
    result.time_step     = step_;
    result.facts         = facts();
    result.particles     = dem_ ? static_cast<long>(dem_->particles().size()) : 0;
    result.settle_steps  = settle_steps_;
    const long run_steps = run_steps_;
    result.estimate      = estimate_;
    result.warnings      = warnings_;
    start_records(run_steps, timeseries_csv, result.record);

    plate_->prepare(plan(result.settle_steps, run_steps));
    try
      {
        if (result.settle_steps > 0)
          settle(result.settle_steps, result);
        start_energy_accounts(result);
        run(run_steps, particles_csv, result);
      }
    catch (const BlowUpError &e)
      {
        result.status  = "blow-up";
        result.message = e.what();
      }
    finish_records(result.record);
    finish(result);
    add_warnings_after_run(result, result.warnings);
    return result;
  }

  double
  CoupledSimulation::record_bytes() const
  {
    // The spectra's record: the force and each sensor's acceleration at 8 times the top
    // frequency (DecimatingFilter::spectra); timeseries.csv is written as the run goes.
    const double sensors = static_cast<double>(scene_.sensors.size());
    const double top =
      std::max(scene_.simulation.frequency_band_Hz, scene_.maximum_output_frequency_Hz());
    return 8.0 * (1 + sensors) * (scene_.simulation.end_time_s * 8 * top + 2);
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
