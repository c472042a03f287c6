// The `Excitation` section: the hammer force on the plate, starting at t = 0.
//
// Shapes of duration T and peak P (t in [0, T], zero elsewhere):
//   half-sine   F = P sin(pi t / T)
//   hann        F = P sin^2(pi t / T)
//   none        F = 0
//   CSV file    time_s,force_N, linearly interpolated, zero outside its times; times in
//               [0, 1e4] s, increasing; forces within +-1e9 N, or scaled so that the largest
//               |force| is P (Scale to peak force); its own time base replaces T
// The force acts upward (+z) on the plate at Position (x, y).
#pragma once

#include "src/base/parameters.h"
#include "src/plate/located_points.h"
#include "src/plate/plate_description.h"

#include <string>
#include <vector>

namespace graindamp
{
  class Excitation
  {
  public:
    static void
    declare_parameters(const ParameterSection &section);
    static Excitation
    parse_parameters(const ParameterSection &section,
                     const PlateDescription &plate,
                     const std::string      &scene_folder);

    double
    force_N(double t) const;
    // The impulse from t = 0 to t (N s), and the exact average force over [t0, t1] (N): what
    // a plate step of that length receives.
    double
    impulse_N_s(double t) const;
    double
    average_force_N(double t0, double t1) const;
    bool
    active() const
    {
      return shape_ != "none" && peak_N_ != 0;
    }
    // Time after which the force is zero for good.
    double
    end_time_s() const;
    const std::string &
    shape() const
    {
      return shape_;
    }
    double
    peak_force_N() const
    {
      return peak_N_;
    }
    double
    duration_s() const
    {
      return duration_s_;
    }
    SurfacePoint
    position() const
    {
      return position_;
    }
    // The frequency up to which the force's spectrum reaches: a pulse of duration T, about
    // 1 / T (a half-sine puts 97 % of its energy below it); 0 for a recorded force (not
    // known) or none.
    double
    reach_Hz() const
    {
      return active() && is_pulse() ? 1 / duration_s_ : 0;
    }

  private:
    bool
    is_pulse() const
    {
      return shape_ == "half-sine" || shape_ == "hann";
    }

    std::string         shape_  = "none";
    double              peak_N_ = 0, duration_s_ = 0;
    SurfacePoint        position_{0, 0};
    std::vector<double> table_t_, table_f_;
    std::vector<double> table_impulse_; // the impulse from the table's start to each of its times
  };
} // namespace graindamp
