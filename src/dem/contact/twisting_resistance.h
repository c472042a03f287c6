// Twisting resistance after Marshall (2009) (LAMMPS's `twisting marshall`): a torsional
// spring-dashpot on the relative spin about the normal with a Coulomb limit,
//     w_n = w_rel . n,   M_t = -k_tw psi - gamma_tw w_n,   |M_t| <= 2/3 mu_tw a F_n,
//     torque on the first body M_t n, on its partner the opposite,
// psi the twist angle (kept per contact with its energy E = 1/2 k_tw psi^2), a = sqrt(R* delta)
// the contact radius, k_tw = (stiffness ratio) k_t a^2 / 2 with Mindlin's k_t = 8 G* a and
// gamma_tw = (damping ratio) c a^2 / 2 with the normal dashpot's c: the torsion of the
// contact disc of radius a under the tangential spring and dashpot, whose full slip carries
// 2/3 mu a F_n. The steps and their energy are Mindlin's in one dimension
// (mindlin_tangential_force.h): rescale psi to keep its energy, add w_n dt, limit the trial
// torque, keep the spring's share. A sphere spinning on a flat at the limit stops after
// t = I w_0 / (2/3 mu_tw a F_n).
//
// Coefficients in Particles/Twisting (resistance_coefficients.h).
#pragma once

#include "src/dem/contact/contact_parts.h"
#include "src/dem/contact/resistance_coefficients.h"
#include "src/dem/contact/resistance_tables.h"

#include <vector>

namespace graindamp
{
  class TwistingResistance : public ContactTorque
  {
  public:
    struct Coefficients : ResistanceCoefficients
    {
      static void
      declare_parameters(const ParameterSection &own);
      static Coefficients
      parse_parameters(const ParameterSection &own);
    };

    explicit TwistingResistance(const ContactKinds &kinds);

    double
    compute(ContactBatch &batch, ContactRange range, double dt) const override;
    double
    angular_stiffness(double overlap_m, std::size_t k) const override;
    double
    angular_damping(double overlap_m, double dashpot_N_s_m, std::size_t k) const override;

  private:
    ResistanceTables tables_;
  };
} // namespace graindamp
