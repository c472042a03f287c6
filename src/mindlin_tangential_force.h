// Mindlin's tangential spring with its dashpot and the Coulomb limit (the paper's Eqs. 4-7):
//     F_t = -k_t sqrt(delta) xi - c v_t,   k_t = 8 G* sqrt(R*),   |F_t| <= mu F_n,
// xi the spring's displacement, kept per contact and turned with the contact plane each
// step; c is the normal dashpot's coefficient (the paper's Eq. 7). While sliding, the
// spring is set to hold the Coulomb force. Stored energy 1/2 k_t sqrt(delta) |xi|^2.
#pragma once

#include "src/contact_parts.h"

namespace graindamp
{
  class MindlinTangentialForce : public TangentialForce
  {
  public:
    explicit MindlinTangentialForce(const ContactPairProperties &pair);

    double compute(ContactBatch &batch, double dt) const override;
    double stiffness(double overlap_m) const override;

  private:
    double k_t_; // N/m^{3/2}
    double mu_;
  };
} // namespace graindamp
