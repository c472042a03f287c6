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

#include <vector>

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
      static Coefficients
      parse_pair(const ParameterSection &own, const Coefficients &a, const Coefficients &b);
    };

    explicit TsujiDamping(const ContactKinds &kinds);

    void
    compute(ContactBatch &batch, ContactRange range) const override;
    double
    coefficient(double overlap_m, std::size_t k) const override;
    std::string
    requires_normal_force() const override
    {
      return "hertz";
    }
    double
    damping_coefficient(const std::size_t k) const override
    {
      return alpha_[k];
    }
    double
    restitution(const std::size_t k) const override
    {
      return restitution_[k];
    }

    // An unlike pair's coefficients from those of its two species: the harmonic mean of
    // their particle-particle damping coefficients alpha (each from its restitution where
    // it gives one). Only the particle-particle coefficients of a pair are used.
    static Coefficients
    mix(const Coefficients &a, const Coefficients &b);

  private:
    // Per kind: alpha, the restitution, c = alpha sqrt(m* k_n) at the kind's bodies
    // (N s/m^{5/4}), and alpha sqrt(4/3 E*), c per contact with sqrt(m* sqrt(R*)).
    std::vector<double> alpha_, restitution_, c_, c_per_root_mass_radius_;
  };
} // namespace graindamp
