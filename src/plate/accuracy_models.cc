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
  kirchhoff_model_error(const PlateDescription &p, const double frequency_Hz)
  {
    const double k  = 2 * M_PI / bending_wavelength_m(p, frequency_Hz);
    const double kh = k * p.thickness_m, kappa = M_PI * M_PI / 12;
    const double edges = kirchhoff_edge_coefficient * p.thickness_m * 2 *
                         (p.length_x_m + p.length_y_m) / (p.length_x_m * p.length_y_m);
    return edges + kh * kh / 24 * (1 + 2 / (kappa * (1 - p.poissons_ratio)));
  }

  double
  mindlin_model_error(const PlateDescription &p, const double frequency_Hz)
  {
    const double kh = 2 * M_PI / bending_wavelength_m(p, frequency_Hz) * p.thickness_m;
    return mindlin_model_coefficient * kh * kh;
  }

  double
  plate_model_error(const PlateDescription &p, const double frequency_Hz, const bool thin)
  {
    return thin ? kirchhoff_model_error(p, frequency_Hz) : mindlin_model_error(p, frequency_Hz);
  }

  double
  reach_wavelength_share_m(const PlateDescription &plate,
                           const double            load_reach_Hz,
                           const double            count)
  {
    return load_reach_Hz > 0 ? bending_wavelength_m(plate, load_reach_Hz) / count : INFINITY;
  }
} // namespace graindamp::accuracy
