#include "fdtd/fdtd_accuracy.h"

#include <cmath>

namespace graindamp::accuracy
{
  double
  fdtd_error(const PlateDescription &plate, const double band_Hz, const double spacing_m)
  {
    const double r = spacing_m / bending_wavelength_m(plate, band_Hz);
    return fdtd_constant * r * r;
  }

  double
  fdtd_spacing_m(const PlateDescription &plate, const double band_Hz, const double error)
  {
    return bending_wavelength_m(plate, band_Hz) * std::sqrt(error / fdtd_constant);
  }

  double
  fdtd_spacing_under_loads_m(const PlateDescription &plate, const double load_reach_Hz)
  {
    return reach_wavelength_share_m(plate, load_reach_Hz, fdtd_points_per_reach_wavelength);
  }
} // namespace graindamp::accuracy
