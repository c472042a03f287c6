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

  namespace
  {
    // The harmonic mean 2ab/(a+b); 0 where either is 0.
    double
    harmonic_mean(const double a, const double b)
    {
      return a > 0 && b > 0 ? 2 * a * b / (a + b) : 0.0;
    }

    // c of every contact alike, or of each contact's kind and bodies.
    struct OneDashpot
    {
      double c;
      double
      operator()(std::size_t) const
      {
        return c;
      }
    };
    struct DashpotPerContact
    {
      const double *c_per_root_mass_radius;
      const int    *kind;
      const double *mass, *root_radius;
      double
      operator()(const std::size_t i) const
      {
        return c_per_root_mass_radius[kind[i]] * std::sqrt(mass[i] * root_radius[i]);
      }
    };

    template <class Dashpot>
    void
    dashpots(ContactBatch &b, const ContactRange range, const Dashpot c)
    {
      const double *const __restrict root = b.root_overlap.data();
      double *const __restrict damping    = b.damping.data();
#pragma omp simd
      for (std::size_t i = range.begin; i < range.end; ++i)
        damping[i] = c(i) * std::sqrt(root[i]); // c delta^{1/4}
    }
  } // namespace

  TsujiDamping::Coefficients
  TsujiDamping::Coefficients::parse_pair(const ParameterSection &own,
                                         const Coefficients     &a,
                                         const Coefficients     &b)
  {
    const Coefficients parsed = parse_parameters(own);
    Coefficients       pair   = mix(a, b);
    if (own.was_set("Damping coefficient"))
      pair.damping_pp = parsed.damping_pp;
    if (own.was_set("Restitution"))
      pair.restitution_pp = parsed.restitution_pp;
    return pair;
  }

  TsujiDamping::Coefficients
  TsujiDamping::mix(const Coefficients &a, const Coefficients &b)
  {
    // Each species' alpha in use: from its restitution where it gives one.
    auto alpha = [](const Coefficients &c) {
      return c.restitution_pp > 0 ? hertz_tsuji_alpha_for_restitution(c.restitution_pp) :
                                    c.damping_pp;
    };
    Coefficients m;
    m.damping_pp = harmonic_mean(alpha(a), alpha(b));
    return m;
  }

  TsujiDamping::TsujiDamping(const ContactKinds &kinds)
  {
    for (std::size_t k = 0; k < kinds.size(); ++k)
      {
        const Coefficients          &coefficients = kinds.coefficients<TsujiDamping>(k);
        const ContactPairProperties &pair         = kinds.pairs[k];
        const bool   particles = pair.pair_type == ContactPairType::particle_particle;
        const double alpha = particles ? coefficients.damping_pp : coefficients.damping_boundary;
        const double restitution =
          particles ? coefficients.restitution_pp : coefficients.restitution_boundary;
        alpha_.push_back(restitution > 0 ? hertz_tsuji_alpha_for_restitution(restitution) : alpha);
        restitution_.push_back(restitution > 0 ? restitution :
                                                 hertz_tsuji_restitution(alpha_.back()));
        const double modulus = 4.0 / 3.0 * pair.effective_modulus_Pa;
        const double k_n     = modulus * std::sqrt(pair.effective_radius_m);
        c_.push_back(alpha_.back() * std::sqrt(pair.effective_mass_kg * k_n));
        c_per_root_mass_radius_.push_back(alpha_.back() * std::sqrt(modulus));
      }
  }

  void
  TsujiDamping::compute(ContactBatch &b, const ContactRange range) const
  {
    if (!b.pairing.active)
      return dashpots(b, range, OneDashpot{c_[0]});
    dashpots(b,
             range,
             DashpotPerContact{c_per_root_mass_radius_.data(),
                               b.pairing.kind.data(),
                               b.pairing.mass_kg.data(),
                               b.pairing.root_radius.data()});
  }

  double
  TsujiDamping::coefficient(const double delta, const std::size_t k) const
  {
    return c_[k] * std::pow(delta, 0.25);
  }

  GRAINDAMP_REGISTER_CONTACT_PART(NormalDampingRegistry,
                                  TsujiDamping,
                                  "tsuji",
                                  "Tsuji",
                                  "Tsuji, F_d = -alpha sqrt(m* k_n) delta^{1/4} d(delta)/dt "
                                  "(coefficients in Particles/Tsuji)")
} // namespace graindamp
