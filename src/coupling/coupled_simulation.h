// The run driver: builds the plate and the particles of a scene, chooses the steps, and
// runs the plan through the Coupler, recording the sensors.
//
// The run is one plan of two phases, told to the plate in advance (a backend with a
// factorised matrix factors it once per phase):
//   settling   from t = -Settling time to 0, with the extra settling damping on plate and
//              particles, while the particles fall and come to rest on the plate;
//   run        from t = 0 to End time, only the physical parameters, the hammer from t = 0.
// The energy accounts start at t = 0; the balance is
//     input = stored change + dissipated + lost + coupling defect   (run_result.h).
// A state that becomes non-finite or unbounded is a blow-up: the run stops, and the
// result says so and keeps what was recorded until then.
#pragma once

#include "src/coupling/coupler.h"
#include "src/coupling/run_result.h"
#include "src/coupling/scene.h"
#include "src/coupling/time_step.h"
#include "src/dem/dem.h"
#include "src/plate/plate_model.h"

#include <array>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace graindamp
{
  // The scene's particles, arranged, against the plate's material; null without particles
  // (no DEM at all).
  std::unique_ptr<DemModel>
  create_particles(const Scene &scene);

  class CoupledSimulation
  {
  public:
    // Builds the plate (Backend/Type), the particles (if there are any), and chooses the
    // steps. Input errors are thrown here, before anything runs.
    explicit CoupledSimulation(const Scene &scene);
    ~CoupledSimulation();

    // Settles and runs to the end time. Particle snapshots go to `particles_csv` when
    // Output/Particle interval > 0 and the path is not empty; the rows of timeseries.csv
    // to `timeseries_csv` as they come if it is not empty (else they are kept in the
    // result's record).
    RunResult
    simulate(const std::string &particles_csv = "", const std::string &timeseries_csv = "");

    const PlateModel &
    plate() const
    {
      return *plate_;
    }
    const DemModel *
    dem() const
    {
      return dem_.get();
    }
    const TimeStepChoice &
    time_step() const
    {
      return step_;
    }
    // The run's cost and the warnings known before it starts (run_warnings.h).
    const RunEstimate &
    estimate() const
    {
      return estimate_;
    }
    const std::vector<RunWarning> &
    warnings() const
    {
      return warnings_;
    }
    // The excitation acts on the plate; ignored: the scene has one, but the plate does not
    // deform under loads. The status in words: "applied", "none", or why it is ignored.
    bool
    excitation_applied() const
    {
      return excitation_applied_;
    }
    bool
    excitation_ignored() const
    {
      return scene_.excitation.active() && !excitation_applied_;
    }
    const std::string &
    excitation_status() const
    {
      return excitation_status_;
    }


  private:
    RunPlan
    plan(long settle_steps, long run_steps) const;
    void
    settle(long steps, RunResult &result);
    void
    run(long steps, const std::string &particles_csv, RunResult &result);
    void
    start_energy_accounts(RunResult &result);
    void
    start_records(long run_steps, const std::string &timeseries_csv, RunRecord &record);
    void
    record(double force, long step, RunRecord &record);
    // The filters' outputs into the records.
    void
    keep_spectra_sample(RunRecord &record);
    void
    keep_timeseries_row(RunRecord &record);
    // The records' last samples, whose filter windows run past the end (at rest there).
    void
    finish_records(RunRecord &record);
    void
    finish(RunResult &result);
    void
    check_sanity(double t) const;
    // The parts of the stored energy of plate and particles now (J), each model's energies
    // computed once: the plate's kinetic and strain energy, the particles' kinetic,
    // gravitational and contact energy (zero without particles); their sum and its kinetic
    // part, added as the models add them.
    struct EnergyNow
    {
      std::array<double, 5> parts{};
      double
      stored_J() const
      {
        return (parts[0] + parts[1]) + ((parts[2] + parts[3]) + parts[4]);
      }
      double
      kinetic_J() const
      {
        return parts[0] + parts[2];
      }
    };
    EnergyNow
    energy_now() const;
    RunFacts
    facts() const;
    // The bytes the run's records will hold.
    double
    record_bytes() const;

    Scene                       scene_;
    std::unique_ptr<PlateModel> plate_;
    std::unique_ptr<DemModel>   dem_;
    TimeStepChoice              step_;
    long                        settle_steps_ = 0, run_steps_ = 0;
    RunEstimate                 estimate_;
    std::vector<RunWarning>     warnings_;
    std::unique_ptr<Coupler>    coupler_;
    LocatedPoints               sensor_points_;
    std::vector<ResponseSample> sensor_samples_;
    // The records' anti-alias filters: the spectra's channels are the force and each
    // sensor's acceleration, timeseries.csv's the force and each sensor's w, v and a.
    std::unique_ptr<DecimatingFilter> spectra_filter_, timeseries_filter_;
    std::vector<double>               spectra_input_, timeseries_input_;
    std::ofstream                     timeseries_out_;
    double                            speed_limit_m_s_ = 0;
    DemTimings                        dem_timings_at_start_;
    EnergyNow                         start_energy_;
    bool                              excitation_applied_ = true;
    std::string                       excitation_status_;
    // Test hook: the plate's state is made non-finite after this many plate steps of the run
    // (from the environment variable GRAINDAMP_TEST_BLOW_UP_AT_STEP; -1 = never).
    long blow_up_step_ = -1;
  };
} // namespace graindamp
