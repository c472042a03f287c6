// The discrete element model: spheres with translation and rotation on a plate.
//
// Contacts: particle-particle (Verlet list from linked cells), particle-wall and
// particle-lid (the container), particle-plate through the PlateModel interface. The
// forces come from a ContactLaw composed of parts chosen by name (contact/contact_parts.h).
// Time integration is leapfrog (velocity Verlet with the velocities kept at half steps),
// symplectic for the elastic forces:
//     v^{n+1/2} = v^{n-1/2} + dt F^n / m,     x^{n+1} = x^n + dt v^{n+1/2},
// where F^n is computed from x^n. Its velocity-dependent parts (dashpots, drag) see the
// second-order estimate v^n ~ v^{n-1/2} + dt/2 F^{n-1}/m: with the half-step velocity
// alone a strongly damped impact would lose an O(dt / t_c) part of its restitution.
//
// A step is compute_forces(plate, lead, weight, loads), then advance(). compute_forces
// reads the surface at t + lead (the coupler subcycles the DEM inside a plate step: lead is
// the time since the plate's level; lead 0 starts a plate step) under the particles near
// the floor or the lid, and at the foot of the walls, and appends the vertical reactions
// (floor contacts at the contact point, through the surface patch under the particle, wall
// contacts at the foot of the wall), times `weight`, to the plate's loads.
//
// The parts of a step: the neighbour list (NeighbourList), the particle-particle contacts
// (PairContacts), the boundary contacts (BoundaryContacts) found on the floor and under the
// lid (FloorContacts, which reads the plate's surface patches) and at the walls
// (WallContacts), the leapfrog (here), and the energy accounts (DemEnergyAccounts, where
// their rules are). Their loops over particles, rows of the neighbour list and contacts
// run in blocks on the process's threads (dem_blocks.h), to the bits of one thread.
#pragma once

#include "src/dem/boundary_contacts.h"
#include "src/dem/contact/contact_law.h"
#include "src/dem/contact/pair_properties.h"
#include "src/dem/container.h"
#include "src/dem/dem_energy_accounts.h"
#include "src/dem/dem_statistics.h"
#include "src/dem/floor_contacts.h"
#include "src/dem/neighbour_list.h"
#include "src/dem/pair_contacts.h"
#include "src/dem/particle_arrays.h"
#include "src/dem/particle_parameters.h"
#include "src/dem/wall_contacts.h"
#include "src/plate/plate_model.h"

#include <iosfwd>
#include <vector>

namespace graindamp
{
  class DemModel
  {
  public:
    // The particles at `positions`, each of its species (0-based; empty: all of the first)
    // and radius (empty: each its species' Radius).
    DemModel(const ParticleParameters  &particles,
             const BoundaryMaterial    &boundary,
             const ContainerGeometry   &container,
             double                     gravity_m_s2,
             const std::vector<Vec3>   &positions,
             const std::vector<double> &radii   = {},
             const std::vector<int>    &species = {});
    // The particles set moving before the first step: velocities and angular velocities
    // (either may be empty: at rest), with the kinetic energy they bring.
    void
    set_initial_motion(const std::vector<Vec3> &velocities, const std::vector<Vec3> &spins);

    void
    set_time_step(double dt)
    {
      dt_ = dt;
    }
    void
    set_surface_work_rule(const SurfaceWorkRule rule)
    {
      accounts_.set_surface_work_rule(rule);
    }
    // Viscous drag (1/s) on every particle's velocity and spin, for settling; 0 = none.
    void
    set_settling_damping(double rate_1_s)
    {
      settling_damping_ = rate_1_s;
    }

    void
    compute_forces(const PlateModel &plate,
                   double            lead_s,
                   double            load_weight,
                   PlateLoads       &plate_loads);
    // Leapfrog update and the energy accounts of the step.
    void
    advance();

    DemEnergies
    energies() const
    {
      return accounts_.energies();
    }
    void
    reset_energy_accounts()
    {
      accounts_.reset();
    }
    // The energies start at the level of the last forces computed, before any step.
    void
    start_energies_at_level()
    {
      accounts_.start_at_level();
    }
    // False if a particle has a non-finite state or moves faster than `speed_limit`.
    bool
    state_is_sane(double speed_limit_m_s) const;
    // The whole state (particles, neighbour list, contact histories, accounts), bit for bit.
    void
    save_state(std::ostream &out) const;
    void
    load_state(std::istream &in);

    const ParticleArrays &
    particles() const
    {
      return p_;
    }
    ParticleArrays &
    particles()
    {
      return p_;
    }
    const ContactStatistics &
    statistics() const
    {
      return stats_;
    }
    void
    reset_statistics()
    {
      stats_ = ContactStatistics();
    }
    const DemTimings &
    timings() const
    {
      return timings_;
    }
    const ContactLaw &
    particle_law() const
    {
      return pairs_.law();
    }
    const ContactLaw &
    boundary_law() const
    {
      return boundaries_.law();
    }
    // The largest radius of a particle (m), and the mass of the heaviest (kg): of every
    // particle where they are alike.
    double
    radius() const
    {
      return radius_;
    }
    double
    mass() const
    {
      return heaviest_kg_;
    }
    long
    neighbour_builds() const
    {
      return neighbours_.builds();
    }
    long
    lost_particles() const
    {
      return accounts_.lost_particles();
    }

  private:
    // The steps of compute_forces.
    void
    update_neighbours();
    void
    drop_lost_particles();
    void
    estimate_velocities();
    void
    add_body_forces();
    void
    particle_particle_contacts();
    // Floor and lid, walls: the contacts, the law, the forces and the plate's loads.
    void
    boundary_contacts(const PlateModel &plate,
                      double            lead_s,
                      double            load_weight,
                      PlateLoads       &loads);

    // f(mass, inertia) with each particle's mass and moment of inertia: scalars where the
    // particles are alike (SameForAll), their arrays otherwise.
    template <class F>
    void
    with_mass_and_inertia(F &&f) const
    {
      if (alike_)
        f(SameForAll{mass_}, SameForAll{inertia_});
      else
        f(p_.mass.data(), p_.inertia.data());
    }

    ContainerGeometry container_;
    bool              alike_;
    double            gravity_, radius_, mass_, inertia_, heaviest_kg_ = 0;
    double            dt_ = 0, settling_damping_ = 0;
    ParticleArrays    p_;
    // Velocity and spin at the current integer level, estimated for the velocity-dependent
    // forces.
    ParticleVelocities estimate_;
    NeighbourList      neighbours_;
    double             skin_;
    PairContacts       pairs_;
    BoundaryContacts   boundaries_;
    FloorContacts      floor_;
    WallContacts       walls_;
    DemEnergyAccounts  accounts_;
    ContactStatistics  stats_;
    DemTimings         timings_;
  };

} // namespace graindamp
