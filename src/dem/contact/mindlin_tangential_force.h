// Mindlin's tangential spring with its dashpot and the Coulomb limit (the paper's Eqs. 4-7):
//     F_t = -k_t(delta) xi - c v_t,   k_t(delta) = 8 G* sqrt(R* delta),   |F_t| <= mu F_n,
// xi the spring's displacement, kept per contact with its stored energy E_t = 1/2 k_t |xi|^2;
// c is the normal dashpot's coefficient (the paper's Eq. 7). One step of a contact:
//
// 1. Turn and rescale: xi is projected onto the new contact plane and its length set so that
//    the spring keeps the energy it stored, |xi|^2 = 2 E_t / k_t(delta_new): xi scales by
//    (delta_old/delta_new)^{1/4} on loading and on unloading. A spring that kept xi while
//    delta changed would change its energy with no work done on it (the normal force has no
//    term for it), and the out-of-phase normal and tangential motion of a vibrating pack
//    would pump energy into the springs. (LAMMPS's mindlin/rescale scales xi by a_new/a_old,
//    a = sqrt(R* delta), on unloading only: the energy falls with (a_new/a_old)^3 on
//    unloading and grows with a_new/a_old on loading.)
// 2. Stretch: xi* = xi + v_t dt, the trial force F* = -k_t xi* - c v_t.
// 3. Coulomb: above mu F_n the contact slides, F_t = s F*, s = mu F_n / |F*| < 1, and the
//    spring keeps the same share of its trial displacement, xi = s xi*.
//
// Energy of a step (W the work done on the element, b = v_t dt, gamma = c/(k_t dt) >= 0):
//    sticking:  W - dE = 1/2 k_t |b|^2 + c |v_t|^2 dt >= 0;
//    sliding:   W - dE = 1/2 k_t [(1 - s^2)|xi*|^2 - 2(1 - s) xi*.b + (1 + 2 s gamma)|b|^2],
//               a quadratic form with discriminant (1-s)[-2s - 2 s gamma (1+s)] <= 0.
// So the element dissipates at every step and stores exactly what it reports. Holding the
// whole Coulomb force in the spring, xi = -F_t/k_t, would stretch it beyond xi* when the
// dashpot pushes the contact over the limit, storing energy no work supplied (as LAMMPS's
// xi = -(F_t + c v_t)/k_t does, reversing it when the dashpot alone exceeds the limit).
#pragma once

#include "src/dem/contact/contact_parts.h"

#include <vector>

namespace graindamp
{
  class MindlinTangentialForce : public TangentialForce
  {
  public:
    // Particles/Mindlin (alias: Particles/Friction coefficient, read with a note).
    struct Coefficients
    {
      double friction = 0.3; // Coulomb mu of every contact

      static void
      declare_parameters(const ParameterSection &own);
      static Coefficients
      parse_parameters(const ParameterSection &own);
      static Coefficients
      parse_pair(const ParameterSection &own, const Coefficients &a, const Coefficients &b);
    };

    explicit MindlinTangentialForce(const ContactKinds &kinds);

    double
    compute(ContactBatch &batch, ContactRange range, double dt) const override;
    double
    stiffness(double overlap_m, std::size_t k) const override;

    // An unlike pair's friction coefficient: the geometric mean of its two species' (as
    // LAMMPS's pair granular mixes it).
    static Coefficients
    mix(const Coefficients &a, const Coefficients &b);

  private:
    // Per kind: k_t at the kind's R* (N/m^{3/2}), 8 G* (Pa), and mu.
    std::vector<double> k_t_, shear_, mu_;
  };
} // namespace graindamp
