// fdtd's accuracy model (src/plate/accuracy_models.h): the centred differences' second order,
//   eps = C (h / lambda_b)^2,
// h the grid spacing, lambda_b the bending wavelength at the band, C fitted by
// validation/fit_accuracy_models.py (the explicit step's own error is inside the fit). Under
// the loads: a grid spacing of at most lambda_r / fdtd_points_per_reach_wavelength, lambda_r
// the bending wavelength at the loads' reach.
#pragma once

#include "src/plate/accuracy_models.h"

namespace graindamp::accuracy
{
  constexpr double fdtd_constant                    = 4.12;
  constexpr double fdtd_points_per_reach_wavelength = 13;

  // The error of a grid spacing, and the spacing for an error.
  double
  fdtd_error(const PlateDescription &plate, double band_Hz, double spacing_m);
  double
  fdtd_spacing_m(const PlateDescription &plate, double band_Hz, double error);
  // The grid spacing the loads' reach asks for (infinite without one).
  double
  fdtd_spacing_under_loads_m(const PlateDescription &plate, double load_reach_Hz);
} // namespace graindamp::accuracy
