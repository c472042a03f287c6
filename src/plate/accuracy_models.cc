#include "src/plate/accuracy_models.h"

#include <algorithm>
#include <cmath>

namespace graindamp::accuracy
{
  namespace
  {
    constexpr double fdtd_constant   = 4.12;
    constexpr double fem_constants[] = {0, 0, 1.18, 0.68, 0.235}; // by degree
    constexpr double modal_constant  = 0.0074;

    double
    dofs(const PlateDescription &plate, const int degree, const double cell_m)
    {
      return (plate.length_x_m / cell_m * degree + 1) * (plate.length_y_m / cell_m * degree + 1);
    }
  } // namespace

  double
  bending_wavelength_m(const PlateDescription &plate, const double frequency_Hz)
  {
    const double omega = 2 * M_PI * frequency_Hz;
    return 2 * M_PI /
           std::pow(omega * omega * plate.mass_per_area_kg_m2() / plate.flexural_rigidity_N_m(),
                    0.25);
  }

  namespace
  {
    // The bending wavelength at the loads' reach over `count` (infinite without a reach).
    double
    reach_wavelength_share_m(const PlateDescription &plate,
                             const double            load_reach_Hz,
                             const double            count)
    {
      return load_reach_Hz > 0 ? bending_wavelength_m(plate, load_reach_Hz) / count : INFINITY;
    }
  } // namespace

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

  double
  fdtd_spacing_under_loads_m(const PlateDescription &plate, const double load_reach_Hz)
  {
    return reach_wavelength_share_m(plate, load_reach_Hz, fdtd_points_per_reach_wavelength);
  }

  double
  modal_truncation_error(const double cutoff_factor)
  {
    return modal_constant / (cutoff_factor * cutoff_factor);
  }

  double
  modal_cutoff_factor(const double error)
  {
    return std::max(modal_fewest_cutoff, std::sqrt(modal_constant / error));
  }
} // namespace graindamp::accuracy
