#include "src/dem/contact/contact_law.h"

#include "src/base/errors.h"
#include "src/base/parallel_blocks.h"
#include "src/base/resize_with_room.h"
#include "src/dem/contact/rolling_resistance.h"
#include "src/dem/contact/twisting_resistance.h"
#include "src/dem/dem_blocks.h"

#include <algorithm>
#include <cmath>

namespace graindamp
{
  void
  ContactBatch::resize(const std::size_t n)
  {
    if (n > nx.size())
      {
        // Room for a few contacts more at the next step, not twice the batch (std::vector's
        // resize would double it: reserve first).
        const std::size_t capacity = std::max<std::size_t>(64, capacity_with_room(n));
        for (auto *array : {&nx,
                            &ny,
                            &nz,
                            &overlap,
                            &vx,
                            &vy,
                            &vz,
                            &hx,
                            &hy,
                            &hz,
                            &he,
                            &he_before,
                            &fx,
                            &fy,
                            &fz,
                            &f_elastic,
                            &root_overlap,
                            &damping,
                            &f_normal})
          array->reserve(capacity), array->resize(capacity);
      }
    if (resists_rotation && rotation.spin_x.size() < nx.size())
      rotation.reserve(nx.size());
    if (pairing.active && pairing.kind.size() < nx.size())
      pairing.reserve(nx.size());
    size = n;
  }

  void
  ContactPairing::reserve(const std::size_t capacity)
  {
    kind.reserve(capacity), kind.resize(capacity);
    for (auto *array : {&radius_m, &root_radius, &mass_kg})
      array->reserve(capacity), array->resize(capacity);
  }

  void
  ContactRotation::reserve(const std::size_t capacity)
  {
    for (auto *array : {&spin_x,
                        &spin_y,
                        &spin_z,
                        &torque_x,
                        &torque_y,
                        &torque_z,
                        &roll_x,
                        &roll_y,
                        &roll_z,
                        &roll_energy,
                        &twist_rad,
                        &twist_energy,
                        &torque_energy_before})
      array->reserve(capacity), array->resize(capacity);
  }

  std::size_t
  ContactBatch::push()
  {
    resize(size + 1);
    return size - 1;
  }

  namespace
  {
    template <class Registry>
    auto
    create(const std::string &name, const std::string &parameter, const ContactKinds &kinds)
    {
      return Registry::instance().find(name, parameter).create(kinds);
    }

    // A rolling or twisting resistance, or null where its friction coefficient is 0 for
    // every kind.
    template <class Part>
    std::unique_ptr<ContactTorque>
    create_torque(const ContactKinds &kinds)
    {
      for (std::size_t k = 0; k < kinds.size(); ++k)
        if (kinds.coefficients<Part>(k).friction(kinds.pairs[k].pair_type) > 0)
          return std::make_unique<Part>(kinds);
      return nullptr;
    }
  } // namespace

  ContactLaw::ContactLaw(const ContactKinds &kinds)
    : kinds_(kinds)
    , normal_(
        create<NormalForceRegistry>(kinds.models[0].normal_force, "Particles/Normal force", kinds))
    , damping_(create<NormalDampingRegistry>(kinds.models[0].normal_damping,
                                             "Particles/Normal damping",
                                             kinds))
    , tangential_(create<TangentialForceRegistry>(kinds.models[0].tangential_force,
                                                  "Particles/Tangential force",
                                                  kinds))
    , rolling_(create_torque<RollingResistance>(kinds))
    , twisting_(create_torque<TwistingResistance>(kinds))
  {
    const ContactModel &m      = kinds.models[0];
    const std::string   needed = damping_->requires_normal_force();
    if (!needed.empty() && needed != m.normal_force)
      throw InputError("Particles/Normal damping",
                       m.normal_damping,
                       "a damping defined for Particles/Normal force = " + m.normal_force + " (" +
                         m.normal_damping + " is defined for " + needed + ")");
  }

  namespace
  {
    // What the law sums over a block of contacts.
    struct LawSums
    {
      double normal_energy_J = 0, tangential_energy_J = 0, torque_energy_J = 0;
      double max_overlap_m = 0;
      LawSums &
      operator+=(const LawSums &block)
      {
        normal_energy_J += block.normal_energy_J;
        tangential_energy_J += block.tangential_energy_J;
        torque_energy_J += block.torque_energy_J;
        max_overlap_m = std::max(max_overlap_m, block.max_overlap_m);
        return *this;
      }
    };

    // The parts of the law on the contacts of `range`, in turn.
    LawSums
    compute_block(const NormalForce     &normal,
                  const NormalDamping   &damping,
                  const TangentialForce &tangential,
                  ContactBatch          &b,
                  const ContactRange     range,
                  const double           dt)
    {
      LawSums sums;
      sums.normal_energy_J = normal.compute(b, range);
      damping.compute(b, range);

      // The normal force: elastic part and dashpot along n; the contact cannot pull.
      const double *const __restrict nx = b.nx.data(), *const __restrict ny = b.ny.data(),
                                     *const __restrict nz = b.nz.data();
      const double *const __restrict vx = b.vx.data(), *const __restrict vy = b.vy.data(),
                                     *const __restrict vz      = b.vz.data();
      const double *const __restrict fe                        = b.f_elastic.data(),
                                     *const __restrict c       = b.damping.data(),
                                     *const __restrict overlap = b.overlap.data();
      double *const __restrict fn = b.f_normal.data(), *const __restrict fx = b.fx.data(),
                               *const __restrict fy = b.fy.data(),
                               *const __restrict fz = b.fz.data();
      double max_overlap                            = 0;
#pragma omp simd reduction(max : max_overlap)
      for (std::size_t i = range.begin; i < range.end; ++i)
        {
          const double vn = vx[i] * nx[i] + vy[i] * ny[i] + vz[i] * nz[i];
          fn[i]           = std::max(0.0, fe[i] - c[i] * vn);
          fx[i] = fn[i] * nx[i], fy[i] = fn[i] * ny[i], fz[i] = fn[i] * nz[i];
          max_overlap = std::max(max_overlap, overlap[i]);
        }

      sums.tangential_energy_J = tangential.compute(b, range, dt);
      sums.max_overlap_m       = max_overlap;
      return sums;
    }

    // The rolling and twisting torques of the contacts of `range` (either may be null).
    double
    compute_torques(const ContactTorque *rolling,
                    const ContactTorque *twisting,
                    ContactBatch        &b,
                    const ContactRange   range,
                    const double         dt)
    {
      for (std::size_t i = range.begin; i < range.end; ++i)
        {
          b.rotation.torque_energy_before[i] =
            b.rotation.roll_energy[i] + b.rotation.twist_energy[i];
          b.rotation.torque_x[i] = 0, b.rotation.torque_y[i] = 0, b.rotation.torque_z[i] = 0;
        }
      double stored = 0;
      for (const ContactTorque *part : {rolling, twisting})
        if (part)
          stored += part->compute(b, range, dt);
      return stored;
    }
  } // namespace

  void
  ContactLaw::compute(ContactBatch &b, const double dt, BlockWork *work) const
  {
    // Contact by contact, so block by block; the energies summed in the blocks' order.
    const LawSums sums = parallel::sum_blocks<LawSums>(
      b.size, dem_blocks::contacts, [&](const std::size_t begin, const std::size_t end) {
        if (work)
          work->before({begin, end});
        LawSums block = compute_block(*normal_, *damping_, *tangential_, b, {begin, end}, dt);
        if (b.resists_rotation)
          block.torque_energy_J =
            compute_torques(rolling_.get(), twisting_.get(), b, {begin, end}, dt);
        if (work)
          work->after({begin, end});
        return block;
      });
    b.elastic_energy_J = sums.normal_energy_J + sums.tangential_energy_J;
    if (b.resists_rotation)
      b.elastic_energy_J += sums.torque_energy_J;
    b.max_overlap_m = sums.max_overlap_m;
  }

  double
  ContactLaw::contact_time(const double v) const
  {
    double shortest = normal_->contact_time(v, 0);
    for (std::size_t k = 1; k < kinds_.size(); ++k)
      shortest = std::min(shortest, normal_->contact_time(v, k));
    return shortest;
  }

  double
  ContactLaw::peak_dashpot_N_s_m(const double v) const
  {
    double strongest = 0;
    for (std::size_t k = 0; k < kinds_.size(); ++k)
      strongest = std::max(strongest, damping_->coefficient(normal_->peak_overlap(v, k), k));
    return strongest;
  }

  double
  ContactLaw::stable_time_step(const double v) const
  {
    double step = stable_time_step(v, 0);
    for (std::size_t k = 1; k < kinds_.size(); ++k)
      step = std::min(step, stable_time_step(v, k));
    return step;
  }

  // The explicit (leapfrog) step is stable below 2/omega (sqrt(1+zeta^2) - zeta) for an
  // oscillator of frequency omega and damping ratio zeta. The stiffest moment of an impact
  // at speed v is its largest overlap: there the normal mode has the normal stiffness and
  // mass m*, the tangential mode the tangential stiffness and mass 2/7 m* (the contact
  // point of a sphere that also rolls), both with the normal dashpot; the relative rotation
  // under a rolling or twisting spring has its angular stiffness and dashpot and the pair's
  // I* = 2/5 m* r^2 (r = 2 R* for two equal spheres, R* on a flat). The smallest limit.
  double
  ContactLaw::stable_time_step(const double v, const std::size_t k) const
  {
    const ContactPairProperties &pair    = kinds_.pairs[k];
    const double                 m       = pair.effective_mass_kg;
    const double                 delta   = normal_->peak_overlap(v, k);
    const double                 damping = damping_->coefficient(delta, k);
    auto limit = [](const double stiffness, const double mass, const double dashpot) {
      const double omega = std::sqrt(stiffness / mass);
      const double zeta  = dashpot / (2.0 * std::sqrt(stiffness * mass));
      return 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
    };
    const double tangential = tangential_->stiffness(delta, k);
    double       step       = limit(normal_->stiffness(delta, k), m, damping);
    if (tangential > 0)
      step = std::min(step, limit(tangential, 2.0 / 7.0 * m, damping));
    const double r = pair.pair_type == ContactPairType::particle_particle ?
                       2 * pair.effective_radius_m :
                       pair.effective_radius_m;
    for (const ContactTorque *part : {rolling_.get(), twisting_.get()})
      if (part)
        step = std::min(step,
                        limit(part->angular_stiffness(delta, k),
                              0.4 * m * r * r,
                              part->angular_damping(delta, damping, k)));
    return step;
  }
} // namespace graindamp
