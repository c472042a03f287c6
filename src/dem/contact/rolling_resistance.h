// Rolling resistance as a spring-dashpot on the relative rolling displacement with a Coulomb
// limit (LAMMPS's `rolling sds`; Luding 2008, Ai et al. 2011 type C):
//     v_r = R* (w_rel x n),   F_r = -k_r xi_r - gamma_r v_r,   |F_r| <= mu_r F_n,
//     torque on the first body R* n x F_r, on its partner the opposite,
// w_rel the relative angular velocity, xi_r the rolling spring's displacement (kept per
// contact with its energy E_r = 1/2 k_r |xi_r|^2), k_r = (stiffness ratio) k_t(delta) with
// Mindlin's k_t = 8 G* sqrt(R* delta), gamma_r = (damping ratio) c with the normal dashpot's c.
// The torque's power on the pair is F_r . v_r, so the steps are Mindlin's
// (mindlin_tangential_force.h) with v_r for the tangential velocity: turn and rescale xi_r to
// keep its energy, stretch it by v_r dt, limit the trial force, keep the spring's share; at
// every step the element dissipates (W - dE >= 0) and stores what it reports. A sphere
// rolling on a flat at the limit decelerates at 5/7 mu_r g.
//
// Coefficients in Particles/Rolling (resistance_coefficients.h).
#pragma once

#include "src/dem/contact/contact_parts.h"
#include "src/dem/contact/resistance_coefficients.h"
#include "src/dem/contact/resistance_tables.h"

#include <vector>

namespace graindamp
{
  class RollingResistance : public ContactTorque
  {
  public:
    struct Coefficients : ResistanceCoefficients
    {
      static void
      declare_parameters(const ParameterSection &own);
      static Coefficients
      parse_parameters(const ParameterSection &own);
    };

    explicit RollingResistance(const ContactKinds &kinds);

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
