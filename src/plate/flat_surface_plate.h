// A plate whose top surface stays flat and moves as a whole, z = h/2 + w(t) over the plate's
// footprint: the `rigid` floor (its motion prescribed) and the tests' piston (its motion
// solved). The backend gives the motion (w, w', w'') at t_n + s and moves one step; this
// class reads the surface from it: a point is on the plate when it lies over the footprint,
// the slopes are zero, and the response at the start of a step is the motion there.
#pragma once

#include "src/plate/plate_model.h"

#include <utility>
#include <vector>

namespace graindamp
{
  class FlatSurfacePlate : public PlateModel
  {
  public:
    FlatSurfacePlate(PlateTraits traits, const PlateDescription &plate);

    void
    locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const final;
    void
    surface(const LocatedPoints       &located,
            double                     lead_s,
            std::vector<SurfaceState> &states) const final;
    // By default the bound of a motion whose acceleration changes little over a step,
    // |w(t_n + s) - w(t_n)| <= |w'| dt + |w''| dt^2 (twice the quadratic's own term).
    std::pair<double, double>
    surface_height_range(const SurfaceBox &box) const override;
    // Records the motion at t_n, then moves (move()).
    void
    advance(const PlateLoads &loads) final;
    void
    response(const LocatedPoints &located, std::vector<ResponseSample> &samples) const final;

  protected:
    // The displacement, velocity and acceleration of the surface at t_n + lead_s.
    virtual ResponseSample
    motion(double lead_s) const = 0;
    // advance()'s work: the step from t_n to t_{n+1} under `loads`.
    virtual void
    move(const PlateLoads &loads) = 0;

    const PlateDescription &
    plate() const
    {
      return plate_;
    }

  private:
    PlateDescription plate_;
    ResponseSample   step_start_{0, 0, 0};
  };
} // namespace graindamp
