#include "src/dem/boundary_contacts.h"

#include "src/base/binary_io.h"
#include "src/dem/dem_energy_accounts.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace graindamp
{
  namespace
  {
    const ContactHistory no_history{0, 0, 0, 0};
    const TorqueHistory  no_torque_history{};
  } // namespace

  BoundaryContacts::BoundaryContacts(std::shared_ptr<const ContactLaw> law,
                                     const std::size_t                 particle_count)
    : law_(std::move(law))
  {
    batch_.pairing.active = law_->kinds().per_contact();
    standing_.assign(boundary_count * particle_count, -1);
    touched_before_.assign(particle_count, 0);
    batch_.resists_rotation = law_->resists_rotation();
  }

  void
  BoundaryContacts::begin_step(const ParticleArrays &particles)
  {
    particles_                       = &particles;
    const std::size_t particle_count = particles.size();
    batch_.clear();
    particle_.clear(), kind_.clear(), lever_m_.clear();
    surface_.clear(), surface_velocity_m_s_.clear(), record_before_.clear();
    touched_now_.assign(particle_count, 0);
  }

  void
  BoundaryContacts::push(const std::size_t    i,
                         const int            boundary,
                         const double         nx,
                         const double         ny,
                         const double         nz,
                         const double         overlap,
                         const SurfaceSample &surface,
                         const double         surface_velocity)
  {
    touched_now_[i] |= static_cast<unsigned char>(1u << boundary);
    ContactBatch     &b = batch_;
    const std::size_t k = b.push();
    b.nx[k] = nx, b.ny[k] = ny, b.nz[k] = nz, b.overlap[k] = overlap;
    particle_.push_back(static_cast<int>(i));
    kind_.push_back(boundary);
    lever_m_.push_back(particles_->radius[i] - overlap);
    if (b.pairing.active)
      b.pairing.set(k, particles_->species[i], particles_->radius[i], particles_->mass[i]);
    surface_.push_back(surface);
    surface_velocity_m_s_.push_back(surface_velocity);
  }

  void
  BoundaryContacts::gather_kinematics(const ParticleVelocities &e, ContactStatistics &statistics)
  {
    ContactBatch &b = batch_;
    record_before_.resize(b.size);
    for (std::size_t k = 0; k < b.size; ++k)
      {
        const std::size_t i         = static_cast<std::size_t>(particle_[k]);
        const int         record    = standing_[slot(i, kind_[k])];
        record_before_[k]           = record;
        const double          lever = lever_m_[k];
        const double          nx = b.nx[k], ny = b.ny[k], nz = b.nz[k];
        const ContactHistory &h =
          record >= 0 ? standing_history_[static_cast<std::size_t>(record)] : no_history;
        b.vx[k] = e.vx[i] - lever * (e.wy[i] * nz - e.wz[i] * ny);
        b.vy[k] = e.vy[i] - lever * (e.wz[i] * nx - e.wx[i] * nz);
        b.vz[k] = e.vz[i] - lever * (e.wx[i] * ny - e.wy[i] * nx) - surface_velocity_m_s_[k];
        b.hx[k] = h[0], b.hy[k] = h[1], b.hz[k] = h[2], b.he[k] = h[3];
        statistics.max_approach_speed_m_s = std::max(statistics.max_approach_speed_m_s,
                                                     -(b.vx[k] * nx + b.vy[k] * ny + b.vz[k] * nz));
      }
    if (b.resists_rotation)
      for (std::size_t k = 0; k < b.size; ++k)
        {
          // The boundaries do not turn: the relative angular velocity is the particle's.
          const std::size_t    i      = static_cast<std::size_t>(particle_[k]);
          const int            record = record_before_[k];
          const TorqueHistory &t =
            record >= 0 ? standing_torque_[static_cast<std::size_t>(record)] : no_torque_history;
          b.rotation.spin_x[k] = e.wx[i], b.rotation.spin_y[k] = e.wy[i],
          b.rotation.spin_z[k] = e.wz[i];
          b.rotation.load_history(k, t);
        }
  }

  void
  BoundaryContacts::end_released(DemEnergyAccounts &accounts, const double dt_s)
  {
    for (std::size_t i = 0; i < touched_now_.size(); ++i)
      if (const unsigned released = touched_before_[i] & ~touched_now_[i])
        for (int boundary = 0; boundary < boundary_count; ++boundary)
          if (released & (1u << boundary))
            {
              const std::size_t record = static_cast<std::size_t>(standing_[slot(i, boundary)]);
              accounts.book_dissipation_J(standing_history_[record][3]);
              accounts.close_released_surface_contact(record, dt_s);
              if (batch_.resists_rotation)
                accounts.book_dissipation_J(ContactRotation::stored_J(standing_torque_[record]));
              standing_[slot(i, boundary)] = -1;
            }
    touched_before_.swap(touched_now_);
  }

  void
  BoundaryContacts::apply_forces(ParticleArrays &p)
  {
    // This step's contacts become the records.
    const ContactBatch &b = batch_;
    standing_history_.resize(b.size);
    for (std::size_t k = 0; k < b.size; ++k)
      {
        const int    i  = particle_[k];
        const double fx = b.fx[k], fy = b.fy[k], fz = b.fz[k], lever = lever_m_[k];
        p.fx[i] += fx, p.fy[i] += fy, p.fz[i] += fz;
        p.tx[i] += -lever * (b.ny[k] * fz - b.nz[k] * fy);
        p.ty[i] += -lever * (b.nz[k] * fx - b.nx[k] * fz);
        p.tz[i] += -lever * (b.nx[k] * fy - b.ny[k] * fx);
        standing_history_[k] = {b.hx[k], b.hy[k], b.hz[k], b.he[k]};
        standing_[slot(static_cast<std::size_t>(i), kind_[k])] = static_cast<int>(k);
      }
    if (!b.resists_rotation)
      return;
    standing_torque_.resize(b.size);
    for (std::size_t k = 0; k < b.size; ++k)
      {
        const int i = particle_[k];
        p.tx[i] += b.rotation.torque_x[k], p.ty[i] += b.rotation.torque_y[k],
          p.tz[i] += b.rotation.torque_z[k];
        standing_torque_[k] = b.rotation.history(k);
      }
  }

  void
  BoundaryContacts::move_particle(const std::size_t from, const std::size_t to)
  {
    // The records stay where they are: only the slots that name them move.
    for (int b = 0; b < boundary_count; ++b)
      standing_[slot(to, b)] = standing_[slot(from, b)];
    touched_before_[to] = touched_before_[from];
  }

  void
  BoundaryContacts::keep_particles(const std::size_t particle_count)
  {
    standing_.resize(boundary_count * particle_count);
    touched_before_.resize(particle_count);
  }

  void
  BoundaryContacts::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "boundary contacts");
    binary::write_vector(out, standing_);
    binary::write_vector(out, standing_history_);
    binary::write_vector(out, touched_before_);
    if (batch_.resists_rotation)
      binary::write_vector(out, standing_torque_);
  }

  void
  BoundaryContacts::load_state(std::istream &in)
  {
    binary::expect_tag(in, "boundary contacts");
    binary::read_vector(in, standing_);
    binary::read_vector(in, standing_history_);
    binary::read_vector(in, touched_before_, static_cast<long>(standing_.size() / boundary_count));
    if (batch_.resists_rotation)
      binary::read_vector(in, standing_torque_, static_cast<long>(standing_history_.size()));
    for (const int record : standing_)
      if (record >= static_cast<int>(standing_history_.size()))
        throw std::runtime_error("state file: a boundary contact's record out of range");
  }
} // namespace graindamp
