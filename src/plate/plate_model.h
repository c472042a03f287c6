// The plate interface: all that the DEM and the coupler know of a plate.
//
// A PlateModel is the structure the particles lie on. Its top surface is at
//   z = w(x, y, t) + h/2,
// with w the transverse displacement of the mid-surface, measured from the static
// equilibrium under the plate's own weight (the plate is linear, so its weight only
// shifts it). Backends: an explicit FDTD grid, a deal.II finite-element plate with an
// implicit integrator, a modal plate, a rigid (or shaker-driven) floor. Each registers once,
// in its own folder (src/plate/plate_registry.h), is chosen with `Backend/Type`, and
// declares and parses its own subsection of `Backend`.
//
// Life cycle.
//   time_step_needs(band)   the largest stable step and the step the plate prefers;
//   prepare(plan)           fixes the plate step and puts the plate at rest at the plan's
//                           start; the plan lists the run's phases (settling, run);
//   enter_phase(k)          at the start of phase k (its extra damping; a backend with a
//                           factorised matrix factors it here, once per phase), with the
//                           energy accounts from zero;
//   then, every plate step of length dt from t_n to t_{n+1}:
//     locate(points)        once per DEM step for the points it touches;
//     surface(located, s)   the surface as a contact sees it at t_n + s (0 <= s < dt),
//                           extrapolated from the state at t_n: height, vertical velocity
//                           and slope (an explicit plate: the best estimate it has at t_n);
//     surface_patches(located, s)  the same as patches a contact can carry over the rest
//                           of the step (SurfacePatch), which the DEM reads;
//     advance(loads)        applies the loads, held over [t_n, t_{n+1}], and moves to
//                           t_{n+1};
//     response(located)     displacement, velocity and acceleration at t_n, the START of
//                           the step just taken, on every backend (an explicit scheme knows
//                           the acceleration at t_n only once t_{n+1} is computed).
//   energies()              refer to the state after the last advance(), each backend at
//                           its own time levels; they include the work of the loads by
//                           source (contacts, hammer), so that the driver never computes
//                           F v dt itself.
//   save_state / load_state the whole state, bit for bit, for a restart.
#pragma once

#include "src/plate/located_points.h"
#include "src/plate/plate_description.h"

#include <iosfwd>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace graindamp
{
  class JsonWriter;

  // A rectangle [x0, x1] x [y0, y1] of the plate's plane (m).
  struct SurfaceBox
  {
    double x0_m, x1_m, y0_m, y1_m;
  };

  // The top surface at a point, as a contact sees it. The slopes' rates give the surface's
  // velocity at a small offset (dx, dy) from the point, velocity + dx slope_rate_x +
  // dy slope_rate_y: a contact on the tilted surface stands off the point under the
  // particle's centre, and there the surface moves at that velocity (the DEM's contact
  // point, src/dem/floor_contacts.cc).
  struct SurfaceState
  {
    double height_m;                           // z of the top surface; -infinity outside the plate
    double velocity_m_s;                       // vertical velocity of the surface
    double slope_x, slope_y;                   // dw/dx, dw/dy
    double slope_rate_x = 0, slope_rate_y = 0; // d/dt dw/dx, d/dt dw/dy (1/s)
  };

  // The surface at lead s in a plate step whose displacement the backend extrapolates as
  // a quadratic in s, w(s) = c0 + s c1 + s^2 c2 (`fem`, `modal`): the coefficients of the
  // value and of the x- and y-slopes at the point; the velocity is dw/ds.
  inline SurfaceState
  window_surface_state(const double value[3],
                       const double slope_x[3],
                       const double slope_y[3],
                       const double lead_s,
                       const double top_m)
  {
    auto at_s   = [lead_s](const double *c) { return c[0] + lead_s * (c[1] + lead_s * c[2]); };
    auto rate_s = [lead_s](const double *c) { return c[1] + 2 * lead_s * c[2]; };
    return {top_m + at_s(value),
            rate_s(value),
            at_s(slope_x),
            at_s(slope_y),
            rate_s(slope_x),
            rate_s(slope_y)};
  }

  // The surface near a located point over the rest of the current plate step, for a
  // contact to read at each of its DEM steps without asking the plate again (the DEM keeps
  // one per particle near the floor). At the lead s and at (x, y) = the located point +
  // (dx, dy), with c(s) = c[0] + (s - s0) c[1] + (s - s0)^2 c[2] for each of the three:
  //   slopes   slope_x(s), slope_y(s),
  //   height   height(s) + dx slope_x(s) + dy slope_y(s),
  //   velocity d height/ds + dx d slope_x/ds + dy d slope_y/ds
  // (to first order in the offset). It serves while (x, y) stays within sqrt(reach2) of
  // `centre` and inside `cell`, until the plate advances. A backend that does not
  // extrapolate in position gives reach2 = 0: the patch serves only where and when it was
  // read. A load the DEM applies carries its moment about the located point
  // (PlateLoads): its contact point's offset from the point, within the patch's reach and,
  // on a tilted surface, off the particle's centre.
  struct SurfacePatch
  {
    double     height_m[3] = {}, slope_x[3] = {}, slope_y[3] = {};
    double     lead_s = 0; // s0
    double     x_m = 0, y_m = 0;
    double     centre_x_m = 0, centre_y_m = 0, reach2_m2 = 0;
    SurfaceBox cell{0, 0, 0, 0};

    bool
    serves(const double x, const double y) const
    {
      const double dx = x - centre_x_m, dy = y - centre_y_m;
      return dx * dx + dy * dy < reach2_m2 && x >= cell.x0_m && x <= cell.x1_m && y >= cell.y0_m &&
             y <= cell.y1_m;
    }
    SurfaceState
    at(const double x, const double y, const double lead) const
    {
      const double s = lead - lead_s, dx = x - x_m, dy = y - y_m;
      auto         value = [s](const double *c) { return c[0] + s * (c[1] + s * c[2]); };
      auto         rate  = [s](const double *c) { return c[1] + 2 * s * c[2]; };
      const double sx = value(slope_x), sy = value(slope_y);
      return {value(height_m) + dx * sx + dy * sy,
              rate(height_m) + dx * rate(slope_x) + dy * rate(slope_y),
              sx,
              sy,
              rate(slope_x),
              rate(slope_y)};
    }
  };

  struct ResponseSample
  {
    double displacement_m, velocity_m_s, acceleration_m_s2;
  };

  // Energies of the plate (J). The cumulative terms count from the start of the phase
  // (enter_phase).
  struct PlateEnergies
  {
    double kinetic_J = 0, strain_J = 0;
    double dissipated_J   = 0; // by mu, xi and the corner dashpots (and settling damping)
    double contact_work_J = 0; // done on the plate by the contact loads
    double hammer_work_J  = 0; // done on the plate by the hammer
    double supplied_J     = 0; // done by a prescribed motion (a shaker floor) on what
                               // touches it: input of the coupled system
    double
    stored_J() const
    {
      return kinetic_J + strain_J;
    }
  };

  // The plate's vertical momentum (N s) and the impulse its supports gave it since
  // the start of the phase: corner springs, dashpots and mass-proportional damping (which
  // acts as a drag towards the ground). The loads' impulse = change of momentum - support
  // impulse, to round-off.
  struct PlateMomentum
  {
    double momentum_N_s = 0, support_impulse_N_s = 0;
  };

  // What the plate needs of the time step, for a scene that must resolve `band` (Hz).
  struct TimeStepNeeds
  {
    static constexpr double none = std::numeric_limits<double>::infinity();
    double      stable_s         = none;  // largest stable step; infinite if unconditionally stable
    double      preferred_s      = none;  // the step it prefers for accuracy; infinite if none
    std::string stable_reason;            // what sets the stable step, if worth saying
    double      undamped_stable_s = none; // the stable step without the plate's losses
    std::string preferred_reason;         // why (for summary.json)
    // True if the preferred step is the user's own choice (a backend parameter): it then
    // replaces the band's and the contacts' limits, not only the stable step's.
    bool preferred_is_explicit = false;
    // True if the plate may advance with its own step, an integer multiple of the DEM's
    // (the coupler then subcycles the DEM inside each plate step).
    bool subcycles = false;
    // True if the plate holds a step's load constant over the whole step, [t_n, t_{n+1}]
    // (Newmark's trapezoidal rule, an exact modal step): the coupler then gives it the
    // contacts' impulse over that interval by the trapezoidal rule on the DEM's levels,
    // whose end it predicts (coupler.h). False: the plate takes the load of a step as the
    // force at the level it steps from, t_n (an explicit central difference).
    bool holds_load_over_step = false;
    // True if, subcycling, the plate's surface inside its step is extrapolated (not known
    // exactly, as a prescribed floor's is): with particles its step must then resolve the
    // contacts (time_step.h, plate_steps_per_contact_time).
    bool extrapolates_surface = false;
    // Such a plate's smallest mass under a point load over a short time (kg): with the
    // contact's stiffness it sets the fastest oscillation its step must resolve
    // (time_step.h, coupling_radians_per_plate_step). Infinite if the plate does not say.
    double point_mass_kg = none;
    // The bound on omega Dt of that oscillation, if the plate needs a tighter one than
    // coupling_radians_per_plate_step (0 = that default).
    double coupling_radians_per_step = 0;
    // With particles, the longest step over which the surface it extrapolates stays a
    // stable coupling, if the plate knows one (and why): `modal`'s lightly damped fast basis
    // vectors.
    double      extrapolation_step_s = none;
    std::string extrapolation_reason;
  };

  // A phase of a run: settling, then the run proper.
  struct RunPhase
  {
    std::string name;
    double      start_time_s           = 0;
    long        plate_steps            = 0;
    double      extra_mass_damping_1_s = 0; // added to mu during this phase
  };

  // What the scene asks of a plate's discretisation: the band it must resolve (its
  // resolution and mode count follow from it where a backend chooses them itself).
  struct ModellingNeeds
  {
    double frequency_band_Hz = 5000;
    // Simulation/Accuracy: the target relative error of the mode frequencies up to the
    // band, from which a backend derives what its own parameters leave unset
    // (src/plate/accuracy_models.h); 0 = its defaults.
    double accuracy = 0;
    // Where point loads can act: the region the particles can reach (the container's
    // footprint, or the whole plate without one) and the fixed load points (the hammer).
    // A backend that corrects a truncated basis for the compliance under the loads (modal)
    // covers these and nothing else.
    // The highest frequency the point loads drive that a coupled response needs resolved
    // under them (a hammer pulse of duration T: 1 / T), when particles rest on the plate;
    // 0 = none beyond the band (src/plate/accuracy_models.h, "under the loads").
    double load_reach_Hz = 0;
    // The highest frequency the particles' own contacts drive: 1 / t_c, t_c the Hertz
    // contact time of a particle on the plate at the scene's largest impact speed (the one
    // the time step resolves); 0 without particles. A truncated basis (modal)
    // keeps the modes up to it (src/plate/accuracy_models.h, "under the loads").
    double contact_reach_Hz = 0;
    // The particles predicted to rest on the plate at once (at most a layer's worth of the
    // particle region); 0 without particles. A backend that evaluates its surface per point
    // or per node (modal) chooses by it.
    double                    predicted_contact_points = 0;
    bool                      has_particle_region      = false;
    SurfaceBox                particle_region{0, 0, 0, 0};
    std::vector<SurfacePoint> load_points;
  };

  struct RunPlan
  {
    double                time_step_s = 0; // the plate's step, the same in every phase
    std::vector<RunPhase> phases;
  };

  // What a backend is, beside what it computes: given once by the backend class (its static
  // traits()), to its plates and to its registration (src/plate/plate_registry.h).
  struct PlateTraits
  {
    std::string name;        // chosen with this name: Backend/Type
    std::string subsection;  // its own parameter subsection of Backend ("" = none)
    std::string description; // one line, for the documentation of Backend/Type
    // False for a surface that no force moves (the rigid floor): the driver then applies no
    // excitation and computes no accelerance.
    bool deforms = true;
    // False for a surface that moves as a rigid body, without bending modes (the tests'
    // piston): the contract suite's ring-down of a bending mode does not apply to it.
    bool bends = true;
    // The balance error a coupled run on this backend closes to (its coupling defect
    // counted), on the paper's scene: the contract suite holds it to it.
    double energy_balance_tolerance = 1e-3;
    // True where the plate is Kirchhoff's thin plate, whose model error against
    // three-dimensional elasticity (accuracy::kirchhoff_model_error) then applies; false for
    // a plate that models the shear (fem's mindlin, and modal on it).
    bool thin_plate_model = true;
  };

  class PlateModel
  {
  public:
    explicit PlateModel(PlateTraits traits)
      : traits_(std::move(traits))
    {}
    // A plate is never copied by accident: several hold pointers into themselves.
    PlateModel(const PlateModel &) = delete;
    PlateModel &
    operator=(const PlateModel &) = delete;
    virtual ~PlateModel()         = default;

    const PlateTraits &
    traits() const
    {
      return traits_;
    }
    const std::string &
    name() const
    {
      return traits_.name;
    }
    bool
    deforms() const
    {
      return traits_.deforms;
    }

    virtual TimeStepNeeds
    time_step_needs(double frequency_band_Hz) const = 0;

    // Fixes the step (refused above the stable step) and puts the plate at rest at
    // plan.phases.front().start_time_s, with its energy accounts at zero.
    void
    prepare(const RunPlan &plan)
    {
      start_at_rest(plan);
      plan_ = plan;
    }
    // Enters phase k of the plan: its extra damping (a backend with a factorised matrix
    // factors it here), with the energy accounts from zero: a phase's balance is its own.
    virtual void
    enter_phase(std::size_t phase) = 0;
    // The plate step of the plan (0 before prepare()).
    double
    time_step() const
    {
      return plan_.time_step_s;
    }
    const RunPlan &
    plan() const
    {
      return plan_;
    }

    // Locates `points` (replacing the contents of `located`).
    virtual void
    locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const = 0;
    virtual void
    surface(const LocatedPoints       &located,
            double                     lead_s,
            std::vector<SurfaceState> &states) const = 0;
    // The patches at `located` (read at lead_s). By default: surface() at lead_s, with no
    // reach.
    virtual void
    surface_patches(const LocatedPoints       &located,
                    double                     lead_s,
                    std::vector<SurfacePatch> &patches) const;
    // True if its patches have reach: the DEM then carries them through the plate step.
    // False (the default): the DEM reads surface() at every DEM step, as a patch without
    // reach would serve.
    virtual bool
    patches_have_reach() const
    {
      return false;
    }
    // Lowest and highest top-surface height now at the points of the box (bounds suffice);
    // {+inf, -inf} if the box misses the plate.
    virtual std::pair<double, double>
    surface_height_range(const SurfaceBox &box) const = 0;
    virtual void
    advance(const PlateLoads &loads) = 0;
    virtual void
    response(const LocatedPoints &located, std::vector<ResponseSample> &samples) const = 0;

    // Puts the plate at rest in its static equilibrium K w = f under `loads` (K with the
    // corner springs); refused (std::invalid_argument) where K is singular (free corners).
    virtual void
    solve_static(const PlateLoads &loads) = 0;

    virtual PlateEnergies
    energies() const = 0;
    virtual PlateMomentum
    momentum() const = 0;

    // Peak speed of a prescribed motion of the surface (a shaker floor); 0 if none.
    virtual double
    prescribed_speed_m_s() const
    {
      return 0;
    }

    // False if the state is no longer finite or bounded (a numerical blow-up). By default:
    // the stored energy and the momentum are finite.
    virtual bool
    state_is_sane() const;

    // The whole state (after prepare() with the same plan), bit for bit. By default the
    // values state_values() lists, behind the backend's name.
    virtual void
    save_state(std::ostream &out) const;
    virtual void
    load_state(std::istream &in);
    // For a backend whose whole state is a few numbers: the addresses of its state values
    // (displacements, velocities, energy accounts). With them the default save_state,
    // load_state and start_at_rest (every value zero), and the registry's blow-up test hook
    // (every value NaN), need nothing else. Empty by default: a backend that lists none
    // writes its own save_state and load_state.
    virtual std::vector<double *>
    state_values()
    {
      return {};
    }

    // Backend facts for summary.json, written at its top level (grid, modes, ...): keys
    // that name the backend's own quantities, with their units. None by default.
    virtual void
    describe(JsonWriter &) const
    {}

    // One line on the discretisation, for `graindamp check` and the run's stderr: its grid,
    // mesh or modes, and what Simulation/Accuracy set and the error it predicts. By default
    // the backend's name.
    virtual std::string
    resolution() const
    {
      return name();
    }

    // Convenience for a few points (tests, sensors): locate, then read.
    void
    surface_at(const std::vector<SurfacePoint> &points, std::vector<SurfaceState> &states) const;
    void
    response_at(const std::vector<SurfacePoint> &points,
                std::vector<ResponseSample>     &samples) const;
    // Loads at points located by this plate.
    PlateLoads
    loads_at(const std::vector<SurfacePoint> &points,
             const std::vector<double>       &forces_N,
             LoadSource                       source = LoadSource::contact) const;

  protected:
    // prepare()'s work in the backend: the step checked and the plate at rest. By default
    // every value of state_values() is zero (the state is the deviation from the static
    // equilibrium, and the accounts start empty).
    virtual void
    start_at_rest(const RunPlan &plan);

  private:
    PlateTraits                       traits_;
    RunPlan                           plan_;
    mutable std::vector<SurfaceState> patch_states_; // surface_patches()' buffer
  };
} // namespace graindamp
