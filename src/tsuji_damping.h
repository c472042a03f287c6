// Tsuji et al. (1992) normal damping for the Hertz force (the paper's Eqs. 6-9 with the
// standard delta dependence, see shared/REFERENCES.md):
//     F_d = -c delta^{1/4} d(delta)/dt,   c = alpha sqrt(m* k_n),   k_n = 4/3 E* sqrt(R*).
// It gives a restitution that does not depend on the impact speed; with
// Particles/Restitution > 0, alpha is derived from the requested restitution by solving
// the dimensionless impact (src/restitution.h).
#pragma once

#include "src/contact_parts.h"

namespace graindamp
{
  class TsujiDamping : public NormalDamping
  {
  public:
    explicit TsujiDamping(const ContactPairProperties &pair);

    void        compute(ContactBatch &batch) const override;
    double      coefficient(double overlap_m) const override;
    std::string requires_normal_force() const override { return "hertz"; }
    double      damping_coefficient() const override { return alpha_; }
    double      restitution() const override { return restitution_; }

  private:
    double alpha_, restitution_;
    double c_; // alpha sqrt(m* k_n), N s/m^{5/4}
  };
} // namespace graindamp
