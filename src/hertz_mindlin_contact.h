// Hertz normal contact with Tsuji damping, Mindlin tangential spring with its dashpot
// and the Coulomb limit (the paper's Eqs. 2-9, with the standard delta dependence).
//
//   normal      F_n = max(0, k_n delta^{3/2} + c_n delta^{1/4} d(delta)/dt)
//               k_n = 4/3 E* sqrt(R*),   c_n = alpha sqrt(m* k_n)
//   tangential  F_t = -k_t sqrt(delta) xi - c_n delta^{1/4} v_t,   |F_t| <= mu F_n
//               k_t = 8 G* sqrt(R*)
// xi is the tangential spring displacement, kept per contact, turned with the contact
// plane each step. The dashpot of the tangential part has the normal coefficient, as in
// the paper's Eq. (7). While sliding, the spring is set to the Coulomb force.
#pragma once

#include "src/contact_law.h"

namespace graindamp
{
  class HertzMindlinContact : public ContactLaw
  {
  public:
    explicit HertzMindlinContact(const ContactPairProperties &pair);

    void   compute(ContactBatch &batch, double dt) const override;
    double contact_time(double impact_speed_m_s) const override;
    double stable_time_step(double impact_speed_m_s) const override;
    double damping_coefficient() const override { return alpha_; }
    double restitution() const override { return restitution_; }

    double normal_stiffness() const { return k_n_; } // k_n (N/m^{3/2})

  private:
    ContactPairProperties pair_;
    double                alpha_, restitution_;
    double                k_n_, c_n_, k_t_, mu_;
  };
} // namespace graindamp
