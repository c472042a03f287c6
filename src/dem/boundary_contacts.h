// The particles' contacts with the boundaries: the floor (the plate's surface), the lid and
// the four walls of the container. The contacts of a step, found by FloorContacts and
// WallContacts, make one batch for the boundary's contact law; a contact keeps its history
// from step to step. Only the contacts that stand hold a history (the records of the last
// step); per particle and boundary there is only the index of its record, so that a bed
// whose particles mostly touch no boundary does not pay for six histories a particle.
#pragma once

#include "src/dem/contact/contact_batch.h"
#include "src/dem/contact/contact_law.h"
#include "src/dem/dem_statistics.h"
#include "src/dem/neighbour_list.h"
#include "src/dem/particle_arrays.h"

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <vector>

namespace graindamp
{
  class DemEnergyAccounts;

  // Where a boundary contact stands on the surface: the point (m), the surface's height
  // there and its slopes, as the contact read them.
  struct SurfaceSample
  {
    double x_m, y_m, height_m, slope_x, slope_y;
  };

  class BoundaryContacts
  {
  public:
    // The boundaries a particle can touch, one contact with each.
    enum Boundary
    {
      floor = 0,
      lid,
      wall_x_min,
      wall_x_max,
      wall_y_min,
      wall_y_max,
      boundary_count
    };

    // `particle_count` spheres under `law` (immutable: copies share it), whose kinds are
    // the species (contact_kinds.h).
    BoundaryContacts(std::shared_ptr<const ContactLaw> law, std::size_t particle_count);

    // A step of the particles, with no contact yet.
    void
    begin_step(const ParticleArrays &particles);
    // A contact of particle i with `boundary`: the unit normal (nx, ny, nz) into the
    // particle, the overlap (m), where the contact stands on the surface and the surface's
    // vertical velocity there (the boundary does not turn).
    void
    push(std::size_t          i,
         int                  boundary,
         double               nx,
         double               ny,
         double               nz,
         double               overlap_m,
         const SurfaceSample &surface,
         double               surface_velocity_m_s);
    // The velocity of each contact point, v + w x (-lever n), relative to the surface's
    // (0, 0, surface velocity), from the velocity estimate, and the contact's history; the
    // largest approach speed goes to `statistics`.
    void
    gather_kinematics(const ParticleVelocities &estimate, ContactStatistics &statistics);
    // The contacts that ended since the last step: their history goes, with what it stored
    // (dissipated), and `accounts` closes their work on the surface.
    void
    end_released(DemEnergyAccounts &accounts, double dt_s);
    void
    compute_forces(const double dt_s)
    {
      law_->compute(batch_, dt_s);
    }
    // The forces and torques on the particles; the contacts' histories are kept.
    void
    apply_forces(ParticleArrays &particles);

    // After particles were dropped: particle `from`'s contacts move to particle `to`, and
    // the first `particle_count` particles are kept.
    void
    move_particle(std::size_t from, std::size_t to);
    void
    keep_particles(std::size_t particle_count);

    const ContactLaw &
    law() const
    {
      return *law_;
    }
    // The contacts of the step: contact k is of particle particle(k) with boundary kind(k).
    const ContactBatch &
    batch() const
    {
      return batch_;
    }
    int
    particle(const std::size_t k) const
    {
      return particle_[k];
    }
    int
    kind(const std::size_t k) const
    {
      return kind_[k];
    }
    // The lever arm of the contact point from the particle's centre, r - overlap (m).
    double
    lever_m(const std::size_t k) const
    {
      return lever_m_[k];
    }
    const SurfaceSample &
    surface(const std::size_t k) const
    {
      return surface_[k];
    }
    double
    surface_velocity_m_s(const std::size_t k) const
    {
      return surface_velocity_m_s_[k];
    }
    // The record at the last step of this step's contact k (an index among the contacts of
    // the last step), or -1 where the contact is new.
    int
    record_before(const std::size_t k) const
    {
      return record_before_[k];
    }
    // The contacts that stood at the last step.
    std::size_t
    record_count() const
    {
      return standing_history_.size();
    }

    // The histories and which contacts stood at the last step, bit for bit.
    void
    save_state(std::ostream &out) const;
    void
    load_state(std::istream &in);

  private:
    std::shared_ptr<const ContactLaw> law_;
    // The particles of the step (their radius, mass and species).
    const ParticleArrays *particles_ = nullptr;
    // The contacts of this step: the particle, the boundary it touches, the lever arm of
    // its contact point, where it stands on the surface and the surface velocity it saw.
    ContactBatch               batch_;
    std::vector<int>           particle_, kind_;
    std::vector<double>        lever_m_, surface_velocity_m_s_;
    std::vector<SurfaceSample> surface_;
    // The slot of particle i's contact with `boundary` among all particles' contacts.
    static std::size_t
    slot(const std::size_t i, const int boundary)
    {
      return i * boundary_count + static_cast<std::size_t>(boundary);
    }
    // The records: the contacts of the last step, in its order, their tangential history
    // and, where the law resists rolling or twisting, their springs' history.
    std::vector<ContactHistory> standing_history_;
    std::vector<TorqueHistory>  standing_torque_;
    // Per slot: the record of its contact, or -1 where the particle did not touch.
    std::vector<int> standing_;
    // Per contact of this step: its record (record_before()).
    std::vector<int> record_before_;
    // Per particle, bit b: the particle touched boundary b at the last step (standing_ >= 0
    // at its slot, kept as bits for the release scan), and at this one.
    std::vector<unsigned char> touched_before_, touched_now_;
  };
} // namespace graindamp
