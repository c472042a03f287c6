#include "src/dem/pair_contacts.h"

#include "src/dem/dem_energy_accounts.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace graindamp
{
  PairContacts::PairContacts(std::shared_ptr<const ContactLaw> law, const double radius_m)
    : law_(std::move(law))
    , radius_m_(radius_m)
  {}

  void
  PairContacts::find_touching(NeighbourList        &neighbours,
                              const ParticleArrays &p,
                              DemEnergyAccounts    &accounts)
  {
    const double touch = 2 * radius_m_, touch2 = touch * touch;
    const int *__restrict partner      = neighbours.partner.data();
    const int *__restrict start        = neighbours.start.data();
    ContactHistory *__restrict hist    = neighbours.history.data();
    unsigned char *__restrict touching = neighbours.touching.data();
    const double *__restrict x = p.x.data(), *__restrict y = p.y.data(), *__restrict z = p.z.data();
    const int         n      = static_cast<int>(p.size());
    const std::size_t listed = neighbours.partner.size();
    first_.resize(listed), second_.resize(listed), slot_.resize(listed);
    int *__restrict first = first_.data(), *__restrict second = second_.data(),
                    *__restrict slot = slot_.data();
    std::size_t count                = 0;
    for (int i = 0; i < n; ++i)
      for (int s = start[i]; s < start[i + 1]; ++s)
        {
          const int    j  = partner[s];
          const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
          if (dx * dx + dy * dy + dz * dz < touch2)
            {
              first[count] = i, second[count] = j, slot[count] = s;
              ++count;
              touching[s] = 1;
            }
          else if (touching[s])
            {
              accounts.book_dissipation_J(hist[s][3]);
              hist[s]     = ContactHistory{0, 0, 0, 0};
              touching[s] = 0;
            }
        }
    batch_.clear();
    batch_.resize(count);
  }

  void
  PairContacts::gather_kinematics(const NeighbourList      &neighbours,
                                  const ParticleArrays     &p,
                                  const ParticleVelocities &e,
                                  ContactStatistics        &statistics)
  {
    // The relative velocity of the contact points,
    //     v_i - v_j - lever (w_i + w_j) x n,   lever = r - delta/2.
    ContactBatch     &b      = batch_;
    const std::size_t count  = b.size;
    const int *__restrict ci = first_.data(), *__restrict cj = second_.data(),
                          *__restrict cs  = slot_.data();
    const ContactHistory *__restrict hist = neighbours.history.data();
    const double *__restrict x = p.x.data(), *__restrict y = p.y.data(), *__restrict z = p.z.data();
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
    const double radius = radius_m_, touch = 2 * radius_m_;
    double       max_approach = statistics.max_approach_speed_m_s;
#pragma omp simd reduction(max : max_approach)
    for (std::size_t k = 0; k < count; ++k)
      {
        const int    i = ci[k], j = cj[k];
        const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
        const double dist = std::sqrt(dx * dx + dy * dy + dz * dz), inv = 1.0 / dist;
        const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
        const double overlap = touch - dist, lever = radius - 0.5 * overlap;
        const double sx = wx[i] + wx[j], sy = wy[i] + wy[j], sz = wz[i] + wz[j];
        const double ux = vx[i] - vx[j] - lever * (sy * nz - sz * ny);
        const double uy = vy[i] - vy[j] - lever * (sz * nx - sx * nz);
        const double uz = vz[i] - vz[j] - lever * (sx * ny - sy * nx);
        bnx[k] = nx, bny[k] = ny, bnz[k] = nz, bov[k] = overlap;
        bvx[k] = ux, bvy[k] = uy, bvz[k] = uz;
        max_approach            = std::max(max_approach, -(ux * nx + uy * ny + uz * nz));
        const ContactHistory &h = hist[cs[k]];
        bhx[k] = h[0], bhy[k] = h[1], bhz[k] = h[2], bhe[k] = h[3];
      }
    statistics.max_approach_speed_m_s = max_approach;
  }

  void
  PairContacts::apply_forces(NeighbourList &neighbours, ParticleArrays &p) const
  {
    // Equal and opposite forces; both spheres feel the torque -lever n x f.
    const ContactBatch &b     = batch_;
    const std::size_t   count = b.size;
    const int *__restrict ci = first_.data(), *__restrict cj = second_.data(),
                          *__restrict cs = slot_.data();
    ContactHistory *__restrict hist      = neighbours.history.data();
    double *__restrict fx = p.fx.data(), *__restrict fy = p.fy.data(), *__restrict fz = p.fz.data();
    double *__restrict tx = p.tx.data(), *__restrict ty = p.ty.data(), *__restrict tz = p.tz.data();
    const double *__restrict bfx = b.fx.data(), *__restrict bfy = b.fy.data(),
                             *__restrict bfz = b.fz.data();
    const double *__restrict bnx = b.nx.data(), *__restrict bny = b.ny.data(),
                             *__restrict bnz = b.nz.data();
    const double *__restrict bov             = b.overlap.data();
    const double radius                      = radius_m_;
    for (std::size_t k = 0; k < count; ++k)
      {
        const int    i = ci[k], j = cj[k];
        const double gx = bfx[k], gy = bfy[k], gz = bfz[k];
        const double lever = radius - 0.5 * bov[k];
        const double qx    = -lever * (bny[k] * gz - bnz[k] * gy);
        const double qy    = -lever * (bnz[k] * gx - bnx[k] * gz);
        const double qz    = -lever * (bnx[k] * gy - bny[k] * gx);
        fx[i] += gx, fy[i] += gy, fz[i] += gz;
        fx[j] -= gx, fy[j] -= gy, fz[j] -= gz;
        tx[i] += qx, ty[i] += qy, tz[i] += qz;
        tx[j] += qx, ty[j] += qy, tz[j] += qz;
        hist[cs[k]] = ContactHistory{b.hx[k], b.hy[k], b.hz[k], b.he[k]};
      }
  }
} // namespace graindamp
