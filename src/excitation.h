// The `Excitation` section: the hammer force on the plate, starting at t = 0.
//
// Shapes of duration T and peak P (t in [0, T], zero elsewhere):
//   half-sine   F = P sin(pi t / T)
//   hann        F = P sin^2(pi t / T)
//   none        F = 0
//   CSV file    time_s,force_N, linearly interpolated, scaled so that its largest |force|
//               is P (its own time base replaces T)
// The force acts upward (+z) on the plate at Position (x, y).
#pragma once

#include "src/parameters.h"
#include "src/plate_model.h"

#include <string>
#include <vector>

namespace graindamp
{
  class Excitation
  {
  public:
    static void       declare_parameters(const ParameterSection &section);
    static Excitation parse_parameters(const ParameterSection &section,
                                       const PlateDescription &plate,
                                       const std::string      &scene_folder);

    double force_N(double t) const;
    bool   active() const { return shape_ != "none" && peak_N_ != 0; }
    // Time after which the force is zero for good.
    double end_time_s() const;
    const std::string &shape() const { return shape_; }
    double             peak_force_N() const { return peak_N_; }
    double             duration_s() const { return duration_s_; }
    SurfacePoint       position() const { return position_; }

  private:
    std::string         shape_ = "none";
    double              peak_N_ = 0, duration_s_ = 0;
    SurfacePoint        position_{0, 0};
    std::vector<double> table_t_, table_f_;
  };

  // A coordinate on the plate given as a number (m) or "center"; must lie in [0, length].
  double plate_coordinate(const ParameterSection &section, const std::string &name,
                          double length_m, const std::string &length_parameter);
} // namespace graindamp
