// What rolling and twisting resistance take of each kind of contact (ResistanceTables), and
// the accessors their loops read it through: the one kind's values for a bed of one species
// and size, each contact's kind and R* otherwise (contact_kinds.h).
#pragma once

#include "src/dem/contact/contact_batch.h"
#include "src/dem/contact/contact_kinds.h"
#include "src/dem/contact/resistance_coefficients.h"

#include <cmath>
#include <vector>

namespace graindamp
{
  // Per kind of contact, what a rolling or twisting resistance takes: R*, sqrt(R*), its
  // spring's scale s = (stiffness ratio) spring_factor G* (rolling: k_r = s sqrt(R* delta);
  // twisting: k_tw = s (R* delta)^{3/2}), the damping ratio and the friction coefficient of
  // the kind's pair type.
  struct ResistanceTables
  {
    std::vector<double> radius_m, root_radius, spring, damping_ratio, mu;

    // Part's coefficients (a ResistanceCoefficients) of every kind.
    template <class Part>
    static ResistanceTables
    of(const ContactKinds &kinds, const double spring_factor)
    {
      ResistanceTables t;
      for (std::size_t k = 0; k < kinds.size(); ++k)
        {
          const ResistanceCoefficients &c    = kinds.coefficients<Part>(k);
          const ContactPairProperties  &pair = kinds.pairs[k];
          t.radius_m.push_back(pair.effective_radius_m);
          t.root_radius.push_back(std::sqrt(pair.effective_radius_m));
          t.spring.push_back(c.stiffness_ratio * spring_factor * pair.effective_shear_modulus_Pa);
          t.damping_ratio.push_back(c.damping_ratio);
          t.mu.push_back(c.friction(pair.pair_type));
        }
      return t;
    }
  };

  // The tables' values at contact i: the one kind's for every contact alike, or those of
  // each contact's kind and R* (ContactBatch::pairing).
  struct OneResistance
  {
    double r, rr, s, ratio, friction;
    double
    radius(std::size_t) const
    {
      return r;
    }
    double
    root_radius(std::size_t) const
    {
      return rr;
    }
    double
    spring(std::size_t) const
    {
      return s;
    }
    double
    damping_ratio(std::size_t) const
    {
      return ratio;
    }
    double
    mu(std::size_t) const
    {
      return friction;
    }
  };
  struct ResistancePerContact
  {
    const double *s, *ratio, *friction;
    const int    *kind;
    const double *r, *rr;
    double
    radius(const std::size_t i) const
    {
      return r[i];
    }
    double
    root_radius(const std::size_t i) const
    {
      return rr[i];
    }
    double
    spring(const std::size_t i) const
    {
      return s[kind[i]];
    }
    double
    damping_ratio(const std::size_t i) const
    {
      return ratio[kind[i]];
    }
    double
    mu(const std::size_t i) const
    {
      return friction[kind[i]];
    }
  };

  // f(constants) with the accessor that suits the batch.
  template <class F>
  double
  with_resistance_constants(const ContactBatch &b, const ResistanceTables &t, F &&f)
  {
    if (!b.pairing.active)
      return f(
        OneResistance{t.radius_m[0], t.root_radius[0], t.spring[0], t.damping_ratio[0], t.mu[0]});
    return f(ResistancePerContact{t.spring.data(),
                                  t.damping_ratio.data(),
                                  t.mu.data(),
                                  b.pairing.kind.data(),
                                  b.pairing.radius_m.data(),
                                  b.pairing.root_radius.data()});
  }
} // namespace graindamp
