#include "fem/fem_accuracy.h"

#include <cmath>

namespace graindamp::accuracy
{
  namespace
  {
    double
    dofs(const PlateDescription &plate, const int degree, const double cell_m)
    {
      return (plate.length_x_m / cell_m * degree + 1) * (plate.length_y_m / cell_m * degree + 1);
    }
  } // namespace

  double
  fem_error(const PlateDescription &plate,
            const double            band_Hz,
            const int               degree,
            const double            cell_size_m)
  {
    return fem_constants[degree] *
           std::pow(cell_size_m / bending_wavelength_m(plate, band_Hz), 2 * (degree - 1));
  }

  FemResolution
  fem_resolution(const PlateDescription &plate,
                 const double            band_Hz,
                 const double            error,
                 const int               degree)
  {
    FemResolution best{0, 0, 0};
    for (int p = degree > 0 ? degree : 2; p <= (degree > 0 ? degree : 4); ++p)
      {
        const double cell = bending_wavelength_m(plate, band_Hz) *
                            std::pow(error / fem_constants[p], 1.0 / (2 * (p - 1)));
        if (best.degree == 0 || dofs(plate, p, cell) < dofs(plate, best.degree, best.cell_size_m))
          best = {p, cell, error};
      }
    return best;
  }

  double
  newmark_step_s(const double band_Hz, const double error)
  {
    return std::sqrt(12 * error) / (2 * M_PI * band_Hz);
  }

  double
  fem_node_spacing_under_loads_m(const PlateDescription &plate, const double load_reach_Hz)
  {
    return reach_wavelength_share_m(plate, load_reach_Hz, fem_nodes_per_reach_wavelength);
  }

  double
  fem_node_spacing_between_loads_m(const PlateDescription &plate, const double load_reach_Hz)
  {
    return reach_wavelength_share_m(plate, load_reach_Hz, fem_nodes_between_loads);
  }
} // namespace graindamp::accuracy
