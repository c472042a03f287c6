// The ranges a scene accepts for the materials of plate and particles. They hold every solid
// (aerogel's 1 kg/m^3 to osmium's 22 590; rubber's 1e6 Pa to diamond's 1.05e12 Pa) with a
// margin, and keep the steps' arithmetic within double: beyond them a plate's stiffness over
// its mass overflows (the grid's largest eigenvalue grows with E through the bending
// stiffness D = E h^3 / (12 (1 - nu^2)), and with 1/rho), and a contact time underflows (the
// Hertz contact time t_c falls as E^(-2/5), the DEM step with it, and the step count grows
// as 1/t_c).
#ifndef GRAINDAMP_BASE_MATERIAL_LIMITS_H
#define GRAINDAMP_BASE_MATERIAL_LIMITS_H

namespace graindamp
{
  constexpr double largest_modulus_Pa     = 1e13; // Young's and shear moduli: (0, 1e13] Pa
  constexpr double smallest_density_kg_m3 = 1;    // densities: [1, 1e5] kg/m^3
  constexpr double largest_density_kg_m3  = 1e5;
} // namespace graindamp

#endif
