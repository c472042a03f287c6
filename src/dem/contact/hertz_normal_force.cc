#include "src/dem/contact/hertz_normal_force.h"

#include <cmath>

namespace graindamp
{
  namespace
  {
    // k_n of every contact alike, or of each contact's kind and R*.
    struct OneStiffness
    {
      double k_n;
      double
      operator()(std::size_t) const
      {
        return k_n;
      }
    };
    struct StiffnessPerContact
    {
      const double *modulus;
      const int    *kind;
      const double *root_radius;
      double
      operator()(const std::size_t i) const
      {
        return modulus[kind[i]] * root_radius[i];
      }
    };

    template <class Stiffness>
    double
    elastic_forces(ContactBatch &b, const ContactRange range, const Stiffness k_n)
    {
      const double *const __restrict overlap = b.overlap.data();
      double *const __restrict root          = b.root_overlap.data(), *const __restrict fe =
                                                               b.f_elastic.data();
      double stored = 0;
#pragma omp simd reduction(+ : stored)
      for (std::size_t i = range.begin; i < range.end; ++i)
        {
          const double delta = overlap[i], sqrt_d = std::sqrt(delta);
          root[i] = sqrt_d;
          fe[i]   = k_n(i) * delta * sqrt_d;
          stored += 0.4 * fe[i] * delta;
        }
      return stored;
    }
  } // namespace

  HertzNormalForce::HertzNormalForce(const ContactKinds &kinds)
    : pairs_(kinds.pairs)
  {
    for (const ContactPairProperties &pair : pairs_)
      {
        modulus_.push_back(4.0 / 3.0 * pair.effective_modulus_Pa);
        k_n_.push_back(modulus_.back() * std::sqrt(pair.effective_radius_m));
      }
  }

  double
  HertzNormalForce::compute(ContactBatch &b, const ContactRange range) const
  {
    if (!b.pairing.active)
      return elastic_forces(b, range, OneStiffness{k_n_[0]});
    return elastic_forces(b,
                          range,
                          StiffnessPerContact{modulus_.data(),
                                              b.pairing.kind.data(),
                                              b.pairing.root_radius.data()});
  }

  double
  HertzNormalForce::stiffness(const double delta, const std::size_t k) const
  {
    return 1.5 * k_n_[k] * std::sqrt(delta);
  }

  // The elastic impact of two bodies closing at v: delta_max from m* v^2/2 = 2/5 k_n delta^{5/2},
  // and t_c = 2.868 (m*^2 / (R* E*^2 v))^{1/5}.
  double
  HertzNormalForce::peak_overlap(const double v, const std::size_t k) const
  {
    return std::pow(1.25 * pairs_[k].effective_mass_kg * v * v / k_n_[k], 0.4);
  }

  double
  HertzNormalForce::contact_time(const double v, const std::size_t k) const
  {
    const double m = pairs_[k].effective_mass_kg, R = pairs_[k].effective_radius_m,
                 E = pairs_[k].effective_modulus_Pa;
    return 2.868 * std::pow(m * m / (R * E * E * v), 0.2);
  }

  GRAINDAMP_REGISTER_CONTACT_PART(NormalForceRegistry,
                                  HertzNormalForce,
                                  "hertz",
                                  "",
                                  "Hertz, F = 4/3 E* sqrt(R*) delta^{3/2}")
} // namespace graindamp
