#include "src/rigid_floor.h"

#include "src/json_writer.h"

#include <cmath>
#include <limits>

namespace graindamp
{
  RigidFloor::RigidFloor(const ParameterSection &own, const PlateDescription &plate)
    : plate_(plate)
    , amplitude_(own.get_double("Motion amplitude"))
    , omega_(2 * M_PI * own.get_double("Motion frequency"))
  {}

  void RigidFloor::declare_parameters(const ParameterSection &own)
  {
    own.declare("Motion amplitude", "0", ValueSpec::non_negative("m", 1),
                "Amplitude A of the floor's vertical motion A sin(2 pi f t) from t = 0; 0 = immovable.");
    own.declare("Motion frequency", "0", ValueSpec::non_negative("Hz", 1e6),
                "Frequency f of the floor's vertical motion.");
  }

  double RigidFloor::stable_time_step() const { return std::numeric_limits<double>::infinity(); }

  void RigidFloor::initialize(const double dt, const double start_time)
  {
    dt_   = dt;
    time_ = start_time;
  }

  ResponseSample RigidFloor::motion(const double t) const
  {
    if (t < 0 || amplitude_ == 0)
      return {0, 0, 0};
    const double s = std::sin(omega_ * t), c = std::cos(omega_ * t);
    return {amplitude_ * s, amplitude_ * omega_ * c, -amplitude_ * omega_ * omega_ * s};
  }

  void RigidFloor::surface(const std::vector<SurfacePoint> &points,
                           std::vector<SurfaceState>       &states) const
  {
    const ResponseSample m   = motion(time_);
    const double         top = 0.5 * plate_.thickness_m + m.displacement_m;
    states.resize(points.size());
    for (std::size_t k = 0; k < points.size(); ++k)
      states[k] = {plate_.contains(points[k].x_m, points[k].y_m)
                     ? top
                     : -std::numeric_limits<double>::infinity(),
                   m.velocity_m_s, 0, 0};
  }

  std::pair<double, double> RigidFloor::surface_height_range(const SurfaceBox &) const
  {
    const double top = 0.5 * plate_.thickness_m + motion(time_).displacement_m;
    return {top, top};
  }

  void RigidFloor::advance(const std::vector<PointLoad> &loads)
  {
    // The floor does work -F v on what pushes on it with force F.
    const double v = motion(time_).velocity_m_s;
    for (const auto &load : loads)
      supplied_ -= load.force_N * v * dt_;
    time_ += dt_;
  }

  void RigidFloor::response(const std::vector<SurfacePoint> &points,
                            std::vector<ResponseSample>     &samples) const
  {
    samples.assign(points.size(), motion(time_ - dt_));
  }

  PlateEnergies RigidFloor::energies() const
  {
    PlateEnergies e;
    e.supplied_J = supplied_;
    return e;
  }

  void RigidFloor::describe(JsonWriter &json) const
  {
    json.field("motion_amplitude_m", amplitude_);
    json.field("motion_frequency_Hz", omega_ / (2 * M_PI));
  }

  GRAINDAMP_REGISTER_PLATE(RigidFloor, "rigid", "Rigid",
                           "an immovable floor, or one shaken vertically (Motion amplitude, "
                           "Motion frequency)")
} // namespace graindamp
