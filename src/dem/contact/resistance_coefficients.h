// The coefficients that rolling and twisting resistance share (Particles/Rolling,
// Particles/Twisting): a Coulomb friction coefficient for each pair type, 0 turning the
// resistance off, and the spring's stiffness and the dashpot's coefficient as ratios to
// those the resistance scales by (the tangential spring's k_t and the normal dashpot's c).
#pragma once

#include "src/dem/contact/contact_batch.h"

#include <string>

namespace graindamp
{
  class ParameterSection;

  struct ResistanceCoefficients
  {
    double friction_pp = 0, friction_boundary = 0; // 0: off
    double stiffness_ratio = 1, damping_ratio = 1;

    // The friction coefficient of a pair type.
    double
    friction(const ContactPairType pair_type) const
    {
      return pair_type == ContactPairType::particle_particle ? friction_pp : friction_boundary;
    }
    // `what` names the resistance, `limit` says what its friction coefficient limits.
    static void
    declare(const ParameterSection &own, const std::string &what, const std::string &limit);
    // The plate's coefficient, unless set, is the particles'.
    static ResistanceCoefficients
    parse(const ParameterSection &own);
    // An unlike pair's (Particles/Pair a-b/...): those set in `own`, the rest mixed from
    // species a's and b's: the geometric mean of the friction coefficients, the mean of
    // the ratios.
    static ResistanceCoefficients
    parse_pair(const ParameterSection       &own,
               const ResistanceCoefficients &a,
               const ResistanceCoefficients &b);
  };
} // namespace graindamp
