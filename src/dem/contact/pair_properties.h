// The two bodies of a contact pair type (particle-particle, particle-boundary) reduced to
// the effective constants a contact law needs (ContactPairProperties).
#pragma once

#include "src/dem/contact/contact_batch.h"
#include "src/dem/particle_parameters.h"

namespace graindamp
{
  // Elastic constants of the plate and the walls, as contacts see them.
  struct BoundaryMaterial
  {
    double youngs_modulus_Pa; // infinity = rigid
    double poissons_ratio;
    double shear_modulus_Pa; // infinity = rigid

    // An isotropic material: G = E / (2 (1 + nu)).
    static BoundaryMaterial
    isotropic(const double youngs_modulus_Pa, const double poissons_ratio)
    {
      return {youngs_modulus_Pa, poissons_ratio, youngs_modulus_Pa / (2 * (1 + poissons_ratio))};
    }
  };

  // The contact-pair properties of the particle species against itself and against a
  // boundary of the given material (the pair type says which; the law's parts take their
  // coefficients of that pair type from the species' ContactModel).
  ContactPairProperties
  particle_pair_properties(const ParticleParameters &species);
  ContactPairProperties
  boundary_pair_properties(const ParticleParameters &species, const BoundaryMaterial &boundary);
} // namespace graindamp
