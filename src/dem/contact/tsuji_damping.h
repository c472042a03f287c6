// Tsuji et al. (1992) normal damping for the Hertz force (the paper's Eqs. 6-9 with the
// standard delta dependence, see shared/REFERENCES.md):
//     F_d = -c delta^{1/4} d(delta)/dt,   c = alpha sqrt(m* k_n),   k_n = 4/3 E* sqrt(R*).
// It gives a restitution that does not depend on the impact speed; with a restitution
// > 0 in Particles/Tsuji, alpha is derived from the requested restitution by solving the
// dimensionless impact (restitution.h).
//
// Coefficients (Particles/Tsuji), one alpha or restitution for each pair type:
//   Damping coefficient, Restitution             particle-particle
//   Plate damping coefficient, Plate restitution particle-plate, -wall and -lid
// Each has an alias in Particles (Particles/Damping coefficient, ...): a scene or --set that
// uses it sets the path here, with a note.
#pragma once

#include "src/dem/contact/contact_parts.h"

namespace graindamp
{
  class TsujiDamping : public NormalDamping
  {
  public:
    struct Coefficients
    {
      double damping_pp = 0.912, damping_boundary = 0.799; // alpha (Table 1 lead)
      double restitution_pp = 0, restitution_boundary = 0; // > 0 replaces alpha

      static void
      declare_parameters(const ParameterSection &own);
      static Coefficients
      parse_parameters(const ParameterSection &own);
    };

    TsujiDamping(const Coefficients &coefficients, const ContactPairProperties &pair);

    void
    compute(ContactBatch &batch, ContactRange range) const override;
    double
    coefficient(double overlap_m) const override;
    std::string
    requires_normal_force() const override
    {
      return "hertz";
    }
    double
    damping_coefficient() const override
    {
      return alpha_;
    }
    double
    restitution() const override
    {
      return restitution_;
    }

  private:
    double alpha_, restitution_;
    double c_; // alpha sqrt(m* k_n), N s/m^{5/4}
  };
} // namespace graindamp
