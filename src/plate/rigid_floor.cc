#include "src/plate/rigid_floor.h"

#include "src/base/json_writer.h"
#include "src/plate/plate_registry.h"

#include <cmath>

namespace graindamp
{
  RigidFloor::RigidFloor(const ParameterSection &own,
                         const PlateDescription &plate,
                         const ModellingNeeds &)
    : FlatSurfacePlate(traits(), plate)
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
    time_s_ = plan.phases.empty() ? 0.0 : plan.phases.front().start_time_s;
    enter_phase(0);
  }

  ResponseSample
  RigidFloor::motion_at_time(const double t) const
  {
    if (t < 0 || amplitude_m_ == 0)
      return {0, 0, 0};
    const double s = std::sin(omega_rad_s_ * t), c = std::cos(omega_rad_s_ * t);
    return {amplitude_m_ * s,
            amplitude_m_ * omega_rad_s_ * c,
            -amplitude_m_ * omega_rad_s_ * omega_rad_s_ * s};
  }

  std::pair<double, double>
  RigidFloor::surface_height_range(const SurfaceBox &) const
  {
    const double top = 0.5 * plate().thickness_m;
    if (amplitude_m_ == 0)
      return {top, top};
    return {top - amplitude_m_, top + amplitude_m_};
  }

  void
  RigidFloor::move(const PlateLoads &loads)
  {
    // What pushes on the floor with force F receives -F v from it.
    const double v = motion_at_time(time_s_).velocity_m_s, dt = time_step();
    for (std::size_t k = 0; k < loads.size(); ++k)
      if (loads.where().on_plate(k))
        {
          load_impulse_N_s_ += loads.force_N(k) * dt;
          const double work = loads.force_N(k) * v * dt;
          contact_work_J_ += work;
          supplied_J_ -= work;
        }
    time_s_ += dt;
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
      return plate_entry<RigidFloor>();
    }
  } // namespace
  GRAINDAMP_REGISTER_PLATE(rigid_entry)
} // namespace graindamp
