// The coupling driver: DEM and plate advanced together, one common step, both ways.
//
// One step from t_n to t_{n+1}:
//   1. the DEM reads the plate's surface (height, velocity, slope) under each contact and
//      computes the contact forces F^n from x^n and the half-step velocities;
//   2. the vertical reactions and the hammer force F_ext(t_n) load the plate, which
//      advances to t_{n+1};
//   3. the particles advance (leapfrog) to x^{n+1};
//   4. the sensors record the plate's response at t_n.
// Both integrators are explicit and use the same F^n, so the work a contact does on the
// plate and on the particle enter the energy balance at the same time level.
//
// The run: settling under gravity from t = -Settling time to 0 (with the extra settling
// damping), then the excitation from t = 0 to End time with only the physical parameters.
#pragma once

#include "src/dem.h"
#include "src/plate_model.h"
#include "src/scene.h"
#include "src/time_step.h"

#include <memory>
#include <string>
#include <vector>

namespace graindamp
{
  // What the sensors and the hammer recorded from t = 0.
  struct RunRecord
  {
    double dt_s = 0;
    // Every step (the spectra need the full rate).
    std::vector<double>              force_N;
    std::vector<std::vector<double>> acceleration_m_s2; // per sensor
    // Every `stride` steps, for timeseries.csv.
    long                                      stride = 1;
    std::vector<double>                       sample_time_s, sample_force_N;
    std::vector<std::vector<ResponseSample>>  samples; // per sensor
  };

  struct EnergyBalance
  {
    double excitation_work_J = 0; // done by the hammer on the plate
    double supplied_J = 0;        // done by a prescribed floor motion
    double stored_start_J = 0, stored_end_J = 0;
    // The kinetic energy of plate and particles at the start and at the end (the stored
    // energy's other parts have arbitrary zeros: gravity, and the weight the plate carries).
    double kinetic_start_J = 0, kinetic_end_J = 0;
    double dissipated_plate_J = 0, dissipated_particles_J = 0;
    double lost_J = 0;            // carried off by particles that left the scene

    double input_J() const { return excitation_work_J + supplied_J; }
    double stored_change_J() const { return stored_end_J - stored_start_J; }
    double dissipated_J() const { return dissipated_plate_J + dissipated_particles_J; }
    // |input - stored change - dissipated - lost| relative to the largest of the terms and
    // of the kinetic energy at the start and the end (so that a scene with no input is
    // measured against the energy that moves in it).
    double balance_error() const;
  };

  struct RunTimings
  {
    double     plate_s = 0, dem_s = 0, coupling_s = 0, output_s = 0;
    DemTimings dem_parts; // neighbour search, contacts, integration (coupling is apart)
  };

  struct RunResult
  {
    std::string       status = "ok"; // or "blow-up"
    std::string       message;
    long              settle_steps = 0, steps = 0;
    double            settle_wall_time_s = 0, wall_time_s = 0;
    TimeStepChoice    time_step;
    EnergyBalance     energy;
    RunTimings        timings;
    ContactStatistics contacts;
    long              particles = 0, particles_lost = 0;
    RunRecord         record;
  };

  class CoupledSimulation
  {
  public:
    // Builds the plate (Backend/Type), the particles (if Particles/Count > 0), and
    // chooses the time step. Input errors are thrown here, before anything runs.
    CoupledSimulation(const Scene &scene, const ParameterSet &parameters);
    ~CoupledSimulation();

    // Settles and runs to the end time. Particle snapshots go to `particles_csv` when
    // Output/Particle interval > 0 and the path is not empty.
    RunResult simulate(const std::string &particles_csv = "");

    const PlateModel     &plate() const { return *plate_; }
    PlateModel           &plate() { return *plate_; }
    DemModel             *dem() { return dem_.get(); }
    const TimeStepChoice &time_step() const { return step_; }
    // Whether the excitation acts on the plate; ignored: the scene has one, but the backend
    // takes no loads. The status in words: "applied", "none", or why it is ignored.
    bool               excitation_applied() const { return excitation_applied_; }
    bool               excitation_ignored() const { return scene_.excitation.active() && !excitation_applied_; }
    const std::string &excitation_status() const { return excitation_status_; }

  private:
    void step(double t, bool record, RunResult &result);
    void check_sanity(double t) const;
    // Kinetic energy of plate and particles now (J).
    double kinetic_energy() const;

    Scene                       scene_;
    std::unique_ptr<PlateModel> plate_;
    std::unique_ptr<DemModel>   dem_;
    TimeStepChoice              step_;
    std::vector<PointLoad>      loads_;
    std::vector<SurfacePoint>   probe_points_; // sensors, then the excitation point
    std::vector<ResponseSample> probe_samples_;
    double                      speed_limit_m_s_ = 0;
    DemTimings                  dem_timings_at_start_;
    long                        step_index_ = 0;
    bool                        excitation_applied_ = true;
    std::string                 excitation_status_;
  };
} // namespace graindamp
