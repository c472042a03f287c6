#include "src/dem/contact/rolling_resistance.h"

#include <cmath>

namespace graindamp
{
  void
  RollingResistance::Coefficients::declare_parameters(const ParameterSection &own)
  {
    ResistanceCoefficients::declare(own,
                                    "Rolling",
                                    "the rolling force is at most mu_r F_n, the torque "
                                    "mu_r F_n R*");
  }

  RollingResistance::Coefficients
  RollingResistance::Coefficients::parse_parameters(const ParameterSection &own)
  {
    return {ResistanceCoefficients::parse(own)};
  }

  namespace
  {
    // The steps of the header, one contact per iteration, without branches.
    template <class Constants>
    double
    rolling_torques(ContactBatch &b, const ContactRange range, const double dt, const Constants k)
    {
      const double *const __restrict nx = b.nx.data(), *const __restrict ny = b.ny.data(),
                                     *const __restrict nz = b.nz.data();
      const double *const __restrict wx                   = b.rotation.spin_x.data(),
                                     *const __restrict wy = b.rotation.spin_y.data(),
                                     *const __restrict wz = b.rotation.spin_z.data();
      const double *const __restrict root                 = b.root_overlap.data(),
                                     *const __restrict c  = b.damping.data(),
                                     *const __restrict fn = b.f_normal.data();
      double *const __restrict hx                         = b.rotation.roll_x.data(),
                               *const __restrict hy       = b.rotation.roll_y.data(),
                               *const __restrict hz       = b.rotation.roll_z.data(),
                               *const __restrict he       = b.rotation.roll_energy.data();
      double *const __restrict mx                         = b.rotation.torque_x.data(),
                               *const __restrict my       = b.rotation.torque_y.data(),
                               *const __restrict mz       = b.rotation.torque_z.data();
      double stored                                       = 0;
#pragma omp simd reduction(+ : stored)
      for (std::size_t i = range.begin; i < range.end; ++i)
        {
          // The rolling velocity R* (w_rel x n), in the contact plane.
          const double vx        = k.radius(i) * (wy[i] * nz[i] - wz[i] * ny[i]);
          const double vy        = k.radius(i) * (wz[i] * nx[i] - wx[i] * nz[i]);
          const double vz        = k.radius(i) * (wx[i] * ny[i] - wy[i] * nx[i]);
          const double stiffness = k.spring(i) * k.root_radius(i) * root[i];
          const double dashpot   = k.damping_ratio(i) * c[i];

          // The history in the current contact plane at the length that keeps its energy,
          // stretched by this step's rolling displacement.
          const double xn = hx[i] * nx[i] + hy[i] * ny[i] + hz[i] * nz[i];
          double       px = hx[i] - xn * nx[i], py = hy[i] - xn * ny[i], pz = hz[i] - xn * nz[i];
          const double length2 = px * px + py * py + pz * pz;
          const double keep    = length2 > 0 ? std::sqrt(2.0 * he[i] / (stiffness * length2)) : 0.0;
          px = px * keep + vx * dt, py = py * keep + vy * dt, pz = pz * keep + vz * dt;

          // The trial force, then the Coulomb limit on spring and dashpot alike.
          double fx = -stiffness * px - dashpot * vx, fy = -stiffness * py - dashpot * vy,
                 fz          = -stiffness * pz - dashpot * vz;
          const double limit = k.mu(i) * fn[i], f2 = fx * fx + fy * fy + fz * fz;
          const double scale = f2 > limit * limit ? limit / std::sqrt(f2) : 1.0;
          fx *= scale, fy *= scale, fz *= scale;
          px *= scale, py *= scale, pz *= scale;

          const double energy = 0.5 * stiffness * (px * px + py * py + pz * pz);
          stored += energy;
          hx[i] = px, hy[i] = py, hz[i] = pz, he[i] = energy;
          // R* n x F_r on the first body.
          mx[i] += k.radius(i) * (ny[i] * fz - nz[i] * fy);
          my[i] += k.radius(i) * (nz[i] * fx - nx[i] * fz);
          mz[i] += k.radius(i) * (nx[i] * fy - ny[i] * fx);
        }
      return stored;
    }
  } // namespace

  RollingResistance::RollingResistance(const ContactKinds &kinds)
    : tables_(ResistanceTables::of<RollingResistance>(kinds, 8.0)) // k_t = 8 G* sqrt(R* delta)
  {}

  double
  RollingResistance::compute(ContactBatch &b, const ContactRange range, const double dt) const
  {
    return with_resistance_constants(b, tables_, [&](const auto k) {
      return rolling_torques(b, range, dt, k);
    });
  }

  double
  RollingResistance::angular_stiffness(const double delta, const std::size_t k) const
  {
    const ResistanceTables &t = tables_;
    return t.mu[k] > 0 ?
             t.radius_m[k] * t.radius_m[k] * (t.spring[k] * t.root_radius[k]) * std::sqrt(delta) :
             0.0;
  }

  double
  RollingResistance::angular_damping(double, const double dashpot, const std::size_t k) const
  {
    const ResistanceTables &t = tables_;
    return t.mu[k] > 0 ? t.radius_m[k] * t.radius_m[k] * t.damping_ratio[k] * dashpot : 0.0;
  }
} // namespace graindamp
