#include "src/coupled_simulation.h"

#include "src/stopwatch.h"

#include "src/errors.h"
#include "src/particle_arrangement.h"
#include "src/progress.h"
#include "src/results_writer.h"
#include "src/text.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

namespace graindamp
{
  namespace
  {
    using Clock = std::chrono::steady_clock;
    double seconds_since(const Clock::time_point start)
    {
      return std::chrono::duration<double>(Clock::now() - start).count();
    }

    constexpr long sanity_check_interval = 1024;

    long steps_for(const double duration, const double dt)
    {
      return static_cast<long>(std::ceil(duration / dt - 1e-9));
    }
  } // namespace

  double EnergyBalance::balance_error() const
  {
    const double residual = input_J() - stored_change_J() - dissipated_J() - lost_J;
    // Terms below the round-off of the stored energy itself carry no information.
    const double scale    = std::max({std::abs(input_J()), std::abs(stored_change_J()),
                                      std::abs(dissipated_J()), std::abs(lost_J), std::abs(kinetic_start_J),
                                      std::abs(kinetic_end_J), 1e-12 * std::abs(stored_start_J), 1e-300});
    return std::abs(residual) / scale;
  }

  CoupledSimulation::CoupledSimulation(const Scene &scene, const ParameterSet &parameters)
    : scene_(scene)
    , plate_(create_plate(parameters.section("Backend"), scene.plate))
  {
    const bool from_file =
      scene.particles.arrangement != "lattice" && scene.particles.arrangement != "random";
    if (scene.particles.count > 0 || from_file)
      {
        const std::vector<Vec3> positions =
          arrange_particles(scene.particles, scene.plate, scene.container, scene.folder);
        const double     E = scene.plate.youngs_modulus_Pa, nu = scene.plate.poissons_ratio;
        BoundaryMaterial boundary{E, nu, E / (2 * (1 + nu))};
        dem_ = std::make_unique<DemModel>(scene.particles, boundary, scene.container,
                                          scene.simulation.gravity_m_s2, positions);
      }
    step_ = choose_time_step(scene, dem_.get(), *plate_);
    plate_->initialize(step_.time_step_s, 0.0);
    if (dem_)
      dem_->set_time_step(step_.time_step_s);
    for (const auto &sensor : scene.sensors)
      probe_points_.push_back(sensor.position);
    probe_points_.push_back(scene.excitation.position());
    excitation_applied_ = scene.excitation.active() && plate_->takes_loads();
    excitation_status_  = !scene.excitation.active() ? "none"
                          : excitation_applied_     ? "applied"
                                                    : "ignored: the " + plate_->name() + " backend takes no loads";
    stopwatch::seconds_per_tick(); // calibrated now, not inside the timed run
    // Faster than this is a blow-up, not physics.
    speed_limit_m_s_ = 1000 * std::max(step_.impact_speed_m_s, 1.0);
  }

  CoupledSimulation::~CoupledSimulation() = default;

  double CoupledSimulation::kinetic_energy() const
  {
    return plate_->energies().kinetic_J + (dem_ ? dem_->energies().kinetic_J : 0.0);
  }

  void CoupledSimulation::check_sanity(const double t) const
  {
    if (!plate_->state_is_sane())
      throw BlowUpError("the " + plate_->name() + " plate's state became non-finite or unbounded at t = " +
                        format_number(t) + " s");
    if (dem_ && !dem_->state_is_sane(speed_limit_m_s_))
      throw BlowUpError("a particle's state became non-finite or faster than " +
                        format_number(speed_limit_m_s_) + " m/s at t = " + format_number(t) + " s");
  }

  void CoupledSimulation::step(const double t, const bool record, RunResult &result)
  {
    auto start = stopwatch::now();
    loads_.clear();
    if (dem_)
      dem_->compute_forces(*plate_, loads_);
    const double force = excitation_applied_ ? scene_.excitation.force_N(t) : 0.0;
    if (force != 0)
      loads_.push_back({scene_.excitation.position().x_m, scene_.excitation.position().y_m, force});
    result.timings.dem_s += stopwatch::seconds_since(start);

    start = stopwatch::now();
    plate_->advance(loads_);
    result.timings.plate_s += stopwatch::seconds_since(start);

    if (dem_)
      {
        start = stopwatch::now();
        dem_->advance(*plate_);
        result.timings.dem_s += stopwatch::seconds_since(start);
      }
    if (!record)
      return;

    start = stopwatch::now();
    plate_->response(probe_points_, probe_samples_);
    const double dt = step_.time_step_s;
    // The hammer's work: force times the plate's (centred) velocity where it acts.
    result.energy.excitation_work_J += force * probe_samples_.back().velocity_m_s * dt;
    RunRecord &r = result.record;
    r.force_N.push_back(force);
    for (std::size_t k = 0; k + 1 < probe_points_.size(); ++k)
      r.acceleration_m_s2[k].push_back(probe_samples_[k].acceleration_m_s2);
    if (step_index_ % r.stride == 0)
      {
        r.sample_time_s.push_back(t);
        r.sample_force_N.push_back(force);
        for (std::size_t k = 0; k + 1 < probe_points_.size(); ++k)
          r.samples[k].push_back(probe_samples_[k]);
      }
    result.timings.output_s += stopwatch::seconds_since(start);
  }

  RunResult CoupledSimulation::simulate(const std::string &particles_csv)
  {
    RunResult    result;
    const double dt = step_.time_step_s;
    result.time_step = step_;
    result.particles = dem_ ? static_cast<long>(dem_->particles().size()) : 0;
    result.settle_steps = dem_ ? steps_for(scene_.simulation.settling_time_s, dt) : 0;
    const long run_steps = steps_for(scene_.simulation.end_time_s, dt);
    RunRecord &record    = result.record;
    record.dt_s          = dt;
    record.stride = scene_.output.sample_interval_s > 0
                      ? std::max(1L, std::lround(scene_.output.sample_interval_s / dt))
                      : 1L;
    record.acceleration_m_s2.assign(scene_.sensors.size(), {});
    record.samples.assign(scene_.sensors.size(), {});
    record.force_N.reserve(run_steps);
    for (auto &a : record.acceleration_m_s2)
      a.reserve(run_steps);

    Progress progress(result.settle_steps + run_steps);
    double   t = 0;
    try
      {
        // Settling: particles fall and come to rest on the plate, which carries their
        // weight; extra damping removes the kinetic energy of the drop.
        plate_->initialize(dt, -result.settle_steps * dt);
        auto start = Clock::now();
        if (result.settle_steps > 0)
          {
            plate_->set_settling_damping(scene_.simulation.settling_damping_1_s);
            dem_->set_settling_damping(scene_.simulation.settling_damping_1_s);
            for (long n = 0; n < result.settle_steps; ++n)
              {
                t = (n - result.settle_steps) * dt;
                step(t, false, result);
                if (n % sanity_check_interval == 0)
                  check_sanity(t);
                progress.update(n, "settling", t);
              }
            plate_->set_settling_damping(0);
            dem_->set_settling_damping(0);
          }
        result.settle_wall_time_s = seconds_since(start);
        result.timings            = RunTimings();
        if (dem_)
          dem_timings_at_start_ = dem_->timings();

        // From t = 0 only the physical parameters act; the energy accounts start here.
        plate_->reset_energy_accounts();
        if (dem_)
          {
            dem_->reset_energy_accounts();
            dem_->reset_statistics();
          }
        result.energy.stored_start_J =
          plate_->energies().stored_J() + (dem_ ? dem_->energies().stored_J() : 0.0);
        result.energy.kinetic_start_J = kinetic_energy();

        std::ofstream particles;
        long          particle_stride = 0;
        if (dem_ && scene_.output.particle_interval_s > 0 && !particles_csv.empty())
          {
            particles.open(particles_csv);
            particles << "time_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s\n";
            particle_stride = std::max(1L, std::lround(scene_.output.particle_interval_s / dt));
          }

        start = Clock::now();
        for (step_index_ = 0; step_index_ < run_steps; ++step_index_)
          {
            t = step_index_ * dt;
            if (particle_stride > 0 && step_index_ % particle_stride == 0)
              {
                const auto out_start = stopwatch::now();
                write_particle_rows(particles, t, dem_->particles());
                result.timings.output_s += stopwatch::seconds_since(out_start);
              }
            step(t, true, result);
            ++result.steps;
            if (step_index_ % sanity_check_interval == 0)
              check_sanity(t);
            progress.update(result.settle_steps + step_index_, "running", t);
          }
        check_sanity(t);
        result.wall_time_s = seconds_since(start);
      }
    catch (const BlowUpError &e)
      {
        result.status  = "blow-up";
        result.message = e.what();
      }
    progress.finish();

    const PlateEnergies plate_energy = plate_->energies();
    result.energy.supplied_J          = plate_energy.supplied_J;
    result.energy.dissipated_plate_J  = plate_energy.dissipated_J;
    result.energy.stored_end_J        = plate_energy.stored_J();
    result.energy.kinetic_end_J       = kinetic_energy();
    if (dem_)
      {
        const DemEnergies e = dem_->energies();
        result.energy.stored_end_J += e.stored_J();
        result.energy.dissipated_particles_J = e.dissipated_J;
        result.energy.lost_J                 = e.lost_J;
        result.contacts                      = dem_->statistics();
        result.particles_lost                = dem_->lost_particles();
        // The DEM's time includes reading the plate's surface: report that as coupling.
        result.timings.dem_parts  = dem_->timings() - dem_timings_at_start_;
        result.timings.coupling_s = result.timings.dem_parts.coupling_s;
        result.timings.dem_s -= result.timings.coupling_s;
        result.timings.dem_parts.contacts_s -= result.timings.coupling_s;
      }
    return result;
  }
} // namespace graindamp
