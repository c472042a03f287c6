// The DEM's energy accounts, all at an integer time level n: that of the last
// compute_forces, or with the rule at_each_kick (below) that of the last kick, the plate's
// energy being then centred half a step on, as the kick's work is. Kinetic energy from the
// centred velocity v^n = v^{n-1/2} + dt/2 F^n/m, gravity m g z^n, the elastic energy of the
// contacts (2/5 k_n delta^{5/2} and the tangential spring's) at x^n.
//
// The dissipation of each contact is computed with the centred relative velocity (and, for
// a boundary contact, the surface velocity the contact saw): the dashpot's power, and what
// the tangential element takes in and does not store. The work the boundary contacts do on
// the plate as the particles see it is `surface_work_J`, by the rule of the plate's time
// levels (SurfaceWorkRule):
//   - at each kick, R^n v_seen^n dt (R the vertical reaction on the surface, v_seen the
//     surface's velocity the contact read): a step centred on the level n, for a plate that
//     takes the force at its level (fdtd's central difference, whose own work is centred
//     alike);
//   - between levels, for each contact over each step from level n-1 to n that it stood
//     through, the trapezoidal rule
//         (R^{n-1} + R^n) / 2 (h^n - h^{n-1} - s . dx),
//     h the surface's height where the contact stands, as the contact read it, dx the
//     contact point's displacement and s the mean of the slopes read: the surface's own
//     displacement there. That is the rule by which the leapfrog's own energy changes (the
//     kinetic energy from the centred velocity and the contact's elastic energy at the
//     levels both move by the step's mean force times the step's displacement), so the
//     particles' accounts close on it, and a jump of the surface they read (a subcycled
//     plate's, from its extrapolation to its new state) is work they see; for a plate that
//     holds a step's load over the step.
// The plate reports the work it received, and the difference is the coupling's defect in
// the energy balance. What is left in a run's energy balance is the error of the time
// integration.
#pragma once

#include "src/dem/boundary_contacts.h"
#include "src/dem/pair_contacts.h"
#include "src/dem/particle_arrays.h"

#include <cstddef>
#include <iosfwd>
#include <vector>

namespace graindamp
{
  struct DemEnergies
  {
    double kinetic_J       = 0; // translation and rotation, at the integer time level
    double gravitational_J = 0; // m g z
    double contact_J       = 0; // elastic energy stored in the contacts
    double dissipated_J    = 0; // contacts (dashpots, sliding) and settling damping
    double lost_J          = 0; // carried away by particles that fell off the scene
    double surface_work_J  = 0; // done on the plate and walls by the contacts as they saw it
    double
    stored_J() const
    {
      return kinetic_J + gravitational_J + contact_J;
    }
  };

  // How the particles count the work they do on the surface they touch (surface_work_J): by
  // the rule of the plate's own time levels, so that the coupling defect is the coupling's.
  enum class SurfaceWorkRule
  {
    // R^n v_seen^n dt at each kick, the step centred on the level n: for a plate that takes
    // the force at its level (a central difference).
    at_each_kick,
    // The trapezoidal rule between levels (above): for a plate that holds a step's load
    // over the step [t_n, t_{n+1}], which the coupler gives by the same rule.
    between_levels
  };

  class DemEnergyAccounts
  {
  public:
    // Spheres under gravity g (each of its mass, inertia and radius: ParticleArrays).
    explicit DemEnergyAccounts(double gravity_m_s2);

    void
    set_surface_work_rule(const SurfaceWorkRule rule)
    {
      surface_work_rule_ = rule;
    }
    // The energies of the initial state, before any step: the particles start at rest and
    // apart, so neither kinetic nor contact energy (a run without settling starts its
    // balance from them).
    void
    start_at_rest(const ParticleArrays &particles);
    // Particles set moving before the first step: the kinetic energy of their velocities.
    void
    start_moving(const ParticleArrays &particles);

    // The forces of the next level begin: its index.
    void
    begin_level()
    {
      ++level_;
    }
    // Energy that a contact's history held when the contact ended.
    void
    book_dissipation_J(const double energy_J)
    {
      dissipated_J_ += energy_J;
    }
    // Particle i falls off the scene: its energy leaves with it.
    void
    book_lost_particle(const ParticleArrays &particles, std::size_t i);
    // The elastic energy of the contacts at the level: the pairs', then the boundaries'.
    void
    set_pair_contact_energy_J(const double energy_J)
    {
      contact_J_ = energy_J;
    }
    void
    add_boundary_contact_energy_J(const double energy_J)
    {
      contact_J_ += energy_J;
    }
    // A boundary contact (its record, BoundaryContacts::record_before) that ended since the
    // last level.
    // Between levels: the step to the level without it, by the trapezoidal rule with no
    // force at its end, half the last force over the surface's motion there.
    void
    close_released_surface_contact(std::size_t record, double dt_s);
    // Between levels, the work of the step just closed by the boundary contacts of the
    // level; every contact's reaction and place are kept for the next step's.
    void
    book_surface_work(const BoundaryContacts &contacts, double dt_s);
    // After the forces of a level: the energies there (from the velocities centred on it)
    // and the step's dissipation and kick work, which book_kick() books. `alike`: the
    // particles are all alike (their sums then keep the scalar mass and inertia).
    void
    account_level(const ParticleArrays     &particles,
                  bool                      alike,
                  const ParticleVelocities &estimate,
                  double                    drag_rate_1_s,
                  double                    dt_s,
                  const PairContacts       &pairs,
                  const BoundaryContacts   &boundaries);
    // The leapfrog kicked with the forces of the level: its step, centred on the level.
    void
    book_kick();
    // The accounts start at the level of the forces just computed, before any kick (a run
    // without settling: its bed may start in contact, and store energy there).
    void
    start_at_level()
    {
      kicked_ = {kinetic_J_, gravitational_J_, contact_J_};
    }

    DemEnergies
    energies() const;
    // Zeroes what the accounts sum over steps (dissipated, lost, surface work).
    void
    reset();
    long
    lost_particles() const
    {
      return lost_count_;
    }

    // The whole accounts, bit for bit; the tracks of the `record_count` boundary contacts
    // that stood at the last level.
    void
    save_state(std::ostream &out) const;
    void
    load_state(std::istream &in, std::size_t record_count);

  private:
    double
    contact_dissipation_J(double                  dt_s,
                          const ParticleArrays   &particles,
                          const PairContacts     &pairs,
                          const BoundaryContacts &boundaries) const;
    // `dissipated` plus the boundary contacts' dissipation, added in their order.
    double
    boundary_dissipation_J(double                  dt_s,
                           const BoundaryContacts &boundaries,
                           double                  dissipated) const;
    double
    torque_dissipation_J(double                  dt_s,
                         const PairContacts     &pairs,
                         const BoundaryContacts &boundaries) const;

    double          gravity_m_s2_;
    SurfaceWorkRule surface_work_rule_ = SurfaceWorkRule::at_each_kick;
    // compute_forces() calls so far: the level of the current forces.
    long level_ = 0;
    // The stored energies at the level of the current forces.
    double kinetic_J_ = 0, gravitational_J_ = 0, contact_J_ = 0;
    // The stored energies at the level of the last kick (energies() with at_each_kick).
    struct LevelEnergies
    {
      double kinetic_J, gravitational_J, contact_J;
    };
    LevelEnergies kicked_{0, 0, 0};
    // Summed over the steps.
    double dissipated_J_ = 0, lost_J_ = 0, surface_work_J_ = 0;
    long   lost_count_ = 0;
    // What the step of the current forces dissipates and does on the surface at its kick,
    // booked when book_kick() takes it.
    double step_dissipation_J_ = 0, step_kick_work_J_ = 0;
    // The velocity and spin centred on the level of the current forces.
    ParticleVelocities centred_;
    // Each boundary contact's vertical reaction on the surface, the surface's velocity and
    // where it stood, at the level it last stood there (for the trapezoidal rule of its
    // work); per contact of the last level (its record, BoundaryContacts::record_before),
    // and of this one while book_surface_work() books them.
    struct SurfaceTrack
    {
      double        reaction_N, velocity_m_s;
      SurfaceSample at;
      long          level;
    };
    std::vector<SurfaceTrack> surface_track_, surface_track_now_;
  };
} // namespace graindamp
