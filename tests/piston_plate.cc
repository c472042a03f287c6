// The smallest plate backend: the whole plate as one rigid piston of the plate's mass on the
// four corner springs and dashpots, with the mass-proportional damping,
//   M w'' + (mu M + 4 c) w' + 4 k w = F,
// stepped by the trapezoidal rule (Newmark's average acceleration) under the step's constant
// load, whose energy identity the accounts are: the loads' work F dw, the dissipation
// c_total v_mean dw. Its surface is flat, at h/2 + w, extrapolated as w + v s + a s^2 / 2.
// Registered as `piston` in the test programs that link it.
#include "src/base/binary_io.h"
#include "src/plate/plate_registry.h"

#include <cmath>
#include <limits>

namespace graindamp
{
  class PistonPlate : public PlateModel
  {
  public:
    PistonPlate(const ParameterSection &, const PlateDescription &plate, const ModellingNeeds &)
      : PlateModel(traits())
      , plate_(plate)
    {}
    static PlateTraits
    traits()
    {
      PlateTraits t{"piston", "", "a rigid piston on the corner springs (tests)"};
      t.bends = false, t.energy_balance_tolerance = 1e-4;
      return t;
    }
    static void
    declare_parameters(const ParameterSection &)
    {}
    TimeStepNeeds
    time_step_needs(double) const override
    {
      TimeStepNeeds needs;
      needs.subcycles = needs.holds_load_over_step = needs.extrapolates_surface = true;
      needs.point_mass_kg                                                       = plate_.mass_kg();
      return needs;
    }
    void
    enter_phase(std::size_t phase) override
    {
      c_ = plate_.mass_kg() *
             (plate_.mass_damping_1_s + plan().phases.at(phase).extra_mass_damping_1_s) +
           4 * plate_.corner_damping_N_s_m;
      work_ = hammer_work_ = dissipated_ = support_impulse_ = 0;
    }
    void
    locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const override
    {
      located.reset(0, 0);
      for (const auto &p : points)
        located.append(p, plate_.contains(p.x_m, p.y_m));
    }
    void
    surface(const LocatedPoints &at, double s, std::vector<SurfaceState> &states) const override
    {
      states.resize(at.size());
      for (std::size_t k = 0; k < at.size(); ++k)
        states[k] = {at.on_plate(k) ? 0.5 * plate_.thickness_m + w_ + (v_ + 0.5 * a_ * s) * s :
                                      -std::numeric_limits<double>::infinity(),
                     v_ + a_ * s,
                     0,
                     0};
    }
    std::pair<double, double>
    surface_height_range(const SurfaceBox &) const override
    {
      const double top   = 0.5 * plate_.thickness_m + w_,
                   reach = std::abs(v_) * dt() + std::abs(a_) * dt() * dt();
      return {top - reach, top + reach};
    }
    void
    advance(const PlateLoads &loads) override
    {
      double force = 0, hammer = 0;
      for (std::size_t k = 0; k < loads.size(); ++k)
        if (loads.where().on_plate(k))
          (loads.source(k) == LoadSource::hammer ? hammer : force) += loads.force_N(k);
      const double m = plate_.mass_kg(), k = stiffness(), h = dt(), f = force + hammer;
      // The mean velocity of the step: v_mean (2 m / h + k h / 2 + c) = f - k w + 2 m v / h.
      const double v_mean = (f - k * w_ + 2 * m * v_ / h) / (2 * m / h + k * h / 2 + c_);
      const double dw     = h * v_mean;
      before_             = {w_, v_, a_};
      work_ += force * dw, hammer_work_ += hammer * dw, dissipated_ += c_ * v_mean * dw;
      support_impulse_ -= h * (k * (w_ + dw / 2) + c_ * v_mean);
      w_ += dw, v_ = 2 * v_mean - v_, a_ = (f - k * w_ - c_ * v_) / m;
    }
    void
    response(const LocatedPoints &at, std::vector<ResponseSample> &samples) const override
    {
      samples.assign(at.size(), before_);
    }
    void
    solve_static(const PlateLoads &loads) override
    {
      double force = 0;
      for (std::size_t k = 0; k < loads.size(); ++k)
        force += loads.where().on_plate(k) ? loads.force_N(k) : 0;
      w_ = force / stiffness(), v_ = a_ = 0;
    }
    PlateEnergies
    energies() const override
    {
      PlateEnergies e;
      e.kinetic_J = 0.5 * plate_.mass_kg() * v_ * v_, e.strain_J = 0.5 * stiffness() * w_ * w_;
      e.contact_work_J = work_, e.hammer_work_J = hammer_work_, e.dissipated_J = dissipated_;
      return e;
    }
    PlateMomentum
    momentum() const override
    {
      return {plate_.mass_kg() * v_, support_impulse_};
    }
    bool
    state_is_sane() const override
    {
      return std::abs(w_) < 10 * plate_.length_x_m && std::isfinite(v_);
    }
    void
    save_state(std::ostream &out) const override
    {
      for (const double x : state())
        binary::write(out, x);
    }
    void
    load_state(std::istream &in) override
    {
      for (double *x : state())
        *x = binary::read<double>(in);
    }
    void
    describe(JsonWriter &) const override
    {}
    void
    make_state_non_finite()
    {
      w_ = std::nan("");
    }

  protected:
    void
    start_at_rest(const RunPlan &) override
    {
      w_ = v_ = a_ = 0;
    }

  private:
    double
    stiffness() const
    {
      return 4 * plate_.corner_stiffness_N_m;
    }
    double
    dt() const
    {
      return plan().time_step_s;
    }
    // The state; the damping c_ is the phase's (enter_phase, which a resumed run calls first).
    std::vector<double *>
    state()
    {
      return {&w_, &v_, &a_, &work_, &hammer_work_, &dissipated_, &support_impulse_};
    }
    std::vector<double>
    state() const
    {
      return {w_, v_, a_, work_, hammer_work_, dissipated_, support_impulse_};
    }
    PlateDescription plate_;
    double           w_ = 0, v_ = 0, a_ = 0, c_ = 0, work_ = 0, hammer_work_ = 0, dissipated_ = 0,
           support_impulse_ = 0;
    ResponseSample before_{0, 0, 0};
  };

  PlateEntry
  piston_entry()
  {
    PlateEntry entry                  = plate_entry<PistonPlate>();
    entry.tools.make_state_non_finite = tool_of<PistonPlate>(&PistonPlate::make_state_non_finite);
    return entry;
  }
  GRAINDAMP_REGISTER_PLATE(piston_entry)
} // namespace graindamp
