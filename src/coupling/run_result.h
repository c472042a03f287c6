// What a run produced: its records, its energy balance, its timings and counts. The
// results folder is written from a const RunResult (src/app/results_writer.h).
#pragma once

#include "src/coupling/backend_choice.h"
#include "src/coupling/run_warnings.h"
#include "src/coupling/time_step.h"
#include "src/dem/dem.h"
#include "src/io/decimating_filter.h"
#include "src/io/spectra.h"
#include "src/plate/plate_model.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace graindamp
{
  // What the sensors and the hammer recorded from t = 0, once per plate step, kept as two
  // records low-passed and decimated as the steps arrive (src/io/decimating_filter.h), so
  // that a run's memory does not grow with every step: one for the spectra, one for
  // timeseries.csv. Each holds the filter's whole answer to the run's record, taken at
  // rest outside it: from before t = 0 to after the end.
  struct RunRecord
  {
    double plate_step_s = 0;
    long   steps        = 0; // plate steps recorded: the full-rate record's length
    // The hammer's average force over each step and each sensor's acceleration at the
    // step's start, at least 8 times as often as the highest frequency of the spectra.
    // Kept only when an excitation acted on the plate (spectra_kept): the accelerance is
    // A / F, and nothing else reads them.
    DecimatedRecord           spectra;
    DecimatingFilter::Figures spectra_filter;
    bool                      spectra_kept = false;
    // timeseries.csv: a row every `stride` plate steps, every column through the same
    // filter; row m at time m stride plate_step_s, from m = first_row (< 0 with a filter).
    long                      stride = 1, first_row = 0, rows = 0;
    DecimatingFilter::Figures timeseries_filter;
    // Where the rows were written as the run went; if empty, they are kept here.
    std::string                              timeseries_csv;
    std::vector<double>                      sample_time_s, sample_force_N;
    std::vector<std::vector<ResponseSample>> samples; // per sensor
  };

  // 1 %: a coupling that made or lost more than this part of the energy that moved is not an
  // error of the time integration a user can read past (coupling_check.h).
  constexpr double coupling_unstable_fraction = 0.01;

  // From t = 0:  input = stored change + dissipated + lost + coupling defect.
  struct EnergyBalance
  {
    double excitation_work_J = 0; // done by the hammer on the plate (the plate's account)
    double supplied_J        = 0; // done by a prescribed floor motion
    double stored_start_J = 0, stored_end_J = 0;
    // The kinetic energy of plate and particles at the start and at the end (the stored
    // energy's other parts have arbitrary zeros: gravity, and the weight the plate carries).
    double kinetic_start_J = 0, kinetic_end_J = 0;
    // The largest change of one part of the stored energy from start to end (the plate's
    // kinetic and strain energy, the particles' kinetic, gravitational and contact energy):
    // energy that moved between the parts, as gravity's into the plate's strain when a
    // heavy particle sinks with the plate, though their sum hardly changed.
    double largest_part_change_J = 0;
    double dissipated_plate_J = 0, dissipated_particles_J = 0;
    double lost_J = 0; // carried off by particles that left the scene
    // The work the contacts did on the plate as the particles saw it (F v_seen dt) minus the
    // work the plate received: zero for an exact coupling; the subcycled coupling's error.
    double coupling_defect_J = 0;

    double
    input_J() const
    {
      return excitation_work_J + supplied_J;
    }
    double
    stored_change_J() const
    {
      return stored_end_J - stored_start_J;
    }
    double
    dissipated_J() const
    {
      return dissipated_plate_J + dissipated_particles_J;
    }
    // The energy that moved in the run: the input and the largest change of one stored
    // part (J).
    double
    energy_that_moved_J() const
    {
      return std::abs(input_J()) + largest_part_change_J;
    }
    // What the energy accounts resolve: round-off of the stored energy's magnitude, summed
    // over the steps of a run (accounts_relative_resolution of it).
    double
    accounts_resolution_J() const
    {
      return accounts_relative_resolution *
             std::max(std::abs(stored_start_J), std::abs(stored_end_J));
    }
    // |coupling defect| relative to the energy that moved (coupling_check.h), or to what the
    // accounts resolve in a run in which hardly anything moved; 0 if the coupling made
    // nothing.
    double
    coupling_defect_fraction() const
    {
      const double moved = std::max(energy_that_moved_J(), accounts_resolution_J());
      return coupling_defect_J == 0 ? 0.0 : std::abs(coupling_defect_J) / std::max(moved, 1e-300);
    }
    static constexpr double accounts_relative_resolution = 1e-12;
    // |input - stored change - dissipated - lost - defect| relative to the largest of the
    // terms, of the kinetic energy at the start and the end, and of the parts' changes (so
    // that a scene with little or no input is measured against the energy that moves in
    // it).
    double
    balance_error() const;
  };

  struct RunTimings
  {
    double     plate_s = 0, dem_s = 0, coupling_s = 0, output_s = 0;
    DemTimings dem_parts; // neighbour search, contacts, integration (coupling is apart)
  };

  // The backend's facts and the run's settings, gathered for the results writer.
  struct RunFacts
  {
    std::string backend;
    std::string excitation_status; // "applied", "none", or why it is ignored
    bool        excitation_applied     = false;
    double      particle_radius_m      = 0;
    double      damping_coefficient_pp = 0, damping_coefficient_pb = 0;
    double      restitution_pp = 0, restitution_pb = 0;
    long        neighbour_list_builds = 0;
    bool        has_particles         = false;
  };

  // The checkpoints of a run (coupled_simulation.h).
  struct CheckpointFacts
  {
    long        written = 0;
    std::string last;                        // the file of the last one written
    double      last_bytes = 0, write_s = 0; // its size; the time of writing them all
    long        resumed_from_step = -1;      // the plate step the run continued from
  };

  struct RunResult
  {
    // "ok", "blow-up", "coupling unstable" (coupling_check.h) or "interrupted" (by a stop
    // signal).
    std::string             status = "ok";
    std::string             message;
    int                     stop_signal = 0; // of an interrupted run
    CheckpointFacts         checkpoints;
    long                    settle_steps = 0, steps = 0; // plate steps
    double                  settle_wall_time_s = 0, wall_time_s = 0;
    TimeStepChoice          time_step;
    EnergyBalance           energy;
    RunTimings              timings;
    ContactStatistics       contacts;
    long                    particles = 0, particles_lost = 0;
    RunRecord               record;
    RunFacts                facts;
    RunEstimate             estimate;
    std::vector<RunWarning> warnings; // before the run, then of its outcome
    // Backend/Type = auto's choice, with each candidate's predicted cost and error.
    std::optional<BackendChoice> backend_choice;
    // The wall time from the plate's construction to the first step (s): its assembly,
    // eigen-solve, the particles' placement, ...
    double setup_wall_time_s = 0;
  };
} // namespace graindamp
