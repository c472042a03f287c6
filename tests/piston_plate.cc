// The smallest plate backend, `piston` (tests): one rigid piston of the plate's mass m on the
// corner springs and dashpots, m w'' + C w' + k w = F (C = mu m + 4 c_corner, k = 4 k_corner),
// stepped by the trapezoidal rule under the step's constant load, whose energy identity its
// accounts are: the loads' work F dw, the dissipation C v_mean dw.
#include "src/plate/flat_surface_plate.h"
#include "src/plate/plate_registry.h"

namespace graindamp
{
  class PistonPlate : public FlatSurfacePlate
  {
  public:
    PistonPlate(const ParameterSection &, const PlateDescription &plate, const ModellingNeeds &)
      : FlatSurfacePlate(traits(), plate)
      , m_(plate.mass_kg())
      , k_(4 * plate.corner_stiffness_N_m)
    {}
    static PlateTraits
    traits()
    {
      return {"piston", "", "a rigid piston on the corner springs (tests)", true, false, 1e-4};
    }
    TimeStepNeeds
    time_step_needs(double) const override
    {
      TimeStepNeeds needs;
      needs.subcycles = needs.holds_load_over_step = needs.extrapolates_surface = true;
      needs.point_mass_kg                                                       = m_;
      return needs;
    }
    void
    enter_phase(std::size_t phase) override
    {
      c_ = (plate().mass_damping_1_s + plan().phases.at(phase).extra_mass_damping_1_s) * m_;
      c_ += 4 * plate().corner_damping_N_s_m, work_ = hammer_work_ = dissipated_ = impulse_ = 0;
    }
    void
    move(const PlateLoads &loads) override
    {
      const double f_contact = loads.total_force_N(LoadSource::contact), h = time_step();
      const double f_hammer = loads.total_force_N(LoadSource::hammer), f = f_contact + f_hammer;
      // The step's mean velocity: v_mean (2 m / h + k h / 2 + C) = f - k w + 2 m v / h.
      const double v_mean = (f - k_ * w_ + 2 * m_ * v_ / h) / (2 * m_ / h + k_ * h / 2 + c_);
      const double dw     = h * v_mean;
      work_ += f_contact * dw, hammer_work_ += f_hammer * dw, dissipated_ += c_ * v_mean * dw;
      impulse_ -= h * (k_ * (w_ + dw / 2) + c_ * v_mean);
      w_ += dw, v_ = 2 * v_mean - v_, a_ = (f - k_ * w_ - c_ * v_) / m_;
    }
    void
    solve_static(const PlateLoads &loads) override
    {
      w_ = loads.total_force_N() / k_, v_ = a_ = 0;
    }
    PlateEnergies
    energies() const override
    {
      return {m_ * v_ * v_ / 2, k_ * w_ * w_ / 2, dissipated_, work_, hammer_work_};
    }
    PlateMomentum
    momentum() const override
    {
      return {m_ * v_, impulse_};
    }
    std::vector<double *>
    state_values() override
    {
      return {&w_, &v_, &a_, &work_, &hammer_work_, &dissipated_, &impulse_};
    }
    ResponseSample
    motion(double s) const override
    {
      return {w_ + (v_ + a_ * s / 2) * s, v_ + a_ * s, a_};
    }

  private:
    const double m_, k_;
    double       w_{}, v_{}, a_{}, c_{}, work_{}, hammer_work_{}, dissipated_{}, impulse_{};
  };
  GRAINDAMP_REGISTER_PLATE(plate_entry<PistonPlate>)
} // namespace graindamp
