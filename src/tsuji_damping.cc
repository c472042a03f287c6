#include "src/tsuji_damping.h"

#include "src/restitution.h"

#include <cmath>

namespace graindamp
{
  TsujiDamping::TsujiDamping(const ContactPairProperties &pair)
  {
    alpha_ = pair.restitution > 0 ? hertz_tsuji_alpha_for_restitution(pair.restitution)
                                  : pair.damping_coefficient;
    restitution_ = pair.restitution > 0 ? pair.restitution : hertz_tsuji_restitution(alpha_);
    const double k_n = 4.0 / 3.0 * pair.effective_modulus_Pa * std::sqrt(pair.effective_radius_m);
    c_               = alpha_ * std::sqrt(pair.effective_mass_kg * k_n);
  }

  void TsujiDamping::compute(ContactBatch &b) const
  {
    const std::size_t n = b.size;
    const double *const __restrict root = b.root_overlap.data();
    double *const __restrict       damping = b.damping.data();
    const double                   c = c_;
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i)
      damping[i] = c * std::sqrt(root[i]); // c delta^{1/4}
  }

  double TsujiDamping::coefficient(const double delta) const
  {
    return c_ * std::pow(delta, 0.25);
  }

  GRAINDAMP_REGISTER_CONTACT_PART(NormalDampingRegistry, TsujiDamping, "tsuji",
                                  "Tsuji, F_d = -alpha sqrt(m* k_n) delta^{1/4} d(delta)/dt")
} // namespace graindamp
