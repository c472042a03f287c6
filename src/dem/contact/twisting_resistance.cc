#include "src/dem/contact/twisting_resistance.h"

#include <cmath>

namespace graindamp
{
  void
  TwistingResistance::Coefficients::declare_parameters(const ParameterSection &own)
  {
    ResistanceCoefficients::declare(own,
                                    "Twisting",
                                    "the twisting torque is at most 2/3 mu_tw a F_n, a the "
                                    "contact radius");
  }

  TwistingResistance::Coefficients
  TwistingResistance::Coefficients::parse_parameters(const ParameterSection &own)
  {
    return {ResistanceCoefficients::parse(own)};
  }

  namespace
  {
    // The steps of the header, one contact per iteration, without branches.
    template <class Constants>
    double
    twisting_torques(ContactBatch &b, const ContactRange range, const double dt, const Constants k)
    {
      const double *const __restrict nx = b.nx.data(), *const __restrict ny = b.ny.data(),
                                     *const __restrict nz = b.nz.data();
      const double *const __restrict wx                   = b.rotation.spin_x.data(),
                                     *const __restrict wy = b.rotation.spin_y.data(),
                                     *const __restrict wz = b.rotation.spin_z.data();
      const double *const __restrict root                 = b.root_overlap.data(),
                                     *const __restrict c  = b.damping.data(),
                                     *const __restrict fn = b.f_normal.data();
      double *const __restrict angle = b.rotation.twist_rad.data(), *const __restrict he =
                                                                      b.rotation.twist_energy
                                                                        .data();
      double *const __restrict mx                   = b.rotation.torque_x.data(),
                               *const __restrict my = b.rotation.torque_y.data(),
                               *const __restrict mz = b.rotation.torque_z.data();
      double stored                                 = 0;
#pragma omp simd reduction(+ : stored)
      for (std::size_t i = range.begin; i < range.end; ++i)
        {
          const double spin      = wx[i] * nx[i] + wy[i] * ny[i] + wz[i] * nz[i];
          const double a         = k.root_radius(i) * root[i]; // contact radius
          const double delta     = root[i] * root[i];
          const double stiffness = k.spring(i) * k.radius(i) * k.root_radius(i) * delta * root[i];
          const double dashpot   = 0.5 * k.damping_ratio(i) * c[i] * a * a;

          // The angle at the magnitude that keeps its energy, turned by this step's spin.
          const double before = angle[i];
          const double kept =
            before != 0 ? std::copysign(std::sqrt(2.0 * he[i] / stiffness), before) : 0.0;
          double psi = kept + spin * dt;

          double       torque = -stiffness * psi - dashpot * spin;
          const double limit  = 2.0 / 3.0 * k.mu(i) * a * fn[i];
          const double scale  = std::abs(torque) > limit ? limit / std::abs(torque) : 1.0;
          torque *= scale, psi *= scale;

          const double energy = 0.5 * stiffness * psi * psi;
          stored += energy;
          angle[i] = psi, he[i] = energy;
          mx[i] += torque * nx[i], my[i] += torque * ny[i], mz[i] += torque * nz[i];
        }
      return stored;
    }
  } // namespace

  // k_t a^2 / 2 = 8 G* a^3 / 2 = 4 G* R*^{3/2} delta^{3/2}
  TwistingResistance::TwistingResistance(const ContactKinds &kinds)
    : tables_(ResistanceTables::of<TwistingResistance>(kinds, 4.0))
  {}

  double
  TwistingResistance::compute(ContactBatch &b, const ContactRange range, const double dt) const
  {
    return with_resistance_constants(b, tables_, [&](const auto k) {
      return twisting_torques(b, range, dt, k);
    });
  }

  double
  TwistingResistance::angular_stiffness(const double delta, const std::size_t k) const
  {
    const ResistanceTables &t = tables_;
    return t.mu[k] > 0 ? t.spring[k] * t.radius_m[k] * t.root_radius[k] * delta * std::sqrt(delta) :
                         0.0;
  }

  double
  TwistingResistance::angular_damping(const double      delta,
                                      const double      dashpot,
                                      const std::size_t k) const
  {
    // 1/2 (ratio) c a^2, a^2 = R* delta.
    const ResistanceTables &t = tables_;
    return t.mu[k] > 0 ? 0.5 * t.damping_ratio[k] * dashpot * t.radius_m[k] * delta : 0.0;
  }
} // namespace graindamp
