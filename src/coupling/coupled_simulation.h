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
// The run's parts, each in a file of its own: the refusals that need the plate
// (run_refusals.h), the sensors' records (run_recorder.h), the snapshots (run_snapshots.h),
// the checkpoints (run_checkpoints.h: a resumed run is bit-identical to an uninterrupted
// one, tests/test_restart.cc) and the test hooks (run_test_hooks.h).
#pragma once

#include "src/base/stopwatch.h"
#include "src/coupling/backend_choice.h"
#include "src/coupling/coupler.h"
#include "src/coupling/run_checkpoints.h"
#include "src/coupling/run_recorder.h"
#include "src/coupling/run_result.h"
#include "src/coupling/run_snapshots.h"
#include "src/coupling/run_test_hooks.h"
#include "src/coupling/scene.h"
#include "src/coupling/time_step.h"
#include "src/dem/dem.h"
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
    RunPlan
    plan(long settle_steps, long run_steps) const;
    // Each from step `from` of its stage (0, or where a checkpoint was taken).
    void
    settle(long from, long steps, RunResult &result);
    void
    run(long from, long steps, long particles_offset, RunResult &result);
    void
    start_energy_accounts(RunResult &result);
    // The records of step n of the run, their wall time the output's.
    void
    record(double force, long n, RunResult &result);
    // At the start of step n of a stage: the test hooks, a checkpoint if one is due or a
    // stop signal came (then the run stops: StopRequested).
    void
    at_step_start(RunStage stage, long n, RunResult &result);
    RunParts
    parts();
    RunPosition
    start_position(RunResult &result);
    void
    run_stages(RunPosition at, RunResult &result);
    void
    finish(RunResult &result);
    void
    check_sanity(double t) const;
    StoredEnergyParts
    energy_now() const;
    RunFacts
    facts() const;

    Scene            scene_;
    stopwatch::Ticks setup_start_; // the set-up's wall time counts from here
    // Backend/Type = auto's choice (none for a named backend), made before the plate.
    std::optional<BackendChoice>    backend_choice_;
    std::unique_ptr<PlateModel>     plate_;
    std::unique_ptr<DemModel>       dem_;
    TimeStepChoice                  step_;
    long                            settle_steps_ = 0, run_steps_ = 0;
    RunEstimate                     estimate_;
    std::vector<RunWarning>         warnings_;
    std::unique_ptr<Coupler>        coupler_;
    std::unique_ptr<RunRecorder>    recorder_;
    RunSnapshots                    snapshots_;
    std::unique_ptr<RunCheckpoints> checkpoints_;
    RunFiles                        files_;
    RunProgress                     progress_;
    double                          speed_limit_m_s_    = 0;
    bool                            excitation_applied_ = true;
    std::string                     excitation_status_;
    RunTestHooks                    hooks_;
    long stopped_at_ = -1; // the step a stop signal's checkpoint was taken at
  };
} // namespace graindamp
