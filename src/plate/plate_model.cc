#include "src/plate/plate_model.h"

#include "src/base/binary_io.h"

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

  bool
  PlateModel::state_is_sane() const
  {
    const PlateMomentum p = momentum();
    return std::isfinite(energies().stored_J()) && std::isfinite(p.momentum_N_s);
  }

  void
  PlateModel::save_state(std::ostream &out) const
  {
    binary::write_tag(out, name());
    // state_values() gives addresses to read and write; saving only reads them.
    for (const double *value : const_cast<PlateModel *>(this)->state_values())
      binary::write(out, *value);
  }

  void
  PlateModel::load_state(std::istream &in)
  {
    binary::expect_tag(in, name());
    for (double *value : state_values())
      *value = binary::read<double>(in);
  }

  void
  PlateModel::start_at_rest(const RunPlan &)
  {
    for (double *value : state_values())
      *value = 0;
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
