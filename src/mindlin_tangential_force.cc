#include "src/mindlin_tangential_force.h"

#include <cmath>

namespace graindamp
{
  MindlinTangentialForce::MindlinTangentialForce(const ContactPairProperties &pair)
    : k_t_(8.0 * pair.effective_shear_modulus_Pa * std::sqrt(pair.effective_radius_m))
    , mu_(pair.friction_coefficient)
  {}

  double MindlinTangentialForce::compute(ContactBatch &b, const double dt) const
  {
    const std::size_t n = b.size;
    const double *const __restrict nx = b.nx.data(), *const __restrict ny = b.ny.data(),
                                   *const __restrict nz = b.nz.data();
    const double *const __restrict vx = b.vx.data(), *const __restrict vy = b.vy.data(),
                                   *const __restrict vz = b.vz.data();
    const double *const __restrict root = b.root_overlap.data(), *const __restrict c = b.damping.data(),
                                   *const __restrict fn = b.f_normal.data();
    double *const __restrict hx = b.hx.data(), *const __restrict hy = b.hy.data(),
                  *const __restrict hz = b.hz.data(), *const __restrict he = b.he.data(),
                  *const __restrict he_before = b.he_before.data();
    double *const __restrict fx = b.fx.data(), *const __restrict fy = b.fy.data(),
                  *const __restrict fz = b.fz.data();
    const double k_t = k_t_, mu = mu_;
    double       stored = 0;
#pragma omp simd reduction(+ : stored)
    for (std::size_t i = 0; i < n; ++i)
      {
        // The tangential relative velocity.
        const double vn  = vx[i] * nx[i] + vy[i] * ny[i] + vz[i] * nz[i];
        const double wtx = vx[i] - vn * nx[i], wty = vy[i] - vn * ny[i], wtz = vz[i] - vn * nz[i];

        // Turn the history into the current contact plane (keeping its length), then
        // stretch it by the tangential displacement of this step.
        const double xn   = hx[i] * nx[i] + hy[i] * ny[i] + hz[i] * nz[i];
        double       px   = hx[i] - xn * nx[i], py = hy[i] - xn * ny[i], pz = hz[i] - xn * nz[i];
        const double old2 = hx[i] * hx[i] + hy[i] * hy[i] + hz[i] * hz[i];
        const double new2 = px * px + py * py + pz * pz;
        const double keep = new2 > 0 ? std::sqrt(old2 / new2) : 0.0;
        px = px * keep + wtx * dt;
        py = py * keep + wty * dt;
        pz = pz * keep + wtz * dt;

        const double stiffness = k_t * root[i];
        double       ftx = -stiffness * px - c[i] * wtx;
        double       fty = -stiffness * py - c[i] * wty;
        double       ftz = -stiffness * pz - c[i] * wtz;
        // Coulomb: above mu F_n the contact slides at mu F_n and the spring holds that force.
        const double limit = mu * fn[i];
        const double ft2   = ftx * ftx + fty * fty + ftz * ftz;
        const bool   slide = ft2 > limit * limit;
        const double scale = slide ? limit / std::sqrt(ft2) : 1.0;
        ftx *= scale, fty *= scale, ftz *= scale;
        px = slide ? -ftx / stiffness : px;
        py = slide ? -fty / stiffness : py;
        pz = slide ? -ftz / stiffness : pz;

        const double spring_energy = 0.5 * stiffness * (px * px + py * py + pz * pz);
        stored += spring_energy;
        he_before[i] = he[i];
        hx[i] = px, hy[i] = py, hz[i] = pz, he[i] = spring_energy;
        fx[i] += ftx, fy[i] += fty, fz[i] += ftz;
      }
    return stored;
  }

  double MindlinTangentialForce::stiffness(const double delta) const
  {
    return mu_ > 0 ? k_t_ * std::sqrt(delta) : 0.0;
  }

  GRAINDAMP_REGISTER_CONTACT_PART(TangentialForceRegistry, MindlinTangentialForce, "mindlin",
                                  "Mindlin spring 8 G* sqrt(R* delta) with history, the normal "
                                  "dashpot, and the Coulomb limit")
} // namespace graindamp
