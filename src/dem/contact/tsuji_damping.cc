#include "src/dem/contact/tsuji_damping.h"

#include "src/base/errors.h"
#include "src/base/parameters.h"
#include "src/base/text.h"
#include "src/dem/contact/restitution.h"

#include <cmath>

namespace graindamp
{
  namespace
  {
    // The damping coefficients' bound: alpha = 100 leaves a restitution of 1.25e-4 (an
    // impact that stops dead).
    constexpr double largest_alpha = 100;
  } // namespace

  void
  TsujiDamping::Coefficients::declare_parameters(const ParameterSection &own)
  {
    const Coefficients d;
    own.declare("Damping coefficient",
                format_number(d.damping_pp),
                ValueSpec::non_negative("", largest_alpha),
                "Tsuji damping coefficient alpha of particle-particle contacts (Eqs. 6-7).");
    own.declare("Plate damping coefficient",
                format_number(d.damping_boundary),
                ValueSpec::non_negative("", largest_alpha),
                "Tsuji damping coefficient alpha of particle-plate and particle-wall contacts.");
    own.declare("Restitution",
                format_number(d.restitution_pp),
                ValueSpec::real(0, 1, ""),
                "If > 0, replaces Damping coefficient: alpha is derived so that a "
                "particle-particle impact has this restitution.");
    own.declare("Plate restitution",
                format_number(d.restitution_boundary),
                ValueSpec::real(0, 1, ""),
                "If > 0, replaces Plate damping coefficient in the same way.");
  }

  TsujiDamping::Coefficients
  TsujiDamping::Coefficients::parse_parameters(const ParameterSection &own)
  {
    Coefficients c;
    c.damping_pp           = own.get_double("Damping coefficient");
    c.damping_boundary     = own.get_double("Plate damping coefficient");
    c.restitution_pp       = own.get_double("Restitution");
    c.restitution_boundary = own.get_double("Plate restitution");
    // A restitution reached only beyond the coefficients' bound (alpha = 100) has no alpha.
    const double lowest = hertz_tsuji_restitution(largest_alpha);
    for (const char *name : {"Restitution", "Plate restitution"})
      if (const double e = own.get_double(name); e > 0 && e < lowest)
        throw InputError(own.path(name),
                         format_number(e),
                         "0 (the damping coefficient instead) or a restitution in [" +
                           format_number(lowest) +
                           ", 1], the lowest that of alpha = " + format_number(largest_alpha));
    return c;
  }

  TsujiDamping::TsujiDamping(const Coefficients &coefficients, const ContactPairProperties &pair)
  {
    const bool   particles = pair.pair_type == ContactPairType::particle_particle;
    const double alpha     = particles ? coefficients.damping_pp : coefficients.damping_boundary;
    const double restitution =
      particles ? coefficients.restitution_pp : coefficients.restitution_boundary;
    alpha_           = restitution > 0 ? hertz_tsuji_alpha_for_restitution(restitution) : alpha;
    restitution_     = restitution > 0 ? restitution : hertz_tsuji_restitution(alpha_);
    const double k_n = 4.0 / 3.0 * pair.effective_modulus_Pa * std::sqrt(pair.effective_radius_m);
    c_               = alpha_ * std::sqrt(pair.effective_mass_kg * k_n);
  }

  void
  TsujiDamping::compute(ContactBatch &b, const ContactRange range) const
  {
    const double *const __restrict root = b.root_overlap.data();
    double *const __restrict damping    = b.damping.data();
    const double c                      = c_;
#pragma omp simd
    for (std::size_t i = range.begin; i < range.end; ++i)
      damping[i] = c * std::sqrt(root[i]); // c delta^{1/4}
  }

  double
  TsujiDamping::coefficient(const double delta) const
  {
    return c_ * std::pow(delta, 0.25);
  }

  GRAINDAMP_REGISTER_CONTACT_PART(NormalDampingRegistry,
                                  TsujiDamping,
                                  "tsuji",
                                  "Tsuji",
                                  "Tsuji, F_d = -alpha sqrt(m* k_n) delta^{1/4} d(delta)/dt "
                                  "(coefficients in Particles/Tsuji)")
} // namespace graindamp
