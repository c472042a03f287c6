#include "src/dem/contact/mindlin_tangential_force.h"

#include "src/base/parameters.h"
#include "src/base/text.h"

#include <cmath>

namespace graindamp
{
  void
  MindlinTangentialForce::Coefficients::declare_parameters(const ParameterSection &own)
  {
    own.declare("Friction coefficient",
                format_number(Coefficients().friction),
                ValueSpec::non_negative("", 10),
                "Coulomb friction coefficient mu of every contact.");
  }

  MindlinTangentialForce::Coefficients
  MindlinTangentialForce::Coefficients::parse_parameters(const ParameterSection &own)
  {
    Coefficients c;
    c.friction = own.get_double("Friction coefficient");
    return c;
  }

  MindlinTangentialForce::MindlinTangentialForce(const Coefficients          &coefficients,
                                                 const ContactPairProperties &pair)
    : k_t_(8.0 * pair.effective_shear_modulus_Pa * std::sqrt(pair.effective_radius_m))
    , mu_(coefficients.friction)
  {}

  // The steps of the header, one contact per iteration, without branches.
  double
  MindlinTangentialForce::compute(ContactBatch &b, const ContactRange range, const double dt) const
  {
    const double *const __restrict nx = b.nx.data(), *const __restrict ny = b.ny.data(),
                                   *const __restrict nz = b.nz.data();
    const double *const __restrict vx = b.vx.data(), *const __restrict vy = b.vy.data(),
                                   *const __restrict vz = b.vz.data();
    const double *const __restrict root                 = b.root_overlap.data(),
                                   *const __restrict c  = b.damping.data(),
                                   *const __restrict fn = b.f_normal.data();
    double *const __restrict hx = b.hx.data(), *const __restrict hy = b.hy.data(),
                             *const __restrict hz = b.hz.data(), *const __restrict he = b.he.data(),
                             *const __restrict he_before = b.he_before.data();
    double *const __restrict fx = b.fx.data(), *const __restrict fy = b.fy.data(),
                             *const __restrict fz = b.fz.data();
    const double k_t = k_t_, mu = mu_;
    double       stored = 0;
#pragma omp simd reduction(+ : stored)
    for (std::size_t i = range.begin; i < range.end; ++i)
      {
        // The tangential relative velocity.
        const double vn  = vx[i] * nx[i] + vy[i] * ny[i] + vz[i] * nz[i];
        const double wtx = vx[i] - vn * nx[i], wty = vy[i] - vn * ny[i], wtz = vz[i] - vn * nz[i];
        const double stiffness = k_t * root[i];

        // 1. The history in the current contact plane, at the length that keeps its
        //    energy at the current stiffness: |xi|^2 = 2 E_t / k_t(delta).
        const double xn = hx[i] * nx[i] + hy[i] * ny[i] + hz[i] * nz[i];
        double       px = hx[i] - xn * nx[i], py = hy[i] - xn * ny[i], pz = hz[i] - xn * nz[i];
        const double new2 = px * px + py * py + pz * pz;
        const double keep = new2 > 0 ? std::sqrt(2.0 * he[i] / (stiffness * new2)) : 0.0;
        // 2. Stretched by this step's tangential displacement.
        px = px * keep + wtx * dt;
        py = py * keep + wty * dt;
        pz = pz * keep + wtz * dt;

        double ftx = -stiffness * px - c[i] * wtx;
        double fty = -stiffness * py - c[i] * wty;
        double ftz = -stiffness * pz - c[i] * wtz;
        // 3. Coulomb: above mu F_n the contact slides at mu F_n; spring and dashpot keep
        //    their shares of the force.
        const double limit = mu * fn[i];
        const double ft2   = ftx * ftx + fty * fty + ftz * ftz;
        const double scale = ft2 > limit * limit ? limit / std::sqrt(ft2) : 1.0;
        ftx *= scale, fty *= scale, ftz *= scale;
        px *= scale, py *= scale, pz *= scale;

        const double spring_energy = 0.5 * stiffness * (px * px + py * py + pz * pz);
        stored += spring_energy;
        he_before[i] = he[i];
        hx[i] = px, hy[i] = py, hz[i] = pz, he[i] = spring_energy;
        fx[i] += ftx, fy[i] += fty, fz[i] += ftz;
      }
    return stored;
  }

  double
  MindlinTangentialForce::stiffness(const double delta) const
  {
    return mu_ > 0 ? k_t_ * std::sqrt(delta) : 0.0;
  }

  GRAINDAMP_REGISTER_CONTACT_PART(TangentialForceRegistry,
                                  MindlinTangentialForce,
                                  "mindlin",
                                  "Mindlin",
                                  "Mindlin spring 8 G* sqrt(R* delta) with history (rescaled to "
                                  "keep its energy when delta changes), the normal dashpot, and "
                                  "the Coulomb limit (coefficient in Particles/Mindlin)")
} // namespace graindamp
