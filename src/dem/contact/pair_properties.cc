#include "src/dem/contact/pair_properties.h"

#include <cmath>

namespace graindamp
{
  namespace
  {
    // 1/E* contribution of one body; a rigid body contributes nothing.
    double
    compliance(const double modulus, const double factor)
    {
      return std::isinf(modulus) ? 0.0 : factor / modulus;
    }
  } // namespace

  ContactPairProperties
  particle_pair_properties(const SpeciesParameters &a,
                           const double             ra,
                           const SpeciesParameters &b,
                           const double             rb)
  {
    const double na = a.poissons_ratio, nb = b.poissons_ratio;
    const double ma = a.mass_kg(ra), mb = b.mass_kg(rb);
    return {ContactPairType::particle_particle,
            1.0 / ((1 - na * na) / a.youngs_modulus_Pa + (1 - nb * nb) / b.youngs_modulus_Pa),
            1.0 / ((2 - na) / a.shear_modulus_Pa + (2 - nb) / b.shear_modulus_Pa),
            ra * rb / (ra + rb),
            ma * mb / (ma + mb)};
  }

  ContactPairProperties
  particle_pair_properties(const SpeciesParameters &s)
  {
    // Two alike: R* = r/2 and m* = m/2 exactly.
    const double nu = s.poissons_ratio;
    return {ContactPairType::particle_particle,
            1.0 / (2.0 * (1 - nu * nu) / s.youngs_modulus_Pa),
            1.0 / (2.0 * (2 - nu) / s.shear_modulus_Pa),
            0.5 * s.radius_m,
            0.5 * s.mass_kg()};
  }

  ContactPairProperties
  boundary_pair_properties(const SpeciesParameters &s, const BoundaryMaterial &b, const double r)
  {
    const double nu = s.poissons_ratio, nb = b.poissons_ratio;
    return {ContactPairType::particle_boundary,
            1.0 /
              ((1 - nu * nu) / s.youngs_modulus_Pa + compliance(b.youngs_modulus_Pa, 1 - nb * nb)),
            1.0 / ((2 - nu) / s.shear_modulus_Pa + compliance(b.shear_modulus_Pa, 2 - nb)),
            r,
            s.mass_kg(r)};
  }

  ContactPairProperties
  boundary_pair_properties(const SpeciesParameters &s, const BoundaryMaterial &b)
  {
    return boundary_pair_properties(s, b, s.radius_m);
  }

  ContactKinds
  particle_contact_kinds(const ParticleParameters &p)
  {
    if (!p.mixed())
      return ContactKinds::one(p.contact, particle_pair_properties(p));
    const std::vector<SpeciesParameters> species = p.species();
    ContactKinds                         kinds;
    kinds.sizes_vary = p.sizes_vary();
    for (std::size_t a = 0; a < species.size(); ++a)
      for (std::size_t b = 0; b < species.size(); ++b)
        {
          kinds.models.push_back(p.pair_model(a, b));
          kinds.pairs.push_back(particle_pair_properties(species[a],
                                                         species[a].smallest_radius_m(),
                                                         species[b],
                                                         species[b].smallest_radius_m()));
        }
    return kinds;
  }

  ContactKinds
  boundary_contact_kinds(const ParticleParameters &p, const BoundaryMaterial &boundary)
  {
    if (!p.mixed())
      return ContactKinds::one(p.contact, boundary_pair_properties(p, boundary));
    ContactKinds kinds;
    kinds.sizes_vary = p.sizes_vary();
    for (const SpeciesParameters &s : p.species())
      {
        kinds.models.push_back(s.contact);
        kinds.pairs.push_back(boundary_pair_properties(s, boundary, s.smallest_radius_m()));
      }
    return kinds;
  }
} // namespace graindamp
