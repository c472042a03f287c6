#include "src/hertz_mindlin_contact.h"

#include "src/restitution.h"

#include <algorithm>
#include <cmath>

namespace graindamp
{
  HertzMindlinContact::HertzMindlinContact(const ContactPairProperties &pair)
    : pair_(pair)
  {
    alpha_ = pair.restitution > 0 ? hertz_tsuji_alpha_for_restitution(pair.restitution)
                                  : pair.damping_coefficient;
    restitution_ = pair.restitution > 0 ? pair.restitution : hertz_tsuji_restitution(alpha_);
    k_n_ = 4.0 / 3.0 * pair.effective_modulus_Pa * std::sqrt(pair.effective_radius_m);
    c_n_ = alpha_ * std::sqrt(pair.effective_mass_kg * k_n_);
    k_t_ = 8.0 * pair.effective_shear_modulus_Pa * std::sqrt(pair.effective_radius_m);
    mu_  = pair.friction_coefficient;
  }

  void HertzMindlinContact::compute(ContactBatch &b, const double dt) const
  {
    const std::size_t n = b.size;
    double *const __restrict nx = b.nx.data(), *const __restrict ny = b.ny.data(),
                  *const __restrict nz = b.nz.data();
    double *const __restrict vx = b.vx.data(), *const __restrict vy = b.vy.data(),
                  *const __restrict vz = b.vz.data();
    double *const __restrict hx = b.hx.data(), *const __restrict hy = b.hy.data(),
                  *const __restrict hz = b.hz.data(), *const __restrict he = b.he.data();
    double *const __restrict fx = b.fx.data(), *const __restrict fy = b.fy.data(),
                  *const __restrict fz = b.fz.data(), *const __restrict fe = b.f_elastic.data();
    double *const __restrict he_before = b.he_before.data();
    const double *const __restrict overlap = b.overlap.data();
    const double k_n = k_n_, c_n = c_n_, k_t = k_t_, mu = mu_;

    double elastic = 0, max_overlap = 0;
#pragma omp simd reduction(+ : elastic) reduction(max : max_overlap)
    for (std::size_t i = 0; i < n; ++i)
      {
        const double delta  = overlap[i];
        const double sqrt_d = std::sqrt(delta);
        const double quad_d = std::sqrt(sqrt_d); // delta^{1/4}
        const double vn     = vx[i] * nx[i] + vy[i] * ny[i] + vz[i] * nz[i];
        const double wtx = vx[i] - vn * nx[i], wty = vy[i] - vn * ny[i], wtz = vz[i] - vn * nz[i];

        // Normal: elastic Hertz part and Tsuji dashpot; the contact cannot pull.
        const double f_elastic = k_n * delta * sqrt_d;
        const double damping   = c_n * quad_d;
        const double f_normal  = std::max(0.0, f_elastic - damping * vn);

        // Tangential spring: turn the history into the current contact plane (keeping
        // its length), then stretch it by the tangential displacement of this step.
        const double xn  = hx[i] * nx[i] + hy[i] * ny[i] + hz[i] * nz[i];
        double       px  = hx[i] - xn * nx[i], py = hy[i] - xn * ny[i], pz = hz[i] - xn * nz[i];
        const double old2 = hx[i] * hx[i] + hy[i] * hy[i] + hz[i] * hz[i];
        const double new2 = px * px + py * py + pz * pz;
        const double keep = new2 > 0 ? std::sqrt(old2 / new2) : 0.0;
        px = px * keep + wtx * dt;
        py = py * keep + wty * dt;
        pz = pz * keep + wtz * dt;

        const double stiffness = k_t * sqrt_d;
        double       ftx = -stiffness * px - damping * wtx;
        double       fty = -stiffness * py - damping * wty;
        double       ftz = -stiffness * pz - damping * wtz;
        // Coulomb: above mu F_n the contact slides at mu F_n and the spring holds that force.
        const double limit = mu * f_normal;
        const double ft2   = ftx * ftx + fty * fty + ftz * ftz;
        const bool   slide = ft2 > limit * limit;
        const double scale = slide ? limit / std::sqrt(ft2) : 1.0;
        ftx *= scale, fty *= scale, ftz *= scale;
        px = slide ? -ftx / stiffness : px;
        py = slide ? -fty / stiffness : py;
        pz = slide ? -ftz / stiffness : pz;

        // Stored energy: 2/5 k_n delta^{5/2} in the normal spring, 1/2 k_t sqrt(delta)
        // |xi|^2 in the tangential one.
        const double stored_t = 0.5 * stiffness * (px * px + py * py + pz * pz);
        elastic += 0.4 * f_elastic * delta + stored_t;
        max_overlap = std::max(max_overlap, delta);

        he_before[i] = he[i];
        hx[i] = px, hy[i] = py, hz[i] = pz, he[i] = stored_t;
        fe[i] = f_elastic;
        fx[i] = f_normal * nx[i] + ftx;
        fy[i] = f_normal * ny[i] + fty;
        fz[i] = f_normal * nz[i] + ftz;
      }
    b.elastic_energy_J = elastic;
    b.max_overlap_m    = max_overlap;
  }

  double HertzMindlinContact::contact_time(const double v) const
  {
    const double m = pair_.effective_mass_kg, R = pair_.effective_radius_m,
                 E = pair_.effective_modulus_Pa;
    return 2.868 * std::pow(m * m / (R * E * E * v), 0.2);
  }

  // The explicit (leapfrog) step is stable below 2/omega (sqrt(1+zeta^2) - zeta) for an
  // oscillator of frequency omega and damping ratio zeta. The stiffest moment of an impact
  // at speed v is the largest overlap delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^{2/5};
  // there the normal mode has stiffness 3/2 k_n sqrt(delta_max) and mass m*, the tangential
  // mode stiffness k_t sqrt(delta_max) and mass 2/7 m* (the contact point of a sphere that
  // also rolls). The smaller of the two limits is returned.
  double HertzMindlinContact::stable_time_step(const double v) const
  {
    const double m = pair_.effective_mass_kg;
    const double delta_max =
      std::pow(15.0 * m * v * v /
                 (16.0 * pair_.effective_modulus_Pa * std::sqrt(pair_.effective_radius_m)),
               0.4);
    const double damping = c_n_ * std::pow(delta_max, 0.25);
    auto         limit   = [&](const double stiffness, const double mass) {
      const double omega = std::sqrt(stiffness / mass);
      const double zeta  = damping / (2.0 * std::sqrt(stiffness * mass));
      return 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
    };
    const double normal     = limit(1.5 * k_n_ * std::sqrt(delta_max), m);
    const double tangential = mu_ > 0 ? limit(k_t_ * std::sqrt(delta_max), 2.0 / 7.0 * m) : normal;
    return std::min(normal, tangential);
  }

  GRAINDAMP_REGISTER_CONTACT_LAW(HertzMindlinContact, "hertz-mindlin",
                                 "Hertz normal with Tsuji damping, Mindlin tangential with "
                                 "Coulomb friction")
} // namespace graindamp
