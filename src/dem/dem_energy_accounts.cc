#include "src/dem/dem_energy_accounts.h"

#include "src/base/binary_io.h"
#include "src/base/parallel_blocks.h"
#include "src/dem/dem_blocks.h"

#include <type_traits>

namespace graindamp
{
  DemEnergyAccounts::DemEnergyAccounts(const double gravity_m_s2)
    : gravity_m_s2_(gravity_m_s2)
  {}

  void
  DemEnergyAccounts::start_at_rest(const ParticleArrays &p)
  {
    surface_track_.clear();
    for (std::size_t i = 0; i < p.size(); ++i)
      gravitational_J_ += p.mass[i] * gravity_m_s2_ * p.z[i];
    kicked_ = {0, gravitational_J_, 0};
  }

  void
  DemEnergyAccounts::start_moving(const ParticleArrays &p)
  {
    double kinetic = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      kinetic += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]) +
                 0.5 * p.inertia[i] * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
    kinetic_J_        = kinetic;
    kicked_.kinetic_J = kinetic;
  }

  void
  DemEnergyAccounts::book_lost_particle(const ParticleArrays &p, const std::size_t i)
  {
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    const double w2 = p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i];
    lost_J_ += 0.5 * p.mass[i] * v2 + 0.5 * p.inertia[i] * w2 + p.mass[i] * gravity_m_s2_ * p.z[i];
    ++lost_count_;
  }

  void
  DemEnergyAccounts::close_released_surface_contact(const std::size_t record, const double dt_s)
  {
    const SurfaceTrack &track = surface_track_[record];
    if (surface_work_rule_ == SurfaceWorkRule::between_levels && track.level == level_ - 1)
      surface_work_J_ += 0.5 * track.reaction_N * track.velocity_m_s * dt_s;
  }

  void
  DemEnergyAccounts::book_surface_work(const BoundaryContacts &contacts, const double dt_s)
  {
    // Between levels: the work of the step from the level before, where the contact stood
    // too, by the trapezoidal rule (R^{n-1} + R^n) / 2 (h^n - h^{n-1} - s . dx), h the
    // surface's height where the contact stands, dx the contact point's displacement and s
    // the mean of the slopes it read there: the surface's own motion (a particle that rolls
    // along a tilted surface does not move it; the normal force's horizontal part does the
    // work of the roll on the particle, by the same rule).
    const ContactBatch &b            = contacts.batch();
    double              surface_work = 0; // of the step just closed
    surface_track_now_.resize(b.size);
    for (std::size_t k = 0; k < b.size; ++k)
      {
        const double        fz     = b.fz[k];
        const int           record = contacts.record_before(k);
        const SurfaceTrack *track =
          record >= 0 ? &surface_track_[static_cast<std::size_t>(record)] : nullptr;
        const SurfaceSample &at       = contacts.surface(k);
        const double         velocity = contacts.surface_velocity_m_s(k);
        if (surface_work_rule_ == SurfaceWorkRule::between_levels)
          {
            if (track && track->level == level_ - 1)
              {
                const SurfaceSample &before = track->at;
                const double         moved  = at.height_m - before.height_m -
                                     0.5 * ((at.slope_x + before.slope_x) * (at.x_m - before.x_m) +
                                            (at.slope_y + before.slope_y) * (at.y_m - before.y_m));
                surface_work += 0.5 * (track->reaction_N - fz) * moved;
              }
            else
              // The step from the level without it: half the force over the surface's
              // motion there.
              surface_work += -0.5 * fz * velocity * dt_s;
          }
        surface_track_now_[k] = {-fz, velocity, at, level_};
      }
    surface_track_.swap(surface_track_now_);
    surface_work_J_ += surface_work;
  }

  namespace
  {
    // The centred velocities v^n = v^{n-1/2} + dt/2 F^n/m of the particles [begin, end),
    // into `c`, and their sums: sum w_m |v|^2, sum w_I |w|^2, sum w_m z and the settling
    // drag's power per unit rate. The weights w_m, w_I are 1 where the particles are alike
    // (the mass then multiplies the sums) and each particle's mass and inertia otherwise.
    template <class Mass, class Inertia, class MassWeight, class InertiaWeight>
    parallel::Sums<4>
    level_sums(const ParticleArrays     &p,
               const ParticleVelocities &estimate,
               ParticleVelocities       &c,
               const double              half_dt,
               const Mass                mass,
               const Inertia             inertia,
               const MassWeight          mass_weight,
               const InertiaWeight       inertia_weight,
               const std::size_t         begin,
               const std::size_t         end)
    {
      // The arrays' pointers are the block's own (restrict), so that the loop vectorises
      // on plain loads (through a captured reference, GCC gathers).
      const double *__restrict vx = p.vx.data(), *__restrict vy = p.vy.data(),
                               *__restrict vz = p.vz.data();
      const double *__restrict wx = p.wx.data(), *__restrict wy = p.wy.data(),
                               *__restrict wz = p.wz.data();
      const double *__restrict fx = p.fx.data(), *__restrict fy = p.fy.data(),
                               *__restrict fz = p.fz.data();
      const double *__restrict tx = p.tx.data(), *__restrict ty = p.ty.data(),
                               *__restrict tz = p.tz.data();
      const double *__restrict z              = p.z.data();
      const double *__restrict ex = estimate.vx.data(), *__restrict ey = estimate.vy.data(),
                               *__restrict ez = estimate.vz.data();
      const double *__restrict gx = estimate.wx.data(), *__restrict gy = estimate.wy.data(),
                               *__restrict gz = estimate.wz.data();
      double *__restrict cx = c.vx.data(), *__restrict cy = c.vy.data(),
                         *__restrict cz = c.vz.data();
      double *__restrict ox = c.wx.data(), *__restrict oy = c.wy.data(),
                         *__restrict oz = c.wz.data();
      double speed2 = 0, spin2 = 0, height = 0, drag_power = 0;
#pragma omp simd reduction(+ : speed2, spin2, height, drag_power)
      for (std::size_t i = begin; i < end; ++i)
        {
          const double a = half_dt / mass[i], b = half_dt / inertia[i];
          cx[i] = vx[i] + a * fx[i], cy[i] = vy[i] + a * fy[i], cz[i] = vz[i] + a * fz[i];
          ox[i] = wx[i] + b * tx[i], oy[i] = wy[i] + b * ty[i], oz[i] = wz[i] + b * tz[i];
          speed2 += mass_weight[i] * (cx[i] * cx[i] + cy[i] * cy[i] + cz[i] * cz[i]);
          spin2 += inertia_weight[i] * (ox[i] * ox[i] + oy[i] * oy[i] + oz[i] * oz[i]);
          height += mass_weight[i] * z[i];
          // The settling drag -c m e (e: the velocity estimate) over the centred velocity.
          drag_power += mass[i] * (ex[i] * cx[i] + ey[i] * cy[i] + ez[i] * cz[i]) +
                        inertia[i] * (gx[i] * ox[i] + gy[i] * oy[i] + gz[i] * oz[i]);
        }
      return parallel::Sums<4>{{speed2, spin2, height, drag_power}};
    }
  } // namespace

  void
  DemEnergyAccounts::account_level(const ParticleArrays     &p,
                                   const bool                alike,
                                   const ParticleVelocities &estimate,
                                   const double              drag_rate_1_s,
                                   const double              dt_s,
                                   const PairContacts       &pairs,
                                   const BoundaryContacts   &boundaries)
  {
    // The centred velocities at the level of the forces just computed: the kinetic energy
    // there, and the dissipation of the step about it.
    const std::size_t   n = p.size();
    ParticleVelocities &c = centred_;
    c.resize(n);
    const double half_dt = 0.5 * dt_s;
    // Where alike, one mass and inertia multiply the sums.
    const double mass    = alike && n > 0 ? p.mass[0] : 1.0,
                 inertia = alike && n > 0 ? p.inertia[0] : 1.0;
    const auto block_sums =
      [&p, &estimate, &c, half_dt, alike, mass, inertia](const std::size_t begin,
                                                         const std::size_t end) {
        if (alike)
          return level_sums(p,
                            estimate,
                            c,
                            half_dt,
                            SameForAll{mass},
                            SameForAll{inertia},
                            SameForAll{1.0},
                            SameForAll{1.0},
                            begin,
                            end);
        return level_sums(p,
                          estimate,
                          c,
                          half_dt,
                          p.mass.data(),
                          p.inertia.data(),
                          p.mass.data(),
                          p.inertia.data(),
                          begin,
                          end);
      };
    const parallel::Sums<4> sums =
      parallel::sum_blocks<parallel::Sums<4>>(n, dem_blocks::particles, block_sums);
    const double speed2 = sums[0], spin2 = sums[1], height = sums[2], drag_power = sums[3];
    kinetic_J_       = 0.5 * mass * speed2 + 0.5 * inertia * spin2;
    gravitational_J_ = mass * gravity_m_s2_ * height;
    step_dissipation_J_ =
      drag_rate_1_s * drag_power * dt_s + contact_dissipation_J(dt_s, p, pairs, boundaries);
    const ContactBatch &bd         = boundaries.batch();
    double              kick_power = 0;
    for (std::size_t k = 0; k < bd.size; ++k)
      kick_power -= bd.fz[k] * boundaries.surface_velocity_m_s(k);
    step_kick_work_J_ = kick_power * dt_s;
  }

  namespace
  {
    // The dissipation of contact k over the step, from the centred relative velocity
    // (vx, vy, vz): the damping part of the normal force times the closing speed, plus the
    // tangential work that the tangential element did not store.
    inline double
    step_dissipation_J(const ContactBatch &b,
                       const std::size_t   k,
                       const double        vx,
                       const double        vy,
                       const double        vz,
                       const double        dt)
    {
      const double nx = b.nx[k], ny = b.ny[k], nz = b.nz[k];
      const double vn  = vx * nx + vy * ny + vz * nz;
      const double fn  = b.fx[k] * nx + b.fy[k] * ny + b.fz[k] * nz;
      const double ftx = b.fx[k] - fn * nx, fty = b.fy[k] - fn * ny, ftz = b.fz[k] - fn * nz;
      const double tangential_work = -(ftx * vx + fty * vy + ftz * vz) * dt; // f_t . v_n = 0
      return -(fn - b.f_elastic[k]) * vn * dt + tangential_work - (b.he[k] - b.he_before[k]);
    }
  } // namespace

  double
  DemEnergyAccounts::contact_dissipation_J(const double            dt_s,
                                           const ParticleArrays   &p,
                                           const PairContacts     &pairs,
                                           const BoundaryContacts &boundaries) const
  {
    const double              dt = dt_s;
    const ParticleVelocities &c  = centred_;
    const ContactBatch       &pp = pairs.batch();
    const int *__restrict ci = pairs.first().data(), *__restrict cj = pairs.second().data();
    const double *__restrict vx = c.vx.data(), *__restrict vy = c.vy.data(),
                             *__restrict vz = c.vz.data();
    const double *__restrict wx = c.wx.data(), *__restrict wy = c.wy.data(),
                             *__restrict wz = c.wz.data();
    const double *__restrict r              = p.radius.data();
    const bool   alike                      = !pp.pairing.active;
    const double radius                     = p.size() > 0 ? r[0] : 0.0; // where alike
    // The pairs [begin, end); `alike_tag` (a std::bool_constant) chooses the lever arms at
    // compile time, so that the loop has no branch.
    const auto pair_block =
      [&](const auto alike_tag, const std::size_t begin, const std::size_t end) {
        double dissipated = 0;
#pragma omp simd reduction(+ : dissipated)
        for (std::size_t k = begin; k < end; ++k)
          {
            const int    i = ci[k], j = cj[k];
            const double nx = pp.nx[k], ny = pp.ny[k], nz = pp.nz[k];
            // (lever_i w_i + lever_j w_j) = lever (w_i + w_j) where alike.
            double lever = 1, sx, sy, sz;
            if constexpr (decltype(alike_tag)::value)
              {
                lever = radius - 0.5 * pp.overlap[k];
                sx = wx[i] + wx[j], sy = wy[i] + wy[j], sz = wz[i] + wz[j];
              }
            else
              {
                const double li = r[i] - 0.5 * pp.overlap[k], lj = r[j] - 0.5 * pp.overlap[k];
                sx = li * wx[i] + lj * wx[j], sy = li * wy[i] + lj * wy[j];
                sz = li * wz[i] + lj * wz[j];
              }
            dissipated += step_dissipation_J(pp,
                                             k,
                                             vx[i] - vx[j] - lever * (sy * nz - sz * ny),
                                             vy[i] - vy[j] - lever * (sz * nx - sx * nz),
                                             vz[i] - vz[j] - lever * (sx * ny - sy * nx),
                                             dt);
          }
        return dissipated;
      };
    const auto block_dissipation = [&](const std::size_t begin, const std::size_t end) {
      return alike ? pair_block(std::true_type{}, begin, end) :
                     pair_block(std::false_type{}, begin, end);
    };
    double dissipated =
      parallel::sum_blocks<double>(pp.size, dem_blocks::contacts, block_dissipation);
    dissipated = boundary_dissipation_J(dt_s, boundaries, dissipated);
    if (pp.resists_rotation || boundaries.batch().resists_rotation)
      dissipated += torque_dissipation_J(dt_s, pairs, boundaries);
    return dissipated;
  }

  double
  DemEnergyAccounts::boundary_dissipation_J(const double            dt_s,
                                            const BoundaryContacts &boundaries,
                                            double                  dissipated) const
  {
    // Relative to the surface velocity the contact saw (what the plate received instead is
    // the coupler's business: its defect).
    const ParticleVelocities &c  = centred_;
    const ContactBatch       &bd = boundaries.batch();
    for (std::size_t k = 0; k < bd.size; ++k)
      {
        const int    i     = boundaries.particle(k);
        const double lever = boundaries.lever_m(k);
        const double nx = bd.nx[k], ny = bd.ny[k], nz = bd.nz[k];
        dissipated += step_dissipation_J(bd,
                                         k,
                                         c.vx[i] - lever * (c.wy[i] * nz - c.wz[i] * ny),
                                         c.vy[i] - lever * (c.wz[i] * nx - c.wx[i] * nz),
                                         c.vz[i] - lever * (c.wx[i] * ny - c.wy[i] * nx) -
                                           boundaries.surface_velocity_m_s(k),
                                         dt_s);
      }
    return dissipated;
  }

  double
  DemEnergyAccounts::torque_dissipation_J(const double            dt_s,
                                          const PairContacts     &pairs,
                                          const BoundaryContacts &boundaries) const
  {
    // What the rolling and twisting resistance's torque M on the first body took in over
    // the step, -M . (w_first - w_partner) dt with the centred angular velocities (the
    // boundaries do not turn), less what its springs store.
    const ParticleVelocities &c        = centred_;
    auto                      absorbed = [&](const ContactBatch &b,
                        const std::size_t   k,
                        const double        sx,
                        const double        sy,
                        const double        sz) {
      const double work =
        -(b.rotation.torque_x[k] * sx + b.rotation.torque_y[k] * sy + b.rotation.torque_z[k] * sz) *
        dt_s;
      return work - (b.rotation.roll_energy[k] + b.rotation.twist_energy[k] -
                     b.rotation.torque_energy_before[k]);
    };
    double              dissipated = 0;
    const ContactBatch &pp         = pairs.batch();
    if (pp.resists_rotation)
      for (std::size_t k = 0; k < pp.size; ++k)
        {
          const int i = pairs.first()[k], j = pairs.second()[k];
          dissipated += absorbed(pp, k, c.wx[i] - c.wx[j], c.wy[i] - c.wy[j], c.wz[i] - c.wz[j]);
        }
    const ContactBatch &bd = boundaries.batch();
    if (bd.resists_rotation)
      for (std::size_t k = 0; k < bd.size; ++k)
        {
          const int i = boundaries.particle(k);
          dissipated += absorbed(bd, k, c.wx[i], c.wy[i], c.wz[i]);
        }
    return dissipated;
  }

  void
  DemEnergyAccounts::book_kick()
  {
    dissipated_J_ += step_dissipation_J_;
    if (surface_work_rule_ == SurfaceWorkRule::at_each_kick)
      surface_work_J_ += step_kick_work_J_;
    kicked_             = {kinetic_J_, gravitational_J_, contact_J_};
    step_dissipation_J_ = step_kick_work_J_ = 0;
  }

  DemEnergies
  DemEnergyAccounts::energies() const
  {
    // At the level of the last kick for a plate at its levels (whose energy is centred half a
    // step on, as the kick's work), else at the level of the last forces.
    const bool  kicked = surface_work_rule_ == SurfaceWorkRule::at_each_kick;
    DemEnergies e;
    e.kinetic_J       = kicked ? kicked_.kinetic_J : kinetic_J_;
    e.gravitational_J = kicked ? kicked_.gravitational_J : gravitational_J_;
    e.contact_J       = kicked ? kicked_.contact_J : contact_J_;
    e.dissipated_J    = dissipated_J_;
    e.lost_J          = lost_J_;
    e.surface_work_J  = surface_work_J_;
    return e;
  }

  void
  DemEnergyAccounts::reset()
  {
    dissipated_J_   = 0;
    lost_J_         = 0;
    surface_work_J_ = 0;
  }

  void
  DemEnergyAccounts::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "energy accounts");
    for (const double v : {kinetic_J_,
                           gravitational_J_,
                           contact_J_,
                           dissipated_J_,
                           lost_J_,
                           surface_work_J_,
                           step_dissipation_J_,
                           step_kick_work_J_})
      binary::write(out, v);
    binary::write(out, lost_count_);
    binary::write(out, level_);
    binary::write(out, kicked_);
    binary::write_vector(out, surface_track_);
  }

  void
  DemEnergyAccounts::load_state(std::istream &in, const std::size_t record_count)
  {
    binary::expect_tag(in, "energy accounts");
    for (double *v : {&kinetic_J_,
                      &gravitational_J_,
                      &contact_J_,
                      &dissipated_J_,
                      &lost_J_,
                      &surface_work_J_,
                      &step_dissipation_J_,
                      &step_kick_work_J_})
      *v = binary::read<double>(in);
    lost_count_ = binary::read<long>(in);
    level_      = binary::read<long>(in);
    kicked_     = binary::read<LevelEnergies>(in);
    binary::read_vector(in, surface_track_, static_cast<long>(record_count));
  }
} // namespace graindamp
