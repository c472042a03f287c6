// The `rigid` backend: an immovable floor at the plate's top surface, or one that moves
// vertically as z = h/2 + A sin(2 pi f t) from t = 0 on, like a shaker table.
//
// For DEM-only scenes and calibration. Contacts see the plate's elastic constants; the
// floor covers the plate's footprint. Work done by the moving floor on the particles
// enters the energy balance as `supplied_J`.
#pragma once

#include "src/plate_model.h"

namespace graindamp
{
  class RigidFloor : public PlateModel
  {
  public:
    RigidFloor(const ParameterSection &own, const PlateDescription &plate);
    static void declare_parameters(const ParameterSection &own);

    std::string name() const override { return "rigid"; }
    double      stable_time_step() const override;
    void        initialize(double time_step_s, double start_time_s) override;
    double      time() const override { return time_; }
    void        surface(const std::vector<SurfacePoint> &points,
                        std::vector<SurfaceState>       &states) const override;
    void        advance(const std::vector<PointLoad> &loads) override;
    std::pair<double, double> surface_height_range(const SurfaceBox &box) const override;
    bool                      takes_loads() const override { return false; }
    void        response(const std::vector<SurfacePoint> &points,
                         std::vector<ResponseSample>     &samples) const override;
    PlateEnergies energies() const override;
    void          reset_energy_accounts() override { supplied_ = 0; }
    // Nothing to damp: the floor's motion is prescribed.
    void set_settling_damping(double) override {}
    double prescribed_speed_m_s() const override { return amplitude_ * omega_; }
    bool   state_is_sane() const override { return true; }
    void describe(JsonWriter &json) const override;

    // Displacement, velocity and acceleration of the floor at time t.
    ResponseSample motion(double t) const;

  private:
    PlateDescription plate_;
    double           amplitude_, omega_;
    double           dt_ = 0, time_ = 0, supplied_ = 0;
  };
} // namespace graindamp
