#include "src/plate/accuracy_models.h"

#include <cmath>

namespace graindamp::accuracy
{
  double
  bending_wavelength_m(const PlateDescription &plate, const double frequency_Hz)
  {
    const double omega = 2 * M_PI * frequency_Hz;
    return 2 * M_PI /
           std::pow(omega * omega * plate.mass_per_area_kg_m2() / plate.flexural_rigidity_N_m(),
                    0.25);
  }

  double
  reach_wavelength_share_m(const PlateDescription &plate,
                           const double            load_reach_Hz,
                           const double            count)
  {
    return load_reach_Hz > 0 ? bending_wavelength_m(plate, load_reach_Hz) / count : INFINITY;
  }
} // namespace graindamp::accuracy
