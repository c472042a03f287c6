// Hertz's normal force between elastic spheres (Johnson, Contact Mechanics, ch. 4):
//     F = k_n delta^{3/2},   k_n = 4/3 E* sqrt(R*),   stored energy 2/5 F delta.
#pragma once

#include "src/dem/contact/contact_parts.h"

#include <vector>

namespace graindamp
{
  class HertzNormalForce : public NormalForce
  {
  public:
    using Coefficients = NoCoefficients; // E*, R* are the pair's

    explicit HertzNormalForce(const ContactKinds &kinds);

    double
    compute(ContactBatch &batch, ContactRange range) const override;
    double
    stiffness(double overlap_m, std::size_t k) const override;
    double
    peak_overlap(double impact_speed_m_s, std::size_t k) const override;
    double
    contact_time(double impact_speed_m_s, std::size_t k) const override;

  private:
    std::vector<ContactPairProperties> pairs_;
    // Per kind: 4/3 E* (Pa), and k_n at the kind's R* (N/m^{3/2}).
    std::vector<double> modulus_, k_n_;
  };
} // namespace graindamp
