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

  namespace
  {
    // k_t and mu of every contact alike, or of each contact's kind and R*.
    struct OneSpring
    {
      double k_t, friction;
      double
      stiffness(std::size_t) const
      {
        return k_t;
      }
      double
      mu(std::size_t) const
      {
        return friction;
      }
    };
    struct SpringPerContact
    {
      const double *shear, *friction;
      const int    *kind;
      const double *root_radius;
      double
      stiffness(const std::size_t i) const
      {
        return shear[kind[i]] * root_radius[i];
      }
      double
      mu(const std::size_t i) const
      {
        return friction[kind[i]];
      }
    };

    // The steps of the header, one contact per iteration, without branches.
    template <class Spring>
    double
    tangential_forces(ContactBatch &b, const ContactRange range, const double dt, const Spring k)
    {
      const double *const __restrict nx = b.nx.data(), *const __restrict ny = b.ny.data(),
                                     *const __restrict nz = b.nz.data();
      const double *const __restrict vx = b.vx.data(), *const __restrict vy = b.vy.data(),
                                     *const __restrict vz = b.vz.data();
      const double *const __restrict root                 = b.root_overlap.data(),
                                     *const __restrict c  = b.damping.data(),
                                     *const __restrict fn = b.f_normal.data();
      double *const __restrict hx = b.hx.data(), *const __restrict hy = b.hy.data(),
                               *const __restrict hz        = b.hz.data(),
                               *const __restrict he        = b.he.data(),
                               *const __restrict he_before = b.he_before.data();
      double *const __restrict fx = b.fx.data(), *const __restrict fy = b.fy.data(),
                               *const __restrict fz = b.fz.data();
      double stored                                 = 0;
#pragma omp simd reduction(+ : stored)
      for (std::size_t i = range.begin; i < range.end; ++i)
        {
          // The tangential relative velocity.
          const double vn  = vx[i] * nx[i] + vy[i] * ny[i] + vz[i] * nz[i];
          const double wtx = vx[i] - vn * nx[i], wty = vy[i] - vn * ny[i], wtz = vz[i] - vn * nz[i];
          const double stiffness = k.stiffness(i) * root[i];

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
          const double limit = k.mu(i) * fn[i];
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
  } // namespace

  MindlinTangentialForce::MindlinTangentialForce(const ContactKinds &kinds)
  {
    for (std::size_t k = 0; k < kinds.size(); ++k)
      {
        shear_.push_back(8.0 * kinds.pairs[k].effective_shear_modulus_Pa);
        k_t_.push_back(shear_.back() * std::sqrt(kinds.pairs[k].effective_radius_m));
        mu_.push_back(kinds.coefficients<MindlinTangentialForce>(k).friction);
      }
  }

  MindlinTangentialForce::Coefficients
  MindlinTangentialForce::Coefficients::parse_pair(const ParameterSection &own,
                                                   const Coefficients     &a,
                                                   const Coefficients     &b)
  {
    return own.was_set("Friction coefficient") ? parse_parameters(own) : mix(a, b);
  }

  MindlinTangentialForce::Coefficients
  MindlinTangentialForce::mix(const Coefficients &a, const Coefficients &b)
  {
    return {std::sqrt(a.friction * b.friction)};
  }

  double
  MindlinTangentialForce::compute(ContactBatch &b, const ContactRange range, const double dt) const
  {
    if (!b.pairing.active)
      return tangential_forces(b, range, dt, OneSpring{k_t_[0], mu_[0]});
    return tangential_forces(b,
                             range,
                             dt,
                             SpringPerContact{shear_.data(),
                                              mu_.data(),
                                              b.pairing.kind.data(),
                                              b.pairing.root_radius.data()});
  }

  double
  MindlinTangentialForce::stiffness(const double delta, const std::size_t k) const
  {
    return mu_[k] > 0 ? k_t_[k] * std::sqrt(delta) : 0.0;
  }

  GRAINDAMP_REGISTER_CONTACT_PART(TangentialForceRegistry,
                                  MindlinTangentialForce,
                                  "mindlin",
                                  "Mindlin",
                                  "Mindlin spring 8 G* sqrt(R* delta) with history (rescaled to "
                                  "keep its energy when delta changes), the normal dashpot, and "
                                  "the Coulomb limit (coefficient in Particles/Mindlin)")
} // namespace graindamp
