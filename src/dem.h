// The discrete element model: spheres with translation and rotation on a plate.
//
// Contacts: particle-particle (Verlet list from linked cells), particle-wall and
// particle-lid (the container), particle-plate through the PlateModel interface. The
// forces come from a ContactLaw composed of parts chosen by name (src/contact_parts.h). Time integration is leapfrog (velocity
// Verlet with the velocities kept at half steps), symplectic for the elastic forces:
//     v^{n+1/2} = v^{n-1/2} + dt F^n / m,     x^{n+1} = x^n + dt v^{n+1/2},
// where F^n is computed from x^n. Its velocity-dependent parts (dashpots, drag) see the
// second-order estimate v^n ~ v^{n-1/2} + dt/2 F^{n-1}/m: with the half-step velocity
// alone a strongly damped impact would lose an O(dt / t_c) part of its restitution.
//
// A step is compute_forces(plate, loads), then the plate advances under `loads` (the
// vertical reactions of the particles: floor contacts at the particle's position, wall
// contacts at the foot of the wall), then advance(plate).
//
// Energy accounts, all at the integer time level n: kinetic energy from the centred
// velocity v^n = (v^{n-1/2} + v^{n+1/2})/2, gravity m g z^n, the elastic energy of the
// contacts (2/5 k_n delta^{5/2} and the tangential spring's) at x^n. The dissipation of
// each contact is computed with the centred relative velocity (and the plate's centred
// velocity for a plate contact): the dashpot's power, and what the tangential element
// takes in and does not store. What is left in a run's energy balance is the error of
// the time integration.
#pragma once

#include "src/container.h"
#include "src/contact_law.h"
#include "src/neighbour_list.h"
#include "src/particle_arrays.h"
#include "src/particle_parameters.h"
#include "src/plate_model.h"

#include <memory>
#include <vector>

namespace graindamp
{
  // Elastic constants of the plate and the walls, as contacts see them.
  struct BoundaryMaterial
  {
    double youngs_modulus_Pa; // infinity = rigid
    double poissons_ratio;
    double shear_modulus_Pa;  // infinity = rigid
  };

  struct DemEnergies
  {
    double kinetic_J = 0;      // translation and rotation, at the integer time level
    double gravitational_J = 0; // m g z
    double contact_J = 0;      // elastic energy stored in the contacts
    double dissipated_J = 0;   // contacts (dashpots, sliding) and settling damping
    double lost_J = 0;         // carried away by particles that fell off the scene
    double stored_J() const { return kinetic_J + gravitational_J + contact_J; }
  };

  struct ContactStatistics
  {
    long   steps = 0;
    double particle_particle = 0, particle_wall = 0, particle_plate = 0; // summed over steps
    long   max_particle_particle = 0, max_particle_wall = 0, max_particle_plate = 0;
    double max_overlap_m = 0;
    double max_approach_speed_m_s = 0; // largest normal speed of a contact
  };

  struct DemTimings
  {
    double neighbour_s = 0, contacts_s = 0, integration_s = 0;
    double coupling_s = 0; // reading the plate's surface (part of contacts_s)

    DemTimings operator-(const DemTimings &o) const
    {
      return {neighbour_s - o.neighbour_s, contacts_s - o.contacts_s,
              integration_s - o.integration_s, coupling_s - o.coupling_s};
    }
  };

  class DemModel
  {
  public:
    DemModel(const ParticleParameters  &species,
             const BoundaryMaterial    &boundary,
             const ContainerGeometry   &container,
             double                     gravity_m_s2,
             const std::vector<Vec3>   &positions);

    void set_time_step(double dt) { dt_ = dt; }
    // Viscous drag (1/s) on every particle's velocity and spin, for settling; 0 = none.
    void set_settling_damping(double rate_1_s) { settling_damping_ = rate_1_s; }

    void compute_forces(const PlateModel &plate, std::vector<PointLoad> &plate_loads);
    // Leapfrog update; `plate` has already advanced past this step (for its centred
    // velocity in the energy accounts).
    void advance(const PlateModel &plate);

    DemEnergies energies() const;
    void        reset_energy_accounts();
    // False if a particle has a non-finite state or moves faster than `speed_limit`.
    bool state_is_sane(double speed_limit_m_s) const;

    const ParticleArrays    &particles() const { return p_; }
    ParticleArrays          &particles() { return p_; }
    const ContactStatistics &statistics() const { return stats_; }
    void                     reset_statistics() { stats_ = ContactStatistics(); }
    const DemTimings        &timings() const { return timings_; }
    const ContactLaw        &particle_law() const { return *particle_law_; }
    const ContactLaw        &boundary_law() const { return *boundary_law_; }
    const ParticleParameters &species() const { return species_; }
    double                   radius() const { return radius_; }
    double                   mass() const { return mass_; }
    long                     neighbour_builds() const { return neighbours_.builds(); }
    long                     lost_particles() const { return lost_count_; }

  private:
    // Boundaries a particle can touch, for its per-particle contact history.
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

    void update_neighbours();
    void drop_lost_particles();
    void particle_particle_contacts();
    void boundary_contacts(const PlateModel &plate, std::vector<PointLoad> &loads);
    void estimate_velocities();
    void add_body_forces();
    void account_contact_work(const PlateModel &plate);
    // Adds a contact against a boundary (no rotation, vertical velocity w_dot) to the batch.
    void push_boundary_contact(std::size_t i, int boundary, double nx, double ny, double nz,
                               double overlap, double surface_velocity, const SurfacePoint &point);

    ParticleParameters                  species_;
    ContainerGeometry                   container_;
    double                              gravity_, radius_, mass_, inertia_;
    double                              dt_ = 0, settling_damping_ = 0;
    // Laws are immutable: copies of the model share them.
    std::shared_ptr<const ContactLaw>   particle_law_, boundary_law_;
    ParticleArrays                      p_;
    // Velocity and spin estimated at the current integer level, for velocity-dependent forces.
    std::vector<double>                 evx_, evy_, evz_, ewx_, ewy_, ewz_;
    NeighbourList                       neighbours_;
    double                              skin_;
    std::vector<ContactHistory>         boundary_history_; // boundary_count per particle
    std::vector<unsigned char>          boundary_active_, touched_; // bit b: touching boundary b

    // Batches of this step and where their entries came from.
    ContactBatch             pp_batch_, boundary_batch_;
    std::vector<int>         pp_i_, pp_j_, pp_slot_;
    std::vector<int>         bd_i_, bd_kind_;
    std::vector<double>      bd_lever_;
    std::vector<SurfacePoint> bd_points_;             // where each boundary contact loads the plate
    std::vector<ResponseSample> bd_response_;
    std::vector<SurfacePoint> floor_points_, foot_points_;
    std::vector<SurfaceState> floor_states_, foot_states_;
    std::vector<int>          floor_index_; // particle of each floor point
    struct WallContact
    {
      std::size_t i;
      int         wall;
      double      nx, ny, overlap;
    };
    std::vector<WallContact> walls_;

    // Energy accounts.
    double kinetic_ = 0, gravitational_ = 0, contact_energy_ = 0;
    double dissipated_ = 0, lost_energy_ = 0;
    long   lost_count_ = 0;
    ContactStatistics stats_;
    DemTimings        timings_;
  };

  // The contact-pair properties of the particle species against itself and against a
  // boundary of the given material.
  ContactPairProperties particle_pair_properties(const ParticleParameters &species);
  ContactPairProperties boundary_pair_properties(const ParticleParameters &species,
                                                 const BoundaryMaterial   &boundary);
} // namespace graindamp
