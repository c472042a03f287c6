#include "src/plate/plate_model.h"

#include <algorithm>
#include <cmath>

namespace graindamp
{
  void
  PlateModel::surface_patches(const LocatedPoints       &located,
                              const double               lead_s,
                              std::vector<SurfacePatch> &patches) const
  {
    std::vector<SurfaceState> &states = patch_states_;
    surface(located, lead_s, states);
    patches.resize(located.size());
    for (std::size_t k = 0; k < located.size(); ++k)
      {
        SurfacePatch &p = patches[k];
        p               = SurfacePatch();
        p.height_m[0] = states[k].height_m, p.height_m[1] = states[k].velocity_m_s;
        p.slope_x[0] = states[k].slope_x, p.slope_y[0] = states[k].slope_y;
        p.lead_s = lead_s;
        p.x_m = p.centre_x_m = located.point(k).x_m;
        p.y_m = p.centre_y_m = located.point(k).y_m;
      }
  }

  void
  PlateModel::surface_at(const std::vector<SurfacePoint> &points,
                         std::vector<SurfaceState>       &states) const
  {
    LocatedPoints located;
    locate(points, located);
    surface(located, 0.0, states);
  }

  void
  PlateModel::response_at(const std::vector<SurfacePoint> &points,
                          std::vector<ResponseSample>     &samples) const
  {
    LocatedPoints located;
    locate(points, located);
    response(located, samples);
  }

  PlateLoads
  PlateModel::loads_at(const std::vector<SurfacePoint> &points,
                       const std::vector<double>       &forces,
                       const LoadSource                 source) const
  {
    LocatedPoints located;
    locate(points, located);
    PlateLoads loads;
    for (std::size_t k = 0; k < points.size(); ++k)
      loads.add(located, k, forces[k], source);
    return loads;
  }
} // namespace graindamp
