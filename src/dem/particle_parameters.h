// The `Particles` section: the granular material and how it is first placed.
#pragma once

#include "src/base/parameters.h"
#include "src/dem/contact/contact_law.h"

#include <string>

namespace graindamp
{
  struct ParticleParameters
  {
    long        count    = 80;
    double      radius_m = 0.004, density_kg_m3 = 11337;
    double      youngs_modulus_Pa = 17.2e9, shear_modulus_Pa = 5.6e9, poissons_ratio = 0.44;
    std::string arrangement       = "lattice"; // lattice, random, or a CSV path x_m,y_m,z_m
    std::string arrangement_time  = "last";    // of a snapshot file: last, or a time (s)
    long        seed              = 1;
    double      lattice_spacing_m = 0;   // 0 = spread evenly over the fewest layers
    double      lattice_jitter    = 0.1; // fraction of the free gap
    // The contact law: its parts by name and their coefficients (damping, restitution,
    // friction), e.g. contact.coefficients<TsujiDamping>().restitution_pp.
    ContactModel contact;

    double
    mass_kg() const;
    double
    moment_of_inertia_kg_m2() const; // solid sphere: 2/5 m r^2

    static void
    declare_parameters(const ParameterSection &section);
    static ParticleParameters
    parse_parameters(const ParameterSection &section);
  };
} // namespace graindamp
