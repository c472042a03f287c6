// The two bodies of a contact pair type (particle-particle, particle-boundary) reduced to
// the effective constants a contact law needs (ContactPairProperties), and the kinds of
// contact of a bed (contact_kinds.h).
#pragma once

#include "src/dem/contact/contact_batch.h"
#include "src/dem/contact/contact_kinds.h"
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

  // A particle of species a and radius r_a against one of b and r_b, and against a boundary
  // of the given material (the pair type says which; the law's parts take their
  // coefficients of that pair type from the kind's ContactModel).
  ContactPairProperties
  particle_pair_properties(const SpeciesParameters &a,
                           double                   radius_a_m,
                           const SpeciesParameters &b,
                           double                   radius_b_m);
  ContactPairProperties
  boundary_pair_properties(const SpeciesParameters &species,
                           const BoundaryMaterial  &boundary,
                           double                   radius_m);
  // Of the species' Radius.
  ContactPairProperties
  particle_pair_properties(const SpeciesParameters &species);
  ContactPairProperties
  boundary_pair_properties(const SpeciesParameters &species, const BoundaryMaterial &boundary);

  // The kinds of contact of a bed: of its particle pairs (species a against b is kind
  // a S + b) and against the boundaries (kind a), each at its species' smallest radii.
  ContactKinds
  particle_contact_kinds(const ParticleParameters &particles);
  ContactKinds
  boundary_contact_kinds(const ParticleParameters &particles, const BoundaryMaterial &boundary);
} // namespace graindamp
