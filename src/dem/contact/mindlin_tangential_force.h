// Mindlin's tangential spring with its dashpot and the Coulomb limit (the paper's Eqs. 4-7):
//     F_t = -k_t(delta) xi - c v_t,   k_t(delta) = 8 G* sqrt(R* delta),   |F_t| <= mu F_n,
// xi the spring's displacement, kept per contact (with its stored energy
// E_t = 1/2 k_t |xi|^2) and turned into the contact plane each step; c is the normal
// dashpot's coefficient (the paper's Eq. 7).
//
// One step of a contact, from the history (xi, E_t) of the last step:
//
// 1. Turn and rescale. xi is projected onto the new contact plane, and its length is set so
//    that the spring keeps the energy it stored:
//        |xi|^2 = 2 E_t / k_t(delta_new).
//    The spring's stiffness grows with the contact radius a = sqrt(R* delta); a spring that
//    kept xi while delta changed would change its energy 1/2 k_t |xi|^2 with no work done
//    on it (the normal force has no term for it): loading a sheared contact would store
//    energy from nothing, unloading would lose it, and a cycle of normal and tangential
//    motion out of phase -- the vibration of a static pack -- would pump energy into the
//    tangential springs, so an inner particle crept. Kept at the same energy, the element
//    is passive: its energy changes only by the work done on it. In terms of the stiffness
//    this scales xi by sqrt(k_old/k_new) = (delta_old/delta_new)^{1/4} on loading and on
//    unloading; nothing but E_t is needed, since E_t = 1/2 k_old |xi_old|^2.
//    LAMMPS (pair granular, tangential mindlin/rescale; gran_sub_mod_tangential.cpp) keeps a
//    in the history and scales xi by a_new/a_old on unloading only: the energy then falls
//    with (a_new/a_old)^3 on unloading (the slipped annulus of Mindlin-Deresiewicz gives
//    its energy up) and still grows with a_new/a_old on loading. The rescale here is the
//    energy-conserving one, both ways, with the same per-contact state as before.
//
// 2. Stretch by the tangential displacement of the step: xi* = xi + v_t dt, and the trial
//    force F* = -k_t xi* - c v_t.
//
// 3. Coulomb. Above mu F_n the contact slides: F_t = s F*, s = mu F_n / |F*| < 1, and the
//    spring keeps the same share of its trial displacement, xi = s xi* (spring and dashpot
//    carry the Coulomb force in the proportion of their trial forces).
//
// Energy of a step (W the work done on the element, b = v_t dt, gamma = c/(k_t dt) >= 0):
//    sticking:  W - dE = 1/2 k_t |b|^2 + c |v_t|^2 dt >= 0;
//    sliding:   W - dE = 1/2 k_t [(1 - s^2)|xi*|^2 - 2(1 - s) xi*.b + (1 + 2 s gamma)|b|^2],
//               a quadratic form whose discriminant (1-s)[-2s - 2 s gamma (1+s)] is <= 0,
//               so W - dE >= 0 for every 0 <= s <= 1.
// So the element dissipates at every step and stores exactly what it reports. (Holding the
// whole Coulomb force in the spring, xi = -F_t/k_t, stretches it beyond xi* when the
// dashpot pushes the contact over the limit -- at the start of every slip -- and stores
// energy that no work supplied; LAMMPS's xi = -(F_t + c v_t)/k_t reverses the spring when
// the dashpot alone exceeds the limit, with the same effect.)
#pragma once

#include "src/dem/contact/contact_parts.h"

namespace graindamp
{
  class MindlinTangentialForce : public TangentialForce
  {
  public:
    // Particles/Mindlin (before: Particles/Friction coefficient, still read with a note).
    struct Coefficients
    {
      double friction = 0.3; // Coulomb mu of every contact

      static void
      declare_parameters(const ParameterSection &own);
      static Coefficients
      parse_parameters(const ParameterSection &own);
    };

    MindlinTangentialForce(const Coefficients &coefficients, const ContactPairProperties &pair);

    double
    compute(ContactBatch &batch, double dt) const override;
    double
    stiffness(double overlap_m) const override;

  private:
    double k_t_; // N/m^{3/2}
    double mu_;
  };
} // namespace graindamp
