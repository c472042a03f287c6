#include "src/plate/rigid_floor.h"

#include "src/base/binary_io.h"
#include "src/base/json_writer.h"
#include "src/plate/plate_registry.h"

#include <cmath>
#include <limits>

namespace graindamp
{
  RigidFloor::RigidFloor(const ParameterSection &own,
                         const PlateDescription &plate,
                         const ModellingNeeds &)
    : PlateModel(traits())
    , plate_(plate)
    , amplitude_m_(own.get_double("Motion amplitude"))
    , omega_rad_s_(2 * M_PI * own.get_double("Motion frequency"))
  {}

  PlateTraits
  RigidFloor::traits()
  {
    PlateTraits traits;
    traits.name        = "rigid";
    traits.subsection  = "Rigid";
    traits.description = "an immovable floor, or one shaken vertically (Motion amplitude, "
                         "Motion frequency)";
    traits.deforms     = false;
    traits.energy_balance_tolerance = 1e-4;
    return traits;
  }

  void
  RigidFloor::declare_parameters(const ParameterSection &own)
  {
    own.declare(
      "Motion amplitude",
      "0",
      ValueSpec::non_negative("m", 1),
      "Amplitude A of the floor's vertical motion A sin(2 pi f t) from t = 0; 0 = immovable.");
    own.declare("Motion frequency",
                "0",
                ValueSpec::non_negative("Hz", 1e6),
                "Frequency f of the floor's vertical motion.");
  }

  TimeStepNeeds
  RigidFloor::time_step_needs(const double) const
  {
    // Unconditionally stable; a moving floor resolves its own motion with 50 steps a period
    // (its supplied work is summed with the velocity at the start of each step).
    TimeStepNeeds needs;
    needs.subcycles = true;
    if (amplitude_m_ > 0 && omega_rad_s_ > 0)
      {
        needs.preferred_s      = 2 * M_PI / omega_rad_s_ / 50;
        needs.preferred_reason = "50 steps per period of the floor's motion";
      }
    return needs;
  }

  void
  RigidFloor::start_at_rest(const RunPlan &plan)
  {
    dt_     = plan.time_step_s;
    time_s_ = plan.phases.empty() ? 0.0 : plan.phases.front().start_time_s;
    reset_energy_accounts();
  }

  ResponseSample
  RigidFloor::motion(const double t) const
  {
    if (t < 0 || amplitude_m_ == 0)
      return {0, 0, 0};
    const double s = std::sin(omega_rad_s_ * t), c = std::cos(omega_rad_s_ * t);
    return {amplitude_m_ * s,
            amplitude_m_ * omega_rad_s_ * c,
            -amplitude_m_ * omega_rad_s_ * omega_rad_s_ * s};
  }

  void
  RigidFloor::locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const
  {
    // Nothing to find: a point is on the floor or not.
    located.reset(0, 0);
    for (const SurfacePoint &p : points)
      located.append(p, plate_.contains(p.x_m, p.y_m));
  }

  void
  RigidFloor::surface(const LocatedPoints       &located,
                      const double               lead_s,
                      std::vector<SurfaceState> &states) const
  {
    const ResponseSample m   = motion(time_s_ + lead_s);
    const double         top = 0.5 * plate_.thickness_m + m.displacement_m;
    const double         off = -std::numeric_limits<double>::infinity();
    states.resize(located.size());
    for (std::size_t k = 0; k < located.size(); ++k)
      states[k] = {located.on_plate(k) ? top : off, m.velocity_m_s, 0, 0};
  }

  std::pair<double, double>
  RigidFloor::surface_height_range(const SurfaceBox &) const
  {
    // Over the whole floor step (the DEM substeps read it at t_n + s).
    const double top = 0.5 * plate_.thickness_m;
    if (amplitude_m_ == 0)
      return {top, top};
    return {top - amplitude_m_, top + amplitude_m_};
  }

  void
  RigidFloor::advance(const PlateLoads &loads)
  {
    // What pushes on the floor with force F receives -F v from it.
    const double v = motion(time_s_).velocity_m_s;
    for (std::size_t k = 0; k < loads.size(); ++k)
      if (loads.where().on_plate(k))
        {
          load_impulse_N_s_ += loads.force_N(k) * dt_;
          const double work = loads.force_N(k) * v * dt_;
          contact_work_J_ += work;
          supplied_J_ -= work;
        }
    time_s_ += dt_;
  }

  void
  RigidFloor::response(const LocatedPoints &located, std::vector<ResponseSample> &samples) const
  {
    samples.assign(located.size(), motion(time_s_ - dt_));
  }

  PlateEnergies
  RigidFloor::energies() const
  {
    PlateEnergies e;
    e.supplied_J     = supplied_J_;
    e.contact_work_J = contact_work_J_;
    return e;
  }

  void
  RigidFloor::reset_energy_accounts()
  {
    supplied_J_ = contact_work_J_ = load_impulse_N_s_ = 0;
  }

  void
  RigidFloor::make_state_non_finite()
  {
    time_s_ = std::numeric_limits<double>::quiet_NaN();
  }

  void
  RigidFloor::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "rigid");
    for (const double v : {dt_, time_s_, supplied_J_, contact_work_J_, load_impulse_N_s_})
      binary::write(out, v);
  }

  void
  RigidFloor::load_state(std::istream &in)
  {
    binary::expect_tag(in, "rigid");
    for (double *v : {&dt_, &time_s_, &supplied_J_, &contact_work_J_, &load_impulse_N_s_})
      *v = binary::read<double>(in);
  }

  void
  RigidFloor::describe(JsonWriter &json) const
  {
    json.field("motion_amplitude_m", amplitude_m_);
    json.field("motion_frequency_Hz", omega_rad_s_ / (2 * M_PI));
  }

  namespace
  {
    PlateEntry
    rigid_entry()
    {
      PlateEntry entry                  = plate_entry<RigidFloor>();
      entry.tools.make_state_non_finite = tool_of<RigidFloor>(&RigidFloor::make_state_non_finite);
      return entry;
    }
  } // namespace
  GRAINDAMP_REGISTER_PLATE(rigid_entry)
} // namespace graindamp
