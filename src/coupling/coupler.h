// The coupler: the one step sequence of DEM and plate, both ways, with subcycling.
//
// The plate advances with its own step Dt = m dt, m DEM steps of dt (m = 1 for an explicit
// plate, whose stable step sets the common step). One plate step from t_n, the window
// [t_n, t_n + Dt]:
//   for s = 0 .. m-1, at t_n + s dt:
//     1. the DEM locates the points it touches, reads the surface there extrapolated from
//        the plate's state at t_n by the lead s dt (height, velocity, slope), and computes
//        the contact forces F_s from x at t_n + s dt and the half-step velocities;
//     2. each contact's vertical reaction is added to the plate's loads at its own point,
//        weighted by dt / Dt;
//     3. the particles advance (leapfrog) to t_n + (s + 1) dt;
//   the hammer enters as its exact average over the window, (1/Dt) int F_ext dt;
//   the plate advances once, to t_{n+1} = t_n + Dt.
// The CLI's run driver, the tests and the benchmarks all step through this class.
//
// Impulse. The plate receives sum_s (dt/Dt) F_s over a step of length Dt: the impulse
// sum_s F_s dt, exactly what the particles lose to it. The hammer's impulse over the
// window is exact too. So the total vertical momentum of particles, plate and the springs'
// impulse is kept to round-off whatever m.
//
// Energy. The particles' energy account (DemModel) sees the plate move with the surface
// velocity it read, v_seen: they do the work sum_s F_s v_seen,s dt on it. The plate
// reports the work it received from the same loads at its own time levels. Their
// difference, `coupling defect`, is the coupling's error in the energy balance: zero for an
// exact coupling, O(dt) at m = 1 for an explicit plate (v_seen is its one-sided estimate
// at t_n, the work is taken with its centred velocity), and growing with the window at
// m > 1 (the surface is extrapolated). It is reported as a term of the balance,
//     input = stored change + dissipated + lost + coupling defect.
#pragma once

#include "src/coupling/excitation.h"
#include "src/coupling/run_result.h"
#include "src/dem/dem.h"
#include "src/plate/plate_model.h"

#include <istream>
#include <ostream>

namespace graindamp
{
  class Coupler
  {
  public:
    // `dem` may be null (no particles), `hammer` null (no excitation applied). The plate,
    // the DEM and the hammer outlive the coupler. The DEM's step is set here.
    Coupler(PlateModel       &plate,
            DemModel         *dem,
            const Excitation *hammer,
            double            dem_step_s,
            int               substeps);

    // One plate step from the plate's level t (s); returns the hammer's average force (N).
    double
    advance(double t);

    int
    substeps() const
    {
      return substeps_;
    }
    double
    dem_step_s() const
    {
      return dem_step_;
    }
    double
    plate_step_s() const
    {
      return dem_step_ * substeps_;
    }

    // Work the contacts did on the plate as the particles saw it, minus what the plate
    // received, since the energy accounts of both were reset (J).
    double
    coupling_defect_J() const;
    // Time spent in the plate's and the DEM's updates (s) since the last reset.
    const RunTimings &
    timings() const
    {
      return timings_;
    }
    void
    reset_timings()
    {
      timings_ = RunTimings();
    }
    // The coupler's own state, for a checkpoint: its timings (the loads are of one window
    // only, the hammer's point is located again alike by the constructor). The coupling
    // defect is the DEM's and the plate's accounts, saved with them. load_state refuses
    // another step or subcycling.
    void
    save_state(std::ostream &out) const;
    void
    load_state(std::istream &in);

    // The loads the plate received in the last window.
    const PlateLoads &
    loads() const
    {
      return loads_;
    }
    PlateModel &
    plate()
    {
      return plate_;
    }
    const PlateModel &
    plate() const
    {
      return plate_;
    }
    DemModel *
    dem()
    {
      return dem_;
    }

  private:
    PlateModel       &plate_;
    DemModel         *dem_;
    const Excitation *hammer_;
    double            dem_step_;
    int               substeps_;
    LocatedPoints     hammer_point_; // located once
    PlateLoads        loads_;        // of the current window
    RunTimings        timings_;
  };
} // namespace graindamp
