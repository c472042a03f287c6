// The ranges a scene accepts for the materials of plate and particles. They hold every solid
// (aerogel's 1 kg/m^3 to osmium's 22 590; rubber's 1e6 Pa to diamond's 1.05e12 Pa) with a
// margin, and keep the steps' arithmetic within double: beyond them a contact time, a plate's
// stiffness over its mass or a step count overflows or underflows (E = 1e300 Pa had fdtd's
// largest-eigenvalue search loop on inf, and particles of 1e300 Pa stepped at 0 s).
#ifndef GRAINDAMP_BASE_MATERIAL_LIMITS_H
#define GRAINDAMP_BASE_MATERIAL_LIMITS_H

namespace graindamp
{
  constexpr double largest_modulus_Pa     = 1e13; // Young's and shear moduli: (0, 1e13] Pa
  constexpr double smallest_density_kg_m3 = 1;    // densities: [1, 1e5] kg/m^3
  constexpr double largest_density_kg_m3  = 1e5;
} // namespace graindamp

#endif
