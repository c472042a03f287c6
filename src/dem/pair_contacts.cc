#include "src/dem/pair_contacts.h"

#include "src/base/parallel_blocks.h"
#include "src/base/parallel_shares.h"
#include "src/base/resize_with_room.h"
#include "src/dem/dem_blocks.h"
#include "src/dem/dem_energy_accounts.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

namespace graindamp
{
  PairContacts::PairContacts(std::shared_ptr<const ContactLaw> law, const std::size_t species_count)
    : law_(std::move(law))
    , alike_(!law_->kinds().per_contact())
    , species_count_(static_cast<int>(species_count))
  {
    batch_.resists_rotation = law_->resists_rotation();
    batch_.pairing.active   = !alike_;
  }

  void
  PairContacts::find_touching(NeighbourList        &neighbours,
                              const ParticleArrays &p,
                              DemEnergyAccounts    &accounts)
  {
    // Rows of the list in blocks: which pairs touch, how many in each block, which stopped
    // touching; then the touching ones in a compact list, each block at its place in it.
    const std::size_t n = p.size(), blocks = parallel::block_count(n, dem_blocks::rows);
    block_first_.assign(blocks + 1, 0);
    released_.resize(blocks);
    // A row costs about its partners (a settled bed's lower rows list more of them).
    const auto partners_before = [&](const std::size_t i) { return neighbours.start[i] + i; };
    parallel::for_each_block_by_work(
      n, dem_blocks::rows, partners_before, [&](std::size_t b, std::size_t begin, std::size_t end) {
        block_first_[b + 1] = mark_touching(neighbours, p, begin, end, released_[b]);
      });
    for (std::size_t b = 0; b < blocks; ++b)
      block_first_[b + 1] += block_first_[b];
    const std::size_t count = block_first_[blocks];
    resize_with_room(first_, count), resize_with_room(second_, count);
    resize_with_room(slot_, count);
    resize_with_room(contact_of_slot_, neighbours.partner.size());
    row_first_.resize(n + 1);
    row_first_[n] = static_cast<int>(count);
    parallel::for_each_block_by_work(
      n, dem_blocks::rows, partners_before, [&](std::size_t b, std::size_t begin, std::size_t end) {
        list_touching(neighbours, begin, end, block_first_[b], block_first_[b + 1]);
      });
    // A pair that stopped touching loses its history; what it held is dissipated, booked
    // in the order of the slots.
    for (std::size_t b = 0; b < blocks; ++b)
      for (const int s : released_[b])
        {
          accounts.book_dissipation_J(neighbours.history[s][3]);
          neighbours.history[s] = ContactHistory{0, 0, 0, 0};
          if (batch_.resists_rotation)
            {
              TorqueHistory &t = neighbours.torque_history[s];
              accounts.book_dissipation_J(ContactRotation::stored_J(t));
              t = TorqueHistory{};
            }
        }
    batch_.clear();
    batch_.resize(count);
  }

  std::size_t
  PairContacts::mark_touching(NeighbourList        &neighbours,
                              const ParticleArrays &p,
                              const std::size_t     begin,
                              const std::size_t     end,
                              std::vector<int>     &released) const
  {
    const int *__restrict partner      = neighbours.partner.data();
    const int *__restrict start        = neighbours.start.data();
    unsigned char *__restrict touching = neighbours.touching.data();
    const double *__restrict x = p.x.data(), *__restrict y = p.y.data(), *__restrict z = p.z.data();
    const double *__restrict r = p.radius.data();
    released.clear();
    // `alike` (a std::bool_constant): one touching distance for every pair, at compile time.
    const auto rows = [&](const auto alike) {
      const double alike_touch  = p.size() > 0 ? 2 * r[0] : 0.0;
      const double alike_touch2 = alike_touch * alike_touch;
      std::size_t  count        = 0;
      for (std::size_t i = begin; i < end; ++i)
        for (int s = start[i]; s < start[i + 1]; ++s)
          {
            const int    j  = partner[s];
            const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
            double       touch2 = alike_touch2;
            if constexpr (!decltype(alike)::value)
              touch2 = (r[i] + r[j]) * (r[i] + r[j]);
            const unsigned char now = dx * dx + dy * dy + dz * dz < touch2;
            // One rarely taken branch (a touching pair is not predictable, its release is).
            if (touching[s] > now)
              released.push_back(s);
            touching[s] = now;
            count += now;
          }
      return count;
    };
    return alike_ ? rows(std::true_type{}) : rows(std::false_type{});
  }

  void
  PairContacts::list_touching(const NeighbourList &neighbours,
                              const std::size_t    begin,
                              const std::size_t    end,
                              std::size_t          k,
                              const std::size_t    end_contact)
  {
    const int *__restrict start              = neighbours.start.data();
    const int *__restrict partner            = neighbours.partner.data();
    const unsigned char *__restrict touching = neighbours.touching.data();
    // Without a branch on whether a pair touches (as likely as not in a dense bed): every
    // slot is written at the block's next place, which only a touching one keeps. After the
    // block's last contact nothing is written (the next block's places).
    int *__restrict first = first_.data(), *__restrict second = second_.data(),
                    *__restrict slot = slot_.data(), *__restrict contact = contact_of_slot_.data();
    int *__restrict row_first = row_first_.data();
    for (std::size_t i = begin; i < end; ++i)
      {
        row_first[i] = static_cast<int>(k);
        for (int s = start[i]; s < start[i + 1]; ++s)
          {
            const bool now = touching[s];
            contact[s]     = now ? static_cast<int>(k) : -1;
            if (k < end_contact)
              first[k] = static_cast<int>(i), second[k] = partner[s], slot[k] = s;
            k += now;
          }
      }
  }

  // Before the law, a block's kinematics; after it, its torques.
  class PairContacts::BlockWork final : public ContactLaw::BlockWork
  {
  public:
    BlockWork(PairContacts             &pairs,
              NeighbourList            &neighbours,
              const ParticleArrays     &particles,
              const ParticleVelocities &estimate)
      : pairs_(pairs)
      , neighbours_(neighbours)
      , particles_(particles)
      , estimate_(estimate)
    {}
    void
    before(const ContactRange range) override
    {
      const std::size_t begin = range.begin, end = range.end;
      pairs_.block_approach_m_s_[begin / dem_blocks::contacts.size] =
        pairs_.alike_ ? pairs_.gather_block<true>(neighbours_, particles_, estimate_, begin, end) :
                        pairs_.gather_block<false>(neighbours_, particles_, estimate_, begin, end);
      if (pairs_.batch_.resists_rotation)
        pairs_.gather_rotation(neighbours_, estimate_, begin, end);
    }
    void
    after(const ContactRange range) override
    {
      pairs_.contact_torques(neighbours_, particles_, range.begin, range.end);
    }

  private:
    PairContacts             &pairs_;
    NeighbourList            &neighbours_;
    const ParticleArrays     &particles_;
    const ParticleVelocities &estimate_;
  };

  void
  PairContacts::compute_forces(NeighbourList            &neighbours,
                               const ParticleArrays     &p,
                               const ParticleVelocities &e,
                               ContactStatistics        &statistics,
                               const double              dt_s)
  {
    const std::size_t count = batch_.size;
    block_approach_m_s_.assign(parallel::block_count(count, dem_blocks::contacts), 0.0);
    resize_with_room(qx_, count), resize_with_room(qy_, count), resize_with_room(qz_, count);
    if (second_torque_differs())
      resize_with_room(px_, count), resize_with_room(py_, count), resize_with_room(pz_, count);
    BlockWork work(*this, neighbours, p, e);
    law_->compute(batch_, dt_s, &work);
    for (const double approach : block_approach_m_s_)
      statistics.max_approach_speed_m_s = std::max(statistics.max_approach_speed_m_s, approach);
  }

  template <bool alike>
  double
  PairContacts::gather_block(const NeighbourList      &neighbours,
                             const ParticleArrays     &p,
                             const ParticleVelocities &e,
                             const std::size_t         begin,
                             const std::size_t         end)
  {
    // The relative velocity of the contact points,
    //     v_i - v_j - (lever_i w_i + lever_j w_j) x n,   lever = r - delta/2,
    // and, where the particles differ, each contact's kind and bodies.
    ContactBatch &b          = batch_;
    const int *__restrict ci = first_.data(), *__restrict cj = second_.data(),
                          *__restrict cs  = slot_.data();
    const ContactHistory *__restrict hist = neighbours.history.data();
    const double *__restrict x = p.x.data(), *__restrict y = p.y.data(), *__restrict z = p.z.data();
    const double *__restrict r = p.radius.data(), *__restrict m = p.mass.data();
    const int *__restrict species = p.species.data();
    const double *__restrict vx = e.vx.data(), *__restrict vy = e.vy.data(),
                             *__restrict vz = e.vz.data();
    const double *__restrict wx = e.wx.data(), *__restrict wy = e.wy.data(),
                             *__restrict wz = e.wz.data();
    double *__restrict bnx = b.nx.data(), *__restrict bny = b.ny.data(),
                       *__restrict bnz = b.nz.data();
    double *__restrict bvx = b.vx.data(), *__restrict bvy = b.vy.data(),
                       *__restrict bvz = b.vz.data();
    double *__restrict bov             = b.overlap.data();
    double *__restrict bhx = b.hx.data(), *__restrict bhy = b.hy.data(),
                       *__restrict bhz = b.hz.data(), *__restrict bhe = b.he.data();
    const double radius       = p.size() > 0 ? r[0] : 0.0; // where alike
    const int    kinds        = species_count_;
    double       max_approach = 0;
#pragma omp simd reduction(max : max_approach)
    for (std::size_t k = begin; k < end; ++k)
      {
        const int    i = ci[k], j = cj[k];
        const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
        const double dist = std::sqrt(dx * dx + dy * dy + dz * dz), inv = 1.0 / dist;
        const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
        // (lever_i w_i + lever_j w_j) = lever (w_i + w_j) where alike.
        double overlap, lever = 1, sx, sy, sz;
        if constexpr (alike)
          {
            overlap = 2 * radius - dist;
            lever   = radius - 0.5 * overlap;
            sx = wx[i] + wx[j], sy = wy[i] + wy[j], sz = wz[i] + wz[j];
          }
        else
          {
            overlap              = r[i] + r[j] - dist;
            const double lever_i = r[i] - 0.5 * overlap, lever_j = r[j] - 0.5 * overlap;
            sx = lever_i * wx[i] + lever_j * wx[j], sy = lever_i * wy[i] + lever_j * wy[j];
            sz = lever_i * wz[i] + lever_j * wz[j];
            b.pairing.set(k,
                          species[i] * kinds + species[j],
                          r[i] * r[j] / (r[i] + r[j]),
                          m[i] * m[j] / (m[i] + m[j]));
          }
        const double ux = vx[i] - vx[j] - lever * (sy * nz - sz * ny);
        const double uy = vy[i] - vy[j] - lever * (sz * nx - sx * nz);
        const double uz = vz[i] - vz[j] - lever * (sx * ny - sy * nx);
        bnx[k] = nx, bny[k] = ny, bnz[k] = nz, bov[k] = overlap;
        bvx[k] = ux, bvy[k] = uy, bvz[k] = uz;
        max_approach            = std::max(max_approach, -(ux * nx + uy * ny + uz * nz));
        const ContactHistory &h = hist[cs[k]];
        bhx[k] = h[0], bhy[k] = h[1], bhz[k] = h[2], bhe[k] = h[3];
      }
    return max_approach;
  }

  void
  PairContacts::gather_rotation(const NeighbourList      &neighbours,
                                const ParticleVelocities &e,
                                const std::size_t         begin,
                                const std::size_t         end)
  {
    // The relative angular velocity w_i - w_j, and the rolling and twisting history.
    ContactBatch &b = batch_;
    for (std::size_t k = begin; k < end; ++k)
      {
        const int            i = first_[k], j = second_[k];
        const TorqueHistory &t = neighbours.torque_history[slot_[k]];
        b.rotation.spin_x[k] = e.wx[i] - e.wx[j], b.rotation.spin_y[k] = e.wy[i] - e.wy[j];
        b.rotation.spin_z[k] = e.wz[i] - e.wz[j];
        b.rotation.load_history(k, t);
      }
  }

  void
  PairContacts::apply_forces(const NeighbourList &neighbours, ParticleArrays &p)
  {
    // Equal and opposite forces; both spheres feel the torque -lever n x f (each contact's,
    // from compute_forces). Each particle gathers its contacts in the order of the slots: as
    // the partner j of the rows before its own, then in its own row, the order in which a
    // loop over the contacts would add them.
    if (batch_.size == 0)
      return; // no pair touches: nothing to add
    if (parallel::on_calling_thread(p.size(), dem_blocks::rows))
      scatter_forces(p);
    else
      {
        // A row costs about its incoming slots and its own contacts.
        const auto gathered_before = [&](const std::size_t i) {
          return neighbours.incoming_start[i] + row_first_[i] + i;
        };
        parallel::for_each_block_by_work(p.size(),
                                         dem_blocks::rows,
                                         gathered_before,
                                         [&](std::size_t, std::size_t begin, std::size_t end) {
                                           gather_forces(neighbours, p, begin, end);
                                         });
      }
  }

  void
  PairContacts::scatter_forces(ParticleArrays &p) const
  {
    // On one thread the contacts add their forces in turn. Partners follow their row
    // (j > i), so each particle meets its contacts in the gather's order, and the same
    // stored torques: the same operations, to the same bits.
    // Each particle's force and torque side by side while the contacts pass, so that a
    // contact's adds to its partner touch one cache line, not six.
    const ContactBatch &b       = batch_;
    const double *__restrict sx = second_torque(qx_, px_), *__restrict sy = second_torque(qy_, py_),
                             *__restrict sz = second_torque(qz_, pz_);
    const double *__restrict qx = qx_.data(), *__restrict qy = qy_.data(),
                             *__restrict qz = qz_.data();
    const double *__restrict bfx = b.fx.data(), *__restrict bfy = b.fy.data(),
                             *__restrict bfz = b.fz.data();
    const int *__restrict first = first_.data(), *__restrict second = second_.data();
    const std::size_t n = p.size();
    resize_with_room(force_torque_, n);
    ForceTorque *__restrict ft = force_torque_.data();
    for (std::size_t i = 0; i < n; ++i)
      ft[i] = {p.fx[i], p.fy[i], p.fz[i], p.tx[i], p.ty[i], p.tz[i]};
    for (std::size_t k = 0; k < b.size; ++k)
      {
        ForceTorque &a = ft[first[k]], &c = ft[second[k]];
        a[0] += bfx[k], a[1] += bfy[k], a[2] += bfz[k];
        c[0] -= bfx[k], c[1] -= bfy[k], c[2] -= bfz[k];
        a[3] += qx[k], a[4] += qy[k], a[5] += qz[k];
        c[3] += sx[k], c[4] += sy[k], c[5] += sz[k];
      }
    for (std::size_t i = 0; i < n; ++i)
      {
        p.fx[i] = ft[i][0], p.fy[i] = ft[i][1], p.fz[i] = ft[i][2];
        p.tx[i] = ft[i][3], p.ty[i] = ft[i][4], p.tz[i] = ft[i][5];
      }
  }

  void
  PairContacts::contact_torques(NeighbourList        &neighbours,
                                const ParticleArrays &p,
                                const std::size_t     begin,
                                const std::size_t     end)
  {
    const ContactBatch &b           = batch_;
    const int *__restrict cs        = slot_.data();
    ContactHistory *__restrict hist = neighbours.history.data();
    const double *__restrict bfx = b.fx.data(), *__restrict bfy = b.fy.data(),
                             *__restrict bfz = b.fz.data();
    const double *__restrict bnx = b.nx.data(), *__restrict bny = b.ny.data(),
                             *__restrict bnz = b.nz.data();
    const double *__restrict bov             = b.overlap.data();
    double *__restrict qx = qx_.data(), *__restrict qy = qy_.data(), *__restrict qz = qz_.data();
    const double *__restrict r = p.radius.data();
    const bool   alike         = alike_;
    const double alike_radius  = p.size() > 0 ? r[0] : 0.0;
    for (std::size_t k = begin; k < end; ++k)
      {
        const double gx = bfx[k], gy = bfy[k], gz = bfz[k];
        const double lever = (alike ? alike_radius : r[first_[k]]) - 0.5 * bov[k];
        qx[k]              = -lever * (bny[k] * gz - bnz[k] * gy);
        qy[k]              = -lever * (bnz[k] * gx - bnx[k] * gz);
        qz[k]              = -lever * (bnx[k] * gy - bny[k] * gx);
        hist[cs[k]]        = ContactHistory{b.hx[k], b.hy[k], b.hz[k], b.he[k]};
      }
    if (!alike_)
      for (std::size_t k = begin; k < end; ++k)
        {
          // -lever_j n x f on the second sphere, of its own lever arm.
          const double gx = bfx[k], gy = bfy[k], gz = bfz[k];
          const double lever = r[second_[k]] - 0.5 * bov[k];
          px_[k]             = -lever * (bny[k] * gz - bnz[k] * gy);
          py_[k]             = -lever * (bnz[k] * gx - bnx[k] * gz);
          pz_[k]             = -lever * (bnx[k] * gy - bny[k] * gx);
        }
    // The lever's torque on the second sphere: the first's where alike, else its own.
    const double *lx = alike_ ? qx_.data() : px_.data(), *ly = alike_ ? qy_.data() : py_.data(),
                 *lz = alike_ ? qz_.data() : pz_.data();
    if (b.resists_rotation)
      for (std::size_t k = begin; k < end; ++k)
        {
          // The resistance's torque M on the first sphere, -M on its partner.
          px_[k] = lx[k] - b.rotation.torque_x[k], py_[k] = ly[k] - b.rotation.torque_y[k];
          pz_[k] = lz[k] - b.rotation.torque_z[k];
          qx_[k] += b.rotation.torque_x[k], qy_[k] += b.rotation.torque_y[k],
            qz_[k] += b.rotation.torque_z[k];
          neighbours.torque_history[cs[k]] = b.rotation.history(k);
        }
  }

  void
  PairContacts::gather_forces(const NeighbourList &neighbours,
                              ParticleArrays      &p,
                              const std::size_t    begin,
                              const std::size_t    end) const
  {
    const ContactBatch &b = batch_;
    if (b.size == 0)
      return;
    const int *__restrict contact   = contact_of_slot_.data();
    const int *__restrict row_first = row_first_.data();
    const int *__restrict in_start  = neighbours.incoming_start.data();
    const int *__restrict in_slot   = neighbours.incoming_slot.data();
    const double *__restrict bfx = b.fx.data(), *__restrict bfy = b.fy.data(),
                             *__restrict bfz = b.fz.data();
    const double *__restrict qx = qx_.data(), *__restrict qy = qy_.data(),
                             *__restrict qz = qz_.data();
    const double *__restrict sx = second_torque(qx_, px_), *__restrict sy = second_torque(qy_, py_),
                             *__restrict sz = second_torque(qz_, pz_);
    // Without a branch on whether a slot touches (as likely as not): a slot that does not
    // adds the exact identity of its operation, x - (+0) = x and x + (-0) = x (signed
    // zeros included), so that the sums are those of the touching slots alone.
    // The select is made on the bits, which the compiler does not turn back into a branch
    // as it does an add of a known identity.
    const auto pick = [](const int k, const double *__restrict v, const double none) {
      std::uint64_t value, other;
      std::memcpy(&value, &v[std::max(k, 0)], sizeof value); // a load whatever k is
      std::memcpy(&other, &none, sizeof other);
      const std::uint64_t keep = -static_cast<std::uint64_t>(k >= 0);
      value                    = (value & keep) | (other & ~keep);
      double picked;
      std::memcpy(&picked, &value, sizeof picked);
      return picked;
    };
    for (std::size_t i = begin; i < end; ++i)
      {
        double fx = p.fx[i], fy = p.fy[i], fz = p.fz[i];
        double tx = p.tx[i], ty = p.ty[i], tz = p.tz[i];
        for (int m = in_start[i]; m < in_start[i + 1]; ++m)
          {
            const int k = contact[in_slot[m]];
            fx -= pick(k, bfx, +0.0), fy -= pick(k, bfy, +0.0), fz -= pick(k, bfz, +0.0);
            tx += pick(k, sx, -0.0), ty += pick(k, sy, -0.0), tz += pick(k, sz, -0.0);
          }
        // Its own row's contacts, in the order of their slots.
        for (int k = row_first[i]; k < row_first[i + 1]; ++k)
          {
            fx += bfx[k], fy += bfy[k], fz += bfz[k];
            tx += qx[k], ty += qy[k], tz += qz[k];
          }
        p.fx[i] = fx, p.fy[i] = fy, p.fz[i] = fz;
        p.tx[i] = tx, p.ty[i] = ty, p.tz[i] = tz;
      }
  }
} // namespace graindamp
