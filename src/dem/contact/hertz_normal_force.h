// Hertz's normal force between elastic spheres (Johnson, Contact Mechanics, ch. 4):
//     F = k_n delta^{3/2},   k_n = 4/3 E* sqrt(R*),   stored energy 2/5 F delta.
#pragma once

#include "src/dem/contact/contact_parts.h"

namespace graindamp
{
  class HertzNormalForce : public NormalForce
  {
  public:
    using Coefficients = NoCoefficients; // E*, R* are the pair's

    HertzNormalForce(const Coefficients &, const ContactPairProperties &pair);

    double
    compute(ContactBatch &batch, ContactRange range) const override;
    double
    stiffness(double overlap_m) const override;
    double
    peak_overlap(double impact_speed_m_s) const override;
    double
    contact_time(double impact_speed_m_s) const override;

  private:
    ContactPairProperties pair_;
    double                k_n_; // N/m^{3/2}
  };
} // namespace graindamp
