// The coupler: the one step sequence of DEM and plate, both ways, with subcycling.
//
// The plate advances with its own step Dt = m dt, m DEM steps of dt (m = 1 for an explicit
// plate, whose stable step sets the common step). One plate step from t_n, the window
// [t_n, t_n + Dt], with the DEM's levels t_j = t_n + j dt, j = 0 .. m:
//   F_0, the contact forces at t_n, were computed at the end of the window before, against
//   the plate's state at t_n (at the very start, here);
//   for j = 0 .. m-1:
//     the particles advance (leapfrog: the kick of F_j, then the drift) to t_{j+1};
//     for j + 1 < m, the DEM locates the points it touches, reads the surface there at the
//     lead (j + 1) dt, extrapolated from the plate's state at t_n (height, velocity, slope),
//     and computes the contact forces F_{j+1} from x at t_{j+1};
//   the plate advances once, to t_{n+1}, under the window's loads (below) and the hammer's
//   exact average over the window, (1/Dt) int F_ext dt;
//   the DEM computes F_m, the forces at t_{n+1} against the plate's new state: the next
//   window's F_0.
// The CLI's run driver, the tests and the benchmarks all step through this class.
//
// The window's loads. The leapfrog's kick of F_j acts at the level t_j, so that the impulse
// the particles give between t_n and t_{n+1} (their momentum being centred at the levels)
// is the trapezoidal rule on the levels,
//     I = dt (F_0/2 + F_1 + ... + F_{m-1} + F_m/2).
// A plate that holds a step's load over the step (TimeStepNeeds::holds_load_over_step:
// Newmark's trapezoidal rule, modal's exact step) receives I / Dt. Its last term, F_m,
// depends on the plate's state at t_{n+1}, which the load is to produce: it is predicted
// by the last DEM step's forces, P = F_{m-1}, and the prediction's error (F_m - P) dt / 2
// is given to the next window, whose loads are then
//     dt (F_0 + F_1 + ... + F_{m-2} + 3/2 F_{m-1} - 1/2 P_prev) / Dt
// (for m = 1: 3/2 F_0 - 1/2 F_0 of the window before, the contact force extrapolated to the
// middle of the step). So every impulse reaches the plate, half a step late at most.
// Why: holding F_0 .. F_{m-1} (a left sum) over the window puts the force on the plate dt/2
// late. On a persistent contact of stiffness k that lag is a negative damping k dt / 2 in
// the plate's scheme, which a heavy particle resting on an elastic contact turns into a
// chatter fed by the coupling; the trapezoidal rule removes the lag, and the prediction's
// error is of second order in dt.
// A plate that takes a step's load as the force at the level it steps from (fdtd's
// central difference, whose step from t_n needs F at t_n) receives F_0 .. F_{m-1} / m:
// with m = 1, F_0, its own scheme's timing.
//
// Impulse. Whatever the timing, the plate receives every contact impulse the particles
// give, and the hammer's: the total vertical momentum of particles (centred at the levels),
// plate and the supports' impulse is kept to round-off, up to the half-step impulse still
// to be given (pending_impulse_N_s).
//
// Energy. The particles' energy account (DemModel) sees the plate do work on them at the
// surface they read, by the trapezoidal rule on their levels. The plate reports the work it
// received from the same loads at its own time levels. Their difference, `coupling
// defect`, is the coupling's error in the energy balance: of the order of the prediction's
// error and, at m > 1, of the surface's extrapolation over the window. It is reported as a
// term of the balance,
//     input = stored change + dissipated + lost + coupling defect,
// and bounded by itself.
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
    // True if the plate receives the contacts' impulse by the trapezoidal rule (see above).
    bool
    trapezoidal_loads() const
    {
      return trapezoidal_;
    }

    // Work the contacts did on the plate as the particles saw it, minus what the plate
    // received, since the energy accounts of both were reset (J).
    double
    coupling_defect_J() const;
    // The contacts' impulse on the plate that the particles gave and the plate has not yet
    // received (N s): half a step's prediction error, which the next window gives it.
    double
    pending_impulse_N_s() const;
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
    // The coupler's own state, for a checkpoint: its timings, the forces at the window's
    // start (computed at the end of the last window) and the last window's prediction of its
    // end. The hammer's point is located again alike by the constructor; the coupling defect
    // is the DEM's and the plate's accounts, saved with them. load_state refuses another
    // step or subcycling.
    void
    save_state(std::ostream &out) const;
    void
    load_state(std::istream &in);

    // The particles' forces at the present level, unless the last window left them: the
    // first window's, computed before it starts so that the energies there hold what the
    // contacts store (a bed that starts in contact, with no settling before it).
    void
    compute_start_forces();

    // The loads the plate received in the last window.
    const PlateLoads &
    loads() const
    {
      return loads_;
    }
    // The contacts' loads at the plate's present level (weight 1): the forces computed at
    // the end of the last window, which start the next; empty before the first.
    const PlateLoads &
    forces_now() const
    {
      return start_forces_;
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
    // The particles' loads of the window into loads_, the particles advanced to its end.
    void
    step_particles();

    PlateModel       &plate_;
    DemModel         *dem_;
    const Excitation *hammer_;
    double            dem_step_;
    int               substeps_;
    bool              trapezoidal_;
    LocatedPoints     hammer_point_; // located once
    PlateLoads        loads_;        // of the current window
    // The DEM's forces at the window's start, F_0 (weight 1), computed at the end of the
    // last window; and that window's prediction of its end forces, P (weight 1).
    PlateLoads start_forces_, predicted_end_;
    bool       have_start_forces_ = false, have_prediction_ = false;
    RunTimings timings_;
  };
} // namespace graindamp
