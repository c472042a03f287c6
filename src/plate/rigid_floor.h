// The `rigid` backend: an immovable floor at the plate's top surface, or one that moves
// vertically as z = h/2 + A sin(2 pi f t) from t = 0 on, like a shaker table.
//
// For DEM-only scenes and calibration. Contacts see the plate's elastic constants; the
// floor covers the plate's footprint. Its motion is prescribed, so the surface it shows a
// contact at t_n + s is the exact motion there (its "extrapolation" is exact), and it is
// unconditionally stable: the coupler may subcycle the DEM inside a floor step. The work
// the moving floor does on what pushes on it, -F v dt with v the floor's velocity at the
// start of its step, enters the energy balance as `supplied_J`.
#pragma once

#include "src/plate/flat_surface_plate.h"

#include <cmath>

namespace graindamp
{
  class RigidFloor : public FlatSurfacePlate
  {
  public:
    RigidFloor(const ParameterSection &own, const PlateDescription &plate, const ModellingNeeds &);
    static void
    declare_parameters(const ParameterSection &own);

    static PlateTraits
    traits();

    TimeStepNeeds
    time_step_needs(double frequency_band_Hz) const override;
    // Nothing to damp (the motion is prescribed): the accounts start from zero.
    void
    enter_phase(std::size_t) override
    {
      supplied_J_ = contact_work_J_ = load_impulse_N_s_ = 0;
    }
    // Over the whole floor step (the DEM substeps read it at t_n + s): h/2 +- A.
    std::pair<double, double>
    surface_height_range(const SurfaceBox &box) const override;
    // The floor does not deflect: its static state is its rest position.
    void
    solve_static(const PlateLoads &) override
    {}
    PlateEnergies
    energies() const override;
    // Immovable in momentum: its support takes every load's impulse.
    PlateMomentum
    momentum() const override
    {
      return {0.0, -load_impulse_N_s_};
    }
    double
    prescribed_speed_m_s() const override
    {
      return amplitude_m_ * omega_rad_s_;
    }
    bool
    state_is_sane() const override
    {
      return std::isfinite(time_s_);
    }
    std::vector<double *>
    state_values() override
    {
      return {&time_s_, &supplied_J_, &contact_work_J_, &load_impulse_N_s_};
    }
    void
    describe(JsonWriter &json) const override;

    // Displacement, velocity and acceleration of the floor at time t.
    ResponseSample
    motion_at_time(double t) const;

  protected:
    void
    start_at_rest(const RunPlan &plan) override;
    // The prescribed motion, exact at t_n + s.
    ResponseSample
    motion(const double lead_s) const override
    {
      return motion_at_time(time_s_ + lead_s);
    }
    void
    move(const PlateLoads &loads) override;

  private:
    double amplitude_m_, omega_rad_s_;
    double time_s_ = 0;
    // The floor's work on what pushes on it, and the work it receives from contacts.
    double supplied_J_ = 0, contact_work_J_ = 0, load_impulse_N_s_ = 0;
  };
} // namespace graindamp
