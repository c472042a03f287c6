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
  particle_pair_properties(const ParticleParameters &s)
  {
    const double nu = s.poissons_ratio;
    return {ContactPairType::particle_particle,
            1.0 / (2.0 * (1 - nu * nu) / s.youngs_modulus_Pa),
            1.0 / (2.0 * (2 - nu) / s.shear_modulus_Pa),
            0.5 * s.radius_m,
            0.5 * s.mass_kg()};
  }

  ContactPairProperties
  boundary_pair_properties(const ParticleParameters &s, const BoundaryMaterial &b)
  {
    const double nu = s.poissons_ratio, nb = b.poissons_ratio;
    return {ContactPairType::particle_boundary,
            1.0 /
              ((1 - nu * nu) / s.youngs_modulus_Pa + compliance(b.youngs_modulus_Pa, 1 - nb * nb)),
            1.0 / ((2 - nu) / s.shear_modulus_Pa + compliance(b.shear_modulus_Pa, 2 - nb)),
            s.radius_m,
            s.mass_kg()};
  }
} // namespace graindamp
