// The physical plate, from the scene's `Plate` section: geometry, material, the losses of
// the paper's Eq. (1) and the corner springs. Every backend discretises this plate.
#pragma once

#include "src/base/parameters.h"

namespace graindamp
{
  struct PlateDescription
  {
    double length_x_m = 0.5, length_y_m = 0.5, thickness_m = 0.01;
    double youngs_modulus_Pa = 4.97e9, density_kg_m3 = 1150, poissons_ratio = 0.388;
    // The losses of Eq. (1), rho h mu dw/dt + xi D d/dt del^4 w: mu acts on the mass, xi on
    // the bending stiffness alone (not on the corner springs, which have their dashpots).
    double mass_damping_1_s     = 0;
    double stiffness_damping_s  = 0;
    double corner_stiffness_N_m = 0; // vertical spring at each corner; 0 = free corner
    double corner_damping_N_s_m = 0; // dashpot beside each corner spring

    double
    flexural_rigidity_N_m() const; // D = E h^3 / (12 (1 - nu^2))
    double
    mass_per_area_kg_m2() const
    {
      return density_kg_m3 * thickness_m;
    }
    double
    mass_kg() const
    {
      return mass_per_area_kg_m2() * length_x_m * length_y_m;
    }
    bool
    contains(double x, double y) const
    {
      return x >= 0 && x <= length_x_m && y >= 0 && y <= length_y_m;
    }

    static void
    declare_parameters(const ParameterSection &section);
    static PlateDescription
    parse_parameters(const ParameterSection &section);
  };

  // A coordinate on the plate given as a number (m) or "center"; must lie in [0, length].
  double
  plate_coordinate(const ParameterSection &section,
                   const std::string      &name,
                   double                  length_m,
                   const std::string      &length_parameter);
} // namespace graindamp
