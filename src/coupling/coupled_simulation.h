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
//
// Checkpoints (src/coupling/checkpoint.h). With a checkpoint folder, the whole state is
// written there at the start of every step that is a multiple of Output/Checkpoint
// interval (steps counted from the plan's start, settling included), and at the next step
// after SIGINT or SIGTERM (src/base/stop_signals.h), after which the run stops with status
// "interrupted". A run resumed from a checkpoint cuts timeseries.csv and particles.csv back
// to the lengths the checkpoint recorded, loads the state and goes on with the step it was
// taken at: its records, files and energy figures are those of the uninterrupted run, bit
// for bit (tests/test_restart.cc, every backend). Test hooks, from the environment, at a
// step counted so: GRAINDAMP_TEST_KILL_AT_STEP (SIGKILL, after that step's checkpoint if it
// has one), GRAINDAMP_TEST_TERM_AT_STEP and GRAINDAMP_TEST_INT_AT_STEP (SIGTERM, SIGINT to
// itself, through the handler: the checkpoint is of that step),
// GRAINDAMP_TEST_KILL_IN_CHECKPOINT_AT_STEP (checkpoint.h).
#pragma once

#include "src/base/stopwatch.h"
#include "src/coupling/backend_choice.h"
#include "src/coupling/coupler.h"
#include "src/coupling/run_result.h"
#include "src/coupling/scene.h"
#include "src/coupling/time_step.h"
#include "src/dem/dem.h"
#include "src/io/vtk_series.h"
#include "src/plate/plate_model.h"

#include <array>
#include <chrono>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace graindamp
{
  // The scene's particles, arranged, against the plate's material; null without particles
  // (no DEM at all).
  std::unique_ptr<DemModel>
  create_particles(const Scene &scene);

  // Where a run writes, and what it continues.
  struct RunFiles
  {
    // Particle snapshots (when Output/Particle interval > 0); "" = none.
    std::string particles_csv;
    // The rows of timeseries.csv as they come; "" = kept in the result's record.
    std::string timeseries_csv;
    // Where checkpoints go (Output/Checkpoint interval; and at a stop signal, when the run
    // then stops); "" = no checkpoints, and the signals are not looked at.
    std::string checkpoint_folder;
    // A checkpoint file to continue from (checkpoint::latest); "" = from the start.
    std::string resume_from;
    // The ParaView frames (when Output/VTK interval > 0, src/io/vtk_series.h); "" = none.
    std::string vtk_folder;
  };

  class CoupledSimulation
  {
  public:
    // Builds the plate (Backend/Type), the particles (if there are any), and chooses the
    // steps. Input errors are thrown here, before anything runs.
    // `resumed_backend`: with Backend/Type = auto, the backend of the checkpoint the run
    // continues (the one its first process chose), which the choice then keeps.
    explicit CoupledSimulation(const Scene &scene, const std::string &resumed_backend = "");
    ~CoupledSimulation();

    // Settles and runs to the end time. Particle snapshots go to `particles_csv` when
    // Output/Particle interval > 0 and the path is not empty; the rows of timeseries.csv
    // to `timeseries_csv` as they come if it is not empty (else they are kept in the
    // result's record).
    RunResult
    simulate(const std::string &particles_csv = "", const std::string &timeseries_csv = "");
    // The same, with checkpoints, or continued from one. A checkpoint that cannot be read,
    // or is of another scene, format or build, is refused (InputError naming --resume).
    RunResult
    simulate(const RunFiles &files);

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
    const std::optional<BackendChoice> &
    backend_choice() const
    {
      return backend_choice_;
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
    enum Phase : int
    {
      settling = 0,
      running  = 1
    };
    RunPlan
    plan(long settle_steps, long run_steps) const;
    // Each from step `from` of its phase (0, or where a checkpoint was taken).
    void
    settle(long from, long steps, RunResult &result);
    void
    run(long from, long steps, RunResult &result);
    void
    start_energy_accounts(RunResult &result);
    void
    start_records(long run_steps, RunRecord &record);
    // Opens timeseries.csv (with its header), or on resuming cuts it back to `offset` bytes
    // and appends.
    void
    open_timeseries(long offset, RunRecord &record);
    // At the start of step n of a phase: the test hooks, a checkpoint if one is due or a stop
    // signal came (then the run stops: StopRequested).
    void
    at_step_start(Phase phase, long n, RunResult &result);
    void
    write_checkpoint(Phase phase, long n, RunResult &result);
    // Where a run starts: the phase, its step, and the bytes of timeseries.csv written
    // before it (-1: a new file).
    struct Position
    {
      Phase phase;
      long  step;
      long  timeseries_offset;
    };
    // Loads the checkpoint: the run goes on from the position it returns.
    Position
    load_checkpoint(const std::string &file, RunResult &result);
    void
    save_record(std::ostream &out, const RunRecord &record) const;
    void
    load_record(std::istream &in, RunRecord &record);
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
    // Plate steps per row of timeseries.csv (Output/Sample interval; 1 if it is 0).
    long
    timeseries_stride() const;

    Scene            scene_;
    stopwatch::Ticks setup_start_; // the set-up's wall time counts from here
    // Backend/Type = auto's choice (none for a named backend), made before the plate.
    std::optional<BackendChoice> backend_choice_;
    std::unique_ptr<PlateModel>  plate_;
    std::unique_ptr<DemModel>    dem_;
    TimeStepChoice               step_;
    long                         settle_steps_ = 0, run_steps_ = 0;
    RunEstimate                  estimate_;
    std::vector<RunWarning>      warnings_;
    std::unique_ptr<Coupler>     coupler_;
    LocatedPoints                sensor_points_;
    std::vector<ResponseSample>  sensor_samples_;
    // The records' anti-alias filters: the spectra's channels are the force and each
    // sensor's acceleration, timeseries.csv's the force and each sensor's w, v and a.
    std::unique_ptr<DecimatingFilter> spectra_filter_, timeseries_filter_;
    std::vector<double>               spectra_input_, timeseries_input_;
    std::ofstream                     timeseries_out_;
    std::ofstream                     particles_out_;
    long                              particle_stride_ = 0;
    std::unique_ptr<VtkSeries>        vtk_;
    RunFiles                          files_;
    // Checkpoints: every this many plate steps (0 = none); the step the run resumed at
    // (not saved again), and there the bytes of particles.csv so far (-1: from the start).
    long checkpoint_stride_ = 0, resumed_at_ = -1, particles_offset_ = -1;
    long stopped_at_ = -1; // the step a stop signal's checkpoint was taken at
    // The wall time of the phase in progress before the run resumed, and when it (re)started.
    double                                wall_before_s_ = 0;
    std::chrono::steady_clock::time_point phase_start_;
    double                                speed_limit_m_s_ = 0;
    DemTimings                            dem_timings_at_start_;
    EnergyNow                             start_energy_;
    bool                                  excitation_applied_ = true;
    std::string                           excitation_status_;
    // Test hook: the plate's state is made non-finite after this many plate steps of the run
    // (from the environment variable GRAINDAMP_TEST_BLOW_UP_AT_STEP; -1 = never).
    long blow_up_step_ = -1;
    // Test hooks (see the top of this file); -1 = never.
    long kill_step_ = -1, term_step_ = -1, int_step_ = -1;
  };
} // namespace graindamp
