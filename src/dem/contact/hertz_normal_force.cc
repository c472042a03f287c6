#include "src/dem/contact/hertz_normal_force.h"

#include <cmath>

namespace graindamp
{
  HertzNormalForce::HertzNormalForce(const Coefficients &, const ContactPairProperties &pair)
    : pair_(pair)
    , k_n_(4.0 / 3.0 * pair.effective_modulus_Pa * std::sqrt(pair.effective_radius_m))
  {}

  double
  HertzNormalForce::compute(ContactBatch &b, const ContactRange range) const
  {
    const double *const __restrict overlap = b.overlap.data();
    double *const __restrict root          = b.root_overlap.data(), *const __restrict fe =
                                                             b.f_elastic.data();
    const double k_n    = k_n_;
    double       stored = 0;
#pragma omp simd reduction(+ : stored)
    for (std::size_t i = range.begin; i < range.end; ++i)
      {
        const double delta = overlap[i], sqrt_d = std::sqrt(delta);
        root[i] = sqrt_d;
        fe[i]   = k_n * delta * sqrt_d;
        stored += 0.4 * fe[i] * delta;
      }
    return stored;
  }

  double
  HertzNormalForce::stiffness(const double delta) const
  {
    return 1.5 * k_n_ * std::sqrt(delta);
  }

  // The elastic impact of two bodies closing at v: delta_max from m* v^2/2 = 2/5 k_n delta^{5/2},
  // and t_c = 2.868 (m*^2 / (R* E*^2 v))^{1/5}.
  double
  HertzNormalForce::peak_overlap(const double v) const
  {
    return std::pow(1.25 * pair_.effective_mass_kg * v * v / k_n_, 0.4);
  }

  double
  HertzNormalForce::contact_time(const double v) const
  {
    const double m = pair_.effective_mass_kg, R = pair_.effective_radius_m,
                 E = pair_.effective_modulus_Pa;
    return 2.868 * std::pow(m * m / (R * E * E * v), 0.2);
  }

  GRAINDAMP_REGISTER_CONTACT_PART(NormalForceRegistry,
                                  HertzNormalForce,
                                  "hertz",
                                  "",
                                  "Hertz, F = 4/3 E* sqrt(R*) delta^{3/2}")
} // namespace graindamp
