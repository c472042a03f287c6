#include "src/plate/flat_surface_plate.h"

#include <cmath>
#include <limits>

namespace graindamp
{
  FlatSurfacePlate::FlatSurfacePlate(PlateTraits traits, const PlateDescription &plate)
    : PlateModel(std::move(traits))
    , plate_(plate)
  {}

  void
  FlatSurfacePlate::locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const
  {
    located.reset(0, 0);
    for (const SurfacePoint &p : points)
      located.append(p, plate_.contains(p.x_m, p.y_m));
  }

  void
  FlatSurfacePlate::surface(const LocatedPoints       &located,
                            const double               lead_s,
                            std::vector<SurfaceState> &states) const
  {
    const ResponseSample m   = motion(lead_s);
    const double         top = 0.5 * plate_.thickness_m + m.displacement_m;
    const double         off = -std::numeric_limits<double>::infinity();
    states.resize(located.size());
    for (std::size_t k = 0; k < located.size(); ++k)
      states[k] = {located.on_plate(k) ? top : off, m.velocity_m_s, 0, 0};
  }

  std::pair<double, double>
  FlatSurfacePlate::surface_height_range(const SurfaceBox &) const
  {
    const ResponseSample m   = motion(0);
    const double         dt  = time_step();
    const double         top = 0.5 * plate_.thickness_m + m.displacement_m;
    const double reach = std::abs(m.velocity_m_s) * dt + std::abs(m.acceleration_m_s2) * dt * dt;
    return {top - reach, top + reach};
  }

  void
  FlatSurfacePlate::advance(const PlateLoads &loads)
  {
    step_start_ = motion(0);
    move(loads);
  }

  void
  FlatSurfacePlate::response(const LocatedPoints         &located,
                             std::vector<ResponseSample> &samples) const
  {
    samples.assign(located.size(), step_start_);
  }
} // namespace graindamp
